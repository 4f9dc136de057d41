"""The field as a team sees it: its own frame, zone bands and lanes, and small vector helpers.

A team's frame turns the world so that the team attacks toward +x (the blue team's frame is the
world's; the yellow team's is turned by half a turn). Zone bands cut the field along x from our
goal line: our penalty area (``penalty_depth`` deep), our area, the middle (a quarter of the
length around the centre line on each side), their area and their penalty area. Lanes cut it
along y in thirds: left, center, right (left is +y in the team's frame).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from soccersim.config import BLUE, FieldConfig

ZONES = ("myPenArea", "myArea", "middle", "opArea", "opPenArea")
LANES = ("left", "center", "right")


def direction(team: str) -> float:
    """+1 if the team attacks toward +x in the world frame, -1 otherwise."""
    return 1.0 if team == BLUE else -1.0


@dataclass(frozen=True)
class Point:
    x: float
    y: float

    def __sub__(self, o: Point) -> Point:
        return Point(self.x - o.x, self.y - o.y)

    def __add__(self, o: Point) -> Point:
        return Point(self.x + o.x, self.y + o.y)

    def scale(self, k: float) -> Point:
        return Point(self.x * k, self.y * k)

    def norm(self) -> float:
        return math.hypot(self.x, self.y)

    def unit(self) -> Point:
        n = self.norm()
        return Point(1.0, 0.0) if n < 1e-9 else Point(self.x / n, self.y / n)

    def dot(self, o: Point) -> float:
        return self.x * o.x + self.y * o.y

    def cross(self, o: Point) -> float:
        return self.x * o.y - self.y * o.x

    def angle(self) -> float:
        return math.atan2(self.y, self.x)


def wrap(a: float) -> float:
    return math.remainder(a, 2 * math.pi)


@dataclass(frozen=True)
class FieldGeometry:
    """Zone and lane boundaries in a team's frame, and their centres."""

    field: FieldConfig

    @property
    def band_edges(self) -> tuple[float, float, float, float]:
        """The four x values that separate the five zone bands, in the team's frame."""
        hl = self.field.half_length
        pen = hl - self.field.penalty_depth
        mid = hl / 4
        return (-pen, -mid, mid, pen)

    def zone(self, x: float) -> str:
        for name, edge in zip(ZONES, self.band_edges, strict=False):
            if x < edge:
                return name
        return ZONES[-1]

    def lane(self, y: float) -> str:
        third = self.field.half_width / 3
        if y > third:
            return "left"
        if y < -third:
            return "right"
        return "center"

    def cell_centre(self, zone: str, lane: str) -> Point:
        """A point to go to in a zone band and lane (team frame), inside the field."""
        hl, hw = self.field.half_length, self.field.half_width
        edges = (-hl + 0.12, *self.band_edges, hl - 0.12)
        i = ZONES.index(zone)
        x = (edges[i] + edges[i + 1]) / 2
        y = {"left": 0.55 * hw, "center": 0.0, "right": -0.55 * hw}[lane]
        return Point(x, y)

    def in_cell(self, p: Point, zone: str, lane: str) -> bool:
        return self.zone(p.x) == zone and self.lane(p.y) == lane

    def own_goal(self) -> Point:
        return Point(-self.field.half_length, 0.0)

    def their_goal(self) -> Point:
        return Point(self.field.half_length, 0.0)
