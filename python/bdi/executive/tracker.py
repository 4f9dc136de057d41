"""Object tracking for the sensorial sub-layer: a Kalman filter per object (specs/executive.md,
"Tracking").

A camera that gives positions and orientations only (SSL-Vision does; the paper's Doraemon-like
server also gives velocities) leaves the velocities to be estimated. Each object gets a
constant-velocity Kalman filter over (x, y, vx, vy), with white-noise acceleration as the
process noise, and a second one over (theta, omega) for a robot's orientation. A detection
whose innovation is improbable (its squared Mahalanobis distance beyond the chi-square gate) is
rejected as an outlier (a reflection, a robot's marker read as the ball, another object);
``reset_after`` rejections in a row mean the object really is elsewhere or moves otherwise (the
referee moved it, it was kicked, or the estimate drifted while it was hidden), and the filter
starts again from the detection, moving as the last two rejected detections say (a kicked ball
is followed from its first frames, not from rest).

Time is the packets' own timestamps (simulated or the camera's), never the wall clock, so a
tracked match is as deterministic as an untracked one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from soccersim.frame import wrap_angle
from soccersim.packets import VisionPacket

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


#: SSL-Vision's camera (2 mm, 0.01 rad: the ssl-b league's vision, sim/soccersim/leagues.py)
#: and the league's objects (specs/world.md): robots that accelerate at 3.5 m/s^2 and turn at
#: up to 40 rad/s^2; a ball kicked at up to 6.5 m/s that slides at 3 m/s^2, then rolls. The
#: gate's resets follow a kick; between them 2 m/s^2 keeps up with the slide and leaves a
#: rolling ball's velocity within 0.1 m/s (4 m/s^2 did not, tests/test_ssl_agents.py)
SSL_TRACKER = TrackerConfig(position_noise=0.002, angle_noise=0.01, ball_acceleration=2.0,
                            robot_acceleration=4.0, angular_acceleration=40.0)


@dataclass
class _LinearTrack:
    """A constant-velocity Kalman filter over n coordinates and their rates: the state is
    (p_1..p_n, v_1..v_n). The coordinates move alike and are measured with the same noise,
    and a track starts with the same uncertainty on each, so their covariances stay equal and
    uncoupled: one 2 x 2 covariance (position, rate) serves every coordinate, and the filter
    is exact in plain floats."""

    x: list[float]  # the state
    pp: float  # the variance of each position ...
    pv: float  # ... its covariance with its rate ...
    vv: float  # ... and the rate's variance
    time: float  # of the last detection taken
    noise: float  # the measurement's standard deviation
    rejected: int = 0  # detections rejected since the last one taken
    #: the newest rejected detection and its time: with the next one, how the object moves
    outlier: tuple[list[float], float] | None = None

    @classmethod
    def start(cls, position: list[float], time: float, noise: float, rate: float,
              ) -> _LinearTrack:
        """A new track at ``position``, at rest, its rates unknown to about ``rate``."""
        return cls([*position, *([0.0] * len(position))], noise ** 2, 0.0, rate ** 2, time,
                   noise)

    @classmethod
    def between(cls, earlier: list[float], earlier_time: float, position: list[float],
                time: float, noise: float, rate: float, wrap: bool) -> _LinearTrack:
        """A new track at ``position``, moving as two detections ``time - earlier_time``
        apart say: the rate is their difference over the interval, known to the variance the
        two detections' noise gives it, and no better than to about ``rate`` (the object
        may have been hit between them)."""
        dt = time - earlier_time
        delta = [p - e for p, e in zip(position, earlier, strict=True)]
        if wrap:
            delta = [wrap_angle(d) for d in delta]
        n2 = noise ** 2
        return cls([*position, *(d / dt for d in delta)], n2, n2 / dt,
                   max(2 * n2 / dt ** 2, rate ** 2), time, noise)

    def predict(self, time: float, acceleration: float) -> None:
        dt = time - self.time
        if dt <= 0:
            return
        n = len(self.x) // 2
        x = self.x
        for i in range(n):
            x[i] += x[n + i] * dt
        # F P F^T plus the discrete white-noise acceleration of a constant-velocity model
        a2 = acceleration * acceleration
        pp, pv, vv = self.pp, self.pv, self.vv
        self.pp = pp + 2 * dt * pv + dt * dt * vv + a2 * dt ** 4 / 4
        self.pv = pv + dt * vv + a2 * dt ** 3 / 2
        self.vv = vv + a2 * dt * dt
        self.time = time

    def innovation(self, z: list[float], wrap: bool) -> tuple[list[float], float, float]:
        """The innovation, its (per-coordinate) variance and the squared Mahalanobis
        distance."""
        y = [zi - xi for zi, xi in zip(z, self.x, strict=False)]
        if wrap:
            y = [wrap_angle(v) for v in y]
        s = self.pp + self.noise * self.noise
        return y, s, sum(v * v for v in y) / s

    def correct(self, y: list[float], s: float) -> None:
        n = len(y)
        kp, kv = self.pp / s, self.pv / s
        x = self.x
        for i, v in enumerate(y):
            x[i] += kp * v
            x[n + i] += kv * v
        pp, pv = self.pp, self.pv
        self.pp = pp - kp * pp
        self.pv = pv - kp * pv
        self.vv = self.vv - kv * pv
        self.rejected = 0
        self.outlier = None


@dataclass(frozen=True)
class Track:
    """A tracked object now: position, orientation and their rates."""

    x: float
    y: float
    theta: float
    vx: float
    vy: float
    omega: float


#: a packet's tracks: the ball's (None when the packet misses it), each detected robot's
PacketTracks = tuple[Track | None, tuple[tuple[tuple[str, int], Track], ...]]


class ObjectTracker:
    """The tracks of every object one camera sees, keyed by any hashable name."""

    def __init__(self, config: TrackerConfig | None = None) -> None:
        self.config = config or TrackerConfig()
        self._position: dict[object, _LinearTrack] = {}
        self._orientation: dict[object, _LinearTrack] = {}
        self.outliers = 0  # detections rejected so far
        self.resets = 0  # tracks restarted after rejections in a row
        #: the last packet taken whole, and its tracks (observe_packet)
        self._packet: tuple[VisionPacket, PacketTracks] | None = None

    def forget(self) -> None:
        """Drop every track (after the referee moved everything)."""
        self._position.clear()
        self._orientation.clear()
        self._packet = None

    def observe_packet(self, packet: VisionPacket) -> PacketTracks:
        """Take every detection of a vision packet (at its timestamp); the tracks after them:
        the ball's (None when the packet misses it) and each detected robot's, by (team,
        number). Both teams watch the same camera, so a match gives one tracker to both
        teams' views: the second to take a packet gets the tracks the first made."""
        if self._packet is not None and self._packet[0] is packet:
            return self._packet[1]
        t = packet.timestamp
        b = packet.ball
        ball = None if b is None else self.observe("ball", t, b.x, b.y, ball=True)
        robots = tuple(((r.team, r.number), self.observe((r.team, r.number), t, r.x, r.y,
                                                         r.theta))
                       for r in packet.robots)
        self._packet = (packet, (ball, robots))
        return ball, robots

    def observe(self, key: object, time: float, x: float, y: float,
                theta: float | None = None, ball: bool = False) -> Track:
        """Take one detection of ``key`` taken at ``time``; the track after it."""
        cfg = self.config
        z = [x, y]
        acceleration = cfg.ball_acceleration if ball else cfg.robot_acceleration
        self._update(self._position, key, z, time, cfg.position_noise, cfg.initial_speed,
                     acceleration, GATE_2D, wrap=False)
        if theta is not None:
            self._update(self._orientation, key, [theta], time, cfg.angle_noise,
                         cfg.initial_turn_rate, cfg.angular_acceleration, GATE_1D, wrap=True)
        return self.track(key, time)

    def track(self, key: object, time: float) -> Track:
        """Where ``key`` is at ``time`` by its track (predicted past its last detection)."""
        pos = self._position[key]
        dt = time - pos.time
        px, py, vx, vy = pos.x
        theta, omega = 0.0, 0.0
        turn = self._orientation.get(key)
        if turn is not None:
            theta = wrap_angle(turn.x[0] + turn.x[1] * (time - turn.time))
            omega = turn.x[1]
        return Track(px + vx * dt, py + vy * dt, theta, vx, vy, omega)

    def _update(self, tracks: dict[object, _LinearTrack], key: object, z: list[float],
                time: float,
                noise: float, rate: float, acceleration: float, gate: float,
                wrap: bool) -> None:
        """Take detection ``z`` into ``key``'s track, or start one (its rates unknown to about
        ``rate``)."""
        track = tracks.get(key)
        if track is None or time < track.time:
            tracks[key] = _LinearTrack.start(z, time, noise, rate)
            return
        track.predict(time, acceleration)
        y, variance, distance = track.innovation(z, wrap)
        if distance <= gate:
            track.correct(y, variance)
            if wrap:
                track.x[0] = wrap_angle(track.x[0])
            return
        self.outliers += 1
        track.rejected += 1
        if track.rejected >= self.config.reset_after:
            self.resets += 1
            last = track.outlier
            if last is not None and time > last[1]:
                tracks[key] = _LinearTrack.between(last[0], last[1], z, time, noise, rate,
                                                   wrap)
            else:
                tracks[key] = _LinearTrack.start(z, time, noise, rate)
            return
        track.outlier = (z, time)
