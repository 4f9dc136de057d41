"""The referee and the match clock: kick-offs, goals and the score, restarts, halves, the end.

A goal is scored when the whole ball is past a goal line between the posts (the ball enters the
goal box). After a goal the team that conceded kicks off; each half starts with a kick-off, the
second by the team that did not kick off the first. A ball that moves less than
``stuck_distance`` for ``stuck_seconds`` is restarted from the centre with both teams in their
kick-off formation and nobody kicking off. The match ends after the last half.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from .config import FieldConfig, MatchConfig
from .frame import BLUE, TEAMS, YELLOW, attack_direction, other_team
from .world import World


@dataclass(frozen=True)
class Event:
    time: float
    kind: str  # "kickoff", "goal", "stuck", "half_time", "full_time"
    team: str | None = None  # who scored, or who kicks off
    detail: str = ""
    #: a goal: the robot (team, number) that touched the ball last, None if nobody did
    touch: tuple[str, int] | None = None
    #: a stuck-ball restart: where the ball was stuck
    at: tuple[float, float] | None = None


def formation(field: FieldConfig, team: str, players: int, kicking_off: bool,
              ) -> list[tuple[float, float, float]]:
    """Kick-off places (x, y, theta) of a team's players, each in the team's own half and,
    unless kicking off, outside the centre circle: number 0 the goalkeeper in front of its
    goal, number 1 the striker at the centre (behind the ball when kicking off), the others
    defenders, left then right."""
    hl, hw = field.half_length, field.half_width
    side = -attack_direction(team)  # the team's own half is on this side of x = 0
    facing = 0.0 if team == BLUE else math.pi
    striker = 0.15 if kicking_off else field.centre_radius + 0.10
    spots = [(hl - 0.12, 0.0), (striker, 0.0)]
    defenders = players - 2
    if defenders == 1:
        spots.append((0.55 * hl, 0.0))
    elif defenders >= 2:
        spots += [(0.55 * hl, 0.45 * hw), (0.55 * hl, -0.45 * hw)]
    while len(spots) < players:  # more than four players: a line in front of the keeper
        spots.append((0.75 * hl, (len(spots) % 2 * 2 - 1) * 0.3 * hw))
    return [(side * x, y * -side, facing) for x, y in spots[:players]]


class Referee:
    def __init__(self, world: World, config: MatchConfig,
                 on_restart: Callable[[float], None] = lambda now: None) -> None:
        self.world = world
        self.config = config
        self.on_restart = on_restart
        self.score = {BLUE: 0, YELLOW: 0}
        self.half = 1
        self.half_start = 0.0
        self.finished = False
        self.first_kickoff = BLUE
        self._anchor = (0.0, 0.0)
        self._anchor_time = 0.0
        self.events: list[Event] = []

    def start(self, now: float = 0.0) -> list[Event]:
        return [self._kickoff(now, self.first_kickoff, "start of the match")]

    def _place_teams(self, kicking: str | None) -> None:
        field, players = self.world.config.field, self.config.players
        for team in TEAMS:
            for number, (x, y, theta) in enumerate(
                    formation(field, team, players, kicking == team)):
                self.world.place_robot(team, number, x, y, theta)
        self.world.place_ball(0.0, 0.0)

    def _kickoff(self, now: float, team: str | None, detail: str,
                 at: tuple[float, float] | None = None) -> Event:
        self._place_teams(team)
        self._anchor, self._anchor_time = (0.0, 0.0), now
        self.on_restart(now)
        event = Event(now, "kickoff" if team else "stuck", team, detail, at=at)
        self.events.append(event)
        return event

    def update(self, now: float) -> list[Event]:
        """Called after each physics step; returns what happened."""
        if self.finished:
            return []
        events: list[Event] = []
        ball = self.world.ball.position
        field = self.world.config.field
        beyond = field.half_length + self.world.config.ball.radius
        if abs(ball.x) > beyond and abs(ball.y) < field.goal_width / 2:
            scorer = BLUE if ball.x > 0 else YELLOW
            self.score[scorer] += 1
            touch = self.world.last_touch
            by = "" if touch is None else (
                f", last touched by {touch[0]}/{touch[1]} (own side)" if touch[0] != scorer
                else f", by {touch[0]}/{touch[1]}")
            goal = Event(now, "goal", scorer,
                         f"{self.score[BLUE]}-{self.score[YELLOW]} (blue-yellow){by}", touch)
            self.events.append(goal)
            events += [goal, self._kickoff(now, other_team(scorer), "after a goal")]
        elif now - self.half_start >= self.config.half_seconds:
            events += self._end_half(now)
        else:
            dx, dy = ball.x - self._anchor[0], ball.y - self._anchor[1]
            if dx * dx + dy * dy > self.config.stuck_distance ** 2:
                self._anchor, self._anchor_time = (ball.x, ball.y), now
            elif now - self._anchor_time >= self.config.stuck_seconds:
                events.append(self._kickoff(
                    now, None, f"the ball was stuck at ({ball.x:.2f}, {ball.y:.2f})",
                    (ball.x, ball.y)))
        return events

    def _end_half(self, now: float) -> list[Event]:
        if self.half >= self.config.halves:
            self.finished = True
            end = Event(now, "full_time", None,
                        f"{self.score[BLUE]}-{self.score[YELLOW]} (blue-yellow)")
            self.events.append(end)
            return [end]
        self.half += 1
        self.half_start = now
        half = Event(now, "half_time", None, f"half {self.half} begins")
        self.events.append(half)
        kicking = other_team(self.first_kickoff) if self.half % 2 == 0 else self.first_kickoff
        return [half, self._kickoff(now, kicking, f"start of half {self.half}")]

    @property
    def clock(self) -> float:
        """Seconds played in the current half."""
        return self.world.time - self.half_start
