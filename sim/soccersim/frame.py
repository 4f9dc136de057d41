"""The reference frame and the teams, shared by the world and by whoever drives it.

Units: metres, seconds, radians. The origin is the centre of the field, x runs along the field
toward the goal the blue team attacks (the yellow goal), y to the left of x, and angles run
counter-clockwise from +x, in (-pi, pi]. The teams keep their sides for the whole match.
"""

from __future__ import annotations

import math

BLUE, YELLOW = "blue", "yellow"
TEAMS = (BLUE, YELLOW)
TAU = 2 * math.pi


def other_team(team: str) -> str:
    return YELLOW if team == BLUE else BLUE


def attack_direction(team: str) -> float:
    """+1 for the team that attacks toward +x (blue), -1 for the other."""
    return 1.0 if team == BLUE else -1.0


def wrap_angle(a: float) -> float:
    """An angle in (-pi, pi] (exact: IEEE remainder, then -pi taken as pi)."""
    r = math.remainder(a, TAU)
    return math.pi if r == -math.pi else r
