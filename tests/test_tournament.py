"""Tournaments (bdi.tournament, specs/tournament.md): played on a local Ray instance of two
workers, one of which dies; resumed without replaying; the same scores as in this process; and
a results file of another tournament refused with the line that differs."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from bdi.errors import BdiError
from bdi.tournament import ResultsFile, TeamBundle, TournamentSpec, play_match, standing
from bdi.tournament.plan import CRASH_ONCE, code_digest

SHORT = ("--pairs", "2", "--halves", "1", "--half-seconds", "4", "--first-seed", "3")


def _spec(**changes: object) -> TournamentSpec:
    fields: dict[str, object] = {"pairs": 2, "first_seed": 3, "halves": 1, "half_seconds": 4.0}
    fields.update(changes)
    return TournamentSpec(TeamBundle.of("paper", 4), TeamBundle.of("baseline", 4),
                          **fields)  # type: ignore[arg-type]


def _played(record: dict[str, object]) -> dict[str, object]:
    """A results line without what depends on the machine: the wall time."""
    return {k: v for k, v in record.items() if k != "wall_seconds"}


def test_a_tournament_on_ray_survives_a_dead_worker_resumes_and_equals_one_process(
        bdi, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    out, crashed = tmp_path / "t", tmp_path / "crashed"
    monkeypatch.setenv(CRASH_ONCE, str(crashed))  # the first match a worker starts kills it
    args = ("tournament", "--blue", "paper", "--yellow", "baseline", *SHORT, "--workers", "2",
            "--out", str(out))
    run = bdi(*args)
    assert run.code == 0, run.err
    assert crashed.read_text().startswith("crashed on seed 3"), "no worker died"
    text = (out / "results.jsonl").read_text()
    records = [json.loads(line) for line in text.splitlines()]
    assert sorted((r["seed"], r["swapped"]) for r in records) == [
        (3, False), (3, True), (4, False), (4, True)]
    for r in records:
        assert {r["blue"]["team"], r["yellow"]["team"]} == {"paper", "baseline"}
        assert r["blue"]["team"] == ("baseline" if r["swapped"] else "paper")
        assert len(r["blue"]["hash"]) == 64 and r["half_seconds"] == 4.0
        assert r["code"] == code_digest()
        assert sum(r["score"].values()) == len(r["goals"])
        assert {"possession", "passes_attempted", "crowding"} <= set(r["statistics"])
    assert [line.split(":")[0] for line in run.err.splitlines() if line.startswith("pair")] == [
        "pair 1/2 (seed 3)", "pair 2/2 (seed 4)"]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["pairs"] == 2 and summary["run"]["matches_played"] == 4
    assert summary["wins"] + summary["draws"] + summary["losses"] == 4
    assert (out / "tournament.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "Elo difference" in run.out and run.out.startswith((out / "summary.txt").read_text())
    assert "A worker died" in run.err  # what Ray said of it, on standard error

    again = bdi(*args)  # resumed: every match is taken from the file, none replayed
    assert again.code == 0, again.err
    assert (out / "results.jsonl").read_text() == text
    assert "4 matches taken from" in again.err and "This run" not in again.out
    assert json.loads((out / "summary.json").read_text())["run"]["matches_played"] == 0

    monkeypatch.delenv(CRASH_ONCE)
    by_key = {(r["seed"], r["swapped"]): _played(r) for r in records}
    for match in _spec().matches():  # one after the other, in this process
        assert _played(play_match(match)) == by_key[match.key], match.describe()


RECORD = {"seed": 3, "swapped": False, "league": "paper", "halves": 1, "half_seconds": 4.0,
          "players": 4, "faults": "none", "score": {"blue": 1, "yellow": 0}, "goals": [],
          "statistics": {}}


def _line(**changes: object) -> str:
    spec = _spec()
    record = {**RECORD, "blue": {"team": "paper", "hash": spec.a.digest},
              "yellow": {"team": "baseline", "hash": spec.b.digest}, "code": spec.code,
              **changes}
    return json.dumps(record)


BAD_RESULTS = [  # the file's text, the line the message points at, what it says
    ("{not json\n", 1, "not a JSON line"),
    ('{"seed": 3}\n', 1, "not a match of a tournament (it needs seed, swapped"),
    (_line() + "\n" + _line(half_seconds=300.0) + "\n", 2,
     "this match was played with half_seconds 300.0, this tournament has 4.0"),
    (_line(yellow={"team": "zonal", "hash": "0" * 64}) + "\n", 1,
     "yellow was 'zonal' in this match, 'baseline' in this tournament"),
    (_line(blue={"team": "paper", "hash": "ab" * 32}) + "\n", 1,
     "team 'paper' was played with other rule files (content abababababab..."),
    (_line(code="cd" * 32) + "\n", 1,
     "this match was played by another version of the code (its digest cdcdcdcdcdcd..."),
]


@pytest.mark.parametrize(("text", "line", "message"), BAD_RESULTS)
def test_a_results_file_of_another_tournament_is_refused(tmp_path: Path, text: str, line: int,
                                                         message: str) -> None:
    path = tmp_path / "results.jsonl"
    path.write_text(text)
    with pytest.raises(BdiError) as caught:
        ResultsFile(path, _spec())
    rendered = caught.value.diagnostics[0].render()
    assert rendered.startswith(f"{path}:{line}:1: ") and message in rendered, rendered


def test_a_line_cut_short_is_dropped_and_said(tmp_path: Path) -> None:
    path = tmp_path / "results.jsonl"
    path.write_text(_line() + "\n" + _line(swapped=True)[:40])
    results = ResultsFile(path, _spec())
    assert list(results.records) == [(3, False)]
    assert "its last line was cut short" in results.notes[0]
    assert path.read_text() == _line() + "\n"


def test_the_standing_counts_pairs_in_seed_order_only() -> None:
    """A pair is counted once both its matches are in, and only after every earlier pair:
    the standing does not depend on the order in which workers finished."""
    spec = _spec(pairs=3)

    def record(seed: int, swapped: bool, blue: int, yellow: int) -> dict[str, object]:
        stats = {"seconds": 4.0, "frames": 1, "possession": {"blue": 0.5, "yellow": 0.5},
                 **{k: {"blue": 0, "yellow": 0} for k in (
                     "passes_attempted", "passes_completed", "shots", "shots_on_target",
                     "goals", "own_goals", "keeper_own_goals")},
                 "stuck_restarts": [], "crowding": 0.0, "ball_at_wall_seconds": 0.0}
        return {**RECORD, "seed": seed, "swapped": swapped,
                "score": {"blue": blue, "yellow": yellow}, "statistics": stats}

    records = {(3, False): record(3, False, 2, 0), (3, True): record(3, True, 1, 1),
               (5, False): record(5, False, 0, 1), (5, True): record(5, True, 0, 1)}
    current = standing(spec, records)  # seed 4 is missing: seed 5 waits for it
    assert [p.seed for p in current.pairs] == [3] and current.pairs[0].score == 1.5
    records[(4, False)], records[(4, True)] = record(4, False, 0, 0), record(4, True, 3, 0)
    went_on = standing(spec, records, current)  # from the last standing, as the runner does
    current = standing(spec, records)
    assert went_on.pairs == current.pairs and went_on.history == current.history
    assert went_on.statistics.to_json() == current.statistics.to_json()
    assert [p.score for p in current.pairs] == [1.5, 0.5, 1.0]
    assert (current.wins, current.draws, current.losses) == (2, 2, 2)
    assert (current.goals_for, current.goals_against) == (4, 5)
    assert tuple(current.pentanomial.counts) == (0, 1, 1, 1, 0) and current.finished


BAD_ARGUMENTS = [  # arguments, what the message says (exit 2, nothing played)
    (("--sprt", "5"), "'5' is not ELO0,ELO1"),
    (("--sprt", "20,0"), "ELO0 must be below ELO1"),
    (("--blue", "nobody"), "no team 'nobody'"),
    (("--workers", "0", "--address", "127.0.0.1:1"), "--workers 0 plays in this process"),
    (("--pairs", "0"), "--pairs: 0 is out of range"),
    (("--half-seconds", "-3"), "--half-seconds: -3 is out of range"),
]


@pytest.mark.parametrize(("arguments", "message"), BAD_ARGUMENTS)
def test_bad_tournament_arguments(bdi, tmp_path: Path, arguments: tuple[str, ...],  # type: ignore[no-untyped-def]
                                  message: str) -> None:
    run = bdi("tournament", *arguments, "--out", str(tmp_path / "t"))
    assert run.code == 2 and message in run.err, run.err
    assert not (tmp_path / "t" / "results.jsonl").exists()


def test_an_ssl_b_tournament_reports_fouls_and_an_sprt_too_short(  # type: ignore[no-untyped-def]
        bdi, tmp_path: Path) -> None:
    out = tmp_path / "t"
    run = bdi("tournament", "--league", "ssl-b", "--blue", "paper", "--yellow", "baseline",
              "--pairs", "1", "--halves", "1", "--half-seconds", "4", "--workers", "0",
              "--sprt", "0,20", "--out", str(out))
    assert run.code == 0, run.err
    assert "ssl-b league" in run.out and "6 players a side" in run.out
    # one pair cannot decide an SPRT of these bounds: said before it is played, and after
    assert "decides no sooner than 53 pairs for H1 and 50 for H0" in run.err
    assert "still open after 1 pairs (with these bounds no record decides sooner than 53 " \
        "pairs for H1, 50 for H0)" in run.out
    assert "Fouls per match: paper" in run.out
    lines = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert len(lines) == 2 and all(set(line["fouls"]) == {"blue", "yellow"} for line in lines)
    assert set(json.loads((out / "summary.json").read_text())["fouls"]) == {"a", "b"}
