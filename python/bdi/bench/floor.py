"""Two ways of solving an agent's cycle that the bench measures beside the engine, on the same
ground program and the same cycles:

* ``BareClingo``, the floor: clingo alone on the engine's Control (the externals that changed
  assigned, one solve, the shown atoms read as symbols), without anything the engine adds
  (looking the percept's atoms up, checks, the budget, the Deliberation): the literals of the
  cycles it replays are looked up before it is timed. The engine's cycle is held to a small
  multiple of it.
* ``BareAssumed``, the floor of the engine's own way: the same Control, its sensed and
  running externals free, one solve under the percept's assumptions (engine/assumptions.py)
  and the shown atoms read, with nothing else. The engine solves so since 2026-12-21, so its
  cycle can be under ``BareClingo``'s; against this one it shows its own overhead.
* ``SparseAssumptions``, a lever measured against the engine's way: the sensed and running
  externals left free, a domain heuristic deciding them false first, and only the true atoms
  and the running plan passed as assumptions, so that no external is assigned between solves
  (no step transition in clasp). Its model is the engine's only when nothing made a free atom
  true (an admissibility constraint can): it shows the sensed atoms and counts them, and such
  a cycle is counted as a fallback.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import clingo

from soccersim.actions import Command

from ..compiler import CompiledAgent
from ..engine.assumptions import Literals, PerceptAssumptions
from ..engine.deliberator import Deliberator
from ..engine.ground import ground, running_literals, sensed_literals, solving_arguments
from ..engine.results import Deliberation
from ..engine.solve import ModelReader

Symbol = clingo.Symbol
REPORT = clingo.Function("_report_inadmissible")


def assign_changed(control: clingo.Control, assigned: Literals, wanted: Literals) -> None:
    """Make the externals hold ``wanted`` where they hold ``assigned``, assigning only those
    that change: the sensed atoms (their true literals), then the running plan's literal."""
    (was_true, was_running), (true, running) = assigned, wanted
    assign = control.assign_external
    for literal in was_true - true:
        assign(literal, False)
    for literal in true - was_true:
        assign(literal, True)
    if running != was_running:
        if was_running is not None:
            assign(was_running, False)
        if running is not None:
            assign(running, True)


class BareClingo:
    """clingo's own assign + solve + read of the shown atoms, on the engine's program."""

    def __init__(self, agent: CompiledAgent) -> None:
        self.control, _ = ground(agent, arguments=solving_arguments(agent))
        self.sensed = sensed_literals(self.control, agent.program.sensed_signatures)
        self.plans = running_literals(self.control)
        self.control.assign_external(REPORT, False)
        self._true: frozenset[int] = frozenset()
        self._running: int | None = None
        self._literals: dict[int, tuple[Sequence[Symbol], frozenset[int]]] = {}

    def prepare(self, cycles: Sequence[tuple[Sequence[Symbol], Symbol | None]]) -> None:
        """Look up the literals of the percepts to replay (kept by the percept objects)."""
        for percept, _ in cycles:
            self._literals[id(percept)] = (percept, self._lookup(percept))

    def _lookup(self, percept: Sequence[Symbol]) -> frozenset[int]:
        return frozenset(self.sensed[atom] for atom in percept)

    def _percept_literals(self, percept: Sequence[Symbol]) -> frozenset[int]:
        """The literals of a percept's atoms: prepared, or looked up now."""
        known = self._literals.get(id(percept))
        return known[1] if known is not None and known[0] is percept else self._lookup(percept)

    def deliberate(self, percept: Sequence[Symbol], running: Symbol | None) -> list[Symbol]:
        true = self._percept_literals(percept)
        plan = None if running is None else self.plans[running]
        assign_changed(self.control, (self._true, self._running), (true, plan))
        self._true, self._running = true, plan
        found: list[list[Symbol]] = []
        self.control.solve(on_model=lambda model: found.append(list(model.symbols(shown=True))))
        return found[-1] if found else []


class BareAssumed(BareClingo):
    """clingo's own solve under the percept's assumptions + read, on the engine's program."""

    def __init__(self, agent: CompiledAgent) -> None:
        super().__init__(agent)
        self.assumptions = PerceptAssumptions(
            self.control, [*self.sensed.values(), *self.plans.values()])

    def deliberate(self, percept: Sequence[Symbol], running: Symbol | None) -> list[Symbol]:
        plan = None if running is None else self.plans[running]
        self.assumptions.hold((self._percept_literals(percept), plan))
        found: list[list[Symbol]] = []
        self.assumptions.solve(lambda model: found.append(list(model.symbols(shown=True))))
        return found[-1] if found else []


class SparseAssumptions:
    """The cycle with free externals, a false-first domain heuristic and assumptions."""

    def __init__(self, agent: CompiledAgent) -> None:
        signatures = agent.program.sensed_signatures
        shows = "".join(f"#show {name}/{arity}.\n" for name, arity in sorted(signatures))
        self.control, _ = ground(agent, facts=shows, arguments=["--heuristic=Domain"])
        self.sensed = sensed_literals(self.control, signatures)
        self.plans = running_literals(self.control)
        self._sensed_names = {name for name, _ in signatures}
        self.control.assign_external(REPORT, False)
        free = [*self.sensed.values(), *self.plans.values()]
        with self.control.backend() as backend:
            for literal in free:
                backend.add_heuristic(literal, clingo.backend.HeuristicType.False_, 1, 1000, [])
        for literal in free:
            self.control.assign_external(literal, None)
        self._reader = ModelReader(self.plans)
        self.fallbacks = 0

    def deliberate(self, percept: Sequence[Symbol], running: Symbol | None) -> Deliberation:
        assumptions = [self.sensed[atom] for atom in percept]
        if running is not None:
            assumptions.append(self.plans[running])
        found: list[list[Symbol]] = []
        self.control.solve(assumptions=assumptions,
                           on_model=lambda model: found.append(list(model.symbols(shown=True))))
        shown = found[-1] if found else []
        names = self._sensed_names
        if sum(1 for sym in shown if sym.name in names) != len(percept):
            self.fallbacks += 1  # a free atom made true: the engine's model is not this one
        return self._reader.read([sym for sym in shown if sym.name not in names])


@dataclass(frozen=True)
class MatchFloor:
    """A match's floor, in wall seconds: its world replayed with its commands, and its solves
    replayed, for ``seconds`` simulated seconds (``frames`` frames, ``solves`` solves)."""

    seconds: float
    frames: int
    solves: int
    world_s: float
    solves_s: float

    @property
    def world_speed(self) -> float:
        """The match's own world alone, in simulated seconds per wall second."""
        return self.seconds / self.world_s

    @property
    def speed(self) -> float:
        """The match with a free executive layer, in simulated seconds per wall second."""
        return self.seconds / (self.world_s + self.solves_s)


def match_floor(seed: int, seconds: float) -> MatchFloor:
    """Play a one-half paper match of ``seconds`` (4 against 4, reusing recent models as `bdi
    match` does), then time its world replayed with its commands and its solves replayed."""
    from soccersim import Simulation

    from ..match import Match, MatchOptions

    options = MatchOptions(seed=seed, halves=1, half_seconds=seconds)
    match = Match(options)
    sent: list[list[tuple[str, int, Command]]] = []
    solved: list[tuple[int, Sequence[Symbol], Symbol | None]] = []
    try:
        while not match.sim.finished:
            report = match.step()
            sent.append([(a.team, a.number, s.action)
                         for a, s in zip(match.agents, report.steps, strict=True)
                         if s.commanded])
            solved.extend((i, s.percept, s.was_running) for i, s in enumerate(report.steps)
                          if s.cycle is not None and s.cycle.solved)
    finally:
        match.close()
    played = match.sim
    sim = Simulation(match.config, seed=seed)
    clock = time.perf_counter
    start = clock()
    while not sim.finished:
        frame = sim.step_frame()
        for team, number, action in sent[frame.index]:
            sim.send(team, number, action)
    world_s = clock() - start
    if sim.frame != played.frame or sim.score != played.score:
        raise RuntimeError(f"the replayed world is not the match's: {sim.frame} frames and "
                           f"{sim.score}, where the match had {played.frame} and "
                           f"{played.score}")
    engines = [Deliberator(a.agent, budget=a.deliberator.budget) for a in match.agents]
    start = clock()
    for i, percept, running in solved:
        engines[i].deliberate(percept, running)
    solves_s = clock() - start
    return MatchFloor(played.time, played.frame, len(solved), world_s, solves_s)
