"""Every definition of section 4, on tables of small cases (each run under both selections).

A case is an agent, a percept (and a running plan), and what the definition says must come out.
"""

from __future__ import annotations

from dataclasses import dataclass

import clingo
import pytest

from bdi.compiler import Selection
from bdi.engine import Deliberator
from bdi.engine.ground import ground
from bdi.engine.solve import BeliefReader
from conftest import atoms

HEADER = """
obj(a;b;c).
#external s(X) : obj(X).
#external t(X) : obj(X).
#external u.
#external v.
"""


@dataclass(frozen=True)
class Case:
    name: str
    rules: str
    percept: str = ""
    running: str | None = None

    @property
    def program(self) -> str:
        return HEADER + self.rules


def run(agent, case: Case, selection: Selection = Selection.AGGREGATE, beliefs: bool = False):
    deliberator = Deliberator(agent(case.program, selection))
    running = clingo.parse_term(case.running) if case.running else None
    return deliberator.deliberate(atoms(case.percept), running, with_beliefs=beliefs)


# --------------------------------------------------------------------------- Def. 2

BELIEFS = [
    # (case, atoms that are actual beliefs, atoms that are not)
    (Case("sensed and strict", "p(X) :- s(X).", "s(a)."), ["s(a)", "obj(b)", "p(a)"], ["p(b)"]),
    (Case("negation as failure", "q(X) :- obj(X), not s(X).", "s(a)."),
     ["q(b)", "q(c)"], ["q(a)"]),
    (Case("recursion", "#external e(X,Y) : obj(X), obj(Y).\n"
                       "r(X,Y) :- e(X,Y).\nr(X,Z) :- r(X,Y), e(Y,Z).", "e(a,b). e(b,c)."),
     ["r(a,b)", "r(b,c)", "r(a,c)"], ["r(c,a)", "r(a,a)"]),
    (Case("strata, empty percept", "p :- not q.\nq :- s(a)."), ["p"], ["q"]),
    (Case("strata, q perceived", "p :- not q.\nq :- s(a).", "s(a)."), ["q"], ["p"]),
    (Case("arithmetic", "#external val(N) : N = 1..3.\nbig(N) :- val(N), N > 2.\n"
                        "next(M) :- val(N), M = N + 1.", "val(3)."), ["big(3)", "next(4)"],
     ["big(2)"]),
    (Case("unperceived externals are false", "p :- u.", "v."), ["v"], ["u", "p"]),
]


@pytest.mark.parametrize(("case", "holds", "fails"), BELIEFS, ids=[c[0].name for c in BELIEFS])
def test_def2_actual_beliefs(agent, case: Case, holds: list[str], fails: list[str]) -> None:
    beliefs = {str(b) for b in run(agent, case, beliefs=True).beliefs or ()}
    assert set(holds) <= beliefs
    assert not set(fails) & beliefs


@pytest.mark.parametrize(("case", "holds", "fails"), BELIEFS, ids=[c[0].name for c in BELIEFS])
@pytest.mark.parametrize("facts", [True, False], ids=["with facts", "without facts"])
def test_the_belief_reader_reads_what_clingo_lists(agent, case: Case, holds: list[str],
                                                   fails: list[str], facts: bool) -> None:
    """The engine reads beliefs from clingo's array of symbol values; through the public
    symbols the same atoms come out, sorted, the encoding's own left out (and the strict
    facts, when asked)."""
    compiled = agent(case.program, Selection.AGGREGATE)
    control, _ = ground(compiled, facts="".join(f"{a}." for a in atoms(case.percept)))
    reader = BeliefReader(control, facts)
    read: list[tuple[tuple[clingo.Symbol, ...], tuple[clingo.Symbol, ...], set[str]]] = []
    control.solve(on_model=lambda m: read.append(
        (reader.read(m), reader.read_symbols(m.symbols(atoms=True)),
         {str(a) for a in m.symbols(atoms=True)})))
    ((fast, public, everything),) = read
    assert fast == public == tuple(sorted(set(fast)))
    strict = {str(a.symbol) for a in control.symbolic_atoms if a.is_fact}
    expected = {a for a in everything if not a.startswith(("_", "running("))}
    expected -= set() if facts else strict
    assert {str(b) for b in fast} == expected and set(holds) - strict <= expected


# --------------------------------------------------------------------------- Def. 4

JUSTIFIED = [
    (Case("one rule", "desire(d, 5) :- u.", "u."), [("d", 5)]),
    (Case("not justified", "desire(d, 5) :- u.", ""), []),
    (Case("highest importance kept", "desire(d, 5) :- u.\ndesire(d, 9) :- v.\n"
                                     "desire(d, 7) :- u.", "u. v."), [("d", 9)]),
    (Case("restriction (not c)", "desire(d, 5) :- not u.", ""), [("d", 5)]),
    (Case("restriction violated", "desire(d, 5) :- not u.", "u."), []),
    (Case("desire with arguments", "desire(mark(X), 10) :- s(X).", "s(a). s(b)."),
     [("mark(a)", 10), ("mark(b)", 10)]),
    (Case("maximum per instance", "desire(mark(X), 10) :- s(X).\ndesire(mark(X), 3) :- t(X).",
          "s(a). t(a). t(b)."), [("mark(a)", 10), ("mark(b)", 3)]),
    (Case("negative importance", "desire(d, -3) :- u.", "u."), [("d", -3)]),
    (Case("importance from #const", "#const high = 42.\ndesire(d, high) :- u.", "u."),
     [("d", 42)]),
    (Case("sorted by desire", "desire(z, 1) :- u.\ndesire(a, 2) :- u.\ndesire(m(b), 3) :- u.",
          "u."), [("a", 2), ("m(b)", 3), ("z", 1)]),
]


@pytest.mark.parametrize(("case", "expected"), JUSTIFIED, ids=[c[0].name for c in JUSTIFIED])
@pytest.mark.parametrize("selection", list(Selection))
def test_def4_justified_desires(agent, case: Case, expected, selection: Selection) -> None:
    got = [(str(j.desire), j.importance) for j in run(agent, case, selection).justified]
    assert got == expected


# --------------------------------------------------------------------------- Def. 6

APPLICABLE = [
    (Case("guard and desire hold", "desire(d, 5) :- u.\nintention(d, go) :- v.", "u. v."),
     [("go", 5, 1)]),
    (Case("desire not justified", "desire(d, 5) :- u.\nintention(d, go) :- v.", "v."), []),
    (Case("guard fails", "desire(d, 5) :- u.\nintention(d, go) :- v.", "u."), []),
    (Case("guard restriction", "desire(d, 5) :- u.\nintention(d, go) :- not v.", "u. v."), []),
    (Case("running plan matches", "desire(d, 5) :- u.\nintention(d, go) :- v.\n"
                                  "intention(d, kick) :- running(go).", "u.", "go"),
     [("kick", 5, 2)]),
    (Case("running plan differs", "desire(d, 5) :- u.\nintention(d, go) :- v.\n"
                                  "intention(d, kick) :- running(go).", "u.", "kick"), []),
    (Case("no running plan", "desire(d, 5) :- u.\nintention(d, go) :- v.\n"
                             "intention(d, kick) :- running(go).", "u."), []),
    (Case("running precondition binds", "desire(d, 5) :- u.\nintention(d, to(X)) :- s(X).\n"
                                        "intention(d, at(X)) :- running(to(X)).", "u.", "to(b)"),
     [("at(b)", 5, 2)]),
    (Case("plan instances from the guard", "desire(d, 5) :- u.\nintention(d, go(X)) :- s(X).",
          "u. s(c). s(a)."), [("go(a)", 5, 1), ("go(c)", 5, 1)]),
    (Case("desire binds the plan", "desire(mark(X), 10) :- s(X).\n"
                                   "intention(mark(X), goto(X)) :- u.", "s(a). s(b). u."),
     [("goto(a)", 10, 1), ("goto(b)", 10, 1)]),
    (Case("one entry per (plan, importance)",
          "desire(mark(X), 10) :- s(X).\ndesire(mark(X), 3) :- t(X).\n"
          "intention(mark(X), wait) :- obj(X).", "s(a). t(b)."),
     [("wait", 3, 1), ("wait", 10, 1)]),
    (Case("importance of the justified desire", "desire(d, 5) :- u.\ndesire(d, 8) :- v.\n"
                                                "intention(d, go) :- u.", "u. v."),
     [("go", 8, 1)]),
    (Case("rule order in the output", "desire(d, 5) :- u.\ndesire(e, 9) :- u.\n"
                                      "intention(e, b) :- u.\nintention(d, a) :- u.", "u."),
     [("b", 9, 1), ("a", 5, 2)]),
]


@pytest.mark.parametrize(("case", "expected"), APPLICABLE, ids=[c[0].name for c in APPLICABLE])
@pytest.mark.parametrize("selection", list(Selection))
def test_def6_applicable_intentions(agent, case: Case, expected, selection: Selection) -> None:
    got = [(str(a.plan), a.importance, a.rule) for a in run(agent, case, selection).applicable]
    assert sorted(got) == sorted(expected)
    assert [a[2] for a in got] == sorted(a[2] for a in got)  # rule order


# --------------------------------------------------------------------------- selection

SELECTION = [
    (Case("highest importance", "desire(d, 5) :- u.\ndesire(e, 9) :- u.\n"
                                "intention(d, a) :- u.\nintention(e, b) :- u.", "u."),
     ("b", 9, 2)),
    (Case("tie to the earliest rule", "desire(d, 5) :- u.\ndesire(e, 5) :- u.\n"
                                      "intention(e, b) :- u.\nintention(d, a) :- u.", "u."),
     ("b", 5, 1)),
    (Case("instances tie to the smallest plan", "desire(d, 5) :- u.\n"
                                                "intention(d, go(X)) :- s(X).", "u. s(c). s(b)."),
     ("go(b)", 5, 1)),
    (Case("numbers before names in term order", "#external n(X) : X = 1..3.\n"
          "desire(d, 5) :- u.\nintention(d, go(X)) :- n(X).\nintention(d, go(X)) :- s(X).",
          "u. n(3). n(2). s(a)."), ("go(2)", 5, 1)),
    (Case("reactive rule first", "desire(d, 50) :- u.\nintention(d, a) :- u.\n"
                                 "reaction(flee) :- v.", "u. v."), ("flee", None, 2)),
    (Case("first reactive rule in order", "reaction(r1) :- u.\nreaction(r2) :- v.",
          "u. v."), ("r1", None, 1)),
    (Case("reactive instances tie to the smallest plan", "reaction(flee(X)) :- s(X).",
          "s(c). s(b)."), ("flee(b)", None, 1)),
    (Case("reactive rule reads the running plan", "desire(d, 5) :- u.\nintention(d, a) :- u.\n"
                                                  "reaction(stop) :- running(a).", "u.", "a"),
     ("stop", None, 2)),
    (Case("reactive rule not applicable", "desire(d, 5) :- u.\nintention(d, a) :- u.\n"
                                          "reaction(flee) :- v.", "u."), ("a", 5, 1)),
    (Case("nothing applies", "desire(d, 5) :- u.\nintention(d, a) :- v.", "u."), None),
    (Case("no desire justified", "desire(d, 5) :- u.\nintention(d, a) :- v.", "v."), None),
    (Case("importance beats a reaction-free earlier rule", "desire(d, 1) :- u.\n"
          "desire(e, 2) :- u.\nintention(d, a) :- u.\nintention(e, b(X)) :- s(X).\n"
          "intention(e, c) :- u.", "u. s(a)."), ("b(a)", 2, 2)),
]


@pytest.mark.parametrize(("case", "expected"), SELECTION, ids=[c[0].name for c in SELECTION])
@pytest.mark.parametrize("selection", list(Selection))
def test_selection(agent, case: Case, expected, selection: Selection) -> None:
    selected = run(agent, case, selection).selected
    got = None if selected is None else (str(selected.plan), selected.importance, selected.rule)
    assert got == expected
    if selected is not None:
        assert selected.kind == ("reaction" if expected[1] is None else "intention")


CANDIDATES = [
    # (case, the candidates of the aggregate selection in their order: (rule, plan, importance))
    (Case("reactions first, then importance, rule, plan",
          "desire(d, 1) :- u.\ndesire(e, 5).\nintention(d, p(2)) :- u.\n"
          "intention(d, p(1)) :- v.\nintention(e, q(X)) :- s(X).\nreaction(r(X)) :- t(X), u."),
     [(4, "r(a)", "none"), (4, "r(b)", "none"), (4, "r(c)", "none"), (3, "q(a)", "5"),
      (3, "q(b)", "5"), (3, "q(c)", "5"), (1, "p(2)", "1"), (2, "p(1)", "1")]),
    (Case("a desire that is never justified has no candidate",
          "#defined never/0.\ndesire(d, 1) :- never.\ndesire(e, 2) :- u.\n"
          "intention(d, a) :- u.\nintention(e, b) :- u."), [(2, "b", "2")]),
    (Case("one plan at each importance its desire can have",
          "desire(d, 1) :- u.\ndesire(d, 3) :- v.\nintention(d, a) :- u."),
     [(1, "a", "3"), (1, "a", "1")]),
    (Case("a running-plan precondition over the plans a rule proposes",
          "desire(d, 1) :- u.\nintention(d, a) :- u.\nintention(d, b) :- running(a)."),
     [(1, "a", "1"), (2, "b", "1")]),
    (Case("nothing can apply", "#defined never/0.\nintention(d, a) :- never."), []),
]


@pytest.mark.parametrize(("case", "expected"), CANDIDATES, ids=[c[0].name for c in CANDIDATES])
def test_the_candidates_of_step_5_in_selection_order(agent, case: Case, expected) -> None:
    compiled = agent(case.program)
    facts = clingo.Control()
    facts.add("base", [], compiled.candidates)
    facts.ground([("base", [])])
    found = sorted((a.symbol.arguments for a in facts.symbolic_atoms.by_signature("_candidate", 4)),
                   key=lambda arguments: arguments[0].number)
    assert [n.number for n, *_ in found] == list(range(1, len(expected) + 1))
    assert [(r.number, str(p), str(i)) for _, r, p, i in found] == expected
    assert agent(case.program, Selection.OPTIMIZE).candidates == ""


# --------------------------------------------------------------------------- the cycle

CYCLE_AGENT = HEADER + """
desire(d, 5) :- u.
desire(e, 9) :- v.
intention(d, a) :- u.
intention(e, b) :- v.
"""

# (percept of each cycle, (running, sent) after each cycle)
CYCLES = [
    ("send, then do not resend the running plan", ["u.", "u."], [("a", True), ("a", False)]),
    ("a new plan is sent", ["u.", "u. v."], [("a", True), ("b", True)]),
    ("nothing selected keeps the running plan", ["u.", "", "u."],
     [("a", True), ("a", False), ("a", False)]),
    ("nothing ever selected", ["", ""], [(None, False), (None, False)]),
]


@pytest.mark.parametrize(("name", "percepts", "expected"), CYCLES, ids=[c[0] for c in CYCLES])
def test_deliberative_cycle(agent, name, percepts, expected) -> None:
    deliberator = Deliberator(agent(CYCLE_AGENT))
    got = []
    running = None
    for number, percept in enumerate(percepts, 1):
        cycle = deliberator.cycle(atoms(percept), running)
        running = cycle.running
        assert cycle.number == number
        got.append((None if cycle.running is None else str(cycle.running), cycle.sent))
    assert got == expected


def test_cycle_reads_the_running_plan_it_set(agent) -> None:
    """Step 6 sets the running plan; the next cycle's running-plan precondition sees it."""
    deliberator = Deliberator(agent(HEADER + """
desire(d, 5) :- u.
desire(e, 9) :- u.
intention(d, approach) :- u.
intention(e, kick) :- running(approach).
"""))
    plans, running = [], None
    for _ in range(4):
        running = deliberator.cycle(atoms("u."), running).running
        plans.append(str(running))
    assert plans == ["approach", "kick", "approach", "kick"]
