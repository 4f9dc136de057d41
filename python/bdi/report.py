"""The JSON shape of one deliberation cycle (the `bdi decide` contract, specs/language.md)."""

from __future__ import annotations

from typing import Any

from .engine import Cycle, Deliberation, symbol_text
from .language import AgentProgram


def rule_ref(program: AgentProgram, index: int) -> str:
    """``path:line`` of an intention or reactive rule, the path as given on the command line."""
    return program.rule(index).location.rule_ref


def deliberation_json(program: AgentProgram, d: Deliberation) -> dict[str, Any]:
    reaction = d.reaction
    selected = d.selected
    return {
        "reaction": None if reaction is None else {
            "plan": symbol_text(reaction.plan), "rule": rule_ref(program, reaction.rule)},
        "justified": [{"desire": symbol_text(j.desire), "importance": j.importance}
                      for j in d.justified],
        "applicable": [{"plan": symbol_text(a.plan), "importance": a.importance,
                        "rule": rule_ref(program, a.rule)} for a in d.applicable],
        "selected": None if selected is None else {
            "plan": symbol_text(selected.plan), "importance": selected.importance,
            "rule": rule_ref(program, selected.rule), "kind": selected.kind},
    }


def cycle_json(program: AgentProgram, cycle: Cycle) -> dict[str, Any]:
    return {
        "cycle": cycle.number,
        **deliberation_json(program, cycle.deliberation),
        "running": None if cycle.running is None else symbol_text(cycle.running),
        "sent": cycle.sent,
    }
