"""Agent-level tests, in the style of Jason's: a situation set directly in the world, then
"within N cycles agent X selects plan P", "the robot reaches the ball", "the keeper blocks
the shot". Perfect vision, seeded; the opponents are the baseline or statues that only guard
their goal line (tests/fixtures/teams/statues)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace

import pytest
from pymunk import Vec2d

from bdi import paths
from bdi.executive.control import Bounds, wall_push
from bdi.executive.plans import PLAN_TYPES
from bdi.match import FrameReport, Match, MatchOptions
from bdi.tools.check import read_plan_library
from soccersim import BLUE, YELLOW
from soccersim.config import WorldConfig, perfect_vision

FIXTURES = paths.ROOT / "tests" / "fixtures" / "teams"
STATUES = str(FIXTURES / "statues")
# one role of the paper team among statues: tests/fixtures/teams/paper-<role>
STRIKER, KEEPER, DEFENDERS = (str(FIXTURES / f"paper-{r}")
                              for r in ("striker", "keeper", "defenders"))
WORLD = WorldConfig().with_(vision=perfect_vision())


def situation(yellow: str = STATUES, blue: str = "paper", world: WorldConfig = WORLD) -> Match:
    """A match whose first kick-off has happened; tests then place the robots and the ball."""
    return Match(MatchOptions(blue=blue, yellow=yellow, seed=3, world=world,
                              half_seconds=600.0, halves=1))


def within(match: Match, cycles: int, happened: Callable[[FrameReport], bool]) -> int | None:
    """Step until ``happened`` (returns the cycle it happened in), or None after ``cycles``."""
    for cycle in range(1, cycles + 1):
        if happened(match.step()):
            return cycle
    return None


def selects(match: Match, team: str, number: int, plan: str) -> Callable[[FrameReport], bool]:
    index = match.agents.index(match.agent(team, number))

    def check(report: FrameReport) -> bool:
        cycle = report.steps[index].cycle
        selected = None if cycle is None else cycle.deliberation.selected
        return selected is not None and str(selected.plan) == plan
    return check


def distance_to_ball(match: Match, team: str, number: int) -> float:
    robot = match.sim.world.robots[(team, number)].state().pose
    ball = match.sim.world.ball_state()
    return math.hypot(robot.x - ball.x, robot.y - ball.y)


def test_striker_goes_for_a_loose_ball_in_their_half() -> None:
    m = situation(blue=STRIKER)  # the yellow statues stand at (0.68, +-0.42) and (1.2, -0.42)
    m.place(BLUE, 1, -0.3, 0.2, 0.0)
    m.place_ball(0.3, 0.0)
    assert within(m, 5, selects(m, BLUE, 1, "shoot")) is not None
    assert within(m, 150, lambda r: distance_to_ball(m, BLUE, 1) < 0.14) is not None


def test_striker_contests_a_ball_in_our_half_too() -> None:
    m = situation(blue=STRIKER)
    m.place_ball(-0.8, -0.4)
    assert within(m, 5, selects(m, BLUE, 1, "shoot")) is not None


def test_striker_scores_against_statues() -> None:
    m = situation(blue=STRIKER)
    m.place(BLUE, 1, 0.1, 0.0, 0.0)
    m.place_ball(0.35, 0.05)
    # the statues' keeper guards, and a statue now holds its ground against a ball pushed
    # into it (the motors' curve): four stuck balls and restarts, the goal at 71 s
    assert within(m, 2400, lambda r: any(e.kind == "goal" and e.team == BLUE
                                        for e in r.events)) is not None


def test_keeper_clears_the_ball_at_its_front() -> None:
    m = situation(blue=KEEPER)
    m.place(BLUE, 0, -1.15, 0.05, 0.0)
    m.place_ball(-1.05, 0.05)
    keeper = m.agents.index(m.agent(BLUE, 0))
    assert within(m, 5, lambda r: (c := r.steps[keeper].cycle) is not None
                  and c.deliberation.reaction is not None
                  and str(c.deliberation.reaction.plan) == "clear") is not None
    # the ball leaves our penalty area
    assert within(m, 200, lambda r: m.sim.world.ball_state().x > -1.02) is not None


@pytest.mark.parametrize("aim_y", [-0.15, 0.0, 0.12])
def test_keeper_blocks_a_shot(aim_y: float) -> None:
    m = situation(blue=KEEPER)
    for n in (1, 2, 3):
        m.place(BLUE, n, 0.5, 0.6 - 0.3 * n, 0.0)  # statues, far from the shot
    start = (-0.5, 0.2)
    dx, dy = -1.37 - start[0], aim_y - start[1]
    speed = 1.1 / math.hypot(dx, dy)
    m.place_ball(*start, dx * speed, dy * speed)
    goal = within(m, 120, lambda r: any(e.kind == "goal" for e in r.events))
    assert goal is None, "the keeper let the shot in"


def test_defender_clears_a_ball_in_its_lane() -> None:
    m = situation(blue=DEFENDERS)
    m.place(BLUE, 2, -0.9, 0.3, 0.0)
    m.place_ball(-0.75, 0.35)
    assert within(m, 5, lambda r: selects(m, BLUE, 2, "clear")(r)
                  or selects(m, BLUE, 2, "pass(t1)")(r)) is not None
    # out of our two defensive bands
    assert within(m, 300, lambda r: m.sim.world.ball_state().x > -0.35) is not None


def test_defender_marks_an_opponent_in_its_part_of_our_area() -> None:
    m = situation(blue=DEFENDERS, yellow="baseline")
    m.place_ball(0.9, 0.3)  # up the field: the left defender goes for it, the last man stays
    m.place(YELLOW, 1, -0.55, -0.35, math.pi)  # an opponent in our area, in the right lane
    m.place(BLUE, 3, -0.75, -0.2, 0.0)  # the right defender marks it
    assert within(m, 3, selects(m, BLUE, 3, "mark(o1)")) is not None
    assert within(m, 3, selects(m, BLUE, 2, "shoot")) is not None


def test_baseline_chasers_always_shoot() -> None:
    m = situation(yellow="baseline")
    chasers = [m.agents.index(m.agent(YELLOW, n)) for n in (1, 2, 3)]
    for _ in range(60):
        report = m.step()
        for i in chasers:
            cycle = report.steps[i].cycle
            assert cycle is not None and cycle.deliberation.selected is not None
            assert str(cycle.deliberation.selected.plan) == "shoot"


def test_a_plan_that_succeeds_stops_being_the_running_plan() -> None:
    m = situation(blue=DEFENDERS)
    m.place(BLUE, 3, -0.3, 0.0, math.pi)  # the ball far up the field: the right defender,
    m.place_ball(0.9, -0.3)  # the last man, goes to cover its lane in our area
    defender = m.agent(BLUE, 3)
    index = m.agents.index(defender)
    assert within(m, 5, selects(m, BLUE, 3, "goto(myArea,right)")) is not None
    done = within(m, 400, lambda r: r.steps[index].status == "succeeded")
    assert done is not None
    assert defender.planner.running is None  # the next cycle sees no running plan
    report = m.step()
    assert report.steps[index].cycle is not None and report.steps[index].cycle.sent


def test_after_a_restart_the_striker_goes_straight_for_the_ball() -> None:
    """At a restart the robots are put back in place while the camera's last packet still
    shows the field before: acting on it, the striker (on its way up the field, turning) went
    on turning after the kick-off and lost the race for the ball."""
    delayed = WORLD.with_(vision=replace(perfect_vision(), delay_frames=1))
    m = situation(blue=STRIKER, world=delayed)
    m.place(BLUE, 1, 0.8, 0.5, math.pi)  # it turns to go and wait at the centre of their area
    m.place_ball(-1.3, 0.0, -0.6, 0.0)  # into our goal: we kick off, the striker behind the ball
    assert within(m, 30, lambda r: any(e.kind == "kickoff" for e in r.events)) is not None
    start = m.sim.world.robots[(BLUE, 1)].state().pose
    for _ in range(15):  # half a second
        m.step()
    pose = m.sim.world.robots[(BLUE, 1)].state().pose
    assert pose.x - start.x > 0.05 and abs(pose.y - start.y) < 0.01 and abs(pose.theta) < 0.05


def test_the_executive_implements_exactly_the_plan_library() -> None:
    assert set(PLAN_TYPES) == read_plan_library(paths.PLAN_LIBRARY)


@pytest.mark.parametrize("ball, aim, pushed_to, line", [
    ((0.0, 0.0), (1.47, 0.0), None, None),  # room all round: no wall push
    ((0.3, 0.7), (1.47, 0.0), (0.9, 0.7), None),  # along the side wall, forward
    ((0.3, -0.7), (-1.47, 0.0), (-0.3, -0.7), None),  # along it, backward
    ((-1.35, 0.24), (1.37, 0.3), (-1.35, 0.84), (-1.285, 0.0)),  # our end: away from the middle
    ((-1.35, -0.1), (1.37, 0.3), (-1.35, -0.7), (-1.285, 0.0)),
    ((1.3, 0.1), (1.47, 0.17), None, None),  # their end, aiming into it: room behind
    ((1.35, 0.64), (1.47, 0.17), (1.35, 0.04), (1.285, 0.0)),  # their corner: to the mouth
    ((-1.35, 0.64), (1.47, 0.17), (-0.75, 0.64), None),  # our corner: along the side
])
def test_wall_push(ball: tuple[float, float], aim: tuple[float, float],
                   pushed_to: tuple[float, float] | None,
                   line: tuple[float, float] | None) -> None:
    push = wall_push(Vec2d(*ball), Vec2d(*aim), Bounds(1.37, 0.7625))
    if pushed_to is None:
        assert push is None
        return
    assert push is not None
    assert push.aim.x == pytest.approx(pushed_to[0]) and push.aim.y == pytest.approx(pushed_to[1])
    if line is None:  # along a side wall: from the clamped spot behind the ball
        assert push.hug is None
        return
    # along an end wall, on a line: its coordinate across the wall is fixed, the other kept
    assert push.hug is not None
    on_line = push.hug(Vec2d(0.0, 0.0))
    assert on_line.x == pytest.approx(line[0]) and on_line.y == pytest.approx(line[1])


@pytest.mark.parametrize("ball_y, robot, keeper_y", [
    (0.24, (-1.28, 0.33, -1.47), -0.6),  # seed 3 v the baseline, 34 s: the ball at the post
    (0.18, (-1.22, 0.06, 1.5), -0.6),  # on the middle's side of the ball, facing away
    (0.24, (-1.22, 0.12, 1.5), 0.0),  # the same, the keeper in the middle of the goal
])
def test_defender_does_not_push_a_ball_on_our_goal_line_in(
        ball_y: float, robot: tuple[float, float, float], keeper_y: float) -> None:
    # no room behind the ball toward their goal: it goes along the line, away from the middle,
    # or stays until the referee restarts it; circling it used to push it over the line
    m = situation(blue=DEFENDERS)
    m.place(BLUE, 0, -1.26, keeper_y, math.pi / 2)
    m.place(BLUE, 2, *robot)
    m.place(BLUE, 3, -0.3, -0.5, 0.0)
    m.place_ball(-1.36, ball_y)
    assert within(m, 300, lambda r: any(e.kind == "goal" for e in r.events)) is None
