"""Matches: two teams of agents on the simulated field, deliberating every vision frame.

Each robot gets its own agent (one grounded clingo Control, solved every frame). The loop is a
table of contents: the camera and the referee (one ``Simulation.step_frame``), restarts, every
team's world model, every robot's cycle (sense, deliberate, act), its action sent through the
command server. What a frame did is a ``FrameReport``, which the match's outputs take and
nothing else (outputs.py: the trace and the recording, written by a process of their own).
"""

from __future__ import annotations

import time
from collections import Counter
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from soccersim import BLUE, YELLOW, Simulation, league
from soccersim.config import WorldConfig
from soccersim.frame import other_team
from soccersim.packets import VisionPacket
from soccersim.referee import Event, SslReferee
from soccersim.world import WorldState

from .. import paths
from ..compiler import DEFAULT_GROUND_LIMIT, CompiledAgent, compile_agent, engine_fingerprint
from ..engine import SolveWatchdog
from ..engine.budget import Budget, ConflictBudget, WallClockBudget
from ..engine.results import Deliberation
from ..executive.agent import RobotAgent, Step
from ..executive.omni_plans import OMNI_PLAN_TYPES
from ..executive.pacing import CommandPacer
from ..executive.sensorial import LEAGUE_SENSORIAL, SensorialConfig, TeamView
from ..executive.tracker import ObjectTracker
from ..language.sources import content_hash
from ..latency import summarize
from ..progress import bar
from ..symbols import SymbolText
from .faults import Faults, StallFault
from .outputs import BATCH_FRAMES, MatchOutputs, RecordingSpec
from .statistics import StatisticsCollector
from .summary import AgentSummary, MatchResult
from .teams import relative, team_roles
from .trace import StepRecords, source_hashes

#: what one deliberation adds to an agent's counters: its justified desires, and the plan
#: selected with its desire (None: nothing selected)
Counted = tuple[tuple[str, ...], tuple[str, str] | None]


@dataclass
class MatchOptions:
    blue: str = "paper"
    yellow: str = "baseline"
    #: the league (soccersim.leagues): paper, or ssl-b (the Small Size League's Division B)
    league: str = "paper"
    seed: int = 0
    halves: int = 2
    half_seconds: float = 300.0
    players: int = 4
    realtime: bool = False
    reuse_models: bool = True  # skip the solve for a percept and running plan solved lately
    world: WorldConfig | None = None
    sensorial: SensorialConfig | None = None
    faults: Faults = field(default_factory=Faults)
    #: the budget of one deliberation cycle (specs/executive.md, "Time budget"): a wall-clock
    #: one in ms, or one in clasp conflicts (0: unbounded). By default a simulated match has
    #: DEFAULT_CONFLICTS (deterministic), a real-time one a vision frame of the wall clock.
    budget_ms: float | None = None
    budget_conflicts: int | None = None
    #: the most ground rules grounding one agent may produce
    ground_limit: int | None = DEFAULT_GROUND_LIMIT

    def budget(self, frame_seconds: float) -> Budget | None:
        """The budget each agent gets."""
        if self.budget_ms is not None:
            return WallClockBudget(self.budget_ms / 1000.0) if self.budget_ms > 0 else None
        if self.budget_conflicts is not None:
            return ConflictBudget(self.budget_conflicts) if self.budget_conflicts > 0 else None
        if self.realtime:
            return WallClockBudget(frame_seconds)
        return ConflictBudget(DEFAULT_CONFLICTS)


def match_world(base: WorldConfig, faults: Faults, players: int, halves: int,
                half_seconds: float) -> WorldConfig:
    """A league's world with a match's faults, its robots a side and its length."""
    world = faults.world(base)
    return world.with_(match=replace(world.match, players=players, halves=halves,
                                     half_seconds=half_seconds))


#: The agents this process compiled, by their files and ground limit, with the content hash
#: of every file each was read from: a process that plays many matches (a tournament's
#: worker) reads and checks a role once, and again only when one of its files changed.
_COMPILED: dict[tuple[tuple[str, ...], int | None], tuple[CompiledAgent, dict[str, str]]] = {}


def compiled_role(files: list[str], ground_limit: int | None) -> CompiledAgent:
    """compile_agent(files), remembered while the content of every file it read is the same."""
    key = (tuple(files), ground_limit)
    known = _COMPILED.get(key)
    if known is not None and all(content_hash(path) == digest
                                 for path, digest in known[1].items()):
        return known[0]
    agent = compile_agent(files, ground_limit=ground_limit)
    _COMPILED[key] = (agent, {path: content_hash(path) for path in agent.program.sources})
    return agent


def compile_roles(roles: list[Path], league_name: str, ground_limit: int | None,
                  ) -> dict[Path, CompiledAgent]:
    """Each role file compiled once, with what its league adds to the percept's vocabulary
    (a league other than the paper's: asp/executive/LEAGUE.lp)."""
    interface = [relative(paths.EXECUTIVE_DIR / f"{league_name}.lp")] \
        if league_name != "paper" else []
    compiled: dict[Path, CompiledAgent] = {}
    for path in roles:
        if path not in compiled:
            compiled[path] = compiled_role([relative(path), *interface], ground_limit)
    return compiled


#: The conflict budget of a simulated match's cycle. The shipped agents need no conflict at all
#: (their stable model is found by propagation alone: a budget of 1 gives the same match); clasp
#: worked through about 76,000 conflicts a second on a small hard problem on this machine, so
#: this is about 13 ms of search, under half a vision frame (specs/executive.md).
DEFAULT_CONFLICTS = 1000


@dataclass(frozen=True)
class FrameReport:
    """One frame of a match: the true world, what the camera published and the referee saw,
    and each robot's step (in the order of ``Match.agents``), with the trace's record of each
    when the match is traced or recorded."""

    index: int
    time: float
    events: tuple[Event, ...]
    steps: tuple[Step, ...]
    agents: tuple[str, ...]
    world: WorldState
    packet: VisionPacket | None = None
    records: tuple[dict[str, Any], ...] = ()


class Match:
    """Two teams on the simulated field. ``step`` plays one vision frame: the camera, then for
    every robot one deliberative cycle and one plan step, its action sent through the command
    server. Tests set a situation with ``place`` and step it; ``run`` plays to the end."""

    def __init__(self, options: MatchOptions, beliefs: bool = False) -> None:
        """``beliefs``: every agent reads its actual beliefs every cycle (a recording shows
        them; it costs time)."""
        self.options = options
        ssl = options.league != "paper"
        self.config = match_world(options.world or league(options.league), options.faults,
                                  options.players, options.halves, options.half_seconds)
        self.roles = {team: team_roles(name, options.players)
                      for team, name in ((BLUE, options.blue), (YELLOW, options.yellow))}
        compiled = compile_roles(
            [path for files in self.roles.values() for path in files], options.league,
            options.ground_limit)
        self.sim = Simulation(self.config, seed=options.seed)
        sensorial = options.sensorial or LEAGUE_SENSORIAL[options.league]
        # both teams watch the same camera: one tracker (when the league needs one) serves
        # both views, each taking its tracks in its own frame
        tracker = None if sensorial.tracker is None else ObjectTracker(sensorial.tracker)
        self.views = {team: TeamView(team, self.config.field, options.players, sensorial,
                                     tracker)
                      for team in (BLUE, YELLOW)}
        link = self.config.command
        budget = options.budget(self.config.frame_time)
        self.watchdog = SolveWatchdog() if isinstance(budget, WallClockBudget) else None
        self.agents = [
            RobotAgent(team, n, compiled[path], self.views[team],
                       pacer=CommandPacer(link.max_rate, keepalive=link.watchdog / 2),
                       reuse_models=options.reuse_models, budget=budget,
                       watchdog=self.watchdog, beliefs=beliefs,
                       plans=OMNI_PLAN_TYPES if ssl else None)
            for team in (BLUE, YELLOW) for n, path in enumerate(self.roles[team])]
        self.names = tuple(a.name for a in self.agents)
        #: the stall faults installed, by agent
        self.stalls: dict[str, StallFault] = {}
        for agent in self.agents:
            share = options.faults.stall_share(agent.team, agent.number)
            if share > 0:
                rng = np.random.default_rng([options.seed, 0x57A1, agent.team == BLUE,
                                             agent.number])
                self.stalls[agent.name] = fault = StallFault(share, rng)
                fault.install(agent)
        self.events: list[Event] = list(self.sim.start_events)
        #: per agent, the last deliberation counted and what it adds to the counters (its
        #: justified desires, and the plan selected with its desire)
        self._counted: dict[str, tuple[Deliberation, Counted]] = {}
        #: per agent, how many cycles each of those added (the counters are made from it)
        self._tally = {a.name: Counter[Counted]() for a in self.agents}
        #: what the trace and the recorder print of each symbol, remembered
        self.text = SymbolText()
        #: the trace's lines of each frame's steps, made only when ``keep_records``
        self.records = StepRecords(self.text)
        self.keep_records = False
        self.statistics = StatisticsCollector(self.config)

    def close(self) -> None:
        if self.watchdog is not None:
            self.watchdog.close()

    def agent(self, team: str, number: int) -> RobotAgent:
        return next(a for a in self.agents if a.team == team and a.number == number)

    def place(self, team: str, number: int, x: float, y: float, theta: float) -> None:
        self.sim.world.place_robot(team, number, x, y, theta)

    def place_ball(self, x: float, y: float, vx: float = 0.0, vy: float = 0.0) -> None:
        self.sim.world.place_ball(x, y, vx, vy)

    # -- one frame
    def step(self) -> FrameReport:
        sim = self.sim
        self._inject_world_faults()
        frame = sim.step_frame()
        self.events.extend(frame.events)
        self._restart(frame.events, frame.time)
        for view in self.views.values():
            view.update(frame.packet, frame.time)
            if frame.game_state is not None:
                view.referee(frame.game_state.kind, frame.game_state.team)
        score = sim.score
        steps = []
        for agent in self.agents:
            step = agent.step(score[agent.team], score[other_team(agent.team)])
            steps.append(step)
            if step.commanded:
                sim.send(agent.team, agent.number, step.action)
            self._count(agent, step)
        records: tuple[dict[str, Any], ...] = ()
        if self.keep_records:
            record = self.records.record
            records = tuple(record(frame.index, frame.time, a.name, a.agent.program, s)
                            for a, s in zip(self.agents, steps, strict=True))
        report = FrameReport(frame.index, frame.time, frame.events, tuple(steps), self.names,
                             frame.state, frame.packet, records)
        self.statistics.observe(report)
        return report

    def _inject_world_faults(self) -> None:
        for team, number, at in self.options.faults.unresponsive:
            if self.sim.time >= at:
                self.sim.disable(team, number)

    def _restart(self, events: tuple[Event, ...], now: float) -> None:
        """At a kick-off or a stuck-ball restart the referee moved everything: every team
        forgets what its camera saw before, every robot forgets its plan."""
        restarts = [e.time for e in events if e.kind in ("kickoff", "stuck", "out")]
        if not restarts:
            return
        for view in self.views.values():
            view.restart(restarts[-1])
        for agent in self.agents:
            agent.restart(now)

    def _count(self, agent: RobotAgent, step: Step) -> None:
        if step.cycle is None:
            return
        d = step.cycle.deliberation
        last = self._counted.get(agent.name)
        if last is None or not last[0].same_steps(d):  # a reused model counts the same
            desires = tuple(j.desire.name for j in d.justified)
            chosen = None
            if d.selected is not None:
                rule = agent.agent.program.rule(d.selected.rule)
                chosen = (d.selected.plan.name, rule.desire_name)
            last = self._counted[agent.name] = (d, (desires, chosen))
        self._tally[agent.name][last[1]] += 1

    def counters(self, name: str) -> tuple[Counter[str], Counter[str], Counter[str]]:
        """An agent's cycles so far in which each desire was justified, each plan selected
        and each desire's intention selected (in the order they first came)."""
        justified, selected, intended = Counter[str](), Counter[str](), Counter[str]()
        for (desires, chosen), cycles in self._tally[name].items():
            for desire in desires:
                justified[desire] += cycles
            if chosen is not None:
                selected[chosen[0]] += cycles
                intended[chosen[1]] += cycles
        return justified, selected, intended

    # -- the whole match
    def run(self, outputs: MatchOutputs | None = None, progress: bool = False) -> MatchResult:
        """Play to the end. ``outputs`` (opened: outputs.py) writes the trace and the
        recording, each frame handed to it after the step; with ``progress``, a bar on standard
        error (when it is a terminal) counts the simulated seconds."""
        self.keep_records = outputs is not None
        sim = self.sim
        o = self.options
        meter = bar(o.halves * o.half_seconds, f"{o.blue} v {o.yellow}, seed {o.seed}",
                    unit="s", quiet=not progress)
        start = time.perf_counter()
        try:
            while not sim.finished:
                report = self.step()
                meter.update(self.config.frame_time)
                if report.events:
                    meter.set_postfix_str("{blue}-{yellow}".format(**sim.score), refresh=False)
                if outputs is not None:
                    outputs.frame(report)
                if self.options.realtime:
                    lag = report.time - (time.perf_counter() - start)
                    if lag > 0:
                        time.sleep(lag)
        finally:
            meter.close()
            self.close()
            if outputs is not None:
                outputs.close()  # what was played is written, a stopped match's too
        return self.result(time.perf_counter() - start)

    def trace_header(self) -> dict[str, Any]:
        """The first line of a trace: what was played, each agent's rule files, and the content
        of every file they read and of the engine (so that `bdi explain` can tell whether the
        files on disk are still those the match was played with)."""
        o = self.options
        files = {a.name: list(a.agent.program.files) for a in self.agents}
        header: dict[str, Any] = {
            "trace": "bdi match", "blue": o.blue, "yellow": o.yellow, "seed": o.seed,
            "halves": o.halves, "half_seconds": o.half_seconds, "players": o.players,
            "faults": o.faults.describe(), "agents": files,
            "sources": {a.name: source_hashes(a.agent.program) for a in self.agents},
            "engine": engine_fingerprint()}
        if o.league != "paper":  # the paper league's traces stay as they were
            header = {"trace": "bdi match", "league": o.league, **header}
        return header

    def result(self, wall: float) -> MatchResult:
        sim = self.sim
        summaries = []
        paths_in_order = [p for t in (BLUE, YELLOW) for p in self.roles[t]]
        for agent, path in zip(self.agents, paths_in_order, strict=True):
            stall = self.stalls.get(agent.name)
            counters = {"cycles": agent.counters.cycles,
                        "inadmissible": agent.counters.inadmissible,
                        "overruns": agent.counters.overruns,
                        "stalls": stall.stalled if stall is not None else 0,
                        **agent.planner.counters.__dict__}
            every = summarize(agent.counters.latencies_ms)
            solved = summarize(agent.counters.solve_latencies_ms)
            stats = agent.deliberator.stats
            justified, selected, intended = self.counters(agent.name)
            summaries.append(AgentSummary(
                agent.name, path.stem, agent.counters.cycles, stats.solved, stats.reused,
                every.median_ms, every.p99_ms, solved.median_ms, solved.p99_ms,
                justified, selected, counters, intended))
        counters = sim.counters()
        referee = sim.referee
        fouls = ({team: dict(kinds) for team, kinds in referee.fouls.items()}
                 if isinstance(referee, SslReferee) else None)
        return MatchResult(
            sim.score, list(self.events), summaries, sim.frame, sim.time, wall,
            counters["commands"], counters["vision"],
            {BLUE: self.options.blue, YELLOW: self.options.yellow},
            self.options.faults.describe(), self.statistics.stats, self.options.league, fouls)


def play(options: MatchOptions, trace: Path | None = None, record: Path | None = None,
         viewer: bool = False, progress: bool = False) -> MatchResult:
    """Play a whole match; ``trace`` writes its trace, ``record`` a rerun recording (and
    ``viewer`` streams it), both by a writer process started before the agents are compiled;
    ``progress`` shows a progress bar on a terminal."""
    outputs = MatchOutputs() if trace is not None or record is not None else None
    try:
        match = Match(options, beliefs=record is not None)
        if outputs is not None:
            recording = None if record is None else RecordingSpec(
                record, match.config, match.names,
                recording_id(options.blue, options.yellow, options.seed), viewer,
                flush_frames=30 if options.realtime else 300)
            outputs.open(match.text, trace, match.trace_header() if trace else None, recording,
                         batch_frames=1 if options.realtime else BATCH_FRAMES)
    except BaseException:
        if outputs is not None:
            outputs.abandon()
        raise
    return match.run(outputs, progress)


def recording_id(blue: str, yellow: str, seed: int) -> str:
    """The recording's id in rerun: the teams and the seed."""
    return f"{Path(blue).name}-vs-{Path(yellow).name}-seed{seed}"
