"""Compiling an agent to one ASP program: the agent's rules rewritten, plus the engine encoding.

The rewrite (specs/semantics.md, "Compilation") keeps every AST node of the user's rules, so
clingo's messages (unsafe variables, undefined atoms) point at the user's file, line and column:

    desire(D, Imp) :- Just.        =>  _desire_rule(I, D, Imp) :- Just.
    intention(K, P) :- Guard.      =>  _intention_rule(R, K, P) :- Guard [, _desire(K)].
    reaction(P) :- Guard.          =>  _reaction_rule(R, P) :- Guard.
    :- Body.                       =>  _inadmissible(C, (X1,...,Xn)) :- Body.

``_desire(K)`` is added when K has variables: they are then bound by the justified desires, as
in ``intention(mark(X), goto(X)) :- ...``. Facts, inference rules and ``#external``
declarations pass through unchanged. The encoding files under ``asp/engine`` do the rest.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path

import clingo
from clingo import ast

from . import paths
from .language import AgentProgram, global_variables, location_of, read_agent, variables_in


class Selection(StrEnum):
    """How step 5 of the cycle is encoded (both documented in specs/semantics.md)."""

    AGGREGATE = "aggregate"  # one model, no search (the default: measured faster)
    OPTIMIZE = "optimize"  # #maximize/#minimize over the choice of one candidate


DEFAULT_SELECTION = Selection.AGGREGATE


def _function(loc: ast.Location, name: str, args: Sequence[ast.AST]) -> ast.AST:
    return ast.Function(loc, name, list(args), 0)


def _number(loc: ast.Location, n: int) -> ast.AST:
    return ast.SymbolicTerm(loc, clingo.Number(n))


def _atom(loc: ast.Location, name: str, args: Sequence[ast.AST]) -> ast.AST:
    return ast.Literal(loc, ast.Sign.NoSign, ast.SymbolicAtom(_function(loc, name, args)))


def _rule(loc: ast.Location, name: str, args: Sequence[ast.AST], body: Sequence[ast.AST],
          ) -> ast.AST:
    return ast.Rule(loc, _atom(loc, name, args), list(body))


def rewrite(program: AgentProgram) -> list[ast.AST]:
    """The agent's statements in the encoding's input predicates (interface.lp), in rule order."""
    out: list[ast.AST] = []
    out.extend(program.directives)
    out.extend(decl.node for decl in program.sensed)
    out.extend(rule.node for rule in program.beliefs)
    for c in program.constraints:
        loc = c.node.location
        bindings = [ast.Variable(loc, name) for name in global_variables(c.node.body)]
        head = [_number(loc, c.index), _function(loc, "", bindings)]
        out.append(_rule(loc, "_inadmissible", head, c.node.body))
    for d in program.desires:
        loc = d.node.location
        out.append(_rule(loc, "_desire_rule", [_number(loc, d.index), d.desire,
                                               _number(loc, d.importance)], d.node.body))
    for r in program.intentions:
        loc = r.node.location
        if r.goal is None:
            out.append(_rule(loc, "_reaction_rule", [_number(loc, r.index), r.plan], r.node.body))
            continue
        body = list(r.node.body)
        if variables_in(r.goal):
            body.append(_atom(loc, "_desire", [r.goal]))
        out.append(_rule(loc, "_intention_rule", [_number(loc, r.index), r.goal, r.plan], body))
    return out


_INCLUDE_LINE = re.compile(r'^#include "([^"]+)"\.(.*)$')


def _inline(path: Path) -> list[str]:
    """An encoding file's text with its own #include lines replaced by the included files."""
    lines: list[str] = []
    for line in path.read_text().splitlines():
        match = _INCLUDE_LINE.match(line.strip())
        if match:
            lines.append(f"% ---- {match.group(1)} {match.group(2).strip()}".rstrip())
            lines.extend(_inline(path.parent / match.group(1)))
        else:
            lines.append(line)
    return lines


@dataclass
class CompiledAgent:
    """An agent ready to ground: its classified program, the rewrite, and the selection policy."""

    program: AgentProgram
    statements: list[ast.AST]
    selection: Selection = DEFAULT_SELECTION

    @property
    def encoding_files(self) -> list[Path]:
        return [paths.ENGINE_ENTRY, paths.selection_file(self.selection.value),
                paths.ENGINE_OUTPUT]

    def load(self, control: clingo.Control) -> None:
        """Add the rewritten agent and the encoding to a Control (not yet grounded)."""
        with ast.ProgramBuilder(control) as builder:
            for stmt in self.statements:
                builder.add(stmt)
        for path in self.encoding_files:
            control.load(str(path))

    def rule_table(self) -> list[str]:
        lines = []
        for d in self.program.desires:
            lines.append(f"%   desire rule {d.index}: {d.location}")
        for r in self.program.intentions:
            lines.append(f"%   {r.kind} rule {r.index} (RuleIndex {r.index}): {r.location}")
        for c in self.program.constraints:
            lines.append(f"%   constraint {c.index}: {c.location}")
        return lines

    def to_text(self) -> str:
        """The whole program as plain ASP, for the stock clingo application."""
        files = " ".join(self.program.files)
        parts = [
            f"% Compiled by `bdi compile` from: {files}",
            f"% Selection policy: {self.selection.value}.",
            "% Run: python -m clingo THIS.lp PERCEPT.lp   (add `running(Plan).` to set the "
            "running plan)",
            "% Rules:",
            *self.rule_table(),
            "",
            "% ==== the agent, rewritten (python/bdi/compiler.py) ====",
            "#program base.",
        ]
        for stmt in self.statements:
            parts.append(f"% {location_of(stmt)}")
            parts.append(str(stmt))
        for path in self.encoding_files:
            parts.append("")
            parts.append(f"% ==== {path.relative_to(paths.ROOT)} ====")
            parts.extend(_inline(path))
        return "\n".join(parts) + "\n"


def compile_program(program: AgentProgram, selection: Selection = DEFAULT_SELECTION,
                    ) -> CompiledAgent:
    """Refuse a program with errors; otherwise rewrite it."""
    program.raise_errors()
    return CompiledAgent(program, rewrite(program), selection)


def compile_agent(files: Sequence[str], selection: Selection = DEFAULT_SELECTION,
                  allow_scripts: bool = False) -> CompiledAgent:
    """Read, check and compile an agent's files. Raises BdiError on bad input."""
    return compile_program(read_agent(files, allow_scripts=allow_scripts), selection)
