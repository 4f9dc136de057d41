"""The compiler's projection of local variables (python/bdi/projection.py): which rules are
split and how, and that a split program deliberates exactly as the rules as written do."""

from __future__ import annotations

import glob
from pathlib import Path

import clingo
import pytest
from clingo import ast

from bdi import paths
from bdi.bench.common import synthetic_config
from bdi.compiler import CompiledAgent, compile_agent, rewrite
from bdi.engine import Deliberator
from bdi.engine.ground import ground
from bdi.projection import project
from bdi.tools.generate import generate_agent
from bdi.tools.space import PerceptSpace
from conftest import PAPER

SPLIT = [
    # parts linked by a local variable, and a part of its own
    ("h(X) :- a(X), b(X,Y), not c(Y), d(Z).",
     ["h(X) :- a(X); _exists_1_1(X); _exists_1_2.",
      "_exists_1_1(X) :- b(X,Y); not c(Y).",
      "_exists_1_2 :- d(Z)."]),
    ("h(X) :- a(X), b(X,Y).", ["h(X) :- a(X); _exists_1_1(X).", "_exists_1_1(X) :- b(X,Y)."]),
    # classical negation is an atom like any other
    ("h(X) :- a(X), -b(X,Y), not c(Y).",
     ["h(X) :- a(X); _exists_1_1(X).", "_exists_1_1(X) :- -b(X,Y); not c(Y)."]),
    # a comparison whose head variable its part does not bind stays with that part in the rule
    ("h(X) :- a(X), b(_,Y), c(Y), d(Z), Z != X.",
     ["h(X) :- a(X); _exists_1_1; d(Z); Z != X.", "_exists_1_1 :- b(_,Y); c(Y)."]),
    # a comparison of the part's own variables goes with it
    ("h(X) :- a(X), b(Y), c(Z), Y < Z.",
     ["h(X) :- a(X); _exists_1_1.", "_exists_1_1 :- b(Y); c(Z); Y < Z."]),
    ("h(X,Y) :- a(X), b(Y), c(Z).", ["h(X,Y) :- a(X); b(Y); _exists_1_1.", "_exists_1_1 :- c(Z)."]),
    # a head variable inside arithmetic binds nothing: that part stays, the other goes
    ("h(X) :- a(X), b(X*X,Y), c(Y), d(Z).",
     ["h(X) :- a(X); b((X*X),Y); c(Y); _exists_1_1.", "_exists_1_1 :- d(Z)."]),
    # nested terms and tuples bind their variables
    ("h(X) :- a(X), b(f(X,(Y,W))), c(Y,W).",
     ["h(X) :- a(X); _exists_1_1(X).", "_exists_1_1(X) :- b(f(X,(Y,W))); c(Y,W)."]),
]

LEFT = [
    ("h(X) :- a(X).", "no local variable"),
    ("h(X) :- a(X), b(_).", "anonymous variables link nothing"),
    ("h :- a(X), not b(X).", "one part that is the whole body"),
    ("h(X) :- a(X), not b(Y).", "unsafe: clingo's message stays the rule's"),
    ("h(X) :- a(X), Y = X + 1, b(Y).", "the part does not bind X"),
    ("h(X) :- a(X), b(Y), Z = Y + 1.", "a variable bound by an assignment only"),
    ("h(X) :- a(X), b(Y+1), c(Z).", "a variable bound only inside arithmetic"),
    ("h(X) :- a(X), #count { Y : b(Y) } > 2, c(Z).", "an aggregate in the body"),
    ("h(X) :- a(X), b(Y) : c(Y); d(Z).", "a conditional literal"),
    ("h(X) :- a(X), b(1..3, Z).", "an interval"),
    ("h(X) :- a(X), b(Z;2).", "a pool"),
    ("{ h(X) } :- a(X), b(Y).", "a choice head"),
    ("h(X) ; g(X) :- a(X), b(Y).", "a disjunctive head"),
]


def parsed(text: str) -> ast.AST:
    statements: list[ast.AST] = []
    ast.parse_string(text, statements.append)
    return statements[1]  # after `#program base.`


@pytest.mark.parametrize(("text", "expected"), SPLIT, ids=[c[0] for c in SPLIT])
def test_a_rule_split_into_its_parts(text: str, expected: list[str]) -> None:
    split = project(parsed(text), 1)
    assert split is not None
    assert [str(rule) for rule in split] == expected
    assert all(rule.location == split[0].location for rule in split)  # the user's rule's


@pytest.mark.parametrize(("text", "why"), LEFT, ids=[c[1] for c in LEFT])
def test_a_rule_left_as_written(text: str, why: str) -> None:
    assert project(parsed(text), 1) is None, why


def unprojected(agent: CompiledAgent) -> CompiledAgent:
    return CompiledAgent(agent.program, rewrite(agent.program, project=False), agent.selection,
                         agent.ground_limit)


def ground_rules(agent: CompiledAgent) -> int:
    control, _ = ground(agent)
    control.solve()  # clingo counts the program it prepared for a solve
    return int(control.statistics["problem"]["lp"]["rules"])


SHIPPED = [*sorted(glob.glob(str(paths.ASP_DIR / "teams" / "*" / "roles" / "*.lp"))), PAPER]


def generated(tmp_path: Path, rules: int, seed: int) -> str:
    path = tmp_path / f"agent-{rules}-{seed}.lp"
    path.write_text(generate_agent(seed, synthetic_config(rules)))
    return str(path)


def agents(tmp_path: Path) -> list[str]:
    return SHIPPED + [generated(tmp_path, rules, seed) for rules in (30, 100)
                      for seed in (1, 2, 3)]


def test_a_split_program_deliberates_as_the_rules_as_written(tmp_path: Path) -> None:
    """Every shipped agent and generated ones, on sampled percepts: the same justified
    desires, applicable intentions, selection, running plan and beliefs, cycle by cycle."""
    split_somewhere = 0
    for path in agents(tmp_path):
        agent = compile_agent([path], ground_limit=None)
        plain = unprojected(agent)
        split_somewhere += len(agent.statements) > len(plain.statements)
        projected, written = Deliberator(agent, beliefs=True), Deliberator(plain, beliefs=True)
        space = PerceptSpace(agent.program, 5)
        running: clingo.Symbol | None = None
        for _ in range(25):
            percept = tuple(space.sample() or [])
            a, b = projected.cycle(percept, running), written.cycle(percept, running)
            assert a.deliberation == b.deliberation, path
            assert a.running == b.running, path
            running = a.running
    assert split_somewhere >= 8  # the comparison compared split programs


def test_the_split_ground_program_is_smaller(tmp_path: Path) -> None:
    for seed in (1, 2):
        agent = compile_agent([generated(tmp_path, 100, seed)], ground_limit=None)
        assert ground_rules(agent) < ground_rules(unprojected(agent))


def test_an_unsafe_rule_is_reported_where_it_was_written(bdi, tmp_path: Path) -> None:
    path = tmp_path / "unsafe.lp"
    path.write_text("#external a(1..2).\nb(1).\nh(X) :- a(X), not b(Y).\n"
                    "desire(d, 1) :- h(1).\nintention(d, p) :- h(1).\n")
    percept = tmp_path / "percept.lp"
    percept.write_text("a(1).\n")
    run = bdi("decide", str(path), "--percept", str(percept))
    assert run.code != 0
    assert f"{path}:3:21: error: unsafe variable Y" in run.err and "_exists" not in run.err
