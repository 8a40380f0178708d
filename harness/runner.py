"""Run a suite: route runs in worker processes (one libsumo each), rows written as they end."""

from __future__ import annotations

import math
import multiprocessing as mp
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from multiprocessing.connection import Connection, wait
from pathlib import Path
from typing import Any

from harness.jobs import JobResult, RouteJob, config_hash, execute_job, harness_version
from harness.report import InfractionRow, RouteRow, append_infractions, append_route_row, read_route_rows, run_key

WORKER_POLL_S = 0.5  # [s] how often the supervisor checks for dead workers


def _worker_main(conn: Connection) -> None:
    while True:
        job = conn.recv()
        if job is None:
            return
        conn.send(execute_job(job))


@dataclass
class _Worker:
    proc: Any
    conn: Connection
    job: RouteJob | None = None


def failed_result(job: RouteJob, reason: str, route_length_m: float = math.nan, route_index: int = -1) -> JobResult:
    """A row for a route run that produced no result (its worker died)."""
    nan = math.nan
    row = RouteRow(
        suite="", route_id=job.route_id, seed=job.seed, policy=job.policy, mode=job.mode, scoring=job.scoring,
        status=f"Failed - {reason}", termination="", DS=0.0, RC=0.0, IS=1.0, route_length_m=route_length_m,
        km_driven=0.0, collisions_pedestrian=0, collisions_vehicle=0, collisions_layout=0, red_light=0,
        stop_infraction=0, outside_route_lanes_m=0.0, route_dev=0, route_timeout=0, vehicle_blocked=0,
        think_ratio=nan, planner_ms_mean=nan, planner_ms_p95=nan, ticks=0, sim_time_s=0.0, wall_time_s=0.0,
        realtime_factor=nan, harness_version=harness_version(), sumo_version="", config_hash=config_hash(job),
        route_index=route_index,
    )
    return JobResult(row, [], [])


def _spawn(ctx: Any) -> _Worker:
    parent, child = ctx.Pipe()
    proc = ctx.Process(target=_worker_main, args=(child,), daemon=True)
    proc.start()
    child.close()
    return _Worker(proc, parent)


def run_jobs(jobs: list[RouteJob], workers: int, on_result: Callable[[RouteJob, JobResult], None],
             job_meta: dict[tuple[str, int, str, str], tuple[str, float, int]]) -> None:
    """Run jobs on ``workers`` processes; a worker that dies costs only its job (a failed row)."""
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
                    suite, length, index = job_meta.get(job.key, ("", math.nan, -1))
                    res = failed_result(job, f"worker died (exit code {w.proc.exitcode})", length, index)
                    on_result(job, replace(res, row=replace(res.row, suite=suite)))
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


def completed_keys(routes_csv: Path) -> set[tuple[str, int, str, str]]:
    if not routes_csv.is_file():
        return set()
    return {run_key(r) for r in read_route_rows(routes_csv)}


def write_result(out: Path, res: JobResult) -> None:
    """Append one finished route run: its row and its infractions."""
    rows = [InfractionRow.from_event(res.row.route_id, res.row.seed, e, p) for e, p in zip(res.events, res.penalties)]
    append_infractions(out / "infractions.csv", rows)
    append_route_row(out / "routes.csv", res.row)


def pending_jobs(jobs: Iterable[RouteJob], out: Path, resume: bool) -> list[RouteJob]:
    done = completed_keys(out / "routes.csv") if resume else set()
    return [j for j in jobs if j.key not in done]


def now_stamp() -> str:
    return time.strftime("%Y%m%d-%H%M%S")
