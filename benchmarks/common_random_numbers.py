"""Common random numbers: do two different policies on the same (suite, route, seed) meet the same world?

Runs one route run per policy with a World that records every background actor's position at fixed sim
times, then reports, per time, the share of background actors present in both runs and farther than
``--far`` metres from both egos whose positions agree within ``--tol`` metres. Actors near an ego may
legitimately differ (they react to it); agreement far away measures how well the world is decoupled from
the ego's behaviour (issue 12, item 1).

    python benchmarks/common_random_numbers.py --routes town01_like --route-id town01_like_00 --seeds 0,1 \
        --policies autopilot constant-velocity --out results/crn/agreement.csv
"""

from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path
from typing import Any

from harness.run.jobs import RouteJob, execute_job
from harness.suite import resolve_suite_path
from harness.sumo.world import World

SAMPLE_TIMES_S = (30.0, 60.0, 120.0)  # [s] since the ego's insertion


def recording_world(samples: dict[float, dict[str, tuple[float, float]]], ego_at: dict[float, tuple[float, float]]) -> Any:
    """A World factory whose worlds record background positions and the ego's at SAMPLE_TIMES_S."""

    class RecordingWorld(World):
        def step(self) -> None:
            super().step()
            if self._route is None:  # warm-up before the ego exists
                return
            for t in SAMPLE_TIMES_S:
                if t not in samples and self.time >= t - 1e-9:
                    samples[t] = self.background_positions()
                    ego = self._ego if self.controlled else self._read_ego()
                    assert ego is not None
                    ego_at[t] = (ego.x, ego.y)

    return RecordingWorld


def run_recorded(suite: str, route_id: str, seed: int, policy: str, mode: str) -> tuple[dict, dict, float]:
    samples: dict[float, dict[str, tuple[float, float]]] = {}
    ego_at: dict[float, tuple[float, float]] = {}
    job = RouteJob(str(resolve_suite_path(suite)), route_id, seed, policy, mode, "longest6", planner_process=True,
                   planner_timeout_s=30.0)
    res = execute_job(job, world_factory=recording_world(samples, ego_at))
    return samples, ego_at, float(res.row.DS)


def agreement(a: dict[str, tuple[float, float]], b: dict[str, tuple[float, float]], ego_a: tuple[float, float],
              ego_b: tuple[float, float], far_m: float, tol_m: float) -> tuple[int, int]:
    """(actors agreeing within tol, actors compared): present in both, > far_m from both egos in both runs."""
    same = n = 0
    for k in sorted(set(a) & set(b)):
        pa, pb = a[k], b[k]
        if min(math.dist(pa, ego_a), math.dist(pa, ego_b), math.dist(pb, ego_a), math.dist(pb, ego_b)) <= far_m:
            continue
        n += 1
        same += math.dist(pa, pb) <= tol_m
    return same, n


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--routes", default="town01_like")
    ap.add_argument("--route-id", default="town01_like_00")
    ap.add_argument("--seeds", default="0,1")
    ap.add_argument("--policies", nargs=2, default=["autopilot", "constant-velocity"], metavar=("A", "B"),
                    help="two policies, each NAME or NAME:MODE (e.g. futurex:auto)")
    ap.add_argument("--far", type=float, default=50.0, help="[m] only actors farther than this from both egos")
    ap.add_argument("--tol", type=float, default=0.1, help="[m] positions agreeing within this")
    ap.add_argument("--out", type=Path, default=None, help="CSV of the per-(seed, time) shares")
    args = ap.parse_args()
    rows = []
    for seed in (int(s) for s in args.seeds.split(",")):
        runs = []
        for spec in args.policies:
            policy, _, mode = spec.partition(":")
            runs.append(run_recorded(args.routes, args.route_id, seed, policy, mode or "auto"))
        (sa, ea, dsa), (sb, eb, dsb) = runs
        for t in SAMPLE_TIMES_S:
            if t not in sa or t not in sb:
                print(f"seed {seed} t={t:.0f}s: a run ended before this time")
                continue
            same, n = agreement(sa[t], sb[t], ea[t], eb[t], args.far, args.tol)
            share = same / n if n else math.nan
            rows.append({"seed": seed, "t_s": t, "agree": same, "compared": n, "share": share, "DS_a": dsa, "DS_b": dsb})
            print(f"seed {seed} t={t:5.0f}s: {same:4d}/{n:4d} far actors agree within {args.tol} m ({share:.1%}); "
                  f"DS {dsa:.1f} vs {dsb:.1f}")
    for t in SAMPLE_TIMES_S:
        sel = [r for r in rows if r["t_s"] == t]
        if sel:
            same, n = sum(r["agree"] for r in sel), sum(r["compared"] for r in sel)
            print(f"all seeds t={t:5.0f}s: {same}/{n} = {same / max(n, 1):.1%}")
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        with args.out.open("w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(rows[0]) if rows else ["seed"])
            w.writeheader()
            w.writerows(rows)
        print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
