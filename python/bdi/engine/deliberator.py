"""The multi-shot deliberation engine: one clingo Control per agent, grounded once.

Every cycle (section 4.4 of the paper) only solves, under the percept's assumptions:

1. *update perceived elements*: the sensed atoms and the running plan the executive layer
   passes in are the externals of the ground program, and every solve is given all of them
   as assumptions, true or false, the entries of the atoms that changed since the last cycle
   rewritten (assumptions.py; nothing is grounded again, and the program is never updated
   between cycles);
2.-5. one solve: the stable model holds the applicable reactive rules, the justified desires
   (Def. 4), the applicable intentions (Def. 6) and the selected plan;
6. the cycle says which plan is to run next: a selected plan equal to the running one is not
   sent again, and when nothing is selected the running plan stays as it is. The executive
   layer's planner manager owns the running plan and passes it to the next cycle.
"""

from __future__ import annotations

import time
from collections import OrderedDict
from collections.abc import Iterable, Mapping, Sequence
from types import MappingProxyType
from typing import Any

import clingo

from ..compiler import CompiledAgent, Selection
from ..errors import Diagnostic
from ..symbols import SymbolMap
from .assumptions import Literals, PerceptAssumptions
from .budget import Budget, ConflictBudget, Overrun, SolveWatchdog, WallClockBudget
from .ground import ground, running_literals, sensed_literals, solving_arguments
from .percept_errors import Inadmissible, NoStableModel, UnknownAtoms, UnknownRunningPlan
from .results import Cycle, Deliberation, EngineStats
from .solve import BeliefReader, ModelReader, ShownAtoms, read_model, solve

Symbol = clingo.Symbol

#: how many solved cycles' deliberations an agent keeps for reuse (a 30-s paper match: 16 find
#: every repeat that 256 find)
REUSED_MODELS = 64


class Deliberator:
    """The deliberative layer of one agent: ground once, then solve every cycle.

    ``deliberate`` runs steps 1 to 5 for a percept and a running plan; ``cycle`` runs the whole
    cycle (step 6 included). The running plan is an argument of both: the engine keeps only
    what clingo's externals hold.

    Configuration (keyword-only): ``budget``, what one cycle may cost (budget.py; None:
    unbounded; past it, Overrun), with the ``watchdog`` that interrupts a solve past a
    wall-clock deadline; ``reuse_models``, skip the solve when the percept and the running
    plan are those of one of the last REUSED_MODELS solved cycles, and take that cycle's
    deliberation (the stable model is unique and depends on them alone; a robot's percept
    often flickers between a few, a zone's edge under the camera's noise); ``beliefs``, read the
    actual beliefs of every cycle's model into its Deliberation (without the strict facts,
    which never change: a recording shows them). Grounding is bounded by the agent's
    ``ground_limit``.
    """

    def __init__(self, agent: CompiledAgent, *, budget: Budget | None = None,
                 watchdog: SolveWatchdog | None = None, reuse_models: bool = False,
                 beliefs: bool = False) -> None:
        self._agent = agent
        self._budget = budget
        self._watchdog = watchdog
        self._reuse_models = reuse_models
        self._control, warnings = ground(agent, arguments=solving_arguments(agent))
        self._optimizing = agent.selection == Selection.OPTIMIZE
        if isinstance(budget, ConflictBudget):
            config: Any = self._control.configuration
            config.solve.solve_limit = str(budget.conflicts)
        #: work counted against the next solve, in the budget's unit (add_cost)
        self._extra_cost = 0
        self._beliefs = beliefs
        #: the readers of a model's beliefs, with the strict facts (``deliberate``) and without
        #: them (what a cycle reports with ``beliefs``), made when first needed
        self._belief_readers: dict[bool, BeliefReader] = {}
        self._warnings = tuple(warnings)
        self._sensed = sensed_literals(self._control, agent.program.sensed_signatures)
        self._plans = running_literals(self._control)
        self._sensed_map = SymbolMap(self._sensed.items())
        self._plans_map = SymbolMap(self._plans.items())
        # Admissibility is enforced (a violated constraint: no model) and diagnosed only then,
        # by solving again with the violations reported (admissible.lp): cheaper every cycle.
        self._report = clingo.Function("_report_inadmissible")
        self._control.assign_external(self._report, False)
        self._reader = ModelReader(self._plans)
        #: the percept and the running plan every solve assumes
        self._assumptions = PerceptAssumptions(
            self._control, [*self._sensed.values(), *self._plans.values()])
        #: the last percept whose literals were looked up, and those literals
        self._last_percept: list[Symbol] = []
        self._last_true: frozenset[int] = frozenset()
        #: the deliberations of the last solved cycles, by their literals, the least recently
        #: used first (the stable model depends on the literals alone, so it stays right
        #: whatever was assumed since)
        self._models: OrderedDict[Literals, Deliberation] = OrderedDict()
        self._cycles = self._solved = self._reused = 0

    # -- what it is
    @property
    def agent(self) -> CompiledAgent:
        return self._agent

    @property
    def warnings(self) -> tuple[Diagnostic, ...]:
        """clingo's warnings from grounding (undefined atoms, ...)."""
        return self._warnings

    @property
    def sensed(self) -> Mapping[Symbol, int]:
        """Every sensed atom and its program literal."""
        return MappingProxyType(self._sensed)

    @property
    def plans(self) -> tuple[Symbol, ...]:
        """Every plan instance the rules can propose (the running plan's domain), sorted."""
        return tuple(sorted(self._plans))

    @property
    def budget(self) -> Budget | None:
        return self._budget

    @property
    def stats(self) -> EngineStats:
        return EngineStats(self._cycles, self._solved, self._reused)

    def add_propagator(self, propagator: clingo.Propagator) -> None:
        """Register a clingo propagator on this agent's solves (fault injection uses it)."""
        self._control.register_propagator(propagator)

    def add_cost(self, conflicts: int) -> None:
        """Count ``conflicts`` against the next solve's conflict budget, as if clasp had spent
        them (a stalled solve, injected as a fault: the seed decides when)."""
        self._extra_cost += conflicts

    # -- step 1
    def _literals(self, percept: Sequence[Symbol], running: Symbol | None) -> Literals:
        """The program literals of a percept's atoms and of the running plan."""
        # the same atoms as last cycle, mostly the very same objects: a list comparison tries
        # identity first, far cheaper than looking every atom up again
        if percept == self._last_percept:
            true = self._last_true
        else:
            found = self._sensed_map.get_all(percept)
            if None in found:
                unknown = [a for a, lit in zip(percept, found, strict=True) if lit is None]
                raise UnknownAtoms(sorted(set(unknown)))
            true = frozenset(found)  # type: ignore[arg-type]
            self._last_percept, self._last_true = list(percept), true
        running_literal = None
        if running is not None:
            running_literal = self._plans_map.get(running)
            if running_literal is None:
                raise UnknownRunningPlan(running)
        return true, running_literal

    def _assume(self, literals: Literals) -> None:
        """What the next solves assume: these sensed atoms true, this plan running."""
        self._assumptions.hold(literals)

    # -- steps 2 to 5
    def _began(self) -> float | None:
        """When a cycle begins, on the wall clock: read only under a wall-clock budget (a
        simulated match reads no clock)."""
        return time.perf_counter() if isinstance(self._budget, WallClockBudget) else None

    def _belief_reader(self, facts: bool) -> BeliefReader:
        reader = self._belief_readers.get(facts)
        if reader is None:
            reader = self._belief_readers[facts] = BeliefReader(self._control, facts)
        return reader

    def _solve(self, beliefs: BeliefReader | None, began: float | None) -> Deliberation:
        """Solve within the budget (again with violations reported, when no model means an
        inadmissible percept); ``began`` is when the cycle began (wall clock)."""
        control = self._control
        deadline = None
        if isinstance(self._budget, WallClockBudget) and began is not None:
            deadline = began + self._budget.seconds
            if time.perf_counter() > deadline:  # taking the percept used up the budget
                self._overrun(began)
        result = self._solve_once(beliefs, began, deadline)
        if result is None:  # a violated constraint: solve again, reporting which
            control.assign_external(self._report, True)
            try:
                result = self._solve_once(beliefs, began, deadline)
            finally:
                control.assign_external(self._report, False)
        if result is None:
            raise NoStableModel("the belief base has no stable model for this percept")
        deliberation = self._reader.read(*result)
        if deliberation.violations:
            raise Inadmissible(deliberation.violations, deliberation)
        return deliberation

    def _solve_once(self, beliefs: BeliefReader | None, began: float | None,
                    deadline: float | None,
                    ) -> ShownAtoms | None:
        shown, result = solve(self._control, beliefs, deadline, self._watchdog,
                              self._assumptions)
        budget = self._budget
        if isinstance(budget, WallClockBudget) and began is not None and deadline is not None:
            if result.interrupted or time.perf_counter() > deadline:
                self._overrun(began)
        elif isinstance(budget, ConflictBudget):
            extra, self._extra_cost = self._extra_cost, 0
            unfinished = result.unknown or (self._optimizing and not result.exhausted)
            if unfinished or extra >= budget.conflicts:
                raise Overrun(budget, f"more than {budget.conflicts} conflicts")
        return shown

    def _overrun(self, began: float) -> None:
        assert self._budget is not None
        raise Overrun(self._budget, f"{(time.perf_counter() - began) * 1000:.1f} ms")

    def deliberate(self, percept: Iterable[Symbol], running: Symbol | None,
                   with_beliefs: bool = False) -> Deliberation:
        """Steps 1 to 5: the reactive check, justified desires, applicable intentions and the
        selection, for a percept and a running plan (the actual beliefs too, if asked)."""
        began = self._began()
        try:
            self._assume(self._literals(list(percept), running))
            return self._solve(self._belief_reader(True) if with_beliefs else None, began)
        finally:
            self._extra_cost = 0

    # -- the whole cycle
    def cycle(self, percept: Iterable[Symbol], running: Symbol | None) -> Cycle:
        """Steps 1 to 6: deliberate, then say which plan runs next; the selected plan is sent
        unless it is the running one. The budget covers the whole cycle."""
        began = self._began()
        try:
            literals = self._literals(list(percept), running)
            models = self._models
            known = models.get(literals) if self._reuse_models else None
            if known is not None:
                models.move_to_end(literals)
                deliberation, solved = known, False
                self._reused += 1
            else:
                self._assume(literals)
                reader = self._belief_reader(False) if self._beliefs else None
                deliberation, solved = self._solve(reader, began), True
                if self._reuse_models:
                    models[literals] = deliberation
                    if len(models) > REUSED_MODELS:
                        models.popitem(last=False)
                self._solved += 1
        finally:
            self._extra_cost = 0  # what was added for this cycle is spent, solved or not
        self._cycles += 1
        selected = deliberation.selected
        sent = selected is not None and selected.plan != running
        after = selected.plan if selected is not None else running
        return Cycle(self._cycles, deliberation, after, sent, solved)


def deliberate_fresh(agent: CompiledAgent, percept: Iterable[Symbol],
                     running: Symbol | None, with_beliefs: bool = False) -> Deliberation:
    """Steps 2 to 5 on a Control grounded for this percept alone (the reference for multi-shot)."""
    facts = [f"{atom}." for atom in percept]
    if running is not None:
        facts.append(f"running({running}).")
    facts.append("_report_inadmissible.")
    control, _ = ground(agent, facts="\n".join(facts), arguments=solving_arguments(agent))
    result, _ = solve(control, BeliefReader(control) if with_beliefs else None)
    if result is None:
        raise NoStableModel("the belief base has no stable model for this percept")
    return read_model(*result)
