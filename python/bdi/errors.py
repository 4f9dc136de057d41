"""Diagnostics: what the tools say about a user's files, and the error that carries them.

Every message a user sees names a place (``path:line:col``) when one exists. Bad input is
reported by raising :class:`BdiError`; the command-line layer prints its diagnostics on stderr
and exits with code 2, never with a traceback.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable
from dataclasses import dataclass
from enum import StrEnum


def display_path(path: str) -> str:
    """A path as users should read it: files reached through ``#include "../x.lp"`` come out of
    clingo as ``dir/../x.lp``; those are normalised, any other path is kept as given."""
    if "/../" in path or "/./" in path:
        return os.path.normpath(path)
    return path


@dataclass(frozen=True, order=True)
class Location:
    """A position in a user's file: the path as given, 1-based line and column."""

    path: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.path}:{self.line}:{self.column}"

    @property
    def rule_ref(self) -> str:
        """How deliberation output names a rule: ``path:line:col``, as every message does."""
        return str(self)


class Severity(StrEnum):
    ERROR = "error"
    WARNING = "warning"


@dataclass(frozen=True)
class Diagnostic:
    """One finding about a user's input. ``code`` is a stable identifier (specs/checks.md)."""

    severity: Severity
    code: str
    message: str
    location: Location | None = None
    path: str | None = None  # a file without a line, e.g. a file that cannot be read

    def render(self, with_code: bool = False) -> str:
        suffix = f" [{self.code}]" if with_code else ""
        if self.location is not None:
            return f"{self.location}: {self.severity.value}: {self.message}{suffix}"
        if self.path is not None:
            return f"{self.path}: {self.severity.value}: {self.message}{suffix}"
        return f"{self.severity.value}: {self.message}{suffix}"


def error(code: str, message: str, location: Location | None = None) -> Diagnostic:
    return Diagnostic(Severity.ERROR, code, message, location)


def warning(code: str, message: str, location: Location | None = None) -> Diagnostic:
    return Diagnostic(Severity.WARNING, code, message, location)


class BdiError(Exception):
    """Bad input: one or more error diagnostics. Exit code 2 at the command line."""

    def __init__(self, diagnostics: Iterable[Diagnostic]) -> None:
        self.diagnostics = list(diagnostics)
        super().__init__("\n".join(d.render() for d in self.diagnostics))

    def __reduce__(self) -> tuple[type[BdiError], tuple[list[Diagnostic]]]:
        # rebuilt from its diagnostics (the default would pass the message as diagnostics):
        # an error raised in a worker process reaches the parent whole
        return type(self), (self.diagnostics,)

    @classmethod
    def single(cls, code: str, message: str, location: Location | None = None) -> BdiError:
        return cls([error(code, message, location)])


# clingo writes "file:line:col-col: error: text" or "file:line:col-line:col: ..."; notes follow
# on their own lines as "file:line:col-col: note: text".
_CLINGO_MESSAGE = re.compile(
    r"^(?P<path>.*?):(?P<line>\d+):(?P<col>\d+)(?:-(?:\d+:)?\d+)?: "
    r"(?P<severity>error|warning|info|note): (?P<text>.*)$"
)


@dataclass(frozen=True)
class ClingoMessage:
    """A message from clingo's logger, split into its parts."""

    severity: str
    text: str
    location: Location | None
    notes: tuple[tuple[Location, str], ...] = ()
    detail: str = ""  # the indented lines clingo prints under the first line


def parse_clingo_message(message: str) -> ClingoMessage:
    """Split one clingo log message (possibly several lines) into its location, text and notes."""
    lines = message.rstrip("\n").split("\n")
    head = _CLINGO_MESSAGE.match(lines[0])
    notes: list[tuple[Location, str]] = []
    detail: list[str] = []
    for line in lines[1:]:
        note = _CLINGO_MESSAGE.match(line)
        if note and note.group("severity") == "note":
            loc = Location(display_path(note.group("path")), int(note.group("line")),
                           int(note.group("col")))
            notes.append((loc, note.group("text")))
        elif line.strip():
            detail.append(line.strip())
    if head is None:
        text = lines[0]
        for prefix in ("*** ERROR: ", "error: ", "warning: ", "info: "):
            if text.startswith(prefix):
                text = text[len(prefix):]
        return ClingoMessage("error", text.strip(), None, tuple(notes), " ".join(detail))
    location = Location(display_path(head.group("path")), int(head.group("line")),
                        int(head.group("col")))
    return ClingoMessage(
        head.group("severity"), head.group("text"), location, tuple(notes), " ".join(detail)
    )
