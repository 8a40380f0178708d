"""Where and how a recorded route run leaves its lane: the ego's signed offset from the route centreline and
the plan's early waypoints, tick by tick.

    python benchmarks/lane_offset_trace.py RUN_DIR --route-id ID --seed S [--suite PATH] [--window 5] \
        [--threshold 0.8] [--plans T0:T1]

It re-runs the route run as ``futurex-sumo replay`` does: the row's policy, kwargs, mode, scoring, latency and
seed, the whole route, the policy in this process. It prints the recorded and the replayed DS and metres
outside the route lanes, so a replay that differs shows at once. Then, per ``--window`` seconds, it prints
the ego's mean, min and max lateral offset from the route centreline (metres, + = left) and its speed. Turns
and the windows that pass ``--threshold`` are marked. With ``--plans T0:T1`` it prints, every 0.5 s in that
span, the lateral y of the first four waypoints of the plan the ego drove (w_ref when thinking) and of the
initial plan w (ego frame, + = left). This is how results/diagnosis/futurex_all_oncoming_lane.md found
FutureX-All under-steering in right turns.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from harness.commands.replay import build_job, find_row, suite_path_for
from harness.run.jobs import execute_job


def lateral_offsets(track: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(offset [N] m, + = left of the route's direction; index [N] of the nearest route point), for ego
    positions track [N, 2] along a route polyline points [M, 2] at 1 m, searched near the last match."""
    tangent = np.gradient(points, axis=0)  # [M, 2]
    tangent /= np.maximum(np.linalg.norm(tangent, axis=1, keepdims=True), 1e-9)
    offsets, index = np.zeros(len(track)), np.zeros(len(track), np.int64)
    hint = 0
    for n, (x, y) in enumerate(track):
        lo, hi = max(0, hint - 30), min(len(points), hint + 60)
        i = lo + int(np.hypot(points[lo:hi, 0] - x, points[lo:hi, 1] - y).argmin())
        d = np.array([x, y]) - points[i]
        offsets[n] = tangent[i, 0] * d[1] - tangent[i, 1] * d[0]
        index[n] = hint = i
    return offsets, index


def heading_change_deg(points: np.ndarray, i: int, span: int = 15) -> float:
    """Signed heading change [deg] of the route over ±``span`` m around point i (+ = left turn)."""
    a, b = points[max(i - span, 0)], points[max(i - span + 2, 1)]
    c, d = points[min(i + span - 2, len(points) - 2)], points[min(i + span, len(points) - 1)]
    h0, h1 = math.atan2(b[1] - a[1], b[0] - a[0]), math.atan2(d[1] - c[1], d[0] - c[0])
    return math.degrees((h1 - h0 + math.pi) % (2 * math.pi) - math.pi)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir", type=Path)
    p.add_argument("--route-id", required=True)
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--suite", default=None, help="suite YAML of the run (default: the row's, as replay finds it)")
    p.add_argument("--window", type=float, default=5.0, help="[s] summary window")
    p.add_argument("--threshold", type=float, default=0.8, help="[m] |offset| that marks a window")
    p.add_argument("--plans", default=None, metavar="T0:T1", help="[s] print the plans in this span")
    args = p.parse_args()
    row = find_row(args.run_dir, args.route_id, args.seed)
    res = execute_job(build_job(row, suite_path_for(row, args.suite)))
    log = res.log
    assert log is not None
    print(f"recorded DS {row.DS:.2f}, outside lanes {row.outside_route_lanes_m:.0f} m; "
          f"replayed DS {res.row.DS:.2f}, {res.row.outside_route_lanes_m:.0f} m")
    track = np.array(log.ego_track)  # [N, 5] t, x, y, yaw, v
    offsets, index = lateral_offsets(track[:, 1:3], log.route.points)
    print(f"ticks {len(track)}: mean offset {offsets.mean():+.2f} m, |offset| > {args.threshold} m on "
          f"{(np.abs(offsets) > args.threshold).mean():.1%} of ticks")
    per = max(1, int(round(args.window / (track[1, 0] - track[0, 0])))) if len(track) > 1 else 1
    for s in range(0, len(track), per):
        w = slice(s, s + per)
        turn = heading_change_deg(log.route.points, int(index[s]))
        mark = (" <" if np.abs(offsets[w]).max() > args.threshold else "") + (
            f" turn {'left' if turn > 0 else 'right'} {abs(turn):.0f}°" if abs(turn) > 30 else "")
        print(f"t {track[s, 0]:6.1f} s  route m {index[s]:5d}  xy ({track[s, 1]:7.1f}, {track[s, 2]:7.1f})  "
              f"v {track[w, 4].mean():4.1f}  offset mean {offsets[w].mean():+.2f} min {offsets[w].min():+.2f} "
              f"max {offsets[w].max():+.2f}{mark}")
    if args.plans:
        t0, t1 = (float(x) for x in args.plans.split(":"))
        for t, _, plan in log.frames:
            if t0 <= t <= t1 and abs(t * 2 - round(t * 2)) < 1e-6:
                init = plan.initial_waypoints if plan.initial_waypoints is not None else plan.waypoints
                print(f"t {t:6.1f} s  driven y {np.round(plan.waypoints[:4, 1], 2)}  initial w y "
                      f"{np.round(init[:4, 1], 2)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
