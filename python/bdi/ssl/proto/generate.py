"""Regenerate the Python code of the SSL protocol definitions.

    python -m bdi.ssl.proto.generate          # rewrite every *_pb2.py / *_pb2.pyi here
    python -m bdi.ssl.proto.generate --check  # exit 1 if the committed code is out of date

The ``.proto`` files sit in ``python/bdi/ssl/proto/`` and import each other as
``bdi/ssl/proto/<name>.proto``; protoc runs with ``python/`` as its import root, so the generated
modules import each other as ``bdi.ssl.proto.<name>_pb2`` and need no post-processing. The
well-known types (``google/protobuf/any.proto``) come from the include folder that grpcio-tools
ships. Code generation needs grpcio-tools (a development dependency); the generated code needs only
the protobuf runtime.
"""

from __future__ import annotations

import argparse
import filecmp
import importlib
import shutil
import sys
import tempfile
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
IMPORT_ROOT = HERE.parents[2]  # python/: the .proto files are bdi/ssl/proto/*.proto below it
GENERATED_SUFFIXES = ("_pb2.py", "_pb2.pyi")
# The versions the committed code was generated with (README.md says why these).
GRPCIO_TOOLS_VERSION = "1.81.1"


def proto_files() -> list[Path]:
    """Every definition, as protoc names it: relative to the import root."""
    return sorted(p.relative_to(IMPORT_ROOT) for p in HERE.glob("*.proto"))


def generated_files(folder: Path) -> list[Path]:
    return sorted(p for p in folder.iterdir() if p.name.endswith(GENERATED_SUFFIXES))


def run_protoc(out: Path) -> None:
    """Generate the code of every definition into ``out`` (as out/bdi/ssl/proto/*)."""
    protoc: Any = importlib.import_module("grpc_tools.protoc")
    tools: Any = importlib.import_module("grpc_tools")
    well_known = Path(tools.__file__).resolve().parent / "_proto"
    args = [
        "grpc_tools.protoc",
        f"--proto_path={IMPORT_ROOT}",
        f"--proto_path={well_known}",
        f"--python_out={out}",
        f"--pyi_out={out}",
        *(str(p) for p in proto_files()),
    ]
    code = int(protoc.main(args))
    if code != 0:
        raise SystemExit(f"protoc failed with exit code {code}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m bdi.ssl.proto.generate",
        description="Regenerate the Python code of the SSL protocol definitions.")
    parser.add_argument("--check", action="store_true",
                        help="only compare: exit 1 if regenerating would change any file")
    options = parser.parse_args(argv)

    from importlib.metadata import version

    tools_version = version("grpcio-tools")
    if tools_version != GRPCIO_TOOLS_VERSION:
        print(f"note: grpcio-tools {tools_version} is installed; the committed code was "
              f"generated with {GRPCIO_TOOLS_VERSION}", file=sys.stderr)

    with tempfile.TemporaryDirectory() as scratch:
        run_protoc(Path(scratch))
        fresh_folder = Path(scratch) / HERE.relative_to(IMPORT_ROOT)
        fresh = {p.name: p for p in generated_files(fresh_folder)}
        current = {p.name: p for p in generated_files(HERE)}
        changed = sorted(name for name in fresh.keys() | current.keys()
                         if name not in fresh or name not in current
                         or not filecmp.cmp(fresh[name], current[name], shallow=False))
        if options.check:
            for name in changed:
                print(f"out of date: {HERE / name}", file=sys.stderr)
            return 1 if changed else 0
        for name in changed:
            if name in fresh:
                shutil.copyfile(fresh[name], HERE / name)
            else:
                (HERE / name).unlink()  # its .proto file is gone
        print(f"{len(fresh)} files generated from {len(proto_files())} definitions, "
              f"{len(changed)} changed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
