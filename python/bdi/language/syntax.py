"""The rule language's vocabulary and the AST helpers every tool shares.

Agents are read with clingo's own parser (``clingo.ast``); these helpers look at its nodes:
the signatures of an atom, the atoms of a body with their polarity, and the variables of a
node. Nothing here reads files or reports diagnostics.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import clingo
from clingo import ast

from ..errors import BdiError, Location, display_path

Signature = tuple[str, int]

#: Predicates of the agent language with a fixed meaning (reserved by name, any arity).
DESIRE, INTENTION, REACTION, RUNNING = "desire", "intention", "reaction", "running"
RESERVED = (DESIRE, INTENTION, REACTION, RUNNING)
#: Names the compiled encoding uses; user programs may not start a name with it.
INTERNAL_PREFIX = "_"


def location_of(node: ast.AST) -> Location:
    begin = node.location.begin
    return Location(display_path(begin.filename), begin.line, begin.column)


def term_signatures(term: ast.AST) -> list[Signature] | None:
    """Signatures of an atom's term (several for a pool); None if the term is not an atom."""
    t = term.ast_type
    if t == ast.ASTType.Pool:
        sigs: list[Signature] = []
        for alt in term.arguments:
            sub = term_signatures(alt)
            if sub is None:
                return None
            sigs.extend(sub)
        return sigs
    if t == ast.ASTType.Function and term.name:
        return [(term.name, len(term.arguments))]
    if t == ast.ASTType.SymbolicTerm and term.symbol.type == clingo.SymbolType.Function \
            and term.symbol.name:
        return [(term.symbol.name, len(term.symbol.arguments))]
    return None


def term_name(term: ast.AST) -> str:
    """The name of a desire or plan term (``mark`` for ``mark(X)``); its text otherwise."""
    sigs = term_signatures(term)
    return sigs[0][0] if sigs else str(term)


def is_classical_negation(term: ast.AST) -> bool:
    minus = ast.UnaryOperator.Minus
    if term.ast_type == ast.ASTType.UnaryOperation and term.operator_type == minus:
        return True
    return term.ast_type == ast.ASTType.SymbolicTerm and (
        term.symbol.type == clingo.SymbolType.Function and term.symbol.negative
    )


@dataclass(frozen=True)
class AtomUse:
    """An occurrence of a predicate in a rule body."""

    signature: Signature
    positive: bool  # a plain positive literal
    nested: bool  # inside an aggregate or the condition of a conditional literal
    node: ast.AST  # the SymbolicAtom's term
    location: Location


def body_atoms(body: Sequence[ast.AST]) -> Iterator[AtomUse]:
    """Every atom occurring in a body, with its polarity and whether it is nested."""

    def literal(lit: ast.AST, nested: bool) -> Iterator[AtomUse]:
        atom = lit.atom
        positive = lit.sign == ast.Sign.NoSign and not nested
        if atom.ast_type == ast.ASTType.SymbolicAtom:
            sigs = term_signatures(atom.symbol)
            if sigs is None and is_classical_negation(atom.symbol):
                inner = atom.symbol.argument if hasattr(atom.symbol, "argument") else None
                sigs = [("-" + s[0], s[1]) for s in (term_signatures(inner) or [])] if inner else []
            for sig in sigs or []:
                yield AtomUse(sig, positive, nested, atom.symbol, location_of(lit))
        elif atom.ast_type == ast.ASTType.BodyAggregate:
            for elem in atom.elements:
                for cond in elem.condition:
                    yield from literal(cond, True)
        elif atom.ast_type == ast.ASTType.Aggregate:
            for elem in atom.elements:
                yield from literal(elem.literal, True)
                for cond in elem.condition:
                    yield from literal(cond, True)

    for item in body:
        if item.ast_type == ast.ASTType.Literal:
            yield from literal(item, False)
        elif item.ast_type == ast.ASTType.ConditionalLiteral:
            yield from literal(item.literal, True)
            for cond in item.condition:
                yield from literal(cond, True)


def variables_in(node: ast.AST) -> list[str]:
    """Names of the variables of an AST node, in order of first appearance (no duplicates)."""
    names: list[str] = []

    class _Collect(ast.Transformer):
        def visit_Variable(self, var: ast.AST) -> ast.AST:
            if var.name != "_" and var.name not in names:
                names.append(var.name)
            return var

    _Collect()(node)
    return names


def global_variables(body: Sequence[ast.AST]) -> list[str]:
    """Variables bound at the top level of a body (not local to an aggregate or condition)."""
    names: list[str] = []
    for item in body:
        if item.ast_type != ast.ASTType.Literal:
            continue
        atom = item.atom
        if atom.ast_type in (ast.ASTType.BodyAggregate, ast.ASTType.Aggregate):
            parts = [g.term for g in (atom.left_guard, atom.right_guard) if g is not None]
        else:
            parts = [atom]
        for part in parts:
            for name in variables_in(part):
                if name not in names:
                    names.append(name)
    return names


def parse_term(text: str, what: str, where: Location | None = None) -> clingo.Symbol:
    """A clingo term written in ``text`` (a running plan on the command line, an atom of a
    trace), or a BdiError naming ``what`` and ``where``. clingo's own message for text outside
    ASCII is cut inside a character, so that is refused first."""
    if not text.isascii() or not text.strip():
        raise BdiError.single("syntax", f"{what}: '{text}' is not a clingo term (terms are "
                                        "ASCII)", where)
    try:
        return clingo.parse_term(text)
    except (RuntimeError, UnicodeDecodeError):
        raise BdiError.single("syntax", f"{what}: '{text}' is not a clingo term", where) from None
