"""What a tournament plays, and what a worker does to play one match of it.

A team travels with its matches: ``TeamBundle`` holds the text of every rule file its roles
read (includes too, the shared sensorial sub-layer among them), under paths relative to their
common folder, and a content hash of them all. A worker writes a bundle out once (into a
folder named by the hash) and plays from there, so a worker on another machine needs no copy
of the user's files, the files a match is played with are those hashed when the tournament
began, and editing a rule during a tournament changes nothing in it.
"""

from __future__ import annotations

import functools
import hashlib
import os
import tempfile
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import soccersim
from soccersim.frame import BLUE, YELLOW

from .. import paths
from ..compiler import engine_fingerprint
from ..errors import BdiError
from ..language.sources import check_sources
from ..match import Faults, MatchOptions, play
from ..match.teams import team_folder, team_roles

#: the environment variable a test sets to a file name: the first match a worker starts while
#: that file does not exist creates it and kills the worker's process (as a crash would)
CRASH_ONCE = "BDI_TOURNAMENT_CRASH_ONCE"


#: the parts of this package that decide how a match is played (with the world and the
#: deliberation encoding); the tools, the benchmarks and the command line do not
_PLAYING = ("compiler.py", "symbols.py", "paths.py", "language", "engine", "executive", "match")


@functools.cache
def code_digest() -> str:
    """The SHA-256 of everything besides the teams' rule files that decides a match: the
    Python that plays it (this package's playing parts and the world), the deliberation
    encoding and clingo's version. A tournament's matches must all be played by one code."""
    package = Path(__file__).resolve().parent.parent
    files: list[tuple[str, Path]] = []
    for part in _PLAYING:
        where = package / part
        found = [where] if where.is_file() else sorted(where.rglob("*.py"))
        files += [(f"bdi/{f.relative_to(package)}", f) for f in found]
    world = Path(soccersim.__file__).resolve().parent
    files += [(f"soccersim/{f.relative_to(world)}", f) for f in sorted(world.rglob("*.py"))]
    # a league's additions to the percept (asp/executive/ssl-b.lp), loaded beside every role
    files += [(f"asp/executive/{f.name}", f) for f in sorted(paths.EXECUTIVE_DIR.glob("*.lp"))]
    fingerprint = engine_fingerprint()  # clingo's version and the encoding's content
    h = hashlib.sha256("".join(f"{k}={v}\0" for k, v in sorted(fingerprint.items())).encode())
    for name, path in files:
        h.update(name.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


@dataclass(frozen=True)
class TeamBundle:
    """A team as a worker receives it: its name, the folder of the team relative to the
    bundle's root, and every file its roles read."""

    name: str
    folder: str  # the team folder, relative to the bundle's root
    files: tuple[tuple[str, str], ...]  # (path relative to the root, text), in reading order

    @cached_property
    def digest(self) -> str:
        """The SHA-256 of every file's relative path and content: the team's identity."""
        h = hashlib.sha256()
        for path, text in sorted(self.files):
            h.update(path.encode() + b"\0" + text.encode() + b"\0")
        return h.hexdigest()

    @staticmethod
    def of(team: str, players: int) -> TeamBundle:
        """Bundle a team (a folder, or the name of one under asp/teams); bad input raises
        BdiError."""
        folder = team_folder(team).resolve()
        read: list[str] = []
        for role in team_roles(team, players):
            for path in check_sources([str(role)]):
                real = os.path.realpath(path)
                if real not in read:
                    read.append(real)
        root = os.path.commonpath([*read, str(folder)])
        files = tuple((os.path.relpath(p, root), Path(p).read_text(encoding="utf-8"))
                      for p in read)
        name = team if not Path(team).is_dir() else folder.name
        return TeamBundle(name, os.path.relpath(folder, root), files)

    def materialise(self, base: Path | None = None) -> Path:
        """Write the bundle under ``base`` (default: the temporary folder), once per content;
        returns the team folder. Safe when several workers of one machine do it at once."""
        base = base or Path(tempfile.gettempdir()) / "bdi-teams"
        root = base / self.digest[:32]
        if not root.is_dir():
            base.mkdir(parents=True, exist_ok=True)
            scratch = Path(tempfile.mkdtemp(prefix="partial-", dir=base))
            for path, text in self.files:
                target = scratch / path
                target.parent.mkdir(parents=True, exist_ok=True)
                target.write_text(text, encoding="utf-8")
            try:
                scratch.rename(root)
            except OSError:  # another worker wrote it first: the same bytes
                if not root.is_dir():
                    raise
        return root / self.folder


@dataclass(frozen=True)
class TournamentSpec:
    """A tournament: team A against team B, pair i on seed first_seed + i."""

    a: TeamBundle
    b: TeamBundle
    league: str = "paper"
    pairs: int = 20
    first_seed: int = 0
    halves: int = 2
    half_seconds: float = 300.0
    players: int = 4
    faults: str = "none"
    #: the SPRT's Elo bounds (elo0, elo1), or None for a fixed number of pairs
    sprt: tuple[float, float] | None = None
    alpha: float = 0.05
    beta: float = 0.05
    #: the code every match must be played by (code_digest)
    code: str = field(default_factory=code_digest)

    def matches(self) -> list[MatchSpec]:
        """Every match, pair by pair: the seed with A as blue, then with A as yellow."""
        return [MatchSpec(self, self.first_seed + i, swapped)
                for i in range(self.pairs) for swapped in (False, True)]

    def conditions(self) -> dict[str, Any]:
        """What must be the same for a recorded match to count in this tournament."""
        return {"league": self.league, "halves": self.halves,
                "half_seconds": self.half_seconds, "players": self.players,
                "faults": self.faults}


@dataclass(frozen=True)
class MatchSpec:
    """One match of a tournament: its seed, and whether team A plays yellow in it."""

    tournament: TournamentSpec
    seed: int
    swapped: bool

    @property
    def key(self) -> tuple[int, bool]:
        return self.seed, self.swapped

    @property
    def blue(self) -> TeamBundle:
        return self.tournament.b if self.swapped else self.tournament.a

    @property
    def yellow(self) -> TeamBundle:
        return self.tournament.a if self.swapped else self.tournament.b

    def describe(self) -> str:
        return f"seed {self.seed}, {self.blue.name} (blue) v {self.yellow.name} (yellow)"


def play_match(spec: MatchSpec) -> dict[str, Any]:
    """Play one match of a tournament and return its line of results.jsonl (the function a
    worker runs). Deterministic: the same spec gives the same line but for ``wall_seconds``."""
    crash = os.environ.get(CRASH_ONCE)
    if crash and not os.path.exists(crash):
        Path(crash).write_text(f"crashed on {spec.describe()}\n")
        os._exit(70)
    t = spec.tournament
    options = MatchOptions(blue=str(spec.blue.materialise()),
                           yellow=str(spec.yellow.materialise()), league=t.league,
                           seed=spec.seed, halves=t.halves, half_seconds=t.half_seconds,
                           players=t.players, faults=Faults.parse(
                               "" if t.faults == "none" else t.faults, t.players))
    try:
        result = play(options)
    except BdiError as exc:  # the bundle was checked when the tournament began: not expected
        raise RuntimeError("; ".join(d.render() for d in exc.diagnostics)) from None
    goals = [{"time": round(e.time, 3), "team": e.team,
              "last_touch": None if e.touch is None else f"{e.touch[0]}/{e.touch[1]}",
              "own_goal": e.touch is not None and e.touch[0] != e.team}
             for e in result.events if e.kind == "goal"]
    line = {"seed": spec.seed, "swapped": spec.swapped,
            "blue": {"team": spec.blue.name, "hash": spec.blue.digest},
            "yellow": {"team": spec.yellow.name, "hash": spec.yellow.digest},
            **t.conditions(),
            "score": {BLUE: result.score[BLUE], YELLOW: result.score[YELLOW]},
            "goals": goals, "statistics": result.statistics.to_json(),
            "code": code_digest(), "wall_seconds": round(result.wall_seconds, 2)}
    if result.fouls is not None:  # the Small Size League's referee counts them, per colour
        line["fouls"] = result.fouls
    return line
