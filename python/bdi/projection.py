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
from dataclasses import dataclass

from clingo import ast

#: the predicate name of part K of projected rule S
PART_PREFIX = "_exists"

ASTType = ast.ASTType


def _scan(node: ast.AST, names: list[str], binds: set[str] | None) -> bool:
    """Add the node's variables to ``names`` in order of first appearance (``_`` aside) and,
    given ``binds``, those it binds (the node being a positive atom's term: the variables
    standing as arguments, or inside plain function terms and tuples; not those inside
    arithmetic or an external function's arguments, which clingo may not be able to solve
    for); say whether the node holds a pool or an interval. One walk of clingo's AST, the
    usual nodes of a rule taken apart directly, since each look at a node is a call into
    libclingo."""
    kind = node.ast_type
    if kind == ASTType.Variable:
        name = node.name
        if name != "_":
            if name not in names:
                names.append(name)
            if binds is not None:
                binds.add(name)
        return False
    if kind == ASTType.SymbolicTerm:
        return False
    if kind == ASTType.Function:
        inner = None if node.external else binds
        found = False
        for argument in node.arguments:
            found = _scan(argument, names, inner) or found
        return found
    found = kind in (ASTType.Pool, ASTType.Interval)
    for key in node.child_keys:  # anything else binds nothing
        child = getattr(node, key)
        if child is None:
            continue
        if isinstance(child, ast.AST):
            found = _scan(child, names, None) or found
        else:  # a sequence of nodes
            for item in child:
                found = _scan(item, names, None) or found
    return found


def _atom_term(atom: ast.AST) -> ast.AST:
    """A symbolic atom's term, past its classical negation (``-p(...)``)."""
    term: ast.AST = atom.symbol
    if term.ast_type == ASTType.UnaryOperation:
        term = term.argument
    return term


@dataclass
class _Body:
    """What the split needs of a rule, each literal walked once: the head's variables, and
    each body literal's variables (in order of first appearance) and those it binds."""

    literals: list[ast.AST]
    head_vars: list[str]
    variables: list[list[str]]
    binds: list[set[str]]


def _analysed(rule: ast.AST) -> _Body | None:
    """The rule's body analysed, or None when the split could change the rule's meaning or
    clingo's messages about it (see the module's text)."""
    if rule.ast_type != ASTType.Rule:
        return None
    head = rule.head
    if head.ast_type != ASTType.Literal or head.atom.ast_type != ASTType.SymbolicAtom:
        return None
    head_vars: list[str] = []
    if _scan(head.atom.symbol, head_vars, None):
        return None
    literals = list(rule.body)
    variables: list[list[str]] = []
    binds: list[set[str]] = []
    for lit in literals:
        if lit.ast_type != ASTType.Literal:
            return None
        atom, positive = lit.atom, lit.sign == ast.Sign.NoSign
        kind = atom.ast_type
        names: list[str] = []
        bound: set[str] = set()
        if kind == ASTType.SymbolicAtom:
            pooled = _scan(_atom_term(atom), names, bound if positive else None)
        elif kind == ASTType.Comparison and positive:
            pooled = _scan(atom, names, None)
        else:
            return None  # an aggregate, a conditional literal, a negated comparison, ...
        if pooled:
            return None
        variables.append(names)
        binds.append(bound)
    every = set().union(*binds)
    if not set(head_vars) <= every or any(not set(names) <= every for names in variables):
        return None
    return _Body(literals, head_vars, variables, binds)


def _parts(variables: Sequence[Sequence[str]], local: set[str]) -> list[list[int]]:
    """The indexes of the body's literals (given by their variables) linked by shared local
    variables, part by part in the order of each part's first literal (literals without a
    local variable in none)."""
    owner = list(range(len(variables)))

    def root(i: int) -> int:
        while owner[i] != i:
            owner[i] = owner[owner[i]]
            i = owner[i]
        return i

    first_with: dict[str, int] = {}
    for i, names in enumerate(variables):
        for name in names:
            if name in local:
                if name in first_with:
                    owner[root(i)] = root(first_with[name])
                else:
                    first_with[name] = i
    parts: dict[int, list[int]] = {}
    for i, names in enumerate(variables):
        if local.intersection(names):
            parts.setdefault(root(i), []).append(i)
    return sorted(parts.values(), key=lambda part: part[0])


def project(rule: ast.AST, label: int) -> list[ast.AST] | None:
    """The rule with its local variables' parts split off (the rule first, then its parts,
    named ``_exists_<label>_<K>``), or None when it is left as written."""
    body = _analysed(rule)
    if body is None:
        return None
    head_vars = set(body.head_vars)
    local = {v for names in body.variables for v in names} - head_vars
    if not local:
        return None
    parts = _parts(body.variables, local)
    if len(parts) == 1 and len(parts[0]) == len(body.literals):
        return None  # one part that is the whole body: nothing to gain
    loc = rule.location
    split: dict[int, ast.AST] = {}  # first literal's index -> the atom standing for its part
    dropped: set[int] = set()
    rules: list[ast.AST] = []
    for members in parts:
        literals = [body.literals[i] for i in members]
        part_vars = [v for i in members for v in body.variables[i]]
        if not set(part_vars) <= set().union(*(body.binds[i] for i in members)):
            continue  # a head variable this part does not bind: it stays in the rule
        shared = [ast.Variable(loc, v) for v in dict.fromkeys(part_vars) if v in head_vars]
        name = f"{PART_PREFIX}_{label}_{len(rules) + 1}"
        atom = ast.SymbolicAtom(ast.Function(literals[0].location, name, shared, 0))
        rules.append(ast.Rule(loc, ast.Literal(loc, ast.Sign.NoSign, atom), literals))
        split[members[0]] = ast.Literal(literals[0].location, ast.Sign.NoSign, atom)
        dropped.update(members)
    if not rules:
        return None
    kept = [split.get(i, lit) for i, lit in enumerate(body.literals)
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
