"""Closed-loop diagnosis: what surrounds the ego while it stands? (issue 13, Instant's blocks on town05_like)

    python benchmarks/block_trace.py --routes town05_like --route-id town05_like_01 --seed 0 --policy futurex \
        --mode instant --at 100,108,133,201,280 [--ahead 16] [--side 4]

Runs one route in-process (no planner process, the same plans), keeping every snapshot, then prints the row's
status, DS and RC (compare them with the recorded row), every counted event, and at each time of ``--at``: the ego's
speed, heading and the SUMO lane it is mapped to (a lane of the reverse edge means it drives against traffic), the
link ahead (its junction and signal state; 'm' is a minor link that yields), and every vehicle, pedestrian and
obstacle whose centre lies within ``--ahead`` m before and 6 m behind the ego, and within ``--side`` m to each side,
in the ego frame (x forward, y left; the heading difference: about 180° is an oncoming actor).
"""

from __future__ import annotations

import argparse
import math

import numpy as np

from harness.commands.args import policy_arg
from harness.geometry import world_to_ego, wrap_angle
from harness.records import Snapshot
from harness.run.jobs import RouteJob, execute_job
from harness.suite import resolve_suite_path

BEHIND_M = 6.0  # [m] how far behind the ego's centre actors are listed


def nearby(snap: Snapshot, ahead_m: float, side_m: float) -> list[str]:
    """One line per actor near the ego at ``snap`` (ego frame [m], heading difference [deg], speed [m/s])."""
    e = snap.ego
    lines = []
    for name in ("vehicles", "pedestrians", "obstacles"):
        boxes = getattr(snap, name)
        if not len(boxes):
            continue
        rel = world_to_ego(boxes.xy, e.x, e.y, e.yaw)  # [N, 2] ego frame [m]
        near = (rel[:, 0] > -BEHIND_M) & (rel[:, 0] < ahead_m) & (np.abs(rel[:, 1]) < side_m)
        for i in np.flatnonzero(near):
            dyaw = math.degrees(wrap_angle(float(boxes.yaw[i]) - e.yaw))
            lines.append(f"    {name:<11} {boxes.ids[i]:<14} x {rel[i, 0]:6.2f}  y {rel[i, 1]:6.2f}  "
                         f"dyaw {dyaw:6.1f}  v {boxes.speed[i]:.2f}")
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--routes", default="town05_like")
    ap.add_argument("--route-id", required=True)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--policy", default="futurex")
    ap.add_argument("--mode", default="instant")
    ap.add_argument("--policy-arg", action="append", type=policy_arg, default=[], metavar="KEY=VALUE")
    ap.add_argument("--at", required=True, help="comma-separated sim times [s]")
    ap.add_argument("--ahead", type=float, default=16.0, help="[m] list actors up to this far ahead")
    ap.add_argument("--side", type=float, default=4.0, help="[m] ... and this far to each side")
    args = ap.parse_args()
    times_of_interest = [float(t) for t in args.at.split(",")]
    job = RouteJob(str(resolve_suite_path(args.routes)), args.route_id, args.seed, args.policy, args.mode,
                   "longest6", policy_kwargs=tuple(args.policy_arg), keep_snapshots=True)
    res = execute_job(job)
    assert res.log is not None
    print(f"{args.route_id} seed {args.seed}: {res.row.status}, DS {res.row.DS:.2f}, RC {res.row.RC:.2f}")
    for ev in res.events:
        print(f"  event {ev.kind} at {ev.t:.2f} s {ev.actor_id}")
    snaps = res.log.snapshots
    times = np.array([s.t for s in snaps])  # [S] [s]
    for t in times_of_interest:
        s = snaps[int(np.argmin(np.abs(times - t)))]
        print(f"t={s.t:.2f} s: ego v {s.ego.speed:.2f} m/s, heading {math.degrees(s.ego.yaw):.1f} deg, "
              f"lane {s.ego_lane or '-'}, link ahead {s.link_ahead}")
        print("\n".join(nearby(s, args.ahead, args.side)) or "    (nobody near)")


if __name__ == "__main__":
    main()
