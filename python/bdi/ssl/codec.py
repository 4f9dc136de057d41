"""The league's messages to and from the project's own objects (specs/protocols.md).

Every conversion between the wire and the world lives here, as plain functions: vision packets
to SSL-Vision's wrapper and back (mm and radians on the wire, metres in the world), the field to
SSL-Vision's geometry and back, the referee's state of play to the game controller's ``Referee``
message, and the robot commands to grSim's packet and the simulation protocol's
``RobotControl`` and back. Decoding checks what it reads: bytes that are not a complete message
of the expected kind raise :class:`Malformed`, which the servers count and never crash on.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, replace
from typing import TypeVar

from google.protobuf.message import DecodeError, Message

from soccersim import BLUE, YELLOW
from soccersim.actions import (
    STOP,
    BasicAction,
    Motion,
    OmniCommand,
    arc,
    backward,
    forward,
    rotate_ccw,
    rotate_cw,
)
from soccersim.config import FieldConfig
from soccersim.packets import BallDetection, RobotDetection, VisionPacket

from .proto.grSim_Commands_pb2 import grSim_Commands, grSim_Robot_Command
from .proto.grSim_Packet_pb2 import grSim_Packet
from .proto.messages_robocup_ssl_detection_pb2 import (
    SSL_DetectionBall,
    SSL_DetectionFrame,
    SSL_DetectionRobot,
)
from .proto.messages_robocup_ssl_geometry_pb2 import SSL_GeometryData, SSL_GeometryFieldSize
from .proto.messages_robocup_ssl_wrapper_pb2 import SSL_WrapperPacket
from .proto.ssl_gc_referee_message_pb2 import Referee
from .proto.ssl_simulation_robot_control_pb2 import RobotCommand, RobotControl

MM = 1000.0  # mm per metre: SSL-Vision and the referee's designated position are in mm
#: the chip kick's angle on the simulation protocol (degrees above the floor), and the
#: dribbler's speed (rpm) the robots are sent when it runs
CHIP_ANGLE_DEG = 45.0
DRIBBLER_RPM = 1000.0


class Malformed(Exception):
    """Bytes that are not a complete message of the expected kind."""


M = TypeVar("M", bound=Message)


def parse(kind: type[M], data: bytes) -> M:
    """``data`` as a complete message of ``kind``; Malformed otherwise."""
    message = kind()
    try:
        message.ParseFromString(data)
    except (DecodeError, RuntimeWarning, ValueError) as exc:
        raise Malformed(f"not a {kind.__name__}: {exc}") from None
    if not message.IsInitialized():
        raise Malformed(f"an incomplete {kind.__name__} (a required field is missing)")
    return message


# --------------------------------------------------------------------------- vision

def detection_frame(packet: VisionPacket, *, camera_id: int = 0, t_sent: float,
                    robot_height: float = 0.15) -> SSL_DetectionFrame:
    """One camera's detections of a packet: positions in mm, headings in radians, no
    velocities (SSL-Vision gives none); the image time is the packet's."""
    frame = SSL_DetectionFrame(frame_number=packet.frame, t_capture=packet.timestamp,
                               t_sent=t_sent, camera_id=camera_id)
    if packet.ball is not None:
        b = packet.ball
        frame.balls.append(SSL_DetectionBall(confidence=1.0, x=b.x * MM, y=b.y * MM,
                                             pixel_x=b.x * MM, pixel_y=b.y * MM))
    for r in packet.robots:
        robots = frame.robots_blue if r.team == BLUE else frame.robots_yellow
        robots.append(SSL_DetectionRobot(confidence=1.0, robot_id=r.number, x=r.x * MM,
                                         y=r.y * MM, orientation=r.theta, pixel_x=r.x * MM,
                                         pixel_y=r.y * MM, height=robot_height * MM))
    return frame


def vision_wrapper(detection: SSL_DetectionFrame | None = None,
                   geometry: SSL_GeometryData | None = None) -> bytes:
    """An SSL_WrapperPacket with a detection frame, the geometry, or both."""
    wrapper = SSL_WrapperPacket()
    if detection is not None:
        wrapper.detection.CopyFrom(detection)
    if geometry is not None:
        wrapper.geometry.CopyFrom(geometry)
    return wrapper.SerializeToString()


def geometry_data(field: FieldConfig, ball_radius: float, robot_radius: float,
                  ) -> SSL_GeometryData:
    """The field as SSL-Vision's geometry (mm): its size, goals, defence areas, run-off."""
    size = SSL_GeometryFieldSize(
        field_length=round(field.length * MM), field_width=round(field.width * MM),
        goal_width=round(field.goal_width * MM), goal_depth=round(field.goal_depth * MM),
        boundary_width=round(field.run_off * MM),
        penalty_area_depth=round(field.penalty_depth * MM),
        penalty_area_width=round(field.penalty_width * MM),
        center_circle_radius=round(field.centre_radius * MM),
        ball_radius=ball_radius * MM, max_robot_radius=robot_radius * MM)
    return SSL_GeometryData(field=size)


def field_from_geometry(geometry: SSL_GeometryData, base: FieldConfig) -> FieldConfig:
    """The field a geometry message describes, the rest (what SSL-Vision does not describe,
    such as the paper league's bevels) as in ``base``."""
    f = geometry.field
    field = replace(base, length=f.field_length / MM, width=f.field_width / MM,
                    goal_width=f.goal_width / MM, goal_depth=f.goal_depth / MM,
                    run_off=f.boundary_width / MM)
    if f.HasField("penalty_area_depth") and f.HasField("penalty_area_width"):
        field = replace(field, penalty_depth=f.penalty_area_depth / MM,
                        penalty_width=f.penalty_area_width / MM)
    if f.HasField("center_circle_radius"):
        field = replace(field, centre_radius=f.center_circle_radius / MM)
    return field


@dataclass(frozen=True)
class Detections:
    """What every camera saw of one moment, merged into the world's vision packet."""

    packet: VisionPacket
    cameras: int  # how many cameras' frames were merged
    unknown_robots: int  # detections with no robot id, or an id outside the team


def merge_cameras(frames: Iterable[SSL_DetectionFrame], players: int,
                  shirts: Mapping[str, Mapping[int, int]] | None = None) -> Detections:
    """The cameras' latest frames as one packet: per object the most confident detection
    (where cameras overlap), robot ids mapped to shirt numbers by ``shirts`` (per team; an id
    it does not name keeps its number), the image time the latest camera's."""
    frames = list(frames)
    ball: tuple[float, SSL_DetectionBall] | None = None
    robots: dict[tuple[str, int], tuple[float, SSL_DetectionRobot]] = {}
    unknown = 0
    for frame in frames:
        for b in frame.balls:
            if ball is None or b.confidence > ball[0]:
                ball = (b.confidence, b)
        for team, seen in ((BLUE, frame.robots_blue), (YELLOW, frame.robots_yellow)):
            numbers = (shirts or {}).get(team, {})
            for r in seen:
                if not r.HasField("robot_id"):
                    unknown += 1
                    continue
                number = numbers.get(r.robot_id, r.robot_id)
                if number >= players:
                    unknown += 1
                    continue
                key = (team, number)
                if key not in robots or r.confidence > robots[key][0]:
                    robots[key] = (r.confidence, r)
    latest = max(frames, key=lambda f: f.t_capture)
    ball_detection = None
    if ball is not None:
        ball_detection = BallDetection(ball[1].x / MM, ball[1].y / MM, 0.0, 0.0)
    detections = tuple(
        RobotDetection(team, number, r.x / MM, r.y / MM,
                       r.orientation if r.HasField("orientation") else 0.0, 0.0, 0.0, 0.0)
        for (team, number), (_, r) in sorted(robots.items()))
    packet = VisionPacket(latest.frame_number, latest.t_capture, ball_detection, detections)
    return Detections(packet, len(frames), unknown)


# --------------------------------------------------------------------------- referee

#: the game controller's commands for a state of play (soccersim.referee.GameState's kind)
#: taken by a team
_KICKOFF = {BLUE: Referee.PREPARE_KICKOFF_BLUE, YELLOW: Referee.PREPARE_KICKOFF_YELLOW}
_FREE_KICK = {BLUE: Referee.DIRECT_FREE_BLUE, YELLOW: Referee.DIRECT_FREE_YELLOW}


def referee_command(kind: str, team: str | None, previous: Referee.Command) -> Referee.Command:
    """The command that says a state of play (halt, stop, kickoff, free_kick, running) after
    ``previous``: a kick-off is prepared, then started (NORMAL_START); play that follows a
    kick-off or a free kick goes on under NORMAL_START, play after a stop under FORCE_START."""
    if kind == "halt":
        return Referee.HALT
    if kind == "stop":
        return Referee.STOP
    if kind == "kickoff" and team is not None:
        prepare = _KICKOFF[team]
        return Referee.NORMAL_START if previous in (prepare, Referee.NORMAL_START) else prepare
    if kind == "free_kick" and team is not None:
        return _FREE_KICK[team]
    if previous in (Referee.STOP, Referee.HALT, Referee.FORCE_START):
        return Referee.FORCE_START
    return Referee.NORMAL_START


def team_info(name: str, score: int, goalkeeper: int) -> Referee.TeamInfo:
    return Referee.TeamInfo(name=name, score=score, red_cards=0, yellow_cards=0, timeouts=4,
                            timeout_time=300_000_000, goalkeeper=goalkeeper)


def referee_message(*, stage: Referee.Stage, command: Referee.Command, command_counter: int,
                    command_timestamp: float, now: float, score: Mapping[str, int],
                    names: Mapping[str, str], blue_on_positive_half: bool,
                    next_command: Referee.Command | None = None,
                    stage_time_left: float | None = None,
                    designated: tuple[float, float] | None = None,
                    goalkeepers: Mapping[str, int] | None = None) -> bytes:
    """A Referee message: times in seconds here, microseconds on the wire."""
    keepers = goalkeepers or {}
    message = Referee(
        source_identifier="bdi serve", packet_timestamp=round(now * 1e6), stage=stage,
        command=command, command_counter=command_counter,
        command_timestamp=round(command_timestamp * 1e6),
        yellow=team_info(names[YELLOW], score[YELLOW], keepers.get(YELLOW, 0)),
        blue=team_info(names[BLUE], score[BLUE], keepers.get(BLUE, 0)),
        blue_team_on_positive_half=blue_on_positive_half)
    if next_command is not None:
        message.next_command = next_command
    if stage_time_left is not None:
        message.stage_time_left = round(stage_time_left * 1e6)
    if designated is not None:
        message.designated_position.x = designated[0] * MM
        message.designated_position.y = designated[1] * MM
    return message.SerializeToString()


@dataclass
class RefereeReader:
    """The game controller's messages as the team's state of play (the percept's
    ``gameState``): a prepared kick-off is a stop until NORMAL_START, then the kicking team's
    kick-off until the ball has moved ``moved`` m (or ``kick_seconds`` have passed); a free
    kick likewise; ball placement, timeouts and a prepared penalty count as a stop."""

    moved: float = 0.05
    kick_seconds: float = 10.0
    kind: str = "halt"
    team: str | None = None
    command: Referee.Command = Referee.HALT
    counter: int = -1
    since: float = 0.0  # simulated or Unix seconds of the command (its timestamp)
    stage: Referee.Stage = Referee.NORMAL_FIRST_HALF_PRE
    _prepared: str | None = None  # the team whose kick-off was prepared
    _anchor: tuple[float, float] | None = None  # where the ball was when the kick could begin

    def take(self, message: Referee) -> bool:
        """Take a message; whether it brought a new command."""
        self.stage = message.stage
        if message.command_counter == self.counter:
            return False
        self.counter, self.command = message.command_counter, message.command
        self.since = message.command_timestamp / 1e6
        c = message.command
        self._anchor = None
        if c == Referee.HALT:
            self.kind, self.team = "halt", None
        elif c in (Referee.PREPARE_KICKOFF_BLUE, Referee.PREPARE_KICKOFF_YELLOW):
            self._prepared = BLUE if c == Referee.PREPARE_KICKOFF_BLUE else YELLOW
            self.kind, self.team = "stop", None
        elif c == Referee.NORMAL_START and self._prepared is not None:
            self.kind, self.team = "kickoff", self._prepared
            self._prepared = None
        elif c in (Referee.DIRECT_FREE_BLUE, Referee.DIRECT_FREE_YELLOW):
            self.kind = "free_kick"
            self.team = BLUE if c == Referee.DIRECT_FREE_BLUE else YELLOW
        elif c in (Referee.NORMAL_START, Referee.FORCE_START):
            self.kind, self.team = "running", None
        else:  # STOP, ball placement, timeouts, a prepared penalty (not played here)
            self.kind, self.team = "stop", None
            if c != Referee.STOP:
                self._prepared = None
        return True

    def watch_ball(self, ball: tuple[float, float] | None, now: float) -> None:
        """A kick-off or free kick ends when the ball has moved, or its time is up."""
        if self.kind not in ("kickoff", "free_kick"):
            return
        if now - self.since >= self.kick_seconds:
            self.kind, self.team = "running", None
            return
        if ball is None:
            return
        if self._anchor is None:
            self._anchor = ball
        elif math.dist(self._anchor, ball) > self.moved:
            self.kind, self.team = "running", None

    @property
    def finished(self) -> bool:
        return self.stage == Referee.POST_GAME


# --------------------------------------------------------------------------- commands

def grsim_packet(team: str, commands: Mapping[int, OmniCommand], now: float) -> bytes:
    """grSim's command packet for one team's robots (velocities in the robot's frame; a
    chip kick as grSim's upward component, at 45 degrees)."""
    robots = []
    for number, c in sorted(commands.items()):
        up = c.kick_speed * math.sin(math.radians(CHIP_ANGLE_DEG)) if c.chip else 0.0
        flat = c.kick_speed * math.cos(math.radians(CHIP_ANGLE_DEG)) if c.chip else c.kick_speed
        robots.append(grSim_Robot_Command(
            id=number, kickspeedx=flat, kickspeedz=up, veltangent=c.vx, velnormal=c.vy,
            velangular=c.omega, spinner=c.dribble, wheelsspeed=False))
    packet = grSim_Packet(commands=grSim_Commands(timestamp=now, isteamyellow=team == YELLOW,
                                                  robot_commands=robots))
    return packet.SerializeToString()


def read_grsim(packet: grSim_Packet) -> tuple[str, dict[int, OmniCommand], float] | None:
    """A grSim packet's team, commands and timestamp (None: it carries no commands; wheel
    speeds are refused)."""
    if not packet.HasField("commands"):
        return None
    cmds = packet.commands
    out: dict[int, OmniCommand] = {}
    for r in cmds.robot_commands:
        if r.wheelsspeed:
            raise Malformed("wheel-speed commands are not supported: send velocities")
        speed = math.hypot(r.kickspeedx, r.kickspeedz)
        out[r.id] = OmniCommand(r.veltangent, r.velnormal, r.velangular, speed,
                                chip=r.kickspeedz > 0, dribble=r.spinner)
    return (YELLOW if cmds.isteamyellow else BLUE), out, cmds.timestamp


def robot_control(commands: Mapping[int, OmniCommand]) -> bytes:
    """The simulation protocol's RobotControl for one team's robots."""
    control = RobotControl()
    for number, c in sorted(commands.items()):
        command = RobotCommand(id=number, kick_speed=c.kick_speed,
                               kick_angle=CHIP_ANGLE_DEG if c.chip else 0.0,
                               dribbler_speed=DRIBBLER_RPM if c.dribble else 0.0)
        move = command.move_command.local_velocity
        move.forward, move.left, move.angular = c.vx, c.vy, c.omega
        control.robot_commands.append(command)
    return control.SerializeToString()


def read_robot_control(control: RobotControl) -> dict[int, OmniCommand]:
    """A RobotControl's commands: local velocities (wheel and global velocities are refused:
    the robots here take what an SSL radio carries, a velocity in the robot's frame)."""
    out: dict[int, OmniCommand] = {}
    for r in control.robot_commands:
        which = r.move_command.WhichOneof("command") if r.HasField("move_command") else None
        vx = vy = omega = 0.0
        if which == "local_velocity":
            m = r.move_command.local_velocity
            vx, vy, omega = m.forward, m.left, m.angular
        elif which == "wheel_velocity":
            raise Malformed("wheel-velocity commands are not supported: send velocities")
        elif which == "global_velocity":
            raise Malformed("global-velocity commands are not supported: send local ones")
        out[r.id] = OmniCommand(vx, vy, omega, r.kick_speed, chip=r.kick_angle > 0,
                                dribble=r.dribbler_speed > 0)
    return out


# --------------------------------------------------------------------------- the paper's robots

def basic_velocity(action: BasicAction, wheel_base: float) -> OmniCommand:
    """A differential-drive robot's basic action as the velocity command the protocols carry:
    forward speed and turn rate (no sideways speed, no kicker)."""
    s = action.speed
    if action.motion in (Motion.FORWARD, Motion.BACKWARD):
        return OmniCommand(s if action.motion == Motion.FORWARD else -s, 0.0, 0.0)
    if action.motion in (Motion.ROTATE_CCW, Motion.ROTATE_CW):
        omega = 2 * s / wheel_base
        return OmniCommand(0.0, 0.0, omega if action.motion == Motion.ROTATE_CCW else -omega)
    if action.motion == Motion.ARC:
        if action.radius == 0:
            return OmniCommand(0.0, 0.0, 2 * s / wheel_base)
        return OmniCommand(s, 0.0, s / action.radius)
    return OmniCommand()


def velocity_basic(command: OmniCommand, wheel_base: float) -> BasicAction:
    """A velocity command as a differential-drive robot's basic action (its sideways speed,
    which such a robot cannot have, and the kicker are left out)."""
    v, omega = command.vx, command.omega
    if v == 0 and omega == 0:
        return STOP
    if omega == 0:
        return forward(v) if v > 0 else backward(v)
    if v == 0:
        speed = abs(omega) * wheel_base / 2
        return rotate_ccw(speed) if omega > 0 else rotate_cw(speed)
    return arc(v, v / omega)
