"""The Gymnasium env (harness.gym): check_env, and constant-velocity through it scores as ``run`` does."""

from __future__ import annotations

import math

import numpy as np
import pytest

from harness.run.jobs import RouteJob, execute_job
from harness.suite import resolve_suite_path

gymnasium = pytest.importorskip("gymnasium")

pytestmark = pytest.mark.integration


def _drive_constant_velocity(env) -> tuple[list[float], dict]:
    from policies import make_policy

    env.reset(seed=0)
    base = env.unwrapped
    policy = make_policy("constant-velocity", {})
    policy.reset(base.harness_route)
    rewards: list[float] = []
    while True:
        action = policy.plan(base.harness_observation).waypoints  # float32 [T, 2]
        obs, reward, terminated, truncated, info = env.step(action)
        assert env.observation_space.contains(obs)
        rewards.append(reward)
        if terminated or truncated:
            return rewards, info


def test_constant_velocity_through_the_env_gives_the_run_rows_ds_and_rewards_sum_to_it() -> None:
    env = gymnasium.make("harness.gym:Route-v0", suite="ci", route_id="ci_00", seed=0)
    try:
        rewards, info = _drive_constant_velocity(env)
    finally:
        env.close()
    row = execute_job(RouteJob(str(resolve_suite_path("ci")), "ci_00", 0, "constant-velocity", "auto",
                               "longest6")).row
    assert info["row"]["DS"] == row.DS
    assert (info["row"]["RC"], info["row"]["IS"], info["row"]["ticks"]) == (row.RC, row.IS, row.ticks)
    assert math.fsum(rewards) == pytest.approx(row.DS, abs=1e-9)
    assert sum(rewards) == pytest.approx(row.DS, abs=1e-9)


def test_env_passes_gymnasiums_checker_and_control_actions_work() -> None:
    from gymnasium.utils.env_checker import check_env

    env = gymnasium.make("harness.gym:Route-v0", suite="ci", route_id="ci_01", seed=1)
    try:
        check_env(env.unwrapped, skip_render_check=True)
    finally:
        env.close()
    ctl = gymnasium.make("harness.gym:Route-v0", suite="ci", route_id="ci_01", seed=1, action="control")
    try:
        obs, _ = ctl.reset(seed=1)
        speeds = []
        for _ in range(20):  # full throttle, straight: the ego speeds up
            obs, _, terminated, truncated, _ = ctl.step(np.array([0.0, 2.0], dtype=np.float32))
            speeds.append(float(obs["speed"][0]))
            assert not (terminated or truncated)
        assert speeds[-1] > speeds[0] > 0.0
    finally:
        ctl.close()


def test_registration_lives_only_in_harness_gym() -> None:
    import subprocess
    import sys

    code = ("import gymnasium, harness, harness.run.episode, harness.run.jobs, policies; "
            "print('Route-v0' in gymnasium.registry)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "False"  # nothing registers at import except harness.gym itself
