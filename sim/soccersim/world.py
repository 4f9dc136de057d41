"""The physical world: a top-down pymunk field with walls, goals, a ball and two teams.

Top-down friction follows pymunk's ``tank.py`` example: there is no gravity; each moving body
is tied to a body that stands for the floor by a pivot joint (linear friction) and a gear joint
(angular friction), both with ``max_bias = 0`` so that they only act on velocity, and with
``max_force`` bounding the friction:

* a robot's floor body is kinematic and moves with the velocity its wheels command, so the
  robot follows its wheels with at most ``drive_force`` / ``turn_torque`` of grip: it
  accelerates, brakes, skids sideways only when pushed hard, and pushes other bodies;
* the ball's floor body is the static body: the ball rolls, and rolling resistance slows it
  by ``rolling_deceleration``; it bounces off walls and robots with its elasticity. A kicked
  ball first slides (``slide_deceleration``) and rolls once it has slowed to
  ``roll_fraction`` of the kick's speed; a chipped one flies over robots for its flight time.

The paper league's robots are differential-drive (``Robot``); the Small Size League's are
omni-wheel robots with a kicker and a dribbler (``OmniRobot``): their floor body moves with the
velocity they are commanded in any direction, and the world kicks a ball at a robot's front
when its kicker is armed, or holds it there while its dribbler runs.

Units and frame as in config.py (metres, seconds, radians; origin at the centre).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import pymunk

from .config import OmniRobotConfig, RobotConfig, WorldConfig
from .frame import TEAMS, wrap_angle

# collision types, for the referee and for tests
BALL_TYPE, ROBOT_TYPE, WALL_TYPE = 1, 2, 3
# collision categories: a chipped ball in flight passes over robots
ROBOT_CATEGORY = 0b10
FLYING_BALL = pymunk.ShapeFilter(mask=pymunk.ShapeFilter.ALL_MASKS() ^ ROBOT_CATEGORY)
GRAVITY = 9.81  # m/s^2, for a chipped ball's flight
#: m/s: a contact whose impulse changes the ball's velocity by less than this in a physics step
#: does not touch it (a ball resting against a still robot, or sliding off it). A robot
#: pushing the ball steadily against its rolling resistance changes it by about 3 mm/s a step
TOUCH_SPEED = 0.001

# The property accessors of pymunk's Body, taken once: the step loop calls them for every
# robot at every physics step, and going through pymunk's typing mixin doubles their cost.
_BODY: Any = pymunk.Body  # its properties, untyped for mypy
_angle: Callable[[pymunk.Body], float] = _BODY.angle.fget
_set_velocity: Callable[[pymunk.Body, Any], None] = _BODY.velocity.fset
_set_angular_velocity: Callable[[pymunk.Body, float], None] = _BODY.angular_velocity.fset
_velocity: Callable[[pymunk.Body], pymunk.Vec2d] = _BODY.velocity.fget
_CONSTRAINT: Any = pymunk.Constraint
_set_max_force: Callable[[pymunk.Constraint, float], None] = _CONSTRAINT.max_force.fset


@dataclass(frozen=True)
class Pose:
    x: float
    y: float
    theta: float
    vx: float = 0.0
    vy: float = 0.0
    omega: float = 0.0


@dataclass(frozen=True)
class RobotState:
    team: str
    number: int
    pose: Pose
    left: float = 0.0  # actual wheel speeds, m/s (differential-drive robots)
    right: float = 0.0
    holding: bool = False  # its dribbler holds the ball (omni robots)


@dataclass(frozen=True)
class WorldState:
    """The true state of the world (what the vision server observes)."""

    time: float
    step: int
    ball: Pose
    robots: tuple[RobotState, ...]
    #: the robot that touched the ball last (team, number), None since a restart
    last_touch: tuple[str, int] | None = None
    #: how many times a robot has come into contact with the ball so far
    touches: int = 0


def floor_grip(body: pymunk.Body, force: float, torque: float,
               ) -> tuple[pymunk.Body, pymunk.PivotJoint, pymunk.GearJoint]:
    """A robot's floor body (kinematic: it moves as the wheels would carry the robot) and
    the joints by which the robot follows it, with at most ``force`` and ``torque`` of grip."""
    floor = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
    grip = pymunk.PivotJoint(floor, body, (0, 0), (0, 0))
    grip.max_bias = 0
    grip.max_force = force
    turn = pymunk.GearJoint(floor, body, 0.0, 1.0)
    turn.max_bias = 0
    turn.max_force = torque
    return floor, grip, turn


def _place_at_rest(bodies: tuple[pymunk.Body, ...], x: float, y: float, theta: float) -> None:
    for body in bodies:
        body.position = (x, y)
        body.angle = theta
        body.velocity = (0, 0)
        body.angular_velocity = 0


class Robot:
    """One differential-drive robot: two wheels with bounded speed and acceleration."""

    def __init__(self, world: World, team: str, number: int) -> None:
        cfg = world.config.robot
        assert isinstance(cfg, RobotConfig)
        self.team, self.number = team, number
        self.config = cfg
        half = cfg.size / 2
        self.body = pymunk.Body(cfg.mass, pymunk.moment_for_box(cfg.mass, (cfg.size, cfg.size)))
        chassis = pymunk.Poly.create_box(self.body, (cfg.size, cfg.size))
        prongs = [
            pymunk.Poly(self.body, [(half, side * half), (half + cfg.prong_length, side * half),
                                    (half + cfg.prong_length, side * (half - cfg.prong_width)),
                                    (half, side * (half - cfg.prong_width))])
            for side in (1, -1)
        ]
        self.shapes = [chassis, *prongs]
        for shape in self.shapes:
            shape.elasticity = cfg.elasticity
            shape.friction = cfg.friction
            shape.collision_type = ROBOT_TYPE
            world.shape_owner[shape] = (team, number)
        self.floor, self.grip, self.turn = floor_grip(self.body, cfg.drive_force,
                                                      cfg.turn_torque)
        world.space.add(self.body, *self.shapes, self.floor, self.grip, self.turn)
        self.target = (0.0, 0.0)  # commanded wheel speeds (left, right)
        self.left = self.right = 0.0  # actual wheel speeds
        self._floor_still = True

    def command(self, left: float, right: float) -> None:
        """Set the wheel speeds the robot drives toward (bounded by max_wheel_speed)."""
        top = self.config.max_wheel_speed
        self.target = (max(-top, min(top, left)), max(-top, min(top, right)))

    def update(self, dt: float) -> None:
        """Wheels move toward their targets within the acceleration limit; the floor body
        then moves as the wheels would carry the robot, pushing with what its motors give
        at its speed."""
        tl, tr = self.target
        left, right = self.left, self.right
        if left == tl == right == tr == 0.0 and self._floor_still:
            return  # stopped, the floor body at rest and the grip whole: nothing changes
        cfg = self.config
        step = cfg.max_wheel_acceleration * dt
        left += max(-step, min(step, tl - left))
        right += max(-step, min(step, tr - right))
        self.left, self.right = left, right
        speed = (left + right) * 0.5
        angle = _angle(self.body)
        c, s = math.cos(angle), math.sin(angle)
        _set_velocity(self.floor, (speed * c, speed * s))
        _set_angular_velocity(self.floor, (right - left) / cfg.wheel_base)
        self._floor_still = left == right == 0.0
        self._motor_grip(speed, c, s)

    def _motor_grip(self, speed: float, c: float, s: float) -> None:
        """The motors' force falls with their speed: moving at v the way its wheels drive it,
        a robot has (1 - v / no_load_speed) of its grip; held still, or pushed against its
        wheels' direction, it has all of it."""
        cfg = self.config
        v = _velocity(self.body)
        along = (v.x * c + v.y * s) * (1.0 if speed > 0 else -1.0 if speed < 0 else 0.0)
        _set_max_force(self.grip, cfg.drive_force * (1.0 - min(along, cfg.no_load_speed)
                                                     / cfg.no_load_speed)
                       if along > 0.0 else cfg.drive_force)

    def place(self, x: float, y: float, theta: float) -> None:
        """Put the robot somewhere, at rest, wheels stopped, its whole grip back."""
        _place_at_rest((self.body, self.floor), x, y, theta)
        self.grip.max_force = self.config.drive_force
        self.target = (0.0, 0.0)
        self.left = self.right = 0.0
        self._floor_still = True

    def state(self) -> RobotState:
        b = self.body
        v = b.velocity
        return RobotState(self.team, self.number,
                          Pose(b.position.x, b.position.y, wrap_angle(b.angle), v.x, v.y,
                               b.angular_velocity), self.left, self.right)


def flat_fronted_circle(radius: float, front: float, points: int = 20) -> list[tuple[float, float]]:
    """The outline of an SSL robot: a circle of ``radius`` cut by a flat front ``front`` m
    ahead of its centre (counter-clockwise, in the robot's frame, +x ahead)."""
    half = math.acos(front / radius)  # the angle at which the front meets the circle
    outline = []
    for i in range(points + 1):
        a = half + (2 * math.pi - 2 * half) * i / points
        outline.append((radius * math.cos(a), radius * math.sin(a)))
    return outline


class OmniRobot:
    """One omni-wheel robot: commanded a velocity (vx ahead, vy to its left, omega) in its own
    frame, reached within the acceleration limits; a kicker (flat or chip) and a dribbler at
    its flat front."""

    def __init__(self, world: World, team: str, number: int) -> None:
        cfg = world.config.robot
        assert isinstance(cfg, OmniRobotConfig)
        self.team, self.number = team, number
        self.config = cfg
        self.body = pymunk.Body(cfg.mass, pymunk.moment_for_circle(cfg.mass, 0, cfg.radius))
        shape = pymunk.Poly(self.body, flat_fronted_circle(cfg.radius, cfg.front))
        shape.elasticity = cfg.elasticity
        shape.friction = cfg.friction
        shape.collision_type = ROBOT_TYPE
        shape.filter = pymunk.ShapeFilter(categories=ROBOT_CATEGORY)
        world.shape_owner[shape] = (team, number)
        self.shapes = [shape]
        self.floor, self.grip, self.turn = floor_grip(self.body, cfg.drive_force,
                                                      cfg.turn_torque)
        world.space.add(self.body, shape, self.floor, self.grip, self.turn)
        self.target = (0.0, 0.0, 0.0)  # commanded vx, vy (its frame), omega
        self.velocity = pymunk.Vec2d(0.0, 0.0)  # the floor body's, in the world's frame
        self.omega = 0.0
        self.kick_speed = 0.0  # armed: kick the ball at this speed when it is at the front
        self.chip = False
        self.dribbling = False
        self.kick_ready_at = 0.0  # the kicker has recharged

    def command(self, vx: float, vy: float, omega: float = 0.0, kick_speed: float = 0.0,
                chip: bool = False, dribble: bool = False) -> None:
        """Drive at (vx, vy) m/s in the robot's frame and turn at omega rad/s, each bounded;
        arm the kicker (0: disarmed) and run the dribbler or not."""
        cfg = self.config
        speed = math.hypot(vx, vy)
        if speed > cfg.max_speed:
            vx, vy = vx * cfg.max_speed / speed, vy * cfg.max_speed / speed
        top = cfg.max_angular_speed
        self.target = (vx, vy, max(-top, min(top, omega)))
        self.kick_speed = max(0.0, min(cfg.max_kick_speed, kick_speed))
        self.chip = chip
        self.dribbling = dribble

    def update(self, dt: float) -> None:
        """The floor body's velocity moves toward the command within the acceleration
        limits (the command turns with the robot: it is in the robot's frame)."""
        cfg = self.config
        vx, vy, omega = self.target
        angle = _angle(self.body)
        c, s = math.cos(angle), math.sin(angle)
        want = pymunk.Vec2d(c * vx - s * vy, s * vx + c * vy)
        change = want - self.velocity
        most = cfg.max_acceleration * dt
        if change.length > most:
            change = change * (most / change.length)
        self.velocity += change
        turn = cfg.max_angular_acceleration * dt
        self.omega += max(-turn, min(turn, omega - self.omega))
        _set_velocity(self.floor, self.velocity)
        _set_angular_velocity(self.floor, self.omega)

    def ball_at_front(self, ball: pymunk.Body, radius: float) -> bool:
        """Whether the ball touches the flat front (within the kicker's reach)."""
        cfg = self.config
        local = self.body.world_to_local(ball.position)
        half_width = math.sqrt(cfg.radius ** 2 - cfg.front ** 2)
        return cfg.front <= local.x <= cfg.front + radius + cfg.kick_reach and \
            abs(local.y) < half_width

    def place(self, x: float, y: float, theta: float) -> None:
        """Put the robot somewhere, at rest, its kicker disarmed and dribbler off."""
        _place_at_rest((self.body, self.floor), x, y, theta)
        self.target = (0.0, 0.0, 0.0)
        self.velocity = pymunk.Vec2d(0.0, 0.0)
        self.omega = 0.0
        self.kick_speed, self.chip, self.dribbling = 0.0, False, False

    def state(self, holding: bool = False) -> RobotState:
        b = self.body
        v = b.velocity
        return RobotState(self.team, self.number,
                          Pose(b.position.x, b.position.y, wrap_angle(b.angle), v.x, v.y,
                               b.angular_velocity), holding=holding)


class World:
    """The field, the ball and the robots, stepped at a fixed time step."""

    def __init__(self, config: WorldConfig | None = None) -> None:
        self.config = config or WorldConfig()
        self.space = pymunk.Space()
        self.space.gravity = (0, 0)
        self.space.iterations = self.config.physics.iterations
        self.time = 0.0
        self.steps = 0
        self.shape_owner: dict[pymunk.Shape, tuple[str, int]] = {}
        #: the robot that touched the ball last (team, number), for the referee. A robot
        #: touches the ball in a physics step when its contact pushes the ball (an impulse that
        #: changes the ball's velocity by TOUCH_SPEED or more), its kicker fires or its
        #: dribbler holds it; of several in one step, the one whose contact began last. A
        #: contact that carries no impulse is no touch: a still keeper the ball rests against
        #: does not touch a ball an attacker flicks past it, although their contact ends last.
        self.last_touch: tuple[str, int] | None = None
        #: touches so far: a robot touching the ball that did not touch it the step before
        #: (a kick is always a new touch)
        self.touches = 0
        #: when each robot's latest contact with the ball began (a kick begins one), as a
        #: sequence number: of several robots touching the ball in one step, the latest
        self._began: dict[tuple[str, int], int] = {}
        self._contacts = itertools.count()
        #: the robots that touched the ball in this step (a contact's post-solve, a kick), and
        #: those that touched it in the step before
        self._pushing: set[tuple[str, int]] = set()
        self._pushed_before: set[tuple[str, int]] = set()
        #: the square of the least impulse of a contact that touches the ball (N s)
        self._touch_impulse_2 = (self.config.ball.mass * TOUCH_SPEED) ** 2
        self._build_walls()
        self._build_ball()
        make = OmniRobot if isinstance(self.config.robot, OmniRobotConfig) else Robot
        self.robots: dict[tuple[str, int], Robot | OmniRobot] = {
            (team, n): make(self, team, n)
            for team in TEAMS for n in range(self.config.match.players)
        }
        #: the omni robots (none in the paper league), whose kickers and dribblers act
        self.omni = [r for r in self.robots.values() if isinstance(r, OmniRobot)]
        #: the robot whose dribbler holds the ball, and the joint that holds it
        self.holder: OmniRobot | None = None
        self._hold: pymunk.PivotJoint | None = None
        #: a chipped ball lands at this time (None: on the floor)
        self._landing_at: float | None = None
        #: a kicked ball slides until its speed falls to this (None: it rolls)
        self._roll_below: float | None = None
        #: kicks so far (flat and chip), for the statistics
        self.kicks = 0
        self.space.on_collision(BALL_TYPE, ROBOT_TYPE, begin=self._contact_began,
                                post_solve=self._contact_solved)

    def _contact_began(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: Any) -> None:
        """A robot's shape came into contact with the ball: its contact is the latest begun."""
        for shape in arbiter.shapes:
            owner = self.shape_owner.get(shape)
            if owner is not None:
                self._began[owner] = next(self._contacts)

    def _contact_solved(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: Any) -> None:
        """A contact was solved this step: its robot touched the ball if it pushed it. (It
        runs for every contact of the ball at every physics step: the handler's order puts
        the robot's shape second, and the impulse is compared squared.)"""
        impulse = arbiter.total_impulse
        if impulse.x * impulse.x + impulse.y * impulse.y >= self._touch_impulse_2:
            self._pushing.add(self.shape_owner[arbiter.shapes[1]])

    def _touched(self) -> None:
        """After a physics step: who touched the ball in it (a push, a kick, the dribbler
        holding it); the one whose contact began last is the last touch."""
        touching = self._pushing
        if self.holder is not None:
            touching.add((self.holder.team, self.holder.number))
        if touching:
            # the robot's key breaks a tie (two that never began a contact): a set's order
            # follows string hashes, which differ from process to process
            self.last_touch = max(touching, key=lambda key: (self._began.get(key, -1), key))
            self.touches += len(touching - self._pushed_before)
        self._pushed_before, self._pushing = touching, set()

    # -- construction
    def _build_walls(self) -> None:
        if self.config.field.run_off > 0:
            self._build_boundary()
            return
        f = self.config.field
        hl, hw, gw, gd, c, r = (f.half_length, f.half_width, f.goal_width / 2, f.goal_depth,
                                f.corner, f.wall_radius)
        # the outline, counter-clockwise from the blue goal's lower post, walls just outside
        # the field line (a segment of radius r centred r beyond the line)
        hl_r, hw_r = hl + r, hw + r
        post = gw + r  # wall ends r beyond the mouth, so the mouth is goal_width wide
        outline = [
            (-hl_r, -post), (-hl_r, -hw_r + c), (-hl_r + c, -hw_r), (hl_r - c, -hw_r),
            (hl_r, -hw_r + c), (hl_r, -post),
        ]
        upper = [(x, -y) for x, y in reversed(outline)]
        segments = [*itertools.pairwise(outline), *itertools.pairwise(upper)]
        for side in (-1, 1):  # the goal boxes
            x0, x1 = side * hl_r, side * (hl + gd + r)
            segments += [((x0, -post), (x1, -post)), ((x1, -post), (x1, post)),
                         ((x1, post), (x0, post))]
        self._add_walls(segments)

    def _add_walls(self, segments: list[tuple[tuple[float, float], tuple[float, float]]],
                   ) -> None:
        """The walls, segments ``wall_radius`` thick on the static body."""
        p, r = self.config.physics, self.config.field.wall_radius
        static = self.space.static_body
        self.walls = []
        for a, b in segments:
            wall = pymunk.Segment(static, a, b, r)
            wall.elasticity = p.wall_elasticity
            wall.friction = p.wall_friction
            wall.collision_type = WALL_TYPE
            self.walls.append(wall)
        self.space.add(*self.walls)

    def _build_boundary(self) -> None:
        """A run-off area: boundary walls ``run_off`` beyond the lines, and each goal's two
        sides and back standing free behind its goal line (their inner faces on the mouth)."""
        f = self.config.field
        hl, hw, gw, gd, r = (f.half_length, f.half_width, f.goal_width / 2, f.goal_depth,
                             f.wall_radius)
        bx, by = hl + f.run_off + r, hw + f.run_off + r
        segments = [((-bx, -by), (bx, -by)), ((bx, -by), (bx, by)), ((bx, by), (-bx, by)),
                    ((-bx, by), (-bx, -by))]
        for side in (-1, 1):
            x0, x1 = side * hl, side * (hl + gd + r)
            segments += [((x0, -gw - r), (x1, -gw - r)), ((x1, -gw - r), (x1, gw + r)),
                         ((x1, gw + r), (x0, gw + r))]
        self._add_walls(segments)

    def _build_ball(self) -> None:
        cfg = self.config.ball
        self.ball = pymunk.Body(cfg.mass, pymunk.moment_for_circle(cfg.mass, 0, cfg.radius))
        shape = pymunk.Circle(self.ball, cfg.radius)
        shape.elasticity = cfg.elasticity
        shape.friction = cfg.friction
        shape.collision_type = BALL_TYPE
        rolling = pymunk.PivotJoint(self.space.static_body, self.ball, (0, 0), (0, 0))
        rolling.max_bias = 0
        rolling.max_force = cfg.mass * cfg.rolling_deceleration
        spin = pymunk.GearJoint(self.space.static_body, self.ball, 0.0, 1.0)
        spin.max_bias = 0
        spin.max_force = self.ball.moment * cfg.spin_deceleration
        self.ball_shape = shape
        self.rolling = rolling
        self.space.add(self.ball, shape, rolling, spin)

    # -- stepping
    def step(self) -> None:
        """One physics step: wheels, then pymunk."""
        dt = self.config.physics.step
        for robot in self.robots.values():
            robot.update(dt)
        if self.omni:
            self._kick_and_dribble()
        self.space.step(dt)
        self._touched()
        self.steps += 1
        self.time = self.steps * dt
        if self._landing_at is not None or self._roll_below is not None:
            self._ball_phase()

    # -- kickers, dribblers and the ball's phases (the Small Size League)
    def _kick_and_dribble(self) -> None:
        ball, radius = self.ball, self.config.ball.radius
        flying = self._landing_at is not None
        for robot in self.omni:
            wants = robot.kick_speed > 0 or (robot.dribbling and self.holder is None)
            if not wants or flying or not robot.ball_at_front(ball, radius):
                continue
            if robot.kick_speed > 0 and self.time >= robot.kick_ready_at:
                self._kick(robot)
                flying = self._landing_at is not None
            elif robot.dribbling and self.holder is None:
                self._start_holding(robot)
        holder = self.holder
        if holder is not None and self._hold is not None and (
                not holder.dribbling or
                (holder.body.local_to_world(self._hold.anchor_a) - ball.position).length >
                2 * radius):
            self._stop_holding()

    def _kick(self, robot: OmniRobot) -> None:
        """The kicker fires: the ball leaves along the robot's heading at the armed speed,
        flat (sliding, then rolling) or chipped (flying over robots for its flight time)."""
        cfg = robot.config
        self._stop_holding()
        speed = robot.kick_speed
        heading = pymunk.Vec2d(math.cos(robot.body.angle), math.sin(robot.body.angle))
        if robot.chip:
            self.ball.velocity = heading * (speed * math.cos(cfg.chip_angle))
            self._landing_at = self.time + 2 * speed * math.sin(cfg.chip_angle) / GRAVITY
            self.ball_shape.filter = FLYING_BALL
            self.rolling.max_force = 0.0
            self._roll_below = None
        else:
            self.ball.velocity = heading * speed
            self._start_sliding(speed)
        robot.kick_speed = 0.0
        robot.kick_ready_at = self.time + cfg.kick_recharge
        key = (robot.team, robot.number)
        self._began[key] = next(self._contacts)  # a kick is a touch that begins now
        self._pushing.add(key)
        self._pushed_before.discard(key)  # and a new one, even from a held ball
        self.kicks += 1

    def _start_sliding(self, speed: float) -> None:
        ball = self.config.ball
        if ball.slide_deceleration <= 0:
            return
        self._roll_below = speed * ball.roll_fraction
        self.rolling.max_force = ball.mass * ball.slide_deceleration

    def _ball_phase(self) -> None:
        """A chipped ball lands (and slides on from there); a sliding one starts to roll."""
        if self._landing_at is not None:
            if self.time >= self._landing_at - 1e-9:
                self._landing_at = None
                self.ball_shape.filter = pymunk.ShapeFilter()
                self._start_rolling()
                self._start_sliding(self.ball.velocity.length)
            return
        if self._roll_below is not None and self.ball.velocity.length <= self._roll_below:
            self._start_rolling()

    def _start_rolling(self) -> None:
        """The ball rolls: its rolling resistance, and no sliding phase."""
        self._roll_below = None
        self.rolling.max_force = self.config.ball.mass * self.config.ball.rolling_deceleration

    def _start_holding(self, robot: OmniRobot) -> None:
        """The dribbler's spin holds the ball against the front, with at most
        ``dribble_force``: enough through a turn or a slow move, not against a sprint."""
        cfg, radius = robot.config, self.config.ball.radius
        joint = pymunk.PivotJoint(robot.body, self.ball, (cfg.front + radius, 0.0), (0.0, 0.0))
        joint.max_force = cfg.dribble_force
        joint.max_bias = 0.5  # m/s: how fast it pulls the ball back into place
        joint.collide_bodies = True
        self.space.add(joint)
        self.holder, self._hold = robot, joint

    def _stop_holding(self) -> None:
        if self._hold is not None:
            self.space.remove(self._hold)
        self.holder, self._hold = None, None

    def _reset_ball_phase(self) -> None:
        self._stop_holding()
        if self._landing_at is not None:
            self.ball_shape.filter = pymunk.ShapeFilter()
        self._landing_at = None
        self._start_rolling()

    # -- placing things (referee, tests)
    def place_ball(self, x: float, y: float, vx: float = 0.0, vy: float = 0.0) -> None:
        self.last_touch = None
        self._pushed_before.clear()  # the placed ball's first touch is a new one
        if self.omni:
            self._reset_ball_phase()
        self.ball.position = (x, y)
        self.ball.velocity = (vx, vy)
        self.ball.angular_velocity = 0
        self.space.reindex_shapes_for_body(self.ball)

    def place_robot(self, team: str, number: int, x: float, y: float, theta: float) -> None:
        robot = self.robots[(team, number)]
        if robot is self.holder:
            self._stop_holding()
        robot.place(x, y, theta)
        self.space.reindex_shapes_for_body(robot.body)

    # -- reading
    def ball_state(self) -> Pose:
        b = self.ball
        return Pose(b.position.x, b.position.y, 0.0, b.velocity.x, b.velocity.y,
                    b.angular_velocity)

    def state(self) -> WorldState:
        holder = self.holder
        robots = tuple(r.state() if isinstance(r, Robot) else r.state(r is holder)
                       for r in self.robots.values())
        return WorldState(self.time, self.steps, self.ball_state(), robots, self.last_touch,
                          self.touches)
