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
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from enum import StrEnum

import clingo
from pymunk import Vec2d

from soccersim.actions import STOP, BasicAction, Command, Motion, backward, forward
from soccersim.frame import wrap_angle

from .control import (
    BALL_OFFSET,
    CRUISE,
    Bounds,
    drive_to,
    push_toward,
    turn_toward,
    unicycle,
)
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
    #: the plan library the robot's plans come from: its league's (None: the paper league's
    #: ``PLAN_TYPES``; the Small Size League's is omni_plans.py's ``OMNI_PLAN_TYPES``)
    library: Mapping[tuple[str, int], PlanFactory] | None = None

    @property
    def now(self) -> float:
        return self.view.now

    def my(self) -> Seen | None:
        return self.view.seen_all()[1].get((self.view.team, self.me))

    def ball(self) -> Seen | None:
        return self.view.seen_all()[0]

    @property
    def bounds(self) -> Bounds:
        field = self.view.geometry.field
        return Bounds(field.half_length, field.half_width)

    def key(self, name: str) -> Key | None:
        """A relative robot name (me, t1, o2) as a robot key."""
        return robot_key(self.view.team, name, self.me)

    def seen_object(self, name: str) -> Seen | None:
        """The ball, or a robot by its relative name, as seen now (None: not seen)."""
        if name == "ball":
            return self.ball()
        key = self.key(name)
        return None if key is None else self.view.seen_all()[1].get(key)

    def seen_robot_named(self, name: str, ours: bool) -> Seen | None:
        """A teammate (``ours``) or an opponent by its relative name, as seen now; None when
        the name is not one of those, or the robot is not seen."""
        key = self.key(name)
        if key is None or (key[0] == self.view.team) != ours:
            return None
        return self.view.seen_all()[1].get(key)

    def nearest_opponent(self, point: Vec2d, within: float) -> Vec2d | None:
        """Where the opponent nearest ``point`` stands, if one is within ``within`` of it."""
        team, robots = self.view.team, self.view.seen_all()[1]
        px, py = point
        nearest: tuple[float, Vec2d] | None = None
        for key, r in robots.items():
            if key[0] == team or r is None:
                continue
            dx, dy = r.point.x - px, r.point.y - py
            distance = math.sqrt(dx**2 + dy**2)  # Vec2d.length's own arithmetic
            if distance < within and (nearest is None or distance < nearest[0]):
                nearest = (distance, r.point)  # the first of equals, as min() gave
        return None if nearest is None else nearest[1]


class Plan(ABC):
    """A schematic plan. ``timeout`` bounds how long it may run before it fails."""

    timeout = 10.0
    #: stuck: told to move, the robot has moved less than ``STUCK_DISTANCE`` in ``STUCK_TIME``
    STUCK_TIME, STUCK_DISTANCE, STUCK_TURN, BACK_OFF = 1.0, 0.03, 0.15, 0.4

    def __init__(self, term: clingo.Symbol, context: Context) -> None:
        self.term = term
        #: the term's arguments as names (``goto(ball)``: "ball"), read once: a plan steps
        #: every frame, and each look into a clingo symbol is a call into clingo
        self.arguments = tuple(map(_argument_name, term.arguments))
        self.context = context
        self.started = context.now
        self._anchor: tuple[float, Vec2d, float] | None = None
        self._backing_until = -1.0

    def step(self) -> tuple[Command, Status]:
        me = self.context.my()
        now = self.context.now
        if me is None:  # we do not even see ourselves: stand still, the plan goes on
            return STOP, Status.RUNNING
        if now - self.started > self.timeout:
            return STOP, Status.FAILED
        if now < self._backing_until:
            return BACK, Status.RUNNING
        action, status = self.act(me)
        if isinstance(action, BasicAction) and self._stuck(me, action, now):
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
    def act(self, me: Seen) -> tuple[Command, Status]: ...


def _argument_name(arg: clingo.Symbol) -> str:
    return arg.name if arg.type == clingo.SymbolType.Function else str(arg)


class GotoObject(Plan):
    """goto(ball) or goto(Robot): go to an object; succeeded next to it."""

    def act(self, me: Seen) -> tuple[BasicAction, Status]:
        target = self.arguments[0]
        seen = self.context.seen_object(target)
        reach = BALL_OFFSET + 0.05 if target == "ball" else 0.25
        if seen is None:
            return STOP, Status.FAILED
        action, arrived = drive_to(me, seen.point, CRUISE, tolerance=reach)
        return action, Status.SUCCEEDED if arrived else Status.RUNNING


class GotoZone(Plan):
    """goto(Zone, Lane): go to a zone band and lane; succeeded at its centre."""

    def act(self, me: Seen) -> tuple[BasicAction, Status]:
        zone, lane = self.arguments[0], self.arguments[1]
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

    KEEPER_ZONE = 0.35  # m: an opponent this near the middle of their goal line keeps it
    SWITCH = 0.05  # m: how far their keeper must come to the chosen side to change it

    def __init__(self, term: clingo.Symbol, context: Context) -> None:
        super().__init__(term, context)
        self.side: float | None = None  # +1 or -1: the half of the mouth aimed at

    def aim(self, me: Seen, ball: Seen) -> Vec2d | None:
        geo = self.context.view.geometry
        goal = geo.their_goal()
        half = geo.field.goal_width / 2 - 0.08  # inside the mouth, clear of the posts
        keeper = self.context.nearest_opponent(goal, self.KEEPER_ZONE)
        if keeper is None:  # an open goal: on the side of the ball
            return Vec2d(goal.x + 0.1, max(-half, min(half, ball.point.y * 0.5)))
        # the half of the mouth their keeper is not in; kept until the keeper comes to it
        if self.side is None or keeper.y * self.side > self.SWITCH:
            self.side = -1.0 if keeper.y > 0 else 1.0
        return Vec2d(goal.x + 0.1, self.side * half)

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
        mate = self.context.seen_robot_named(self.arguments[0], ours=True)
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
        zone, lane = self.arguments[0], self.arguments[1]
        if zone not in ZONES or lane not in LANES:
            return None
        return self.context.view.geometry.cell_centre(zone, lane)

    def done(self, me: Seen, ball: Seen, aim: Vec2d) -> Status | None:
        zone, lane = self.arguments[0], self.arguments[1]
        if self.context.view.geometry.in_cell(ball.point, zone, lane):
            return Status.SUCCEEDED
        if (ball.point - me.point).length > 0.5:
            return Status.FAILED  # the ball got away
        return None


class Guard(Plan):
    """guard: the goalkeeper's plan. It keeps on a rail just in front of our goal line, side
    on (facing along the line, either way), and moves along it by driving forward and backward
    to where a shot would cross the line (or between the ball and the middle of the goal).

    Side on, it moves at once, without turning, and what it pushes goes along the line, not
    over it: turning on the spot sweeps its corners (0.129 m from its centre) over a line it
    stands 0.11 m in front of, and a ball there with them. So it turns only to come back to
    the rail, and it meets a ball that comes at the goal side on, still moving along the
    rail (a keeper that turned to face such a ball stood still, offered its corners and was
    beaten at its side). A ball near it and inside its penalty area's depth is its own (it
    never follows one out): level with it or behind it, it leaves it alone, standing still;
    within its corners' reach it never turns, driving straight on only when the ball is ahead
    and it faces the field; farther, a loose ball or one it faces it pushes out, from where it
    stands through the ball. It runs until something else is chosen."""

    timeout = float("inf")
    RAIL = 0.11  # m from the goal line to the keeper's centre
    NEAR = 0.3  # m: a ball nearer than this is the keeper's to deal with
    LEVEL = 0.02  # m: a near ball less than this in front of the keeper's centre is level
    CHARGE = 0.15  # m: how far through the ball the keeper charges it
    LOOSE = 0.25  # m/s: a ball slower than this is loose, for the keeper to charge
    FACING = 0.6  # rad: a ball within this of the keeper's heading is one it can push out
    SPEED = 0.5  # m/s along the rail
    STEER = 0.3  # rad: the most the keeper steers off the rail's direction to correct x
    SWEEP = 0.16  # m: a ball nearer its centre than this its corners sweep when it turns

    def act(self, me: Seen) -> tuple[BasicAction, Status]:
        geo = self.context.view.geometry
        ball = self.context.ball()
        rail = geo.own_goal().x + self.RAIL
        # its centre goes as far as each post: its body then closes the gap between the post
        # and a ball rolling in along the goal line from the corner
        half = geo.field.goal_width / 2
        if ball is None:
            y = 0.0
        elif ball.velocity.x < -0.2 and ball.point.x > rail:  # a shot: where it will cross
            y = ball.point.y + ball.velocity.y * (rail - ball.point.x) / ball.velocity.x
        else:
            y = ball.point.y * 0.6
        target = Vec2d(rail, max(-half, min(half, y)))
        toward = None if ball is None else ball.point - me.point
        # a ball near it and in its penalty area is the keeper's; it never follows one out
        near = ball is not None and toward is not None and toward.length < self.NEAR and \
            ball.point.x < geo.own_goal().x + geo.field.penalty_depth
        if near and ball is not None and toward is not None:
            if ball.point.x < me.point.x + self.LEVEL:
                # the ball is beside the keeper or between it and the goal line: whatever the
                # keeper did would push it in, and a ball left alone seldom rolls in
                return STOP, Status.RUNNING
            facing = abs(wrap_angle(toward.angle - me.theta))
            if toward.length < self.SWEEP:
                # within reach of its corners: turning would sweep it, so only straight on
                ahead = facing < self.FACING and math.cos(me.theta) > 0.3
                return (forward(CRUISE) if ahead else STOP), Status.RUNNING
            if ball.velocity.length < self.LOOSE or facing < self.FACING:
                # a loose ball in front, or one it faces: push it out, from where the keeper
                # stands through the ball, before an opponent comes to push it in
                action, _ = drive_to(me, ball.point + unit(toward) * self.CHARGE, CRUISE,
                                     tolerance=0.02)
                return action, Status.RUNNING
        # the rail's direction nearer the robot's heading: +y or -y
        heading = math.pi / 2 if math.sin(me.theta) >= 0 else -math.pi / 2
        off = abs(me.point.x - rail)
        if off > 0.08 or abs(wrap_angle(heading - me.theta)) > 0.6:
            if near:  # a ball rolling at it: block it as it stands, turning would sweep it
                return STOP, Status.RUNNING
            if off > 0.04:  # back to the rail first
                action, _ = drive_to(me, target, CRUISE, tolerance=0.03)
                return action, Status.RUNNING
            return turn_toward(me, heading), Status.RUNNING
        along = math.sin(heading)  # +1 when heading +y
        error = target.y - me.point.y
        v = max(-self.SPEED, min(self.SPEED, 3.0 * error * along))
        if abs(error) < 0.015:
            v = 0.0
        # steer back toward the rail while moving (the direction of travel gains an x part)
        correction = max(-self.STEER, min(self.STEER, 4.0 * (rail - me.point.x)))
        desired = heading - correction * (1.0 if v >= 0 else -1.0) * along
        omega = max(-2.0, min(2.0, 4.0 * wrap_angle(desired - me.theta)))
        return unicycle(v, omega), Status.RUNNING


class Mark(Plan):
    """mark(Robot): stand between an opponent and our goal, close to the opponent;
    mark(ball): between the ball and our goal, as close to it."""

    timeout = float("inf")

    def act(self, me: Seen) -> tuple[BasicAction, Status]:
        name = self.arguments[0]
        seen = self.context.ball() if name == "ball" else \
            self.context.seen_robot_named(name, ours=False)
        if seen is None:
            return STOP, Status.FAILED
        goal = self.context.view.geometry.own_goal()
        spot = seen.point + unit(goal - seen.point) * 0.28
        action, _ = drive_to(me, spot, CRUISE, tolerance=0.05)
        return action, Status.RUNNING


PlanFactory = Callable[[clingo.Symbol, "Context"], "Plan"]

PLAN_TYPES: dict[tuple[str, int], PlanFactory] = {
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
    library = PLAN_TYPES if context.library is None else context.library
    factory = library.get((term.name, len(term.arguments)))
    if factory is None:
        raise NoSchematicPlan(f"{term}: no schematic plan {term.name}/{len(term.arguments)}")
    return factory(term, context)
