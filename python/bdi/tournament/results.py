"""The results of a tournament: ``results.jsonl`` (one line per match played, appended as each
ends) and the standing of the pairs it holds.

The file is the tournament's memory: run the same tournament again and every match it holds is
taken from it, not replayed. Every line must have been played under the tournament's
conditions and with its teams' files (by their content hash); a file of another tournament is
refused with the line that differs. A last line cut short (the process was killed while
writing it) is dropped, and said so.

The standing counts pairs in seed order, from the first seed on, and stops at the first pair
missing or at the first pair after which the SPRT decides. So it does not depend on the order
in which workers finished matches, nor on how many matches were in flight when the test
decided (those are recorded but not counted).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from soccersim.frame import BLUE, YELLOW

from ..errors import BdiError, Location
from ..match.statistics import SoccerStatistics
from ..sprt import Pentanomial, elo_estimate, llr, sprt_bounds, sprt_verdict
from .plan import TournamentSpec

Record = dict[str, Any]
_KEYS = ("seed", "swapped", "blue", "yellow", "score", "goals", "statistics")


class ResultsFile:
    """``results.jsonl`` of a tournament (or none: ``path`` None keeps results in memory)."""

    def __init__(self, path: Path | None, spec: TournamentSpec) -> None:
        self.path = path
        self.spec = spec
        self.records: dict[tuple[int, bool], Record] = {}
        #: what reading the file noticed (a line cut short), for the user
        self.notes: list[str] = []
        if path is not None and path.exists():
            self._read(path)

    def _read(self, path: Path) -> None:
        data = path.read_bytes()
        lines = data.split(b"\n")
        complete = lines[:-1]  # every line a match wrote ends with a newline
        if lines[-1]:
            self.notes.append(f"{path}: its last line was cut short (the tournament was "
                              "stopped while writing it); that match is played again")
            with path.open("r+b") as file:
                file.truncate(len(data) - len(lines[-1]))
        for number, line in enumerate(complete, 1):
            if not line.strip():
                continue
            at = Location(str(path), number, 1)
            try:
                record = json.loads(line)
            except (json.JSONDecodeError, UnicodeDecodeError) as exc:
                raise BdiError.single("results", f"not a JSON line ({exc})", at) from None
            if not isinstance(record, dict) or any(k not in record for k in _KEYS):
                raise BdiError.single("results", "not a match of a tournament (it needs "
                                      f"{', '.join(_KEYS)})", at)
            self._check(record, at)
            self.records.setdefault((int(record["seed"]), bool(record["swapped"])), record)

    def _check(self, record: Record, at: Location) -> None:
        """Refuse a match played under other conditions or with other files."""
        spec = self.spec
        advice = f"use another --out, or remove {self.path} to play it again"
        for name, value in spec.conditions().items():
            if record.get(name) != value:
                raise BdiError.single("results", f"this match was played with {name} "
                                      f"{record.get(name)!r}, this tournament has {value!r}: "
                                      f"{advice}", at)
        if record.get("code") != spec.code:
            raise BdiError.single("results", "this match was played by another version of the "
                                  f"code (its digest {str(record.get('code'))[:12]}..., this "
                                  f"code's {spec.code[:12]}...): {advice}", at)
        a, b = (spec.b, spec.a) if record["swapped"] else (spec.a, spec.b)
        for colour, team in ((BLUE, a), (YELLOW, b)):
            played = record[colour]
            if played.get("team") != team.name:
                raise BdiError.single("results", f"{colour} was {played.get('team')!r} in this "
                                      f"match, {team.name!r} in this tournament: {advice}", at)
            if played.get("hash") != team.digest:
                raise BdiError.single("results", f"team {team.name!r} was played with other "
                                      f"rule files (content {str(played.get('hash'))[:12]}..., "
                                      f"now {team.digest[:12]}...): {advice}", at)

    def add(self, result: Record) -> None:
        key = (int(result["seed"]), bool(result["swapped"]))
        if key in self.records:
            return
        self.records[key] = result
        if self.path is not None:
            with self.path.open("a", encoding="utf-8") as file:
                file.write(json.dumps(result, sort_keys=True) + "\n")


def match_score(record: Record, colour: str) -> float:
    """1 for a win of ``colour``, 0.5 for a draw, 0 for a loss."""
    mine, theirs = record["score"][colour], record["score"][YELLOW if colour == BLUE else BLUE]
    return 1.0 if mine > theirs else 0.5 if mine == theirs else 0.0


@dataclass(frozen=True)
class PairResult:
    seed: int
    first: Record  # team A blue
    second: Record  # team A yellow

    @property
    def score(self) -> float:
        """Team A's score over the pair: 0, 0.5, 1, 1.5 or 2."""
        return match_score(self.first, BLUE) + match_score(self.second, YELLOW)


@dataclass(frozen=True)
class Point:
    """The standing after ``pairs`` pairs, for the plot and the progress line."""

    pairs: int
    elo: float
    low: float
    high: float
    llr: float | None


@dataclass
class Standing:
    """Team A's record over the pairs counted."""

    spec: TournamentSpec
    pairs: list[PairResult] = field(default_factory=list)
    history: list[Point] = field(default_factory=list)
    verdict: str | None = None  # "H0", "H1" or "open" with --sprt

    @property
    def statistics(self) -> SoccerStatistics:
        """The soccer statistics of the matches counted, summed in team A's colours."""
        total = SoccerStatistics()
        for pair in self.pairs:
            total.add(SoccerStatistics.from_json(pair.first["statistics"]))
            total.add(SoccerStatistics.from_json(pair.second["statistics"]).swapped())
        return total

    @property
    def fouls(self) -> dict[str, int] | None:
        """Fouls summed over the matches counted, per team (A and B), when the league's
        referee counts them (ssl-b), else None."""
        if not self.pairs or "fouls" not in self.pairs[0].first:
            return None
        total = {"a": 0, "b": 0}
        for record, colour in self.matches:
            for team, kinds in record["fouls"].items():
                total["a" if team == colour else "b"] += sum(kinds.values())
        return total

    @property
    def matches(self) -> list[tuple[Record, str]]:
        """Every match counted, with the colour team A played in it."""
        return [m for p in self.pairs for m in ((p.first, BLUE), (p.second, YELLOW))]

    @property
    def wins(self) -> int:
        return sum(match_score(r, c) == 1.0 for r, c in self.matches)

    @property
    def draws(self) -> int:
        return sum(match_score(r, c) == 0.5 for r, c in self.matches)

    @property
    def losses(self) -> int:
        return sum(match_score(r, c) == 0.0 for r, c in self.matches)

    @property
    def goals_for(self) -> int:
        return sum(r["score"][c] for r, c in self.matches)

    @property
    def goals_against(self) -> int:
        return sum(r["score"][YELLOW if c == BLUE else BLUE] for r, c in self.matches)

    @property
    def pentanomial(self) -> Pentanomial:
        return Pentanomial.from_pair_scores(p.score for p in self.pairs)

    @property
    def elo(self) -> tuple[float, float, float]:
        return elo_estimate(self.pentanomial)

    @property
    def llr(self) -> float | None:
        if self.spec.sprt is None:
            return None
        return llr(self.pentanomial, *self.spec.sprt)

    @property
    def bounds(self) -> tuple[float, float]:
        return sprt_bounds(self.spec.alpha, self.spec.beta)

    @property
    def decided(self) -> bool:
        return self.verdict in ("H0", "H1")

    @property
    def finished(self) -> bool:
        """Nothing more to play: every pair counted, or the SPRT decided."""
        return self.decided or len(self.pairs) == self.spec.pairs


def standing(spec: TournamentSpec, records: dict[tuple[int, bool], Record],
             previous: Standing | None = None) -> Standing:
    """The standing of the pairs counted (see the module's comment). Given the ``previous``
    standing of the same records (which only ever grow), it goes on from there instead of
    counting every pair again: the Elo and the LLR of each new pair only."""
    if previous is not None and previous.finished:
        return previous
    result = Standing(spec, verdict=None if spec.sprt is None else "open")
    if previous is not None:
        result.pairs, result.history = list(previous.pairs), list(previous.history)
    for i in range(len(result.pairs), spec.pairs):
        seed = spec.first_seed + i
        first, second = records.get((seed, False)), records.get((seed, True))
        if first is None or second is None:
            break
        result.pairs.append(PairResult(seed, first, second))
        elo, low, high = result.elo
        result.history.append(Point(len(result.pairs), elo, low, high, result.llr))
        if spec.sprt is not None:
            result.verdict = sprt_verdict(result.pentanomial, *spec.sprt, spec.alpha, spec.beta)
            if result.decided:
                break
    return result


def finite(value: float) -> float | None:
    """A number for JSON: None for an infinite one."""
    return value if math.isfinite(value) else None
