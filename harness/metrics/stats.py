"""Intervals and paired comparisons for route runs: the numbers a conclusion can rest on.

A run yields one row per (route, seed): DS (0-100), RC, IS (0-1), infractions per km, ...
A mean ± std over seeds says how much the runs wobbled, not how well the mean is known,
and cannot tell whether run B beats run A. This module supplies intervals on every number
and paired tests of B - A. It is pure: numpy and scipy only, no I/O, no global seeding;
every random function takes an explicit ``seed`` and draws from ``PCG64(seed)``.

Two designs say what the interval is about (``Design``):

``"routes-fixed"`` (the default)
    The suite's routes *are* the benchmark, as the leaderboard treats them; only the
    seeds (simulation chaos, traffic) are random. Stratified bootstrap: every replicate
    keeps every route and resamples, with replacement, the seeds *within* each route;
    the statistic is the plain mean over all rows, as the leaderboard averages. A route
    with one seed carries no seed variation and is held fixed (the interval's ``note``
    says so); with one seed on *every* route the interval is undefined (NaN bounds),
    never a zero-width interval.

``"routes-sampled"``
    The routes are a sample from a population of routes, and the conclusion is meant to
    carry over to routes not in the suite. Two-stage bootstrap: draw routes with
    replacement, then seeds with replacement within each drawn route. Wider whenever
    routes differ from each other. Undefined with fewer than two routes.

Bootstrap intervals are percentile intervals, by default *expanded* (Hesterberg 2015): with
2-5 seeds per route the plain percentile interval is too narrow (plug-in variance, z for t;
in simulation about 89-90 % coverage at nominal 95 % for 6 routes x 5 seeds, 86 % with 3
seeds, 77 % with 2), so the quantiles are read further out, at a tail level computed from the
design's degrees of freedom (then about 94 %, 94 %, 89 %); ``expand=False`` gives the plain one. Paired comparisons pass ``diffs = B - A``
row by row (same route, same seed) to ``bootstrap_mean`` (interval of the mean
difference), ``sign_flip_pvalue`` (permutation test), ``verdict`` and
``min_detectable_difference``; ``correlation`` reports how much the pairing helped.
Infraction rates use ``poisson_rate`` (exact, treats all exposure as one Poisson process)
or, to respect the design, ``bootstrap_ratio`` (ratio of sums); proportions (success rate)
``binomial_proportion``. A paired difference of ratios (B's per-km rate minus A's on the same
pairs) gets ``paired_ratio_difference`` and ``paired_ratio_pvalue`` (pairs swap A and B);
two runs that cannot be paired get ``unpaired_ratio_difference`` and
``stratified_permutation_pvalue`` (labels permuted within each route); a one-sided exact
comparison of two pooled Poisson rates is ``poisson_rate_comparison_pvalue``.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np
import numpy.typing as npt
from scipy import stats as sps

Design = Literal["routes-fixed", "routes-sampled"]
Verdict = Literal["better", "worse", "no detectable difference"]
Alternative = Literal["two-sided", "less", "greater"]  # of B - A: "less" = B lower than A

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

_EXACT_SIGN_FLIP_MAX_N = 16  # 2^16 = 65536 sign patterns: enumerate all of them up to here
_CHUNK_CELLS = 2_000_000  # bound on replicate-chunk size [index cells], keeps memory at a few 10 MB
_TIE_RTOL = 1e-10  # relative tolerance for "as extreme as observed" in the sign-flip test


@dataclass(frozen=True)
class Interval:
    """A point estimate with a two-sided interval at ``level`` (e.g. 0.95)."""

    estimate: float
    low: float
    high: float
    level: float
    method: str  # e.g. "bootstrap routes-fixed, 4000 replicates, seed 0, expanded percentile"
    note: str = ""  # why the bounds are NaN, or what the interval leaves out

    def excludes(self, value: float = 0.0) -> bool:
        """True when ``value`` lies strictly outside [low, high]; False when the bounds are NaN."""
        if math.isnan(self.low) or math.isnan(self.high):
            return False
        return value < self.low or value > self.high

    def half_width(self) -> float:
        """(high - low) / 2, NaN when the bounds are."""
        return (self.high - self.low) / 2.0


# ---------------------------------------------------------------- input checks and layout


def _check_design(design: str) -> None:
    if design not in get_args(Design):
        raise ValueError(f"design must be one of {get_args(Design)}, got {design!r}")


def _check_level(level: float) -> None:
    if not 0.0 < level < 1.0:
        raise ValueError(f"level must lie in (0, 1), got {level}")


def _as_finite(values: npt.ArrayLike, name: str) -> FloatArray:
    arr = np.asarray(values, dtype=np.float64).reshape(-1)  # [n]
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (drop or impute failed rows first)")
    return arr


def _group_codes(groups: Iterable[Hashable], n: int) -> IntArray:
    """Integer code per row [n], codes 0..G-1 in order of first appearance."""
    labels = list(groups)
    if len(labels) != n:
        raise ValueError(f"groups has {len(labels)} entries for {n} values")
    index: dict[Hashable, int] = {}
    return np.array([index.setdefault(g, len(index)) for g in labels], dtype=np.int64)


@dataclass(frozen=True)
class _Layout:
    """Rows arranged by group: ``members[g, :sizes[g]]`` are the row indices of group g."""

    members: IntArray  # [G, max_n] row indices, padded with 0 beyond sizes[g]
    sizes: IntArray  # [G] rows per group (seeds per route)


def _layout(codes: IntArray) -> _Layout:
    sizes = np.bincount(codes).astype(np.int64)  # [G]
    members = np.zeros((sizes.size, int(sizes.max())), dtype=np.int64)  # [G, max_n]
    for g in range(sizes.size):
        rows = np.flatnonzero(codes == g)
        members[g, : rows.size] = rows
    return _Layout(members, sizes)


def _undefined_reason(sizes: IntArray, design: Design) -> str:
    """Why no interval exists under ``design`` ("" when one does)."""
    if design == "routes-fixed" and not np.any(sizes >= 2):
        return "routes-fixed needs a route with >= 2 seeds: one seed per route carries no seed variation"
    if design == "routes-sampled" and sizes.size < 2:
        return "routes-sampled needs >= 2 routes to see between-route variation"
    return ""


def _held_fixed_note(sizes: IntArray, design: Design) -> str:
    singles = int(np.sum(sizes == 1))
    if design != "routes-fixed" or singles == 0:
        return ""
    return f"{singles} of {sizes.size} routes have one seed: held fixed, their seed variation is not in the interval"


# ---------------------------------------------------------------- bootstrap machinery


def _replicate_rows(
    layout: _Layout, design: Design, n_rep: int, rng: np.random.Generator
) -> tuple[IntArray, npt.NDArray[np.bool_]]:
    """Row indices drawn by ``n_rep`` replicates, with a mask of the slots in use.

    Returns rows [n_rep, G, max_n] and mask [n_rep, G, max_n]: slot (b, k, j) is seed j of
    the k-th route drawn in replicate b (routes-fixed: the k-th route itself).
    """
    n_groups, max_n = layout.members.shape
    if design == "routes-fixed":
        picks = np.broadcast_to(np.arange(n_groups), (n_rep, n_groups))  # [n_rep, G]
    else:
        picks = rng.integers(0, n_groups, size=(n_rep, n_groups))  # [n_rep, G]
    sizes = layout.sizes[picks][..., None]  # [n_rep, G, 1]
    seeds = rng.integers(0, sizes, size=(n_rep, n_groups, max_n))  # [n_rep, G, max_n], < size of its route
    rows = layout.members[picks[..., None], seeds]  # [n_rep, G, max_n]
    mask = np.arange(max_n) < sizes  # [n_rep, G, max_n]
    return rows, mask


def _replicate_sums(
    columns: FloatArray, layout: _Layout, design: Design, n_boot: int, seed: int
) -> tuple[FloatArray, FloatArray]:
    """Per-replicate sums of each column and row counts.

    columns [k, n] -> (sums [k, n_boot], counts [n_boot]). Replicates are drawn in chunks
    of at most ``_CHUNK_CELLS`` index cells.
    """
    rng = np.random.Generator(np.random.PCG64(seed))
    chunk = max(1, _CHUNK_CELLS // layout.members.size)
    sums = np.empty((columns.shape[0], n_boot), dtype=np.float64)
    counts = np.empty(n_boot, dtype=np.float64)
    for start in range(0, n_boot, chunk):
        stop = min(n_boot, start + chunk)
        rows, mask = _replicate_rows(layout, design, stop - start, rng)
        sums[:, start:stop] = np.sum(columns[:, rows] * mask, axis=(2, 3))
        counts[start:stop] = mask.sum(axis=(1, 2))
    return sums, counts


def _within_route_ss(residuals: FloatArray, codes: IntArray) -> tuple[IntArray, FloatArray]:
    """Rows per route [G] and each route's sum of squared deviations from its mean [G]."""
    sizes = np.bincount(codes).astype(np.int64)  # [G]
    means = np.bincount(codes, weights=residuals) / sizes  # [G]
    return sizes, np.bincount(codes, weights=(residuals - means[codes]) ** 2).astype(np.float64)


def _expanded_tail(residuals: FloatArray, codes: IntArray, design: Design, level: float) -> float:
    """Tail probability of the expanded percentile interval (Hesterberg 2015).

    The bootstrap variance is the plug-in one, too small by c = unbiased / plug-in, and the
    percentile interval uses z where t belongs; both matter with 2-5 seeds per route. So the
    quantiles are read at Phi(-sqrt(c) * t_{1 - (1 - level)/2, df}) instead of (1 - level)/2.
    routes-fixed: c = sum n_g s_g^2 / sum (n_g - 1) s_g^2, df by Welch-Satterthwaite over the
    routes with >= 2 seeds; routes-sampled: c = G / (G - 1), df = G - 1.
    residuals: float [n], the rows' deviations in the statistic's linearisation.
    """
    tail = (1.0 - level) / 2.0
    if design == "routes-sampled":
        n_groups = int(codes.max()) + 1
        c, df = n_groups / (n_groups - 1), float(n_groups - 1)
    else:
        sizes, ss = _within_route_ss(residuals, codes)
        df_g = sizes - 1  # [G]
        w = np.where(df_g > 0, sizes * ss / np.maximum(df_g, 1), 0.0)  # [G] n_g s_g^2
        if float(np.sum(ss)) == 0.0:
            return tail  # no seed variation at all: every quantile is the same number
        c = float(np.sum(w) / np.sum(ss))
        df = float(np.sum(w) ** 2 / np.sum(np.where(df_g > 0, w**2 / np.maximum(df_g, 1), 0.0)))
    return float(sps.norm.cdf(-math.sqrt(c) * sps.t.ppf(1.0 - tail, df)))


def _tail(residuals: FloatArray, codes: IntArray, design: Design, level: float, expand: bool) -> float:
    return _expanded_tail(residuals, codes, design, level) if expand else (1.0 - level) / 2.0


def _percentile_bounds(replicates: FloatArray, tail: float) -> tuple[float, float]:
    """Quantiles of the replicates [n_boot] at tail and 1 - tail."""
    low, high = np.quantile(replicates, [tail, 1.0 - tail])
    return float(low), float(high)


def _method(design: Design, n_boot: int, seed: int, expand: bool) -> str:
    kind = "expanded percentile" if expand else "percentile"
    return f"bootstrap {design}, {n_boot} replicates, seed {seed}, {kind}"


def _check_n_boot(n_boot: int) -> None:
    if n_boot < 1:
        raise ValueError(f"n_boot must be >= 1, got {n_boot}")


def _check_boot(design: str, level: float, n_boot: int) -> None:
    _check_design(design)
    _check_level(level)
    _check_n_boot(n_boot)


def bootstrap_replicates(
    values: npt.ArrayLike,
    groups: Iterable[Hashable],
    *,
    design: Design = "routes-fixed",
    n_boot: int = 4000,
    seed: int = 0,
) -> FloatArray:
    """The bootstrap distribution of the mean over rows: [n_boot] replicate means.

    values: float [n] (e.g. DS per (route, seed) row); groups: hashable [n] (route ids).
    No definedness check: with one seed per route under routes-fixed every replicate is the mean itself.
    """
    _check_design(design)
    _check_n_boot(n_boot)
    arr = _as_finite(values, "values")
    if arr.size == 0:
        raise ValueError("no values to resample")
    return _mean_replicates(arr, _layout(_group_codes(groups, arr.size)), design, n_boot, seed)


def _mean_replicates(values: FloatArray, layout: _Layout, design: Design, n_boot: int, seed: int) -> FloatArray:
    """Replicate means over rows: values [n] -> [n_boot]."""
    sums, counts = _replicate_sums(values[None, :], layout, design, n_boot, seed)
    return sums[0] / counts


def bootstrap_mean(
    values: npt.ArrayLike,
    groups: Iterable[Hashable],
    *,
    design: Design = "routes-fixed",
    level: float = 0.95,
    n_boot: int = 4000,
    seed: int = 0,
    expand: bool = True,
) -> Interval:
    """Bootstrap percentile interval of the plain mean over rows under ``design``.

    values: float [n], one per (route, seed) row, in the metric's units (DS points, ...);
    groups: hashable [n], the route of each row. Estimate: the mean of all rows.
    expand: read the quantiles at the expanded tail (``_expanded_tail``; near-nominal coverage
    with few seeds), else at (1 - level) / 2 (plain percentile, undercovers with 2-5 seeds).
    NaN bounds (with ``note``) when the design leaves the interval undefined.
    """
    _check_boot(design, level, n_boot)
    arr = _as_finite(values, "values")
    method = _method(design, n_boot, seed, expand)
    if arr.size == 0:
        return Interval(math.nan, math.nan, math.nan, level, method, "no rows")
    codes = _group_codes(groups, arr.size)
    layout = _layout(codes)
    estimate = float(np.mean(arr))
    reason = _undefined_reason(layout.sizes, design)
    if reason:
        return Interval(estimate, math.nan, math.nan, level, method, reason)
    tail = _tail(arr, codes, design, level, expand)
    low, high = _percentile_bounds(_mean_replicates(arr, layout, design, n_boot, seed), tail)
    return Interval(estimate, low, high, level, method, _held_fixed_note(layout.sizes, design))


def bootstrap_ratio(
    numer: npt.ArrayLike,
    denom: npt.ArrayLike,
    groups: Iterable[Hashable],
    *,
    design: Design = "routes-fixed",
    level: float = 0.95,
    n_boot: int = 4000,
    seed: int = 0,
    scale: float = 1.0,
    expand: bool = True,
) -> Interval:
    """Bootstrap percentile interval of ``scale * sum(numer) / sum(denom)`` (a ratio of sums).

    numer, denom: float [n] per row (e.g. km driven outside the lanes and km driven, with
    scale 100 for OR in percent, or infraction counts and km for a per-km rate);
    groups: hashable [n] route ids. Rows are resampled as (numer, denom) pairs, so long
    routes weigh more, as in the pooled ratio. A zero denominator sum gives a NaN estimate;
    replicates with a zero denominator sum make the bounds NaN (with ``note``).
    expand as in ``bootstrap_mean``, with residuals numer - ratio * denom.
    """
    _check_boot(design, level, n_boot)
    num, den = _as_finite(numer, "numer"), _as_finite(denom, "denom")
    if num.size != den.size:
        raise ValueError(f"numer has {num.size} entries, denom {den.size}")
    method = _method(design, n_boot, seed, expand) + " (ratio of sums)"
    if num.size == 0 or float(np.sum(den)) == 0.0:
        return Interval(math.nan, math.nan, math.nan, level, method, "denominator sums to 0: ratio undefined")
    codes = _group_codes(groups, num.size)
    layout = _layout(codes)
    ratio = float(np.sum(num)) / float(np.sum(den))
    reason = _undefined_reason(layout.sizes, design)
    if reason:
        return Interval(scale * ratio, math.nan, math.nan, level, method, reason)
    sums, _ = _replicate_sums(np.stack([num, den]), layout, design, n_boot, seed)
    zero = int(np.sum(sums[1] == 0.0))
    if zero:
        note = f"{zero} replicates have a zero denominator sum"
        return Interval(scale * ratio, math.nan, math.nan, level, method, note)
    tail = _tail(num - ratio * den, codes, design, level, expand)
    low, high = _percentile_bounds(scale * sums[0] / sums[1], tail)
    return Interval(scale * ratio, low, high, level, method, _held_fixed_note(layout.sizes, design))


def _ratio_inputs(numer: npt.ArrayLike, denom: npt.ArrayLike, side: str) -> tuple[FloatArray, FloatArray]:
    num, den = _as_finite(numer, f"numer_{side}"), _as_finite(denom, f"denom_{side}")
    if num.size != den.size:
        raise ValueError(f"numer_{side} has {num.size} entries, denom_{side} {den.size}")
    return num, den


def paired_ratio_difference(
    numer_a: npt.ArrayLike,
    denom_a: npt.ArrayLike,
    numer_b: npt.ArrayLike,
    denom_b: npt.ArrayLike,
    groups: Iterable[Hashable],
    *,
    design: Design = "routes-fixed",
    level: float = 0.95,
    n_boot: int = 4000,
    seed: int = 0,
    scale: float = 1.0,
    expand: bool = True,
) -> Interval:
    """Paired bootstrap interval of ``scale * (ratio_B - ratio_A)``, ratio = sum(numer) / sum(denom).

    numer_*, denom_*: float [n], one entry per pair (same route and seed; e.g. infraction
    counts and km driven, scale 1 for a per-km rate); groups: hashable [n], the route of each
    pair. Pairs are resampled whole under ``design``, so A's and B's rows stay together. With
    every denom 1 this is ``bootstrap_mean(numer_b - numer_a)``. Residuals for the expanded
    tail: (numer_b - r_B denom_b) / sum(denom_b) - (numer_a - r_A denom_a) / sum(denom_a).
    NaN estimate when either denominator sum is 0; NaN bounds (with ``note``) when the design
    leaves the interval undefined or a replicate has an empty denominator.
    """
    _check_boot(design, level, n_boot)
    na, da = _ratio_inputs(numer_a, denom_a, "a")
    nb, db = _ratio_inputs(numer_b, denom_b, "b")
    if na.size != nb.size:
        raise ValueError(f"A has {na.size} pairs, B {nb.size}")
    method = _method(design, n_boot, seed, expand) + " (paired difference of ratios of sums)"
    if na.size == 0 or float(np.sum(da)) == 0.0 or float(np.sum(db)) == 0.0:
        return Interval(math.nan, math.nan, math.nan, level, method, "a denominator sums to 0: ratio undefined")
    codes = _group_codes(groups, na.size)
    layout = _layout(codes)
    r_a, r_b = float(np.sum(na) / np.sum(da)), float(np.sum(nb) / np.sum(db))
    estimate = scale * (r_b - r_a)
    reason = _undefined_reason(layout.sizes, design)
    if reason:
        return Interval(estimate, math.nan, math.nan, level, method, reason)
    sums, _ = _replicate_sums(np.stack([na, da, nb, db]), layout, design, n_boot, seed)  # [4, n_boot]
    zero = int(np.sum((sums[1] == 0.0) | (sums[3] == 0.0)))
    if zero:
        return Interval(estimate, math.nan, math.nan, level, method, f"{zero} replicates have a zero denominator sum")
    residuals = (nb - r_b * db) / float(np.sum(db)) - (na - r_a * da) / float(np.sum(da))  # [n]
    tail = _tail(residuals, codes, design, level, expand)
    low, high = _percentile_bounds(scale * (sums[2] / sums[3] - sums[0] / sums[1]), tail)
    return Interval(estimate, low, high, level, method, _held_fixed_note(layout.sizes, design))


def _two_sample_tail(
    residuals: FloatArray, codes: IntArray, sides: tuple[int, int], design: Design, level: float, expand: bool
) -> float:
    """Expanded tail for a difference of two independent samples.

    routes-fixed: each side's routes are separate strata (codes already distinct), so the
    stratified correction applies as is; routes-sampled: c = the larger of G/(G-1) over the
    two sides, df = G_A + G_B - 2. sides: (G_A, G_B), routes per side.
    """
    if not expand:
        return (1.0 - level) / 2.0
    if design == "routes-fixed":
        return _expanded_tail(residuals, codes, design, level)
    g_a, g_b = sides
    tail = (1.0 - level) / 2.0
    c = max(g_a / (g_a - 1), g_b / (g_b - 1))
    return float(sps.norm.cdf(-math.sqrt(c) * sps.t.ppf(1.0 - tail, g_a + g_b - 2)))


def unpaired_ratio_difference(
    numer_a: npt.ArrayLike,
    denom_a: npt.ArrayLike,
    groups_a: Iterable[Hashable],
    numer_b: npt.ArrayLike,
    denom_b: npt.ArrayLike,
    groups_b: Iterable[Hashable],
    *,
    design: Design = "routes-fixed",
    level: float = 0.95,
    n_boot: int = 4000,
    seed: int = 0,
    scale: float = 1.0,
    expand: bool = True,
) -> Interval:
    """Bootstrap interval of ``scale * (ratio_B - ratio_A)`` for two runs that cannot be paired.

    numer_*, denom_*: float [n_A] / [n_B] per row of each run (denom 1 for a plain mean such
    as DS); groups_*: the route of each row. A and B are resampled independently under
    ``design`` (replicate streams spawned from ``seed``), and the replicate differences give
    the percentile interval, expanded as ``_two_sample_tail``. Undefined (NaN bounds) when
    either side alone leaves the design undefined.
    """
    _check_boot(design, level, n_boot)
    na, da = _ratio_inputs(numer_a, denom_a, "a")
    nb, db = _ratio_inputs(numer_b, denom_b, "b")
    method = _method(design, n_boot, seed, expand) + " (unpaired difference of ratios of sums)"
    if na.size == 0 or nb.size == 0 or float(np.sum(da)) == 0.0 or float(np.sum(db)) == 0.0:
        return Interval(math.nan, math.nan, math.nan, level, method, "a denominator sums to 0: ratio undefined")
    codes_a, codes_b = _group_codes(groups_a, na.size), _group_codes(groups_b, nb.size)
    layout_a, layout_b = _layout(codes_a), _layout(codes_b)
    r_a, r_b = float(np.sum(na) / np.sum(da)), float(np.sum(nb) / np.sum(db))
    estimate = scale * (r_b - r_a)
    for side, layout in (("A", layout_a), ("B", layout_b)):
        reason = _undefined_reason(layout.sizes, design)
        if reason:
            return Interval(estimate, math.nan, math.nan, level, method, f"{side}: {reason}")
    seed_a, seed_b = (int(x) for x in np.random.SeedSequence(seed).generate_state(2))
    sums_a, _ = _replicate_sums(np.stack([na, da]), layout_a, design, n_boot, seed_a)  # [2, n_boot]
    sums_b, _ = _replicate_sums(np.stack([nb, db]), layout_b, design, n_boot, seed_b)  # [2, n_boot]
    zero = int(np.sum((sums_a[1] == 0.0) | (sums_b[1] == 0.0)))
    if zero:
        return Interval(estimate, math.nan, math.nan, level, method, f"{zero} replicates have a zero denominator sum")
    residuals = np.concatenate([-(na - r_a * da) / float(np.sum(da)), (nb - r_b * db) / float(np.sum(db))])
    codes = np.concatenate([codes_a, codes_b + int(codes_a.max()) + 1])  # [n_A + n_B] A's and B's routes apart
    tail = _two_sample_tail(residuals, codes, (layout_a.sizes.size, layout_b.sizes.size), design, level, expand)
    low, high = _percentile_bounds(scale * (sums_b[0] / sums_b[1] - sums_a[0] / sums_a[1]), tail)
    notes = [f"{side}: {n}" for side, lay in (("A", layout_a), ("B", layout_b)) if (n := _held_fixed_note(lay.sizes, design))]
    return Interval(estimate, low, high, level, method, "; ".join(notes))


# ---------------------------------------------------------------- exact binomial proportion


def binomial_proportion(successes: int, trials: int, *, level: float = 0.95) -> Interval:
    """Exact (Clopper-Pearson) interval on the proportion ``successes / trials``.

    Rows pooled as independent Bernoulli trials. With routes fixed and each route its own
    success probability, the pooled count's variance is at most the binomial one, so the
    interval is conservative under routes-fixed; it ignores between-route variation (use
    ``bootstrap_mean`` of 0/1 values with ``routes-sampled`` for that). No trials gives NaN.
    """
    _check_level(level)
    if trials < 0 or not 0 <= successes <= trials or int(successes) != successes or int(trials) != trials:
        raise ValueError(f"need integers 0 <= successes <= trials, got {successes} of {trials}")
    method = "exact binomial (Clopper-Pearson)"
    if trials == 0:
        return Interval(math.nan, math.nan, math.nan, level, method, "no trials: proportion undefined")
    k, n, tail = int(successes), int(trials), (1.0 - level) / 2.0
    low = 0.0 if k == 0 else float(sps.beta.ppf(tail, k, n - k + 1))
    high = 1.0 if k == n else float(sps.beta.ppf(1.0 - tail, k + 1, n - k))
    return Interval(k / n, low, high, level, method)


# ---------------------------------------------------------------- exact Poisson rate


def poisson_rate(count: int, exposure: float, *, level: float = 0.95) -> Interval:
    """Exact (Garwood) interval on the rate ``count / exposure`` (e.g. infractions per km).

    count: events over all runs pooled; exposure: > 0, in the rate's denominator unit (km).
    Bounds: chi2.ppf(a/2, 2k)/2 and chi2.ppf(1 - a/2, 2k + 2)/2, over exposure; low is 0
    for k = 0. Treats all exposure as one Poisson process (no between-route overdispersion):
    use ``bootstrap_ratio`` for a design-aware interval. exposure <= 0 gives NaN throughout.
    """
    _check_level(level)
    if count < 0 or int(count) != count:
        raise ValueError(f"count must be a non-negative integer, got {count}")
    k = int(count)
    method = "exact Poisson (Garwood)"
    if not exposure > 0.0:
        return Interval(math.nan, math.nan, math.nan, level, method, f"exposure {exposure} <= 0: rate undefined")
    tail = (1.0 - level) / 2.0
    low = 0.0 if k == 0 else float(sps.chi2.ppf(tail, 2 * k)) / 2.0
    high = float(sps.chi2.ppf(1.0 - tail, 2 * k + 2)) / 2.0
    return Interval(k / exposure, low / exposure, high / exposure, level, method)


# ---------------------------------------------------------------- paired sign-flip test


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
    chunk = max(1, _CHUNK_CELLS // n)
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
    d = _as_finite(diffs, "diffs")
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
    na, da = _as_finite(numer_a, "numer_a"), _as_finite(denom_a, "denom_a")
    nb, db = _as_finite(numer_b, "numer_b"), _as_finite(denom_b, "denom_b")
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
    num, den = _as_finite(numer, "numer"), _as_finite(denom, "denom")
    label = np.asarray(is_b, dtype=bool).reshape(-1)  # [n]
    if not num.size == den.size == label.size:
        raise ValueError(f"numer, denom, is_b have {num.size}, {den.size}, {label.size} entries")
    if n_perm < 1:
        raise ValueError(f"n_perm must be >= 1, got {n_perm}")
    codes = _group_codes(strata, num.size)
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
    chunk = max(1, _CHUNK_CELLS // num.size)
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


# ---------------------------------------------------------------- power and planning


def _stratified_se(d: FloatArray, codes: IntArray) -> float:
    """SE of the mean over rows with routes fixed: sqrt(sum_g n_g s_g^2) / N.

    s_g^2 is route g's sample variance (ddof 1); a route with one seed gets the pooled
    within-route variance (conservative: its seed variation is unknown, not zero).
    NaN when no route has two seeds.
    """
    sizes, ss = _within_route_ss(d, codes)  # [G], [G]
    df = sizes - 1  # [G]
    if not np.any(df > 0):
        return math.nan
    pooled = float(np.sum(ss) / np.sum(df))
    var = np.where(df > 0, ss / np.maximum(df, 1), pooled)  # [G] within-route variance
    return math.sqrt(float(np.sum(sizes * var))) / d.size


def _between_route_se(d: FloatArray, codes: IntArray) -> float:
    """SE from the spread of route means: sd(route means, ddof 1) / sqrt(G); NaN for G < 2.

    The SE of the mean of route means, which approximates the row mean's SE when routes
    have similar numbers of seeds.
    """
    sizes = np.bincount(codes)
    if sizes.size < 2:
        return math.nan
    means = np.bincount(codes, weights=d) / sizes  # [G]
    return float(np.std(means, ddof=1)) / math.sqrt(sizes.size)


def standard_error(diffs: npt.ArrayLike, groups: Iterable[Hashable], *, design: Design = "routes-fixed") -> float:
    """Analytic standard error of the mean of ``diffs`` [n] over rows under ``design`` (NaN when undefined)."""
    _check_design(design)
    d = _as_finite(diffs, "diffs")
    if d.size == 0:
        return math.nan
    codes = _group_codes(groups, d.size)
    return _stratified_se(d, codes) if design == "routes-fixed" else _between_route_se(d, codes)


def min_detectable_difference(
    diffs: npt.ArrayLike,
    groups: Iterable[Hashable],
    *,
    design: Design = "routes-fixed",
    alpha: float = 0.05,
    power: float = 0.8,
) -> float:
    """Smallest true mean difference detected with ``power`` by a two-sided test at ``alpha``.

    (z_{1 - alpha/2} + z_{power}) * SE, SE from ``standard_error`` (routes-fixed: within-route
    variances; routes-sampled: between-route spread of route means, an approximation).
    diffs: float [n] B - A per row; groups: hashable [n] route ids. Same unit as diffs. NaN when undefined.
    """
    return detectable_from_se(standard_error(diffs, groups, design=design), alpha=alpha, power=power)


def detectable_from_se(se: float, *, alpha: float = 0.05, power: float = 0.8) -> float:
    """(z_{1 - alpha/2} + z_{power}) * se: the smallest difference a two-sided test at ``alpha`` detects with ``power``."""
    _check_level(1.0 - alpha)
    _check_level(power)
    return float(sps.norm.ppf(1.0 - alpha / 2.0) + sps.norm.ppf(power)) * se


def seeds_needed(within_route_sd: float, n_routes: int, half_width: float, *, level: float = 0.95) -> int:
    """Seeds per route for a +-``half_width`` routes-fixed interval on a suite mean.

    The mean of n_routes x S rows with seed sd sigma has SE sigma / sqrt(n_routes * S), so
    S = ceil((z * sigma)^2 / (half_width^2 * n_routes)), at least 1. sigma and half_width in the metric's unit.
    """
    _check_level(level)
    if within_route_sd < 0 or n_routes < 1 or not half_width > 0:
        raise ValueError("need within_route_sd >= 0, n_routes >= 1 and half_width > 0")
    z = float(sps.norm.ppf(0.5 + level / 2.0))
    exact = (z * within_route_sd) ** 2 / (half_width**2 * n_routes)
    return max(1, math.ceil(exact * (1.0 - 1e-12)))  # the factor keeps float noise off an exact integer


# ---------------------------------------------------------------- multiple runs, verdicts, pairing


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


def correlation(a: npt.ArrayLike, b: npt.ArrayLike) -> float:
    """Pearson correlation of paired values a [n], b [n]; NaN for n < 2 or when either has zero variance.

    High correlation between A's and B's rows is what makes the paired comparison sharper than
    comparing two independent means.
    """
    x, y = _as_finite(a, "a"), _as_finite(b, "b")
    if x.size != y.size:
        raise ValueError(f"a has {x.size} entries, b {y.size}")
    if x.size < 2:
        return math.nan
    dx, dy = x - x.mean(), y - y.mean()
    sxx, syy = float(dx @ dx), float(dy @ dy)
    if sxx == 0.0 or syy == 0.0:
        return math.nan
    return max(-1.0, min(1.0, float(dx @ dy) / math.sqrt(sxx * syy)))
