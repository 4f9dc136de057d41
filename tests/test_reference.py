"""The Prolog reference (specs/reference.pl) against the ASP engine, and `bdi compare`."""

from __future__ import annotations

import itertools
import json
import random
import re
from collections.abc import Iterator
from pathlib import Path

import clingo
import pytest

from bdi import paths
from bdi.compiler import CompiledAgent, compile_agent
from bdi.engine import Deliberator
from bdi.paths import REFERENCE_PL
from bdi.tools.percepts import read_percept
from bdi.tools.reference.compare import Comparator, compare_generated
from bdi.tools.reference.process import PrologProcess
from bdi.tools.reference.translate import TABLINGS, Tabling, translate
from bdi.tools.space import PerceptSpace
from conftest import EXAMPLE1, PAPER, atoms


@pytest.fixture(scope="module")
def prolog() -> Iterator[PrologProcess]:
    """One persistent swipl for the whole module, as for one comparison."""
    with PrologProcess() as process:
        yield process


def test_paper_example_7_in_the_reference(prolog: PrologProcess) -> None:
    agent = compile_agent([PAPER])
    reference = prolog.load(agent)
    d = reference.deliberate(read_percept(EXAMPLE1).symbols, None)
    assert [(str(j.desire), j.importance) for j in d.justified] == [("attack", 15), ("defend", 5)]
    assert [(str(a.plan), a.importance, a.rule) for a in d.applicable] == [
        ("goto(opPenArea,right)", 15, 3), ("goto(middle,left)", 5, 4)]
    assert d.selected is not None and (str(d.selected.plan), d.selected.rule) == (
        "goto(opPenArea,right)", 3)


# Terms of every kind clingo orders: the reference must tie-break plans exactly like clingo.
TERMS = ['-5', '0', '7', 'a', 'b', 'z', '"s"', '"t"', '-a', 'f(a)', 'f(b)', '(a,)', '(a,b)',
         'g(1,2)', 'f(a,b)', '-f(a)', '()', 'f(g(a))', 'f(z,a)', '"a\\"b"']


def test_term_order_and_printing_match_clingo(prolog: PrologProcess, write) -> None:
    """Every pair of terms as the two plan instances of one rule: the same plan is selected,
    which is the smaller in clingo's order, printed back exactly."""
    items = ";".join(TERMS)
    agent = compile_agent([write(f"item({items}).\n#external pick(X) : item(X).\n"
                                 "desire(d, 1) :- pick(_).\nintention(d, go(X)) :- pick(X).\n")])
    engine, reference = Deliberator(agent), prolog.load(agent)
    symbols = [clingo.parse_term(t) for t in TERMS]
    for a, b in itertools.combinations(symbols, 2):
        percept = [clingo.Function("pick", [a]), clingo.Function("pick", [b])]
        ours, theirs = engine.deliberate(percept, None), reference.deliberate(percept, None)
        assert ours == theirs, (a, b)
        assert ours.selected is not None
        assert ours.selected.plan == clingo.Function("go", [min(a, b)])


ARITHMETIC = """
#external v(N) : N = -3..3.
:- v(X), v(Y), v(Z), X < Y, Y < Z.
quotient(X / Y) :- v(X), v(Y).
remainder(X \\ Y) :- v(X), v(Y).
power(X ** Y) :- v(X), v(Y).
bits(X & Y, X ? Y, X ^ Y, ~X) :- v(X), v(Y).
absolute(|X - 10|) :- v(X).
wrap(2147483646 + X) :- v(X).  % wraps for X > 0: the grounder computes it
sign(-X) :- v(X).
between(X) :- v(Y), X = Y..2.
ordered(X, Y) :- v(X), v(Y), X < Y.
count(N) :- N = #count { X : v(X) }.
total(S) :- S = #sum { X : v(X) }.
positive(S) :- S = #sum+ { X : v(X) }.
smallest(M) :- M = #min { X : v(X) }.
largest(M) :- M = #max { X, a : v(X) }.
num(-3..3).
all_small :- v(X) : num(X), X < -1.
some_pair :- { v(X) : X > 0 } >= 2.
desire(d(N), 2) :- v(N), N >= 0.
desire(d(N), 1) :- v(N).
intention(d(N), go(N * N)) :- v(N), not v(N + 1).
"""


def test_arithmetic_aggregates_and_conditions_agree_exhaustively(prolog: PrologProcess,
                                                                 write) -> None:
    """clingo's integer semantics (division toward zero, remainder, powers, 32-bit wrap,
    undefined operations), aggregates and conditional literals, on every admissible percept."""
    agent = compile_agent([write(ARITHMETIC)])
    comparator = Comparator(agent, prolog)
    result = comparator.exhaustive(limit=100_000)
    assert result.disagreements == []
    # 1 + 7 + 21 admissible percepts (at most two values), each under every running plan
    assert result.cycles == 29 * (1 + len(comparator.plans))


RECURSION = """
node(a;b;c;d).
#external edge(X, Y) : node(X), node(Y), X != Y.
:- edge(X, Y), edge(Y, X).
reach(X, Y) :- edge(X, Y).
reach(X, Z) :- reach(X, Y), edge(Y, Z).
cut(X) :- node(X), not reach(a, X).
desire(visit(X), 3) :- reach(a, X).
desire(guard, 1) :- cut(X).
intention(visit(X), goto(X)) :- not cut(X).
intention(guard, goto(X)) :- cut(X), running(goto(Y)), Y != X.
intention(guard, wait) :- node(X), not reach(X, a).
reaction(stop) :- reach(a, a).
"""


def test_recursion_through_tabling_agrees(prolog: PrologProcess, write) -> None:
    agent = compile_agent([write(RECURSION)])
    result = Comparator(agent, prolog).sampled(cycles=300, seed=5)
    assert result.cycles == 300 and result.disagreements == []


def test_generated_programs_agree(prolog: PrologProcess, tmp_path: Path) -> None:
    result = compare_generated(prolog, programs=40, cycles=10, seed=1000, folder=tmp_path)
    assert result.cycles == 400
    assert result.disagreements == []


@pytest.fixture
def altered_reference(tmp_path: Path) -> Path:
    """The reference with one deliberate bug: intentions tie to the *latest* rule."""
    text = REFERENCE_PL.read_text()
    correct = "findall(R0, member(app(_, Imp, R0), AI), Rules), min_list(Rules, R),"
    assert correct in text
    path = tmp_path / "altered-reference.pl"
    path.write_text(text.replace(correct, correct.replace("min_list", "max_list")))
    return path


def test_comparison_detects_an_altered_reference(altered_reference: Path) -> None:
    agent = compile_agent([PAPER])
    with PrologProcess(altered_reference) as process:
        result = Comparator(agent, process).sampled(cycles=400, seed=3)
    assert result.disagreements, "the altered tie-break went unnoticed"
    engine = Deliberator(agent)
    for d in result.disagreements:
        assert d.parts == ("selected",)
        # the reported percept is one where rules tie at the top importance: exactly the
        # situations the alteration changes
        answer = engine.deliberate(list(d.percept), d.running)
        assert answer.selected is not None and answer.reaction is None
        top = {a.rule for a in answer.applicable if a.importance == answer.selected.importance}
        assert len(top) >= 2
        assert d.engine.deliberation.selected == answer.selected
        assert d.reference.deliberation.selected is not None
        assert d.reference.deliberation.selected.rule == max(top)


def test_compare_cli_reports_a_disagreement(bdi, altered_reference: Path) -> None:
    altered = ["--reference", str(altered_reference)]
    run = bdi("compare", PAPER, "--cycles", "300", "--seed", "3", *altered)
    assert run.code == 1, run.err
    assert re.search(r"cycle \d+: the ASP engine \(aggregate\) and the reference disagree on "
                     r"selected", run.out)
    assert "  percept: " in run.out and "ASP engine" in run.out
    assert re.search(rf"{re.escape(PAPER)}: 300 cycles, [1-9]\d* disagreements$", run.out)
    run = bdi("compare", PAPER, "--cycles", "300", "--seed", "3", "--format", "json", *altered)
    report = json.loads(run.out)
    assert report["cycles"] == 300 and report["disagreements"] == len(report["details"]) > 0
    detail = report["details"][0]
    assert set(detail) >= {"cycle", "percept", "running", "engine", "reference"}
    assert detail["engine"]["selected"] != detail["reference"]["selected"]


def test_compare_cli_agreement_and_percept_files(bdi) -> None:
    run = bdi("compare", PAPER, "--cycles", "200")
    assert (run.code, run.out.strip()) == (0, f"{PAPER}: 200 cycles, 0 disagreements")
    run = bdi("compare", PAPER, "--percepts", EXAMPLE1, EXAMPLE1, "--format", "json")
    assert run.code == 0 and json.loads(run.out) == {"cycles": 2, "disagreements": 0,
                                                     "details": []}


@pytest.mark.parametrize(("name", "text", "pattern"), [
    ("negation through a cycle", "#external u.\np :- u, not q.\nq :- not p.\n",
     r"AGENT:2:9: error: negation through a cycle"),
    ("unsafe negation", "#external u(X) : X = 1..2.\np :- not u(X).\n",
     r"AGENT:2:3: error: unsafe variable X|AGENT:2:\d+: error: unsafe variable X"),
])
def test_compare_refuses_what_it_cannot_compare(bdi, write, name, text, pattern) -> None:
    path = write(text)
    run = bdi("compare", path, "--cycles", "5")
    assert run.code == 2
    assert re.search(pattern.replace("AGENT", re.escape(path)), run.err), run.err


def test_exhaustive_refuses_beyond_the_limit_with_the_count(bdi) -> None:
    run = bdi("compare", PAPER, "--exhaustive")
    assert run.code == 2
    assert "13,762,560 cycles (655,360 admissible percepts, each under 21 running plans" in run.err


def test_exhaustive_is_a_proof_for_a_small_agent(bdi, write) -> None:
    path = write("#external u.\n#external v.\ndesire(d, 1) :- u.\nintention(d, a) :- v.\n"
                 "intention(d, b) :- running(a).\nreaction(c) :- u, v, running(b).\n")
    run = bdi("compare", path, "--exhaustive", "--format", "json")
    assert run.code == 0, run.err
    # 4 percepts times 4 running plans (none, a, b, c)
    assert json.loads(run.out)["cycles"] == 16


def test_percepts_outside_the_domain_are_bad_input(bdi, write) -> None:
    agent = write("#external u.\n")
    percept = write("w.\n", "percept.lp")
    run = bdi("compare", agent, "--percepts", percept)
    assert run.code == 2 and f"{percept}:1:1: error: w is not a sensed atom" in run.err


def test_one_process_serves_many_agents(prolog: PrologProcess, write) -> None:
    first = prolog.load(compile_agent([write("#external u.\ndesire(d, 1) :- u.\n"
                                             "intention(d, a) :- u.\n", "one.lp")]))
    second = prolog.load(compile_agent([write("#external u.\ndesire(d, 2) :- u.\n"
                                              "intention(d, b) :- u.\n", "two.lp")]))
    assert first.module != second.module
    sel1 = first.deliberate(atoms("u."), None).selected
    sel2 = second.deliberate(atoms("u."), None).selected
    assert sel1 is not None and sel2 is not None
    assert (str(sel1.plan), str(sel2.plan)) == ("a", "b")


def test_constants_agree_wherever_they_stand(bdi, write) -> None:
    """A #const in a body, a plan and an importance (a role file setting a team's lane):
    clingo's parser gives a bare constant as a symbol, which the translation must replace too."""
    path = write("#const lane = left.\n#const imp = 3.\nl(left;right).\n"
                 "#external at(L) : l(L).\n#external u.\n"
                 "desire(d, imp) :- at(lane).\ndesire(e, 1) :- u.\n"
                 "intention(d, go(lane)) :- u.\nintention(e, go(right)) :- at(lane).\n")
    run = bdi("compare", path, "--exhaustive", "--format", "json")
    assert run.code == 0, run.out + run.err
    assert json.loads(run.out)["disagreements"] == 0


CARRIED = """
#external u.
#external v.
desire(d, 5) :- u.
desire(e, 9) :- v.
intention(d, approach) :- u.
intention(e, kick) :- v, running(approach).
intention(e, wait) :- v.
"""


def test_percept_files_are_one_sequence_the_running_plan_carried(bdi, write) -> None:
    """`compare --percepts` runs its files as consecutive cycles: the second cycle (v) starts
    from the plan the first selected (approach), so `kick` applies; an engine that dropped the
    running plan between files would select `wait` and disagree."""
    from bdi.tools.reference.compare import Comparator, MultiShot

    agent_file = write(CARRIED)
    first, second = write("u.\n", "p1.lp"), write("v.\n", "p2.lp")
    run = bdi("compare", agent_file, "--percepts", first, second, "--format", "json")
    assert run.code == 0 and json.loads(run.out)["disagreements"] == 0, run.out + run.err
    with PrologProcess(REFERENCE_PL) as process:
        comparator = Comparator(compile_agent([agent_file]), process)
        comparator.step(atoms("u."))
        assert str(comparator.next_running) == "approach"
        second_cycle = comparator.step(atoms("v."))
        assert second_cycle.deliberation is not None
        assert str(second_cycle.deliberation.selected.plan) == "kick"  # type: ignore[union-attr]
        assert comparator.result.disagreements == []

        forgetful = Comparator(compile_agent([agent_file]), process)
        for engine in forgetful.engines:  # the engine side forgets the running plan
            if isinstance(engine, MultiShot):
                answer = engine.answer
                engine.answer = lambda p, r, b, answer=answer: answer(p, None, b)  # type: ignore[method-assign]
        forgetful.step(atoms("u."))
        forgetful.step(atoms("v."))
        assert {d.cycle for d in forgetful.result.disagreements} == {2}


# --------------------------------------------------------------------------- the anchors

TOGGLED = """
obj(a;b).
#external losing.
#external near(X) : obj(X).
pressed :- losing.
pressed :- near(a), near(b).
worry(X) :- near(X), pressed.
calm :- not pressed.
desire(hurry, 5) :- pressed.
desire(rest, 1) :- calm.
intention(hurry, go(X)) :- worry(X).
intention(hurry, wait) :- running(go(a)).
intention(rest, sit).
reaction(flee) :- pressed, running(sit).
"""


def _varying_cycles(agent: CompiledAgent, count: int, seed: int) -> list[
        tuple[list[clingo.Symbol], clingo.Symbol | None]]:
    """Sampled percepts whose 0-arity sensed atoms go on for two cycles and off for two, one
    percept in five repeated (an empty delta), the running plan changing one cycle in three."""
    deliberator = Deliberator(agent)
    flags = [a for a in deliberator.sensed if not a.arguments]
    space = PerceptSpace(agent.program, seed, admissible=False)
    rng = random.Random(seed)
    plans = [None, *deliberator.plans]
    cycles: list[tuple[list[clingo.Symbol], clingo.Symbol | None]] = []
    percept: list[clingo.Symbol] = []
    running: clingo.Symbol | None = None
    for i in range(count):
        if not cycles or rng.random() >= 0.2:
            drawn = {a for a in space.sample() or [] if a.arguments}
            percept = sorted(drawn | ({*flags} if (i // 2) % 2 == 0 else set()))
        if rng.random() < 1 / 3:
            running = rng.choice(plans)
        cycles.append((percept, running))
    return cycles


@pytest.mark.parametrize("source", [PAPER, "asp/teams/paper/roles/1-striker.lp", "TOGGLED"])
def test_the_tabled_anchors_give_the_references_cycles(write, source: str) -> None:
    """The benchmarks' anchors (every derived belief tabled; tabled incrementally with the
    percept as a delta) answer every cycle as the reference does, beliefs included, over
    varying percepts with 0-arity sensed atoms turning on and off and the running plan
    changing. Each mode has a process of its own: the reference's abolish_all_tables would
    otherwise clear the incremental tables every cycle and hide what they miss (as
    SWI-Prolog 9.0.4's incremental tabling misses changes of 0-arity dynamic predicates)."""
    path = write(TOGGLED) if source == "TOGGLED" else str(paths.ROOT / source)
    agent = compile_agent([path])
    cycles = _varying_cycles(agent, 60, seed=11)
    assert any(not a.arguments for p, _ in cycles for a in p)
    processes = [PrologProcess() for _ in TABLINGS]
    try:
        loaded = [process.load(agent, t) for process, t in zip(processes, TABLINGS, strict=True)]
        reference, *anchors = loaded
        for n, (percept, running) in enumerate(cycles):
            expected = reference.deliberate(percept, running)
            beliefs = reference.beliefs(percept, running)
            for anchor in anchors:
                assert anchor.deliberate(percept, running) == expected, (anchor.tabling, n)
                assert anchor.beliefs(percept, running) == beliefs, (anchor.tabling, n)
        # and as the benchmarks time them: one request, every cycle in a row
        assert all(len(a.timed_cycles(cycles)) == len(cycles) for a in loaded)
    finally:
        for process in processes:
            process.close()


def test_the_anchors_translate_the_same_clauses() -> None:
    """The modes differ in their directives only (and, incrementally, in the stored form of
    0-arity sensed atoms): the reference's translation is today's."""
    agent = compile_agent([PAPER])
    reference, tabled, incremental = (translate(agent, t) for t in TABLINGS)
    assert translate(agent) == reference
    assert ":- table '@offensiveZone'/2." in tabled
    assert ":- table '@offensiveZone'/2 as incremental." in incremental
    assert ":- dynamic '@pos'/3 as incremental." in incremental
    assert ":- dynamic '#running'/1 as incremental." in incremental
    assert "'@losing/0'('#on')" in incremental and "'@losing/0'" not in tabled

    def clauses(text: str) -> list[str]:
        return [line for line in text.splitlines() if not line.startswith((":-", "%"))]
    assert clauses(tabled) == clauses(reference)
    assert [c.replace("'@losing/0'('#on')", "'@losing'") for c in clauses(incremental)
            if c != "'@losing' :- '@losing/0'('#on')."] == [
        c.replace("'#sensed'('@losing', 0)", "'#sensed'('@losing/0', 1)")
        for c in clauses(reference)]


@pytest.mark.parametrize("tabling", ["tabled", "incremental"])
def test_generated_programs_agree_with_the_anchors(tmp_path: Path, tabling: Tabling) -> None:
    """Random agents (aggregates, recursion, negation, arithmetic) against the ASP engine, with
    an anchor in the reference's place; the agents of one process all of one mode."""
    with PrologProcess() as process:
        result = compare_generated(process, programs=12, cycles=12, seed=2000, folder=tmp_path,
                                   tabling=tabling)
    assert result.cycles == 144
    assert result.disagreements == []
