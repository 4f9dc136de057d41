"""The percept and the running plan as the assumptions of every solve.

The sensed atoms and the running plan are externals of the ground program. Assigning an
external changes the program, and the first assignment after a solve pays clasp's step
transition (9 ms of a 38-ms cycle for the 1,000-rule synthetic agent; team agents' cycles are
5 to 20% shorter without it: README, the levers of issue 22). clasp itself takes the values of
assigned externals as assumptions of its search, so the engine leaves these externals free and
hands every one of them to each solve as an assumption, positive when the atom is true,
negative when it is false: the same stable models, with no program update between cycles.

The assumptions are one C array of program literals, one entry per external, patched where the
percept or the running plan changed (a cycle touches only what changed, as assigning did) and
passed to clingo's C API as it is: clingo's Python ``solve(assumptions=...)`` would copy a
list of some 250 literals element by element every cycle. Where the pinned clingo package's
internals are not there, the array is handed to ``Control.solve`` as a list (the same models).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterable
from typing import Any

import clingo

# clingo's cffi internals (the pinned 5.8), untyped: a solve given our own array of literals
_ffi: Any = None
try:
    _internal: Any = importlib.import_module("clingo._internal")
    _control: Any = importlib.import_module("clingo.control")
    _solving: Any = importlib.import_module("clingo.solving")
    _ffi, _lib, _c_call = _internal._ffi, _internal._lib, _internal._c_call
    _CBData, _SolveEventHandler = _control._CBData, _control._SolveEventHandler
    _SolveHandle = _solving.SolveHandle
    _DIRECT = True
except (ImportError, AttributeError):  # pragma: no cover - another clingo: the public API
    _DIRECT = False

#: the true sensed atoms' literals and the running plan's literal (None: no plan runs)
Literals = tuple[frozenset[int], int | None]


class PerceptAssumptions:
    """Every sensed and running-plan external of a Control, free, assumed at each solve."""

    def __init__(self, control: clingo.Control, literals: Iterable[int]) -> None:
        self._control = control
        ordered = sorted(set(literals))
        for literal in ordered:  # free: their values come with each solve
            control.assign_external(literal, None)
        #: where each literal's entry is in the array
        self._slot = {literal: i for i, literal in enumerate(ordered)}
        self._count = len(ordered)
        initial = [-literal for literal in ordered]  # nothing true, no plan running
        self._direct = _DIRECT
        self._array: Any = (_ffi.new("clingo_literal_t[]", initial or [0]) if self._direct
                            else initial)
        self._held: Literals = (frozenset(), None)

    def assumed(self) -> list[int]:
        """The assumptions as a list of literals (what a solve is given)."""
        return [self._array[i] for i in range(self._count)]

    def hold(self, wanted: Literals) -> None:
        """Make the assumptions say ``wanted``: only the entries that change are written."""
        (was_true, was_running), (true, running) = self._held, wanted
        array, slot = self._array, self._slot
        for literal in was_true - true:
            array[slot[literal]] = -literal
        for literal in true - was_true:
            array[slot[literal]] = literal
        if running != was_running:
            if was_running is not None:
                array[slot[was_running]] = -was_running
            if running is not None:
                array[slot[running]] = running
        self._held = wanted

    def solve(self, on_model: Callable[[clingo.Model], None]) -> clingo.SolveResult:
        """One solve of the Control under the assumptions."""
        if not self._direct:  # another clingo
            return self._control.solve(assumptions=self.assumed(), on_model=on_model)
        return _solve_direct(self._control, self._array, self._count, on_model)


def _solve_direct(control: clingo.Control, array: Any, count: int,
                  on_model: Callable[[clingo.Model], None]) -> clingo.SolveResult:
    """``Control.solve(assumptions, on_model)`` of clingo 5.8, given its C array directly."""
    ctl: Any = control
    ctl._error.clear()
    handler = _SolveEventHandler(on_model, None, None, None)
    data = _CBData(handler, ctl._error)
    ctl._handler = _ffi.new_handle(data)
    handle = _SolveHandle(
        _c_call("clingo_solve_handle_t*", _lib.clingo_control_solve, ctl._rep, 0, array, count,
                _lib.pyclingo_solve_event_callback, ctl._handler, handler=data),
        data)
    with handle:
        result: clingo.SolveResult = handle.get()
    return result
