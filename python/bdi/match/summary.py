"""What a match comes to: the score, the events, every agent's figures, and the summary text
`bdi match` prints."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from soccersim import BLUE, YELLOW
from soccersim.referee import Event

from ..engine.deliberator import REUSED_MODELS
from .statistics import SoccerStatistics


@dataclass
class AgentSummary:
    name: str
    role: str
    cycles: int
    solved: int
    reused: int
    median_ms: float  # every cycle, reused ones included
    p99_ms: float
    solve_median_ms: float  # the cycles that solved
    solve_p99_ms: float
    justified: Counter[str]
    selected: Counter[str]
    counters: dict[str, int]
    #: per desire, the cycles in which the selected plan came from one of its intention rules
    #: ("reaction" for reactive rules)
    intended: Counter[str] = field(default_factory=Counter)


@dataclass
class MatchResult:
    score: dict[str, int]
    events: list[Event]
    agents: list[AgentSummary]
    frames: int
    simulated_seconds: float
    wall_seconds: float
    commands: dict[str, int]
    vision: dict[str, int]
    teams: dict[str, str] = field(default_factory=dict)
    faults: str = "none"
    statistics: SoccerStatistics = field(default_factory=SoccerStatistics)
    league: str = "paper"
    #: per team, the fouls the referee counted (the Small Size League's rules; None otherwise)
    fouls: dict[str, dict[str, int]] | None = None

    @property
    def speed(self) -> float:
        return self.simulated_seconds / self.wall_seconds if self.wall_seconds else 0.0

    def winner(self) -> str | None:
        if self.score[BLUE] == self.score[YELLOW]:
            return None
        return BLUE if self.score[BLUE] > self.score[YELLOW] else YELLOW


def summary_text(result: MatchResult) -> str:
    lines = []
    b, y = result.teams.get(BLUE, BLUE), result.teams.get(YELLOW, YELLOW)
    lines.append(f"Final score: {b} (blue) {result.score[BLUE]} - {result.score[YELLOW]} {y} "
                 f"(yellow)")
    goals = [e for e in result.events if e.kind == "goal"]
    for e in goals:
        lines.append(f"  goal at {e.time:7.2f} s by {e.team} ({e.detail})")
    restarts = Counter(e.kind for e in result.events)
    if result.league != "paper":
        lines.append(f"League: {result.league}")
    lines.append(f"Restarts: {restarts.get('kickoff', 0)} kick-offs, {restarts.get('stuck', 0)}"
                 f" stuck-ball restarts")
    if result.fouls is not None:
        out = Counter(e.detail.split(" ")[0] for e in result.events if e.kind == "out")
        lines.append(f"Ball out of play: {out.get('kick_in', 0)} kick-ins, "
                     f"{out.get('goal_kick', 0)} goal kicks, {out.get('corner', 0)} corners")
        lines.append("Fouls: " + "; ".join(
            f"{result.teams.get(team, team)} {sum(kinds.values())} (" + ", ".join(
                f"{kind.replace('_', ' ')} {n}" for kind, n in kinds.items()) + ")"
            for team, kinds in result.fouls.items()))
    lines += result.statistics.text(result.teams)
    lines.append(f"Played {result.simulated_seconds:.0f} simulated seconds ({result.frames} "
                 f"frames) in {result.wall_seconds:.1f} s: {result.speed:.1f} x real time")
    lines.append("")
    lines.append(f"{'':<10} {'':<17} {'':>7} {'':>7} {'every cycle':>19} "
                 f"{'solved cycles':>19}")
    lines.append(f"{'agent':<10} {'role':<17} {'cycles':>7} {'solved':>7} {'median ms':>10} "
                 f"{'p99 ms':>8} {'median ms':>10} {'p99 ms':>8}")
    for a in result.agents:
        lines.append(f"{a.name:<10} {a.role:<17} {a.cycles:>7} {a.solved:>7} "
                     f"{a.median_ms:>10.3f} {a.p99_ms:>8.3f} "
                     f"{a.solve_median_ms:>10.3f} {a.solve_p99_ms:>8.3f}")
    if result.agents:
        lines.append("(deliberation latency per cycle; a cycle whose percept and running plan "
                     f"are those of one of the agent's last {REUSED_MODELS} solved cycles "
                     "reuses that stable model instead of solving)")
    lines.append("")
    for team in (BLUE, YELLOW):
        agents = [a for a in result.agents if a.name.startswith(team)]
        desires: Counter[str] = Counter()
        intended: Counter[str] = Counter()
        plans: Counter[str] = Counter()
        for a in agents:
            desires.update(a.justified)
            intended.update(a.intended)
            plans.update(a.selected)
        cycles = sum(a.cycles for a in agents) or 1
        lines.append(f"{team} ({result.teams.get(team, team)}): desires justified, in % of the "
                     "team's cycles")
        lines.append("  " + ", ".join(f"{d} {100 * n / cycles:.1f}%"
                                      for d, n in desires.most_common()))
        lines.append(f"{team}: desires whose intention was selected, in % of the team's cycles")
        lines.append("  " + ", ".join(f"{d} {100 * n / cycles:.1f}%"
                                      for d, n in intended.most_common()))
        lines.append(f"{team}: plans selected, in % of the team's cycles")
        lines.append("  " + ", ".join(f"{p} {100 * n / cycles:.1f}%"
                                      for p, n in plans.most_common()))
    c = result.commands
    lines.append("")
    lines.append(f"Faults injected: {result.faults}")
    lines.append(f"Command link: {c['sent']} sent, {c['transmitted']} transmitted, "
                 f"{c['dropped']} dropped, {c['lost']} lost, {c['ignored']} ignored by "
                 f"unresponsive robots, {c['watchdog_stops']} watchdog stops")
    v = result.vision
    lines.append(f"Vision: {v['frames']} frames, {v['dropped']} dropped, {v['missed']} missed "
                 "detections")
    counts = fault_counters(result)
    lines.append("Deliberation: " + ", ".join(
        f"{k.replace('_', ' ')} {counts[k]}"
        for k in ("inadmissible_percepts", "unknown_plans", "overruns", "stalls")))
    return "\n".join(lines)


def fault_counters(result: MatchResult) -> dict[str, int]:
    """Every fault of a match and what it caused, summed over agents."""
    counts = {"vision_frames_dropped": result.vision["dropped"],
              "vision_objects_missed": result.vision["missed"],
              "commands_lost": result.commands["lost"],
              "commands_ignored": result.commands["ignored"],
              "watchdog_stops": result.commands["watchdog_stops"],
              "inadmissible_percepts": 0, "unknown_plans": 0, "overruns": 0, "stalls": 0}
    for a in result.agents:
        counts["inadmissible_percepts"] += a.counters["inadmissible"]
        counts["unknown_plans"] += a.counters["unknown_plans"]
        counts["overruns"] += a.counters["overruns"]
        counts["stalls"] += a.counters["stalls"]
    return counts
