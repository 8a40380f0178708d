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

from harness.bev import BevRenderer, BevSpec
from harness.control import Controller, bicycle_step
from harness.criteria import Criteria
from harness.observation import RouteTracker
from harness.records import Snapshot
from harness.suite import load_suite
from harness.sumo.netmap import load_static_map
from harness.sumo.routing import resolve_route

DEFAULT_SUITE = "town05_like"
COMPONENTS = ("sim_step", "snapshot", "bev", "criteria", "control", "tick_total")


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


def bench_command(args: argparse.Namespace) -> int:
    import cv2

    cv2.setNumThreads(1)
    routes = args.routes or DEFAULT_SUITE
    times = bench_ticks(routes, args.ticks, args.vehicles, args.pedestrians)
    info = _machine()
    print(f"futurex-sumo bench on {info['cpu']} ({info['cores']} cores), commit {info['commit']}")
    print(f"suite {routes}, {args.vehicles} background vehicles, {args.pedestrians} pedestrians, "
          f"{len(times['tick_total'])} ticks")
    print(f"{'component':<12} {'median ms':>10} {'p95 ms':>8}")
    rows = []
    for name in COMPONENTS:
        med, p95 = float(np.median(times[name])), float(np.percentile(times[name], 95))
        rows.append({"component": name, "median_ms": round(med, 4), "p95_ms": round(p95, 4)})
        print(f"{name:<12} {med:>10.3f} {p95:>8.3f}")
    rtf = 0.05e3 / float(np.median(times["tick_total"]))
    print(f"harness real-time factor without planner: {rtf:.1f}x (20 Hz ticks, one core)")
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        with args.out.open("w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=["component", "median_ms", "p95_ms", *info])
            w.writeheader()
            for r in rows:
                w.writerow(r | info)
    return 0
