"""Bootstrap intervals on route runs: means, ratios of sums, and paired or unpaired differences of them.

Rows are resampled under a ``Design`` (``harness.metrics.design`` says what routes-fixed and
routes-sampled mean), ``n_boot`` replicates drawn from ``PCG64(seed)``; the interval is the
percentile interval of the replicates, by default expanded (``_expanded_tail``) so that it keeps
near-nominal coverage with 2-5 seeds per route. NaN bounds, with the ``Interval``'s ``note``,
where the design leaves the interval undefined. Exact intervals on pooled counts are in
``harness.metrics.exact_intervals``.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Iterable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy import stats as sps

from harness.metrics.design import (
    CHUNK_CELLS,
    Design,
    FloatArray,
    IntArray,
    Interval,
    finite_values,
    group_codes,
    validate_design,
    validate_level,
    within_route_ss,
)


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
    of at most ``CHUNK_CELLS`` index cells.
    """
    rng = np.random.Generator(np.random.PCG64(seed))
    chunk = max(1, CHUNK_CELLS // layout.members.size)
    sums = np.empty((columns.shape[0], n_boot), dtype=np.float64)
    counts = np.empty(n_boot, dtype=np.float64)
    for start in range(0, n_boot, chunk):
        stop = min(n_boot, start + chunk)
        rows, mask = _replicate_rows(layout, design, stop - start, rng)
        sums[:, start:stop] = np.sum(columns[:, rows] * mask, axis=(2, 3))
        counts[start:stop] = mask.sum(axis=(1, 2))
    return sums, counts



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
        sizes, ss = within_route_ss(residuals, codes)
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
    validate_design(design)
    validate_level(level)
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
    validate_design(design)
    _check_n_boot(n_boot)
    arr = finite_values(values, "values")
    if arr.size == 0:
        raise ValueError("no values to resample")
    return _mean_replicates(arr, _layout(group_codes(groups, arr.size)), design, n_boot, seed)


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
    arr = finite_values(values, "values")
    method = _method(design, n_boot, seed, expand)
    if arr.size == 0:
        return Interval(math.nan, math.nan, math.nan, level, method, "no rows")
    codes = group_codes(groups, arr.size)
    layout = _layout(codes)
    estimate = float(np.mean(arr))
    reason = _undefined_reason(layout.sizes, design)
    if reason:
        return Interval(estimate, math.nan, math.nan, level, method, reason)
    tail = _tail(arr, codes, design, level, expand)
    low, high = _percentile_bounds(_mean_replicates(arr, layout, design, n_boot, seed), tail)
    return Interval(estimate, low, high, level, method, _held_fixed_note(layout.sizes, design))


def _ratio_inputs(numer: npt.ArrayLike, denom: npt.ArrayLike, suffix: str) -> tuple[FloatArray, FloatArray]:
    """Finite float [n] numerators and denominators of equal length, named ``numer<suffix>`` in errors."""
    num, den = finite_values(numer, f"numer{suffix}"), finite_values(denom, f"denom{suffix}")
    if num.size != den.size:
        raise ValueError(f"numer{suffix} has {num.size} entries, denom{suffix} {den.size}")
    return num, den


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
    num, den = _ratio_inputs(numer, denom, "")
    method = _method(design, n_boot, seed, expand) + " (ratio of sums)"
    if num.size == 0 or float(np.sum(den)) == 0.0:
        return Interval(math.nan, math.nan, math.nan, level, method, "denominator sums to 0: ratio undefined")
    codes = group_codes(groups, num.size)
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
    na, da = _ratio_inputs(numer_a, denom_a, "_a")
    nb, db = _ratio_inputs(numer_b, denom_b, "_b")
    if na.size != nb.size:
        raise ValueError(f"A has {na.size} pairs, B {nb.size}")
    method = _method(design, n_boot, seed, expand) + " (paired difference of ratios of sums)"
    if na.size == 0 or float(np.sum(da)) == 0.0 or float(np.sum(db)) == 0.0:
        return Interval(math.nan, math.nan, math.nan, level, method, "a denominator sums to 0: ratio undefined")
    codes = group_codes(groups, na.size)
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
    na, da = _ratio_inputs(numer_a, denom_a, "_a")
    nb, db = _ratio_inputs(numer_b, denom_b, "_b")
    method = _method(design, n_boot, seed, expand) + " (unpaired difference of ratios of sums)"
    if na.size == 0 or nb.size == 0 or float(np.sum(da)) == 0.0 or float(np.sum(db)) == 0.0:
        return Interval(math.nan, math.nan, math.nan, level, method, "a denominator sums to 0: ratio undefined")
    codes_a, codes_b = group_codes(groups_a, na.size), group_codes(groups_b, nb.size)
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
