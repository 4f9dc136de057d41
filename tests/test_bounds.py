"""Every command bounded, none crashes (issue: the same seed gives the same match on any
machine; every input ends in a located message): operator chains past what clingo survives,
runaway grounding, the Prolog reference that never answers, numeric options out of range, and
budgets that cover the whole cycle. Each case ends within 10 s with exit code 2 (for `check`,
rule-base errors are findings, exit 1) and leaves no process behind."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import clingo
import pytest

from bdi import paths
from bdi.compiler import compile_agent
from bdi.engine import Deliberator, Overrun
from bdi.engine.budget import WallClockBudget
from conftest import Run

STATUES = paths.ROOT / "tests" / "fixtures" / "teams" / "statues" / "roles"
EMPTY_PERCEPT = paths.ROOT / "tests" / "fixtures" / "broken" / "empty.lp"
BDI = [sys.executable, "-m", "bdi.cli"]


def children() -> set[int]:
    """The processes this one started that are still there."""
    mine = os.getpid()
    found = set()
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == mine and fields[0] != "Z":
            found.add(int(entry.name))
    return found


@pytest.fixture(autouse=True)
def leaves_no_process() -> Iterator[None]:
    before = children()
    yield
    deadline = time.monotonic() + 5
    while children() - before and time.monotonic() < deadline:
        time.sleep(0.05)
    assert children() - before == set()


def timed(run: Callable[..., Run], *argv: str) -> Run:
    start = time.monotonic()
    result = run(*argv)
    assert time.monotonic() - start < 10, f"{argv} took too long"
    return result


def as_team(tmp_path: Path, agent: Path) -> str:
    """A team whose keeper is ``agent`` and whose field players are statues."""
    roles = tmp_path / "team" / "roles"
    roles.mkdir(parents=True, exist_ok=True)
    (roles / "0-agent.lp").write_text(f'#include "{agent}".\n')
    for n in (1, 2, 3):
        (roles / f"{n}-statue.lp").write_text(f'#include "{STATUES / f"{n}-statue.lp"}".\n')
    return str(tmp_path / "team")


def argv(command: str, agent: Path, tmp_path: Path) -> list[str]:
    if command == "decide":
        return ["decide", str(agent), "--percept", str(EMPTY_PERCEPT)]
    if command == "compare":
        return ["compare", str(agent), "--cycles", "3"]
    if command == "match":
        return ["match", "--blue", as_team(tmp_path, agent), "--halves", "1",
                "--half-seconds", "0.5"]
    return [command, str(agent)]


HEADER = "#external u.\ndesire(d, 1) :- u.\nintention(d, go) :- u.\n"

# (name, the agent's text, the commands that must refuse it, and whether `check` finds it as a
# rule-base error, exit 1, rather than refusing the file as unreadable, exit 2)
EVERY = ("decide", "compile", "check", "compare", "match")
GROUNDING = ("decide", "check", "compare", "match")
CASES = [
    ("a chain of 30,000 additions", HEADER + "x(" + "+".join(["1"] * 30_000) + ").\n", EVERY,
     False),
    ("30,000 unary minus", HEADER + "x(" + "-" * 30_000 + "1).\n", EVERY, False),
    ("a chain of 30,000 products in a body", HEADER + "y :- u, X = " + "*".join(["2"] * 30_000)
     + ".\n", EVERY, False),
    ("a range of 100,000,000 facts", HEADER + "p(1..100000000).\n", GROUNDING, True),
    ("a 3000 x 3000 cross product", HEADER + "a(1..3000).\nq(X, Y) :- a(X), a(Y).\n",
     GROUNDING, True),
]


@pytest.mark.parametrize(("name", "text", "commands", "finding"), CASES,
                         ids=[c[0] for c in CASES])
def test_inputs_that_crashed_or_ran_away(bdi, tmp_path: Path, name: str, text: str,
                                         commands: tuple[str, ...], finding: bool) -> None:
    agent = tmp_path / "agent.lp"
    agent.write_text(text)
    for command in commands:
        run = timed(bdi, *argv(command, agent, tmp_path))
        out = run.err + run.out
        assert "Traceback" not in out and "internal error" not in out, (command, out)
        assert run.code == (1 if command == "check" and finding else 2), (command, out)
        assert f"{agent}:" in out, (command, out)  # located in the agent's file


def test_a_runaway_rule_is_named(bdi, tmp_path: Path) -> None:
    agent = tmp_path / "agent.lp"
    agent.write_text(HEADER + "a(1..500).\nq(X, Y) :- a(X), a(Y).\n")  # 250,000 rules
    run = timed(bdi, "decide", str(agent), "--percept", str(EMPTY_PERCEPT))
    assert f"{agent}:5:1: error: grounding this rule ran away" in run.err, run.err
    assert "q(X,Y) :- a(X); a(Y)." in run.err and "--ground-limit" in run.err
    run = timed(bdi, "decide", str(agent), "--percept", str(EMPTY_PERCEPT),
                "--ground-limit", "1000000")  # raised, it grounds
    assert run.code == 0, run.err


@pytest.mark.parametrize(("argv", "says"), [
    (["match", "--half-seconds", "nan"], "--half-seconds: nan is out of range"),
    (["match", "--half-seconds", "inf"], "--half-seconds: inf is out of range"),
    (["match", "--half-seconds", "0"], "--half-seconds: 0 is out of range (accepted: more than 0"),
    (["match", "--half-seconds", "-3"], "--half-seconds: -3 is out of range"),
    (["match", "--halves", "0"], "--halves: 0 is out of range (accepted: 1 to 10)"),
    (["match", "--seed", "-1"], "--seed: -1 is out of range (accepted: 0 to"),
    (["match", "--budget-ms", "-1"], "--budget-ms: -1 is out of range (accepted: 0 to"),
    (["match", "--budget-ms", "5", "--budget-conflicts", "5"], "give one budget"),
    (["compare", "--generated", "2", "--seed", "-5"], "--seed: -5 is out of range"),
    (["compare", "--generated", "2", "--cycles", "-5"], "--cycles: -5 is out of range"),
    (["decide", str(paths.EXAMPLES_DIR / "paper.lp"), "--percept", str(EMPTY_PERCEPT),
      "--running", "é"], "--running: 'é' is not a clingo term"),
    (["explain", "trace.jsonl", "--agent", "blue/1", "--cycle", "0"],
     "--cycle: 0 is out of range"),
])
def test_numbers_and_terms_out_of_range(bdi, argv: list[str], says: str) -> None:
    run = timed(bdi, *argv)
    assert run.code == 2 and says in run.err, run.err
    assert "Traceback" not in run.err and "internal error" not in run.err


# --------------------------------------------------------------------------- the reference

def nonterminating(tmp_path: Path, layers: int = 40) -> Path:
    """An agent whose Prolog translation derives each belief in 2^layers ways."""
    lines = ["#external t.", "#external l0(1..2).", "desire(d, 1) :- l40(1).",
             "intention(d, go) :- l40(1)."]
    for i in range(1, layers + 1):
        lines += [f"l{i}(X) :- l{i - 1}(X).", f"l{i}(X) :- l{i - 1}(X), t."]
    path = tmp_path / "slow.lp"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_the_reference_that_does_not_answer_is_stopped(bdi, tmp_path: Path) -> None:
    agent = nonterminating(tmp_path)
    run = timed(bdi, "compare", str(agent), "--cycles", "3", "--timeout", "2")
    assert run.code == 2, run.err
    assert f"{agent}:1:1: error: the reference did not answer within 2 s" in run.err, run.err


def test_the_reference_dies_with_its_parent(tmp_path: Path) -> None:
    """`bdi compare` killed by SIGTERM (or anything else) takes its swipl with it, and
    leaves no temporary folder behind."""
    agent = nonterminating(tmp_path)
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    parent = subprocess.Popen([*BDI, "compare", str(agent), "--timeout", "600"],
                              cwd=paths.ROOT, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL,
                              env={**os.environ, "TMPDIR": str(scratch)})
    deadline = time.monotonic() + 8
    swipl: set[int] = set()
    while not swipl and time.monotonic() < deadline:
        time.sleep(0.1)
        swipl = {int(p.name) for p in Path("/proc").iterdir() if p.name.isdigit()
                 and _parent_of(p) == parent.pid and _command(p).startswith("swipl")}
    assert swipl, "swipl did not start"
    time.sleep(0.5)  # it is computing now
    parent.send_signal(signal.SIGTERM)
    assert parent.wait(timeout=5) == 128 + signal.SIGTERM
    assert list(scratch.iterdir()) == []
    deadline = time.monotonic() + 5
    while any(Path(f"/proc/{pid}").exists() and _state(pid) != "Z" for pid in swipl) and \
            time.monotonic() < deadline:
        time.sleep(0.05)
    assert not any(Path(f"/proc/{pid}").exists() and _state(pid) != "Z" for pid in swipl)


def _parent_of(proc: Path) -> int:
    try:
        return int((proc / "stat").read_text().rsplit(")", 1)[1].split()[1])
    except (OSError, IndexError, ValueError):
        return -1


def _command(proc: Path) -> str:
    try:
        return Path((proc / "cmdline").read_bytes().split(b"\0")[0].decode()).name
    except OSError:
        return ""


def _state(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return "gone"


# --------------------------------------------------------------------------- budgets

def test_a_wall_clock_budget_covers_taking_the_percept(write) -> None:
    """A percept update that alone takes longer than the budget (tens of thousands of
    externals changing) is an overrun: the budget covers the whole cycle."""
    agent = compile_agent([write("#external s(1..60000).\ndesire(d, 1) :- s(1).\n"
                                 "intention(d, go) :- s(1).\n")])
    deliberator = Deliberator(agent, budget=WallClockBudget(0.002))
    everything = [clingo.Function("s", [clingo.Number(i)]) for i in range(1, 60_001)]
    with pytest.raises(Overrun):
        deliberator.cycle(everything, None)


def test_a_wall_clock_budget_covers_the_first_solve(write) -> None:
    """A first solve slower than the budget (here a propagator that takes 0.3 s: a stratified
    agent needs no search, so only a big program or a slow propagator makes a solve slow) is an
    overrun, not an answer."""

    class Slow(clingo.Propagator):
        def init(self, init: clingo.PropagateInit) -> None:
            init.check_mode = clingo.PropagatorCheckMode.Total

        def check(self, control: clingo.PropagateControl) -> None:
            time.sleep(0.3)

    agent = compile_agent([write(HEADER)])
    deliberator = Deliberator(agent, budget=WallClockBudget(0.05))
    deliberator.add_propagator(Slow())
    with pytest.raises(Overrun) as overrun:
        deliberator.cycle([clingo.Function("u")], None)
    assert "over its budget of 50.0 ms" in str(overrun.value)


def test_devices_are_refused_wherever_a_file_is_read(bdi, tmp_path: Path) -> None:
    """/dev/zero as a percept, included by a percept, or named as an agent's rule file by a
    trace's header: each a located refusal, at once."""
    paper = str(paths.EXAMPLES_DIR / "paper.lp")
    percept = tmp_path / "percept.lp"
    percept.write_text('#include "/dev/zero".\n')
    for given in ("/dev/zero", str(percept)):
        run = timed(bdi, "decide", paper, "--percept", given)
        assert run.code == 2 and "/dev/zero" in run.err and "not a regular file" in run.err
    trace = tmp_path / "trace.jsonl"
    trace.write_text('{"trace": "bdi match", "agents": {"blue/0": ["/dev/zero"]}}\n'
                     '{"agent": "blue/0", "cycle": 1, "frame": 0, "time": 0.0, '
                     '"percept": [], "was_running": null}\n')
    run = timed(bdi, "explain", str(trace), "--agent", "blue/0", "--cycle", "1")
    assert run.code == 2 and "/dev/zero" in run.err and "not a regular file" in run.err, run.err
