"""The paper's worked examples (section 4), through the engine and through `bdi decide`."""

from __future__ import annotations

import json

import clingo

from bdi import paths
from bdi.compiler import Selection, compile_agent
from bdi.engine import Deliberator
from bdi.tools.percepts import read_percept
from conftest import EXAMPLE1, PAPER, atoms, line_of

F = clingo.parse_term


def deliberate(percept: list[clingo.Symbol], selection: Selection = Selection.AGGREGATE):
    return Deliberator(compile_agent([PAPER], selection)).deliberate(percept, None)


def test_example_3_actual_beliefs() -> None:
    d = Deliberator(compile_agent([PAPER])).deliberate(
        read_percept(EXAMPLE1).symbols, None, with_beliefs=True)
    assert d.beliefs is not None
    for belief in ("offensiveZone(opPenArea,right)", "defensiveZone(middle,left)",
                   "blocked(me)", "teamMate(b1)", "hasBall(b1)", "losing"):
        assert F(belief) in d.beliefs


def test_example_5_justified_desires() -> None:
    d = deliberate(read_percept(EXAMPLE1).symbols)
    assert [(str(j.desire), j.importance) for j in d.justified] == [("attack", 15), ("defend", 5)]


def test_example_7_applicable_intentions_and_selection() -> None:
    for selection in Selection:
        d = deliberate(read_percept(EXAMPLE1).symbols, selection)
        # the third and the fourth intention rules apply
        assert [(str(a.plan), a.importance, a.rule) for a in d.applicable] == [
            ("goto(opPenArea,right)", 15, 3), ("goto(middle,left)", 5, 4)]
        assert d.reaction is None
        assert d.selected is not None
        assert (str(d.selected.plan), d.selected.importance, d.selected.rule) == (
            "goto(opPenArea,right)", 15, 3)


def test_reactive_rule_fires_with_the_ball_in_our_penalty_area() -> None:
    percept = atoms("hasBall(me). pos(myPenArea,left,me). losing.")
    d = deliberate(percept)
    assert d.selected is not None and d.selected.kind == "reaction"
    assert str(d.selected.plan) == "clear" and d.selected.importance is None
    # justified desires and applicable intentions are still computed and reported
    assert [(str(j.desire), j.importance) for j in d.justified] == [("attack", 20)]
    assert {str(a.plan) for a in d.applicable} == {"dribbleTo(opPenArea,left)"}


def test_bdi_decide_prints_example_7(bdi) -> None:
    third = f"{PAPER}:{line_of(PAPER, 'intention(attack, goto(Zone, Dir))')}:1"
    fourth = f"{PAPER}:{line_of(PAPER, 'intention(defend, goto(Zone, Dir))')}:1"
    run = bdi("decide", PAPER, "--percept", EXAMPLE1)
    assert run.code == 0, run.err
    (line,) = run.out.splitlines()
    assert json.loads(line) == {
        "cycle": 1,
        "reaction": None,
        "justified": [{"desire": "attack", "importance": 15},
                      {"desire": "defend", "importance": 5}],
        "applicable": [
            {"plan": "goto(opPenArea,right)", "importance": 15, "rule": third},
            {"plan": "goto(middle,left)", "importance": 5, "rule": fourth},
        ],
        "selected": {"plan": "goto(opPenArea,right)", "importance": 15,
                     "rule": third, "kind": "intention"},
        "running": "goto(opPenArea,right)",
        "sent": True,
    }
    # the exact spacing of the contract: one JSON object per line, json's default separators
    assert line.startswith('{"cycle": 1, "reaction": null, "justified": [{"desire": "attack"')


def test_documented_output_is_what_decide_prints(bdi, monkeypatch) -> None:
    """The example output in the README and in specs/language.md is the command's output."""
    monkeypatch.chdir(paths.ROOT)
    run = bdi("decide", "asp/examples/paper.lp", "--percept", "asp/examples/percepts/example1.lp")
    assert run.code == 0
    for doc in ("README.md", "specs/language.md"):
        text = (paths.ROOT / doc).read_text()
        assert run.out.strip() in text, f"{doc} shows an outdated `bdi decide` output"
