"""How planner processes start (harness.run.planner.remote.planner_context): from a fork server that has
imported torch once, so a route's planner process no longer pays torch's import, and with nothing else in
common: the plans are those of a spawned planner to the last bit, and a child still dies with its parent.

Wall time: no timing is asserted (what the fork server saves was measured on ``.ci/run`` from a fresh clone:
README, "Measured", session 15; ``futurex-sumo bench`` reports planner_start_* rows); every wait that is not
under test runs under GENEROUS_TIMEOUT_S.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from multiprocessing import active_children, get_context

import numpy as np
import pytest

from harness.api import Observation, Plan, RouteInfo
from harness.run.planner import remote
from harness.run.planner.remote import RemotePolicy
from harness.sense.bev import CHANNELS

pytestmark = pytest.mark.integration

GENEROUS_TIMEOUT_S = 30.0  # [s] per plan() call: latency is not what these tests pin
CALLS = 40  # plans per policy: enough for FutureX-Auto to think on some and not on others
POLICIES = (("futurex", {"mode": "auto"}), ("ltf", {}))  # the shipped default weights


def observations(seed: int, n: int) -> list[Observation]:
    """``n`` observations of a made-up world: sparse binary BEV channels (uint8 [C, 128, 128], 0 or 255), a
    route bending left or right, speeds 0-10 m/s; the same for the same ``seed``."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        bev = np.where(rng.random((len(CHANNELS), 128, 128)) < 0.03, 255, 0).astype(np.uint8)  # [C, H, W]
        bend = rng.uniform(-0.02, 0.02)  # [1/m] curvature
        s = np.arange(64, dtype=np.float32)  # [m] along the route
        ahead = np.stack([s, 0.5 * bend * s**2], axis=1).astype(np.float32)  # [64, 2] ego frame [m]
        out.append(Observation(bev, CHANNELS, float(rng.uniform(0.0, 10.0)), ahead[20].copy(), int(rng.integers(0, 4)),
                               ahead, 0.5 * k))
    return out


INFO = RouteInfo("r0", "unit", np.zeros((10, 2), np.float32), np.zeros(10, np.int8), 9.0, 0)


def plans_of(policy: str, kwargs: dict[str, object], obs: list[Observation]) -> list[Plan]:
    with RemotePolicy(policy, kwargs, timeout_s=GENEROUS_TIMEOUT_S) as p:
        p.reset(INFO)
        return [p.plan(o) for o in obs]


def assert_same_plans(a: list[Plan], b: list[Plan]) -> None:
    assert len(a) == len(b)
    for k, (x, y) in enumerate(zip(a, b)):
        assert x.waypoints.tobytes() == y.waypoints.tobytes(), f"plan {k}: waypoints differ"
        assert (x.mode, x.think_score) == (y.mode, y.think_score), f"plan {k}"
        xi, yi = x.initial_waypoints, y.initial_waypoints
        assert (xi is None) == (yi is None) and (xi is None or xi.tobytes() == yi.tobytes()), f"plan {k}"
        assert repr(x.diagnostics) == repr(y.diagnostics), f"plan {k}: diagnostics differ"  # NaN-safe


def test_planner_processes_start_from_a_fork_server_on_posix() -> None:
    assert remote.planner_context().get_start_method() == "forkserver"


@pytest.mark.parametrize(("policy", "kwargs"), POLICIES, ids=[p for p, _ in POLICIES])
def test_plans_from_the_fork_server_equal_a_spawned_planners_bit_for_bit(
        policy: str, kwargs: dict[str, object], monkeypatch: pytest.MonkeyPatch) -> None:
    obs = observations(7, CALLS)
    served = plans_of(policy, kwargs, obs)
    again = plans_of(policy, kwargs, obs)  # a second child of the same fork server: nothing carried over
    monkeypatch.setattr(remote, "planner_context", lambda: get_context("spawn"))
    spawned = plans_of(policy, kwargs, obs)
    assert_same_plans(served, spawned)
    assert_same_plans(again, spawned)
    if policy == "futurex":  # the comparison covered both of Auto's branches
        modes = {p.mode for p in spawned}
        assert modes == {"instant", "thinking"}, modes


def _gone(pid: int, timeout_s: float) -> bool:
    """Whether ``pid`` exits within ``timeout_s`` (a zombie has exited: its reaper is not ours)."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        try:
            os.kill(pid, 0)
            with open(f"/proc/{pid}/stat") as f:
                if f.read().rsplit(")", 1)[1].split()[0] == "Z":
                    return True
        except (ProcessLookupError, FileNotFoundError):
            return True
        time.sleep(0.1)
    return False


def test_planner_of_a_killed_parent_exits() -> None:
    """The parent (here a separate Python that started a planner) is SIGKILLed and cannot close its planner:
    the planner, a child of the parent's fork server, exits by itself."""
    code = ("import sys, time; from harness.run.planner.remote import RemotePolicy; "
            "p = RemotePolicy('constant-velocity'); print(p.pid, flush=True); time.sleep(600)")
    parent = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    try:
        assert parent.stdout is not None
        child = int(parent.stdout.readline())
        assert not _gone(child, 0.5), "the planner runs while its parent does"
        parent.send_signal(signal.SIGKILL)
        parent.wait(timeout=GENEROUS_TIMEOUT_S)
        assert _gone(child, GENEROUS_TIMEOUT_S), f"planner {child} outlived its killed parent"
    finally:
        parent.kill()


def test_bench_planner_start_times_each_start_and_leaves_no_planner_running() -> None:
    from harness.commands.bench import bench_planner_start

    before = {p.pid for p in active_children()}
    ms = bench_planner_start(2, "constant-velocity")
    assert ms.shape == (2,) and np.all(np.isfinite(ms)) and np.all(ms > 0)
    after = {p.pid for p in active_children()}
    assert after <= before  # every planner it started was closed and reaped
