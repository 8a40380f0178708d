"""Offline imagination error of FutureX's latent world model (issue 13, item 1).

    .venv/bin/python benchmarks/imagination_error.py --weights policies/futurex/weights/futurex_k2_dagger2.pt \
        --data /tmp/fx_eval --out results/imagination [--max-frames 2000]

For every world-model segment k (K = 2: the +2 s and +4 s latents) it compares the rollout z^(k) with
the target ẑ^(k) = f(x_{t + k·N·0.5 s}), the model's own encoding of the real observation k·N frames
later (the target of L_lat), next to two baselines:

- ``copy_z0``: predict the current latent z^(0) = f(x_t);
- ``mean``: predict the mean target latent of the evaluated frames (a constant);
- ``shrunk_copy``: the best blend of the two, μ_ẑ + α·(z^(0) − μ_z0), with one scalar α per k fitted by
  least squares on the evaluated frames themselves (optimistic): what temporal autocorrelation alone
  explains. A world model that uses its plan must beat it, not only copy-z^(0).

Errors are normalised by the targets' total variance: nerr = mean_i ||p_i − ẑ_i||² / Σ_d Var(ẑ_d) over the
D = L·C latent entries, so the mean baseline scores exactly 1 and a collapsed latent (small variance)
cannot look good. Beside them: that total variance, the L1 of L_lat's scale (mean |p − ẑ| over L·C),
and effective ranks (exp of the entropy of the normalised singular values of the centred matrix), of
the flattened latent [N, L·C] and per token [N·L, C], for the targets and the rollout.

Conditioning. The model's rollout (``FutureX.think``) is conditioned on the segments of π's own plan w,
detached (``rollout_w``): that is what runs in Thinking mode. As a diagnostic the same W is also rolled
out on the expert's plan w_gt (``rollout_wgt``), the motion that produced the real future.

Subsets: ``all`` frames, ``moving`` (the expert advances ≥ 0.5 m over the label horizon), ``standing``
(the rest) and ``heldout_routes`` (routes of the validation split the checkpoint was trained with,
reproduced from its manifest over the bundled training suites; the other routes were trained on).
Frames are taken with a fixed stride over the valid frames of the dataset (no randomness).
Writes <out>/<weights stem>.csv and .md.
"""

from __future__ import annotations

import argparse
import csv
import glob
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from policies.futurex.data import DatasetArrays, root_cache
from policies.futurex.dataset import load_caches
from policies.futurex.model import FutureX
from policies.futurex.policy import load_checkpoint
from policies.futurex.train import Batcher

MOVING_PROGRESS_M = 0.5  # [m] expert's forward progress over the horizon that counts as "moving"


@dataclass
class Latents:
    """Everything the metric needs, float32 on the CPU (N frames, K segments, L tokens, C channels)."""

    z0: torch.Tensor  # [N, L, C] f(x_t)
    targets: torch.Tensor  # [K, N, L, C] f(x_{t + k·N})
    rollout_w: torch.Tensor  # [K, N, L, C] W rolled out on π's plan w (what the model does)
    rollout_wgt: torch.Tensor  # [K, N, L, C] W rolled out on the expert's plan w_gt (diagnostic)


@torch.no_grad()
def collect_latents(model: FutureX, data: DatasetArrays, idx: np.ndarray, batch_size: int = 64) -> Latents:
    """Encode frames ``idx`` and their K future frames; roll W out on w and on w_gt."""
    cfg = model.cfg
    batcher = Batcher(data, cfg.seg_len, cfg.segments, torch.device("cpu"))
    z0s, tgts, rws, rgts = [], [], [], []
    for a in range(0, len(idx), batch_size):
        b = batcher.batch(idx[a:a + batch_size], None)  # clean inputs, no augmentation
        z0 = model.encode(*b["x"])  # [B, L, C]
        w = model.policy(z0)  # [B, T, 3]
        z0s.append(z0)
        tgts.append(torch.stack([model.encode(*f) for f in b["future"]]))  # [K, B, L, C]
        rws.append(torch.stack(model.rollout(z0, w)))  # [K, B, L, C]
        rgts.append(torch.stack(model.rollout(z0, b["w_gt"])))  # [K, B, L, C]
    return Latents(torch.cat(z0s), torch.cat(tgts, 1), torch.cat(rws, 1), torch.cat(rgts, 1))


def effective_rank(x: torch.Tensor) -> float:
    """exp(entropy of the normalised singular values) of the centred rows of x [M, D]."""
    x = x.double()
    x = x - x.mean(dim=0, keepdim=True)  # [M, D]
    s = torch.linalg.svdvals(x)  # [min(M, D)]
    p = s / s.sum().clamp_min(1e-12)
    p = p[p > 0]
    return float(torch.exp(-(p * p.log()).sum()))


def total_variance(t: torch.Tensor) -> float:
    """Σ_d Var(t_d) over the flattened entries of t [N, ...] (population variance)."""
    return float(t.flatten(1).double().var(dim=0, unbiased=False).sum())


def nerr(pred: torch.Tensor, target: torch.Tensor, totvar: float) -> float:
    """mean_i ||pred_i − target_i||² / totvar; pred, target [N, L, C]."""
    return float((pred.double() - target.double()).flatten(1).pow(2).sum(1).mean()) / max(totvar, 1e-12)


def shrunk_copy(z0: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """μ_t + α·(z0 − μ_z0) [N, L, C], α the least-squares scalar; z0, target [N, L, C]."""
    z0c = z0.double() - z0.double().mean(0, keepdim=True)  # [N, L, C]
    tc = target.double() - target.double().mean(0, keepdim=True)  # [N, L, C]
    alpha = float((z0c * tc).sum() / (z0c * z0c).sum().clamp_min(1e-12))
    return (target.double().mean(0, keepdim=True) + alpha * z0c).float()


def l1(pred: torch.Tensor, target: torch.Tensor) -> float:
    """L_lat's per-segment term: mean |pred − target| over N × L × C."""
    return float((pred - target).abs().mean())


def segment_rows(lat: Latents, mask: np.ndarray, subset: str, seg_s: float,
                 max_rank_rows: int = 1500) -> list[dict[str, object]]:
    """One row per segment k of the frames in ``mask`` (bool [N])."""
    sel = torch.from_numpy(np.flatnonzero(mask))
    rows: list[dict[str, object]] = []
    if len(sel) < 2:
        return rows
    rank_sel = sel[:: max(1, math.ceil(len(sel) / max_rank_rows))]  # SVD cost: cap the rows
    z0 = lat.z0[sel]  # [n, L, C]
    for k in range(lat.targets.shape[0]):
        t = lat.targets[k, sel]  # [n, L, C]
        tv = total_variance(t)
        mean = t.mean(dim=0, keepdim=True).expand_as(t)  # [n, L, C]
        rw, rg = lat.rollout_w[k, sel], lat.rollout_wgt[k, sel]  # [n, L, C]
        e_copy = nerr(z0, t, tv)
        e_w = nerr(rw, t, tv)
        tr = lat.targets[k, rank_sel]  # [m, L, C]
        rr = lat.rollout_w[k, rank_sel]  # [m, L, C]
        rows.append({
            "subset": subset, "k": k + 1, "horizon_s": (k + 1) * seg_s, "frames": len(sel),
            "conditioned_on": "w (pi's plan, detached)",
            "nerr_rollout_w": e_w, "nerr_rollout_wgt": nerr(rg, t, tv), "nerr_copy_z0": e_copy,
            "nerr_mean": nerr(mean, t, tv), "nerr_shrunk_copy": nerr(shrunk_copy(z0, t), t, tv),
            "gain_vs_copy": 1.0 - e_w / max(e_copy, 1e-12),  # > 0.2 is issue 13's target
            "target_total_var": tv, "rollout_total_var": total_variance(rw), "z0_total_var": total_variance(z0),
            "l1_rollout_w": l1(rw, t), "l1_copy_z0": l1(z0, t), "l1_mean": l1(mean, t),
            "erank_target_flat": effective_rank(tr.flatten(1)), "erank_rollout_flat": effective_rank(rr.flatten(1)),
            "erank_target_token": effective_rank(tr.flatten(0, 1)),
            "erank_rollout_token": effective_rank(rr.flatten(0, 1)),
            "rank_rows": len(rank_sel),
        })
    return rows


def heldout_routes(manifest: dict, suites: list[str]) -> set[str]:
    """The validation routes of the checkpoint's training (split_by_route over every route of ``suites``)."""
    from harness.suite import load_suite

    tc = manifest.get("train_config", {})
    keys = sorted({f"{s.name}/{r.id}" for p in suites for s in [load_suite(p)] for r in s.routes})
    rng = np.random.default_rng(int(tc.get("seed", 0)))
    n_val = max(1, int(round(float(tc.get("val_fraction", 0.15)) * len(keys))))
    return set(rng.permutation(keys)[:n_val].tolist())


def load_dataset(root: Path, horizon: int) -> DatasetArrays:
    """The rendered cache of ``root`` (built beside its episodes on first use; seed 0 augmentation)."""
    cache, data = root_cache(root, horizon, seed=0)
    return data if data is not None else load_caches([cache], horizon)


def frame_masks(data: DatasetArrays, idx: np.ndarray, heldout: set[str]) -> dict[str, np.ndarray]:
    """bool [len(idx)] per subset."""
    moving = data.labels_clean[idx, -1, 0] >= MOVING_PROGRESS_M  # [n]
    route = np.array([data.route_key[e] for e in data.episode[idx]])
    masks = {"all": np.ones(len(idx), bool), "moving": moving, "standing": ~moving}
    if heldout:
        masks["heldout_routes"] = np.isin(route, sorted(heldout))
    return masks


COLUMNS = ["subset", "k", "horizon_s", "frames", "nerr_rollout_w", "nerr_rollout_wgt", "nerr_copy_z0", "nerr_mean",
           "nerr_shrunk_copy",
           "gain_vs_copy", "target_total_var", "rollout_total_var", "erank_target_flat", "erank_rollout_flat",
           "erank_target_token", "erank_rollout_token", "l1_rollout_w", "l1_copy_z0", "l1_mean"]


def write_outputs(rows: list[dict[str, object]], out: Path, stem: str, header: str) -> None:
    out.mkdir(parents=True, exist_ok=True)
    with (out / f"{stem}.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)

    def fmt(v: object) -> str:
        return f"{v:.3f}" if isinstance(v, float) else str(v)

    lines = [header, "", "| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    lines += ["| " + " | ".join(fmt(r[c]) for c in COLUMNS) + " |" for r in rows]
    (out / f"{stem}.md").write_text("\n".join(lines) + "\n")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--weights", type=Path, nargs="+", required=True, help="FutureX checkpoints (.pt + .json)")
    ap.add_argument("--data", type=Path, required=True, help="collected episodes (futurex-sumo collect --out)")
    ap.add_argument("--out", type=Path, default=Path("results/imagination"))
    ap.add_argument("--max-frames", type=int, default=2000, help="fixed-stride subsample of the valid frames")
    ap.add_argument("--split-suites", default="networks/train_*.yaml",
                    help="glob of the suites the checkpoint's validation split was drawn from")
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    suites = sorted(glob.glob(args.split_suites))
    data: DatasetArrays | None = None
    for weights in args.weights:
        model, cfg, manifest = load_checkpoint(weights)
        if not cfg.world_model:
            raise SystemExit(f"{weights}: an ltf checkpoint has no world model")
        if data is None:
            data = load_dataset(args.data, cfg.horizon)
        idx = np.flatnonzero(data.valid)  # frames with T = K·N later frames in their episode
        idx = idx[:: max(1, math.ceil(len(idx) / args.max_frames))]
        lat = collect_latents(model.eval(), data, idx)
        heldout = heldout_routes(manifest, suites) if suites else set()
        rows: list[dict[str, object]] = []
        for subset, mask in frame_masks(data, idx, heldout).items():
            rows += segment_rows(lat, mask, subset, cfg.seg_len * 0.5)
        header = (f"# Imagination error: {weights.name} on {args.data} ({len(idx)} frames, "
                  f"{len(set(data.episode[idx].tolist()))} episodes)\n\n"
                  f"Rollout conditioned on w (pi's own plan, detached), as FutureX.think; nerr = ||p - z_k||^2 / "
                  f"total variance of the targets z_k = f(x at +k·{cfg.seg_len * 0.5:.0f} s); mean baseline = 1. "
                  f"gain_vs_copy = 1 - nerr_rollout_w / nerr_copy_z0 (target >= 0.2). nerr_rollout_wgt: the same W "
                  f"rolled out on the expert's plan (diagnostic). Held-out routes: {sorted(heldout)}.")
        write_outputs(rows, args.out, weights.stem, header)
        for r in rows:
            print(f"{weights.stem} {r['subset']:>14} k={r['k']} n={r['frames']}: rollout {r['nerr_rollout_w']:.3f} "
                  f"(w_gt {r['nerr_rollout_wgt']:.3f}) copy {r['nerr_copy_z0']:.3f} mean {r['nerr_mean']:.3f} "
                  f"shrunk {r['nerr_shrunk_copy']:.3f} "
                  f"var {r['target_total_var']:.1f} erank {r['erank_target_flat']:.1f}/{r['erank_target_token']:.1f}",
                  file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
