"""The layout's rules, checked on the source: data flows one way, and each meaning is written
once (specs/executive.md, "Data flow")."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from bdi import paths

PACKAGE = paths.ROOT / "python" / "bdi"
SIM = paths.ROOT / "sim" / "soccersim"


def modules(folder: Path) -> list[Path]:
    return sorted(folder.rglob("*.py"))


def imported(path: Path) -> set[str]:
    """The modules a file imports, relative imports resolved against its package."""
    tree = ast.parse(path.read_text())
    root = PACKAGE.parent if PACKAGE in path.parents else SIM.parent
    package = ".".join(path.relative_to(root).parts[:-1])
    found: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                found.add(".".join([*base, node.module] if node.module else base))
            elif node.module:
                found.add(node.module)
    return found


def test_nothing_writes_an_attribute_called_running() -> None:
    """The planner manager owns the running plan (it keeps the running Plan object and derives
    the term from it); nothing anywhere assigns a `.running` attribute."""
    offenders = []
    for path in modules(PACKAGE):
        for node in ast.walk(ast.parse(path.read_text())):
            targets = (node.targets if isinstance(node, ast.Assign) else
                       [node.target] if isinstance(node, ast.AnnAssign | ast.AugAssign) else [])
            for target in targets:
                if isinstance(target, ast.Attribute) and target.attr == "running":
                    offenders.append(f"{path.relative_to(paths.ROOT)}:{node.lineno}")
    assert offenders == []


def test_only_the_planner_manager_sets_the_running_plan() -> None:
    setters = [str(p.relative_to(PACKAGE)) for p in modules(PACKAGE)
               if "self._plan = " in p.read_text()]
    assert setters == ["executive/planner.py"]


@pytest.mark.parametrize(("folder", "forbidden"), [
    (PACKAGE / "executive", "bdi.match"),
    (PACKAGE / "executive", "bdi.tools"),
    (PACKAGE / "engine", "bdi.executive"),
    (PACKAGE / "engine", "bdi.match"),
    (PACKAGE / "language", "bdi.engine"),
    (SIM, "bdi"),
])
def test_layers_import_one_way(folder: Path, forbidden: str) -> None:
    offenders = [f"{p.relative_to(paths.ROOT)} imports {m}" for p in modules(folder)
                 for m in imported(p) if m == forbidden or m.startswith(forbidden + ".")]
    assert offenders == []


@pytest.mark.parametrize(("pattern", "home"), [
    (r"ENGINE_ENTRY|select-(aggregate|optimize)\.lp\b",
     ["compiler.py", "paths.py", "tools/mutants.py"]),  # (the mutants name files to change)
    (r'f"[to]\{number|in "to"', ["executive/names.py"]),  # robot names me/tN/oN
    (r"def wrap|math\.remainder|math\.fmod", []),  # angle wrapping: soccersim.frame only
    (r"def (attack_)?direction\(", []),  # team direction: soccersim.frame only
    (r"json\.dumps\(record", ["match/trace.py"]),  # the serialisation of a step
    (r"#include\\s", ["language/sources.py"]),  # the pattern of an include
])
def test_each_meaning_is_written_once(pattern: str, home: list[str]) -> None:
    where = [str(p.relative_to(PACKAGE)) for p in modules(PACKAGE)
             if re.search(pattern, p.read_text())]
    assert where == home


_NAMED_PATH = re.compile(r"(?<![\w/.])((?:asp|python|sim|specs|tests|docs)/[\w./-]*\w)")


DOCUMENTS = [*sorted((paths.ROOT / "specs").glob("*.md")), paths.ROOT / "README.md"]


@pytest.mark.parametrize("document", DOCUMENTS, ids=lambda p: p.name)
def test_every_file_a_document_names_exists(document: Path) -> None:
    missing = sorted({m for m in _NAMED_PATH.findall(document.read_text())
                      if not (paths.ROOT / m).exists()})
    assert missing == []


@pytest.mark.parametrize("spec", sorted((paths.ROOT / "specs").glob("*.md")),
                         ids=lambda p: p.name)
def test_every_spec_names_what_implements_it(spec: Path) -> None:
    assert re.search(r"python/bdi|sim/soccersim|asp/|specs/reference\.pl", spec.read_text())
