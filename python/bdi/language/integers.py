"""The integers of the rule language, checked where clingo computes them.

clingo's integers are 32 bits and its arithmetic wraps silently (``2147483647+1`` is
``-2147483648``, ``2**31`` likewise). The lexical pre-scan (sources.py) refuses integer
literals clingo would wrap; here every arithmetic term without variables (``#const`` names
replaced by their values) is evaluated with exact integers, clingo's way, and refused when a
step leaves the language's range.

The range is clingo's minus its two ends: -2147483647 to 2147483646. clingo's aggregates treat
the ends specially (a ``#max`` over 2147483647 in a multi-shot solve justified both it and a
smaller value; ``#sum`` over -2147483648 stops clasp), so an agent that reaches them would
mean one thing to the engine and another to stock clingo.

Arithmetic over variables is computed by the grounder from the agent's own facts and percepts
and cannot be checked before grounding: specs/language.md says so.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping

import clingo
from clingo import ast

from ..errors import Diagnostic, error
from .syntax import location_of

LOWEST, HIGHEST = -(2**31) + 1, 2**31 - 2


class _Undefined(Exception):
    """An operation clingo leaves undefined (division by zero): no value, no error."""


def _truncated_division(a: int, b: int) -> int:
    if b == 0:
        raise _Undefined
    q = abs(a) // abs(b)
    return q if (a >= 0) == (b >= 0) else -q


def _remainder(a: int, b: int) -> int:
    return a - b * _truncated_division(a, b)


def _power(a: int, b: int) -> int:
    if b < 0:
        if a == 0:
            raise _Undefined
        return 1 if a == 1 else (-1 if a == -1 and b % 2 else (1 if a == -1 else 0))
    if abs(a) > 1 and b > 64:
        return HIGHEST + 1  # out of range whatever the rest: no need to compute it
    return int(a**b)


_BINARY: dict[ast.BinaryOperator, Callable[[int, int], int]] = {
    ast.BinaryOperator.Plus: lambda a, b: a + b,
    ast.BinaryOperator.Minus: lambda a, b: a - b,
    ast.BinaryOperator.Multiplication: lambda a, b: a * b,
    ast.BinaryOperator.Division: _truncated_division,
    ast.BinaryOperator.Modulo: _remainder,
    ast.BinaryOperator.Power: _power,
    ast.BinaryOperator.And: lambda a, b: a & b,
    ast.BinaryOperator.Or: lambda a, b: a | b,
    ast.BinaryOperator.XOr: lambda a, b: a ^ b,
}
_UNARY: dict[ast.UnaryOperator, Callable[[int], int]] = {
    ast.UnaryOperator.Minus: lambda a: -a,
    ast.UnaryOperator.Absolute: abs,
    ast.UnaryOperator.Negation: lambda a: ~a,
}


class Evaluator:
    """Values of constant terms, with the agent's ``#const`` definitions."""

    def __init__(self, constants: Mapping[str, ast.AST]) -> None:
        self.constants = constants
        self.problems: list[Diagnostic] = []
        self._reported: set[tuple[str, int, int]] = set()

    def _report(self, node: ast.AST, value: int) -> None:
        where = location_of(node)
        key = (where.path, where.line, where.column)
        if key in self._reported:
            return
        self._reported.add(key)
        self.problems.append(error(
            "integer-range",
            f"`{node}` evaluates to {value}, outside the integers of the rule language "
            f"({LOWEST} to {HIGHEST}); clingo would wrap it or misread it in aggregates",
            where))

    def constant(self, name: str, seen: tuple[str, ...] = ()) -> ast.AST | None:
        """The definition of a ``#const`` (None for a name that is not one)."""
        return self.constants.get(name) if name not in seen else None

    def value(self, node: ast.AST, seen: tuple[str, ...] = ()) -> int | None:
        """The integer value of a term, or None when it has none (a variable, a symbol, an
        undefined operation); steps out of range are reported."""
        try:
            return self._value(node, seen)
        except _Undefined:
            return None

    def _value(self, node: ast.AST, seen: tuple[str, ...]) -> int | None:
        t = node.ast_type
        if t == ast.ASTType.SymbolicTerm:
            sym = node.symbol
            if sym.type == clingo.SymbolType.Number:
                return self._checked(node, sym.number)
            if sym.type == clingo.SymbolType.Function and not sym.arguments:
                return self._named(sym.name, seen)
            return None
        if t == ast.ASTType.Function and not node.arguments and not node.external:
            return self._named(node.name, seen)
        if t == ast.ASTType.UnaryOperation:
            arg = node.argument
            if node.operator_type == ast.UnaryOperator.Minus and \
                    arg.ast_type == ast.ASTType.SymbolicTerm and \
                    arg.symbol.type == clingo.SymbolType.Number:  # a negative literal
                return self._checked(node, -arg.symbol.number)
            inner = self._value(arg, seen)
            return None if inner is None else self._checked(
                node, _UNARY[node.operator_type](inner))
        if t == ast.ASTType.BinaryOperation:
            left = self._value(node.left, seen)
            right = self._value(node.right, seen)
            if left is None or right is None:
                return None
            return self._checked(node, _BINARY[node.operator_type](left, right))
        for child in _children(node):  # a function's arguments, an interval's bounds, ...
            self._value(child, seen)
        return None

    def _named(self, name: str, seen: tuple[str, ...]) -> int | None:
        definition = self.constant(name, seen)
        return None if definition is None else self.value(definition, (*seen, name))

    def _checked(self, node: ast.AST, value: int) -> int:
        if not LOWEST <= value <= HIGHEST:
            self._report(node, value)
        return value

    def check(self, statement: ast.AST) -> None:
        """Report every step out of range in a statement's constant terms."""
        for term in _terms(statement):
            self.value(term)


def _children(node: ast.AST) -> Iterator[ast.AST]:
    for key in node.child_keys:
        child = getattr(node, key)
        if isinstance(child, ast.AST):
            yield child
        elif child is not None and not isinstance(child, str | int):
            yield from (c for c in child if isinstance(c, ast.AST))


_TERMS = {ast.ASTType.SymbolicTerm, ast.ASTType.Function, ast.ASTType.UnaryOperation,
          ast.ASTType.BinaryOperation, ast.ASTType.Interval, ast.ASTType.Pool,
          ast.ASTType.Variable}


def _terms(node: ast.AST) -> Iterator[ast.AST]:
    """The outermost terms of a statement (an atom's arguments, a comparison's sides, ...)."""
    for child in _children(node):
        if child.ast_type in _TERMS:
            yield child
        else:
            yield from _terms(child)
