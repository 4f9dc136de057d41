"""The sensorial sub-layer's tracker (python/bdi/executive/tracker.py): velocities from positions
alone, outliers rejected, objects that really moved picked up again. Seeded camera noise."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bdi.executive.sensorial import LEAGUE_SENSORIAL, SensorialConfig
from bdi.executive.tracker import ObjectTracker, TrackerConfig
from bdi.match import Match, MatchOptions
from soccersim import BLUE

FPS = 30.0
NOISE = 0.003


def camera(seed: int) -> np.random.Generator:
    return np.random.default_rng(seed)


@pytest.mark.parametrize("vx, vy, ball", [
    (0.0, 0.0, True), (0.5, 0.0, True), (-0.3, 0.4, True), (1.0, -1.0, True),
    (0.6, 0.0, False), (0.0, -0.45, False),
])
def test_constant_velocity_is_estimated_from_positions(vx: float, vy: float, ball: bool) -> None:
    rng, tracker = camera(1), ObjectTracker()
    for frame in range(60):
        t = frame / FPS
        x, y = -0.5 + vx * t, 0.1 + vy * t
        track = tracker.observe("o", t, x + rng.normal(0, NOISE), y + rng.normal(0, NOISE),
                                ball=ball)
    assert math.hypot(track.vx - vx, track.vy - vy) < 0.05
    assert math.hypot(track.x - x, track.y - y) < 0.006
    assert tracker.outliers == 0


def test_a_ball_that_is_hit_is_followed_within_a_few_frames() -> None:
    rng, tracker = camera(2), ObjectTracker()
    x = 0.0
    for frame in range(90):
        t = frame / FPS
        v = 0.0 if frame < 30 else 1.0  # pushed at frame 30, then rolls at 1 m/s
        if frame >= 30:
            x += v / FPS
        track = tracker.observe("ball", t, x + rng.normal(0, NOISE), rng.normal(0, NOISE),
                                ball=True)
        if frame == 45:
            assert abs(track.vx - 1.0) < 0.15, "half a second after the hit"
    assert abs(track.vx - 1.0) < 0.05


SSL = LEAGUE_SENSORIAL["ssl-b"].tracker


@pytest.mark.parametrize("speed, angle", [(6.5, 0.0), (4.0, 2.0), (2.0, -1.0)])
def test_a_kicked_ball_is_followed_within_a_few_frames(speed: float, angle: float) -> None:
    """SSL-Vision at 60 fps (2 mm of noise): a ball kicked from rest jumps out of the
    filter's gate; the track starts again where the ball is, moving as its last two
    detections say, and follows it as it slides (3 m/s^2 in ssl-b) and rolls."""
    rng, tracker = camera(5), ObjectTracker(SSL)
    x = y = 0.0
    v = 0.0
    for frame in range(60):
        t = frame / 60.0
        if frame == 20:
            v = speed
        elif frame > 20:
            v = max(0.0, v - (3.0 if v > 0.64 * speed else 0.26) / 60.0)
        x += v * math.cos(angle) / 60.0
        y += v * math.sin(angle) / 60.0
        track = tracker.observe("ball", t, x + rng.normal(0, 0.002), y + rng.normal(0, 0.002),
                                ball=True)
        if frame >= 25:  # within five frames of the kick (83 ms), and from then on
            assert math.hypot(track.vx - v * math.cos(angle),
                              track.vy - v * math.sin(angle)) < 0.35, (frame, track, v)
    assert tracker.resets == 1


@pytest.mark.parametrize("offset", [0.3, 1.0])
def test_a_single_wild_detection_is_rejected(offset: float) -> None:
    rng, tracker = camera(3), ObjectTracker()
    for frame in range(40):
        t = frame / FPS
        x = 0.2 * t
        seen = x + (offset if frame == 25 else 0.0)  # one frame sees something else
        track = tracker.observe("o", t, seen + rng.normal(0, NOISE), rng.normal(0, NOISE))
        assert abs(track.x - x) < 0.02
    assert tracker.outliers == 1 and tracker.resets == 0
    assert abs(track.vx - 0.2) < 0.05


def test_an_object_that_was_moved_is_picked_up_where_it_is() -> None:
    tracker = ObjectTracker(TrackerConfig(reset_after=3))
    for frame in range(20):
        tracker.observe("o", frame / FPS, 0.5, 0.5)
    for frame in range(20, 30):  # the referee put it at the centre
        track = tracker.observe("o", frame / FPS, 0.0, 0.0)
    assert tracker.resets == 1 and tracker.outliers == 3
    assert math.hypot(track.x, track.y) < 0.005 and math.hypot(track.vx, track.vy) < 0.05


def test_missed_detections_are_predicted_on() -> None:
    tracker = ObjectTracker()
    for frame in range(30):
        tracker.observe("ball", frame / FPS, 0.8 * frame / FPS, 0.0, ball=True)
    later = tracker.track("ball", 1.5)  # half a second without a detection
    assert later.x == pytest.approx(0.8 * 1.5, abs=0.02)


@pytest.mark.parametrize("omega", [2.0, -3.0])
def test_turning_through_the_back_is_followed(omega: float) -> None:
    rng, tracker = camera(4), ObjectTracker()
    for frame in range(60):  # two seconds: through theta = +-pi at least once
        t = frame / FPS
        theta = math.atan2(math.sin(3.0 + omega * t), math.cos(3.0 + omega * t))
        track = tracker.observe("r", t, 0.0, 0.0, theta + rng.normal(0, 0.02))
    assert abs(track.omega - omega) < 0.2
    assert abs(math.remainder(track.theta - theta, math.tau)) < 0.05
    assert tracker.outliers == 0


def test_time_going_back_starts_a_new_track() -> None:
    tracker = ObjectTracker()
    tracker.observe("o", 1.0, 0.3, 0.3)
    track = tracker.observe("o", 0.5, -0.3, 0.0)  # an older image (another camera's clock)
    assert (track.x, track.y) == (-0.3, 0.0)


def test_a_tracked_match_estimates_the_velocities_the_camera_gives() -> None:
    # the paper league's camera gives velocities too: the tracker, ignoring them, must agree
    m = Match(MatchOptions(seed=5, halves=1, half_seconds=12.0,
                           sensorial=SensorialConfig(tracker=TrackerConfig())))
    ball_errors, robot_errors = [], []
    while not m.sim.finished:
        report = m.step()
        view, packet = m.views[BLUE], report.packet
        if packet is None or packet.ball is None or view.ball is None:
            continue
        if view.ball.seen == packet.timestamp:
            ball_errors.append(math.hypot(view.ball.vx - packet.ball.vx,
                                          view.ball.vy - packet.ball.vy))
        for r in packet.robots:
            e = view.robots[(r.team, r.number)]
            robot_errors.append(math.hypot(e.vx - r.vx, e.vy - r.vy))
    m.close()
    assert len(ball_errors) > 300
    # the camera's own velocities carry noise of 0.02 m/s a component; robots turn and
    # accelerate all the time, and a ball that is hit is followed again within a few frames
    assert float(np.median(ball_errors)) < 0.06
    assert float(np.median(robot_errors)) < 0.08
    assert float(np.percentile(robot_errors, 90)) < 0.2
    assert m.views[BLUE].tracker is not None
