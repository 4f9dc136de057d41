"""What a deliberation cycle computes (section 4 of the paper), as plain values."""

from __future__ import annotations

from dataclasses import dataclass

import clingo

Symbol = clingo.Symbol


@dataclass(frozen=True)
class Justified:
    """A justified desire [desire, importance] (Def. 4)."""

    desire: Symbol
    importance: int


@dataclass(frozen=True)
class Applicable:
    """An applicable intention (plan, importance) and the rule it comes from (Def. 6)."""

    plan: Symbol
    importance: int
    rule: int


@dataclass(frozen=True)
class Reaction:
    """An applicable reactive rule and its plan."""

    plan: Symbol
    rule: int


@dataclass(frozen=True)
class Selected:
    """The selected plan: from a reactive rule (importance None) or an intention rule."""

    plan: Symbol
    importance: int | None
    rule: int

    @property
    def kind(self) -> str:
        return "reaction" if self.importance is None else "intention"


@dataclass(frozen=True)
class Violation:
    """A violated admissible-perception constraint and the bindings of its variables."""

    constraint: int
    bindings: tuple[Symbol, ...]


@dataclass(frozen=True)
class Deliberation:
    """What steps 2 to 5 of one cycle computed from a percept and a running plan."""

    justified: tuple[Justified, ...]
    applicable: tuple[Applicable, ...]
    reactions: tuple[Reaction, ...]
    selected: Selected | None
    violations: tuple[Violation, ...] = ()
    #: the actual beliefs (Def. 2), sorted; only when asked for (they cost time to read)
    beliefs: tuple[Symbol, ...] | None = None

    @property
    def reaction(self) -> Reaction | None:
        """The reactive rule that fired, if the selection came from one."""
        if self.selected is None or self.selected.importance is not None:
            return None
        return Reaction(self.selected.plan, self.selected.rule)

    def same_steps(self, other: Deliberation) -> bool:
        """Whether ``other`` holds the very objects of this one's steps 2 to 5 (its beliefs
        aside): what a memo of their printing may be keyed on. An engine's models that differ
        only in their beliefs share them (the ModelReader reads each model's shown atoms
        once)."""
        return self is other or (
            self.selected is other.selected and self.justified is other.justified
            and self.applicable is other.applicable and self.reactions is other.reactions
            and self.violations is other.violations)


@dataclass(frozen=True)
class Cycle:
    """One whole deliberative cycle: the deliberation, and what step 6 makes of its plan."""

    number: int
    deliberation: Deliberation
    running: Symbol | None  # the running plan after the cycle
    sent: bool  # the selected plan goes to the executive layer (it is not the running one)
    solved: bool = True  # False when the stable model of a cycle solved lately was reused


@dataclass(frozen=True)
class EngineStats:
    """How many cycles a Deliberator ran, solved, and answered from a model solved lately."""

    cycles: int
    solved: int
    reused: int
