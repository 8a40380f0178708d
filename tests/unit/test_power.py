"""Power and planning: standard errors, the smallest detectable difference, seeds needed, pairing correlation."""

from __future__ import annotations

import math

import pytest

from harness.metrics.power import (
    correlation,
    detectable_from_se,
    min_detectable_difference,
    seeds_needed,
    standard_error,
)

Z975 = 1.959963984540054  # norm.ppf(0.975)
Z80 = 0.8416212335729143  # norm.ppf(0.8)


# ---------------------------------------------------------------- standard error and detectable difference


def test_min_detectable_difference_hand_computed() -> None:
    diffs, groups = [1.0, 3.0, 2.0, 4.0, 6.0], ["a", "a", "b", "b", "b"]
    # routes-fixed: s_a^2 = 2 (n 2), s_b^2 = 4 (n 3); Var = (2*2 + 3*4) / 5^2 = 16/25, SE = 0.8
    assert standard_error(diffs, groups) == pytest.approx(0.8)
    assert min_detectable_difference(diffs, groups) == pytest.approx((Z975 + Z80) * 0.8)
    # routes-sampled: route means 2 and 4, sd sqrt(2), SE = sqrt(2) / sqrt(2) = 1
    assert standard_error(diffs, groups, design="routes-sampled") == pytest.approx(1.0)
    assert min_detectable_difference(diffs, groups, design="routes-sampled") == pytest.approx(Z975 + Z80)


def test_min_detectable_difference_single_seed_route_gets_pooled_variance() -> None:
    # route c has one seed: it borrows the pooled within-route variance (2 + 8) / (1 + 2) = 10/3
    diffs, groups = [1.0, 3.0, 2.0, 4.0, 6.0, 9.0], ["a", "a", "b", "b", "b", "c"]
    se = math.sqrt(2 * 2.0 + 3 * 4.0 + 1 * 10 / 3) / 6
    assert standard_error(diffs, groups) == pytest.approx(se)


def test_min_detectable_difference_nan_when_undefined() -> None:
    assert math.isnan(min_detectable_difference([1.0, 2.0], ["a", "b"]))
    assert math.isnan(min_detectable_difference([1.0, 2.0], ["a", "a"], design="routes-sampled"))


def test_detectable_from_se_matches_min_detectable_difference() -> None:
    diffs, groups = [1.0, 3.0, 2.0, 4.0, 6.0], ["a", "a", "b", "b", "b"]
    assert detectable_from_se(0.8) == pytest.approx(min_detectable_difference(diffs, groups))


# ---------------------------------------------------------------- planning


def test_seeds_needed_matches_formula() -> None:
    # (1.96 * 10)^2 / (2^2 * 10) = 384.15 / 40 = 9.60 -> 10 seeds per route
    assert seeds_needed(10.0, 10, 2.0) == 10
    s = seeds_needed(12.0, 7, 1.5, level=0.9)
    z90 = 1.6448536269514722
    assert s == math.ceil((z90 * 12.0) ** 2 / (1.5**2 * 7))
    assert z90 * 12.0 / math.sqrt(7 * s) <= 1.5 < z90 * 12.0 / math.sqrt(7 * (s - 1))
    assert seeds_needed(0.0, 10, 1.0) == 1


def test_correlation_hand_computed_and_nan_for_constant() -> None:
    # deviations (-1, 0, 1) and (-1, 1, 0): r = 1 / sqrt(2 * 2) = 0.5
    assert correlation([1.0, 2.0, 3.0], [1.0, 3.0, 2.0]) == pytest.approx(0.5)
    assert correlation([1.0, 2.0, 3.0], [2.0, 4.0, 6.0]) == pytest.approx(1.0)
    assert math.isnan(correlation([1.0, 2.0, 3.0], [5.0, 5.0, 5.0]))
