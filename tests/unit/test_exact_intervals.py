"""Exact intervals on pooled counts: Garwood Poisson rates and Clopper-Pearson proportions against published values."""

from __future__ import annotations

import math

import pytest

from harness.metrics.exact_intervals import binomial_proportion, poisson_rate

# ---------------------------------------------------------------- Poisson rates


def test_poisson_zero_count_upper_bound() -> None:
    iv = poisson_rate(0, 1.0)
    assert iv.estimate == 0.0 and iv.low == 0.0
    assert iv.high == pytest.approx(3.6889, abs=1e-4)  # chi2.ppf(0.975, 2) / 2 = -ln(0.025)
    assert iv.high == pytest.approx(-math.log(0.025))


def test_poisson_count_five_matches_published_exact_bounds() -> None:
    iv = poisson_rate(5, 1.0)
    assert (iv.low, iv.high) == (pytest.approx(1.6235, abs=1e-4), pytest.approx(11.6683, abs=1e-4))
    # per km: the same counts over 2 km halve every number
    per_km = poisson_rate(5, 2.0)
    assert (per_km.estimate, per_km.low, per_km.high) == pytest.approx((2.5, iv.low / 2, iv.high / 2))
    assert per_km.method == "exact Poisson (Garwood)"


def test_poisson_nonpositive_exposure_is_nan_and_negative_count_rejected() -> None:
    iv = poisson_rate(3, 0.0)
    assert math.isnan(iv.estimate) and math.isnan(iv.high) and "exposure" in iv.note
    with pytest.raises(ValueError):
        poisson_rate(-1, 1.0)


# ---------------------------------------------------------------- binomial proportions


def test_binomial_proportion_clopper_pearson() -> None:
    iv = binomial_proportion(0, 10)
    assert iv.low == 0.0 and iv.high == pytest.approx(1 - 0.025 ** (1 / 10))  # (1 - high)^10 = 0.025
    full = binomial_proportion(10, 10)
    assert full.high == 1.0 and full.low == pytest.approx(0.025 ** (1 / 10))
    mid = binomial_proportion(5, 10)
    assert (mid.low, mid.high) == (pytest.approx(0.18709, abs=1e-5), pytest.approx(0.81291, abs=1e-5))
    assert math.isnan(binomial_proportion(0, 0).estimate)
    with pytest.raises(ValueError):
        binomial_proportion(3, 2)
