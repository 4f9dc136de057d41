"""Shared helpers: write an agent to a temporary file, compile it, run the CLI in-process."""

from __future__ import annotations

import os
import textwrap
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import clingo
import pytest
from hypothesis import settings

from bdi import paths
from bdi.cli import main
from bdi.compiler import CompiledAgent, Selection, compile_agent

# Property tests: a few seeded cases in `make test`, many random ones in `make soak`.
settings.register_profile("fast", max_examples=25, deadline=None, derandomize=True)
settings.register_profile("soak", max_examples=1000, deadline=None)
settings.load_profile(os.environ.get("BDI_HYPOTHESIS_PROFILE", "fast"))

PAPER = str(paths.EXAMPLES_DIR / "paper.lp")
EXAMPLE1 = str(paths.EXAMPLES_DIR / "percepts" / "example1.lp")


def line_of(path: str, text: str) -> int:
    """The 1-based line of the first line of a file that contains text."""
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            if text in line:
                return number
    raise AssertionError(f"{text!r} not in {path}")


def atoms(text: str) -> list[clingo.Symbol]:
    """'a(1). b.' -> [a(1), b]: a percept written as facts."""
    return [clingo.parse_term(t.strip()) for t in text.split(".") if t.strip()]


@pytest.fixture
def write(tmp_path: Path) -> Callable[[str, str], str]:
    """write(text, name='agent.lp') -> path of a new file holding the dedented text."""

    def _write(text: str, name: str = "agent.lp") -> str:
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text))
        return str(path)

    return _write


@pytest.fixture
def agent(write: Callable[[str, str], str]) -> Callable[..., CompiledAgent]:
    """agent(text, selection=...) -> the compiled agent written in text."""

    def _agent(text: str, selection: Selection = Selection.AGGREGATE) -> CompiledAgent:
        return compile_agent([write(text)], selection)

    return _agent


@dataclass
class Run:
    code: int
    out: str
    err: str


@pytest.fixture
def bdi(capsys: pytest.CaptureFixture[str]) -> Callable[..., Run]:
    """bdi('decide', ...) -> exit code, stdout and stderr of the command, run in-process."""

    def _run(*argv: str) -> Run:
        try:
            code = main(list(argv))
        except SystemExit as exc:  # argparse usage errors
            code = int(exc.code or 0)
        captured = capsys.readouterr()
        return Run(code, captured.out, captured.err)

    return _run
