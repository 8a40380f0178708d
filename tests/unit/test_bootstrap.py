"""Bootstrap intervals under the two designs: resampling, edge cases and hand-computed values."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.stats import norm
from scipy.stats import t as t_dist

from harness.metrics.bootstrap import (
    bootstrap_mean,
    bootstrap_ratio,
    bootstrap_replicates,
    paired_ratio_difference,
    unpaired_ratio_difference,
)
from harness.metrics.significance import verdict


def _routes(n_routes: int, n_seeds: int) -> list[str]:
    return [f"r{r}" for r in range(n_routes) for _ in range(n_seeds)]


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


# ---------------------------------------------------------------- ratios of sums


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


# ---------------------------------------------------------------- paired and unpaired differences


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
