"""The simulated world: kinematics, goals and restarts, the command link, the camera, the clock,
and determinism (seeded)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest
from pymunk import Vec2d

from soccersim import BLUE, YELLOW, Simulation, arc, backward, forward, rotate_ccw, rotate_cw
from soccersim.actions import STOP, BasicAction, wheel_speeds
from soccersim.config import (
    CommandConfig,
    MatchConfig,
    RobotConfig,
    VisionConfig,
    WorldConfig,
    perfect_vision,
)

CLEAN = WorldConfig().with_(vision=perfect_vision(), command=CommandConfig(latency=0.0))
ALONE = CLEAN.with_(match=MatchConfig(players=1))  # one robot a side: a free field


def kinematic_pose(actions: list[tuple[BasicAction, float]], start: tuple[float, float, float],
                   robot: RobotConfig, dt: float = 1 / 2400) -> tuple[float, float, float]:
    """Where the differential-drive model says the robot ends: wheel speeds move toward each
    action's speeds within the acceleration limit; the pose integrates the unicycle model."""
    x, y, th = start
    left = right = 0.0
    for action, seconds in actions:
        tl, tr = wheel_speeds(action, robot)
        for _ in range(round(seconds / dt)):
            step = robot.max_wheel_acceleration * dt
            left += max(-step, min(step, tl - left))
            right += max(-step, min(step, tr - right))
            v, w = (left + right) / 2, (right - left) / robot.wheel_base
            x += v * math.cos(th) * dt
            y += v * math.sin(th) * dt
            th += w * dt
    return x, y, th


KINEMATICS = [
    ("forward", [(forward(0.4), 1.5)]),
    ("backward", [(backward(0.3), 1.0)]),
    ("rotate counter-clockwise", [(rotate_ccw(0.2), 1.0)]),
    ("rotate clockwise", [(rotate_cw(0.15), 0.8)]),
    ("arc left", [(arc(0.3, 0.4), 2.0)]),
    ("arc right, backward", [(arc(-0.2, -0.5), 1.5)]),
    ("forward then stop", [(forward(0.5), 1.0), (STOP, 1.0)]),
    ("turn, then drive", [(rotate_ccw(0.2), 0.5), (forward(0.3), 1.0)]),
]


@pytest.mark.parametrize(("name", "actions"), KINEMATICS, ids=[k[0] for k in KINEMATICS])
def test_basic_actions_end_where_kinematics_says(name, actions) -> None:
    """Within 1.5 cm and 0.03 rad of the differential-drive model (no latency, perfect
    vision; the physics adds the grip limit and the step)."""
    sim = Simulation(ALONE, seed=0)
    sim.world.place_robot(BLUE, 0, -0.6, 0.0, 0.0)
    for action, seconds in actions:
        for _ in range(round(seconds * CLEAN.vision.fps)):
            sim.send(BLUE, 0, action)
            sim.step_frame()
    got = sim.world.robots[(BLUE, 0)].state().pose
    x, y, th = kinematic_pose(actions, (-0.6, 0.0, 0.0), CLEAN.robot)
    assert math.hypot(got.x - x, got.y - y) < 0.015, (got, (x, y, th))
    assert abs(math.remainder(got.theta - th, 2 * math.pi)) < 0.03, (got.theta, th)


def test_wheel_speeds_are_bounded_keeping_the_curve() -> None:
    robot = RobotConfig()
    left, right = wheel_speeds(arc(2.0, 0.3), robot)
    assert max(abs(left), abs(right)) == pytest.approx(robot.max_wheel_speed)
    assert (right - left) / robot.wheel_base / ((left + right) / 2) == pytest.approx(1 / 0.3)


PUSHES = [
    # (what the pushed robot does, where the pusher is after 1.5 s, where the pushed one is)
    ("holds still: the pusher stalls against it", STOP, (-0.46, -0.42), (-0.25, -0.21)),
    ("pushes back: neither moves", forward(0.6), (-0.56, -0.55), (-0.35, -0.34)),
    ("drives away: the pusher follows", backward(0.6), (0.1, 0.3), (0.3, 0.6)),
]


@pytest.mark.parametrize(("name", "pushed", "pusher_x", "pushed_x"), PUSHES,
                         ids=[p[0] for p in PUSHES])
def test_a_robot_at_full_drive_pushes_another_as_motors_do(name, pushed, pusher_x,
                                                           pushed_x) -> None:
    """The motors' force falls with their speed: a robot driving at full speed into one that
    holds its ground (all of its grip) stops instead of carrying it along."""
    sim = Simulation(ALONE, seed=0)
    sim.world.place_robot(BLUE, 0, -0.6, 0.0, 0.0)
    sim.world.place_robot(YELLOW, 0, -0.3, 0.0, math.pi)  # facing the pusher, 15 cm apart
    for _ in range(round(1.5 * CLEAN.vision.fps)):
        sim.send(BLUE, 0, forward(0.6))
        sim.send(YELLOW, 0, pushed)
        sim.step_frame()
    blue, yellow = (sim.world.robots[(team, 0)].state().pose for team in (BLUE, YELLOW))
    assert pusher_x[0] < blue.x < pusher_x[1], blue
    assert pushed_x[0] < yellow.x < pushed_x[1], yellow


@dataclass
class _Contact:
    """What the world's collision callbacks read of a pymunk arbiter: the two shapes, and the
    impulse the contact carried this step."""

    shapes: tuple[object, ...]
    total_impulse: Vec2d


#: the physics steps of a table case: each robot in contact, whether its contact begins in
#: that step, and how much its contact changes the ball's velocity (m/s)
Steps = list[list[tuple[str, bool, float]]]

LAST_TOUCHES: list[tuple[str, Steps, str, int]] = [
    # (name, the steps, the last touch after them, the touches counted)
    ("a push", [[("b1", True, 0.3)]], "b1", 1),
    ("a steady push is one touch", [[("b1", True, 0.3)], [("b1", False, 0.003)],
                                    [("b1", False, 0.003)]], "b1", 1),
    ("a contact that moves nothing is none", [[("b1", True, 0.3)], [("y0", True, 0.0)],
                                              [("y0", False, 0.0005)]], "b1", 1),
    # a still keeper the ball rests against; an attacker flicks the ball past it: the
    # keeper's contact ends last, but it never moved the ball
    ("flicked past a still keeper", [[("y0", True, 0.0)], [("y0", False, 0.0)],
                                     [("y0", False, 0.0), ("b1", True, 0.33)],
                                     [("y0", False, 0.0)]], "b1", 1),
    ("a deflection", [[("b1", True, 0.3)], [("b1", False, 0.0), ("y0", True, 0.16)]],
     "y0", 2),
    # the keeper's contact began later, but the presser pushed the ball on past it
    ("pushed on past", [[("b1", True, 0.3)], [("b1", False, 0.2), ("y0", True, 0.2)],
                        [("b1", False, 0.01), ("y0", False, 0.0)]], "b1", 2),
    ("a squeeze: the later contact", [[("b1", True, 0.3)],
                                      [("b1", False, 0.5), ("y0", True, 0.5)]], "y0", 2),
    ("touching again is a new touch", [[("b1", True, 0.3)], [], [("b1", True, 0.2)]],
     "b1", 2),
]


@pytest.mark.parametrize(("name", "steps", "last", "touches"), LAST_TOUCHES,
                         ids=[c[0] for c in LAST_TOUCHES])
def test_the_last_touch_is_the_robot_that_last_moved_the_ball(
        name: str, steps: Steps, last: str, touches: int) -> None:
    """A robot touches the ball in a step when its contact carries an impulse; of several, the
    one whose contact began last (the collision callbacks, fed their arbiters, step by step)."""
    world = Simulation(CLEAN, seed=0).world
    mass = CLEAN.ball.mass
    for contacts in steps:
        for robot, begins, speed in contacts:
            shape = world.robots[(BLUE if robot[0] == "b" else YELLOW, int(robot[1]))].shapes[0]
            contact = _Contact((world.ball_shape, shape), Vec2d(speed * mass, 0.0))
            if begins:
                world._contact_began(contact, world.space, None)
            world._contact_solved(contact, world.space, None)
        world._touched()
    team = BLUE if last[0] == "b" else YELLOW
    assert world.last_touch == (team, int(last[1]))
    assert world.touches == touches


def test_ball_rolls_and_slows_down() -> None:
    sim = Simulation(CLEAN, seed=0)
    sim.world.place_ball(0.0, 0.5, 1.0, 0.0)
    for _ in range(30):
        sim.step_frame()
    ball = sim.world.ball_state()
    decel = CLEAN.ball.rolling_deceleration
    assert ball.vx == pytest.approx(1.0 - decel, abs=0.01)
    assert ball.x == pytest.approx(1.0 - decel / 2, abs=0.01)


def test_ball_bounces_off_a_wall() -> None:
    sim = Simulation(CLEAN, seed=0)
    sim.world.place_ball(0.0, 0.5, 0.0, 1.0)  # toward the side wall at y = 0.7625
    for _ in range(20):
        sim.step_frame()
    assert sim.world.ball_state().vy < 0


def test_a_shot_scores_and_the_referee_restarts() -> None:
    sim = Simulation(CLEAN, seed=0)
    sim.world.place_robot(YELLOW, 0, 1.2, 0.6, 0.0)  # the keeper steps aside
    sim.world.place_ball(0.9, 0.0)
    sim.world.place_robot(BLUE, 3, 0.75, 0.0, 0.0)
    events = []
    for _ in range(150):
        sim.send(BLUE, 3, forward(0.6))
        events += sim.step_frame().events
        if any(e.kind == "goal" for e in events):
            break
    kinds = [(e.kind, e.team) for e in events]
    assert kinds[:2] == [("goal", BLUE), ("kickoff", YELLOW)]
    assert sim.referee.score == {BLUE: 1, YELLOW: 0}
    ball = sim.world.ball_state()
    assert (ball.x, ball.y, ball.vx) == (0.0, 0.0, 0.0)
    kicker = sim.world.robots[(YELLOW, 1)].state().pose
    assert kicker.x == pytest.approx(0.15) and kicker.theta == pytest.approx(math.pi)


def test_halves_and_the_end_of_the_match() -> None:
    config = CLEAN.with_(match=MatchConfig(half_seconds=2.0))
    sim = Simulation(config, seed=0)
    events = []
    while not sim.finished:
        events += sim.step_frame().events
    kinds = [e.kind for e in events]
    assert kinds == ["half_time", "kickoff", "full_time"]
    assert [round(e.time, 2) for e in events] == [2.0, 2.0, 4.0]
    assert events[1].team == YELLOW  # the team that did not kick off first


def test_a_stuck_ball_is_restarted() -> None:
    config = CLEAN.with_(match=MatchConfig(stuck_seconds=3.0))
    sim = Simulation(config, seed=0)
    sim.world.place_ball(0.3, 0.3)
    events = []
    for _ in range(100):
        events += sim.step_frame().events
    assert [e.kind for e in events] == ["stuck"]
    assert events[0].time == pytest.approx(3.0, abs=0.01)
    assert (sim.world.ball_state().x, sim.world.ball_state().y) == (0.0, 0.0)


# --------------------------------------------------------------------------- the command link


def _drive(sim: Simulation, seconds: float, every_frame: int = 1, per_frame: int = 1) -> None:
    """Commands for blue 2 (a defender, far from the ball); it turns in place, going nowhere."""
    for frame in range(round(seconds * sim.config.vision.fps)):
        if frame % every_frame == 0:
            for _ in range(per_frame):
                sim.send(BLUE, 2, rotate_ccw(0.1))
        sim.step_frame()


def test_command_rate_limit_drops_and_counts_the_excess() -> None:
    sim = Simulation(CLEAN.with_(command=CommandConfig(max_rate=10.0, latency=0.0)), seed=0)
    _drive(sim, 2.0, per_frame=2)  # 60 commands a second offered
    c = sim.commands.links[(BLUE, 2)].counters
    assert c.sent == 120
    assert c.transmitted == 20  # ten a second
    assert c.dropped == c.sent - c.transmitted - c.cancelled - (
        1 if sim.commands.links[(BLUE, 2)].waiting else 0)
    assert c.delivered == c.transmitted


def test_command_latency_delays_the_robot() -> None:
    sim = Simulation(CLEAN.with_(command=CommandConfig(latency=0.2)), seed=0)
    sim.send(BLUE, 1, forward(0.3))
    for _ in range(5):  # 0.167 s: not arrived yet
        sim.step_frame()
    assert sim.world.robots[(BLUE, 1)].target == (0.0, 0.0)
    for _ in range(2):
        sim.step_frame()
    assert sim.world.robots[(BLUE, 1)].target == (0.3, 0.3)


@pytest.mark.parametrize("loss", [0.0, 0.2, 0.5])
def test_command_loss_has_the_configured_rate(loss: float) -> None:
    sim = Simulation(CLEAN.with_(command=CommandConfig(loss=loss, watchdog=10.0)), seed=3)
    _drive(sim, 60.0, every_frame=3)  # ten a second: all transmitted
    c = sim.commands.links[(BLUE, 2)].counters
    assert c.transmitted == 600
    # binomial: within four standard deviations
    assert abs(c.lost - loss * 600) <= 4 * math.sqrt(600 * loss * (1 - loss)) + 1e-9
    assert c.delivered == c.transmitted - c.lost - c.cancelled


def test_watchdog_stops_a_robot_that_hears_nothing() -> None:
    sim = Simulation(CLEAN.with_(command=CommandConfig(watchdog=0.5)), seed=0)
    sim.send(BLUE, 1, forward(0.3))
    for _ in range(14):  # 0.47 s
        sim.step_frame()
    robot = sim.world.robots[(BLUE, 1)]
    assert robot.target == (0.3, 0.3)
    for _ in range(3):  # past 0.5 s
        sim.step_frame()
    assert robot.target == (0.0, 0.0)
    assert sim.commands.links[(BLUE, 1)].counters.watchdog_stops == 1


def test_watchdog_quiet_while_commands_flow() -> None:
    sim = Simulation(CLEAN.with_(command=CommandConfig(watchdog=0.5)), seed=0)
    _drive(sim, 3.0, every_frame=6)  # every 0.2 s
    assert sim.commands.links[(BLUE, 2)].counters.watchdog_stops == 0


# --------------------------------------------------------------------------- the camera


def test_vision_noise_has_the_configured_statistics() -> None:
    vision = VisionConfig(position_noise=0.01, angle_noise=0.05, velocity_noise=0.03,
                          miss_probability=0.1, drop_probability=0.05, delay_frames=0)
    sim = Simulation(CLEAN.with_(vision=vision), seed=7)
    dx, dth, frames, dropped, seen = [], [], 3000, 0, 0
    truth = sim.world.robots[(BLUE, 2)].state().pose  # a defender: it stands still
    for _ in range(frames):
        packet = sim.step_frame().packet
        if packet is None:
            dropped += 1
            continue
        r = packet.robot(BLUE, 2)
        if r is not None:
            seen += 1
            dx.append(r.x - truth.x)
            dth.append(math.remainder(r.theta - truth.theta, 2 * math.pi))
    assert np.std(dx) == pytest.approx(0.01, rel=0.1)
    assert abs(np.mean(dx)) < 0.001
    assert np.std(dth) == pytest.approx(0.05, rel=0.1)
    assert dropped / frames == pytest.approx(0.05, abs=0.015)
    assert seen / (frames - dropped) == pytest.approx(0.9, abs=0.02)


def test_vision_delay_and_frame_numbers() -> None:
    sim = Simulation(CLEAN.with_(vision=VisionConfig(
        position_noise=0, angle_noise=0, velocity_noise=0, miss_probability=0,
        drop_probability=0, delay_frames=2)), seed=0)
    frames = [sim.step_frame() for _ in range(6)]
    assert [f.packet is None for f in frames] == [True, True, False, False, False, False]
    assert [f.packet.frame for f in frames[2:] if f.packet] == [0, 1, 2, 3]
    assert frames[2].packet is not None
    assert frames[2].packet.timestamp == pytest.approx(CLEAN.frame_time)


def test_packet_has_every_object_when_the_camera_is_perfect() -> None:
    sim = Simulation(CLEAN, seed=0)
    packet = sim.step_frame().packet
    assert packet is not None and packet.ball is not None
    assert sorted((r.team, r.number) for r in packet.robots) == sorted(sim.world.robots)


# --------------------------------------------------------------------------- determinism


def _scripted_run(seed: int, frames: int) -> list[tuple]:
    sim = Simulation(WorldConfig().with_(command=CommandConfig(loss=0.1)), seed=seed)
    rng = np.random.default_rng(99)  # the script itself is fixed
    moves = [forward(0.5), arc(0.4, 0.3), rotate_cw(0.3), backward(0.2), STOP]
    trace = []
    for _ in range(frames):
        for key in sim.world.robots:
            if rng.random() < 0.3:
                sim.send(*key, moves[int(rng.integers(len(moves)))])
        frame = sim.step_frame()
        state = sim.world.state()
        trace.append((frame.index, state.ball, state.robots,
                       None if frame.packet is None else frame.packet.to_json(),
                       frame.events))
    return trace


def test_same_seed_same_match_frame_for_frame() -> None:
    first, second = _scripted_run(11, 600), _scripted_run(11, 600)
    for a, b in zip(first, second, strict=True):
        assert a == b, f"runs diverge at frame {a[0]} (physics step {(a[0] + 1) * 4})"


def test_different_seeds_differ() -> None:
    assert _scripted_run(1, 60) != _scripted_run(2, 60)
