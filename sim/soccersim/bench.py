"""How fast is the world? Simulated seconds per wall second, with no agents.

    .venv/bin/python -m soccersim.bench [--seconds S]

Two runs of the default world (4 robots a side and the ball): robots standing (no agent sends
anything; the watchdog keeps them still) and robots all driving (every robot gets an arc command
ten times a second, the link's rate).
"""

from __future__ import annotations

import argparse
import time

from .actions import arc
from .config import WorldConfig
from .simulation import Simulation


def realtime_factor(seconds: float, driving: bool, seed: int = 1) -> float:
    sim = Simulation(WorldConfig(), seed=seed)
    robots = list(sim.world.robots)
    start = time.perf_counter()
    while sim.world.time < seconds:
        if driving and sim.frame % 3 == 0:
            for team, number in robots:
                sim.send(team, number, arc(0.3, 0.5 if number % 2 else -0.5))
        sim.step_frame()
    return sim.world.time / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seconds", type=float, default=120.0, help="simulated seconds per run")
    args = parser.parse_args()
    for label, driving in (("8 robots and the ball, no agents", False),
                           ("8 robots driving, commands at the link's rate", True)):
        print(f"{label:<48} {realtime_factor(args.seconds, driving):7.0f} x real time")


if __name__ == "__main__":
    main()
