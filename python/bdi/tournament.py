"""Many seeded matches between two teams: wins, draws, losses, goals, and what the blue team
selected over all of them.

    .venv/bin/python -m bdi.tournament [--blue paper] [--yellow baseline] [--matches 20]
                                       [--halves 2] [--half-seconds 300] [--first-seed 0]

Matches are played two at a time (one process each); seeds are first-seed ..
first-seed + matches - 1 (seeds other than the README's 0 .. 19 check a result on matches
that played no part in choosing the rules). Prints one line
per match, the totals, every plan the blue team selected and every desire whose intention it
selected, with the number of cycles each was selected in.
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

from soccersim import BLUE, YELLOW

from .match import MatchOptions, play


@dataclass(frozen=True)
class Played:
    seed: int
    score: dict[str, int]
    own_goals: dict[str, int]  # goals conceded from a last touch by the conceding team
    plans: Counter[str]
    intended: Counter[str]


def play_one(blue: str, yellow: str, seed: int, halves: int, half_seconds: float) -> Played:
    result = play(MatchOptions(blue=blue, yellow=yellow, seed=seed, halves=halves,
                               half_seconds=half_seconds))
    own = {BLUE: 0, YELLOW: 0}
    for e in result.events:
        if e.kind == "goal" and "(own side)" in e.detail and e.team is not None:
            own[YELLOW if e.team == BLUE else BLUE] += 1
    plans: Counter[str] = Counter()
    intended: Counter[str] = Counter()
    for a in result.agents:
        if a.name.startswith(BLUE):
            plans.update(a.selected)
            intended.update(a.intended)
    return Played(seed, result.score, own, plans, intended)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bdi.tournament", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--blue", default="paper")
    parser.add_argument("--yellow", default="baseline")
    parser.add_argument("--matches", type=int, default=20)
    parser.add_argument("--halves", type=int, default=2)
    parser.add_argument("--half-seconds", type=float, default=300.0)
    parser.add_argument("--first-seed", type=int, default=0)
    args = parser.parse_args(argv)
    with ProcessPoolExecutor(2) as pool:
        futures = [pool.submit(play_one, args.blue, args.yellow, seed, args.halves,
                               args.half_seconds)
                   for seed in range(args.first_seed, args.first_seed + args.matches)]
        played = [f.result() for f in futures]
    wins = draws = losses = 0
    plans: Counter[str] = Counter()
    intended: Counter[str] = Counter()
    for p in played:
        b, y = p.score[BLUE], p.score[YELLOW]
        wins, draws, losses = wins + (b > y), draws + (b == y), losses + (b < y)
        plans.update(p.plans)
        intended.update(p.intended)
        print(f"seed {p.seed:>3}: {args.blue} {b} - {y} {args.yellow}  (own goals conceded: "
              f"blue {p.own_goals[BLUE]}, yellow {p.own_goals[YELLOW]})")
    scored = sum(p.score[BLUE] for p in played)
    conceded = sum(p.score[YELLOW] for p in played)
    print(f"{args.blue} (blue) against {args.yellow} (yellow), {len(played)} matches: "
          f"{wins} won, {draws} drawn, {losses} lost; goals {scored} - {conceded} "
          f"(difference {scored - conceded:+d})")
    print("blue plans selected (cycles): " + ", ".join(f"{k} {v}" for k, v in plans.most_common()))
    print("blue desires whose intention was selected (cycles): "
          + ", ".join(f"{k} {v}" for k, v in intended.most_common()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
