"""The benchmarks, in one run: ``make bench`` (``python -m bdi.bench``).

    .venv/bin/python -m bdi.bench [--quick] [--out bench/results.json]

Prints one table and writes every figure to a JSON file. Each latency is the median and the
99th percentile over many cycles after a warm-up, and every variant of one agent gets the same
seeded sequence of (percept, running plan) cycles:

* **agents**: the paper's agent (sampled admissible percepts) and every shipped team agent
  (the percepts it had in a seeded match), through the multi-shot engine with the default
  selection encoding, clingo's bare cycle on the same program (the engine's floor), clingo's
  bare cycle under the engine's assumptions, the sparse-assumption lever (bench/floor.py), the
  other encoding (these run in turn, cycle by cycle), a fresh Control grounded every cycle,
  and the Prolog reference in one persistent ``swipl`` (timed inside Prolog, and round trip
  from Python), beside its two fair anchors from the same translation, timed inside Prolog:
  every derived belief tabled (``prolog-tabled``), and tabled incrementally with the percept
  applied as a delta (``prolog-incremental``); the clingo variants and the programs timed
  inside Prolog take turns in four blocks of the cycles, so that both see the same minutes of
  the machine;
* **ssl-b agents**: the second league's twelve agents on a seeded ssl-b match's percepts, the
  engine beside clingo's bare cycle, and the twelve summed against a 60 Hz frame;
* **scaling**: synthetic agents of 10 to 10,000 rules, each in a process of its own: grounding
  time, per-cycle latency, resident memory, the Prolog reference's and its anchors', on
  sampled percepts that vary at every size (the number of distinct ones replayed is reported);
* **stability**: one agent for 100,000 cycles, latency and memory early and late;
* **speed**: the world alone and a whole 4-against-4 match, in simulated seconds per wall second
  (deliberating every frame, reusing the models of recent cycles, with the trace, with the
  trace and the recording, the last two also as ratios to the world alone), the match's floor
  (its own world replayed with its commands, and with its solves replayed: bench/floor.py), a
  6-against-6 ssl-b match (each the fastest of three runs, the runs in rounds), and the time
  `bdi match --out` takes to the end of a six-frame match;
* **tournament**: matches a minute on Ray with 1 and 2 workers (the Ray instance's start timed
  apart), and with 0 (one after the other in this process).

Ratios are computed pair by pair from figures of the same run. What the machine was during
each part (a loop of a million additions timed at the part's start and end and between
its agents, sizes or rounds, and the CPU time the hypervisor stole) is printed under the
table's title, and a goal whose figures come from a part where that loop took more than 1.25
times the run's fastest says so in its line.
"""

from __future__ import annotations

import argparse
import functools
import itertools
import json
import multiprocessing
import platform
import resource
import tempfile
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import clingo

from .. import paths
from ..compiler import CompiledAgent, Selection, compile_agent
from ..engine import Deliberator, deliberate_fresh
from ..latency import Latency, summarize
from ..progress import over, shown
from ..tools.reference.process import PrologError, PrologProcess, ReferenceAgent
from ..tools.reference.translate import Tabling
from ..tools.space import PerceptSpace
from .common import (
    PACE_STEPS,
    interleaved,
    interleaved_times,
    latency,
    probed,
    synthetic_agent,
    warm_up,
    watched,
)
from .floor import BareAssumed, BareClingo, SparseAssumptions, match_floor

Symbol = clingo.Symbol
Cycles = list[tuple[tuple[Symbol, ...], Symbol | None]]

#: The fair anchors beside the reference (same translation, same cycles): every derived
#: belief tabled, and tabled incrementally with the percept applied as a delta.
ANCHORS: tuple[Tabling, ...] = ("tabled", "incremental")


@dataclass(frozen=True)
class BenchConfig:
    cycles: int = 2000  # measured cycles per agent and variant
    warmup: int = 200
    fresh_cycles: int = 200  # a fresh Control per cycle is slow: fewer cycles
    sizes: tuple[int, ...] = (10, 100, 1000, 10000)
    scaling_cycles: int = 500
    prolog_budget_s: float = 100.0  # per scaling size; past it the reference "did not finish"
    stability_cycles: int = 100_000
    world_seconds: float = 120.0
    match_seconds: float = 60.0
    speed_rounds: int = 3  # runs of each speed, in rounds; the fastest is reported
    blocks: int = 4  # an agent's cycles in blocks, the clingo variants and Prolog in turn
    match_seed: int = 0
    tournament_pairs: int = 2  # pairs of paper v baseline, each match two halves of:
    tournament_half_seconds: float = 30.0

    @staticmethod
    def quick() -> BenchConfig:
        return BenchConfig(cycles=40, warmup=10, fresh_cycles=10, sizes=(10, 100),
                           scaling_cycles=20, prolog_budget_s=20.0, stability_cycles=3000,
                           world_seconds=2.0, match_seconds=2.0, speed_rounds=2,
                           tournament_pairs=1,
                           tournament_half_seconds=2.0)


def rss_mib() -> float:
    """The peak resident memory of this process so far, in MiB (memory that keeps growing
    raises the peak; on Linux ``ru_maxrss`` is in KiB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _figure(lat: Latency) -> dict[str, float]:
    return {"median_ms": round(lat.median_ms, 4), "p99_ms": round(lat.p99_ms, 4)}


# --------------------------------------------------------------------------- cycles to replay


def sampled_cycles(agent: CompiledAgent, count: int, seed: int = 1) -> Cycles:
    """Sampled admissible percepts, the running plan carried by the default engine."""
    space = PerceptSpace(agent.program, seed)
    deliberator = Deliberator(agent)
    cycles: Cycles = []
    running: Symbol | None = None
    for _ in range(count):
        percept = tuple(space.sample() or [])
        cycles.append((percept, running))
        running = deliberator.cycle(percept, running).running
    return cycles


def match_cycles(seed: int, seconds: float) -> dict[Path, Cycles]:
    """What every agent of both shipped teams perceived, per cycle, in a seeded match (the
    paper's team against the baseline), with the running plan each cycle started from."""
    return {path: cycles for path, (_, cycles) in league_cycles(seed, seconds).items()}


def league_cycles(seed: int, seconds: float, league: str = "paper", players: int = 4,
                  ) -> dict[Path, tuple[CompiledAgent, Cycles]]:
    """match_cycles in a league, with each role's agent as the match compiled it (a league
    other than the paper's adds to the percept's vocabulary)."""
    from ..match import Match, MatchOptions

    recorded: dict[Path, tuple[CompiledAgent, Cycles]] = {}
    match = Match(MatchOptions(league=league, players=players, seed=seed, halves=1,
                               half_seconds=seconds, reuse_models=False))
    files = [p for team in match.roles.values() for p in team]
    while not match.sim.finished:
        report = match.step()
        for path, agent, step in zip(files, match.agents, report.steps, strict=True):
            if step.cycle is not None:
                recorded.setdefault(path, (agent.agent, []))[1].append(
                    (step.percept, step.was_running))
    return recorded


def _engine_and_floor(agent: CompiledAgent, cycles: Cycles, config: BenchConfig,
                      ) -> dict[str, Any]:
    replay = [cycles[i % len(cycles)] for i in range(config.warmup + config.cycles)]
    engine, bare, assumed = Deliberator(agent), BareClingo(agent), BareAssumed(agent)
    bare.prepare(replay)
    assumed.prepare(replay)
    lat = interleaved({"multishot-aggregate": lambda i: engine.deliberate(*replay[i]),
                       "clingo-bare": lambda i: bare.deliberate(*replay[i]),
                       "clingo-bare-assumed": lambda i: assumed.deliberate(*replay[i])},
                      config.cycles, config.warmup)
    return {name: _figure(figure) for name, figure in lat.items()}


def bench_ssl_agents(config: BenchConfig, say: Callable[[str], None],
                     between: Callable[[], None] = lambda: None) -> dict[str, Any]:
    """The second league's twelve agents (the paper team and the baseline, six a side) on
    the percepts of a seeded ssl-b match at 60 fps: each through the engine and clingo's bare
    cycle, run in turn, and the twelve summed against a 60 Hz frame."""
    seconds = max(2.0, (config.warmup + config.cycles) / 60.0)
    agents: dict[str, Any] = {}
    for path, (agent, cycles) in probed(
            league_cycles(config.match_seed, seconds, "ssl-b", 6).items(), between):
        agents[f"{path.parent.parent.name}/{path.stem}"] = _engine_and_floor(agent, cycles,
                                                                             config)
    say("  ssl-b agents: done")
    median = sum(a["multishot-aggregate"]["median_ms"] for a in agents.values())
    p99 = sum(a["multishot-aggregate"]["p99_ms"] for a in agents.values())
    return {"agents": agents, "sum_median_ms": round(median, 4), "sum_p99_ms": round(p99, 4),
            "share_of_60hz_frame_p99": round(p99 * 60 / 1000, 4)}


# --------------------------------------------------------------------------- variants


def _blocks(start: int, end: int, blocks: int) -> list[tuple[int, int]]:
    """[start, end) cut into ``blocks`` consecutive ranges as even as they come."""
    count = max(1, blocks)
    edges = [start + (end - start) * k // count for k in range(count + 1)]
    return list(itertools.pairwise(edges))


#: cycles of a scaling replay run before any is timed
WARMUP = 20


def measure_variants(agent: CompiledAgent, cycles: Cycles, config: BenchConfig,
                     prolog: PrologProcess | None) -> dict[str, Any]:
    """Every variant of one agent on the same cycles. The cycles after the warm-up are cut
    into ``config.blocks`` blocks, and the clingo variants (cycle by cycle, in turn) and the
    Prolog programs timed inside Prolog (each a block at a time) take turns block by block:
    an anchor's p99 then comes from the same minutes of the machine as the engine's, not from
    a moment after them."""
    need = config.warmup + config.cycles
    replay = [cycles[i % len(cycles)] for i in range(need)]
    row: dict[str, Any] = {}
    steps: dict[str, Callable[[int], object]] = {}
    for selection in Selection:
        deliberator = Deliberator(compile_agent(list(agent.program.files), selection))
        steps[f"multishot-{selection.value}"] = \
            lambda i, d=deliberator: d.deliberate(*replay[i])  # type: ignore[misc]
    bare, assumed, sparse = BareClingo(agent), BareAssumed(agent), SparseAssumptions(agent)
    bare.prepare(replay)
    assumed.prepare(replay)
    steps["clingo-bare"] = lambda i: bare.deliberate(*replay[i])
    steps["clingo-bare-assumed"] = lambda i: assumed.deliberate(*replay[i])
    steps["multishot-sparse"] = lambda i: sparse.deliberate(*replay[i])
    # the Prolog programs timed inside Prolog: the reference as it is, and its anchors
    inside: dict[str, ReferenceAgent] = {}
    if prolog is not None:
        inside["prolog-inside"] = prolog.load(agent)
        for tabling in ANCHORS:
            inside[f"prolog-{tabling}"] = prolog.load(agent, tabling)
    warm_up(steps, config.warmup)
    for program in inside.values():
        program.timed_cycles(replay[:config.warmup])
    times: dict[str, list[float]] = {name: [] for name in [*steps, *inside]}
    for lo, hi in _blocks(config.warmup, need, config.blocks):
        for name, block in interleaved_times(steps, range(lo, hi)).items():
            times[name].extend(block)
        for name, program in inside.items():
            times[name].extend(us / 1000.0 for us in program.timed_cycles(replay[lo:hi]))
    for name, spent in times.items():
        row[name] = _figure(summarize(spent))
    row["multishot-sparse"]["fallbacks"] = sparse.fallbacks
    fresh = replay[:config.fresh_cycles + 2]
    row["fresh-control"] = _figure(latency(
        lambda i: deliberate_fresh(agent, *fresh[i]), config.fresh_cycles, warmup=2))
    if prolog is not None:
        reference = inside["prolog-inside"]
        row["prolog-roundtrip"] = _figure(latency(
            lambda i: reference.deliberate(*replay[i]), config.cycles, config.warmup))
    return row


def ratios(row: dict[str, Any], base: str) -> dict[str, dict[str, float]]:
    """Each variant over the base variant, median to median and p99 to p99."""
    b = row[base]
    return {name: {"median": round(v["median_ms"] / b["median_ms"], 2),
                   "p99": round(v["p99_ms"] / b["p99_ms"], 2)}
            for name, v in row.items() if name != base}


def bench_agents(config: BenchConfig, prolog: PrologProcess | None,
                 say: Callable[[str], None], quiet: bool = True,
                 between: Callable[[], None] = lambda: None) -> dict[str, Any]:
    """``between``: called between two agents (the machine's probe, common.Watch)."""
    results: dict[str, Any] = {}
    paper = compile_agent([str((paths.EXAMPLES_DIR / "paper.lp").relative_to(paths.ROOT))])
    agents: list[tuple[str, CompiledAgent, Cycles, str]] = [
        ("examples/paper", paper, sampled_cycles(paper, 500), "sampled admissible percepts")]
    seconds = max(4.0, (config.warmup + config.cycles) / 30.0)
    for path, cycles in match_cycles(config.match_seed, seconds).items():
        name = f"{path.parent.parent.name}/{path.stem}"
        rel = str(path.relative_to(paths.ROOT))
        agents.append((name, compile_agent([rel]), cycles, "percepts of a seeded match"))
    for name, agent, cycles, source in probed(over(agents, "agents", quiet=quiet), between):
        row = measure_variants(agent, cycles, config, prolog)
        results[name] = {"percepts": source, "variants": row,
                         "ratio_to_multishot": ratios(row, "multishot-aggregate")}
        say(f"  {name}: done")
    return results


# --------------------------------------------------------------------------- scaling


def _with_budget(seconds: float, prolog: PrologProcess, work: Callable[[], Any]) -> Any:
    """Run work against the reference; past the budget the process is killed and this says
    so; an error of the reference's is said as it is."""
    fired: list[bool] = []

    def stop() -> None:
        fired.append(True)
        prolog.kill()
    timer = threading.Timer(seconds, stop)
    timer.start()
    try:
        return work()
    except PrologError as error:
        return f"no cycle in {seconds:.0f} s" if fired else f"failed: {error}"
    finally:
        timer.cancel()


def _slow_cycles(reference: ReferenceAgent, replay: Cycles, budget: float) -> bool:
    """Whether the reference is too slow to replay ``replay`` in half of ``budget``: its first
    cycle over 1 s, or its second (warm) one that slow per cycle of the replay."""
    took = 0.0
    for i in range(min(2, len(replay))):
        t0 = time.perf_counter()
        reference.deliberate(*replay[i])
        took = time.perf_counter() - t0
        if took > 1.0:
            return True
    return took * len(replay) > budget / 2


def _prolog_point(agent: CompiledAgent, replay: Cycles, budget: float,
                  tabling: Tabling, between: Callable[[int, int], None], blocks: int,
                  ) -> dict[str, Any] | str:
    """The Prolog reference, or an anchor, on a scaling replay in a process of its own (so
    that the budget's kill stops it alone): load time and the times inside Prolog after the
    warm-up, or the one cycle when it is slow (the first over 1 s, or the second, warm, slow
    enough that the replay would take more than half the budget: a tabled program's first
    cycle fills its tables, and the pipe's round trip counts), or what did not finish in
    budget. The cycles after the warm-up are cut into ``blocks`` blocks, and between(lo, hi)
    runs before Prolog times each block: the engine's turn on the same cycles (its time counts
    against the budget too)."""
    # the budget bounds the whole point; no request of its own is bounded tighter
    with PrologProcess(timeout=budget) as prolog:
        def run() -> dict[str, Any]:
            t0 = time.perf_counter()
            reference = prolog.load(agent, tabling)
            load_s = time.perf_counter() - t0
            if _slow_cycles(reference, replay, budget):  # a replay would not finish
                inside = [reference.last_micros]  # in its budget: that cycle is the figure
            else:
                reference.timed_cycles(replay[:WARMUP])
                inside = []
                for lo, hi in _blocks(WARMUP, len(replay), blocks):
                    between(lo, hi)
                    inside += reference.timed_cycles(replay[lo:hi])
            return {"load_s": round(load_s, 3), "cycles": len(inside),
                    "inside": _figure(summarize([us / 1000.0 for us in inside]))}
        point: dict[str, Any] | str = _with_budget(budget, prolog, run)
        return point


def scaling_point(rules: int, cycles: int, prolog_budget: float, with_prolog: bool,
                  blocks: int = 4) -> dict[str, Any]:
    """One synthetic agent, measured in a fresh process (so memory is its own). Where the
    Prolog programs are fast enough to replay, the engine takes turns with each of them, block
    by block, and its figure is over all its turns."""
    with tempfile.TemporaryDirectory() as tmp:
        path = synthetic_agent(rules, Path(tmp))
        base = rss_mib()
        start = time.perf_counter()
        # unbounded: the synthetic agents are the ground program's size on purpose (the
        # limit protects a match from a runaway rule base, not a benchmark from its subject)
        agent = compile_agent([path], ground_limit=None)
        deliberator = Deliberator(agent)
        ground_s = time.perf_counter() - start
        grounded = rss_mib()
        space = PerceptSpace(agent.program, 1)
        replay: Cycles = []
        running: Symbol | None = None
        for _ in range(cycles + WARMUP):
            percept = tuple(space.sample() or [])
            replay.append((percept, running))
            running = deliberator.cycle(percept, running).running
        del space
        engine = Deliberator(agent)
        steps = {"engine": lambda i: engine.deliberate(*replay[i])}
        warm_up(steps, WARMUP)
        spent: list[float] = []

        def engine_turn(lo: int, hi: int) -> None:
            spent.extend(interleaved_times(steps, range(lo, hi))["engine"])

        point: dict[str, Any] = {
            "rules": len(agent.program.beliefs) + len(agent.program.desires)
            + len(agent.program.intentions) + len(agent.program.constraints),
            "sensed_atoms": len(deliberator.sensed), "plan_instances": len(deliberator.plans),
            "ground_s": round(ground_s, 3), "rss_mib": round(grounded - base, 1),
            "distinct_percepts": len({frozenset(p) for p, _ in replay[WARMUP:]}),
            "prolog": None, "prolog_tabled": None, "prolog_incremental": None}
        if with_prolog:
            programs: list[tuple[str, Tabling]] = [("prolog", "reference")]
            programs += [(f"prolog_{tabling}", tabling) for tabling in ANCHORS]
            for key, tabling in programs:
                point[key] = _prolog_point(agent, replay, prolog_budget, tabling, engine_turn,
                                           blocks)
        if not spent:  # no Prolog program took turns with it
            engine_turn(WARMUP, len(replay))
        point["multishot"] = _figure(summarize(spent))
        return point


def bench_scaling(config: BenchConfig, with_prolog: bool,
                  say: Callable[[str], None], quiet: bool = True,
                  between: Callable[[], None] = lambda: None) -> list[dict[str, Any]]:
    points = []
    context = multiprocessing.get_context("spawn")
    for size in probed(over(config.sizes, "scaling", quiet=quiet), between):
        with ProcessPoolExecutor(1, mp_context=context) as pool:
            point = pool.submit(scaling_point, size, config.scaling_cycles,
                                config.prolog_budget_s, with_prolog, config.blocks).result()
        point["size"] = size
        points.append(point)
        say(f"  {size} rules: done")
    return points


# --------------------------------------------------------------------------- stability


def stability_run(cycles: int) -> dict[str, Any]:
    """The paper's agent for many cycles: latency and memory after 1,000 and at the end."""
    agent = compile_agent([str(paths.EXAMPLES_DIR / "paper.lp")])
    replay = sampled_cycles(agent, 1000, seed=3)
    deliberator = Deliberator(agent)
    window = min(1000, cycles // 3)
    times: list[float] = []
    clock = time.perf_counter
    marks: dict[str, Any] = {}
    for i in range(cycles):
        percept, running = replay[i % len(replay)]
        start = clock()
        deliberator.deliberate(percept, running)
        times.append((clock() - start) * 1000.0)
        if i + 1 == window:
            marks["early"] = {"cycle": i + 1, "rss_mib": round(rss_mib(), 2),
                              **_figure(summarize(times[-window:]))}
    marks["late"] = {"cycle": cycles, "rss_mib": round(rss_mib(), 2),
                     **_figure(summarize(times[-window:]))}
    marks["memory_growth"] = round(marks["late"]["rss_mib"] / marks["early"]["rss_mib"] - 1, 4)
    return marks


# --------------------------------------------------------------------------- speed


#: the speeds a round of bench_speed measures (simulated seconds per wall second)
SPEEDS = ("world_standing", "world_driving", "match_every_frame", "match_reuse_models",
          "match_traced", "match_traced_recorded", "ssl_b_match", "match_own_world",
          "match_floor")


def speed_round(config: BenchConfig) -> dict[str, float]:
    """One run of each speed, one after the other: the world alone (robots standing, and
    driving), the 4-against-4 match (every frame solved; reusing recent models; as `bdi match
    --out` plays it, with its trace, and with its trace and rerun recording) and the ssl-b
    match, six a side, every agent deliberating on every frame at 60 fps."""
    from soccersim.bench import realtime_factor

    from ..match import MatchOptions, play

    speed: dict[str, float] = {
        "world_standing": realtime_factor(config.world_seconds, driving=False),
        "world_driving": realtime_factor(config.world_seconds, driving=True)}
    for label, reuse in (("match_every_frame", False), ("match_reuse_models", True)):
        result = play(MatchOptions(seed=config.match_seed, halves=1,
                                   half_seconds=config.match_seconds, reuse_models=reuse))
        speed[label] = result.speed
        if reuse:
            solved = sum(a.solved for a in result.agents)
            speed["reuse_share"] = 1 - solved / sum(a.cycles for a in result.agents)
    with tempfile.TemporaryDirectory() as folder:
        options = MatchOptions(seed=config.match_seed, halves=1,
                               half_seconds=config.match_seconds)
        speed["match_traced"] = play(options, trace=Path(folder) / "trace.jsonl.gz").speed
        speed["match_traced_recorded"] = play(options, trace=Path(folder) / "trace2.jsonl.gz",
                                              record=Path(folder) / "match.rrd").speed
    speed["ssl_b_match"] = play(MatchOptions(league="ssl-b", players=6, seed=config.match_seed,
                                             halves=1, half_seconds=config.match_seconds)).speed
    floor = match_floor(config.match_seed, config.match_seconds)
    speed["match_own_world"], speed["match_floor"] = floor.world_speed, floor.speed
    speed["floor_solves"] = floor.solves  # the same in every round
    return speed


def bench_speed(config: BenchConfig, between: Callable[[], None] = lambda: None,
                ) -> dict[str, Any]:
    """The speeds, each the fastest of ``config.speed_rounds`` runs, the rounds one after the
    other (so that every speed is measured in every mood of the machine during the bench, and
    a run slowed by the machine does not decide a goal; noise only ever slows a run), with
    every run kept; the match's ratios to the world alone are those of the fastest runs; and
    the time to the kick-off."""
    rounds = [speed_round(config) for _ in probed(range(max(1, config.speed_rounds)), between)]
    digits = {"world_standing": 1, "world_driving": 1}  # the world's speeds are in hundreds
    speed: dict[str, Any] = {key: round(max(r[key] for r in rounds), digits.get(key, 2))
                             for key in SPEEDS}
    speed["reuse_share"] = round(rounds[0]["reuse_share"], 3)  # the same in every round
    speed["rounds"] = len(rounds)
    speed["runs"] = {key: [round(r[key], 2) for r in rounds] for key in SPEEDS}
    world = speed["world_standing"]
    speed["traced_to_world"] = round(speed["match_traced"] / world, 3)
    speed["traced_recorded_to_world"] = round(speed["match_traced_recorded"] / world, 3)
    speed["floor_to_world"] = round(speed["match_floor"] / world, 3)
    speed["floor_solves"] = rounds[0]["floor_solves"]
    speed["kickoff_s"] = kickoff_seconds()
    return speed


def kickoff_seconds(runs: int = 3) -> float:
    """How long ``bdi match --out DIR`` takes from its start to the end of a match of six
    frames (importing, compiling and grounding the eight agents, starting the recording): the
    fastest of ``runs`` runs after a first one that warms the operating system's file cache."""
    import subprocess
    import sys

    times = []
    with tempfile.TemporaryDirectory() as folder:
        for i in range(runs + 1):
            start = time.perf_counter()
            subprocess.run([sys.executable, "-m", "bdi", "match", "--halves", "1",
                            "--half-seconds", "0.2", "--quiet", "--out", f"{folder}/run{i}"],
                           check=True, capture_output=True, cwd=paths.ROOT)
            times.append(time.perf_counter() - start)
    return round(min(times[1:]), 2)


def _same(runner: Any) -> Any:
    return runner


def bench_tournament(config: BenchConfig) -> dict[str, Any]:
    """Tournament throughput: the same pairs played in this process and on a local Ray
    instance of 1 and of 2 workers; the Ray start is timed apart from the matches."""
    from ..tournament import (
        InProcessRunner,
        RayRunner,
        ResultsFile,
        TeamBundle,
        Tournament,
        TournamentSpec,
    )
    from ..tournament.runner import Runner

    spec = TournamentSpec(TeamBundle.of("paper", 4), TeamBundle.of("baseline", 4),
                          pairs=config.tournament_pairs,
                          half_seconds=config.tournament_half_seconds)
    figures: dict[str, Any] = {"matches": 2 * spec.pairs, "halves": spec.halves,
                               "half_seconds": spec.half_seconds, "runs": {}}
    scores = []
    for workers in (0, 1, 2):
        start = time.perf_counter()
        runner: Runner = InProcessRunner() if workers == 0 else RayRunner(workers)
        started = time.perf_counter() - start
        tournament = Tournament(spec, ResultsFile(None, spec), functools.partial(_same, runner))
        current = tournament.run()
        scores.append([(p.first["score"], p.second["score"]) for p in current.pairs])
        match_seconds = tournament.wall_seconds
        figures["runs"][str(workers)] = {
            "start_s": round(started, 2), "matches_s": round(match_seconds, 2),
            "matches_per_minute": round(60 * tournament.played / match_seconds, 2)}
    figures["same_scores"] = all(s == scores[0] for s in scores)
    one = figures["runs"]["1"]["matches_per_minute"]
    figures["speedup_2_workers"] = round(figures["runs"]["2"]["matches_per_minute"] / one, 2)
    return figures


# --------------------------------------------------------------------------- the report


VARIANTS = ("multishot-aggregate", "clingo-bare", "clingo-bare-assumed", "multishot-sparse",
            "multishot-optimize",
            "fresh-control", "prolog-inside", "prolog-roundtrip", "prolog-tabled",
            "prolog-incremental")


def table(results: dict[str, Any]) -> str:
    out: list[str] = []
    add = out.append
    add(f"bdi bench, {results['date']}, {results['machine']}")
    machine = results.get("machine_by_part")
    if machine:
        add(f"The machine by part (a loop of {PACE_STEPS:,} additions, in ms, the fastest and the "
            "slowest of its probes, taken at the part's start and end and between its agents, "
            "sizes or rounds; the share of CPU time the hypervisor stole, /proc/stat): "
            + "; ".join(f"{part} {_paces(m)}" + (f", {m['stolen']:.0%} stolen" if "stolen" in m
                                                 else "") for part, m in machine.items()))
    add("")
    add("Per-cycle deliberation latency, median / p99 in ms (ratio of p99 to multishot-aggregate)")
    add(f"{'agent':<28}" + "".join(f"{v:>22}" for v in VARIANTS))
    for name, entry in results["agents"].items():
        cells = []
        for v in VARIANTS:
            fig = entry["variants"].get(v)
            if fig is None:
                cells.append(f"{'-':>22}")
                continue
            r = entry["ratio_to_multishot"].get(v)
            ratio = f" ({r['p99']:g}x)" if r else ""
            cells.append(f"{fig['median_ms']:.3f}/{fig['p99_ms']:.3f}{ratio}".rjust(22))
        add(f"{name:<28}" + "".join(cells))
    team = results["team_per_frame"]
    add("")
    for name, t in team.items():
        if name == "both":
            add(f"both teams: 8 agents deliberate in {t['sum_median_ms']:.3f} ms median, "
                f"{t['sum_p99_ms']:.3f} ms summed p99 = {t['sum_p99_ms'] * 60 / 1000:.1%} of a "
                "60 Hz frame")
            continue
        add(f"team {name}: 4 agents deliberate in {t['sum_median_ms']:.3f} ms median, "
            f"{t['sum_p99_ms']:.3f} ms summed p99 = {t['share_of_frame_p99']:.1%} of a 30 fps "
            "frame")
    ssl = results["ssl_agents"]
    add("")
    add("ssl-b, 6 against 6 at 60 fps: per-cycle latency, median / p99 in ms (engine, "
        "clingo's bare cycle, and clingo's bare cycle under the engine's assumptions)")
    for name, row in ssl["agents"].items():
        e, b, a = row["multishot-aggregate"], row["clingo-bare"], row["clingo-bare-assumed"]
        add(f"  {name:<26} {e['median_ms']:.3f}/{e['p99_ms']:.3f}   bare "
            f"{b['median_ms']:.3f}/{b['p99_ms']:.3f}   assumed "
            f"{a['median_ms']:.3f}/{a['p99_ms']:.3f}")
    add(f"  12 agents deliberate in {ssl['sum_median_ms']:.3f} ms median, "
        f"{ssl['sum_p99_ms']:.3f} ms summed p99 = {ssl['share_of_60hz_frame_p99']:.1%} of a "
        "60 Hz frame")
    add("")
    add("Scaling (synthetic agents; one process each; percepts: distinct percepts replayed; "
        "Prolog timed inside, tabled and incremental are its anchors)")
    add(f"{'size':>6} {'rules':>6} {'sensed':>7} {'percepts':>8} {'ground s':>9} "
        f"{'multishot ms':>16} {'RSS MiB':>8} {'prolog load s':>14} {'prolog ms':>20} "
        f"{'tabled ms':>20} {'incremental ms':>20}")
    for p in results["scaling"]:
        ms = f"{p['multishot']['median_ms']:.3f}/{p['multishot']['p99_ms']:.3f}"
        pro = p["prolog"]
        pl = f"{pro['load_s']:.3f}" if isinstance(pro, dict) else "-"
        cells = [_prolog_cell(p.get(key)) for key in
                 ("prolog", "prolog_tabled", "prolog_incremental")]
        add(f"{p['size']:>6} {p['rules']:>6} {p['sensed_atoms']:>7} "
            f"{p.get('distinct_percepts', '-'):>8} {p['ground_s']:>9.3f} "
            f"{ms:>16} {p['rss_mib']:>8.1f} {pl:>14} " + " ".join(f"{c:>20}" for c in cells))
    s = results["stability"]
    add("")
    add(f"Stability (paper agent): after {s['early']['cycle']} cycles {s['early']['median_ms']:.3f}"
        f"/{s['early']['p99_ms']:.3f} ms, {s['early']['rss_mib']:.1f} MiB; after "
        f"{s['late']['cycle']} cycles {s['late']['median_ms']:.3f}/{s['late']['p99_ms']:.3f} ms, "
        f"{s['late']['rss_mib']:.1f} MiB (memory {s['memory_growth']:+.2%})")
    sp = results["speed"]
    add("")
    add(f"Speed, simulated seconds per wall second, the fastest of {sp['rounds']} runs each "
        f"(the runs in rounds, one speed after the other): world alone {sp['world_standing']}x "
        f"(robots driving {sp['world_driving']}x); 4-against-4 match deliberating every frame "
        f"{sp['match_every_frame']}x; reusing the models of recent cycles "
        f"{sp['match_reuse_models']}x ({sp['reuse_share']:.0%} of cycles reused); "
        f"6-against-6 ssl-b match at 60 fps {sp['ssl_b_match']}x")
    add(f"  as `bdi match --out` plays it: with its trace {sp['match_traced']}x "
        f"({sp['traced_to_world']}x the world alone), with its trace and recording "
        f"{sp['match_traced_recorded']}x ({sp['traced_recorded_to_world']}x); bdi match --out "
        f"to the end of a six-frame match {sp['kickoff_s']} s")
    add(f"  its floor, an executive layer that costs nothing: the match's own world replayed with "
        f"its commands {sp['match_own_world']}x, with its {sp['floor_solves']} solves replayed "
        f"{sp['match_floor']}x ({sp['floor_to_world']}x the world alone)")
    t = results["tournament"]
    runs = t["runs"]
    add("")
    add(f"Tournament throughput ({t['matches']} matches of {t['halves']} x "
        f"{t['half_seconds']:g} s, paper v baseline), matches a minute: in one process "
        f"{runs['0']['matches_per_minute']}; Ray 1 worker {runs['1']['matches_per_minute']}, "
        f"2 workers {runs['2']['matches_per_minute']} ({t['speedup_2_workers']}x; Ray's start "
        f"{runs['1']['start_s']} s, not counted); the same scores everywhere: "
        f"{'yes' if t['same_scores'] else 'NO'}")
    add("")
    add("Goals")
    for goal in results["goals"]:
        add(verdict_line(goal))
    add(f"\n(bench took {results['seconds']:.0f} s)")
    return "\n".join(out)


def _paces(machine: dict[str, float]) -> str:
    """A part's paces: the fastest to the slowest probe, in ms."""
    fastest, slowest = machine.get("fastest_pace_ms", machine["pace_ms"]), machine["pace_ms"]
    return f"{slowest:g} ms" if fastest == slowest else f"{fastest:g}-{slowest:g} ms"


def _prolog_cell(pro: dict[str, Any] | str | None) -> str:
    """A scaling point's Prolog figure: median/p99, the one slow cycle, or why there is none."""
    if not isinstance(pro, dict):
        return str(pro or "-")
    if pro["cycles"] < ANCHOR_CYCLES:
        return f"{pro['inside']['median_ms']:.0f} ({pro['cycles']} cycle)"
    return f"{pro['inside']['median_ms']:.3f}/{pro['inside']['p99_ms']:.3f}"


ANCHOR_CYCLES = 10  # fewer timed cycles than this are a slow program's one cycle, no p99


def anchor_goals(big: dict[str, Any]) -> list[dict[str, Any]]:
    """The issue's goals against the fair anchors at 1,000 rules on varying percepts: multishot
    p99 at most 0.7x the tabled Prolog's p99 and at most the incrementally tabled one's."""
    found = []
    for key, name, bound in (("prolog_tabled", "tabled", 0.7),
                             ("prolog_incremental", "incrementally tabled", 1.0)):
        anchor = big.get(key)
        goal = (f"multishot p99 at most {bound:.1f}x the {name} Prolog p99 on 1,000 rules "
                f"(varying percepts)")
        percepts = f"{big.get('distinct_percepts', '?')} distinct percepts"
        if isinstance(anchor, dict) and anchor["cycles"] < ANCHOR_CYCLES:
            # one slow cycle (a tabled program's, filling its tables) is no p99 of the replay
            found.append({"goal": goal, "value": f"not measured on the replay: the {name} "
                                                 f"Prolog timed on {anchor['cycles']} cycle(s) "
                                                 f"only, {anchor['inside']['median_ms']:.0f} "
                                                 f"ms",
                          "met": False})
        elif isinstance(anchor, dict):
            r = big["multishot"]["p99_ms"] / anchor["inside"]["p99_ms"]
            found.append({"goal": goal, "value": f"{r:.2g}x ({percepts})", "met": r <= bound})
        elif isinstance(anchor, str):  # the anchor did not finish in budget, or failed
            found.append({"goal": goal, "value": f"{big['multishot']['p99_ms']:.1f} ms; "
                                                 f"Prolog: {anchor}",
                          "met": anchor.startswith("no cycle")})
    return found


def _worst_over(results: dict[str, Any], floor: str) -> float:
    """The engine's median over a floor's, at its worst over every agent of both leagues."""
    worst: float = max([v["ratio_to_multishot"][floor]["median"] ** -1
                        for v in results["agents"].values()]
                       + [row["multishot-aggregate"]["median_ms"] / row[floor]["median_ms"]
                          for row in results["ssl_agents"]["agents"].values()])
    return worst


def goals(results: dict[str, Any]) -> list[dict[str, Any]]:
    """Every goal's verdict, with the parts of the bench its figures come from (``parts``)
    and, when the machine was slowed during one of them, by how much (``slowed``)."""
    found = _goal_figures(results)
    machine = results.get("machine_by_part", {})
    for goal in found:
        goal["parts"] = goal_parts(goal["goal"])
        slowed = slowed_during(machine, goal["parts"])
        if slowed is not None:
            goal["slowed"] = slowed
    return found


#: the bench's parts each goal's figures come from, by the goal's first words
GOAL_PARTS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("multishot p99 within 3x", ("agents",)),
    ("multishot p99 at most", ("scaling",)),
    ("the engine's cycle", ("agents", "ssl_agents")),
    ("multishot at least 10x", ("agents",)),
    ("a 4-robot team", ("agents",)),
    ("8 agents", ("agents",)),
    ("memory after", ("stability",)),
    ("a 4-against-4 match", ("speed",)),
    ("a 6-against-6", ("speed",)),
    ("bdi match --out", ("speed",)),
)

#: a part whose loop took this many times the run's fastest was measured on a slowed machine
SLOWED = 1.25


def slowed_during(machine: dict[str, dict[str, float]], parts: Sequence[str],
                  ) -> dict[str, Any] | None:
    """How much slower than at its fastest in this run the machine was at the slowest probe of
    ``parts`` (the loop ``common.pace_ms`` times; the fastest is the fastest probe of any
    part), when that is more than ``SLOWED`` times: the goal's figures then say as much about
    the host as about the code. None otherwise, and when the run has no such figures."""
    paces = {part: m["pace_ms"] for part, m in machine.items() if m.get("pace_ms", 0) > 0}
    mine = [(paces[part], part) for part in parts if part in paces]
    if not mine:
        return None
    pace, part = max(mine)
    fastest = min(machine[p].get("fastest_pace_ms", slowest) for p, slowest in paces.items())
    factor = pace / fastest
    if factor <= SLOWED:
        return None
    return {"part": part, "factor": round(factor, 2), "pace_ms": pace,
            "fastest_pace_ms": fastest}


def verdict_line(goal: dict[str, Any]) -> str:
    """A goal as the table prints it, with the machine's slowing when there was one."""
    line = f"  [{'met' if goal['met'] else 'missed'}] {goal['goal']}: {goal['value']}"
    slowed = goal.get("slowed")
    if slowed is not None:
        line += (f" (on a slowed machine: during {slowed['part']} its loop took up to "
                 f"{slowed['pace_ms']:g} ms, {slowed['factor']:g}x the run's fastest "
                 f"{slowed['fastest_pace_ms']:g})")
    return line


def goal_parts(goal: str) -> list[str]:
    """The parts of the bench a goal's figures come from (``GOAL_PARTS``)."""
    for prefix, parts in GOAL_PARTS:
        if goal.startswith(prefix):
            return list(parts)
    raise ValueError(f"a goal of no part of the bench: {goal!r} (add it to GOAL_PARTS)")


def _goal_figures(results: dict[str, Any]) -> list[dict[str, Any]]:
    """Every goal: what it asks, its figure in this run, and whether the figure meets it."""
    found = []
    teams = {k: v for k, v in results["agents"].items() if not k.startswith("examples/")}
    if all("prolog-inside" in v["variants"] for v in teams.values()):
        worst = max(v["ratio_to_multishot"]["prolog-inside"]["p99"] ** -1 for v in teams.values())
        found.append({"goal": "multishot p99 within 3x Prolog p99 (inside) on the team agents",
                      "value": f"worst {worst:.2f}x", "met": worst <= 3.0})
    big = next((p for p in results["scaling"] if p["size"] == 1000), None)
    if big is not None and isinstance(big["prolog"], dict):
        r = big["multishot"]["p99_ms"] / big["prolog"]["inside"]["p99_ms"]
        found.append({"goal": "multishot p99 at most Prolog p99 on 1,000 rules",
                      "value": f"{r:.2g}x", "met": r <= 1.0})
    elif big is not None and isinstance(big["prolog"], str):  # not in budget, or failed
        found.append({"goal": "multishot p99 at most Prolog p99 on 1,000 rules",
                      "value": f"{big['multishot']['p99_ms']:.1f} ms; Prolog: {big['prolog']}",
                      "met": big["prolog"].startswith("no cycle")})
    if big is not None:
        found.extend(anchor_goals(big))
    floor = _worst_over(results, "clingo-bare")
    found.append({"goal": "the engine's cycle at most 1.10x clingo's bare assign + solve + "
                          "read on the same program (medians, every agent of both leagues)",
                  "value": f"worst {floor:.2f}x", "met": floor <= 1.10})
    own = _worst_over(results, "clingo-bare-assumed")
    found.append({"goal": "the engine's cycle at most 1.10x clingo's bare solve + read under "
                          "the same assumptions (its own way's floor; medians, every agent)",
                  "value": f"worst {own:.2f}x", "met": own <= 1.10})
    fresh = min(v["ratio_to_multishot"]["fresh-control"]["median"]
                for v in results["agents"].values())
    found.append({"goal": "multishot at least 10x faster than a fresh Control",
                  "value": f"at least {fresh:.1f}x", "met": fresh >= 10})
    teams4 = {k: v for k, v in results["team_per_frame"].items() if k != "both"}
    worst_team = max(t["share_of_frame_p99"] for t in teams4.values())
    found.append({"goal": "a 4-robot team deliberates in under 5% of a 30 fps frame (summed p99)",
                  "value": f"{worst_team:.1%}", "met": worst_team < 0.05})
    both = results["team_per_frame"]["both"]["sum_p99_ms"]
    found.append({"goal": "8 agents (both teams) deliberate in under 1/6 of a 60 Hz frame "
                          "(2.78 ms, summed p99)", "value": f"{both:.2f} ms",
                  "met": both < 1000.0 / 60.0 / 6.0})
    growth = results["stability"]["memory_growth"]
    found.append({"goal": "memory after 100,000 cycles within 5% of memory after 1,000",
                  "value": f"{growth:+.2%}", "met": abs(growth) <= 0.05})
    speed = results["speed"]["match_every_frame"]
    found.append({"goal": "a 4-against-4 match at least 20x faster than real time",
                  "value": f"{speed}x (every frame solved); "
                           f"{results['speed']['match_reuse_models']}x reusing recent models",
                  "met": speed >= 20})
    sp = results["speed"]
    for key, name, bound in (("traced_recorded", "with its trace and recording", 0.10),
                             ("traced", "with its trace", 0.15)):
        ratio = sp[f"{key}_to_world"]
        found.append({"goal": f"a 4-against-4 match {name} at least {bound:.2f}x the world "
                              f"alone's speed ({bound * 200:.0f}x real time on a 200x world)",
                      "value": f"{ratio:.3f}x ({sp[f'match_{key}']}x real time, the world "
                               f"{sp['world_standing']}x; the match's floor "
                               f"{sp['floor_to_world']:.3f}x)", "met": ratio >= bound})
    ssl = sp["ssl_b_match"]
    found.append({"goal": "a 6-against-6 ssl-b match at least 5x real time",
                  "value": f"{ssl}x", "met": ssl >= 5.0})
    found.append({"goal": "bdi match --out to the end of a six-frame match in under 3 s",
                  "value": f"{sp['kickoff_s']:.2f} s", "met": sp["kickoff_s"] < 3.0})
    return found


def team_per_frame(agents: dict[str, Any]) -> dict[str, Any]:
    frame_ms = 1000.0 / 30.0
    teams: dict[str, Any] = {}
    for name, entry in agents.items():
        team = name.split("/")[0]
        if team == "examples":
            continue
        fig = entry["variants"]["multishot-aggregate"]
        t = teams.setdefault(team, {"sum_median_ms": 0.0, "sum_p99_ms": 0.0})
        t["sum_median_ms"] += fig["median_ms"]
        t["sum_p99_ms"] += fig["p99_ms"]
    teams["both"] = {key: sum(t[key] for t in list(teams.values()))
                     for key in ("sum_median_ms", "sum_p99_ms")}
    for t in teams.values():
        t["share_of_frame_p99"] = round(t["sum_p99_ms"] / frame_ms, 4)
        t["sum_median_ms"] = round(t["sum_median_ms"], 4)
        t["sum_p99_ms"] = round(t["sum_p99_ms"], 4)
    return teams


def run(config: BenchConfig, with_prolog: bool = True,
        say: Callable[[str], None] = print, quiet: bool = True) -> dict[str, Any]:
    start = time.perf_counter()
    results: dict[str, Any] = {
        "date": datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "machine": f"{platform.machine()}, {multiprocessing.cpu_count()} cores, "
                   f"Python {platform.python_version()}, clingo {clingo.__version__}",
        "config": asdict(config)}
    #: per part of the bench, what the machine was (common.watched)
    machine: dict[str, dict[str, float]] = {}
    say("agents ...")
    prolog = PrologProcess(timeout=config.prolog_budget_s) if with_prolog else None
    try:
        with watched(machine, "agents") as watch:
            results["agents"] = bench_agents(config, prolog, say, quiet, watch.probe)
    finally:
        if prolog is not None:
            prolog.close()
    results["team_per_frame"] = team_per_frame(results["agents"])
    with watched(machine, "ssl_agents") as watch:
        results["ssl_agents"] = bench_ssl_agents(config, say, watch.probe)
    say("scaling ...")
    with watched(machine, "scaling") as watch:
        results["scaling"] = bench_scaling(config, with_prolog, say, quiet, watch.probe)
    say("stability ...")
    with watched(machine, "stability"):
        results["stability"] = stability_run(config.stability_cycles)
    say("speed ...")
    with watched(machine, "speed") as watch:
        results["speed"] = bench_speed(config, watch.probe)
    say("tournament ...")
    with watched(machine, "tournament"):
        results["tournament"] = bench_tournament(config)
    results["machine_by_part"] = machine
    results["goals"] = goals(results)
    results["seconds"] = round(time.perf_counter() - start, 1)
    return results


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m bdi.bench", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="a tiny configuration (seconds)")
    parser.add_argument("--out", default="bench/results.json", help="where the JSON goes")
    parser.add_argument("--no-prolog", action="store_true", help="leave the reference out")
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress bars")
    args = parser.parse_args(argv)
    config = BenchConfig.quick() if args.quick else BenchConfig()
    results = run(config, with_prolog=not args.no_prolog,
                  say=lambda s: print(s, flush=True), quiet=not shown(args.quiet))
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(results, indent=2) + "\n")
    print()
    print(table(results))
    print(f"\nwritten: {out}")
