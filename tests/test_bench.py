"""The benchmark suite in a tiny configuration, so that `make bench` cannot rot: every section
runs and its figures have the shape the README table and bench/results.json rely on."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from clingo import Function, Symbol

from bdi.bench import suite
from bdi.bench.common import interleaved_times
from bdi.bench.floor import BareClingo, SparseAssumptions
from bdi.bench.suite import VARIANTS, BenchConfig, anchor_goals, run, table
from bdi.compiler import compile_agent
from bdi.engine import Deliberator
from bdi.engine.solve import read_model


def test_a_tiny_benchmark_run(tmp_path: Path) -> None:
    config = BenchConfig(cycles=20, warmup=5, fresh_cycles=5, sizes=(10,), scaling_cycles=10,
                         stability_cycles=2000, world_seconds=1.0, match_seconds=1.0,
                         speed_rounds=2, tournament_pairs=1, tournament_half_seconds=1.0)
    results = run(config, say=lambda _: None)
    agents = results["agents"]
    assert "examples/paper" in agents and "paper/1-striker" in agents
    assert "baseline/0-keeper" in agents
    for entry in agents.values():
        assert set(entry["variants"]) == set(VARIANTS)
        for figure in entry["variants"].values():
            assert 0 < figure["median_ms"] <= figure["p99_ms"]
        assert entry["ratio_to_multishot"]["fresh-control"]["median"] > 1
        assert entry["variants"]["multishot-sparse"]["fallbacks"] >= 0
    assert results["team_per_frame"]["both"]["sum_p99_ms"] == pytest.approx(
        results["team_per_frame"]["paper"]["sum_p99_ms"]
        + results["team_per_frame"]["baseline"]["sum_p99_ms"], abs=1e-3)
    ssl = results["ssl_agents"]
    assert len(ssl["agents"]) == 12 and "baseline/5-chaser" in ssl["agents"]
    assert ssl["sum_p99_ms"] == pytest.approx(
        sum(a["multishot-aggregate"]["p99_ms"] for a in ssl["agents"].values()), abs=1e-3)
    (point,) = results["scaling"]
    assert point["size"] == 10 and point["ground_s"] > 0 and isinstance(point["prolog"], dict)
    for anchor in ("prolog_tabled", "prolog_incremental"):
        assert point[anchor]["cycles"] == 10 and point[anchor]["inside"]["p99_ms"] > 0
    assert 1 < point["distinct_percepts"] <= 10
    assert results["stability"]["late"]["cycle"] == 2000
    speed = results["speed"]
    assert speed["match_every_frame"] > 0 and speed["ssl_b_match"] > 0
    assert speed["traced_recorded_to_world"] > 0 and speed["traced_to_world"] > 0
    # every speed is the fastest of its runs, one run a round; the ratios are the fastest's
    assert speed["rounds"] == 2
    for key, runs in speed["runs"].items():
        assert len(runs) == 2 and speed[key] == pytest.approx(max(runs), abs=0.051), key
    assert speed["traced_to_world"] == pytest.approx(
        speed["match_traced"] / speed["world_standing"], abs=0.001)
    assert 0 < speed["kickoff_s"] < 60
    # the floor: the same match's world and solves alone are faster than the match, and the
    # world it drove is slower than the world standing still
    assert speed["match_reuse_models"] < speed["match_floor"] < speed["match_own_world"]
    assert speed["match_own_world"] < speed["world_standing"] and speed["floor_solves"] > 0
    tournament = results["tournament"]
    assert tournament["matches"] == 2 and tournament["same_scores"]
    assert all(tournament["runs"][w]["matches_per_minute"] > 0 for w in ("0", "1", "2"))
    assert {g["goal"] for g in results["goals"]} >= {
        "multishot at least 10x faster than a fresh Control",
        "the engine's cycle at most 1.10x clingo's bare assign + solve + read on the same "
        "program (medians, every agent of both leagues)",
        "8 agents (both teams) deliberate in under 1/6 of a 60 Hz frame (2.78 ms, summed p99)",
        "a 6-against-6 ssl-b match at least 5x real time"}
    text = table(results)
    assert "paper/1-striker" in text and "Goals" in text and "Tournament throughput" in text
    # what the machine was during each part is in the results and under the table's title
    parts = {"agents", "ssl_agents", "scaling", "stability", "speed", "tournament"}
    assert set(results["machine_by_part"]) == parts and "The machine by part" in text
    # probed between agents and rounds too, not only at each part's start and end
    probes = {part: m["probes"] for part, m in results["machine_by_part"].items()}
    # (at the start and end, and between two agents or rounds)
    assert probes["agents"] == 2 + len(agents) - 1 and probes["speed"] == 2 + 1, probes
    assert all(m["fastest_pace_ms"] <= m["pace_ms"] for m in results["machine_by_part"].values())
    # every goal names the parts of the bench its figures come from
    assert all(goal["parts"] and set(goal["parts"]) <= parts for goal in results["goals"])
    assert "its floor, an executive layer that costs nothing" in text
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
    big["prolog_incremental"] = "failed: the reference did not answer within 10 s"
    assert not anchor_goals(big)[1]["met"]  # a failure is no figure, and meets no goal
    # one slow cycle (a tabled program's first fills its tables) is no p99 of the replay
    big["prolog_tabled"] = {"load_s": 1.0, "cycles": 1,
                            "inside": {"median_ms": 50.0, "p99_ms": 50.0}}
    assert anchor_goals(big)[0] == {
        "goal": "multishot p99 at most 0.7x the tabled Prolog p99 on 1,000 rules "
                "(varying percepts)",
        "value": "not measured on the replay: the tabled Prolog timed on 1 cycle(s) only, 50 ms",
        "met": False}


@pytest.mark.parametrize(("cycle_s", "slow"), [
    ([1.5, 0.01], True),     # a first cycle over 1 s: one cycle is the figure
    ([0.3, 0.05], False),    # a slow first (tables filled), a warm second: 500 x 0.05 = 25 s
    ([0.05, 0.15], True),    # a warm second that would make the replay 75 s, over half of 100
])
def test_a_reference_too_slow_to_replay_is_judged_on_its_warm_cycle(
        monkeypatch: pytest.MonkeyPatch, cycle_s: list[float], slow: bool) -> None:
    clock = [0.0]
    monkeypatch.setattr(suite.time, "perf_counter", lambda: clock[0])

    class Reference:
        def __init__(self) -> None:
            self.cycles = iter(cycle_s)

        def deliberate(self, *_: object) -> None:
            clock[0] += next(self.cycles)

    replay = [((), None)] * 500
    assert suite._slow_cycles(Reference(), replay, 100.0) is slow  # type: ignore[arg-type]


ADMISSIBLE = """
% one zone for the ball, always: a percept without one is inadmissible
#external zone(Z) : z(Z).
z(a; b).
:- not zone(a), not zone(b).
desire(play, 1) :- zone(a).
intention(play, kick).
"""


@pytest.mark.parametrize(("percept", "fallbacks"), [
    ([Function("zone", [Function("a")])], 0),  # what the engine solves
    ([Function("zone", [Function("b")])], 0),
    ([], 1),  # no zone: the free atoms let the solver make one true, the engine has no model
])
def test_the_floor_and_the_sparse_lever_solve_what_the_engine_does(
        tmp_path: Path, percept: list[Symbol], fallbacks: int) -> None:
    path = tmp_path / "agent.lp"
    path.write_text(ADMISSIBLE)
    agent = compile_agent([str(path)])
    bare, sparse = BareClingo(agent), SparseAssumptions(agent)
    shown = bare.deliberate(percept, None)
    deliberation = sparse.deliberate(percept, None)
    assert sparse.fallbacks == fallbacks
    if fallbacks == 0:
        engine = Deliberator(agent).deliberate(percept, None)
        assert deliberation == engine
        assert read_model(shown) == engine
    else:
        assert shown == []  # no model where the engine finds none


def test_interleaved_steps_take_turns_on_each_cycle() -> None:
    """Every step runs on each cycle, and the turn rotates: each step is first, second, ...
    equally often (the second of two back-to-back runs measures faster)."""
    calls: list[tuple[str, int]] = []
    names = ("engine", "floor", "prolog")
    steps = {name: (lambda i, n=name: calls.append((n, i))) for name in names}
    times = interleaved_times(steps, range(3, 9))
    assert calls == [("engine", 3), ("floor", 3), ("prolog", 3),
                     ("floor", 4), ("prolog", 4), ("engine", 4),
                     ("prolog", 5), ("engine", 5), ("floor", 5),
                     ("engine", 6), ("floor", 6), ("prolog", 6),
                     ("floor", 7), ("prolog", 7), ("engine", 7),
                     ("prolog", 8), ("engine", 8), ("floor", 8)]
    places = {name: [calls[3 * k: 3 * k + 3].index((name, 3 + k)) for k in range(6)]
              for name in names}
    assert all(sorted(p) == [0, 0, 1, 1, 2, 2] for p in places.values())
    assert {name: len(t) for name, t in times.items()} == {name: 6 for name in names}
    assert all(t >= 0 for spent in times.values() for t in spent)


@pytest.mark.parametrize(("before", "after", "expected"), [
    # user nice system idle iowait irq softirq steal: 200 ticks pass, 50 of them stolen
    ("cpu  100 0 50 800 0 0 0 50 0 0\ncpu0 1 2 3\n", "cpu  200 0 50 850 0 0 0 100 0 0\n", 0.25),
    ("cpu  100 0 50 800 0 0 0 50\n", "cpu  100 0 50 800 0 0 0 50\n", None),  # no time passed
    ("cpu  1 2 3\n", "cpu  1 2 3\n", None),  # a kernel that does not count steal time
    (None, None, None),  # no /proc/stat
])
def test_what_the_machine_was_while_a_part_ran(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, before: str | None, after: str | None,
        expected: float | None) -> None:
    from bdi.bench import common

    stat = tmp_path / "stat"
    monkeypatch.setattr(common, "PROC_STAT", stat)
    if before is not None:
        stat.write_text(before)
    seen: dict[str, dict[str, float]] = {}
    with common.watched(seen, "part"):
        if after is not None:
            stat.write_text(after)
    assert seen["part"].get("stolen") == expected and seen["part"]["pace_ms"] > 0
    assert seen["part"]["probes"] == 2  # at the start and at the end


#: the machine of the run of 2026-12-22, 01:27 UTC: slowed for the first three parts
MACHINE = {"agents": {"pace_ms": 77.2, "stolen": 0.02}, "ssl_agents": {"pace_ms": 82.7},
           "scaling": {"pace_ms": 80.2}, "stability": {"pace_ms": 33.2},
           "speed": {"pace_ms": 32.4}, "tournament": {"pace_ms": 30.8}}


@pytest.mark.parametrize(("machine", "parts", "expected"), [
    (MACHINE, ["agents", "ssl_agents"], ("ssl_agents", 2.69)),  # the slower of the two
    (MACHINE, ["scaling"], ("scaling", 2.6)),
    (MACHINE, ["speed"], None),  # 1.05x the fastest: within SLOWED
    (MACHINE, ["stability"], None),
    ({"agents": {"pace_ms": 70.0}, "speed": {"pace_ms": 70.0}}, ["agents"], None),  # even
    ({}, ["agents"], None),  # a run without the machine's figures
    ({"speed": {"pace_ms": 30.0}}, ["agents"], None),  # a part the run did not watch
    # slowed inside one part: its probes between agents saw it, its start and end did not
    ({"agents": {"pace_ms": 77.0, "fastest_pace_ms": 30.8},
      "speed": {"pace_ms": 33.0, "fastest_pace_ms": 32.0}}, ["agents"], ("agents", 2.5)),
])
def test_a_goal_measured_on_a_slowed_machine_says_so(
        machine: dict[str, dict[str, float]], parts: list[str],
        expected: tuple[str, float] | None) -> None:
    from bdi.bench.suite import slowed_during, verdict_line

    slowed = slowed_during(machine, parts)
    if expected is None:
        assert slowed is None
        return
    assert slowed is not None and (slowed["part"], slowed["factor"]) == expected
    assert slowed["fastest_pace_ms"] == 30.8
    line = verdict_line({"goal": "a goal", "value": "2.0x", "met": False, "slowed": slowed})
    assert line == (f"  [missed] a goal: 2.0x (on a slowed machine: during {expected[0]} its "
                    f"loop took up to {slowed['pace_ms']:g} ms, {expected[1]:g}x the run's fastest "
                    "30.8)")


def test_a_goal_of_no_part_of_the_bench_is_an_error() -> None:
    from bdi.bench.suite import goal_parts

    assert goal_parts("a 6-against-6 ssl-b match at least 5x real time") == ["speed"]
    with pytest.raises(ValueError, match="GOAL_PARTS"):
        goal_parts("a goal nobody measures")
