"""Percepts (and running plans) an agent cannot take: the cycle is not run."""

from __future__ import annotations

import clingo

from .results import Deliberation, Violation


class PerceptError(Exception):
    """A percept the agent cannot take (the cycle is not run)."""


class UnknownAtoms(PerceptError):
    """Atoms outside every sensed domain the agent declares with #external."""

    def __init__(self, atoms: list[clingo.Symbol]) -> None:
        self.atoms = atoms
        super().__init__("not sensed atoms of this agent: " + ", ".join(map(str, atoms)))


class UnknownRunningPlan(PerceptError):
    """A running plan that none of the agent's rules can propose."""

    def __init__(self, plan: clingo.Symbol) -> None:
        self.plan = plan
        super().__init__(f"{plan} is not a plan of this agent")


class Inadmissible(PerceptError):
    """A percept that violates admissible-perception constraints."""

    def __init__(self, violations: tuple[Violation, ...], deliberation: Deliberation) -> None:
        self.violations = violations
        self.deliberation = deliberation
        super().__init__(f"percept violates {len(violations)} admissible-perception constraint(s)")


class NoStableModel(PerceptError):
    """The belief base has no stable model for this percept (only unstratified ones can)."""
