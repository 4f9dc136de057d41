"""Playing a tournament's matches: on Ray (a local instance, or a cluster joined by address),
or one after the other in this process; and stopping as soon as the standing is final.

Matches are handed out in pair order, a few more than there are workers so none waits; every
finished match is written to the results file at once, so a tournament stopped at any point
resumes where it was. A worker that dies (its process killed, its machine lost) has its match
played again elsewhere: Ray retries the task (``MAX_RETRIES``); a match whose code fails is not
retried, and stops the tournament with its message.
"""

from __future__ import annotations

import logging
import math
import os
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol, TextIO

from ..errors import BdiError
from .plan import MatchSpec, TournamentSpec, play_match
from .results import Point, Record, ResultsFile, Standing, standing

#: how many times Ray plays a match again whose worker died
MAX_RETRIES = 3


class TournamentError(RuntimeError):
    """A match failed on its worker (not bad input: the teams were checked before)."""


class Runner(Protocol):
    """Where matches are played."""

    workers: int

    def submit(self, match: MatchSpec) -> None: ...
    def pending(self) -> int: ...
    def next_result(self) -> tuple[MatchSpec, Record]: ...
    def close(self) -> None: ...


class InProcessRunner:
    """Plays each match in this process when its result is asked for (``--workers 0``)."""

    workers = 1

    def __init__(self) -> None:
        self._queue: list[MatchSpec] = []

    def submit(self, match: MatchSpec) -> None:
        self._queue.append(match)

    def pending(self) -> int:
        return len(self._queue)

    def next_result(self) -> tuple[MatchSpec, Record]:
        match = self._queue.pop(0)
        return match, play_match(match)

    def close(self) -> None:
        self._queue.clear()


class RayRunner:
    """Plays matches as Ray tasks, one CPU each: on a local Ray instance of ``workers`` CPUs,
    or on the cluster at ``address`` (all of its CPUs), which is joined unchanged (its nodes
    need this package installed; the teams travel with their matches)."""

    def __init__(self, workers: int | None = None, address: str | None = None) -> None:
        import ray  # imported only to play on Ray: it takes a second

        self._ray = ray
        self._started = not ray.is_initialized()
        if self._started:
            ray.init(address=address, num_cpus=None if address else (workers or os.cpu_count()),
                     include_dashboard=False, logging_level=logging.ERROR, log_to_driver=False,
                     configure_logging=True)
        self.workers = max(1, int(ray.cluster_resources().get("CPU", 1)))
        self._remote = ray.remote(num_cpus=1, max_retries=MAX_RETRIES,
                                  retry_exceptions=False)(play_match)
        self._pending: dict[Any, MatchSpec] = {}

    def submit(self, match: MatchSpec) -> None:
        self._pending[self._remote.remote(match)] = match

    def pending(self) -> int:
        return len(self._pending)

    def next_result(self) -> tuple[MatchSpec, Record]:
        ray = self._ray
        (done,), _ = ray.wait(list(self._pending), num_returns=1)
        match = self._pending.pop(done)
        try:
            record: Record = ray.get(done)
        except ray.exceptions.RayError as exc:
            cause = getattr(exc, "cause", None) or exc
            raise TournamentError(f"the match of {match.describe()} failed on its worker: "
                                  f"{str(cause).strip().splitlines()[-1]}") from None
        return match, record

    def close(self) -> None:
        for ref in self._pending:
            self._ray.cancel(ref, force=True)
        self._pending.clear()
        if self._started:
            self._ray.shutdown()


@dataclass
class Tournament:
    """A tournament played into its results file."""

    spec: TournamentSpec
    results: ResultsFile
    runner: Callable[[], Runner]  # made only when a match is left to play
    progress: TextIO | None = None
    #: set by ``run``: matches played in this run, the wall time they took, and the workers
    played: int = 0
    wall_seconds: float = 0.0
    workers: int = 0
    standing: Standing | None = None

    def run(self) -> Standing:
        self.standing = self._run()
        return self.standing

    def _run(self) -> Standing:
        spec, results = self.spec, self.results
        current = standing(spec, results.records)
        for note in results.notes:
            self._say(note)
        if current.pairs:
            self._say(f"{len(results.records)} matches taken from {results.path}; "
                      f"{len(current.pairs)} pairs counted so far")
        if current.finished:
            return current
        todo = [m for m in spec.matches() if m.key not in results.records]
        start = time.perf_counter()
        runner = self.runner()
        self.workers = runner.workers
        shown = len(current.history)
        try:
            while todo or runner.pending():
                while todo and runner.pending() < 2 * runner.workers:
                    runner.submit(todo.pop(0))
                match, record = runner.next_result()
                if record.get("code") != spec.code:
                    raise TournamentError(f"the match of {match.describe()} was played by "
                                          "other code than this tournament's (a worker with "
                                          "another version of the package)")
                results.add(record)
                self.played += 1
                current = standing(spec, results.records, current)
                for point, pair in zip(current.history[shown:], current.pairs[shown:],
                                       strict=True):
                    self._say(progress_line(current, point, pair.seed, pair.score))
                shown = len(current.history)
                if current.finished:
                    break
        finally:
            runner.close()
            self.wall_seconds = time.perf_counter() - start
        return current

    def _say(self, line: str) -> None:
        if self.progress is not None:
            print(line, file=self.progress, flush=True)


def progress_line(current: Standing, point: Point, seed: int, score: float) -> str:
    spec = current.spec
    done = current.pairs[:point.pairs]
    wins = sum(p.score > 1 for p in done)
    draws = sum(p.score == 1 for p in done)
    line = (f"pair {point.pairs}/{spec.pairs} (seed {seed}): {spec.a.name} {score:g} of 2 | "
            f"pairs won-even-lost {wins}-{draws}-{point.pairs - wins - draws} | "
            f"Elo {signed(point.elo)} [{signed(point.low)}, {signed(point.high)}]")
    if point.llr is not None:
        low, high = current.bounds
        line += f" | LLR {point.llr:.2f} ({low:.2f}, {high:.2f})"
    return line


def signed(value: float) -> str:
    return ("+inf" if value > 0 else "-inf") if math.isinf(value) else f"{value:+.0f}"


def run_tournament(spec: TournamentSpec, results: ResultsFile, workers: int | None,
                   address: str | None, progress: TextIO | None) -> Tournament:
    """Play a tournament: in this process when ``workers`` is 0, otherwise on Ray."""
    if workers == 0 and address is not None:
        raise BdiError.single("usage", "--workers 0 plays in this process: it takes no "
                                       "--address")

    def runner() -> Runner:
        return InProcessRunner() if workers == 0 else RayRunner(workers, address)

    tournament = Tournament(spec, results, runner, progress)
    tournament.run()
    return tournament
