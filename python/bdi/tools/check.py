"""The consistency checker: properties of a rule base proved over every admissible perception.

Static checks read the classified rules (python/bdi/language). Semantic checks ground the
agent with the engine's own encoding plus ``asp/check/properties.lp``, leave every sensed
external and the running plan free, and let clingo decide (specs/checks.md):

* brave reasoning (the union of all stable models) says which properties hold in *some*
  situation; a property missing from it holds in none, which proves the finding for every
  admissible percept and running plan;
* a witness for a finding that holds somewhere is one stable model, with the fewest sensed
  atoms (clingo's optimisation), shown as the percept and running plan that exhibit it.
"""

from __future__ import annotations

import difflib
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import clingo
from clingo import ast

from .. import paths
from ..compiler import DEFAULT_GROUND_LIMIT, CompiledAgent, rewrite
from ..engine.ground import GroundingMessages, ground, running_literals, sensed_literals
from ..errors import BdiError, Diagnostic, Location, Severity, error, warning
from ..language import AgentProgram, IntentionRule, read_agent
from ..language.syntax import RESERVED, Signature, body_atoms, location_of, term_signatures
from .space import choice_over

PLAN_LIBRARY = paths.PLAN_LIBRARY

Symbol = clingo.Symbol


@dataclass(frozen=True)
class Witness:
    """The percept (and running plan) that shows a finding."""

    percept: tuple[Symbol, ...]
    running: Symbol | None


@dataclass(frozen=True)
class Finding:
    diagnostic: Diagnostic
    witness: Witness | None = None

    @property
    def severity(self) -> Severity:
        return self.diagnostic.severity


def _finding(severity: Severity, code: str, message: str, where: Location,
             witness: Witness | None = None) -> Finding:
    make = error if severity == Severity.ERROR else warning
    return Finding(make(code, message, where), witness)


# --------------------------------------------------------------------------- the plan library


def read_plan_library(path: Path) -> set[Signature]:
    """``plan(Name, Arity).`` facts: the schematic plans the executive layer implements."""
    text = path.read_text(encoding="utf-8") if path.is_file() else None
    if text is None:
        raise BdiError.single("read", f"cannot read the plan library {path}: no such file")
    control = clingo.Control(logger=lambda code, msg: None)
    try:
        control.add("base", [], text)
        control.ground([("base", [])])
    except RuntimeError:
        raise BdiError.single("syntax", f"the plan library {path} is not valid clingo") from None
    plans: set[Signature] = set()
    for atom in control.symbolic_atoms.by_signature("plan", 2):
        name, arity = atom.symbol.arguments
        plans.add((name.name, arity.number))
    return plans


# --------------------------------------------------------------------------- static checks


def _uses(program: AgentProgram) -> list[tuple[Signature, Location]]:
    """Every predicate read in a body, where it is read (rule order)."""
    nodes = [d.node for d in program.sensed] + [r.node for r in program.beliefs]
    nodes += [c.node for c in program.constraints] + [d.node for d in program.desires]
    nodes += [r.node for r in program.intentions]
    uses = []
    for node in nodes:
        for use in body_atoms(node.body):
            if use.signature[0] not in RESERVED:
                uses.append((use.signature, use.location))
    return uses


def undefined_predicates(program: AgentProgram) -> list[Finding]:
    defined: set[Signature] = {h for rule in program.beliefs for h in rule.heads}
    defined |= program.sensed_signatures
    for d in program.directives:
        if d.ast_type == ast.ASTType.Defined:
            defined.add((d.name, d.arity))
    sensed = program.sensed_signatures
    known = sorted({n for n, _ in defined})
    findings: list[Finding] = []
    reported: set[Signature] = set()
    for sig, where in _uses(program):
        if sig in defined or sig in reported:
            continue
        reported.add(sig)
        name, arity = sig
        text = f"{name}/{arity} is used but never defined, sensed or strict, so it never holds"
        close = difflib.get_close_matches(name, known, n=1, cutoff=0.75)
        if close:
            kinds = [f"{n}/{a}" + (" (sensed)" if (n, a) in sensed else "")
                     for n, a in sorted(defined) if n == close[0]]
            text += f" (did you mean {' or '.join(kinds)}?)"
        needing = [r for r in program.desires
                   if any(u.signature == sig and u.positive for u in body_atoms(r.node.body))]
        if needing:
            lines = ", ".join(str(r.location.line) for r in needing)
            if len(needing) == 1:
                text += f"; the desire rule at line {lines} needs it, so it is never justified"
            else:
                text += (f"; the desire rules at lines {lines} need it, so they are never "
                         "justified")
        findings.append(_finding(Severity.WARNING, "undefined-predicate", text, where))
    return findings


def _symbol_shape(sym: Symbol) -> Any:
    if sym.type == clingo.SymbolType.Function and sym.arguments:
        return ("fn", sym.name, [_symbol_shape(a) for a in sym.arguments])
    return ("sym", sym)


def _shape(term: ast.AST) -> Any:
    """A term as a tree for unification: ('var', name), ('sym', symbol) or ('fn', name, args)."""
    t = term.ast_type
    if t == ast.ASTType.Variable:
        return ("var", term.name)
    if t == ast.ASTType.SymbolicTerm:
        return _symbol_shape(term.symbol)
    if t == ast.ASTType.Function:
        return ("fn", term.name, [_shape(a) for a in term.arguments]) if term.arguments \
            else ("sym", clingo.Function(term.name))
    return ("var", "_arith")  # arithmetic: could be anything


def _unify(a: Any, b: Any) -> bool:
    """Whether two term shapes from different rules can denote the same term."""
    if a[0] == "var" or b[0] == "var":
        return True
    if a[0] == "sym" and b[0] == "sym":
        return bool(a[1] == b[1])
    if a[0] == "fn" and b[0] == "fn":
        return a[1] == b[1] and len(a[2]) == len(b[2]) and all(
            _unify(x, y) for x, y in zip(a[2], b[2], strict=True))
    return False


def desires_without_intention(program: AgentProgram) -> list[Finding]:
    goals = [_shape(r.goal) for r in program.intentions if r.goal is not None]
    findings: list[Finding] = []
    seen: set[str] = set()
    for d in program.desires:
        shape = _shape(d.desire)
        key = str(d.desire)
        if key in seen or any(_unify(shape, g) for g in goals):
            continue
        seen.add(key)
        findings.append(_finding(
            Severity.WARNING, "desire-without-intention",
            f"no intention rule achieves the desire {d.desire}: justifying it changes nothing",
            d.location))
    return findings


def unknown_plans(program: AgentProgram, library: set[Signature],
                  library_path: Path) -> list[Finding]:
    findings: list[Finding] = []
    for r in program.intentions:
        for sig in term_signatures(r.plan) or []:
            if sig not in library:
                known = ", ".join(f"{n}/{a}" for n, a in sorted(library))
                findings.append(_finding(
                    Severity.WARNING, "unknown-plan",
                    f"the plan {sig[0]}/{sig[1]} is not in the plan library {library_path} "
                    f"(it has {known})", location_of(r.plan)))
    return findings


# --------------------------------------------------------------------------- grounding


def _witness_part(program: AgentProgram) -> str:
    """Minimise the witness: as few sensed atoms as possible, and no running plan."""
    lines = []
    for name, arity in sorted(program.sensed_signatures):
        args = ",".join(f"X{i}" for i in range(arity))
        atom = f"{name}({args})" if arity else name
        lines.append(f"#minimize {{ 1@1,{atom} : {atom} }}.")
    lines.append("#minimize { 1@1,running(P) : running(P) }.")
    return "\n".join(lines)


def _ground(agent: CompiledAgent) -> tuple[clingo.Control | None, list[Diagnostic],
                                          list[Location]]:
    """Ground for checking; on unsafe rules, the errors and where those rules start."""
    messages = GroundingMessages()
    try:
        control, _ = ground(agent, extra_files=[paths.CHECK_PROPERTIES], messages=messages)
    except BdiError as exc:
        return None, messages.errors or exc.diagnostics, messages.rule_locations
    control.add("witness", [], _witness_part(agent.program))
    return control, [], []


class _Space:
    """The grounded agent with every sensed atom and the running plan free."""

    def __init__(self, program: AgentProgram, control: clingo.Control) -> None:
        self.program = program
        self.control = control
        self.sensed = list(sensed_literals(control, program.sensed_signatures).items())
        self.plans = list(running_literals(control).items())
        for _, literal in self.sensed + self.plans:
            self.control.assign_external(literal, None)
        self.witnesses_ready = False

    def brave(self) -> set[Symbol] | None:
        """Every _holds/1 fact true in some model; None if no percept is admissible."""
        config: Any = self.control.configuration
        config.solve.enum_mode = "brave"
        config.solve.models = "0"
        last: list[Symbol] | None = None

        def on_model(model: clingo.Model) -> None:
            nonlocal last
            last = list(model.symbols(shown=True))

        self.control.solve(on_model=on_model)
        return None if last is None else {s.arguments[0] for s in last}

    def witness(self, fact: Symbol) -> tuple[Witness, list[Symbol]] | None:
        """A model with the fewest sensed atoms where _holds(fact) is true, and its atoms."""
        if not self.witnesses_ready:
            self.control.ground([("witness", [])])
            self.witnesses_ready = True
        config: Any = self.control.configuration
        config.solve.enum_mode = "auto"
        config.solve.models = "0"
        config.solve.opt_mode = "opt"
        found: list[tuple[Witness, list[Symbol]]] = []

        def on_model(model: clingo.Model) -> None:
            percept = tuple(sorted((s for s, lit in self.sensed if model.is_true(lit)), key=str))
            running = [p for p, lit in self.plans if model.is_true(lit)]
            found.append((Witness(percept, running[0] if running else None),
                          list(model.symbols(atoms=True))))

        holds = clingo.Function("_holds", [fact])
        self.control.solve(assumptions=[(holds, True)], on_model=on_model)
        return found[-1] if found else None


def _intention_kind(rule: IntentionRule) -> str:
    return "reactive rule" if rule.reactive else "intention rule"


def semantic_checks(program: AgentProgram, space: _Space,
                    left_out: Sequence[Location] = ()) -> list[Finding]:
    """The findings proved by solving; rules starting at ``left_out`` were not grounded."""
    brave = space.brave()
    where_agent = Location(program.files[0], 1, 1)
    if brave is None:
        return [_finding(Severity.ERROR, "no-stable-model",
                         "no percept is admissible: the constraints, with the belief base, "
                         "exclude every percept", where_agent)]
    F = clingo.Function
    num = clingo.Number
    findings: list[Finding] = []
    for d in program.desires:
        if d.location in left_out:
            continue
        if F("justifiable", [num(d.index)]) not in brave:
            findings.append(_finding(
                Severity.WARNING, "unjustifiable-desire",
                f"the justification of this desire rule for {d.desire} holds under no "
                "admissible percept", d.location))
    for r in program.intentions:
        if r.location in left_out:
            continue
        code = "dead-reaction" if r.reactive else "dead-intention"
        if F("applicable", [num(r.index)]) not in brave:
            findings.append(_finding(
                Severity.WARNING, code,
                f"this {_intention_kind(r)} applies under no admissible percept and running "
                "plan" + ("" if r.reactive else " (its guard, or its desire, never holds)"),
                r.location))
        elif F("unshadowed", [num(r.index)]) not in brave:
            shown = space.witness(F("applicable", [num(r.index)]))
            witness, atoms = shown if shown else (None, [])
            earlier = _earlier_in(program, r, atoms)
            findings.append(_finding(
                Severity.WARNING, "shadowed-intention",
                f"this {_intention_kind(r)} can never be selected: whenever it applies, an "
                + ("earlier reactive rule applies too" if r.reactive else
                   "earlier intention rule with at least its importance applies too")
                + (f" (in the witness, the rule at {earlier})" if earlier else ""),
                r.location, witness))
    unserved = sorted((s.arguments[0] for s in brave if s.name == "unserved"), key=str)
    goals = [r.goal for r in program.intentions if r.goal is not None]
    seen: set[Signature] = set()
    for desire in unserved:
        sig = (desire.name, len(desire.arguments))
        if sig in seen or not any(_unify(_symbol_shape(desire), _shape(g)) for g in goals):
            continue  # a desire no intention rule is for is desire-without-intention
        seen.add(sig)
        first = next((d for d in program.desires if sig in (term_signatures(d.desire) or [])),
                     None)
        shown = space.witness(F("unserved", [desire]))
        findings.append(_finding(
            Severity.WARNING, "unreachable-desire-intention",
            f"the desire {desire} can be justified where none of its intention rules applies",
            first.location if first else where_agent, shown[0] if shown else None))
    if F("idle") in brave:
        shown = space.witness(F("idle"))
        first_rule = program.intentions[0].location if program.intentions else \
            program.desires[0].location if program.desires else where_agent
        findings.append(_finding(
            Severity.WARNING, "idle-percept",
            "there are admissible percepts under which nothing is selected (the running plan "
            "then stays as it is): no intention or reactive rule, from this first one on, "
            "applies", first_rule, shown[0] if shown else None))
    return findings


def _earlier_in(program: AgentProgram, rule: IntentionRule, atoms: Sequence[Symbol]) -> str:
    """The first earlier rule that applies in a witness's atoms, as a location."""
    for sym in atoms:
        if sym.name in ("_applicable", "_reaction_rule") and sym.arguments:
            index = sym.arguments[0].number
            if index < rule.index and program.rule(index).reactive == rule.reactive:
                return str(program.rule(index).location)
    return ""


def no_stable_model(program: AgentProgram, cap: int = 200_000) -> list[Finding]:
    """For a belief base that is not stratified: a percept with no stable model (witness).

    Percepts are those the admissible-perception constraints over sensed and strict atoms
    allow; each is tried as assumptions on one grounded belief base, without constraints."""
    perceptual = [c for c in program.constraints if all(
        u.signature in program.sensed_signatures or _strict_only(program, u.signature)
        for u in body_atoms(c.node.body))]
    choices = clingo.Control(logger=lambda code, msg: None)  # the percepts
    beliefs = clingo.Control(logger=lambda code, msg: None)  # the belief base, no constraints
    with ast.ProgramBuilder(choices) as to_choices, ast.ProgramBuilder(beliefs) as to_beliefs:
        for stmt in program.directives:
            to_choices.add(stmt)
            to_beliefs.add(stmt)
        for decl in program.sensed:
            to_choices.add(choice_over(decl.node))
            to_beliefs.add(decl.node)
        for rule in program.beliefs:
            to_beliefs.add(rule.node)
            if rule.strict:
                to_choices.add(rule.node)
        for c in perceptual:
            to_choices.add(c.node)
    names = " ".join(f"#show {n}/{a}." for n, a in sorted(program.sensed_signatures))
    choices.add("base", [], "#show.\n" + names)
    choices.ground([("base", [])])
    beliefs.ground([("base", [])])
    literals = {a.symbol: a.literal for a in beliefs.symbolic_atoms if a.is_external}
    for literal in literals.values():  # free, so that assumptions can set them either way
        beliefs.assign_external(literal, None)
    config: Any = choices.configuration
    config.solve.models = str(cap)
    witness: list[Symbol] | None = None
    with choices.solve(yield_=True) as handle:
        for model in handle:
            percept = list(model.symbols(shown=True))
            true = {literals[s] for s in percept if s in literals}
            assumptions = [lit if lit in true else -lit for lit in literals.values()]
            if not beliefs.solve(assumptions=assumptions).satisfiable:
                witness = sorted(percept, key=str)
                break
    if witness is None:
        return []
    return [_finding(Severity.ERROR, "no-stable-model",
                     "under this admissible percept the belief base has no stable model, so "
                     "the agent has no actual beliefs", Location(program.files[0], 1, 1),
                     Witness(tuple(witness), None))]


def _strict_only(program: AgentProgram, sig: Signature) -> bool:
    return any(rule.strict and sig in rule.heads for rule in program.beliefs) and not any(
        not rule.strict and sig in rule.heads for rule in program.beliefs)


# --------------------------------------------------------------------------- the whole check


#: Errors after which the semantic checks do not run: clingo would wrap the program's integers,
#: misread them in aggregates, or ground the running plan's domain without end.
MEANINGLESS_TO_CLINGO = {"integer-range", "running-domain", "const"}


def check_agent(files: Sequence[str], plans: Path = PLAN_LIBRARY,
                allow_scripts: bool = False,
                ground_limit: int | None = DEFAULT_GROUND_LIMIT) -> list[Finding]:
    """Every finding about an agent: errors first, then warnings, each in file order.
    Raises BdiError when the files cannot be read or parsed."""
    program = read_agent(files, allow_scripts=allow_scripts)
    library = read_plan_library(plans)
    findings = [Finding(d) for d in program.diagnostics]
    findings += undefined_predicates(program)
    findings += desires_without_intention(program)
    findings += unknown_plans(program, library, plans)
    unstratified = any(d.code == "unstratified" for d in program.diagnostics)
    if any(d.code in MEANINGLESS_TO_CLINGO for d in program.diagnostics):
        return sort_findings(findings)  # grounding it would wrap, misread or never end
    statements = rewrite(program)
    control = None
    left_out: list[Location] = []
    for _ in range(10):  # each round leaves out the rules clingo found unsafe
        agent = CompiledAgent(program, statements, ground_limit=ground_limit)
        control, errors, rules = _ground(agent)
        note = "; the semantic checks ran without this rule"
        findings += [Finding(replace(e, message=e.message + note)) for e in errors]
        if control is not None or not rules:
            break
        left_out += rules
        statements = [s for s in statements if location_of(s) not in rules]
    if control is not None:
        findings += semantic_checks(program, _Space(program, control), left_out)
    if unstratified:
        findings += no_stable_model(program)
    return sort_findings(findings)


def sort_findings(findings: list[Finding]) -> list[Finding]:
    order = {path: i for i, path in enumerate(dict.fromkeys(
        f.diagnostic.location.path for f in findings if f.diagnostic.location))}

    def key(f: Finding) -> tuple[int, int, int, int, str]:
        loc = f.diagnostic.location
        where = (order.get(loc.path, 0), loc.line, loc.column) if loc else (0, 0, 0)
        return (0 if f.severity == Severity.ERROR else 1, *where, f.diagnostic.code)
    return sorted(findings, key=key)


# --------------------------------------------------------------------------- reports


def text_report(findings: Sequence[Finding]) -> str:
    lines = []
    for f in findings:
        lines.append(f.diagnostic.render(with_code=True))
        if f.witness is not None:
            lines.extend(f"    {atom}." for atom in f.witness.percept)
            if not f.witness.percept:
                lines.append("    % the empty percept")
            if f.witness.running is not None:
                lines.append(f"    running({f.witness.running}).")
    errors = sum(1 for f in findings if f.severity == Severity.ERROR)
    warnings = len(findings) - errors
    lines.append(f"{errors} error{'s' * (errors != 1)}, {warnings} warning{'s' * (warnings != 1)}")
    return "\n".join(lines)


def json_report(findings: Sequence[Finding]) -> dict[str, Any]:
    errors = sum(1 for f in findings if f.severity == Severity.ERROR)
    return {
        "findings": [{
            "severity": f.severity.value,
            "code": f.diagnostic.code,
            "location": str(f.diagnostic.location) if f.diagnostic.location else None,
            "message": f.diagnostic.message,
            "witness": None if f.witness is None else {
                "percept": [str(a) for a in f.witness.percept],
                "running": None if f.witness.running is None else str(f.witness.running)},
        } for f in findings],
        "errors": errors,
        "warnings": len(findings) - errors,
    }
