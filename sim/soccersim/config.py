"""Every constant of the simulated world, with its unit and where its default comes from.

Units: metres, seconds, radians, kilograms; the frame of reference is frame.py's (origin at the
centre of the field, x toward the goal the blue team attacks).

The defaults model the league the paper's team played, the RoboCup E-League / Argentine
championship for low-cost kits: a field the size of a table-tennis table (2.74 m x 1.525 m),
an orange golf ball, small Lego-built differential-drive robots commanded over infrared, and a
shared overhead camera at 30 frames per second. Where the paper or the league gives no figure,
the value is a plausible one for such kits and says so.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, replace


@dataclass(frozen=True)
class FieldConfig:
    """The playing field, surrounded by walls, with a goal box behind each goal line."""

    length: float = 2.74  # along x; table-tennis table, as the E-League fields were
    width: float = 1.525  # along y
    goal_width: float = 0.50  # mouth of each goal, centred on y = 0 (league-style)
    goal_depth: float = 0.12  # how far the goal box reaches behind the goal line
    corner: float = 0.07  # 45-degree bevels in the four corners, so the ball cannot stick
    wall_radius: float = 0.02  # wall segments are this thick, outside the field line
    penalty_depth: float = 0.35  # penalty area: this deep in front of each goal ...
    penalty_width: float = 0.90  # ... and this wide
    centre_radius: float = 0.25  # centre circle (kick-off)
    #: m between the field lines and the boundary wall; 0: walls on the lines, with the
    #: corner bevels and goal boxes of the paper's league. More than 0: a run-off area round
    #: the field (the ball leaves play over a line) and goals standing free on the goal lines
    run_off: float = 0.0

    @property
    def half_length(self) -> float:
        return self.length / 2

    @property
    def half_width(self) -> float:
        return self.width / 2


@dataclass(frozen=True)
class RobotConfig:
    """A small differential-drive robot: a square chassis with two short prongs in front that
    cradle the ball (the usual bumper of kit robots), wheels on a fixed axle."""

    size: float = 0.15  # side of the square chassis (kit robots of the league: about 15 cm)
    prong_length: float = 0.03  # the two front prongs, at the front corners
    prong_width: float = 0.025
    mass: float = 0.6  # kg
    wheel_base: float = 0.12  # distance between the wheels
    max_wheel_speed: float = 0.6  # m/s, bounded (geared Lego motors: about half a metre a second)
    max_wheel_acceleration: float = 2.0  # m/s^2 per wheel
    drive_force: float = 5.0  # N: the wheels' grip (rubber on felt, mu about 0.85 x m g)
    #: m/s: the geared motors' no-load speed. A DC motor's force falls linearly with its speed
    #: (stall force at rest, none at no-load speed), so a robot moving at v the way its wheels
    #: drive it has at most drive_force x (1 - v / no_load_speed), while one that holds still
    #: resists with its whole grip: a pusher stalls against an equal robot instead of carrying
    #: it along. 0.9 m/s (the 0.6 m/s cap at two thirds of it) leaves free acceleration as it was.
    no_load_speed: float = 0.9
    turn_torque: float = 0.3  # N m: the most the wheels' grip can turn the robot
    elasticity: float = 0.2
    friction: float = 0.2  # plastic bumpers: robots in contact slide past each other


@dataclass(frozen=True)
class OmniRobotConfig:
    """A Small Size League robot: a cylinder with a flat front (where its dribbler and kicker
    are), on omni wheels that drive it in any direction while it turns."""

    radius: float = 0.09  # the rules' 180 mm diameter
    height: float = 0.15  # the rules' 150 mm
    front: float = 0.075  # m from the centre to the flat front (the dribbler's bar)
    mass: float = 2.5  # kg
    max_speed: float = 3.0  # m/s
    max_acceleration: float = 3.5  # m/s^2
    max_angular_speed: float = 10.0  # rad/s
    max_angular_acceleration: float = 40.0  # rad/s^2
    drive_force: float = 19.6  # N: omni wheels on carpet, mu about 0.8 x m g
    turn_torque: float = 1.0  # N m
    max_kick_speed: float = 6.5  # m/s: the rules' ball speed limit
    chip_angle: float = 0.785  # rad: a chip kick leaves the floor at 45 degrees
    kick_reach: float = 0.015  # m: a ball this near the front can be kicked
    kick_recharge: float = 0.5  # s: the kicker's capacitors recharge
    dribble_force: float = 1.5  # N: the most the dribbler's spin holds the ball against
    elasticity: float = 0.3
    friction: float = 0.3


@dataclass(frozen=True)
class BallConfig:
    radius: float = 0.0214  # an orange golf ball
    mass: float = 0.046
    rolling_deceleration: float = 0.35  # m/s^2, rolling resistance on the field's felt
    spin_deceleration: float = 8.0  # rad/s^2, the ball's spin dies out quickly
    elasticity: float = 0.75
    friction: float = 0.3
    #: m/s^2: a kicked ball first slides on the carpet at this deceleration, until its speed
    #: has fallen to ``roll_fraction`` of the kick's, and rolls from then on (SSL-Vision's
    #: two-phase ball model); 0: no sliding phase (the paper league's kit robots push the ball)
    slide_deceleration: float = 0.0
    roll_fraction: float = 0.64


@dataclass(frozen=True)
class PhysicsConfig:
    step: float = 1.0 / 120.0  # fixed physics time step: 4 steps per 30 fps vision frame
    wall_elasticity: float = 0.6
    wall_friction: float = 0.4
    iterations: int = 10  # pymunk solver iterations


@dataclass(frozen=True)
class CommandConfig:
    """The infrared command link (the paper's Command Server): each robot hears at most
    ``max_rate`` commands per second; a newer command waiting for the link replaces an older
    one (which is dropped and counted)."""

    max_rate: float = 10.0  # commands per second per robot (IR links of Lego kits: about 10)
    latency: float = 0.03  # s from transmission to the robot acting on it
    loss: float = 0.0  # probability that a transmitted command is lost
    watchdog: float = 0.5  # s without a command before the robot stops by itself


@dataclass(frozen=True)
class VisionConfig:
    """The overhead camera and its server (the paper's Doraemon)."""

    fps: float = 30.0
    position_noise: float = 0.003  # m, standard deviation of Gaussian noise on x and y
    angle_noise: float = 0.02  # rad, on orientation
    velocity_noise: float = 0.02  # m/s (rad/s for rotation), on the velocity estimates
    miss_probability: float = 0.01  # each object, each frame, independently
    drop_probability: float = 0.01  # a whole frame lost
    delay_frames: int = 1  # a packet describes the field this many frames ago
    #: the server supplies velocities (SSL-Vision does not: the packet's are 0 and it says so)
    velocities: bool = True
    #: a ball a robot's dribbler holds is hidden under the robot with this probability a frame
    held_miss_probability: float = 0.0


@dataclass(frozen=True)
class MatchConfig:
    players: int = 4  # per team, goalkeeper included (the league allowed 3 or 4)
    halves: int = 2
    half_seconds: float = 300.0  # two halves of five minutes
    stuck_seconds: float = 10.0  # the ball moving less than stuck_distance for this long ...
    stuck_distance: float = 0.05  # ... is restarted from the centre
    #: "paper": the paper league's referee (walls keep the ball in play, kick-offs only);
    #: "ssl": the Small Size League's game states, restarts when the ball leaves the field,
    #: and fouls (referee.py's SslReferee)
    rules: str = "paper"
    stop_seconds: float = 2.0  # ssl: a stop lasts this long before the restart is taken
    kick_seconds: float = 10.0  # ssl: a kick-off or free kick not taken by then: play on
    stop_distance: float = 0.5  # ssl: in stop, and from an opponent's restart, keep this far
    stop_speed: float = 1.5  # ssl: in stop, robots move at most this fast


@dataclass(frozen=True)
class WorldConfig:
    field: FieldConfig = dataclasses.field(default_factory=FieldConfig)
    #: the paper league's differential-drive robots, or the SSL's omni-wheel ones
    robot: RobotConfig | OmniRobotConfig = dataclasses.field(default_factory=RobotConfig)
    ball: BallConfig = dataclasses.field(default_factory=BallConfig)
    physics: PhysicsConfig = dataclasses.field(default_factory=PhysicsConfig)
    command: CommandConfig = dataclasses.field(default_factory=CommandConfig)
    vision: VisionConfig = dataclasses.field(default_factory=VisionConfig)
    match: MatchConfig = dataclasses.field(default_factory=MatchConfig)

    @property
    def substeps(self) -> int:
        """Physics steps per vision frame."""
        return max(1, round(1.0 / (self.vision.fps * self.physics.step)))

    @property
    def frame_time(self) -> float:
        return self.substeps * self.physics.step

    def with_(self, **parts: object) -> WorldConfig:
        """A copy with some parts replaced: ``config.with_(vision=VisionConfig(fps=60))``."""
        return replace(self, **parts)  # type: ignore[arg-type]


def perfect_vision() -> VisionConfig:
    """A camera with no noise, no misses, no drops and no delay."""
    return VisionConfig(position_noise=0.0, angle_noise=0.0, velocity_noise=0.0,
                        miss_probability=0.0, drop_probability=0.0, delay_frames=0)
