"""Compiling an agent to one ASP program: the agent's rules rewritten, plus the engine encoding.

The rewrite (specs/semantics.md, "Compilation") keeps every AST node of the user's rules, so
clingo's messages (unsafe variables, undefined atoms) point at the user's file, line and column:

    desire(D, Imp) :- Just.        =>  _desire_rule(I, D, Imp) :- Just.
    intention(K, P) :- Guard.      =>  _intention_rule(R, K, P) :- Guard [, _desire(K)].
    reaction(P) :- Guard.          =>  _reaction_rule(R, P) :- Guard.
    :- Body.                       =>  _inadmissible(C, (X1,...,Xn)) :- Body.

``_desire(K)`` is added when K has variables: they are then bound by the justified desires, as
in ``intention(mark(X), goto(X)) :- ...``. Facts, inference rules and ``#external``
declarations pass through unchanged. A rule's local variables are then projected into rules of
their own (projection.py: the same stable models, a smaller ground program). The encoding
(``asp/engine/bdi.lp`` and the files it includes) does the rest; this module is the only place
that loads it, for the engine, the checker and ``bdi explain`` alike.

Under the aggregate selection the program also holds the candidates of step 5, numbered in
selection order (``_candidate/4``, interface.lp): the compiler grounds the program once without
them and numbers the instances of ``_candidate_key/4`` it finds (CompiledAgent.candidates).
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from enum import StrEnum
from functools import cached_property
from pathlib import Path

import clingo
from clingo import ast

from . import __version__, paths
from .bounded import GroundLimitExceeded, ground_bounded
from .language import AgentProgram, read_agent
from .language.sources import includes_of
from .language.syntax import global_variables, location_of, variables_in
from .projection import project_all


class Selection(StrEnum):
    """How step 5 of the cycle is encoded (both documented in specs/semantics.md)."""

    AGGREGATE = "aggregate"  # one model, no search (the default: measured faster)
    OPTIMIZE = "optimize"  # #maximize/#minimize over the choice of one candidate


DEFAULT_SELECTION = Selection.AGGREGATE

#: The most ground rules grounding an agent may produce (engine/ground.py). Every shipped agent
#: needs about 2,000, a synthetic agent of 1,000 rules about 60,000 (`make bench`);
#: `--ground-limit` changes it.
DEFAULT_GROUND_LIMIT = 200_000


#: the program part of select-aggregate.lp that orders the candidates of step 5, grounded only
#: to find them
SELECTION_ORDER = "selection_order"


def _function(loc: ast.Location, name: str, args: Sequence[ast.AST]) -> ast.AST:
    return ast.Function(loc, name, list(args), 0)


def _number(loc: ast.Location, n: int) -> ast.AST:
    return ast.SymbolicTerm(loc, clingo.Number(n))


def _atom(loc: ast.Location, name: str, args: Sequence[ast.AST]) -> ast.AST:
    return ast.Literal(loc, ast.Sign.NoSign, ast.SymbolicAtom(_function(loc, name, args)))


def _rule(loc: ast.Location, name: str, args: Sequence[ast.AST], body: Sequence[ast.AST],
          ) -> ast.AST:
    return ast.Rule(loc, _atom(loc, name, args), list(body))


def rewrite(program: AgentProgram, project: bool = True) -> list[ast.AST]:
    """The agent's statements in the encoding's input predicates (interface.lp), in rule order,
    each rule's local variables projected into rules of their own (projection.py) unless
    ``project`` is False."""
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
    return project_all(out) if project else out


def selection_override(selection: Selection) -> str:
    """The statement that sets step 5's policy (the constant ``_selection`` of bdi.lp), or
    nothing for the default."""
    if selection == DEFAULT_SELECTION:
        return ""
    return f"#const _selection = {selection.value}. [override]"


def load_encoding(control: clingo.Control, selection: Selection = DEFAULT_SELECTION,
                  extra_files: Iterable[Path] = ()) -> None:
    """Add the encoding, with the given selection policy, to a Control (not yet grounded);
    ``extra_files`` are loaded after it (the checker's properties)."""
    control.load(str(paths.ENGINE_ENTRY))
    override = selection_override(selection)
    if override:
        control.add("base", [], override)
    for path in extra_files:
        control.load(str(path))


def engine_fingerprint() -> dict[str, str]:
    """What decides how an agent is deliberated besides its own files: this package's version,
    clingo's, and the content of the encoding (every file bdi.lp includes)."""
    digest = hashlib.sha256()
    for path in sorted(paths.ENGINE_ENTRY.parent.glob("*.lp")):
        digest.update(path.name.encode() + b"\0" + path.read_bytes())
    return {"bdi": __version__, "clingo": clingo.__version__, "encoding": digest.hexdigest()}


def _inline(path: Path) -> list[str]:
    """An encoding file's text with its own #include lines replaced by the included files."""
    text = path.read_text(encoding="utf-8")
    includes = {inc.location.line: inc for inc in includes_of(str(path), text)}
    lines: list[str] = []
    for number, line in enumerate(text.splitlines(), 1):
        inc = includes.get(number)
        if inc is None:
            lines.append(line)
            continue
        after = line.split('".', 1)[1].strip() if '".' in line else ""
        lines.append(f"% ---- {inc.target} {after}".rstrip())
        lines.extend(_inline(path.parent / inc.target))
    return lines


@dataclass
class CompiledAgent:
    """An agent ready to ground: its classified program, the rewrite, and the selection policy."""

    program: AgentProgram
    statements: list[ast.AST]
    selection: Selection = DEFAULT_SELECTION
    #: the most ground rules grounding it may produce (None: unbounded)
    ground_limit: int | None = DEFAULT_GROUND_LIMIT

    def load(self, control: clingo.Control, extra: Iterable[ast.AST] = (),
             extra_files: Iterable[Path] = ()) -> None:
        """Add the rewritten agent, its candidates, ``extra`` statements and the encoding to a
        Control (not yet grounded)."""
        self._load(control, extra, extra_files)
        if self.candidates:
            control.add("base", [], self.candidates)

    def _load(self, control: clingo.Control, extra: Iterable[ast.AST] = (),
              extra_files: Iterable[Path] = ()) -> None:
        """``load`` without the candidates (what finding them grounds)."""
        with ast.ProgramBuilder(control) as builder:
            for stmt in self.statements:
                builder.add(stmt)
            for stmt in extra:
                builder.add(stmt)
        load_encoding(control, self.selection, extra_files)

    @cached_property
    def candidates(self) -> str:
        """The facts ``_candidate(N, R, P, Imp).`` of the aggregate selection, one a line:
        every instance of ``_candidate_key/4`` (select-aggregate.lp) that grounding the program
        without them finds, numbered in clingo's order of their keys. Empty under the optimising
        selection, and when that grounding fails: the Control the caller grounds then fails the
        same way and reports where."""
        if self.selection != Selection.AGGREGATE:
            return ""
        control = clingo.Control(logger=lambda code, message: None)
        self._load(control)
        try:
            ground_bounded(control, self.ground_limit, (("base", ()), (SELECTION_ORDER, ())))
        except (GroundLimitExceeded, RuntimeError):
            return ""
        keyed = [atom.symbol.arguments
                 for atom in control.symbolic_atoms.by_signature("_candidate_key", 4)]
        keyed.sort(key=lambda arguments: arguments[0])
        return "".join(f"_candidate({n},{rule},{plan},{importance}).\n"
                       for n, (_, rule, plan, importance) in enumerate(keyed, 1))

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
        override = selection_override(self.selection)
        if override:
            parts.append(override)
        for stmt in self.statements:
            parts.append(f"% {location_of(stmt)}")
            parts.append(str(stmt))
        parts.append("")
        if self.candidates:
            parts.append("% ==== the candidates of step 5 in selection order, found by grounding "
                         "this program once without them ====")
            parts.append(self.candidates)
        parts.append(f"% ==== {paths.ENGINE_ENTRY.relative_to(paths.ROOT)} ====")
        parts.extend(_inline(paths.ENGINE_ENTRY))
        return "\n".join(parts) + "\n"


def compile_program(program: AgentProgram, selection: Selection = DEFAULT_SELECTION,
                    ground_limit: int | None = DEFAULT_GROUND_LIMIT) -> CompiledAgent:
    """Refuse a program with errors; otherwise rewrite it."""
    program.raise_errors()
    return CompiledAgent(program, rewrite(program), selection, ground_limit)


def compile_agent(files: Sequence[str], selection: Selection = DEFAULT_SELECTION,
                  allow_scripts: bool = False,
                  ground_limit: int | None = DEFAULT_GROUND_LIMIT) -> CompiledAgent:
    """Read, check and compile an agent's files. Raises BdiError on bad input."""
    return compile_program(read_agent(files, allow_scripts=allow_scripts), selection,
                           ground_limit)
