"""The ``bdi`` command line. Bad input: a located message on stderr and exit code 2.

Where a command reads files (agents, percepts), ``-`` stands for standard input, read once;
messages then name it ``<stdin>``.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import math
import os
import signal
import sys
import tempfile
import threading
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, TextIO

import clingo

from . import __version__, paths
from .compiler import (
    DEFAULT_GROUND_LIMIT,
    DEFAULT_SELECTION,
    CompiledAgent,
    Selection,
    compile_agent,
)
from .engine import Deliberator, PerceptError
from .errors import BdiError, Location, Severity
from .language.sources import MAX_FILE_BYTES
from .language.syntax import parse_term
from .match import Faults, MatchOptions, play, summary_text
from .match.faults import HELP as FAULTS_HELP
from .match.loop import DEFAULT_CONFLICTS
from .match.teams import team_roles
from .match.trace import cycle_json
from .progress import shown
from .sprt import fewest_pairs
from .tools.check import check_agent
from .tools.check import json_report as check_json
from .tools.check import text_report as check_text
from .tools.explain import explain_trace
from .tools.percepts import explain_percept_error, read_percepts
from .tools.reference.compare import (
    Comparator,
    Comparison,
    compare_generated,
    json_report,
    selections,
    text_report,
)
from .tools.reference.process import PrologError, PrologProcess, ReferenceTimeout

EXIT_OK, EXIT_FINDINGS, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 3
STDIN_NAME = "<stdin>"


class _Parser(argparse.ArgumentParser):
    """argparse, but usage errors keep the project's message shape (and exit code 2)."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.print_usage(sys.stderr)
        print(f"error: {message}", file=sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)


def integer(low: int, high: int) -> Callable[[str], int]:
    """An argparse type: an integer from ``low`` to ``high``, refused with the range."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"'{text}' is not an integer (accepted: {low} to {high:,})") from None
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(
                f"{value} is out of range (accepted: {low} to {high:,})")
        return value

    return parse


def number(low: float, high: float, low_open: bool = False) -> Callable[[str], float]:
    """An argparse type: a finite number from ``low`` (excluded if ``low_open``) to ``high``."""
    accepted = f"{'more than ' if low_open else ''}{low:g} to {high:g}"

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"'{text}' is not a number (accepted: {accepted})") from None
        if not math.isfinite(value) or value < low or value > high or (low_open and value == low):
            raise argparse.ArgumentTypeError(f"{text} is out of range (accepted: {accepted})")
        return value

    return parse


SEED = integer(0, 2**32 - 1)
GROUND_LIMIT = integer(0, 10**9)


def _add_ground_limit(p: argparse.ArgumentParser) -> None:
    p.add_argument("--ground-limit", type=GROUND_LIMIT, default=DEFAULT_GROUND_LIMIT,
                   metavar="N", help="the most ground rules grounding an agent may give; past "
                   f"it, the rule that ran away is named (default: {DEFAULT_GROUND_LIMIT:,}; "
                   "0: unbounded)")


def _ground_limit(args: argparse.Namespace) -> int | None:
    return int(args.ground_limit) or None


def _add_agent_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("agent", nargs="+", metavar="AGENT.lp",
                   help="the agent's files, in rule order ('-': standard input)")
    p.add_argument("--selection", choices=[s.value for s in Selection],
                   default=DEFAULT_SELECTION.value,
                   help=f"selection encoding (default: {DEFAULT_SELECTION.value})")
    p.add_argument("--allow-scripts", action="store_true",
                   help="let #script blocks in the agent's files run (refused by default)")
    _add_ground_limit(p)


def _compile(args: argparse.Namespace) -> CompiledAgent:
    return compile_agent(args.agent, Selection(args.selection), args.allow_scripts,
                         _ground_limit(args))


def cmd_decide(args: argparse.Namespace) -> int:
    agent = _compile(args)
    percepts = read_percepts(args.percept)
    deliberator = Deliberator(agent)
    _print_warnings(deliberator.warnings)
    # step 6 without an executive layer: each cycle's running plan is the next one's
    running = None if args.running is None else parse_term(args.running, "--running")
    lines = []
    for percept in percepts:
        try:
            cycle = deliberator.cycle(percept.symbols, running)
        except PerceptError as exc:
            raise explain_percept_error(exc, agent.program, percept,
                                        deliberator.sensed) from None
        running = cycle.running
        lines.append(json.dumps(cycle_json(agent.program, cycle)))
    print("\n".join(lines))
    return EXIT_OK


def cmd_compile(args: argparse.Namespace) -> int:
    agent = _compile(args)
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


def cmd_compare(args: argparse.Namespace) -> int:
    if bool(args.agent) == (args.generated is not None):
        raise BdiError.single("usage", "give either agent files or --generated N")
    if args.exhaustive and (args.percepts or args.generated is not None):
        raise BdiError.single("usage", "--exhaustive enumerates percepts itself: it takes "
                              "neither --percepts nor --generated")
    beliefs = not args.no_beliefs
    try:
        result, label = _compare(args, beliefs)
    except ReferenceTimeout as exc:
        what = (" ".join(args.agent) if args.agent else "a generated agent")
        first = args.agent[0] if args.agent else None
        raise BdiError.single(
            "reference-timeout", f"the reference did not answer within {exc.seconds:g} s "
            f"(--timeout) on {what}: its Prolog translation does not terminate on a cycle, "
            "or swipl hangs", Location(first, 1, 1) if first else None) from None
    if args.format == "json":
        print(json.dumps(json_report(result)))
    else:
        print(text_report(result, label))
    return EXIT_FINDINGS if result.disagreements else EXIT_OK


def _compare(args: argparse.Namespace, beliefs: bool) -> tuple[Comparison, str]:
    with PrologProcess(Path(args.reference), timeout=args.timeout) as process:
        if args.generated is not None:
            with tempfile.TemporaryDirectory(prefix="bdi-generated-") as folder:
                result = compare_generated(process, args.generated, args.cycles, args.seed,
                                           Path(folder), beliefs, selections(args.selection),
                                           progress=shown(args.quiet))
            label = f"generated agents (seeds {args.seed}..{args.seed + args.generated - 1})"
        else:
            agent = compile_agent(args.agent, DEFAULT_SELECTION, args.allow_scripts,
                                  _ground_limit(args))
            comparator = Comparator(agent, process, beliefs, selections(args.selection))
            if args.exhaustive:
                result = comparator.exhaustive(args.limit, progress=shown(args.quiet))
            elif args.percepts:
                percepts = read_percepts(args.percepts)
                for percept in percepts:  # one sequence: the running plan is carried
                    try:
                        comparator.step(percept.symbols)
                    except PerceptError as exc:
                        raise explain_percept_error(exc, agent.program, percept) from None
                result = comparator.result
            else:
                result = comparator.sampled(args.cycles, args.seed, progress=shown(args.quiet))
            label = " ".join(args.agent)
    return result, label


def cmd_check(args: argparse.Namespace) -> int:
    findings = check_agent(args.agent, Path(args.plans), args.allow_scripts,
                           _ground_limit(args))
    if args.format == "json":
        print(json.dumps(check_json(findings)))
    else:
        print(check_text(findings))
    errors = any(f.severity == Severity.ERROR for f in findings)
    return EXIT_FINDINGS if errors else EXIT_OK


#: robots a side each league allows (the goalkeeper included), and its default
LEAGUE_PLAYERS = {"paper": (3, 4, 4), "ssl-b": (3, 6, 6)}


def _players(args: argparse.Namespace) -> None:
    """--players, checked against the league's range; its default is the league's."""
    low, high, default = LEAGUE_PLAYERS[args.league]
    if args.players is None:
        args.players = default
    elif not low <= args.players <= high:
        raise BdiError.single("usage", f"--players {args.players}: the {args.league} league "
                                       f"plays {low} to {high} robots a side")


def _add_match_length(p: argparse.ArgumentParser,
                      halves_help: str = "halves to play (default: 2; 1 to 10)") -> None:
    p.add_argument("--halves", type=integer(1, 10), default=2, help=halves_help)
    p.add_argument("--half-seconds", type=number(0.0, 86_400.0, low_open=True), default=300.0,
                   metavar="T", help="simulated seconds per half (default: 300)")


def _add_league(p: argparse.ArgumentParser) -> None:
    p.add_argument("--league", choices=sorted(LEAGUE_PLAYERS), default="paper",
                   help="paper: the paper's league (a walled table, kit robots); ssl-b: the "
                        "Small Size League's Division B (default: paper)")


def _add_players(p: argparse.ArgumentParser) -> None:
    p.add_argument("--players", type=int, metavar="N",
                   help="robots a side, the goalkeeper included (paper: 3 or 4, default 4; "
                        "ssl-b: 3 to 6, default 6)")


def cmd_match(args: argparse.Namespace) -> int:
    if args.budget_ms is not None and args.budget_conflicts is not None:
        raise BdiError.single("usage", "give one budget: --budget-ms (wall clock) or "
                                       "--budget-conflicts (deterministic)")
    _players(args)
    options = MatchOptions(blue=args.blue, yellow=args.yellow, league=args.league,
                           seed=args.seed,
                           halves=args.halves, half_seconds=args.half_seconds,
                           players=args.players, realtime=args.realtime,
                           reuse_models=not args.no_reuse,
                           faults=Faults.parse(args.faults or "", args.players),
                           budget_ms=args.budget_ms, budget_conflicts=args.budget_conflicts,
                           ground_limit=_ground_limit(args))
    trace = Path(args.trace) if args.trace else None
    record = Path(args.record) if args.record else None
    for path, option in ((trace, "--trace"), (record, "--record")):
        if path is not None and not path.parent.is_dir():
            raise BdiError.single("usage", f"{option} {path}: the folder {path.parent} does not "
                                           "exist (--out DIR makes a run folder)")
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        trace = trace or out / "trace.jsonl.gz"
        record = record or out / "match.rrd"
    result = play(options, trace, record=record, viewer=args.viewer,
                  progress=shown(args.quiet))
    text = summary_text(result)
    if args.out:
        (Path(args.out) / "summary.txt").write_text(text + "\n")
    print(text)
    if trace:
        print(f"Trace: {trace}  (one JSON line per cycle and agent; bdi explain reads it)")
    if record:
        from .match.outputs import display_available

        if args.viewer and display_available():
            print(f"Recording: {record} (streamed to the viewer too)")
        else:
            why = "no display here; " if args.viewer else ""
            print(f"Recording: {record}  ({why}open it with: rerun {record})")
    return EXIT_OK


def _elo_bounds(text: str) -> tuple[float, float]:
    """--sprt ELO0,ELO1: two finite numbers, the first below the second."""
    try:
        elo0, elo1 = (float(x) for x in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"'{text}' is not ELO0,ELO1 (two numbers, e.g. 0,20)") from None
    if not (math.isfinite(elo0) and math.isfinite(elo1) and elo0 < elo1):
        raise argparse.ArgumentTypeError(f"'{text}': ELO0 must be below ELO1, both finite")
    return elo0, elo1


def cmd_tournament(args: argparse.Namespace) -> int:
    from .tournament import ResultsFile, TeamBundle, TournamentSpec, run_tournament
    from .tournament.report import summary_json, summary_text, write_plot
    from .tournament.runner import TournamentError

    _players(args)
    faults = Faults.parse(args.faults or "", args.players).describe()
    spec = TournamentSpec(
        TeamBundle.of(args.blue, args.players), TeamBundle.of(args.yellow, args.players),
        league=args.league, pairs=args.pairs or (1000 if args.sprt else 20),
        first_seed=args.first_seed, halves=args.halves, half_seconds=args.half_seconds,
        players=args.players, faults=faults, sprt=args.sprt)
    if spec.sprt is not None:
        elo0, elo1 = spec.sprt
        for_h1, for_h0 = fewest_pairs(elo0, elo1, spec.alpha, spec.beta)
        if spec.pairs < min(for_h1, for_h0):
            print(f"bdi tournament: warning: an SPRT with --sprt {elo0:g},{elo1:g} decides "
                  f"no sooner than {for_h1} pairs for H1 and "
                  f"{for_h0} for H0, however one-sided the results: {spec.pairs} pairs end "
                  "open (wider bounds decide sooner)", file=sys.stderr)
    for team in (args.blue, args.yellow):  # every role compiles: a bad team fails here, once
        for role in team_roles(team, args.players):
            compile_agent([str(role)])
    out = Path(args.out) if args.out else None
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
    results = ResultsFile(out / "results.jsonl" if out else None, spec)
    try:
        # Ray prints what its workers report (one that died, say) on standard output, which
        # holds the summary alone: while matches are played, that goes to standard error
        with contextlib.redirect_stdout(sys.stderr):
            tournament = run_tournament(spec, results, args.workers, args.address,
                                        None if args.quiet else sys.stderr)
    except TournamentError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_INTERNAL
    text = summary_text(tournament)
    print(text)
    if out is not None:
        (out / "summary.json").write_text(json.dumps(summary_json(tournament), indent=1) + "\n")
        (out / "summary.txt").write_text(text + "\n")
        write_plot(tournament.standing, out / "tournament.png")  # type: ignore[arg-type]
        print(f"Results: {out / 'results.jsonl'}, {out / 'summary.json'}, "
              f"{out / 'tournament.png'}")
    return EXIT_OK


def cmd_explain(args: argparse.Namespace) -> int:
    trace = Path(args.trace)
    if trace.is_dir():  # a run folder of bdi match --out
        trace = trace / "trace.jsonl.gz"
    print(explain_trace(trace, args.agent, args.cycle))
    return EXIT_OK


def _print_warnings(warnings: Sequence[object]) -> None:
    for w in warnings:
        print(w.render(), file=sys.stderr)  # type: ignore[attr-defined]


#: each subcommand's parser, by name (for its own usage on errors)
_SUBPARSERS: dict[str, argparse.ArgumentParser] = {}


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="bdi", description="BDI deliberation for soccer robots, in ASP.")
    parser.add_argument("--version", action="version",
                        version=f"bdi {__version__} (clingo {clingo.__version__})")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("decide", help="run deliberation cycles on percept files, print JSON lines")
    _add_agent_arguments(p)
    p.add_argument("--percept", action="append", required=True, metavar="PERCEPT.lp",
                   help="the sensed atoms of one cycle; repeat for consecutive cycles ('-': "
                        "standard input)")
    p.add_argument("--running", metavar="TERM",
                   help="the running plan before the first cycle (default: none)")
    p.set_defaults(run=cmd_decide)

    p = sub.add_parser("compile", help="write the compiled program as plain ASP")
    _add_agent_arguments(p)
    p.add_argument("-o", "--output", metavar="OUT.lp", help="output file (default: stdout)")
    p.set_defaults(run=cmd_compile)

    p = sub.add_parser("check", help="prove properties of a rule base over every admissible "
                                     "percept; witnesses for what fails")
    p.add_argument("agent", nargs="+", metavar="AGENT.lp",
                   help="the agent's files, in rule order ('-': standard input)")
    p.add_argument("--format", choices=["text", "json"], default="text",
                   help="the report's form (default: text)")
    p.add_argument("--plans", default=str(paths.PLAN_LIBRARY), metavar="PLANS.lp",
                   help="the plan library, plan(Name, Arity) facts "
                        "(default: asp/executive/plans.lp)")
    p.add_argument("--allow-scripts", action="store_true",
                   help="let #script blocks in the agent's files run (refused by default)")
    _add_ground_limit(p)
    p.set_defaults(run=cmd_check)

    p = sub.add_parser("match", help="play a match between two teams on the simulated field")
    p.add_argument("--blue", default="paper", metavar="TEAM",
                   help="a team folder, or the name of one under asp/teams (default: paper)")
    p.add_argument("--yellow", default="baseline", metavar="TEAM",
                   help="the other team (default: baseline)")
    _add_league(p)
    p.add_argument("--seed", type=SEED, default=0, help="the match's seed (default: 0)")
    _add_match_length(p)
    _add_players(p)
    p.add_argument("--realtime", action="store_true",
                   help="pace the match to the wall clock (its budget is then the wall clock)")
    p.add_argument("--trace", metavar="FILE.jsonl",
                   help="one JSON line per cycle and agent (gzip if it ends in .gz; its folder "
                        "must exist)")
    p.add_argument("--record", metavar="FILE.rrd", help="write a rerun recording of the match")
    p.add_argument("--viewer", action="store_true",
                   help="also stream the recording to a rerun viewer (when a display exists)")
    p.add_argument("--out", metavar="DIR",
                   help="a run folder: the trace (trace.jsonl.gz), the recording (match.rrd) "
                        "and the summary go there")
    p.add_argument("--no-reuse", action="store_true",
                   help="solve every cycle, even when its percept and running plan are those "
                        "of a cycle solved lately (whose stable model it would reuse)")
    p.add_argument("--faults", metavar="SPEC",
                   help="inject faults, comma-separated NAME=VALUE (default: none): "
                        + FAULTS_HELP.replace("%", "%%"))
    p.add_argument("--budget-conflicts", type=integer(0, 10**9), metavar="N",
                   help="the budget of one deliberation in clasp conflicts, deterministic; past "
                        f"it the running plan is kept (default in a simulated match: "
                        f"{DEFAULT_CONFLICTS:,}; 0: unbounded)")
    p.add_argument("--budget-ms", type=number(0.0, 60_000.0), metavar="MS",
                   help="a wall-clock budget of one deliberation cycle instead (default with "
                        "--realtime: one vision frame; 0: unbounded); how busy the machine is "
                        "then decides which cycles overrun")
    _add_ground_limit(p)
    _add_quiet(p)
    p.set_defaults(run=cmd_match)

    p = sub.add_parser("tournament", help="pairs of seeded matches (sides swapped) between "
                       "two teams, on Ray: Elo with its interval, and an SPRT that stops early")
    p.add_argument("--blue", default="paper", metavar="A",
                   help="the team under test, blue in the first match of each pair (a team "
                        "folder or a name under asp/teams; default: paper)")
    p.add_argument("--yellow", default="baseline", metavar="B",
                   help="its opponent (default: baseline)")
    _add_league(p)
    p.add_argument("--pairs", type=integer(1, 100_000), metavar="N",
                   help="pairs to play, at most (default: 20; with --sprt 1,000, the test "
                        "stopping it as soon as it decides)")
    p.add_argument("--sprt", type=_elo_bounds, metavar="ELO0,ELO1",
                   help="a sequential probability ratio test of H0 (the Elo difference is "
                        "ELO0) against H1 (it is ELO1), alpha = beta = 0.05, on the pentanomial "
                        "of pair scores; the tournament stops when it decides")
    _add_match_length(p, "halves of each match (default: 2)")
    p.add_argument("--first-seed", type=SEED, default=0, metavar="S",
                   help="the seed of the first pair; pair i plays seed S + i (default: 0)")
    _add_players(p)
    p.add_argument("--workers", type=integer(0, 4096), metavar="N",
                   help="CPUs of the local Ray instance (default: all cores); 0 plays the "
                        "matches one after the other in this process, without Ray")
    p.add_argument("--address", metavar="ADDR",
                   help="join the Ray cluster at ADDR (e.g. ray://head:10001 or auto) instead "
                        "of starting a local instance; its nodes need this package installed")
    p.add_argument("--out", metavar="DIR",
                   help="write DIR/results.jsonl (one line per match, appended as each ends; "
                        "run again to resume), DIR/summary.json and DIR/tournament.png")
    p.add_argument("--faults", metavar="SPEC",
                   help="faults in every match, as for bdi match (robots named by colour: "
                        "each pair plays them once against each team)")
    p.add_argument("-q", "--quiet", action="store_true",
                   help="no progress lines (one per pair counted) on standard error")
    p.set_defaults(run=cmd_tournament)

    p = sub.add_parser("explain", help="why a robot selected what it did, at one cycle of a trace")
    p.add_argument("trace", metavar="TRACE",
                   help="a trace written by bdi match, or the run folder of bdi match --out")
    p.add_argument("--agent", required=True, metavar="ID", help="blue/0 ... yellow/3")
    p.add_argument("--cycle", required=True, type=integer(1, 10**9), metavar="N")
    p.set_defaults(run=cmd_explain)

    p = sub.add_parser("compare", help="run the ASP engine and the Prolog reference side by side")
    p.add_argument("agent", nargs="*", metavar="AGENT.lp",
                   help="the agent's files, in rule order ('-': standard input)")
    p.add_argument("--cycles", type=integer(1, 10**7), default=1000, metavar="N",
                   help="sampled cycles (per program with --generated; default 1000)")
    p.add_argument("--seed", type=integer(0, 2**31 - 1), default=0,
                   help="seed of the percept sampling (default: 0)")
    p.add_argument("--percepts", nargs="+", metavar="FILE",
                   help="percept files as consecutive cycles, instead of sampling ('-': "
                        "standard input)")
    p.add_argument("--exhaustive", action="store_true",
                   help="every admissible percept under every running plan")
    p.add_argument("--limit", type=integer(1, 10**9), default=100_000, metavar="N",
                   help="most cycles --exhaustive may run (default 100000)")
    p.add_argument("--generated", type=integer(1, 10**6), metavar="N",
                   help="compare N random stratified agents instead of given files")
    p.add_argument("--format", choices=["text", "json"], default="text",
                   help="the report's form (default: text)")
    p.add_argument("--no-beliefs", action="store_true",
                   help="do not compare the actual beliefs (Def. 2), only desires on")
    p.add_argument("--selection", choices=[*(s.value for s in Selection), "both"],
                   default="both", help="the selection encodings compared, each as the "
                   "multi-shot engine and as the compiled program (default: both)")
    p.add_argument("--reference", default=str(paths.REFERENCE_PL), metavar="FILE.pl",
                   help="the Prolog reference semantics (default: specs/reference.pl)")
    p.add_argument("--allow-scripts", action="store_true", help=argparse.SUPPRESS)
    _add_quiet(p)
    p.add_argument("--timeout", type=number(0.0, 3600.0, low_open=True), default=5.0,
                   metavar="S", help="seconds the reference may take to answer one request "
                   "(default: 5)")
    _add_ground_limit(p)
    p.set_defaults(run=cmd_compare)

    _add_network_commands(sub)
    _SUBPARSERS.update(sub.choices)
    return parser


def _add_network_commands(sub: Any) -> None:
    """bdi team and bdi serve: the league's protocols (bdi.ssl; specs/protocols.md)."""
    from .ssl import net

    p = sub.add_parser("team", help="run one team's agents against a world that speaks the "
                                    "league's protocols (SSL-Vision, the game controller, "
                                    "grSim or the simulation protocol)")
    p.add_argument("--team", default="paper", metavar="TEAM",
                   help="a team folder, or the name of one under asp/teams (default: paper)")
    p.add_argument("--color", choices=("blue", "yellow"), default="blue",
                   help="the colour the team plays (default: blue)")
    p.add_argument("--league", choices=sorted(LEAGUE_PLAYERS), default="ssl-b",
                   help="the league whose robots, plans and rules it plays (default: ssl-b)")
    _add_players(p)
    p.add_argument("--vision", default=str(net.VISION_GROUP), metavar="ADDR:PORT",
                   help=f"SSL-Vision's group (default: {net.VISION_GROUP}; grSim sends to "
                        f"{net.GRSIM_VISION_GROUP})")
    p.add_argument("--referee", default=str(net.REFEREE_GROUP), metavar="ADDR:PORT",
                   help=f"the game controller's group (default: {net.REFEREE_GROUP}); none: no "
                        "game controller, play runs until a signal")
    p.add_argument("--commands", default=f"grsim://127.0.0.1:{net.GRSIM_COMMANDS}",
                   metavar="URL", help="where robot commands go: grsim://HOST:PORT or "
                                       "simulation://HOST:PORT (default: grsim://127.0.0.1:"
                                       f"{net.GRSIM_COMMANDS})")
    p.add_argument("--interface", default="0.0.0.0", metavar="ADDR",
                   help="the interface's address multicast is joined and sent on (default: "
                        "any; 127.0.0.1 keeps everything on this machine)")
    p.add_argument("--budget-ms", type=number(0.0, 60_000.0, low_open=True), metavar="MS",
                   help="the wall-clock budget of one deliberation cycle (default: a vision "
                        "frame)")
    p.add_argument("--watchdog", type=number(0.01, 60.0), default=0.25, metavar="S",
                   help="seconds without detections before every robot is stopped "
                        "(default: 0.25)")
    p.add_argument("--out", metavar="DIR", help="a run folder: the trace (trace.jsonl.gz) and "
                                                "the summary go there")
    p.add_argument("--record", metavar="FILE.rrd",
                   help="also write a rerun recording (the field as the team saw it, every "
                        "robot's mind); it costs the loop time")
    _add_ground_limit(p)
    p.set_defaults(run=cmd_team)

    p = sub.add_parser("serve", help="run the simulated world as a simulator that speaks the "
                                     "league's protocols")
    _add_league(p)
    _add_players(p)
    p.add_argument("--seed", type=SEED, default=0, help="the world's seed (default: 0)")
    _add_match_length(p)
    p.add_argument("--realtime", action="store_true",
                   help="pace the frames to the wall clock (default: lock-step with the teams: "
                        "each frame waits up to --wait for every team's commands)")
    p.add_argument("--teams", default="blue,yellow", metavar="COLOURS",
                   help="the teams lock-step waits for: blue,yellow, blue, yellow or none "
                        "(default: blue,yellow)")
    p.add_argument("--wait", type=number(0.0, 10.0), default=0.1, metavar="S",
                   help="lock-step: the most wall-clock seconds a frame waits for the teams' "
                        "commands (default: 0.1)")
    p.add_argument("--vision", default=str(net.VISION_GROUP), metavar="ADDR:PORT",
                   help=f"where detections and geometry go (default: {net.VISION_GROUP})")
    p.add_argument("--referee", default=str(net.REFEREE_GROUP), metavar="ADDR:PORT",
                   help=f"where referee messages go (default: {net.REFEREE_GROUP})")
    p.add_argument("--grsim-port", type=integer(1, 65535), default=net.GRSIM_COMMANDS,
                   metavar="PORT", help="grSim command packets are received here (default: "
                                        f"{net.GRSIM_COMMANDS})")
    p.add_argument("--simulation-ports", default="{blue},{yellow}".format(
        **net.SIMULATION_CONTROL), metavar="BLUE,YELLOW",
        help="the simulation protocol's RobotControl ports of each team (default: "
             "{blue},{yellow})".format(**net.SIMULATION_CONTROL))
    p.add_argument("--interface", default="0.0.0.0", metavar="ADDR",
                   help="the interface's address multicast is sent on and commands are "
                        "received on (default: any; 127.0.0.1 keeps everything on this machine)")
    p.add_argument("--outage", action="append", default=[], metavar="T:S",
                   help="the camera sends nothing from simulated second T for S seconds "
                        "(repeatable)")
    p.add_argument("--halt", action="append", default=[], metavar="T:S",
                   help="the referee halts play at simulated second T for S seconds "
                        "(repeatable; ssl-b)")
    p.add_argument("--faults", metavar="SPEC",
                   help="world faults, comma-separated NAME=VALUE (drop, miss, noise, delay, "
                        "loss: as bdi match's)")
    p.add_argument("--out", metavar="DIR", help="a folder for the summary (summary.txt)")
    p.set_defaults(run=cmd_serve)


def _spans(values: list[str], option: str) -> tuple[tuple[float, float], ...]:
    """T:S options: a simulated second and a length in seconds."""
    spans = []
    for value in values:
        start, sep, length = value.partition(":")
        try:
            span = (float(start), float(length))
            if not sep or span[0] < 0 or span[1] <= 0 or not all(map(math.isfinite, span)):
                raise ValueError
        except ValueError:
            raise BdiError.single("usage", f"{option} {value}: give T:S, a simulated second "
                                           "(0 or more) and a length in seconds (more than 0)"
                                  ) from None
        spans.append(span)
    return tuple(spans)


def cmd_team(args: argparse.Namespace) -> int:
    from .ssl import net
    from .ssl.team import TeamOptions, play_team

    _players(args)
    team_roles(args.team, args.players)  # a team that cannot play is bad input, now
    options = TeamOptions(
        team=args.team, color=args.color, league=args.league, players=args.players,
        vision=net.address(args.vision, "--vision"),
        referee=None if args.referee == "none" else net.address(args.referee, "--referee"),
        commands=net.command_url(args.commands), interface=args.interface,
        budget_ms=args.budget_ms, watchdog=args.watchdog, ground_limit=_ground_limit(args))
    record = Path(args.record) if args.record else None
    if record is not None and not record.parent.is_dir():
        raise BdiError.single("usage", f"--record {record}: the folder {record.parent} does "
                                       "not exist")
    print(play_team(options, Path(args.out) if args.out else None, record), end="")
    return EXIT_OK


def cmd_serve(args: argparse.Namespace) -> int:
    from .ssl import net
    from .ssl.serve import ServeOptions, serve

    _players(args)
    blue, sep, yellow = args.simulation_ports.partition(",")
    try:
        ports = {"blue": int(blue), "yellow": int(yellow)}
        if not sep or not all(0 < p < 65536 for p in ports.values()):
            raise ValueError
    except ValueError:
        raise BdiError.single("usage", f"--simulation-ports {args.simulation_ports}: give "
                                       "BLUE,YELLOW, two ports from 1 to 65535") from None
    teams = tuple(t for t in args.teams.split(",") if t != "none")
    if (not teams and args.teams != "none") or any(t not in ("blue", "yellow") for t in teams):
        raise BdiError.single("usage", f"--teams {args.teams}: give blue,yellow, blue, yellow "
                                       "or none")
    options = ServeOptions(
        teams=teams, league=args.league, seed=args.seed, players=args.players, halves=args.halves,
        half_seconds=args.half_seconds, realtime=args.realtime, interface=args.interface,
        vision=net.address(args.vision, "--vision"),
        referee=net.address(args.referee, "--referee"), grsim_port=args.grsim_port,
        simulation_ports=ports, wait=args.wait, outages=_spans(args.outage, "--outage"),
        halts=_spans(args.halt, "--halt"),
        faults=Faults.parse(args.faults or "", args.players))
    print(serve(options, Path(args.out) if args.out else None), end="")
    return EXIT_OK


def _add_quiet(p: argparse.ArgumentParser) -> None:
    p.add_argument("-q", "--quiet", action="store_true",
                   help="no progress on standard error (it is shown only on a terminal)")


class _Renamed(io.TextIOBase):
    """A text stream that writes through to another, naming standard input's temporary copy
    as ``<stdin>``."""

    def __init__(self, stream: TextIO, names: dict[str, str]) -> None:
        self.stream, self.names = stream, names

    def write(self, text: str) -> int:
        for path, name in self.names.items():
            text = text.replace(path, name)
        return self.stream.write(text)

    def flush(self) -> None:
        self.stream.flush()

    def isatty(self) -> bool:
        return self.stream.isatty()


def _standard_input(args: argparse.Namespace, folder: Path) -> dict[str, str]:
    """Put standard input, where a file list names it ``-``, into a file of its own (read once,
    bounded like any file); returns that file's name as messages should show it."""
    lists = [name for name in ("agent", "percept", "percepts")
             if "-" in (getattr(args, name, None) or [])]
    if not lists:
        return {}
    if len(lists) > 1 or sum(getattr(args, n).count("-") for n in lists) > 1:
        raise BdiError.single("usage", "standard input ('-') can be read once: give it for "
                                       "one file only")
    data = sys.stdin.buffer.read(MAX_FILE_BYTES + 1)
    if len(data) > MAX_FILE_BYTES:
        raise BdiError.single("read", f"{STDIN_NAME}: more than {MAX_FILE_BYTES:,} bytes")
    path = folder / "stdin.lp"
    path.write_bytes(data)
    name = lists[0]
    setattr(args, name, [str(path) if f == "-" else f for f in getattr(args, name)])
    return {str(path): STDIN_NAME}


class Terminated(BaseException):
    """SIGTERM arrived: unwind, so that temporary files and child processes are cleaned up."""


def _terminate(signum: int, frame: object) -> None:
    raise Terminated


def main(argv: Sequence[str] | None = None) -> int:
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, _terminate)
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if extra:  # an unknown option: the subcommand's usage, not the top level's
        _SUBPARSERS[args.command].error(f"unrecognized arguments: {' '.join(extra)}")
    run: Callable[[argparse.Namespace], int] = args.run
    with tempfile.TemporaryDirectory(prefix="bdi-stdin-") as folder:
        stdout, stderr = sys.stdout, sys.stderr
        try:
            names = _standard_input(args, Path(folder))
            if names:
                sys.stdout = _Renamed(stdout, names)
                sys.stderr = _Renamed(stderr, names)
            return run(args)
        except BdiError as exc:
            for diagnostic in exc.diagnostics:
                print(diagnostic.render(), file=sys.stderr)
            return EXIT_BAD_INPUT
        except PrologError as exc:
            print(f"error: the Prolog reference failed: {exc}", file=sys.stderr)
            return EXIT_INTERNAL
        except KeyboardInterrupt:
            return 130
        except Terminated:
            return 128 + signal.SIGTERM
        except Exception as exc:  # an internal fault, not bad input: still no traceback
            if os.environ.get("BDI_TRACEBACK"):
                raise
            print(f"error: internal error ({type(exc).__name__}: {exc}); "
                  "set BDI_TRACEBACK=1 to see where", file=sys.stderr)
            return EXIT_INTERNAL
        finally:
            sys.stdout, sys.stderr = stdout, stderr


if __name__ == "__main__":
    raise SystemExit(main())
