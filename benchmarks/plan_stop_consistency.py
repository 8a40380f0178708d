"""Does a plan that means stop make the controller stop? The controller's reading of plans, on expert labels and
on a model's plans for the same frames (issue 13, item 4).

    python benchmarks/plan_stop_consistency.py --cache DATA_ROOT/dataset_<key>.npz \
        [--weights policies/futurex/weights/futurex_k2_dagger2.pt,policies/futurex/weights/ltf_dagger2.pt] \
        [--frames 600] [--out results/diagnosis/plan_stop_consistency.md]

The controller (harness.act.control) turns a plan into a target speed ||w1 − w0|| / 0.5 s (TransFuser) and
brakes fully below 0.4 m/s. For four kinds of frames of a training cache (``futurex-sumo train`` renders it
beside the episodes), it reports the target speed the controller would read from the expert's own future (the
label) and from each model's plan (w_ref for FutureX, w for LTF), and the share of frames the controller would
answer with a stop request:

- the expert stands and stays standing for the whole 4 s horizon;
- the expert stands and starts within 1 s (w1 more than 0.5 m ahead);
- the expert drives at >= 2 m/s;
- the expert drives at >= 2 m/s and brakes (label target speed below half its speed).

A benchmark, not a test: it needs a collected dataset and the shipped weights.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from harness.act.control import BRAKE_SPEED_MPS, PLAN_DT_S

MOVING_MPS = 2.0  # [m/s] "driving"
STANDING_MPS = 0.1  # [m/s] "standing"


def target_speeds(w: np.ndarray) -> np.ndarray:
    """The controller's target speed [m/s] of plans w [N, T, 3]: ||w1 − w0|| / plan_dt."""
    return np.linalg.norm(w[:, 1, :2] - w[:, 0, :2], axis=1) / PLAN_DT_S


def frame_kinds(labels: np.ndarray, speed: np.ndarray) -> dict[str, np.ndarray]:
    """bool [N] masks of the four frame kinds (labels [N, T, 3] in the ego frame, speed [N] [m/s])."""
    label_v = target_speeds(labels)
    standing = speed < STANDING_MPS
    return {
        "stands, stays standing 4 s": standing & (labels[:, -1, 0] < 0.5),
        "stands, starts within 1 s": standing & (labels[:, 1, 0] > 0.5),
        "drives >= 2 m/s": speed >= MOVING_MPS,
        "drives >= 2 m/s, brakes": (speed >= MOVING_MPS) & (label_v < 0.5 * speed),
    }


def plans(weights: Path, cache: np.lib.npyio.NpzFile, idx: np.ndarray) -> np.ndarray:
    """The model's driven plan [n, T, 3] (w_ref for FutureX in thinking mode, w for LTF) on frames ``idx``."""
    import torch

    from policies.futurex.data import unpack_bev
    from policies.futurex.policy import load_checkpoint

    torch.set_num_threads(1)
    model, cfg, _ = load_checkpoint(weights)
    out = []
    for a in range(0, len(idx), 64):
        i = idx[a:a + 64]
        with torch.no_grad():
            o = model(torch.from_numpy(unpack_bev(cache["bev"][i], cfg.bev_channels)), torch.from_numpy(cache["speed"][i]),
                      torch.from_numpy(cache["tp"][i]), torch.from_numpy(cache["cmd"][i]),
                      mode="thinking" if cfg.world_model else "instant")
        out.append((o.w_ref if o.w_ref is not None else o.w).numpy())
    return np.concatenate(out)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cache", type=Path, required=True, help="a training cache dataset_<key>.npz")
    p.add_argument("--weights", default="policies/futurex/weights/futurex_k2_dagger2.pt,"
                                        "policies/futurex/weights/ltf_dagger2.pt")
    p.add_argument("--frames", type=int, default=600, help="frames drawn per kind")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, default=None, help="write the table as Markdown here")
    args = p.parse_args()
    cache = np.load(args.cache)
    labels, speed = cache["lab"], cache["speed"]  # [N, T, 3], [N]
    rng = np.random.default_rng(args.seed)
    lines = [f"Cache `{args.cache.name}` ({len(speed)} frames); stop request = target < {BRAKE_SPEED_MPS} m/s.\n",
             "| frames | n | source | target m/s p10 / p50 / p90 | stop request |", "|---|---|---|---|---|"]
    for kind, mask in frame_kinds(labels, speed).items():
        pool = np.flatnonzero(mask)
        idx = np.sort(rng.choice(pool, min(args.frames, len(pool)), replace=False))
        sources = [("expert label", labels[idx])]
        sources += [(Path(w).stem, plans(Path(w), cache, idx)) for w in args.weights.split(",") if w]
        for name, w in sources:
            v = target_speeds(w)
            pct = " / ".join(f"{x:.2f}" for x in np.percentile(v, [10, 50, 90]))
            lines.append(f"| {kind} | {len(idx)} | {name} | {pct} | {100 * np.mean(v < BRAKE_SPEED_MPS):.0f} % |")
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
