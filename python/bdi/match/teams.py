"""Teams: a folder (``asp/teams/<team>/``) whose ``roles/<number>-<role>.lp`` files are its
agents, one per shirt number from 0 (the goalkeeper); each includes the team's shared files."""

from __future__ import annotations

import re
from pathlib import Path

from .. import paths
from ..errors import BdiError

_ROLE = re.compile(r"^(\d+)-[\w-]+\.lp$")


def team_folder(team: str) -> Path:
    path = Path(team)
    if not path.is_dir():
        path = paths.TEAMS_DIR / team
    if not (path / "roles").is_dir():
        known = ", ".join(sorted(p.name for p in paths.TEAMS_DIR.iterdir() if p.is_dir()
                                 and (p / "roles").is_dir()))
        raise BdiError.single("team", f"no team '{team}': a team is a folder with roles/"
                                      f"<number>-<role>.lp files (shipped: {known})")
    return path


def team_roles(team: str, players: int) -> list[Path]:
    """The role files of a team for shirt numbers 0 .. players-1."""
    folder = team_folder(team) / "roles"
    roles: dict[int, Path] = {}
    for path in sorted(folder.glob("*.lp")):
        match = _ROLE.match(path.name)
        if match:
            roles[int(match.group(1))] = path
    missing = [n for n in range(players) if n not in roles]
    if missing:
        raise BdiError.single("team", f"team '{team}' has no role for shirt number(s) "
                                      f"{', '.join(map(str, missing))} in {folder}")
    return [roles[n] for n in range(players)]


def relative(path: Path) -> str:
    """A path as the trace and messages name it: relative to the working folder if inside."""
    try:
        return str(path.relative_to(Path.cwd()))
    except ValueError:
        return str(path)
