"""The referee and the match clock: kick-offs, goals and the score, restarts, halves, the end.

A goal is scored when the whole ball is past a goal line between the posts (the ball enters the
goal box). After a goal the team that conceded kicks off; each half starts with a kick-off, the
second by the team that did not kick off the first. A ball that moves less than
``stuck_distance`` for ``stuck_seconds`` is restarted from the centre with both teams in their
kick-off formation and nobody kicking off. The match ends after the last half.

That is the paper league's referee (``Referee``); ``SslReferee`` adds the Small Size League's
game states, restarts from a ball over a line, halts and fouls; ``make_referee`` picks by the
match's rules.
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
        elif self._stuck(now, ball.x, ball.y):
            events.append(self._kickoff(
                now, None, f"the ball was stuck at ({ball.x:.2f}, {ball.y:.2f})",
                (ball.x, ball.y)))
        return events

    def _moved(self, x: float, y: float) -> bool:
        """Whether the ball is more than ``stuck_distance`` from where it was last anchored."""
        dx, dy = x - self._anchor[0], y - self._anchor[1]
        return dx * dx + dy * dy > self.config.stuck_distance ** 2

    def _stuck(self, now: float, x: float, y: float) -> bool:
        """Whether the ball has lain within ``stuck_distance`` of one place for
        ``stuck_seconds``; a ball that moved farther is anchored where it is now."""
        if self._moved(x, y):
            self._anchor, self._anchor_time = (x, y), now
            return False
        return now - self._anchor_time >= self.config.stuck_seconds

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


@dataclass(frozen=True)
class GameState:
    """The game controller's state of play, as the Small Size League's referee sends it:
    ``halt`` (nobody moves), ``stop`` (robots keep ``stop_distance`` from the ball and move at
    most ``stop_speed``), ``kickoff`` or ``free_kick`` for ``team`` (``restart`` says which:
    kick_in, goal_kick, corner), or ``running`` (normal play)."""

    kind: str
    team: str | None = None
    restart: str = ""
    since: float = 0.0

    def __str__(self) -> str:
        if self.team is None:
            return self.kind
        return f"{self.kind}({self.team}{',' + self.restart if self.restart else ''})"


RUNNING = GameState("running")
FOUL_KINDS = ("stop_speed", "stop_distance", "defence_area")


class SslReferee(Referee):
    """The Small Size League's referee: game states, restarts when the ball leaves the field,
    and fouls counted (not punished).

    * A goal, a half's start, or a ball that leaves the field puts play in ``stop`` for
      ``stop_seconds`` (the robots teleported to their kick-off formation after a goal or at a
      half's start, the ball to its restart spot after it left), then in ``kickoff`` or
      ``free_kick`` for the team that takes it, until the ball has moved ``stuck_distance``
      (then ``running``) or ``kick_seconds`` have passed (play goes on, as the game
      controller's force start).
    * Over a touch line: a kick-in for the opponents of the last toucher, 0.2 m inside the
      line where the ball left. Over a goal line outside the goal: a corner for the attackers
      when a defender touched it last (0.2 m inside both lines at that corner), else a goal
      kick for the defenders (0.2 m outside the corner of their defence area on that side).
    * A stuck ball (``stuck_seconds``) gives a stop, then play goes on where the ball lies.
    * Fouls, per team: a robot faster than ``stop_speed`` once half the stop has passed; a
      robot nearer the ball than ``stop_distance`` when the stop ends or during the opponents'
      kick-off or free kick (each robot once from a stop to the end of the restart after it;
      the team that takes that restart is exempt: the kick-off formation puts its kicker at
      the ball); a
      field player touching the ball in its own defence area, or any robot in the opponents'
      (each touch).
    """

    def __init__(self, world: World, config: MatchConfig,
                 on_restart: Callable[[float], None] = lambda now: None) -> None:
        super().__init__(world, config, on_restart)
        self.state = GameState("stop")
        self.fouls = {team: dict.fromkeys(FOUL_KINDS, 0) for team in TEAMS}
        self._pending: GameState = RUNNING  # what follows the stop
        self._fouled: set[tuple[str, tuple[str, int]]] = set()  # (foul, robot) this restart
        self._touches = 0
        self._halt_until = -math.inf

    # -- the referee's orders
    def halt(self, now: float, seconds: float) -> Event:
        """Halt play for ``seconds`` (nobody may move); play then resumes as it was."""
        self._halt_until = now + seconds
        event = Event(now, "halt", None, f"for {seconds:.1f} s")
        self.events.append(event)
        return event

    @property
    def halted(self) -> bool:
        return self.world.time < self._halt_until

    def _kickoff(self, now: float, team: str | None, detail: str,
                 at: tuple[float, float] | None = None) -> Event:
        event = super()._kickoff(now, team, detail, at)
        self._stop(now, GameState("kickoff", team) if team else RUNNING)
        return event

    def _stop(self, now: float, then: GameState) -> None:
        self.state = GameState("stop", since=now)
        self._pending = then
        self._fouled.clear()

    def update(self, now: float) -> list[Event]:
        if self.finished:
            return []
        if self.halted:
            self._anchor_time = now  # a halt is no stuck ball
            return []
        events: list[Event] = []
        ball = self.world.ball.position
        field, radius = self.world.config.field, self.world.config.ball.radius
        goal = abs(ball.x) > field.half_length + radius and abs(ball.y) < field.goal_width / 2
        out = not goal and (abs(ball.x) > field.half_length + radius or
                            abs(ball.y) > field.half_width + radius)
        if goal or now - self.half_start >= self.config.half_seconds:
            return super().update(now)
        if out:
            events.append(self._ball_out(now, ball.x, ball.y))
            return events
        events += self._fouls(now)
        state = self.state
        if state.kind == "stop" and now - state.since >= self.config.stop_seconds:
            self.state = GameState(self._pending.kind, self._pending.team,
                                   self._pending.restart, now)
            self._anchor, self._anchor_time = (ball.x, ball.y), now
            events.append(Event(now, "state", self.state.team, str(self.state)))
        elif state.kind in ("kickoff", "free_kick"):
            moved = self._moved(ball.x, ball.y)
            if moved or now - state.since >= self.config.kick_seconds:
                self.state = GameState("running", since=now)
                self._anchor, self._anchor_time = (ball.x, ball.y), now
                events.append(Event(now, "state", None,
                                    "running" if moved else "running (not taken in time)"))
        elif state.kind == "running" and self._stuck(now, ball.x, ball.y):
            self._stop(now, RUNNING)
            event = Event(now, "stuck", None,
                          f"the ball was stuck at ({ball.x:.2f}, {ball.y:.2f})",
                          at=(ball.x, ball.y))
            self.events.append(event)
            events.append(event)
        return events

    def _ball_out(self, now: float, x: float, y: float) -> Event:
        field = self.world.config.field
        hl, hw = field.half_length, field.half_width
        touch = self.world.last_touch
        defending = BLUE if x < 0 else YELLOW  # the team whose half the ball left from
        if abs(y) > hw + self.world.config.ball.radius and abs(x) <= hl:
            team = defending if touch is None else other_team(touch[0])  # nobody: defenders
            kind, spot = "kick_in", (max(-hl + 0.2, min(hl - 0.2, x)), math.copysign(hw - 0.2, y))
        else:
            if touch is not None and touch[0] == defending:
                team, kind = other_team(defending), "corner"
                spot = (math.copysign(hl - 0.2, x), math.copysign(hw - 0.2, y))
            else:
                team, kind = defending, "goal_kick"
                spot = (math.copysign(hl - field.penalty_depth - 0.2, x),
                        math.copysign(field.penalty_width / 2, y))
        self.world.place_ball(*spot)
        self.on_restart(now)
        self._stop(now, GameState("free_kick", team, kind))
        event = Event(now, "out", team, f"{kind} for {team} at ({spot[0]:.2f}, {spot[1]:.2f})",
                      touch, at=(x, y))
        self.events.append(event)
        return event

    def _fouls(self, now: float) -> list[Event]:
        """The fouls of this step, each counted once per robot and restart (touches: each)."""
        events: list[Event] = []
        cfg, state, world = self.config, self.state, self.world
        ball = world.ball.position
        slowed = state.kind == "stop" and now - state.since >= cfg.stop_seconds / 2
        keep_off = (state.kind == "stop" and now - state.since >= cfg.stop_seconds) or \
            state.kind in ("kickoff", "free_kick")
        for key, robot in world.robots.items():
            body = robot.body
            if slowed and body.velocity.length > cfg.stop_speed:
                events += self._foul(now, "stop_speed", key)
            # the kick-off formation the referee set puts the kicker at the ball: exempt
            kicker = self._pending.team if state.kind == "stop" else state.team
            if keep_off and key[0] != kicker and \
                    (body.position - ball).length < cfg.stop_distance:
                events += self._foul(now, "stop_distance", key)
        if world.touches != self._touches:
            self._touches = world.touches
            toucher = world.last_touch
            if toucher is not None and self._in_defence_area(toucher):
                events += self._foul(now, "defence_area", toucher, once=False)
        return events

    def _in_defence_area(self, key: tuple[str, int]) -> bool:
        """A field player in its own defence area, or any robot in the opponents'."""
        field = self.world.config.field
        position = self.world.robots[key].body.position
        if abs(position.y) > field.penalty_width / 2 or \
                abs(position.x) < field.half_length - field.penalty_depth:
            return False
        own = (position.x < 0) == (key[0] == BLUE)
        return not own or key[1] != 0

    def _foul(self, now: float, kind: str, key: tuple[str, int], once: bool = True,
              ) -> list[Event]:
        if once:
            if (kind, key) in self._fouled:
                return []
            self._fouled.add((kind, key))
        self.fouls[key[0]][kind] += 1
        event = Event(now, "foul", key[0], f"{kind} by {key[0]}/{key[1]}", key)
        self.events.append(event)
        return [event]


def make_referee(world: World, config: MatchConfig,
                 on_restart: Callable[[float], None] = lambda now: None) -> Referee:
    """The referee the match's rules call for."""
    if config.rules == "ssl":
        return SslReferee(world, config, on_restart)
    if config.rules != "paper":
        raise ValueError(f"no rules {config.rules!r}: paper or ssl")
    return Referee(world, config, on_restart)
