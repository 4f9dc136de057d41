"""Grounding an agent with the encoding, once: clingo's messages at the user's locations, and
the program literals of the sensed atoms and of the running plan."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

import clingo
from clingo import ast

from ..compiler import CompiledAgent
from ..errors import BdiError, Diagnostic, Location, error, parse_clingo_message, warning
from ..language.syntax import RUNNING, Signature

Symbol = clingo.Symbol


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


def ground(agent: CompiledAgent, *, extra: Iterable[ast.AST] = (), facts: str = "",
           extra_files: Iterable[Path] = (), arguments: Iterable[str] = (),
           messages: GroundingMessages | None = None,
           ) -> tuple[clingo.Control, list[Diagnostic]]:
    """A Control holding the agent and the encoding, grounded, and clingo's warnings.

    ``extra`` statements and ``facts`` (program text) are added to the agent's rules,
    ``extra_files`` are loaded after the encoding. Bad input raises BdiError at the user's
    location (``messages`` collects clingo's messages, for a caller that wants them all)."""
    messages = messages or GroundingMessages()
    control = clingo.Control(list(arguments), logger=messages, message_limit=1000)
    agent.load(control, extra, extra_files)
    if facts:
        control.add("base", [], facts)
    try:
        control.ground([("base", [])])
    except RuntimeError:
        raise BdiError(messages.errors or [error("ground", "grounding failed")]) from None
    if messages.errors:
        raise BdiError(messages.errors)
    return control, messages.warnings


def sensed_literals(control: clingo.Control, signatures: Iterable[Signature],
                    ) -> dict[Symbol, int]:
    """Every sensed atom (the domains of the #external declarations) and its literal."""
    atoms = control.symbolic_atoms
    found: dict[Symbol, int] = {}
    for name, arity in sorted(signatures):
        for atom in atoms.by_signature(name, arity):
            if atom.is_external:
                found[atom.symbol] = atom.literal
    return found


def running_literals(control: clingo.Control) -> dict[Symbol, int]:
    """Every plan instance the rules can propose, and the literal of ``running(plan)``."""
    return {atom.symbol.arguments[0]: atom.literal
            for atom in control.symbolic_atoms.by_signature(RUNNING, 1) if atom.is_external}
