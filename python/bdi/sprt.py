"""Pure statistics for deciding a two-team tournament (SPRT on game pairs).

The model follows the one used by fishtest for chess-engine testing. Every seed is
played twice with sides swapped; the pair's score for the team under test is the sum
of its two game scores (win 1, draw 0.5, loss 0), so a pair scores 0, 0.5, 1, 1.5 or
2. Counting pairs by score gives the pentanomial frequencies
(LL, LD+DL, LW+DD+WL, DW+WD, WW). Single games give the trinomial (L, D, W).

All functions are pure: no I/O, no global state, standard library only.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from statistics import NormalDist
from typing import ClassVar

PSEUDO_COUNT = 1e-3
"""Count substituted for an empty cell before the LLR is computed (see `llr`)."""

_Z95 = NormalDist().inv_cdf(0.975)  # 1.959963984540054


def _check_counts(counts: tuple[int, ...]) -> None:
    if any(c < 0 for c in counts):
        raise ValueError(f"counts must be non-negative, got {counts}")


@dataclass(frozen=True)
class Pentanomial:
    """Pair counts by pair score 0, 0.5, 1, 1.5, 2 (i.e. LL, LD+DL, LW+DD+WL, DW+WD, WW)."""

    ll: int = 0
    ld: int = 0
    dd: int = 0
    dw: int = 0
    ww: int = 0

    # Per-game score of each cell: pair score / 2.
    SCORES: ClassVar[tuple[float, ...]] = (0.0, 0.25, 0.5, 0.75, 1.0)

    def __post_init__(self) -> None:
        _check_counts(self.counts)

    @classmethod
    def from_pair_scores(cls, scores: Iterable[float]) -> Pentanomial:
        """Tally pair scores (each one of 0, 0.5, 1, 1.5, 2) into a pentanomial."""
        cells = [0] * 5
        for score in scores:
            index = round(2 * score)
            if not 0 <= index <= 4 or abs(2 * score - index) > 1e-9:
                raise ValueError(f"pair score must be one of 0, 0.5, 1, 1.5, 2; got {score}")
            cells[index] += 1
        return cls(*cells)

    @property
    def counts(self) -> tuple[int, ...]:
        return (self.ll, self.ld, self.dd, self.dw, self.ww)

    @property
    def total(self) -> int:
        """Number of pairs."""
        return sum(self.counts)


@dataclass(frozen=True)
class Trinomial:
    """Single-game counts (losses, draws, wins) for the team under test."""

    losses: int = 0
    draws: int = 0
    wins: int = 0

    SCORES: ClassVar[tuple[float, ...]] = (0.0, 0.5, 1.0)

    def __post_init__(self) -> None:
        _check_counts(self.counts)

    @classmethod
    def from_game_scores(cls, scores: Iterable[float]) -> Trinomial:
        """Tally game scores (each one of 0, 0.5, 1) into a trinomial."""
        cells = [0] * 3
        for score in scores:
            index = round(2 * score)
            if not 0 <= index <= 2 or abs(2 * score - index) > 1e-9:
                raise ValueError(f"game score must be one of 0, 0.5, 1; got {score}")
            cells[index] += 1
        return cls(*cells)

    @property
    def counts(self) -> tuple[int, ...]:
        return (self.losses, self.draws, self.wins)

    @property
    def total(self) -> int:
        """Number of games."""
        return sum(self.counts)


Results = Pentanomial | Trinomial


def score_to_elo(score: float) -> float:
    """Logistic Elo of an expected score: -400 * log10(1/score - 1).

    Scores 0 and 1 map to -inf and +inf; a score outside [0, 1] is a ValueError.
    """
    if not 0.0 <= score <= 1.0:
        raise ValueError(f"score must lie in [0, 1], got {score}")
    if score == 0.0:
        return -math.inf
    if score == 1.0:
        return math.inf
    return -400.0 * math.log10(1.0 / score - 1.0) + 0.0  # + 0.0 turns -0.0 into 0.0


def elo_to_score(elo: float) -> float:
    """Inverse of `score_to_elo`: the logistic 1 / (1 + 10**(-elo/400)).

    Written with exp in the overflow-safe form, so +-inf give exactly 1 and 0.
    """
    x = elo * math.log(10.0) / 400.0
    if x >= 0.0:
        return 1.0 / (1.0 + math.exp(-x))
    e = math.exp(x)
    return e / (1.0 + e)


def elo_estimate(results: Results) -> tuple[float, float, float]:
    """Elo difference and its 95% confidence interval, as (elo, low, high).

    Normal approximation on the per-game score, with each pair (or game, for a
    Trinomial) as one independent observation: the mean is mu = sum f_i a_i with
    a_i the per-game score of cell i (pair score / 2) and f_i the observed
    frequency; the variance of one observation is sum f_i (a_i - mu)^2; the standard
    error of mu over N observations is sqrt(var / N). The interval
    mu -+ 1.96 * se is clipped to [0, 1] and mapped through `score_to_elo` (so it
    is asymmetric in Elo). No pseudo-counts are added here, unlike fishtest.

    Degenerate cases never raise:
    - no results: (0.0, -inf, inf), i.e. no information;
    - a single observation: its Elo, with (-inf, inf) since no spread is estimable;
    - zero variance otherwise (all observations equal, e.g. all draws): the interval
      collapses to the point estimate, as the plug-in formula says;
    - a score of exactly 1 or 0 gives +inf or -inf for the estimate and bounds.
    """
    n = results.total
    if n == 0:
        return 0.0, -math.inf, math.inf
    freqs = [c / n for c in results.counts]
    mu = min(1.0, max(0.0, math.fsum(f * a for f, a in zip(freqs, results.SCORES, strict=True))))
    elo = score_to_elo(mu)
    if n == 1:
        return elo, -math.inf, math.inf
    var = math.fsum(f * (a - mu) ** 2 for f, a in zip(freqs, results.SCORES, strict=True))
    half = _Z95 * math.sqrt(var / n)
    low = score_to_elo(max(0.0, mu - half))
    high = score_to_elo(min(1.0, mu + half))
    return elo, min(low, elo), max(high, elo)


def constrained_mle(
    values: tuple[float, ...], probs: tuple[float, ...], mean: float
) -> tuple[float, ...]:
    """Multinomial of maximum likelihood for observed frequencies `probs` with mean `mean`.

    Maximise sum_i q_i log p_i subject to sum_i p_i = 1 and sum_i p_i a_i = s.
    Stationarity of the Lagrangian gives p_i = q_i / (1 + x (a_i - s)), where the
    multiplier x solves the secular equation f(x) = sum_i q_i d_i / (1 + x d_i) = 0
    with d_i = a_i - s (then sum p_i = 1 - x f(x) = 1 too). All p_i must stay
    positive, so x lies in (-1/max d, -1/min d); f is strictly decreasing there
    (f' = -sum q_i d_i^2 / (1 + x d_i)^2) and runs from +inf to -inf as long as
    the extreme cells have q > 0, so the root is unique and bisection on that
    bracket always converges (to adjacent floats). This is Proposition 1.1 of
    Van den Bergh's note "support_MLE_multinomial" behind fishtest's LLRcalc.

    Requires min(values) < mean < max(values) and positive probs at both extremes.
    """
    d = [a - mean for a in values]
    if not min(d) < 0.0 < max(d):
        raise ValueError(f"mean {mean} must lie strictly inside the support {values}")
    lo, hi = -1.0 / max(d), -1.0 / min(d)

    def f(x: float) -> float:
        total = 0.0
        for q, di in zip(probs, d, strict=True):
            den = 1.0 + x * di
            if den <= 0.0:  # outside the bracket because of rounding
                return math.inf if di > 0.0 else -math.inf
            total += q * di / den
        return total

    for _ in range(200):  # far more halvings than needed to reach adjacent floats
        mid = 0.5 * (lo + hi)
        if mid <= lo or mid >= hi:
            break
        if f(mid) > 0.0:
            lo = mid
        else:
            hi = mid
    x = 0.5 * (lo + hi)
    p = [q / (1.0 + x * di) for q, di in zip(probs, d, strict=True)]
    norm = math.fsum(p)
    return tuple(pi / norm for pi in p)


def regularized_counts(results: Results) -> tuple[float, ...]:
    """Counts with every empty cell replaced by PSEUDO_COUNT (fishtest's regularisation).

    This keeps both extreme cells positive, so the secular equation of
    `constrained_mle` always has a bracketed root, at the price of a negligible
    bias (a 1e-3 pair in each empty cell).
    """
    return tuple(float(c) if c > 0 else PSEUDO_COUNT for c in results.counts)


def llr(results: Results, elo0: float, elo1: float) -> float:
    """Generalised log-likelihood ratio of H1: elo == elo1 against H0: elo == elo0.

    Logistic Elo bounds become expected per-game scores s_k = elo_to_score(elo_k).
    With regularised counts n_i (total N) and frequencies q_i = n_i / N over the
    per-game scores a_i (0, 0.25, 0.5, 0.75, 1 for pairs), p_k is the MLE with mean
    s_k (`constrained_mle`) and LLR = sum_i n_i log(p1_i / p0_i)
    = N * sum_i q_i log(p1_i / p0_i), i.e. fishtest's LLR_logistic.
    Positive values favour H1. Returns 0.0 for no results or elo0 == elo1.
    """
    if results.total == 0 or elo0 == elo1:
        return 0.0
    if not (math.isfinite(elo0) and math.isfinite(elo1)):
        raise ValueError("Elo bounds must be finite")
    counts = regularized_counts(results)
    n = math.fsum(counts)
    q = tuple(c / n for c in counts)
    p0 = constrained_mle(results.SCORES, q, elo_to_score(elo0))
    p1 = constrained_mle(results.SCORES, q, elo_to_score(elo1))
    return math.fsum(
        c * (math.log(a) - math.log(b)) for c, a, b in zip(counts, p1, p0, strict=True)
    )


def sprt_bounds(alpha: float = 0.05, beta: float = 0.05) -> tuple[float, float]:
    """Wald's SPRT thresholds (log(beta / (1 - alpha)), log((1 - beta) / alpha)).

    alpha is the false-H1 rate, beta the false-H0 rate; both must lie in (0, 1).
    """
    if not (0.0 < alpha < 1.0 and 0.0 < beta < 1.0):
        raise ValueError(f"alpha and beta must lie in (0, 1), got {alpha}, {beta}")
    return math.log(beta / (1.0 - alpha)), math.log((1.0 - beta) / alpha)


def sprt_verdict(
    results: Results, elo0: float, elo1: float, alpha: float = 0.05, beta: float = 0.05
) -> str:
    """Wald's sequential test on `llr`: "H1" once LLR >= upper bound, "H0" once
    LLR <= lower bound, otherwise "open" (keep playing). Requires elo0 < elo1.
    """
    if not elo0 < elo1:
        raise ValueError(f"need elo0 < elo1, got {elo0}, {elo1}")
    lower, upper = sprt_bounds(alpha, beta)
    value = llr(results, elo0, elo1)
    if value >= upper:
        return "H1"
    if value <= lower:
        return "H0"
    return "open"


def fewest_pairs(
    elo0: float, elo1: float, alpha: float = 0.05, beta: float = 0.05
) -> tuple[int, int]:
    """The fewest pairs after which the test can decide: (for H1, for H0).

    The LLR of a pair is bounded: even a team that wins every pair twice gains only about
    log(s1 / s0) a pair (the regularised empty cells leave the constrained MLEs room to put
    the rest of their mass on the lowest score), so with elo0 0 and elo1 20 no record
    accepts H1 before 53 pairs, however one-sided. The first count is the fewest pairs of a
    record of double wins whose LLR reaches the upper bound, the second the fewest of double
    losses reaching the lower one (the LLR of such a record grows with its length, so a
    binary search finds them). Requires elo0 < elo1.
    """
    if not elo0 < elo1:
        raise ValueError(f"need elo0 < elo1, got {elo0}, {elo1}")
    lower, upper = sprt_bounds(alpha, beta)

    def first(decides: Callable[[int], bool]) -> int:
        high = 1
        while not decides(high):
            high *= 2
        low = high // 2  # decides(low) is false, or low is 0
        while high - low > 1:
            mid = (low + high) // 2
            if decides(mid):
                high = mid
            else:
                low = mid
        return high

    return (first(lambda n: llr(Pentanomial(ww=n), elo0, elo1) >= upper),
            first(lambda n: llr(Pentanomial(ll=n), elo0, elo1) <= lower))
