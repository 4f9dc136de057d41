"""Dictionaries keyed by clingo symbols, fast on the per-cycle path.

Hashing a ``clingo.Symbol`` or comparing two is a call into libclingo (about half a
microsecond). clingo keeps one copy of every symbol, so a symbol's 64-bit value (``_rep`` in
the pinned clingo package) is equal for equal symbols and for no others: :class:`SymbolMap`
keys its values by it, and a look-up is an attribute and a dictionary of integers (a tenth of
a hash), whatever object the caller built. :class:`SymbolText`, which prints symbols, and
:class:`SymbolMap` where the package has no ``_rep``, first try the object's identity (the
sensorial sub-layer and a model's beliefs reuse their objects), then the symbol's value
(:class:`ByIdentity`): they keep a reference to every object they remember by identity, so
an identity is never reused while it is remembered, and stop remembering new objects past
``capacity`` (memory stays bounded when the caller builds new objects every time).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Sequence
from operator import attrgetter
from typing import Generic, TypeVar

import clingo

V = TypeVar("V")
R = TypeVar("R")

#: a symbol's 64-bit value in the pinned clingo package
_REP = attrgetter("_rep")


class ByIdentity(Generic[V]):
    """Values remembered by the ``id`` of the symbol object each was found for, the objects
    kept alive (no other object can take a remembered id), at most ``capacity`` of them. The
    owners below read ``_by_id`` on their per-symbol fast path themselves (a method call there
    would cost more than the look-up)."""

    def __init__(self, capacity: int) -> None:
        self._by_id: dict[int, V] = {}
        self._kept: list[clingo.Symbol] = []
        self.capacity = capacity

    def _remember(self, symbol: clingo.Symbol, value: V) -> None:
        if len(self._kept) < self.capacity:
            self._kept.append(symbol)
            self._by_id[id(symbol)] = value

    def _all(self, symbols: Sequence[clingo.Symbol], slow: Callable[[clingo.Symbol], R],
             ) -> list[V | R]:
        """The value of each symbol: by identity in one C-level pass, then ``slow(symbol)``
        for those not remembered (values are ints or strings, whose comparison with None
        stays in C)."""
        found: list[V | R | None] = list(map(self._by_id.get, map(id, symbols)))
        if None in found:
            found = [v if v is not None else slow(s) for s, v in zip(symbols, found, strict=True)]
        return found  # type: ignore[return-value]  # no None is left


class SymbolMap(ByIdentity[V]):
    """A fixed map from symbols to values, keyed by the symbols' 64-bit values (without them,
    with a fast path for objects seen before: an object found by value is remembered by
    identity with its value)."""

    def __init__(self, items: Iterable[tuple[clingo.Symbol, V]], capacity: int = 1 << 16,
                 ) -> None:
        super().__init__(capacity)
        self._by_value: dict[clingo.Symbol, V] = dict(items)
        #: the values by each symbol's 64-bit value (None: a clingo without ``_rep``)
        self._by_rep: dict[int, V] | None = None
        if all(hasattr(symbol, "_rep") for symbol in self._by_value):
            self._by_rep = {symbol._rep: value for symbol, value in self._by_value.items()}

    def __len__(self) -> int:
        return len(self._by_value)

    def __iter__(self) -> Iterator[clingo.Symbol]:
        return iter(self._by_value)

    def get(self, symbol: clingo.Symbol) -> V | None:
        if self._by_rep is not None:
            return self._by_rep.get(symbol._rep)
        value = self._by_id.get(id(symbol))  # a remembered id is this very object
        if value is not None:
            return value
        value = self._by_value.get(symbol)
        if value is not None:
            self._remember(symbol, value)
        return value

    def get_all(self, symbols: Sequence[clingo.Symbol]) -> list[V | None]:
        """``[get(s) for s in symbols]``, in one C-level pass by the symbols' values (without
        them, by identity where it can: a percept's atoms are mostly earlier cycles' objects)."""
        if self._by_rep is not None:
            return list(map(self._by_rep.get, map(_REP, symbols)))
        return self._all(symbols, self.get)

    def items(self) -> Iterable[tuple[clingo.Symbol, V]]:
        return self._by_value.items()


class SymbolText(ByIdentity[str]):
    """``str(symbol)``, remembered: traces and recordings print the same few hundred symbols
    every cycle, and printing one is a call into libclingo."""

    def __init__(self, capacity: int = 1 << 16) -> None:
        super().__init__(capacity)
        self._by_value: dict[clingo.Symbol, str] = {}

    def __call__(self, symbol: clingo.Symbol) -> str:
        text = self._by_id.get(id(symbol))
        if text is not None:
            return text
        text = self._by_value.get(symbol)
        if text is None:
            text = str(symbol)
            if len(self._by_value) < self.capacity:
                self._by_value[symbol] = text
        self._remember(symbol, text)
        return text

    def all(self, symbols: Sequence[clingo.Symbol]) -> tuple[str, ...]:
        """``tuple(map(self, symbols))``, in one pass by identity where it can (a model's
        beliefs and a percept's atoms are mostly objects printed before)."""
        return tuple(self._all(symbols, self))
