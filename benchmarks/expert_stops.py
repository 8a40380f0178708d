"""Does every expert stop have a visible cause in the BEV? (issue 13, item 3)

    python benchmarks/expert_stops.py --routes networks/train_town01_like.yaml,networks/town05_like.yaml \
        --seeds 0 --label after --out results/expert_stops

Runs the autopilot (through ``run.jobs.execute_job``, keeping snapshots) on every route of the given
suites, and on every ``--every``-th tick (10 = 0.5 s, the collector's sampling) that is a *stop frame*
renders the BEV and asks ``harness.sense.visible_cause.find_visible_cause`` why it stands. A stop frame:

- the ego's speed is below ``STOP_SPEED_MPS`` while the route is not finished (the route tracker is more
  than ``END_MARGIN_POINTS`` m from its end) and the ego has moved since its start (the first ticks of
  a standing start are not stops), or
- the autopilot's guard (``harness.sumo.guard.autopilot_hazard``, re-evaluated on the snapshot with the
  same route ahead the world gives it) commands a stop.

Writes ``<out>/stops_<label>.csv`` (one row per stop frame), appends one line per suite to
``<out>/summary.csv``, and saves up to ``--pngs`` BEVs of stops with no visible cause for inspection.
"""

from __future__ import annotations

import argparse
import csv
import time
from pathlib import Path

import numpy as np

from harness.geometry import world_to_ego
from harness.run.jobs import RouteJob, _map_and_renderer, _route, _suite, execute_job
from harness.sense.bev import HISTORY_OFFSETS_S, save_bev_png
from harness.sense.observation import RouteTracker
from harness.sense.visible_cause import NO_CAUSE, find_visible_cause
from harness.sumo.guard import autopilot_hazard

STOP_SPEED_MPS = 0.1  # [m/s] below this the ego stands
END_MARGIN_POINTS = 5  # [route points = m] closer than this to the route's end: finished
MOVED_SPEED_MPS = 0.5  # [m/s] the ego has started once it went this fast
GUARD_PATH_POINTS = 61  # route points the world's guard watches (world.GUARD_PATH_M + 1)
SCRIPTED_PREFIXES = ("scn_ped", "scn_runner", "scn_cross")  # world.py: scenario persons + crossing cars
FIELDS = ("label", "suite", "route_id", "seed", "t", "speed", "guard_hold", "cause", "distance_m")


def stop_frames(job: RouteJob, every: int) -> tuple[list[dict[str, object]], list[tuple[str, np.ndarray]], dict]:
    """Run one route; (one dict per stop frame, [(name, bev)] of frames without a cause, the route's row)."""
    result = execute_job(job)
    log = result.log
    assert log is not None
    suite = _suite(job.suite_path)
    route = _route(job.suite_path, job.route_id)
    _smap, renderer = _map_and_renderer(str(suite.network), str(suite.poly) if suite.poly else None)
    tracker, guard_tracker = RouteTracker(route), RouteTracker(route)
    snaps = log.snapshots
    rows: list[dict[str, object]] = []
    unexplained: list[tuple[str, np.ndarray]] = []
    moved = False
    steps = max(1, int(round(HISTORY_OFFSETS_S[-1] / suite.step_length))) + 1  # history the BEV needs
    for i, snap in enumerate(snaps):
        tracker.update(snap.ego)
        moved = moved or snap.ego.speed >= MOVED_SPEED_MPS
        if i % every:
            continue
        guard_tracker.index = tracker.index
        path = route.points[tracker.index: tracker.index + GUARD_PATH_POINTS]  # [P, 2] world [m]
        scripted = {a for a in snap.pedestrians.ids + snap.vehicles.ids if a.startswith(SCRIPTED_PREFIXES)}
        hold = autopilot_hazard(snap.ego, snap.pedestrians, scripted, snap.obstacles, snap.vehicles, path,
                                in_junction=snap.ego_lane.startswith(":"),
                                junction_end_m=None if snap.link_ahead is None else snap.link_ahead.dist)  # snapshots lack the internal lane's length: a little short of the world's
        finished = tracker.index >= len(route.points) - END_MARGIN_POINTS
        standing = snap.ego.speed < STOP_SPEED_MPS and moved and not finished
        if not (standing or hold):
            continue
        history = snaps[max(0, i - steps * 2): i]
        ahead = tracker.route_ahead_world()  # [M, 2] world [m]
        bev = renderer.render(snap, ahead, history)  # uint8 [C, H, W]
        route_ego = world_to_ego(ahead, snap.ego.x, snap.ego.y, snap.ego.yaw)  # [M, 2] ego frame [m]
        cause = find_visible_cause(bev, renderer.spec, snap.ego.speed, route_ego, snap.ego.length)
        rows.append({"suite": suite.name, "route_id": job.route_id, "seed": job.seed, "t": round(snap.t, 2),
                     "speed": round(snap.ego.speed, 3), "guard_hold": int(hold), "cause": cause.cause,
                     "distance_m": round(cause.distance_m, 2)})
        if cause.cause == NO_CAUSE:
            unexplained.append((f"{job.route_id}_s{job.seed}_t{snap.t:07.2f}", bev))
    r = result.row
    info = {"DS": r.DS, "collisions": r.collisions_pedestrian + r.collisions_vehicle + r.collisions_layout}
    return rows, unexplained, info


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--routes", default="networks/train_town01_like.yaml,networks/town05_like.yaml")
    p.add_argument("--seeds", default="0")
    p.add_argument("--every", type=int, default=10, help="[ticks] evaluate every n-th tick (10 = 0.5 s)")
    p.add_argument("--label", default="after", help="names this measurement (before / after)")
    p.add_argument("--out", type=Path, default=Path("results/expert_stops"))
    p.add_argument("--pngs", type=int, default=8, help="BEVs of unexplained stops saved (at most)")
    p.add_argument("--max-routes", type=int, default=0, help="per suite; 0 = all")
    args = p.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    seeds = [int(s) for s in args.seeds.split(",")]
    all_rows: list[dict[str, object]] = []
    pngs = 0
    summary = []
    for suite_path in args.routes.split(","):
        suite = _suite(str(Path(suite_path).resolve()))
        routes = suite.routes[: args.max_routes or None]
        n_before, ds, coll = len(all_rows), [], 0
        for spec in routes:
            for seed in seeds:
                t0 = time.perf_counter()
                job = RouteJob(str(Path(suite_path).resolve()), spec.id, seed, "autopilot", "auto", "longest6",
                               keep_snapshots=True)
                rows, unexplained, info = stop_frames(job, args.every)
                for row in rows:
                    row["label"] = args.label
                all_rows += rows
                ds.append(float(info["DS"]))
                coll += int(info["collisions"])
                for name, bev in unexplained[: max(0, args.pngs - pngs)]:
                    save_bev_png(args.out / f"{args.label}_{name}.png", bev)
                    pngs += 1
                none = sum(r["cause"] == NO_CAUSE for r in rows)
                print(f"{spec.id} seed {seed}: DS {info['DS']:.1f}, {len(rows)} stop frames, {none} without a "
                      f"visible cause ({time.perf_counter() - t0:.0f} s)", flush=True)
        suite_rows = all_rows[n_before:]
        none = sum(r["cause"] == NO_CAUSE for r in suite_rows)
        summary.append({"label": args.label, "suite": suite.name, "seeds": args.seeds, "routes": len(routes),
                        "stop_frames": len(suite_rows), "no_visible_cause": none,
                        "share_no_cause": round(none / max(len(suite_rows), 1), 4),
                        "guard_hold_frames": sum(int(r["guard_hold"]) for r in suite_rows),
                        "guard_hold_no_cause": sum(int(r["guard_hold"]) and r["cause"] == NO_CAUSE
                                                   for r in suite_rows),
                        "mean_DS": round(float(np.mean(ds)), 2), "collisions": coll})
        print(summary[-1], flush=True)
    with open(args.out / f"stops_{args.label}.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(all_rows)
    path = args.out / "summary.csv"
    new = not path.exists()
    with open(path, "a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(summary[0]))
        if new:
            w.writeheader()
        w.writerows(summary)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
