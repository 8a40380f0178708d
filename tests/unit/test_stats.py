"""Intervals and paired tests for route runs: designs, edge cases and hand-computed values."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from scipy.stats import norm
from scipy.stats import t as t_dist

from harness.metrics.stats import (
    Interval,
    binomial_proportion,
    bootstrap_mean,
    bootstrap_ratio,
    bootstrap_replicates,
    correlation,
    detectable_from_se,
    holm,
    min_detectable_difference,
    paired_ratio_difference,
    paired_ratio_pvalue,
    poisson_rate,
    poisson_rate_comparison_pvalue,
    seeds_needed,
    sign_flip_pvalue,
    standard_error,
    stratified_permutation_pvalue,
    unpaired_ratio_difference,
    verdict,
)

Z975 = 1.959963984540054  # norm.ppf(0.975)
Z80 = 0.8416212335729143  # norm.ppf(0.8)


def _routes(n_routes: int, n_seeds: int) -> list[str]:
    return [f"r{r}" for r in range(n_routes) for _ in range(n_seeds)]


# ---------------------------------------------------------------- paired comparisons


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


# ---------------------------------------------------------------- designs


def test_routes_fixed_never_mixes_routes() -> None:
    # route a always 100, route b {0, 50}: a replicate is (200 + b1 + b2) / 4, b1, b2 drawn from {0, 50}
    values, groups = [100.0, 100.0, 0.0, 50.0], ["a", "a", "b", "b"]
    reps = bootstrap_replicates(values, groups, n_boot=4000, seed=1)
    assert set(np.unique(reps)) == {50.0, 62.5, 75.0}
    iv = bootstrap_mean(values, groups, n_boot=4000, seed=1)
    # P(50) = P(75) = 1/4 > 2.5 %: the percentile bounds are the extremes stratification allows
    assert (iv.estimate, iv.low, iv.high) == (62.5, 50.0, 75.0)


def test_routes_sampled_mixes_routes() -> None:
    # drawing route b twice can give all zeros, which routes-fixed never can
    reps = bootstrap_replicates([100.0, 100.0, 0.0, 50.0], ["a", "a", "b", "b"], design="routes-sampled", seed=1)
    assert reps.min() == 0.0 and reps.max() == 100.0


def test_one_seed_per_route_routes_fixed_interval_is_nan_with_note() -> None:
    iv = bootstrap_mean([10.0, 20.0, 30.0], ["a", "b", "c"])
    assert iv.estimate == 20.0
    assert math.isnan(iv.low) and math.isnan(iv.high) and math.isnan(iv.half_width())
    assert "one seed per route" in iv.note
    assert not iv.excludes(0.0) and verdict(iv) == "no detectable difference"
    # the routes-sampled design is defined on the same rows
    assert not math.isnan(bootstrap_mean([10.0, 20.0, 30.0], ["a", "b", "c"], design="routes-sampled").low)


def test_routes_sampled_with_one_route_is_nan_with_note() -> None:
    iv = bootstrap_mean([1.0, 2.0, 3.0], ["a", "a", "a"], design="routes-sampled")
    assert math.isnan(iv.low) and math.isnan(iv.high)
    assert ">= 2 routes" in iv.note


def test_single_seed_routes_are_held_fixed_and_noted() -> None:
    # route c has one seed: it adds 30 to every replicate, and the note says its variation is missing
    values, groups = [0.0, 10.0, 5.0, 5.0, 30.0], ["a", "a", "b", "b", "c"]
    reps = bootstrap_replicates(values, groups, seed=2)
    assert set(np.unique(reps)) <= {(10.0 + a + b + 30.0) / 5 for a in (0.0, 10.0) for b in (0.0, 10.0)}
    assert "1 of 3 routes have one seed" in bootstrap_mean(values, groups).note


def test_bootstrap_is_reproducible_with_seed_and_changes_with_another_seed() -> None:
    values = np.random.default_rng(5).normal(70.0, 10.0, size=20)
    groups = _routes(4, 5)
    first = bootstrap_mean(values, groups, n_boot=1000, seed=11)
    assert bootstrap_mean(values, groups, n_boot=1000, seed=11) == first
    other = bootstrap_mean(values, groups, n_boot=1000, seed=12)
    assert (other.low, other.high) != (first.low, first.high)
    assert "seed 11" in first.method and "routes-fixed" in first.method


def test_routes_sampled_interval_wider_than_routes_fixed_when_routes_differ() -> None:
    rng = np.random.default_rng(4)
    route_means = np.array([10.0, 40.0, 70.0, 95.0, 55.0, 25.0])
    values = np.repeat(route_means, 5) + rng.normal(0.0, 3.0, size=30)
    groups = _routes(6, 5)
    fixed = bootstrap_mean(values, groups, n_boot=2000)
    sampled = bootstrap_mean(values, groups, design="routes-sampled", n_boot=2000)
    assert fixed.estimate == sampled.estimate
    assert sampled.half_width() > 3 * fixed.half_width()


def test_routes_fixed_interval_covers_true_mean_at_nominal_rate() -> None:
    # 200 data sets of 6 fixed routes x 5 seeds, seed noise sd 10; the target is the mean of these 6 routes
    rng = np.random.default_rng(2024)
    route_means = np.array([20.0, 45.0, 60.0, 72.0, 88.0, 97.0])
    truth = float(route_means.mean())
    groups = _routes(6, 5)
    covered, covered_plain = 0, 0
    for i in range(200):
        values = np.repeat(route_means, 5) + rng.normal(0.0, 10.0, size=30)
        iv = bootstrap_mean(values, groups, n_boot=500, seed=i)
        plain = bootstrap_mean(values, groups, n_boot=500, seed=i, expand=False)
        covered += iv.low <= truth <= iv.high
        covered_plain += plain.low <= truth <= plain.high
    assert 0.88 <= covered / 200 <= 0.99
    # the plain percentile interval is too narrow with 5 seeds (about 89 % in long simulations)
    assert covered_plain < covered


def test_expanded_interval_reads_quantiles_at_the_small_sample_tail() -> None:
    # 6 routes x 5 seeds with equal within-route spread (each a shuffle of the same offsets):
    # c = n / (n - 1) = 5/4, Welch-Satterthwaite df = 6 * 4 = 24, tail = Phi(-sqrt(5/4) * t_{0.975, 24})
    rng = np.random.default_rng(8)
    offsets = np.array([-9.0, -4.0, 0.0, 3.0, 10.0])
    values = np.concatenate([m + rng.permutation(offsets) for m in (20.0, 35.0, 50.0, 60.0, 80.0, 90.0)])
    groups = _routes(6, 5)
    reps = bootstrap_replicates(values, groups, n_boot=2000, seed=3)
    tail = float(norm.cdf(-math.sqrt(5 / 4) * t_dist.ppf(0.975, 24)))
    assert tail == pytest.approx(0.0105, abs=1e-4)
    iv = bootstrap_mean(values, groups, n_boot=2000, seed=3)
    assert (iv.low, iv.high) == pytest.approx(tuple(np.quantile(reps, [tail, 1 - tail])))
    assert "expanded percentile" in iv.method
    plain = bootstrap_mean(values, groups, n_boot=2000, seed=3, expand=False)
    assert (plain.low, plain.high) == pytest.approx(tuple(np.quantile(reps, [0.025, 0.975])))
    assert plain.half_width() < iv.half_width()


def test_unknown_design_and_mismatched_lengths_rejected() -> None:
    with pytest.raises(ValueError, match="design"):
        bootstrap_mean([1.0, 2.0], ["a", "a"], design="routes-random")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="groups"):
        bootstrap_mean([1.0, 2.0], ["a"])
    with pytest.raises(ValueError, match="finite"):
        bootstrap_mean([1.0, float("nan")], ["a", "a"])


# ---------------------------------------------------------------- ratios and rates


def test_ratio_of_sums_not_mean_of_ratios() -> None:
    # 1 km outside of 1 km, then 0 of 9 km: pooled OR = 100 * 1 / 10 = 10 %, mean of ratios would be 50 %
    iv = bootstrap_ratio([1.0, 0.0], [1.0, 9.0], ["a", "a"], scale=100.0)
    assert iv.estimate == pytest.approx(10.0)
    # replicates: (1+1)/(1+1), (1+0)/(1+9) twice, (0+0)/(9+9) -> 100 %, 10 %, 0 %
    assert (iv.low, iv.high) == (0.0, 100.0)


def test_ratio_with_zero_denominator_sum_is_nan() -> None:
    iv = bootstrap_ratio([0.0, 0.0], [0.0, 0.0], ["a", "a"])
    assert math.isnan(iv.estimate) and math.isnan(iv.low) and "denominator" in iv.note


def test_ratio_with_zero_denominator_replicates_is_nan_with_note() -> None:
    # drawing the 0-km seed twice gives 0 / 0 in about a quarter of the replicates
    iv = bootstrap_ratio([0.0, 1.0], [0.0, 2.0], ["a", "a"], n_boot=200)
    assert iv.estimate == 0.5
    assert math.isnan(iv.low) and "zero denominator" in iv.note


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


# ---------------------------------------------------------------- multiplicity, power, planning


def test_holm_adjusts_hand_computed_example() -> None:
    # sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1 = 0.02, 0.03, 0.06, 0.04 -> running max 0.02, 0.03, 0.06, 0.06
    assert holm([0.01, 0.04, 0.03, 0.005]) == pytest.approx([0.03, 0.06, 0.06, 0.02])


def test_holm_caps_at_one_and_handles_empty() -> None:
    assert holm([0.5, 0.6]) == [1.0, 1.0]
    assert holm([0.2]) == [0.2]
    assert holm([]) == []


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


# ---------------------------------------------------------------- one-sided tests, paired ratios, unpaired runs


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


def test_paired_ratio_difference_with_unit_denominators_is_the_mean_difference() -> None:
    rng = np.random.default_rng(4)
    a, b = rng.normal(50, 20, 12), rng.normal(60, 20, 12)
    groups = _routes(4, 3)
    iv = paired_ratio_difference(a, np.ones(12), b, np.ones(12), groups)
    ref = bootstrap_mean(b - a, groups)
    assert (iv.estimate, iv.low, iv.high) == pytest.approx((ref.estimate, ref.low, ref.high))


def test_paired_ratio_difference_pools_counts_over_km() -> None:
    # A: 1 event over 2 km -> 0.5/km; B: 3 events over 2 km -> 1.5/km; delta 1.0
    iv = paired_ratio_difference([1, 0], [1, 1], [2, 1], [1, 1], ["r", "r"])
    assert iv.estimate == pytest.approx(1.0)
    assert iv.low <= 1.0 <= iv.high
    undefined = paired_ratio_difference([1, 0], [1, 1], [2, 1], [1, 1], ["r", "s"])  # one seed per route
    assert math.isnan(undefined.low) and "seed" in undefined.note


def test_unpaired_difference_of_means_and_its_undefined_cases() -> None:
    rng = np.random.default_rng(5)
    groups = _routes(3, 4)
    a, b = rng.normal(50, 10, 12), rng.normal(80, 10, 12)
    iv = unpaired_ratio_difference(a, np.ones(12), groups, b, np.ones(12), groups)
    assert iv.estimate == pytest.approx(b.mean() - a.mean())
    assert iv.low > 0.0 and verdict(iv) == "better"
    again = unpaired_ratio_difference(a, np.ones(12), groups, b, np.ones(12), groups)
    assert (again.low, again.high) == (iv.low, iv.high)  # seeded
    one_seed = unpaired_ratio_difference(a[:3], np.ones(3), ["x", "y", "z"], b, np.ones(12), groups)
    assert math.isnan(one_seed.low) and one_seed.note.startswith("A: ")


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


def test_detectable_from_se_matches_min_detectable_difference() -> None:
    diffs, groups = [1.0, 3.0, 2.0, 4.0, 6.0], ["a", "a", "b", "b", "b"]
    assert detectable_from_se(0.8) == pytest.approx(min_detectable_difference(diffs, groups))
