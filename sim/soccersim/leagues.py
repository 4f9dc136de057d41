"""The leagues the world can be: one description each (field, goals, robots, drive, kicker,
dribbler, vision, command link, match rules), as a WorldConfig.

``paper`` is the league the paper's team played (config.py's defaults). ``ssl-b`` is the
RoboCup Small Size League's Division B, from the published rules and common robot
specifications; specs/world.md states each figure and its source.
"""

from __future__ import annotations

from collections.abc import Callable

from .config import (
    BallConfig,
    CommandConfig,
    FieldConfig,
    MatchConfig,
    OmniRobotConfig,
    PhysicsConfig,
    VisionConfig,
    WorldConfig,
)


def paper() -> WorldConfig:
    """The paper's league: a walled table, Lego kit robots, an infrared link, a 30 fps camera."""
    return WorldConfig()


def ssl_b() -> WorldConfig:
    """The Small Size League's Division B."""
    return WorldConfig(
        field=FieldConfig(length=9.0, width=6.0, goal_width=1.0, goal_depth=0.18, corner=0.0,
                          wall_radius=0.01, penalty_depth=1.0, penalty_width=2.0,
                          centre_radius=0.5, run_off=0.3),
        robot=OmniRobotConfig(),
        ball=BallConfig(radius=0.0215, mass=0.046, rolling_deceleration=0.26,
                        slide_deceleration=3.0, roll_fraction=0.64, elasticity=0.6),
        physics=PhysicsConfig(step=1.0 / 240.0, wall_elasticity=0.5),
        command=CommandConfig(max_rate=60.0, latency=0.02, loss=0.01, watchdog=0.2),
        vision=VisionConfig(fps=60.0, position_noise=0.002, angle_noise=0.01,
                            velocity_noise=0.0, miss_probability=0.02, drop_probability=0.005,
                            delay_frames=2, velocities=False, held_miss_probability=0.5),
        match=MatchConfig(players=6, halves=2, half_seconds=300.0, stuck_seconds=10.0,
                          stuck_distance=0.05, rules="ssl"),
    )


#: every league by its command-line name
LEAGUES: dict[str, Callable[[], WorldConfig]] = {"paper": paper, "ssl-b": ssl_b}


def league(name: str) -> WorldConfig:
    """A league's world, by name (``LEAGUES``); KeyError names the ones there are."""
    try:
        return LEAGUES[name]()
    except KeyError:
        raise KeyError(f"no league {name!r}; there are {', '.join(LEAGUES)}") from None
