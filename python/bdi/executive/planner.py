"""The planner manager sub-layer (section 3.2): it owns the running plan.

Step 6 of the cycle hands it the plan the deliberation selected; it starts the schematic plan
when that is a new one, steps the running plan into one basic action every frame, and forgets
it when it succeeds or fails (the next cycle then sees no running plan, and running-plan
preconditions read that). It is the only place the running plan is set.
"""

from __future__ import annotations

from dataclasses import dataclass

import clingo

from soccersim.actions import STOP, Command

from ..engine import Cycle
from .plans import Context, NoSchematicPlan, Plan, Status, start_plan


@dataclass
class PlanCounters:
    plans_started: int = 0
    unknown_plans: int = 0  # selected plans the planner manager does not implement
    succeeded: int = 0
    failed: int = 0


class PlannerManager:
    """Runs one robot's schematic plans; ``running`` is the running plan of the cycle."""

    def __init__(self, context: Context) -> None:
        self._context = context
        self._plan: Plan | None = None
        self.counters = PlanCounters()

    @property
    def running(self) -> clingo.Symbol | None:
        """The running plan (what the next deliberation cycle is told), or None."""
        return None if self._plan is None else self._plan.term

    def adopt(self, cycle: Cycle) -> str:
        """Step 6: start the plan a cycle sent (a new selection); returns a problem, or ''."""
        if not cycle.sent or cycle.running is None:
            return ""
        try:
            self._plan = start_plan(cycle.running, self._context)
        except NoSchematicPlan as exc:
            self.counters.unknown_plans += 1
            self._plan = None
            return str(exc)
        self.counters.plans_started += 1
        return ""

    def step(self) -> tuple[Command, str]:
        """One step of the running plan: its basic action and its status afterwards ("none"
        when no plan runs). A plan that succeeded or failed is no longer the running plan."""
        if self._plan is None:
            return STOP, "none"
        action, status = self._plan.step()
        if status != Status.RUNNING:
            if status == Status.SUCCEEDED:
                self.counters.succeeded += 1
            else:
                self.counters.failed += 1
            self._plan = None
        return action, status.value

    def restart(self) -> None:
        """At a restart the robots were put back in place: plans are forgotten."""
        self._plan = None
