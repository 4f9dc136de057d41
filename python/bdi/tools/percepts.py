"""Percept files: the sensed atoms of one cycle, written as clingo facts.

A percept file holds ground facts only (``hasBall(b1).``); each atom keeps its location so a
bad percept is reported at its line and column. The running plan is not part of a percept:
``bdi decide`` takes it with ``--running``.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import clingo
from clingo import ast

from ..engine import Inadmissible, PerceptError, UnknownAtoms, UnknownRunningPlan
from ..errors import BdiError, Diagnostic, Location, error
from ..language import AgentProgram, parse_files
from ..language.integers import Evaluator
from ..language.syntax import (
    INTERNAL_PREFIX,
    RESERVED,
    global_variables,
    location_of,
    term_signatures,
    variables_in,
)


@dataclass(frozen=True)
class PerceptFile:
    path: str
    atoms: tuple[tuple[clingo.Symbol, Location], ...]

    @property
    def symbols(self) -> list[clingo.Symbol]:
        return [sym for sym, _ in self.atoms]

    def where(self, atom: clingo.Symbol) -> Location | None:
        for sym, loc in self.atoms:
            if sym == atom:
                return loc
        return None


def read_percept(path: str) -> PerceptFile:
    """Read one percept file; anything but ground facts is bad input."""
    parsed = parse_files([path], allow_empty=True)
    problems: list[Diagnostic] = list(parsed.errors)
    atoms: list[tuple[clingo.Symbol, Location]] = []
    integers = Evaluator({})
    for stmt in parsed.statements:
        integers.check(stmt)
        if stmt.ast_type in (ast.ASTType.Program, ast.ASTType.Comment):
            continue
        where = location_of(stmt)
        is_fact = (
            stmt.ast_type == ast.ASTType.Rule
            and not stmt.body
            and stmt.head.ast_type == ast.ASTType.Literal
            and stmt.head.sign == ast.Sign.NoSign
            and stmt.head.atom.ast_type == ast.ASTType.SymbolicAtom
        )
        if not is_fact:
            problems.append(error("percept", "a percept file holds sensed atoms as facts only",
                                  where))
            continue
        term = stmt.head.atom.symbol
        sigs = term_signatures(term)
        if sigs is None or len(sigs) != 1 or variables_in(term):
            problems.append(error("percept", "a percept is a ground atom, one per fact", where))
            continue
        name = sigs[0][0]
        if name == "running":
            problems.append(error("percept", "the running plan is not sensed: pass it with "
                                  "--running", where))
            continue
        if name in RESERVED or name.startswith(INTERNAL_PREFIX):
            problems.append(error("percept", f"{name} is reserved and cannot be perceived", where))
            continue
        try:
            symbol = clingo.parse_term(str(term))
        except RuntimeError:
            problems.append(error("percept", f"cannot evaluate the atom {term}", where))
            continue
        atoms.append((symbol, where))
    problems += integers.problems
    if problems:
        raise BdiError(problems)
    return PerceptFile(path, tuple(atoms))


def _substitute(node: ast.AST, bindings: dict[str, clingo.Symbol]) -> ast.AST:
    class _Bind(ast.Transformer):
        def visit_Variable(self, var: ast.AST) -> ast.AST:
            if var.name in bindings:
                return ast.SymbolicTerm(var.location, bindings[var.name])
            return var

    return _Bind()(node)


def outside_domain(atom: clingo.Symbol, domain: Iterable[clingo.Symbol]) -> str:
    """Why an atom of a declared sensed predicate is not in its domain: the first argument
    whose value no atom of the domain has there, and the values it may take."""
    same = [d for d in domain if d.name == atom.name and len(d.arguments) == len(atom.arguments)]
    for i, value in enumerate(atom.arguments):
        allowed = sorted({d.arguments[i] for d in same})
        if value not in allowed:
            shown = ", ".join(map(str, allowed[:12])) + (", ..." if len(allowed) > 12 else "")
            return (f"its argument {i + 1}, {value}, is outside the domain of "
                    f"{atom.name}/{len(atom.arguments)} (there: {shown})")
    return (f"this combination of arguments is outside the domain of "
            f"{atom.name}/{len(atom.arguments)}")


def explain_percept_error(exc: PerceptError, program: AgentProgram,
                          percept: PerceptFile | None,
                          domain: Iterable[clingo.Symbol] = ()) -> BdiError:
    """A BdiError pointing at the percept file's line for a percept the agent cannot take;
    ``domain`` is every sensed atom of the agent (to say which argument is out of it)."""
    where_file = percept.path if percept is not None else "the percept"
    if isinstance(exc, UnknownAtoms):
        declared = ", ".join(f"{n}/{a}" for n, a in sorted(program.sensed_signatures)) or "none"
        domain = list(domain)
        diags = []
        for atom in exc.atoms:
            loc = percept.where(atom) if percept is not None else None
            if (atom.name, len(atom.arguments)) in program.sensed_signatures:
                why = outside_domain(atom, domain)
                text = f"{atom} is not a sensed atom of this agent: {why}"
            else:
                text = (f"{atom} is not a sensed atom of this agent: no #external declaration "
                        f"covers it (sensed predicates: {declared})")
            diags.append(error("percept", text, loc))
        return BdiError(diags)
    if isinstance(exc, UnknownRunningPlan):
        return BdiError.single(
            "running", f"--running {exc.plan}: not a plan this agent's rules can propose")
    if isinstance(exc, Inadmissible):
        diags = []
        reported: set[int] = set()
        for violation in exc.violations:
            if violation.constraint in reported:  # one instance per constraint is enough
                continue
            reported.add(violation.constraint)
            constraint = program.constraints[violation.constraint - 1]
            names = global_variables(constraint.node.body)
            bindings = dict(zip(names, violation.bindings, strict=False))
            shown = ", ".join(f"{n}={v}" for n, v in bindings.items())
            # the first sensed atom of the violated instance, to point at its line
            loc = None
            sensed = program.sensed_signatures
            for lit in constraint.node.body:
                if lit.ast_type != ast.ASTType.Literal or lit.sign != ast.Sign.NoSign:
                    continue
                if lit.atom.ast_type != ast.ASTType.SymbolicAtom:
                    continue
                sigs = term_signatures(lit.atom.symbol) or []
                if not sigs or sigs[0] not in sensed or percept is None:
                    continue
                try:
                    atom = clingo.parse_term(str(_substitute(lit.atom.symbol, bindings)))
                except RuntimeError:
                    continue
                loc = percept.where(atom)
                if loc is not None:
                    break
            text = str(constraint.node).replace("#false ", "")
            diags.append(error(
                "inadmissible",
                f"{where_file} is not an admissible percept: it violates the constraint at "
                f"{constraint.location} `{text}`" + (f" with {shown}" if shown else ""),
                loc,
            ))
        return BdiError(diags)
    return BdiError.single("percept", f"{where_file}: {exc}")


def read_percepts(paths: Sequence[str]) -> list[PerceptFile]:
    return [read_percept(p) for p in paths]
