"""``bdi serve``: the project's world as a simulator that speaks the league's protocols.

Every frame the server takes the robot commands that arrived (grSim's packet on one port, the
simulation protocol's RobotControl on one port per team), steps the world through its command
server (rate, latency and loss of the league's radio), and publishes what SSL-Vision would
(the camera's detections, the field's geometry once a second) and what the game controller
would (the referee's state of play, the score, the stage). specs/protocols.md says what each
field carries.

Time is the world's: every timestamp on the wire is simulated seconds. With ``realtime`` the
frames are paced by the wall clock; without it the server is in lock-step with its teams:
before the kick-off it waits for a command packet from each team it expects (a team client
sends its robots a stop when it starts), and after publishing a frame it waits (at most
``wait`` seconds of the wall clock) for a command packet from each of them that was heard in
the last second, then steps at once: a match runs as fast as its teams deliberate, and the
same seed gives the same match whatever the machine's load (while no wait times out).
"""

from __future__ import annotations

import math
import select
import time
from collections import Counter
from collections.abc import Collection
from dataclasses import dataclass, field
from pathlib import Path

from soccersim import BLUE, YELLOW, Simulation, league
from soccersim.actions import Command, OmniCommand
from soccersim.config import OmniRobotConfig, RobotConfig, WorldConfig
from soccersim.packets import VisionPacket
from soccersim.referee import Event, GameState, SslReferee

from ..match.faults import Faults
from ..match.loop import match_world
from .codec import (
    Malformed,
    detection_frame,
    geometry_data,
    parse,
    read_grsim,
    read_robot_control,
    referee_command,
    referee_message,
    velocity_basic,
    vision_wrapper,
)
from .net import (
    GRSIM_COMMANDS,
    REFEREE_GROUP,
    SIMULATION_CONTROL,
    VISION_GROUP,
    Address,
    drain,
    receiver,
    send,
    sender,
    stopped_by_signals,
)
from .proto.grSim_Packet_pb2 import grSim_Packet
from .proto.ssl_gc_referee_message_pb2 import Referee
from .proto.ssl_simulation_robot_control_pb2 import RobotControl

#: a team that has sent nothing for this long (wall clock) is not waited for
ACTIVE_SECONDS = 1.0


@dataclass(frozen=True)
class ServeOptions:
    league: str = "ssl-b"
    seed: int = 0
    players: int = 6
    halves: int = 2
    half_seconds: float = 300.0
    realtime: bool = False
    interface: str = "0.0.0.0"
    vision: Address = VISION_GROUP
    referee: Address = REFEREE_GROUP
    #: where commands are received: grSim's port, the simulation protocol's per team
    grsim_port: int = GRSIM_COMMANDS
    simulation_ports: dict[str, int] = field(default_factory=lambda: dict(SIMULATION_CONTROL))
    #: the teams lock-step waits for: before the kick-off (at most ``start_wait`` seconds of
    #: the wall clock) until each has sent a command packet, then after every frame (at most
    #: ``wait``) for the answer of each that was heard in the last second
    teams: tuple[str, ...] = (BLUE, YELLOW)
    wait: float = 0.1
    start_wait: float = 60.0
    #: (simulated second, seconds): the camera sends nothing (an outage), the referee halts
    outages: tuple[tuple[float, float], ...] = ()
    halts: tuple[tuple[float, float], ...] = ()
    faults: Faults = field(default_factory=Faults)
    names: dict[str, str] = field(default_factory=lambda: {BLUE: "blue", YELLOW: "yellow"})


@dataclass
class ServeCounters:
    """What went over the wire."""

    vision_sent: int = 0
    geometry_sent: int = 0
    referee_sent: int = 0
    command_packets: Counter[str] = field(default_factory=Counter)  # by protocol
    commands: Counter[str] = field(default_factory=Counter)  # robot commands, by team
    malformed: int = 0
    unknown_robots: int = 0
    #: lock-step: command packets that answer no frame (a team's stops as it starts)
    unasked: int = 0
    timeouts: int = 0  # lock-step waits that ended without every team's answer


class WorldServer:
    """The world, its camera and its referee on the network."""

    def __init__(self, options: ServeOptions) -> None:
        self.options = o = options
        self.config: WorldConfig = match_world(league(o.league), o.faults, o.players, o.halves,
                                               o.half_seconds)
        self.sim = Simulation(self.config, seed=o.seed)
        self.counters = ServeCounters()
        self._grsim = receiver(Address(o.interface, o.grsim_port))
        self._control = {team: receiver(Address(o.interface, port))
                         for team, port in o.simulation_ports.items()}
        robot = self.config.robot
        #: a differential-drive robot's wheel base (its velocity commands become basic
        #: actions); None for omni robots, which take them as they are
        self._wheel_base = robot.wheel_base if isinstance(robot, RobotConfig) else None
        #: the field as SSL-Vision describes it, sent once a second
        radius = robot.radius if isinstance(robot, OmniRobotConfig) else \
            robot.size / math.sqrt(2)  # the paper's square robots: half the diagonal
        self._geometry = geometry_data(self.config.field, self.config.ball.radius, radius)
        self._out = sender(o.interface)
        self._stopping = False
        #: when each team last sent commands (wall clock), and since the last frame
        self._heard: dict[str, float] = {}
        self._answered: set[str] = set()
        #: the time (t_sent) of the last detection frame published: lock-step's answers carry it
        self._published: float | None = None
        #: the latest command of each robot since the last frame
        self._pending: dict[tuple[str, int], Command] = {}
        self._command: Referee.Command = Referee.HALT if self._halted() else Referee.STOP
        self._counter = 0
        self._command_since = 0.0
        self._halts_done: set[int] = set()

    # -- the commands in
    def _receive(self) -> None:
        now = time.monotonic()
        for data, _ in drain(self._grsim):
            try:
                read = read_grsim(parse(grSim_Packet, data))
            except Malformed:
                self.counters.malformed += 1
                continue
            if read is None:
                continue
            self.counters.command_packets["grsim"] += 1
            self._apply(*read, now=now)
        for team, sock in self._control.items():
            for data, _ in drain(sock):
                try:
                    commands = read_robot_control(parse(RobotControl, data))
                except Malformed:
                    self.counters.malformed += 1
                    continue
                self.counters.command_packets["simulation"] += 1
                self._apply(team, commands, None, now=now)

    def _apply(self, team: str, commands: dict[int, OmniCommand], stamp: float | None, *,
               now: float) -> None:
        """A team's commands, kept for the next frame. In lock-step a grSim packet counts only
        when it answers the frame last published (its timestamp is that frame's): a stop a
        team sends unasked (as it starts, in an outage) says it is there, and moves nothing."""
        self._heard[team] = now
        if not self.options.realtime and stamp is not None and stamp != self._published:
            self.counters.unasked += 1
            return
        self._answered.add(team)
        wheel_base = self._wheel_base
        for number, command in commands.items():
            if not 0 <= number < self.options.players:
                self.counters.unknown_robots += 1
                continue
            self.counters.commands[team] += 1
            self._pending[(team, number)] = command if wheel_base is None \
                else velocity_basic(command, wheel_base)

    def _deliver(self) -> None:
        """The commands of this frame to the command server, in one order (team, then shirt)
        whichever team's packet came first: the radio's random losses are drawn in it."""
        for (team, number), command in sorted(self._pending.items()):
            self.sim.send(team, number, command)
        self._pending.clear()

    # -- what is published
    def _halted(self) -> bool:
        referee = self.sim.referee
        return isinstance(referee, SslReferee) and referee.halted

    def _state(self, now: float, events: tuple[Event, ...]) -> GameState:
        referee = self.sim.referee
        if self._halted():
            return GameState("halt")
        if isinstance(referee, SslReferee):
            return referee.state
        # the paper's referee has no states of play: a frame of stop where it put everything
        # back (a kick-off, a stuck ball), so that the teams know, then play runs
        if any(e.kind in ("kickoff", "stuck") for e in events):
            return GameState("stop", since=now)
        return GameState("running")

    def _publish_referee(self, now: float, finished: bool, events: tuple[Event, ...] = (),
                         ) -> None:
        state = self._state(now, events)
        command = referee_command(state.kind, state.team, self._command)
        if command != self._command:
            self._command, self._counter = command, self._counter + 1
            self._command_since = state.since if state.kind == "stop" else now
        half = min(self.sim.referee.half, self.options.halves)
        stage = Referee.POST_GAME if finished else (
            Referee.NORMAL_FIRST_HALF if half <= 1 else Referee.NORMAL_SECOND_HALF)
        left = self.options.half_seconds - (now - self.sim.referee.half_start)
        data = referee_message(
            stage=stage, command=self._command, command_counter=self._counter,
            command_timestamp=self._command_since, now=now, score=self.sim.score,
            names=self.options.names, blue_on_positive_half=False,
            stage_time_left=max(0.0, left))
        send(self._out, data, self.options.referee)
        self.counters.referee_sent += 1

    def _in_outage(self, now: float) -> bool:
        return any(start <= now < start + seconds for start, seconds in self.options.outages)

    def _start_halts(self, now: float) -> None:
        referee = self.sim.referee
        for i, (start, seconds) in enumerate(self.options.halts):
            if i not in self._halts_done and now >= start and isinstance(referee, SslReferee):
                referee.halt(now, seconds)
                self._halts_done.add(i)

    def _publish_vision(self, index: int, packet: VisionPacket | None, now: float) -> bool:
        """The camera's packet of this frame (if it published one), with the geometry once a
        second; whether detections went out."""
        geometry = self._geometry if index % max(1, round(self.config.vision.fps)) == 0 \
            else None
        detection = None if packet is None else detection_frame(packet, t_sent=now)
        if detection is not None:
            self._published = now
        if detection is None and geometry is None:
            return False
        send(self._out, vision_wrapper(detection, geometry), self.options.vision)
        self.counters.vision_sent += detection is not None
        self.counters.geometry_sent += geometry is not None
        return detection is not None

    # -- the loop
    def run(self) -> None:
        """Play to the final whistle (or until stopped), then say so on the referee's port."""
        with stopped_by_signals(self.stop):
            self._loop(time.monotonic())

    def _loop(self, start: float) -> None:
        o, sim = self.options, self.sim
        try:
            if not o.realtime and o.teams:
                self._wait(o.start_wait, set(o.teams), self._heard.keys())
            while not sim.finished and not self._stopping:
                self._receive()
                self._deliver()
                self._start_halts(sim.time)
                frame = sim.step_frame()
                now = frame.time
                # the referee first: a team that wakes for the frame has its state already
                self._publish_referee(now, sim.finished, frame.events)
                published = False
                if not self._in_outage(now):
                    published = self._publish_vision(frame.index, frame.packet, now)
                if o.realtime:
                    lag = now - (time.monotonic() - start)
                    if lag > 0:
                        self._wait(lag, None, ())
                elif published and not sim.finished:  # after the whistle nobody answers
                    self._answered.clear()
                    wall = time.monotonic()
                    active = {t for t, at in self._heard.items()
                              if t in o.teams and wall - at < ACTIVE_SECONDS}
                    self._wait(o.wait, active, self._answered)
                else:  # nothing to answer: the frame takes its time (an outage is an outage)
                    self._wait(self.config.frame_time, None, ())
            for _ in range(3):  # the final whistle, more than once: UDP may lose one
                self._publish_referee(sim.time, True)
        finally:
            self.close()

    def stop(self) -> None:
        """End the match at the next frame (the final whistle is still sent)."""
        self._stopping = True

    def _wait(self, seconds: float, teams: set[str] | None, got: Collection[str]) -> None:
        """Read commands for up to ``seconds`` (wall clock), or until every one of ``teams``
        is in ``got`` (None: the whole time)."""
        deadline = time.monotonic() + seconds
        sockets = [self._grsim, *self._control.values()]
        while not self._stopping and (teams is None or not all(t in got for t in teams)):
            left = deadline - time.monotonic()
            if left <= 0:
                if teams is not None:
                    self.counters.timeouts += 1
                return
            ready, _, _ = select.select(sockets, [], [], left)
            if ready:
                self._receive()

    def close(self) -> None:
        for sock in (self._grsim, *self._control.values(), self._out):
            sock.close()

    def summary(self, wall: float) -> str:
        sim, c = self.sim, self.counters
        score = sim.score
        lines = [f"bdi serve: {self.options.league}, seed {self.options.seed}",
                 f"Score: blue {score[BLUE]} - {score[YELLOW]} yellow",
                 f"Played {sim.time:.0f} simulated seconds ({sim.frame} frames) in "
                 f"{wall:.1f} s",
                 f"Sent: {c.vision_sent} detection frames, {c.geometry_sent} geometries, "
                 f"{c.referee_sent} referee messages",
                 "Received: " + ", ".join(f"{n} {kind} packets"
                                          for kind, n in sorted(c.command_packets.items()))
                 + (" (none)" if not c.command_packets else ""),
                 "Robot commands: " + ", ".join(f"{team} {c.commands[team]}"
                                                for team in (BLUE, YELLOW)),
                 f"Malformed packets: {c.malformed}; commands for unknown robots: "
                 f"{c.unknown_robots}; unasked command packets: {c.unasked}; "
                 f"lock-step waits timed out: {c.timeouts}"]
        referee = sim.referee
        if isinstance(referee, SslReferee):
            lines.append("Fouls: " + "; ".join(
                f"{team} " + ", ".join(f"{k} {v}" for k, v in referee.fouls[team].items())
                for team in (BLUE, YELLOW)))
        lines.append("Goals: " + (", ".join(f"{e.team} at {e.time:.1f} s"
                                            for e in referee.events if e.kind == "goal")
                                  or "none"))
        return "\n".join(lines) + "\n"


def serve(options: ServeOptions, out: Path | None = None) -> str:
    """Run a world server to the end; its summary (also written to ``out``/summary.txt)."""
    server = WorldServer(options)
    start = time.monotonic()
    server.run()
    text = server.summary(time.monotonic() - start)
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        (out / "summary.txt").write_text(text)
    return text
