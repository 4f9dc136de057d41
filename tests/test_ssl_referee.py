"""The Small Size League's referee (sim/soccersim/referee.py's SslReferee): game states, the
restart a ball over a line gives and to whom, halts, and fouls."""

from __future__ import annotations

import math

import pytest

from soccersim import BLUE, YELLOW, OmniCommand, Simulation, league
from soccersim.config import VisionConfig
from soccersim.referee import GameState, SslReferee

CAMERA = VisionConfig(fps=60.0, position_noise=0.0, angle_noise=0.0, velocity_noise=0.0,
                      miss_probability=0.0, drop_probability=0.0, delay_frames=0,
                      velocities=False)
SSL = league("ssl-b").with_(vision=CAMERA)


def simulation() -> tuple[Simulation, SslReferee]:
    sim = Simulation(SSL, seed=2)
    assert isinstance(sim.referee, SslReferee)
    return sim, sim.referee


def frames_until(sim: Simulation, seconds: float, kind: str) -> GameState | None:
    """Step until the referee is in a state of ``kind`` (returned), None after ``seconds``."""
    for _ in range(round(seconds * 60)):
        frame = sim.step_frame()
        if frame.game_state is not None and frame.game_state.kind == kind:
            return frame.game_state
    return None


def test_a_match_starts_with_a_stop_then_the_kick_off_then_play() -> None:
    sim, referee = simulation()
    assert referee.state.kind == "stop"
    kickoff = frames_until(sim, 2.5, "kickoff")
    assert kickoff is not None and kickoff.team == BLUE
    assert frames_until(sim, 1.0, "running") is None  # nobody kicks: it waits ...
    assert frames_until(sim, SSL.match.kick_seconds, "running") is not None  # ... then plays on


@pytest.mark.parametrize("ball, velocity, touch, restart, team, spot", [
    ((1.0, 2.95), (0.0, 1.0), (BLUE, 2), "kick_in", YELLOW, (1.0, 2.8)),
    ((-2.0, -2.95), (0.0, -1.0), None, "kick_in", BLUE, (-2.0, -2.8)),
    ((4.45, 2.0), (1.0, 0.0), (BLUE, 1), "goal_kick", YELLOW, (3.3, 1.0)),
    ((4.45, -2.0), (1.0, 0.0), (YELLOW, 3), "corner", BLUE, (4.3, -2.8)),
    ((-4.45, 0.8), (-1.0, 0.0), (BLUE, 0), "corner", YELLOW, (-4.3, 2.8)),
    ((-4.45, -0.8), (-1.0, 0.0), (YELLOW, 4), "goal_kick", BLUE, (-3.3, -1.0)),
])
def test_a_ball_over_a_line_gives_the_right_restart_to_the_right_team(
        ball: tuple[float, float], velocity: tuple[float, float],
        touch: tuple[str, int] | None, restart: str, team: str,
        spot: tuple[float, float]) -> None:
    sim, referee = simulation()
    frames_until(sim, 2.5, "kickoff")
    sim.world.place_ball(*ball, *velocity)
    sim.world.last_touch = touch
    out = None
    for _ in range(30):
        out = next((e for e in sim.step_frame().events if e.kind == "out"), None)
        if out is not None:
            break
    assert out is not None and out.team == team and out.detail.startswith(restart)
    assert referee.state.kind == "stop"
    position = sim.world.ball.position
    assert (position.x, position.y) == pytest.approx(spot)
    free_kick = frames_until(sim, SSL.match.stop_seconds + 0.1, "free_kick")
    assert free_kick == GameState("free_kick", team, restart, free_kick.since if free_kick
                                  else 0.0)
    assert score_unchanged(sim)


def score_unchanged(sim: Simulation) -> bool:
    return sim.score == {BLUE: 0, YELLOW: 0}


def test_a_free_kick_taken_restarts_play() -> None:
    sim, _ = simulation()
    frames_until(sim, 2.5, "kickoff")
    sim.world.place_ball(1.0, 2.95, 0.0, 1.0)
    sim.world.last_touch = (YELLOW, 2)
    state = frames_until(sim, 3.0, "free_kick")
    assert state is not None and state.team == BLUE
    sim.world.place_robot(BLUE, 3, 1.0, 2.8 - 0.0965 - 0.003, math.pi / 2)  # at the ball
    sim.send(BLUE, 3, OmniCommand(kick_speed=2.0, omega=0.0))
    assert frames_until(sim, 0.5, "running") is not None


def test_a_halt_stops_every_robot_and_play_resumes() -> None:
    sim, referee = simulation()
    frames_until(sim, 2.5, "kickoff")
    for _ in range(30):
        sim.send(BLUE, 2, OmniCommand(vx=1.0))
        sim.step_frame()
    referee.halt(sim.time, 1.0)
    for _ in range(40):
        sim.send(BLUE, 2, OmniCommand(vx=1.0))
        sim.step_frame()
    assert sim.world.robots[(BLUE, 2)].body.velocity.length < 0.05  # braked, commands or not
    for _ in range(40):
        sim.send(BLUE, 2, OmniCommand(vx=1.0))
        sim.step_frame()
    assert sim.world.robots[(BLUE, 2)].body.velocity.length > 0.9


def test_fouls_in_stop_are_counted_once_per_robot() -> None:
    sim, referee = simulation()  # the opening stop, before blue's kick-off
    sim.world.place_robot(BLUE, 2, -1.5, 1.0, 0.0)  # drives fast along a free lane
    sim.world.place_robot(YELLOW, 1, 0.3, 0.0, math.pi)  # stands beside the ball
    for _ in range(round(SSL.match.stop_seconds * 60) + 2):
        sim.send(BLUE, 2, OmniCommand(vx=2.5))
        sim.step_frame()
    assert referee.fouls[BLUE] == {"stop_speed": 1, "stop_distance": 0, "defence_area": 0}
    # once, as the stop ended, and not again in blue's kick-off that followed
    assert referee.fouls[YELLOW] == {"stop_speed": 0, "stop_distance": 1, "defence_area": 0}
