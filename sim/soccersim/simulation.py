"""A match without minds: the world, the referee, the command server and the vision server,
advanced one vision frame at a time. Agents (or tests, or a recorded log) are the body's users:
they read packets and send basic actions through the command server, nothing else.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .actions import Command
from .command import CommandServer
from .config import WorldConfig
from .packets import VisionPacket
from .referee import Event, GameState, SslReferee, make_referee
from .vision import VisionServer
from .world import World, WorldState


@dataclass(frozen=True)
class Frame:
    """What one vision frame brought: the packet published (None if lost or still delayed)
    and what the referee saw happen."""

    index: int
    time: float
    packet: VisionPacket | None
    events: tuple[Event, ...]
    state: WorldState  # the true state the camera imaged this frame
    #: the referee's state of play (the Small Size League's rules; None under the paper's)
    game_state: GameState | None = None


class Simulation:
    """A seeded, deterministic match clock: the same seed and the same commands give the same
    match, frame for frame."""

    def __init__(self, config: WorldConfig | None = None, seed: int = 0) -> None:
        self.config = config or WorldConfig()
        command_seed, vision_seed = np.random.SeedSequence(seed).spawn(2)
        self.world = World(self.config)
        self.commands = CommandServer(self.world, self.config.command,
                                      np.random.default_rng(command_seed))
        self.vision = VisionServer(self.config.vision, np.random.default_rng(vision_seed))
        self.referee = make_referee(self.world, self.config.match,
                                    on_restart=self.commands.reset)
        self.frame = 0
        self.start_events = tuple(self.referee.start())

    @property
    def finished(self) -> bool:
        return self.referee.finished

    @property
    def time(self) -> float:
        """Simulated seconds since the kick-off of the match."""
        return self.world.time

    @property
    def score(self) -> dict[str, int]:
        """Goals per team so far."""
        return dict(self.referee.score)

    def send(self, team: str, number: int, action: Command) -> None:
        """The only way to move a robot: a basic action through the command server."""
        self.commands.send(team, number, action)

    def disable(self, team: str, number: int) -> None:
        """From now on the robot ignores the commands it receives (a fault: it has stopped
        responding; its watchdog stops it)."""
        self.commands.disabled.add((team, number))

    def counters(self) -> dict[str, dict[str, int]]:
        """What the command link and the camera did so far."""
        return {"commands": dict(self.commands.totals().__dict__),
                "vision": {"frames": self.vision.frames, "dropped": self.vision.dropped,
                           "missed": self.vision.missed}}

    def step_frame(self) -> Frame:
        """One vision frame: physics steps (commands delivered, the referee watching after
        each), then the camera."""
        events: list[Event] = []
        for _ in range(self.config.substeps):
            self._update_commands()
            self._update_physics()
            events += self._update_referee()
            if self.referee.finished:
                break
        state = self.world.state()
        packet = self._update_vision(state)
        referee = self.referee
        game_state = referee.state if isinstance(referee, SslReferee) else None
        frame = Frame(self.frame, self.world.time, packet, tuple(events), state, game_state)
        self.frame += 1
        return frame

    def _update_commands(self) -> None:
        self.commands.update(self.world.time)
        referee = self.referee
        if isinstance(referee, SslReferee) and referee.halted:
            for robot in self.world.robots.values():  # halt: every robot brakes
                robot.command(0.0, 0.0)

    def _update_physics(self) -> None:
        self.world.step()

    def _update_referee(self) -> list[Event]:
        return self.referee.update(self.world.time)

    def _update_vision(self, state: WorldState) -> VisionPacket | None:
        return self.vision.observe(self.frame, state)
