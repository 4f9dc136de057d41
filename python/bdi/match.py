"""Matches: two teams of agents on the simulated field, deliberating every vision frame.

A team is a folder (``asp/teams/<team>/``) whose ``roles/<number>-<role>.lp`` files are its
agents, one per shirt number from 0 (the goalkeeper); each includes the team's shared files.
Each robot gets its own agent: one grounded clingo Control, solved every frame.
"""

from __future__ import annotations

import gzip
import io
import json
import re
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, BinaryIO

import numpy as np

from soccersim import BLUE, YELLOW, Simulation
from soccersim.config import MatchConfig, WorldConfig
from soccersim.packets import VisionPacket
from soccersim.referee import Event

from . import paths
from .compiler import CompiledAgent, compile_agent
from .engine import SolveWatchdog, symbol_text
from .errors import BdiError
from .executive.agent import CommandPacer, RobotAgent, Step
from .executive.sensorial import SensorialConfig, TeamView
from .faults import Faults
from .latency import summarize
from .report import deliberation_json

if TYPE_CHECKING:
    from .recording import Recorder

_ROLE = re.compile(r"^(\d+)-[\w-]+\.lp$")


def team_folder(team: str) -> Path:
    path = Path(team)
    if not path.is_dir():
        path = paths.TEAMS_DIR / team
    if not (path / "roles").is_dir():
        known = ", ".join(sorted(p.name for p in paths.TEAMS_DIR.iterdir() if p.is_dir()
                                 and (p / "roles").is_dir()))
        raise BdiError.single("team", f"no team '{team}': a team is a folder with roles/"
                                      f"<number>-<role>.lp files (shipped: {known})")
    return path


def team_roles(team: str, players: int) -> list[Path]:
    """The role files of a team for shirt numbers 0 .. players-1."""
    folder = team_folder(team) / "roles"
    roles: dict[int, Path] = {}
    for path in sorted(folder.glob("*.lp")):
        match = _ROLE.match(path.name)
        if match:
            roles[int(match.group(1))] = path
    missing = [n for n in range(players) if n not in roles]
    if missing:
        raise BdiError.single("team", f"team '{team}' has no role for shirt number(s) "
                                      f"{', '.join(map(str, missing))} in {folder}")
    return [roles[n] for n in range(players)]


def _relative(path: Path) -> str:
    try:
        return str(path.relative_to(Path.cwd()))
    except ValueError:
        return str(path)


@dataclass
class MatchOptions:
    blue: str = "paper"
    yellow: str = "baseline"
    seed: int = 0
    halves: int = 2
    half_seconds: float = 300.0
    players: int = 4
    realtime: bool = False
    reuse_unchanged: bool = True  # skip the solve when percept and running plan are unchanged
    world: WorldConfig | None = None
    sensorial: SensorialConfig | None = None
    faults: Faults = field(default_factory=Faults)
    #: the time budget of one deliberation, in ms (None: one vision frame; 0: unbounded)
    budget_ms: float | None = None


@dataclass
class AgentSummary:
    name: str
    role: str
    cycles: int
    solved: int
    reused: int
    median_ms: float  # every cycle, reused ones included
    p99_ms: float
    solve_median_ms: float  # the cycles that solved
    solve_p99_ms: float
    justified: Counter[str]
    selected: Counter[str]
    counters: dict[str, int]
    #: per desire, the cycles in which the selected plan came from one of its intention rules
    #: ("reaction" for reactive rules)
    intended: Counter[str] = field(default_factory=Counter)


@dataclass
class MatchResult:
    score: dict[str, int]
    events: list[Event]
    agents: list[AgentSummary]
    frames: int
    simulated_seconds: float
    wall_seconds: float
    commands: dict[str, int]
    vision: dict[str, int]
    teams: dict[str, str] = field(default_factory=dict)
    faults: str = "none"

    @property
    def speed(self) -> float:
        return self.simulated_seconds / self.wall_seconds if self.wall_seconds else 0.0

    def winner(self) -> str | None:
        if self.score[BLUE] == self.score[YELLOW]:
            return None
        return BLUE if self.score[BLUE] > self.score[YELLOW] else YELLOW


class TraceWriter:
    """One JSON object per cycle and agent (``.gz`` names are gzip-compressed)."""

    def __init__(self, path: Path) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        # closed by close(): the writer lives as long as the match
        raw: BinaryIO = (gzip.open(path, "wb") if path.suffix == ".gz"  # type: ignore[assignment]  # noqa: SIM115
                         else open(path, "wb"))  # noqa: SIM115
        self.out = io.TextIOWrapper(raw, encoding="utf-8")

    def write(self, record: dict[str, Any]) -> None:
        self.out.write(json.dumps(record, separators=(",", ":")) + "\n")

    def close(self) -> None:
        self.out.close()


def trace_record(frame: int, now: float, agent: RobotAgent, step: Step) -> dict[str, Any]:
    cycle = step.cycle
    record: dict[str, Any] = {
        "frame": frame, "time": round(now, 4), "agent": agent.name,
        "cycle": agent.counters.cycles,
        "percept": sorted(symbol_text(a) for a in step.percept),
    }
    record["was_running"] = None if step.was_running is None else symbol_text(step.was_running)
    if cycle is not None:
        record.update(deliberation_json(agent.agent.program, cycle.deliberation))
        record["running"] = None if cycle.running is None else symbol_text(cycle.running)
        record["sent"] = cycle.sent
    else:
        record.update({"reaction": None, "justified": [], "applicable": [], "selected": None,
                       "running": None if agent.deliberator.running is None
                       else symbol_text(agent.deliberator.running), "sent": False})
    record["status"] = step.status
    record["action"] = str(step.action)
    record["commanded"] = step.commanded
    if step.problem:
        record["problem"] = step.problem
    return record


Observer = Callable[[int, float, Simulation, list["RobotAgent"], list[Step], tuple[Event, ...]],
                    None]


@dataclass(frozen=True)
class FrameReport:
    """One frame of a match: what the referee saw, and each agent's step."""

    index: int
    time: float
    events: tuple[Event, ...]
    steps: tuple[Step, ...]
    packet: VisionPacket | None = None


class Match:
    """Two teams on the simulated field. ``step`` plays one vision frame: the camera, then for
    every robot one deliberative cycle and one plan step, its action sent through the command
    server. Tests set a situation with ``place`` and step it; ``run`` plays to the end."""

    def __init__(self, options: MatchOptions) -> None:
        self.options = options
        base = options.faults.world(options.world or WorldConfig())
        self.config = base.with_(match=MatchConfig(
            players=options.players, halves=options.halves, half_seconds=options.half_seconds,
            stuck_seconds=base.match.stuck_seconds, stuck_distance=base.match.stuck_distance))
        self.roles = {team: team_roles(name, options.players)
                      for team, name in ((BLUE, options.blue), (YELLOW, options.yellow))}
        compiled: dict[Path, CompiledAgent] = {}
        for files in self.roles.values():
            for path in files:
                if path not in compiled:
                    compiled[path] = compile_agent([_relative(path)])
        self.sim = Simulation(self.config, seed=options.seed)
        self.views = {team: TeamView(team, self.config.field, options.players,
                                     options.sensorial) for team in (BLUE, YELLOW)}
        link = self.config.command
        budget_ms = options.budget_ms
        if budget_ms is None:
            budget_ms = 1000.0 * self.config.frame_time
        budget = budget_ms / 1000.0 if budget_ms > 0 else None
        self.watchdog = SolveWatchdog() if budget is not None else None
        self.agents = [
            RobotAgent(team, n, compiled[path], self.views[team], options.reuse_unchanged,
                       CommandPacer(link.max_rate, keepalive=link.watchdog / 2),
                       budget, self.watchdog, self._stall(team, n))
            for team in (BLUE, YELLOW) for n, path in enumerate(self.roles[team])]
        self.events: list[Event] = list(self.sim.start_events)
        self.justified = {a.name: Counter[str]() for a in self.agents}
        self.selected = {a.name: Counter[str]() for a in self.agents}
        self.intended = {a.name: Counter[str]() for a in self.agents}
        #: (agent, rule index) -> the desire that rule achieves, for ``intended``
        self._desires: dict[tuple[str, int], str] = {}

    def _stall(self, team: str, number: int) -> tuple[float, np.random.Generator] | None:
        share = self.options.faults.stall_share(team, number)
        if share <= 0:
            return None
        rng = np.random.default_rng([self.options.seed, 0x57A1, team == BLUE, number])
        return share, rng

    def _desire_of(self, agent: RobotAgent, rule: int) -> str:
        """The name of the desire an intention rule achieves ("reaction" for a reactive rule),
        printed from the rule's AST once per rule rather than every cycle."""
        key = (agent.name, rule)
        name = self._desires.get(key)
        if name is None:
            goal = agent.agent.program.rule(rule).goal
            name = self._desires[key] = "reaction" if goal is None else str(goal).split("(")[0]
        return name

    def close(self) -> None:
        if self.watchdog is not None:
            self.watchdog.close()

    def agent(self, team: str, number: int) -> RobotAgent:
        return next(a for a in self.agents if a.team == team and a.number == number)

    def place(self, team: str, number: int, x: float, y: float, theta: float) -> None:
        self.sim.world.place_robot(team, number, x, y, theta)

    def place_ball(self, x: float, y: float, vx: float = 0.0, vy: float = 0.0) -> None:
        self.sim.world.place_ball(x, y, vx, vy)

    def step(self) -> FrameReport:
        sim = self.sim
        for team, number, at in self.options.faults.unresponsive:
            if sim.world.time >= at:
                sim.commands.disabled.add((team, number))
        frame = sim.step_frame()
        self.events.extend(frame.events)
        restarts = [e.time for e in frame.events if e.kind in ("kickoff", "stuck")]
        if restarts:
            for view in self.views.values():
                view.restart(restarts[-1])
            for agent in self.agents:
                agent.restart(frame.time)
        score = sim.referee.score
        for view in self.views.values():
            view.update(frame.packet, frame.time)
        steps = []
        for agent in self.agents:
            other = YELLOW if agent.team == BLUE else BLUE
            step = agent.step(score[agent.team], score[other])
            steps.append(step)
            if step.commanded:
                sim.send(agent.team, agent.number, step.action)
            if step.cycle is not None:
                d = step.cycle.deliberation
                for j in d.justified:
                    self.justified[agent.name][j.desire.name] += 1
                if d.selected is not None:
                    self.selected[agent.name][d.selected.plan.name] += 1
                    self.intended[agent.name][self._desire_of(agent, d.selected.rule)] += 1
        return FrameReport(frame.index, frame.time, frame.events, tuple(steps), frame.packet)

    def run(self, trace: Path | None = None, observer: Observer | None = None,
            recorder: Recorder | None = None) -> MatchResult:
        """Play to the end. A recorder (bdi.recording) is called only when one is given."""
        writer = TraceWriter(trace) if trace else None
        if writer:
            writer.write(self.trace_header())
        sim = self.sim
        start = time.perf_counter()
        try:
            while not sim.finished:
                report = self.step()
                if writer:
                    for agent, step in zip(self.agents, report.steps, strict=True):
                        writer.write(trace_record(report.index, report.time, agent, step))
                if recorder is not None:
                    recorder.observe(self, report)
                if observer:
                    observer(report.index, report.time, sim, self.agents, list(report.steps),
                             report.events)
                if self.options.realtime:
                    lag = report.time - (time.perf_counter() - start)
                    if lag > 0:
                        time.sleep(lag)
        finally:
            self.close()
            if writer:
                writer.close()
            if recorder is not None:
                recorder.close()
        return self.result(time.perf_counter() - start)

    def trace_header(self) -> dict[str, Any]:
        """The first line of a trace: what was played, and each agent's rule files."""
        o = self.options
        files = {a.name: list(a.agent.program.files) for a in self.agents}
        return {"trace": "bdi match", "blue": o.blue, "yellow": o.yellow, "seed": o.seed,
                "halves": o.halves, "half_seconds": o.half_seconds, "players": o.players,
                "faults": o.faults.describe(), "agents": files}

    def result(self, wall: float) -> MatchResult:
        sim = self.sim
        summaries = []
        paths_in_order = [p for t in (BLUE, YELLOW) for p in self.roles[t]]
        for agent, path in zip(self.agents, paths_in_order, strict=True):
            counters = {k: v for k, v in agent.counters.__dict__.items() if isinstance(v, int)}
            every = summarize(agent.counters.latencies_ms)
            solved = summarize(agent.counters.solve_latencies_ms)
            summaries.append(AgentSummary(
                agent.name, path.stem, agent.counters.cycles, agent.deliberator.solved,
                agent.deliberator.reused, every.median_ms, every.p99_ms, solved.median_ms,
                solved.p99_ms, self.justified[agent.name], self.selected[agent.name], counters,
                self.intended[agent.name]))
        totals = sim.commands.totals()
        return MatchResult(
            dict(sim.referee.score), list(self.events), summaries, sim.frame, sim.world.time,
            wall, dict(totals.__dict__),
            {"frames": sim.vision.frames, "dropped": sim.vision.dropped,
             "missed": sim.vision.missed},
            {BLUE: self.options.blue, YELLOW: self.options.yellow},
            self.options.faults.describe())


def play(options: MatchOptions, trace: Path | None = None,
         observer: Observer | None = None, record: Path | None = None,
         viewer: bool = False) -> MatchResult:
    """Play a whole match; ``record`` writes a rerun recording (and ``viewer`` streams it)."""
    match = Match(options)
    recorder = None
    if record is not None:
        from .recording import Recorder, recording_id  # rerun is loaded only to record

        recorder = Recorder(record, match.config, [a.name for a in match.agents],
                            recording_id(options.blue, options.yellow, options.seed),
                            viewer=viewer, flush_frames=30 if options.realtime else 300)
    return match.run(trace, observer, recorder)


def summary_text(result: MatchResult) -> str:
    lines = []
    b, y = result.teams.get(BLUE, BLUE), result.teams.get(YELLOW, YELLOW)
    lines.append(f"Final score: {b} (blue) {result.score[BLUE]} - {result.score[YELLOW]} {y} "
                 f"(yellow)")
    goals = [e for e in result.events if e.kind == "goal"]
    for e in goals:
        lines.append(f"  goal at {e.time:7.2f} s by {e.team} ({e.detail})")
    restarts = Counter(e.kind for e in result.events)
    lines.append(f"Restarts: {restarts.get('kickoff', 0)} kick-offs, {restarts.get('stuck', 0)}"
                 f" stuck-ball restarts")
    lines.append(f"Played {result.simulated_seconds:.0f} simulated seconds ({result.frames} "
                 f"frames) in {result.wall_seconds:.1f} s: {result.speed:.1f} x real time")
    lines.append("")
    lines.append(f"{'':<10} {'':<17} {'':>7} {'':>7} {'every cycle':>19} "
                 f"{'solved cycles':>19}")
    lines.append(f"{'agent':<10} {'role':<17} {'cycles':>7} {'solved':>7} {'median ms':>10} "
                 f"{'p99 ms':>8} {'median ms':>10} {'p99 ms':>8}")
    for a in result.agents:
        lines.append(f"{a.name:<10} {a.role:<17} {a.cycles:>7} {a.solved:>7} "
                     f"{a.median_ms:>10.3f} {a.p99_ms:>8.3f} "
                     f"{a.solve_median_ms:>10.3f} {a.solve_p99_ms:>8.3f}")
    if result.agents:
        lines.append("(deliberation latency per cycle; a cycle whose percept and running plan "
                     "are the last one's reuses its stable model instead of solving)")
    lines.append("")
    for team in (BLUE, YELLOW):
        agents = [a for a in result.agents if a.name.startswith(team)]
        desires: Counter[str] = Counter()
        intended: Counter[str] = Counter()
        plans: Counter[str] = Counter()
        for a in agents:
            desires.update(a.justified)
            intended.update(a.intended)
            plans.update(a.selected)
        cycles = sum(a.cycles for a in agents) or 1
        lines.append(f"{team} ({result.teams.get(team, team)}): desires justified, in % of the "
                     "team's cycles")
        lines.append("  " + ", ".join(f"{d} {100 * n / cycles:.1f}%"
                                      for d, n in desires.most_common()))
        lines.append(f"{team}: desires whose intention was selected, in % of the team's cycles")
        lines.append("  " + ", ".join(f"{d} {100 * n / cycles:.1f}%"
                                      for d, n in intended.most_common()))
        lines.append(f"{team}: plans selected, in % of the team's cycles")
        lines.append("  " + ", ".join(f"{p} {100 * n / cycles:.1f}%"
                                      for p, n in plans.most_common()))
    c = result.commands
    lines.append("")
    lines.append(f"Faults injected: {result.faults}")
    lines.append(f"Command link: {c['sent']} sent, {c['transmitted']} transmitted, "
                 f"{c['dropped']} dropped, {c['lost']} lost, {c['ignored']} ignored by "
                 f"unresponsive robots, {c['watchdog_stops']} watchdog stops")
    v = result.vision
    lines.append(f"Vision: {v['frames']} frames, {v['dropped']} dropped, {v['missed']} missed "
                 "detections")
    counts = fault_counters(result)
    lines.append("Deliberation: " + ", ".join(
        f"{k.replace('_', ' ')} {counts[k]}"
        for k in ("inadmissible_percepts", "unknown_plans", "overruns", "stalls")))
    return "\n".join(lines)


def fault_counters(result: MatchResult) -> dict[str, int]:
    """Every fault of a match and what it caused, summed over agents."""
    counts = {"vision_frames_dropped": result.vision["dropped"],
              "vision_objects_missed": result.vision["missed"],
              "commands_lost": result.commands["lost"],
              "commands_ignored": result.commands["ignored"],
              "watchdog_stops": result.commands["watchdog_stops"],
              "inadmissible_percepts": 0, "unknown_plans": 0, "overruns": 0, "stalls": 0}
    for a in result.agents:
        counts["inadmissible_percepts"] += a.counters["inadmissible"]
        counts["unknown_plans"] += a.counters["unknown_plans"]
        counts["overruns"] += a.counters["overruns"]
        counts["stalls"] += a.counters["stalls"]
    return counts
