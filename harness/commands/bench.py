"""`futurex-sumo bench`: what one harness tick costs, component by component (no planner).

A controlled ego follows its route with the constant-velocity plan (computed outside the
timed parts), so every tick runs sim step + snapshot + BEV + criteria + control as a
planner-driven episode does. Numbers are medians / p95 over ``--ticks`` ticks.
"""

from __future__ import annotations

import argparse
import csv
import os
import platform
import subprocess
import time
from collections import deque
from pathlib import Path

import numpy as np

from harness.act.control import Controller, bicycle_step
from harness.commands.args import positive_int
from harness.metrics.criteria import Criteria
from harness.records import Snapshot
from harness.sense.bev import BevRenderer, BevSpec
from harness.sense.observation import RouteTracker
from harness.suite import load_suite
from harness.sumo.netmap import load_static_map
from harness.sumo.routing import resolve_route

NAME = "bench"
HELP = 'benchmark the harness tick cost'


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The ``bench`` subcommand's flags."""
    p.add_argument("--routes", default="", help="suite (default: a generated grid)")
    p.add_argument("--ticks", type=int, default=2000)
    p.add_argument("--vehicles", type=int, default=100)
    p.add_argument("--pedestrians", type=int, default=60)
    p.add_argument("--out", type=Path, default=None, help="folder for components.csv, scaling.csv, closed_loop.csv")
    p.add_argument("--calls", type=int, default=200, help="planner calls timed per mode")
    p.add_argument("--starts", type=positive_int, default=5, help="planner processes started and closed per policy")
    p.add_argument("--ticks-only", action="store_true", help="only the harness tick components")
    p.add_argument("--loop-routes", default="ci", help="suite of the closed-loop real-time-factor runs")
    p.add_argument("--loop-route-id", default="ci_00")
    p.add_argument("--futurex-weights", type=Path, default=None, metavar="PT",
                   help="FutureX K = 2 checkpoint to time (planner and closed loop) instead of the default weights")
    p.add_argument("--ltf-weights", type=Path, default=None, metavar="PT",
                   help="ltf checkpoint for the closed-loop run instead of the default weights")


DEFAULT_SUITE = "town05_like"
COMPONENTS = ("sim_step", "snapshot", "bev", "criteria", "control", "tick_total")
# tick_total renders the BEV on every tick (the cost of a planner asked at 20 Hz); an episode renders it only on
# the ticks the planner is asked (the suite's plan_every), which tick_episode_mean counts
EPISODE_TICK = "tick_episode_mean"


def _machine() -> dict[str, str]:
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                                cwd=Path(__file__).parent, timeout=5).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        commit = ""
    return {"cpu": cpu, "cores": str(os.cpu_count()), "python": platform.python_version(), "commit": commit}


def bench_ticks(routes: str, ticks: int, vehicles: int, pedestrians: int, seed: int = 0) -> dict[str, np.ndarray]:
    """Per-component wall times [ms] over ``ticks`` ticks of one route."""
    from harness.sumo.world import World, WorldConfig
    from policies.constant_velocity import SPEED_MPS, waypoints_along

    suite = load_suite(routes)
    spec = max(suite.routes, key=lambda r: len(r.edges))
    route = resolve_route(suite, spec)
    smap = load_static_map(suite.network, suite.poly)
    renderer = BevRenderer(smap, BevSpec())
    world = World(WorldConfig(suite.network, suite.poly, suite.step_length, seed, vehicles, pedestrians), route=route)
    times = {c: np.zeros(ticks) for c in COMPONENTS}
    try:
        ego = world.insert_ego(route, controlled=True)
        criteria = Criteria(route, smap)
        tracker = RouteTracker(route)
        controller = Controller()
        history: deque[Snapshot] = deque(maxlen=21)
        for i in range(ticks):
            t0 = time.perf_counter()
            snap = world.snapshot()
            t1 = time.perf_counter()
            criteria.update(snap)
            t2 = time.perf_counter()
            tracker.update(snap.ego)
            renderer.render(snap, tracker.route_ahead_world(), list(history))
            t3 = time.perf_counter()
            plan = waypoints_along(tracker.route_ahead(snap.ego), SPEED_MPS)  # the "planner", untimed
            t4 = time.perf_counter()
            steer, accel = controller.step(plan, snap.ego, suite.step_length)
            ego = bicycle_step(snap.ego, steer, accel, suite.step_length)
            world.apply_ego(ego)
            t5 = time.perf_counter()
            world.step()
            t6 = time.perf_counter()
            history.append(snap)
            for name, dt in zip(COMPONENTS, (t6 - t5, t1 - t0, t3 - t2, t2 - t1, t5 - t4, (t6 - t0) - (t4 - t3))):
                times[name][i] = dt * 1e3
            if criteria.termination is not None:
                times = {k: v[: i + 1] for k, v in times.items()}
                break
    finally:
        world.close()
    return times


def bench_ipc(calls: int) -> np.ndarray:
    """Planner-process round trip minus the child's compute [ms], with a full-size BEV."""
    from harness.api import Observation, RouteInfo
    from harness.run.planner.remote import RemotePolicy
    from harness.sense.bev import CHANNELS

    obs = Observation(np.zeros((14, 128, 128), np.uint8), CHANNELS, 5.0, np.array([20.0, 0.0], np.float32), 0,
                      np.stack([np.arange(64.0), np.zeros(64)], 1).astype(np.float32), 0.0)
    info = RouteInfo("bench", "bench", obs.route_ahead, np.zeros(64, np.int8), 64.0, 0)
    ts = np.zeros(calls)
    with RemotePolicy("constant-velocity") as policy:
        policy.reset(info)
        for _ in range(5):
            policy.plan(obs)
        policy.reset(info)
        for i in range(calls):
            t0 = time.perf_counter()
            policy.plan(obs)
            ts[i] = (time.perf_counter() - t0) * 1e3
        compute = policy.stats().compute_ms_mean
    return ts - compute


def bench_planner_start(starts: int, spec: str) -> np.ndarray:
    """Wall time [ms] from constructing a RemotePolicy to its child's READY (policy built, weights loaded), then
    closing it, ``starts`` times in this process: the first start also starts the fork server (remote.planner_context),
    later ones fork from it, as every route after a worker's first does."""
    from harness.run.planner.remote import RemotePolicy

    ts = np.zeros(starts)
    for i in range(starts):
        t0 = time.perf_counter()
        policy = RemotePolicy(spec)
        ts[i] = (time.perf_counter() - t0) * 1e3
        policy.close()
    return ts


def bench_closed_loop(routes: str, route_id: str, futurex_weights: Path | None = None,
                      ltf_weights: Path | None = None) -> list[dict[str, object]]:
    """Real-time factor (sim s per wall s) of each policy on one route, the policy in the simulation's process
    (one core: the "per core" figure; ``run`` adds the planner process's round trip, planner_ipc_round_trip);
    FutureX and ltf on the given checkpoints, else their default weights."""
    from harness.run.jobs import RouteJob, execute_job
    from harness.suite import resolve_suite_path
    from policies.futurex.policy import default_weights

    fx = futurex_weights or default_weights("futurex", 2)
    ltf = ltf_weights or default_weights("ltf")
    cases: list[tuple[str, str, tuple[tuple[str, str], ...]]] = [("autopilot", "auto", ())]
    if ltf.is_file():
        cases.append(("ltf", "instant", (("weights", str(ltf)),) if ltf_weights else ()))
    if fx.is_file():
        kw = (("weights", str(fx)),) if futurex_weights else ()
        cases += [("futurex", mode, kw) for mode in ("instant", "thinking", "auto")]
    rows: list[dict[str, object]] = []
    for policy, mode, kwargs in cases:
        res = execute_job(RouteJob(str(resolve_suite_path(routes)), route_id, 0, policy, mode, "longest6",
                                   policy_kwargs=kwargs))
        r = res.row
        rows.append({"policy": policy, "mode": mode, "status": r.status, "sim_s": round(r.sim_time_s, 1),
                     "wall_s": round(r.wall_time_s, 2), "realtime_factor": round(r.realtime_factor, 1),
                     "planner_ms_mean": round(r.planner_ms_mean, 2),
                     "think_ratio": round(r.think_ratio, 3) if np.isfinite(r.think_ratio) else float("nan")})
    return rows


def _peak_rss_mb() -> tuple[float, float]:
    """(this process, largest finished child) peak RSS [MB] (Linux ru_maxrss is in kB)."""
    import resource

    return (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
            resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0)


def _episode_tick_row(times: dict[str, np.ndarray], plan_every: int) -> dict[str, object]:
    """Mean tick [ms] as an episode runs it: the BEV only on every ``plan_every``-th tick (its median column holds
    the mean, its p95 the tick_total p95 of the ticks that render)."""
    total = times["tick_total"]  # [N] [ms] BEV included on every tick
    renders = np.arange(len(total)) % max(plan_every, 1) == 0  # [N] ticks on which the planner is asked
    episode = total - np.where(renders, 0.0, times["bev"])  # [N] [ms]
    return {"component": EPISODE_TICK, "median_ms": round(float(episode.mean()), 4),
            "p95_ms": round(float(np.percentile(total[renders], 95)), 4)}


def _stats_row(name: str, ms: np.ndarray) -> dict[str, object]:
    return {"component": name, "median_ms": round(float(np.median(ms)), 4), "p95_ms": round(float(np.percentile(ms, 95)), 4)}


def main(args: argparse.Namespace) -> int:
    import cv2

    cv2.setNumThreads(1)
    routes = args.routes or DEFAULT_SUITE
    info = _machine()
    print(f"futurex-sumo bench on {info['cpu']} ({info['cores']} cores), commit {info['commit']}")
    times = bench_ticks(routes, args.ticks, args.vehicles, args.pedestrians)
    print(f"suite {routes}, {args.vehicles} background vehicles, {args.pedestrians} pedestrians, "
          f"{len(times['tick_total'])} ticks")
    rows = [_stats_row(name, times[name]) for name in COMPONENTS]
    plan_every = load_suite(routes).plan_every
    episode_tick = _episode_tick_row(times, plan_every)
    rows.append(episode_tick)
    if not args.ticks_only:
        from policies.futurex.latency import forward_latency_ms  # torch, only for this part

        fx = {2: args.futurex_weights} if args.futurex_weights else None
        rows += [_stats_row(k, v) for k, v in forward_latency_ms(args.calls, fx).items()]
        # before any other planner of this process: the first start also starts the fork server
        cv_starts = bench_planner_start(args.starts + 1, "constant-velocity")
        rows.append(_stats_row("planner_start_first", cv_starts[:1]))
        rows.append(_stats_row("planner_start_constant_velocity", cv_starts[1:]))
        rows.append(_stats_row("planner_start_futurex", bench_planner_start(args.starts, "futurex")))
        rows.append(_stats_row("planner_ipc_round_trip", bench_ipc(args.calls)))
    print(f"{'component':<24} {'median ms':>10} {'p95 ms':>8}")
    for r in rows:
        print(f"{r['component']:<24} {r['median_ms']:>10.3f} {r['p95_ms']:>8.3f}")
    rtf = 0.05e3 / float(np.median(times["tick_total"]))
    print(f"harness real-time factor without planner: {rtf:.1f}x (20 Hz ticks, BEV every tick, one core); "
          f"{0.05e3 / float(episode_tick['median_ms']):.1f}x with the BEV every {plan_every} ticks as an "  # type: ignore[arg-type]
          "episode renders it")
    scaling: list[dict[str, object]] = []
    loop: list[dict[str, object]] = []
    if not args.ticks_only:
        print(f"{'vehicles':>8} {'pedestrians':>11} {'tick median ms':>15}")
        for n in (50, 100, 200, 400):
            t = bench_ticks(routes, max(args.ticks // 4, 200), n, int(0.6 * n))["tick_total"]
            scaling.append({"vehicles": n, "pedestrians": int(0.6 * n), "tick_median_ms": round(float(np.median(t)), 4)})
            print(f"{n:>8} {int(0.6 * n):>11} {float(np.median(t)):>15.3f}")
        loop = bench_closed_loop(args.loop_routes, args.loop_route_id, args.futurex_weights, args.ltf_weights)
        print(f"closed loop on {args.loop_routes}/{args.loop_route_id} (one core, the policy in the simulation's process):")
        print(f"{'policy':<10} {'mode':<9} {'RTF':>6} {'planner ms':>10} {'think %':>8}  status")
        for r in loop:
            think = float(r["think_ratio"])  # type: ignore[arg-type]
            planner = float(r["planner_ms_mean"])  # type: ignore[arg-type]
            print(f"{r['policy']!s:<10} {r['mode']!s:<9} {r['realtime_factor']!s:>6} "
                  f"{planner if np.isfinite(planner) else '-'!s:>10} "
                  f"{f'{100 * think:.1f}' if np.isfinite(think) else '-':>8}  {r['status']}")
        sim_mb, child_mb = _peak_rss_mb()
        print(f"peak RSS: simulation worker {sim_mb:.0f} MB, planner process {child_mb:.0f} MB")
        rows.append({"component": "peak_rss_sim_worker_mb", "median_ms": round(sim_mb, 1), "p95_ms": ""})
        rows.append({"component": "peak_rss_planner_mb", "median_ms": round(child_mb, 1), "p95_ms": ""})
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        _write_csv(args.out / "components.csv", [r | info for r in rows])
        if scaling:
            _write_csv(args.out / "scaling.csv", scaling)
        if loop:
            _write_csv(args.out / "closed_loop.csv", loop)
        print(f"wrote {args.out}/components.csv scaling.csv closed_loop.csv")
    return 0


def _write_csv(path: Path, rows: list[dict[str, object]]) -> None:
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
