"""One robot: its deliberative layer (a grounded Deliberator) and its executive layer (the
team's sensorial view and a planner manager), with the cycle of section 4.4 every frame.

Per frame: the sensorial sub-layer builds the percept (step 1); the deliberation selects a plan
(steps 2 to 5); a newly selected plan is started in the planner manager (step 6); the running
plan is stepped into one basic action. When the running plan succeeds or fails it stops being
the running plan, so the next cycle sees none.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import clingo
import numpy as np

from soccersim.actions import STOP, BasicAction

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
from ..faults import StallPropagator
from .plans import Context, Plan, Status, UnknownPlan, start_plan
from .sensorial import TeamView


@dataclass
class AgentCounters:
    cycles: int = 0
    inadmissible: int = 0  # percepts the constraints refused: the running plan was kept
    unknown_plans: int = 0  # selected plans the planner manager does not implement
    overruns: int = 0  # solves past the time budget: the running plan was kept
    stalls: int = 0  # solves slowed down on purpose (fault injection)
    plans_started: int = 0
    succeeded: int = 0
    failed: int = 0
    latencies_ms: list[float] = field(default_factory=list)  # deliberation, per cycle
    solve_latencies_ms: list[float] = field(default_factory=list)  # the cycles that solved


class CommandPacer:
    """Hands a robot's actions to the command server no faster than the link carries them:
    a changed action as soon as the link is free again, the same action again only to keep the
    robot's watchdog quiet. (Offering every frame would only fill the link's waiting slot.)"""

    def __init__(self, rate: float, keepalive: float) -> None:
        self.interval = 1.0 / rate
        self.keepalive = keepalive
        self.last: BasicAction | None = None
        self.sent_at = -1e9

    def offer(self, action: BasicAction, now: float) -> bool:
        since = now - self.sent_at
        if since < self.interval - 1e-9:
            return False
        if action == self.last and since < self.keepalive:
            return False
        self.last, self.sent_at = action, now
        return True

    def reset(self, now: float) -> None:
        """At a restart the command server has stopped the robot: a stop need not be sent,
        and a new action may go at once."""
        self.last, self.sent_at = STOP, now - self.interval


@dataclass
class Step:
    """What one frame did for one robot (a line of the trace)."""

    percept: tuple[clingo.Symbol, ...]
    cycle: Cycle | None  # None when the percept was refused
    status: str  # the running plan's status after its step, or "none"
    action: BasicAction
    problem: str = ""
    commanded: bool = False  # the action went to the command server this frame
    was_running: clingo.Symbol | None = None  # the running plan the cycle started from


class RobotAgent:
    def __init__(self, team: str, number: int, agent: CompiledAgent, view: TeamView,
                 reuse_unchanged: bool = True, pacer: CommandPacer | None = None,
                 budget: float | None = None, watchdog: SolveWatchdog | None = None,
                 stall: tuple[float, np.random.Generator] | None = None) -> None:
        """``budget``: seconds a solve may take (with the watchdog that interrupts it);
        ``stall``: a fault, the share of cycles whose solve sleeps past the budget."""
        self.team, self.number = team, number
        self.agent = agent
        self.deliberator = Deliberator(agent, budget=budget, watchdog=watchdog)
        #: the stall fault: its share of cycles, its random draws, the propagator that sleeps
        self._stall: tuple[float, np.random.Generator, StallPropagator] | None = None
        if stall is not None:
            self.inject_stall(*stall)
        self.view = view
        self.context = Context(view, number)
        self.deliberator.reuse_unchanged = reuse_unchanged
        self.plan: Plan | None = None
        self.pacer = pacer or CommandPacer(rate=10.0, keepalive=0.25)
        self.counters = AgentCounters()

    def inject_stall(self, share: float, rng: np.random.Generator) -> None:
        """From now on, the solves of ``share`` of the cycles (drawn with ``rng``) sleep past
        the time budget: the stall fault."""
        propagator = StallPropagator()
        self.deliberator.control.register_propagator(propagator)
        self._stall = (share, rng, propagator)

    @property
    def name(self) -> str:
        return f"{self.team}/{self.number}"

    def step(self, ours: int, theirs: int) -> Step:
        """One deliberative cycle and one plan step; returns the basic action to send."""
        percept = self.view.percept(self.number, ours, theirs)
        counters = self.counters
        counters.cycles += 1
        problem = ""
        cycle: Cycle | None = None
        if self._stall is not None:
            share, rng, propagator = self._stall
            if rng.random() < share:  # drawn every cycle, so the schedule follows the seed
                propagator.pending = 1.5 * (self.deliberator.budget or 0.01)
        solved_before = self.deliberator.solved
        start = time.perf_counter()
        was_running = self.deliberator.running
        try:
            cycle = self.deliberator.cycle(percept)
        except Overrun as exc:
            counters.overruns += 1
            # the measured time stays out of the trace: a seed gives the same trace
            problem = f"overrun: over the budget of {exc.budget * 1000:.1f} ms"
        except Inadmissible as exc:
            counters.inadmissible += 1
            problem = f"inadmissible percept: {exc}"
        except (UnknownAtoms, NoStableModel) as exc:
            counters.inadmissible += 1
            problem = f"bad percept: {exc}"
        elapsed_ms = (time.perf_counter() - start) * 1000.0
        counters.latencies_ms.append(elapsed_ms)
        if self.deliberator.solved > solved_before:
            counters.solve_latencies_ms.append(elapsed_ms)
        if self._stall is not None:
            propagator = self._stall[2]
            counters.stalls = propagator.stalled
            propagator.pending = 0.0  # a reused cycle did not solve: no stall
        if cycle is not None and cycle.sent and cycle.running is not None:
            try:
                self.plan = start_plan(cycle.running, self.context)
                counters.plans_started += 1
            except UnknownPlan as exc:
                counters.unknown_plans += 1
                problem = str(exc)
                self.plan = None
                self.deliberator.running = None
        action, status = STOP, "none"
        if self.plan is not None:
            action, plan_status = self.plan.step()
            status = plan_status.value
            if plan_status != Status.RUNNING:
                if plan_status == Status.SUCCEEDED:
                    counters.succeeded += 1
                else:
                    counters.failed += 1
                self.plan = None
                self.deliberator.running = None  # ended: no longer the running plan
        commanded = self.pacer.offer(action, self.view.now)
        return Step(tuple(percept), cycle, status, action, problem, commanded, was_running)

    def restart(self, now: float) -> None:
        """At a kick-off: plans are forgotten, as the robots were put back in place."""
        self.plan = None
        self.deliberator.running = None
        self.pacer.reset(now)
