"""policies.futurex.imagination: the closed-loop imagination error on hand-made latents (no torch, no SUMO)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from harness.report.rows import IMAG_COLUMNS, diagnostic_columns
from policies.futurex.imagination import (
    ImaginationTracker,
    effective_rank_from_eigs,
    plan_gap_m,
    total_variance_from_sums,
)

K, SEG_S, DT = 2, 2.0, 0.1  # segments, [s] per segment, [s] planning period
L, C = 5, 4  # tokens, channels
STEPS = round(SEG_S / DT)  # planning calls per segment
W = np.zeros((8, 3), np.float32)  # a plan; w_ref = W gives a gap of 0 (near)


def far_plan(gap_m: float = 1.0) -> np.ndarray:
    """A w_ref whose (x, y) poses lie gap_m to the left of W's."""
    w = W.copy()
    w[:, 1] += gap_m
    return w


def scene(rng: np.random.Generator, n: int) -> np.ndarray:
    """n latents [n, L, C] of a scene that changes every call."""
    return rng.normal(size=(n, L, C)).astype(np.float32)


def drive(tracker: ImaginationTracker, z: np.ndarray, predict, w_ref=W, t0: float = 0.0) -> None:
    """Every call observes z[i] at t0 + i·DT and thinks, predicting predict(i) [K, L, C]."""
    for i in range(len(z)):
        t = t0 + i * DT
        tracker.observe(t, z[i])
        tracker.add(t, z[i], predict(i), W, w_ref(i) if callable(w_ref) else w_ref)


def test_a_perfect_rollout_scores_zero_and_copying_a_changing_scene_does_not() -> None:
    z = scene(np.random.default_rng(0), 100)
    tr = ImaginationTracker(K, SEG_S)
    future = lambda i: np.stack([z[min(i + k * STEPS, len(z) - 1)] for k in (1, 2)])  # noqa: E731 - the truth
    drive(tr, z, future)
    s = tr.summary()
    n = len(z) - K * STEPS  # calls whose +4 s observation was met
    assert s["imag_calls"] == n and s["imag_predictions"] == len(z)
    assert s["imag_nerr_rollout_k1"] == 0.0 and s["imag_nerr_rollout_k2"] == 0.0
    assert s["imag_nerr_copy_k1"] == pytest.approx(2.0, rel=0.25)  # two independent draws: 2 × the variance


def test_copying_a_static_scene_scores_zero_for_copy() -> None:
    """Long static stretches (the scene changes only every 10 s): copying z⁰ is exact while the targets vary."""
    base = scene(np.random.default_rng(3), 4)  # 4 stretches of 100 calls
    z = np.repeat(base, 100, axis=0)  # [400, L, C]
    tr = ImaginationTracker(K, SEG_S)
    static = lambda i: np.stack([z[i], z[i]])  # noqa: E731 - predicts "nothing changes"
    near_changes = {i for i in range(400) if (i % 100) >= 100 - K * STEPS}  # calls whose future crosses a change
    drive(tr, z, static, w_ref=lambda i: far_plan() if i in near_changes else W)
    s = tr.summary()
    assert s["imag_target_var_k1"] > 1.0
    assert s["imag_calls_near"] == s["imag_calls"] - len([i for i in near_changes if i < 400 - K * STEPS])
    assert s["imag_nerr_copy_near_k1"] == 0.0 and s["imag_nerr_rollout_near_k2"] == 0.0, "exact off the changes"
    assert s["imag_nerr_copy_k2"] > 0.0, "all calls include those across a change"


def test_predicting_the_targets_mean_scores_one() -> None:
    z = scene(np.random.default_rng(4), 200)
    n = len(z) - K * STEPS
    mean = [z[k * STEPS:k * STEPS + n].astype(np.float64).mean(axis=0) for k in (1, 2)]  # the targets' means
    tr = ImaginationTracker(K, SEG_S)
    drive(tr, z, lambda i: np.stack(mean).astype(np.float32))
    s = tr.summary()
    assert s["imag_nerr_rollout_k1"] == pytest.approx(1.0, abs=1e-5)
    assert s["imag_nerr_rollout_k2"] == pytest.approx(1.0, abs=1e-5)
    flat = z[STEPS:STEPS + n].reshape(n, -1).astype(np.float64)
    assert s["imag_target_var_k1"] == pytest.approx(flat.var(axis=0).sum(), rel=1e-9)


def test_near_agreement_filters_calls_by_the_plans_distance() -> None:
    z = scene(np.random.default_rng(5), 100)
    truth = lambda i: np.stack([z[min(i + k * STEPS, 99)] for k in (1, 2)])  # noqa: E731
    wrong = lambda i: np.stack([z[i], z[i]])  # noqa: E731 - copies: an error on every far call
    tr = ImaginationTracker(K, SEG_S, near_m=0.5)
    for i in range(len(z)):  # even calls: w_ref 0.3 m from w (near), perfect; odd: 0.7 m (far), copying
        t = i * DT
        tr.observe(t, z[i])
        tr.add(t, z[i], truth(i) if i % 2 == 0 else wrong(i), W, far_plan(0.3 if i % 2 == 0 else 0.7))
    s = tr.summary()
    assert s["imag_calls"] == 60 and s["imag_calls_near"] == 30
    assert s["imag_nerr_rollout_near_k1"] == 0.0 and s["imag_nerr_rollout_k1"] > 0.5
    assert s["imag_nerr_copy_near_k1"] == pytest.approx(s["imag_nerr_copy_k1"], rel=0.3)
    assert s["imag_plan_gap_m"] == pytest.approx(0.5, abs=1e-6)
    assert plan_gap_m(W, far_plan(0.3)) == pytest.approx(0.3, abs=1e-6)


def test_targets_match_only_within_half_a_planning_period() -> None:
    rng = np.random.default_rng(6)
    zs = scene(rng, 4)
    tr = ImaginationTracker(K, SEG_S)
    tr.observe(0.0, zs[0])
    tr.observe(DT, zs[0])  # the planning period is DT
    tr.add(DT, zs[0], np.stack([zs[1], zs[2]]), W, W)
    tr.observe(DT + SEG_S + 0.6 * DT, zs[1])  # 0.06 s after its +2 s target time: not its target
    assert tr.summary()["imag_calls"] == 0 and tr.missed == 1 and not tr.pending, "dropped once its time passed"
    tr.add(3.0, zs[0], np.stack([zs[1], zs[2]]), W, W)
    tr.observe(3.0 + SEG_S - 0.4 * DT, zs[1])  # 0.04 s early: within tolerance
    tr.observe(3.0 + 2 * SEG_S + 0.4 * DT, zs[2])  # 0.04 s late: within tolerance
    assert tr.summary()["imag_calls"] == 1 and not tr.pending


def test_pending_predictions_stay_bounded() -> None:
    z = scene(np.random.default_rng(7), 2000)
    tr = ImaginationTracker(K, SEG_S, max_pending=50)
    drive(tr, z, lambda i: np.stack([z[i], z[i]]))
    assert len(tr.pending) == K * STEPS, "only the last 4 s of predictions wait"
    assert len(tr.sample) <= tr.rank_rows and len(tr.tok_buf) < 16
    tr2 = ImaginationTracker(K, SEG_S, max_pending=10)
    drive(tr2, z[:100], lambda i: np.stack([z[i], z[i]]))
    assert len(tr2.pending) == 10 and tr2.summary()["imag_calls"] == 0, "a full deque drops the oldest"


def test_effective_ranks_see_a_collapsed_latent() -> None:
    rng = np.random.default_rng(8)
    n = 300
    full = rng.normal(size=(n, L, C)).astype(np.float32)
    collapsed = (rng.normal(size=(n, 1, 1)) * np.ones((1, L, C))).astype(np.float32)  # one direction
    ranks = {}
    for name, z in (("full", full), ("collapsed", collapsed)):
        tr = ImaginationTracker(K, SEG_S)
        drive(tr, z, lambda i, z=z: np.stack([z[i], z[i]]))
        ranks[name] = (tr.erank_token(), tr.erank_flat())
    assert ranks["full"][0] == pytest.approx(C, rel=0.1) and ranks["full"][1] > 10
    assert ranks["collapsed"][0] == pytest.approx(1.0, abs=1e-3) and ranks["collapsed"][1] == pytest.approx(1.0, abs=1e-3)


def test_flat_rank_equals_the_svd_of_the_sample_and_token_rank_the_svd_of_all_tokens() -> None:
    z = scene(np.random.default_rng(9), 90)
    tr = ImaginationTracker(K, SEG_S, rank_rows=16)
    drive(tr, z, lambda i: np.stack([z[i], z[i]]))
    x = np.stack(tr.sample).astype(np.float64)
    x -= x.mean(axis=0)
    s = np.linalg.svd(x, compute_uv=False)
    assert tr.erank_flat() == pytest.approx(effective_rank_from_eigs(s ** 2), rel=1e-6)
    assert tr.sample_every == 4 and len(tr.sample) <= 16  # 50 scored calls, thinned twice
    tokens = z[STEPS:STEPS + 50].reshape(-1, C).astype(np.float64)  # the k = 1 targets' token rows [50·L, C]
    tokens -= tokens.mean(axis=0)
    s = np.linalg.svd(tokens, compute_uv=False)
    assert tr.erank_token() == pytest.approx(effective_rank_from_eigs(s ** 2), rel=1e-6)
    assert tr.summary()["imag_erank"] == pytest.approx(tr.erank_token(), rel=0.05), "refreshed every 16 calls"


def test_reset_forgets_the_route_and_the_summary_names_the_row_columns() -> None:
    z = scene(np.random.default_rng(10), 60)
    tr = ImaginationTracker(K, SEG_S)
    drive(tr, z, lambda i: np.stack([z[i], z[i]]))
    s = tr.summary()
    assert set(IMAG_COLUMNS) <= set(s), "every routes.csv imag_* column is a diagnostic of K = 2"
    cols = diagnostic_columns(s)
    assert cols["imag_calls"] == 20 and isinstance(cols["imag_calls"], int)
    assert all(isinstance(v, float) for k, v in cols.items() if k not in ("imag_calls", "imag_calls_near", "imag_predictions", "imag_missed"))
    tr.reset()
    s = tr.summary()
    assert s["imag_calls"] == 0 and math.isnan(s["imag_nerr_rollout_k1"]) and not tr.pending


def test_total_variance_from_running_sums_equals_the_population_variance() -> None:
    rng = np.random.default_rng(3)
    x = rng.normal(2.0, 0.5, size=(40, 3, 4))  # [N, L, C]
    got = total_variance_from_sums(x.sum(0), float(np.square(x).sum()), len(x))
    assert got == pytest.approx(float(x.reshape(40, -1).var(axis=0).sum()), rel=1e-10)
    assert math.isnan(total_variance_from_sums(np.zeros((3, 4)), 0.0, 0))
    same = np.full((7, 3), 0.1)  # identical rows: the variance is 0, never a negative round-off
    assert 0.0 <= total_variance_from_sums(same.sum(0), float(np.square(same).sum()), 7) < 1e-12
