"""The benchmark suite in a tiny configuration, so that `make bench` cannot rot: every section
runs and its figures have the shape the README table and bench/results.json rely on."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from bdi.bench.suite import VARIANTS, BenchConfig, anchor_goals, run, table


def test_a_tiny_benchmark_run(tmp_path: Path) -> None:
    config = BenchConfig(cycles=20, warmup=5, fresh_cycles=5, sizes=(10,), scaling_cycles=10,
                         stability_cycles=2000, world_seconds=1.0, match_seconds=1.0,
                         tournament_pairs=1, tournament_half_seconds=1.0)
    results = run(config, say=lambda _: None)
    agents = results["agents"]
    assert "examples/paper" in agents and "paper/1-striker" in agents
    assert "baseline/0-keeper" in agents
    for entry in agents.values():
        assert set(entry["variants"]) == set(VARIANTS)
        for figure in entry["variants"].values():
            assert 0 < figure["median_ms"] <= figure["p99_ms"]
        assert entry["ratio_to_multishot"]["fresh-control"]["median"] > 1
    (point,) = results["scaling"]
    assert point["size"] == 10 and point["ground_s"] > 0 and isinstance(point["prolog"], dict)
    for anchor in ("prolog_tabled", "prolog_incremental"):
        assert point[anchor]["cycles"] == 10 and point[anchor]["inside"]["p99_ms"] > 0
    assert 1 < point["distinct_percepts"] <= 10
    assert results["stability"]["late"]["cycle"] == 2000
    assert results["speed"]["match_every_frame"] > 0 and results["speed"]["ssl_b_match"] > 0
    tournament = results["tournament"]
    assert tournament["matches"] == 2 and tournament["same_scores"]
    assert all(tournament["runs"][w]["matches_per_minute"] > 0 for w in ("0", "1", "2"))
    assert {g["goal"] for g in results["goals"]} >= {
        "multishot at least 10x faster than a fresh Control"}
    text = table(results)
    assert "paper/1-striker" in text and "Goals" in text and "Tournament throughput" in text
    json.dumps(results)  # what make bench writes


@pytest.mark.parametrize(("tabled", "incremental", "met"), [
    (10.0, 5.0, [True, True]), (5.0, 5.0, [False, True]), (20.0, 3.0, [True, False])])
def test_the_anchor_goals_at_1000_rules(tabled: float, incremental: float,
                                        met: list[bool]) -> None:
    """clingo's p99 at most 0.7x the tabled Prolog's and at most the incremental one's."""
    def figure(p99: float) -> dict[str, object]:
        return {"load_s": 1.0, "cycles": 500, "inside": {"median_ms": p99 / 2, "p99_ms": p99}}
    big = {"size": 1000, "multishot": {"median_ms": 2.0, "p99_ms": 4.0}, "distinct_percepts": 480,
           "prolog_tabled": figure(tabled), "prolog_incremental": figure(incremental)}
    found = anchor_goals(big)
    assert [g["met"] for g in found] == met
    assert found[0]["goal"] == ("multishot p99 at most 0.7x the tabled Prolog p99 on 1,000 rules "
                                "(varying percepts)")
    assert "480 distinct percepts" in found[1]["value"]
    big["prolog_incremental"] = "no cycle in 100 s"
    assert anchor_goals(big)[1] == {
        "goal": "multishot p99 at most 1.0x the incrementally tabled Prolog p99 on 1,000 rules "
                "(varying percepts)", "value": "4.0 ms; Prolog: no cycle in 100 s", "met": True}
