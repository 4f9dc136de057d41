"""Mutation testing of the differential comparison: does `bdi compare` catch every wrong
semantics?

    .venv/bin/python -m bdi.tools.mutants [--generated 40] [--cycles 10] [--tests]
                                          [--only NAME ...] [--out bench/mutants.json]

Each mutant is one single-point change to the semantics: to the Prolog reference
(specs/reference.pl), to an encoding file (both selection encodings), or to the engine's
multi-shot bookkeeping (python/bdi/engine/assumptions.py, solve.py). It is applied to a scratch
copy of the project, and `bdi compare --generated N` runs there (with ``--tests``, the semantic
tests too). A mutant is killed when the comparison reports a disagreement (exit code 1) or the
check fails; one that every check passes has survived, and means the comparison cannot tell that
semantics from the paper's. ``make mutants`` runs the whole catalogue, two at a time.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .. import paths


@dataclass(frozen=True)
class Mutant:
    """One single-point change: each ``(old, new)`` of ``edits`` must occur exactly once in
    ``path`` (relative to the project's root)."""

    name: str
    side: str  # "reference", "encoding" or "multi-shot"
    path: str
    edits: tuple[tuple[str, str], ...]
    what: str


REFERENCE = "specs/reference.pl"
JUSTIFIED = "asp/engine/justified.lp"
APPLICABLE = "asp/engine/applicable.lp"
AGGREGATE = "asp/engine/select-aggregate.lp"
OPTIMIZE = "asp/engine/select-optimize.lp"
RUNNING = "asp/engine/running.lp"
ADMISSIBLE = "asp/engine/admissible.lp"
ASSUMPTIONS = "python/bdi/engine/assumptions.py"
SOLVE = "python/bdi/engine/solve.py"

CATALOGUE: tuple[Mutant, ...] = (
    # ---- the Prolog reference
    Mutant("min-importance", "reference", REFERENCE,
           (("aggregate_all(max(I)", "aggregate_all(min(I)"),),
           "a desire justified by several rules keeps the lowest importance"),
    Mutant("every-importance", "reference", REFERENCE,
           (("""    findall(D-Imp,
            ( member(D, Ds),
              aggregate_all(max(I), Agent:'#desire_rule'(_, D, I), Imp) ),
            JD).""", """    findall(D-Imp, ( member(D, Ds), Agent:'#desire_rule'(_, D, Imp) ), JD0),
    sort(JD0, JD)."""),),
           "every justifying importance, not the highest"),
    Mutant("any-rule-importance", "reference", REFERENCE,
           (("( Agent:'#intention_rule'(R, K, P), memberchk(K-Imp, JD) ),",
             "( Agent:'#intention_rule'(R, K, P), memberchk(K-_, JD),"
             " Agent:'#desire_rule'(_, K, Imp) ),"),),
           "an intention takes the importance of any rule justifying its desire"),
    Mutant("last-rule", "reference", REFERENCE,
           (("findall(R0, member(app(_, Imp, R0), AI), Rules), min_list(Rules, R),",
             "findall(R0, member(app(_, Imp, R0), AI), Rules), max_list(Rules, R),"),),
           "the last intention rule at the top importance, not the first"),
    Mutant("last-reaction", "reference", REFERENCE,
           (("findall(R0, member(R0-_, Reactions), Rules), min_list(Rules, R),",
             "findall(R0, member(R0-_, Reactions), Rules), max_list(Rules, R),"),),
           "the last applicable reactive rule, not the first"),
    Mutant("reactions-last", "reference", REFERENCE,
           (("    Reactions = [_|_], !,", "    Reactions = [_|_], AI == [], !,"),
            ("select_plan([], AI, selected(P, Imp, R)) :-",
             "select_plan(_, AI, selected(P, Imp, R)) :-")),
           "reactive rules only when no intention applies"),
    Mutant("lowest-importance", "reference", REFERENCE,
           (("max_list(Imps, Imp)", "min_list(Imps, Imp)"),),
           "the applicable intention of lowest importance is selected"),
    Mutant("largest-plan", "reference", REFERENCE,
           (("findall(Q, member(app(Q, Imp, R), AI), Plans), clingo_min(Plans, P).",
             "findall(Q, member(app(Q, Imp, R), AI), Plans), foldl(clingo_max2, Plans, '#inf', "
             "P)."),),
           "the largest plan instance of the selected rule, not the smallest"),
    Mutant("running-ignored", "reference", REFERENCE,
           (("(   Running = some(Plan) -> assertz(Agent:'#running'(Plan)) ; true ),", "true,"),),
           "the running plan is never known: running-plan preconditions never hold"),
    Mutant("stale-percept", "reference", REFERENCE,
           (("forall(Agent:'#sensed'(F, N), ( functor(Atom, F, N), retractall(Agent:Atom) )),",
             "true,"),),
           "the atoms of earlier percepts are kept"),
    Mutant("old-running-kept", "reference", REFERENCE,
           (("    retractall(Agent:'#running'(_)),\n", ""),),
           "the running plans of earlier cycles are kept"),
    Mutant("admissibility-dropped", "reference", REFERENCE,
           (("findall(v(C, Vars), Agent:'#violated'(C, Vars), V0),", "V0 = [],"),),
           "every percept is admissible"),
    Mutant("prolog-term-order", "reference", REFERENCE,
           (("clingo_min2(A, B, M) :- ( clingo_compare(<, A, B) -> M = A ; M = B ).",
             "clingo_min2(A, B, M) :- ( A @< B -> M = A ; M = B )."),),
           "plan ties broken by Prolog's standard order of terms, not clingo's"),
    # ---- the encoding (both selection encodings)
    Mutant("min-importance", "encoding", JUSTIFIED,
           (("I = #max { J : _desire_rule(_, D, J) }, I != #inf.",
             "I = #min { J : _desire_rule(_, D, J) }, I != #sup."),),
           "a desire justified by several rules keeps the lowest importance"),
    Mutant("every-importance", "encoding", JUSTIFIED,
           (("_justified(D, I) :- _desire(D), I = #max { J : _desire_rule(_, D, J) }, "
             "I != #inf.", "_justified(D, I) :- _desire_rule(_, D, I)."),),
           "every justifying importance, not the highest"),
    Mutant("any-rule-importance", "encoding", APPLICABLE,
           (("_applicable(R, P, I) :- _intention_rule(R, K, P), _justified(K, I).",
             "_applicable(R, P, I) :- _intention_rule(R, K, P), _justified(K, _), "
             "_desire_rule(_, K, I)."),),
           "an intention takes the importance of any rule justifying its desire"),
    Mutant("reactions-last", "encoding", AGGREGATE,
           (("_candidate_key((0, 0, R, P), R, P, none)",
             "_candidate_key((2, 0, R, P), R, P, none)"),),
           "reactive rules only when no intention applies (aggregate selection)"),
    Mutant("last-rule", "encoding", AGGREGATE,
           (("_candidate_key((1, -I, R, P), R, P, I)", "_candidate_key((1, -I, -R, P), R, P, I)"),),
           "the last intention rule at the top importance (aggregate selection)"),
    Mutant("last-reaction", "encoding", AGGREGATE,
           (("_candidate_key((0, 0, R, P), R, P, none)",
             "_candidate_key((0, 0, -R, P), R, P, none)"),),
           "the last applicable reactive rule (aggregate selection)"),
    Mutant("lowest-importance", "encoding", AGGREGATE,
           (("_candidate_key((1, -I, R, P), R, P, I)", "_candidate_key((1, I, R, P), R, P, I)"),),
           "the lowest importance is selected (aggregate selection)"),
    Mutant("grounding-plan-order", "encoding", AGGREGATE,
           (("_candidate_key((1, -I, R, P), R, P, I)", "_candidate_key((1, -I, R, 0), R, P, I)"),),
           "instances of one rule in the order grounding found them, not clingo's order of "
           "terms (aggregate selection)"),
    Mutant("chain-cut", "encoding", AGGREGATE,
           (("_passed(N + 1) :- _passed(N), _candidate(N + 1, _, _, _).\n", ""),),
           "only the candidate right after an applicable one is passed over (aggregate "
           "selection)"),
    Mutant("reactions-last-optimize", "encoding", OPTIMIZE,
           (("_reacting :- _policy(optimize), _reaction_rule(_, _).",
             "_reacting :- _policy(optimize), _reaction_rule(_, _), not _applicable(_, _, _)."),),
           "reactive rules only when no intention applies (optimisation)"),
    Mutant("last-rule-optimize", "encoding", OPTIMIZE,
           (("#minimize { R@2,P : _choose(R, P, _) ;", "#maximize { R@2,P : _choose(R, P, _) ;"),),
           "the last intention rule at the top importance, and the last reactive rule "
           "(optimisation)"),
    Mutant("lowest-importance-optimize", "encoding", OPTIMIZE,
           (("#maximize { I@3,R,P : _choose(R, P, I) }.",
             "#minimize { I@3,R,P : _choose(R, P, I) }."),),
           "the lowest importance is selected (optimisation)"),
    Mutant("largest-plan-optimize", "encoding", OPTIMIZE,
           (("N = #count { Q : _applicable(R, Q, I), Q < P }.",
             "N = #count { Q : _applicable(R, Q, I), Q > P }."),),
           "the largest plan instance of the selected rule (optimisation)"),
    Mutant("priorities-swapped", "encoding", OPTIMIZE,
           (("#maximize { I@3,R,P : _choose(R, P, I) }.",
             "#maximize { I@2,R,P : _choose(R, P, I) }."),
            ("#minimize { R@2,P : _choose(R, P, _) ; R@2,P : _choose_reaction(R, P) }.",
             "#minimize { R@3,P : _choose(R, P, _) ; R@3,P : _choose_reaction(R, P) }.")),
           "rule order above importance in the optimisation"),
    Mutant("running-always", "encoding", RUNNING,
           (("#external running(P) : _plan(P).", "running(P) :- _plan(P)."),),
           "every plan counts as running: running-plan preconditions always hold"),
    Mutant("admissibility-dropped", "encoding", ADMISSIBLE,
           ((":- _inadmissible(_, _), not _report_inadmissible.", ""),),
           "the constraints of admissible perceptions are not enforced"),
    # ---- the engine's multi-shot bookkeeping
    Mutant("running-ignored", "multi-shot", ASSUMPTIONS,
           (("            if running is not None:\n                array[slot[running]] = running",
             "            if False:\n                array[slot[running]] = running"),),
           "the running plan is never assumed true: running-plan preconditions never hold"),
    Mutant("stale-percept", "multi-shot", ASSUMPTIONS,
           (("        for literal in was_true - true:\n"
             "            array[slot[literal]] = -literal\n", ""),),
           "atoms of earlier percepts stay true"),
    Mutant("old-running-kept", "multi-shot", ASSUMPTIONS,
           (("            if was_running is not None:\n"
             "                array[slot[was_running]] = -was_running\n", ""),),
           "the old running plan stays true when the plan changes"),
    Mutant("string-term-order", "multi-shot", SOLVE,
           (("self._plan_rank = {p: i for i, p in enumerate(sorted(plans))}",
             "self._plan_rank = {p: i for i, p in enumerate(sorted(plans, key=str))}"),),
           "plans of one rule listed in the order of their text, not clingo's"),
)

#: the test files the semantic tests column runs
SEMANTIC_TESTS = ("tests/test_semantics.py", "tests/test_paper_examples.py",
                  "tests/test_engine_agreement.py", "tests/test_stock_clingo.py",
                  "tests/test_reference.py")


def apply(mutant: Mutant, root: Path) -> None:
    path = root / mutant.path
    text = path.read_text()
    for old, new in mutant.edits:
        count = text.count(old)
        if count != 1:
            raise SystemExit(f"mutant {mutant.side}/{mutant.name}: {count} occurrences of "
                             f"{old[:60]!r} in {mutant.path} (one expected)")
        text = text.replace(old, new)
    path.write_text(text)


def scratch_copy(folder: Path) -> Path:
    """The parts of the project a comparison and the semantic tests read."""
    root = folder / "project"
    for part in ("asp", "python", "sim", "specs", "tests"):
        shutil.copytree(paths.ROOT / part, root / part, symlinks=True,
                        ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    shutil.copy(paths.ROOT / "pyproject.toml", root / "pyproject.toml")
    return root


def run_mutant(mutant: Mutant, generated: int, cycles: int, tests: bool) -> dict[str, Any]:
    """Apply one mutant to a scratch copy and run the checks there."""
    with tempfile.TemporaryDirectory(prefix="bdi-mutant-") as tmp:
        root = scratch_copy(Path(tmp))
        apply(mutant, root)
        env = dict(os.environ, PYTHONPATH=f"{root / 'python'}:{root / 'sim'}",
                   PYTHONDONTWRITEBYTECODE="1")
        start = time.perf_counter()
        compare = subprocess.run(
            [sys.executable, "-m", "bdi.cli", "compare", "--generated", str(generated),
             "--cycles", str(cycles)], cwd=root, env=env, capture_output=True, text=True)
        entry: dict[str, Any] = {
            "name": mutant.name, "side": mutant.side, "file": mutant.path, "what": mutant.what,
            "compare": verdict(compare.returncode),
            "compare_summary": (compare.stdout.strip().splitlines() or [""])[-1]
            or compare.stderr.strip()[-200:],
            "compare_s": round(time.perf_counter() - start, 1)}
        if tests:
            start = time.perf_counter()
            pytest = subprocess.run(
                [sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider",
                 *SEMANTIC_TESTS], cwd=root, env=env, capture_output=True, text=True)
            entry["tests"] = "killed" if pytest.returncode else "survived"
            entry["tests_s"] = round(time.perf_counter() - start, 1)
        return entry


def verdict(code: int) -> str:
    return {0: "survived", 1: "killed"}.get(code, f"killed (exit {code})")


def table(entries: Sequence[dict[str, Any]], tests: bool) -> str:
    head = f"{'side':<11} {'mutant':<27} {'bdi compare --generated':<24}"
    lines = [head + (" semantic tests" if tests else ""), "-" * (len(head) + 15 * tests)]
    for e in entries:
        line = f"{e['side']:<11} {e['name']:<27} {e['compare']:<24}"
        lines.append(line + (f" {e['tests']}" if tests else ""))
    killed = sum(e["compare"] != "survived" for e in entries)
    lines.append(f"{killed} of {len(entries)} mutants killed by bdi compare --generated alone")
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bdi.tools.mutants", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--generated", type=int, default=40, help="generated agents (40)")
    parser.add_argument("--cycles", type=int, default=10, help="cycles per agent (10)")
    parser.add_argument("--tests", action="store_true", help="run the semantic tests too")
    parser.add_argument("--only", nargs="+", metavar="SIDE/NAME", help="some mutants only")
    parser.add_argument("--workers", type=int, default=2, help="mutants at a time (2)")
    parser.add_argument("--out", default="bench/mutants.json")
    args = parser.parse_args(argv)
    chosen = [m for m in CATALOGUE
              if not args.only or f"{m.side}/{m.name}" in args.only or m.name in args.only]
    entries: list[dict[str, Any]] = []
    with ThreadPoolExecutor(args.workers) as pool:
        futures = [pool.submit(run_mutant, m, args.generated, args.cycles, args.tests)
                   for m in chosen]
        for future in futures:
            entry = future.result()
            entries.append(entry)
            print(f"{entry['side']}/{entry['name']}: {entry['compare']}"
                  + (f", tests {entry['tests']}" if args.tests else ""), file=sys.stderr,
                  flush=True)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"generated": args.generated, "cycles": args.cycles,
                               "mutants": entries}, indent=2) + "\n")
    print(table(entries, args.tests))
    print(f"written: {out}")
    return 0 if all(e["compare"] != "survived" for e in entries) else 1


if __name__ == "__main__":
    sys.exit(main())
