"""Open-loop waypoint error of checkpoints on turning frames of networks no model was trained or tuned on.

    python benchmarks/open_loop_turns.py \
        --weights policies/futurex/weights/ltf_dagger2.pt,policies/futurex/weights/ltf2_dagger2.pt \
        [--nets 4] [--routes-per-net 3] [--seeds 0] [--net-seed-base 320] [--workers 2] \
        [--out results/diagnosis/open_loop_turns]

Why (issue 13): in closed loop on unseen networks the second generation (ltf2, and FutureX built on it) leaves
its route at sharp right turns onto multi-lane roads, where the first generation turns
(results/diagnosis/second_generation_sharp_right_turns.md). Closed loop mixes the cause with what follows it;
this measures the plan itself, on the expert's own states, frame by frame.

Steps: build ``--nets`` fresh netgenerate networks and suites (benchmarks/unseen_screen.py's writer, seeds
NET_SEED_BASE + k; the screen's are 300-302, so the default 320 is new), let the autopilot drive them
(``futurex-sumo collect``, snapshots every 0.5 s), render every frame as training does (no augmentation), and
run each checkpoint's π (ltf and FutureX: w; FutureX also w_ref, its Thinking answer) on every frame.

Frames are grouped by the expert's turn over the next 2 s (heading of pose 4, ``TURN_CLASSES``); per group and
checkpoint: frames, the mean signed lateral error of pose 4 (m, + = left of the expert), the mean |lateral
error| over poses 1-4 (what the controller steers by) and the mean L2 over all 8 poses. The paired difference of
the near |lateral error| of each checkpoint against the first has a 95 % interval from a two-stage bootstrap over
episodes (frames of one episode are not independent: harness.metrics.bootstrap, routes-sampled with the
episode as the group). Writes OUT/open_loop.csv and OUT/open_loop.md. A benchmark, not a test.
"""

from __future__ import annotations

import argparse
import csv
import math
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import torch
from unseen_screen import build_suites

from harness.metrics.bootstrap import bootstrap_mean
from policies.futurex.data import DataConfig, DatasetArrays, build_arrays, unpack_bev
from policies.futurex.policy import load_checkpoint

NEAR_POSES = 4  # poses 1..4 (0.5-2 s): what the controller's pure pursuit and speed read
# (name, lowest, highest) heading of the expert's pose 4 in the frame's ego frame [deg], + = left
TURN_CLASSES = (("sharp right", -180.0, -60.0), ("right", -60.0, -15.0), ("straight", -5.0, 5.0),
                ("left", 15.0, 60.0), ("sharp left", 60.0, 180.0))
BATCH = 64


def collect(suites: list[Path], seeds: str, workers: int, root: Path) -> None:
    for suite in suites:
        cmd = [sys.executable, "-m", "harness", "collect", "--routes", str(suite), "--seeds", seeds,
               "--workers", str(workers), "--out", str(root), "--quiet"]
        print(f"== collect {suite.stem} -> {root}", flush=True)
        subprocess.run(cmd, check=True)


def predict(weights: Path, data: DatasetArrays, idx: np.ndarray) -> dict[str, np.ndarray]:
    """{'w': float32 [n, T, 3], and for FutureX 'w_ref'} on frames ``idx`` (clean inputs)."""
    model, cfg, _ = load_checkpoint(weights)
    out: dict[str, list[np.ndarray]] = {"w": []}
    if cfg.world_model:
        out["w_ref"] = []
    c = data.clean
    with torch.inference_mode():
        for s in range(0, len(idx), BATCH):
            i = idx[s:s + BATCH]
            bev = torch.from_numpy(unpack_bev(c.bev[i], data.channels))  # uint8 [B, C, H, W]
            args = (bev, torch.from_numpy(c.speed[i]), torch.from_numpy(c.target_point[i]),
                    torch.from_numpy(c.command[i]))
            o = model(*args, "thinking" if cfg.world_model else "instant")
            out["w"].append(o.w.numpy())
            if cfg.world_model:
                assert o.w_ref is not None
                out["w_ref"].append(o.w_ref.numpy())
    return {k: np.concatenate(v) for k, v in out.items()}


def errors(pred: np.ndarray, label: np.ndarray) -> dict[str, np.ndarray]:
    """Per frame: signed lateral error of pose 4 [m], mean |lateral| over poses 1-4 [m], mean L2 over all [m]."""
    dy = pred[:, :, 1] - label[:, :, 1]  # [n, T]
    return {"dy4": dy[:, NEAR_POSES - 1], "near_abs_dy": np.abs(dy[:, :NEAR_POSES]).mean(axis=1),
            "l2": np.linalg.norm(pred[:, :, :2] - label[:, :, :2], axis=2).mean(axis=1)}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--weights", required=True, help="comma-separated .pt files (the first is the baseline)")
    p.add_argument("--nets", type=int, default=4)
    p.add_argument("--routes-per-net", type=int, default=3)
    p.add_argument("--seeds", default="0")
    p.add_argument("--length", type=float, default=600.0, help="[m] route length (at least)")
    p.add_argument("--net-seed-base", type=int, default=320)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--out", type=Path, default=Path("results/diagnosis/open_loop_turns"))
    args = p.parse_args()
    weights = [Path(w) for w in args.weights.split(",")]
    for w in weights:
        if not w.is_file():
            raise SystemExit(f"--weights: {w} does not exist")
    suites = build_suites(args.out / "networks", args.nets, args.routes_per_net, args.length, args.net_seed_base)
    root = args.out / "expert"
    collect(suites, args.seeds, args.workers, root)
    data = build_arrays(DataConfig(root=root, augment=False))
    idx = np.flatnonzero(data.valid)
    labels = data.labels_clean[idx]  # [n, T, 3]
    turn = np.degrees(labels[:, NEAR_POSES - 1, 2])  # [n] expert heading at 2 s
    episode = data.episode[idx]  # [n]
    rows: list[dict[str, Any]] = []
    lines: list[str] = []
    base_err: dict[str, np.ndarray] | None = None
    for w in weights:
        preds = predict(w, data, idx)
        for head, pred in preds.items():
            e = errors(pred, labels)
            base_err = base_err or e
            for name, lo, hi in (("all", -181.0, 181.0), *TURN_CLASSES):
                m = (turn >= lo) & (turn < hi)
                if not m.any():
                    continue
                diff = bootstrap_mean((e["near_abs_dy"] - base_err["near_abs_dy"])[m], episode[m],
                                      design="routes-sampled", seed=0)
                rows.append({"weights": w.stem, "head": head, "turn": name, "frames": int(m.sum()),
                             "episodes": len(set(episode[m])), "dy4_m": float(e["dy4"][m].mean()),
                             "near_abs_dy_m": float(e["near_abs_dy"][m].mean()), "l2_m": float(e["l2"][m].mean()),
                             "d_near_abs_dy_m": diff.estimate, "d_low": diff.low, "d_high": diff.high})
    order = {name: k for k, (name, _, _) in enumerate((("all", 0, 0), *TURN_CLASSES))}
    rows.sort(key=lambda r: order[str(r["turn"])])  # stable: weights in the given order within a turn
    args.out.mkdir(parents=True, exist_ok=True)
    with open(args.out / "open_loop.csv", "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=list(rows[0]))
        wr.writeheader()
        wr.writerows(rows)
    base = f"{weights[0].stem} w"
    lines += [f"Open-loop error on the autopilot's frames of {len(suites)} fresh networks (netgenerate seeds "
              f"{args.net_seed_base}..{args.net_seed_base + len(suites) - 1}), seeds {args.seeds}: "
              f"{len(idx)} frames, {len(set(episode))} episodes. Turn: the expert's heading at 2 s. dy4: signed "
              "lateral error of pose 4 (+ = left of the expert); near |dy|: mean over poses 1-4; L2: mean over "
              f"poses 1-8; Δ: near |dy| minus {base}'s, 95 % two-stage bootstrap over episodes.", "",
              "| turn | frames | weights | head | dy4 [m] | near \\|dy\\| [m] | L2 [m] | Δ near \\|dy\\| [m] |",
              "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        d = "" if (r["weights"], r["head"]) == (weights[0].stem, "w") else (
            f"{r['d_near_abs_dy_m']:+.2f} [{r['d_low']:+.2f}, {r['d_high']:+.2f}]"
            if math.isfinite(r["d_low"]) else f"{r['d_near_abs_dy_m']:+.2f}")
        lines.append(f"| {r['turn']} | {r['frames']} | {r['weights']} | {r['head']} | {r['dy4_m']:+.2f} | "
                     f"{r['near_abs_dy_m']:.2f} | {r['l2_m']:.2f} | {d} |")
    (args.out / "open_loop.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
