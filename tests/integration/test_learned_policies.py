"""FutureX (Auto) and LTF drive the bundled ``ci`` suite's route ci_00 (438 m: a signal, a stop sign, a
pedestrian crossing, a braking leader; 30 vehicles, 20 pedestrians), seed 0, with the shipped default
weights, each in its own planner process, as ``futurex-sumo run`` drives them.

FutureX drives the whole route; LTF, whose planner these tests pin for the same contract (finite plans at
every plan tick, one mode, no failure), stops after LTF_STOP_S of simulated time (``RouteJob.stop_s``).
The two route runs share one local pool of 2 workers. Measured: FutureX-Auto completed, RC 100, think
ratio 0.372, 164.2 s simulated (3286 ticks), 60 % of its plans reaching 2 m ahead; LTF drove the whole
route in 234.0 s simulated but sat at RC 35.1 (the first junction) from 60 s to 120 s, so its first 60 s
carry the checks and the other 174 s cost only CPU; planner 10-12 ms a call (26 ms on a machine at load 8).
The floors leave room for the traffic to change; what no working planner may do is fail its route, stall
before the junction its floor names, leave its route or return a non-finite plan.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from harness.api import PLAN_MODES
from harness.run.jobs import JobResult, RouteJob
from harness.run.runner import run_jobs

pytestmark = pytest.mark.integration

CI_SUITE = Path(__file__).resolve().parents[2] / "networks" / "ci.yaml"
ROUTE_ID = "ci_00"
PLANNER_TIMEOUT_S = 30.0  # [s] generous: latency is not what these tests pin (measured p95 16-47 ms)
LTF_STOP_S = 60.0  # [s] simulated
POLICIES = {"futurex": "auto", "ltf": "instant"}
STOP_S = {"futurex": None, "ltf": LTF_STOP_S}  # [s] None: to the route's end
# [%] FutureX measured 100: 75 % is past both junctions (the stop sign at ≈ 62 %); LTF measured 35.1 at 60 s,
# 25 % is the approach to the first junction driven
RC_FLOOR = {"futurex": 75.0, "ltf": 25.0}
TERMINATIONS = {"futurex": ("completed", "route_timeout", "vehicle_blocked", "route_deviation"),
                "ltf": ("route_timeout",)}  # stop_s ends the episode as a route timeout


@pytest.fixture(scope="module")
def driven() -> dict[str, JobResult]:
    jobs = [RouteJob(str(CI_SUITE), ROUTE_ID, 0, policy, mode, "longest6", record_frames=True, planner_process=True,
                     planner_timeout_s=PLANNER_TIMEOUT_S, stop_s=STOP_S[policy]) for policy, mode in POLICIES.items()]
    results: dict[str, JobResult] = {}
    run_jobs(jobs, 2, lambda job, res: results.__setitem__(job.policy, res), {})
    return results


def describe(res: JobResult) -> str:
    r = res.row
    return (f"status={r.status!r} reason={getattr(r, 'reason', '')!r} termination={r.termination!r} RC={r.RC:.1f} "
            f"DS={r.DS:.1f} think={r.think_ratio:.2f} t={r.sim_time_s:.1f}s")


@pytest.mark.parametrize("policy", list(POLICIES))
def test_learned_policy_drives_ci_00_past_its_floor_without_a_planner_failure(
        driven: dict[str, JobResult], policy: str) -> None:
    res = driven[policy]
    row = res.row
    assert not getattr(row, "reason", ""), describe(res)  # a planner (or simulation) failure has a reason
    assert row.status == "Completed" or not row.status.startswith(("Failed - planner", "Failed - Agent crashed",
                                                                   "Failed - Simulation")), describe(res)
    assert row.termination in TERMINATIONS[policy], describe(res)
    assert row.RC >= RC_FLOOR[policy], describe(res)
    assert row.route_dev == 0, "a working planner stays on its route"
    assert math.isfinite(row.planner_ms_mean) and row.planner_ms_mean < 1000.0 * PLANNER_TIMEOUT_S


@pytest.mark.parametrize("policy", list(POLICIES))
def test_learned_policy_plans_are_finite_poses_at_every_plan_tick(driven: dict[str, JobResult], policy: str) -> None:
    log = driven[policy].log
    assert log is not None
    n_plans = len(log.planner_ms)
    # one plan per 2 ticks (plan_every); an episode stopped at stop_s plans on its last tick too
    assert n_plans == len(log.plan_modes) in (math.ceil((log.ticks - 1) / 2), math.ceil(log.ticks / 2))
    assert len(log.frames) == math.ceil(n_plans / 2) and len(log.frames) > 100
    for _, _, plan in log.frames:  # every other plan, as decoded from the planner process
        w = plan.waypoints
        assert w.shape[0] == 8 and w.shape[1] in (2, 3) and np.isfinite(w).all()
        assert plan.mode in PLAN_MODES
        assert plan.think_score is None or 0.0 <= plan.think_score <= 1.0
    moving = np.array([p.waypoints[-1, 0] for _, _, p in log.frames]) > 2.0  # [F] plans reaching 2 m ahead
    assert moving.mean() > 0.15, "the plans drive on (measured 0.60 FutureX, 0.32 LTF)"


def test_futurex_auto_thinks_on_some_plans_and_not_on_others(driven: dict[str, JobResult]) -> None:
    res = driven["futurex"]
    assert 0.1 < res.row.think_ratio < 0.9, describe(res)  # measured 0.37
    assert res.log is not None and set(res.log.plan_modes) == {"instant", "thinking"}
    thinking = [p for _, _, p in res.log.frames if p.mode == "thinking"]
    assert thinking and all(p.initial_waypoints is not None for p in thinking), "a refined plan keeps its draft"


def test_ltf_never_thinks(driven: dict[str, JobResult]) -> None:
    res = driven["ltf"]
    assert res.row.think_ratio == 0.0, describe(res)
    assert res.log is not None and set(res.log.plan_modes) == {"instant"}
