"""Reading a user's ``.lp`` files: existence, encoding, and the ``#include`` graph.

clingo resolves ``#include "f.lp".`` relative to the including file; it silently skips a file
it has already read. We follow the same resolution, but report a missing file, a directory, a
file that is not UTF-8 text, and an include cycle (a file that includes itself, directly or
through others) as bad input, each with the location of the offending ``#include``.
"""

from __future__ import annotations

import os
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from ..errors import BdiError, Location


@dataclass(frozen=True)
class Include:
    target: str  # as written
    location: Location


_INCLUDE = re.compile(r'#include\s*(?:"((?:[^"\\]|\\.)*)"|<([^>]*)>)\s*\.')


def _code_only(path: str, text: str) -> str:
    """Blank out comments and strings (keeping offsets and newlines) so directives can be found.

    A string that does not end on its line, or a block comment that never ends, is refused
    here: clingo's message about them quotes the rest of the text cut at a byte count, which
    can split a UTF-8 character and make clingo itself fail."""
    out = list(text)
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c == "%":
            if text.startswith("%*", i):
                end = text.find("*%", i + 2)
                if end < 0:
                    raise BdiError.single("syntax", "a block comment %* ... that never ends (*%)",
                                          Location(path, *_position(text, i)))
                end += 2
            else:
                end = text.find("\n", i)
                end = n if end < 0 else end
            for k in range(i, end):
                if out[k] != "\n":
                    out[k] = " "
            i = end
        elif c == '"':
            # keep the quotes of #include "file" so the directive stays recognisable
            k = i + 1
            while k < n and text[k] not in '"\n':
                k += 2 if text[k] == "\\" else 1
            if k >= n or text[k] != '"':
                raise BdiError.single("syntax", "a string that does not end on its line",
                                      Location(path, *_position(text, i)))
            if not text[:i].rstrip().endswith("#include"):
                for j in range(i + 1, min(k, n)):
                    if out[j] != "\n":
                        out[j] = " "
            i = k + 1
        else:
            i += 1
    return "".join(out)


def _position(text: str, offset: int) -> tuple[int, int]:
    line = text.count("\n", 0, offset) + 1
    column = offset - (text.rfind("\n", 0, offset) + 1) + 1
    return line, column


def read_text(path: str, included_from: Location | None = None) -> str:
    """The text of one file, or a BdiError that says why it cannot be read."""
    where = f" (included at {included_from})" if included_from else ""
    p = Path(path)
    if not p.exists():
        raise BdiError.single("read", f"cannot read {path}{where}: no such file", included_from)
    if p.is_dir():
        raise BdiError.single(
            "read", f"cannot read {path}{where}: it is a directory, not a file", included_from
        )
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise BdiError.single(
            "read", f"cannot read {path}{where}: {exc.strerror}", included_from
        ) from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line, column = _position(data[: exc.start].decode("utf-8", "replace"), exc.start)
        raise BdiError.single(
            "read",
            f"{path} is not UTF-8 text (byte 0x{data[exc.start]:02x})",
            Location(path, line, column),
        ) from None


#: clingo's integers are 32-bit and wrap silently past this; deeper nesting has no use in an
#: agent and would only exhaust the stacks of the tools that walk terms
INT_MAX = 2**31 - 1
MAX_NESTING = 100
_INTEGER = re.compile(r"(?<![A-Za-z0-9_'])\d+")


def lexical_problems(path: str, text: str, allow_empty: bool = False) -> None:
    """Refuse, before clingo sees them, what it would misread or choke on: a character outside
    ASCII in code (clingo's names are ASCII; strings and comments may hold any), an integer
    clingo would wrap, nesting deeper than MAX_NESTING, and (unless allowed) a file that holds
    no statement at all."""
    code = _code_only(path, text)
    for offset, c in enumerate(code):
        if ord(c) > 127:
            raise BdiError.single(
                "syntax", f"{c!r} (U+{ord(c):04X}) outside a string or comment: clingo's names "
                          "and operators are ASCII", Location(path, *_position(text, offset)))
    for match in _INTEGER.finditer(code):
        if int(match.group()) > INT_MAX:
            raise BdiError.single(
                "syntax", f"the integer {match.group()} is outside clingo's range "
                          f"(-{INT_MAX + 1} to {INT_MAX}); clingo would wrap it silently",
                Location(path, *_position(text, match.start())))
    depth = 0
    for offset, c in enumerate(code):
        if c in "([{":
            depth += 1
            if depth > MAX_NESTING:
                raise BdiError.single(
                    "syntax", f"nested more than {MAX_NESTING} levels deep",
                    Location(path, *_position(text, offset)))
        elif c in ")]}":
            depth = max(0, depth - 1)
    if not allow_empty and not code.strip():
        raise BdiError.single("read", f"{path} holds no statement: an agent file needs at least "
                                      "one rule, fact or declaration", Location(path, 1, 1))


def includes_of(path: str, text: str) -> list[Include]:
    code = _code_only(path, text)
    found: list[Include] = []
    for match in _INCLUDE.finditer(code):
        line, column = _position(text, match.start())
        target = match.group(1) if match.group(1) is not None else match.group(2)
        if match.group(2) is not None:
            raise BdiError.single(
                "include",
                f"#include <{target}> names a clingo library; agents include files by path",
                Location(path, line, column),
            )
        found.append(Include(target, Location(path, line, column)))
    return found


def resolve_include(including: str, target: str) -> str:
    """The path clingo reads for ``#include "target".`` written in file ``including``."""
    if os.path.isabs(target):
        return target
    beside = os.path.join(os.path.dirname(including), target)
    return os.path.normpath(beside) if os.path.dirname(including) else target


def check_sources(files: Sequence[str], allow_empty: bool = False) -> None:
    """Raise BdiError unless every file and everything it includes can be read, without cycles,
    and passes ``lexical_problems``."""
    if not files:
        raise BdiError.single("read", "no agent file given")
    finished: set[str] = set()

    def visit(path: str, stack: list[tuple[str, Location | None]], at: Location | None) -> None:
        key = os.path.realpath(path)
        if key in (os.path.realpath(p) for p, _ in stack):
            cycle = " -> ".join([p for p, _ in stack] + [path])
            raise BdiError.single("include", f"cyclic #include: {cycle}", at)
        if key in finished:
            return
        text = read_text(path, at)
        lexical_problems(path, text, allow_empty)
        stack.append((path, at))
        for inc in includes_of(path, text):
            visit(resolve_include(path, inc.target), stack, inc.location)
        stack.pop()
        finished.add(key)

    for f in files:
        visit(f, [], None)
