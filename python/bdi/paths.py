"""The one place that knows where the project's ``.lp`` files live."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
ASP_DIR = ROOT / "asp"
ENGINE_DIR = ASP_DIR / "engine"
ENGINE_ENTRY = ENGINE_DIR / "bdi.lp"
EXAMPLES_DIR = ASP_DIR / "examples"
TEAMS_DIR = ASP_DIR / "teams"


def selection_file(selection: str) -> Path:
    return ENGINE_DIR / f"select-{selection}.lp"
