"""Progress of long work (a match, a comparison, a tournament, the benchmarks, the soak), on
standard error, with tqdm: shown only when standard error is a terminal and not ``--quiet``,
so that pipes, logs and CI get the results alone."""

from __future__ import annotations

import sys
from collections.abc import Iterable, Iterator
from typing import Any, TypeVar

from tqdm import tqdm

T = TypeVar("T")


def shown(quiet: bool = False) -> bool:
    """Whether progress is shown: a terminal on standard error, and not quiet."""
    return not quiet and sys.stderr.isatty()


def bar(total: float | None, what: str, unit: str = "it", quiet: bool = False) -> tqdm[Any]:
    """A progress bar of ``total`` steps (None: unknown), updated with ``.update(n)``."""
    return tqdm(total=total, desc=what, unit=unit, file=sys.stderr, leave=False,
                disable=not shown(quiet), dynamic_ncols=True, mininterval=0.5)


def over(items: Iterable[T], what: str, total: int | None = None, unit: str = "it",
         quiet: bool = False) -> Iterator[T]:
    """``items``, with a progress bar while they are gone through."""
    yield from tqdm(items, desc=what, total=total, unit=unit, file=sys.stderr, leave=False,
                    disable=not shown(quiet), dynamic_ncols=True, mininterval=0.5)
