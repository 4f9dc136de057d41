"""``bdi team``: one team's agents against any world that speaks the league's protocols.

The client joins the vision group (SSL-Vision's wrapper packets: detections of every camera,
the field's geometry) and the referee's (the game controller's Referee message), and runs, for
every vision frame, the same cycle as a simulated match: the sensorial sub-layer's world model
(the cameras merged, the tracker's velocities), a deliberative cycle and a plan step per robot,
and one command packet for the whole team (grSim's or the simulation protocol's). Deliberation
has a wall-clock budget (a vision frame, unless told otherwise).

What it survives, and counts: bytes that are not a message (malformed), messages of another
kind on the same port (foreign), detections of robots it does not know, a vision outage (after
``watchdog`` seconds without detections every robot is sent a stop each frame; play resumes
when packets return), a halt (the referee's state of play is a percept), and SIGINT/SIGTERM (it
stops its robots, writes its summary and trace, and exits 0). It ends at the referee's
POST_GAME stage.
"""

from __future__ import annotations

import math
import select
import socket
import sys
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from soccersim import BLUE, YELLOW, league
from soccersim.actions import OMNI_STOP, STOP, Command, OmniCommand
from soccersim.config import RobotConfig
from soccersim.frame import other_team, wrap_angle
from soccersim.world import Pose, RobotState, WorldState

from ..compiler import engine_fingerprint
from ..engine import SolveWatchdog
from ..engine.budget import WallClockBudget
from ..executive.agent import RobotAgent
from ..executive.geometry import FieldGeometry
from ..executive.omni_plans import OMNI_PLAN_TYPES
from ..executive.pacing import CommandPacer
from ..executive.sensorial import LEAGUE_SENSORIAL, TeamView
from ..executive.tracker import SSL_TRACKER
from ..latency import summarize
from ..match.loop import FrameReport, compile_roles
from ..match.outputs import MatchOutputs, RecordingSpec
from ..match.teams import team_roles
from ..match.trace import StepRecords, source_hashes
from ..symbols import SymbolText
from .codec import (
    Malformed,
    RefereeReader,
    basic_velocity,
    field_from_geometry,
    grsim_packet,
    merge_cameras,
    parse,
    robot_control,
)
from .net import (
    GRSIM_LOCAL,
    REFEREE_GROUP,
    VISION_GROUP,
    Address,
    drain,
    receiver,
    send,
    sender,
    stopped_by_signals,
)
from .proto.messages_robocup_ssl_detection_pb2 import SSL_DetectionFrame
from .proto.messages_robocup_ssl_wrapper_pb2 import SSL_WrapperPacket
from .proto.ssl_gc_referee_message_pb2 import Referee


@dataclass(frozen=True)
class TeamOptions:
    team: str = "paper"
    color: str = BLUE
    league: str = "ssl-b"
    players: int = 6
    vision: Address = VISION_GROUP
    #: the game controller's group; None: no game controller (play runs throughout)
    referee: Address | None = REFEREE_GROUP
    #: the protocol (grsim or simulation) and where the commands go
    commands: tuple[str, Address] = ("grsim", GRSIM_LOCAL)
    interface: str = "0.0.0.0"
    budget_ms: float | None = None  # None: one vision frame of the league
    watchdog: float = 0.25  # wall-clock seconds without detections before robots are stopped
    ground_limit: int | None = None

    @property
    def endpoints(self) -> str:
        """Where the team listens and sends, as its messages name it."""
        return (f"vision {self.vision}, referee {self.referee or 'none'}, "
                f"commands {self.commands[0]}://{self.commands[1]}")


@dataclass
class TeamCounters:
    vision_packets: int = 0
    geometry_packets: int = 0
    referee_packets: int = 0
    frames: int = 0  # vision frames the agents deliberated on
    late: int = 0  # detection frames older than their camera's last (out of order, repeated)
    malformed: int = 0
    foreign: int = 0  # well-formed, but not what the port carries
    unknown_robots: int = 0
    outages: int = 0
    command_packets: int = 0
    restarts: int = 0
    referee_commands: dict[str, int] = field(default_factory=dict)


class TeamClient:
    """One team on the network: its world model, its agents, its sockets."""

    def __init__(self, options: TeamOptions) -> None:
        self.options = o = options
        self.config = league(o.league)
        roles = team_roles(o.team, o.players)
        compiled = compile_roles(roles, o.league, o.ground_limit)
        sensorial = LEAGUE_SENSORIAL[o.league]
        if sensorial.tracker is None:  # SSL-Vision gives no velocities, whatever the league
            sensorial = replace(sensorial, tracker=SSL_TRACKER)
        self.view = TeamView(o.color, self.config.field, o.players, sensorial)
        seconds = (o.budget_ms / 1000.0) if o.budget_ms else self.config.frame_time
        self.watchdog = SolveWatchdog()
        link = self.config.command
        ssl = o.league != "paper"
        self.agents = [
            RobotAgent(o.color, n, compiled[path], self.view,
                       pacer=CommandPacer(link.max_rate, keepalive=link.watchdog / 2),
                       budget=WallClockBudget(seconds), watchdog=self.watchdog,
                       plans=OMNI_PLAN_TYPES if ssl else None)
            for n, path in enumerate(roles)]
        self.roles = roles
        robot = self.config.robot
        #: the paper's robots' wheel base: their basic actions go as velocities
        self._wheel_base = robot.wheel_base if isinstance(robot, RobotConfig) else 0.0
        self.referee = RefereeReader()
        if o.referee is None:  # nobody referees: play is running, and goes on until a signal
            self.referee.kind = "running"
        self.counters = TeamCounters()
        self.score = {BLUE: 0, YELLOW: 0}
        #: the referee's goalkeeper id for this team (shirt number 0 plays it)
        self.goalkeeper = 0
        self._cameras: dict[int, SSL_DetectionFrame] = {}
        self._taken = -1.0  # the image time of the last frame taken
        self._heard = time.monotonic()  # when detections last came (wall clock)
        self._in_outage = False
        self._stopping = False
        self._geometry: tuple[int, int] | None = None
        self._frame = 0
        self.text = SymbolText()
        self.records = StepRecords(self.text)  # the trace's lines of the steps
        self._outputs: MatchOutputs | None = None  # the trace's and the recording's writer
        self._poses: dict[int, Pose] = {}  # each robot's last seen pose (the recording's)
        self._vision = receiver(o.vision, o.interface)
        self._referee = None if o.referee is None else receiver(o.referee, o.interface)
        self._out = sender(o.interface)

    # -- ids and shirts
    def _shirts(self) -> dict[str, dict[int, int]]:
        """Robot ids to shirt numbers: the referee's goalkeeper (any id the game controller
        allows, 0 to 15) wears 0, and robot 0 the keeper's id (outside the team's numbers, it
        is then an unknown robot: the team plays with the keeper and the others)."""
        keeper = self.goalkeeper
        if keeper == 0:
            return {}
        return {self.options.color: {keeper: 0, 0: keeper}}

    def _robot_id(self, number: int) -> int:
        return self._shirts().get(self.options.color, {}).get(number, number)

    # -- what comes in
    def _take_referee(self, data: bytes) -> None:
        try:
            message = parse(Referee, data)
        except Malformed:
            self.counters.malformed += 1
            return
        self.counters.referee_packets += 1
        ours, theirs = self.options.color, other_team(self.options.color)
        infos = {BLUE: message.blue, YELLOW: message.yellow}
        self.score = {ours: infos[ours].score, theirs: infos[theirs].score}
        self.goalkeeper = infos[ours].goalkeeper
        if message.HasField("blue_team_on_positive_half"):
            ours_positive = message.blue_team_on_positive_half == (ours == BLUE)
            d = -1.0 if ours_positive else 1.0
            if d != self.view.d:  # the sides changed: what was seen is in the other frame
                self.view.d = d
                self.view.restart(message.packet_timestamp / 1e6)
        if self.referee.take(message):
            name = Referee.Command.Name(message.command)
            self.counters.referee_commands[name] = self.counters.referee_commands.get(name,
                                                                                      0) + 1
            if message.command == Referee.STOP:  # the world may have put things back
                self.counters.restarts += 1
                self.view.restart(self.referee.since)
                for agent in self.agents:
                    agent.restart(self.referee.since)

    def _take_vision(self, data: bytes) -> SSL_DetectionFrame | None:
        """A wrapper packet: the geometry taken, the detection frame returned if it is new."""
        try:
            wrapper = parse(SSL_WrapperPacket, data)
        except Malformed:
            self.counters.malformed += 1
            return None
        if not wrapper.HasField("detection") and not wrapper.HasField("geometry"):
            self.counters.foreign += 1
            return None
        self.counters.vision_packets += 1
        if wrapper.HasField("geometry"):
            self.counters.geometry_packets += 1
            size = wrapper.geometry.field
            if (size.field_length, size.field_width) != self._geometry:
                self._geometry = (size.field_length, size.field_width)
                field = field_from_geometry(wrapper.geometry, self.config.field)
                self.view.geometry = FieldGeometry(field)
        if not wrapper.HasField("detection"):
            return None
        detection = wrapper.detection
        last = self._cameras.get(detection.camera_id)
        if last is not None and detection.t_capture <= last.t_capture:
            self.counters.late += 1  # this camera sent a newer image already
            return None
        self._cameras[detection.camera_id] = detection
        # a camera's image of a moment already played joins the next merge
        return detection if detection.t_capture > self._taken else None

    # -- one frame
    def _play(self, latest: SSL_DetectionFrame) -> None:
        """Every camera's frame of this moment merged, the world model updated, and every
        robot's cycle; one command packet for the team."""
        window = 1.5 * self.config.frame_time
        frames = [f for f in self._cameras.values() if latest.t_capture - f.t_capture < window]
        merged = merge_cameras(frames, self.options.players, self._shirts())
        self.counters.unknown_robots += merged.unknown_robots
        self._taken = latest.t_capture
        now = latest.t_sent
        view = self.view
        view.update(merged.packet, now)
        ball = view.seen_ball()
        self.referee.watch_ball(None if ball is None else (ball.point.x, ball.point.y), now)
        if self.options.league != "paper":  # the paper's rules perceive no state of play
            view.referee(self.referee.kind, self.referee.team)
        ours, theirs = self.score[self.options.color], self.score[other_team(self.options.color)]
        actions: dict[int, Command] = {}
        steps, records = [], []
        keep = self._outputs is not None
        for agent in self.agents:
            step = agent.step(ours, theirs)
            actions[agent.number] = step.action
            steps.append(step)
            if keep:
                records.append(self.records.record(self._frame, now, agent.name,
                                                   agent.agent.program, step))
        if self._outputs is not None:
            self._outputs.frame(FrameReport(
                self._frame, now, (), tuple(steps), tuple(a.name for a in self.agents),
                self._believed_world(now), merged.packet, tuple(records)))
        self._frame += 1
        self.counters.frames += 1
        self._send(actions, now)

    def _believed_world(self, now: float) -> WorldState:
        """The field as the team sees it (for the recording, which draws a world): the ball
        and each of its robots where its world model has them, in the field's frame."""
        view, d = self.view, self.view.d
        ball = view.seen_ball()
        ball_pose = Pose(0.0, 0.0, 0.0) if ball is None else \
            Pose(d * ball.point.x, d * ball.point.y, 0.0)
        robots = []
        for agent in self.agents:
            seen = view.seen_robot((self.options.color, agent.number))
            pose = self._poses.get(agent.number, Pose(0.0, 0.0, 0.0))
            if seen is not None:
                theta = seen.theta if d > 0 else wrap_angle(seen.theta + math.pi)
                pose = self._poses[agent.number] = Pose(d * seen.point.x, d * seen.point.y,
                                                        theta)
            robots.append(RobotState(self.options.color, agent.number, pose))
        return WorldState(now, self._frame, ball_pose, tuple(robots))

    def _send(self, actions: dict[int, Command], now: float) -> None:
        wheel_base = self._wheel_base
        commands: dict[int, OmniCommand] = {}
        for number, action in actions.items():
            commands[self._robot_id(number)] = action if isinstance(action, OmniCommand) \
                else basic_velocity(action, wheel_base)
        protocol, to = self.options.commands
        data = grsim_packet(self.options.color, commands, now) if protocol == "grsim" \
            else robot_control(commands)
        if send(self._out, data, to):
            self.counters.command_packets += 1

    def _stop_robots(self) -> None:
        """Every robot stopped, unasked (stamped 0: it answers no vision frame)."""
        stop: Command = OMNI_STOP if self.options.league != "paper" else STOP
        self._send({agent.number: stop for agent in self.agents}, 0.0)

    # -- the loop
    def run(self, trace: Path | None = None, record: Path | None = None) -> None:
        """Play until the referee's POST_GAME (or a signal); the trace and the recording
        (rerun) are those of a match, the recording's field as the team saw it."""
        if trace is not None or record is not None:
            self._outputs = MatchOutputs()
            recording = None if record is None else RecordingSpec(
                record, self.config, tuple(a.name for a in self.agents),
                f"{Path(self.options.team).name}-{self.options.color}")
            self._outputs.open(self.text, trace, self.trace_header() if trace else None,
                               recording, batch_frames=1)
        frame_time = self.config.frame_time
        o = self.options
        print(f"bdi team: {o.team} as {o.color} ready ({o.endpoints})", file=sys.stderr,
              flush=True)
        self._stop_robots()  # a team that starts stops its robots (and says it is there)
        with stopped_by_signals(self.stop):
            self._loop(frame_time)

    def _loop(self, frame_time: float) -> None:
        try:
            while not self._stopping and not self.referee.finished:
                select.select(self._sockets(), [], [], frame_time)
                for data, _ in drain(self._referee) if self._referee is not None else ():
                    self._take_referee(data)
                newest = None
                for data, _ in drain(self._vision):
                    detection = self._take_vision(data)
                    if detection is not None and (newest is None or
                                                  detection.t_capture > newest.t_capture):
                        newest = detection
                wall = time.monotonic()
                if newest is not None:
                    self._heard = wall
                    self._in_outage = False
                    self._play(newest)
                elif self._taken < 0:
                    self._stop_robots()  # no frame yet: stopped, and saying it is there
                elif wall - self._heard > self.options.watchdog:  # an outage
                    if not self._in_outage:
                        self._in_outage = True
                        self.counters.outages += 1
                    self._stop_robots()
            self._stop_robots()
        finally:
            try:
                if self._outputs is not None:
                    self._outputs.close()
            finally:
                self.close()

    def stop(self) -> None:
        """End the loop at its next turn (its robots stopped, its files closed)."""
        self._stopping = True

    def _sockets(self) -> list[socket.socket]:
        """What is listened to: the vision group, and the referee's if there is one."""
        return [self._vision] if self._referee is None else [self._vision, self._referee]

    def close(self) -> None:
        for sock in (*self._sockets(), self._out):
            sock.close()
        self.watchdog.close()

    def trace_header(self) -> dict[str, Any]:
        o = self.options
        return {"trace": "bdi team", "league": o.league, "team": o.team, "color": o.color,
                "players": o.players, "vision": str(o.vision), "referee": str(o.referee or "none"),
                "commands": f"{o.commands[0]}://{o.commands[1]}",
                "agents": {a.name: list(a.agent.program.files) for a in self.agents},
                "sources": {a.name: source_hashes(a.agent.program) for a in self.agents},
                "engine": engine_fingerprint()}

    def summary(self, wall: float) -> str:
        o, c = self.options, self.counters
        ours, theirs = o.color, other_team(o.color)
        lines = [f"bdi team: {o.team} as {o.color} ({o.league}), {o.endpoints}",
                 f"Score (the referee's): {ours} {self.score[ours]} - {self.score[theirs]} "
                 f"{theirs}",
                 f"Ran {wall:.1f} s: {c.frames} vision frames deliberated, "
                 f"{c.command_packets} command packets sent",
                 f"Packets: vision {c.vision_packets} (geometry {c.geometry_packets}), "
                 f"referee {c.referee_packets}; malformed {c.malformed}, foreign {c.foreign}, "
                 f"late {c.late}; unknown robots {c.unknown_robots}",
                 f"Vision outages: {c.outages}; restarts: {c.restarts}",
                 "Referee commands: " + (", ".join(f"{k} {v}" for k, v in
                                                    sorted(c.referee_commands.items()))
                                         or "none"),
                 "",
                 f"{'agent':10} {'role':22} {'cycles':>7} {'solved':>7} {'overruns':>8} "
                 f"{'p50 ms':>7} {'p99 ms':>7}"]
        for agent, path in zip(self.agents, self.roles, strict=True):
            every = summarize(agent.counters.latencies_ms)
            lines.append(f"{agent.name:10} {path.stem:22} {agent.counters.cycles:7} "
                         f"{agent.deliberator.stats.solved:7} {agent.counters.overruns:8} "
                         f"{every.median_ms:7.3f} {every.p99_ms:7.3f}")
        return "\n".join(lines) + "\n"


def play_team(options: TeamOptions, out: Path | None = None, record: Path | None = None,
              ) -> str:
    """Run a team client to the end; its summary (also written to ``out``/summary.txt, with
    the trace in ``out``/trace.jsonl.gz), and a rerun recording to ``record`` if given."""
    client = TeamClient(options)
    start = time.monotonic()
    client.run(out / "trace.jsonl.gz" if out is not None else None, record)
    text = client.summary(time.monotonic() - start)
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        (out / "summary.txt").write_text(text)
    return text
