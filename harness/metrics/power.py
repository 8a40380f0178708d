"""Power and precision of route runs: standard errors, the smallest detectable difference, seeds needed.

Analytic, no resampling: ``standard_error`` of a mean over rows under a ``Design``
(``harness.metrics.design``), ``min_detectable_difference`` and ``detectable_from_se`` (the
difference a two-sided test detects with a given power), ``seeds_needed`` for a target interval
half-width, and ``correlation``, how much pairing A's and B's rows helped.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Iterable

import numpy as np
import numpy.typing as npt
from scipy import stats as sps

from harness.metrics.design import (
    Design,
    FloatArray,
    IntArray,
    finite_values,
    group_codes,
    validate_design,
    validate_level,
    within_route_ss,
)


def _stratified_se(d: FloatArray, codes: IntArray) -> float:
    """SE of the mean over rows with routes fixed: sqrt(sum_g n_g s_g^2) / N.

    s_g^2 is route g's sample variance (ddof 1); a route with one seed gets the pooled
    within-route variance (conservative: its seed variation is unknown, not zero).
    NaN when no route has two seeds.
    """
    sizes, ss = within_route_ss(d, codes)  # [G], [G]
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
    validate_design(design)
    d = finite_values(diffs, "diffs")
    if d.size == 0:
        return math.nan
    codes = group_codes(groups, d.size)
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
    validate_level(1.0 - alpha)
    validate_level(power)
    return float(sps.norm.ppf(1.0 - alpha / 2.0) + sps.norm.ppf(power)) * se


def seeds_needed(within_route_sd: float, n_routes: int, half_width: float, *, level: float = 0.95) -> int:
    """Seeds per route for a +-``half_width`` routes-fixed interval on a suite mean.

    The mean of n_routes x S rows with seed sd sigma has SE sigma / sqrt(n_routes * S), so
    S = ceil((z * sigma)^2 / (half_width^2 * n_routes)), at least 1. sigma and half_width in the metric's unit.
    """
    validate_level(level)
    if within_route_sd < 0 or n_routes < 1 or not half_width > 0:
        raise ValueError("need within_route_sd >= 0, n_routes >= 1 and half_width > 0")
    z = float(sps.norm.ppf(0.5 + level / 2.0))
    exact = (z * within_route_sd) ** 2 / (half_width**2 * n_routes)
    return max(1, math.ceil(exact * (1.0 - 1e-12)))  # the factor keeps float noise off an exact integer


def correlation(a: npt.ArrayLike, b: npt.ArrayLike) -> float:
    """Pearson correlation of paired values a [n], b [n]; NaN for n < 2 or when either has zero variance.

    High correlation between A's and B's rows is what makes the paired comparison sharper than
    comparing two independent means.
    """
    x, y = finite_values(a, "a"), finite_values(b, "b")
    if x.size != y.size:
        raise ValueError(f"a has {x.size} entries, b {y.size}")
    if x.size < 2:
        return math.nan
    dx, dy = x - x.mean(), y - y.mean()
    sxx, syy = float(dx @ dx), float(dy @ dy)
    if sxx == 0.0 or syy == 0.0:
        return math.nan
    return max(-1.0, min(1.0, float(dx @ dy) / math.sqrt(sxx * syy)))
