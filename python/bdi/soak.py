"""Reliability runs: many matches under mixed faults, determinism, and one long match.

    .venv/bin/python -m bdi.soak [--matches 200] [--half-seconds 10] [--long-seconds 3600]
                                 [--out bench/soak.json]

* **fault matches**: seeded matches, each with its own random mix of every fault (bdi.match.faults),
  two processes at a time; a match that raises or takes longer than ``--timeout`` wall seconds
  is a failure. Every match must end with a score; the fault counters are summed.
* **determinism**: the same seed played twice, idle and with both cores kept busy beside it,
  gives the same gzip trace, byte for byte, with and without faults.
* **long match**: one match of ``--long-seconds`` simulated seconds; resident memory and the
  median deliberation latency per window of simulated time, first window against last.

Exit code 0 when everything held, 1 otherwise (the report says what did not).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
import traceback
from collections import Counter
from collections.abc import Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures import TimeoutError as FutureTimeout
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .bench.suite import rss_mib
from .match import Faults, Match, MatchOptions, fault_counters, play
from .progress import over, shown

#: windows of the long match that are warm-up (memory and latency are compared after them)
WARMUP_WINDOWS = 2


@dataclass(frozen=True)
class SoakConfig:
    matches: int = 200
    half_seconds: float = 10.0
    timeout: float = 300.0  # wall seconds per fault match before it counts as a hang
    determinism_seeds: tuple[int, ...] = (0, 1)
    determinism_seconds: float = 10.0
    long_seconds: float = 3600.0
    window_seconds: float = 300.0
    progress: bool = False


def fault_match(seed: int, half_seconds: float) -> dict[str, Any]:
    """One match under a seeded mix of faults (run in a worker process)."""
    faults = Faults.mixed(seed)
    try:
        result = play(MatchOptions(seed=seed, half_seconds=half_seconds, faults=faults))
    except Exception:  # a soak run reports every failure instead of stopping at the first
        return {"seed": seed, "faults": faults.describe(), "error": traceback.format_exc()}
    return {"seed": seed, "faults": faults.describe(), "score": result.score,
            "counters": fault_counters(result), "wall_s": round(result.wall_seconds, 2)}


def run_fault_matches(config: SoakConfig) -> dict[str, Any]:
    failures: list[dict[str, Any]] = []
    totals: Counter[str] = Counter()
    scored = 0
    with ProcessPoolExecutor(2) as pool:
        futures = [pool.submit(fault_match, seed, config.half_seconds)
                   for seed in range(config.matches)]
        for seed, future in enumerate(over(futures, "fault matches", quiet=not config.progress)):
            try:
                one = future.result(timeout=config.timeout)
            except FutureTimeout:
                failures.append({"seed": seed, "error": f"no result within {config.timeout} s"})
                continue
            if "error" in one:
                failures.append(one)
                continue
            if set(one["score"]) == {"blue", "yellow"}:
                scored += 1
            totals.update(one["counters"])
    return {"matches": config.matches, "with_score": scored, "failures": failures,
            "fault_totals": dict(totals)}


@contextmanager
def cpu_burners(count: int) -> Iterator[None]:
    """``count`` processes that keep a core busy each, ended (by their PID) on leaving."""
    burners = [subprocess.Popen([sys.executable, "-c", "while True: pass"])
               for _ in range(count)]
    try:
        yield
    finally:
        for burner in burners:
            burner.kill()
            burner.wait()


def trace_bytes(seed: int, seconds: float, faults: Faults, folder: Path) -> bytes:
    """The gzip trace of a seeded match, as bytes."""
    path = folder / f"trace-{seed}-{time.perf_counter_ns()}.jsonl.gz"
    play(MatchOptions(seed=seed, halves=1, half_seconds=seconds, faults=faults), trace=path)
    return path.read_bytes()


def run_determinism(config: SoakConfig) -> list[dict[str, Any]]:
    """Each seed played twice, once idle and once with both cores kept busy beside it: the
    gzip traces must be the same bytes."""
    checks = []
    with tempfile.TemporaryDirectory() as tmp:
        for seed in config.determinism_seeds:
            for faults in (Faults(), Faults.mixed(seed)):
                idle = trace_bytes(seed, config.determinism_seconds, faults, Path(tmp))
                with cpu_burners(2):
                    loaded = trace_bytes(seed, config.determinism_seconds, faults, Path(tmp))
                checks.append({"seed": seed, "faults": faults.describe(),
                               "bytes": len(idle), "identical": idle == loaded})
    return checks


def run_long_match(config: SoakConfig) -> dict[str, Any]:
    """One long match, memory and latency sampled per window of simulated time."""
    half = config.long_seconds / 2
    # every cycle solves (no reuse of unchanged percepts), so the latency is the engine's
    match = Match(MatchOptions(seed=7, halves=2, half_seconds=half, reuse_models=False))
    windows: list[dict[str, Any]] = []
    next_mark = config.window_seconds
    start = time.perf_counter()
    try:
        while not match.sim.finished:
            report = match.step()
            if report.time >= next_mark or match.sim.finished:
                latencies = [x for a in match.agents for x in a.counters.latencies_ms]
                for a in match.agents:  # the window's figures are kept, not the whole list
                    a.counters.latencies_ms.clear()
                    a.counters.solve_latencies_ms.clear()
                windows.append({"until_s": round(report.time), "rss_mib": round(rss_mib(), 1),
                                "median_ms": round(statistics.median(latencies), 4)
                                if latencies else None})
                next_mark += config.window_seconds
    finally:
        match.close()
    wall = time.perf_counter() - start
    # The first windows fill bounded caches (interned percept atoms, the model reader's
    # entries, Python's allocator arenas); growth is measured from the end of the warm-up.
    first, last = windows[min(WARMUP_WINDOWS, len(windows) - 1) - 1], windows[-1]
    return {"simulated_s": config.long_seconds, "wall_s": round(wall, 1),
            "score": match.sim.score, "windows": windows,
            "warmup_until_s": first["until_s"],
            "memory_growth": round(last["rss_mib"] / first["rss_mib"] - 1, 4),
            "memory_growth_from_start": round(last["rss_mib"] / windows[0]["rss_mib"] - 1, 4),
            "latency_growth": round(last["median_ms"] / first["median_ms"] - 1, 4)}


def report(results: dict[str, Any]) -> tuple[str, bool]:
    ok = True
    lines = []
    f = results["fault_matches"]
    ok &= not f["failures"] and f["with_score"] == f["matches"]
    lines.append(f"Fault matches: {f['matches']} played, {f['with_score']} ended with a score, "
                 f"{len(f['failures'])} failures")
    for failure in f["failures"]:
        lines.append(f"  seed {failure['seed']}: {failure['error'].strip().splitlines()[-1]}")
    lines.append("  fault counters, summed: " + ", ".join(
        f"{k.replace('_', ' ')} {v}" for k, v in f["fault_totals"].items()))
    for d in results["determinism"]:
        ok &= d["identical"]
        same = "identical" if d["identical"] else "DIFFERENT"
        lines.append(f"Determinism, seed {d['seed']}, faults {d['faults']}: {same} traces "
                     f"({d['bytes']} bytes)")
    long = results.get("long_match")
    if long:
        flat = abs(long["memory_growth"]) <= 0.05
        steady = long["latency_growth"] <= 0.10
        ok &= flat and steady
        w = {x["until_s"]: x for x in long["windows"]}
        first, last = w[long["warmup_until_s"]], long["windows"][-1]
        lines.append(f"Long match: {long['simulated_s']:.0f} simulated s in {long['wall_s']} s; "
                     f"after {long['warmup_until_s']} s of warm-up memory {first['rss_mib']} -> "
                     f"{last['rss_mib']} MiB ({long['memory_growth']:+.1%}, "
                     f"{'flat' if flat else 'GROWING'}; {long['memory_growth_from_start']:+.1%} "
                     f"from the first window), median latency {first['median_ms']} -> "
                     f"{last['median_ms']} ms ({long['latency_growth']:+.1%})")
    lines.append(f"Soak {'passed' if ok else 'FAILED'} in {results['seconds']:.0f} s")
    return "\n".join(lines), ok


def run(config: SoakConfig) -> dict[str, Any]:
    start = time.perf_counter()
    results: dict[str, Any] = {"config": {k: v for k, v in config.__dict__.items()
                                          if k != "progress"} | {
        "determinism_seeds": list(config.determinism_seeds)}}
    results["fault_matches"] = run_fault_matches(config)
    results["determinism"] = run_determinism(config)
    if config.long_seconds > 0:
        results["long_match"] = run_long_match(config)
    results["seconds"] = round(time.perf_counter() - start, 1)
    return results


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bdi.soak", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--matches", type=int, default=200)
    parser.add_argument("--half-seconds", type=float, default=10.0)
    parser.add_argument("--long-seconds", type=float, default=3600.0,
                        help="simulated length of the long match (0: none)")
    parser.add_argument("--window-seconds", type=float, default=300.0,
                        help="simulated seconds per window of the long match (300)")
    parser.add_argument("--timeout", type=float, default=300.0,
                        help="wall seconds a fault match may take before it counts as a hang")
    parser.add_argument("--out", default="bench/soak.json")
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress")
    args = parser.parse_args(argv)
    config = SoakConfig(matches=args.matches, half_seconds=args.half_seconds,
                        long_seconds=args.long_seconds, window_seconds=args.window_seconds,
                        timeout=args.timeout, progress=shown(args.quiet))
    results = run(config)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(results, indent=2) + "\n")
    text, ok = report(results)
    print(text)
    print(f"written: {out}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
