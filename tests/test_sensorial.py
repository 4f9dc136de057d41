"""The sensorial sub-layer: vision packets in, percepts out (asp/executive/sensorial.lp's atoms)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bdi import paths
from bdi.compiler import compile_agent
from bdi.engine import Deliberator
from bdi.executive.sensorial import SensorialConfig, TeamView
from soccersim import BLUE, YELLOW
from soccersim.config import FieldConfig
from soccersim.packets import BallDetection, RobotDetection, VisionPacket

FIELD = FieldConfig()


def packet(ball: tuple[float, float, float, float] | None,
           robots: dict[tuple[str, int], tuple[float, float, float]], t: float = 0.0,
           ) -> VisionPacket:
    return VisionPacket(0, t, None if ball is None else BallDetection(*ball),
                        tuple(RobotDetection(team, n, x, y, th, 0.0, 0.0, 0.0)
                              for (team, n), (x, y, th) in robots.items()))


def percept(view: TeamView, me: int, ours: int = 0, theirs: int = 0) -> set[str]:
    return {str(a) for a in view.percept(me, ours, theirs)}


# (situation, the team whose view it is, the agent's number, atoms expected, atoms not expected)
ROBOTS = {(BLUE, 0): (-1.25, 0.0, 0.0), (BLUE, 1): (0.2, 0.0, 0.0),
          (YELLOW, 0): (1.25, 0.0, math.pi), (YELLOW, 1): (-0.6, 0.5, math.pi)}
CASES = [
    ("zones and lanes in blue's frame", (0.315, 0.0, 0.0, 0.0), BLUE, 1,
     {"pos(middle,center,me)", "pos(myPenArea,center,t0)", "pos(opPenArea,center,o0)",
      "pos(myArea,left,o1)", "pos(middle,center,ball)"}, set()),
    ("yellow sees the field turned round", (0.315, 0.0, 0.0, 0.0), YELLOW, 1,
     {"pos(opArea,right,me)", "pos(myPenArea,center,t0)", "pos(opPenArea,center,o0)",
      "pos(middle,center,o1)"}, set()),
    ("the ball at my front is mine", (0.315, 0.0, 0.0, 0.0), BLUE, 1,
     {"hasBall(me)", "closest(me)", "closestMate(me)", "ballDist(me,near)"}, {"hasBall(o1)"}),
    ("a ball behind a robot is not held", (0.1, 0.0, 0.0, 0.0), BLUE, 1,
     {"ballDist(me,near)"}, {"hasBall(me)"}),
    ("the opponent's ball", (-0.71, 0.5, 0.0, 0.0), BLUE, 1,
     {"hasBall(o1)", "closest(o1)", "closestMate(t0)", "ballDist(me,far)"}, {"hasBall(me)"}),
    ("the ball rolling toward our goal", (0.0, 0.3, -0.5, 0.0), BLUE, 1,
     {"ballMoving(toUs)"}, {"ballMoving(toThem)"}),
    ("the same ball, for yellow", (0.0, 0.3, -0.5, 0.0), YELLOW, 1,
     {"ballMoving(toThem)"}, {"ballMoving(toUs)"}),
    ("the teammate stands on my way to goal", (0.0, -0.6, 0.0, 0.0), BLUE, 0,
     {"pathBlocked(goal)"}, {"pathBlocked(t1)", "pathBlocked(ball)"}),
    ("their keeper stands on my way to goal", (0.0, -0.6, 0.0, 0.0), BLUE, 1,
     {"pathBlocked(goal)"}, {"pathBlocked(t0)", "pathBlocked(ball)"}),
]


@pytest.mark.parametrize(("name", "ball", "team", "me", "present", "absent"), CASES,
                         ids=[c[0] for c in CASES])
def test_percept_table(name, ball, team, me, present, absent) -> None:
    view = TeamView(team, FIELD, players=2)
    view.update(packet(ball, ROBOTS), 0.0)
    got = percept(view, me)
    assert present <= got, sorted(got)
    assert not absent & got


@pytest.mark.parametrize(("ours", "theirs", "state"), [(0, 2, "losing"), (1, 1, "tied"),
                                                       (3, 1, "winning")])
def test_score_state(ours: int, theirs: int, state: str) -> None:
    view = TeamView(BLUE, FIELD, players=2)
    view.update(packet((0, 0, 0, 0), ROBOTS), 0.0)
    got = percept(view, 1, ours, theirs)
    assert state in got and not {"losing", "tied", "winning"} - {state} & got


def test_missing_objects_go_stale_then_lost() -> None:
    config = SensorialConfig(stale_after=0.1, lost_after=1.0)
    view = TeamView(BLUE, FIELD, players=2, config=config)
    view.update(packet((0.0, 0.0, 0.3, 0.0), ROBOTS, t=0.0), 0.0)
    missing = {k: v for k, v in ROBOTS.items() if k != (YELLOW, 1)}
    view.update(packet(None, missing, t=0.5), 0.5)  # the ball and o1 not seen
    got = percept(view, 1)
    assert {"stale(ball)", "stale(o1)", "pos(myArea,left,o1)"} <= got
    # the stale ball rolled on with its velocity: 0.15 m in half a second
    seen = view.seen_ball()
    assert seen is not None and seen.point.x == pytest.approx(0.15)
    view.update(None, 1.2)  # a lost frame, and more than a second since
    got = percept(view, 1)
    assert {"lost(ball)", "lost(o1)"} <= got
    assert not any(a.startswith(("pos(middle,center,ball", "hasBall", "closest")) for a in got)
    assert not any(a.endswith(",o1)") and a.startswith("pos") for a in got)


def test_a_restart_forgets_the_field_as_it_was() -> None:
    """The referee moves everything at a restart; a packet from an image taken before it (on
    its way, the camera's delay) shows the old field and is ignored, a later one is taken."""
    view = TeamView(BLUE, FIELD, players=2)
    view.update(packet((-1.2, 0.3, -0.4, 0.0), ROBOTS, t=10.0), 10.0)
    view.restart(10.02)
    view.update(packet((-1.2, 0.3, -0.4, 0.0), ROBOTS, t=10.0), 10.033)  # taken before
    assert view.seen_ball() is None and view.seen_robot((BLUE, 1)) is None
    assert {"lost(ball)", "lost(me)", "lost(o1)"} <= percept(view, 1)
    view.update(packet((0.0, 0.0, 0.0, 0.0), ROBOTS, t=10.033), 10.066)  # taken after
    seen = view.seen_ball()
    assert seen is not None and seen.point.x == 0.0 and "pos(middle,center,ball)" in \
        percept(view, 1)


def test_every_percept_is_admissible_for_the_team_agents() -> None:
    """Random world states (and lost objects): every percept the sensorial layer builds is
    accepted by every shipped team agent, whose constraints define the admissible ones."""
    rng = np.random.default_rng(5)
    deliberators = [Deliberator(compile_agent([str(p)])) for p in paths.shipped_agents()
                    if "teams" in p.parts]
    hl, hw = FIELD.half_length, FIELD.half_width
    for trial in range(150):
        robots = {(team, n): (rng.uniform(-hl, hl), rng.uniform(-hw, hw),
                              rng.uniform(-math.pi, math.pi))
                  for team in (BLUE, YELLOW) for n in range(4) if rng.random() > 0.1}
        ball = None if rng.random() < 0.1 else (rng.uniform(-hl, hl), rng.uniform(-hw, hw),
                                                rng.normal(0, 0.5), rng.normal(0, 0.5))
        for team in (BLUE, YELLOW):
            view = TeamView(team, FIELD, players=4)
            view.update(packet(ball, robots, t=0.0), 5.0 if trial % 7 == 0 else 0.0)
            atoms = view.percept(int(rng.integers(4)), int(rng.integers(3)),
                                 int(rng.integers(3)))
            for d in deliberators:
                d.deliberate(atoms, None)  # raises on an inadmissible percept


def test_names_are_relative_to_the_agent() -> None:
    view = TeamView(YELLOW, FIELD, players=2)
    assert view.name((YELLOW, 1), 1) == "me"
    assert view.name((YELLOW, 0), 1) == "t0"
    assert view.name((BLUE, 1), 1) == "o1"
