"""The space of admissible percepts of an agent, explored with clingo.

Every sensed atom declared by ``#external a : cond.`` becomes a choice ``{ a : cond }.`` over
the same domain; the belief base (strict facts and inference rules) and the admissible-perception
constraints are kept as written. The stable models of that program are exactly the admissible
percepts. ``sample`` draws from them with clingo's random decisions (seeded, reproducible);
``enumerate`` lists them all.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import clingo
from clingo import ast

from ..bounded import GroundLimitExceeded, ground_bounded
from ..compiler import DEFAULT_GROUND_LIMIT
from ..engine.ground import runaway
from ..errors import BdiError, error
from ..language import AgentProgram


def choice_over(decl: ast.AST) -> ast.AST:
    """``#external a : cond.``  ->  ``{ a : cond }.``"""
    loc = decl.location
    element = ast.ConditionalLiteral(loc, ast.Literal(loc, ast.Sign.NoSign, decl.atom),
                                     list(decl.body))
    return ast.Rule(loc, ast.Aggregate(loc, None, [element], None), [])


@dataclass
class PerceptSpace:
    """Admissible percepts of one agent: sampled at random or enumerated exhaustively. With
    ``admissible=False``, any set of sensed atoms in their domains (the constraints left out:
    some of them are not admissible)."""

    program: AgentProgram
    seed: int = 0
    admissible: bool = True
    ground_limit: int | None = DEFAULT_GROUND_LIMIT

    def __post_init__(self) -> None:
        # every decision random, its sign too, and no phase saving: with it (clasp turns it
        # on for bigger programs) each solve starts from the last model's signs, and a
        # 1,000-rule agent gave the same percept at every draw
        args = ["--rand-freq=1", "--sign-def=rnd", "--save-progress=0", f"--seed={self.seed}"]
        self.control = clingo.Control(args, logger=lambda code, msg: None)
        with ast.ProgramBuilder(self.control) as builder:
            for stmt in self.program.directives:
                builder.add(stmt)
            for decl in self.program.sensed:
                builder.add(choice_over(decl.node))
            for rule in self.program.beliefs:
                builder.add(rule.node)
            if self.admissible:
                for c in self.program.constraints:
                    builder.add(c.node)
        names = sorted(self.program.sensed_signatures)
        show = " ".join(f"#show {n}/{a}." for n, a in names)
        self.control.add("base", [], "#show.\n" + show)
        try:
            ground_bounded(self.control, self.ground_limit)
        except GroundLimitExceeded:
            assert self.ground_limit is not None
            raise runaway(self.program, self.ground_limit) from None
        except RuntimeError:
            raise BdiError([error("ground", "cannot ground the percept space")]) from None
        self._draws = 0

    def sample(self) -> list[clingo.Symbol] | None:
        """One random admissible percept (None if no percept is admissible)."""
        self._draws += 1
        config: Any = self.control.configuration
        config.solver.seed = str((self.seed * 1_000_003 + self._draws) % 2**31)
        config.solve.models = "1"
        with self.control.solve(yield_=True) as handle:
            for model in handle:
                return sorted(model.symbols(shown=True))
        return None

    def enumerate(self, limit: int | None = None) -> Iterator[list[clingo.Symbol]]:
        """Every admissible percept, each once (stops after ``limit`` if given)."""
        config: Any = self.control.configuration
        config.solve.models = "0"
        count = 0
        with self.control.solve(yield_=True) as handle:
            for model in handle:
                yield sorted(model.symbols(shown=True))
                count += 1
                if limit is not None and count >= limit:
                    return

    def count(self, cap: int) -> int:
        """The number of admissible percepts, or ``cap + 1`` when there are more than cap."""
        config: Any = self.control.configuration
        config.solve.models = str(cap + 1)
        found = 0

        def on_model(_: clingo.Model) -> None:
            nonlocal found
            found += 1

        self.control.solve(on_model=on_model)
        return found
