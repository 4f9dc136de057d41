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
