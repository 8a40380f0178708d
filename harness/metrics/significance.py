"""Significance tests of B - A on route runs, their multiplicity correction and the verdict.

Permutation tests for paired rows (``sign_flip_pvalue``, ``paired_ratio_pvalue``: each pair's A
and B are exchangeable under the null) and for rows that cannot be paired
(``stratified_permutation_pvalue``: labels shuffled within each route), the exact conditional
test of two pooled Poisson rates (``poisson_rate_comparison_pvalue``), Holm's adjustment over
several tests (``holm``) and the reading of an interval on B - A (``verdict``). Random patterns
are drawn from ``PCG64(seed)``; with at most 16 pairs every sign pattern is enumerated instead.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Iterable, Iterator, Sequence
from typing import get_args

import numpy as np
import numpy.typing as npt
from scipy import stats as sps

from harness.metrics.design import (
    CHUNK_CELLS,
    Alternative,
    FloatArray,
    Interval,
    Verdict,
    finite_values,
    group_codes,
)

_EXACT_SIGN_FLIP_MAX_N = 16  # 2^16 = 65536 sign patterns: enumerate all of them up to here
_TIE_RTOL = 1e-10  # relative tolerance for "as extreme as observed" in the sign-flip test


def _all_sign_patterns(n: int) -> FloatArray:
    """Every +-1 pattern of length n: [2^n, n]."""
    bits = (np.arange(2**n, dtype=np.int64)[:, None] >> np.arange(n, dtype=np.int64)) & 1
    return (2 * bits - 1).astype(np.float64)


def _check_alternative(alternative: str) -> None:
    if alternative not in get_args(Alternative):
        raise ValueError(f"alternative must be one of {get_args(Alternative)}, got {alternative!r}")


def _count_extreme(stats: FloatArray, observed: float, tol: float, alternative: Alternative) -> int:
    """How many permutation statistics [m] are as extreme as ``observed`` (within tol).

    two-sided: |stat| >= |observed|; less: stat <= observed; greater: stat >= observed.
    A NaN statistic (a permutation with an empty denominator) counts as extreme: conservative.
    """
    if alternative == "two-sided":
        hit = np.abs(stats) >= abs(observed) - tol
    elif alternative == "less":
        hit = stats <= observed + tol
    else:
        hit = stats >= observed - tol
    return int(np.sum(hit | np.isnan(stats)))


def _sign_flip_chunks(n: int, n_perm: int, seed: int) -> Iterator[FloatArray]:
    """Sign patterns [m, n] in chunks: all 2^n of them for n <= 16, else n_perm random ones."""
    if n <= _EXACT_SIGN_FLIP_MAX_N:
        yield _all_sign_patterns(n)
        return
    rng = np.random.Generator(np.random.PCG64(seed))
    chunk = max(1, CHUNK_CELLS // n)
    for start in range(0, n_perm, chunk):
        yield rng.choice(np.array([-1.0, 1.0]), size=(min(chunk, n_perm - start), n))


def _permutation_p(hits: int, n: int, n_perm: int) -> float:
    """Exact share for n <= 16 (all 2^n patterns), else the (1 + hits) / (1 + n_perm) Monte Carlo convention."""
    return hits / 2.0**n if n <= _EXACT_SIGN_FLIP_MAX_N else (1 + hits) / (1 + n_perm)


def sign_flip_pvalue(
    diffs: npt.ArrayLike, *, n_perm: int = 10000, seed: int = 0, alternative: Alternative = "two-sided"
) -> float:
    """Paired permutation p-value for mean(diffs) == 0.

    diffs: float [n], B - A per pair (same route and seed). Under the null, A and B are
    exchangeable within each pair, so each difference's sign is a fair coin. Statistic
    sum(diffs): two-sided |sum|, ``"less"`` (B lower) small sums, ``"greater"`` large ones.
    n <= 16: exact over all 2^n sign patterns; otherwise Monte Carlo,
    (1 + hits) / (1 + n_perm). All-zero diffs give 1.0, no diffs NaN. For a routes-sampled
    question pass one mean difference per route.
    """
    _check_alternative(alternative)
    d = finite_values(diffs, "diffs")
    if d.size == 0:
        return math.nan
    if not np.any(d):
        return 1.0
    if d.size > _EXACT_SIGN_FLIP_MAX_N and n_perm < 1:
        raise ValueError(f"n_perm must be >= 1, got {n_perm}")
    observed = float(np.sum(d))
    tol = _TIE_RTOL * float(np.sum(np.abs(d)))  # so float noise does not break ties with the observed pattern
    hits = sum(_count_extreme(signs @ d, observed, tol, alternative) for signs in _sign_flip_chunks(d.size, n_perm, seed))
    return _permutation_p(hits, d.size, n_perm)


def paired_ratio_pvalue(
    numer_a: npt.ArrayLike,
    denom_a: npt.ArrayLike,
    numer_b: npt.ArrayLike,
    denom_b: npt.ArrayLike,
    *,
    n_perm: int = 10000,
    seed: int = 0,
    alternative: Alternative = "two-sided",
) -> float:
    """Paired permutation p-value for ratio_B == ratio_A, ratio = sum(numer) / sum(denom).

    numer_*, denom_*: float [n], one entry per pair (same route and seed), e.g. infraction
    counts and km driven. Under the null A's and B's runs of a pair are exchangeable, so
    each pair swaps its (numer, denom) between A and B with probability 1/2; the statistic
    is ratio_B - ratio_A (``alternative`` as in ``sign_flip_pvalue``). Exact for n <= 16,
    else Monte Carlo. With every denom 1 this is ``sign_flip_pvalue(numer_b - numer_a)``.
    NaN when either observed denominator sum is 0; 1.0 when every numerator is 0.
    """
    _check_alternative(alternative)
    na, da = finite_values(numer_a, "numer_a"), finite_values(denom_a, "denom_a")
    nb, db = finite_values(numer_b, "numer_b"), finite_values(denom_b, "denom_b")
    if not na.size == da.size == nb.size == db.size:
        raise ValueError(f"numer_a, denom_a, numer_b, denom_b have {na.size}, {da.size}, {nb.size}, {db.size} entries")
    sums = np.array([na.sum(), da.sum(), nb.sum(), db.sum()])  # [4] NA, DA, NB, DB
    if na.size == 0 or sums[1] == 0.0 or sums[3] == 0.0:
        return math.nan
    if not (np.any(na) or np.any(nb)):
        return 1.0
    if na.size > _EXACT_SIGN_FLIP_MAX_N and n_perm < 1:
        raise ValueError(f"n_perm must be >= 1, got {n_perm}")
    observed = float(sums[2] / sums[3] - sums[0] / sums[1])
    tol = _TIE_RTOL * float(np.sum(np.abs(nb)) / sums[3] + np.sum(np.abs(na)) / sums[1])
    dn, dd = na - nb, da - db  # [n] what a swap moves from A to B
    hits = 0
    with np.errstate(divide="ignore", invalid="ignore"):
        for signs in _sign_flip_chunks(na.size, n_perm, seed):
            swap = (1.0 - signs) / 2.0  # [m, n] 1 where the pair swaps
            moved_n, moved_d = swap @ dn, swap @ dd  # [m]
            stats = (sums[2] + moved_n) / (sums[3] + moved_d) - (sums[0] - moved_n) / (sums[1] - moved_d)  # [m]
            hits += _count_extreme(stats, observed, tol, alternative)
    return _permutation_p(hits, na.size, n_perm)


def stratified_permutation_pvalue(
    numer: npt.ArrayLike,
    denom: npt.ArrayLike,
    is_b: npt.ArrayLike,
    strata: Iterable[Hashable],
    *,
    n_perm: int = 10000,
    seed: int = 0,
    alternative: Alternative = "two-sided",
) -> float:
    """Monte Carlo permutation p-value for ratio_B == ratio_A when rows cannot be paired.

    numer, denom: float [n] per row of both runs (denom 1 for a plain mean); is_b: bool [n],
    True for B's rows; strata: hashable [n], the route of each row. Under the null the A/B
    labels are exchangeable *within* each route (routes fixed), so labels are shuffled
    inside every route; statistic ratio_B - ratio_A, (1 + hits) / (1 + n_perm).
    NaN when either side's observed denominator sum is 0.
    """
    _check_alternative(alternative)
    num, den = finite_values(numer, "numer"), finite_values(denom, "denom")
    label = np.asarray(is_b, dtype=bool).reshape(-1)  # [n]
    if not num.size == den.size == label.size:
        raise ValueError(f"numer, denom, is_b have {num.size}, {den.size}, {label.size} entries")
    if n_perm < 1:
        raise ValueError(f"n_perm must be >= 1, got {n_perm}")
    codes = group_codes(strata, num.size)
    totals = np.array([num.sum(), den.sum()])  # [2]
    b_sums = np.array([num[label].sum(), den[label].sum()])  # [2]
    if num.size == 0 or b_sums[1] == 0.0 or totals[1] - b_sums[1] == 0.0:
        return math.nan
    if not np.any(num):
        return 1.0
    observed = float(b_sums[0] / b_sums[1] - (totals[0] - b_sums[0]) / (totals[1] - b_sums[1]))
    tol = _TIE_RTOL * float(np.sum(np.abs(num)) / min(b_sums[1], totals[1] - b_sums[1]))
    order = np.argsort(codes, kind="stable")  # rows grouped by stratum
    num, den, label, codes = num[order], den[order], label[order], codes[order]
    rng = np.random.Generator(np.random.PCG64(seed))
    chunk = max(1, CHUNK_CELLS // num.size)
    hits = 0
    with np.errstate(divide="ignore", invalid="ignore"):
        for start in range(0, n_perm, chunk):
            m = min(chunk, n_perm - start)
            perm = np.argsort(codes[None, :] * 2.0 + rng.random((m, num.size)), axis=1)  # [m, n], within strata
            shuffled = label[perm].astype(np.float64)  # [m, n] 1 where the row is labelled B
            nb, db = shuffled @ num, shuffled @ den  # [m]
            stats = nb / db - (totals[0] - nb) / (totals[1] - db)  # [m]
            hits += _count_extreme(stats, observed, tol, alternative)
    return (1 + hits) / (1 + n_perm)


def poisson_rate_comparison_pvalue(
    count_a: int, exposure_a: float, count_b: int, exposure_b: float, *, alternative: Alternative = "greater"
) -> float:
    """Exact conditional test of rate_B == rate_A for two pooled Poisson counts.

    Given n = count_a + count_b events, count_b ~ Binomial(n, exposure_b / (exposure_a + exposure_b))
    under the null (the two rates equal); ``"greater"``: B's rate is higher (p = P(X >= count_b)),
    ``"less"``: lower, ``"two-sided"``: scipy's exact binomial two-sided p. exposures in the rate's
    denominator unit (km). No events gives 1.0; a non-positive exposure NaN.
    """
    _check_alternative(alternative)
    for k in (count_a, count_b):
        if k < 0 or int(k) != k:
            raise ValueError(f"counts must be non-negative integers, got {k}")
    if not (exposure_a > 0.0 and exposure_b > 0.0):
        return math.nan
    n = int(count_a) + int(count_b)
    if n == 0:
        return 1.0
    share = exposure_b / (exposure_a + exposure_b)
    return float(sps.binomtest(int(count_b), n, share, alternative=alternative).pvalue)


def holm(pvalues: Sequence[float]) -> list[float]:
    """Holm-Bonferroni adjusted p-values, in input order: running max of (m - i) * p_(i), capped at 1."""
    p = np.asarray(pvalues, dtype=np.float64).reshape(-1)  # [m]
    if np.any(~np.isfinite(p)) or np.any((p < 0) | (p > 1)):
        raise ValueError("p-values must lie in [0, 1]")
    order = np.argsort(p, kind="stable")
    factors = p.size - np.arange(p.size)  # [m] m, m-1, ..., 1
    adjusted_sorted = np.minimum(1.0, np.maximum.accumulate(factors * p[order]))
    adjusted = np.empty_like(p)
    adjusted[order] = adjusted_sorted
    return [float(x) for x in adjusted]


def verdict(interval: Interval, *, higher_is_better: bool = True) -> Verdict:
    """Read an interval on B - A: "better"/"worse" only when it excludes 0, otherwise no detectable difference."""
    if not interval.excludes(0.0):
        return "no detectable difference"
    b_higher = interval.low > 0.0
    return "better" if b_higher == higher_is_better else "worse"
