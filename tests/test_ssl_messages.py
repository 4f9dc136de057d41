"""The SSL wire protocols (python/bdi/ssl/proto): each message kind, built with realistic values,
serializes to the recorded bytes (which pins field numbers, wire types and the packed encoding),
parses back to the same values, and round-trips through protobuf's text and JSON formats.

The recorded byte strings were written once from a run of protobuf 6.33 and frozen: a change to
a field number or type in a ``.proto`` file, or regenerated code that no longer matches the
published definitions, changes them.
"""

from __future__ import annotations

from typing import Any, TypeVar

import pytest
from google.protobuf import json_format, text_format
from google.protobuf.message import DecodeError, EncodeError, Message

from bdi.ssl.proto import (
    grSim_Commands_pb2,
    grSim_Packet_pb2,
    grSim_Replacement_pb2,
    messages_robocup_ssl_detection_pb2,
    messages_robocup_ssl_geometry_pb2,
    messages_robocup_ssl_wrapper_pb2,
    ssl_gc_common_pb2,
    ssl_gc_game_event_pb2,
    ssl_gc_geometry_pb2,
    ssl_gc_referee_message_pb2,
    ssl_simulation_config_pb2,
    ssl_simulation_control_pb2,
    ssl_simulation_error_pb2,
    ssl_simulation_robot_control_pb2,
    ssl_simulation_robot_feedback_pb2,
    ssl_simulation_synchronous_pb2,
)

M = TypeVar("M", bound=Message)

det = messages_robocup_ssl_detection_pb2
geo = messages_robocup_ssl_geometry_pb2
wrap = messages_robocup_ssl_wrapper_pb2
common = ssl_gc_common_pb2
event = ssl_gc_game_event_pb2
ref = ssl_gc_referee_message_pb2
GameEvent = event.GameEvent
Vector2 = ssl_gc_geometry_pb2.Vector2


def round_trip(message: M, recorded: bytes) -> M:
    """Serialize, compare with the recorded bytes, parse back; text and JSON format too.
    Returns the message parsed from the wire."""
    kind = type(message)
    wire = message.SerializeToString()
    assert wire == recorded
    parsed = kind.FromString(wire)
    assert parsed.IsInitialized()
    assert parsed == message
    assert parsed.SerializeToString() == wire

    text = text_format.MessageToString(message)
    from_text = text_format.Parse(text, kind())
    assert from_text == message
    assert from_text.SerializeToString() == wire

    as_json = json_format.MessageToJson(message)
    from_json = json_format.Parse(as_json, kind())
    assert from_json == message
    assert from_json.SerializeToString() == wire
    return parsed


# --- SSL-Vision --------------------------------------------------------------------------------


def robot(robot_id: int, x: float, y: float, orientation: float, px: float, py: float
          ) -> messages_robocup_ssl_detection_pb2.SSL_DetectionRobot:
    return det.SSL_DetectionRobot(confidence=0.96875, robot_id=robot_id, x=x, y=y,
                                  orientation=orientation, pixel_x=px, pixel_y=py, height=150.0)


def division_a_field() -> messages_robocup_ssl_geometry_pb2.SSL_GeometryFieldSize:
    return geo.SSL_GeometryFieldSize(
        field_length=12000, field_width=9000, goal_width=1800, goal_depth=180,
        boundary_width=300, boundary_width_goal_line=300,
        field_lines=[
            geo.SSL_FieldLineSegment(name="TopTouchLine", p1=geo.Vector2f(x=-5995, y=4495),
                                     p2=geo.Vector2f(x=5995, y=4495), thickness=10,
                                     type=geo.TopTouchLine),
            geo.SSL_FieldLineSegment(name="HalfwayLine", p1=geo.Vector2f(x=0, y=-4495),
                                     p2=geo.Vector2f(x=0, y=4495), thickness=10,
                                     type=geo.HalfwayLine),
        ],
        field_arcs=[
            geo.SSL_FieldCircularArc(name="CenterCircle", center=geo.Vector2f(x=0, y=0),
                                     radius=495, a1=0, a2=6.2831855, thickness=10,
                                     type=geo.CenterCircle),
        ],
        penalty_area_depth=1800, penalty_area_width=3600, center_circle_radius=500,
        line_thickness=10, goal_center_to_penalty_mark=8000, goal_height=155,
        ball_radius=21.5, max_robot_radius=90, goal_substitution_area_width=1000)


def vision_packet() -> messages_robocup_ssl_wrapper_pb2.SSL_WrapperPacket:
    detection = det.SSL_DetectionFrame(
        frame_number=48213, t_capture=1700000000.125, t_sent=1700000000.1375,
        t_capture_camera=5123.25, camera_id=2,
        balls=[det.SSL_DetectionBall(confidence=0.9375, area=78, x=1250.5, y=-830.25,
                                     pixel_x=412.5, pixel_y=288.75)],
        robots_yellow=[robot(0, -5400.0, 120.5, 0.0625, 31.5, 240.0),
                       robot(3, -1800.25, -2250.0, 1.5, 250.0, 410.25)],
        robots_blue=[robot(5, 2400.0, 1000.0, -3.0, 520.5, 180.0)])
    geometry = geo.SSL_GeometryData(
        field=division_a_field(),
        calib=[geo.SSL_GeometryCameraCalibration(
            camera_id=2, focal_length=520.5, principal_point_x=390.0, principal_point_y=290.0,
            distortion=0.125, q0=0.70703125, q1=-0.70703125, q2=0.0078125, q3=-0.0078125,
            tx=-1500.0, ty=2250.0, tz=4000.0, derived_camera_world_tx=-1500.0,
            derived_camera_world_ty=-2250.0, derived_camera_world_tz=4000.0,
            pixel_image_width=780, pixel_image_height=580)],
        models=geo.SSL_GeometryModels(
            straight_two_phase=geo.SSL_BallModelStraightTwoPhase(
                acc_slide=-3.0, acc_roll=-0.26, k_switch=0.64),
            chip_fixed_loss=geo.SSL_BallModelChipFixedLoss(
                damping_xy_first_hop=0.75, damping_xy_other_hops=0.95, damping_z=0.5)))
    return wrap.SSL_WrapperPacket(detection=detection, geometry=geometry,
                                  source=wrap.SSL_SOURCE_SSL_VISION)


VISION_PACKET = (
    b'\n\xb3\x01\x08\xd5\xf8\x02\x11\x00\x00\x08@\xfcT\xd9A\x19\xcd\xcc\x08@\xfcT\xd9A \x02*'
    b'\x1b\r\x00\x00p?\x10N\x1d\x00P\x9cD%\x00\x90O\xc45\x00@\xceC=\x00`\x90C2%\r\x00\x00x?\x10'
    b'\x00\x1d\x00\xc0\xa8\xc5%\x00\x00\xf1B-\x00\x00\x80=5\x00\x00\xfcA=\x00\x00pCE\x00\x00'
    b'\x16C2%\r\x00\x00x?\x10\x03\x1d\x00\x08\xe1\xc4%\x00\xa0\x0c\xc5-\x00\x00\xc0?5\x00\x00zC'
    b'=\x00 \xcdCE\x00\x00\x16C:%\r\x00\x00x?\x10\x05\x1d\x00\x00\x16E%\x00\x00zD-\x00\x00@\xc0'
    b'5\x00 \x02D=\x00\x004CE\x00\x00\x16CA\x00\x00\x00\x00@\x03\xb4@\x12\xd2\x02\n\xc1\x01\x08'
    b'\xe0]\x10\xa8F\x18\x88\x0e \xb4\x01(\xac\x022-\n\x0cTopTouchLine\x12\n\r\x00X\xbb\xc5\x15'
    b'\x00x\x8cE\x1a\n\r\x00X\xbbE\x15\x00x\x8cE%\x00\x00 A(\x022,\n\x0bHalfwayLine\x12\n\r\x00'
    b'\x00\x00\x00\x15\x00x\x8c\xc5\x1a\n\r\x00\x00\x00\x00\x15\x00x\x8cE%\x00\x00 A(\x06:0\n'
    b'\x0cCenterCircle\x12\n\r\x00\x00\x00\x00\x15\x00\x00\x00\x00\x1d\x00\x80\xf7C%\x00\x00'
    b'\x00\x00-\xdb\x0f\xc9@5\x00\x00 A8\x01@\x88\x0eH\x90\x1cP\xf4\x03X\n`\xc0>h\x9b\x01u\x00'
    b'\x00\xacA}\x00\x00\xb4B\x80\x01\xac\x02\x88\x01\xe8\x07\x12P\x08\x02\x15\x00 \x02D\x1d'
    b'\x00\x00\xc3C%\x00\x00\x91C-\x00\x00\x00>5\x00\x005?=\x00\x005\xbfE\x00\x00\x00<M\x00\x00'
    b'\x00\xbcU\x00\x80\xbb\xc4]\x00\xa0\x0cEe\x00\x00zEm\x00\x80\xbb\xc4u\x00\xa0\x0c\xc5}\x00'
    b'\x00zE\x80\x01\x8c\x06\x88\x01\xc4\x04\x1a:\n\x1b\t\x00\x00\x00\x00\x00\x00\x08\xc0\x11'
    b'\xa4p=\n\xd7\xa3\xd0\xbf\x19{\x14\xaeG\xe1z\xe4?\x12\x1b\t\x00\x00\x00\x00\x00\x00\xe8?'
    b'\x11ffffff\xee?\x19\x00\x00\x00\x00\x00\x00\xe0?\x18\x02'
)  # 525 bytes


def test_vision_wrapper_with_detection_and_geometry() -> None:
    parsed = round_trip(vision_packet(), VISION_PACKET)
    frame = parsed.detection
    assert (frame.frame_number, frame.camera_id, frame.t_capture) == (48213, 2, 1700000000.125)
    assert (frame.balls[0].x, frame.balls[0].y) == (1250.5, -830.25)
    assert not frame.balls[0].HasField("z")
    assert [r.robot_id for r in frame.robots_yellow] == [0, 3]
    assert frame.robots_yellow[1].orientation == 1.5
    assert frame.robots_blue[0].orientation == -3.0
    field = parsed.geometry.field
    assert (field.field_length, field.field_width, field.goal_width) == (12000, 9000, 1800)
    assert field.field_lines[0].type == geo.TopTouchLine
    assert field.field_arcs[0].center.x == 0 and field.field_arcs[0].radius == 495
    assert field.ball_radius == 21.5
    assert parsed.geometry.calib[0].pixel_image_width == 780
    assert parsed.geometry.models.straight_two_phase.acc_roll == -0.26  # a double, exact
    assert parsed.source == wrap.SSL_SOURCE_SSL_VISION


# --- Game controller: the referee message ------------------------------------------------------


def team(name: str, score: int, cards: list[int], hull: ref.HullColor, keeper: int
         ) -> ssl_gc_referee_message_pb2.Referee.TeamInfo:
    return ref.Referee.TeamInfo(
        name=name, score=score, red_cards=0, yellow_card_times=cards, yellow_cards=len(cards),
        timeouts=4, timeout_time=300_000_000, goalkeeper=keeper, foul_counter=2,
        ball_placement_failures=0, can_place_ball=True, max_allowed_bots=11 - len(cards),
        bot_substitution_intent=False, ball_placement_failures_reached=False,
        bot_substitution_allowed=False, bot_substitutions_left=5, hull_color=hull)


def referee_message() -> ssl_gc_referee_message_pb2.Referee:
    ball_out = GameEvent(
        id="8f3c1b2a", type=GameEvent.BALL_LEFT_FIELD_TOUCH_LINE, origin=["TIGERs AutoRef"],
        created_timestamp=1_700_000_118_250_000,
        ball_left_field_touch_line=GameEvent.BallLeftField(
            by_team=common.YELLOW, by_bot=3, location=Vector2(x=-1.5, y=4.5)))
    crash = GameEvent(
        id="5d2e9f07", type=GameEvent.BOT_CRASH_UNIQUE, origin=["ER-Force AutoRef"],
        created_timestamp=1_700_000_096_000_000,
        bot_crash_unique=GameEvent.BotCrashUnique(
            by_team=common.BLUE, violator=5, victim=2, location=Vector2(x=0.25, y=-1.0),
            crash_speed=2.25, speed_diff=1.5, crash_angle=0.75))
    return ref.Referee(
        source_identifier="c4a1f0de-5a8e-4c57-9a4c-3f2b6f1d7e10",
        match_type=ref.GROUP_PHASE,
        packet_timestamp=1_700_000_123_456_789,
        stage=ref.Referee.NORMAL_FIRST_HALF,
        stage_time_left=187_000_000,
        command=ref.Referee.BALL_PLACEMENT_BLUE,
        command_counter=17,
        command_timestamp=1_700_000_120_000_000,
        yellow=team("ER-Force", 1, [45_000_000, 90_000_000], ref.HULL_COLOR_DARK, 0),
        blue=team("TIGERs Mannheim", 2, [], ref.HULL_COLOR_LIGHT, 1),
        designated_position=ref.Referee.Point(x=-1500.0, y=4300.0),
        blue_team_on_positive_half=True,
        next_command=ref.Referee.DIRECT_FREE_BLUE,
        game_events=[ball_out],
        game_event_proposals=[ref.GameEventProposalGroup(
            id="a17", game_events=[crash], accepted=False)],
        current_action_time_remaining=-1_250_000,
        status_message="Ball placement by blue")


REFEREE = (
    b'\x08\x95\x9a\xe8\xfb\xc1\xc4\x82\x03\x10\x01\x18\x80\x93\xab\xb2\x01 \x11(\x110\x80\x9c'
    b'\x95\xfa\xc1\xc4\x82\x03:9\n\x08ER-Force\x10\x01\x18\x00"\x08\xc0\xca\xba\x15\x80\x95\xf5'
    b'*(\x020\x048\x80\xc6\x86\x8f\x01@\x00H\x02P\x00`\x01h\tp\x00x\x00\x80\x01\x00\x88\x01\x05'
    b'\x98\x01\x01B6\n\x0fTIGERs Mannheim\x10\x02\x18\x00(\x000\x048\x80\xc6\x86\x8f\x01@\x01H'
    b'\x02P\x00`\x01h\x0bp\x00x\x00\x80\x01\x00\x88\x01\x05\x98\x01\x02J\n\r\x00\x80\xbb\xc4'
    b'\x15\x00`\x86EP\x01`\tx\xb0\xda\xb3\xff\xff\xff\xff\xff\xff\x01\x82\x01;2\x10\x08\x01\x10'
    b'\x03\x1a\n\r\x00\x00\xc0\xbf\x15\x00\x00\x90@\xc0\x02\x06\xca\x02\x0eTIGERs AutoRef\x88'
    b'\x03\x90\xb4\xaa\xf9\xc1\xc4\x82\x03\x92\x03\x088f3c1b2a\x8a\x01X\nO\xb2\x01!\x08\x02\x10'
    b'\x05\x18\x02"\n\r\x00\x00\x80>\x15\x00\x00\x80\xbf-\x00\x00\x10@5\x00\x00\xc0?=\x00\x00@?'
    b'\xc0\x02\x16\xca\x02\x10ER-Force AutoRef\x88\x03\x80\xb0\xdc\xee\xc1\xc4\x82\x03\x92\x03'
    b'\x085d2e9f07\x10\x00\x1a\x03a17\x92\x01$c4a1f0de-5a8e-4c57-9a4c-3f2b6f1d7e10\x98\x01\x01'
    b'\xa2\x01\x16Ball placement by blue'
)  # 392 bytes


def test_referee_message() -> None:
    parsed = round_trip(referee_message(), REFEREE)
    assert parsed.stage == ref.Referee.NORMAL_FIRST_HALF
    assert parsed.command == ref.Referee.BALL_PLACEMENT_BLUE
    assert parsed.next_command == ref.Referee.DIRECT_FREE_BLUE
    assert parsed.stage_time_left == 187_000_000
    assert parsed.current_action_time_remaining == -1_250_000
    assert list(parsed.yellow.yellow_card_times) == [45_000_000, 90_000_000]
    assert parsed.yellow.max_allowed_bots == 9 and parsed.blue.score == 2
    assert (parsed.designated_position.x, parsed.designated_position.y) == (-1500.0, 4300.0)
    first = parsed.game_events[0]
    assert first.WhichOneof("event") == "ball_left_field_touch_line"
    assert first.ball_left_field_touch_line.by_team == common.YELLOW
    assert first.ball_left_field_touch_line.location.y == 4.5
    proposal = parsed.game_event_proposals[0]
    assert proposal.game_events[0].bot_crash_unique.violator == 5
    assert parsed.match_type == ref.GROUP_PHASE


def test_referee_defaults_and_required_fields() -> None:
    empty = ref.Referee()
    assert empty.match_type == ref.UNKNOWN_MATCH  # the published [default = UNKNOWN_MATCH]
    assert not empty.HasField("match_type")
    with pytest.raises(EncodeError):  # packet_timestamp, stage, command, ... are required
        empty.SerializeToString()
    partial = ref.Referee(packet_timestamp=1_700_000_123_456_789).SerializePartialToString()
    received = ref.Referee.FromString(partial)  # Python's parser does not check required fields
    assert not received.IsInitialized()


def test_unknown_fields_from_a_newer_sender_are_skipped_and_kept() -> None:
    message = referee_message()
    newer = message.SerializeToString() + b"\xf8\x06\x2a"  # field 111, varint 42
    parsed = ref.Referee.FromString(newer)
    assert parsed.status_message == message.status_message
    assert parsed.SerializeToString() == newer


# --- grSim -------------------------------------------------------------------------------------


def grsim_packet() -> grSim_Packet_pb2.grSim_Packet:
    commands = grSim_Commands_pb2.grSim_Commands(
        timestamp=1700000000.5, isteamyellow=False,
        robot_commands=[
            grSim_Commands_pb2.grSim_Robot_Command(
                id=0, kickspeedx=0.0, kickspeedz=0.0, veltangent=1.25, velnormal=-0.5,
                velangular=2.0, spinner=True, wheelsspeed=False),
            grSim_Commands_pb2.grSim_Robot_Command(
                id=3, kickspeedx=6.5, kickspeedz=0.0, veltangent=0.0, velnormal=0.0,
                velangular=0.0, spinner=False, wheelsspeed=True,
                wheel1=10.5, wheel2=-10.5, wheel3=-12.0, wheel4=12.0),
        ])
    replacement = grSim_Replacement_pb2.grSim_Replacement(
        ball=grSim_Replacement_pb2.grSim_BallReplacement(x=0.0, y=0.0, vx=1.0, vy=-0.5),
        robots=[
            grSim_Replacement_pb2.grSim_RobotReplacement(
                x=-4.5, y=0.0, dir=90.0, id=0, yellowteam=False, turnon=True),
            grSim_Replacement_pb2.grSim_RobotReplacement(
                x=2.0, y=-1.25, dir=180.0, id=7, yellowteam=True, turnon=False),
        ])
    return grSim_Packet_pb2.grSim_Packet(commands=commands, replacement=replacement)


GRSIM_PACKET = (
    b'\na\t\x00\x00 @\xfcT\xd9A\x10\x00\x1a\x1f\x08\x00\x15\x00\x00\x00\x00\x1d\x00\x00\x00\x00'
    b'%\x00\x00\xa0?-\x00\x00\x00\xbf5\x00\x00\x00@8\x01@\x00\x1a3\x08\x03\x15\x00\x00\xd0@\x1d'
    b'\x00\x00\x00\x00%\x00\x00\x00\x00-\x00\x00\x00\x005\x00\x00\x00\x008\x00@\x01M\x00\x00(AU'
    b'\x00\x00(\xc1]\x00\x00@\xc1e\x00\x00@A\x12l\n$\t\x00\x00\x00\x00\x00\x00\x00\x00\x11\x00'
    b'\x00\x00\x00\x00\x00\x00\x00\x19\x00\x00\x00\x00\x00\x00\xf0?!\x00\x00\x00\x00\x00\x00'
    b'\xe0\xbf\x12!\t\x00\x00\x00\x00\x00\x00\x12\xc0\x11\x00\x00\x00\x00\x00\x00\x00\x00\x19'
    b'\x00\x00\x00\x00\x00\x80V@ \x00(\x000\x01\x12!\t\x00\x00\x00\x00\x00\x00\x00@\x11\x00\x00'
    b'\x00\x00\x00\x00\xf4\xbf\x19\x00\x00\x00\x00\x00\x80f@ \x07(\x010\x00'
)  # 209 bytes


def test_grsim_packet_with_commands_and_replacement() -> None:
    parsed = round_trip(grsim_packet(), GRSIM_PACKET)
    first, second = parsed.commands.robot_commands
    assert (first.id, first.veltangent, first.velnormal, first.spinner) == (0, 1.25, -0.5, True)
    assert second.wheelsspeed and [second.wheel1, second.wheel4] == [10.5, 12.0]
    assert not parsed.commands.isteamyellow
    assert (parsed.replacement.ball.vx, parsed.replacement.ball.vy) == (1.0, -0.5)
    assert [(r.id, r.yellowteam, r.dir) for r in parsed.replacement.robots] == [
        (0, False, 90.0), (7, True, 180.0)]
    assert not parsed.replacement.robots[1].turnon


# --- The simulation protocol -------------------------------------------------------------------

ctl = ssl_simulation_robot_control_pb2
fb = ssl_simulation_robot_feedback_pb2
sim = ssl_simulation_control_pb2
cfg = ssl_simulation_config_pb2


def robot_control() -> ssl_simulation_robot_control_pb2.RobotControl:
    return ctl.RobotControl(robot_commands=[
        ctl.RobotCommand(id=0, move_command=ctl.RobotMoveCommand(
            local_velocity=ctl.MoveLocalVelocity(forward=1.5, left=-0.25, angular=3.0)),
            dribbler_speed=12000.0),
        ctl.RobotCommand(id=3, move_command=ctl.RobotMoveCommand(
            global_velocity=ctl.MoveGlobalVelocity(x=-0.75, y=0.5, angular=0.0)),
            kick_speed=5.5, kick_angle=45.0),
        ctl.RobotCommand(id=5, move_command=ctl.RobotMoveCommand(
            wheel_velocity=ctl.MoveWheelVelocity(
                front_right=1.0, back_right=1.0, back_left=-1.0, front_left=-1.0)),
            kick_speed=6.5, kick_angle=0.0),
    ])


ROBOT_CONTROL = (
    b'\n\x1a\x08\x00\x12\x11\x12\x0f\r\x00\x00\xc0?\x15\x00\x00\x80\xbe\x1d\x00\x00@@-\x00\x80;'
    b'F\n\x1f\x08\x03\x12\x11\x1a\x0f\r\x00\x00@\xbf\x15\x00\x00\x00?\x1d\x00\x00\x00\x00\x1d'
    b'\x00\x00\xb0@%\x00\x004B\n$\x08\x05\x12\x16\n\x14\r\x00\x00\x80?\x15\x00\x00\x80?\x1d\x00'
    b'\x00\x80\xbf%\x00\x00\x80\xbf\x1d\x00\x00\xd0@%\x00\x00\x00\x00'
)  # 99 bytes


def test_simulation_robot_control() -> None:
    parsed = round_trip(robot_control(), ROBOT_CONTROL)
    moves = [c.move_command.WhichOneof("command") for c in parsed.robot_commands]
    assert moves == ["local_velocity", "global_velocity", "wheel_velocity"]
    first, second, third = parsed.robot_commands
    assert first.move_command.local_velocity.forward == 1.5
    assert not first.HasField("kick_angle") and first.kick_angle == 0  # published default 0
    assert (second.kick_speed, second.kick_angle) == (5.5, 45.0)
    assert third.HasField("kick_angle")
    assert third.move_command.wheel_velocity.back_left == -1.0


def robot_feedback() -> ssl_simulation_robot_feedback_pb2.RobotControlResponse:
    return fb.RobotControlResponse(
        errors=[ssl_simulation_error_pb2.SimulatorError(
            code="UNSUPPORTED_DRIBBLER_SPEED", message="dribbler speed above 10000 rpm clamped")],
        feedback=[fb.RobotFeedback(id=0, dribbler_ball_contact=True),
                  fb.RobotFeedback(id=3, dribbler_ball_contact=False),
                  fb.RobotFeedback(id=5)])


ROBOT_FEEDBACK = (
    b'\nD\n\x1aUNSUPPORTED_DRIBBLER_SPEED\x12&dribbler speed above 10000 rpm clamped\x12\x04'
    b'\x08\x00\x10\x01\x12\x04\x08\x03\x10\x00\x12\x02\x08\x05'
)  # 86 bytes


def test_simulation_robot_feedback() -> None:
    parsed = round_trip(robot_feedback(), ROBOT_FEEDBACK)
    assert parsed.errors[0].code == "UNSUPPORTED_DRIBBLER_SPEED"
    assert [(f.id, f.dribbler_ball_contact) for f in parsed.feedback] == [
        (0, True), (3, False), (5, False)]
    assert not parsed.feedback[2].HasField("dribbler_ball_contact")
    assert not parsed.feedback[0].HasField("custom")


def simulator_command() -> ssl_simulation_control_pb2.SimulatorCommand:
    control = sim.SimulatorControl(
        teleport_ball=sim.TeleportBall(x=0.0, y=0.0, z=0.0, vx=2.0, vy=0.0, vz=0.0,
                                       teleport_safely=True, roll=True),
        teleport_robot=[
            sim.TeleportRobot(id=common.RobotId(id=1, team=common.BLUE), x=-4.0, y=1.5,
                              orientation=1.5, present=True),
            sim.TeleportRobot(id=common.RobotId(id=7, team=common.YELLOW), present=False),
        ],
        simulation_speed=1.0)
    config = cfg.SimulatorConfig(
        geometry=geo.SSL_GeometryData(field=division_a_field()),
        robot_specs=[cfg.RobotSpecs(
            id=common.RobotId(id=1, team=common.BLUE), radius=0.09, height=0.15, mass=2.5,
            max_linear_kick_speed=6.5, max_chip_kick_speed=5.0, center_to_dribbler=0.075,
            limits=cfg.RobotLimits(acc_speedup_absolute_max=4.0, acc_speedup_angular_max=50.0,
                                   acc_brake_absolute_max=4.0, acc_brake_angular_max=50.0,
                                   vel_absolute_max=3.0, vel_angular_max=20.0),
            wheel_angles=cfg.RobotWheelAngles(front_right=1.0471976, back_right=2.3561945,
                                              back_left=3.9269908, front_left=5.2359877))],
        vision_port=10020)
    return sim.SimulatorCommand(control=control, config=config)


SIMULATOR_COMMAND = (
    b'\nL\n"\r\x00\x00\x00\x00\x15\x00\x00\x00\x00\x1d\x00\x00\x00\x00%\x00\x00\x00@-\x00\x00'
    b'\x00\x005\x00\x00\x00\x008\x01@\x01\x12\x17\n\x04\x08\x01\x10\x02\x15\x00\x00\x80\xc0\x1d'
    b'\x00\x00\xc0?%\x00\x00\xc0?@\x01\x12\x08\n\x04\x08\x07\x10\x01@\x00\x1d\x00\x00\x80?\x12'
    b'\xa6\x02\n\xc4\x01\n\xc1\x01\x08\xe0]\x10\xa8F\x18\x88\x0e \xb4\x01(\xac\x022-\n\x0cTopTo'
    b'uchLine\x12\n\r\x00X\xbb\xc5\x15\x00x\x8cE\x1a\n\r\x00X\xbbE\x15\x00x\x8cE%\x00\x00 A('
    b'\x022,\n\x0bHalfwayLine\x12\n\r\x00\x00\x00\x00\x15\x00x\x8c\xc5\x1a\n\r\x00\x00\x00\x00'
    b'\x15\x00x\x8cE%\x00\x00 A(\x06:0\n\x0cCenterCircle\x12\n\r\x00\x00\x00\x00\x15\x00\x00'
    b'\x00\x00\x1d\x00\x80\xf7C%\x00\x00\x00\x00-\xdb\x0f\xc9@5\x00\x00 A8\x01@\x88\x0eH\x90'
    b'\x1cP\xf4\x03X\n`\xc0>h\x9b\x01u\x00\x00\xacA}\x00\x00\xb4B\x80\x01\xac\x02\x88\x01\xe8'
    b'\x07\x12Z\n\x04\x08\x01\x10\x02\x15\xecQ\xb8=\x1d\x9a\x99\x19>%\x00\x00 @=\x00\x00\xd0@E'
    b'\x00\x00\xa0@M\x9a\x99\x99=R\x1e\r\x00\x00\x80@\x15\x00\x00HB\x1d\x00\x00\x80@%\x00\x00HB'
    b'-\x00\x00@@5\x00\x00\xa0Aj\x14\r\x92\n\x86?\x15\xe4\xcb\x16@\x1d\xd1S{@%6\x8d\xa7@ \xa4N'
)  # 375 bytes


def test_simulator_command() -> None:
    parsed = round_trip(simulator_command(), SIMULATOR_COMMAND)
    ball = parsed.control.teleport_ball
    assert (ball.vx, ball.teleport_safely, ball.roll) == (2.0, True, True)
    assert not ball.HasField("by_force") and not ball.by_force
    moved, removed = parsed.control.teleport_robot
    assert (moved.id.id, moved.id.team, moved.x, moved.orientation) == (1, common.BLUE, -4.0, 1.5)
    assert (removed.id.team, removed.present) == (common.YELLOW, False)
    assert parsed.config.geometry.field.field_length == 12000
    spec = parsed.config.robot_specs[0]
    assert (spec.mass, spec.max_chip_kick_speed, spec.limits.vel_absolute_max) == (2.5, 5.0, 3.0)
    assert parsed.config.vision_port == 10020


def test_simulation_published_defaults() -> None:
    spec = cfg.RobotSpecs()
    assert spec.radius == pytest.approx(0.09) and spec.height == pytest.approx(0.15)
    robot = sim.TeleportRobot()
    assert (robot.v_x, robot.v_y, robot.v_angular, robot.by_force) == (0, 0, 0, False)


def simulator_response() -> ssl_simulation_control_pb2.SimulatorResponse:
    return sim.SimulatorResponse(errors=[
        ssl_simulation_error_pb2.SimulatorError(
            code="UNSUPPORTED_SIMULATION_SPEED", message="simulation_speed 1.5 is not supported"),
        ssl_simulation_error_pb2.SimulatorError(code="INVALID_ROBOT_ID"),
    ])


SIMULATOR_RESPONSE = (
    b'\nE\n\x1cUNSUPPORTED_SIMULATION_SPEED\x12%simulation_speed 1.5 is not supported\n\x12\n'
    b'\x10INVALID_ROBOT_ID'
)  # 91 bytes


def test_simulator_response() -> None:
    parsed = round_trip(simulator_response(), SIMULATOR_RESPONSE)
    assert [e.code for e in parsed.errors] == [
        "UNSUPPORTED_SIMULATION_SPEED", "INVALID_ROBOT_ID"]
    assert not parsed.errors[1].HasField("message")


def sync_request() -> ssl_simulation_synchronous_pb2.SimulationSyncRequest:
    return ssl_simulation_synchronous_pb2.SimulationSyncRequest(
        sim_step=0.015625, robot_control=robot_control(),
        simulator_command=sim.SimulatorCommand(control=sim.SimulatorControl(simulation_speed=1.0)))


SYNC_REQUEST = (
    b'\r\x00\x00\x80<\x12\x07\n\x05\x1d\x00\x00\x80?\x1ac\n\x1a\x08\x00\x12\x11\x12\x0f\r\x00'
    b'\x00\xc0?\x15\x00\x00\x80\xbe\x1d\x00\x00@@-\x00\x80;F\n\x1f\x08\x03\x12\x11\x1a\x0f\r'
    b'\x00\x00@\xbf\x15\x00\x00\x00?\x1d\x00\x00\x00\x00\x1d\x00\x00\xb0@%\x00\x004B\n$\x08\x05'
    b'\x12\x16\n\x14\r\x00\x00\x80?\x15\x00\x00\x80?\x1d\x00\x00\x80\xbf%\x00\x00\x80\xbf\x1d'
    b'\x00\x00\xd0@%\x00\x00\x00\x00'
)  # 115 bytes


def test_synchronous_simulation_request() -> None:
    parsed = round_trip(sync_request(), SYNC_REQUEST)
    assert parsed.sim_step == 0.015625
    assert len(parsed.robot_control.robot_commands) == 3


# --- Names: the published definitions have no package ------------------------------------------


@pytest.mark.parametrize(("kind", "full_name"), [
    (wrap.SSL_WrapperPacket, "SSL_WrapperPacket"),
    (det.SSL_DetectionFrame, "SSL_DetectionFrame"),
    (geo.SSL_GeometryData, "SSL_GeometryData"),
    (ref.Referee, "Referee"),
    (ref.Referee.TeamInfo, "Referee.TeamInfo"),
    (GameEvent, "GameEvent"),
    (grSim_Packet_pb2.grSim_Packet, "grSim_Packet"),
    (ctl.RobotControl, "RobotControl"),
    (fb.RobotControlResponse, "RobotControlResponse"),
    (sim.SimulatorCommand, "SimulatorCommand"),
    (sim.SimulatorResponse, "SimulatorResponse"),
])
def test_message_full_names_are_the_published_ones(kind: Any, full_name: str) -> None:
    assert kind.DESCRIPTOR.full_name == full_name


def test_a_truncated_packet_is_rejected() -> None:
    wire = vision_packet().SerializeToString()
    with pytest.raises(DecodeError):
        wrap.SSL_WrapperPacket.FromString(wire[:-3])
