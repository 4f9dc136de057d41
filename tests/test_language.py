"""Reading an agent: each statement gets the role of the paper (Defs. 1, 3 and 5), in rule order."""

from __future__ import annotations

from bdi.language import read_agent
from conftest import PAPER


def test_paper_agent_is_classified_by_role() -> None:
    program = read_agent([PAPER])
    assert program.errors == []
    assert sorted(program.sensed_signatures) == [("hasBall", 1), ("losing", 0), ("pos", 3)]
    strict = [r for r in program.beliefs if r.strict]
    inference = [r for r in program.beliefs if not r.strict]
    assert {h for r in inference for h in r.heads} == {
        ("offensiveZone", 2), ("defensiveZone", 2), ("blocked", 1)}
    assert {h for r in strict for h in r.heads} >= {("teamMate", 1), ("opponent", 1)}
    assert len(program.constraints) == 2
    assert [(str(d.desire), d.importance) for d in program.desires] == [
        ("attack", 20), ("attack", 15), ("defend", 5), ("defend", 20)]
    assert [(r.index, r.kind, str(r.plan)) for r in program.intentions] == [
        (1, "intention", "shoot"),
        (2, "intention", "dribbleTo(opPenArea,Dir)"),
        (3, "intention", "goto(Zone,Dir)"),
        (4, "intention", "goto(Zone,Dir)"),
        (5, "reaction", "clear"),
    ]


def test_rule_order_is_files_then_lines_with_includes_in_place(write) -> None:
    shared = write("desire(d, 1) :- u.\nintention(d, from_shared) :- u.\n", "lib/shared.lp")
    first = write('#external u.\nintention(d, first) :- u.\n#include "lib/shared.lp".\n'
                  "intention(d, after_include) :- u.\n", "first.lp")
    second = write("intention(d, second) :- u.\n", "second.lp")
    program = read_agent([first, second])
    assert program.errors == []
    assert [str(r.plan) for r in program.intentions] == [
        "first", "from_shared", "after_include", "second"]
    assert [r.location.path for r in program.intentions] == [first, shared, first, second]


def test_running_plan_precondition_is_recorded(write) -> None:
    program = read_agent([write("#external u.\ndesire(d, 1) :- u.\n"
                                "intention(d, kick) :- u, running(goto(ball)).\n")])
    (rule,) = program.intentions
    assert str(rule.running) == "goto(ball)"


def test_a_diamond_of_includes_is_read_once(write) -> None:
    write("p.\n", "common.lp")
    left = write('#include "common.lp".\nq.\n', "left.lp")
    right = write('#include "common.lp".\nr.\n', "right.lp")
    program = read_agent([left, right])
    assert program.errors == []
    assert sorted(h for rule in program.beliefs for h in rule.heads) == [
        ("p", 0), ("q", 0), ("r", 0)]


def test_a_const_set_by_a_role_reaches_the_shared_file() -> None:
    """Each defender sets myLane in its role file; the shared defender.lp proposes
    goto(myArea, myLane): the left defender's plans name its lane, never the constant."""
    from bdi import paths
    from bdi.compiler import compile_agent
    from bdi.engine import Deliberator

    for role, lane in (("2-defender-left", "left"), ("3-defender-right", "right")):
        agent = compile_agent([str(paths.TEAMS_DIR / "paper" / "roles" / f"{role}.lp")])
        plans = {str(p) for p in Deliberator(agent).plans}
        assert f"goto(myArea,{lane})" in plans and "goto(myArea,myLane)" not in plans, plans


def test_consts_are_read_before_the_rules(write) -> None:
    """A #const may be defined after the rule that uses it, and by arithmetic; one defined twice
    or in a cycle is an error at its definition."""
    program = read_agent([write("#external u.\ndesire(d, high) :- u.\nintention(d, go) :- u.\n"
                                "#const high = 2 + 3.\n")])
    assert program.errors == [] and [d.importance for d in program.desires] == [5]
    twice = read_agent([write("#const a = 1.\n#const a = 2.\n#external u.\n", "twice.lp")])
    assert [(e.code, e.location.line) for e in twice.errors if e.location] == [("const", 2)]
    cycle = read_agent([write("#const a = b.\n#const b = a.\n#external u.\n", "cycle.lp")])
    assert [e.code for e in cycle.errors] == ["const"]
