"""Recordings (read back with rerun's own reader) and `bdi explain` on a match trace."""

from __future__ import annotations

import json
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest
from rerun.chunk import RrdReader

from bdi.errors import BdiError
from bdi.match import Match, MatchOptions, play
from bdi.match.outputs import FrameText, MatchOutputs, OutputWriter
from bdi.symbols import SymbolText

FRAMES = 2 * 90  # two halves of three seconds at 30 fps


@pytest.fixture(scope="module")
def played(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    folder = tmp_path_factory.mktemp("match")
    record, trace = folder / "match.rrd", folder / "trace.jsonl"
    result = play(MatchOptions(seed=2, halves=2, half_seconds=3.0), trace=trace, record=record)
    assert result.frames == FRAMES
    return record, trace


def test_recording_holds_the_field_and_every_mind(played: tuple[Path, Path]) -> None:
    record, _ = played
    reader = RrdReader(record)
    (recording,) = reader.recordings()
    assert recording.application_id == "bdi-soccer"
    rows: Counter[str] = Counter()
    static: set[str] = set()
    timelines: dict[str, set[str]] = {}
    minds: list[str] = []
    for chunk in reader.stream():
        path = str(chunk.entity_path)
        if chunk.is_static:
            static.add(path)
            continue
        rows[path] += chunk.num_rows
        timelines.setdefault(path, set()).update(chunk.timeline_names)
        if path == "/minds/blue/1/mind":
            minds += [str(t) for t in chunk.to_record_batch().column("TextDocument:text")]
    # the field's markings and, apart, the sensorial sub-layer's zones; how to read a mind
    assert {"/field/lines", "/field/zones", "/guide"} <= static
    for team in ("blue", "yellow"):
        for n in range(4):
            robot = f"/field/robots/{team}/{n}"
            assert rows[robot] == 2 * FRAMES  # its outline and its mind as hover data
            assert rows[robot + "/trail"] == FRAMES
            assert rows[f"/field/labels/{team}/{n}"] == FRAMES
            assert rows[f"/minds/{team}/{n}/mind"] == FRAMES  # the whole mind, every cycle
            assert rows[f"/minds/{team}/{n}/log/decision"] == FRAMES
            assert rows[f"/minds/{team}/{n}/log/desires"] == FRAMES
            assert rows[f"/latency/{team}/{n}"] == FRAMES
            assert f"/latency/{team}/{n}" in static  # the series' name: "team/n"
            assert 0 < rows[f"/field/vision/robots/{team}/{n}"] <= FRAMES  # misses and drops
    assert rows["/field/ball"] == FRAMES
    importance = [p for p in rows if p.startswith("/importance/blue/1/")]
    assert importance and all(p in static for p in importance)  # named "blue/1 desire"
    assert rows["/events"] >= 2  # the kick-off of the second half, and half time at least
    for path, names in timelines.items():
        assert names == {"cycle", "sim_time"}, path
    # what the robot believed: its inferences and its percept, at every cycle
    assert len(minds) == FRAMES
    assert all("**infers**:" in m and "**perceives**:" in m and "tied" in m for m in minds)
    assert any("`seen(ball)`" in m.split("**perceives**")[0] for m in minds)


def test_recording_costs_nothing_unless_asked() -> None:
    """Without --record, a match does not even import rerun (nor the recorder)."""
    code = ("import sys; from bdi.match import MatchOptions, play; "
            "play(MatchOptions(seed=1, halves=1, half_seconds=0.5)); "
            "print(sorted(m for m in sys.modules if m.startswith(('rerun', 'bdi.recording'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


def test_trace_has_a_header_and_a_line_per_cycle_and_agent(played: tuple[Path, Path]) -> None:
    _, trace = played
    lines = [json.loads(line) for line in trace.read_text().splitlines()]
    header, records = lines[0], lines[1:]
    assert header["trace"] == "bdi match" and len(header["agents"]) == 8
    assert len(records) == 8 * FRAMES
    first = records[0]
    for key in ("frame", "time", "agent", "cycle", "percept", "justified", "applicable",
                "selected", "reaction", "was_running", "running", "sent", "status", "action"):
        assert key in first


def test_the_writer_process_writes_the_trace_the_match_would_write_itself(
        played: tuple[Path, Path], tmp_path: Path) -> None:
    """The trace's bytes do not depend on who wrote them: the same match, its frames handed
    to an OutputWriter in this process, gives the writer process's file byte for byte."""
    _, trace = played
    match = Match(MatchOptions(seed=2, halves=2, half_seconds=3.0))
    match.keep_records = True
    here = tmp_path / "here.jsonl"
    writer, frames = OutputWriter(here, match.trace_header(), None), FrameText(match.text)
    while not match.sim.finished:
        writer.frame(frames(match.step()))
    writer.close()
    assert here.read_bytes() == trace.read_bytes()


def test_a_writer_process_that_stops_is_an_error_of_the_match(tmp_path: Path) -> None:
    outputs = MatchOutputs()
    outputs.open(SymbolText(), tmp_path / "trace.jsonl", {"trace": "bdi match"})
    outputs._process.kill()
    with pytest.raises(BdiError, match="the writer of the trace and recording stopped"):
        outputs.close()


@pytest.mark.skipif(sys.platform != "linux", reason="pipe sizes are Linux's")
def test_the_pipe_to_the_writer_holds_batches_while_it_sends_columns() -> None:
    """The match's pipe to its writer is widened (to Linux's cap for a user, if lower), so that
    a few batches wait in it while the writer is busy instead of holding up the match."""
    import fcntl

    from bdi.match.outputs import PIPE_BYTES

    cap = int(Path("/proc/sys/fs/pipe-max-size").read_text())
    outputs = MatchOutputs()
    try:
        size = fcntl.fcntl(outputs._pipe.fileno(), fcntl.F_GETPIPE_SZ)
        assert size >= min(PIPE_BYTES, cap) and size > 1 << 16  # the default is 64 KiB
    finally:
        outputs.abandon()


def test_an_output_that_cannot_be_created_stops_its_writer_process(tmp_path: Path) -> None:
    outputs = MatchOutputs()
    with pytest.raises(BdiError, match="cannot be written"):
        outputs.open(SymbolText(), tmp_path, {"trace": "bdi match"})  # a folder, not a file
    assert outputs._process.poll() is not None


def test_an_output_that_cannot_be_written_is_said_before_the_match(bdi, tmp_path: Path,
                                                                   ) -> None:
    run = bdi("match", "--halves", "1", "--half-seconds", "1", "--trace", str(tmp_path))
    assert run.code == 2
    assert f"--trace {tmp_path}: cannot be written" in run.err
    assert "Played" not in run.out and "Traceback" not in run.err


def test_explain_says_why_the_plan_won(bdi, played: tuple[Path, Path]) -> None:
    _, trace = played
    records = [json.loads(line) for line in trace.read_text().splitlines()[1:]]
    record = next(r for r in records if r["agent"] == "blue/1" and r["selected"]
                  and len(r["applicable"]) > 1)
    run = bdi("explain", str(trace), "--agent", "blue/1", "--cycle", str(record["cycle"]))
    assert run.code == 0, run.err
    selected = record["selected"]
    assert f"Selected {selected['plan']}" in run.out
    assert selected["rule"].rsplit(":", 2)[0] in run.out
    assert "+ " in run.out and "selected" in run.out
    # every rule that did not win says why
    verdicts = [line for line in run.out.splitlines() if line.startswith("  - ")]
    assert verdicts and all(("lower importance" in v or "not applicable" in v
                             or "later rule" in v or "comes first" in v) for v in verdicts)


def test_explain_reports_a_failed_guard_literal_and_the_running_plan(bdi, write) -> None:
    from bdi.compiler import compile_agent
    from bdi.tools.explain import explain_text

    agent = compile_agent([write(
        "#external u.\n#external v.\ndesire(d, 5) :- u.\ndesire(e, 9) :- v.\n"
        "intention(d, a) :- u, not v.\nintention(d, b) :- u.\n"
        "intention(e, c) :- running(b).\nintention(d, z) :- u.\n")])
    record = {"agent": "blue/1", "cycle": 1, "frame": 0, "time": 0.0,
              "percept": ["u", "v"], "was_running": "a"}
    text = explain_text(agent, record)
    assert "Selected b (importance 5)" in text
    assert "intention a: not applicable: `not v` fails" in text
    assert "the running-plan precondition running(b) does not hold (running plan: a)" in text
    assert "intention z: applied (z at 5) at the same importance, but it is a later rule" in text


@pytest.mark.parametrize(("argv", "message"), [
    (["--agent", "blue/9", "--cycle", "1"], "no agent blue/9"),
    (["--agent", "blue/1", "--cycle", "100000"], "has no cycle 100000"),
])
def test_explain_bad_arguments(bdi, played: tuple[Path, Path], argv, message) -> None:
    _, trace = played
    run = bdi("explain", str(trace), *argv)
    assert run.code == 2 and message in run.err
