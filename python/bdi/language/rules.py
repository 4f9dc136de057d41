"""The rule records: an agent's statements sorted by the roles of the paper (section 4).

Each record keeps the statement's AST node, so that every tool (the compiler, the checker,
the Prolog translation, ``bdi explain``) works on clingo's own reading of the user's text and
reports at the user's file, line and column.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

from clingo import ast

from ..errors import BdiError, Diagnostic, Location, Severity
from .syntax import Signature, term_name


@dataclass(frozen=True)
class SensedDeclaration:
    """``#external p(X) : cond.``: p is sensed (phi); its atoms are false unless perceived."""

    node: ast.AST
    signatures: tuple[Signature, ...]
    location: Location


@dataclass(frozen=True)
class BeliefRule:
    """A strict fact (pi, an empty body) or an inference rule (delta) of the belief base."""

    node: ast.AST
    heads: tuple[Signature, ...]
    location: Location

    @property
    def strict(self) -> bool:
        return len(self.node.body) == 0


@dataclass(frozen=True)
class Constraint:
    """``:- body.``: percepts under which body holds are not admissible."""

    index: int  # 1-based, in rule order
    node: ast.AST
    location: Location


@dataclass(frozen=True)
class DesireRule:
    """``desire(D, Imp) :- Just.`` -- Def. 3."""

    index: int  # 1-based among desire rules, in rule order
    node: ast.AST
    desire: ast.AST  # the term D
    importance: int
    location: Location


@dataclass(frozen=True)
class IntentionRule:
    """``intention(K, Plan) :- Guard.`` (Def. 5); ``reaction(Plan) :- Guard.`` when goal is None."""

    index: int  # 1-based among intention and reactive rules, in rule order
    node: ast.AST
    goal: ast.AST | None  # the desire K; None for a reactive rule
    plan: ast.AST
    running: ast.AST | None  # the term C of the running-plan precondition running(C)
    location: Location

    @property
    def reactive(self) -> bool:
        return self.goal is None

    @property
    def kind(self) -> str:
        return "reaction" if self.reactive else "intention"

    @cached_property  # read every cycle a match counts what was intended
    def desire_name(self) -> str:
        """The name of the desire the rule achieves (``mark`` for ``mark(X)``), or
        ``reaction`` for a reactive rule."""
        return "reaction" if self.goal is None else term_name(self.goal)


@dataclass
class AgentProgram:
    """An agent's rule base, classified by the roles of the paper, in rule order."""

    files: tuple[str, ...]
    sensed: list[SensedDeclaration] = field(default_factory=list)
    beliefs: list[BeliefRule] = field(default_factory=list)
    constraints: list[Constraint] = field(default_factory=list)
    desires: list[DesireRule] = field(default_factory=list)
    intentions: list[IntentionRule] = field(default_factory=list)
    directives: list[ast.AST] = field(default_factory=list)  # #const, #defined, #script
    diagnostics: list[Diagnostic] = field(default_factory=list)
    #: every file read: the given ones and what they include, in the order they were read
    sources: tuple[str, ...] = ()

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.severity == Severity.ERROR]

    @property
    def sensed_signatures(self) -> set[Signature]:
        return {sig for decl in self.sensed for sig in decl.signatures}

    @property
    def belief_signatures(self) -> set[Signature]:
        """Every predicate the belief base defines or senses."""
        return {h for rule in self.beliefs for h in rule.heads} | self.sensed_signatures

    def rule(self, index: int) -> IntentionRule:
        return self.intentions[index - 1]

    def raise_errors(self) -> None:
        if self.errors:
            raise BdiError(self.errors)
