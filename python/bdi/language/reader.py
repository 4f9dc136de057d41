"""Reading an agent: its ``.lp`` files parsed with clingo's parser and sorted by role.

An agent (specs/language.md) is plain clingo syntax. Each statement plays one role of the paper:

* ``#external a(X) : dom(X).``      sensed information (phi), with its finite domain
* ``a(b).``                         strict information (pi)
* ``h :- body.``                    inference rule (delta)
* ``:- body.``                      admissible-perception constraint
* ``desire(D, Imp) :- Just.``       desire rule (D, Just, Imp)            -- Def. 3
* ``intention(K, Plan) :- Guard.``  intention rule K <- b [cp] | {Plan}   -- Def. 5
* ``reaction(Plan) :- Guard.``      reactive intention rule (empty K)

This module only reads and classifies; it never raises for a rule-base problem but records a
:class:`~bdi.errors.Diagnostic`, so that ``bdi check`` can report every finding at once while
the compiler refuses a rule base with any error.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import clingo
import clingo.script
from clingo import ast

from ..errors import BdiError, Diagnostic, Location, Severity, error, parse_clingo_message, warning
from .integers import Evaluator
from .rules import (
    AgentProgram,
    BeliefRule,
    Constraint,
    DesireRule,
    IntentionRule,
    SensedDeclaration,
)
from .sources import check_sources, code_only
from .strata import stratification, strongly_connected
from .syntax import (
    DESIRE,
    INTENTION,
    INTERNAL_PREFIX,
    REACTION,
    RESERVED,
    RUNNING,
    AtomUse,
    Signature,
    body_atoms,
    is_classical_negation,
    location_of,
    term_signatures,
    variables_in,
)

# --------------------------------------------------------------------------- parsing


@dataclass
class ParsedFiles:
    """The statements of some files (and their includes) in rule order, and what clingo's
    parser said about them."""

    statements: list[ast.AST] = field(default_factory=list)
    diagnostics: list[Diagnostic] = field(default_factory=list)
    #: every file read (the given ones and their includes), in the order they are read
    sources: list[str] = field(default_factory=list)

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.severity == Severity.ERROR]


def parse_files(files: Sequence[str], allow_empty: bool = False) -> ParsedFiles:
    """Parse files (and their includes) with clingo's parser; its messages become diagnostics.
    An empty file is refused unless allowed (an empty percept is a percept)."""
    result = ParsedFiles(sources=check_sources(files, allow_empty))

    def on_message(code: clingo.MessageCode, message: str) -> None:
        msg = parse_clingo_message(message)
        if code == clingo.MessageCode.FileIncluded:
            # a file reached twice without a cycle (a diamond of includes); clingo reads it once
            return
        if msg.severity == "error":
            text = msg.text + (f": {msg.detail}" if msg.detail else "")
            if msg.location is not None and "unexpected" in msg.text:
                text += missing_period(msg.location)
            result.diagnostics.append(error("syntax", text, msg.location))
        else:
            result.diagnostics.append(warning("syntax", msg.text, msg.location))

    # clingo reads the files of one call last to first, so each file gets its own call, in the
    # order given; a file already read (through an earlier file's #include) is read once.
    read: set[str] = set()
    for path in files:
        statements: list[ast.AST] = []
        try:
            ast.parse_files([path], statements.append, logger=on_message, message_limit=100)
        except RuntimeError:
            if not result.errors:
                result.diagnostics.append(error("syntax", "syntax error"))
            return result
        now: set[str] = set()
        for stmt in statements:
            key = os.path.realpath(stmt.location.begin.filename)
            if key not in read:
                result.statements.append(stmt)
                now.add(key)
        read |= now
    return result


def missing_period(where: Location) -> str:
    """A hint for clingo's "unexpected" at the start of a statement: the statement before it
    may lack its final period (clingo can only see that once the next one starts)."""
    try:
        text = Path(where.path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return ""
    lines = text.split("\n")
    if where.line > len(lines):
        return ""
    offset = sum(len(line) + 1 for line in lines[: where.line - 1]) + where.column - 1
    try:
        before = code_only(where.path, text[:offset]).rstrip()
    except BdiError:  # the error is inside a string or a comment
        return ""
    if not before or before.endswith("."):
        return ""
    line = before.count("\n") + 1
    return f" (the statement that ends at line {line} may lack its final period)"


# --------------------------------------------------------------------------- classification


_UNSUPPORTED = {
    ast.ASTType.ShowSignature: "#show is not part of an agent: the engine decides what is shown",
    ast.ASTType.ShowTerm: "#show is not part of an agent: the engine decides what is shown",
    ast.ASTType.Minimize: "optimisation statements are not part of an agent: selection is "
    "by importance and rule order",
    ast.ASTType.Heuristic: "#heuristic is not part of the rule language",
    ast.ASTType.Edge: "#edge is not part of the rule language",
    ast.ASTType.ProjectAtom: "#project is not part of the rule language",
    ast.ASTType.ProjectSignature: "#project is not part of the rule language",
    ast.ASTType.TheoryDefinition: "theory definitions are not part of the rule language",
}


class _Classifier:
    def __init__(self, files: Sequence[str], allow_scripts: bool,
                 statements: Sequence[ast.AST]) -> None:
        self.program = AgentProgram(tuple(files))
        self.allow_scripts = allow_scripts
        self.uses: list[tuple[str, AtomUse]] = []  # (role, use) for the name-clash check
        self.kept_definitions: set[Location] = set()
        self.constants = self.definitions(statements)
        self.integers = Evaluator(self.constants)

    def definitions(self, statements: Sequence[ast.AST]) -> dict[str, ast.AST]:
        """The ``#const`` definitions, known before any rule is read (a rule may use one defined
        after it, as clingo allows); one defined twice, or in a cycle, is an error."""
        constants: dict[str, ast.AST] = {}
        where: dict[str, Location] = {}
        for stmt in statements:
            if stmt.ast_type != ast.ASTType.Definition:
                continue
            if stmt.name in constants:
                self.err("const", f"#const {stmt.name} is defined twice (first at "
                                  f"{where[stmt.name]}); clingo refuses a redefinition",
                         location_of(stmt))
                continue
            constants[stmt.name] = stmt.value
            where[stmt.name] = location_of(stmt)
        edges = {(name, 0): [(n, 0) for n in _names_in(value) if n in constants]
                 for name, value in constants.items()}
        for component in strongly_connected(edges):
            names = sorted(n for n, _ in component)
            if len(names) > 1 or (names[0], 0) in edges[(names[0], 0)]:
                first = min(names, key=lambda n: where[n])
                self.err("const", "#const definitions in a cycle: " + ", ".join(names) +
                         " (each needs the value of another)", where[first])
                for name in names:
                    constants.pop(name)
                    where.pop(name)
        self.kept_definitions = set(where.values())
        return constants

    # -- diagnostics
    def err(self, code: str, message: str, where: Location) -> None:
        self.program.diagnostics.append(error(code, message, where))

    def misuse(self, message: str, where: Location) -> None:
        self.err("reserved-misuse", message, where)

    # -- statements
    def statement(self, stmt: ast.AST) -> None:
        t = stmt.ast_type
        where = location_of(stmt)
        if t != ast.ASTType.Definition:
            self.integers.check(stmt)
        if t == ast.ASTType.Comment:
            return
        if t == ast.ASTType.Program:
            if stmt.name != "base" or stmt.parameters:
                self.err("syntax", f"#program {stmt.name}: an agent is a single base program",
                         where)
            return
        if t == ast.ASTType.Script:
            if not self.allow_scripts:
                self.err(
                    "script",
                    f"#script ({stmt.name}) blocks run code when the file is loaded; "
                    "refused unless --allow-scripts is given",
                    where,
                )
            elif stmt.name != "python":
                self.err("script", f"#script ({stmt.name}): this clingo runs Python scripts "
                                   "only (it was built without Lua)", where)
            else:
                enable_python_scripts()
                self.program.directives.append(stmt)
            return
        if t == ast.ASTType.Definition:
            if stmt.name.startswith(INTERNAL_PREFIX):
                self.misuse(f"constant names starting with '{INTERNAL_PREFIX}' are reserved for "
                            "the compiled encoding", where)
                return
            if where in self.kept_definitions:  # not the second of a duplicate, nor cyclic
                self.program.directives.append(stmt)
            return
        if t == ast.ASTType.Defined:
            self.program.directives.append(stmt)
            return
        if t == ast.ASTType.External:
            self.external(stmt, where)
            return
        if t == ast.ASTType.Rule:
            self.rule(stmt, where)
            return
        self.err("syntax", _UNSUPPORTED.get(t, f"{t.name} statements are not part of the rule "
                                                "language"), where)

    def external(self, stmt: ast.AST, where: Location) -> None:
        sigs = term_signatures(stmt.atom.symbol)
        if sigs is None:
            self.err("syntax", "#external must declare an atom", where)
            return
        for name, arity in sigs:
            if name in RESERVED or name.startswith(INTERNAL_PREFIX):
                self.misuse(f"{name}/{arity} is reserved and cannot be sensed", where)
                return
        ext = stmt.external_type
        if not (ext.ast_type == ast.ASTType.SymbolicTerm and str(ext.symbol) == "false"):
            self.err(
                "syntax",
                f"#external ... [{ext}]: sensed atoms are false unless perceived; "
                "drop the truth value",
                where,
            )
            return
        for use in body_atoms(stmt.body):
            self.check_reserved_in_belief_body(use, "the domain of a sensed predicate")
        self.program.sensed.append(SensedDeclaration(stmt, tuple(sigs), where))

    def rule(self, stmt: ast.AST, where: Location) -> None:
        head = stmt.head
        if head.ast_type != ast.ASTType.Literal:
            kind = {
                ast.ASTType.Aggregate: "choice rules",
                ast.ASTType.HeadAggregate: "aggregates in rule heads",
                ast.ASTType.Disjunction: "disjunctive rules",
            }.get(head.ast_type, "this kind of rule head")
            self.err(
                "syntax",
                f"{kind} are not part of the rule language: beliefs follow from the percept",
                where,
            )
            return
        atom = head.atom
        if atom.ast_type == ast.ASTType.BooleanConstant:
            if atom.value or head.sign != ast.Sign.NoSign:
                self.err("syntax", "a rule head must be an atom or empty", where)
                return
            self.constraint(stmt, where)
            return
        if atom.ast_type != ast.ASTType.SymbolicAtom or head.sign != ast.Sign.NoSign:
            self.err("syntax", "a rule head must be a positive atom", where)
            return
        if is_classical_negation(atom.symbol):
            self.err(
                "syntax",
                "classical negation (-p) is not part of the rule language; use a predicate of "
                "its own for the negative fact",
                where,
            )
            return
        sigs = term_signatures(atom.symbol)
        if sigs is None:
            self.err("syntax", "a rule head must be an atom", where)
            return
        names = {name for name, _ in sigs}
        if names & {DESIRE, INTENTION, REACTION} and len(sigs) > 1:
            self.misuse("a pool in the head of a desire, intention or reactive rule", where)
            return
        name, arity = sigs[0]
        if name == DESIRE:
            self.desire(stmt, atom.symbol, arity, where)
        elif name == INTENTION:
            self.intention(stmt, atom.symbol, arity, where, reactive=False)
        elif name == REACTION:
            self.intention(stmt, atom.symbol, arity, where, reactive=True)
        elif name == RUNNING:
            self.misuse("running/1 is the running plan, set by the executive layer, "
                        "not by rules", where)
        elif any(n.startswith(INTERNAL_PREFIX) for n in names):
            self.misuse(f"predicate names starting with '{INTERNAL_PREFIX}' are reserved for the "
                        "compiled encoding", where)
        else:
            self.belief(stmt, tuple(sigs), where)

    def classical_negation(self, use: AtomUse) -> bool:
        """Refuse ``-p`` in a body, as in a head: the language has no classical negation."""
        if not use.signature[0].startswith("-"):
            return False
        self.err("syntax", "classical negation (-p) is not part of the rule language; use a "
                           "predicate of its own for the negative fact", use.location)
        return True

    def check_reserved_in_belief_body(self, use: AtomUse, role: str) -> None:
        name, arity = use.signature
        if self.classical_negation(use):
            return
        if name in RESERVED:
            self.misuse(f"{role} may not depend on {name}/{arity}: beliefs come before desires, "
                        "intentions and the running plan", use.location)
        elif name.lstrip("-").startswith(INTERNAL_PREFIX):
            self.misuse(f"predicate names starting with '{INTERNAL_PREFIX}' are reserved for the "
                        "compiled encoding", use.location)

    def belief(self, stmt: ast.AST, heads: tuple[Signature, ...], where: Location) -> None:
        for use in body_atoms(stmt.body):
            self.check_reserved_in_belief_body(use, "a belief")
            self.uses.append(("belief", use))
        self.program.beliefs.append(BeliefRule(stmt, heads, where))

    def constraint(self, stmt: ast.AST, where: Location) -> None:
        for use in body_atoms(stmt.body):
            self.check_reserved_in_belief_body(use, "an admissible-perception constraint")
            self.uses.append(("constraint", use))
        index = len(self.program.constraints) + 1
        self.program.constraints.append(Constraint(index, stmt, where))

    def importance(self, term: ast.AST, where: Location) -> int | None:
        """The integer value of an importance term: a number, or arithmetic over numbers and
        ``#const`` names."""
        return self.integers.value(term)

    def desire(self, stmt: ast.AST, head: ast.AST, arity: int, where: Location) -> None:
        if arity != 2 or head.ast_type != ast.ASTType.Function:
            self.misuse(f"desire/{arity}: a desire rule is desire(Desire, Importance) :- Just.",
                        where)
            return
        desire, imp = head.arguments
        if term_signatures(desire) is None or is_classical_negation(desire):
            self.misuse(f"the desire '{desire}' must be a name, possibly with arguments", where)
            return
        importance = self.importance(imp, where)
        if importance is None:
            self.misuse(f"the importance '{imp}' of a desire rule must be an integer",
                        location_of(imp))
            return
        self.check_desire_or_guard_body(stmt.body, "the justification of a desire", guard=False)
        index = len(self.program.desires) + 1
        self.program.desires.append(DesireRule(index, stmt, desire, importance, where))

    def intention(self, stmt: ast.AST, head: ast.AST, arity: int, where: Location,
                  reactive: bool) -> None:
        expected = 1 if reactive else 2
        shape = "reaction(Plan) :- Guard." if reactive else "intention(Desire, Plan) :- Guard."
        name = REACTION if reactive else INTENTION
        if arity != expected or head.ast_type != ast.ASTType.Function:
            self.misuse(f"{name}/{arity}: {'a reactive' if reactive else 'an intention'} rule is "
                        f"{shape}", where)
            return
        goal = None if reactive else head.arguments[0]
        plan = head.arguments[-1]
        if goal is not None and (term_signatures(goal) is None or is_classical_negation(goal)):
            self.misuse(f"the desire '{goal}' of an intention rule must be a name, possibly with "
                        "arguments", location_of(goal))
            return
        if term_signatures(plan) is None:
            self.misuse(f"the plan '{plan}' must be a name, possibly with arguments",
                        location_of(plan))
            return
        running = self.check_desire_or_guard_body(stmt.body, "a guard", guard=True)
        if running is not None and not self.finite_running_domain(stmt, goal, plan, running):
            return
        index = len(self.program.intentions) + 1
        self.program.intentions.append(IntentionRule(index, stmt, goal, plan, running, where))

    def finite_running_domain(self, stmt: ast.AST, goal: ast.AST | None, plan: ast.AST,
                              running: ast.AST) -> bool:
        """Whether the rule keeps the running plan's domain finite. The domain is every plan
        the rules can propose (asp/engine/running.lp); a rule whose plan is built from the
        running plan's own parts adds plans to it, and without end when it builds a deeper or
        a computed term (``step(N+1)`` from ``running(step(N))``, ``again(P)`` from
        ``running(P)``). So a variable that only the running-plan precondition binds may appear
        in the plan only as it stands, no deeper than in the precondition, and never in
        arithmetic."""
        bound: set[str] = set(variables_in(goal)) if goal is not None else set()
        for use in body_atoms(stmt.body):
            if use.positive and use.signature[0] != RUNNING:
                bound |= set(variables_in(use.node))
        depth_in_running = _variable_depths(running)
        # an assignment X = E binds X: from beliefs when E's variables are bound by them, and
        # from the running plan (as computed, so without end) when one of them is not
        from_running = set(depth_in_running) - bound
        assigned: set[str] = set()
        for item in stmt.body:
            atom = item.atom if item.ast_type == ast.ASTType.Literal else None
            if atom is None or atom.ast_type != ast.ASTType.Comparison or \
                    len(atom.guards) != 1 or \
                    atom.guards[0].comparison != ast.ComparisonOperator.Equal:
                continue
            for side, other in ((atom.term, atom.guards[0].term),
                                (atom.guards[0].term, atom.term)):
                if side.ast_type != ast.ASTType.Variable or side.name in bound:
                    continue
                if set(variables_in(other)) & from_running:
                    assigned.add(side.name)
                else:
                    bound.add(side.name)
        for name, depths in _variable_depths(plan, arithmetic_is_deep=True).items():
            if name in assigned:
                depths = [10**6]
            elif name in bound or name not in depth_in_running:
                continue
            if max(depths) > max(depth_in_running.get(name, [-1])):
                how = ("computed from it" if name in assigned else
                       f"deeper than it stands in running({running}), or in arithmetic")
                self.err("running-domain",
                         f"the plan {plan} is built from the running plan ({name}, {how}): "
                         "every plan a rule proposes can be running, so the running plan's "
                         f"domain would have no end; bind {name} by a belief, or use it as it "
                         "stands", location_of(plan))
                return False
        return True

    def check_desire_or_guard_body(self, body: Sequence[ast.AST], role: str,
                                   guard: bool) -> ast.AST | None:
        running: list[AtomUse] = []
        for use in body_atoms(body):
            name, arity = use.signature
            if name == RUNNING:
                if not guard:
                    self.misuse(f"running/1 may appear only in the guard of an intention or "
                                f"reactive rule, not in {role}", use.location)
                elif arity != 1:
                    self.misuse(f"running/{arity}: the running-plan precondition is running(Plan)",
                                use.location)
                elif not use.positive:
                    self.misuse("the running-plan precondition must be a positive literal "
                                "running(Plan), outside aggregates and conditions", use.location)
                else:
                    running.append(use)
            elif self.classical_negation(use):
                continue
            elif name in RESERVED:
                self.misuse(f"{role} may not use {name}/{arity}: desires and intentions are "
                            "computed from beliefs, never the other way round", use.location)
            elif name.lstrip("-").startswith(INTERNAL_PREFIX):
                self.misuse(f"predicate names starting with '{INTERNAL_PREFIX}' are reserved for "
                            "the compiled encoding", use.location)
            else:
                self.uses.append(("guard" if guard else "desire", use))
        if len(running) > 1:
            self.misuse("a guard holds at most one running-plan precondition running(Plan)",
                        running[1].location)
        return running[0].node.arguments[0] if len(running) == 1 else None

    # -- whole-program checks
    def finish(self) -> AgentProgram:
        program = self.program
        sensed = program.sensed_signatures
        for rule in program.beliefs:
            for sig in rule.heads:
                if sig in sensed:
                    self.err(
                        "sensed-defined",
                        f"{sig[0]}/{sig[1]} is sensed (declared #external), so no rule or fact "
                        "may define it: its atoms come from the percept only",
                        rule.location,
                    )
        belief_names = {name for rule in program.beliefs for name, _ in rule.heads}
        belief_names |= {name for name, _ in sensed}
        belief_names |= {use.signature[0] for _, use in self.uses}
        for desire_rule in program.desires:
            for name, _ in term_signatures(desire_rule.desire) or []:
                if name in belief_names:
                    self.err(
                        "desire-belief-clash",
                        f"the desire '{name}' is also the name of a belief predicate; "
                        "desires and beliefs must have different names",
                        location_of(desire_rule.desire),
                    )
        program.diagnostics.extend(self.integers.problems)
        program.diagnostics.extend(stratification(program))
        return program


def enable_python_scripts() -> None:
    """Let clingo run ``#script (python)`` blocks: the library, unlike the clingo application,
    needs it asked for (once per process); only agents read with --allow-scripts do."""
    clingo.script.enable_python()


def _variable_depths(term: ast.AST, arithmetic_is_deep: bool = False) -> dict[str, list[int]]:
    """Each variable of a term and the depths it occurs at (0: the term itself). With
    ``arithmetic_is_deep``, a variable inside arithmetic counts as infinitely deep."""
    found: dict[str, list[int]] = {}

    def walk(node: ast.AST, depth: int) -> None:
        t = node.ast_type
        if t == ast.ASTType.Variable:
            if node.name != "_":
                found.setdefault(node.name, []).append(depth)
        elif t == ast.ASTType.Function:
            for arg in node.arguments:
                walk(arg, depth + 1)
        elif t == ast.ASTType.Pool:
            for alt in node.arguments:
                walk(alt, depth)
        elif t in (ast.ASTType.BinaryOperation, ast.ASTType.UnaryOperation,
                   ast.ASTType.Interval):
            for name in variables_in(node):
                found.setdefault(name, []).append(10**6 if arithmetic_is_deep else depth)

    walk(term, 0)
    return found


def _names_in(term: ast.AST) -> list[str]:
    found: list[str] = []

    class _Names(ast.Transformer):
        def visit_SymbolicTerm(self, node: ast.AST) -> ast.AST:
            sym = node.symbol
            if sym.type == clingo.SymbolType.Function and not sym.arguments:
                found.append(sym.name)
            return node

        def visit_Function(self, node: ast.AST) -> ast.AST:
            if not node.arguments:
                found.append(node.name)
            node.update(**self.visit_children(node))
            return node

    _Names()(term)
    return found


def read_agent(files: Sequence[str], allow_scripts: bool = False) -> AgentProgram:
    """Read and classify an agent's files. Raises BdiError only when the files cannot be parsed."""
    parsed = parse_files(files)
    if parsed.errors:
        raise BdiError(parsed.errors)
    classifier = _Classifier(files, allow_scripts, parsed.statements)
    classifier.program.sources = tuple(parsed.sources)
    classifier.program.diagnostics[:0] = parsed.diagnostics
    for stmt in parsed.statements:
        classifier.statement(stmt)
    scripts = [d for d in classifier.program.diagnostics if d.code == "script"]
    if scripts:  # refused before anything else: nothing of such a file is loaded
        raise BdiError(scripts)
    return classifier.finish()
