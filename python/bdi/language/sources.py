"""Reading a user's ``.lp`` files: existence, encoding, and the ``#include`` graph.

clingo resolves ``#include "f.lp".`` relative to the including file; it silently skips a file
it has already read. We follow the same resolution, but report a missing file, a directory, a
file that is not UTF-8 text, and an include cycle (a file that includes itself, directly or
through others) as bad input, each with the location of the offending ``#include``.
"""

from __future__ import annotations

import hashlib
import os
import re
import stat
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from ..errors import BdiError, Location


@dataclass(frozen=True)
class Include:
    target: str  # as written
    location: Location


_INCLUDE = re.compile(r'#include\s*(?:"((?:[^"\\]|\\.)*)"|<([^>]*)>)\s*\.')


def code_only(path: str, text: str) -> str:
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


#: The largest file any command reads as rules, percepts or a plan library: far above any
#: rule base (the shipped agents are a few KiB), far below what would exhaust memory.
MAX_FILE_BYTES = 8 * 1024 * 1024


def regular_file(path: str, what: str = "", included_from: Location | None = None) -> Path:
    """``path`` as a regular file of at most MAX_FILE_BYTES, or a BdiError saying why not (a
    directory, a device such as /dev/zero, a FIFO, a missing or huge file)."""
    where = f" (included at {included_from})" if included_from else ""
    name = f"{what} {path}" if what else path
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise BdiError.single("read", f"cannot read {name}{where}: no such file",
                              included_from) from None
    except OSError as exc:
        raise BdiError.single("read", f"cannot read {name}{where}: {exc.strerror}",
                              included_from) from None
    if stat.S_ISDIR(info.st_mode):
        raise BdiError.single(
            "read", f"cannot read {name}{where}: it is a directory, not a file", included_from)
    if not stat.S_ISREG(info.st_mode):
        raise BdiError.single(
            "read", f"cannot read {name}{where}: it is not a regular file (a device, a FIFO or "
                    "a socket: its content has no end or changes)", included_from)
    if info.st_size > MAX_FILE_BYTES:
        raise BdiError.single(
            "read", f"cannot read {name}{where}: {info.st_size:,} bytes, more than the "
                    f"{MAX_FILE_BYTES:,} a file may have", included_from)
    return Path(path)


def read_text(path: str, included_from: Location | None = None) -> str:
    """The text of one file, or a BdiError that says why it cannot be read."""
    where = f" (included at {included_from})" if included_from else ""
    p = regular_file(path, included_from=included_from)
    try:
        with p.open("rb") as f:
            data = f.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise BdiError.single(
            "read", f"cannot read {path}{where}: {exc.strerror}", included_from
        ) from None
    if len(data) > MAX_FILE_BYTES:  # it grew since it was looked at
        raise BdiError.single("read", f"cannot read {path}{where}: more than "
                                      f"{MAX_FILE_BYTES:,} bytes", included_from)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line, column = _position(data[: exc.start].decode("utf-8", "replace"), exc.start)
        raise BdiError.single(
            "read",
            f"{path} is not UTF-8 text (byte 0x{data[exc.start]:02x})",
            Location(path, line, column),
        ) from None


#: clingo's integers are 32-bit and wrap silently past this.
INT_MAX = 2**31 - 1
#: How deep a term may nest, counting brackets and operators (``1+1+...`` is as deep as it has
#: operators). Measured: clingo's parser and grounder crash (SIGSEGV, an exhausted stack) past
#: about 16,700 levels; this project's own term walkers (Python's recursion limit) past about
#: 300; no agent has a use for more than a few.
MAX_DEPTH = 100
_INTEGER = re.compile(r"(?<![A-Za-z0-9_'])(0[xX][0-9A-Fa-f]+|0[oO][0-7]+|0[bB][01]+|\d+)")
_OPERATORS = set("+-*/\\&?^~")
_SEPARATORS = set(",;:=<>!|")


def _integer_value(literal: str) -> int:
    prefix = literal[:2].lower()
    base = {"0x": 16, "0o": 8, "0b": 2}.get(prefix)
    return int(literal[2:], base) if base else int(literal)


def _depth_problem(path: str, text: str, code: str) -> None:
    """Refuse a term nested more than MAX_DEPTH levels: each open bracket is a level, and so is
    each operator since the last separator at its bracket's level."""
    chains = [0]  # operators since the last separator, per open bracket
    n = len(code)
    i = 0
    while i < n:
        c = code[i]
        deeper = False
        if c in "([{":
            chains.append(0)
            deeper = True
        elif c in ")]}":
            if len(chains) > 1:
                chains.pop()
        elif c in _SEPARATORS or (c == "." and not code.startswith("..", i) and
                                  not code.startswith("..", i - 1)):
            chains[-1] = 0
            if code.startswith(":-", i) or code.startswith(":~", i):
                i += 1
        elif c in _OPERATORS or code.startswith("..", i):
            chains[-1] += 1
            deeper = True
            if code.startswith("**", i) or code.startswith("..", i):
                i += 1
        if deeper and len(chains) - 1 + sum(chains) > MAX_DEPTH:
            raise BdiError.single(
                "syntax", f"a term nested more than {MAX_DEPTH} levels deep (counting brackets "
                          "and operators); clingo and the tools that walk terms would exhaust "
                          "their stacks", Location(path, *_position(text, i)))
        i += 1


def lexical_problems(path: str, text: str, allow_empty: bool = False) -> None:
    """Refuse, before clingo sees them, what it would misread or choke on: a character outside
    ASCII in code (clingo's names are ASCII; strings and comments may hold any), an integer
    literal clingo would wrap (decimal, hexadecimal, octal or binary), a term nested deeper than
    MAX_DEPTH, and (unless allowed) a file that holds no statement at all."""
    code = code_only(path, text)
    for offset, c in enumerate(code):
        if ord(c) > 127:
            raise BdiError.single(
                "syntax", f"{c!r} (U+{ord(c):04X}) outside a string or comment: clingo's names "
                          "and operators are ASCII", Location(path, *_position(text, offset)))
    for match in _INTEGER.finditer(code):
        if _integer_value(match.group()) > INT_MAX:
            raise BdiError.single(
                "syntax", f"the integer {match.group()} is outside clingo's range "
                          f"(-{INT_MAX + 1} to {INT_MAX}); clingo would wrap it silently",
                Location(path, *_position(text, match.start())))
    _depth_problem(path, text, code)
    if not allow_empty and not code.strip():
        raise BdiError.single("read", f"{path} holds no statement: an agent file needs at least "
                                      "one rule, fact or declaration", Location(path, 1, 1))


def includes_of(path: str, text: str) -> list[Include]:
    code = code_only(path, text)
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


def check_sources(files: Sequence[str], allow_empty: bool = False) -> list[str]:
    """Every file read, the given ones and everything they include, in the order they are
    read; raise BdiError unless each can be read, without cycles, and passes
    ``lexical_problems``."""
    if not files:
        raise BdiError.single("read", "no agent file given")
    finished: set[str] = set()
    read: list[str] = []

    def visit(path: str, stack: list[tuple[str, Location | None]], at: Location | None) -> None:
        key = os.path.realpath(path)
        if key in (os.path.realpath(p) for p, _ in stack):
            cycle = " -> ".join([p for p, _ in stack] + [path])
            raise BdiError.single("include", f"cyclic #include: {cycle}", at)
        if key in finished:
            return
        text = read_text(path, at)
        lexical_problems(path, text, allow_empty)
        read.append(path)
        stack.append((path, at))
        for inc in includes_of(path, text):
            visit(resolve_include(path, inc.target), stack, inc.location)
        stack.pop()
        finished.add(key)

    for f in files:
        visit(f, [], None)
    return read


def content_hash(path: str) -> str:
    """The SHA-256 of a file's bytes, as traces record the rule files they were played with
    (``missing`` for a file that cannot be read)."""
    try:
        return hashlib.sha256(regular_file(path).read_bytes()).hexdigest()
    except BdiError:
        return "missing"
