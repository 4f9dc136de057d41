"""The command server: agents reach their robots only through it (the paper's CS, over IR).

Per robot, the link carries at most ``max_rate`` commands a second. A command sent while the
link is busy waits in a single slot; a newer one replaces it, and the replaced one is dropped
and counted, so nothing queues without bound and the robot always gets the freshest order. A
transmitted command is lost with probability ``loss``, or else reaches the robot ``latency``
seconds later. A robot that has heard nothing for ``watchdog`` seconds stops by itself.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np

from .actions import STOP, BasicAction, Command, OmniCommand, wheel_speeds
from .config import CommandConfig, RobotConfig
from .world import OmniRobot, Robot, World


@dataclass
class LinkCounters:
    sent: int = 0  # commands handed to the server
    transmitted: int = 0  # put on the air
    dropped: int = 0  # replaced in the waiting slot by a newer command
    lost: int = 0  # transmitted but never received
    delivered: int = 0  # received by the robot
    cancelled: int = 0  # waiting or in flight at a restart, and forgotten
    ignored: int = 0  # received by a robot that stopped responding (a fault)
    watchdog_stops: int = 0  # times the robot stopped for lack of commands

    def add(self, other: LinkCounters) -> None:
        for name in self.__dataclass_fields__:
            setattr(self, name, getattr(self, name) + getattr(other, name))


@dataclass
class _Link:
    waiting: Command | None = None
    free_at: float = 0.0  # when the link may transmit again
    in_flight: deque[tuple[float, Command]] = field(default_factory=deque)
    last_heard: float = 0.0
    stopped_by_watchdog: bool = False
    counters: LinkCounters = field(default_factory=LinkCounters)
    last_action: Command = STOP


class CommandServer:
    def __init__(self, world: World, config: CommandConfig, rng: np.random.Generator) -> None:
        self.world = world
        self.config = config
        self.rng = rng
        self.robot_config = world.config.robot
        self.links = {key: _Link() for key in world.robots}
        self.disabled: set[tuple[str, int]] = set()  # robots that stopped responding (faults)

    def send(self, team: str, number: int, action: Command) -> None:
        """Hand a command to the server for a robot; it goes out when the link allows. A
        differential-drive robot takes basic actions, an omni robot OmniCommands (and STOP)."""
        robot = self.world.robots[(team, number)]
        if isinstance(robot, Robot) != isinstance(action, BasicAction) and action != STOP:
            kind = "a basic action" if isinstance(robot, Robot) else "an OmniCommand"
            raise ValueError(f"{team}/{number} takes {kind}, not {action}")
        link = self.links[(team, number)]
        link.counters.sent += 1
        if link.waiting is not None:
            link.counters.dropped += 1
        link.waiting = action

    def update(self, now: float) -> None:
        """Transmit, deliver and watch: called once per physics step."""
        cfg = self.config
        for key, link in self.links.items():
            if link.waiting is not None and now >= link.free_at - 1e-9:  # float-safe slot
                action, link.waiting = link.waiting, None
                link.free_at = now + 1.0 / cfg.max_rate
                link.counters.transmitted += 1
                if cfg.loss > 0 and self.rng.random() < cfg.loss:
                    link.counters.lost += 1
                else:
                    link.in_flight.append((now + cfg.latency, action))
            robot = self.world.robots[key]
            while link.in_flight and link.in_flight[0][0] <= now:
                _, action = link.in_flight.popleft()
                if key in self.disabled:
                    link.counters.ignored += 1
                    continue
                link.counters.delivered += 1
                link.last_heard = now
                link.stopped_by_watchdog = False
                link.last_action = action
                self._drive(robot, action)
            if not link.stopped_by_watchdog and now - link.last_heard > cfg.watchdog:
                link.stopped_by_watchdog = True
                link.counters.watchdog_stops += 1
                link.last_action = STOP
                robot.command(0.0, 0.0)

    def _drive(self, robot: Robot | OmniRobot, action: Command) -> None:
        if isinstance(robot, OmniRobot):
            if isinstance(action, OmniCommand):
                robot.command(action.vx, action.vy, action.omega, action.kick_speed,
                              action.chip, action.dribble)
            else:
                robot.command(0.0, 0.0)
        elif isinstance(action, BasicAction) and isinstance(self.robot_config, RobotConfig):
            robot.command(*wheel_speeds(action, self.robot_config))

    def reset(self, now: float) -> None:
        """At a restart: forget waiting and in-flight commands; the watchdog starts afresh."""
        for link in self.links.values():
            link.counters.cancelled += len(link.in_flight) + (link.waiting is not None)
            link.waiting = None
            link.in_flight.clear()
            link.last_heard = now
            link.stopped_by_watchdog = False
            link.last_action = STOP

    def totals(self) -> LinkCounters:
        total = LinkCounters()
        for link in self.links.values():
            total.add(link.counters)
        return total
