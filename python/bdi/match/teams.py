"""Teams: a folder (``asp/teams/<team>/``) whose ``roles/<number>-<role>.lp`` files are its
agents, one per shirt number from 0 (the goalkeeper); each includes the team's shared files."""

from __future__ import annotations

import re
from pathlib import Path

from .. import paths
from ..errors import BdiError

_ROLE = re.compile(r"^(\d+)-[\w-]+\.lp$")


def is_team(path: Path) -> bool:
    """A team folder: a roles/ folder holding at least one <number>-<role>.lp file."""
    roles = path / "roles"
    return roles.is_dir() and any(_ROLE.match(p.name) for p in roles.glob("*.lp"))


def shipped_teams() -> list[str]:
    return sorted(p.name for p in paths.TEAMS_DIR.iterdir() if p.is_dir() and is_team(p))


def team_folder(team: str) -> Path:
    """The folder of a team given as a folder or as the name of one under asp/teams."""
    path = Path(team)
    if not path.is_dir():
        path = paths.TEAMS_DIR / team
    shape = "a team is a folder with roles/<number>-<role>.lp files"
    known = f"shipped: {', '.join(shipped_teams())}"
    if not path.is_dir():
        raise BdiError.single("team", f"no team '{team}': no such folder, here or under "
                                      f"{paths.TEAMS_DIR} ({shape}; {known})")
    if not (path / "roles").is_dir():
        raise BdiError.single("team", f"{path} is not a team: it has no roles/ folder "
                                      f"({shape}; {known})")
    if not is_team(path):
        raise BdiError.single("team", f"{path} is not a team: its roles/ folder holds no "
                                      f"<number>-<role>.lp file ({shape}; {known})")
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
