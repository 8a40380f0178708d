"""Closed-loop diagnosis: who hits whom? For every counted vehicle / pedestrian collision of a
route run, where was the other actor in the ego's frame, and how fast were both?

    python benchmarks/collision_geometry.py --routes town01_like --policy futurex --mode thinking \
        [--route-ids town01_like_00] [--seeds 0] [--policy-arg k=2] [--out FILE.csv]

Runs each route in-process (no planner process, same plans) keeping every snapshot, and classifies
each collision event by the other actor's centre in the ego frame at the event tick:
``front`` (the ego ran into it: x > half the ego's length and |y| < 1.5 m), ``rear`` (it ran into the
ego: x < -half the ego's length, |y| < 1.5 m) or ``side``. Prints one line per event and a count
per class; ``--out`` writes the events as CSV.
"""

from __future__ import annotations

import argparse
import csv
import math
from collections import Counter
from pathlib import Path

import numpy as np

from harness.commands.args import policy_arg
from harness.geometry import world_to_ego, wrap_angle
from harness.records import Snapshot
from harness.run.jobs import RouteJob, execute_job
from harness.suite import load_suite, resolve_suite_path

LANE_HALF_M = 1.5  # [m] |y| below this counts as in the ego's lane (front / rear)
KINDS = {"collisions_vehicle": "vehicles", "collisions_pedestrian": "pedestrians"}


def classify(snap: Snapshot, actor_id: str, boxes_name: str) -> dict[str, object] | None:
    """The actor's place relative to the ego at ``snap``, or None when it is not in the snapshot."""
    boxes = getattr(snap, boxes_name)
    if actor_id not in boxes.ids:
        return None
    i = boxes.ids.index(actor_id)
    e = snap.ego
    rel = world_to_ego(boxes.xy[i:i + 1], e.x, e.y, e.yaw)[0]  # [2] ego frame [m]
    half = 0.5 * e.length
    where = "side"
    if abs(rel[1]) < LANE_HALF_M:
        where = "front" if rel[0] > half else "rear" if rel[0] < -half else "side"
    dyaw = math.degrees(wrap_angle(float(boxes.yaw[i]) - e.yaw))
    return {"where": where, "x_m": round(float(rel[0]), 2), "y_m": round(float(rel[1]), 2),
            "rel_yaw_deg": round(dyaw, 1), "ego_speed": round(float(e.speed), 2),
            "other_speed": round(float(boxes.speed[i]), 2)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--routes", default="town01_like")
    ap.add_argument("--policy", default="futurex")
    ap.add_argument("--mode", default="thinking")
    ap.add_argument("--route-ids", default="", help="comma-separated (default: all routes of the suite)")
    ap.add_argument("--seeds", default="0")
    ap.add_argument("--policy-arg", action="append", type=policy_arg, default=[], metavar="KEY=VALUE")
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args()

    suite_path = str(resolve_suite_path(args.routes))
    suite = load_suite(suite_path)
    ids = [r for r in args.route_ids.split(",") if r] or [r.id for r in suite.routes]
    kwargs = tuple(args.policy_arg)
    rows: list[dict[str, object]] = []
    for seed in (int(s) for s in args.seeds.split(",")):
        for rid in ids:
            job = RouteJob(suite_path, rid, seed, args.policy, args.mode, "longest6",
                           policy_kwargs=kwargs, keep_snapshots=True)
            res = execute_job(job)
            assert res.log is not None
            times = np.array([s.t for s in res.log.snapshots])  # [S] [s]
            print(f"{rid} seed {seed}: {res.row.status}, DS {res.row.DS:.1f}, RC {res.row.RC:.1f}")
            for ev in res.events:
                if ev.kind not in KINDS:
                    continue
                k = int(np.argmin(np.abs(times - ev.t)))
                # the tick before the contact says best who was moving into whom
                info = classify(res.log.snapshots[max(k - 1, 0)], ev.actor_id, KINDS[ev.kind])
                row: dict[str, object] = {"route_id": rid, "seed": seed, "kind": ev.kind, "t": ev.t,
                                          "actor_id": ev.actor_id, **(info or {"where": "unknown"})}
                rows.append(row)
                print("   ", row)
    print("by class:", dict(Counter(f"{r['kind']}:{r['where']}" for r in rows)))
    if args.out is not None and rows:
        keys = list(dict.fromkeys(k for r in rows for k in r))
        with args.out.open("w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys)
            w.writeheader()
            w.writerows(rows)


if __name__ == "__main__":
    main()
