"""Significance tests of B - A: sign-flip and ratio permutation tests, the Poisson rate comparison, Holm, verdicts."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from harness.metrics.bootstrap import bootstrap_mean
from harness.metrics.design import Interval
from harness.metrics.significance import (
    holm,
    paired_ratio_pvalue,
    poisson_rate_comparison_pvalue,
    sign_flip_pvalue,
    stratified_permutation_pvalue,
    verdict,
)


def _routes(n_routes: int, n_seeds: int) -> list[str]:
    return [f"r{r}" for r in range(n_routes) for _ in range(n_seeds)]


# ---------------------------------------------------------------- sign-flip test


def test_identical_runs_give_zero_interval_and_p_one() -> None:
    a = np.array([80.0, 90.0, 100.0, 40.0, 60.0, 75.0])
    diffs = a - a
    iv = bootstrap_mean(diffs, _routes(2, 3))
    assert (iv.estimate, iv.low, iv.high) == (0.0, 0.0, 0.0)
    assert not iv.excludes(0.0)
    assert sign_flip_pvalue(diffs) == 1.0
    assert verdict(iv) == "no detectable difference"


def test_exact_sign_flip_three_positive_diffs_p_quarter() -> None:
    # 8 sign patterns; only +++ and --- reach |sum| = 3
    assert sign_flip_pvalue([1.0, 1.0, 1.0]) == 2 / 8


def test_exact_sign_flip_mixed_signs_hand_enumerated() -> None:
    # d = (1, -2, 3), observed |sum| = 2; pattern sums are +-6, +-4, +-2, 0, 0 -> 6 of 8 reach 2
    assert sign_flip_pvalue([1.0, -2.0, 3.0]) == 6 / 8


def test_sign_flip_monte_carlo_uses_plus_one_convention() -> None:
    # 20 equal positive diffs: only 2 of 2^20 patterns are as extreme, so no hit in 999 draws
    assert sign_flip_pvalue(np.ones(20), n_perm=999, seed=3) == 1 / 1000


def test_sign_flip_monte_carlo_agrees_with_full_enumeration() -> None:
    d = np.random.default_rng(7).normal(0.4, 1.0, size=17)  # 17 > 16: Monte Carlo branch
    signs = np.array(list(itertools.product((-1.0, 1.0), repeat=17)))
    exact = float(np.mean(np.abs(signs @ d) >= abs(d.sum()) - 1e-9))
    n_perm = 20000
    mc = sign_flip_pvalue(d, n_perm=n_perm, seed=0)
    assert abs(mc - exact) < 4 * math.sqrt(exact * (1 - exact) / n_perm) + 1e-4


def test_one_sided_sign_flip_hand_enumerated() -> None:
    # d = (-1, -2, -3), sum -6: of the 8 sign patterns only the observed one reaches <= -6
    d = [-1.0, -2.0, -3.0]
    assert sign_flip_pvalue(d, alternative="less") == 1 / 8
    assert sign_flip_pvalue(d, alternative="greater") == 1.0  # every pattern sum >= -6
    assert sign_flip_pvalue(d) == 2 / 8
    # d = (1, -2, 3), sum 2: pattern sums 6, 4, 2, 0, 0, -2, -4, -6 -> 3 of 8 are >= 2, 6 of 8 <= 2
    assert sign_flip_pvalue([1.0, -2.0, 3.0], alternative="greater") == 3 / 8
    assert sign_flip_pvalue([1.0, -2.0, 3.0], alternative="less") == 6 / 8
    assert sign_flip_pvalue([0.0, 0.0], alternative="less") == 1.0
    with pytest.raises(ValueError, match="alternative"):
        sign_flip_pvalue([1.0], alternative="lower")  # type: ignore[arg-type]


# ---------------------------------------------------------------- verdicts


def test_constant_shift_detected_as_better() -> None:
    a = np.random.default_rng(0).normal(60.0, 15.0, size=12)
    diffs = (a + 5.0) - a
    iv = bootstrap_mean(diffs, _routes(4, 3))
    assert iv.low == pytest.approx(5.0) and iv.high == pytest.approx(5.0)
    assert verdict(iv) == "better"
    assert sign_flip_pvalue(diffs) == pytest.approx(2 / 2**12)


def test_constant_shift_detected_as_worse() -> None:
    diffs = np.full(12, -5.0)
    iv = bootstrap_mean(diffs, _routes(4, 3))
    assert verdict(iv) == "worse"
    # for a lower-is-better metric (infractions per km) a drop is an improvement
    assert verdict(iv, higher_is_better=False) == "better"
    assert verdict(bootstrap_mean(-diffs, _routes(4, 3)), higher_is_better=False) == "worse"


def test_interval_straddling_zero_is_no_detectable_difference() -> None:
    iv = Interval(estimate=1.0, low=-0.5, high=2.5, level=0.95, method="hand")
    assert not iv.excludes(0.0) and iv.excludes(3.0) and iv.excludes(-1.0)
    assert iv.half_width() == 1.5
    assert verdict(iv) == "no detectable difference"


# ---------------------------------------------------------------- paired ratios, unpaired runs, pooled rates


def test_paired_ratio_pvalue_with_unit_denominators_is_the_sign_flip() -> None:
    rng = np.random.default_rng(3)
    a, b = rng.poisson(2.0, 10).astype(float), rng.poisson(3.0, 10).astype(float)
    ones = np.ones(10)
    for alt in ("two-sided", "less", "greater"):
        assert paired_ratio_pvalue(a, ones, b, ones, alternative=alt) == pytest.approx(
            sign_flip_pvalue(b - a, alternative=alt))


def test_paired_ratio_pvalue_hand_enumerated() -> None:
    # two pairs: A (0 events, 1 km), (0, 1 km); B (2 events, 1 km), (1, 3 km). observed 3/4 - 0 = 0.75
    # swaps: none 0.75; pair 1 -> B (0+1)/(1+3) - A 2/1 = -1.75; pair 2 -> B 2/2 - A 1/4 = 0.75;
    # both -> B 0 - A 3/4 = -0.75. |stat| >= 0.75: all 4; greater: 0.75, 0.75 -> 2 of 4
    assert paired_ratio_pvalue([0, 0], [1, 1], [2, 1], [1, 3]) == 1.0
    assert paired_ratio_pvalue([0, 0], [1, 1], [2, 1], [1, 3], alternative="greater") == 2 / 4
    assert paired_ratio_pvalue([0, 0], [1, 1], [0, 0], [1, 1]) == 1.0
    assert math.isnan(paired_ratio_pvalue([1], [0], [1], [1]))


def test_stratified_permutation_pvalue_detects_shift_and_not_noise() -> None:
    rng = np.random.default_rng(6)
    groups = _routes(3, 5)
    a = rng.normal(0, 1, 15) + np.repeat([0.0, 10.0, 20.0], 5)  # routes differ a lot, seeds little
    labels = [False] * 15 + [True] * 15
    shifted = stratified_permutation_pvalue(np.concatenate([a, a + 3.0]), np.ones(30), labels, groups + groups,
                                            n_perm=2000)
    assert shifted < 0.01  # 3 seed-SDs, invisible next to the route spread unless labels stay within routes
    same = stratified_permutation_pvalue(np.concatenate([a, a]), np.ones(30), labels, groups + groups, n_perm=2000)
    assert same > 0.5


def test_poisson_rate_comparison_hand_computed() -> None:
    # equal exposure: 0 vs 6 events -> P(X >= 6 | n 6, 1/2) = 1/64
    assert poisson_rate_comparison_pvalue(0, 1.0, 6, 1.0) == pytest.approx(1 / 64)
    # B drove twice A's km: share 2/3, P(X >= 2 | n 2) = 4/9
    assert poisson_rate_comparison_pvalue(0, 1.0, 2, 2.0) == pytest.approx(4 / 9)
    assert poisson_rate_comparison_pvalue(0, 1.0, 0, 1.0) == 1.0
    assert poisson_rate_comparison_pvalue(3, 1.0, 0, 1.0, alternative="less") == pytest.approx(1 / 8)
    assert math.isnan(poisson_rate_comparison_pvalue(1, 0.0, 1, 1.0))


# ---------------------------------------------------------------- multiplicity


def test_holm_adjusts_hand_computed_example() -> None:
    # sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1 = 0.02, 0.03, 0.06, 0.04 -> running max 0.02, 0.03, 0.06, 0.06
    assert holm([0.01, 0.04, 0.03, 0.005]) == pytest.approx([0.03, 0.06, 0.06, 0.02])


def test_holm_caps_at_one_and_handles_empty() -> None:
    assert holm([0.5, 0.6]) == [1.0, 1.0]
    assert holm([0.2]) == [0.2]
    assert holm([]) == []
