"""Tests for bdi.sprt: Elo conversions, pentanomial Elo estimate, GSPRT LLR and verdict.

The LLR is cross-checked against two brute-force computations written here without
any root finding: a refined grid search for the maximum of the dual function over
the Lagrange multiplier, and a direct grid search for the constrained maximum
likelihood over the probability simplex itself.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable

import numpy as np
import pytest
from numpy.typing import NDArray

from bdi.sprt import (
    PSEUDO_COUNT,
    Pentanomial,
    Trinomial,
    constrained_mle,
    elo_estimate,
    elo_to_score,
    fewest_pairs,
    llr,
    score_to_elo,
    sprt_bounds,
    sprt_verdict,
)

# ---------------------------------------------------------------- brute force


def _regularized(counts: tuple[int, ...]) -> NDArray[np.float64]:
    return np.array([float(c) if c > 0 else PSEUDO_COUNT for c in counts])


def _refine_max(
    fun: Callable[[NDArray[np.float64]], NDArray[np.float64]],
    lo: float,
    hi: float,
    points: int = 2001,
    rounds: int = 12,
) -> float:
    """Maximum of a concave 1-D function on (lo, hi) by repeatedly zooming a grid."""
    a, b = lo, hi
    best = -math.inf
    for _ in range(rounds):
        xs = np.linspace(a, b, points)[1:-1]
        ys = fun(xs)
        i = int(np.nanargmax(ys))
        best = max(best, float(ys[i]))
        step = xs[1] - xs[0]
        a, b = max(lo, xs[i] - 2 * step), min(hi, xs[i] + 2 * step)
    return best


def _dual_max(n: NDArray[np.float64], values: NDArray[np.float64], s: float) -> float:
    """max over the Lagrange multiplier x of g(x) = sum q_i log(1 + x (a_i - s)).

    sum n_i log p_i at the constrained MLE equals sum n_i log q_i - N * max_x g(x).
    """
    q = n / n.sum()
    d = values - s
    lo, hi = -1.0 / d.max(), -1.0 / d.min()

    def g(xs: NDArray[np.float64]) -> NDArray[np.float64]:
        den = 1.0 + np.outer(xs, d)
        with np.errstate(invalid="ignore", divide="ignore"):
            out: NDArray[np.float64] = (np.log(np.where(den > 0, den, np.nan)) * q).sum(axis=1)
        return out

    return _refine_max(g, lo, hi)


def llr_dual_grid(
    counts: tuple[int, ...], values: tuple[float, ...], e0: float, e1: float
) -> float:
    n = _regularized(counts)
    v = np.array(values)
    s0, s1 = (1 / (1 + 10 ** (-e / 400)) for e in (e0, e1))
    return float(n.sum()) * (_dual_max(n, v, s0) - _dual_max(n, v, s1))


def _trinomial_loglik_max(n: NDArray[np.float64], s: float) -> float:
    """Direct search over the simplex: p = (1 - D - W, D, W) with D/2 + W = s."""

    def loglik(w: NDArray[np.float64]) -> NDArray[np.float64]:
        p = np.stack([1 - 2 * s + w, 2 * (s - w), w], axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            out: NDArray[np.float64] = (np.log(np.where(p > 0, p, np.nan)) * n).sum(axis=1)
        return out

    return _refine_max(loglik, max(0.0, 2 * s - 1), s)


def _pentanomial_loglik_max(n: NDArray[np.float64], s: float) -> float:
    """Direct 3-D zooming grid over (p1, p2, p3); p4, p0 follow from the constraints."""
    lo, hi = np.zeros(3), np.ones(3)
    best = -math.inf
    for _ in range(16):
        axes = [np.linspace(lo[k], hi[k], 25) for k in range(3)]
        p1, p2, p3 = np.meshgrid(*axes, indexing="ij")
        p4 = s - 0.25 * p1 - 0.5 * p2 - 0.75 * p3
        p0 = 1 - p1 - p2 - p3 - p4
        p = np.stack([p0, p1, p2, p3, p4], axis=-1)
        with np.errstate(invalid="ignore", divide="ignore"):
            ll = (np.log(np.where(p > 0, p, np.nan)) * n).sum(axis=-1)
        if np.all(np.isnan(ll)):
            raise AssertionError("grid missed the feasible region")
        i = np.unravel_index(int(np.nanargmax(ll)), ll.shape)
        best = max(best, float(ll[i]))
        centre = np.array([axes[k][i[k]] for k in range(3)])
        width = (hi - lo) / 24 * 3
        lo, hi = np.maximum(centre - width, 0.0), np.minimum(centre + width, 1.0)
    return best


def llr_simplex_grid(counts: tuple[int, ...], e0: float, e1: float) -> float:
    n = _regularized(counts)
    s0, s1 = (1 / (1 + 10 ** (-e / 400)) for e in (e0, e1))
    search = _trinomial_loglik_max if len(counts) == 3 else _pentanomial_loglik_max
    return search(n, s1) - search(n, s0)


# ---------------------------------------------------------------- conversions


@pytest.mark.parametrize("elo", [-1200.0, -400.0, -35.5, -1.0, 0.0, 1.0, 20.0, 190.0, 800.0])
def test_elo_score_round_trip(elo: float) -> None:
    assert score_to_elo(elo_to_score(elo)) == pytest.approx(elo, abs=1e-9)


@pytest.mark.parametrize("score", [1e-6, 0.01, 0.25, 0.5, 0.6, 0.75, 0.99, 1 - 1e-6])
def test_score_elo_round_trip(score: float) -> None:
    assert elo_to_score(score_to_elo(score)) == pytest.approx(score, rel=1e-12)


def test_known_elo_values() -> None:
    assert score_to_elo(0.75) == pytest.approx(190.848501887865, abs=1e-9)
    assert score_to_elo(0.75) == pytest.approx(400 * math.log10(3), rel=1e-15)
    assert score_to_elo(0.25) == pytest.approx(-190.848501887865, abs=1e-9)
    assert score_to_elo(0.5) == 0.0 and math.copysign(1, score_to_elo(0.5)) == 1.0
    assert elo_to_score(400.0) == pytest.approx(10 / 11, rel=1e-15)
    assert elo_to_score(-400.0) == pytest.approx(1 / 11, rel=1e-15)
    assert score_to_elo(0.0) == -math.inf and score_to_elo(1.0) == math.inf
    assert elo_to_score(math.inf) == 1.0 and elo_to_score(-math.inf) == 0.0
    assert elo_to_score(1e6) == 1.0 and elo_to_score(-1e6) == 0.0  # no OverflowError
    with pytest.raises(ValueError):
        score_to_elo(1.5)


# ---------------------------------------------------------------- containers


def test_pentanomial_from_pair_scores() -> None:
    p = Pentanomial.from_pair_scores([0, 0.5, 1, 1, 2, 1.5, 2, 2])
    assert p == Pentanomial(1, 1, 2, 1, 3)
    assert p.total == 8 and p.counts == (1, 1, 2, 1, 3)
    assert Pentanomial.from_pair_scores([]).total == 0
    with pytest.raises(ValueError):
        Pentanomial.from_pair_scores([0.3])
    with pytest.raises(ValueError):
        Pentanomial.from_pair_scores([2.5])
    with pytest.raises(ValueError):
        Pentanomial(-1, 0, 0, 0, 0)


def test_trinomial_from_game_scores() -> None:
    t = Trinomial.from_game_scores([1, 1, 0.5, 0, 1])
    assert t == Trinomial(losses=1, draws=1, wins=3) and t.total == 5
    with pytest.raises(ValueError):
        Trinomial.from_game_scores([0.25])


# ---------------------------------------------------------------- Elo estimate


def test_elo_estimate_matches_direct_computation() -> None:
    p = Pentanomial(3, 5, 8, 5, 3)
    per_game = np.repeat(np.array(Pentanomial.SCORES), p.counts)  # pair score / 2
    mu, se = per_game.mean(), per_game.std() / math.sqrt(p.total)
    elo, low, high = elo_estimate(p)
    assert elo == pytest.approx(0.0, abs=1e-9)
    assert low == pytest.approx(score_to_elo(mu - 1.959963984540054 * se), rel=1e-9)
    assert high == pytest.approx(score_to_elo(mu + 1.959963984540054 * se), rel=1e-9)
    assert high == pytest.approx(-low, rel=1e-9)  # symmetric counts, symmetric interval
    assert low == pytest.approx(-84.3405, abs=1e-4)


def test_elo_estimate_skewed_and_clipped() -> None:
    elo, low, high = elo_estimate(Pentanomial(1, 2, 4, 10, 15))
    assert low < elo < high
    assert elo == pytest.approx(score_to_elo((0.5 + 2 + 7.5 + 15) / 32), rel=1e-12)
    # Two pairs scoring 1 and 2: mu = 0.75, se = 0.25 / sqrt(2); upper end clipped at 1.
    elo, low, high = elo_estimate(Pentanomial(0, 0, 1, 0, 1))
    assert elo == pytest.approx(190.8485, abs=1e-4)
    assert low == pytest.approx(score_to_elo(0.75 - 1.959963984540054 * 0.25 / math.sqrt(2)))
    assert high == math.inf


def test_elo_estimate_interval_contains_estimate_and_narrows() -> None:
    base = (2, 6, 10, 8, 4)
    widths = []
    for k in (1, 4, 16, 64):
        elo, low, high = elo_estimate(Pentanomial(*(k * c for c in base)))
        assert low < elo < high
        assert elo == pytest.approx(score_to_elo(0.55), rel=1e-12)  # same mean every k
        widths.append(high - low)
    for wide, narrow in itertools.pairwise(widths):
        assert 0.45 < narrow / wide < 0.55  # 4x the pairs: about half the width


def test_elo_estimate_degenerate_cases() -> None:
    inf = math.inf
    assert elo_estimate(Pentanomial()) == (0.0, -inf, inf)
    assert elo_estimate(Pentanomial(0, 0, 0, 0, 10)) == (inf, inf, inf)
    assert elo_estimate(Pentanomial(7, 0, 0, 0, 0)) == (-inf, -inf, -inf)
    assert elo_estimate(Pentanomial(0, 0, 9, 0, 0)) == (0.0, 0.0, 0.0)
    elo, low, high = elo_estimate(Pentanomial(0, 0, 0, 1, 0))
    assert elo == pytest.approx(190.8485, abs=1e-4) and (low, high) == (-inf, inf)
    elo, low, high = elo_estimate(Trinomial(2, 5, 3))
    assert low < elo < high and elo == pytest.approx(score_to_elo(0.55), rel=1e-12)


# ---------------------------------------------------------------- LLR


def test_sprt_bounds() -> None:
    lower, upper = sprt_bounds()
    assert lower == pytest.approx(-math.log(19)) and upper == pytest.approx(math.log(19))
    lower, upper = sprt_bounds(alpha=0.05, beta=0.10)
    assert lower == pytest.approx(math.log(0.10 / 0.95))
    assert upper == pytest.approx(math.log(0.90 / 0.05))
    with pytest.raises(ValueError):
        sprt_bounds(alpha=0.0)


def test_llr_zero_when_hypotheses_coincide() -> None:
    for p in (Pentanomial(3, 5, 8, 5, 3), Pentanomial(0, 0, 0, 0, 10), Pentanomial(1, 0, 0, 0, 0)):
        assert llr(p, 10.0, 10.0) == 0.0
    assert llr(Pentanomial(), 0.0, 20.0) == 0.0


def test_llr_sign_and_symmetries() -> None:
    strong = Pentanomial(1, 2, 10, 20, 30)
    weak = Pentanomial(30, 20, 10, 2, 1)  # the same results seen from the other side
    assert llr(strong, 0.0, 20.0) > 3.0
    assert llr(weak, 0.0, 20.0) < -3.0
    assert llr(strong, 20.0, 0.0) == pytest.approx(-llr(strong, 0.0, 20.0), rel=1e-12)
    assert llr(weak, 0.0, -20.0) == pytest.approx(llr(strong, 0.0, 20.0), rel=1e-9)
    # With every cell populated there is no regularisation and the LLR is linear in N.
    p = Pentanomial(3, 5, 8, 5, 3)
    assert llr(Pentanomial(*(7 * c for c in p.counts)), 0.0, 50.0) == pytest.approx(
        7 * llr(p, 0.0, 50.0), rel=1e-10
    )


def test_constrained_mle_hits_the_mean() -> None:
    q = (0.1, 0.2, 0.4, 0.2, 0.1)
    for s in (0.05, 0.3, 0.5, 0.77, 0.99):
        p = constrained_mle(Pentanomial.SCORES, q, s)
        assert sum(p) == pytest.approx(1.0, abs=1e-12)
        assert sum(a * pi for a, pi in zip(Pentanomial.SCORES, p, strict=True)) == pytest.approx(
            s, abs=1e-12
        )
    assert constrained_mle(Pentanomial.SCORES, q, 0.5) == pytest.approx(q, abs=1e-12)
    with pytest.raises(ValueError):
        constrained_mle(Pentanomial.SCORES, q, 1.0)


LLR_CASES = [
    ((3, 5, 8, 5, 3), 0.0, 50.0),
    ((1, 2, 4, 10, 15), 0.0, 100.0),
    ((15, 10, 4, 2, 1), -50.0, 0.0),
    ((0, 0, 24, 0, 0), 0.0, 10.0),
    ((10, 0, 0, 0, 10), 0.0, 20.0),
    ((0, 0, 0, 0, 10), 0.0, 5.0),
    ((2, 3, 5, 7, 3), -20.0, 20.0),
    ((50, 60, 80, 60, 50), 0.0, 4.0),
    ((1, 60, 500, 1200, 600), 0.0, 2.0),
    ((0, 3, 0, 0, 1), 0.0, 300.0),
]


@pytest.mark.parametrize(("counts", "elo0", "elo1"), LLR_CASES)
def test_llr_matches_dual_grid_search(counts: tuple[int, ...], elo0: float, elo1: float) -> None:
    expected = llr_dual_grid(counts, Pentanomial.SCORES, elo0, elo1)
    assert llr(Pentanomial(*counts), elo0, elo1) == pytest.approx(expected, rel=1e-7, abs=1e-9)


@pytest.mark.parametrize(("counts", "elo0", "elo1"), [c for c in LLR_CASES if min(c[0]) > 0])
def test_llr_matches_simplex_grid_search(counts: tuple[int, ...], elo0: float, elo1: float) -> None:
    expected = llr_simplex_grid(counts, elo0, elo1)
    assert llr(Pentanomial(*counts), elo0, elo1) == pytest.approx(expected, rel=1e-5, abs=1e-6)


@pytest.mark.parametrize(
    ("counts", "elo0", "elo1"),
    [
        ((10, 20, 30), 0.0, 30.0),
        ((30, 10, 5), -100.0, 0.0),
        ((0, 40, 2), 0.0, 10.0),
        ((5, 0, 5), 0.0, 50.0),
        ((0, 0, 12), 0.0, 100.0),
    ],
)
def test_trinomial_llr_matches_simplex_grid_search(
    counts: tuple[int, ...], elo0: float, elo1: float
) -> None:
    got = llr(Trinomial(*counts), elo0, elo1)
    assert got == pytest.approx(llr_simplex_grid(counts, elo0, elo1), rel=1e-7, abs=1e-9)
    assert got == pytest.approx(
        llr_dual_grid(counts, Trinomial.SCORES, elo0, elo1), rel=1e-7, abs=1e-9
    )


# ---------------------------------------------------------------- verdict


def test_verdict_h1_for_clearly_better_team() -> None:
    shape = (5, 15, 40, 25, 15)  # per-game score 0.575, about +52 Elo
    verdicts = [sprt_verdict(Pentanomial(*(k * c for c in shape)), 0.0, 20.0) for k in (1, 2, 5)]
    assert verdicts == ["open", "H1", "H1"]
    assert llr(Pentanomial(*shape), 0.0, 20.0) == pytest.approx(2.37078, abs=1e-4)


def test_verdict_h0_for_equal_team() -> None:
    shape = (5, 20, 50, 20, 5)  # symmetric: score exactly 0.5
    verdicts = [sprt_verdict(Pentanomial(*(k * c for c in shape)), 0.0, 20.0) for k in (1, 3, 4)]
    assert verdicts == ["open", "open", "H0"]
    assert sprt_verdict(Pentanomial(), 0.0, 20.0) == "open"


def test_verdict_sequential_pairs() -> None:
    # A deterministic stream of pair scores from a team that wins most pairs.
    cycle = [2, 1.5, 1, 2, 0.5, 1.5, 1, 2, 0, 1.5]
    seen: list[float] = []
    first_h1 = None
    for i in range(400):
        seen.append(cycle[i % len(cycle)])
        if sprt_verdict(Pentanomial.from_pair_scores(seen), 0.0, 50.0) == "H1":
            first_h1 = len(seen)
            break
    assert first_h1 is not None and 5 < first_h1 < 100
    with pytest.raises(ValueError):
        sprt_verdict(Pentanomial(1, 1, 1, 1, 1), 20.0, 0.0)


@pytest.mark.parametrize(("bounds", "for_h1", "for_h0"), [
    ((0.0, 20.0), 53, 50),   # fishtest's usual bounds: 53 straight double wins to accept H1
    ((0.0, 10.0), 104, 101),
    ((-10.0, 10.0), 52, 52),  # symmetric bounds: as many for either
    ((0.0, 50.0), 23, 20),
    ((0.0, 100.0), 12, 9),
])
def test_fewest_pairs_to_decide(bounds: tuple[float, float], for_h1: int, for_h0: int) -> None:
    assert fewest_pairs(*bounds) == (for_h1, for_h0)
    # the most one-sided records decide there, and not one pair sooner
    assert sprt_verdict(Pentanomial(ww=for_h1), *bounds) == "H1"
    assert sprt_verdict(Pentanomial(ww=for_h1 - 1), *bounds) == "open"
    assert sprt_verdict(Pentanomial(ll=for_h0), *bounds) == "H0"
    assert sprt_verdict(Pentanomial(ll=for_h0 - 1), *bounds) == "open"
    # no record of fewer pairs decides: every pentanomial of for_h1 - 1 pairs, in steps
    n = min(for_h1, for_h0) - 1
    for ll in range(0, n + 1, max(1, n // 4)):
        for ww in range(0, n - ll + 1, max(1, n // 4)):
            rest = n - ll - ww
            record = Pentanomial(ll, rest // 3, rest - 2 * (rest // 3), rest // 3, ww)
            assert sprt_verdict(record, *bounds) == "open", record


def test_fewest_pairs_needs_ordered_bounds() -> None:
    with pytest.raises(ValueError):
        fewest_pairs(20.0, 0.0)
