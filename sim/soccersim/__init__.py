"""The simulated world of the robot soccer league: physics, the reactive layer's basic actions,
the command server, the vision server and the referee. Nothing here knows about agents."""

from .actions import (
    OMNI_STOP,
    STOP,
    BasicAction,
    Command,
    Motion,
    OmniCommand,
    arc,
    backward,
    forward,
    rotate_ccw,
    rotate_cw,
)
from .config import WorldConfig
from .frame import BLUE, TEAMS, YELLOW
from .leagues import LEAGUES, league
from .packets import BallDetection, RobotDetection, VisionPacket
from .simulation import Frame, Simulation

__all__ = [
    "BLUE", "LEAGUES", "OMNI_STOP", "STOP", "TEAMS", "YELLOW", "BallDetection", "BasicAction",
    "Command", "Frame", "Motion", "OmniCommand", "RobotDetection", "Simulation", "VisionPacket",
    "WorldConfig", "arc", "backward", "forward", "league", "rotate_ccw", "rotate_cw",
]
