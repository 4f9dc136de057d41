"""The benchmark suite in a tiny configuration, so that `make bench` cannot rot: every section
runs and its figures have the shape the README table and bench/results.json rely on."""

from __future__ import annotations

import json
from pathlib import Path

from bdi.bench.suite import VARIANTS, BenchConfig, run, table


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
