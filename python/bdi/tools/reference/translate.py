"""Translating an agent's rules to Prolog, for the reference semantics (specs/reference.pl).

The translation keeps the meaning of a stratified, safe rule base:

* every user predicate ``p`` becomes ``'@p'`` (no clash with Prolog's own predicates); sensed
  predicates are dynamic and asserted per cycle; predicates used but never defined are dynamic
  too, so calling them fails instead of raising;
* strict facts are grounded by clingo (pools, intervals and ``#const`` come out as plain facts);
* each body is reordered so that positive literals come first and every negated literal,
  comparison and aggregate is called only once its variables are bound (``not`` becomes ``\\+``
  on a ground goal);
* predicates on a positive cycle are tabled (``:- table``), so left recursion terminates;
  two other modes of the same translation are the benchmarks' fair anchors: ``tabled`` tables
  every derived belief predicate, ``incremental`` tables them incrementally, with the sensed
  predicates and ``'#running'/1`` incremental dynamic (the percept then goes in as a delta);
* arithmetic goes through ``'#eval'/2`` and comparisons through ``'#cmp'/3``, which follow
  clingo's integer semantics and term order.

A rule base the translation cannot mean the same way is refused with the rule's location: not
stratified, or a body whose variables cannot all be bound before they are needed (unsafe).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Literal

import clingo
from clingo import ast

from ...compiler import CompiledAgent
from ...errors import BdiError, Location
from ...language import AgentProgram
from ...language.strata import DependencyGraph
from ...language.syntax import (
    RUNNING,
    Signature,
    body_atoms,
    global_variables,
    location_of,
    term_signatures,
    variables_in,
)

BELIEF_PREFIX = "@"

#: How the translation tables: ``reference`` (only predicates on a positive cycle, the
#: differential comparison's), ``tabled`` (every derived belief predicate) or ``incremental``
#: (those incrementally, the sensed ones incremental dynamic, for percept deltas).
Tabling = Literal["reference", "tabled", "incremental"]
TABLINGS: tuple[Tabling, ...] = ("reference", "tabled", "incremental")

#: The argument a 0-arity sensed atom is stored with in the incremental mode: SWI-Prolog
#: 9.0.4's incremental tabling misses changes of 0-arity dynamic predicates, so sensed ``p``
#: is stored (and called) as ``'@p/0'('#on')``, whose functor no user predicate can have.
UNIT = "'#on'"


def quote(name: str) -> str:
    """A Prolog quoted atom."""
    return "'" + name.replace("\\", "\\\\").replace("'", "\\'") + "'"


def predicate(name: str) -> str:
    return quote(BELIEF_PREFIX + name)


def symbol_term(sym: clingo.Symbol) -> str:
    """A clingo symbol as a Prolog term (the encoding of specs/reference.pl)."""
    t = sym.type
    if t == clingo.SymbolType.Number:
        return str(sym.number)
    if t == clingo.SymbolType.String:
        return f"'#str'({quote(sym.string)})"
    if t == clingo.SymbolType.Infimum:
        return "'#inf'"
    if t == clingo.SymbolType.Supremum:
        return "'#sup'"
    args = [symbol_term(a) for a in sym.arguments]
    if sym.name == "":
        text = f"'#tuple'({','.join(args)})" if args else "'#tuple'"
    else:
        text = f"{quote(sym.name)}({','.join(args)})" if args else quote(sym.name)
    return f"'#neg'({text})" if sym.negative else text


def symbol_atom(sym: clingo.Symbol) -> str:
    """A sensed or belief atom: the predicate gets the belief prefix."""
    args = [symbol_term(a) for a in sym.arguments]
    return f"{predicate(sym.name)}({','.join(args)})" if args else predicate(sym.name)


def boxed_atom(name: str) -> str:
    """The stored form of a 0-arity sensed atom in the incremental mode (see UNIT)."""
    return f"{quote(BELIEF_PREFIX + name + '/0')}({UNIT})"


def sensed_atom(sym: clingo.Symbol, tabling: Tabling = "reference") -> str:
    """A sensed atom as the translation in mode ``tabling`` stores it."""
    if tabling == "incremental" and not sym.arguments:
        return boxed_atom(sym.name)
    return symbol_atom(sym)


_BINARY = {
    ast.BinaryOperator.Plus: "#add", ast.BinaryOperator.Minus: "#sub",
    ast.BinaryOperator.Multiplication: "#mul", ast.BinaryOperator.Division: "#div",
    ast.BinaryOperator.Modulo: "#mod", ast.BinaryOperator.Power: "#pow",
    ast.BinaryOperator.And: "#and", ast.BinaryOperator.Or: "#or",
    ast.BinaryOperator.XOr: "#xor",
}
_UNARY = {ast.UnaryOperator.Minus: "#minus", ast.UnaryOperator.Absolute: "#abs",
          ast.UnaryOperator.Negation: "#compl"}
_COMPARISON = {
    ast.ComparisonOperator.Equal: "eq", ast.ComparisonOperator.NotEqual: "ne",
    ast.ComparisonOperator.LessThan: "lt", ast.ComparisonOperator.GreaterThan: "gt",
    ast.ComparisonOperator.LessEqual: "le", ast.ComparisonOperator.GreaterEqual: "ge",
}
_AGGREGATE = {
    ast.AggregateFunction.Count: "count", ast.AggregateFunction.Sum: "sum",
    ast.AggregateFunction.SumPlus: "sum_plus", ast.AggregateFunction.Min: "min",
    ast.AggregateFunction.Max: "max",
}


def _unsupported(node: ast.AST, what: str) -> BdiError:
    return BdiError.single("reference-unsupported",
                           f"{what} cannot be translated for the Prolog reference",
                           location_of(node) if hasattr(node, "location") else None)


@dataclass
class _Rule:
    """Per-rule state: the names of Prolog variables and of fresh ones."""

    constants: dict[str, ast.AST]
    wrapped: frozenset[str] = frozenset()  # 0-arity sensed predicates called wrapped
    names: dict[str, str] = field(default_factory=dict)
    fresh: int = 0

    def var(self, name: str) -> str:
        if name == "_":
            return "_"
        if name not in self.names:
            self.names[name] = f"V{len(self.names)}"
        return self.names[name]

    def new(self) -> str:
        self.fresh += 1
        return f"T{self.fresh}"

    # -- terms
    def arithmetic(self, node: ast.AST) -> bool:
        t = node.ast_type
        if t in (ast.ASTType.BinaryOperation, ast.ASTType.UnaryOperation, ast.ASTType.Interval):
            return True
        if t == ast.ASTType.Function:
            if not node.arguments and node.name in self.constants:
                return self.arithmetic(self.constants[node.name])
            return any(self.arithmetic(a) for a in node.arguments)
        if t == ast.ASTType.SymbolicTerm and node.symbol.type == clingo.SymbolType.Function \
                and not node.symbol.arguments and node.symbol.name in self.constants:
            return self.arithmetic(self.constants[node.symbol.name])
        return False

    def term(self, node: ast.AST) -> str:
        t = node.ast_type
        if t == ast.ASTType.Variable:
            return self.var(node.name)
        if t == ast.ASTType.SymbolicTerm:
            sym = node.symbol
            if sym.type == clingo.SymbolType.Function and not sym.arguments \
                    and sym.name in self.constants:  # a #const, as clingo's parser gives it
                return self.term(self.constants[sym.name])
            return symbol_term(sym)
        if t == ast.ASTType.Function:
            if node.external:
                raise _unsupported(node, "an @-function (external Python call)")
            if not node.arguments and node.name in self.constants:
                return self.term(self.constants[node.name])
            args = [self.term(a) for a in node.arguments]
            if node.name == "":
                return f"'#tuple'({','.join(args)})" if args else "'#tuple'"
            return f"{quote(node.name)}({','.join(args)})" if args else quote(node.name)
        if t == ast.ASTType.BinaryOperation:
            op = _BINARY[node.operator_type]
            return f"{quote(op)}({self.term(node.left)},{self.term(node.right)})"
        if t == ast.ASTType.UnaryOperation:
            return f"{quote(_UNARY[node.operator_type])}({self.term(node.argument)})"
        if t == ast.ASTType.Pool:
            raise _unsupported(node, "a pool (;) inside a rule")
        if t == ast.ASTType.Interval:
            raise _unsupported(node, "an interval (..) outside `X = L..H`")
        raise _unsupported(node, f"the term {node}")

    def value(self, node: ast.AST) -> tuple[str, list[str]]:
        """A term usable as a value: plain, or a fresh variable and the goal evaluating it."""
        if self.arithmetic(node):
            v = self.new()
            return v, [f"'#eval'({self.term(node)},{v})"]
        return self.term(node), []

    def atom(self, term: ast.AST) -> tuple[str, list[str], set[str], set[str]]:
        """A body atom: its goal, the evaluations before it, the variables those need, and
        the variables the atom itself binds."""
        sigs = term_signatures(term)
        if sigs is None or len(sigs) != 1:
            raise _unsupported(term, f"the atom {term}")
        name = sigs[0][0]
        if name == RUNNING:
            head = quote("#running")
        elif name.startswith("#"):  # the translator's own binding literal '#desired'/1
            head = quote(name)
        else:
            head = predicate(name)
        args = term.arguments if term.ast_type == ast.ASTType.Function else []
        texts: list[str] = []
        evals: list[str] = []
        needs: set[str] = set()
        binds: set[str] = set()
        for arg in args:
            text, goals = self.value(arg)
            texts.append(text)
            evals.extend(goals)
            (needs if goals else binds).update(variables_in(arg))
        if not texts and name in self.wrapped:
            return boxed_atom(name), evals, needs, binds
        goal = f"{head}({','.join(texts)})" if texts else head
        return goal, evals, needs, binds


@dataclass
class _Item:
    """One body element to place: what it needs bound, what it binds, how it is written."""

    positive: bool
    needs: set[str]
    binds: set[str]
    render: Callable[[set[str]], str]  # the goal text, given the variables bound before it
    node: ast.AST


def _fixed(text: str) -> Callable[[set[str]], str]:
    """The render of an item whose text does not depend on what is bound before it."""
    return lambda _bound: text


class _Body:
    """Orders a body so that Prolog's left-to-right evaluation means what clingo means."""

    def __init__(self, rule: _Rule) -> None:
        self.rule = rule

    def order(self, body: Sequence[ast.AST], bound: set[str], where: Location) -> tuple[
            list[str], set[str]]:
        items = [self.item(elem, body) for elem in body]
        goals: list[str] = []
        bound = set(bound)
        pending = list(items)
        while pending:
            ready = [i for i in pending if i.positive and i.needs <= bound]
            if not ready:
                ready = [i for i in pending if i.needs <= bound][:1]
            if not ready:
                names = sorted(set().union(*(i.needs - bound for i in pending)))
                raise BdiError.single(
                    "unsafe-variable",
                    f"the reference cannot bind {', '.join(names)} before they are used in "
                    f"`{pending[0].node}` (unsafe negation or comparison)", where)
            for item in ready:
                goals.append(item.render(bound))
                bound |= item.binds
                pending.remove(item)
        return goals, bound

    def item(self, elem: ast.AST, body: Sequence[ast.AST]) -> _Item:
        r = self.rule
        if elem.ast_type == ast.ASTType.ConditionalLiteral:
            return self.conditional(elem, body)
        atom = elem.atom
        t = atom.ast_type
        if t == ast.ASTType.SymbolicAtom:
            goal, evals, needs, binds = r.atom(atom.symbol)
            if elem.sign == ast.Sign.NoSign:
                text = ", ".join([*evals, goal])
                return _Item(True, needs, binds, _fixed(text), elem)
            neg = "\\+ \\+ " if elem.sign == ast.Sign.DoubleNegation else "\\+ "
            text = ", ".join([*evals, neg + goal])
            return _Item(False, needs | binds, set(), _fixed(text), elem)
        if t == ast.ASTType.BooleanConstant:
            truth = atom.value != (elem.sign == ast.Sign.Negation)
            return _Item(False, set(), set(), _fixed("true" if truth else "fail"), elem)
        if t == ast.ASTType.Comparison:
            return self.comparison(elem, atom)
        if t in (ast.ASTType.BodyAggregate, ast.ASTType.Aggregate):
            return self.aggregate(elem, atom, body)
        raise _unsupported(elem, f"the literal {elem}")

    def comparison(self, elem: ast.AST, atom: ast.AST) -> _Item:
        r = self.rule
        if elem.sign != ast.Sign.NoSign:
            raise _unsupported(elem, "a negated comparison")
        pairs = []
        left = atom.term
        for guard in atom.guards:
            pairs.append((left, guard.comparison, guard.term))
            left = guard.term
        if len(pairs) == 1 and pairs[0][1] == ast.ComparisonOperator.Equal:
            lhs, _, rhs = pairs[0]
            for var, other in ((lhs, rhs), (rhs, lhs)):
                if var.ast_type == ast.ASTType.Variable and var.name != "_":
                    name = var.name
                    needs = set(variables_in(other)) - {name}

                    def render(bound: set[str], var: ast.AST = var, other: ast.AST = other,
                               name: str = name) -> str:
                        if name in bound:
                            return self.compare_pairs([(var, ast.ComparisonOperator.Equal,
                                                        other)])
                        return self.assign(r.var(name), other)
                    return _Item(False, needs, {name}, render, elem)
        needs = set(variables_in(atom))
        return _Item(False, needs, set(), lambda _b: self.compare_pairs(pairs), elem)

    def assign(self, target: str, other: ast.AST) -> str:
        r = self.rule
        if other.ast_type == ast.ASTType.Interval:
            return f"'#interval'({r.term(other.left)},{r.term(other.right)},{target})"
        if r.arithmetic(other):
            return f"'#eval'({r.term(other)},{target})"
        return f"{target} = {r.term(other)}"

    def compare_pairs(self, pairs: list[tuple[ast.AST, object, ast.AST]]) -> str:
        r = self.rule
        goals: list[str] = []
        for lhs, op, rhs in pairs:
            if rhs.ast_type == ast.ASTType.Interval and op == ast.ComparisonOperator.Equal:
                lt, lg = r.value(lhs)
                goals.extend(lg)
                goals.append(f"'#interval'({r.term(rhs.left)},{r.term(rhs.right)},{lt})")
                continue
            lt, lg = r.value(lhs)
            rt, rg = r.value(rhs)
            goals.extend([*lg, *rg, f"'#cmp'({_COMPARISON[op]},{lt},{rt})"])  # type: ignore
        return ", ".join(goals)

    def local(self, elem: ast.AST, body: Sequence[ast.AST]) -> set[str]:
        """Variables of an aggregate or condition that also occur outside it (global ones)."""
        inside = set(variables_in(elem))
        outside: set[str] = set()
        for other in body:
            if other is not elem:
                outside |= set(variables_in(other))
        return inside & outside

    def conditional(self, elem: ast.AST, body: Sequence[ast.AST]) -> _Item:
        needs = self.local(elem, body)

        def render(bound: set[str]) -> str:
            cond, inner = self.order(elem.condition, bound, location_of(elem))
            lit, _ = self.order([elem.literal], inner, location_of(elem))
            return f"forall(({', '.join(cond) or 'true'}), ({', '.join(lit)}))"
        return _Item(False, needs, set(), render, elem)

    def aggregate(self, elem: ast.AST, atom: ast.AST, body: Sequence[ast.AST]) -> _Item:
        r = self.rule
        if elem.sign != ast.Sign.NoSign:
            raise _unsupported(elem, "a negated aggregate")
        function = _AGGREGATE[atom.function] if atom.ast_type == ast.ASTType.BodyAggregate \
            else "count"
        guards = []
        if atom.left_guard is not None:
            guards.append(("left", atom.left_guard))
        if atom.right_guard is not None:
            guards.append(("right", atom.right_guard))
        inner_globals = self.local(elem, body)
        assign_var: str | None = None
        guard_vars: set[str] = set()
        for side, g in guards:
            if side == "left" and g.comparison == ast.ComparisonOperator.Equal and \
                    g.term.ast_type == ast.ASTType.Variable and len(guards) == 1:
                assign_var = g.term.name
            else:
                guard_vars |= set(variables_in(g.term))
        inner_globals -= {assign_var} if assign_var else set()

        def render(bound: set[str]) -> str:
            collected: list[str] = []
            lists: list[str] = []
            for element in atom.elements:
                if atom.ast_type == ast.ASTType.BodyAggregate:
                    terms = [r.term(t) for t in element.terms]
                    condition = list(element.condition)
                else:  # { L : C } counts the distinct true literals L
                    terms = [r.term(element.literal.atom.symbol)]
                    condition = [*element.condition, element.literal]
                cond, _ = self.order(condition, bound, location_of(elem))
                list_var = r.new()
                lists.append(list_var)
                collected.append(f"findall([{','.join(terms)}], ({', '.join(cond) or 'true'}), "
                                 f"{list_var})")
            all_var = r.new()
            value = r.new()
            goals = [*collected, f"append([{','.join(lists)}], {all_var})",
                     f"'#aggregate'({function},{all_var},{value})"]
            for side, g in guards:
                if assign_var is not None and g.term.ast_type == ast.ASTType.Variable and \
                        g.term.name == assign_var and assign_var not in bound:
                    goals.append(f"{r.var(assign_var)} = {value}")
                    continue
                gt, gg = r.value(g.term)
                goals.extend(gg)
                op = _COMPARISON[g.comparison]
                goals.append(f"'#cmp'({op},{gt},{value})" if side == "left"
                             else f"'#cmp'({op},{value},{gt})")
            return ", ".join(goals)
        binds = {assign_var} if assign_var else set()
        return _Item(False, inner_globals | guard_vars, binds, render, elem)


def _clause(head: str, goals: Sequence[str]) -> str:
    return f"{head} :- {', '.join(goals)}." if goals else f"{head}."


def _translate_rule(rule_node: ast.AST, head_name: str, args: Sequence[ast.AST],
                    constants: dict[str, ast.AST], before: Sequence[str] = (),
                    after: Sequence[str] = (), extra: Sequence[ast.AST] = (),
                    wrap: frozenset[str] = frozenset()) -> str:
    """One clause: the body ordered, then the head's arguments evaluated. ``before`` and
    ``after`` are fixed head arguments around the translated ones (rule index, importance);
    ``wrap`` names the 0-arity sensed predicates called in their stored form."""
    rule = _Rule(constants, wrap)
    body = [*rule_node.body, *extra]
    goals, _ = _Body(rule).order(body, set(), location_of(rule_node))
    texts = list(before)
    for arg in args:
        text, evals = rule.value(arg)
        goals.extend(evals)
        texts.append(text)
    texts.extend(after)
    head = f"{head_name}({','.join(texts)})" if texts else head_name
    return _clause(head, goals)


def _strict_facts(program: AgentProgram) -> list[str]:
    """Strict facts, grounded by clingo (pools, intervals and #const resolved)."""
    control = clingo.Control(logger=lambda code, msg: None)
    with ast.ProgramBuilder(control) as builder:
        for stmt in program.directives:
            if stmt.ast_type == ast.ASTType.Definition:
                builder.add(stmt)
        for rule in program.beliefs:
            if rule.strict:
                builder.add(rule.node)
    control.ground([("base", [])])
    return sorted(f"{symbol_atom(a.symbol)}." for a in control.symbolic_atoms if a.is_fact)


def translate(agent: CompiledAgent, tabling: Tabling = "reference") -> str:
    """The Prolog program of an agent, to load into a module beside specs/reference.pl.
    ``tabling`` chooses the mode (Tabling); the clauses are the same in every mode."""
    program = agent.program
    graph = DependencyGraph(program)
    errors = graph.negative_cycles()
    if errors:
        raise BdiError(errors)
    constants = {d.name: d.value for d in program.directives
                 if d.ast_type == ast.ASTType.Definition}
    out: list[str] = [f"% Translated from {' '.join(program.files)} by python/bdi/prolog.py"]
    defined: set[Signature] = {h for rule in program.beliefs for h in rule.heads}
    derived: set[Signature] = {h for rule in program.beliefs if not rule.strict
                               for h in rule.heads}
    sensed = program.sensed_signatures
    incremental = tabling == "incremental"
    wrap = frozenset(n for n, a in sensed if a == 0) if incremental else frozenset()
    used: set[Signature] = set()
    for node in ([r.node for r in program.beliefs] + [d.node for d in program.desires]
                 + [i.node for i in program.intentions]):
        used |= {u.signature for u in body_atoms(node.body) if u.signature[0] != RUNNING}
    dynamic = sorted(sensed | (used - defined))
    fixed_dynamic = ["'#running'/1", "'#desire_rule'/3", "'#intention_rule'/3",
                     "'#reaction_rule'/2", "'#violated'/2"]
    out.append(":- import(reference:'#cmp'/3), import(reference:'#eval'/2), "
               "import(reference:'#interval'/3), import(reference:'#aggregate'/3).")
    if incremental:
        fixed_dynamic.remove("'#running'/1")
        out.append(":- dynamic '#running'/1 as incremental.")
    out.append(f":- dynamic {', '.join(fixed_dynamic)}.")
    for name, arity in dynamic:
        if not incremental:
            out.append(f":- dynamic {predicate(name)}/{arity}.")
        elif arity == 0 and name in wrap:
            out.append(f":- dynamic {quote(BELIEF_PREFIX + name + '/0')}/1 as incremental.")
        else:
            out.append(f":- dynamic {predicate(name)}/{arity} as incremental.")
    for name, arity in sorted(defined):
        out.append(f":- discontiguous {predicate(name)}/{arity}.")
    out.append(":- discontiguous '#desire_rule'/3, '#intention_rule'/3, '#reaction_rule'/2, "
               "'#violated'/2.")
    tabled = graph.recursive() if tabling == "reference" else graph.recursive() | derived
    mode = " as incremental" if incremental else ""
    for name, arity in sorted(tabled):
        out.append(f":- table {predicate(name)}/{arity}{mode}.")
    if tabling != "reference":
        # derived too, as the compiler's _desire(K): every intention rule whose desire has
        # variables calls it, which untabled re-derives every desire rule per call
        out.append(f":- table '#desired'/1{mode}.")
    for name in sorted(wrap):  # the belief as Def. 2 names it, for the beliefs request
        out.append(f"{predicate(name)} :- {boxed_atom(name)}.")
    for name, arity in sorted(sensed):
        if arity == 0 and name in wrap:
            out.append(f"'#sensed'({quote(BELIEF_PREFIX + name + '/0')}, 1).")
        else:
            out.append(f"'#sensed'({predicate(name)}, {arity}).")
    out.append("% strict information (pi)")
    out.extend(_strict_facts(program))
    out.append("% inference rules (delta)")
    for rule in program.beliefs:
        if rule.strict:
            continue
        head = rule.node.head.atom.symbol
        sigs = term_signatures(head) or []
        if len(sigs) != 1:
            raise _unsupported(rule.node, "a pool in a rule head")
        args = head.arguments if head.ast_type == ast.ASTType.Function else []
        out.append(_translate_rule(rule.node, predicate(sigs[0][0]), args, constants,
                                   wrap=wrap))
    out.append("% admissible-perception constraints")
    for c in program.constraints:
        loc = c.node.location
        bindings = ast.Function(loc, "", [ast.Variable(loc, name)
                                          for name in global_variables(c.node.body)], 0)
        out.append(_translate_rule(c.node, "'#violated'", [bindings], constants,
                                   before=[str(c.index)], wrap=wrap))
    out.append("% desire rules (Def. 3)")
    for d in program.desires:
        out.append(_translate_rule(d.node, "'#desire_rule'", [d.desire], constants,
                                   before=[str(d.index)], after=[str(d.importance)], wrap=wrap))
    out.append("% intention rules (Def. 5) and reactive rules")
    for r in program.intentions:
        if r.goal is None:
            out.append(_translate_rule(r.node, "'#reaction_rule'", [r.plan], constants,
                                       before=[str(r.index)], wrap=wrap))
            continue
        extra = []
        if variables_in(r.goal):  # bound by the justified desires, as _desire(K) in ASP
            loc = r.node.location
            extra.append(ast.Literal(loc, ast.Sign.NoSign, ast.SymbolicAtom(
                ast.Function(loc, "#desired", [r.goal], 0))))
        out.append(_translate_rule(r.node, "'#intention_rule'", [r.goal, r.plan], constants,
                                   before=[str(r.index)], extra=extra, wrap=wrap))
    out.append("'#desired'(D) :- '#desire_rule'(_, D, _).")
    return "\n".join(out) + "\n"
