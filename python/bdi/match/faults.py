"""Fault injection for matches: a world and agents that fail the way real ones do.

``--faults`` takes a comma-separated list of ``name=value`` (``bdi match --faults
drop=0.3,loss=0.1,unresponsive=blue/2@30``):

=============  ==========================================================================
drop=P         a whole vision frame is lost with probability P (0 to 0.5)
miss=P         each object is missed in a frame with probability P (0 to 0.5)
noise=K        the camera's noise (position, angle, velocity) times K (1 to 20)
delay=N        the packets arrive N more frames late (0 to 10)
loss=P         a transmitted command is lost with probability P (0 to 0.2)
unresponsive=  ``TEAM/NUMBER@SECONDS``: that robot stops responding to commands from that
               simulated second of the match on (its watchdog stops it; ``+`` joins several)
stall=         ``TEAM/NUMBER:P``: that agent's solve stalls past its budget on a share P of
               its cycles, drawn every cycle; a cycle that reuses a recent model does not
               solve, so it does not stall (under a wall-clock budget a clingo propagator
               sleeps inside the solve; under a conflict budget the solve is charged 1.5
               budgets)
=============  ==========================================================================

Every random choice comes from the match seed, so a seed gives the same match, faults included.
The match installs them: world faults through the world's configuration and
``Simulation.disable``, stalls as a hook on the agent's cycle with a propagator on its solves
(the executive layer knows nothing of faults).
"""

from __future__ import annotations

import re
import time
from dataclasses import dataclass, replace
from typing import Any

import clingo
import numpy as np

from soccersim.config import WorldConfig
from soccersim.frame import TEAMS

from ..engine.budget import ConflictBudget, WallClockBudget
from ..errors import BdiError
from ..executive.agent import Deliberated, RobotAgent

_ROBOT = re.compile(r"^(blue|yellow)/(\d+)$")

#: the numeric faults and their accepted ranges
LIMITS: dict[str, tuple[float, float]] = {"drop": (0.0, 0.5), "miss": (0.0, 0.5),
                                          "noise": (1.0, 20.0), "delay": (0, 10),
                                          "loss": (0.0, 0.2)}

#: one line per fault, for --help
HELP = (
    "drop=P a vision frame is lost with probability P (0 to 0.5); "
    "miss=P each object is missed in a frame with probability P (0 to 0.5); "
    "noise=K the camera's noise times K (1 to 20); "
    "delay=N packets arrive N more frames late (0 to 10); "
    "loss=P a transmitted command is lost with probability P (0 to 0.2); "
    "unresponsive=TEAM/N@S robot TEAM/N stops responding from simulated second S on "
    "('+' joins several); "
    "stall=TEAM/N:P that agent's solve stalls past its budget on a share P of its cycles "
    "(0 to 1; a cycle that reuses a recent model does not solve and does not stall)"
)


@dataclass(frozen=True)
class Faults:
    drop: float = 0.0
    miss: float = 0.0
    noise: float = 1.0
    delay: int = 0
    loss: float = 0.0
    #: robots that stop responding, and the simulated second they do
    unresponsive: tuple[tuple[str, int, float], ...] = ()
    #: agents whose solve stalls, and on which share of their cycles
    stall: tuple[tuple[str, int, float], ...] = ()

    @property
    def any(self) -> bool:
        return self != Faults()

    def world(self, base: WorldConfig) -> WorldConfig:
        """The world with these faults: a worse camera and a lossier link."""
        v = base.vision
        vision = replace(
            v, drop_probability=max(v.drop_probability, self.drop),
            miss_probability=max(v.miss_probability, self.miss),
            position_noise=v.position_noise * self.noise, angle_noise=v.angle_noise * self.noise,
            velocity_noise=v.velocity_noise * self.noise, delay_frames=v.delay_frames + self.delay)
        command = replace(base.command, loss=max(base.command.loss, self.loss))
        return base.with_(vision=vision, command=command)

    def stall_share(self, team: str, number: int) -> float:
        return next((p for t, n, p in self.stall if (t, n) == (team, number)), 0.0)

    def describe(self) -> str:
        parts = [f"{k}={getattr(self, k)}" for k in ("drop", "miss", "noise", "delay", "loss")
                 if getattr(self, k) != getattr(Faults(), k)]
        parts += [f"unresponsive={t}/{n}@{s:g}" for t, n, s in self.unresponsive]
        parts += [f"stall={t}/{n}:{p:g}" for t, n, p in self.stall]
        return ",".join(parts) or "none"

    @staticmethod
    def parse(spec: str, players: int = 4) -> Faults:
        """``drop=0.3,loss=0.1,...``; bad input raises BdiError naming the item."""
        values: dict[str, Any] = {}
        limits = LIMITS
        for item in filter(None, (s.strip() for s in spec.split(","))):
            name, _, value = item.partition("=")
            try:
                if name in limits:
                    low, high = limits[name]
                    number = int(value) if name == "delay" else float(value)
                    if not low <= number <= high:
                        raise ValueError(f"must be between {low} and {high}")
                    values[name] = number
                elif name == "unresponsive":
                    found = []
                    for one in value.split("+"):
                        robot, _, at = one.partition("@")
                        found.append((*_robot(robot, players), float(at or 0)))
                    values["unresponsive"] = tuple(found)
                elif name == "stall":
                    found = []
                    for one in value.split("+"):
                        robot, _, share = one.partition(":")
                        p = float(share or 1)
                        if not 0 <= p <= 1:
                            raise ValueError("the share of stalled cycles is between 0 and 1")
                        found.append((*_robot(robot, players), p))
                    values["stall"] = tuple(found)
                else:
                    raise ValueError("unknown fault (known: drop, miss, noise, delay, loss, "
                                     "unresponsive, stall)")
            except ValueError as exc:
                raise BdiError.single("faults", f"--faults {item!r}: {exc}") from None
        return Faults(**values)

    @staticmethod
    def mixed(seed: int, players: int = 4) -> Faults:
        """A random mix of every fault, for soak runs."""
        rng = np.random.default_rng([seed, 0xFA])
        robot = (TEAMS[int(rng.integers(2))], int(rng.integers(players)))
        agent = (TEAMS[int(rng.integers(2))], int(rng.integers(players)))
        return Faults(
            drop=round(float(rng.uniform(0, 0.5)), 3), miss=round(float(rng.uniform(0, 0.3)), 3),
            noise=round(float(rng.uniform(1, 6)), 2), delay=int(rng.integers(0, 4)),
            loss=round(float(rng.uniform(0, 0.2)), 3),
            unresponsive=((*robot, round(float(rng.uniform(0, 10)), 1)),)
            if rng.random() < 0.5 else (),
            stall=((*agent, round(float(rng.uniform(0.01, 0.1)), 3)),)
            if rng.random() < 0.5 else ())


def _robot(text: str, players: int) -> tuple[str, int]:
    match = _ROBOT.match(text)
    if not match or int(match.group(2)) >= players:
        raise ValueError(f"no robot {text!r} (robots are blue/0 .. yellow/{players - 1})")
    return match.group(1), int(match.group(2))


class StallPropagator(clingo.Propagator):
    """Makes chosen solves slow: sleeps inside the solve, on a total assignment, when
    ``pending`` says how long. Registered only on agents with a stall fault."""

    def __init__(self) -> None:
        self.pending = 0.0
        self.stalled = 0

    def init(self, init: clingo.PropagateInit) -> None:
        init.check_mode = clingo.PropagatorCheckMode.Total

    def check(self, control: clingo.PropagateControl) -> None:
        if self.pending > 0:
            seconds, self.pending = self.pending, 0.0
            self.stalled += 1
            time.sleep(seconds)


class StallFault:
    """The stall fault of one agent: a share of its cycles, drawn from the seed every cycle,
    solve past the budget. Installed as a hook of the agent's cycle: under a wall-clock budget
    a propagator sleeps inside the solve for 1.5 budgets (the watchdog interrupts it); under a
    conflict budget the solve is charged 1.5 budgets of conflicts."""

    def __init__(self, share: float, rng: np.random.Generator) -> None:
        self.share = share
        self.rng = rng
        self.propagator = StallPropagator()
        self._charged = False
        self._charged_stalls = 0

    @property
    def stalled(self) -> int:
        """How many solves stalled."""
        return self.propagator.stalled + self._charged_stalls

    def install(self, agent: RobotAgent) -> None:
        if not isinstance(agent.deliberator.budget, ConflictBudget):
            agent.deliberator.add_propagator(self.propagator)
        agent.hooks.append(self)

    def before_deliberation(self, agent: RobotAgent) -> None:
        if self.rng.random() >= self.share:  # drawn every cycle: the schedule follows the seed
            return
        budget = agent.deliberator.budget
        if isinstance(budget, ConflictBudget):
            agent.deliberator.add_cost(budget.conflicts * 3 // 2 + 1)
            self._charged = True
        else:
            seconds = budget.seconds if isinstance(budget, WallClockBudget) else 0.01
            self.propagator.pending = 1.5 * seconds

    def after_deliberation(self, agent: RobotAgent, deliberated: Deliberated) -> None:
        if self._charged and deliberated.overrun:
            self._charged_stalls += 1  # (a reused cycle did not solve: no stall)
        self._charged = False
        self.propagator.pending = 0.0
