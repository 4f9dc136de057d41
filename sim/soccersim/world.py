"""The physical world: a top-down pymunk field with walls, goals, a ball and two teams.

Top-down friction follows pymunk's ``tank.py`` example: there is no gravity; each moving body
is tied to a body that stands for the floor by a pivot joint (linear friction) and a gear joint
(angular friction), both with ``max_bias = 0`` so that they only act on velocity, and with
``max_force`` bounding the friction:

* a robot's floor body is kinematic and moves with the velocity its wheels command, so the
  robot follows its wheels with at most ``drive_force`` / ``turn_torque`` of grip: it
  accelerates, brakes, skids sideways only when pushed hard, and pushes other bodies;
* the ball's floor body is the static body: the ball rolls, and rolling resistance slows it
  by ``rolling_deceleration``; it bounces off walls and robots with its elasticity.

Units and frame as in config.py (metres, seconds, radians; origin at the centre).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import pymunk

from .config import WorldConfig
from .frame import TEAMS, wrap_angle

# collision types, for the referee and for tests
BALL_TYPE, ROBOT_TYPE, WALL_TYPE = 1, 2, 3

# The property accessors of pymunk's Body, taken once: the step loop calls them for every
# robot at every physics step, and going through pymunk's typing mixin doubles their cost.
_BODY: Any = pymunk.Body  # its properties, untyped for mypy
_angle: Callable[[pymunk.Body], float] = _BODY.angle.fget
_set_velocity: Callable[[pymunk.Body, Any], None] = _BODY.velocity.fset
_set_angular_velocity: Callable[[pymunk.Body, float], None] = _BODY.angular_velocity.fset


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
    left: float  # actual wheel speeds, m/s
    right: float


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


class Robot:
    """One differential-drive robot: two wheels with bounded speed and acceleration."""

    def __init__(self, world: World, team: str, number: int) -> None:
        cfg = world.config.robot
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
        self.floor = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        self.grip = pymunk.PivotJoint(self.floor, self.body, (0, 0), (0, 0))
        self.grip.max_bias = 0
        self.grip.max_force = cfg.drive_force
        self.turn = pymunk.GearJoint(self.floor, self.body, 0.0, 1.0)
        self.turn.max_bias = 0
        self.turn.max_force = cfg.turn_torque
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
        then moves as the wheels would carry the robot."""
        tl, tr = self.target
        left, right = self.left, self.right
        if left == tl == right == tr == 0.0 and self._floor_still:
            return  # stopped, and the floor body already at rest: nothing changes
        step = self.config.max_wheel_acceleration * dt
        left += max(-step, min(step, tl - left))
        right += max(-step, min(step, tr - right))
        self.left, self.right = left, right
        speed = (left + right) * 0.5
        angle = _angle(self.body)
        _set_velocity(self.floor, (speed * math.cos(angle), speed * math.sin(angle)))
        _set_angular_velocity(self.floor, (right - left) / self.config.wheel_base)
        self._floor_still = left == right == 0.0

    def place(self, x: float, y: float, theta: float) -> None:
        """Put the robot somewhere, at rest, wheels stopped."""
        for body in (self.body, self.floor):
            body.position = (x, y)
            body.angle = theta
            body.velocity = (0, 0)
            body.angular_velocity = 0
        self.target = (0.0, 0.0)
        self.left = self.right = 0.0
        self._floor_still = True

    def state(self) -> RobotState:
        b = self.body
        v = b.velocity
        return RobotState(self.team, self.number,
                          Pose(b.position.x, b.position.y, wrap_angle(b.angle), v.x, v.y,
                               b.angular_velocity), self.left, self.right)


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
        #: the robot that touched the ball last (team, number), for the referee
        self.last_touch: tuple[str, int] | None = None
        #: contacts between the ball and a robot so far (a robot touching it again counts)
        self.touches = 0
        self._build_walls()
        self._build_ball()
        self.robots: dict[tuple[str, int], Robot] = {
            (team, n): Robot(self, team, n)
            for team in TEAMS for n in range(self.config.match.players)
        }
        self.space.on_collision(BALL_TYPE, ROBOT_TYPE, begin=self._ball_touched)

    def _ball_touched(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: Any) -> None:
        for shape in arbiter.shapes:
            owner = self.shape_owner.get(shape)
            if owner is not None:
                self.last_touch = owner
                self.touches += 1

    # -- construction
    def _build_walls(self) -> None:
        f, p = self.config.field, self.config.physics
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
        static = self.space.static_body
        self.walls = []
        for a, b in segments:
            wall = pymunk.Segment(static, a, b, r)
            wall.elasticity = p.wall_elasticity
            wall.friction = p.wall_friction
            wall.collision_type = WALL_TYPE
            self.walls.append(wall)
        self.space.add(*self.walls)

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
        self.space.add(self.ball, shape, rolling, spin)

    # -- stepping
    def step(self) -> None:
        """One physics step: wheels, then pymunk."""
        dt = self.config.physics.step
        for robot in self.robots.values():
            robot.update(dt)
        self.space.step(dt)
        self.steps += 1
        self.time = self.steps * dt

    # -- placing things (referee, tests)
    def place_ball(self, x: float, y: float, vx: float = 0.0, vy: float = 0.0) -> None:
        self.last_touch = None
        self.ball.position = (x, y)
        self.ball.velocity = (vx, vy)
        self.ball.angular_velocity = 0
        self.space.reindex_shapes_for_body(self.ball)

    def place_robot(self, team: str, number: int, x: float, y: float, theta: float) -> None:
        robot = self.robots[(team, number)]
        robot.place(x, y, theta)
        self.space.reindex_shapes_for_body(robot.body)

    # -- reading
    def ball_state(self) -> Pose:
        b = self.ball
        return Pose(b.position.x, b.position.y, 0.0, b.velocity.x, b.velocity.y,
                    b.angular_velocity)

    def state(self) -> WorldState:
        return WorldState(self.time, self.steps, self.ball_state(),
                          tuple(r.state() for r in self.robots.values()), self.last_touch,
                          self.touches)
