"""The package works when installed normally, not only from a source checkout: the shipped
`.lp` files and the reference semantics are package data (python/bdi/paths.py)."""

from __future__ import annotations

import json
import site
import subprocess
import sys
from pathlib import Path

from bdi import paths


def test_the_wheel_installed_in_a_fresh_environment_decides(tmp_path: Path) -> None:
    """Build the wheel, install it (without its dependencies, which come from this
    environment's site-packages as a plain path) into a new virtual environment, and run
    `bdi decide` there on the paper's agent, from a folder that is not the checkout."""
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps",
                            "--no-build-isolation", "-w", str(tmp_path / "dist"),
                            str(paths.ROOT)], capture_output=True, text=True, timeout=300)
    assert build.returncode == 0, build.stderr
    (wheel,) = (tmp_path / "dist").glob("bdi_soccer-*.whl")
    fresh = tmp_path / "fresh"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(fresh)], check=True,
                   timeout=120)
    python = fresh / "bin" / "python"
    target = Path(subprocess.run(
        [str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        check=True, capture_output=True, text=True).stdout.strip())
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target",
                    str(target), str(wheel)], check=True, capture_output=True, timeout=300)
    # the dependencies (clingo, numpy, ...) from here, but not this checkout's editable bdi:
    # a path in a .pth file is added as it is, its own .pth files are not run
    (target / "dependencies.pth").write_text("\n".join(site.getsitepackages()) + "\n")
    where = subprocess.run([str(python), "-c", "import bdi, bdi.paths as p; "
                            "print(bdi.__file__); print(p.EXAMPLES_DIR)"],
                           check=True, capture_output=True, text=True, cwd=tmp_path).stdout
    module, examples = where.split()
    assert module.startswith(str(target)) and examples.startswith(str(target)), where
    run = subprocess.run([str(python), "-m", "bdi", "decide", f"{examples}/paper.lp",
                          "--percept", f"{examples}/percepts/example1.lp"],
                         capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout)["selected"]["plan"] == "goto(opPenArea,right)"
