"""Grounding an agent with the encoding, once: clingo's messages at the user's locations, a
bound on the ground program's size, and the program literals of the sensed atoms and of the
running plan.

The bound (bounded.py) stops the grounding past the limit: a rule whose instances run away
(``p(1..100000000).``, a large cross product) ends in a located error instead of exhausting
memory. The rule is found by grounding the agent's statements again one program part at a time,
in the order of their dependencies, until the limit is passed.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

import clingo
from clingo import ast

from ..bounded import GroundLimitExceeded, RuleCounter, ground_bounded
from ..compiler import CompiledAgent, Selection
from ..errors import BdiError, Diagnostic, Location, error, parse_clingo_message, warning
from ..language import AgentProgram
from ..language.strata import strongly_connected
from ..language.syntax import RUNNING, Signature, body_atoms, location_of

Symbol = clingo.Symbol


def runaway(program: AgentProgram, limit: int) -> BdiError:
    """The located error for a program whose grounding passed ``limit``: its statements are
    ground one part at a time, those a statement depends on first, and the first part that
    passes the limit is the rule that ran away."""
    heads: list[tuple[ast.AST, tuple[Signature, ...]]] = [
        (d.node, d.signatures) for d in program.sensed]
    heads += [(r.node, r.heads) for r in program.beliefs]
    edges: dict[Signature, list[Signature]] = {}
    for node, sigs in heads:
        for sig in sigs:
            edges.setdefault(sig, []).extend(u.signature for u in body_atoms(node.body))
    rank = {sig: i for i, component in enumerate(strongly_connected(edges)) for sig in component}
    ordered = sorted(heads, key=lambda h: min(rank.get(s, 0) for s in h[1]))
    rest = [c.node for c in program.constraints] + [d.node for d in program.desires]
    rest += [r.node for r in program.intentions]
    control = clingo.Control(logger=lambda code, message: None)
    counter = RuleCounter(limit)
    control.register_observer(counter)
    statements = [node for node, _ in ordered] + rest
    with ast.ProgramBuilder(control) as builder:
        for directive in program.directives:
            builder.add(directive)
        for i, node in enumerate(statements):
            builder.add(ast.Program(node.location, f"_part{i}", []))
            builder.add(node)
    culprit = None
    try:
        control.ground([("base", [])])
        for i, culprit in enumerate(statements):  # noqa: B007 (the culprit is the last one)
            control.ground([(f"_part{i}", [])])
    except GroundLimitExceeded:
        node = culprit if culprit is not None else statements[0]
        text = " ".join(str(node).split())
        text = text if len(text) <= 120 else text[:117] + "..."
        return BdiError.single(
            "ground-limit", f"grounding this rule ran away: it gives more than {limit:,} ground "
                            f"rules (the limit; --ground-limit raises it): `{text}`",
            location_of(node))
    except RuntimeError:
        pass
    return BdiError.single(
        "ground-limit", f"grounding the agent gives more than {limit:,} ground rules (the "
                        "limit; --ground-limit raises it)", Location(program.files[0], 1, 1))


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
    ``extra_files`` are loaded after the encoding; grounding stops past the agent's
    ``ground_limit`` of ground rules.
    Bad input raises BdiError at the user's location (``messages`` collects clingo's messages,
    for a caller that wants them all)."""
    messages = messages or GroundingMessages()
    control = clingo.Control(list(arguments), logger=messages, message_limit=1000)
    agent.load(control, extra, extra_files)
    if facts:
        control.add("base", [], facts)
    limit = agent.ground_limit
    try:
        ground_bounded(control, limit)
    except GroundLimitExceeded:
        assert limit is not None
        raise runaway(agent.program, limit) from None
    except RuntimeError:
        raise BdiError(messages.errors or [error("ground", "grounding failed")]) from None
    if messages.errors:
        raise BdiError(messages.errors)
    return control, messages.warnings


def solving_arguments(agent: CompiledAgent) -> list[str]:
    """clingo's options for a Control that deliberates (the engine's and its floors'): under
    the aggregate selection the program has exactly one stable model, which clasp reaches by
    propagation alone, so the decision heuristic is clasp's ``None`` (the first free atom)
    instead of the default VSIDS, whose upkeep every solve pays for decisions never made: the
    1,000-rule synthetic agent's cycle 0.97x, team agents' 0.97-1.00x (README, the levers of
    issue 22). The optimising selection searches, and keeps clingo's default."""
    return ["--heuristic=None"] if agent.selection == Selection.AGGREGATE else []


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
