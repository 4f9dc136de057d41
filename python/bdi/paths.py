"""The one place that knows where the project's ``.lp`` files live.

They are package data: ``bdi/asp`` and ``bdi/reference.pl``, found through
``importlib.resources``. In a source checkout those are links to the checkout's own ``asp/`` and
``specs/reference.pl`` (so that paths read as ``asp/...`` there); in an installed package they
are the files themselves.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path


def _package_data(name: str) -> Path:
    found = Path(str(resources.files("bdi") / name)).resolve()
    if not found.exists():
        raise SystemExit(f"bdi is installed without its data ({found} is missing): reinstall "
                         "it from a source checkout or a wheel built from one")
    return found


ASP_DIR = _package_data("asp")
REFERENCE_PL = _package_data("reference.pl")
#: the folder asp/ is in: the checkout's root in a source tree
ROOT = ASP_DIR.parent
ENGINE_ENTRY = ASP_DIR / "engine" / "bdi.lp"
CHECK_PROPERTIES = ASP_DIR / "check" / "properties.lp"
EXECUTIVE_DIR = ASP_DIR / "executive"
SENSORIAL = EXECUTIVE_DIR / "sensorial.lp"
PLAN_LIBRARY = EXECUTIVE_DIR / "plans.lp"
EXAMPLES_DIR = ASP_DIR / "examples"
TEAMS_DIR = ASP_DIR / "teams"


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
