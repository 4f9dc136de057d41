"""The Small Size League's plan library: the same schematic plans as plans.py (the names and
arities of asp/executive/plans.lp), for omni-wheel robots with a kicker and a dribbler.

A plan step gives one ``OmniCommand``: a velocity in the robot's frame, a heading to turn to,
the kicker armed or not, the dribbler on or off. Every motion goes through ``Mover``, which
keeps the league's rules whatever the plan wants: nothing moves in halt; in stop, and at the
opponents' kick-off or free kick, a robot keeps ``KEEP_OFF`` from the ball and moves at most
``STOP_SPEED``; a field player stays out of both defence areas. Positions are in the team's
frame (attacking toward +x), as the sensorial sub-layer gives them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import clingo
from pymunk import Vec2d

from soccersim.actions import OMNI_STOP, OmniCommand
from soccersim.config import FieldConfig
from soccersim.frame import wrap_angle

from .geometry import LANES, ZONES, unit
from .plans import Context, Plan, PlanFactory, Status
from .sensorial import Seen

FRONT = 0.0965  # m from a robot's centre to the centre of a ball touching its front
SPOT = FRONT + 0.06  # m behind the ball's centre: where a robot lines up to kick it
ROBOT = 0.09  # m: a robot's radius (the rules' 180 mm diameter)
CRUISE = 2.0  # m/s
BRAKE = 2.5  # m/s^2: the speed profile slows down to arrive at rest
TURN_GAIN, TURN_MAX = 6.0, 6.0  # rad/s per rad of heading error; the most it turns at
STOP_SPEED = 1.2  # m/s: under the rules' 1.5 in stop
KEEP_OFF = 0.7  # m from the ball in stop: the rules' 0.5, with room for the camera's delay
AVOID = 0.42  # m: robots nearer than this push the path aside
RUN_OFF = 0.2  # m beyond the lines a robot may go (the boundary wall is 0.3 m out)
KICK_LINE = 0.04  # m off the line to the aim that still counts as behind the ball
KICK_HEADING = 0.15  # rad off the aim that still counts as facing it
BALL_CLEARANCE = 0.2  # m: a way to the ball's far side passing nearer than this rounds it
AREA_MARGIN = 0.12  # m: a field player's targets keep this far out of the defence areas ...
KICK_MARGIN = 0.06  # m: ... but its spot behind a ball to kick only this (its centre outside)
AREA_STOP = 0.04  # m: a field player's centre stops this far out of a defence area, ...
AREA_BRAKE = 1.5  # m/s^2: ... braking at this (under the robot's 3.5, which it shares with
#: turning its way and which it reaches only after the command's delay)
LAG = 0.08  # s: the camera's delay and the radio's latency, which a robot drives on unseen
#: game states (team-relative, the percept's gameState/1) in which the ball is not ours
KEEP_AWAY = frozenset({"stop", "theirKickoff", "theirFreeKick"})


@dataclass(frozen=True)
class Mover:
    """One robot's motion under the rules: where to go and which way to face, as a command."""

    context: Context
    me: Seen

    @property
    def state(self) -> str | None:
        return self.context.view.game_state

    def toward(self, target: Vec2d, heading: float, speed: float = CRUISE, *,
               kick: float = 0.0, chip: bool = False, dribble: bool = False,
               avoid_ball: bool = False, margin: float = AREA_MARGIN) -> OmniCommand:
        """Drive to ``target`` (slowing to arrive there at rest) while turning to
        ``heading``, round other robots (and round the ball with ``avoid_ball``); a field
        player's target is kept ``margin`` out of the defence areas."""
        if self.state == "halt":
            return OMNI_STOP
        view, me = self.context.view, self.me
        ball = self.context.ball()
        keep_away = self.state in KEEP_AWAY and ball is not None
        field = view.geometry.field
        if keep_away and ball is not None:
            if (me.point - ball.point).length < KEEP_OFF:  # first out, whatever the plan
                target = _outside(me.point, ball.point, KEEP_OFF + 0.05, field.half_length,
                                  field.half_width)
            else:
                target = _outside(target, ball.point, KEEP_OFF + 0.1, field.half_length,
                                  field.half_width)
                target = _round(me.point, target, ball.point, KEEP_OFF)
            speed = min(speed, STOP_SPEED)
            kick = 0.0
        if self.context.me != 0:
            target = _out_of_defence_areas(target, field, margin)
            target = _round_defence_areas(me.point, target, field, margin)
            target = _out_of_goals(me.point, target, field)
        offset = target - me.point
        distance = offset.length
        u = unit(offset)
        v = u * min(speed, math.sqrt(2 * BRAKE * distance), 4.0 * distance)
        mine = (view.team, self.context.me)
        # plain floats (the same arithmetic as Vec2d's): every robot, every step, every agent
        mx, my = me.point
        ux, uy = u
        vx, vy = v
        ahead = min(distance, AVOID * 2)
        for key, other in view.seen_all()[1].items():
            if other is None or key == mine:
                continue
            rx, ry = other.point.x - mx, other.point.y - my
            along, lateral = rx * ux + ry * uy, ux * ry - uy * rx
            if 0.0 < along < ahead and abs(lateral) < AVOID:
                # on the way: step aside, away from the side it stands on (sideways, so
                # that two robots in each other's way pass instead of pushing head on)
                side = -1.0 if lateral > 0 else 1.0
                aside = side * 1.2 * (AVOID - abs(lateral)) / AVOID
                vx, vy = vx + -uy * aside, vy + ux * aside
            gap = math.sqrt(rx**2 + ry**2)
            if gap < 0.2:
                push = unit(Vec2d(rx, ry)) * (0.6 * (0.2 - gap) / 0.2)
                vx, vy = vx - push.x, vy - push.y
        v = Vec2d(vx, vy)
        if ball is not None and (avoid_ball or keep_away):
            away = me.point - ball.point
            reach = KEEP_OFF if keep_away else 0.2
            if away.length < reach:
                escape = _outside(me.point, ball.point, reach, field.half_length,
                                  field.half_width) - ball.point
                v += unit(escape) * (2.0 * (reach - away.length) / reach + 0.3)
        if keep_away and ball is not None:
            # near the circle, nothing (a robot in the way, the path) takes it further in
            out = unit(me.point - ball.point)
            inward = -v.dot(out)
            if inward > 0 and (me.point - ball.point).length < KEEP_OFF + 0.15:
                v += out * inward
        if v.length > speed:
            v = v * (speed / v.length)
        return self.drive(v, heading, kick=kick, chip=chip, dribble=dribble)

    def drive(self, v: Vec2d, heading: float, *, kick: float = 0.0, chip: bool = False,
              dribble: bool = False) -> OmniCommand:
        """Drive at ``v`` (the team's frame) while turning to ``heading``, as a command in the
        robot's frame; in halt nothing moves. ``toward`` ends here; a plan that steers itself
        calls it only when the ball is its to play (the rules of stop are ``toward``'s)."""
        if self.state == "halt":
            return OMNI_STOP
        if self.context.me != 0:
            v = _area_brake(self.me, v, self.context.view.geometry.field)
        local = v.rotated(-self.me.theta)
        omega = max(-TURN_MAX, min(TURN_MAX, TURN_GAIN * wrap_angle(heading - self.me.theta)))
        return OmniCommand(round(local.x, 2), round(local.y, 2), round(omega, 2),
                           kick_speed=kick, chip=chip, dribble=dribble)

    def kick(self, ball: Vec2d, aim: Vec2d, speed: float, chip: bool = False,
             ) -> tuple[OmniCommand, bool]:
        """Get behind the ball on the line from ``aim`` and drive into it with the kicker
        armed; the flag says whether it is armed this step."""
        me = self.me
        field = self.context.view.geometry.field
        if self.context.me != 0:  # a field player: not from in our defence area
            aim = _kickable_aim(ball, aim, field.half_length - field.penalty_depth - KICK_MARGIN,
                                field.penalty_width / 2 + KICK_MARGIN)
        else:  # the goalkeeper: not from in its goal
            aim = _kickable_aim(ball, aim, field.half_length - ROBOT - 0.01, _goal_span(field))
        u = unit(aim - ball)
        rel = me.point - ball
        along, lateral = rel.dot(u), u.cross(rel)
        facing = abs(wrap_angle(u.angle - me.theta))
        bearing = abs(wrap_angle((ball - me.point).angle - me.theta))
        ours = self.state not in KEEP_AWAY and self.state != "halt"
        behind = along < -(FRONT - 0.02)  # its centre behind the ball's: it can reach it
        if ours and behind and abs(lateral) < KICK_LINE and facing < KICK_HEADING:
            # on the line: drive along it into the ball, steering back onto it
            normal = Vec2d(-u.y, u.x)
            v = u * 1.0 - normal * max(-0.3, min(0.3, 6.0 * lateral))
            return self.drive(v, u.angle, kick=speed, chip=chip), True
        if ours and rel.length < FRONT + 0.1 and bearing < 0.35 and facing < 0.3:
            # the ball at the front, the aim nearly ahead: kick it as it is
            return self.toward(ball + unit(ball - me.point) * 0.2, u.angle, 1.0, kick=speed,
                               chip=chip), True
        if ours and rel.length < 0.4 and facing < 0.7 and \
                bearing < 0.5 and self._contested(ball):
            # another robot at the ball: no time to line up, go at it with the kicker armed
            return self.toward(ball + unit(ball - me.point) * 0.2, u.angle, 1.5, kick=speed,
                               chip=chip), True
        spot = ball - u * SPOT
        if not behind and (spot - me.point).x < 0.0 and \
                _passes_near(me.point, spot, ball, BALL_CLEARANCE):
            # the way to the spot behind the ball runs through it toward our own goal: round
            # the ball, first to its side, then behind it (driving straight, a robot coming
            # back past the ball knocked it toward our goal; one going the other way may)
            normal = Vec2d(-u.y, u.x) * (1.0 if lateral >= 0 else -1.0)
            waypoint = ball + normal * 0.3 if along > 0.1 else ball - u * 0.25 + normal * 0.25
            return self.toward(waypoint, u.angle, avoid_ball=True, margin=KICK_MARGIN), False
        return self.toward(spot, u.angle, CRUISE if (spot - me.point).length > 0.4 else 1.0,
                           avoid_ball=not behind and abs(lateral) > KICK_LINE,
                           margin=KICK_MARGIN), False


    def _contested(self, ball: Vec2d) -> bool:
        """Whether another robot is at the ball (within 0.25 m)."""
        view = self.context.view
        mine = (view.team, self.context.me)
        return any(other is not None and key != mine and (other.point - ball).length < 0.25
                   for key, other in view.seen_all()[1].items())


def _passes_near(start: Vec2d, end: Vec2d, point: Vec2d, distance: float) -> bool:
    """Whether the segment from ``start`` to ``end`` passes within ``distance`` of ``point``."""
    way = end - start
    length2 = way.dot(way)
    t = 0.0 if length2 < 1e-12 else max(0.0, min(1.0, (point - start).dot(way) / length2))
    return (start + way * t - point).length < distance


def intercept(me: Seen, ball: Seen, speed: float = CRUISE) -> Vec2d:
    """Where to meet a rolling ball: where it will be by the time the robot can be there
    (the time to go there, refined twice; at most 1.5 s ahead), not where it is now."""
    v = ball.velocity
    if v.length < 0.5:
        return ball.point
    t = (ball.point - me.point).length / speed
    for _ in range(2):
        t = min(1.5, (ball.point + v * t - me.point).length / speed)
    return ball.point + v * t


def _outside(point: Vec2d, centre: Vec2d, radius: float, half_length: float,
             half_width: float) -> Vec2d:
    """The point, moved out of the circle round ``centre`` if it lies inside: straight out,
    or, where that would leave the field and its run-off (a ball in a corner or at a line),
    out at the nearest angle that stays on it."""
    offset = point - centre
    if offset.length >= radius:
        return point
    direction = unit(offset)
    for turn in (0.0, 0.5, -0.5, 1.0, -1.0, 1.5, -1.5, 2.0, -2.0, 2.5, -2.5, math.pi):
        out = centre + direction.rotated(turn) * radius
        if abs(out.x) < half_length + RUN_OFF and abs(out.y) < half_width + RUN_OFF:
            return out
    return centre + unit(-centre) * radius


def _round(me: Vec2d, target: Vec2d, centre: Vec2d, radius: float) -> Vec2d:
    """Where to head for ``target`` without crossing the circle round ``centre``: the target,
    or a point on the circle's edge (a little outside) turned from ``me`` toward it."""
    way = target - me
    length = way.length
    if length < 1e-6:
        return target
    u = unit(way)
    along = (centre - me).dot(u)
    if not 0.0 < along < length or abs(u.cross(centre - me)) >= radius:
        return target
    start = unit(me - centre)
    side = 1.0 if start.cross(unit(target - centre)) >= 0 else -1.0
    return centre + start.rotated(side * 0.7) * (radius + 0.1)


def _out_of_defence_areas(point: Vec2d, field: FieldConfig, margin: float) -> Vec2d:
    """The point, moved out of both defence areas (and ``margin`` round them) if it lies
    inside."""
    inner = field.half_length - field.penalty_depth - margin
    if abs(point.x) > inner and abs(point.y) < field.penalty_width / 2 + margin:
        return Vec2d(math.copysign(inner, point.x), point.y)
    return point


def _area_brake(me: Seen, v: Vec2d, field: FieldConfig) -> Vec2d:
    """A field player's velocity, its part toward a defence area cut to what stops its centre
    ``AREA_STOP`` out of the area at ``AREA_BRAKE``, after the ``LAG`` it drives on at the
    speed it has. A target kept out of the area is not enough: a defender coming back at
    full speed for a ball at our area's edge, stepping aside round a robot on the way, ran
    0.3 m into the area, and the ball it met there went into our goal off the keeper."""
    depth, half, length = (field.half_length - field.penalty_depth, field.penalty_width / 2,
                           field.half_length)
    # plain floats (the same arithmetic as Vec2d's): every field player, every step
    px, py = me.point
    wx, wy = me.velocity
    vx, vy = v
    for side in (-1.0, 1.0):
        if side * px > length:
            continue  # beyond the goal line: its way out in front of the line is through it
        # the nearest point of the area (the part of it on the field) and the way out of it
        ox = px - side * max(depth, min(length, side * px))
        oy = py - max(-half, min(half, py))
        gap = math.sqrt(ox**2 + oy**2)
        if gap < 1e-9:
            continue  # inside: its target is out of the area, and braking would keep it in
        ux, uy = ox / gap, oy / gap
        room = gap - AREA_STOP - LAG * max(0.0, -(wx * ux + wy * uy))
        inward, most = -(vx * ux + vy * uy), math.sqrt(2 * AREA_BRAKE * max(0.0, room))
        if inward > most:
            vx, vy = vx + ux * (inward - most), vy + uy * (inward - most)
    return Vec2d(vx, vy)


def _round_defence_areas(me: Vec2d, target: Vec2d, field: FieldConfig, margin: float,
                         ) -> Vec2d:
    """Where a field player heads for ``target`` without crossing a defence area (and
    ``margin`` round it): the target, or the area's front corner on the way. Heading
    straight for a rolling ball's meeting point behind an area took robots through it."""
    inner = field.half_length - field.penalty_depth - margin
    wide = field.penalty_width / 2 + margin
    for side in (-1.0, 1.0):
        near, far = side * me.x, side * target.x
        if far <= inner and near <= inner:
            continue  # both ends in front of this area
        if near > inner and abs(me.y) < wide:
            continue  # inside it: the target is out of it, straight there
        # the part of the way beyond the area's front line, and where it runs across
        t0 = 0.0 if near >= inner else (inner - near) / (far - near)
        t1 = 1.0 if far >= inner else (inner - near) / (far - near)
        y0, y1 = me.y + (target.y - me.y) * t0, me.y + (target.y - me.y) * t1
        if min(y0, y1) >= wide or max(y0, y1) <= -wide:
            continue  # beside the area all the way
        beside = me.y if near > inner else target.y  # the corner on the side it goes round
        return Vec2d(side * (inner - 0.05), math.copysign(wide + 0.05, beside))
    return target


def _kickable_aim(ball: Vec2d, aim: Vec2d, limit: float, half_span: float) -> Vec2d:
    """The aim, turned toward the touchline just enough that the spot behind the ball to
    kick it lies out of the place in our half a robot may not stand in (``limit`` or more
    from the halfway line, within ``half_span`` of the long axis: our defence area, for a
    field player; our goal, for the goalkeeper). At the edge of our area a field player
    could not get behind a ball to kick it up the field, and went round it until an
    opponent shot; a goalkeeper after a ball beside its goal at the line drove into the
    goal's side. (At their area nothing turns: a shot is not given up for a kick aside.)"""
    u = unit(aim - ball)
    spot = ball - u * SPOT
    if spot.x >= -limit or abs(spot.y) >= half_span:
        return aim
    along = (ball.x + limit) / SPOT  # the kick's component up the field, at most
    if along < -1.0:
        return aim  # deep in the area: the goalkeeper's ball
    across = math.copysign(math.sqrt(1.0 - along * along), u.y if abs(u.y) > 0.05 else ball.y)
    return ball + Vec2d(along, across) * (aim - ball).length


def _goal_span(field: FieldConfig) -> float:
    """How far from the long axis a robot's centre clears a goal's frame."""
    return field.goal_width / 2 + 2 * field.wall_radius + ROBOT + 0.06


def _out_of_goals(me: Vec2d, target: Vec2d, field: FieldConfig) -> Vec2d:
    """Where a field player heads for ``target`` from beyond a goal line: straight out in
    front of the line first when it is in the goal, at its mouth, or beside its frame with
    the target across the goal. A goal's sides and back stand behind the line, with no room
    behind it for a robot: one that followed the ball out there and drove straight at a ball
    across the goal stayed pinned against the frame (three of a team, minutes of a match)."""
    front = field.half_length - ROBOT - 0.06  # a robot's body clears the goal line from here
    span = _goal_span(field)
    side = 1.0 if me.x > 0 else -1.0
    if side * me.x <= front or abs(me.y) >= span:
        return target
    beside = abs(me.y) >= field.goal_width / 2  # beside the frame, not in the mouth
    if beside and target.y * math.copysign(1.0, me.y) >= span:
        return target  # the target on this side of the goal: nothing in the way
    return Vec2d(side * (front - 0.05), me.y)


class OmniPlan(Plan):
    """A plan of the SSL library: ``act`` with a ``Mover`` (the base's backing-off reflex
    is for basic actions only: an omni robot goes round what blocks it)."""

    def mover(self, me: Seen) -> Mover:
        return Mover(self.context, me)


class GotoObject(OmniPlan):
    """goto(ball) or goto(Robot): go to an object; succeeded next to it."""

    def act(self, me: Seen) -> tuple[OmniCommand, Status]:
        target = self.arguments[0]
        seen = self.context.seen_object(target)
        reach = FRONT + 0.05 if target == "ball" else 0.35
        if seen is None:
            return OMNI_STOP, Status.FAILED
        if (seen.point - me.point).length < reach:
            return OMNI_STOP, Status.SUCCEEDED
        heading = (seen.point - me.point).angle
        return self.mover(me).toward(seen.point, heading), Status.RUNNING


class GotoZone(OmniPlan):
    """goto(Zone, Lane): go to a zone band and lane; succeeded at its centre."""

    def act(self, me: Seen) -> tuple[OmniCommand, Status]:
        zone, lane = self.arguments[0], self.arguments[1]
        if zone not in ZONES or lane not in LANES:
            return OMNI_STOP, Status.FAILED
        target = self.context.view.geometry.cell_centre(zone, lane)
        if (target - me.point).length < 0.15:
            return OMNI_STOP, Status.SUCCEEDED
        ball = self.context.ball()
        heading = me.theta if ball is None else (ball.point - me.point).angle
        return self.mover(me).toward(target, heading), Status.RUNNING


class KickPlan(OmniPlan):
    """A plan that kicks the ball toward an aim; it fails when the ball is lost."""

    chip = False

    def aim(self, me: Seen, ball: Seen) -> Vec2d | None:
        raise NotImplementedError

    def speed(self, ball: Seen, aim: Vec2d) -> float:
        return 5.0

    def act(self, me: Seen) -> tuple[OmniCommand, Status]:
        ball = self.context.ball()
        if ball is None:
            return OMNI_STOP, Status.FAILED
        aim = self.aim(me, ball)
        if aim is None:
            return OMNI_STOP, Status.FAILED
        if self.kicked(me, ball, aim):
            return OMNI_STOP, Status.SUCCEEDED
        meet = ball.point if (ball.point - me.point).length < 0.3 else intercept(me, ball)
        command, _ = self.mover(me).kick(meet, aim, self.speed(ball, aim), self.chip)
        return command, Status.RUNNING

    def kicked(self, me: Seen, ball: Seen, aim: Vec2d) -> bool:
        """Succeeded once the ball runs fast toward the aim, away from us."""
        toward = ball.velocity.dot(unit(aim - ball.point))
        return toward > 1.0 and (ball.point - me.point).length > 0.25


class Shoot(KickPlan):
    """shoot: kick at the half of their goal their keeper is not in, as hard as allowed."""

    timeout = 8.0

    def aim(self, me: Seen, ball: Seen) -> Vec2d | None:
        geo = self.context.view.geometry
        goal = geo.their_goal()
        half = geo.field.goal_width / 2 - 0.08
        keeper = self.context.nearest_opponent(goal, 1.2)
        side = 1.0 if keeper is None or keeper.y <= 0 else -1.0
        return Vec2d(goal.x, side * half)

    def speed(self, ball: Seen, aim: Vec2d) -> float:
        return 6.4


class Kick(KickPlan):
    """kick: kick the ball the way the robot faces when the plan starts."""

    timeout = 4.0

    def __init__(self, term: clingo.Symbol, context: Context) -> None:
        super().__init__(term, context)
        self.heading: float | None = None

    def aim(self, me: Seen, ball: Seen) -> Vec2d | None:
        if self.heading is None:
            self.heading = me.theta
        return ball.point + Vec2d(math.cos(self.heading), math.sin(self.heading))

    def speed(self, ball: Seen, aim: Vec2d) -> float:
        return 4.0


class Pass(KickPlan):
    """pass(Robot): kick the ball to a teammate, hard enough to arrive at about
    ``ARRIVE`` m/s (the ball's sliding deceleration, the conservative one)."""

    timeout = 6.0
    ARRIVE, SLIDING = 1.5, 3.0

    def aim(self, me: Seen, ball: Seen) -> Vec2d | None:
        mate = self.context.seen_robot_named(self.arguments[0], ours=True)
        return None if mate is None else mate.point

    def speed(self, ball: Seen, aim: Vec2d) -> float:
        distance = (aim - ball.point).length
        return min(6.5, math.sqrt(self.ARRIVE ** 2 + 2 * self.SLIDING * distance))


class Clear(KickPlan):
    """clear: chip the ball out of our half, toward the near side of theirs."""

    timeout = 6.0
    chip = True

    def aim(self, me: Seen, ball: Seen) -> Vec2d | None:
        field = self.context.view.geometry.field
        side = 1.0 if ball.point.y >= 0 else -1.0
        return Vec2d(field.half_length * 0.5, side * 0.6 * field.half_width)

    def kicked(self, me: Seen, ball: Seen, aim: Vec2d) -> bool:
        if ball.point.x > self.context.view.geometry.band_edges[1]:
            return True
        return super().kicked(me, ball, aim)


class DribbleTo(OmniPlan):
    """dribbleTo(Zone, Lane): take the ball on the dribbler and carry it, slowly, to a zone
    band and lane."""

    timeout = 12.0
    CARRY = 0.8  # m/s with the ball on the dribbler

    def act(self, me: Seen) -> tuple[OmniCommand, Status]:
        zone, lane = self.arguments[0], self.arguments[1]
        ball = self.context.ball()
        if ball is None or zone not in ZONES or lane not in LANES:
            return OMNI_STOP, Status.FAILED
        geo = self.context.view.geometry
        target = geo.cell_centre(zone, lane)
        if geo.in_cell(ball.point, zone, lane):
            return OMNI_STOP, Status.SUCCEEDED
        offset = ball.point - me.point
        if offset.length > 0.6:
            return OMNI_STOP, Status.FAILED  # the ball got away
        mover = self.mover(me)
        at_front = offset.length < FRONT + 0.03 and \
            abs(wrap_angle(offset.angle - me.theta)) < 0.4
        if not at_front:  # take it on the dribbler, facing where it goes
            command, _ = mover.kick(ball.point, target, 0.0)
            return OmniCommand(command.vx, command.vy, command.omega, dribble=True), \
                Status.RUNNING
        heading = (target - me.point).angle
        command = mover.toward(target, heading, self.CARRY, dribble=True)
        return command, Status.RUNNING


class Guard(OmniPlan):
    """guard: the goalkeeper keeps on its goal line, facing the ball, where a shot would
    cross it (or between the ball and the goal's middle), and chips a slow ball in its
    defence area out to the side."""

    timeout = float("inf")
    LINE = 0.12  # m in front of the goal line
    ACROSS = 0.25  # m: a ball across the mouth whose path passes nearer the line than LINE + this
    DEEPEST = 0.05  # m in front of the goal line: the keeper's centre no deeper

    def act(self, me: Seen) -> tuple[OmniCommand, Status]:
        geo = self.context.view.geometry
        field = geo.field
        ball = self.context.ball()
        x = geo.own_goal().x + self.LINE
        half = field.goal_width / 2 - 0.06
        mover = self.mover(me)
        if ball is None:
            return mover.toward(Vec2d(x, 0.0), 0.0, 3.0), Status.RUNNING
        in_area = ball.point.x < -field.half_length + field.penalty_depth and \
            abs(ball.point.y) < field.penalty_width / 2
        if in_area and ball.velocity.length < 0.5 and self.context.view.game_state in (
                None, "running", "ourFreeKick"):
            side = 1.0 if ball.point.y >= 0 else -1.0
            command, _ = mover.kick(ball.point, Vec2d(0.0, side * field.half_width * 0.7),
                                    4.5, chip=True)
            return command, Status.RUNNING
        v = ball.velocity
        if abs(v.y) > 1.0 and abs(v.y) > 2.0 * abs(v.x) and v.y * ball.point.y < 0 and \
                abs(ball.point.y) > half:
            # a ball coming across the mouth from the side (a shot from a corner, along the
            # line): met at the near post with its path through the keeper's centre, so that
            # the flat front sends it back the way it came; met off centre, the round side
            # turned it into the goal
            post = math.copysign(half, ball.point.y)
            path = ball.point.x + v.x * (post - ball.point.y) / v.y
            if path < x + self.ACROSS:
                target = Vec2d(max(geo.own_goal().x + self.DEEPEST, path), post)
                return mover.toward(target, (ball.point - me.point).angle, 3.0), Status.RUNNING
        if v.x < -0.3 and ball.point.x > x:  # a shot: where it will cross
            y = ball.point.y + v.y * (x - ball.point.x) / v.x
        else:
            y = ball.point.y * 0.5
        target = Vec2d(x, max(-half, min(half, y)))
        heading = (ball.point - me.point).angle
        return mover.toward(target, heading, 3.0), Status.RUNNING


class Mark(OmniPlan):
    """mark(Robot): stand between an opponent and our goal, 0.4 m from the opponent;
    mark(ball): between the ball and our goal (in stop and at their restarts the rules
    keep it farther off the ball)."""

    timeout = float("inf")

    def act(self, me: Seen) -> tuple[OmniCommand, Status]:
        name = self.arguments[0]
        seen = self.context.ball() if name == "ball" else \
            self.context.seen_robot_named(name, ours=False)
        if seen is None:
            return OMNI_STOP, Status.FAILED
        goal = self.context.view.geometry.own_goal()
        spot = seen.point + unit(goal - seen.point) * 0.4
        return self.mover(me).toward(spot, (seen.point - me.point).angle), Status.RUNNING


#: the SSL plan library, by name and arity (asp/executive/plans.lp declares the same)
OMNI_PLAN_TYPES: dict[tuple[str, int], PlanFactory] = {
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
