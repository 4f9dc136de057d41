"""The simulated world of the robot soccer league: physics, the reactive layer's basic actions,
the command server, the vision server and the referee. Nothing here knows about agents."""

from .actions import STOP, BasicAction, Motion, arc, backward, forward, rotate_ccw, rotate_cw
from .config import WorldConfig
from .frame import BLUE, TEAMS, YELLOW
from .packets import BallDetection, RobotDetection, VisionPacket
from .simulation import Frame, Simulation

__all__ = [
    "BLUE", "STOP", "TEAMS", "YELLOW", "BallDetection", "BasicAction", "Frame", "Motion",
    "RobotDetection", "Simulation", "VisionPacket", "WorldConfig", "arc", "backward", "forward",
    "rotate_ccw", "rotate_cw",
]
