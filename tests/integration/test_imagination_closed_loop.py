"""FutureX in Thinking mode (shipped default weights) drives the ``ci`` suite's route ci_00, seed 0, in its own
planner process, and its routes.csv row gets finite imag_* columns (the near-agreement ones only where a
call had w and w_ref within 0.5 m: with the default weights they differ by ≈ 3 m, so those are NaN): the
diagnostics crossed the wire (PLAN_OK's optional part) and the harness recorded the last plan's.

The episode stops after STOP_S of simulated time (``RouteJob.stop_s``, as replay does): 40 s is ≈ 400
planning calls, of which those older than 4 s (K = 2 segments of 2 s) are scored: 12 s wall here. Measured on
the full route (seed 0): imag_nerr_rollout_k1 0.301 against imag_nerr_copy_k1 0.366, k2 0.632 vs 0.749
(docs/imagination.md);
the bounds here only pin what any working run shows: finite, positive, normalised errors of the right size,
an uncollapsed latent, and the counts adding up.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from harness.report.rows import IMAG_COLUMNS
from harness.run.jobs import JobResult, RouteJob, execute_job

pytestmark = pytest.mark.integration

CI_SUITE = Path(__file__).resolve().parents[2] / "networks" / "ci.yaml"
STOP_S = 40.0  # [s] simulated time driven
PLANNER_TIMEOUT_S = 30.0  # [s] generous: latency is not what this test pins


@pytest.fixture(scope="module")
def thinking() -> JobResult:
    job = RouteJob(str(CI_SUITE), "ci_00", 0, "futurex", "thinking", "longest6", planner_process=True,
                   planner_timeout_s=PLANNER_TIMEOUT_S, stop_s=STOP_S)
    return execute_job(job)


def test_futurex_thinking_fills_every_imagination_column_through_the_planner_process(thinking: JobResult) -> None:
    row = thinking.row
    assert not row.reason, row.reason
    assert row.think_ratio > 0.9
    near = [c for c in IMAG_COLUMNS if "_near_" in c]
    for name in IMAG_COLUMNS:
        if name in near and row.imag_calls_near == 0:  # the default weights' w and w_ref differ by ≈ 3 m
            assert math.isnan(getattr(row, name)), f"{name} = {getattr(row, name)} without a near call"
        else:
            assert math.isfinite(getattr(row, name)), f"{name} = {getattr(row, name)}"
    assert row.imag_segment_s == 2.0  # K = 2, N = 4 waypoints of 0.5 s
    n_plans = row.ticks // 2 + 1  # one plan every 2 ticks (plan_every), the first tick included
    assert row.imag_predictions <= n_plans and row.imag_calls <= row.imag_predictions
    assert row.imag_calls >= row.imag_predictions - 45, "all but the last 4 s (and creep plans) are scored"
    assert 0 <= row.imag_calls_near <= row.imag_calls and row.imag_plan_gap_m >= 0.0
    for k in (1, 2):
        assert 0.0 < getattr(row, f"imag_nerr_rollout_k{k}") < 3.0
        assert 0.0 <= getattr(row, f"imag_nerr_copy_k{k}") < 3.0
        assert getattr(row, f"imag_target_var_k{k}") > 1.0, "a collapsed latent would have almost no variance"
    assert 2.0 < row.imag_erank <= 128.0 and 1.0 < row.imag_erank_flat <= 64.0
