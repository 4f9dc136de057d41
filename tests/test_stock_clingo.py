"""`bdi compile` writes plain ASP: the stock clingo application agrees with `bdi decide`."""

from __future__ import annotations

import json
import random
import subprocess
import sys
from pathlib import Path

import clingo
import pytest

from bdi import paths
from bdi.compiler import Selection, compile_agent
from bdi.engine import Deliberator
from bdi.tools.generate import generate_agent
from bdi.tools.space import PerceptSpace
from conftest import EXAMPLE1, PAPER


def stock_clingo(program: Path, percept: Path) -> list[clingo.Symbol]:
    """The atoms of the last (for optimisation: the optimal) answer set the application prints."""
    out = subprocess.run([sys.executable, "-m", "clingo", str(program), str(percept)],
                         capture_output=True, text=True, timeout=60)
    assert "UNSATISFIABLE" not in out.stdout, out.stdout + out.stderr
    assert out.returncode in (0, 10, 30), out.stdout + out.stderr
    lines = out.stdout.splitlines()
    answer = lines[max(i for i, line in enumerate(lines) if line.startswith("Answer:")) + 1]
    return [clingo.parse_term(t) for t in answer.split()]


def selected_atom(deliberator: Deliberator, percept, running) -> str | None:
    d = deliberator.deliberate(percept, running)
    if d.selected is None:
        return None
    imp = "none" if d.selected.importance is None else d.selected.importance
    return f"selected({d.selected.plan},{imp},{d.selected.rule})"


@pytest.mark.parametrize("selection", list(Selection))
def test_paper_example_through_the_stock_application(bdi, tmp_path: Path,
                                                     selection: Selection) -> None:
    out = tmp_path / "paper.lp"
    run = bdi("compile", PAPER, "--selection", selection.value, "-o", str(out))
    assert run.code == 0, run.err
    shown = stock_clingo(out, Path(EXAMPLE1))
    decided = json.loads(bdi("decide", PAPER, "--percept", EXAMPLE1).out)
    assert [str(s) for s in shown if s.name == "selected"] == [
        f"selected({decided['selected']['plan']},{decided['selected']['importance']},3)"]
    justified = sorted(str(s) for s in shown if s.name == "justified")
    assert justified == ["justified(attack,15)", "justified(defend,5)"]


@pytest.mark.parametrize("selection", list(Selection))
def test_random_agents_through_the_stock_application(tmp_path: Path,
                                                     selection: Selection) -> None:
    checked = 0
    for seed in range(6):
        source = tmp_path / f"agent{seed}.lp"
        source.write_text(generate_agent(seed))
        agent = compile_agent([str(source)], selection)
        program = tmp_path / f"compiled{seed}.lp"
        program.write_text(agent.to_text())
        deliberator = Deliberator(agent)
        space = PerceptSpace(agent.program, seed)
        rng = random.Random(seed)
        for case in range(4):
            percept = space.sample() or []
            running = rng.choice([None, *sorted(deliberator.plans)])
            facts = [f"{a}." for a in percept] + ([f"running({running})."] if running else [])
            percept_file = tmp_path / f"percept{seed}_{case}.lp"
            percept_file.write_text("\n".join(facts) + "\n")
            shown = [str(s) for s in stock_clingo(program, percept_file) if s.name == "selected"]
            expected = selected_atom(deliberator, percept, running)
            assert shown == ([] if expected is None else [expected]), (seed, facts)
            checked += 1
    assert checked == 24


def test_compiled_program_is_self_contained(tmp_path: Path) -> None:
    """The written program does not #include the engine: it runs from any folder."""
    text = compile_agent([PAPER]).to_text()
    assert "#include" not in text.replace("% ---- ", "")
    for name in ("justified.lp", "applicable.lp", "select-aggregate.lp"):
        assert (paths.ENGINE_ENTRY.parent / name).read_text().splitlines()[2] in text


@pytest.mark.parametrize("selection", list(Selection))
def test_an_inadmissible_percept_leaves_the_compiled_program_without_a_model(
        bdi, tmp_path: Path, selection: Selection) -> None:
    """Two ball holders: the constraint of admissible perceptions holds as written for stock
    clingo, which has no answer set (specs/language.md)."""
    out = tmp_path / "paper.lp"
    assert bdi("compile", PAPER, "--selection", selection.value, "-o", str(out)).code == 0
    percept = tmp_path / "two-holders.lp"
    percept.write_text("hasBall(me). hasBall(y1). pos(middle, left, me).\n")
    run = subprocess.run([sys.executable, "-m", "clingo", str(out), str(percept)],
                         capture_output=True, text=True, timeout=60)
    assert "UNSATISFIABLE" in run.stdout and "Answer:" not in run.stdout, run.stdout
