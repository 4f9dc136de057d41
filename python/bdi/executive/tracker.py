"""Object tracking for the sensorial sub-layer: a Kalman filter per object (specs/executive.md,
"Tracking").

A camera that gives positions and orientations only (SSL-Vision does; the paper's Doraemon-like
server also gives velocities) leaves the velocities to be estimated. Each object gets a
constant-velocity Kalman filter over (x, y, vx, vy), with white-noise acceleration as the
process noise, and a second one over (theta, omega) for a robot's orientation. A detection
whose innovation is improbable (its squared Mahalanobis distance beyond the chi-square gate) is
rejected as an outlier (a reflection, a robot's marker read as the ball, another object);
``reset_after`` rejections in a row mean the object really is elsewhere (the referee moved it,
or the estimate drifted while it was hidden), and the filter starts again from the detection.

Time is the packets' own timestamps (simulated or the camera's), never the wall clock, so a
tracked match is as deterministic as an untracked one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from soccersim.frame import wrap_angle

Matrix = npt.NDArray[np.float64]

#: chi-square quantiles at 99.9%: one degree of freedom (orientation), two (position)
GATE_1D = 10.83
GATE_2D = 13.82


@dataclass(frozen=True)
class TrackerConfig:
    """The filter's noise model. The defaults suit the paper league's camera (3 mm, 0.02 rad)
    and its robots and ball; a league with faster objects raises the accelerations."""

    position_noise: float = 0.003  # m: the camera's standard deviation on x and y
    angle_noise: float = 0.02  # rad: on orientation
    ball_acceleration: float = 1.0  # m/s^2: the white-noise acceleration of the ball (a hit resets)
    robot_acceleration: float = 2.0  # m/s^2: of a robot
    angular_acceleration: float = 20.0  # rad/s^2: of a robot's turning
    initial_speed: float = 1.0  # m/s: the standard deviation of a new track's velocity
    initial_turn_rate: float = math.tau  # rad/s: that of a new track's angular velocity
    reset_after: int = 3  # rejected detections in a row that restart the track there


@dataclass
class _LinearTrack:
    """A constant-velocity Kalman filter over n coordinates and their rates: the state is
    (p_1..p_n, v_1..v_n)."""

    x: Matrix  # the state
    p: Matrix  # its covariance
    time: float  # of the last detection taken
    noise: float  # the measurement's standard deviation
    rejected: int = 0  # detections rejected since the last one taken

    @classmethod
    def start(cls, position: Matrix, time: float, noise: float, rate: float) -> _LinearTrack:
        """A new track at ``position``, at rest, its rates unknown to about ``rate``."""
        n = position.size
        x = np.concatenate([position, np.zeros(n)])
        p = np.diag([noise ** 2] * n + [rate ** 2] * n)
        return cls(x, p, time, noise)

    def predict(self, time: float, acceleration: float) -> None:
        dt = time - self.time
        if dt <= 0:
            return
        n = self.x.size // 2
        f = np.eye(2 * n)
        f[:n, n:] = np.eye(n) * dt
        # white-noise acceleration: the discrete process noise of a constant-velocity model
        q1 = np.array([[dt ** 4 / 4, dt ** 3 / 2], [dt ** 3 / 2, dt ** 2]]) * acceleration ** 2
        q = np.kron(q1, np.eye(n))
        self.x = f @ self.x
        self.p = f @ self.p @ f.T + q
        self.time = time

    def innovation(self, z: Matrix, wrap: bool) -> tuple[Matrix, Matrix, float]:
        """The innovation, its covariance's inverse and the squared Mahalanobis distance."""
        n = z.size
        y = z - self.x[:n]
        if wrap:
            y = np.array([wrap_angle(float(v)) for v in y])
        s = self.p[:n, :n] + np.eye(n) * self.noise ** 2
        s_inv = np.asarray(np.linalg.inv(s), dtype=np.float64)
        return y, s_inv, float(y @ s_inv @ y)

    def correct(self, y: Matrix, s_inv: Matrix) -> None:
        n = y.size
        k = self.p[:, :n] @ s_inv
        self.x = self.x + k @ y
        h = np.zeros((n, 2 * n))
        h[:, :n] = np.eye(n)
        self.p = (np.eye(2 * n) - k @ h) @ self.p
        self.rejected = 0


@dataclass(frozen=True)
class Track:
    """A tracked object now: position, orientation and their rates."""

    x: float
    y: float
    theta: float
    vx: float
    vy: float
    omega: float


class ObjectTracker:
    """The tracks of every object one camera sees, keyed by any hashable name."""

    def __init__(self, config: TrackerConfig | None = None) -> None:
        self.config = config or TrackerConfig()
        self._position: dict[object, _LinearTrack] = {}
        self._orientation: dict[object, _LinearTrack] = {}
        self.outliers = 0  # detections rejected so far
        self.resets = 0  # tracks restarted after rejections in a row

    def forget(self) -> None:
        """Drop every track (after the referee moved everything)."""
        self._position.clear()
        self._orientation.clear()

    def observe(self, key: object, time: float, x: float, y: float,
                theta: float | None = None, ball: bool = False) -> Track:
        """Take one detection of ``key`` taken at ``time``; the track after it."""
        cfg = self.config
        z = np.array([x, y])
        acceleration = cfg.ball_acceleration if ball else cfg.robot_acceleration
        self._update(self._position, key, z, time, cfg.position_noise, cfg.initial_speed,
                     acceleration, GATE_2D, wrap=False)
        if theta is not None:
            self._update(self._orientation, key, np.array([theta]), time, cfg.angle_noise,
                         cfg.initial_turn_rate, cfg.angular_acceleration, GATE_1D, wrap=True)
        return self.track(key, time)

    def track(self, key: object, time: float) -> Track:
        """Where ``key`` is at ``time`` by its track (predicted past its last detection)."""
        pos = self._position[key]
        dt = time - pos.time
        px, py, vx, vy = (float(v) for v in pos.x)
        theta, omega = 0.0, 0.0
        turn = self._orientation.get(key)
        if turn is not None:
            theta = wrap_angle(float(turn.x[0]) + float(turn.x[1]) * (time - turn.time))
            omega = float(turn.x[1])
        return Track(px + vx * dt, py + vy * dt, theta, vx, vy, omega)

    def _update(self, tracks: dict[object, _LinearTrack], key: object, z: Matrix, time: float,
                noise: float, rate: float, acceleration: float, gate: float,
                wrap: bool) -> None:
        """Take detection ``z`` into ``key``'s track, or start one (its rates unknown to about
        ``rate``)."""
        track = tracks.get(key)
        if track is None or time < track.time:
            tracks[key] = _LinearTrack.start(z, time, noise, rate)
            return
        track.predict(time, acceleration)
        y, s_inv, distance = track.innovation(z, wrap)
        if distance <= gate:
            track.correct(y, s_inv)
            if wrap:
                track.x[0] = wrap_angle(float(track.x[0]))
            return
        self.outliers += 1
        track.rejected += 1
        if track.rejected >= self.config.reset_after:
            self.resets += 1
            tracks[key] = _LinearTrack.start(z, time, noise, rate)
