"""Differential comparison: the ASP engine against the Prolog reference, cycle by cycle.

Both engines get the same cycles: sampled admissible percepts with the running plan carried
from one cycle's selection to the next, given percept files (carried the same way), or, with
``exhaustive``, every admissible percept under every running plan. Per cycle we compare the
actual beliefs (Def. 2), the justified desires with their importance (Def. 4), the applicable
intentions and reactive rules (Def. 6) and the selected plan.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import clingo

from ...compiler import CompiledAgent, compile_agent
from ...engine import Deliberation, Deliberator
from ...errors import BdiError
from ...match.trace import deliberation_json
from ..generate import generate_agent
from ..space import PerceptSpace
from .process import PrologProcess, ReferenceAgent

Symbol = clingo.Symbol
Percept = list[Symbol]

#: Admissible percepts are counted exactly up to this many before --exhaustive refuses.
COUNT_CAP = 2_000_000

#: The parts of a cycle's answer that are compared, in the order they are reported.
PARTS = ("beliefs", "justified", "applicable", "reactions", "selected")


@dataclass(frozen=True)
class Answer:
    """One engine's answer for one cycle."""

    deliberation: Deliberation
    beliefs: tuple[Symbol, ...] | None

    def part(self, name: str) -> Any:
        return self.beliefs if name == "beliefs" else getattr(self.deliberation, name)


@dataclass(frozen=True)
class Disagreement:
    agent: CompiledAgent
    cycle: int
    percept: tuple[Symbol, ...]
    running: Symbol | None
    engine: Answer
    reference: Answer
    parts: tuple[str, ...]


@dataclass
class Comparison:
    cycles: int = 0
    disagreements: list[Disagreement] = field(default_factory=list)
    programs: int = 1


def _answer_engine(deliberator: Deliberator, percept: Percept, running: Symbol | None,
                   beliefs: bool) -> Answer:
    d = deliberator.deliberate(percept, running, with_beliefs=beliefs)
    return Answer(d, d.beliefs)


def _answer_reference(reference: ReferenceAgent, percept: Percept, running: Symbol | None,
                      beliefs: bool) -> Answer:
    d = reference.deliberate(percept, running)
    return Answer(d, reference.beliefs(percept, running) if beliefs else None)


@dataclass
class Comparator:
    """The two engines for one agent, fed the same cycles."""

    agent: CompiledAgent
    process: PrologProcess
    beliefs: bool = True

    def __post_init__(self) -> None:
        self.deliberator = Deliberator(self.agent)
        self.reference = self.process.load(self.agent)
        self.result = Comparison()

    def one(self, percept: Percept, running: Symbol | None) -> Answer:
        """Compare one cycle; returns the engine's answer."""
        self.result.cycles += 1
        ours = _answer_engine(self.deliberator, percept, running, self.beliefs)
        theirs = _answer_reference(self.reference, percept, running, self.beliefs)
        differ = tuple(p for p in PARTS if ours.part(p) != theirs.part(p))
        if differ:
            self.result.disagreements.append(Disagreement(
                self.agent, self.result.cycles, tuple(percept), running, ours, theirs, differ))
        return ours

    def carried(self, percepts: Iterator[Percept]) -> Comparison:
        """Consecutive cycles, the running plan carried from the engine's selection (step 6)."""
        running: Symbol | None = None
        for percept in percepts:
            answer = self.one(percept, running)
            selected = answer.deliberation.selected
            if selected is not None:
                running = selected.plan
        return self.result

    def sampled(self, cycles: int, seed: int) -> Comparison:
        space = PerceptSpace(self.agent.program, seed)

        def draws() -> Iterator[Percept]:
            for _ in range(cycles):
                percept = space.sample()
                if percept is None:
                    raise BdiError.single("percept", "no percept is admissible: the constraints "
                                          "exclude every percept")
                yield percept
        return self.carried(draws())

    def exhaustive(self, limit: int) -> Comparison:
        """Every admissible percept under every running plan (and none): a proof, not a sample."""
        plans: list[Symbol | None] = [None, *self.deliberator.plans]
        space = PerceptSpace(self.agent.program, 0)
        cap = max(COUNT_CAP, limit)
        count = space.count(cap)
        more = "more than " if count > cap else ""
        count = min(count, cap)
        total = count * len(plans)
        if total > limit:
            raise BdiError.single(
                "limit", f"--exhaustive would run {more}{total:,} cycles ({more}{count:,} "
                f"admissible percepts, each under {len(plans)} running plans counting none), "
                f"above the limit of {limit:,}; raise it with --limit")
        for percept in space.enumerate():
            for running in plans:
                self.one(percept, running)
        return self.result


def compare_generated(process: PrologProcess, programs: int, cycles: int, seed: int,
                      folder: Path, beliefs: bool = True) -> Comparison:
    """The comparison over ``programs`` random agents (seeds seed, seed+1, ...)."""
    total = Comparison(programs=programs)
    for k in range(programs):
        path = folder / f"generated-{seed + k}.lp"
        path.write_text(generate_agent(seed + k))
        comparator = Comparator(compile_agent([str(path)]), process, beliefs)
        result = comparator.sampled(cycles, seed + k)
        for d in result.disagreements:
            total.disagreements.append(Disagreement(
                d.agent, total.cycles + d.cycle, d.percept, d.running, d.engine, d.reference,
                d.parts))
        total.cycles += result.cycles
    return total


# --------------------------------------------------------------------------- reports


def _facts(percept: Sequence[Symbol]) -> str:
    return " ".join(f"{a}." for a in percept) or "(empty percept)"


def _part_text(answer: Answer, part: str) -> str:
    if part == "beliefs":
        return "" if answer.beliefs is None else f"{len(answer.beliefs)} atoms"
    d = answer.deliberation
    if part == "justified":
        return ", ".join(f"[{j.desire},{j.importance}]" for j in d.justified) or "-"
    if part == "applicable":
        return ", ".join(f"({a.plan},{a.importance}) rule {a.rule}" for a in d.applicable) or "-"
    if part == "reactions":
        return ", ".join(f"{r.plan} rule {r.rule}" for r in d.reactions) or "-"
    s = d.selected
    if s is None:
        return "nothing"
    return f"{s.plan} ({s.kind}, importance {s.importance}, rule {s.rule})"


def text_report(result: Comparison, files: str) -> str:
    lines = []
    for d in result.disagreements:
        where = f" ({' '.join(d.agent.program.files)})" if result.programs > 1 else ""
        lines.append(f"cycle {d.cycle}{where}: the engines disagree on {', '.join(d.parts)}")
        lines.append(f"  percept: {_facts(d.percept)}")
        lines.append(f"  running: {d.running if d.running is not None else 'none'}")
        lines.append(f"  {'':<12} {'ASP engine':<50} Prolog reference")
        for part in PARTS:
            mark = "*" if part in d.parts else " "
            ours, theirs = _part_text(d.engine, part), _part_text(d.reference, part)
            lines.append(f"{mark} {part:<12} {ours:<50} {theirs}")
        if "beliefs" in d.parts and d.engine.beliefs is not None and \
                d.reference.beliefs is not None:
            only_engine = sorted(set(d.engine.beliefs) - set(d.reference.beliefs))
            only_reference = sorted(set(d.reference.beliefs) - set(d.engine.beliefs))
            lines.append(f"    only the engine believes: {_facts(only_engine)}")
            lines.append(f"    only the reference believes: {_facts(only_reference)}")
    programs = f"{result.programs} programs, " if result.programs > 1 else ""
    lines.append(f"{files}: {programs}{result.cycles} cycles, "
                 f"{len(result.disagreements)} disagreements")
    return "\n".join(lines)


def _answer_json(agent: CompiledAgent, answer: Answer) -> dict[str, Any]:
    out = deliberation_json(agent.program, answer.deliberation)
    out["reactions"] = [{"plan": str(r.plan), "rule": r.rule}
                        for r in answer.deliberation.reactions]
    if answer.beliefs is not None:
        out["beliefs"] = [str(b) for b in answer.beliefs]
    return out


def json_report(result: Comparison) -> dict[str, Any]:
    return {
        "cycles": result.cycles,
        "disagreements": len(result.disagreements),
        "details": [{
            "cycle": d.cycle,
            "percept": [str(a) for a in d.percept],
            "running": None if d.running is None else str(d.running),
            "parts": list(d.parts),
            "agent": list(d.agent.program.files),
            "engine": _answer_json(d.agent, d.engine),
            "reference": _answer_json(d.agent, d.reference),
        } for d in result.disagreements],
    }
