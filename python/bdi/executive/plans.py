"""The planner manager sub-layer: the schematic plans of the paper, run as atomic actions
re-decided every step from the current state (section 3.2).

A plan is started with its term (``goto(opPenArea,left)``) and then stepped once per frame:
each step returns the basic action to send and the plan's status, running, succeeded or
failed. The planner manager (planner.py) runs them.

The library (names and arities) is declared once, in asp/executive/plans.lp, which
`bdi check --plans` reads; ``PLAN_TYPES`` implements exactly those, and a test holds the two
equal.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum

import clingo
from pymunk import Vec2d

from soccersim.actions import STOP, BasicAction, Motion, backward
from soccersim.frame import wrap_angle

from .control import BALL_OFFSET, CRUISE, Bounds, drive_to, push_toward, turn_toward
from .geometry import LANES, ZONES, unit
from .names import Key, robot_key
from .sensorial import Seen, TeamView

BACK = backward(0.3)  # the reflex of a stuck robot


class Status(StrEnum):
    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"


@dataclass
class Context:
    """What a plan may look at: its team's world model and which robot it drives."""

    view: TeamView
    me: int

    @property
    def now(self) -> float:
        return self.view.now

    def my(self) -> Seen | None:
        return self.view.seen_robot((self.view.team, self.me))

    def ball(self) -> Seen | None:
        return self.view.seen_ball()

    @property
    def bounds(self) -> Bounds:
        field = self.view.geometry.field
        return Bounds(field.half_length, field.half_width)

    def key(self, name: str) -> Key | None:
        """A relative robot name (me, t1, o2) as a robot key."""
        return robot_key(self.view.team, name, self.me)


class Plan(ABC):
    """A schematic plan. ``timeout`` bounds how long it may run before it fails."""

    timeout = 10.0
    #: stuck: told to move, the robot has moved less than ``STUCK_DISTANCE`` in ``STUCK_TIME``
    STUCK_TIME, STUCK_DISTANCE, STUCK_TURN, BACK_OFF = 1.0, 0.03, 0.15, 0.4

    def __init__(self, term: clingo.Symbol, context: Context) -> None:
        self.term = term
        self.context = context
        self.started = context.now
        self._anchor: tuple[float, Vec2d, float] | None = None
        self._backing_until = -1.0

    def step(self) -> tuple[BasicAction, Status]:
        me = self.context.my()
        now = self.context.now
        if me is None:  # we do not even see ourselves: stand still, the plan goes on
            return STOP, Status.RUNNING
        if now - self.started > self.timeout:
            return STOP, Status.FAILED
        if now < self._backing_until:
            return BACK, Status.RUNNING
        action, status = self.act(me)
        if self._stuck(me, action, now):
            self._backing_until = now + self.BACK_OFF
            return BACK, Status.RUNNING
        return action, status

    def _stuck(self, me: Seen, action: BasicAction, now: float) -> bool:
        """Told to move but going nowhere, neither driving nor turning (pressed against robots
        or a wall): back off for a moment."""
        if action.motion == Motion.STOP:
            self._anchor = None
            return False
        anchor = self._anchor
        if anchor is None or (me.point - anchor[1]).length > self.STUCK_DISTANCE or \
                abs(wrap_angle(me.theta - anchor[2])) > self.STUCK_TURN:
            self._anchor = (now, me.point, me.theta)
            return False
        if now - anchor[0] > self.STUCK_TIME:
            self._anchor = None
            return True
        return False

    @abstractmethod
    def act(self, me: Seen) -> tuple[BasicAction, Status]: ...


def _name(term: clingo.Symbol, i: int) -> str:
    arg = term.arguments[i]
    return arg.name if arg.type == clingo.SymbolType.Function else str(arg)


class GotoObject(Plan):
    """goto(ball) or goto(Robot): go to an object; succeeded next to it."""

    def act(self, me: Seen) -> tuple[BasicAction, Status]:
        target = _name(self.term, 0)
        if target == "ball":
            seen = self.context.ball()
            reach = BALL_OFFSET + 0.05
        else:
            key = self.context.key(target)
            seen = None if key is None else self.context.view.seen_robot(key)
            reach = 0.25
        if seen is None:
            return STOP, Status.FAILED
        action, arrived = drive_to(me, seen.point, CRUISE, tolerance=reach)
        return action, Status.SUCCEEDED if arrived else Status.RUNNING


class GotoZone(Plan):
    """goto(Zone, Lane): go to a zone band and lane; succeeded at its centre."""

    def act(self, me: Seen) -> tuple[BasicAction, Status]:
        zone, lane = _name(self.term, 0), _name(self.term, 1)
        if zone not in ZONES or lane not in LANES:
            return STOP, Status.FAILED
        target = self.context.view.geometry.cell_centre(zone, lane)
        action, arrived = drive_to(me, target, CRUISE, tolerance=0.08)
        return action, Status.SUCCEEDED if arrived else Status.RUNNING


class BallPlan(Plan):
    """A plan that moves the ball toward an aim; it fails when the ball is lost."""

    speed = CRUISE
    release = 0.35  # m/s of ball speed toward the aim that counts as a sent ball

    @abstractmethod
    def aim(self, me: Seen, ball: Seen) -> Vec2d | None: ...

    def act(self, me: Seen) -> tuple[BasicAction, Status]:
        ball = self.context.ball()
        if ball is None:
            return STOP, Status.FAILED
        aim = self.aim(me, ball)
        if aim is None:
            return STOP, Status.FAILED
        done = self.done(me, ball, aim)
        if done is not None:
            return STOP, done
        action, _ = push_toward(me, ball.point, aim, self.speed, self.context.bounds)
        return action, Status.RUNNING

    def done(self, me: Seen, ball: Seen, aim: Vec2d) -> Status | None:
        """Succeeded once the ball runs toward the aim, away from us."""
        toward = ball.velocity.dot(unit(aim - ball.point))
        away = (ball.point - me.point).length > 0.2
        return Status.SUCCEEDED if toward > self.release and away else None


class Shoot(BallPlan):
    """shoot: get behind the ball, aligned with the opponent goal, and drive through it until
    the ball rolls fast enough to reach the goal line."""

    speed = 0.6
    timeout = 10.0
    rolling_deceleration = 0.35  # m/s^2, the league's ball on felt (sim/soccersim/config.py)

    def aim(self, me: Seen, ball: Seen) -> Vec2d | None:
        goal = self.context.view.geometry.their_goal()
        # aim inside the mouth, on the side of the ball
        half = self.context.view.geometry.field.goal_width / 2 - 0.08
        return Vec2d(goal.x + 0.1, max(-half, min(half, ball.point.y * 0.5)))

    def done(self, me: Seen, ball: Seen, aim: Vec2d) -> Status | None:
        toward = ball.velocity.dot(unit(aim - ball.point))
        distance = self.context.view.geometry.field.half_length - ball.point.x
        reaches = toward > 0 and toward * toward >= 2 * self.rolling_deceleration * distance
        away = (ball.point - me.point).length > 0.2
        return Status.SUCCEEDED if reaches and away else None


class Kick(BallPlan):
    """kick: push the ball straight ahead, the way the robot faces."""

    speed = 0.6
    timeout = 4.0

    def __init__(self, term: clingo.Symbol, context: Context) -> None:
        super().__init__(term, context)
        self.heading: float | None = None

    def aim(self, me: Seen, ball: Seen) -> Vec2d | None:
        if self.heading is None:  # straight ahead: the way from the robot to the ball, fixed
            self.heading = (ball.point - me.point).angle
        return ball.point + Vec2d(math.cos(self.heading), math.sin(self.heading))


class Pass(BallPlan):
    """pass(Robot): push the ball toward a teammate."""

    speed = 0.45
    timeout = 6.0

    def aim(self, me: Seen, ball: Seen) -> Vec2d | None:
        key = self.context.key(_name(self.term, 0))
        if key is None or key[0] != self.context.view.team:
            return None
        mate = self.context.view.seen_robot(key)
        return None if mate is None else mate.point


class Clear(BallPlan):
    """clear: push the ball out of our defensive zone, forward and toward the near side."""

    timeout = 6.0

    def aim(self, me: Seen, ball: Seen) -> Vec2d | None:
        """Long and forward, toward the near side of the opponent half."""
        geo = self.context.view.geometry
        side = 1.0 if ball.point.y >= 0 else -1.0
        return Vec2d(geo.field.half_length, side * 0.4 * geo.field.half_width)

    def done(self, me: Seen, ball: Seen, aim: Vec2d) -> Status | None:
        geo = self.context.view.geometry
        if ball.point.x > geo.band_edges[1]:  # out of our two defensive bands
            return Status.SUCCEEDED
        return super().done(me, ball, aim)


class DribbleTo(BallPlan):
    """dribbleTo(Zone, Lane): carry the ball at the robot's front to a zone band and lane."""

    speed = 0.45  # slower would only let the chasers catch up
    timeout = 12.0

    def aim(self, me: Seen, ball: Seen) -> Vec2d | None:
        zone, lane = _name(self.term, 0), _name(self.term, 1)
        if zone not in ZONES or lane not in LANES:
            return None
        return self.context.view.geometry.cell_centre(zone, lane)

    def done(self, me: Seen, ball: Seen, aim: Vec2d) -> Status | None:
        zone, lane = _name(self.term, 0), _name(self.term, 1)
        if self.context.view.geometry.in_cell(ball.point, zone, lane):
            return Status.SUCCEEDED
        if (ball.point - me.point).length > 0.5:
            return Status.FAILED  # the ball got away
        return None


class Guard(Plan):
    """guard: the goalkeeper's plan: keep on a line just in front of our goal, where a shot
    would cross it (or between the ball and the middle of the goal), facing the field. It runs
    until something else is chosen."""

    timeout = float("inf")
    LINE = 0.11  # m in front of the goal line

    def act(self, me: Seen) -> tuple[BasicAction, Status]:
        geo = self.context.view.geometry
        ball = self.context.ball()
        goal = geo.own_goal()
        half = geo.field.goal_width / 2 - 0.05
        line = goal.x + self.LINE
        if ball is None:
            y = 0.0
        elif ball.velocity.x < -0.2 and ball.point.x > line:  # a shot: where it will cross
            y = ball.point.y + ball.velocity.y * (line - ball.point.x) / ball.velocity.x
        else:
            y = ball.point.y * 0.6
        spot = Vec2d(line, max(-half, min(half, y)))
        if (spot - me.point).length > 0.04:
            action, _ = drive_to(me, spot, CRUISE, tolerance=0.02)
            return action, Status.RUNNING
        facing = 0.0 if ball is None else (ball.point - me.point).angle
        if abs(facing) > 1.2:
            facing = 1.2 if facing > 0 else -1.2
        if abs(facing - me.theta) > 0.25:
            return turn_toward(me, facing), Status.RUNNING
        return STOP, Status.RUNNING


class Mark(Plan):
    """mark(Robot): stand between an opponent and our goal, close to the opponent."""

    timeout = float("inf")

    def act(self, me: Seen) -> tuple[BasicAction, Status]:
        key = self.context.key(_name(self.term, 0))
        if key is None or key[0] == self.context.view.team:
            return STOP, Status.FAILED
        seen = self.context.view.seen_robot(key)
        if seen is None:
            return STOP, Status.FAILED
        goal = self.context.view.geometry.own_goal()
        spot = seen.point + unit(goal - seen.point) * 0.28
        action, _ = drive_to(me, spot, CRUISE, tolerance=0.05)
        return action, Status.RUNNING


PLAN_TYPES: dict[tuple[str, int], Callable[[clingo.Symbol, Context], Plan]] = {
    ("goto", 1): GotoObject,
    ("goto", 2): GotoZone,
    ("pass", 1): Pass,
    ("kick", 0): Kick,
    ("dribbleTo", 2): DribbleTo,
    ("clear", 0): Clear,
    ("shoot", 0): Shoot,
    ("guard", 0): Guard,
    ("mark", 1): Mark,
}


class NoSchematicPlan(ValueError):
    """A selected plan that the plan library does not implement."""


def start_plan(term: clingo.Symbol, context: Context) -> Plan:
    factory = PLAN_TYPES.get((term.name, len(term.arguments)))
    if factory is None:
        raise NoSchematicPlan(f"{term}: no schematic plan {term.name}/{len(term.arguments)}")
    return factory(term, context)
