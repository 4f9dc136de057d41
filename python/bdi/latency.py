"""Latency figures, as the match summary and the benchmarks report them: the median and the
99th percentile of per-cycle times in milliseconds."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Latency:
    median_ms: float
    p99_ms: float
    samples: int

    def __str__(self) -> str:
        return f"{self.median_ms:.3f} ms (p99 {self.p99_ms:.3f})"


def summarize(times_ms: Sequence[float]) -> Latency:
    """The median and the 99th percentile of ``times_ms`` (a time some cycle took: numpy's
    ``higher`` method), zeros when there are none."""
    if not times_ms:
        return Latency(0.0, 0.0, 0)
    times = np.asarray(times_ms, dtype=float)
    return Latency(float(np.median(times)), float(np.percentile(times, 99, method="higher")),
                   len(times))
