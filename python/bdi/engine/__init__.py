"""The deliberative layer's engine (specs/semantics.md): an agent grounded once with the
encoding, solved every cycle.

* ``results``: what a cycle computes (justified desires, applicable intentions, the selection);
* ``percept_errors``: percepts an agent cannot take;
* ``budget``: the time budget of a solve and its watchdog;
* ``ground``: grounding with the encoding, and the literals of sensed atoms and running plans;
* ``solve``: one solve, and reading its model;
* ``deliberator``: the Deliberator (multi-shot) and ``deliberate_fresh`` (a Control per cycle).
"""

from .budget import Overrun, SolveWatchdog
from .deliberator import Deliberator, deliberate_fresh
from .percept_errors import (
    Inadmissible,
    NoStableModel,
    PerceptError,
    UnknownAtoms,
    UnknownRunningPlan,
)
from .results import (
    Applicable,
    Cycle,
    Deliberation,
    EngineStats,
    Justified,
    Reaction,
    Selected,
    Violation,
)

__all__ = [
    "Applicable", "Cycle", "Deliberation", "Deliberator", "EngineStats", "Inadmissible",
    "Justified", "NoStableModel", "Overrun", "PerceptError", "Reaction", "Selected",
    "SolveWatchdog", "UnknownAtoms", "UnknownRunningPlan", "Violation", "deliberate_fresh",
]
