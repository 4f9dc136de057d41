"""Dictionaries keyed by clingo symbols, fast on the per-cycle path.

Hashing a ``clingo.Symbol`` or comparing two is a call into libclingo (about half a
microsecond). The sensorial sub-layer builds each percept atom once and reuses the object, so
most look-ups can be made by the object's identity instead: :class:`SymbolMap` first tries the
object itself (an identity hit costs a tenth of a hash), then the symbol's value. It keeps a
reference to every object it remembers by identity, so an identity is never reused while it is
remembered, and it stops remembering new objects past ``capacity`` (memory stays bounded when
the caller builds new objects every time).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from typing import Generic, TypeVar

import clingo

V = TypeVar("V")


class SymbolMap(Generic[V]):
    """A fixed map from symbols to values, with a fast path for symbol objects seen before.

    An object found by value is remembered by its ``id`` with its value (and kept alive, so
    that no other object can take that ``id`` while it is remembered): ``get_all`` then looks
    a whole percept up by identity in one pass of C-level calls."""

    def __init__(self, items: Iterable[tuple[clingo.Symbol, V]], capacity: int = 1 << 16,
                 ) -> None:
        self._by_value: dict[clingo.Symbol, V] = dict(items)
        #: the value of every remembered object, by its id; and the objects, kept alive
        self._by_id: dict[int, V] = {}
        self._kept: list[clingo.Symbol] = []
        self.capacity = capacity

    def __len__(self) -> int:
        return len(self._by_value)

    def __iter__(self) -> Iterator[clingo.Symbol]:
        return iter(self._by_value)

    def get(self, symbol: clingo.Symbol) -> V | None:
        value = self._by_id.get(id(symbol))  # a remembered id is this very object
        if value is not None:
            return value
        value = self._by_value.get(symbol)
        if value is not None and len(self._kept) < self.capacity:
            self._kept.append(symbol)
            self._by_id[id(symbol)] = value
        return value

    def get_all(self, symbols: Sequence[clingo.Symbol]) -> list[V | None]:
        """``[get(s) for s in symbols]``, by identity where it can (the caller's percept atoms
        are mostly the objects of earlier cycles)."""
        found = list(map(self._by_id.get, map(id, symbols)))
        if None in found:
            get = self.get
            found = [v if v is not None else get(s) for s, v in zip(symbols, found, strict=True)]
        return found

    def items(self) -> Iterable[tuple[clingo.Symbol, V]]:
        return self._by_value.items()


class SymbolText:
    """``str(symbol)``, remembered: traces and recordings print the same few hundred symbols
    every cycle, and printing one is a call into libclingo. An object printed before is
    remembered by its id (and kept alive, so that no other object takes that id)."""

    def __init__(self, capacity: int = 1 << 16) -> None:
        self._by_id: dict[int, str] = {}
        self._kept: list[clingo.Symbol] = []
        self._by_value: dict[clingo.Symbol, str] = {}
        self.capacity = capacity

    def __call__(self, symbol: clingo.Symbol) -> str:
        text = self._by_id.get(id(symbol))
        if text is not None:
            return text
        text = self._by_value.get(symbol)
        if text is None:
            text = str(symbol)
            if len(self._by_value) < self.capacity:
                self._by_value[symbol] = text
        if len(self._kept) < self.capacity:
            self._kept.append(symbol)
            self._by_id[id(symbol)] = text
        return text

    def all(self, symbols: Sequence[clingo.Symbol]) -> tuple[str, ...]:
        """``tuple(map(self, symbols))``, in one pass by identity where it can (a model's
        beliefs and a percept's atoms are mostly objects printed before)."""
        found = tuple(map(self._by_id.get, map(id, symbols)))
        if None in found:
            found = tuple(t if t is not None else self(s)
                          for s, t in zip(symbols, found, strict=True))
        return found  # type: ignore[return-value]
