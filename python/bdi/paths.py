"""The one place that knows where the project's ``.lp`` files live."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
ASP_DIR = ROOT / "asp"
ENGINE_ENTRY = ASP_DIR / "engine" / "bdi.lp"
CHECK_PROPERTIES = ASP_DIR / "check" / "properties.lp"
EXECUTIVE_DIR = ASP_DIR / "executive"
SENSORIAL = EXECUTIVE_DIR / "sensorial.lp"
PLAN_LIBRARY = EXECUTIVE_DIR / "plans.lp"
EXAMPLES_DIR = ASP_DIR / "examples"
TEAMS_DIR = ASP_DIR / "teams"
REFERENCE_PL = ROOT / "specs" / "reference.pl"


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
