"""Bad input: exit code 2, a message at the user's file, line and column, never a traceback."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

SENSED = "obj(a;b).\n#external s(X) : obj(X).\n#external u.\n"

# (name, agent text, percept text, extra arguments, expected stderr pattern)
# In patterns, AGENT and PERCEPT stand for the files' paths.
CASES = [
    ("syntax error", "p :- q(.\n", "", [], r"AGENT:1:8: error: syntax error"),
    ("unsafe variable in a rule", "p(X) :- u.\n", "", [],
     r"AGENT:1:3: error: unsafe variable X"),
    ("unsafe plan variable", SENSED + "desire(d, 1) :- u.\nintention(d, go(Y)) :- u.\n", "", [],
     r"AGENT:5:17: error: unsafe variable Y"),
    ("desire with the wrong arity", "desire(d) :- u.\n#external u.\n", "", [],
     r"AGENT:1:1: error: desire/1: a desire rule is desire\(Desire, Importance\)"),
    ("non-integer importance", SENSED + "desire(d, high) :- u.\n", "", [],
     r"AGENT:4:11: error: the importance 'high' of a desire rule must be an integer"),
    ("belief depending on a desire", SENSED + "desire(d, 1) :- u.\np :- desire(d, 1).\n", "",
     [], r"AGENT:5:6: error: a belief may not depend on desire/2"),
    ("running plan in a justification", SENSED + "desire(d, 1) :- running(go).\n", "", [],
     r"AGENT:4:17: error: running/1 may appear only in the guard"),
    ("two running-plan preconditions", SENSED + "desire(d, 1) :- u.\n"
     "intention(d, go) :- running(a), running(b).\nintention(d, a) :- u.\n"
     "intention(d, b) :- u.\n", "", [],
     r"AGENT:5:33: error: a guard holds at most one running-plan precondition"),
    ("negated running-plan precondition", SENSED + "desire(d, 1) :- u.\n"
     "intention(d, go) :- not running(go).\n", "", [],
     r"AGENT:5:21: error: the running-plan precondition must be a positive literal"),
    ("rule defining running", SENSED + "running(go) :- u.\n", "", [],
     r"AGENT:4:1: error: running/1 is the running plan"),
    ("reaction with the wrong arity", SENSED + "reaction(a, b) :- u.\n", "", [],
     r"AGENT:4:1: error: reaction/2: a reactive rule is reaction\(Plan\)"),
    ("internal name", SENSED + "_plan(x) :- u.\n", "", [],
     r"AGENT:4:1: error: predicate names starting with '_' are reserved"),
    ("sensing a reserved predicate", "#external desire(a, 1).\n", "", [],
     r"AGENT:1:1: error: desire/2 is reserved and cannot be sensed"),
    ("desire named like a belief", SENSED + "desire(obj, 1) :- u.\n", "", [],
     r"AGENT:4:8: error: the desire 'obj' is also the name of a belief predicate"),
    ("sensed atom defined by a rule", SENSED + "s(a) :- u.\n", "", [],
     r"AGENT:4:1: error: s/1 is sensed \(declared #external\), so no rule or fact may define"),
    ("negation through a cycle", "p :- not q.\nq :- not p.\n", "", [],
     r"AGENT:1:6: error: negation through a cycle: p/0 -> q/0 -> p/0"),
    ("choice rule", "{ p }.\n", "", [], r"AGENT:1:1: error: choice rules are not part"),
    ("#show", "#show p/0.\np.\n", "", [], r"AGENT:1:1: error: #show is not part of an agent"),
    ("script refused", '#script (python)\nopen("x", "w")\n#end.\n', "", [],
     r"AGENT:1:1: error: #script \(python\) blocks run code .* --allow-scripts"),
    ("percept outside the domain", SENSED, "s(a).\ns(zz).\n", [],
     r"PERCEPT:2:1: error: s\(zz\) is not a sensed atom of this agent"),
    ("unknown predicate in a percept", SENSED, "hasBall(me).\n", [],
     r"PERCEPT:1:1: error: hasBall\(me\) is not a sensed atom"),
    ("inadmissible percept", SENSED + ":- s(X), s(Y), X != Y.\n", "u.\ns(a).\ns(b).\n", [],
     r"PERCEPT:2:1: error: PERCEPT is not an admissible percept: it violates the constraint at "
     r"AGENT:4:1 .* with X=a, Y=b"),
    ("rule in a percept", SENSED, "s(a) :- u.\n", [],
     r"PERCEPT:1:1: error: a percept file holds sensed atoms as facts only"),
    ("variable in a percept", SENSED, "s(X).\n", [],
     r"PERCEPT:1:1: error: a percept is a ground atom"),
    ("running plan in a percept", SENSED, "running(go).\n", [],
     r"PERCEPT:1:1: error: the running plan is not sensed: pass it with --running"),
    ("syntax error in a percept", SENSED, "s(a\n", [], r"PERCEPT:2:1: error: syntax error"),
    ("running plan that is not a term", SENSED, "", ["--running", "go("],
     r"error: --running: 'go\(' is not a clingo term"),
    ("running plan the agent never proposes", SENSED, "", ["--running", "fly"],
     r"error: --running fly: not a plan this agent's rules can propose"),
    ("missing include", '#include "nowhere.lp".\n', "", [],
     r"AGENT:1:1: error: cannot read .*nowhere.lp \(included at AGENT:1:1\): no such file"),
    ("file including itself", '#include "agent.lp".\np.\n', "", [],
     r"AGENT:1:1: error: cyclic #include: AGENT -> .*agent.lp"),
]


def _run(argv: list[str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "bdi.cli", *argv], capture_output=True,
                          text=True, timeout=60)


@pytest.mark.parametrize(("name", "agent", "percept", "extra", "pattern"), CASES,
                         ids=[c[0] for c in CASES])
def test_bad_input_is_located(bdi, tmp_path: Path, name, agent, percept, extra, pattern) -> None:
    agent_file = tmp_path / "agent.lp"
    agent_file.write_text(agent)
    percept_file = tmp_path / "percept.lp"
    percept_file.write_text(percept)
    run = bdi("decide", str(agent_file), "--percept", str(percept_file), *extra)
    assert run.code == 2, run.out + run.err
    assert run.out == ""
    expected = pattern.replace("AGENT", re.escape(str(agent_file))).replace(
        "PERCEPT", re.escape(str(percept_file)))
    assert re.search(expected, run.err), run.err
    assert "Traceback" not in run.err


@pytest.mark.parametrize(("name", "argv", "pattern"), [
    ("missing agent file", ["decide", "nowhere.lp", "--percept", "p.lp"],
     r"^error: cannot read nowhere.lp: no such file"),
    ("directory as agent", ["decide", ".", "--percept", "p.lp"],
     r"^error: cannot read \.: it is a directory"),
    ("missing percept file", ["decide", "AGENT", "--percept", "nowhere.lp"],
     r"^error: cannot read nowhere.lp: no such file"),
    ("no percept option", ["decide", "AGENT"], r"error: the following arguments are required"),
    ("compile refuses a bad agent", ["compile", "BAD"], r"BAD:1:6: error: negation through"),
])
def test_bad_files_and_arguments(bdi, tmp_path: Path, name, argv, pattern) -> None:
    agent = tmp_path / "agent.lp"
    agent.write_text("p.\n")
    bad = tmp_path / "bad.lp"
    bad.write_text("p :- not q.\nq :- not p.\n")
    argv = [str(agent) if a == "AGENT" else str(bad) if a == "BAD" else a for a in argv]
    run = bdi(*argv)
    assert run.code == 2
    pattern = pattern.replace("BAD", re.escape(str(bad)))
    assert re.search(pattern, run.err, re.MULTILINE), run.err


def test_console_script_exits_2_without_traceback(tmp_path: Path) -> None:
    agent = tmp_path / "agent.lp"
    agent.write_text("p :- q(.\n")
    out = _run(["decide", str(agent), "--percept", str(agent)])
    assert out.returncode == 2
    assert out.stderr.startswith(f"{agent}:1:8: error: syntax error")
    assert "Traceback" not in out.stderr


def test_script_does_not_run_when_refused(bdi, tmp_path: Path) -> None:
    marker = tmp_path / "ran"
    agent = tmp_path / "agent.lp"
    agent.write_text(f'#script (python)\nopen({str(marker)!r}, "w").write("x")\n#end.\np.\n')
    for command in (["decide", str(agent), "--percept", str(agent)], ["compile", str(agent)]):
        assert bdi(*command).code == 2
    assert not marker.exists()


def test_a_bdi_error_crosses_a_process_boundary_whole() -> None:
    """Worker processes (the benchmarks', a tournament's) hand errors back pickled."""
    import pickle

    from bdi.errors import BdiError, Location

    exc = BdiError.single("ground", "too big", Location("a.lp", 3, 4))
    back = pickle.loads(pickle.dumps(exc))
    assert isinstance(back, BdiError)
    assert back.diagnostics == exc.diagnostics
    assert str(back) == str(exc)
