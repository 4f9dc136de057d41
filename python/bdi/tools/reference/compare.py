"""Differential comparison: the ASP engine against the Prolog reference, cycle by cycle.

Every cycle goes to the Prolog reference (specs/reference.pl) and to the ASP side in two forms
for each selection encoding: the multi-shot engine (one grounded Control, externals assigned
every cycle) and the compiled program of `bdi compile` solved fresh with the percept as facts
(clingo's own reading of the plain program). A fault in the multi-shot bookkeeping shows in
the first and not in the second; a fault in the encoding shows in both.

The cycles are sampled percepts (most of them admissible, some with the constraints left out,
which may not be), with the running plan carried from one cycle's selection to the next, given
percept files (carried the same way), or, with ``exhaustive``, every admissible percept under
every running plan. Per cycle and engine we compare the actual beliefs (Def. 2), the justified
desires with their importance (Def. 4), the applicable intentions and reactive rules (Def. 6),
the selected plan and the violated admissible-perception constraints; a compiled program with
no model (stock clingo's answer to an inadmissible percept) must meet a percept the reference
finds inadmissible.
"""

from __future__ import annotations

import random
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Protocol

import clingo

from ...compiler import CompiledAgent, Selection, compile_agent
from ...engine import (
    Deliberation,
    Deliberator,
    Inadmissible,
    NoStableModel,
    UnknownRunningPlan,
)
from ...engine.solve import read_model
from ...errors import BdiError
from ...language.syntax import INTERNAL_PREFIX, RUNNING
from ...match.trace import deliberation_json
from ...progress import over
from ..generate import generate_agent
from ..space import PerceptSpace
from .process import PrologProcess, ReferenceAgent
from .translate import Tabling

Symbol = clingo.Symbol
Percept = list[Symbol]

#: Admissible percepts are counted exactly up to this many before --exhaustive refuses.
COUNT_CAP = 2_000_000

#: The parts of a cycle's answer that are compared, in the order they are reported.
PARTS = ("beliefs", "justified", "applicable", "reactions", "selected", "violations")

#: The share of sampled cycles whose percept comes from the space without constraints.
UNCONSTRAINED_SHARE = 0.25


@dataclass(frozen=True)
class Answer:
    """One engine's answer for one cycle; ``deliberation`` is None when the program had no
    model (the compiled program on an inadmissible percept), or when the engine refused the
    cycle (``refused`` says why)."""

    deliberation: Deliberation | None
    beliefs: tuple[Symbol, ...] | None
    refused: str = ""

    def part(self, name: str) -> Any:
        if self.deliberation is None:
            return None
        return self.beliefs if name == "beliefs" else getattr(self.deliberation, name)


class Engine(Protocol):
    label: str
    #: whether an inadmissible percept must leave the engine without a model (the compiled
    #: program as stock clingo runs it) rather than report its violations (the engine)
    unsatisfiable_when_inadmissible: bool

    def answer(self, percept: Percept, running: Symbol | None, beliefs: bool) -> Answer: ...


class MultiShot:
    """The engine as a match runs it: one Deliberator, grounded once."""

    def __init__(self, agent: CompiledAgent) -> None:
        self.label = f"the ASP engine ({agent.selection.value})"
        self.unsatisfiable_when_inadmissible = False
        self.deliberator = Deliberator(agent)

    def answer(self, percept: Percept, running: Symbol | None, beliefs: bool) -> Answer:
        try:
            d = self.deliberator.deliberate(percept, running, with_beliefs=beliefs)
        except Inadmissible as exc:
            d = exc.deliberation
        return Answer(d, d.beliefs)


class CompiledProgram:
    """`bdi compile`'s program solved fresh each cycle, the percept and the running plan as
    facts, as the stock clingo application would."""

    def __init__(self, agent: CompiledAgent) -> None:
        self.label = f"the compiled program ({agent.selection.value})"
        self.unsatisfiable_when_inadmissible = True
        self.text = agent.to_text()

    def answer(self, percept: Percept, running: Symbol | None, beliefs: bool) -> Answer:
        facts = "".join(f"{atom}." for atom in percept)
        if running is not None:
            facts += f"running({running})."
        control = clingo.Control(logger=lambda code, message: None)
        control.add("base", [], self.text + "\n" + facts)
        control.ground([("base", [])])
        found: list[tuple[list[Symbol], tuple[Symbol, ...] | None]] = []

        def on_model(model: clingo.Model) -> None:
            believed = None
            if beliefs:
                believed = tuple(sorted(s for s in model.symbols(atoms=True)
                                        if not s.name.startswith(INTERNAL_PREFIX)
                                        and s.name != RUNNING))
            found.append((list(model.symbols(shown=True)), believed))

        control.solve(on_model=on_model)
        if not found:
            return Answer(None, None)
        shown, believed = found[-1]  # with optimisation, the last model is optimal
        return Answer(read_model(shown, believed), believed)


class Reference:
    def __init__(self, agent: ReferenceAgent) -> None:
        self.label = "the Prolog reference"
        self.unsatisfiable_when_inadmissible = False
        self.agent = agent

    def answer(self, percept: Percept, running: Symbol | None, beliefs: bool) -> Answer:
        d = self.agent.deliberate(percept, running)
        return Answer(d, self.agent.beliefs(percept, running) if beliefs else None)


@dataclass(frozen=True)
class Disagreement:
    agent: CompiledAgent
    cycle: int
    percept: tuple[Symbol, ...]
    running: Symbol | None
    engine: Answer
    reference: Answer
    parts: tuple[str, ...]
    label: str = "the ASP engine"


@dataclass
class Comparison:
    cycles: int = 0
    disagreements: list[Disagreement] = field(default_factory=list)
    programs: int = 1


def selections(choice: str) -> tuple[Selection, ...]:
    """``aggregate``, ``optimize`` or ``both``."""
    return tuple(Selection) if choice == "both" else (Selection(choice),)


def differences(engine: Answer, reference: Answer, beliefs: bool,
                unsatisfiable_when_inadmissible: bool = False) -> tuple[str, ...]:
    """The parts on which an engine's answer differs from the reference's. The compiled program
    must have no model exactly when the reference finds the percept inadmissible (that is what
    its constraints mean to stock clingo)."""
    assert reference.deliberation is not None
    inadmissible = bool(reference.deliberation.violations)
    if unsatisfiable_when_inadmissible and (engine.deliberation is None or inadmissible):
        return () if (engine.deliberation is None) == inadmissible else ("violations",)
    if engine.deliberation is None:
        return ("violations",)
    parts = PARTS if beliefs else PARTS[1:]
    return tuple(p for p in parts if engine.part(p) != reference.part(p))


class Comparator:
    """The engines for one agent, fed the same cycles; the running plan each cycle starts from
    is carried from the reference's selection (step 6)."""

    def __init__(self, agent: CompiledAgent, process: PrologProcess, beliefs: bool = True,
                 selection: Sequence[Selection] = tuple(Selection), compiled: bool = True,
                 tabling: Tabling = "reference") -> None:
        self.agent = agent
        self.beliefs = beliefs
        self.engines: list[Engine] = []
        for s in selection:
            variant = replace(agent, selection=s)
            self.engines.append(MultiShot(variant))
            if compiled:
                self.engines.append(CompiledProgram(variant))
        self.reference = Reference(process.load(agent, tabling))
        self.result = Comparison()
        self.next_running: Symbol | None = None

    @property
    def plans(self) -> tuple[Symbol, ...]:
        first = self.engines[0]
        assert isinstance(first, MultiShot)
        return first.deliberator.plans

    def one(self, percept: Percept, running: Symbol | None) -> Answer:
        """Compare one cycle; returns the reference's answer."""
        self.result.cycles += 1
        theirs = self.reference.answer(percept, running, self.beliefs)
        for engine in self.engines:
            try:
                ours = engine.answer(percept, running, self.beliefs)
            except (UnknownRunningPlan, NoStableModel) as exc:  # the reference took it
                ours = Answer(None, None, refused=str(exc))
            differ = ("refused",) if ours.refused else differences(
                ours, theirs, self.beliefs, engine.unsatisfiable_when_inadmissible)
            if differ:
                self.result.disagreements.append(Disagreement(
                    self.agent, self.result.cycles, tuple(percept), running, ours, theirs,
                    differ, engine.label))
        return theirs

    def step(self, percept: Percept) -> Answer:
        """One cycle of a sequence: the running plan is the last cycle's selection, and the
        selection of this one (when there is one and the percept is admissible) is the next's."""
        answer = self.one(percept, self.next_running)
        d = answer.deliberation
        if d is not None and not d.violations and d.selected is not None:
            self.next_running = d.selected.plan
        return answer

    def carried(self, percepts: Iterator[Percept]) -> Comparison:
        """Consecutive cycles, the running plan carried from one to the next."""
        for percept in percepts:
            self.step(percept)
        return self.result

    def sampled(self, cycles: int, seed: int, progress: bool = False) -> Comparison:
        admissible = PerceptSpace(self.agent.program, seed,
                                  ground_limit=self.agent.ground_limit)
        anything = PerceptSpace(self.agent.program, seed, admissible=False,
                                ground_limit=self.agent.ground_limit)
        rng = random.Random(seed)

        def draws() -> Iterator[Percept]:
            for _ in range(cycles):
                space = anything if rng.random() < UNCONSTRAINED_SHARE else admissible
                percept = space.sample()
                if percept is None:
                    percept = anything.sample()
                if percept is None:
                    raise BdiError.single("percept", "no percept can be built: the sensed "
                                                     "domains are empty")
                yield percept
        return self.carried(over(draws(), "cycles", total=cycles, quiet=not progress))

    def exhaustive(self, limit: int, progress: bool = False) -> Comparison:
        """Every admissible percept under every running plan (and none): a proof, not a sample."""
        plans: list[Symbol | None] = [None, *self.plans]
        space = PerceptSpace(self.agent.program, 0, ground_limit=self.agent.ground_limit)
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
        for percept in over(space.enumerate(), "percepts", total=count, quiet=not progress):
            for running in plans:
                self.one(percept, running)
        return self.result


def compare_generated(process: PrologProcess, programs: int, cycles: int, seed: int,
                      folder: Path, beliefs: bool = True,
                      selection: Sequence[Selection] = tuple(Selection),
                      progress: bool = False, tabling: Tabling = "reference") -> Comparison:
    """The comparison over ``programs`` random agents (seeds seed, seed+1, ...); ``tabling``
    compares one of the benchmarks' anchors instead of the reference."""
    total = Comparison(programs=programs)
    for k in over(range(programs), "generated agents", quiet=not progress):
        path = folder / f"generated-{seed + k}.lp"
        path.write_text(generate_agent(seed + k))
        comparator = Comparator(compile_agent([str(path)]), process, beliefs, selection,
                                tabling=tabling)
        result = comparator.sampled(cycles, seed + k)
        for d in result.disagreements:
            total.disagreements.append(replace(d, cycle=total.cycles + d.cycle))
        total.cycles += result.cycles
    return total


# --------------------------------------------------------------------------- reports


def _facts(percept: Sequence[Symbol]) -> str:
    return " ".join(f"{a}." for a in percept) or "(empty percept)"


def _part_text(answer: Answer, part: str) -> str:
    d = answer.deliberation
    if answer.refused:
        return f"(refused: {answer.refused})"
    if d is None:
        return "(no model: UNSATISFIABLE)"
    if part == "beliefs":
        return "" if answer.beliefs is None else f"{len(answer.beliefs)} atoms"
    if part == "violations":
        return ", ".join(f"constraint {v.constraint}" for v in d.violations) or "admissible"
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
        lines.append(f"cycle {d.cycle}{where}: {d.label} and the reference disagree on "
                     f"{', '.join(d.parts)}")
        lines.append(f"  percept: {_facts(d.percept)}")
        lines.append(f"  running: {d.running if d.running is not None else 'none'}")
        lines.append(f"  {'':<12} {d.label:<50} the Prolog reference")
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
    d = answer.deliberation
    if d is None:
        return {"model": None}
    out = deliberation_json(agent.program, d)
    out["reactions"] = [{"plan": str(r.plan), "rule": r.rule} for r in d.reactions]
    out["violations"] = [{"constraint": v.constraint, "bindings": [str(b) for b in v.bindings]}
                         for v in d.violations]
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
            "engine_label": d.label,
            "engine": _answer_json(d.agent, d.engine),
            "reference": _answer_json(d.agent, d.reference),
        } for d in result.disagreements],
    }
