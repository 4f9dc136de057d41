"""Traces: one JSON object per cycle and agent, after a header line. The one serialisation of
a deliberation and of a robot's step lives here, and so do the trace's writer and its reader
(``bdi explain``); ``bdi decide`` prints the same shape for a cycle.

The header names what was played (teams, seed, halves, faults) and each agent's rule files;
each line after it holds a frame's time, the agent, its cycle count, its percept, the running
plan it started from, the deliberation (reactive rule, justified desires, applicable
intentions, selection), the running plan after the cycle, whether it was sent, the plan's
status, the basic action and whether it went to the command server, and the cycle's problem
(a refused percept, an overrun) if it had one.
"""

from __future__ import annotations

import gzip
import io
import json
import zlib
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, BinaryIO

import clingo

from ..engine import Cycle, Deliberation
from ..errors import BdiError
from ..executive.agent import Step
from ..language import AgentProgram
from ..language.sources import content_hash, regular_file
from ..symbols import SymbolText

Text = Callable[[clingo.Symbol], str]


def rule_ref(program: AgentProgram, index: int) -> str:
    """``path:line`` of an intention or reactive rule, the path as given on the command line."""
    return program.rule(index).location.rule_ref


def deliberation_json(program: AgentProgram, d: Deliberation, text: Text = str,
                      ) -> dict[str, Any]:
    """Steps 2 to 5 of one cycle (the `bdi decide` contract, specs/language.md)."""
    reaction = d.reaction
    selected = d.selected
    return {
        "reaction": None if reaction is None else {
            "plan": text(reaction.plan), "rule": rule_ref(program, reaction.rule)},
        "justified": [{"desire": text(j.desire), "importance": j.importance}
                      for j in d.justified],
        "applicable": [{"plan": text(a.plan), "importance": a.importance,
                        "rule": rule_ref(program, a.rule)} for a in d.applicable],
        "selected": None if selected is None else {
            "plan": text(selected.plan), "importance": selected.importance,
            "rule": rule_ref(program, selected.rule), "kind": selected.kind},
    }


def _plan(plan: clingo.Symbol | None, text: Text) -> str | None:
    return None if plan is None else text(plan)


def cycle_json(program: AgentProgram, cycle: Cycle, text: Text = str) -> dict[str, Any]:
    """A whole cycle, as `bdi decide` prints it."""
    return {
        "cycle": cycle.number,
        **deliberation_json(program, cycle.deliberation, text),
        "running": _plan(cycle.running, text),
        "sent": cycle.sent,
    }


_NOTHING: dict[str, Any] = {"reaction": None, "justified": [], "applicable": [], "selected": None}


class StepRecords:
    """The trace's lines of a match's steps (``record(frame, time, agent, program, step)``),
    each agent's percept and deliberation printed again only when they changed: most frames a
    robot perceives what it perceived (the same interned atoms) and its model is the last
    one's (the same Deliberation, or one that shares its steps: Deliberation.same_steps)."""

    def __init__(self, text: SymbolText | None = None) -> None:
        self.text = text if text is not None else SymbolText()
        self._percepts: dict[str, tuple[tuple[clingo.Symbol, ...], list[str]]] = {}
        self._deliberations: dict[str, tuple[Deliberation, dict[str, Any]]] = {}

    def _percept(self, agent: str, percept: tuple[clingo.Symbol, ...]) -> list[str]:
        last = self._percepts.get(agent)
        if last is not None and last[0] == percept:
            return last[1]
        printed = sorted(self.text.all(percept))
        self._percepts[agent] = (percept, printed)
        return printed

    def _deliberation(self, agent: str, program: AgentProgram, d: Deliberation,
                      ) -> dict[str, Any]:
        last = self._deliberations.get(agent)
        if last is not None and last[0].same_steps(d):
            return last[1]
        printed = deliberation_json(program, d, self.text)
        self._deliberations[agent] = (d, printed)
        return printed

    def record(self, frame: int, time: float, agent: str, program: AgentProgram, step: Step,
               ) -> dict[str, Any]:
        """One line of a trace: what one frame did for one agent."""
        cycle = step.cycle
        text = self.text
        record: dict[str, Any] = {
            "frame": frame, "time": round(time, 4), "agent": agent, "cycle": step.cycle_number,
            "percept": self._percept(agent, step.percept),
            "was_running": _plan(step.was_running, text),
        }
        if cycle is not None:
            record.update(self._deliberation(agent, program, cycle.deliberation))
            record["running"] = _plan(cycle.running, text)
            record["sent"] = cycle.sent
        else:
            record.update(_NOTHING)
            record["running"] = _plan(step.running, text)
            record["sent"] = False
        record["status"] = step.status
        record["action"] = str(step.action)
        record["commanded"] = step.commanded
        if step.problem:
            record["problem"] = step.problem
        return record


def source_hashes(program: AgentProgram) -> dict[str, str]:
    """Each file an agent was read from (includes too) and the SHA-256 of its content."""
    return {path: content_hash(path) for path in program.sources}


class TraceWriter:
    """Writes a trace (``.gz`` names are gzip-compressed, with a fixed header: no time and no
    file name in it, so that two runs of a seed give the same bytes, and `cmp` compares them)."""

    def __init__(self, path: Path, header: dict[str, Any]) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        # closed by close(): the writer lives as long as the match
        self._file = open(path, "wb")  # noqa: SIM115
        raw: BinaryIO = self._file
        if path.suffix == ".gz":
            raw = gzip.GzipFile(filename="", mode="wb", fileobj=self._file,  # type: ignore[assignment]
                                mtime=0)
        self.out = io.TextIOWrapper(raw, encoding="utf-8")
        self.write(header)

    def write(self, record: dict[str, Any]) -> None:
        self.out.write(json.dumps(record, separators=(",", ":")) + "\n")

    def close(self) -> None:
        self.out.close()
        self._file.close()


# --------------------------------------------------------------------------- reading


#: The longest line a trace may have (a cycle of a full team's percept is a few KiB).
MAX_LINE_BYTES = 1 << 20


def trace_lines(path: Path) -> Iterator[dict[str, Any]]:
    """The JSON objects of a trace, one per line; a file that is not one (not a regular file,
    gzip that is truncated or not named .gz, a line that is not an object) is bad input."""
    regular_file(str(path), "the trace")
    with path.open("rb") as raw:
        magic = raw.read(2)
    if path.suffix == ".gz" and magic != b"\x1f\x8b":
        raise BdiError.single("trace", f"{path}: not a gzip file, though its name ends in .gz")
    if path.suffix != ".gz" and magic == b"\x1f\x8b":
        raise BdiError.single("trace", f"{path}: a gzip file: name it .gz (bdi match writes "
                                       "trace.jsonl.gz)")
    if path.suffix == ".rrd" or magic == b"RR":
        raise BdiError.single("trace", f"{path}: a rerun recording, not a trace: bdi explain reads "
                                       "the trace (trace.jsonl.gz in the same run folder)")
    opener = gzip.open if path.suffix == ".gz" else open
    number = 0
    try:
        with opener(path, "rb") as f:
            while True:
                line = f.readline(MAX_LINE_BYTES + 1)
                if not line:
                    return
                number += 1
                if len(line) > MAX_LINE_BYTES:
                    raise BdiError.single("trace", f"{path}:{number}: a line longer than "
                                                   f"{MAX_LINE_BYTES:,} bytes: not a trace")
                try:
                    record = json.loads(line)
                except (json.JSONDecodeError, UnicodeDecodeError):
                    record = None
                if not isinstance(record, dict):
                    raise BdiError.single("trace", f"{path}:{number}: not a JSON object of a "
                                                   "bdi match trace")
                yield record
    except (EOFError, gzip.BadGzipFile, zlib.error, OSError) as exc:
        raise BdiError.single("trace", f"{path}: unreadable after line {number} ({exc}): a "
                                       "truncated trace (a match that was stopped) ends early"
                              ) from None


def find_cycle(path: Path, agent: str, cycle: int) -> tuple[dict[str, Any], dict[str, Any]]:
    """The header of a trace and the line of one agent's cycle."""
    header: dict[str, Any] | None = None
    last = 0
    for record in trace_lines(path):
        if header is None:
            if record.get("trace") != "bdi match":
                raise BdiError.single("trace", f"{path}: not a bdi match trace (no header)")
            header = record
            agents = header.get("agents")
            if not isinstance(agents, dict) or not all(
                    isinstance(files, list) and all(isinstance(f, str) for f in files)
                    for files in agents.values()):
                raise BdiError.single("trace", f"{path}:1: the header does not name each "
                                               "agent's rule files")
            if agent not in agents:
                known = ", ".join(agents)
                raise BdiError.single("trace", f"{path}: no agent {agent} (agents: {known})")
            continue
        if record.get("agent") == agent:
            number = record.get("cycle")
            if not isinstance(number, int) or not isinstance(record.get("percept"), list):
                raise BdiError.single("trace", f"{path}: a line of {agent} without its cycle "
                                               "number or percept: not a bdi match trace")
            last = number
            if last == cycle:
                return header, record
    raise BdiError.single("trace", f"{path}: agent {agent} has no cycle {cycle} (its cycles "
                                   f"are 1 to {last})")
