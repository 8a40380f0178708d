"""DAgger collection on the real SUMO: a learner that never moves, with autopilot take-overs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from harness.run.dagger import HandoverSchedule, expert_steps
from harness.run.episode_io import load_episode, load_extra, load_meta
from harness.run.jobs import RouteJob, execute_job
from policies.futurex.data import label_ok_frames

pytestmark = pytest.mark.integration

NEVER_MOVING = f"{Path(__file__).resolve().parent / 'plugins' / 'scripted.py'}:NeverMoving"


def test_only_the_autopilot_moves_a_never_moving_learner_and_only_its_steps_give_labels(suites, tmp_path) -> None:
    schedule = HandoverSchedule(2.0, 4.0, 6.0, seed=0)
    job = RouteJob(str(suites.grid), "turns_empty", 0, NEVER_MOVING, "instant", "longest6",
                   collect_dir=str(tmp_path), handover=schedule, keep_snapshots=True)
    res = execute_job(job)
    # alone the learner is blocked at 0 % (test_never_moving_policy_is_blocked_after_180s);
    # the autopilot's 6 s stretches carry it along the route
    assert res.row.RC > 50.0, res.row
    path = tmp_path / "turns_empty_seed0.npz"
    snaps, meta = load_episode(path)
    assert meta["handover"]["expert_s"] == 6.0 and meta["policy"] == NEVER_MOVING
    step = load_extra(path)["expert_step"]  # bool [F]
    assert step.shape == (len(snaps),) and step.any() and not step.all()
    speed = np.array([s.ego.speed for s in snaps])  # [F] [m/s]
    xy = np.array([[s.ego.x, s.ego.y] for s in snaps])  # [F, 2]
    moved = np.linalg.norm(np.diff(xy, axis=0), axis=1)  # [F-1] [m] per 0.5 s step
    assert res.log is not None
    ticks = np.zeros(len(snaps) * 10, dtype=bool)  # per tick: the autopilot drove
    ticks[: len(res.log.expert_ticks)] = res.log.expert_ticks
    learner_step = expert_steps(~ticks, 10)[:-1]  # [F-1] steps the learner drove all through
    learner_standing = learner_step & (speed[:-1] < 0.01)  # learner steps that start standing ...
    assert learner_standing.any()
    assert moved[learner_standing].max() < 0.01  # ... stay standing: the learner never moves
    assert moved[step[:-1]].sum() > 50.0  # the autopilot does
    ok = label_ok_frames(step, len(snaps), 8)
    assert ok.any() and (ok <= step).all()
    assert load_meta(path)["status"] == res.row.status
