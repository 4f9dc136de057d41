"""The budget of a deliberation cycle: what it may cost, and how the cost is counted.

Two kinds, for two kinds of time (specs/executive.md, "Time budget"):

* ``ConflictBudget``: clasp's own unit of search, conflicts, counted by clingo. The program and
  the sequence of cycles fix it, so a simulated match (whose world waits for its agents) is the
  same experiment on an idle and on a loaded machine. clasp stops a solve past it
  (``solve.solve_limit``); nothing reads the wall clock.
* ``WallClockBudget``: seconds of the wall clock, for real-time play (``--realtime``, a world
  outside the process). It covers the whole cycle, from taking the percept to the end of the
  solve; a watchdog thread interrupts a solve past the cycle's deadline.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass

import clingo


@dataclass(frozen=True)
class ConflictBudget:
    """At most ``conflicts`` clasp conflicts per solve (deterministic)."""

    conflicts: int

    def __str__(self) -> str:
        return f"{self.conflicts} conflicts"


@dataclass(frozen=True)
class WallClockBudget:
    """At most ``seconds`` of the wall clock per cycle."""

    seconds: float

    def __str__(self) -> str:
        return f"{self.seconds * 1000:.1f} ms"


Budget = ConflictBudget | WallClockBudget


class Overrun(Exception):
    """The cycle cost more than its budget: its answer is not used."""

    def __init__(self, budget: Budget, measured: str) -> None:
        self.budget = budget
        self.measured = measured
        super().__init__(f"deliberation took {measured}, over its budget of {budget}")


class SolveWatchdog:
    """Bounds the wall-clock time of solves: a daemon thread that interrupts a solve past its
    deadline.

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
