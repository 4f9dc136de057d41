"""The one place that knows where the project's ``.lp`` files live."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
ASP_DIR = ROOT / "asp"
ENGINE_DIR = ASP_DIR / "engine"
ENGINE_ENTRY = ENGINE_DIR / "bdi.lp"
ENGINE_OUTPUT = ENGINE_DIR / "show.lp"
EXAMPLES_DIR = ASP_DIR / "examples"
TEAMS_DIR = ASP_DIR / "teams"


def selection_file(selection: str) -> Path:
    return ENGINE_DIR / f"select-{selection}.lp"


def shipped_agents() -> list[Path]:
    """Every agent the project ships: the paper's, and each role of each team
    (``asp/teams/<team>/roles/<role>.lp``, which include the team's shared files)."""
    return [EXAMPLES_DIR / "paper.lp", *sorted(TEAMS_DIR.glob("*/roles/*.lp"))]


if __name__ == "__main__":
    import sys

    if sys.argv[1:] != ["agents"]:
        raise SystemExit("usage: python -m bdi.paths agents")
    for agent in shipped_agents():
        print(agent.relative_to(ROOT))
