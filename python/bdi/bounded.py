"""Grounding with a bound on the ground program's size.

The bound counts ground rules as clingo produces them (a program observer) and stops the
grounding past the limit, so that a rule whose instances run away ends in an error instead of
exhausting memory. The compiler (the candidates of step 5) and the engine (engine/ground.py,
which locates the rule that ran away) both ground this way.
"""

from __future__ import annotations

from collections.abc import Sequence

import clingo
from clingo.backend import Observer

Symbol = clingo.Symbol


class GroundLimitExceeded(Exception):
    """Grounding produced more ground rules than its limit."""


class RuleCounter(Observer):
    """A clingo program observer that counts ground rules and stops the grounding past
    ``limit`` (raising from the observer aborts ``Control.ground``)."""

    def __init__(self, limit: int) -> None:
        self.limit = limit
        self.rules = 0

    def rule(self, choice: bool, head: Sequence[int], body: Sequence[int]) -> None:
        self.rules += 1
        if self.rules > self.limit:
            raise GroundLimitExceeded

    def weight_rule(self, choice: bool, head: Sequence[int], lower_bound: int,
                    body: Sequence[tuple[int, int]]) -> None:
        self.rule(choice, head, ())


def ground_bounded(control: clingo.Control, limit: int | None,
                   parts: Sequence[tuple[str, Sequence[Symbol]]] = (("base", ()),)) -> None:
    """``control.ground(parts)``, stopped with GroundLimitExceeded past ``limit`` ground rules
    (None: unbounded)."""
    if limit is not None:
        control.register_observer(RuleCounter(limit))
    control.ground(list(parts))
