"""The Prolog reference semantics, driven from Python: one persistent ``swipl`` process.

Starting SWI-Prolog costs tens of milliseconds, so one process serves a whole comparison (and
every agent in it, each in a module of its own). Requests and answers are single lines:
requests are Prolog terms; answers are clingo terms (specs/reference.pl, "Protocol").
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import select
import shutil
import signal
import subprocess
import tempfile
import threading
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import clingo

from ... import paths
from ...compiler import CompiledAgent
from ...engine import Applicable, Deliberation, Justified, Reaction, Selected, Violation
from ...errors import BdiError
from ...language.sources import regular_file
from ...language.syntax import INTERNAL_PREFIX, RUNNING
from .translate import Tabling, predicate, quote, sensed_atom, symbol_term, translate

REFERENCE_PL = paths.REFERENCE_PL
_ANSWER = "@@ "


def swipl_path() -> str:
    found = shutil.which("swipl")
    if found is None:
        raise BdiError.single(
            "swipl", "swipl (SWI-Prolog) is not installed: `make setup` installs it "
                     "(apt-get install swi-prolog-nox)")
    return found


class PrologError(RuntimeError):
    """The reference process answered with an error, or stopped."""


class ReferenceTimeout(PrologError):
    """The reference did not answer a request in time (it was stopped)."""

    def __init__(self, seconds: float, request: str) -> None:
        self.seconds = seconds
        self.request_text = request
        super().__init__(f"the reference did not answer within {seconds:g} s")


def _die_with_parent() -> None:
    """In the child, before exec: the kernel kills it when the process that started it dies
    (PR_SET_PDEATHSIG), whatever signal ended that one, so no swipl is ever left behind."""
    libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
    libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG


class PrologProcess:
    """One ``swipl`` running ``reference:serve``; requests are answered in order, each within
    ``timeout`` seconds (past it the process is killed and ReferenceTimeout raised). The
    process dies with its parent."""

    def __init__(self, reference: Path = REFERENCE_PL, timeout: float = 10.0) -> None:
        self.reference = reference
        self.timeout = timeout
        regular_file(str(reference), "the Prolog reference")
        self._process = subprocess.Popen(
            [swipl_path(), "-q", "-f", "none", "-g", "reference:serve", "-t", "halt",
             str(reference)],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
            bufsize=0, preexec_fn=_die_with_parent,
        )
        self._pending = b""
        self._stderr: list[str] = []
        self._drain = threading.Thread(target=self._read_stderr, daemon=True)
        self._drain.start()
        self._folder = tempfile.TemporaryDirectory(prefix="bdi-reference-")
        self._agents = 0
        if self.request("ping.") != "pong":
            raise PrologError("the reference did not answer")

    def _read_stderr(self) -> None:
        assert self._process.stderr is not None
        for line in self._process.stderr:
            self._stderr.append(line.decode("utf-8", "replace").rstrip("\n"))

    def _line(self, deadline: float, text: str) -> str:
        """The next line of the process's output, waiting until ``deadline`` at most."""
        stdout = self._process.stdout
        assert stdout is not None
        while b"\n" not in self._pending:
            left = deadline - time.monotonic()
            ready, _, _ = select.select([stdout], [], [], max(0.0, left))
            if not ready:
                self.kill()
                raise ReferenceTimeout(self.timeout, text)
            chunk = os.read(stdout.fileno(), 65536)
            if not chunk:
                raise PrologError(self._died())
            self._pending += chunk
        line, _, self._pending = self._pending.partition(b"\n")
        return line.decode("utf-8", "replace")

    def request(self, text: str, timeout: float | None = None) -> str:
        """Send one request (a Prolog term ending with '.') and return the answer line."""
        stdin = self._process.stdin
        assert stdin is not None
        try:
            stdin.write((text + "\n").encode("utf-8"))
        except BrokenPipeError:
            raise PrologError(self._died()) from None
        deadline = time.monotonic() + (self.timeout if timeout is None else timeout)
        while True:
            line = self._line(deadline, text)
            if line.startswith(_ANSWER):
                answer = line[len(_ANSWER):]
                if answer.startswith("error "):
                    raise PrologError(answer[len("error "):])
                return answer

    def _died(self) -> str:
        self._process.wait(timeout=5)
        tail = "\n".join(self._stderr[-10:])
        return f"the Prolog reference stopped (exit {self._process.returncode}): {tail}"

    def load(self, agent: CompiledAgent, tabling: Tabling = "reference") -> ReferenceAgent:
        """Translate an agent and load it into a module of its own; ``tabling`` other than
        ``reference`` loads one of the benchmarks' anchors (in ``incremental`` its cycles
        apply each percept as a delta against the last)."""
        self._agents += 1
        module = f"agent{self._agents}"
        path = Path(self._folder.name) / f"{module}.pl"
        path.write_text(translate(agent, tabling))
        if tabling == "reference":  # load/2: what any reference.pl answers
            self.request(f"load({module}, {quote(str(path))}).")
        else:
            self.request(f"load({module}, {quote(str(path))}, {tabling}).")
        return ReferenceAgent(self, module, agent, tabling)

    def kill(self) -> None:
        """Stop the process at once (a request waiting for it then raises PrologError)."""
        if self._process.poll() is None:
            self._process.kill()
            self._process.wait()

    def close(self) -> None:
        if self._process.poll() is None:
            try:
                assert self._process.stdin is not None
                self._process.stdin.close()
                self._process.wait(timeout=5)
            except (OSError, subprocess.TimeoutExpired):
                self._process.kill()
                self._process.wait()
        self._folder.cleanup()

    def __enter__(self) -> PrologProcess:
        return self

    def __exit__(self, kind: type[BaseException] | None, *rest: object) -> None:
        if kind is not None:  # unwinding (an error, SIGTERM): no point waiting for a reply
            self.kill()
        self.close()


def _running_term(running: clingo.Symbol | None) -> str:
    return "none" if running is None else f"some({symbol_term(running)})"


def _percept_term(percept: Iterable[clingo.Symbol], tabling: Tabling) -> str:
    return "[" + ",".join(sensed_atom(a, tabling) for a in percept) + "]"


@dataclass
class ReferenceAgent:
    """An agent loaded into the reference process."""

    process: PrologProcess
    module: str
    agent: CompiledAgent
    tabling: Tabling = "reference"
    last_micros: int = 0

    def deliberate(self, percept: Iterable[clingo.Symbol],
                   running: clingo.Symbol | None) -> Deliberation:
        """Steps 1 to 5 of one cycle, as the reference computes them."""
        answer = self.process.request(
            f"cycle({self.module}, {_percept_term(percept, self.tabling)}, "
            f"{_running_term(running)}).")
        result = clingo.parse_term(answer)
        jd, ai, reactions, selected, violated, micros = result.arguments
        self.last_micros = micros.number
        justified = sorted((Justified(j.arguments[0], j.arguments[1].number)
                            for j in jd.arguments), key=lambda j: (str(j.desire), j.importance))
        applicable = sorted((Applicable(a.arguments[0], a.arguments[1].number,
                                        a.arguments[2].number) for a in ai.arguments),
                            key=lambda a: (a.rule, a.plan, a.importance))
        reacts = sorted((Reaction(r.arguments[0], r.arguments[1].number)
                         for r in reactions.arguments), key=lambda r: (r.rule, r.plan))
        chosen = None
        if selected.name == "s":
            plan, imp, rule = selected.arguments
            importance = imp.number if imp.type == clingo.SymbolType.Number else None
            chosen = Selected(plan, importance, rule.number)
        violations = sorted((Violation(v.arguments[0].number, tuple(v.arguments[1].arguments))
                             for v in violated.arguments),
                            key=lambda v: (v.constraint, v.bindings))
        return Deliberation(tuple(justified), tuple(applicable), tuple(reacts), chosen,
                            tuple(violations))

    def beliefs(self, percept: Iterable[clingo.Symbol],
                running: clingo.Symbol | None) -> tuple[clingo.Symbol, ...]:
        """The actual beliefs (Def. 2) under a percept, every belief predicate enumerated."""
        self.deliberate(percept, running)
        program = self.agent.program
        signatures = {h for rule in program.beliefs for h in rule.heads}
        signatures |= program.sensed_signatures
        wanted = [(n, a) for n, a in sorted(signatures)
                  if not n.startswith(INTERNAL_PREFIX) and n != RUNNING]
        query = ",".join(f"{predicate(n)}/{a}" for n, a in wanted)
        answer = self.process.request(f"beliefs({self.module}, [{query}]).")
        return tuple(sorted(clingo.parse_term(answer).arguments[0].arguments))

    def timed_cycles(self, cycles: Sequence[tuple[Sequence[clingo.Symbol],
                                                  clingo.Symbol | None]]) -> list[int]:
        """Microseconds per cycle measured inside Prolog (no pipe in the figure)."""
        items = ",".join(f"c({_percept_term(p, self.tabling)},{_running_term(r)})"
                         for p, r in cycles)
        answer = self.process.request(f"repeat_cycles({self.module}, [{items}]).")
        return [a.number for a in clingo.parse_term(answer).arguments[0].arguments]

