"""The field as a team sees it: its own frame, zone bands and lanes, and vector helpers.

A team's frame turns the world so that the team attacks toward +x (the blue team's frame is the
world's; the yellow team's is turned by half a turn). Zone bands cut the field along x from our
goal line: our penalty area (``penalty_depth`` deep), our area, the middle (a quarter of the
length around the centre line on each side), their area and their penalty area. Lanes cut it
along y in thirds: left, center, right (left is +y in the team's frame). The names and their
order are asp/executive/sensorial.lp's (``band/2``, ``laneSide/2``), read once from there.

Points and vectors are pymunk's ``Vec2d``.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import clingo
from pymunk import Vec2d

from soccersim.config import FieldConfig

from .. import paths

Point = Vec2d


@functools.cache
def _domains() -> tuple[tuple[str, ...], dict[str, int]]:
    """The zone bands in order, and each lane's side, from asp/executive/sensorial.lp."""
    control = clingo.Control(logger=lambda code, msg: None)
    control.load(str(paths.SENSORIAL))
    control.ground([("base", [])])
    atoms = control.symbolic_atoms
    bands = sorted((a.symbol.arguments[0].number, a.symbol.arguments[1].name)
                   for a in atoms.by_signature("band", 2))
    sides = {a.symbol.arguments[0].name: a.symbol.arguments[1].number
             for a in atoms.by_signature("laneSide", 2)}
    return tuple(name for _, name in bands), sides


ZONES: tuple[str, ...] = _domains()[0]
LANE_SIDES: dict[str, int] = _domains()[1]
LANES: tuple[str, ...] = tuple(sorted(LANE_SIDES, key=lambda lane: -LANE_SIDES[lane]))


def unit(v: Vec2d) -> Vec2d:
    """The vector scaled to length 1; +x for a vector too short to have a direction."""
    n = v.length
    return Vec2d(1.0, 0.0) if n < 1e-9 else Vec2d(v.x / n, v.y / n)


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
            return LANES[0]
        if y < -third:
            return LANES[-1]
        return LANES[1]

    def cell_centre(self, zone: str, lane: str) -> Vec2d:
        """A point to go to in a zone band and lane (team frame), inside the field."""
        hl, hw = self.field.half_length, self.field.half_width
        edges = (-hl + 0.12, *self.band_edges, hl - 0.12)
        i = ZONES.index(zone)
        x = (edges[i] + edges[i + 1]) / 2
        return Vec2d(x, 0.55 * hw * LANE_SIDES[lane])

    def in_cell(self, p: Vec2d, zone: str, lane: str) -> bool:
        return self.zone(p.x) == zone and self.lane(p.y) == lane

    def own_goal(self) -> Vec2d:
        return Vec2d(-self.field.half_length, 0.0)

    def their_goal(self) -> Vec2d:
        return Vec2d(self.field.half_length, 0.0)
