"""`bdi match` as `make match` runs it: what the summary says and what the run folder holds."""

from __future__ import annotations

import gzip
import json
import re
from pathlib import Path


def test_match_with_a_run_folder(bdi, tmp_path: Path) -> None:
    out = tmp_path / "run"
    run = bdi("match", "--seed", "1", "--halves", "2", "--half-seconds", "2", "--out", str(out))
    assert run.code == 0, run.err
    text = run.out
    assert re.search(r"^Final score: paper \(blue\) \d+ - \d+ baseline \(yellow\)$", text, re.M)
    assert re.search(r"Restarts: \d+ kick-offs", text)
    # cycles, solved cycles, latency of every cycle and of the solved ones, per agent
    for agent in ("blue/0", "blue/3", "yellow/0", "yellow/3"):
        row = re.search(rf"^{agent}\s+\S+\s+120\s+(\d+)" + 4 * r"\s+(\d+\.\d+)" + "$", text, re.M)
        assert row, text
        solved, median, p99, solved_median, solved_p99 = map(float, row.groups())
        assert 0 < solved <= 120 and median <= p99 and solved_median <= solved_p99
    assert "blue (paper): desires justified" in text
    assert "blue: desires whose intention was selected" in text
    assert "blue: plans selected" in text and "guard" in text
    assert f"Trace: {out / 'trace.jsonl.gz'}" in text
    assert f"Recording: {out / 'match.rrd'}" in text and "rerun" in text
    assert (out / "match.rrd").stat().st_size > 0
    assert (out / "summary.txt").read_text().startswith("Final score:")
    with gzip.open(out / "trace.jsonl.gz", "rt") as f:
        header = json.loads(f.readline())
        first = json.loads(f.readline())
    assert header["trace"] == "bdi match" and header["faults"] == "none"
    assert {"percept", "justified", "applicable", "selected", "running", "action"} <= set(first)


def test_bad_match_arguments(bdi) -> None:
    run = bdi("match", "--blue", "nobody", "--half-seconds", "1")
    assert run.code == 2 and "no team 'nobody'" in run.err
    assert "shipped: baseline, paper, wall, zonal" in run.err
    run = bdi("match", "--faults", "drop=0.9", "--half-seconds", "1")
    assert run.code == 2 and "--faults 'drop=0.9'" in run.err


def test_a_role_is_compiled_again_only_when_a_file_it_read_changed(tmp_path: Path) -> None:
    """A process that plays many matches compiles each role once; an edit to the role or to
    a file it includes is read at the next match."""
    from bdi.match.loop import compiled_role

    common, role = tmp_path / "common.lp", tmp_path / "role.lp"
    common.write_text("#external near.\n")
    role.write_text('#include "common.lp".\ndesire(play, 1) :- near.\nintention(play, shoot).\n')
    first = compiled_role([str(role)], None)
    assert compiled_role([str(role)], None) is first
    common.write_text("#external near.\n#external far.\n")  # the included file changed
    second = compiled_role([str(role)], None)
    assert second is not first
    assert {sig[0] for sig in second.program.sensed_signatures} == {"near", "far"}
    assert compiled_role([str(role)], 100_000) is not second  # another ground limit
