"""The sensorial sub-layer: vision packets in, one percept per agent out (specs/executive.md).

A team keeps one world model, fed by the shared camera: the latest estimate of every object in
the team's frame and when it was last seen. An object missing from a packet (or from a lost
frame) keeps its last estimate, the ball moved on by its velocity, for ``lost_after`` seconds,
marked ``stale`` once it is older than ``stale_after``; after that it is ``lost`` and nothing
else is said about it.

What is inferred by arithmetic over coordinates lives here (zones and lanes, who has the ball,
who is closest, distances, blocked paths, the score state); what is inferred by rules over these
facts lives in the agents' ``.lp`` files. The atoms are those asp/executive/sensorial.lp declares.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterable
from dataclasses import dataclass

import clingo
from pymunk import Vec2d

from soccersim.config import FieldConfig
from soccersim.frame import attack_direction, other_team, wrap_angle
from soccersim.packets import VisionPacket

from .geometry import FieldGeometry
from .names import Key, robot_name
from .tracker import SSL_TRACKER, ObjectTracker, TrackerConfig

F = clingo.Function


@functools.cache
def atom(name: str, *args: str) -> clingo.Symbol:
    """The sensed atom name(args...), made once: building a clingo Symbol is a call into
    libclingo, and a percept is dozens of atoms, every frame, for every robot."""
    return F(name, [F(a) for a in args])


@dataclass(frozen=True)
class SensorialConfig:
    stale_after: float = 0.1  # s: older estimates are stale (the camera's delay is 1 frame)
    lost_after: float = 1.0  # s: older estimates are dropped, the object is lost
    possession_distance: float = 0.14  # m from a robot's centre to the ball, at its front
    possession_bearing: float = 0.8  # rad either side of the robot's heading
    near: float = 0.25  # m: ballDist near below this ...
    mid: float = 0.70  # ... mid below this, far beyond
    moving_speed: float = 0.15  # m/s along x for ballMoving
    blocking_distance: float = 0.12  # m from the straight way for pathBlocked
    #: estimate positions and velocities with a Kalman filter per object (bdi.executive.
    #: tracker) instead of taking the camera's: for a vision server that gives no velocities
    tracker: TrackerConfig | None = None


#: each league's sensorial sub-layer: distances scaled to its field and robots; a league whose
#: camera gives no velocities tracks every object (the Small Size League's SSL-Vision)
LEAGUE_SENSORIAL: dict[str, SensorialConfig] = {
    "paper": SensorialConfig(),
    "ssl-b": SensorialConfig(possession_bearing=0.6, near=0.5, mid=1.5, moving_speed=0.3,
                             blocking_distance=0.2, tracker=SSL_TRACKER),
}


@dataclass
class Estimate:
    """An object's last known state, in the team's frame."""

    x: float
    y: float
    theta: float
    vx: float
    vy: float
    seen: float  # simulated time of the image it comes from

    @property
    def point(self) -> Vec2d:
        return Vec2d(self.x, self.y)


@dataclass(frozen=True)
class Seen:
    """An estimate as the agents use it now: where, and whether it is stale."""

    point: Vec2d
    theta: float
    velocity: Vec2d
    stale: bool


#: an atom that names one robot: its predicate, the robot, the arguments before and after the
#: robot's name (ballDist(R, near) is ("ballDist", R, (), ("near",)))
NamedAtom = tuple[str, Key, tuple[str, ...], tuple[str, ...]]


@dataclass(frozen=True)
class PerceptFrame:
    """The part of a frame's percepts that is the same for every agent of a team: atoms that
    name no robot, atoms that name one (as numbers of the team's ``NamedAtom`` table), and the
    seen points (x, y) of the robots, the ball and the goal the team attacks."""

    unnamed: tuple[clingo.Symbol, ...]
    named: tuple[int, ...]
    points: dict[Key, tuple[float, float]]
    ball: tuple[float, float] | None
    their_goal: tuple[float, float]


class TeamView:
    """The world model of one team: every object as its camera last saw it."""

    def __init__(self, team: str, field: FieldConfig, players: int,
                 config: SensorialConfig | None = None,
                 tracker: ObjectTracker | None = None) -> None:
        self.team = team
        self.d = attack_direction(team)
        self.geometry = FieldGeometry(field)
        self.config = config or SensorialConfig()
        self.players = players
        self.ball: Estimate | None = None
        self.robots: dict[Key, Estimate] = {}
        self.now = 0.0
        self._names: dict[tuple[Key, int], str] = {}
        #: every atom naming a robot that a frame of this team has held, numbered as it came
        #: (a frame lists them by number) ...
        self._named_numbers: dict[NamedAtom, int] = {}
        self._named_atoms: list[NamedAtom] = []
        #: ... and each agent's symbol for them, by shirt number and then atom number: made
        #: once per agent and atom, not once per frame
        self._named_symbols: dict[int, dict[int, clingo.Symbol]] = {}
        #: what every agent of the team sees this frame, made once per frame
        self._frame: tuple[Seen | None, dict[Key, Seen | None]] | None = None
        #: what every agent of the team perceives alike this frame, made once per frame
        self._percept: PerceptFrame | None = None
        #: images taken before this time show the field before a restart moved everything
        self._restarted_at = -math.inf
        #: the referee's state of play as the team sees it (gameState/1: halt, stop,
        #: running, ourKickoff, theirKickoff, ourFreeKick, theirFreeKick); None in a league
        #: without one (the paper's)
        self.game_state: str | None = None
        tracking = self.config.tracker
        #: the tracker of a league whose camera gives no velocities: the team's own, or one
        #: that both teams' views share (they watch the same camera)
        self.tracker = tracker if tracker is not None or tracking is None else \
            ObjectTracker(tracking)

    # -- the world model
    def update(self, packet: VisionPacket | None, now: float) -> None:
        """Take a packet (None for a lost frame) at time ``now``."""
        self.now = now
        self._frame = self._percept = None
        if packet is None or packet.timestamp < self._restarted_at:
            return
        d, t = self.d, packet.timestamp
        if self.tracker is not None:  # the camera's positions, filtered, with velocities
            ball, robots = self.tracker.observe_packet(packet)
            if ball is not None:
                self.ball = Estimate(d * ball.x, d * ball.y, 0.0, d * ball.vx, d * ball.vy, t)
            for key, r in robots:
                self._robot(key, r.x, r.y, r.theta, r.vx, r.vy, t)
            return
        if packet.ball is not None:
            b = packet.ball
            self.ball = Estimate(d * b.x, d * b.y, 0.0, d * b.vx, d * b.vy, t)
        for s in packet.robots:
            self._robot((s.team, s.number), s.x, s.y, s.theta, s.vx, s.vy, t)

    def _robot(self, key: Key, x: float, y: float, theta: float, vx: float, vy: float,
               t: float) -> None:
        """A robot's estimate from the field's frame into the team's."""
        d = self.d
        if d < 0:
            theta = wrap_angle(theta + math.pi)
        self.robots[key] = Estimate(d * x, d * y, theta, d * vx, d * vy, t)

    def restart(self, at: float) -> None:
        """The referee put the ball and the robots back in place at time ``at``: what the
        camera saw before is forgotten, and packets from images taken before ``at`` (still on
        their way, the camera's delay) are ignored, as they show the field before the move."""
        self.ball = None
        self.robots.clear()
        if self.tracker is not None:
            self.tracker.forget()
        self._restarted_at = at

    def _seen(self, e: Estimate | None, rolling: bool) -> Seen | None:
        if e is None:
            return None
        age = self.now - e.seen
        if age > self.config.lost_after:
            return None
        point = e.point
        if rolling and age > 0:  # the ball rolls on: where it should be now
            point = Vec2d(e.x + e.vx * age, e.y + e.vy * age)
        return Seen(point, e.theta, Vec2d(e.vx, e.vy), age > self.config.stale_after)

    def seen_ball(self) -> Seen | None:
        return self._seen(self.ball, rolling=True)

    def seen_robot(self, key: Key) -> Seen | None:
        return self._seen(self.robots.get(key), rolling=False)

    def seen_all(self) -> tuple[Seen | None, dict[Key, Seen | None]]:
        """The ball and every robot as seen now, made once per frame for the whole team."""
        if self._frame is None:  # the first agent of the frame: update() cleared it
            self._frame = (self.seen_ball(),
                           {key: self.seen_robot(key) for key in self.robot_keys()})
        return self._frame

    def robot_keys(self) -> list[Key]:
        return [(t, n) for t in (self.team, other_team(self.team)) for n in range(self.players)]

    # -- names, relative to one agent
    def name(self, key: Key, me: int) -> str:
        """A robot's name as the agent numbered ``me`` sees it: me, t0..t3, o0..o3."""
        cached = self._names.get((key, me))
        if cached is None:
            cached = self._names[(key, me)] = robot_name(self.team, key, me)
        return cached

    # -- the percept
    def percept(self, me: int, ours: int, theirs: int) -> list[clingo.Symbol]:
        """The sensed atoms of the agent with shirt number ``me`` (asp/executive/sensorial.lp)."""
        frame = self._percept_frame()
        symbols = self._named_symbols.setdefault(me, {})
        named = frame.named
        if not all(map(symbols.__contains__, named)):  # mostly all named for me before
            for number in named:
                if number not in symbols:
                    self._named_atom(me, number)
        atoms = [*frame.unnamed, *map(symbols.__getitem__, named)]
        # the straight ways from me
        mine = (self.team, me)
        start = frame.points.get(mine)
        if start is not None:
            targets: list[tuple[str, tuple[float, float], Key | None]] = [
                ("goal", frame.their_goal, None)]
            if frame.ball is not None:
                targets.append(("ball", frame.ball, None))
            for key, point in frame.points.items():
                if key[0] == self.team and key != mine:
                    targets.append((self.name(key, me), point, key))
            atoms.extend(atom("pathBlocked", target) for target in
                         blocked_ways(start, mine, targets, frame.points,
                                      self.config.blocking_distance))
        atoms.append(atom("losing" if ours < theirs else "winning" if ours > theirs else "tied"))
        if self.game_state is not None:
            atoms.append(atom("gameState", self.game_state))
        return atoms

    def _named_atom(self, me: int, number: int) -> None:
        """Make the atom numbered ``number`` this team perceives, naming its robot as ``me``
        sees it (once per agent)."""
        predicate, key, before, after = self._named_atoms[number]
        self._named_symbols[me][number] = atom(predicate, *before, self.name(key, me), *after)

    def _percept_frame(self) -> PerceptFrame:
        """What every agent of the team perceives alike this frame, made by the first agent
        to ask (update() clears it): the arithmetic over coordinates is done once per team,
        and each agent only names the robots (me, t1, o2, ...) and traces its own ways."""
        if self._percept is not None:
            return self._percept
        cfg, geo = self.config, self.geometry
        zone, lane = geo.zone, geo.lane
        ball, robots = self.seen_all()
        unnamed: list[clingo.Symbol] = []
        named: list[NamedAtom] = []
        # where everything is, or that it is stale or lost
        if ball is None:
            unnamed.append(atom("lost", "ball"))
        else:
            unnamed.append(atom("pos", zone(ball.point.x), lane(ball.point.y), "ball"))
            if ball.stale:
                unnamed.append(atom("stale", "ball"))
            if ball.velocity.x > cfg.moving_speed:
                unnamed.append(atom("ballMoving", "toThem"))
            elif ball.velocity.x < -cfg.moving_speed:
                unnamed.append(atom("ballMoving", "toUs"))
        points: dict[Key, tuple[float, float]] = {}
        for key, seen in robots.items():
            if seen is None:
                named.append(("lost", key, (), ()))
                continue
            points[key] = (seen.point.x, seen.point.y)
            named.append(("pos", key, (zone(seen.point.x), lane(seen.point.y)), ()))
            if seen.stale:
                named.append(("stale", key, (), ()))
        # the ball and the robots around it
        if ball is not None:
            bx, by = ball.point.x, ball.point.y
            distances = {key: math.hypot(x - bx, y - by) for key, (x, y) in points.items()}
            for key, dist in distances.items():
                bucket = "near" if dist < cfg.near else "mid" if dist < cfg.mid else "far"
                named.append(("ballDist", key, (), (bucket,)))
            holder = self._holder(robots, ball, distances)
            if holder is not None:
                named.append(("hasBall", holder, (), ()))
            if distances:
                closest = min(distances, key=lambda k: (distances[k], k))
                named.append(("closest", closest, (), ()))
                mates = {k: v for k, v in distances.items() if k[0] == self.team}
                if mates:
                    mate = min(mates, key=lambda k: (mates[k], k))
                    named.append(("closestMate", mate, (), ()))
        goal = geo.their_goal()
        numbers, ids = self._named_numbers, []
        for entry in named:
            number = numbers.get(entry)
            if number is None:
                number = numbers[entry] = len(self._named_atoms)
                self._named_atoms.append(entry)
            ids.append(number)
        self._percept = PerceptFrame(
            tuple(unnamed), tuple(ids), points,
            None if ball is None else (ball.point.x, ball.point.y), (goal.x, goal.y))
        return self._percept

    def referee(self, kind: str, team: str | None) -> None:
        """Take the referee's state of play (referee.py's GameState kind and team)."""
        if kind in ("kickoff", "free_kick"):
            whose = "our" if team == self.team else "their"
            self.game_state = whose + ("Kickoff" if kind == "kickoff" else "FreeKick")
        else:
            self.game_state = kind

    def _holder(self, robots: dict[Key, Seen | None], ball: Seen,
                distances: dict[Key, float]) -> Key | None:
        cfg = self.config
        holders = []
        for key, dist in distances.items():
            seen = robots[key]
            if seen is None or dist > cfg.possession_distance:
                continue
            bearing = wrap_angle((ball.point - seen.point).angle - seen.theta)
            if abs(bearing) < cfg.possession_bearing:
                holders.append((dist, key))
        return min(holders)[1] if holders else None


def blocked_ways(start: tuple[float, float], mine: Key,
                 targets: Iterable[tuple[str, tuple[float, float], Key | None]],
                 points: dict[Key, tuple[float, float]], margin: float) -> list[str]:
    """The targets (name, end, and the robot at the end if one is) whose straight way from
    ``start`` (robot ``mine``'s place) some other robot blocks: a robot's centre within
    ``margin`` of the way, between its ends (ignoring the last ``margin`` before the end: the
    target itself stands there). Plain (x, y) floats: it runs for every way of every robot,
    every frame, so the other robots are taken relative to ``start`` once, not once a way."""
    sx, sy = start
    others = [(key, px - sx, py - sy) for key, (px, py) in points.items() if key != mine]
    ways: list[str] = []
    for name, (ex, ey), end_key in targets:
        wx, wy = ex - sx, ey - sy
        length = math.hypot(wx, wy)
        if length < 1e-6:
            continue
        ux, uy = wx / length, wy / length
        limit = length - margin
        for key, rx, ry in others:
            if key == end_key:
                continue
            along = rx * ux + ry * uy
            if 0.0 < along < limit and abs(ux * ry - uy * rx) < margin:
                ways.append(name)
                break
    return ways
