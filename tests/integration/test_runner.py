"""The suite runner (harness.run.runner): dead workers, kill + --resume, the Ray backend, report figures.

Real SUMO on conftest.py's tiny grid; constant-velocity or the faulty plug-ins drive.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

import pytest
import yaml

from harness.commands.run import RunRequest, run_suite
from harness.report.planner_stats import read_planner_stats
from harness.report.rows import read_infractions, read_route_rows
from harness.run.jobs import RouteJob
from harness.run.runner import BackendError, run_jobs

pytestmark = pytest.mark.integration

FAULTY = Path(__file__).resolve().parent / "plugins" / "faulty.py"
KILL_SELF_AFTER = f"{FAULTY}:KillSelfAfter"
WORKER_RECORDER = f"{FAULTY.parent / 'scripted.py'}:WorkerRecorder"
GENEROUS_TIMEOUT_S = 30.0  # [s] per plan() call: the timeout is not what these tests are about
METRICS = ("status", "termination", "DS", "RC", "IS", "collisions_pedestrian", "collisions_vehicle",
           "collisions_layout", "red_light", "stop_infraction", "outside_route_lanes_m", "route_dev",
           "route_timeout", "vehicle_blocked", "ticks", "sim_time_s", "km_driven")
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
# three short routes on the grid (≈ 200–280 m), no background traffic
THREE_ROUTES = [{"id": "turns", "edges": ["A0B0", "B0B1", "B1C1"]},
                {"id": "east", "edges": ["A0B0", "B0C0"]},
                {"id": "north", "edges": ["A0A1", "A1A2"]}]


def _three_route_suite(suites, folder: Path) -> Path:
    doc = {"name": "it_three", "network": str(suites.grid_net), "step_length": 0.05, "plan_every": 2,
           "traffic": {"vehicles": 0, "pedestrians": 0}, "routes": THREE_ROUTES}
    path = folder / "three.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def _metrics(rows) -> dict:  # type: ignore[no-untyped-def]
    return {(r.route_id, r.seed): tuple(getattr(r, c) for c in METRICS) for r in rows}


def failure_words(row) -> str:  # type: ignore[no-untyped-def]
    """A failed row's own words: its ``reason`` column where rows have one, else what follows "Failed - "."""
    assert row.status.startswith("Failed - "), row
    return getattr(row, "reason", "") or row.status.removeprefix("Failed - ")


# ---------------------------------------------------------------- the local pool with 2 workers


TWO_ROUTES = [{"id": "left", "edges": ["A0B0", "B0B1"]},  # ≈ 190 m each, with the suite's background traffic
              {"id": "right", "edges": ["A0A1", "A1B1"]}]


def test_two_workers_give_the_rows_of_one_worker(suites, tmp_path: Path) -> None:
    """Two short routes with background traffic on the local pool (run_jobs) of 2, then of 1 worker process.
    The policy runs inside the workers (no planner processes, fewer spawns: the planner processes in a pool
    are the resume test's), so the pid each reset records is its worker's."""
    suite = tmp_path / "two.yaml"
    suite.write_text(yaml.safe_dump({"name": "it_two", "network": str(suites.grid_net), "step_length": 0.05,
                                     "plan_every": 2, "traffic": {"vehicles": 10, "pedestrians": 5},
                                     "routes": TWO_ROUTES}, sort_keys=False))
    log = tmp_path / "resets.txt"
    jobs = [RouteJob(str(suite), r["id"], 0, WORKER_RECORDER, "instant", "longest6", (("log", str(log)),))
            for r in TWO_ROUTES]
    rows: dict[int, list] = {2: [], 1: []}
    workers_seen = {}
    for n in (2, 1):
        run_jobs(jobs, n, lambda job, res, n=n: rows[n].append(res.row), {})
        lines = [ln.split() for ln in log.read_text().splitlines()]
        log.unlink()
        assert sorted((r, s) for r, s, _ in lines) == [("left", "0"), ("right", "0")], "each route run reset once"
        workers_seen[n] = {int(pid) for _, _, pid in lines}
    assert len(workers_seen[2]) == 2, "the 2 route runs went to 2 worker processes"
    assert len(workers_seen[1]) == 1 and os.getpid() not in workers_seen[1] | workers_seen[2]
    assert len(rows[1]) == len(rows[2]) == 2
    assert all(r.status == "Completed" for r in rows[2]), [(r.status, r.termination) for r in rows[2]]
    assert _metrics(rows[2]) == _metrics(rows[1]), "the same rows, whichever worker ran them"


# ---------------------------------------------------------------- a worker that dies


def test_dead_worker_costs_only_its_route_run(suites, tmp_path: Path) -> None:
    """In-process planner: the plug-in SIGKILLs the worker process itself on route 'turns' only."""
    out = run_suite(RunRequest(str(suites.grid), policy=KILL_SELF_AFTER, mode="instant", workers=1, quiet=True,
                               out=tmp_path / "out", in_process_planner=True,
                               policy_kwargs=(("calls", 10), ("route_id", "turns"))))
    rows = {r.route_id: r for r in read_route_rows(out / "routes.csv")}
    assert set(rows) == {"turns", "turns_empty"}
    dead = rows["turns"]
    assert failure_words(dead) == "worker died (exit code -9)", dead
    assert dead.suite == "it_grid" and dead.route_index == 0 and dead.route_length_m > 200
    assert rows["turns_empty"].status == "Completed", "the next route ran on a fresh worker"
    assert not (out / "planner_stats.csv").exists(), "no planner process with --in-process-planner"


# ---------------------------------------------------------------- kill the runner, then --resume


def _cli(*args: str) -> list[str]:
    return [sys.executable, "-m", "harness", "run", *args]


def _group_gone(pgid: int, timeout_s: float) -> bool:
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        try:
            os.killpg(pgid, 0)
        except ProcessLookupError:
            return True
        time.sleep(0.1)
    return False


def test_sigkill_runner_then_resume_gives_one_row_per_route_run(suites, tmp_path: Path) -> None:
    suite = _three_route_suite(suites, tmp_path)
    out = tmp_path / "out"
    args = ("--routes", str(suite), "--policy", "constant-velocity", "--mode", "instant", "--workers", "1",
            "--planner-timeout", str(GENEROUS_TIMEOUT_S), "--quiet", "--out", str(out))
    proc = subprocess.Popen(_cli(*args), cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            start_new_session=True)  # its own process group: the worker and planner with it
    try:
        deadline = time.monotonic() + 60
        while not read_route_rows(out / "routes.csv"):
            assert proc.poll() is None, proc.stderr.read().decode() if proc.stderr else ""
            assert time.monotonic() < deadline, "no row within 60 s"
            time.sleep(0.02)
        proc.send_signal(signal.SIGKILL)  # the runner only: its worker and planner must notice and exit
        proc.wait(timeout=10)
        assert _group_gone(proc.pid, 5.0), "worker / planner processes outlived the killed runner"
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    before = read_route_rows(out / "routes.csv")
    assert 1 <= len(before) < 3, f"the kill should land mid-suite, got {len(before)} rows"

    res = subprocess.run(_cli(*args, "--resume"), cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    rows = read_route_rows(out / "routes.csv")
    keys = Counter((r.route_id, r.seed, r.policy, r.mode) for r in rows)
    assert sorted(k[0] for k in keys) == sorted(r["id"] for r in THREE_ROUTES)
    assert set(keys.values()) == {1}, f"duplicate route runs: {keys}"
    after = _metrics(rows)
    for key, metrics in _metrics(before).items():  # finished rows were kept as they were, not rerun
        assert after[key] == metrics
    events = read_infractions(out / "infractions.csv") if (out / "infractions.csv").exists() else []
    per_route = Counter(e.route_id for e in events if e.kind != "outside_route_lanes")
    for r in rows:
        counted = sum(getattr(r, k) for k in ("collisions_pedestrian", "collisions_vehicle", "collisions_layout",
                                              "red_light", "stop_infraction", "route_dev", "route_timeout",
                                              "vehicle_blocked"))
        assert per_route[r.route_id] == counted, f"infractions.csv rows of {r.route_id} duplicated or lost"
    stats = Counter(s["route_id"] for s in read_planner_stats(out / "planner_stats.csv"))
    assert stats == Counter({r["id"]: 1 for r in THREE_ROUTES}), stats
    assert (out / "summary.png").read_bytes().startswith(PNG_MAGIC)
    for r in rows:
        assert (out / "routes" / f"{r.route_id}_seed0.png").read_bytes().startswith(PNG_MAGIC)


# ---------------------------------------------------------------- Ray


def test_ray_backend_gives_the_local_results(suites, tmp_path: Path) -> None:
    ray = pytest.importorskip("ray")
    request = {"routes": str(suites.grid), "policy": "constant-velocity", "mode": "instant", "seeds": (0, 1),
               "quiet": True, "planner_timeout_s": GENEROUS_TIMEOUT_S}
    local = run_suite(RunRequest(**request, workers=0, out=tmp_path / "local"))  # type: ignore[arg-type]
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        remote = run_suite(RunRequest(**request, backend="ray", out=tmp_path / "ray"))  # type: ignore[arg-type]
        # a task whose worker dies (the in-process plug-in SIGKILLs it on 'turns') costs only its row
        killed = run_suite(RunRequest(str(suites.grid), policy=KILL_SELF_AFTER, mode="instant", quiet=True,
                                      backend="ray", in_process_planner=True, out=tmp_path / "killed",
                                      policy_kwargs=(("calls", 10), ("route_id", "turns"))))
    finally:
        ray.shutdown()
    rows = {r.route_id: r for r in read_route_rows(killed / "routes.csv")}
    assert failure_words(rows["turns"]).startswith("ray task failed: "), rows["turns"]
    assert rows["turns_empty"].status == "Completed"
    a, b = read_route_rows(local / "routes.csv"), read_route_rows(remote / "routes.csv")
    assert len(a) == len(b) == 4
    assert _metrics(a) == _metrics(b)
    assert {(s["route_id"], s["seed"]) for s in read_planner_stats(remote / "planner_stats.csv")} == {
        (r.route_id, str(r.seed)) for r in a}, "the Ray tasks ran the policy in planner processes too"


def test_ray_backend_without_ray_says_how_to_install(suites, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray -> ImportError
    with pytest.raises(BackendError, match=r"pip install 'futurex-sumo\[ray\]'"):
        run_suite(RunRequest(str(suites.grid), policy="constant-velocity", backend="ray", out=tmp_path / "out"))
    assert not (tmp_path / "out").exists(), "fails before writing anything"
    job = RouteJob("unused.yaml", "r", 0, "constant-velocity", "instant", "longest6")
    with pytest.raises(BackendError, match=r"pip install 'futurex-sumo\[ray\]'"):
        run_jobs([job], 1, lambda j, r: None, {}, backend="ray")
    with pytest.raises(BackendError, match="backend"):
        run_jobs([job], 1, lambda j, r: None, {}, backend="slurm")
