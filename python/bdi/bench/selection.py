"""Which selection encoding is faster? Per-cycle latency of both, on the same percepts.

    .venv/bin/python -m bdi.bench.selection [--cycles N]
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from .. import paths
from ..compiler import Selection, compile_agent
from ..engine import Deliberator
from ..space import PerceptSpace
from .common import Latency, latency, synthetic_agent


def measure(path: str, selection: Selection, cycles: int, seed: int = 1) -> Latency:
    agent = compile_agent([path], selection)
    deliberator = Deliberator(agent)
    space = PerceptSpace(agent.program, seed)
    percepts = [space.sample() or [] for _ in range(cycles + 50)]
    return latency(lambda i: deliberator.cycle(percepts[i]), cycles, warmup=50)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--cycles", type=int, default=500)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        agents = [("the paper's agent", str(paths.EXAMPLES_DIR / "paper.lp"))]
        agents += [(f"synthetic, {n} rules", synthetic_agent(n, Path(tmp))) for n in (100, 1000)]
        print(f"{'agent':<24} {'aggregate':>26} {'optimize':>26}")
        for label, path in agents:
            row = [str(measure(path, s, args.cycles)) for s in Selection]
            print(f"{label:<24} {row[0]:>26} {row[1]:>26}")


if __name__ == "__main__":
    main()
