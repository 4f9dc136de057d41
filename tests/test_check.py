"""`bdi check`: one small fixture per finding code, at the right place, witnesses verified."""

from __future__ import annotations

import json
import re
from pathlib import Path

import clingo
import pytest

from bdi import paths
from bdi.compiler import compile_agent
from bdi.engine import Deliberator
from bdi.language import read_agent
from bdi.language.syntax import term_signatures
from bdi.tools.check import Finding, check_agent
from conftest import PAPER

# Appended to a fixture so that nothing else is found: sensed atoms u and v, and a desire whose
# intention always applies, last in rule order and of importance 0 (nothing is idle, it shadows
# nothing).
BASE = "#external u.\n#external v.\ndesire(base, 0).\nintention(base, kick).\n"

# (code, fixture, expected findings as (code, line, column)); the fixture's first line is 1.
CASES = [
    ("syntax", "{ p }.\n", [("syntax", 1, 1)]),
    ("unsafe-variable", "p(X) :- u.\n", [("unsafe-variable", 1, 3)]),
    ("reserved-misuse", "p :- desire(base, 0).\n", [("reserved-misuse", 1, 6)]),
    ("desire-belief-clash", "q :- u.\ndesire(q, 1) :- v.\nintention(q, shoot) :- v.\n",
     [("desire-belief-clash", 2, 8)]),
    ("sensed-defined", "u :- v.\n", [("sensed-defined", 1, 1)]),
    ("unstratified", "p :- not q.\nq :- not p.\n", [("unstratified", 1, 6)]),
    # a percept with no stable model needs a negative cycle, hence both errors
    ("no-stable-model", "p :- u, not p.\n", [("unstratified", 1, 9), ("no-stable-model", 1, 1)]),
    ("undefined-predicate", "p :- missing.\n", [("undefined-predicate", 1, 6)]),
    ("unjustifiable-desire", "desire(d, 1) :- u.\ndesire(d, 2) :- u, not u.\n"
     "intention(d, shoot) :- u.\n", [("unjustifiable-desire", 2, 1)]),
    ("dead-intention", "desire(d, 1) :- u.\nintention(d, shoot) :- u.\n"
     "intention(d, clear) :- v, not v.\n", [("dead-intention", 3, 1)]),
    ("dead-reaction", "reaction(clear) :- u, not u.\n", [("dead-reaction", 1, 1)]),
    ("shadowed-intention", "desire(d, 5) :- u.\nintention(d, shoot) :- u.\n"
     "intention(d, clear) :- u, v.\n", [("shadowed-intention", 3, 1)]),
    ("shadowed reactive rule", "reaction(clear) :- u.\nreaction(shoot) :- u, v.\n",
     [("shadowed-intention", 2, 1)]),
    ("desire-without-intention", "desire(e, 1) :- u.\n", [("desire-without-intention", 1, 1)]),
    ("unreachable-desire-intention", "desire(d, 1) :- u.\nintention(d, shoot) :- u, v.\n",
     [("unreachable-desire-intention", 1, 1)]),
    ("unknown-plan", "desire(d, 1) :- u.\nintention(d, fly(1)) :- u.\n",
     [("unknown-plan", 2, 14)]),
]


def _found(findings: list[Finding]) -> list[tuple[str, int, int]]:
    return [(f.diagnostic.code, f.diagnostic.location.line, f.diagnostic.location.column)
            for f in findings if f.diagnostic.location is not None]


@pytest.mark.parametrize(("name", "fixture", "expected"), CASES, ids=[c[0] for c in CASES])
def test_each_code_has_a_fixture_that_triggers_exactly_it(write, name, fixture, expected) -> None:
    path = write(fixture + BASE)
    findings = check_agent([path])
    assert sorted(_found(findings)) == sorted(expected), [f.diagnostic.render() for f in findings]
    for f in findings:
        assert f.diagnostic.location is not None and f.diagnostic.location.path == path
        if f.witness is not None:
            verify_witness(path, f)


def test_idle_percept(write) -> None:
    path = write("#external u.\ndesire(d, 1) :- u.\nintention(d, shoot) :- u.\n")
    (finding,) = check_agent([path])
    assert _found([finding]) == [("idle-percept", 3, 1)]  # at the first intention rule
    assert finding.witness is not None and finding.witness.percept == ()
    verify_witness(path, finding)


def verify_witness(path: str, finding: Finding) -> None:
    """Run the engine (or clingo, for a belief base the engine refuses) on the witness and
    see the finding."""
    witness = finding.witness
    assert witness is not None
    percept, running = list(witness.percept), witness.running
    code = finding.diagnostic.code
    if code == "no-stable-model":
        control = clingo.Control()
        control.load(path)
        control.add("base", [], "".join(f"{a}." for a in percept))
        control.ground([("base", [])])
        assert not control.solve().satisfiable
        return
    program = read_agent([path])
    d = Deliberator(compile_agent([path])).deliberate(percept, running)
    line = finding.diagnostic.location.line
    if code == "idle-percept":
        assert d.selected is None
    elif code == "shadowed-intention":
        (rule,) = [r for r in program.intentions if r.location.line == line]
        mine = [a for a in d.applicable if a.rule == rule.index]
        if rule.reactive:
            assert any(r.rule == rule.index for r in d.reactions)
            assert any(r.rule < rule.index for r in d.reactions)
        else:
            assert mine
            assert any(a.rule < rule.index and a.importance >= mine[0].importance
                       for a in d.applicable)
    elif code == "unreachable-desire-intention":
        (desire_rule,) = [r for r in program.desires if r.location.line == line]
        sig = (term_signatures(desire_rule.desire) or [("", 0)])[0]
        justified = [j for j in d.justified if (j.desire.name, len(j.desire.arguments)) == sig]
        assert justified
        for_it = {r.index for r in program.intentions if r.goal is not None
                  and (term_signatures(r.goal) or [None])[0] == sig}
        assert not any(a.rule in for_it for a in d.applicable)
    else:
        raise AssertionError(f"no verification for {code}")


def test_paper_sketch_reports_loosing_and_what_it_breaks(bdi) -> None:
    sketch = str(paths.ROOT / "tests" / "fixtures" / "paper-sketch.lp")
    run = bdi("check", sketch)
    assert run.code == 1
    lines = run.out.splitlines()
    losing = [line for line in lines if "losing/0 is used but never defined" in line]
    assert len(losing) == 1
    assert "did you mean loosing/0 (sensed)?" in losing[0]
    assert "the desire rules at lines 21, 22 need it, so they are never justified" in losing[0]
    # what it breaks: both attack desire rules, and the intentions that wait for attack
    assert sum("desire rule for attack holds under no admissible percept" in line
               for line in lines) == 2
    assert any("teamMate/1 is used but never defined" in line and "teammate/1" in line
               for line in lines)
    assert any("[dead-intention]" in line for line in lines)
    assert lines[-1] == "3 errors, 12 warnings"
    # errors come first, then warnings
    severities = [" error: " in line for line in lines if re.match(r"^\S+:\d+:\d+: ", line)]
    assert severities == sorted(severities, reverse=True)


def test_fixed_paper_agent_has_no_errors(bdi) -> None:
    run = bdi("check", PAPER, "--format", "json")
    assert run.code == 0, run.out
    report = json.loads(run.out)
    assert report["errors"] == 0
    assert {f["code"] for f in report["findings"]} <= {"idle-percept",
                                                     "unreachable-desire-intention"}
    for f in report["findings"]:
        assert set(f) == {"severity", "code", "location", "message", "witness"}
        assert re.fullmatch(r".+:\d+:\d+", f["location"])
        assert f["witness"] is None or set(f["witness"]) == {"percept", "running"}


def test_text_witness_lines_are_clingo_facts(bdi, write) -> None:
    path = write("desire(d, 5) :- u.\nintention(d, shoot) :- u.\nintention(d, clear) :- u, v.\n"
                 + BASE)
    run = bdi("check", path)
    assert run.code == 0
    lines = run.out.splitlines()
    (at,) = [i for i, line in enumerate(lines) if "[shadowed-intention]" in line]
    assert lines[at + 1:at + 3] == ["    u.", "    v."]
    assert lines[-1] == "0 errors, 1 warning"


@pytest.mark.parametrize("agent", [str(p) for p in paths.shipped_agents()])
def test_shipped_agents_have_no_errors(agent: str) -> None:
    findings = check_agent([agent])
    assert not [f for f in findings if f.severity.value == "error"]


def test_unreadable_or_unparsable_files_exit_2(bdi, write) -> None:
    assert bdi("check", "nowhere.lp").code == 2
    run = bdi("check", write("p :- q(.\n"))
    assert run.code == 2 and "syntax error" in run.err


def test_plan_library_option(bdi, write, tmp_path: Path) -> None:
    library = tmp_path / "plans.lp"
    library.write_text("plan(fly, 1).\nplan(kick, 0).\n")
    path = write("desire(d, 1) :- u.\nintention(d, fly(1)) :- u.\n" + BASE)
    assert bdi("check", path, "--plans", str(library)).out.strip() == "0 errors, 0 warnings"
    run = bdi("check", path)
    assert "[unknown-plan]" in run.out
