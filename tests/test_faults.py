"""Faults in the world and in the agents: matches keep playing, counters say what happened,
and a seed still gives the same trace. (The full version is ``make soak``.)"""

from __future__ import annotations

from pathlib import Path

import clingo
import numpy as np
import pytest

from bdi.engine import SolveWatchdog
from bdi.errors import BdiError
from bdi.match import Match, MatchOptions, fault_counters, play
from bdi.match.faults import Faults, StallFault
from bdi.soak import SoakConfig, cpu_burners, report, run
from soccersim import BLUE, YELLOW


@pytest.mark.parametrize(("spec", "expected"), [
    ("", Faults()),
    ("drop=0.5", Faults(drop=0.5)),
    ("miss=0.1, noise=4, delay=2", Faults(miss=0.1, noise=4.0, delay=2)),
    ("loss=0.2", Faults(loss=0.2)),
    ("unresponsive=blue/2@30", Faults(unresponsive=(("blue", 2, 30.0),))),
    ("unresponsive=blue/2@30+yellow/0", Faults(unresponsive=(("blue", 2, 30.0),
                                                             ("yellow", 0, 0.0)))),
    ("stall=yellow/1:0.05", Faults(stall=(("yellow", 1, 0.05),))),
])
def test_fault_specs(spec: str, expected: Faults) -> None:
    assert Faults.parse(spec) == expected


@pytest.mark.parametrize(("spec", "says"), [
    ("drop=0.9", "between 0.0 and 0.5"),
    ("loss=0.3", "between 0.0 and 0.2"),
    ("noise=x", "could not convert"),
    ("delay=1.5", "invalid literal"),
    ("smoke=1", "unknown fault"),
    ("unresponsive=red/1", "no robot 'red/1'"),
    ("unresponsive=blue/7", "no robot 'blue/7'"),
    ("stall=blue/1:2", "between 0 and 1"),
])
def test_bad_fault_specs_name_the_item(spec: str, says: str) -> None:
    with pytest.raises(BdiError) as caught:
        Faults.parse(spec)
    message = caught.value.diagnostics[0].message
    assert spec.split(",")[0] in message and says in message


def test_faults_make_the_world_worse() -> None:
    from soccersim.config import WorldConfig

    base = WorldConfig()
    world = Faults(drop=0.3, miss=0.2, noise=3, delay=2, loss=0.1).world(base)
    assert world.vision.drop_probability == 0.3 and world.vision.miss_probability == 0.2
    assert world.vision.position_noise == pytest.approx(3 * base.vision.position_noise)
    assert world.vision.delay_frames == base.vision.delay_frames + 2
    assert world.command.loss == 0.1


@pytest.mark.parametrize("seed", [11, 12, 13])
def test_matches_under_mixed_faults_end_with_a_score(seed: int) -> None:
    faults = Faults.mixed(seed)
    result = play(MatchOptions(seed=seed, halves=2, half_seconds=2.0, faults=faults))
    assert set(result.score) == {BLUE, YELLOW}
    counts = fault_counters(result)
    if faults.drop > 0.05:
        assert counts["vision_frames_dropped"] > 0
    if faults.stall:
        assert counts["overruns"] >= counts["stalls"]  # every stall overran its budget


def test_an_unresponsive_robot_ignores_its_commands() -> None:
    m = Match(MatchOptions(seed=2, halves=1, half_seconds=4.0,
                           faults=Faults(unresponsive=((BLUE, 1, 1.0),))))
    result = m.run()
    link = m.sim.commands.links[(BLUE, 1)].counters
    assert link.ignored > 0 and result.commands["ignored"] == link.ignored
    assert link.watchdog_stops >= 1  # it stopped on its own: nothing reached it


def test_an_overrun_keeps_the_running_plan() -> None:
    """Every solve of blue/1 stalls past its budget: it never gets a new plan, and keeps
    stepping the one it had."""
    m = Match(MatchOptions(seed=4, halves=1, half_seconds=30.0, budget_ms=20.0,
                           reuse_models=False))
    agent = m.agent(BLUE, 1)
    index = m.agents.index(agent)
    while agent.planner.running is None:
        m.step()
    running = agent.planner.running
    stall = StallFault(1.0, np.random.default_rng(0))
    stall.install(agent)
    for _ in range(5):
        report = m.step()
        step = report.steps[index]
        if agent.planner.running is None:
            break  # the plan ended by itself (succeeded or failed): nothing to keep
        assert step.cycle is None and step.problem.startswith("overrun")
        assert agent.planner.running == running
    # (a loaded machine may overrun a budget on its own too: at least every stall overran)
    assert stall.stalled >= 1 and agent.counters.overruns >= stall.stalled
    m.close()


def test_the_watchdog_interrupts_a_runaway_solve() -> None:
    """A solve that would take minutes (13 pigeons, 12 holes) is stopped near its deadline."""
    import time

    from bdi.engine.solve import solve

    control = clingo.Control()
    control.add("base", [], "p(1..13). h(1..12). 1 { in(P, H) : h(H) } 1 :- p(P). "
                            ":- in(P, H), in(Q, H), P < Q.")
    control.ground([("base", [])])
    watchdog = SolveWatchdog()
    start = time.perf_counter()
    _, result = solve(control, deadline=start + 0.05, watchdog=watchdog)
    assert result.interrupted
    assert time.perf_counter() - start < 1.0 and watchdog.interrupts == 1
    watchdog.close()


@pytest.mark.parametrize("spec", ["", "drop=0.3,miss=0.1,noise=3,delay=1,loss=0.1,"
                                  "stall=yellow/2:0.1,unresponsive=blue/3@1"],
                         ids=["no faults", "faults"])
def test_same_seed_same_trace_idle_and_loaded(tmp_path: Path, spec: str) -> None:
    """A simulated match is an experiment: played on an idle machine and with two processes
    burning both cores beside it, seed 0 gives the same trace, byte for byte (the .gz files
    themselves), stalls included (the default budget counts clasp's conflicts)."""

    def trace(name: str) -> bytes:
        path = tmp_path / f"{name}.jsonl.gz"
        play(MatchOptions(seed=0, halves=1, half_seconds=4.0, faults=Faults.parse(spec)),
             trace=path)
        return path.read_bytes()

    idle = trace("idle")
    with cpu_burners(2):
        loaded = trace("loaded")
    assert idle == loaded


def test_a_tiny_soak_runs_and_reports() -> None:
    results = run(SoakConfig(matches=2, half_seconds=1.0, determinism_seeds=(3,),
                             determinism_seconds=1.0, long_seconds=30.0, window_seconds=10.0))
    text, _ = report(results)  # (its verdict on latency is timing, not asserted here)
    assert results["fault_matches"]["with_score"] == 2, text
    assert not results["fault_matches"]["failures"], text
    assert all(d["identical"] for d in results["determinism"]), text
    long = results["long_match"]
    assert len(long["windows"]) == 3 and long["warmup_until_s"] == 20, text
