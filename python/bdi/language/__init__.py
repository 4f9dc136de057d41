"""The rule language (specs/language.md): reading an agent's ``.lp`` files and sorting their
statements by the roles of the paper.

* ``sources``: reading files and following ``#include`` (bad input at its location);
* ``syntax``: the reserved vocabulary and helpers over clingo's AST;
* ``rules``: the rule records (sensed declarations, beliefs, constraints, desire, intention
  and reactive rules) and the classified program;
* ``reader``: parsing with clingo's parser and classifying;
* ``strata``: the belief dependency graph (stratification, recursion).
"""

from .reader import ParsedFiles, parse_files, read_agent
from .rules import (
    AgentProgram,
    BeliefRule,
    Constraint,
    DesireRule,
    IntentionRule,
    SensedDeclaration,
)
from .syntax import INTERNAL_PREFIX, RESERVED, RUNNING, Signature

__all__ = [
    "INTERNAL_PREFIX", "RESERVED", "RUNNING", "AgentProgram", "BeliefRule", "Constraint",
    "DesireRule", "IntentionRule", "ParsedFiles", "SensedDeclaration", "Signature",
    "parse_files", "read_agent",
]
