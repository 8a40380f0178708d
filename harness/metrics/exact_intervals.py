"""Exact intervals on pooled counts: a binomial proportion (Clopper-Pearson) and a Poisson rate (Garwood).

They pool every row as one sample and so ignore the ``Design``; the design-aware intervals on the
same numbers are ``harness.metrics.bootstrap``'s (``bootstrap_mean`` of 0/1 values,
``bootstrap_ratio`` of counts over km).
"""

from __future__ import annotations

import math

from scipy import stats as sps

from harness.metrics.design import Interval, validate_level


def binomial_proportion(successes: int, trials: int, *, level: float = 0.95) -> Interval:
    """Exact (Clopper-Pearson) interval on the proportion ``successes / trials``.

    Rows pooled as independent Bernoulli trials. With routes fixed and each route its own
    success probability, the pooled count's variance is at most the binomial one, so the
    interval is conservative under routes-fixed; it ignores between-route variation (use
    ``bootstrap_mean`` of 0/1 values with ``routes-sampled`` for that). No trials gives NaN.
    """
    validate_level(level)
    if trials < 0 or not 0 <= successes <= trials or int(successes) != successes or int(trials) != trials:
        raise ValueError(f"need integers 0 <= successes <= trials, got {successes} of {trials}")
    method = "exact binomial (Clopper-Pearson)"
    if trials == 0:
        return Interval(math.nan, math.nan, math.nan, level, method, "no trials: proportion undefined")
    k, n, tail = int(successes), int(trials), (1.0 - level) / 2.0
    low = 0.0 if k == 0 else float(sps.beta.ppf(tail, k, n - k + 1))
    high = 1.0 if k == n else float(sps.beta.ppf(1.0 - tail, k + 1, n - k))
    return Interval(k / n, low, high, level, method)


def poisson_rate(count: int, exposure: float, *, level: float = 0.95) -> Interval:
    """Exact (Garwood) interval on the rate ``count / exposure`` (e.g. infractions per km).

    count: events over all runs pooled; exposure: > 0, in the rate's denominator unit (km).
    Bounds: chi2.ppf(a/2, 2k)/2 and chi2.ppf(1 - a/2, 2k + 2)/2, over exposure; low is 0
    for k = 0. Treats all exposure as one Poisson process (no between-route overdispersion):
    use ``bootstrap_ratio`` for a design-aware interval. exposure <= 0 gives NaN throughout.
    """
    validate_level(level)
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
