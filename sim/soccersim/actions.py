"""The reactive layer's basic actions (section 3.1 of the paper) and their wheel speeds.

Moving forward and backward, rotating clockwise and counter-clockwise, and describing arcs, each
at a chosen speed, plus stopping. ``wheel_speeds`` is the one place that maps an action to the
speeds of the left and right wheels.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from .config import RobotConfig


class Motion(StrEnum):
    FORWARD = "forward"
    BACKWARD = "backward"
    ROTATE_CW = "rotate_cw"
    ROTATE_CCW = "rotate_ccw"
    ARC = "arc"
    STOP = "stop"


@dataclass(frozen=True)
class BasicAction:
    """A basic action. ``speed`` is in m/s (the speed of the robot's centre; for rotations, of
    each wheel); ``radius`` (arcs only) is the turning radius in metres, positive to turn left
    (counter-clockwise), negative to turn right. An arc with a negative speed runs backward."""

    motion: Motion
    speed: float = 0.0
    radius: float = 0.0

    def __str__(self) -> str:
        if self.motion == Motion.STOP:
            return "stop"
        if self.motion == Motion.ARC:
            return f"arc({self.speed:.2f},{self.radius:.2f})"
        return f"{self.motion.value}({self.speed:.2f})"


def forward(speed: float) -> BasicAction:
    return BasicAction(Motion.FORWARD, abs(speed))


def backward(speed: float) -> BasicAction:
    return BasicAction(Motion.BACKWARD, abs(speed))


def rotate_cw(speed: float) -> BasicAction:
    return BasicAction(Motion.ROTATE_CW, abs(speed))


def rotate_ccw(speed: float) -> BasicAction:
    return BasicAction(Motion.ROTATE_CCW, abs(speed))


def arc(speed: float, radius: float) -> BasicAction:
    return BasicAction(Motion.ARC, speed, radius)


STOP = BasicAction(Motion.STOP)


@dataclass(frozen=True)
class OmniCommand:
    """What an SSL radio carries to an omni-wheel robot: a velocity in the robot's own frame
    (``vx`` m/s ahead, ``vy`` m/s to its left, ``omega`` rad/s counter-clockwise), the kicker
    armed at ``kick_speed`` m/s (0: disarmed; it fires when the ball touches the front),
    ``chip`` for a chip kick, and whether the dribbler runs."""

    vx: float = 0.0
    vy: float = 0.0
    omega: float = 0.0
    kick_speed: float = 0.0
    chip: bool = False
    dribble: bool = False

    def __str__(self) -> str:
        text = f"move({self.vx:.2f},{self.vy:.2f},{self.omega:.2f})"
        if self.kick_speed > 0:
            text += f" {'chip' if self.chip else 'kick'}({self.kick_speed:.1f})"
        return text + (" dribble" if self.dribble else "")


OMNI_STOP = OmniCommand()
#: a command for either kind of robot
Command = BasicAction | OmniCommand


def wheel_speeds(action: BasicAction, robot: RobotConfig) -> tuple[float, float]:
    """Left and right wheel speeds (m/s) for an action, scaled down together (keeping the
    curvature) when one would exceed the robot's maximum wheel speed."""
    s = action.speed
    if action.motion == Motion.FORWARD:
        left, right = s, s
    elif action.motion == Motion.BACKWARD:
        left, right = -s, -s
    elif action.motion == Motion.ROTATE_CCW:
        left, right = -s, s
    elif action.motion == Motion.ROTATE_CW:
        left, right = s, -s
    elif action.motion == Motion.ARC:
        if action.radius == 0:
            left, right = -s, s  # an arc of radius 0 is a turn on the spot
        else:
            omega = s / action.radius
            half = robot.wheel_base / 2
            left, right = s - omega * half, s + omega * half
    else:
        left, right = 0.0, 0.0
    top = max(abs(left), abs(right))
    if top > robot.max_wheel_speed:
        scale = robot.max_wheel_speed / top
        left, right = left * scale, right * scale
    return left, right
