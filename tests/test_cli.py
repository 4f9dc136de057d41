"""What a new user meets at the command line: conventions, messages that say what is wrong,
explain that never contradicts its trace, progress on a terminal (one test per point of the
issue that asked for them)."""

from __future__ import annotations

import fcntl
import json
import os
import pty
import struct
import subprocess
import sys
import termios
from pathlib import Path

import pytest

from bdi import paths
from conftest import EXAMPLE1, PAPER

BDI = [sys.executable, "-m", "bdi"]


# --------------------------------------------------------------------------- explain and traces

@pytest.fixture(scope="module")
def overrunning(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A traced match in which blue/1 stalls on every solve: every cycle an overrun."""
    folder = tmp_path_factory.mktemp("overrun")
    run = subprocess.run([*BDI, "match", "--halves", "1", "--half-seconds", "1", "--faults",
                          "stall=blue/1:1", "--out", str(folder / "run")], cwd=paths.ROOT,
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    return folder / "run"


def test_explain_says_an_overrun_is_what_happened(bdi, overrunning: Path) -> None:
    """A cycle whose trace records an overrun is explained as one, never as a selection; a run
    folder stands for its trace."""
    run = bdi("explain", str(overrunning), "--agent", "blue/1", "--cycle", "5")
    assert run.code == 0, run.err
    assert "The deliberation overran its budget (1000 conflicts)" in run.out
    assert "Selected" not in run.out


def test_explain_refuses_rules_changed_since_the_match(bdi, tmp_path: Path) -> None:
    team = tmp_path / "team"
    roles = team / "roles"
    roles.mkdir(parents=True)
    for role in (paths.TEAMS_DIR / "baseline" / "roles").glob("*.lp"):
        (roles / role.name).write_text(role.read_text().replace('"../common.lp"',
                                       f'"{paths.TEAMS_DIR / "baseline" / "common.lp"}"'))
    trace = tmp_path / "trace.jsonl"
    assert bdi("match", "--blue", str(team), "--halves", "1", "--half-seconds", "1",
               "--trace", str(trace)).code == 0
    assert bdi("explain", str(trace), "--agent", "blue/1", "--cycle", "3").code == 0
    chaser = roles / "1-chaser.lp"
    chaser.write_text(chaser.read_text().replace("desire(play, 1)", "desire(play, 9)"))
    run = bdi("explain", str(trace), "--agent", "blue/1", "--cycle", "3")
    assert run.code == 2 and "was played with other rules than those on disk" in run.err
    assert "1-chaser.lp (played with sha256" in run.err, run.err


@pytest.mark.parametrize(("name", "says"), [
    ("match.rrd", "a rerun recording, not a trace"),
    ("nowhere", "no such file"),
])
def test_explain_says_what_a_wrong_file_is(bdi, tmp_path: Path, name: str, says: str) -> None:
    if name.endswith(".rrd"):
        (tmp_path / name).write_bytes(b"RRF2" + bytes(60))
    run = bdi("explain", str(tmp_path / name), "--agent", "blue/1", "--cycle", "1")
    assert run.code == 2 and says in run.err, run.err


# --------------------------------------------------------------------------- scripts

def test_a_permitted_script_runs_and_a_refused_one_does_not(bdi, tmp_path: Path) -> None:
    marker = tmp_path / "ran"
    agent = tmp_path / "scripted.lp"
    agent.write_text(f'''#script (python)
import clingo
def double(x):
    open("{marker}", "w").write("yes")
    return clingo.Number(x.number * 2)
#end.
#external u.
value(@double(21)).
desire(d, 1) :- u, value(42).
intention(d, go) :- u.
''')
    percept = tmp_path / "u.lp"
    percept.write_text("u.\n")
    run = bdi("decide", str(agent), "--percept", str(percept))
    assert run.code == 2 and "refused unless --allow-scripts" in run.err
    assert not marker.exists()
    run = bdi("decide", "--allow-scripts", str(agent), "--percept", str(percept))
    assert run.code == 0, run.err
    assert json.loads(run.out)["selected"]["plan"] == "go" and marker.read_text() == "yes"
    lua = tmp_path / "lua.lp"
    lua.write_text("#script (lua)\nfunction f() return 1 end\n#end.\n#external u.\n")
    run = bdi("decide", "--allow-scripts", str(lua), "--percept", str(percept))
    assert run.code == 2 and "built without Lua" in run.err


# --------------------------------------------------------------------------- progress

def on_a_terminal(argv: list[str]) -> str:
    """What a command writes when its standard error is a terminal."""
    leader, follower = pty.openpty()
    fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))  # 100 columns
    process = subprocess.Popen(argv, cwd=paths.ROOT, stdout=subprocess.DEVNULL,
                               stderr=follower, stdin=subprocess.DEVNULL)
    os.close(follower)
    chunks = []
    while True:
        try:
            chunk = os.read(leader, 4096)
        except OSError:
            break
        if not chunk:
            break
        chunks.append(chunk)
    process.wait(timeout=120)
    os.close(leader)
    return b"".join(chunks).decode("utf-8", "replace")


def test_progress_on_a_terminal_and_not_elsewhere(bdi) -> None:
    match = [*BDI, "match", "--halves", "1", "--half-seconds", "2"]
    assert "paper v baseline, seed 0" in on_a_terminal(match)
    assert "paper v baseline" not in on_a_terminal([*match, "--quiet"])
    run = subprocess.run(match, cwd=paths.ROOT, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0 and "paper v baseline" not in run.stderr


# --------------------------------------------------------------------------- conventions

def test_python_m_bdi_and_version() -> None:
    run = subprocess.run([*BDI, "--version"], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0 and run.stdout.startswith("bdi 0.1.0 (clingo 5.8.3)")


def test_standard_input_for_an_agent_and_for_a_percept(bdi, monkeypatch) -> None:
    import io

    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(Path(EXAMPLE1).read_bytes())))
    run = bdi("decide", PAPER, "--percept", "-")
    assert run.code == 0 and json.loads(run.out)["selected"]["plan"] == "goto(opPenArea,right)"
    broken = b"#external u.\ndesire(d, 1) :- u\nintention(d, go) :- u.\n"
    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(broken)))
    run = bdi("decide", "-", "--percept", EXAMPLE1)
    assert run.code == 2 and run.err.startswith("<stdin>:3:1: error:"), run.err
    assert "the statement that ends at line 2 may lack its final period" in run.err


def test_an_unknown_option_gets_the_subcommand_usage(bdi) -> None:
    run = bdi("match", "--no-such-option")
    assert run.code == 2 and run.err.startswith("usage: bdi match")
    assert "unrecognized arguments: --no-such-option" in run.err


@pytest.mark.parametrize("league, players", [("paper", "5"), ("paper", "2"), ("ssl-b", "7")])
def test_players_outside_the_leagues_range_are_refused(bdi, league: str, players: str) -> None:
    run = bdi("match", "--league", league, "--players", players)
    assert run.code == 2, run.err
    assert f"--players {players}: the {league} league plays" in run.err


def test_help_shows_defaults_ranges_and_the_faults(bdi) -> None:
    run = bdi("match", "--help")
    text = " ".join(run.out.split())
    for shown in ("(default: 0)", "(default: 2; 1 to 10)", "(default: 300)",
                  "(paper: 3 or 4, default 4; ssl-b: 3 to 6, default 6)",
                  "drop=P a vision frame is lost with probability P (0 to 0.5)",
                  "stall=TEAM/N:P", "(default in a simulated match: 1,000; 0: unbounded)"):
        assert shown in text, shown


def test_make_help_lists_every_target_and_match_takes_a_seed() -> None:
    targets = {"help", "setup", "test", "check", "match", "compare", "mutants", "bench",
               "soak", "lint", "clean"}
    run = subprocess.run(["make", "-s", "help"], cwd=paths.ROOT, capture_output=True,
                         text=True, timeout=60)
    listed = {line.split()[1] for line in run.stdout.splitlines() if line.strip()}
    assert targets <= listed, run.stdout
    dry = subprocess.run(["make", "-n", "match", "SEED=7"], cwd=paths.ROOT,
                         capture_output=True, text=True, timeout=60)
    assert "--seed 7" in dry.stdout and "seed7" in dry.stdout


@pytest.mark.parametrize("module", ["bdi.soak", "bdi.tools.generate", "bdi.bench",
                                    "bdi.tools.mutants"])
def test_every_module_main_has_help(module: str) -> None:
    run = subprocess.run([sys.executable, "-m", module, "--help"], capture_output=True,
                         text=True, timeout=60)
    assert run.returncode == 0 and "usage:" in run.stdout, run.stderr


# --------------------------------------------------------------------------- messages

def test_a_folder_without_roles_is_not_a_team(bdi, tmp_path: Path) -> None:
    (tmp_path / "noroles").mkdir()
    (tmp_path / "noroles" / "common.lp").write_text("p.\n")
    (tmp_path / "empty" / "roles").mkdir(parents=True)
    run = bdi("match", "--blue", str(tmp_path / "noroles"), "--half-seconds", "1")
    assert run.code == 2 and "is not a team: it has no roles/ folder" in run.err
    run = bdi("match", "--blue", str(tmp_path / "empty"), "--half-seconds", "1")
    assert run.code == 2 and "holds no <number>-<role>.lp file" in run.err
    assert "shipped: baseline, paper, wall, zonal)" in run.err


def test_a_percept_outside_a_declared_domain_names_the_argument(bdi, tmp_path: Path) -> None:
    percept = tmp_path / "percept.lp"
    percept.write_text("pos(nowhere, left, me).\ntied.\n")
    striker = str(paths.TEAMS_DIR / "paper" / "roles" / "1-striker.lp")
    run = bdi("decide", striker, "--percept", str(percept))
    assert run.code == 2
    assert (f"{percept}:1:1: error: pos(nowhere,left,me) is not a sensed atom of this agent: "
            "its argument 1, nowhere, is outside the domain of pos/3 (there: middle, myArea,"
            in run.err), run.err


def test_decide_and_check_name_rules_alike(bdi) -> None:
    """Both as path:line:col."""
    decided = json.loads(bdi("decide", PAPER, "--percept", EXAMPLE1).out)
    assert decided["selected"]["rule"].endswith(":69:1")
    checked = bdi("check", PAPER).out
    assert f"{PAPER}:67:1: warning:" in checked  # idle-percept, at the first intention rule


def test_a_trace_into_a_missing_folder_is_refused(bdi, tmp_path: Path) -> None:
    run = bdi("match", "--half-seconds", "1", "--trace", str(tmp_path / "nowhere" / "t.jsonl"))
    assert run.code == 2 and "does not exist (--out DIR makes a run folder)" in run.err
    assert not (tmp_path / "nowhere").exists()
