"""Soccer statistics from the true world state (bdi.match.statistics, specs/world.md): each
count driven by a few hand-made frames, and the whole set checked on a real match."""

from __future__ import annotations

from dataclasses import dataclass, field

import clingo
import pytest

from bdi.match import MatchOptions, play
from bdi.match.statistics import SoccerStatistics, StatisticsCollector
from soccersim.config import WorldConfig
from soccersim.frame import BLUE, YELLOW
from soccersim.referee import Event
from soccersim.world import Pose, RobotState, WorldState

CONFIG = WorldConfig()
#: where each robot stands in the hand-made frames: blue attacks toward +x
STANDS = {(BLUE, 0): (-1.2, 0.0), (BLUE, 1): (0.0, 0.0), (BLUE, 2): (0.0, 0.5),
          (BLUE, 3): (1.2, -0.2),
          (YELLOW, 0): (1.2, 0.0), (YELLOW, 1): (0.4, -0.5)}


@dataclass
class Frame:
    """What the collector reads of a match.FrameReport: the true world and the events."""

    world: WorldState
    events: tuple[Event, ...] = field(default_factory=tuple)
    agents: tuple[str, ...] = ()
    steps: tuple[Acted, ...] = ()


@dataclass
class Acted:
    """What the collector reads of an agent's executive.Step: the plan it ran (no cycle)."""

    was_running: clingo.Symbol | None
    cycle: None = None


class Play:
    """Feeds the collector frames in which robots touch the ball and the ball rolls."""

    def __init__(self) -> None:
        self.collector = StatisticsCollector(CONFIG)
        self.touches = 0
        self.last: tuple[str, int] | None = None
        self.step = 0

    def frame(self, ball: tuple[float, float, float, float], *events: Event,
              touch: tuple[str, int] | None = None, plan: str | None = None) -> None:
        """One frame; ``plan``: the schematic plan the touching robot runs in it."""
        if events:  # a restart: the world the frame reports is the one after it
            self.last, ball = None, (0.0, 0.0, 0.0, 0.0)
        if touch is not None:
            self.touches += 1
            self.last = touch
        self.step += 1
        robots = tuple(RobotState(t, n, Pose(x, y, 0.0), 0.0, 0.0)
                       for (t, n), (x, y) in STANDS.items())
        world = WorldState(self.step * CONFIG.frame_time, self.step,
                           Pose(ball[0], ball[1], 0.0, ball[2], ball[3]), robots,
                           self.last, self.touches)
        acting = () if touch is None or plan is None else (
            (f"{touch[0]}/{touch[1]}",), (Acted(clingo.Function(plan, [clingo.Number(2)])),))
        self.collector.observe(Frame(world, events, *acting))  # type: ignore[arg-type]

    def kick(self, robot: tuple[str, int], vx: float, vy: float,
             plan: str | None = None) -> None:
        """The robot touches the ball beside it, which then rolls 0.4 m away."""
        x, y = STANDS[robot]
        self.frame((x + 0.1, y, vx, vy), touch=robot, plan=plan)
        speed = max(1e-9, (vx * vx + vy * vy) ** 0.5)
        self.frame((x + 0.4 * vx / speed, y + 0.4 * vy / speed, vx, vy))

    def receive(self, robot: tuple[str, int]) -> None:
        x, y = STANDS[robot]
        self.frame((x + 0.1, y, 0.0, 0.0), touch=robot)

    @property
    def stats(self) -> SoccerStatistics:
        return self.collector.stats


def _completed_pass(p: Play) -> None:
    p.kick((BLUE, 1), 0.0, 1.0)
    p.receive((BLUE, 2))


def _intercepted_pass(p: Play) -> None:
    p.kick((BLUE, 1), 0.0, -1.0)
    p.receive((YELLOW, 1))


def _pass_played_and_received(p: Play) -> None:
    p.kick((BLUE, 1), 0.0, 1.0, plan="pass")
    p.receive((BLUE, 2))


def _pass_played_and_intercepted(p: Play) -> None:
    p.kick((BLUE, 1), 0.0, -1.0, plan="pass")
    p.receive((YELLOW, 1))


def _clearance_to_a_teammate(p: Play) -> None:  # completed, but not played as a pass
    p.kick((BLUE, 1), 0.0, 1.0, plan="clear")
    p.receive((BLUE, 2))


def _pass_played_ended_by_a_restart(p: Play) -> None:
    p.kick((BLUE, 1), 0.0, 1.0, plan="pass")
    p.frame((0.0, 0.0, 0.0, 0.0), Event(1.0, "stuck", None, at=(0.0, 0.7)))


def _shot_from_a_pass_plan(p: Play) -> None:  # at the goal: a shot whatever the plan meant
    p.kick((BLUE, 1), 2.0, 0.1, plan="pass")


def _dribble(p: Play) -> None:
    p.kick((BLUE, 1), 0.0, 1.0)
    p.receive((BLUE, 1))


def _pass_ended_by_a_restart(p: Play) -> None:
    p.kick((BLUE, 1), 0.0, 1.0)
    p.frame((0.0, 0.0, 0.0, 0.0), Event(1.0, "stuck", None, at=(0.0, 0.7)))


def _shot_on_target(p: Play) -> None:
    p.kick((BLUE, 1), 2.0, 0.1)


def _shot_wide(p: Play) -> None:  # crosses the line 0.41 m from the goal's centre
    p.kick((BLUE, 1), 2.0, 0.6)


def _too_slow_to_reach_the_line(p: Play) -> None:  # a pass attempt, not a shot
    p.kick((BLUE, 1), 0.5, 0.0)
    p.receive((YELLOW, 1))


def _a_slow_ball_left_behind(p: Play) -> None:  # lost, not played: neither pass nor shot
    p.kick((BLUE, 1), 0.1, 0.0)
    p.receive((YELLOW, 1))


def _keeper_own_goal(p: Play) -> None:
    p.kick((BLUE, 0), -0.5, 0.0)
    p.frame((-1.4, 0.0, -0.5, 0.0), Event(2.0, "goal", YELLOW, touch=(BLUE, 0)))


def _goal(p: Play) -> None:
    p.kick((BLUE, 1), 2.0, 0.0)
    p.frame((1.4, 0.0, 2.0, 0.0), Event(2.0, "goal", BLUE, touch=(BLUE, 1)))


def _goal_pushed_in(p: Play) -> None:  # dribbled over the line: no release, still a shot
    p.frame((1.3, -0.2, 0.3, 0.0), touch=(BLUE, 3))
    p.frame((1.4, -0.2, 0.3, 0.0), Event(2.0, "goal", BLUE, touch=(BLUE, 3)))


COUNTS = ("passes_attempted", "passes_completed", "passes_played", "passes_received", "shots",
          "shots_on_target", "goals", "own_goals", "keeper_own_goals")
NONE = (0, 0, 0, 0, 0, 0, 0, 0, 0)
CASES = [  # play, then the counts of COUNTS for blue and for yellow
    (_completed_pass, (1, 1, 0, 0, 0, 0, 0, 0, 0), NONE),
    (_intercepted_pass, (1, 0, 0, 0, 0, 0, 0, 0, 0), NONE),
    (_pass_played_and_received, (1, 1, 1, 1, 0, 0, 0, 0, 0), NONE),
    (_pass_played_and_intercepted, (1, 0, 1, 0, 0, 0, 0, 0, 0), NONE),
    (_clearance_to_a_teammate, (1, 1, 0, 0, 0, 0, 0, 0, 0), NONE),
    (_pass_played_ended_by_a_restart, (1, 0, 1, 0, 0, 0, 0, 0, 0), NONE),
    (_shot_from_a_pass_plan, (0, 0, 0, 0, 1, 1, 0, 0, 0), NONE),
    (_dribble, NONE, NONE),
    (_pass_ended_by_a_restart, (1, 0, 0, 0, 0, 0, 0, 0, 0), NONE),
    (_shot_on_target, (0, 0, 0, 0, 1, 1, 0, 0, 0), NONE),
    (_shot_wide, (0, 0, 0, 0, 1, 0, 0, 0, 0), NONE),
    (_too_slow_to_reach_the_line, (1, 0, 0, 0, 0, 0, 0, 0, 0), NONE),
    (_a_slow_ball_left_behind, NONE, NONE),
    # a release away from the opponent goal is a pass attempt; the goal's restart ends it
    (_keeper_own_goal, (1, 0, 0, 0, 0, 0, 0, 1, 1), (0, 0, 0, 0, 0, 0, 1, 0, 0)),
    (_goal, (0, 0, 0, 0, 1, 1, 1, 0, 0), NONE),
    (_goal_pushed_in, (0, 0, 0, 0, 1, 1, 1, 0, 0), NONE),
]


@pytest.mark.parametrize(("play_it", "blue", "yellow"), CASES,
                         ids=[c[0].__name__[1:] for c in CASES])
def test_counts(play_it, blue, yellow) -> None:  # type: ignore[no-untyped-def]
    p = Play()
    play_it(p)
    assert tuple(getattr(p.stats, name)[BLUE] for name in COUNTS) == blue
    assert tuple(getattr(p.stats, name)[YELLOW] for name in COUNTS) == yellow


def test_possession_crowding_and_the_wall() -> None:
    p = Play()
    for _ in range(30):  # blue has it, by the side wall, its field player 1 beside it
        p.frame((0.1, 0.0, 0.0, 0.0), touch=None if p.last else (BLUE, 1))
    for _ in range(10):  # yellow has it, at the side wall, nobody near
        p.frame((-0.6, CONFIG.field.half_width - 0.05, 0.0, 0.0),
                touch=None if p.last == (YELLOW, 1) else (YELLOW, 1))
    s = p.stats
    assert s.possession(BLUE) == pytest.approx(0.75)
    assert s.possession(YELLOW) == pytest.approx(0.25)
    assert s.crowding == pytest.approx(30 / 40)  # blue 1 within 0.3 m for 30 of 40 frames
    assert s.wall_seconds == pytest.approx(10 * CONFIG.frame_time)


def test_stuck_restarts_and_the_json_round_trip() -> None:
    p = Play()
    _pass_ended_by_a_restart(p)
    _completed_pass(p)
    _pass_played_and_received(p)
    s = p.stats
    assert s.stuck_restarts == [(0.0, 0.7)]
    back = SoccerStatistics.from_json(s.to_json())
    assert back.to_json() == s.to_json()
    turned = s.swapped()
    assert turned.passes_attempted == {BLUE: 0, YELLOW: 3}
    assert turned.passes_played == turned.passes_received == {BLUE: 0, YELLOW: 1}
    assert turned.stuck_restarts == [(-0.0, -0.7)]
    total = SoccerStatistics()
    total.add(s)
    total.add(turned)
    assert total.passes_attempted == {BLUE: 3, YELLOW: 3} and total.frames == 2 * s.frames
    # a summary written before the played passes were counted reads back with none
    old = {k: v for k, v in s.to_json().items() if k not in ("passes_played", "passes_received")}
    assert SoccerStatistics.from_json(old).passes_played == {BLUE: 0, YELLOW: 0}


def test_a_real_match_counts_what_its_referee_saw() -> None:
    result = play(MatchOptions(seed=4, halves=1, half_seconds=30))
    s = result.statistics
    assert s.goals == result.score
    goals = [e for e in result.events if e.kind == "goal"]
    assert sum(s.own_goals.values()) == sum(
        1 for e in goals if e.touch is not None and e.touch[0] != e.team)
    assert len(s.stuck_restarts) == sum(1 for e in result.events if e.kind == "stuck")
    assert abs(s.seconds - 30) <= 2 * CONFIG.frame_time
    assert 0 < s.crowding < 6 and 0 <= s.wall_seconds <= s.seconds
    assert all(s.passes_completed[t] <= s.passes_attempted[t] for t in (BLUE, YELLOW))
    assert all(s.passes_received[t] <= s.passes_played[t] <= s.passes_attempted[t]
               for t in (BLUE, YELLOW))
    assert all(s.shots_on_target[t] <= s.shots[t] for t in (BLUE, YELLOW))
    assert sum(s.possession(t) for t in (BLUE, YELLOW)) == pytest.approx(1.0)
