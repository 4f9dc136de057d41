"""The protocol bridge's conversions (bdi.ssl.codec): every message the project writes has
recorded bytes, is read back by the project's readers with the values it was written from, and
reads the same through protobuf's own text and JSON formats (an independent decoder); the
referee's commands and the paper robots' velocities convert both ways by table."""

from __future__ import annotations

import math
from typing import Any

import pytest
from google.protobuf import json_format, text_format
from google.protobuf.message import Message

from bdi.ssl import codec
from bdi.ssl.proto.grSim_Packet_pb2 import grSim_Packet
from bdi.ssl.proto.messages_robocup_ssl_wrapper_pb2 import SSL_WrapperPacket
from bdi.ssl.proto.ssl_gc_referee_message_pb2 import Referee
from bdi.ssl.proto.ssl_simulation_robot_control_pb2 import RobotControl
from soccersim import BLUE, YELLOW, league
from soccersim.actions import (
    STOP,
    BasicAction,
    OmniCommand,
    arc,
    backward,
    forward,
    rotate_ccw,
    rotate_cw,
)
from soccersim.packets import BallDetection, RobotDetection, VisionPacket

PACKET = VisionPacket(42, 0.7, BallDetection(1.25, -0.5, 0.0, 0.0), (
    RobotDetection(BLUE, 0, -4.0, 0.25, 0.5, 0.0, 0.0, 0.0),
    RobotDetection(YELLOW, 3, 2.0, -1.5, -3.0, 0.0, 0.0, 0.0)))
COMMANDS = {0: OmniCommand(1.5, -0.25, 2.0),
            4: OmniCommand(0.5, 0.0, 0.0, kick_speed=4.0, chip=True, dribble=True)}
SSL = league("ssl-b")

#: the bytes each writer gives for the values above (written once, then frozen)
RECORDED = {
    "detection": "0a7f082a11666666666666e63f19000000000000e83f20002a190d0000803f1d00409c44250000"
                 "fac33500409c443d0000fac332250d0000803f10031d0000fa44250080bbc42d000040c03500"
                 "00fa443d0080bbc445000016433a250d0000803f10001d00007ac52500007a432d0000003f35"
                 "00007ac53d00007a434500001643",
    "geometry": "12240a2208a84610f02e18e80720b40128ac0240e80748d00f50f403750000ac417d0000b442",
    "referee": "08c0ba99061001188097da91022008280730a0f8fa053a1a0a08626173656c696e6510011800280"
               "030043880c6868f01400042170a05706170657210021800280030043880c6868f014000500092"
               "0109626469207365727665",
    "grsim": "0a4d090000000000000c4010011a1f080015000000001d00000000250000c03f2d000080be350000"
             "0040380040001a1f080415f30435401df3043540250000003f2d00000000350000000038014000",
    "simulation": "0a2408001211120f0d0000c03f15000080be1d000000401d0000000025000000002d0000000"
                  "00a2408041211120f0d0000003f15000000001d000000001d0000804025000034422d00007a44",
}


def written(kind: str) -> tuple[bytes, type[Message]]:
    if kind == "detection":
        return codec.vision_wrapper(codec.detection_frame(PACKET, t_sent=0.75)), \
            SSL_WrapperPacket
    if kind == "geometry":
        geometry = codec.geometry_data(SSL.field, SSL.ball.radius, 0.09)
        return codec.vision_wrapper(geometry=geometry), SSL_WrapperPacket
    if kind == "referee":
        return codec.referee_message(
            stage=Referee.NORMAL_FIRST_HALF, command=Referee.DIRECT_FREE_YELLOW,
            command_counter=7, command_timestamp=12.5, now=13.0,
            score={BLUE: 2, YELLOW: 1}, names={BLUE: "paper", YELLOW: "baseline"},
            blue_on_positive_half=False, stage_time_left=287.0), Referee
    if kind == "grsim":
        return codec.grsim_packet(YELLOW, COMMANDS, 3.5), grSim_Packet
    return codec.robot_control(COMMANDS), RobotControl


@pytest.mark.parametrize("kind", sorted(RECORDED))
def test_each_message_written_has_its_recorded_bytes_and_reads_the_same_in_text_and_json(
        kind: str) -> None:
    data, message_type = written(kind)
    assert data.hex() == RECORDED[kind]
    message = codec.parse(message_type, data)
    # an independent decoder: protobuf's text and JSON formats, and back to the same bytes
    text = text_format.MessageToString(message)
    assert text_format.Parse(text, message_type()).SerializeToString() == data
    as_json = json_format.MessageToJson(message)
    assert json_format.Parse(as_json, message_type()).SerializeToString() == data


def test_detections_read_back_as_the_packet_they_were_written_from() -> None:
    wrapper = codec.parse(SSL_WrapperPacket, bytes.fromhex(RECORDED["detection"]))
    merged = codec.merge_cameras([wrapper.detection], players=6)
    p = merged.packet
    assert (p.frame, p.timestamp, merged.cameras, merged.unknown_robots) == (42, 0.7, 1, 0)
    assert p.ball is not None and (p.ball.x, p.ball.y) == pytest.approx((1.25, -0.5))
    assert [(r.team, r.number) for r in p.robots] == [(BLUE, 0), (YELLOW, 3)]
    for got, want in zip(p.robots, PACKET.robots, strict=True):
        assert (got.x, got.y, got.theta) == pytest.approx((want.x, want.y, want.theta),
                                                          abs=1e-6)
        assert (got.vx, got.vy) == (0.0, 0.0)  # SSL-Vision gives no velocities
    # the same numbers as protobuf's JSON sees them, in SSL-Vision's units
    as_dict = json_format.MessageToDict(wrapper)
    assert as_dict["detection"]["balls"][0]["x"] == 1250.0
    assert as_dict["detection"]["robotsYellow"][0]["robotId"] == 3


def test_cameras_merge_by_confidence_and_ids_map_to_shirts() -> None:
    near = codec.detection_frame(PACKET, camera_id=0, t_sent=0.75)
    far = codec.detection_frame(PACKET, camera_id=1, t_sent=0.75)
    far.balls[0].x, far.balls[0].confidence = 9999.0, 0.2  # the other camera, less sure
    far.robots_blue[0].robot_id = 9  # an id outside the team
    merged = codec.merge_cameras([near, far], players=6, shirts={YELLOW: {3: 0, 0: 3}})
    assert merged.packet.ball is not None and merged.packet.ball.x == pytest.approx(1.25)
    assert merged.unknown_robots == 1
    assert [(r.team, r.number) for r in merged.packet.robots] == [(BLUE, 0), (YELLOW, 0)]


def test_the_geometry_reads_back_as_the_field() -> None:
    wrapper = codec.parse(SSL_WrapperPacket, bytes.fromhex(RECORDED["geometry"]))
    field = codec.field_from_geometry(wrapper.geometry, league("paper").field)
    for name in ("length", "width", "goal_width", "goal_depth", "run_off", "penalty_depth",
                 "penalty_width", "centre_radius"):
        assert getattr(field, name) == pytest.approx(getattr(SSL.field, name)), name


def test_the_referee_message_reads_back() -> None:
    message = codec.parse(Referee, bytes.fromhex(RECORDED["referee"]))
    assert (message.command, message.command_counter, message.command_timestamp) == \
        (Referee.DIRECT_FREE_YELLOW, 7, 12_500_000)
    assert (message.blue.name, message.blue.score, message.yellow.score) == ("paper", 2, 1)
    assert message.blue_team_on_positive_half is False
    reader = codec.RefereeReader()
    assert reader.take(message) and (reader.kind, reader.team, reader.since) == \
        ("free_kick", YELLOW, 12.5)
    assert not reader.take(message)  # the same counter: nothing new


@pytest.mark.parametrize("kind", ["grsim", "simulation"])
def test_commands_read_back_as_they_were_written(kind: str) -> None:
    data = bytes.fromhex(RECORDED[kind])
    if kind == "grsim":
        read = codec.read_grsim(codec.parse(grSim_Packet, data))
        assert read is not None
        team, commands, stamp = read
        assert (team, stamp) == (YELLOW, 3.5)
    else:
        commands = codec.read_robot_control(codec.parse(RobotControl, data))
    assert sorted(commands) == sorted(COMMANDS)
    for number, want in COMMANDS.items():
        got = commands[number]
        assert (got.vx, got.vy, got.omega, got.kick_speed) == pytest.approx(
            (want.vx, want.vy, want.omega, want.kick_speed), abs=1e-6)
        assert (got.chip, got.dribble) == (want.chip, want.dribble)


@pytest.mark.parametrize("data", [b"\xff\xff\xff", b"\x0a\x05abc", b"", b"\x08\x01"])
def test_bytes_that_are_not_a_complete_message_are_malformed(data: bytes) -> None:
    # b"" and b"\x08\x01" parse, but lack the referee's required fields
    with pytest.raises(codec.Malformed):
        codec.parse(Referee, data)


def _msg(command: Any, counter: int, at: float = 1.0) -> Referee:
    return Referee(packet_timestamp=0, stage=Referee.NORMAL_FIRST_HALF, command=command,
                   command_counter=counter, command_timestamp=round(at * 1e6),
                   yellow=codec.team_info("y", 0, 0), blue=codec.team_info("b", 0, 0))


#: the game controller's commands, one after another, and the state of play each gives
SEQUENCE = [
    (Referee.HALT, ("halt", None)),
    (Referee.STOP, ("stop", None)),
    (Referee.PREPARE_KICKOFF_BLUE, ("stop", None)),  # positioning: nobody kicks yet
    (Referee.NORMAL_START, ("kickoff", BLUE)),
    (Referee.STOP, ("stop", None)),
    (Referee.FORCE_START, ("running", None)),
    (Referee.DIRECT_FREE_YELLOW, ("free_kick", YELLOW)),
    (Referee.NORMAL_START, ("running", None)),  # no kick-off was prepared
    (Referee.BALL_PLACEMENT_BLUE, ("stop", None)),
    (Referee.TIMEOUT_YELLOW, ("stop", None)),
    (Referee.PREPARE_PENALTY_BLUE, ("stop", None)),
]


def test_the_referees_commands_read_as_states_of_play() -> None:
    reader = codec.RefereeReader()
    for counter, (command, want) in enumerate(SEQUENCE):
        assert reader.take(_msg(command, counter))
        assert (reader.kind, reader.team) == want, Referee.Command.Name(command)


@pytest.mark.parametrize(("ball", "at", "want"), [
    ((0.0, 0.0), 2.0, "kickoff"),  # still at the spot
    ((0.04, 0.0), 2.0, "kickoff"),  # under 5 cm
    ((0.06, 0.0), 2.0, "running"),  # it moved: play is on
    ((0.0, 0.0), 11.5, "running"),  # not taken in 10 s
])
def test_a_kickoff_ends_when_the_ball_moves_or_its_time_is_up(
        ball: tuple[float, float], at: float, want: str) -> None:
    reader = codec.RefereeReader()
    reader.take(_msg(Referee.PREPARE_KICKOFF_YELLOW, 0))
    reader.take(_msg(Referee.NORMAL_START, 1, at=1.0))
    reader.watch_ball((0.0, 0.0), 1.1)
    reader.watch_ball(ball, at)
    assert reader.kind == want


@pytest.mark.parametrize(("kind", "team", "previous", "want"), [
    ("halt", None, Referee.STOP, Referee.HALT),
    ("stop", None, Referee.NORMAL_START, Referee.STOP),
    ("kickoff", BLUE, Referee.STOP, Referee.PREPARE_KICKOFF_BLUE),
    ("kickoff", BLUE, Referee.PREPARE_KICKOFF_BLUE, Referee.NORMAL_START),
    ("free_kick", YELLOW, Referee.STOP, Referee.DIRECT_FREE_YELLOW),
    ("running", None, Referee.STOP, Referee.FORCE_START),  # after a stuck ball
    ("running", None, Referee.FORCE_START, Referee.FORCE_START),  # and it stays so
    ("running", None, Referee.DIRECT_FREE_YELLOW, Referee.NORMAL_START),
])
def test_the_world_states_of_play_as_commands(kind: str, team: str | None, previous: Any,
                                              want: Any) -> None:
    assert codec.referee_command(kind, team, previous) == want


@pytest.mark.parametrize("action", [STOP, forward(0.4), backward(0.3), rotate_ccw(0.2),
                                    rotate_cw(0.25), arc(0.3, 0.5), arc(0.3, -0.4),
                                    arc(-0.2, 0.6)])
def test_the_paper_robots_actions_go_as_velocities_and_come_back(action: BasicAction) -> None:
    wheel_base = league("paper").robot.wheel_base  # type: ignore[union-attr]
    command = codec.basic_velocity(action, wheel_base)
    assert command.vy == 0.0
    back = codec.velocity_basic(command, wheel_base)
    assert back.motion == action.motion or (action.motion.value == "arc" and
                                           back.motion.value == "arc")
    assert back.speed == pytest.approx(action.speed)
    assert math.isclose(back.radius, action.radius, abs_tol=1e-9)
