"""Projecting a rule's local variables into rules of their own (a step of the compiler).

A body variable that is not in the head only asks that *some* value exists; grounded as
written, a rule gets one instance for every combination of its local variables' values, and
literals that share no local variable multiply each other's instances. The compiler splits
such a body into its parts: the literals linked by shared local variables form one part, each
part becomes a rule of its own whose head holds the part's variables that are also the head's,
and the rule keeps its other literals and one atom per part:

    h(X) :- a(X), b(X, Y), not c(Y), d(Z).

    h(X) :- a(X), _exists_1_1(X), _exists_1_2.
    _exists_1_1(X) :- b(X, Y), not c(Y).
    _exists_1_2 :- d(Z).

Each ``_exists_S_K`` atom is true exactly when its part has an instance that holds, so the
program has the same stable models on the agent's atoms, and the ground program grows with
the parts' instances added instead of multiplied (a synthetic agent of 1,000 rules: a fifth of
its solver variables; README, the levers of issue 22).

Only rules the split cannot change the meaning or the messages of are split: a head that is an
atom, a body of atoms (negated or not) and comparisons, no pool or interval, every variable an
argument of a positive atom of the body, outside arithmetic (clingo's messages about an unsafe
rule then stay those of the rule as written), and a part that binds its own variables so.
Parts keep the user's literals and the rule's location, so clingo's messages point where they
did.
"""

from __future__ import annotations

from collections.abc import Sequence

from clingo import ast

from .language.syntax import variables_in

#: the predicate name of part K of projected rule S
PART_PREFIX = "_exists"

ASTType = ast.ASTType


def _has_pool_or_interval(node: ast.AST) -> bool:
    found: list[bool] = []

    class _Find(ast.Transformer):
        def visit_Pool(self, pool: ast.AST) -> ast.AST:
            found.append(True)
            return pool

        def visit_Interval(self, interval: ast.AST) -> ast.AST:
            found.append(True)
            return interval

    _Find()(node)
    return bool(found)


def _is_atom(literal: ast.AST) -> bool:
    return literal.ast_type == ASTType.Literal and literal.atom.ast_type == ASTType.SymbolicAtom


def _is_positive_atom(literal: ast.AST) -> bool:
    return _is_atom(literal) and literal.sign == ast.Sign.NoSign


def _is_comparison(literal: ast.AST) -> bool:
    return (literal.ast_type == ASTType.Literal and literal.sign == ast.Sign.NoSign
            and literal.atom.ast_type == ASTType.Comparison)


def _bound_by(literals: Sequence[ast.AST]) -> set[str]:
    """The variables the positive atoms among ``literals`` bind: those standing as arguments,
    or inside plain function terms and tuples; not those inside arithmetic or an external
    function's arguments, which clingo may not be able to solve for."""
    names: set[str] = set()

    def visit(term: ast.AST) -> None:
        if term.ast_type == ASTType.Variable:
            if term.name != "_":
                names.add(term.name)
        elif term.ast_type == ASTType.Function and not term.external:
            for argument in term.arguments:
                visit(argument)

    for literal in literals:
        if _is_positive_atom(literal):
            term = literal.atom.symbol
            if term.ast_type == ASTType.UnaryOperation:  # classical negation, -p(...)
                term = term.argument
            visit(term)
    return names


def projectable(rule: ast.AST) -> bool:
    """A rule the split keeps the meaning and the messages of (see the module's text)."""
    if rule.ast_type != ASTType.Rule or not _is_atom(rule.head):
        return False
    body = list(rule.body)
    if not all(_is_atom(lit) or _is_comparison(lit) for lit in body):
        return False
    if _has_pool_or_interval(rule):
        return False
    return set(variables_in(rule)) <= _bound_by(body)


def _parts(body: Sequence[ast.AST], local: set[str]) -> list[list[int]]:
    """The indexes of the body's literals linked by shared local variables, part by part in
    the order of each part's first literal (literals without a local variable in none)."""
    owner = list(range(len(body)))

    def root(i: int) -> int:
        while owner[i] != i:
            owner[i] = owner[owner[i]]
            i = owner[i]
        return i

    first_with: dict[str, int] = {}
    for i, lit in enumerate(body):
        for name in variables_in(lit):
            if name in local:
                if name in first_with:
                    owner[root(i)] = root(first_with[name])
                else:
                    first_with[name] = i
    parts: dict[int, list[int]] = {}
    for i, lit in enumerate(body):
        if set(variables_in(lit)) & local:
            parts.setdefault(root(i), []).append(i)
    return sorted(parts.values(), key=lambda part: part[0])


def project(rule: ast.AST, label: int) -> list[ast.AST] | None:
    """The rule with its local variables' parts split off (the rule first, then its parts,
    named ``_exists_<label>_<K>``), or None when it is left as written."""
    if not projectable(rule):
        return None
    body = list(rule.body)
    head_vars = set(variables_in(rule.head))
    local = {v for lit in body for v in variables_in(lit)} - head_vars
    parts = _parts(body, local)
    if not parts or (len(parts) == 1 and len(parts[0]) == len(body)):
        return None  # nothing local, or one part that is the whole body: nothing to gain
    loc = rule.location
    split: dict[int, ast.AST] = {}  # first literal's index -> the atom standing for its part
    dropped: set[int] = set()
    rules: list[ast.AST] = []
    for members in parts:
        literals = [body[i] for i in members]
        part_vars = [v for lit in literals for v in variables_in(lit)]
        if not set(part_vars) <= _bound_by(literals):
            continue  # a head variable this part does not bind: it stays in the rule
        shared = [ast.Variable(loc, v) for v in dict.fromkeys(part_vars) if v in head_vars]
        name = f"{PART_PREFIX}_{label}_{len(rules) + 1}"
        atom = ast.SymbolicAtom(ast.Function(literals[0].location, name, shared, 0))
        rules.append(ast.Rule(loc, ast.Literal(loc, ast.Sign.NoSign, atom), literals))
        split[members[0]] = ast.Literal(literals[0].location, ast.Sign.NoSign, atom)
        dropped.update(members)
    if not rules:
        return None
    kept = [split.get(i, lit) for i, lit in enumerate(body)
            if i in split or i not in dropped]
    return [ast.Rule(loc, rule.head, kept), *rules]


def project_all(statements: Sequence[ast.AST]) -> list[ast.AST]:
    """Every statement, each projectable rule with its parts split off after it."""
    out: list[ast.AST] = []
    label = 0
    for stmt in statements:
        split = project(stmt, label + 1)
        if split is None:
            out.append(stmt)
        else:
            label += 1
            out.extend(split)
    return out
