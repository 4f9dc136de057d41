"""One robot: its deliberative layer (a grounded Deliberator) and its executive layer (the
team's sensorial view and a planner manager), with the cycle of section 4.4 every frame.

``RobotAgent.step`` reads as the cycle: *sense* (the sensorial sub-layer builds the percept,
step 1), *deliberate* (the Deliberator runs steps 2 to 5 with the running plan the planner
manager holds), *act* (step 6: the planner manager starts a newly selected plan, then steps the
running plan into one basic action, which the command pacer hands to the command server).
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Protocol

import clingo

from soccersim.actions import Command

from ..compiler import CompiledAgent
from ..engine import (
    Cycle,
    Deliberator,
    Inadmissible,
    NoStableModel,
    Overrun,
    SolveWatchdog,
    UnknownAtoms,
)
from ..engine.budget import Budget
from .pacing import CommandPacer
from .planner import PlannerManager
from .plans import Context, PlanFactory
from .sensorial import TeamView


@dataclass
class AgentCounters:
    cycles: int = 0
    inadmissible: int = 0  # percepts the constraints refused: the running plan was kept
    overruns: int = 0  # solves past the time budget: the running plan was kept
    latencies_ms: list[float] = field(default_factory=list)  # deliberation, per cycle
    solve_latencies_ms: list[float] = field(default_factory=list)  # the cycles that solved


@dataclass(frozen=True)
class Step:
    """What one frame did for one robot (a line of the trace)."""

    percept: tuple[clingo.Symbol, ...]
    cycle: Cycle | None  # None when the percept was refused or the solve overran
    status: str  # the running plan's status after its step, or "none"
    action: Command
    problem: str = ""
    commanded: bool = False  # the action went to the command server this frame
    was_running: clingo.Symbol | None = None  # the running plan the cycle started from
    running: clingo.Symbol | None = None  # the running plan after the frame
    latency_ms: float = 0.0  # the deliberation's wall-clock time
    cycle_number: int = 0  # the agent's cycles so far, this one included


@dataclass(frozen=True)
class Deliberated:
    """What the deliberative layer made of one percept."""

    cycle: Cycle | None
    problem: str
    latency_ms: float
    overrun: bool = False


class CycleHook(Protocol):
    """Something that watches (or perturbs) an agent's deliberation: fault injection."""

    def before_deliberation(self, agent: RobotAgent) -> None: ...

    def after_deliberation(self, agent: RobotAgent, deliberated: Deliberated) -> None: ...


class RobotAgent:
    """One robot's mind and executive layer."""

    def __init__(self, team: str, number: int, agent: CompiledAgent, view: TeamView, *,
                 pacer: CommandPacer, reuse_models: bool = True,
                 budget: Budget | None = None, watchdog: SolveWatchdog | None = None,
                 hooks: Sequence[CycleHook] = (), beliefs: bool = False,
                 plans: Mapping[tuple[str, int], PlanFactory] | None = None) -> None:
        """``budget``: what one cycle may cost (the watchdog interrupts a solve past a
        wall-clock one); ``beliefs``: read each cycle's actual beliefs (for a recording);
        ``plans``: the league's plan library (None: the paper league's)."""
        self.team, self.number = team, number
        self.agent = agent
        self.deliberator = Deliberator(agent, budget=budget, watchdog=watchdog,
                                       reuse_models=reuse_models, beliefs=beliefs)
        self.view = view
        self.planner = PlannerManager(Context(view, number, plans))
        self.pacer = pacer
        self.hooks = list(hooks)
        self.counters = AgentCounters()

    @property
    def name(self) -> str:
        return f"{self.team}/{self.number}"

    # -- the cycle
    def step(self, ours: int, theirs: int) -> Step:
        """One deliberative cycle and one plan step: sense, deliberate, act."""
        percept = self.sense(ours, theirs)
        was_running = self.planner.running
        deliberated = self.deliberate(percept, was_running)
        return self.act(percept, was_running, deliberated)

    def sense(self, ours: int, theirs: int) -> tuple[clingo.Symbol, ...]:
        """Step 1's input: the percept the sensorial sub-layer builds for this robot."""
        return tuple(self.view.percept(self.number, ours, theirs))

    def deliberate(self, percept: tuple[clingo.Symbol, ...],
                   running: clingo.Symbol | None) -> Deliberated:
        """Steps 1 to 5 on the Deliberator; a refused percept or an overrun is a problem of
        this cycle (the running plan is kept), not an error."""
        counters = self.counters
        counters.cycles += 1
        for hook in self.hooks:
            hook.before_deliberation(self)
        cycle: Cycle | None = None
        problem = ""
        overrun = False
        start = time.perf_counter()  # a statistic only: nothing in the cycle depends on it
        try:
            cycle = self.deliberator.cycle(percept, running)
        except Overrun as exc:
            counters.overruns += 1
            overrun = True
            # what was measured stays out of the trace: a seed gives the same trace
            problem = f"overrun: over the budget of {exc.budget}"
        except Inadmissible as exc:
            counters.inadmissible += 1
            problem = f"inadmissible percept: {exc}"
        except (UnknownAtoms, NoStableModel) as exc:
            counters.inadmissible += 1
            problem = f"bad percept: {exc}"
        latency_ms = (time.perf_counter() - start) * 1000.0
        counters.latencies_ms.append(latency_ms)
        if cycle is not None and cycle.solved:
            counters.solve_latencies_ms.append(latency_ms)
        deliberated = Deliberated(cycle, problem, latency_ms, overrun)
        for hook in self.hooks:
            hook.after_deliberation(self, deliberated)
        return deliberated

    def act(self, percept: tuple[clingo.Symbol, ...], was_running: clingo.Symbol | None,
            deliberated: Deliberated) -> Step:
        """Step 6 and the plan step: a newly selected plan is started, the running plan gives
        one basic action, and the pacer decides whether it goes to the command server now."""
        cycle, problem = deliberated.cycle, deliberated.problem
        if cycle is not None:
            problem = self.planner.adopt(cycle) or problem
        action, status = self.planner.step()
        commanded = self.pacer.offer(action, self.view.now)
        return Step(percept, cycle, status, action, problem, commanded, was_running,
                    self.planner.running, deliberated.latency_ms, self.counters.cycles)

    def restart(self, now: float) -> None:
        """At a kick-off: plans are forgotten, as the robots were put back in place."""
        self.planner.restart()
        self.pacer.reset(now)
