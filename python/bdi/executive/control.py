"""Atomic actions for schematic plans: turn toward a point, drive to it on an arc, get behind
the ball and push it somewhere. Each is decided afresh from the current estimates, every step.

Everything is in the team's frame; the actions are the reactive layer's basic actions, which are
relative to the robot (a rotation of the frame does not change them).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from pymunk import Vec2d

from soccersim.actions import (
    STOP,
    BasicAction,
    arc,
    backward,
    forward,
    rotate_ccw,
    rotate_cw,
)
from soccersim.frame import wrap_angle

from .geometry import unit
from .sensorial import Seen

CRUISE = 0.5  # m/s: the speed to travel at
CAREFUL = 0.25  # m/s: when dribbling, or close to the target
TURN = 0.25  # m/s per wheel when turning on the spot
BALL_OFFSET = 0.105  # m from a robot's centre to the ball held between its prongs
WHEEL_BASE = 0.12  # m between the wheels (the league's robots: sim/soccersim/config.py)
WALL_REACH = 0.16  # m: no room behind a ball this near a wall (a robot's centre keeps 0.13 m off)
WALL_HUG = 0.085  # m from a wall to the centre of a robot driving along it (half its width)
TURN_CLEAR = 0.2  # m from the ball: a robot turning this far off cannot sweep it (0.129 + 0.021)


def _quantised(action: BasicAction) -> BasicAction:
    """Round the action's numbers, so that tiny changes do not make a new command."""
    return BasicAction(action.motion, round(action.speed, 2), round(action.radius, 2))


def turn_toward(me: Seen, heading: float, speed: float = TURN) -> BasicAction:
    """A turn on the spot, proportional to the heading error: the link carries ten commands a
    second with some latency, so a faster turn overshoots."""
    error = wrap_angle(heading - me.theta)
    s = max(0.04, min(speed, abs(error) * 0.09))
    return _quantised(rotate_ccw(s) if error > 0 else rotate_cw(s))


def unicycle(v: float, omega: float) -> BasicAction:
    """The basic action that moves the robot's centre at ``v`` m/s (negative: backward) while
    turning at ``omega`` rad/s (positive: counter-clockwise)."""
    if abs(omega) < 0.05:
        if abs(v) < 0.01:
            return STOP
        return _quantised(forward(v) if v > 0 else backward(v))
    if abs(v) < 0.01:
        return turn_toward_rate(omega)
    return _quantised(arc(v, v / omega))


def turn_toward_rate(omega: float) -> BasicAction:
    """A turn on the spot at ``omega`` rad/s."""
    return _quantised(rotate_ccw(abs(omega) * WHEEL_BASE / 2) if omega > 0
                      else rotate_cw(abs(omega) * WHEEL_BASE / 2))


def drive_to(me: Seen, target: Vec2d, speed: float = CRUISE, tolerance: float = 0.05,
             ) -> tuple[BasicAction, bool]:
    """An arc toward ``target`` (a turn on the spot when it is well off the heading), and
    whether the robot is already within ``tolerance`` of it."""
    delta = target - me.point
    dist = delta.length
    if dist < tolerance:
        return STOP, True
    bearing = delta.angle
    error = wrap_angle(bearing - me.theta)
    if abs(error) > 1.0:
        return turn_toward(me, bearing), False
    v = min(speed, 0.15 + 1.2 * dist) * max(0.3, math.cos(error))
    curvature = 2 * math.sin(error) / dist  # pure pursuit toward the target
    if abs(curvature) < 0.2:
        return _quantised(forward(v)), False
    return _quantised(arc(v, 1 / curvature)), False


@dataclass(frozen=True)
class Bounds:
    """The part of the field a robot's centre can reach (half a robot inside the walls)."""

    half_length: float
    half_width: float
    margin: float = 0.13  # the far corner of a prong, so the robot can still turn

    def clamp(self, p: Vec2d) -> Vec2d:
        hl, hw = self.half_length - self.margin, self.half_width - self.margin
        return Vec2d(max(-hl, min(hl, p.x)), max(-hw, min(hw, p.y)))

    def inside(self, p: Vec2d) -> bool:
        return self.clamp(p) == p


@dataclass(frozen=True)
class WallPush:
    """A push along a wall the ball lies against: the aim moved along the wall, and for an end
    wall the line the robot's centre drives on, parallel to the wall and near enough for its
    front to meet the ball (the rest of the field keeps a robot's centre ``Bounds.margin`` off
    a wall, so that it can turn; driving straight along the wall it needs only half its
    width). Along a side wall the robot pushes from the spot behind the ball, clamped off the
    wall, with a prong."""

    aim: Vec2d
    #: a point moved onto the robot's line along the wall; None: the usual spot behind the
    #: ball, clamped off the wall, and an off-centre push from there
    hug: Callable[[Vec2d], Vec2d] | None


def wall_push(ball: Vec2d, aim: Vec2d, bounds: Bounds) -> WallPush | None:
    """Against a wall the robot cannot get behind the ball on the line to an aim away from
    that wall, so the ball goes along the wall instead. Near an end wall, aiming away from it
    (our end): along that wall away from the goal's middle (never toward the mouth: circling
    the ball to get behind it pushed it in). In a corner of the end aimed at (theirs): along
    the end wall toward the goal's middle. Near a side wall, and in the other corners: along
    the side wall, toward the aim's end."""
    end = 1.0 if ball.x >= 0 else -1.0
    at_end = bounds.half_length - abs(ball.x) <= WALL_REACH
    at_side = bounds.half_width - abs(ball.y) <= WALL_REACH
    into_end = (aim.x - ball.x) * end >= 0
    if at_end and (into_end if at_side else not into_end):
        middle = -1.0 if ball.y >= 0 else 1.0
        along = middle if into_end else -middle
        x = end * (bounds.half_length - WALL_HUG)
        return WallPush(Vec2d(ball.x, ball.y + along * 0.6), lambda p: Vec2d(x, p.y))
    if at_side:
        ahead = 1.0 if aim.x >= ball.x else -1.0
        return WallPush(Vec2d(ball.x + ahead * 0.6, ball.y), None)
    return None


def push_toward(me: Seen, ball: Vec2d, aim: Vec2d, speed: float, bounds: Bounds,
                ) -> tuple[BasicAction, bool]:
    """Get behind the ball as seen from ``aim`` and push it there; the flag says whether the
    robot is pushing (behind the ball, facing the aim) this step.

    Behind the ball: go to the spot just behind it, turn to the aim, drive through. Anywhere
    else: first to a point beside and behind the ball (on the side with room), which puts the
    robot behind it. Against an end wall (``wall_push``): the spot is farther back, where the
    robot can turn without sweeping the ball, and it drives through along the wall."""
    along_wall = wall_push(ball, aim, bounds)
    if along_wall is not None:
        aim = along_wall.aim
    u = unit(aim - ball)  # from the ball toward the aim: the spot is behind it, at -u
    rel = me.point - ball
    along, lateral = rel.dot(u), u.cross(rel)
    if along_wall is None or along_wall.hug is None:
        ideal = ball - u * (BALL_OFFSET + 0.05)
        spot = bounds.clamp(ideal)
        through = spot + u * 0.4
        slack = 0.06 + (ideal - spot).length  # off a wall's corner, push off-centre
    else:
        spot = bounds.clamp(ball - u * TURN_CLEAR)
        through = along_wall.hug(ball + u * 0.4)
        slack = abs(u.cross(spot - ball)) + 0.04
    if along < -0.05:
        heading = u.angle
        aligned = abs(wrap_angle(heading - me.theta)) < 0.5
        if aligned and abs(lateral) < slack:
            action, _ = drive_to(me, through, speed, tolerance=0.0)
            return action, True
        to_spot = (spot - me.point).length
        if to_spot < 0.05:
            return turn_toward(me, heading), False
        action, _ = drive_to(me, spot, CAREFUL if to_spot < 0.25 else CRUISE, tolerance=0.0)
        return action, False
    # not behind the ball: go round it, never through it (that would push it back)
    normal = Vec2d(-u.y, u.x)
    first = 1.0 if lateral >= 0 else -1.0
    for side in (first, -first):
        waypoint = ball - u * 0.22 + normal * (0.18 * side)
        if bounds.inside(waypoint):
            break
    if along > -0.02 and abs(lateral) < 0.2:
        # in front of the ball, near the line: first step out to the side
        waypoint = ball + normal * (0.24 * side) + u * 0.04
    action, _ = drive_to(me, bounds.clamp(waypoint), CRUISE, tolerance=0.0)
    return action, False
