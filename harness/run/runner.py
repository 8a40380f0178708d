"""Run a suite: route runs in worker processes (one libsumo each) or Ray tasks; rows written as they end.

Backends: ``local`` (``workers`` spawned processes, 0 = in this process) and ``ray``
(each route run one ``ray.remote(num_cpus=1)`` task on ``execute_job``). Either way a
route run that produces no result (its worker or task died) still gets a failed row,
and ``--resume`` skips route runs already in routes.csv.
"""

from __future__ import annotations

import math
import multiprocessing as mp
import os
import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from multiprocessing.connection import Connection, wait
from pathlib import Path
from typing import Any

from harness.metrics.statuses import route_status
from harness.report.rows import (
    InfractionRow,
    RouteRow,
    append_infractions,
    append_route_row,
    read_infractions,
    read_route_rows,
    run_key,
)
from harness.run.jobs import JobResult, RouteJob, config_digests, config_hash, execute_job, harness_version

WORKER_POLL_S = 0.5  # [s] how often the supervisor checks for dead workers (and workers for a dead supervisor)
BACKENDS = ("local", "ray")
RAY_INSTALL_HINT = "pip install 'futurex-sumo[ray]'"


class BackendError(ValueError):
    """A backend that cannot run here (unknown, or Ray not installed / not reachable)."""


def default_workers() -> int:
    """Worker processes when --workers is not given: one per core."""
    return max(os.cpu_count() or 1, 1)


def _watch_parent(parent_pid: int) -> None:
    """A worker whose supervisor was killed exits instead of driving on unseen."""
    while True:
        time.sleep(WORKER_POLL_S)
        if os.getppid() != parent_pid:
            os._exit(0)


def _worker_main(conn: Connection, parent_pid: int) -> None:
    threading.Thread(target=_watch_parent, args=(parent_pid,), daemon=True, name="supervisor-watch").start()
    while True:
        try:
            job = conn.recv()
        except (EOFError, OSError):
            return
        if job is None:
            return
        try:
            conn.send(execute_job(job))
        except (BrokenPipeError, OSError):
            return


@dataclass
class _Worker:
    proc: Any
    conn: Connection
    job: RouteJob | None = None


def failed_result(job: RouteJob, reason: str, route_length_m: float = math.nan, route_index: int = -1) -> JobResult:
    """A row for a route run that produced no result (its worker or Ray task died): the leaderboard's
    ``Failed - Simulation crashed``, our ``reason`` in its own column."""
    nan = math.nan
    row = RouteRow(
        suite="", route_id=job.route_id, seed=job.seed, policy=job.policy, mode=job.mode, scoring=job.scoring,
        status=route_status(job.scoring, "", "simulation_crashed"), termination="", DS=0.0, RC=0.0, IS=1.0, route_length_m=route_length_m,
        km_driven=0.0, collisions_pedestrian=0, collisions_vehicle=0, collisions_layout=0, red_light=0,
        stop_infraction=0, outside_route_lanes_m=0.0, route_dev=0, route_timeout=0, vehicle_blocked=0,
        think_ratio=nan, planner_ms_mean=nan, planner_ms_p95=nan, ticks=0, sim_time_s=0.0, wall_time_s=0.0,
        realtime_factor=nan, harness_version=harness_version(), sumo_version="", config_hash=config_hash(job),
        route_index=route_index, reason=reason, route_length_dense_m=route_length_m, success=0.0,
        **config_digests(job),
    )
    return JobResult(row, [], [])


def _spawn(ctx: Any) -> _Worker:
    parent, child = ctx.Pipe()
    # not a daemon: a worker starts its own planner processes (harness.run.planner.remote.RemotePolicy)
    proc = ctx.Process(target=_worker_main, args=(child, os.getpid()), daemon=False)
    proc.start()
    child.close()
    return _Worker(proc, parent)


def _failed(job: RouteJob, reason: str, job_meta: dict[tuple[str, int, str, str], tuple[str, float, int]]) -> JobResult:
    suite, length, index = job_meta.get(job.key, ("", math.nan, -1))
    res = failed_result(job, reason, length, index)
    return replace(res, row=replace(res.row, suite=suite))


def run_jobs(jobs: list[RouteJob], workers: int, on_result: Callable[[RouteJob, JobResult], None],
             job_meta: dict[tuple[str, int, str, str], tuple[str, float, int]], backend: str = "local",
             ray_address: str | None = None) -> None:
    """Run jobs on ``workers`` processes (or Ray tasks); a worker that dies costs only its job (a failed row)."""
    check_backend(backend)
    if backend == "ray":
        run_jobs_ray(jobs, on_result, job_meta, ray_address, workers)
        return
    if workers <= 0:
        for job in jobs:
            on_result(job, execute_job(job))
        return
    ctx = mp.get_context("spawn")
    pending = list(reversed(jobs))
    pool = [_spawn(ctx) for _ in range(min(workers, len(jobs)))]
    try:
        while pending or any(w.job for w in pool):
            for w in pool:
                if w.job is None and pending:
                    w.job = pending.pop()
                    w.conn.send(w.job)
            ready = wait([w.conn for w in pool if w.job] + [w.proc.sentinel for w in pool if w.job], WORKER_POLL_S)
            for i, w in enumerate(pool):
                if w.job is None:
                    continue
                if w.conn in ready or w.conn.poll():
                    try:
                        res = w.conn.recv()
                    except (EOFError, OSError):
                        res = None
                    if res is not None:
                        job, w.job = w.job, None
                        on_result(job, res)
                        continue
                if not w.proc.is_alive():
                    job, w.job = w.job, None
                    on_result(job, _failed(job, f"worker died (exit code {w.proc.exitcode})", job_meta))
                    pool[i] = _spawn(ctx)
    finally:
        for w in pool:
            try:
                w.conn.send(None)
            except (BrokenPipeError, OSError):
                pass
        for w in pool:
            w.proc.join(timeout=5)
            if w.proc.is_alive():
                w.proc.kill()


def _import_ray() -> Any:
    try:
        import ray
    except ImportError as exc:
        raise BackendError(f"--backend ray needs Ray, which is not installed: {RAY_INSTALL_HINT}") from exc
    return ray


def check_backend(backend: str) -> None:
    """Fail fast (before any output is written) for a backend that cannot run here."""
    if backend not in BACKENDS:
        raise BackendError(f"--backend {backend!r}: expected one of {', '.join(BACKENDS)}")
    if backend == "ray":
        _import_ray()


def run_jobs_ray(jobs: list[RouteJob], on_result: Callable[[RouteJob, JobResult], None],
                 job_meta: dict[tuple[str, int, str, str], tuple[str, float, int]], address: str | None = None,
                 workers: int = 0) -> None:
    """Each route run as one Ray task (``num_cpus=1``) on ``execute_job``; results as they finish.

    Uses a Ray instance already initialised in this process; otherwise connects to
    ``address`` (``auto``, ``ray://host:10001``, ``host:6379``) or, without one, starts a
    local instance with ``workers`` CPUs (all cores if 0) and shuts it down afterwards.
    A task that fails (its worker died, the node was lost) gets a failed row.
    """
    ray = _import_ray()
    started = False
    if not ray.is_initialized():
        kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
        if address:
            kwargs["address"] = address
        elif workers > 0:
            kwargs["num_cpus"] = workers
        try:
            ray.init(**kwargs)
        except (ConnectionError, RuntimeError, ValueError) as exc:
            raise BackendError(f"--backend ray: cannot start or reach Ray"
                               f"{f' at {address!r}' if address else ''}: {exc}") from exc
        started = True
    try:
        task = ray.remote(num_cpus=1, max_retries=0)(execute_job)
        refs = {task.remote(job): job for job in jobs}
        while refs:
            done, _ = ray.wait(list(refs), num_returns=1)
            job = refs.pop(done[0])
            try:
                res = ray.get(done[0])
            except Exception as exc:  # noqa: BLE001 - RayTaskError, WorkerCrashedError, ...: this run's row only
                first = str(exc).strip().splitlines()
                res = _failed(job, f"ray task failed: {type(exc).__name__}: {first[0] if first else ''}", job_meta)
            on_result(job, res)
    finally:
        if started:
            ray.shutdown()


def write_result(out: Path, res: JobResult) -> None:
    """Append one finished route run: its row and its infractions."""
    rows = [InfractionRow.from_event(res.row.route_id, res.row.seed, e, p) for e, p in zip(res.events, res.penalties)]
    append_infractions(out / "infractions.csv", rows)
    append_route_row(out / "routes.csv", res.row)


class ResumeMismatch(BackendError):
    """``--resume`` into a run directory whose rows come from another configuration."""


def pending_jobs(jobs: Iterable[RouteJob], out: Path, resume: bool) -> list[RouteJob]:
    """The jobs still to run; on resume, first drops side rows of route runs that have no routes.csv row.

    Resuming refuses (ResumeMismatch) when a done route run's ``config_hash`` differs from this run's for the
    same (route, seed, policy, mode): its suite, network, policy kwargs, weights or harness commit changed,
    and mixing its rows with new ones would average two configurations.
    """
    jobs = list(jobs)
    if not resume:
        return jobs
    path = out / "routes.csv"
    done = {run_key(r): r for r in read_route_rows(path)} if path.is_file() else {}
    for j in jobs:
        row = done.get(j.key)
        if row is not None and row.config_hash != config_hash(j):
            mine = config_digests(j)
            differs = [k for k, v in dict(mine).items() if getattr(row, k, "") != v] or ["config_hash"]
            raise ResumeMismatch(
                f"--resume: {path} holds {j.route_id} seed {j.seed} from another configuration (config_hash "
                f"{row.config_hash}, this run {config_hash(j)}; differs: {', '.join(differs)}); "
                "use another --out, or remove that directory")
    prune_unfinished(out)
    return [j for j in jobs if j.key not in done]


def prune_unfinished(out: Path) -> None:
    """Drop infractions.csv / planner_stats.csv rows whose route run has no routes.csv row.

    Those files are written before the route's row (or, planner_stats, by the worker), so a
    run killed in between left rows that the resumed run will write again.
    """
    finished = {(r.route_id, r.seed) for r in read_route_rows(out / "routes.csv")}
    path = out / "infractions.csv"
    if path.is_file():
        rows = read_infractions(path)
        keep = [r for r in rows if (r.route_id, r.seed) in finished]
        if len(keep) != len(rows):
            _rewrite(path, lambda tmp: append_infractions(tmp, keep))
    path = out / "planner_stats.csv"
    if path.is_file():
        from harness.report.planner_stats import prune_planner_stats

        prune_planner_stats(path, finished)


def _rewrite(path: Path, write: Callable[[Path], None]) -> None:
    """Replace ``path`` atomically by what ``write(tmp)`` appends to a fresh file."""
    tmp = path.with_name(f".{path.name}.resume.tmp")
    tmp.unlink(missing_ok=True)
    write(tmp)
    if tmp.exists():
        os.replace(tmp, path)
    else:  # nothing kept
        path.unlink()


def now_stamp() -> str:
    return time.strftime("%Y%m%d-%H%M%S")
