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
from .tracker import ObjectTracker, TrackerConfig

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
                             blocking_distance=0.2, tracker=TrackerConfig()),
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


class TeamView:
    """The world model of one team: every object as its camera last saw it."""

    def __init__(self, team: str, field: FieldConfig, players: int,
                 config: SensorialConfig | None = None) -> None:
        self.team = team
        self.d = attack_direction(team)
        self.geometry = FieldGeometry(field)
        self.config = config or SensorialConfig()
        self.players = players
        self.ball: Estimate | None = None
        self.robots: dict[Key, Estimate] = {}
        self.now = 0.0
        self._names: dict[tuple[Key, int], str] = {}
        #: what every agent of the team sees this frame, made once per frame
        self._frame: tuple[Seen | None, dict[Key, Seen | None]] | None = None
        #: images taken before this time show the field before a restart moved everything
        self._restarted_at = -math.inf
        #: the referee's state of play as the team sees it (gameState/1: halt, stop,
        #: running, ourKickoff, theirKickoff, ourFreeKick, theirFreeKick); None in a league
        #: without one (the paper's)
        self.game_state: str | None = None
        tracking = self.config.tracker
        self.tracker = None if tracking is None else ObjectTracker(tracking)

    # -- the world model
    def update(self, packet: VisionPacket | None, now: float) -> None:
        """Take a packet (None for a lost frame) at time ``now``."""
        self.now = now
        self._frame = None
        if packet is None or packet.timestamp < self._restarted_at:
            return
        d, t = self.d, packet.timestamp
        if packet.ball is not None:
            b = packet.ball
            x, y, vx, vy = b.x, b.y, b.vx, b.vy
            if self.tracker is not None:
                track = self.tracker.observe("ball", t, x, y, ball=True)
                x, y, vx, vy = track.x, track.y, track.vx, track.vy
            self.ball = Estimate(d * x, d * y, 0.0, d * vx, d * vy, t)
        for r in packet.robots:
            x, y, theta, vx, vy = r.x, r.y, r.theta, r.vx, r.vy
            if self.tracker is not None:
                track = self.tracker.observe((r.team, r.number), t, x, y, theta)
                x, y, theta, vx, vy = track.x, track.y, track.theta, track.vx, track.vy
            if d < 0:
                theta = wrap_angle(theta + math.pi)
            self.robots[(r.team, r.number)] = Estimate(d * x, d * y, theta, d * vx, d * vy, t)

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
        cfg, geo = self.config, self.geometry
        atoms: list[clingo.Symbol] = []
        zone, lane = geo.zone, geo.lane
        ball, robots = self.seen_all()
        ball_name = "ball"
        # where everything is, or that it is stale or lost
        if ball is None:
            atoms.append(atom("lost", ball_name))
        else:
            atoms.append(atom("pos", zone(ball.point.x), lane(ball.point.y), ball_name))
            if ball.stale:
                atoms.append(atom("stale", ball_name))
            if ball.velocity.x > cfg.moving_speed:
                atoms.append(atom("ballMoving", "toThem"))
            elif ball.velocity.x < -cfg.moving_speed:
                atoms.append(atom("ballMoving", "toUs"))
        for key, seen in robots.items():
            name = self.name(key, me)
            if seen is None:
                atoms.append(atom("lost", name))
                continue
            atoms.append(atom("pos", zone(seen.point.x), lane(seen.point.y), name))
            if seen.stale:
                atoms.append(atom("stale", name))
        # the ball and the robots around it
        if ball is not None:
            bx, by = ball.point.x, ball.point.y
            distances = {key: math.hypot(seen.point.x - bx, seen.point.y - by)
                         for key, seen in robots.items() if seen is not None}
            for key, dist in distances.items():
                bucket = "near" if dist < cfg.near else "mid" if dist < cfg.mid else "far"
                atoms.append(atom("ballDist", self.name(key, me), bucket))
            holder = self._holder(robots, ball, distances)
            if holder is not None:
                atoms.append(atom("hasBall", self.name(holder, me)))
            if distances:
                closest = min(distances, key=lambda k: (distances[k], k))
                atoms.append(atom("closest", self.name(closest, me)))
                mates = {k: v for k, v in distances.items() if k[0] == self.team}
                if mates:
                    mate = min(mates, key=lambda k: (mates[k], k))
                    atoms.append(atom("closestMate", self.name(mate, me)))
        # the straight ways from me
        mine = robots.get((self.team, me))
        if mine is not None:
            targets: list[tuple[str, Vec2d, Key | None]] = [
                ("goal", geo.their_goal(), None)]
            if ball is not None:
                targets.append((ball_name, ball.point, None))
            for key, seen in robots.items():
                if seen is not None and key[0] == self.team and key[1] != me:
                    targets.append((self.name(key, me), seen.point, key))
            for target, point, target_key in targets:
                others = (s.point for k, s in robots.items()
                          if s is not None and k != (self.team, me) and k != target_key)
                if blocked(mine.point, point, others, cfg.blocking_distance):
                    atoms.append(atom("pathBlocked", target))
        atoms.append(atom("losing" if ours < theirs else "winning" if ours > theirs else "tied"))
        if self.game_state is not None:
            atoms.append(atom("gameState", self.game_state))
        return atoms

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


def blocked(start: Vec2d, end: Vec2d, others: Iterable[Vec2d], margin: float) -> bool:
    """Whether some point lies within ``margin`` of the segment start-end, between its ends
    (ignoring the last ``margin`` before the end: the target itself stands there)."""
    sx, sy = start.x, start.y
    wx, wy = end.x - sx, end.y - sy
    length = math.hypot(wx, wy)
    if length < 1e-6:
        return False
    ux, uy = wx / length, wy / length  # plain floats: this runs for every robot, every frame
    limit = length - margin
    for p in others:
        rx, ry = p.x - sx, p.y - sy
        along = rx * ux + ry * uy
        if 0.0 < along < limit and abs(ux * ry - uy * rx) < margin:
            return True
    return False
