"""The shipped teams in the Small Size League's Division B (--league ssl-b): they play through
the referee's states, keep off the ball in stop, and the tracker gives them velocities the
camera does not."""

from __future__ import annotations

import math
import statistics

import pytest
from pymunk import Vec2d

from bdi import paths
from bdi.executive.sensorial import LEAGUE_SENSORIAL, TeamView
from bdi.match import Match, MatchOptions
from bdi.match.summary import summary_text
from soccersim import BLUE, YELLOW, Simulation, league
from soccersim.referee import SslReferee

SSL = league("ssl-b")


def ssl_match(blue: str = "paper", yellow: str = "baseline", seconds: float = 600.0,
              seed: int = 4, players: int = 6) -> Match:
    return Match(MatchOptions(blue=blue, yellow=yellow, league="ssl-b", players=players,
                              seed=seed, halves=1, half_seconds=seconds))


def until_running(match: Match) -> SslReferee:
    """Play the match to the end of its kick-off (play running); its SSL referee."""
    referee = match.sim.referee
    assert isinstance(referee, SslReferee)
    while referee.state.kind != "running":
        match.step()
    return referee


def distances_to_ball(match: Match) -> dict[str, float]:
    world = match.sim.world
    ball = world.ball.position
    return {f"{team}/{n}": (robot.body.position - ball).length
            for (team, n), robot in world.robots.items()}


@pytest.mark.parametrize("blue, yellow", [("paper", "baseline"), ("baseline", "paper")])
def test_in_stop_every_robot_keeps_half_a_metre_from_the_ball_within_two_seconds(
        blue: str, yellow: str) -> None:
    m = ssl_match(blue, yellow)
    referee = until_running(m)
    # a crowd at the touch line, and the ball going out there
    for i, (team, n) in enumerate(((BLUE, 1), (BLUE, 2), (YELLOW, 1), (YELLOW, 2), (BLUE, 3))):
        m.place(team, n, 0.7 + 0.16 * i, 2.6 + 0.1 * (i % 2), 0.0)
    m.place_ball(1.0, 2.9, 0.0, 1.5)
    while referee.state.kind != "stop":
        m.step()
    before = {team: sum(kinds.values()) for team, kinds in referee.fouls.items()}
    assert min(distances_to_ball(m).values()) < 0.5  # the crowd is there at first
    for _ in range(round(SSL.match.stop_seconds * 60) - 6):  # within 2 s of the stop
        m.step()
    near = {name: round(d, 2) for name, d in distances_to_ball(m).items() if d < 0.5}
    assert near == {}, f"in stop, near the ball: {near}"
    for _ in range(12):  # past the stop's end, where the referee measures it
        m.step()
    assert {team: sum(kinds.values()) for team, kinds in referee.fouls.items()} == before
    m.close()


def test_a_short_match_kicks_restarts_and_reports_fouls() -> None:
    m = ssl_match(seconds=8.0, seed=1)
    while not m.sim.finished:
        m.step()
    result = m.result(1.0)
    m.close()
    kinds = {e.kind for e in result.events}
    assert {"kickoff", "state", "full_time"} <= kinds
    assert m.sim.world.kicks > 0  # the kicker was used
    text = summary_text(result)
    assert "League: ssl-b" in text and "Fouls: paper" in text and "Ball out of play" in text
    assert result.fouls is not None and set(result.fouls) == {BLUE, YELLOW}


@pytest.mark.parametrize("speed", [1.0, 2.0, 3.0])
def test_the_tracker_gives_a_rolling_balls_velocity_within_a_tenth(speed: float) -> None:
    """SSL-Vision's noise (2 mm, 60 fps, 2 % missed, 2 frames of delay): after half a second
    of rolling the estimate is within 0.1 m/s of the true velocity, at the median over the
    next second within 0.05."""
    sim = Simulation(SSL, seed=7)
    for i, key in enumerate(sorted(sim.world.robots)):  # out of the ball's way
        sim.world.place_robot(*key, -4.0 + 0.4 * i, 2.8, 0.0)
    sim.world.place_ball(-3.0, -1.0, speed, 0.3 * speed)
    view = TeamView(BLUE, SSL.field, 6, LEAGUE_SENSORIAL["ssl-b"])
    errors = []
    for frame in range(90):
        f = sim.step_frame()
        view.update(f.packet, f.time)
        seen = view.seen_ball()
        if frame >= 30 and seen is not None and f.packet is not None:
            # against the ball now: it rolls at 0.26 m/s^2, so the camera's 2 frames of delay
            # cost under 0.01 m/s
            true = sim.world.ball.velocity
            errors.append(math.hypot(seen.velocity.x - true.x, seen.velocity.y - true.y))
    assert max(errors) < 0.1 and statistics.median(errors) < 0.05


KEEPER = str(paths.ROOT / "tests" / "fixtures" / "teams" / "paper-keeper")
STATUES = str(paths.ROOT / "tests" / "fixtures" / "teams" / "statues")


@pytest.mark.parametrize("side, speed", [(1.0, 5.9), (-1.0, 5.9), (1.0, 4.0), (-1.0, 3.0)])
def test_the_keeper_sends_back_a_ball_kicked_along_its_goal_line(side: float,
                                                                  speed: float) -> None:
    """A ball kicked from a corner along the goal line, aimed inside the far post: the
    keeper meets it at the near post with its front (met with its round side, the ball
    turned into the goal)."""
    m = ssl_match(blue=KEEPER, yellow=STATUES, seed=1)
    until_running(m)
    start = (-4.30, side * 2.80)
    aim = (-4.5, -side * 0.38)
    dx, dy = aim[0] - start[0], aim[1] - start[1]
    norm = math.hypot(dx, dy)
    m.place_ball(*start, speed * dx / norm, speed * dy / norm)
    for _ in range(90):  # 1.5 s
        report = m.step()
        assert not any(e.kind == "goal" for e in report.events), "the keeper let it in"
    m.close()


@pytest.mark.parametrize("where, at", [
    ("in the goal", (-4.59, 0.41)),
    ("at the mouth, past the line", (-4.45, 0.29)),
    ("beside the goal's frame, against the boundary", (-4.71, -0.61)),
])
def test_a_field_player_beyond_our_goal_line_gets_out_to_a_ball_in_the_corner(
        where: str, at: tuple[float, float]) -> None:
    """A defender that followed the ball over the goal line heads for a ball in the corner
    across the goal: it comes out in front of the line first (driving straight at the ball,
    it stayed pinned against the goal's frame, a match of 2026-12-21 15 times)."""
    m = ssl_match(blue="paper", yellow=STATUES, seed=1)
    until_running(m)
    m.place(BLUE, 3, *at, math.pi)
    for n in (1, 2, 4, 5):  # the others far up the field, so that shirt 3 is the nearest
        m.place(BLUE, n, 3.0, 1.5 * n - 4.5, math.pi)
    m.place_ball(-4.30, 2.80)
    for _ in range(240):  # 4 s
        m.step()
    robot = m.sim.world.robots[(BLUE, 3)].body.position
    ball = m.sim.world.ball.position
    moved = (ball - (-4.30, 2.80)).length
    assert robot.x > -SSL.field.half_length + 0.09 and moved > 0.5, \
        f"{where}: shirt 3 at ({robot.x:.2f}, {robot.y:.2f}), the ball moved {moved:.2f} m"
    m.close()


DEFENDERS = str(paths.ROOT / "tests" / "fixtures" / "teams" / "paper-defenders")


@pytest.mark.parametrize("at", [(-3.45, -0.5), (-3.45, 0.7), (-3.38, -0.9), (-3.3, -0.5),
                                (-3.2, -0.5), (-3.2, 0.3)])
def test_a_defender_coming_back_clears_a_ball_at_our_defence_areas_edge(
        at: tuple[float, float]) -> None:
    """A still ball just outside our defence area, the right defender 0.6 m up the field of
    it facing our goal: within 3 s the ball is away, never over our own goal line, and not
    touched from in the area (the referee's foul). (Driving straight for the spot
    behind the ball, a defender knocked it toward our goal; with that spot in the area, it
    went round the ball until an opponent shot.)"""
    m = ssl_match(DEFENDERS, STATUES, seed=1, players=4)
    referee = until_running(m)
    x, y = at
    m.place_ball(x, y)
    m.place(BLUE, 3, x + 0.6, y + 0.15, math.pi)
    m.place(BLUE, 2, x + 1.5, y - 0.8, math.pi)
    away = False
    for _ in range(180):  # 3 s
        report = m.step()
        outs = [e for e in report.events if e.kind in ("out", "goal")]
        assert not any(e.kind == "goal" or "corner" in e.detail for e in outs), outs
        if outs or m.sim.world.ball.position.x > -2.5:
            away = True
            break
    assert away, f"the ball still at {m.sim.world.ball.position} after 3 s"
    assert referee.fouls[BLUE]["defence_area"] == 0, "touched from in our defence area"
    m.close()


@pytest.mark.parametrize(("ball", "start", "opponent"), [
    ((-3.62, -0.20), (-2.2, 0.6), (-3.25, -0.15)),
    ((-3.62, -0.20), (-2.2, 0.6), (-3.30, -0.05)),
    ((-3.62, -0.20), (-2.2, -1.0), (-3.30, -0.35)),
    ((-3.60, -0.80), (-2.0, 0.2), (-3.30, -0.60)),
])
def test_a_defender_running_for_a_ball_in_our_defence_area_stops_outside_it(
        ball: tuple[float, float], start: tuple[float, float],
        opponent: tuple[float, float]) -> None:
    """A ball just inside our defence area (the keeper's), the right defender 2 m up the
    field running for it, an opponent standing in its way: its centre never enters the
    area. (It braked only for its target, which is kept out of the area; stepping aside
    round the opponent, at full speed, it ran up to 0.15 m into the area here, and in a match
    of 2026-12-21 0.3 m, where the ball it met went into our goal off the keeper.)"""
    m = ssl_match(DEFENDERS, STATUES, seed=1, players=4)
    referee = until_running(m)
    m.place_ball(*ball)
    m.place(BLUE, 3, *start, math.pi)
    m.place(BLUE, 2, 0.5, 2.5, math.pi)  # the other defender far off
    m.place(YELLOW, 1, *opponent, 0.0)
    field = SSL.field
    deepest = 0.0
    for _ in range(150):  # 2.5 s
        m.step()
        robot = m.sim.world.robots[(BLUE, 3)].body.position
        if abs(robot.y) < field.penalty_width / 2:
            deepest = max(deepest, -(field.half_length - field.penalty_depth) - robot.x)
    assert deepest <= 0.0, f"shirt 3's centre {deepest:.2f} m into our defence area"
    assert referee.fouls[BLUE]["defence_area"] == 0, "touched from in our defence area"
    m.close()


@pytest.mark.parametrize("at", [(-4.43, -0.66), (-4.45, 0.60), (-4.40, -0.30)])
def test_the_keeper_gets_a_still_ball_at_its_goal_line_away(at: tuple[float, float]) -> None:
    """A still ball in our defence area at the goal line, beside the goal or in its mouth
    (no field player may touch it): within 2 s the keeper has it away, and never drives into
    its goal (after the spot behind the ball beyond the line, it was pinned against the
    goal's side for the rest of a match, 17 stuck-ball restarts)."""
    m = ssl_match(KEEPER, STATUES, seed=1)
    until_running(m)
    m.place_ball(*at)
    field = SSL.field
    moved = 0.0
    for _ in range(120):  # 2 s
        report = m.step()
        keeper = m.sim.world.robots[(BLUE, 0)].body.position
        assert keeper.x > -field.half_length, f"the keeper in its goal at {keeper}"
        assert not any(e.kind == "goal" for e in report.events), "into our own goal"
        moved = (m.sim.world.ball.position - at).length
        if moved > 0.3 or any(e.kind == "out" for e in report.events):
            break
    assert moved > 0.3, f"the ball still at {m.sim.world.ball.position} after 2 s"
    m.close()


@pytest.mark.parametrize("spot_y", [2.8, -2.8])
def test_at_their_kick_in_in_our_third_the_last_man_stands_in_the_way_to_our_goal(
        spot_y: float) -> None:
    """A kick-in for the zonal team at our touchline, 1.9 m from our goal line, our last
    man (shirt 3) 4 m away on the other side of the field: when their kicker kicks, it
    stands between the ball and our goal's middle (within 0.3 m of the line from the ball,
    within 1.2 m of the ball), and they do not score from it. (Their kicker shot straight
    from the line, past a keeper at its near post: four goals in one match.)"""
    m = ssl_match(blue="paper", yellow="zonal", seed=1)
    referee = until_running(m)
    m.place_ball(-2.6, math.copysign(3.1, spot_y))
    m.sim.world.last_touch = (BLUE, 2)  # ours last: their kick-in
    while referee.state.kind != "free_kick":
        m.step()
    assert referee.state.team == YELLOW
    while referee.state.kind == "free_kick":  # until the ball moves: their kick
        m.step()
    ball = m.sim.world.ball.position
    wall = m.sim.world.robots[(BLUE, 3)].body.position
    way = (Vec2d(-SSL.field.half_length, 0.0) - ball).normalized()
    assert abs(way.cross(wall - ball)) < 0.3 and way.dot(wall - ball) > 0 and \
        (wall - ball).length < 1.2, \
        f"shirt 3 at ({wall.x:.2f}, {wall.y:.2f}), the ball at ({ball.x:.2f}, {ball.y:.2f})"
    for _ in range(240):  # 4 s: the kick and what follows it
        assert not any(e.kind == "goal" for e in m.step().events), "they scored from it"
    m.close()
