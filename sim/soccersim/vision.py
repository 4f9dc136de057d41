"""The vision server (the paper's Doraemon): packets at a fixed frame rate, with realism.

Each frame it observes the true state and, after ``delay_frames`` frames, publishes what it saw
with Gaussian noise on position, orientation and velocity; each object is missed with
``miss_probability``, and a whole frame is lost with ``drop_probability``. A server without
velocities (SSL-Vision) publishes them as 0 (``VisionConfig.velocities``; the tracker of the
sensorial sub-layer estimates them), and hides a ball a dribbler holds with
``held_miss_probability``. All randomness comes from the generator it is given, so a seed fixes
every packet.
"""

from __future__ import annotations

from collections import deque

import numpy as np

from .config import VisionConfig
from .frame import wrap_angle
from .packets import BallDetection, RobotDetection, VisionPacket
from .world import WorldState


class VisionServer:
    def __init__(self, config: VisionConfig, rng: np.random.Generator) -> None:
        self.config = config
        self.rng = rng
        self._seen: deque[VisionPacket | None] = deque()
        self.frames = 0
        self.dropped = 0
        self.missed = 0

    def observe(self, frame: int, state: WorldState) -> VisionPacket | None:
        """Take this frame's image; return the packet published now (delayed), if any."""
        cfg, rng = self.config, self.rng
        n = 1 + len(state.robots)
        # as Python floats: numpy's scalars would carry on into every packet and make all
        # arithmetic downstream (the tracker, the sensorial sub-layer, the plans) slower
        noise = rng.normal(0.0, 1.0, size=(n, 6)).tolist()
        missed = rng.random(n) < cfg.miss_probability
        dropped = rng.random() < cfg.drop_probability
        pos, ang, vel = cfg.position_noise, cfg.angle_noise, cfg.velocity_noise
        b = state.ball
        ball = None
        if cfg.held_miss_probability > 0 and any(r.holding for r in state.robots) and \
                rng.random() < cfg.held_miss_probability:
            missed[0] = True  # under the robot whose dribbler holds it
        if not missed[0]:
            e = noise[0]
            vx, vy = (b.vx + vel * e[3], b.vy + vel * e[4]) if cfg.velocities else (0.0, 0.0)
            ball = BallDetection(b.x + pos * e[0], b.y + pos * e[1], vx, vy)
        robots = []
        for i, r in enumerate(state.robots, 1):
            if missed[i]:
                continue
            p, e = r.pose, noise[i]
            vx, vy, omega = (p.vx + vel * e[3], p.vy + vel * e[4], p.omega + vel * e[5]) \
                if cfg.velocities else (0.0, 0.0, 0.0)
            robots.append(RobotDetection(
                r.team, r.number, p.x + pos * e[0], p.y + pos * e[1],
                wrap_angle(p.theta + ang * e[2]), vx, vy, omega))
        self.frames += 1
        self.missed += int(missed.sum())
        packet = None if dropped else VisionPacket(frame, state.time, ball, tuple(robots))
        if dropped:
            self.dropped += 1
        self._seen.append(packet)
        if len(self._seen) <= cfg.delay_frames:
            return None  # nothing published yet: the first images are still in the pipeline
        return self._seen.popleft()
