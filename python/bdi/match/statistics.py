"""Soccer statistics of a match, from the true world state (never from the percepts; the
passes played alone read which plan each robot ran): what a coach would count. specs/world.md
("Soccer statistics") defines each one.

* **possession**: the share of the match each team touched the ball last;
* **releases**: a robot *releases* the ball when, having touched it last, the ball gets
  ``RELEASE_DISTANCE`` from it moving at ``RELEASE_SPEED`` or faster. A release whose straight
  path (with the ball's rolling deceleration) reaches the opponent goal line within
  ``SHOT_SPREAD`` goal widths of the goal's centre is a **shot**, **on target** when it crosses
  inside the mouth (a goal pushed in by its scorer without a release is a shot on target
  too); any other release is a **pass attempt**, ended by the next robot other
  than the passer to touch the ball (**completed** when a teammate) or by a restart; the
  passer touching it first makes it a dribble, which is not counted; a pass attempt whose
  passer was running a ``pass`` plan when its touch began (the kick, in the Small Size League)
  is a **pass played**, **received** when a teammate touched the ball next: the attempts count
  every ball a robot lets go of (clearances, blocked shots and scrambles among them), the
  played ones the passes the team meant;
* **goals** and **own goals** (by the last touch the referee reports), and the goals the
  conceding goalkeeper touched last (**keeper own goals**);
* **stuck-ball restarts**, and where the ball was stuck;
* **crowding**: the mean number of field players (goalkeepers left out) within
  ``CROWD_DISTANCE`` of the ball;
* **ball at a wall**: the seconds the ball spends within ``WALL_DISTANCE`` of a wall.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from soccersim.config import WorldConfig
from soccersim.frame import TEAMS, attack_direction, other_team

if TYPE_CHECKING:
    from soccersim.referee import Event

    from ..executive.agent import Step
    from .loop import FrameReport

RELEASE_DISTANCE = 0.3  # m from the robot that touched the ball last
RELEASE_SPEED = 0.2  # m/s: a slower ball a robot leaves behind was lost, not played
GOALKEEPER = 0  # the goalkeeper's shirt number
PASS_PLAN = "pass"  # the schematic plan whose releases are passes played
SHOT_SPREAD = 1.0  # goal widths either side of the goal's centre
CROWD_DISTANCE = 0.3  # m
WALL_DISTANCE = 0.12  # m

Robot = tuple[str, int]


#: the counts kept per team
_PER_TEAM = ("possession_seconds", "passes_attempted", "passes_completed", "passes_played",
             "passes_received", "shots", "shots_on_target", "goals", "own_goals",
             "keeper_own_goals")
#: the counts kept per team as integers, as a match's JSON gives them
_COUNTS = _PER_TEAM[1:]


def _teams(value: int = 0) -> dict[str, int]:
    return dict.fromkeys(TEAMS, value)


@dataclass
class SoccerStatistics:
    """The counts of one match (or, summed, of many), per team where it applies."""

    seconds: float = 0.0
    possession_seconds: dict[str, float] = field(default_factory=lambda: dict.fromkeys(TEAMS,
                                                                                     0.0))
    passes_attempted: dict[str, int] = field(default_factory=_teams)
    passes_completed: dict[str, int] = field(default_factory=_teams)
    #: the pass attempts released from a pass plan, and those a teammate received
    passes_played: dict[str, int] = field(default_factory=_teams)
    passes_received: dict[str, int] = field(default_factory=_teams)
    shots: dict[str, int] = field(default_factory=_teams)
    shots_on_target: dict[str, int] = field(default_factory=_teams)
    goals: dict[str, int] = field(default_factory=_teams)
    #: goals a team conceded from its own last touch
    own_goals: dict[str, int] = field(default_factory=_teams)
    #: goals a team conceded from its own goalkeeper's last touch
    keeper_own_goals: dict[str, int] = field(default_factory=_teams)
    stuck_restarts: list[tuple[float, float]] = field(default_factory=list)
    crowd_sum: float = 0.0  # field players near the ball, summed over frames
    frames: int = 0
    wall_seconds: float = 0.0

    @property
    def crowding(self) -> float:
        """Mean number of field players within CROWD_DISTANCE of the ball."""
        return self.crowd_sum / self.frames if self.frames else 0.0

    def possession(self, team: str) -> float:
        total = sum(self.possession_seconds.values())
        return self.possession_seconds[team] / total if total else 0.0

    def add(self, other: SoccerStatistics) -> None:
        """Sum another match's counts into these."""
        self.seconds += other.seconds
        for name in _PER_TEAM:
            mine, theirs = getattr(self, name), getattr(other, name)
            for team in TEAMS:
                mine[team] += theirs[team]
        self.stuck_restarts += other.stuck_restarts
        self.crowd_sum += other.crowd_sum
        self.frames += other.frames
        self.wall_seconds += other.wall_seconds

    def swapped(self) -> SoccerStatistics:
        """The same counts with the teams' colours exchanged (and the field turned half a
        turn), as a tournament sums a team's matches on both sides."""
        other = SoccerStatistics(self.seconds, crowd_sum=self.crowd_sum, frames=self.frames,
                                 wall_seconds=self.wall_seconds,
                                 stuck_restarts=[(-x, -y) for x, y in self.stuck_restarts])
        for name in _PER_TEAM:
            mine = getattr(self, name)
            setattr(other, name, {team: mine[other_team(team)] for team in TEAMS})
        return other

    def to_json(self) -> dict[str, Any]:
        return {"seconds": round(self.seconds, 2), "frames": self.frames,
                "possession": {t: round(self.possession(t), 4) for t in TEAMS},
                "passes_attempted": self.passes_attempted,
                "passes_completed": self.passes_completed,
                "passes_played": self.passes_played, "passes_received": self.passes_received,
                "shots": self.shots, "shots_on_target": self.shots_on_target,
                "goals": self.goals, "own_goals": self.own_goals,
                "keeper_own_goals": self.keeper_own_goals,
                "stuck_restarts": [[round(x, 2), round(y, 2)] for x, y in self.stuck_restarts],
                "crowding": round(self.crowding, 3),
                "ball_at_wall_seconds": round(self.wall_seconds, 2)}

    @staticmethod
    def from_json(data: dict[str, Any]) -> SoccerStatistics:
        stats = SoccerStatistics(seconds=data["seconds"])
        for name in _COUNTS:  # a count a summary written before it existed did not keep: 0
            setattr(stats, name, dict(data.get(name, _teams())))
        stats.possession_seconds = {t: data["possession"][t] * data["seconds"] for t in TEAMS}
        stats.stuck_restarts = [(x, y) for x, y in data["stuck_restarts"]]
        stats.frames = data["frames"]
        stats.crowd_sum = data["crowding"] * data["frames"]
        stats.wall_seconds = data["ball_at_wall_seconds"]
        return stats

    def text(self, names: dict[str, str]) -> list[str]:
        """The summary's lines."""
        def both(values: dict[str, Any]) -> str:
            return ", ".join(f"{names.get(t, t)} {values[t]}" for t in TEAMS)

        done = {t: (f"{self.passes_completed[t]}/{self.passes_attempted[t]}") for t in TEAMS}
        played = {t: (f"{self.passes_received[t]}/{self.passes_played[t]}") for t in TEAMS}
        on = {t: f"{self.shots_on_target[t]}/{self.shots[t]}" for t in TEAMS}
        where = ", ".join(f"({x:+.2f}, {y:+.2f})" for x, y in self.stuck_restarts) or "none"
        return [
            "Possession: " + ", ".join(f"{names.get(t, t)} {100 * self.possession(t):.0f}%"
                                       for t in TEAMS),
            f"Passes completed/attempted: {both(done)}; played as passes, received/played: "
            f"{both(played)}",
            f"Shots on target/shots: {both(on)}",
            f"Goals: {both(self.goals)}; own goals conceded: {both(self.own_goals)} (by the "
            f"goalkeeper: {both(self.keeper_own_goals)})",
            f"Stuck-ball restarts: {len(self.stuck_restarts)} (the ball was at {where})",
            f"Field players within {CROWD_DISTANCE} m of the ball: {self.crowding:.2f} on "
            f"average; the ball within {WALL_DISTANCE} m of a wall "
            f"{100 * self.wall_seconds / max(self.seconds, 1e-9):.0f}% of the time",
        ]


class StatisticsCollector:
    """Counts a match's statistics frame by frame, from each frame's true world state and the
    referee's events."""

    def __init__(self, config: WorldConfig) -> None:
        self.config = config
        self.stats = SoccerStatistics()
        self._touches = 0
        self._last_touch: Robot | None = None
        #: the robot that touched the ball last, while its touch may still become a release
        self._holder: Robot | None = None
        #: a pass attempt waiting for the next robot to touch the ball
        self._pass: Robot | None = None
        #: whether the holder ran a pass plan when its touch began, and the attempt waiting
        self._holder_passing = False
        self._pass_played = False

    def observe(self, report: FrameReport) -> None:
        world, stats, dt = report.world, self.stats, self.config.frame_time
        # the events first: a goal or a restart happened during the frame, and the world
        # this frame reports is already the one after it (the ball back at the centre)
        for event in report.events:
            self._event(event)
        stats.seconds += dt
        stats.frames += 1
        ball = world.ball
        poses = {(r.team, r.number): r.pose for r in world.robots}
        if world.last_touch is not None:
            stats.possession_seconds[world.last_touch[0]] += dt
        # a new touch, or the last touch passing to another robot that touches the ball
        if world.last_touch is not None and (world.touches != self._touches or
                                             world.last_touch != self._last_touch):
            self._touched(world.last_touch, report.agents, report.steps)
        self._touches, self._last_touch = world.touches, world.last_touch
        holder = self._holder
        if holder is not None and holder in poses:
            pose = poses[holder]
            if math.hypot(ball.x - pose.x, ball.y - pose.y) > RELEASE_DISTANCE:
                self._holder = None
                if math.hypot(ball.vx, ball.vy) >= RELEASE_SPEED:
                    self._release(holder, ball.x, ball.y, ball.vx, ball.vy)
        stats.crowd_sum += sum(1 for (_, number), p in poses.items() if number != GOALKEEPER
                               and math.hypot(ball.x - p.x, ball.y - p.y) < CROWD_DISTANCE)
        if self._at_wall(ball.x, ball.y):
            stats.wall_seconds += dt

    def _touched(self, robot: Robot, agents: Sequence[str], steps: Sequence[Step]) -> None:
        """A robot touched the ball: it ends a pass attempt (completed when a teammate of the
        passer touched it; the passer's own touch makes it a dribble, not a pass)."""
        passer = self._pass
        if passer is not None and robot != passer:
            self._count_pass(passer[0], completed=robot[0] == passer[0])
        self._pass = None
        self._holder = robot
        self._holder_passing = _acting_plan(robot, agents, steps) == PASS_PLAN

    def _count_pass(self, team: str, completed: bool) -> None:
        """The pass attempt waiting ends, completed or not."""
        stats = self.stats
        stats.passes_attempted[team] += 1
        stats.passes_completed[team] += completed
        if self._pass_played:
            stats.passes_played[team] += 1
            stats.passes_received[team] += completed

    def _release(self, robot: Robot, x: float, y: float, vx: float, vy: float) -> None:
        """A release: a shot when the ball, rolling straight with the ball's deceleration,
        would reach the opponent goal line near the goal; otherwise a pass attempt."""
        f = self.config.field
        d = attack_direction(robot[0])
        along = vx * d  # the ball's speed toward the opponent goal line
        if along > 0:
            speed = math.hypot(vx, vy)
            path = (d * f.half_length - x) * d * speed / along  # to the line, along its way
            cross = y + vy * (d * f.half_length - x) / vx
            if speed * speed >= 2 * self.config.ball.rolling_deceleration * path and \
                    abs(cross) <= SHOT_SPREAD * f.goal_width:
                self.stats.shots[robot[0]] += 1
                self.stats.shots_on_target[robot[0]] += abs(cross) <= f.goal_width / 2
                return
        self._pass, self._pass_played = robot, self._holder_passing

    def _at_wall(self, x: float, y: float) -> bool:
        """Within WALL_DISTANCE of a side wall, or of an end wall beside the goal mouth."""
        f = self.config.field
        return f.half_width - abs(y) < WALL_DISTANCE or (
            f.half_length - abs(x) < WALL_DISTANCE and abs(y) > f.goal_width / 2)

    def _event(self, event: Event) -> None:
        stats = self.stats
        if event.kind == "goal" and event.team is not None:
            stats.goals[event.team] += 1
            if self._holder is not None and self._holder[0] == event.team:
                # pushed in without a release (a dribble over the line): a shot on target too
                stats.shots[event.team] += 1
                stats.shots_on_target[event.team] += 1
            conceding = other_team(event.team)
            if event.touch is not None and event.touch[0] == conceding:
                stats.own_goals[conceding] += 1
                stats.keeper_own_goals[conceding] += event.touch[1] == GOALKEEPER
        if event.kind == "stuck" and event.at is not None:
            stats.stuck_restarts.append(event.at)
        if event.kind in ("goal", "kickoff", "stuck"):  # the ball is placed anew
            if self._pass is not None:
                self._count_pass(self._pass[0], completed=False)
            self._pass = self._holder = None


def _acting_plan(robot: Robot, agents: Sequence[str], steps: Sequence[Step]) -> str | None:
    """The name of the schematic plan the robot's agent acted with this frame (the running plan
    after its cycle), or None (no plan, or no agent of this match)."""
    name = f"{robot[0]}/{robot[1]}"
    for agent, step in zip(agents, steps, strict=True):
        if agent == name:
            plan = step.cycle.running if step.cycle is not None else step.was_running
            return plan.name if plan is not None else None
    return None
