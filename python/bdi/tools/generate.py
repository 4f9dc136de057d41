"""A seeded generator of random, stratified agents in the rule language.

Used by the tests (the two selection encodings agree, multi-shot agrees with fresh grounding)
and by ``make compare`` (the ASP engine agrees with the Prolog reference) to exercise the
semantics on many programs, not only the shipped ones. Every generated program is safe and
stratified by construction:

* sensed predicates ``s<i>`` of arity 0 to 2 over the objects ``o1..oK`` (``#external``), and a
  numeric one ``level/1`` over ``1..4``;
* strict facts ``obj/1`` and a binary relation ``link/2``;
* belief layers ``b<l>_<i>``: positive literals from sensed and lower or equal layers, negated
  literals from sensed and strictly lower layers, sometimes positive recursion (a transitive
  closure);
* arithmetic, comparisons, ``#count``/``#sum``/``#min``/``#max`` aggregates and conditional
  literals over lower layers;
* admissible-perception constraints over sensed atoms;
* desires ``d<i>`` with and without arguments, importances drawn with ties, and several rules
  per desire whose justifications often hold together (so the highest importance must win);
* intention rules with variables and several plan instances each (over objects, and over
  ``item/1``, terms on which clingo's order and Prolog's standard order differ: negated
  functions, strings, tuples), plans shared across rules, running-plan preconditions with and
  without variables (a plan may reuse a variable the precondition binds, as it stands),
  desires whose arguments are bound only by the justified desire;
* several reactive rules, often applicable together.

Every definition of the semantics has something to tell apart in them: `make mutants` checks
that `bdi compare --generated` catches each single-point change to the semantics.
"""

from __future__ import annotations

import argparse
import random
import sys
from collections.abc import Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class GeneratorConfig:
    objects: int = 3
    sensed: int = 4
    layers: int = 3
    beliefs_per_layer: int = 2
    rules_per_belief: int = 2
    desires: int = 3
    desire_rules: int = 5
    intention_rules: int = 6
    reaction_rules: int = 3
    constraints: int = 1
    plans: int = 4
    importances: tuple[int, ...] = (1, 5, 5, 10, 20)
    #: numeric sensed values, arithmetic, aggregates and conditional literals
    extras: bool = True


@dataclass(frozen=True)
class _Pred:
    name: str
    arity: int


_VARS = ("X", "Y", "Z")


class _Generator:
    def __init__(self, seed: int, config: GeneratorConfig) -> None:
        self.rng = random.Random(seed)
        self.cfg = config
        self.objects = [f"o{i}" for i in range(1, config.objects + 1)]
        self.lines: list[str] = [f"% random agent, seed {seed}"]

    def arity(self) -> int:
        return self.rng.choice((0, 1, 1, 2))

    def const(self) -> str:
        return self.rng.choice(self.objects)

    def atom(self, pred: _Pred, bound: list[str], may_bind: bool) -> tuple[str, list[str]]:
        """An atom of pred; arguments are bound variables, new variables (if may_bind) or
        constants. Returns the text and the variables it binds."""
        args: list[str] = []
        new: list[str] = []
        for _ in range(pred.arity):
            roll = self.rng.random()
            fresh = [v for v in _VARS if v not in bound and v not in new]
            if may_bind and fresh and roll < 0.55:
                v = fresh[0] if self.rng.random() < 0.5 else self.rng.choice(fresh)
                new.append(v)
                args.append(v)
            elif (bound or new) and roll < 0.8:
                args.append(self.rng.choice(bound + new))
            else:
                args.append(self.const())
        text = pred.name if not args else f"{pred.name}({','.join(args)})"
        return text, new

    def body(self, positive: list[_Pred], negative: list[_Pred], min_pos: int = 1,
             bound: list[str] | None = None) -> tuple[list[str], list[str]]:
        """A safe body: positive literals first bind variables, negated ones use bound ones."""
        bound = list(bound or [])
        lits: list[str] = []
        for _ in range(self.rng.randint(min_pos, min_pos + 1)):
            if not positive:
                break
            text, new = self.atom(self.rng.choice(positive), bound, may_bind=True)
            lits.append(text)
            bound.extend(new)
        for _ in range(self.rng.choice((0, 0, 1, 1, 2))):
            if not negative:
                break
            text, _ = self.atom(self.rng.choice(negative), bound, may_bind=False)
            lits.append(f"not {text}")
        if len(bound) >= 2 and self.rng.random() < 0.25:
            a, b = self.rng.sample(bound, 2)
            lits.append(f"{a} != {b}")
        return lits, bound

    def head_args(self, arity: int, bound: list[str]) -> str:
        if arity == 0:
            return ""
        args = [self.rng.choice(bound) if bound and self.rng.random() < 0.8 else self.const()
                for _ in range(arity)]
        return f"({','.join(args)})"

    def generate(self) -> str:
        cfg, rng, out = self.cfg, self.rng, self.lines
        out.append(f"obj({';'.join(self.objects)}).")
        # terms clingo orders one way and Prolog's standard order another (tie-breaks)
        # (functions only: numbers, constants and strings come first in both orders)
        out.append("item(-f(o1); g(o1,o2); f(o2); -g(o2,o1); (o1,o2)).")
        out.append("#external has(I) : item(I).")
        for _ in range(cfg.objects):
            out.append(f"link({self.const()},{self.const()}).")
        strict = [_Pred("obj", 1), _Pred("link", 2)]
        sensed = [_Pred(f"s{i}", self.arity()) for i in range(cfg.sensed)]
        for p in sensed:
            if p.arity == 0:
                out.append(f"#external {p.name}.")
            else:
                vs = _VARS[: p.arity]
                dom = ", ".join(f"obj({v})" for v in vs)
                out.append(f"#external {p.name}({','.join(vs)}) : {dom}.")
        # admissible perceptions: at most one atom of a unary sensed predicate, or exclusion
        for _ in range(cfg.constraints):
            unary = [p for p in sensed if p.arity == 1]
            if unary and rng.random() < 0.6:
                p = rng.choice(unary)
                out.append(f":- {p.name}(X), {p.name}(Y), X != Y.")
            elif len(sensed) >= 2:
                a, b = rng.sample(sensed, 2)
                ta, bound = self.atom(a, [], may_bind=True)
                tb, _ = self.atom(b, bound, may_bind=False)
                if ta != tb:
                    out.append(f":- {ta}, {tb}.")
        lower: list[_Pred] = sensed + strict
        beliefs: list[_Pred] = []
        for layer in range(cfg.layers):
            layer_preds = [_Pred(f"b{layer}_{i}", self.arity())
                           for i in range(cfg.beliefs_per_layer)]
            for p in layer_preds:
                for _ in range(cfg.rules_per_belief):
                    lits, bound = self.body(lower + [q for q in layer_preds if q != p],
                                            [q for q in lower if q not in strict])
                    if not lits or not any(not lit.startswith("not ") for lit in lits):
                        continue
                    head = p.name + self.head_args(p.arity, bound)
                    out.append(f"{head} :- {', '.join(lits)}.")
            if layer == 0 and rng.random() < 0.5:
                binary = [q for q in sensed if q.arity == 2] or [_Pred("link", 2)]
                edge = rng.choice(binary).name
                out.append(f"reach{layer}(X,Y) :- {edge}(X,Y).")
                out.append(f"reach{layer}(X,Z) :- reach{layer}(X,Y), {edge}(Y,Z).")
                layer_preds.append(_Pred(f"reach{layer}", 2))
            if layer == 0 and cfg.extras:
                layer_preds.extend(self.extras(sensed))
            lower = lower + layer_preds
            beliefs.extend(layer_preds)
        usable = sensed + beliefs + strict
        negatable = sensed + beliefs
        # desires
        desires = [_Pred(f"d{i}", rng.choice((0, 0, 1))) for i in range(cfg.desires)]
        for _ in range(cfg.desire_rules):
            d = rng.choice(desires)
            lits, bound = self.body(usable, negatable)
            if d.arity == 1 and not bound:
                lits.append("obj(X)")
                bound = ["X"]
            head = d.name + self.head_args(d.arity, bound)
            imp = rng.choice(cfg.importances)
            out.append(f"desire({head}, {imp}) :- {', '.join(lits) or 'obj(o1)'}.")
        # desires justified by several rules at once, with other importances
        for d in desires:
            lit = self.atom(rng.choice([q for q in sensed if q.name != "level"]), [],
                            may_bind=True)[0]
            imps = rng.sample(cfg.importances, 2)
            head = d.name + ("(o1)" if d.arity == 1 else "")
            for imp in imps:
                out.append(f"desire({head}, {imp}) :- {lit}.")
        # plans: shared shapes so that several rules propose the same plan
        plans = [_Pred(f"p{i}", rng.choice((0, 1, 1, 2))) for i in range(cfg.plans)]
        rules: list[tuple[bool, str]] = []  # (reactive, text)
        for _ in range(cfg.intention_rules):
            d = rng.choice(desires)
            # sometimes the desire's argument is bound only by the justified desire
            free_goal = d.arity == 1 and rng.random() < 0.4
            guard, bound = self.body(usable, negatable, min_pos=0 if free_goal else 1,
                                     bound=["X"] if free_goal else [])
            if free_goal:
                goal = f"{d.name}(X)"
            else:
                goal = d.name + (self.head_args(1, bound) if d.arity == 1 else "")
            if rng.random() < 0.3:
                guard.append(self.running_literal(plans, bound))
            plan = self.plan(plans, bound)
            rules.append((False, f"intention({goal}, {plan}) :- {', '.join(guard) or 'obj(o1)'}."))
        for _ in range(max(1, cfg.intention_rules // 3)):
            d = rng.choice(desires)
            goal = d.name + ("(X)" if d.arity == 1 else "")
            guard, bound = self.body(usable, negatable, min_pos=0,
                                     bound=["X"] if d.arity == 1 else [])
            roll = rng.random()
            if roll < 0.4:  # several instances, over terms of every kind the percept has
                plan = "pick(I)"
                guard.append("has(I)" if rng.random() < 0.7 else "item(I)")
            elif roll < 0.7:  # several instances over objects
                plan = f"{rng.choice(plans).name}x(O)"
                guard.append("obj(O)")
            else:  # a running-plan precondition whose variable the plan reuses
                p = rng.choice([q for q in plans if q.arity >= 1] or plans)
                args = ",".join(("V" if i == 0 else self.const()) for i in range(p.arity))
                guard.append(f"running({p.name}({args}))" if p.arity else f"running({p.name})")
                plan = "after(V)" if p.arity else "after(o1)"
            rules.append((False, f"intention({goal}, {plan}) :- {', '.join(guard) or 'obj(o1)'}."))
        for _ in range(cfg.reaction_rules):
            lits, bound = self.body(usable, negatable, min_pos=1)
            if rng.random() < 0.2:
                lits.append(self.running_literal(plans, bound))
            plan = self.plan(plans, bound)
            rules.append((True, f"reaction({plan}) :- {', '.join(lits) or 'obj(o1)'}."))
        rng.shuffle(rules)
        out.extend(text for _, text in rules)
        return "\n".join(out) + "\n"

    def extras(self, sensed: list[_Pred]) -> list[_Pred]:
        """Beliefs by arithmetic, aggregates and conditions, over sensed atoms only (so they
        stay stratified: an aggregate or a condition counts as negation)."""
        rng, out = self.rng, self.lines
        out.append("#external level(N) : N = 1..4.")
        out.append(":- level(N), level(M), N != M.")
        sensed.append(_Pred("level", 1))
        unary = [p.name for p in sensed if p.arity == 1 and p.name != "level"] or ["obj"]
        a, b = rng.choice(unary), rng.choice(unary)
        bound = rng.randint(1, 3)
        out.append(f"high(N) :- level(N), N > {rng.randint(1, 3)}.")
        out.append("next(M) :- level(N), M = (N * 2 + 1) \\ 5.")
        out.append(f"crowd :- #count {{ X : {a}(X) }} >= {bound}.")
        out.append(f"load(S) :- S = #sum {{ N,X : level(N), {b}(X) }}.")
        out.append(f"least(M) :- M = #min {{ X : {a}(X) ; o9 : level(4) }}, M != #sup.")
        out.append(f"every :- {a}(X) : obj(X).")
        out.append("span(X) :- X = 1..3, not level(X).")
        return [_Pred("high", 1), _Pred("next", 1), _Pred("crowd", 0), _Pred("load", 1),
                _Pred("least", 1), _Pred("every", 0), _Pred("span", 1)]

    def plan(self, plans: list[_Pred], bound: list[str]) -> str:
        p = self.rng.choice(plans)
        return p.name + self.head_args(p.arity, bound)

    def running_literal(self, plans: list[_Pred], bound: list[str]) -> str:
        p = self.rng.choice(plans)
        if p.arity == 0:
            return f"running({p.name})"
        args = []
        for _ in range(p.arity):
            roll = self.rng.random()
            if bound and roll < 0.4:
                args.append(self.rng.choice(bound))
            elif roll < 0.7:
                args.append(self.rng.choice(("U", "V", "W")))  # bound by the running plan
            else:
                args.append(self.const())
        return f"running({p.name}({','.join(args)}))"


def generate_agent(seed: int, config: GeneratorConfig | None = None) -> str:
    """The text of a random stratified agent, the same for the same seed and configuration."""
    return _Generator(seed, config or GeneratorConfig()).generate()


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m bdi.tools.generate``: print a random agent."""
    parser = argparse.ArgumentParser(
        prog="python -m bdi.tools.generate",
        description="Print a random, stratified agent in the rule language (the agents bdi "
                    "compare --generated and make mutants use).")
    parser.add_argument("--seed", type=int, default=0, help="the agent's seed (default: 0)")
    parser.add_argument("--rules", type=int, default=0,
                        help="about this many rules, as the benchmarks' synthetic agents "
                             "(default: 0, the comparison's size)")
    args = parser.parse_args(argv)
    if args.rules:
        from ..bench.common import synthetic_config

        print(generate_agent(args.seed, synthetic_config(args.rules)), end="")
    else:
        print(generate_agent(args.seed), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
