"""The Small Size League's world (sim/soccersim/leagues.py, specs/world.md): the ball's two
decelerations, the kicker, the chip kick and the dribbler, against their specification."""

from __future__ import annotations

import math

import pytest

from soccersim import BLUE, TEAMS, OmniCommand, Simulation, forward, league
from soccersim.config import OmniRobotConfig, VisionConfig
from soccersim.world import OmniRobot, World

SSL = league("ssl-b")
BALL = SSL.ball
ROBOT = SSL.robot
assert isinstance(ROBOT, OmniRobotConfig)
FRONT = 0.075 + 0.0215  # robot centre to the centre of a ball touching its front


def empty_field() -> World:
    """The ssl-b world with every robot in a row along the far touch line, out of the way."""
    world = World(SSL)
    for i, key in enumerate(sorted(world.robots)):
        world.place_robot(*key, -4.0 + 0.4 * i, 2.8, 0.0)
    return world


def kicker(world: World, x: float = 0.0, y: float = 0.0, theta: float = 0.0) -> OmniRobot:
    """Blue 1, placed with the ball just touching its front."""
    world.place_robot(BLUE, 1, x, y, theta)
    world.place_ball(x + (FRONT + 0.002) * math.cos(theta), y + (FRONT + 0.002) * math.sin(theta))
    robot = world.robots[(BLUE, 1)]
    assert isinstance(robot, OmniRobot)
    return robot


def speeds(world: World, seconds: float) -> list[tuple[float, float]]:
    """(time, ball speed) after every physics step for ``seconds``."""
    out = []
    for _ in range(round(seconds / SSL.physics.step)):
        world.step()
        out.append((world.time, world.ball.velocity.length))
    return out


def test_the_league_is_division_b() -> None:
    f = SSL.field
    assert (f.length, f.width, f.goal_width, f.goal_depth) == (9.0, 6.0, 1.0, 0.18)
    assert (f.penalty_depth, f.penalty_width, f.run_off) == (1.0, 2.0, 0.3)
    assert SSL.match.players == 6 and SSL.vision.fps == 60.0 and not SSL.vision.velocities
    assert (ROBOT.radius, ROBOT.height, ROBOT.max_kick_speed) == (0.09, 0.15, 6.5)
    assert {r.team for r in empty_field().robots.values()} == set(TEAMS)


@pytest.mark.parametrize("armed, expected", [(2.0, 2.0), (4.5, 4.5), (6.5, 6.5), (9.0, 6.5)])
def test_the_kicker_kicks_at_the_armed_speed_up_to_the_rules_limit(
        armed: float, expected: float) -> None:
    world = empty_field()
    robot = kicker(world)
    robot.command(0.0, 0.0, 0.0, kick_speed=armed)
    world.step()
    assert world.ball.velocity.length == pytest.approx(expected, abs=0.05)
    assert world.ball.velocity.angle == pytest.approx(0.0, abs=0.01)
    assert world.last_touch == (BLUE, 1) and world.kicks == 1
    assert robot.kick_speed == 0.0  # a kick disarms the kicker


def test_the_kicker_fires_only_at_a_ball_touching_the_front_and_after_recharging() -> None:
    world = empty_field()
    robot = kicker(world)
    world.place_ball(0.4, 0.0)  # not at the front: armed, it waits
    robot.command(0.0, 0.0, 0.0, kick_speed=3.0)
    speeds(world, 0.2)
    assert world.ball.velocity.length == 0.0 and robot.kick_speed == 3.0
    world.place_ball(FRONT + 0.002, 0.0)
    world.step()
    assert world.ball.velocity.length == pytest.approx(3.0, abs=0.05)
    world.place_ball(FRONT + 0.002, 0.0)  # back at the front at once: still recharging
    robot.command(0.0, 0.0, 0.0, kick_speed=3.0)
    world.step()
    assert world.ball.velocity.length == 0.0
    speeds(world, ROBOT.kick_recharge)
    assert world.ball.velocity.length == pytest.approx(3.0, abs=0.05)


def test_a_kicked_ball_slides_then_rolls() -> None:
    world = empty_field()
    kicker(world, x=-4.0).command(0.0, 0.0, 0.0, kick_speed=3.0)
    trace = speeds(world, 3.0)  # it stays clear of the boundary: 3.2 m in 3 s
    switch = 3.0 * BALL.roll_fraction

    def deceleration(fast: float, slow: float) -> float:
        (t0, v0), (t1, v1) = (next(p for p in trace if p[1] <= v) for v in (fast, slow))
        return (v0 - v1) / (t1 - t0)

    assert deceleration(2.9, switch + 0.05) == pytest.approx(BALL.slide_deceleration, rel=0.03)
    assert deceleration(switch - 0.05, switch - 0.4) == pytest.approx(
        BALL.rolling_deceleration, rel=0.05)


def test_a_chip_flies_over_a_robot_and_a_flat_kick_does_not() -> None:
    for chip, passes in ((True, True), (False, False)):
        world = empty_field()
        world.place_robot(BLUE, 2, -1.2, 0.0, math.pi)  # standing 1.8 m ahead of the kicker
        kicker(world, x=-3.0).command(0.0, 0.0, 0.0, kick_speed=5.0, chip=chip)
        speeds(world, 1.5)
        assert (world.ball.position.x > -1.0) == passes, f"chip={chip}"


def test_the_dribbler_holds_the_ball_through_a_quarter_turn() -> None:
    for dribble in (True, False):
        world = empty_field()
        robot = kicker(world)
        robot.command(0.0, 0.0, 0.0, dribble=dribble)
        world.step()
        assert (world.holder is robot) == dribble
        robot.command(0.0, 0.0, 2.0, dribble=dribble)  # a quarter turn at 2 rad/s
        while robot.body.angle < math.pi / 2:
            world.step()
        robot.command(0.0, 0.0, 0.0, dribble=dribble)
        speeds(world, 0.3)
        front = robot.body.local_to_world((FRONT, 0.0))
        held = (world.ball.position - front).length < 0.02
        assert held == dribble, f"dribble={dribble}: the ball is {world.ball.position}"


def test_an_omni_robot_drives_sideways_through_the_radio_and_refuses_wheel_actions() -> None:
    camera = VisionConfig(fps=60.0, position_noise=0.0, angle_noise=0.0, velocity_noise=0.0,
                          miss_probability=0.0, drop_probability=0.0, delay_frames=0,
                          velocities=False)
    sim = Simulation(SSL.with_(vision=camera), seed=1)
    sim.world.place_robot(BLUE, 2, 0.0, -1.5, 0.0)
    for _ in range(60):  # one second of commands at the radio's 60 Hz: 1 m/s to its left
        sim.send(BLUE, 2, OmniCommand(vy=1.0))
        frame = sim.step_frame()
    pose = next(r.pose for r in frame.state.robots if (r.team, r.number) == (BLUE, 2))
    assert pose.y == pytest.approx(-1.5 + 1.0 - 1.0 / (2 * ROBOT.max_acceleration), abs=0.05)
    assert abs(pose.x) < 0.01 and abs(pose.theta) < 0.01
    seen = frame.packet.robot(BLUE, 2) if frame.packet else None
    assert seen is not None and (seen.vx, seen.vy, seen.omega) == (0.0, 0.0, 0.0)  # no velocities
    with pytest.raises(ValueError, match="takes an OmniCommand"):
        sim.send(BLUE, 2, forward(0.3))
