"""One solve of a grounded agent, and reading its model (the atoms of show.lp) as a
Deliberation."""

from __future__ import annotations

import bisect
import itertools
from collections.abc import Callable, Iterable, Sequence
from dataclasses import replace
from typing import Any

import clingo

from ..language.syntax import INTERNAL_PREFIX, RUNNING
from .assumptions import PerceptAssumptions
from .budget import SolveWatchdog
from .results import Applicable, Deliberation, Justified, Reaction, Selected, Violation

Symbol = clingo.Symbol
ShownAtoms = tuple[Sequence[Symbol], tuple[Symbol, ...] | None]


class BeliefReader:
    """Reads a model's actual beliefs: its true atoms but the encoding's internal ones and the
    running plan (and the strict facts, with ``facts=False``), in clingo's order of symbols.

    What counts and the order are worked out once for every atom of the ground program, keyed
    by the symbol's 64-bit value: a model is then read from clingo's array of values, without
    making a Python symbol for each of its true atoms (most are strict facts) or comparing
    symbols from Python, which cost more than the solve. Where the clingo package does not
    expose that array (``_p_symbols``, a version other than the pinned one), it reads the
    symbols."""

    def __init__(self, control: clingo.Control, facts: bool = True) -> None:
        kept = sorted(atom.symbol for atom in control.symbolic_atoms
                      if (facts or not atom.is_fact) and atom.symbol.name != RUNNING
                      and not atom.symbol.name.startswith(INTERNAL_PREFIX))
        self._rank = {sym: i for i, sym in enumerate(kept)}
        self._kept = kept
        #: each kept atom's rank by its symbol's value (None: read the symbols instead)
        self._rank_by_value: dict[int, int] | None = None
        if all(hasattr(sym, "_rep") for sym in kept):
            self._rank_by_value = {sym._rep: i for i, sym in enumerate(kept)}

    def read(self, model: clingo.Model) -> tuple[Symbol, ...]:
        atoms = model.symbols(atoms=True)
        values = getattr(atoms, "_p_symbols", None)
        if values is not None and self._rank_by_value is not None:
            # every step in C: the ranks of the true atoms (-1: not a belief), sorted, and
            # the beliefs they stand for
            ranks = sorted(map(self._rank_by_value.get, values, itertools.repeat(-1)))
            kept = ranks[bisect.bisect_left(ranks, 0):]
            return tuple(map(self._kept.__getitem__, kept))
        return self.read_symbols(atoms)

    def read_symbols(self, atoms: Iterable[Symbol]) -> tuple[Symbol, ...]:
        """The same beliefs from a model's true atoms as clingo's public symbols."""
        rank = self._rank.get
        return _in_rank_order([(r, sym) for sym in atoms if (r := rank(sym)) is not None])


def _in_rank_order(ranked: list[tuple[int, Symbol]]) -> tuple[Symbol, ...]:
    ranked.sort(key=lambda pair: pair[0])
    return tuple(sym for _, sym in ranked)


def solve(control: clingo.Control, beliefs: BeliefReader | None = None,
          deadline: float | None = None, watchdog: SolveWatchdog | None = None,
          assumptions: PerceptAssumptions | None = None,
          ) -> tuple[ShownAtoms | None, clingo.SolveResult]:
    """The shown atoms of the (optimal) model, and its actual beliefs if a reader is given
    (None when there is no model), with clingo's result. With a ``deadline``
    (``time.perf_counter()`` seconds), the ``watchdog`` interrupts the solve past it; under
    ``assumptions``, the percept and running plan they hold (assumptions.py)."""
    found: list[ShownAtoms] = []

    def on_model(model: clingo.Model) -> None:
        found.append((model.symbols(shown=True),  # read only if the memo has it not
                      None if beliefs is None else beliefs.read(model)))

    def run() -> clingo.SolveResult:
        if assumptions is None:
            return control.solve(on_model=on_model)
        return assumptions.solve(on_model)

    if deadline is not None and watchdog is not None:
        watchdog.arm(control, deadline)
        try:
            result = run()
        finally:
            watchdog.disarm()
    else:
        result = run()
    return (found[-1] if found else None), result  # with optimisation, the last is optimal


class ModelReader:
    """Reads the shown atoms of a model as a Deliberation, sorted as documented (plans in
    clingo's term order), remembering what each shown atom means: after the first cycles a
    model is read with one look-up per shown atom, and sorted by keys computed once."""

    #: how many models' Deliberations are kept (an agent's models repeat: most cycles select
    #: what the last one did); past it the memo starts again
    MEMO = 512

    def __init__(self, plans: Iterable[Symbol] = ()) -> None:
        self._plan_rank = {p: i for i, p in enumerate(sorted(plans))}
        #: what each shown atom means, by its 64-bit value (or its symbol, for symbols read
        #: from elsewhere than a model of the pinned clingo)
        self._cache: dict[object, tuple[str, object, tuple[object, ...]]] = {}
        self._memo: dict[tuple[object, ...], Deliberation] = {}

    def _rank(self, plan: Symbol) -> object:
        rank = self._plan_rank.get(plan)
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
        """The Deliberation of a model's shown atoms: clingo's sequence of them (keyed by
        its 64-bit symbol values, no Python symbol made when the memo has it) or any
        iterable of symbols; with ``beliefs``, that Deliberation holding them."""
        values = getattr(symbols, "_p_symbols", None)
        if values is None:  # symbols of any kind, read once (an iterator reads only once)
            symbols = list(symbols)
        # one model's atoms come in one order (another order is only a miss)
        key: tuple[object, ...] = tuple(values if values is not None else symbols)
        deliberation = self._memo.get(key)
        if deliberation is None:
            if len(self._memo) >= self.MEMO:
                self._memo.clear()
            # by the symbols' values, a Python symbol made only for an atom not read before
            deliberation = self._memo[key] = (self._read(key, Symbol) if values is not None
                                              else self._read(key, _same))
        # models that differ only in their beliefs share their steps' objects (same_steps)
        return deliberation if beliefs is None else replace(deliberation, beliefs=beliefs)

    def _read(self, keys: Sequence[Any], symbol_of: Callable[[Any], Symbol]) -> Deliberation:
        """The Deliberation of a model's shown atoms, each given by a key (its 64-bit value, or
        the symbol itself) and read through ``symbol_of(key)`` when not cached."""
        found: dict[str, list[tuple[tuple[object, ...], object]]] = {
            "justified": [], "applicable": [], "reaction": [], "inadmissible": []}
        selected = None
        cache = self._cache
        for key in keys:
            entry = cache.get(key)
            if entry is None:
                entry = cache[key] = self._parse(symbol_of(key))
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
                            selected, ordered("inadmissible"))  # type: ignore[arg-type]


def _same(symbol: Symbol) -> Symbol:
    return symbol


def read_model(symbols: Iterable[Symbol], beliefs: tuple[Symbol, ...] | None = None,
               ) -> Deliberation:
    """The Deliberation of one model's shown atoms (a one-off ModelReader)."""
    return ModelReader().read(symbols, beliefs)
