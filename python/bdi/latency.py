"""Latency figures, as the match summary and the benchmarks report them: the median and the
99th percentile of per-cycle times in milliseconds."""

from __future__ import annotations

import statistics
from collections.abc import Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class Latency:
    median_ms: float
    p99_ms: float
    samples: int

    def __str__(self) -> str:
        return f"{self.median_ms:.3f} ms (p99 {self.p99_ms:.3f})"


def summarize(times_ms: Sequence[float]) -> Latency:
    """The median and 99th percentile of ``times_ms`` (zeros when there are none)."""
    if not times_ms:
        return Latency(0.0, 0.0, 0)
    ordered = sorted(times_ms)
    p99 = ordered[min(len(ordered) - 1, int(0.99 * len(ordered)))]
    return Latency(statistics.median(ordered), p99, len(ordered))
