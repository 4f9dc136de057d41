"""``bdi explain``: why a robot selected what it selected, at one cycle of a match trace.

The trace's first line names each agent's rule files; a cycle's line holds its percept and the
running plan it started from. The explanation grounds the agent once more with that percept and
with one extra rule per prefix of each rule body,

    _prefix(Kind, Index, K) :- L1, ..., LK.

(positive literals first, then the others, each prefix only where it is safe), so the stable
model tells which desire rules justified which desires, which intention rules applied, and for
each rule that did not apply, the first literal of its body that fails.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import clingo
from clingo import ast

from ..compiler import CompiledAgent, compile_agent, engine_fingerprint
from ..engine import Deliberator, PerceptError
from ..engine.ground import ground
from ..errors import BdiError
from ..language import IntentionRule
from ..language.sources import content_hash
from ..language.syntax import parse_term, variables_in
from ..match.trace import find_cycle
from .percepts import explain_percept_error

Symbol = clingo.Symbol


# --------------------------------------------------------------------------- prefixes


def _positive(lit: ast.AST) -> bool:
    return (lit.ast_type == ast.ASTType.Literal and lit.sign == ast.Sign.NoSign
            and lit.atom.ast_type == ast.ASTType.SymbolicAtom)


def _ordered(body: Sequence[ast.AST]) -> list[ast.AST]:
    """Positive literals first (as written), then the others (as written)."""
    return [b for b in body if _positive(b)] + [b for b in body if not _positive(b)]


def _binds(lit: ast.AST) -> set[str]:
    if _positive(lit):
        return set(variables_in(lit))
    atom = lit.atom if lit.ast_type == ast.ASTType.Literal else None
    if atom is not None and atom.ast_type == ast.ASTType.Comparison and len(atom.guards) == 1 \
            and atom.guards[0].comparison == ast.ComparisonOperator.Equal \
            and atom.term.ast_type == ast.ASTType.Variable:
        return {atom.term.name}
    if atom is not None and atom.ast_type == ast.ASTType.BodyAggregate and \
            atom.left_guard is not None and atom.left_guard.term.ast_type == \
            ast.ASTType.Variable:
        return {atom.left_guard.term.name}
    return set()


def _needs(lit: ast.AST) -> set[str]:
    if _positive(lit):
        return set()
    return set(variables_in(lit)) - _binds(lit)


def _prefix_rules(kind: str, index: int, body: Sequence[ast.AST], loc: ast.Location,
                  leading: Sequence[ast.AST] = ()) -> tuple[list[ast.AST], list[ast.AST]]:
    """The safe prefix rules of a body, and the body in the order they follow."""
    lits = list(leading) + _ordered(body)
    rules = []
    bound: set[str] = set()
    for k in range(1, len(lits) + 1):
        lit = lits[k - 1]
        bound |= _binds(lit)
        if not all(_needs(m) <= bound for m in lits[:k]):
            continue
        head = ast.Literal(loc, ast.Sign.NoSign, ast.SymbolicAtom(ast.Function(
            loc, "_prefix", [ast.SymbolicTerm(loc, clingo.Function(kind)),
                             ast.SymbolicTerm(loc, clingo.Number(index)),
                             ast.SymbolicTerm(loc, clingo.Number(k))], 0)))
        rules.append(ast.Rule(loc, head, lits[:k]))
    return rules, lits


# --------------------------------------------------------------------------- the explanation


@dataclass
class RuleFacts:
    lits: list[ast.AST]
    prefixes: set[int]  # the prefix lengths that hold
    defined: set[int]  # the prefix lengths that have a rule

    def failing(self) -> str | None:
        """The first body literal that fails (given the ones before it), as text."""
        last_true = 0
        for k in sorted(self.defined):
            if k in self.prefixes:
                last_true = k
                continue
            between = self.lits[last_true:k]
            shown = [str(lit) for lit in between if "_desire(" not in str(lit)]
            return " or ".join(f"`{s}`" for s in shown) if shown else None
        return None


def explain_cycle(agent: CompiledAgent, percept: Sequence[Symbol],
                  running: Symbol | None) -> dict[str, Any]:
    program = agent.program
    extra: list[ast.AST] = []
    facts: dict[tuple[str, int], RuleFacts] = {}
    for d in program.desires:
        rules, lits = _prefix_rules("desire", d.index, d.node.body, d.node.location)
        extra += rules
        facts[("desire", d.index)] = RuleFacts(lits, set(), {len(r.body) for r in rules})
    for r in program.intentions:
        loc = r.node.location
        leading = []
        if r.goal is not None and variables_in(r.goal):
            leading = [ast.Literal(loc, ast.Sign.NoSign, ast.SymbolicAtom(
                ast.Function(loc, "_desire", [r.goal], 0)))]
        rules, lits = _prefix_rules(r.kind, r.index, r.node.body, loc, leading)
        extra += rules
        facts[(r.kind, r.index)] = RuleFacts(lits, set(), {len(x.body) for x in rules})
    text = "".join(f"{a}." for a in percept) + (f"running({running})." if running else "")
    control, _ = ground(agent, extra=extra, facts=text + "_report_inadmissible.")
    atoms: list[Symbol] = []
    control.solve(on_model=lambda m: atoms.extend(m.symbols(atoms=True)))
    by_name: dict[str, list[Symbol]] = {}
    for a in atoms:
        by_name.setdefault(a.name, []).append(a)
    for a in by_name.get("_prefix", []):
        kind, index, k = a.arguments
        facts[(kind.name, index.number)].prefixes.add(k.number)
    return {"atoms": by_name, "facts": facts}


def _rule_text(rule: Any) -> str:
    return " ".join(str(rule.node).split())


def explain_text(agent: CompiledAgent, record: dict[str, Any]) -> str:
    program = agent.program
    percept = [parse_term(str(a), "an atom of the trace's percept") for a in record["percept"]]
    was = record.get("was_running")
    running = parse_term(str(was), "the trace's running plan") if was else None
    result = explain_cycle(agent, percept, running)
    atoms, facts = result["atoms"], result["facts"]
    justified: dict[Symbol, int] = {a.arguments[0]: a.arguments[1].number
                                    for a in atoms.get("_justified", [])}
    fired_desires: dict[int, list[Symbol]] = {}
    for a in atoms.get("_desire_rule", []):
        fired_desires.setdefault(a.arguments[0].number, []).append(a.arguments[1])
    applicable: dict[int, list[tuple[Symbol, Any]]] = {}
    for a in atoms.get("_applicable", []):
        applicable.setdefault(a.arguments[0].number, []).append((a.arguments[1],
                                                                 a.arguments[2].number))
    reactions: dict[int, list[Symbol]] = {}
    for a in atoms.get("_reaction_rule", []):
        reactions.setdefault(a.arguments[0].number, []).append(a.arguments[1])
    selected = atoms.get("_selected", [])
    lines = [f"{record['agent']}, cycle {record['cycle']} (frame {record['frame']}, "
             f"{record['time']:.2f} s)",
             "percept: " + " ".join(f"{a}." for a in record["percept"]),
             f"running plan at the start of the cycle: {was or 'none'}", ""]
    win = None
    if selected:
        plan, imp, rule_index = selected[0].arguments
        win = program.rule(rule_index.number)
        how = "a reactive rule, which comes before any intention" if win.reactive else (
            f"importance {imp}")
        lines.append(f"Selected {plan} ({how}), from the {win.kind} rule at {win.location}:")
        lines.append(f"    {_rule_text(win)}")
        if not win.reactive and win.goal is not None:
            goal = next((d for d in justified if _matches(win, d)), None)
            importance = "?" if goal is None else justified[goal]
            lines.append(f"  for the desire {goal}, justified with importance {importance} by:")
            for d in program.desires:
                if goal in fired_desires.get(d.index, []):
                    lines.append(f"    {d.location}  {_rule_text(d)}")
    else:
        lines.append("Nothing was selected: no reactive rule and no intention rule applied "
                     "(the running plan stays as it was).")
    lines.append("")
    lines.append("Desires: " + (", ".join(f"{d} {i}" for d, i in
                                          sorted(justified.items(), key=lambda di: str(di[0])))
                                or "none justified"))
    for d in program.desires:
        if d.index not in fired_desires:
            why = facts[("desire", d.index)].failing()
            lines.append(f"  not justified: {d.location} {d.desire} (importance {d.importance})"
                         + (f": {why} fails" if why else ""))
    lines.append("")
    lines.append("Intention and reactive rules:")
    top = None if win is None else (None if win.reactive else int(str(selected[0].arguments[1])))
    for r in program.intentions:
        lines.append("  " + _rule_verdict(r, win, top, selected, applicable, reactions,
                                          justified, facts, running))
    return "\n".join(lines)


def _matches(rule: IntentionRule, desire: Symbol) -> bool:
    return rule.goal is not None and desire.name == rule.desire_name


def _rule_verdict(r: IntentionRule, win: IntentionRule | None, top: int | None,
                  selected: list[Symbol], applicable: dict[int, list[tuple[Symbol, Any]]],
                  reactions: dict[int, list[Symbol]], justified: dict[Symbol, int],
                  facts: dict[tuple[str, int], RuleFacts], running: Symbol | None) -> str:
    where = f"{r.location} {r.kind} {r.plan}"
    proposals = ([(p, None) for p in reactions.get(r.index, [])] if r.reactive
                 else applicable.get(r.index, []))
    if proposals:
        if win is not None and r.index == win.index:
            chosen = selected[0].arguments[0]
            others = [str(p) for p, _ in proposals if p != chosen]
            return f"+ {where}: selected" + (
                f" (its other instances {', '.join(others)} come later in term order)"
                if others else "")
        shown = ", ".join(f"{p}" + (f" at {i}" if i is not None else "") for p, i in proposals)
        if win is not None and win.reactive and not r.reactive:
            return f"- {where}: applied ({shown}) but a reactive rule applied, and those come first"
        if r.reactive:
            return f"- {where}: applied ({shown}) but an earlier reactive rule comes first"
        best = max(i for _, i in proposals if i is not None)
        if top is not None and best < top:
            return f"- {where}: applied ({shown}) but with lower importance ({best} < {top})"
        return f"- {where}: applied ({shown}) at the same importance, but it is a later rule"
    if r.running is not None:
        rf = facts[(r.kind, r.index)]
        fail = rf.failing()
        if fail and "running(" in fail:
            return (f"- {where}: not applicable: the running-plan precondition "
                    f"running({r.running}) does not hold (running plan: {running or 'none'})")
    if r.goal is not None and not any(d.name == r.desire_name for d in justified):
        return f"- {where}: not applicable: its desire {r.goal} is not justified"
    fail = facts[(r.kind, r.index)].failing()
    if fail:
        return f"- {where}: not applicable: {fail} fails"
    return f"- {where}: not applicable: its desire {r.goal} is justified, but not with the " \
           "instance its guard needs"


def explain_trace(path: Path, agent: str, cycle: int) -> str:
    """Why ``agent`` did what it did at ``cycle`` of a trace: from the rule files the match was
    played with, which must still be on disk as they were (their content hashes are in the
    trace's header)."""
    header, record = find_cycle(path, agent, cycle)
    files = header["agents"][agent]
    note = unchanged(path, header, agent)
    compiled = compile_agent(files)
    text = explain_problem(compiled, record) if record.get("problem") else \
        explain_text(compiled, record)
    return f"{note}\n{text}" if note else text


def unchanged(path: Path, header: dict[str, Any], agent: str) -> str:
    """Refuse (BdiError) to explain from rule files, or an engine, that differ from those the
    trace was played with; a note when the trace is too old to say."""
    recorded = header.get("sources", {}).get(agent)
    if not isinstance(recorded, dict):
        return ("note: this trace does not record the content of its rule files; the cycle is "
                "explained from the files as they are now")
    changed = [f"{file} (played with sha256 {digest[:12]}..., now "
               f"{'missing' if (now := content_hash(file)) == 'missing' else now[:12] + '...'})"
               for file, digest in recorded.items() if content_hash(file) != digest]
    engine = header.get("engine")
    if isinstance(engine, dict) and engine != engine_fingerprint():
        changed.append("the engine's encoding or version (asp/engine/, clingo)")
    if changed:
        raise BdiError.single(
            "trace", f"{path}: {agent} was played with other rules than those on disk now: "
                     + "; ".join(changed) + ". bdi explain needs the files the match was "
                     "played with (check them out, or play the match again)")
    return ""


def explain_problem(agent: CompiledAgent, record: dict[str, Any]) -> str:
    """A cycle that did not deliberate (an overrun, a percept refused): what happened."""
    problem = str(record["problem"])
    was = record.get("was_running")
    head = [f"{record['agent']}, cycle {record['cycle']} (frame {record['frame']}, "
            f"{record['time']:.2f} s)",
            "percept: " + " ".join(f"{a}." for a in record["percept"]),
            f"running plan at the start of the cycle: {was or 'none'}", ""]
    kept = (f"the running plan {was} went on" if was else "no plan ran, and none was started")
    if problem.startswith("overrun"):
        what = (f"The deliberation overran its budget ({problem.split('budget of ')[-1]}): "
                "its answer was not used, nothing was selected, and " + kept + ".")
    elif problem.startswith(("inadmissible", "bad percept")):
        percept = [parse_term(str(a), "an atom of the trace's percept")
                   for a in record["percept"]]
        running = parse_term(str(was), "the trace's running plan") if was else None
        reasons = ""
        try:
            Deliberator(agent).deliberate(percept, running)
        except PerceptError as exc:
            reasons = "\n".join("  " + d.message for d in
                                 explain_percept_error(exc, agent.program, None).diagnostics)
        what = ("The percept was refused, so the cycle was not run and " + kept + ":\n"
                + (reasons or f"  {problem}"))
    else:
        what = f"The cycle had a problem ({problem}); " + kept + "."
    return "\n".join([*head, what])
