"""The vision packet: the only thing the executive layer sees of the world (specs/world.md,
"Vision server and the packet format")."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class BallDetection:
    x: float
    y: float
    vx: float
    vy: float


@dataclass(frozen=True)
class RobotDetection:
    team: str  # "blue" or "yellow"
    number: int  # 0 is the goalkeeper
    x: float
    y: float
    theta: float  # orientation, radians counter-clockwise from +x, in (-pi, pi]
    vx: float
    vy: float
    omega: float  # angular velocity, rad/s


@dataclass(frozen=True)
class VisionPacket:
    """What the camera saw in one frame. ``ball`` is None and a robot is absent when the
    camera missed them; a whole frame can be lost (no packet at all)."""

    frame: int  # the frame the image was taken in (0, 1, 2, ...)
    timestamp: float  # simulated seconds when the image was taken
    ball: BallDetection | None
    robots: tuple[RobotDetection, ...]

    def robot(self, team: str, number: int) -> RobotDetection | None:
        for r in self.robots:
            if r.team == team and r.number == number:
                return r
        return None

    def to_json(self) -> dict[str, Any]:
        def rounded(obj: Any) -> dict[str, Any]:
            return {k: (round(v, 5) if isinstance(v, float) else v)
                    for k, v in obj.__dict__.items()}

        return {
            "frame": self.frame,
            "timestamp": round(self.timestamp, 6),
            "ball": None if self.ball is None else rounded(self.ball),
            "robots": [rounded(r) for r in self.robots],
        }
