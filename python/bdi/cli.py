"""The ``bdi`` command line. Bad input: a located message on stderr and exit code 2."""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Callable, Sequence

import clingo

from .compiler import DEFAULT_SELECTION, Selection, compile_agent
from .engine import Deliberator, PerceptError
from .errors import BdiError
from .percepts import explain_percept_error, read_percepts
from .report import cycle_json

EXIT_OK, EXIT_FINDINGS, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 3


class _Parser(argparse.ArgumentParser):
    """argparse, but usage errors keep the project's message shape (and exit code 2)."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.print_usage(sys.stderr)
        print(f"error: {message}", file=sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)


def _add_agent_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("agent", nargs="+", metavar="AGENT.lp", help="the agent's files, in rule order")
    p.add_argument("--selection", choices=[s.value for s in Selection],
                   default=DEFAULT_SELECTION.value,
                   help=f"selection encoding (default: {DEFAULT_SELECTION.value})")
    p.add_argument("--allow-scripts", action="store_true",
                   help="let #script blocks in the agent's files run (refused by default)")


def parse_term(text: str, what: str) -> clingo.Symbol:
    try:
        return clingo.parse_term(text)
    except RuntimeError:
        raise BdiError.single("syntax", f"{what}: '{text}' is not a clingo term") from None


def cmd_decide(args: argparse.Namespace) -> int:
    agent = compile_agent(args.agent, Selection(args.selection), args.allow_scripts)
    percepts = read_percepts(args.percept)
    deliberator = Deliberator(agent)
    _print_warnings(deliberator.warnings)
    if args.running is not None:
        deliberator.running = parse_term(args.running, "--running")
    lines = []
    for percept in percepts:
        try:
            cycle = deliberator.cycle(percept.symbols)
        except PerceptError as exc:
            raise explain_percept_error(exc, agent.program, percept) from None
        lines.append(json.dumps(cycle_json(agent.program, cycle)))
    print("\n".join(lines))
    return EXIT_OK


def cmd_compile(args: argparse.Namespace) -> int:
    agent = compile_agent(args.agent, Selection(args.selection), args.allow_scripts)
    text = agent.to_text()
    if args.output:
        try:
            with open(args.output, "w", encoding="utf-8") as out:
                out.write(text)
        except OSError as exc:
            raise BdiError.single("write", f"cannot write {args.output}: {exc.strerror}") from None
    else:
        sys.stdout.write(text)
    return EXIT_OK


def _print_warnings(warnings: Sequence[object]) -> None:
    for w in warnings:
        print(w.render(), file=sys.stderr)  # type: ignore[attr-defined]


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="bdi", description="BDI deliberation for soccer robots, in ASP.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("decide", help="run deliberation cycles on percept files, print JSON lines")
    _add_agent_arguments(p)
    p.add_argument("--percept", action="append", required=True, metavar="PERCEPT.lp",
                   help="the sensed atoms of one cycle; repeat for consecutive cycles")
    p.add_argument("--running", metavar="TERM", help="the running plan before the first cycle")
    p.set_defaults(run=cmd_decide)

    p = sub.add_parser("compile", help="write the compiled program as plain ASP")
    _add_agent_arguments(p)
    p.add_argument("-o", "--output", metavar="OUT.lp", help="output file (default: stdout)")
    p.set_defaults(run=cmd_compile)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    run: Callable[[argparse.Namespace], int] = args.run
    try:
        return run(args)
    except BdiError as exc:
        for diagnostic in exc.diagnostics:
            print(diagnostic.render(), file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        return 130
    except Exception as exc:  # an internal fault, not bad input: still no traceback by default
        if os.environ.get("BDI_TRACEBACK"):
            raise
        print(f"error: internal error ({type(exc).__name__}: {exc}); "
              "set BDI_TRACEBACK=1 to see where", file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":
    raise SystemExit(main())
