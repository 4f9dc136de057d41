"""Every command against broken rule files: the corpus in tests/fixtures/broken, and random
files from hypothesis. The answer is always a located message and exit code 2 (for ``check``,
rule-base errors that parse are findings: exit code 1, as its contract says), never a
traceback or an internal error. ``make soak`` runs the property tests with many more cases."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from bdi import paths

BROKEN = paths.ROOT / "tests" / "fixtures" / "broken"
CORPUS = sorted(BROKEN.glob("*.lp"))
STATUES = paths.ROOT / "tests" / "fixtures" / "teams" / "statues" / "roles"
EMPTY_PERCEPT = BROKEN / "empty.lp"
COMMANDS = ("decide", "compile", "check", "compare", "match")
#: parse fine but break a rule of the language: `bdi check` reports them as findings
CHECK_FINDINGS = {"reserved-wrong-arity.lp", "importance-at-the-edge.lp", "wrapping-sum.lp",
                  "wrapping-power.lp", "cyclic-const.lp", "duplicate-const.lp",
                  "running-domain-computed.lp", "running-domain-nested.lp"}


def argv_for(command: str, agent: Path, tmp_path: Path) -> list[str]:
    """The command line that feeds ``agent`` to ``command`` (for match: as the keeper of a
    team whose other robots are the statues)."""
    if command == "decide":
        return ["decide", str(agent), "--percept", str(EMPTY_PERCEPT)]
    if command == "compare":
        return ["compare", str(agent), "--cycles", "3"]
    if command == "match":
        roles = tmp_path / "team" / "roles"
        roles.mkdir(parents=True, exist_ok=True)
        (roles / "0-broken.lp").write_bytes(agent.read_bytes()) if agent.is_file() else None
        for n in (1, 2, 3):
            (roles / f"{n}-statue.lp").write_text(f'#include "{STATUES / f"{n}-statue.lp"}".\n')
        if not agent.is_file():  # a directory where the role file should be
            (roles / "0-broken.lp").mkdir(exist_ok=True)
        return ["match", "--blue", str(tmp_path / "team"), "--halves", "1",
                "--half-seconds", "0.5"]
    return [command, str(agent)]


def assert_refused(run, command: str, name: str) -> None:  # type: ignore[no-untyped-def]
    text = run.err + run.out
    assert "Traceback" not in text and "internal error" not in text, text
    expected = 1 if command == "check" and name in CHECK_FINDINGS else 2
    assert run.code == expected, text
    assert re.search(rf"{re.escape(name)}(:\d+:\d+)?: ", text) or \
        re.search(rf"{re.escape(name)}[: ]", text), text


def test_the_corpus_covers_the_listed_kinds() -> None:
    names = {p.stem for p in CORPUS}
    assert {"random-bytes", "truncated-rule", "unbalanced-parentheses", "unknown-directive",
            "enormous-integer", "deep-nesting", "unicode-names", "reserved-wrong-arity",
            "empty", "includes-itself", "hex-literal", "wrapping-sum", "wrapping-power",
            "importance-at-the-edge", "cyclic-const", "duplicate-const",
            "running-domain-computed", "running-domain-nested", "include-dev-zero",
            "include-dev-urandom"} <= names


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize("agent", CORPUS, ids=[p.name for p in CORPUS])
def test_broken_files(bdi, tmp_path: Path, command: str, agent: Path) -> None:
    run = bdi(*argv_for(command, agent, tmp_path))
    name = "0-broken.lp" if command == "match" else agent.name
    assert_refused(run, command, name)


@pytest.mark.parametrize("command", COMMANDS)
def test_a_directory_given_as_a_file(bdi, tmp_path: Path, command: str) -> None:
    folder = tmp_path / "folder.lp"
    folder.mkdir()
    run = bdi(*argv_for(command, folder, tmp_path))
    text = run.err + run.out
    assert run.code == 2 and "it is a directory" in text and "Traceback" not in text, text


@pytest.mark.parametrize(("percept", "says"), [
    ("hasBall(o7).\ntied.\n", r"PERCEPT:1:1: error: hasBall\(o7\) is not a sensed atom"),
    ("pos(farAway, left, me).\ntied.\n", r"PERCEPT:1:1: error: pos\(farAway,left,me\) is not"),
    ("", r"not an admissible percept: it violates the constraint at .*sensorial.lp"),
    ("tied.\nhasBall(me).\n", r"not an admissible percept"),
    ("tied.\nwinning.\n", r"not an admissible percept"),
])
def test_bad_percepts_for_a_team_agent(bdi, tmp_path: Path, percept: str, says: str) -> None:
    path = tmp_path / "percept.lp"
    path.write_text(percept)
    striker = str(paths.TEAMS_DIR / "paper" / "roles" / "1-striker.lp")
    run = bdi("decide", striker, "--percept", str(path))
    assert run.code == 2 and "Traceback" not in run.err
    assert re.search(says.replace("PERCEPT", re.escape(str(path))), run.err), run.err


# --------------------------------------------------------------------------- properties

TOKENS = ["p", "q(X)", "r(a,b)", "X", "Y", "1", "-3", "2147483648", ":-", ",", ".", "(", ")",
          "not", "#external", "#include", "#show", "#const", "#script", "desire", "intention",
          "reaction", "running", "{", "}", ";", ":", "=", "!=", "<", "+", "..", "\"s\"", "%",
          "\n", " ", "é", "#count", "#program", "_x", "|", "@f", "&"]

texts = st.one_of(
    st.lists(st.sampled_from(TOKENS), max_size=40).map(" ".join),
    st.text(max_size=120),
    st.binary(max_size=200),
)


def paper_prefix(n: int) -> bytes:
    data = (paths.EXAMPLES_DIR / "paper.lp").read_bytes()
    return data[: n % (len(data) + 1)]


@settings(suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(content=st.one_of(texts, st.integers(0, 10_000).map(paper_prefix)),
       command=st.sampled_from(("decide", "compile", "check")))
def test_any_file_gets_an_answer(bdi, tmp_path: Path, content: str | bytes,
                                 command: str) -> None:
    """Random token soup, random text, random bytes, and the paper's agent cut anywhere: a
    valid program is answered normally, anything else with a located message; never a
    traceback or an internal error."""
    agent = tmp_path / "random.lp"
    agent.write_bytes(content if isinstance(content, bytes) else content.encode("utf-8"))
    run = bdi(*argv_for(command, agent, tmp_path))
    text = run.err + run.out
    assert "Traceback" not in text and "internal error" not in text, text
    assert run.code in (0, 1, 2), text
    if run.code == 2:
        assert "random.lp" in text or "error:" in text, text
    assert not (tmp_path / "ran").exists()  # no #script ran


# Hostile inputs: long operator chains, huge ranges and cross products, special files. The
# grounding limit is lowered so that a runaway rule is caught in a fraction of a second.
OPERATORS = ["+", "-", "*", "/", "\\", "**", "&", "?", "^"]
hostile = st.one_of(
    st.builds(lambda op, n: f"x({op.join(['1'] * n)}).", st.sampled_from(OPERATORS),
              st.integers(2, 30_000)),
    st.builds(lambda n: "x(" + "-" * n + "1).", st.integers(1, 30_000)),
    st.builds(lambda n: f"p(1..{n}).", st.integers(1, 2**31 - 1)),
    st.builds(lambda n, k: f"a(1..{n}). q({','.join(f'X{i}' for i in range(k))}) :- "
              + ", ".join(f"a(X{i})" for i in range(k)) + ".",
              st.integers(1, 5_000), st.integers(1, 4)),
    st.builds(lambda v: f"x({v}).", st.one_of(
        st.integers(-(2**40), 2**40).map(str),
        st.builds(lambda a, b, op: f"{a}{op}{b}", st.integers(0, 2**31 - 1),
                  st.integers(0, 40), st.sampled_from(["+", "*", "**", "-"])),
        st.integers(0, 2**48).map(hex))),
    st.sampled_from(['#include "/dev/zero".', '#include "/dev/urandom".',
                     '#include "/dev/null".', '#include "FIFO".', '#include "/proc".']),
)


@settings(suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(rule=hostile, command=st.sampled_from(("decide", "compile", "check")))
def test_hostile_files_get_an_answer(bdi, tmp_path: Path, rule: str, command: str) -> None:
    """Each hostile rule inside a small valid agent: an answer (exit 0 to 2) in seconds, and a
    located message when it is refused; never a crash, a hang or an internal error."""
    import os
    import time

    fifo = tmp_path / "FIFO"
    if not fifo.exists():
        os.mkfifo(fifo)
    agent = tmp_path / "hostile.lp"
    agent.write_text("#external u.\ndesire(d, 1) :- u.\nintention(d, go) :- u.\n"
                     + rule.replace('"FIFO"', f'"{fifo}"') + "\n")
    start = time.monotonic()
    run = bdi(*argv_for(command, agent, tmp_path), "--ground-limit", "20000")
    text = run.err + run.out
    assert time.monotonic() - start < 10, rule[:80]
    assert "Traceback" not in text and "internal error" not in text, text
    assert run.code in (0, 1, 2), text
    if run.code == 2:
        assert "hostile.lp:" in text, text
