"""Shared pieces of the benchmarks: synthetic agents of a given size, timing a step, and how
much of the machine's CPU time the hypervisor took while a part of the bench ran."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path
from typing import TypeVar

from ..latency import Latency, summarize
from ..tools.generate import GeneratorConfig, generate_agent


def synthetic_config(rules: int) -> GeneratorConfig:
    """A random-agent configuration with about ``rules`` rules in all (beliefs, desires,
    intentions), and sensed domains that grow with it."""
    scale = max(1, rules // 10)
    return GeneratorConfig(
        objects=min(3 + scale // 20, 8),
        sensed=max(3, scale // 2),
        layers=min(2 + scale // 10, 8),
        beliefs_per_layer=max(1, scale // 4),
        rules_per_belief=2,
        desires=max(2, scale),
        desire_rules=max(3, 2 * scale),
        intention_rules=max(4, 5 * scale),
        reaction_rules=max(1, scale // 5),
        plans=max(3, scale),
    )


def synthetic_agent(rules: int, folder: Path, seed: int = 1) -> str:
    path = folder / f"synthetic-{rules}.lp"
    path.write_text(generate_agent(seed, synthetic_config(rules)))
    return str(path)


def interleaved(steps: dict[str, Callable[[int], object]], count: int, warmup: int,
                ) -> dict[str, Latency]:
    """Run every step(i) in turn for each i, warmup + count times: the variants share the
    machine's state from moment to moment (a load that comes and goes weighs on them alike),
    and take every place in the turn alike (interleaved_times), so their ratios are fair;
    statistics over the last count runs, in milliseconds."""
    warm_up(steps, warmup)
    times = interleaved_times(steps, range(warmup, warmup + count))
    return {name: summarize(t) for name, t in times.items()}


def warm_up(steps: Mapping[str, Callable[[int], object]], count: int) -> None:
    """Every step(i) in turn for the first ``count`` indexes, untimed."""
    for i in range(count):
        for step in steps.values():
            step(i)


def interleaved_times(steps: Mapping[str, Callable[[int], object]], indexes: Iterable[int],
                      ) -> dict[str, list[float]]:
    """Every step(i) in turn for each i of ``indexes``, and the milliseconds each took. The turn
    rotates from one index to the next (the k-th index starts with the k-th step, modulo their
    number): of two steps run back to back on the same cycle, the second measured 1-9% faster
    whatever it was (2026-12-22), so each step takes every place in the turn equally often."""
    times: dict[str, list[float]] = {name: [] for name in steps}
    order = list(steps.items())
    clock = time.perf_counter
    for k, i in enumerate(indexes):
        first = k % len(order)
        for name, step in order[first:] + order[:first]:
            start = clock()
            step(i)
            times[name].append((clock() - start) * 1000.0)
    return times


def latency(step: Callable[[int], object], count: int, warmup: int) -> Latency:
    """Run step(i) warmup + count times; statistics over the last count runs, in milliseconds."""
    return interleaved({"step": step}, count, warmup)["step"]


#: the kernel's CPU times since boot, summed over every CPU (Linux; elsewhere there is none)
PROC_STAT = Path("/proc/stat")

#: the steps of the loop that times the interpreter (``pace_ms``)
PACE_STEPS = 1_000_000


def cpu_times() -> tuple[int, int] | None:
    """The machine's CPU time so far and the part of it stolen (in ticks): /proc/stat's first
    line, user to steal (a virtual machine's CPU that the hypervisor gave to others), or None
    where the kernel does not say."""
    try:
        fields = PROC_STAT.read_text().split("\n", 1)[0].split()
    except OSError:
        return None
    if len(fields) < 9 or fields[0] != "cpu":
        return None
    ticks = [int(f) for f in fields[1:9]]  # user nice system idle iowait irq softirq steal
    return sum(ticks), ticks[7]


def pace_ms(runs: int = 3) -> float:
    """How long the interpreter takes for a loop of PACE_STEPS additions, the fastest of
    ``runs``, in ms: the same code, so a slower figure is a slower machine (a host that gives
    this virtual machine less, in ways steal time does not count)."""
    best = float("inf")
    for _ in range(runs):
        start = time.perf_counter()
        total = 0
        for i in range(PACE_STEPS):
            total += i
        best = min(best, time.perf_counter() - start)
    return round(best * 1000.0, 1)


T = TypeVar("T")


def probed(items: Iterable[T], probe: Callable[[], None]) -> Iterator[T]:
    """The items, with ``probe()`` called between each two (not before the first nor after the
    last: ``watched`` probes a part's start and end itself)."""
    for i, item in enumerate(items):
        if i:
            probe()
        yield item


class Watch:
    """The paces (``pace_ms``) of the machine taken during one part of the bench: at its start,
    at its end, and wherever the part calls ``probe`` (between its agents, its sizes, its
    rounds: ``probed``), so that a host that slowed for a few minutes inside a long part is
    seen."""

    def __init__(self) -> None:
        self.paces: list[float] = []

    def probe(self) -> None:
        self.paces.append(pace_ms())


@contextmanager
def watched(into: dict[str, dict[str, float]], part: str) -> Iterator[Watch]:
    """Record in ``into[part]`` what the machine was while the block ran: the slowest and the
    fastest of the paces taken (``Watch``: before and after it, and at each of its probes),
    how many, and the share of its CPU time the hypervisor stole (where the kernel says): a
    part of the bench that ran on a slowed machine says so."""
    watch = Watch()
    before = cpu_times()
    watch.probe()
    try:
        yield watch
    finally:
        after = cpu_times()
        watch.probe()
        seen: dict[str, float] = {"pace_ms": max(watch.paces),
                                  "fastest_pace_ms": min(watch.paces),
                                  "probes": len(watch.paces)}
        if before is not None and after is not None and after[0] > before[0]:
            seen["stolen"] = round((after[1] - before[1]) / (after[0] - before[0]), 3)
        into[part] = seen
