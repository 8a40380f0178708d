"""Faults (SPEC §9): a misbehaving planner fails its route's row, the suite goes on; bad input fails fast.

First the planner process on its own (harness.run.planner.remote.RemotePolicy, no SUMO): each fault
gives its PlannerFailure reason. Then real SUMO suites on the tiny networks of conftest.py
with the plug-ins of plugins/faulty.py: every route gets a failed row whose reason names the planner's
fault (``planner exception: ...``), with its partial scores, and the run exits 0; malformed input exits 2
naming the file.

Wall time: a planner call that is not meant to time out runs under GENEROUS_TIMEOUT_S, so a loaded
machine cannot fail it. Where the timeout is under test, either the hanging call is the only one the
short timeout covers, or the timeout's clock is the test's (``_hang_ends_the_wait``).
"""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from harness.api import Observation, RouteInfo
from harness.commands.run import RunRequest, run_suite
from harness.report.planner_stats import read_planner_stats
from harness.report.rows import read_route_rows
from harness.run.episode import PlannerFailure
from harness.run.planner import remote
from harness.run.planner.remote import RemotePolicy
from harness.run.planner.wire import RESET_TIMEOUT_S, PlannerStartError
from harness.sense.bev import CHANNELS

pytestmark = pytest.mark.integration

FAULTY = Path(__file__).resolve().parent / "plugins" / "faulty.py"
RAISE_AFTER = f"{FAULTY}:RaiseAfter"
SLEEP_AFTER = f"{FAULTY}:SleepAfter"
NAN_AFTER = f"{FAULTY}:NaNAfter"
KILL_SELF_AFTER = f"{FAULTY}:KillSelfAfter"
PICKLE_FREE = f"{FAULTY.parent / 'scripted.py'}:PickleFree"
GRID_ROUTES = ("turns", "turns_empty")  # conftest's grid suite: with and without background traffic
GENEROUS_TIMEOUT_S = 30.0  # [s] per plan() call where the timeout is not what a test is about


def failure_words(row) -> str:  # type: ignore[no-untyped-def]
    """A failed row's own words ("planner exception: ..."): its ``reason`` column where rows have one
    (the status is then the leaderboard's "Failed - Agent crashed"), else what follows "Failed - "."""
    assert row.status.startswith("Failed - "), row
    return getattr(row, "reason", "") or row.status.removeprefix("Failed - ")


def _obs(t: float = 0.0) -> Observation:
    ahead = np.stack([np.arange(64, dtype=np.float32), np.zeros(64, np.float32)], axis=1)  # [64, 2]
    return Observation(np.zeros((len(CHANNELS), 128, 128), np.uint8), CHANNELS, 5.0, np.array([20.0, 0.0], np.float32),
                       0, ahead, t)


INFO = RouteInfo("r0", "unit", np.zeros((10, 2), np.float32), np.zeros(10, np.int8), 9.0, 0)


def _fail_reason(policy: RemotePolicy, calls: int = 10) -> str:
    policy.reset(INFO)
    with pytest.raises(PlannerFailure) as info:
        for k in range(calls):
            policy.plan(_obs(0.1 * k))
    return str(info.value)


# ---------------------------------------------------------------- the planner process alone


def test_planner_exception_is_reported_with_its_message() -> None:
    with RemotePolicy(RAISE_AFTER, {"calls": 2}, timeout_s=GENEROUS_TIMEOUT_S) as policy:
        assert _fail_reason(policy) == "planner exception: RuntimeError: scripted failure after 2 calls"


def test_planner_hang_times_out_and_the_child_is_killed(monkeypatch: pytest.MonkeyPatch) -> None:
    # the very first plan() hangs: the 0.3 s timeout covers no call that is meant to answer
    asked: list[float] = []
    real_wait = remote.wait

    def recording_wait(objects, timeout=None):  # type: ignore[no-untyped-def]
        asked.append(timeout)
        return real_wait(objects, timeout)

    with RemotePolicy(SLEEP_AFTER, {"calls": 0, "seconds": 60}, timeout_s=0.3) as policy:
        pid = policy.pid
        monkeypatch.setattr(remote, "wait", recording_wait)
        t0 = time.perf_counter()
        assert _fail_reason(policy) == "planner timed out after 0.3 s"
        assert time.perf_counter() - t0 < 30.0, "ended by the timeout, not by the child's 60 s sleep"
        assert asked == [max(RESET_TIMEOUT_S, 0.3), 0.3], "reset waits RESET_TIMEOUT_S, the plan its timeout_s"
        assert policy.pid is None and pid is not None
        with pytest.raises(ProcessLookupError):  # gone, not left sleeping
            _wait_gone(pid)


def _wait_gone(pid: int, timeout_s: float = 3.0) -> None:
    import os

    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        os.kill(pid, 0)  # raises ProcessLookupError once the process is gone
        time.sleep(0.05)


def test_planner_sigkill_is_a_crash_with_its_exit_code_and_the_next_reset_restarts() -> None:
    with RemotePolicy(KILL_SELF_AFTER, {"calls": 3}, timeout_s=GENEROUS_TIMEOUT_S) as policy:
        first = policy.pid
        assert _fail_reason(policy) == "planner crashed (exit code -9, SIGKILL)"
        policy.reset(INFO)  # a fresh planner process
        assert policy.pid not in (None, first) and policy.restarts == 1
        plan = policy.plan(_obs())
        assert plan.waypoints.shape == (8, 2)


def test_nan_plan_is_an_invalid_plan() -> None:
    with RemotePolicy(NAN_AFTER, {"after_s": 0.25}, timeout_s=GENEROUS_TIMEOUT_S) as policy:
        reason = _fail_reason(policy)
    assert reason.startswith("planner invalid plan: plan waypoints contain NaN"), reason


def test_planner_that_cannot_be_built_says_why() -> None:
    with pytest.raises(PlannerStartError, match="unexpected keyword argument 'bogus'"):
        RemotePolicy(RAISE_AFTER, {"bogus": 1})


def test_reset_and_plans_cross_the_process_boundary_without_pickle(monkeypatch: pytest.MonkeyPatch) -> None:
    """The child's policy forbids pickle in the child once built; here the parent forbids it after the start
    (spawning the process pickles its arguments, the messages must not)."""
    import pickle
    from multiprocessing.connection import Connection
    from multiprocessing.reduction import ForkingPickler

    def refuse(*args: object, **kwargs: object) -> None:
        raise AssertionError("pickle used by the parent side of the planner wire")

    with RemotePolicy(PICKLE_FREE, {"speed": 4.0}, timeout_s=GENEROUS_TIMEOUT_S) as policy:
        for name in ("dumps", "loads", "dump", "load", "Pickler", "Unpickler"):
            monkeypatch.setattr(pickle, name, refuse)
        for cls, name in ((ForkingPickler, "dumps"), (ForkingPickler, "loads"), (Connection, "send"),
                          (Connection, "recv")):
            monkeypatch.setattr(cls, name, refuse)
        policy.reset(INFO)
        plans = [policy.plan(_obs(0.1 * k)) for k in range(5)]  # the first one allocates the shared memory
        pid = policy.pid
    assert policy.pid is None and pid is not None
    np.testing.assert_allclose(plans[-1].waypoints[:, 0], 2.0 * np.arange(1, 9))  # 4 m/s straight ahead


def test_planner_stats_split_compute_and_ipc() -> None:
    with RemotePolicy(RAISE_AFTER, {"calls": 1000}, timeout_s=GENEROUS_TIMEOUT_S) as policy:
        policy.reset(INFO)
        for k in range(20):
            policy.plan(_obs(0.1 * k))
        stats = policy.stats()
    assert stats.calls == 20
    assert 0.0 < stats.compute_ms_mean < 50.0 and 0.0 < stats.ipc_ms_mean < 50.0


# ---------------------------------------------------------------- real SUMO suites


def _run(suites, tmp_path: Path, policy: str, kwargs: tuple[tuple[str, object], ...], **extra: object) -> list:
    extra.setdefault("planner_timeout_s", GENEROUS_TIMEOUT_S)
    out = run_suite(RunRequest(str(suites.grid), policy=policy, mode="instant", route_ids=GRID_ROUTES, workers=0,
                               quiet=True, out=tmp_path / "out", policy_kwargs=kwargs, **extra))  # type: ignore[arg-type]
    rows = read_route_rows(out / "routes.csv")
    assert sorted(r.route_id for r in rows) == sorted(GRID_ROUTES), "one row per route run"
    assert (out / "summary.csv").is_file() and (out / "simulation_results.json").is_file()
    return rows


def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "harness", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=120)


def test_raising_planner_fails_every_route_and_the_run_exits_0(suites, tmp_path: Path) -> None:
    out = tmp_path / "out"
    res = _cli("run", "--routes", str(suites.grid), "--policy", RAISE_AFTER, "--policy-arg", "calls=30",
               "--mode", "instant", "--planner-timeout", str(GENEROUS_TIMEOUT_S), "--workers", "1", "--quiet",
               "--out", str(out), cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    rows = read_route_rows(out / "routes.csv")
    assert sorted(r.route_id for r in rows) == sorted(GRID_ROUTES)
    for row in rows:
        assert failure_words(row) == "planner exception: RuntimeError: scripted failure after 30 calls", row
        assert 0.0 < row.RC < 50.0, "partial route completion is kept"
        assert row.DS == pytest.approx(row.RC * row.IS)
        assert row.sim_time_s == pytest.approx(3.0, abs=0.2)  # 30 plans at 10 Hz, the 31st raised
    assert (out / "summary.png").is_file()
    assert {r["route_id"] for r in read_planner_stats(out / "planner_stats.csv")} == set(GRID_ROUTES)


def _hang_ends_the_wait(marker: Path, monkeypatch: pytest.MonkeyPatch) -> list[int]:
    """RemotePolicy's clock, in this process: a wait ends as timed out the moment the planner has written
    to ``marker`` that it hangs (or at its real timeout), never because a loaded machine was slow.
    Returns the list the hung planners' process ids are collected in."""
    real_wait = remote.wait
    hung: list[int] = []

    def wait(objects, timeout=None):  # type: ignore[no-untyped-def]
        end = time.monotonic() + (timeout if timeout is not None else 1e9)
        while True:
            ready = real_wait(objects, 0.02)
            if ready:
                return ready
            if marker.is_file() and marker.read_text().strip():
                hung.extend(int(p) for p in marker.read_text().split())
                marker.unlink()
                return []  # as if timeout had passed
            if time.monotonic() >= end:
                return []

    monkeypatch.setattr(remote, "wait", wait)
    return hung


def test_hanging_planner_times_out_on_every_route(suites, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    marker = tmp_path / "hung.txt"
    hung = _hang_ends_the_wait(marker, monkeypatch)
    rows = _run(suites, tmp_path, SLEEP_AFTER, (("calls", 20), ("seconds", 60), ("marker", str(marker))))
    for row in rows:
        assert failure_words(row) == f"planner timed out after {GENEROUS_TIMEOUT_S} s", row
        assert row.RC > 0.0 and row.sim_time_s == pytest.approx(2.0, abs=0.2)  # 20 plans at 10 Hz, the 21st hung
    assert len(hung) == 2 and len(set(hung)) == 2, "one planner process per route, each hung once"
    for pid in hung:  # killed at the timeout, not left sleeping (which would have held the suite up)
        with pytest.raises(ProcessLookupError):
            _wait_gone(pid)


def test_nan_plan_after_2s_fails_every_route_with_partial_scores(suites, tmp_path: Path) -> None:
    rows = _run(suites, tmp_path, NAN_AFTER, (("after_s", 2.0),))
    for row in rows:
        assert failure_words(row).startswith("planner invalid plan: plan waypoints contain NaN"), row
        assert row.sim_time_s == pytest.approx(2.0, abs=0.2)
        assert 0.0 < row.RC < 20.0 and row.ticks > 0


def test_sigkilled_planner_fails_only_its_route(suites, tmp_path: Path) -> None:
    rows = {r.route_id: r for r in _run(suites, tmp_path, KILL_SELF_AFTER, (("calls", 20), ("route_id", "turns")))}
    assert failure_words(rows["turns"]) == "planner crashed (exit code -9, SIGKILL)", rows["turns"]
    assert rows["turns"].RC > 0.0
    assert rows["turns_empty"].status == "Completed", "the next route got a fresh planner process"
    assert rows["turns_empty"].RC == 100.0


# ---------------------------------------------------------------- bad input: exit 2, the file named


def _bad_suite(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    return path


@pytest.mark.parametrize("case, text, needle", [
    ("yaml_syntax", "name: bad\nnetwork: [unclosed\nroutes:\n  - id: a\n", "not valid YAML"),
    ("routes_not_a_list", "name: bad\nnetwork: NET\nroutes: 3\n", "routes"),
    ("missing_network_file", "name: bad\nnetwork: gone.net.xml\nroutes:\n  - {id: a, edges: [WC, CE]}\n",
     "gone.net.xml"),
])
def test_malformed_suite_or_missing_network_exits_2_naming_the_file(suites, tmp_path: Path, case: str, text: str,
                                                                    needle: str) -> None:
    path = _bad_suite(tmp_path, text.replace("NET", str(suites.cross_stop_net)))
    res = _cli("run", "--routes", str(path), "--policy", "constant-velocity", "--workers", "0", "--quiet",
               "--out", str(tmp_path / "out"), cwd=tmp_path)
    assert res.returncode == 2, (res.returncode, res.stderr)
    assert "Traceback" not in res.stderr, res.stderr
    assert str(path) in res.stderr and needle in res.stderr, res.stderr
    assert not (tmp_path / "out" / "routes.csv").exists()

