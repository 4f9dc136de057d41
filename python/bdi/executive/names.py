"""Robot names as an agent sees them, both ways: ``me``, its teammates ``t<N>`` and the
opponents ``o<N>`` by shirt number (asp/executive/sensorial.lp). A robot's key is
``(team, shirt number)``."""

from __future__ import annotations

import re

from soccersim.frame import other_team

Key = tuple[str, int]

_NAME = re.compile(r"^([to])(\d+)$")


def robot_name(team: str, key: Key, me: int) -> str:
    """The name of robot ``key`` for the agent of ``team`` with shirt number ``me``."""
    their_team, number = key
    if their_team != team:
        return f"o{number}"
    return "me" if number == me else f"t{number}"


def robot_key(team: str, name: str, me: int) -> Key | None:
    """The robot an agent of ``team`` with shirt number ``me`` means by ``name`` (None for a
    name that is no robot's)."""
    if name == "me":
        return (team, me)
    match = _NAME.match(name)
    if match is None:
        return None
    return (team if match.group(1) == "t" else other_team(team), int(match.group(2)))
