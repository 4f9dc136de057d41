"""What a tournament comes to: the summary text `bdi tournament` prints, ``summary.json`` and
the plot ``tournament.png`` (the Elo estimate with its interval over the pairs, the LLR with
its bounds under an SPRT, and the distribution of pair scores)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from ..sprt import fewest_pairs
from .results import Standing, finite
from .runner import Tournament, signed


def verdict_text(current: Standing) -> str:
    spec = current.spec
    if spec.sprt is None:
        return ""
    elo0, elo1 = spec.sprt
    if current.verdict == "H1":
        what = f"H1: {spec.a.name} is the stronger (by {elo1:g} Elo rather than {elo0:g})"
    elif current.verdict == "H0":
        what = f"H0: {spec.a.name} is not stronger by {elo1:g} Elo (rather by {elo0:g} or less)"
    else:
        what = "still open"
    n = len(current.pairs)
    text = f"{what} after {n} pairs"
    if current.verdict == "open":
        for_h1, for_h0 = fewest_pairs(elo0, elo1, spec.alpha, spec.beta)
        if n < max(for_h1, for_h0):
            text += (f" (with these bounds no record decides sooner than {for_h1} pairs for "
                     f"H1, {for_h0} for H0)")
    return text


def summary_text(tournament: Tournament) -> str:
    current = tournament.standing
    assert current is not None, "the tournament has not been run"
    spec = current.spec
    a, b = spec.a.name, spec.b.name
    n = len(current.pairs)
    lines = [f"Tournament: {a} v {b}, {spec.league} league, {spec.halves} halves of "
             f"{spec.half_seconds:g} s, {spec.players} players a side, faults: {spec.faults}"]
    seeds = f"seeds {spec.first_seed} to {spec.first_seed + n - 1}" if n else "no seed yet"
    lines.append(f"Pairs counted: {n} of at most {spec.pairs} ({2 * n} matches, {seeds}, each "
                 "played from both sides)")
    lines.append(f"{a}: won {current.wins}, drawn {current.draws}, lost {current.losses}; goals "
                 f"{current.goals_for} - {current.goals_against}")
    counts = current.pentanomial.counts
    lines.append("Pair scores of " + a + " (0, 0.5, 1, 1.5, 2 of 2): "
                 + ", ".join(str(c) for c in counts))
    elo, low, high = current.elo
    lines.append(f"Elo difference: {signed(elo)} (95% interval {signed(low)} to {signed(high)})")
    if spec.sprt is not None:
        lower, upper = current.bounds
        llr = current.llr or 0.0
        lines.append(f"SPRT elo0 {spec.sprt[0]:g}, elo1 {spec.sprt[1]:g} (alpha {spec.alpha:g},"
                     f" beta {spec.beta:g}): LLR {llr:.2f}, bounds {lower:.2f} and "
                     f"{upper:.2f}: {verdict_text(current)}")
    if n:
        lines.append(f"Soccer statistics over the {2 * n} matches ({a}'s first):")
        lines += ["  " + line for line in current.statistics.text({"blue": a, "yellow": b})]
        fouls = current.fouls
        if fouls is not None:
            lines.append(f"  Fouls per match: {a} {fouls['a'] / (2 * n):.1f}, "
                         f"{b} {fouls['b'] / (2 * n):.1f}")
    if tournament.played:
        rate = 60 * tournament.played / tournament.wall_seconds if tournament.wall_seconds else 0
        lines.append(f"This run: {tournament.played} matches in {tournament.wall_seconds:.0f} s "
                     f"on {tournament.workers} worker(s), {rate:.2f} matches a minute")
    return "\n".join(lines)


def summary_json(tournament: Tournament) -> dict[str, Any]:
    current = tournament.standing
    assert current is not None, "the tournament has not been run"
    spec = current.spec
    elo, low, high = current.elo
    lower, upper = current.bounds
    return {
        "a": {"team": spec.a.name, "hash": spec.a.digest},
        "b": {"team": spec.b.name, "hash": spec.b.digest},
        **spec.conditions(), "code": spec.code, "first_seed": spec.first_seed,
        "max_pairs": spec.pairs,
        "pairs": len(current.pairs), "matches": 2 * len(current.pairs),
        "wins": current.wins, "draws": current.draws, "losses": current.losses,
        "goals": {"for": current.goals_for, "against": current.goals_against},
        "pentanomial": list(current.pentanomial.counts),
        "elo": {"estimate": finite(elo), "low": finite(low), "high": finite(high)},
        "sprt": None if spec.sprt is None else {
            "elo0": spec.sprt[0], "elo1": spec.sprt[1], "alpha": spec.alpha, "beta": spec.beta,
            "llr": current.llr, "lower": lower, "upper": upper, "verdict": current.verdict},
        "statistics": current.statistics.to_json(),
        **({} if current.fouls is None else {"fouls": current.fouls}),
        "history": [{"pairs": p.pairs, "elo": finite(p.elo), "low": finite(p.low),
                     "high": finite(p.high), "llr": p.llr} for p in current.history],
        "run": {"matches_played": tournament.played,
                "wall_seconds": round(tournament.wall_seconds, 2),
                "workers": tournament.workers},
    }


def write_plot(current: Standing, path: Path) -> None:
    """tournament.png: matplotlib, without a display (the Agg canvas, no global state)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.ticker import MaxNLocator

    spec = current.spec
    panels = 3 if spec.sprt is not None else 2
    figure = Figure(figsize=(5 * panels, 4), dpi=100, layout="constrained")
    FigureCanvasAgg(figure)
    axes = figure.subplots(1, panels)
    title = f"{spec.a.name} v {spec.b.name} ({spec.league} league)"
    figure.suptitle(title)

    elo_axis = axes[0]
    history = current.history
    pairs = [p.pairs for p in history]
    finite_values = [v for p in history for v in (p.elo, p.low, p.high) if math.isfinite(v)]
    span = max([400.0, *(abs(v) for v in finite_values)])
    clip = [max(-span, min(span, v)) for v in (p.elo for p in history)]
    low = [max(-span, min(span, p.low)) for p in history]
    high = [max(-span, min(span, p.high)) for p in history]
    elo_axis.fill_between(pairs, low, high, alpha=0.25, label="95% interval")
    elo_axis.plot(pairs, clip, marker=".", label="Elo estimate")
    if spec.sprt is not None:
        # elo0 under its line, elo1 over its own: the two are close on this axis's scale
        for bound, name, side in zip(spec.sprt, ("elo0", "elo1"), ("top", "bottom"),
                                     strict=True):
            elo_axis.axhline(bound, linestyle="--", linewidth=0.8, color="grey")
            elo_axis.annotate(name, (pairs[-1] if pairs else 1, bound), fontsize=8,
                              ha="right", va=side)
    elo_axis.xaxis.set_major_locator(MaxNLocator(integer=True))
    elo_axis.set_xlabel("pairs played")
    elo_axis.set_ylabel(f"Elo of {spec.a.name} over {spec.b.name}")
    elo_axis.legend(loc="best", fontsize=8)

    if spec.sprt is not None:
        llr_axis = axes[1]
        llr_axis.plot(pairs, [p.llr or 0.0 for p in history], marker=".")
        for bound in current.bounds:
            llr_axis.axhline(bound, linestyle="--", linewidth=0.8, color="grey")
        llr_axis.xaxis.set_major_locator(MaxNLocator(integer=True))
        llr_axis.set_xlabel("pairs played")
        llr_axis.set_ylabel("log-likelihood ratio")
        llr_axis.set_title(verdict_text(current) or "", fontsize=9)

    bars = axes[-1]
    labels = ["0", "0.5", "1", "1.5", "2"]
    bars.bar(labels, current.pentanomial.counts)
    bars.set_xlabel(f"pair score of {spec.a.name} (of 2)")
    bars.yaxis.set_major_locator(MaxNLocator(integer=True))
    bars.set_ylabel("pairs")
    bars.set_title(f"won {current.wins}, drawn {current.draws}, lost {current.losses} "
                   f"(goals {current.goals_for}-{current.goals_against})", fontsize=9)
    figure.savefig(path)
