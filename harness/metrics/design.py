"""The resampling design of route runs, the value types the statistics share, and their input checks.

A run yields one row per (route, seed): DS (0-100), RC, IS (0-1), infractions per km, ...
A mean ± std over seeds says how much the runs wobbled, not how well the mean is known,
and cannot tell whether run B beats run A. ``bootstrap`` and ``exact_intervals`` put an
interval on every number, ``significance`` tests B - A, ``power`` says how small a difference
a run can see and how many seeds a precision takes. All of them are pure: numpy and scipy
only, no I/O, no global seeding; every random function takes an explicit ``seed`` and draws
from ``PCG64(seed)``.

Two designs say what an interval is about (``Design``):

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
design's degrees of freedom (then about 94 %, 94 %, 89 %); ``expand=False`` gives the plain one.

Which function answers which question:

- paired comparisons pass ``diffs = B - A`` row by row (same route, same seed) to
  ``bootstrap.bootstrap_mean`` (interval of the mean difference),
  ``significance.sign_flip_pvalue`` (permutation test), ``significance.verdict`` and
  ``power.min_detectable_difference``; ``power.correlation`` reports how much the pairing helped;
- infraction rates use ``exact_intervals.poisson_rate`` (exact, treats all exposure as one
  Poisson process) or, to respect the design, ``bootstrap.bootstrap_ratio`` (ratio of sums);
  proportions (success rate) ``exact_intervals.binomial_proportion``;
- a paired difference of ratios (B's per-km rate minus A's on the same pairs) gets
  ``bootstrap.paired_ratio_difference`` and ``significance.paired_ratio_pvalue`` (pairs swap
  A and B); two runs that cannot be paired get ``bootstrap.unpaired_ratio_difference`` and
  ``significance.stratified_permutation_pvalue`` (labels permuted within each route); a
  one-sided exact comparison of two pooled Poisson rates is
  ``significance.poisson_rate_comparison_pvalue``.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Iterable
from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np
import numpy.typing as npt

Design = Literal["routes-fixed", "routes-sampled"]
Verdict = Literal["better", "worse", "no detectable difference"]
Alternative = Literal["two-sided", "less", "greater"]  # of B - A: "less" = B lower than A

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

CHUNK_CELLS = 2_000_000  # bound on a replicate or permutation chunk [index cells], keeps memory at a few 10 MB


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


def validate_design(design: str) -> None:
    """ValueError unless ``design`` is one of ``Design``'s values."""
    if design not in get_args(Design):
        raise ValueError(f"design must be one of {get_args(Design)}, got {design!r}")


def validate_level(level: float) -> None:
    """ValueError unless ``level`` (an interval's level, a power, 1 - alpha) lies in (0, 1)."""
    if not 0.0 < level < 1.0:
        raise ValueError(f"level must lie in (0, 1), got {level}")


def finite_values(values: npt.ArrayLike, name: str) -> FloatArray:
    """``values`` flattened to float [n]; ValueError naming ``name`` when any is NaN or infinite."""
    arr = np.asarray(values, dtype=np.float64).reshape(-1)  # [n]
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (drop or impute failed rows first)")
    return arr


def group_codes(groups: Iterable[Hashable], n: int) -> IntArray:
    """Integer code per row [n], codes 0..G-1 in order of first appearance.

    groups: hashable [n], the route of each row; ValueError when it has other than n entries.
    """
    labels = list(groups)
    if len(labels) != n:
        raise ValueError(f"groups has {len(labels)} entries for {n} values")
    index: dict[Hashable, int] = {}
    return np.array([index.setdefault(g, len(index)) for g in labels], dtype=np.int64)


def within_route_ss(residuals: FloatArray, codes: IntArray) -> tuple[IntArray, FloatArray]:
    """Rows per route [G] and each route's sum of squared deviations from its mean [G].

    residuals: float [n]; codes: int [n] from ``group_codes``.
    """
    sizes = np.bincount(codes).astype(np.int64)  # [G]
    means = np.bincount(codes, weights=residuals) / sizes  # [G]
    return sizes, np.bincount(codes, weights=(residuals - means[codes]) ** 2).astype(np.float64)
