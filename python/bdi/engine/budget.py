"""The time budget of a deliberation: a deadline per solve, and the watchdog that keeps it."""

from __future__ import annotations

import threading
import time

import clingo


class Overrun(Exception):
    """The solve took longer than the cycle's time budget: its answer is not used."""

    def __init__(self, seconds: float, budget: float) -> None:
        self.seconds, self.budget = seconds, budget
        super().__init__(f"deliberation took {seconds * 1000:.1f} ms, over its budget of "
                         f"{budget * 1000:.1f} ms")


class SolveWatchdog:
    """Bounds the time of solves: a daemon thread that interrupts a solve past its deadline.

    A solve on a thread of its own (clingo's ``async_``) would cost about a millisecond per
    cycle in thread hand-overs; instead solves run on the caller's thread and this one thread
    looks at the armed deadline a few hundred times a second (the solve releases the GIL), so
    arming costs two assignments and a runaway solve is stopped within ``period`` of its
    deadline. One watchdog serves any number of agents of one thread.
    """

    def __init__(self, period: float = 0.002) -> None:
        self.period = period
        self._armed: tuple[float, clingo.Control] | None = None
        self._stop = threading.Event()
        self.interrupts = 0
        self._thread = threading.Thread(target=self._watch, name="solve-watchdog", daemon=True)
        self._thread.start()

    def arm(self, control: clingo.Control, deadline: float) -> None:
        self._armed = (deadline, control)

    def disarm(self) -> None:
        self._armed = None

    def _watch(self) -> None:
        clock = time.perf_counter
        while not self._stop.wait(self.period):
            armed = self._armed
            if armed is not None and clock() > armed[0]:
                self._armed = None
                armed[1].interrupt()
                self.interrupts += 1

    def close(self) -> None:
        self._stop.set()
