"""The multi-shot deliberation engine: one clingo Control per agent, grounded once.

Every cycle (section 4.4 of the paper) only assigns externals and solves:

1. *update perceived elements*: the sensed atoms that changed since the last cycle, and the
   running plan, are assigned as externals (nothing is grounded again);
2.-5. one solve: the stable model holds the applicable reactive rules, the justified desires
   (Def. 4), the applicable intentions (Def. 6) and the selected plan;
6. *send and set the running plan*: a selected plan equal to the running one is not resent;
   when nothing is selected the running plan stays as it is.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

import clingo

from .compiler import CompiledAgent
from .errors import BdiError, Diagnostic, Location, error, parse_clingo_message, warning
from .language import INTERNAL_PREFIX, RUNNING

Symbol = clingo.Symbol


# --------------------------------------------------------------------------- results


@dataclass(frozen=True)
class Justified:
    """A justified desire [desire, importance] (Def. 4)."""

    desire: Symbol
    importance: int


@dataclass(frozen=True)
class Applicable:
    """An applicable intention (plan, importance) and the rule it comes from (Def. 6)."""

    plan: Symbol
    importance: int
    rule: int


@dataclass(frozen=True)
class Reaction:
    """An applicable reactive rule and its plan."""

    plan: Symbol
    rule: int


@dataclass(frozen=True)
class Selected:
    """The selected plan: from a reactive rule (importance None) or an intention rule."""

    plan: Symbol
    importance: int | None
    rule: int

    @property
    def kind(self) -> str:
        return "reaction" if self.importance is None else "intention"


@dataclass(frozen=True)
class Violation:
    """A violated admissible-perception constraint and the bindings of its variables."""

    constraint: int
    bindings: tuple[Symbol, ...]


@dataclass(frozen=True)
class Deliberation:
    """What steps 2 to 5 of one cycle computed from a percept and a running plan."""

    justified: tuple[Justified, ...]
    applicable: tuple[Applicable, ...]
    reactions: tuple[Reaction, ...]
    selected: Selected | None
    violations: tuple[Violation, ...] = ()
    #: the actual beliefs (Def. 2), sorted; only when asked for (they cost time to read)
    beliefs: tuple[Symbol, ...] | None = None

    @property
    def reaction(self) -> Reaction | None:
        """The reactive rule that fired, if the selection came from one."""
        if self.selected is None or self.selected.importance is not None:
            return None
        return Reaction(self.selected.plan, self.selected.rule)


@dataclass(frozen=True)
class Cycle:
    """One whole deliberative cycle: the deliberation, and what step 6 did with its plan."""

    number: int
    deliberation: Deliberation
    running: Symbol | None  # the running plan after the cycle
    sent: bool  # the selected plan went to the executive layer


# --------------------------------------------------------------------------- bad percepts


class PerceptError(Exception):
    """A percept the agent cannot take (the cycle is not run)."""


class UnknownAtoms(PerceptError):
    """Atoms outside every sensed domain the agent declares with #external."""

    def __init__(self, atoms: list[Symbol]) -> None:
        self.atoms = atoms
        super().__init__("not sensed atoms of this agent: " + ", ".join(map(str, atoms)))


class UnknownPlan(PerceptError):
    """A running plan that none of the agent's rules can propose."""

    def __init__(self, plan: Symbol) -> None:
        self.plan = plan
        super().__init__(f"{plan} is not a plan of this agent")


class Inadmissible(PerceptError):
    """A percept that violates admissible-perception constraints."""

    def __init__(self, violations: tuple[Violation, ...], deliberation: Deliberation) -> None:
        self.violations = violations
        self.deliberation = deliberation
        super().__init__(f"percept violates {len(violations)} admissible-perception constraint(s)")


class NoStableModel(PerceptError):
    """The belief base has no stable model for this percept (only unstratified ones can)."""


class Overrun(Exception):
    """The solve took longer than the cycle's time budget: its answer is not used."""

    def __init__(self, seconds: float, budget: float) -> None:
        self.seconds, self.budget = seconds, budget
        super().__init__(f"deliberation took {seconds * 1000:.1f} ms, over its budget of "
                         f"{budget * 1000:.1f} ms")


class SolveWatchdog:
    """Bounds the time of solves: a daemon thread that interrupts a solve past its deadline.

    A solve on a thread of its own (clingo's ``async_``) would cost about a millisecond per
    cycle in thread hand-overs; instead solves run on the caller's thread and this one thread
    looks at the armed deadline a few hundred times a second (the solve releases the GIL), so
    arming costs two assignments and a runaway solve is stopped within ``period`` of its
    deadline. One watchdog serves any number of agents of one thread.
    """

    def __init__(self, period: float = 0.002) -> None:
        self.period = period
        self._armed: tuple[float, clingo.Control] | None = None
        self._stop = threading.Event()
        self.interrupts = 0
        self._thread = threading.Thread(target=self._watch, name="solve-watchdog", daemon=True)
        self._thread.start()

    def arm(self, control: clingo.Control, deadline: float) -> None:
        self._armed = (deadline, control)

    def disarm(self) -> None:
        self._armed = None

    def _watch(self) -> None:
        clock = time.perf_counter
        while not self._stop.wait(self.period):
            armed = self._armed
            if armed is not None and clock() > armed[0]:
                self._armed = None
                armed[1].interrupt()
                self.interrupts += 1

    def close(self) -> None:
        self._stop.set()


# --------------------------------------------------------------------------- reading models


def read_model(symbols: Iterable[Symbol], beliefs: tuple[Symbol, ...] | None = None,
               ) -> Deliberation:
    """Turn the shown atoms of a model (show.lp) into a Deliberation, sorted as documented
    (a one-off ModelReader: plans in clingo's term order)."""
    return ModelReader(()).read(symbols, beliefs)


def symbol_key(sym: Symbol) -> int:
    """A symbol's identity as a plain int: clingo interns symbols, so equal symbols have the
    same 64-bit representation. Hashing a Symbol is a call into libclingo (about 1 us); a dict
    keyed by this int is ten times faster, which counts on the per-cycle path."""
    rep: int = sym._rep  # clingo 5.8's Symbol slot
    return rep


_TEXT: dict[int, str] = {}


def symbol_text(sym: Symbol) -> str:
    """``str(sym)``, remembered: printing a symbol is a call into libclingo, and traces and
    recordings print the same few hundred symbols every cycle."""
    key = symbol_key(sym)
    text = _TEXT.get(key)
    if text is None:
        text = _TEXT[key] = str(sym)
    return text


class ModelReader:
    """``read_model`` for one Control, remembering what each shown atom means: after the first
    cycles a model is read with one dict look-up per shown atom, and sorted by keys computed
    once (plans by their rank in clingo's term order)."""

    def __init__(self, plans: Iterable[Symbol]) -> None:
        self._plan_rank = {symbol_key(p): i for i, p in enumerate(sorted(plans))}
        self._cache: dict[int, tuple[str, object, tuple[object, ...]]] = {}

    def _rank(self, plan: Symbol) -> object:
        rank = self._plan_rank.get(symbol_key(plan))
        return (0, rank) if rank is not None else (1, plan)  # unknown plans: clingo's order

    def _parse(self, sym: Symbol) -> tuple[str, object, tuple[object, ...]]:
        name, args = sym.name, sym.arguments
        if name == "applicable":
            a = Applicable(args[0], args[1].number, args[2].number)
            return name, a, (a.rule, self._rank(a.plan), a.importance)
        if name == "justified":
            j = Justified(args[0], args[1].number)
            return name, j, (str(j.desire), j.importance)
        if name == "selected":
            imp = args[1]
            importance = imp.number if imp.type == clingo.SymbolType.Number else None
            return name, Selected(args[0], importance, args[2].number), ()
        if name == "reaction":
            r = Reaction(args[0], args[1].number)
            return name, r, (r.rule, self._rank(r.plan))
        if name == "inadmissible":
            v = Violation(args[0].number, tuple(args[1].arguments))
            return name, v, (v.constraint, v.bindings)
        return name, None, ()

    def read(self, symbols: Iterable[Symbol], beliefs: tuple[Symbol, ...] | None = None,
             ) -> Deliberation:
        found: dict[str, list[tuple[tuple[object, ...], object]]] = {
            "justified": [], "applicable": [], "reaction": [], "inadmissible": []}
        selected = None
        cache = self._cache
        for sym in symbols:
            key = symbol_key(sym)
            entry = cache.get(key)
            if entry is None:
                entry = cache[key] = self._parse(sym)
            name, item, order = entry
            if name == "selected":
                selected = item
            elif name in found:
                found[name].append((order, item))

        def ordered(name: str) -> tuple[Any, ...]:
            items = found[name]
            items.sort(key=lambda pair: pair[0])
            return tuple(item for _, item in items)

        return Deliberation(ordered("justified"), ordered("applicable"), ordered("reaction"),
                            selected, ordered("inadmissible"), beliefs)  # type: ignore[arg-type]


class GroundingMessages:
    """Collects clingo's messages while grounding, to report them at the user's locations."""

    def __init__(self) -> None:
        self.errors: list[Diagnostic] = []
        self.warnings: list[Diagnostic] = []
        #: where the rules with unsafe variables start (the checker leaves them out)
        self.rule_locations: list[Location] = []

    def __call__(self, code: clingo.MessageCode, message: str) -> None:
        msg = parse_clingo_message(message)
        if msg.severity == "error" and msg.text.startswith("unsafe variables in"):
            if msg.location is not None:
                self.rule_locations.append(msg.location)
            for where, note in msg.notes:
                var = note.split("'")[1] if "'" in note else note
                self.errors.append(error(
                    "unsafe-variable",
                    f"unsafe variable {var}: it must occur in a positive body literal "
                    "(for an intention rule: in the guard or the desire)",
                    where,
                ))
            if not msg.notes:
                self.errors.append(error("unsafe-variable", msg.text, msg.location))
        elif msg.severity == "error":
            detail = f": {msg.detail}" if msg.detail else ""
            self.errors.append(error("ground", msg.text + detail, msg.location))
        elif code == clingo.MessageCode.AtomUndefined:
            atom = msg.detail or msg.text
            self.warnings.append(warning("undefined-atom",
                                         f"{atom} does not occur in any rule head, fact or "
                                         "#external declaration, so it never holds",
                                         msg.location))
        else:
            detail = f": {msg.detail}" if msg.detail else ""
            self.warnings.append(warning("ground", msg.text + detail, msg.location))


def ground(agent: CompiledAgent, extra: str = "",
           arguments: Iterable[str] = ()) -> tuple[clingo.Control, list[Diagnostic]]:
    """A Control holding the agent, grounded; bad input raises BdiError at the user's location."""
    messages = GroundingMessages()
    control = clingo.Control(list(arguments), logger=messages, message_limit=1000)
    agent.load(control)
    if extra:
        control.add("base", [], extra)
    try:
        control.ground([("base", [])])
    except RuntimeError:
        raise BdiError(messages.errors or [error("ground", "grounding failed")]) from None
    if messages.errors:
        raise BdiError(messages.errors)
    return control, messages.warnings


def _solve(control: clingo.Control, with_beliefs: bool = False,
           budget: float | None = None, watchdog: SolveWatchdog | None = None,
           ) -> tuple[list[Symbol], tuple[Symbol, ...] | None] | None:
    """The shown atoms of the (optimal) model, and its actual beliefs if asked for. With a
    budget (seconds), a solve that takes longer raises Overrun; a watchdog interrupts it."""
    found: list[tuple[list[Symbol], tuple[Symbol, ...] | None]] = []

    def on_model(model: clingo.Model) -> None:
        beliefs = None
        if with_beliefs:
            beliefs = tuple(sorted(
                sym for sym in model.symbols(atoms=True)
                if not sym.name.startswith(INTERNAL_PREFIX) and sym.name != RUNNING
            ))
        found.append((list(model.symbols(shown=True)), beliefs))

    if budget is None:
        control.solve(on_model=on_model)
    else:
        start = time.perf_counter()
        if watchdog is not None:
            watchdog.arm(control, start + budget)
        try:
            result = control.solve(on_model=on_model)
        finally:
            if watchdog is not None:
                watchdog.disarm()
        took = time.perf_counter() - start
        if result.interrupted or took > budget:
            raise Overrun(took, budget)
    return found[-1] if found else None  # with optimisation, the last model is optimal


# --------------------------------------------------------------------------- the engine


@dataclass
class Deliberator:
    """The deliberative layer of one agent: ground once, then solve every cycle.

    ``deliberate`` runs steps 1 to 5 for a given percept and running plan; ``cycle`` runs the
    whole cycle, keeping the running plan from one cycle to the next (step 6).
    """

    agent: CompiledAgent
    running: Symbol | None = None
    cycles: int = 0
    warnings: list[Diagnostic] = field(default_factory=list)
    #: skip the solve when the percept and the running plan are those of the last cycle (the
    #: stable model is then the same); off, every cycle solves
    reuse_unchanged: bool = False
    #: the time budget of one solve, in seconds (None: unbounded); past it, Overrun
    budget: float | None = None
    watchdog: SolveWatchdog | None = None
    solved: int = 0
    reused: int = 0

    def __post_init__(self) -> None:
        self.control, self.warnings = ground(self.agent)
        atoms = self.control.symbolic_atoms
        #: sensed atom -> its program literal (the domains of the #external declarations)
        self.sensed: dict[Symbol, int] = {}
        for name, arity in sorted(self.agent.program.sensed_signatures):
            for atom in atoms.by_signature(name, arity):
                if atom.is_external:
                    self.sensed[atom.symbol] = atom.literal
        #: plan -> literal of running(plan): every plan instance the rules can propose
        self.plans: dict[Symbol, int] = {
            atom.symbol.arguments[0]: atom.literal
            for atom in atoms.by_signature("running", 1)
            if atom.is_external
        }
        # Admissibility is enforced (a violated constraint: no model) and diagnosed only then,
        # by solving again with the violations reported (admissible.lp): cheaper every cycle.
        self._report = clingo.Function("_report_inadmissible")
        self.control.assign_external(self._report, False)
        #: the same maps keyed by symbol_key, for the per-cycle path
        self._sensed_by_key = {symbol_key(s): lit for s, lit in self.sensed.items()}
        self._plans_by_key = {symbol_key(p): lit for p, lit in self.plans.items()}
        self.reader = ModelReader(self.plans)
        self._true: frozenset[int] = frozenset()
        self._running_literal: int | None = None
        self._last: tuple[frozenset[int], int | None, Deliberation] | None = None

    # -- step 1
    def literals(self, percept: Iterable[Symbol], running: Symbol | None,
                 ) -> tuple[frozenset[int], int | None]:
        """The program literals of a percept's atoms and of the running plan."""
        by_key = self._sensed_by_key
        found = [by_key.get(symbol_key(atom), 0) for atom in percept]
        literals = frozenset(found)
        if 0 in literals:  # 0 is never a program literal: an atom outside every domain
            unknown = [a for a, lit in zip(percept, found, strict=True) if lit == 0]
            raise UnknownAtoms(sorted(set(unknown)))
        running_literal = None
        if running is not None:
            running_literal = self._plans_by_key.get(symbol_key(running))
            if running_literal is None:
                raise UnknownPlan(running)
        return literals, running_literal

    def update_percept(self, percept: Iterable[Symbol], running: Symbol | None) -> None:
        """Assign the externals that changed: sensed atoms, then the running plan."""
        self.assign(*self.literals(list(percept), running))

    def assign(self, literals: frozenset[int], running_literal: int | None) -> None:
        assign = self.control.assign_external
        for literal in self._true - literals:
            assign(literal, False)
        for literal in literals - self._true:
            assign(literal, True)
        self._true = literals
        if running_literal != self._running_literal:
            if self._running_literal is not None:
                assign(self._running_literal, False)
            if running_literal is not None:
                assign(running_literal, True)
            self._running_literal = running_literal

    # -- steps 2 to 5
    def deliberate(self, percept: Iterable[Symbol], running: Symbol | None,
                   with_beliefs: bool = False) -> Deliberation:
        """Reactive check, justified desires, applicable intentions and selection."""
        self.update_percept(percept, running)
        return self._solve_assigned(with_beliefs)

    def _solve_assigned(self, with_beliefs: bool = False) -> Deliberation:
        result = _solve(self.control, with_beliefs, self.budget, self.watchdog)
        if result is None:  # a violated constraint: solve again, reporting which
            self.control.assign_external(self._report, True)
            try:
                result = _solve(self.control, with_beliefs, self.budget, self.watchdog)
            finally:
                self.control.assign_external(self._report, False)
        if result is None:
            raise NoStableModel("the belief base has no stable model for this percept")
        deliberation = self.reader.read(*result)
        if deliberation.violations:
            raise Inadmissible(deliberation.violations, deliberation)
        return deliberation

    # -- the whole cycle
    def cycle(self, percept: Iterable[Symbol]) -> Cycle:
        """Steps 1 to 6: deliberate, then send the selected plan unless it is already running."""
        literals, running_literal = self.literals(list(percept), self.running)
        last = self._last
        if self.reuse_unchanged and last is not None and last[0] == literals \
                and last[1] == running_literal:
            deliberation = last[2]
            self.reused += 1
        else:
            self.assign(literals, running_literal)
            deliberation = self._solve_assigned()
            self._last = (literals, running_literal, deliberation)
            self.solved += 1
        self.cycles += 1
        selected = deliberation.selected
        sent = selected is not None and selected.plan != self.running
        if sent and selected is not None:
            self.running = selected.plan
        return Cycle(self.cycles, deliberation, self.running, sent)


def deliberate_fresh(agent: CompiledAgent, percept: Iterable[Symbol],
                     running: Symbol | None, with_beliefs: bool = False) -> Deliberation:
    """Steps 2 to 5 on a Control grounded for this percept alone (the reference for multi-shot)."""
    facts = [f"{atom}." for atom in percept]
    if running is not None:
        facts.append(f"running({running}).")
    facts.append("_report_inadmissible.")
    control, _ = ground(agent, "\n".join(facts))
    result = _solve(control, with_beliefs)
    if result is None:
        raise NoStableModel("the belief base has no stable model for this percept")
    return read_model(*result)
