"""The engine agrees with itself: both selection encodings, and multi-shot against fresh grounding.

Random stratified agents (bdi.generate) and random admissible percepts (bdi.space), all seeded.
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest
from clingo import Symbol

from bdi.compiler import CompiledAgent, Selection, compile_agent
from bdi.engine import Deliberator, deliberate_fresh
from bdi.engine.deliberator import REUSED_MODELS
from bdi.tools.generate import generate_agent
from bdi.tools.space import PerceptSpace
from conftest import PAPER


def _agents(tmp_path: Path, seeds: range) -> list[str]:
    files = []
    for seed in seeds:
        path = tmp_path / f"random{seed}.lp"
        path.write_text(generate_agent(seed))
        files.append(str(path))
    return files


def test_selection_encodings_agree_on_1000_random_cases(tmp_path: Path) -> None:
    cases = 0
    seen = {"reaction": 0, "intention": 0, "none": 0}
    for seed, path in zip(range(50), _agents(tmp_path, range(50)), strict=True):
        aggregate = Deliberator(compile_agent([path], Selection.AGGREGATE))
        optimize = Deliberator(compile_agent([path], Selection.OPTIMIZE))
        space = PerceptSpace(aggregate.agent.program, seed)
        plans = [None, *sorted(aggregate.plans)]
        rng = random.Random(seed)
        for _ in range(20):
            percept, running = space.sample(), rng.choice(plans)
            assert percept is not None
            a = aggregate.deliberate(percept, running)
            b = optimize.deliberate(percept, running)
            assert a == b, f"agent seed {seed}, percept {percept}, running {running}"
            cases += 1
            seen["none" if a.selected is None else a.selected.kind] += 1
    assert cases >= 1000
    # the cases exercise every branch of the selection
    assert min(seen.values()) > 50, seen


@pytest.mark.parametrize("selection", list(Selection))
def test_multishot_agrees_with_fresh_grounding_on_long_sequences(tmp_path: Path,
                                                                 selection: Selection) -> None:
    files = [*_agents(tmp_path, range(100, 106)), PAPER]
    for seed, path in enumerate(files):
        agent = compile_agent([path], selection)
        deliberator = Deliberator(agent)
        space = PerceptSpace(agent.program, seed)
        plans = [None, *deliberator.plans]
        rng = random.Random(seed)
        running = None
        for step in range(60):
            if rng.random() < 0.1:  # the executive layer reports the plan ended, or changed
                running = rng.choice(plans)
            percept = space.sample()
            assert percept is not None
            cycle = deliberator.cycle(percept, running)
            fresh = deliberate_fresh(agent, percept, running)
            multishot, running = cycle.deliberation, cycle.running
            assert multishot == fresh, f"{path} step {step}: {percept} running {running}"


def test_multishot_never_grounds_again(tmp_path: Path) -> None:
    """Cycles only solve under assumptions: no grounding, no new atoms, and no external
    assigned (an assignment would update the program: clasp's step transition)."""
    (path,) = _agents(tmp_path, range(7, 8))
    deliberator = Deliberator(compile_agent([path]))
    control = deliberator._control  # the engine's own Control: what a cycle may touch
    atoms_before = len(control.symbolic_atoms)

    def no_update(*args: object, **kwargs: object) -> None:
        raise AssertionError("a cycle changed the program")

    control.ground = no_update  # type: ignore[method-assign]
    control.add = no_update  # type: ignore[method-assign]
    control.assign_external = no_update  # type: ignore[method-assign]
    space = PerceptSpace(deliberator.agent.program, 7)
    running = None
    for _ in range(200):
        running = deliberator.cycle(space.sample() or [], running).running
    assert len(control.symbolic_atoms) <= atoms_before


def _distinct_percepts(agent: CompiledAgent, seed: int, count: int) -> list[list[Symbol]]:
    space = PerceptSpace(agent.program, seed)
    found: dict[frozenset[Symbol], list[Symbol]] = {}
    while len(found) < count:
        percept = space.sample() or []
        found.setdefault(frozenset(percept), percept)
    return list(found.values())


def test_a_cycle_solved_lately_is_reused_and_the_least_recently_used_dropped() -> None:
    """A match's agent solves a percept and running plan once while they stay among its last
    REUSED_MODELS solved cycles, and its deliberation is then that of a fresh grounding; a
    round over more of them than it keeps solves every cycle (least recently used first)."""
    agent = compile_agent([PAPER])
    reusing = Deliberator(agent, reuse_models=True)
    percepts = _distinct_percepts(agent, 11, 8)
    plans = [None, *reusing.plans[:2]]
    rng = random.Random(11)
    pairs = set()
    for _ in range(120):
        percept, running = rng.choice(percepts), rng.choice(plans)
        pairs.add((frozenset(percept), running))
        cycle = reusing.cycle(percept, running)
        assert cycle.deliberation == deliberate_fresh(agent, percept, running)
    assert reusing.stats.solved == len(pairs) < 120
    assert reusing.stats.reused == 120 - len(pairs)

    kept = REUSED_MODELS
    rounds = Deliberator(agent, reuse_models=True)
    many = _distinct_percepts(agent, 12, kept + 1)
    for percept in many * 2:
        rounds.cycle(percept, None)
    assert rounds.stats.solved == 2 * (kept + 1)  # each was dropped just before it came back
    few = Deliberator(agent, reuse_models=True)
    for percept in many[:kept] * 2:
        few.cycle(percept, None)
    assert few.stats.solved == kept  # the second round found every one


def test_assumptions_through_the_public_api_give_the_same_models(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """The array of assumptions handed to clingo's C API directly, and the same assumptions
    through ``Control.solve`` (what another clingo version gets): the same deliberations, and
    the array holds every external, true ones positive."""
    from bdi.engine import assumptions

    agent = compile_agent([PAPER])
    direct = Deliberator(agent)
    monkeypatch.setattr(assumptions, "_DIRECT", False)
    public = Deliberator(agent)
    space = PerceptSpace(agent.program, 5)
    rng = random.Random(5)
    plans = [None, *direct.plans]
    for _ in range(60):
        percept, running = space.sample() or [], rng.choice(plans)
        assert direct.deliberate(percept, running) == public.deliberate(percept, running)
        held = public._assumptions.assumed()
        true = {public.sensed[a] for a in percept}
        if running is not None:
            true.add(public._plans[running])
        assert sorted(lit for lit in held if lit > 0) == sorted(true)
        assert len(held) == len(public.sensed) + len(public.plans)


@pytest.mark.parametrize("rules", [100, 1000])
def test_sampled_percepts_vary_whatever_the_agents_size(tmp_path: Path, rules: int) -> None:
    """Draws from the percept space differ (clasp's phase saving once made every draw of a
    1,000-rule agent the same percept, and the benchmarks replayed one percept)."""
    from bdi.bench.common import synthetic_agent

    agent = compile_agent([synthetic_agent(rules, tmp_path)], ground_limit=None)
    space = PerceptSpace(agent.program, 1, ground_limit=None)
    draws = [tuple(space.sample() or []) for _ in range(30)]
    assert len(set(draws)) >= 25


@pytest.mark.parametrize(("capacity", "by_value"),
                         [(0, False), (2, False), (1 << 16, False), (1 << 16, True)],
                         ids=["no identity", "2 identities", "identities", "symbol values"])
def test_a_percept_is_looked_up_alike_by_identity_and_by_value(capacity: int,
                                                               by_value: bool) -> None:
    """SymbolMap.get_all gives every atom's value whether the object was seen before, is a new
    object equal to a known symbol, or is unknown (None): by the symbols' 64-bit values (the
    pinned clingo), and without them by identity at any capacity of remembered objects, then
    by value."""
    from clingo import Function, Number

    from bdi.symbols import SymbolMap

    known = [Function("see", [Number(i)]) for i in range(4)]
    table = SymbolMap(((sym, 10 + i) for i, sym in enumerate(known)), capacity=capacity)
    assert table._by_rep is not None  # the pinned clingo package has them
    if not by_value:
        table._by_rep = None  # as a clingo package without them
    cases = [
        (known, [10, 11, 12, 13]),  # first seen: by value, then remembered
        (known, [10, 11, 12, 13]),  # the same objects again: by identity (within capacity)
        ([Function("see", [Number(2)]), known[0]], [12, 10]),  # a new equal object
        ([Function("see", [Number(9)]), known[3]], [None, 13]),  # an unknown atom
        ([], []),
    ]
    for percept, expected in cases:
        assert table.get_all(percept) == expected
        assert [table.get(atom) for atom in percept] == expected
    # what it remembers stays within capacity (nothing, by the symbols' values)
    assert len(table._kept) == (0 if by_value else min(capacity, 5))
