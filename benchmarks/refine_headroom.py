"""How much can thinking add to a plan that is already good? (issue 13, "Thinking − Instant > 0").

    .venv/bin/python benchmarks/refine_headroom.py \
        --config policies/futurex/configs/futurex_k2_dagger2_instant.yaml \
        --weights policies/futurex/weights/futurex_k2_dagger2_instant.pt --epochs 8 --out results/refine_headroom

With the shipped weights, Thinking (S refining π's draft along W's rollout) drives no better than Instant (the
instant head π_I alone): +1.0 DS [−4.3, +6.8] on town01_like, 60 pairs. This script asks, open loop, whether a
summarizer could improve π_I's plan at all, and with what. Every module of the checkpoint is frozen; the draft is
π_I's plan w_I (detached), and a summarizer (initialised from the checkpoint's S) is trained on L1 of
w_I + S(memory, w_I) against the expert's plan (the config's pose weights, every row: no think gate), with one
memory per variant:

- ``rollout``: [z⁰, W's rollout along w_I] — what a thinking call on π_I would read;
- ``copy``: [z⁰, z⁰, z⁰] — no imagination, only S's extra capacity over z⁰;
- ``oracle``: [z⁰, f(x_{t+N}), f(x_{t+2N})] — the encodings of the observations the expert really met +2 s and
  +4 s later. An upper bound, not a reachable target: those futures were produced by the expert's plan, so they
  carry the answer in part (where the ego went); a perfect W conditioned on w_I would know less.

Frames: the instant stage's (the config's data roots, the joint stage's route split, its fixed validation set),
clean copy only. Each variant sees the same samples in the same order (one seed). Reported on the validation
frames (poses alike, as every stage validates): L1 of w_I, of each variant's refined plan, and of the shipped
Thinking (π's draft refined by the shipped S along W's rollout on it), with a 95 % bootstrap interval over
validation episodes of each variant's L1 minus w_I's. Writes <out>/headroom.csv (one row per variant and epoch),
<out>/headroom.md and <out>/headroom.png.
"""

from __future__ import annotations

import argparse
import copy
import csv
import sys
import time
from pathlib import Path

import numpy as np
import torch
from scipy import stats

from policies.futurex.data import FrameInputs
from policies.futurex.dataset import cache_files, load_caches
from policies.futurex.losses import pose_weight_tensor, traj_l1
from policies.futurex.model import FutureX, Summarizer
from policies.futurex.policy import load_checkpoint
from policies.futurex.train import epoch_samples, extra_root_mask, train_val_frames
from policies.futurex.train_config import load_train_config
from policies.futurex.world_stage import encode_inputs

VARIANTS = ("rollout", "copy", "oracle")


class Memories:
    """The frozen latents the variants read, for A frames (rows) of the dataset (float32, CPU)."""

    def __init__(self, model: FutureX, z_all: torch.Tensor, row_of: np.ndarray, frames: np.ndarray,
                 w_gt: torch.Tensor, batch_size: int = 256) -> None:
        n, k_segs = model.cfg.seg_len, model.cfg.segments
        self.z_all = z_all  # [E, L, C] every encoded frame; rows indexed below, not copied
        self.r0 = torch.from_numpy(row_of[frames])  # [A] z⁰'s row
        self.rk = [torch.from_numpy(row_of[frames + (k + 1) * n]) for k in range(k_segs)]  # K × [A] f(x_{t+kN})
        self.w_gt = w_gt  # [A, T, 3]
        assert model.instant_policy is not None and model.summarizer is not None
        w_i, w, roll, shipped = [], [], [], []
        with torch.no_grad():
            for a in range(0, len(frames), batch_size):
                z0 = self.z_all[self.r0[a:a + batch_size]]  # [B, L, C]
                w_i.append(model.instant_policy(z0))
                w.append(model.policy(z0))
                roll.append(model.rollout(z0, w_i[-1]))
                shipped.append(model.think(z0, w[-1])[0])
        self.w_i = torch.cat(w_i)  # [A, T, 3] π_I's plan
        self.w = torch.cat(w)  # [A, T, 3] π's draft
        self.rollout_wi = [torch.cat([r[k] for r in roll]) for k in range(k_segs)]  # K × [A, L, C]
        self.w_thinking = torch.cat(shipped)  # [A, T, 3] the shipped Thinking plan

    def chain(self, variant: str, rows: torch.Tensor) -> list[torch.Tensor]:
        """S's memory for ``rows`` [B]: K+1 × [B, L, C]."""
        z0 = self.z_all[self.r0[rows]]  # [B, L, C]
        if variant == "rollout":
            return [z0, *(r[rows] for r in self.rollout_wi)]
        if variant == "copy":
            return [z0] * (len(self.rk) + 1)
        if variant == "oracle":
            return [z0, *(self.z_all[rk[rows]] for rk in self.rk)]
        raise ValueError(f"unknown variant {variant!r}; expected one of {VARIANTS}")


@torch.no_grad()
def per_frame_l1(s: Summarizer, mem: Memories, variant: str, rows: np.ndarray, batch_size: int) -> np.ndarray:
    """float64 [len(rows)]: validation L1 (poses alike) of w_I + S(memory, w_I)."""
    s.eval()
    out = []
    for a in range(0, len(rows), batch_size):
        r = torch.from_numpy(rows[a:a + batch_size])
        w_i = mem.w_i[r]
        out.append(traj_l1(w_i + s(mem.chain(variant, r), w_i), mem.w_gt[r]).double().numpy())
    s.train()
    return np.concatenate(out)


def episode_interval(diff: np.ndarray, episode: np.ndarray, rng: np.random.Generator,
                     resamples: int = 2000) -> tuple[float, float]:
    """95 % percentile bootstrap of the mean of ``diff`` [n], resampling whole episodes (frames of an episode
    are not independent)."""
    ids, inv = np.unique(episode, return_inverse=True)
    sums = np.bincount(inv, weights=diff)  # [E]
    counts = np.bincount(inv).astype(float)  # [E]
    res = stats.bootstrap((np.arange(len(ids)),), lambda i: sums[i].sum() / counts[i].sum(),
                          n_resamples=resamples, confidence_level=0.95, method="percentile", random_state=rng)
    return float(res.confidence_interval.low), float(res.confidence_interval.high)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", type=Path, default=Path("policies/futurex/configs/futurex_k2_dagger2_instant.yaml"))
    ap.add_argument("--weights", type=Path, default=Path("policies/futurex/weights/futurex_k2_dagger2_instant.pt"))
    ap.add_argument("--variants", default=",".join(VARIANTS))
    ap.add_argument("--epochs", type=int, default=8)
    ap.add_argument("--lr", type=float, default=3e-4)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--max-frames", type=int, default=0, help="about this many training frames (0: all; a smoke test)")
    ap.add_argument("--out", type=Path, default=Path("results/refine_headroom"))
    args = ap.parse_args()
    variants = args.variants.split(",")
    for v in variants:
        if v not in VARIANTS:
            ap.error(f"--variants: unknown variant {v!r}; expected some of {VARIANTS}")
    torch.set_num_threads(args.threads)
    cfg = load_train_config(args.config)
    model, model_cfg, _ = load_checkpoint(args.weights)
    if model.instant_policy is None or model.summarizer is None:
        sys.exit(f"{args.weights}: needs a FutureX checkpoint with an instant head")
    model.requires_grad_(False)
    data = load_caches(cache_files(cfg), int(model_cfg.horizon), augmented=False)
    train_idx, val_idx = train_val_frames(cfg, data)
    extra = extra_root_mask(data, train_idx)  # [N_train]
    if args.max_frames:  # a smoke test: a stride over each split
        train_idx = train_idx[:: max(1, len(train_idx) // args.max_frames)]
        val_idx = val_idx[:: max(1, len(val_idx) // max(1, args.max_frames // 4))]
        extra = extra_root_mask(data, train_idx)
    frames = np.union1d(train_idx, val_idx).astype(np.int64)  # [A]
    n = model_cfg.seg_len
    needed = np.unique(np.concatenate([frames + k * n for k in range(model_cfg.segments + 1)]))  # [E]
    if needed.max() >= len(data.episode):
        sys.exit("a training or validation frame's future lies past the dataset's end")
    same_episode = all((data.episode[frames + (k + 1) * n] == data.episode[frames]).all()
                       for k in range(model_cfg.segments))
    if not same_episode:
        sys.exit("a training or validation frame's future lies in another episode")
    t0 = time.perf_counter()
    c = data.clean
    z_all, _ = encode_inputs(model, FrameInputs(c.bev[needed], c.speed[needed], c.target_point[needed],
                                                c.command[needed]), data.channels)
    row_of = np.full(len(data.episode), -1, np.int64)
    row_of[needed] = np.arange(len(needed))
    w_gt = torch.from_numpy(np.asarray(data.labels_clean[frames], np.float32))  # [A, T, 3]
    episode = np.asarray(data.episode)
    del data, c
    mem = Memories(model, z_all, row_of, frames, w_gt)
    print(f"encoded {len(needed)} frames for {len(frames)} train/val frames in {time.perf_counter() - t0:.0f} s",
          file=sys.stderr)
    val_rows = np.searchsorted(frames, val_idx)
    val_episode = episode[val_idx]
    weights = pose_weight_tensor(cfg.pose_weights, model_cfg.horizon)  # [T] or None
    vr = torch.from_numpy(val_rows)
    base, thinking, draft = (traj_l1(plan[vr], mem.w_gt[vr]).double().numpy()  # float64 [V] each
                             for plan in (mem.w_i, mem.w_thinking, mem.w))
    boot_rng = np.random.default_rng(args.seed)
    rows: list[dict[str, object]] = []

    def record(variant: str, epoch: int, l1: np.ndarray, minutes: float) -> None:
        lo, hi = episode_interval(l1 - base, val_episode, boot_rng)
        rows.append({"variant": variant, "epoch": epoch, "minutes": round(minutes, 2), "val_l1": float(l1.mean()),
                     "val_l1_instant": float(base.mean()), "delta": float((l1 - base).mean()),
                     "delta_low": lo, "delta_high": hi, "val_frames": len(val_rows)})
        print(f"{variant} epoch {epoch}: val L1 {l1.mean():.4f} (π_I {base.mean():.4f}; Δ {(l1 - base).mean():+.4f} "
              f"[{lo:+.4f}, {hi:+.4f}])", file=sys.stderr)

    record("shipped_thinking_on_draft", 0, thinking, 0.0)
    record("draft_pi", 0, draft, 0.0)
    assert model.summarizer is not None
    for variant in variants:
        s = copy.deepcopy(model.summarizer).requires_grad_(True)
        s.train()
        opt = torch.optim.Adam(s.parameters(), lr=args.lr, weight_decay=cfg.weight_decay)
        rng = np.random.default_rng(args.seed)  # the same samples, in the same order, for every variant
        record(variant, 0, per_frame_l1(s, mem, variant, val_rows, cfg.batch_size), 0.0)
        t0 = time.perf_counter()
        for epoch in range(1, args.epochs + 1):
            perm = np.searchsorted(frames, epoch_samples(cfg, rng, train_idx, extra))
            for a in range(0, len(perm) - cfg.batch_size + 1, cfg.batch_size):
                r = torch.from_numpy(perm[a:a + cfg.batch_size])
                w_i = mem.w_i[r]
                loss = traj_l1(w_i + s(mem.chain(variant, r), w_i), mem.w_gt[r], weights).mean()
                opt.zero_grad(set_to_none=True)
                loss.backward()
                torch.nn.utils.clip_grad_norm_(s.parameters(), 5.0)
                opt.step()
            record(variant, epoch, per_frame_l1(s, mem, variant, val_rows, cfg.batch_size),
                   (time.perf_counter() - t0) / 60.0)
    write_outputs(args.out, rows, args)


def write_outputs(out: Path, rows: list[dict[str, object]], args: argparse.Namespace) -> None:
    """headroom.csv (every row), headroom.md (each variant's best epoch) and headroom.png (curves)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    with (out / "headroom.csv").open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    best: dict[str, dict[str, object]] = {}
    for r in rows:
        v = str(r["variant"])
        if v not in best or float(r["val_l1"]) < float(best[v]["val_l1"]):  # type: ignore[arg-type]
            best[v] = r
    lines = [f"# Refinement headroom over π_I ({args.weights.name}, {args.epochs} epochs a variant)", "",
             "Validation L1 (poses alike) on the fixed validation set; Δ = variant − π_I, 95 % bootstrap over "
             "validation episodes; each variant's best epoch.", "",
             "| variant | best epoch | val L1 | π_I | Δ [95 %] | relative |", "|---|---|---|---|---|---|"]
    for v, r in best.items():
        rel = float(r["delta"]) / float(r["val_l1_instant"])  # type: ignore[arg-type]
        lines.append(f"| {v} | {r['epoch']} | {float(r['val_l1']):.4f} | {float(r['val_l1_instant']):.4f} | "  # type: ignore[arg-type]
                     f"{float(r['delta']):+.4f} [{float(r['delta_low']):+.4f}, {float(r['delta_high']):+.4f}] | "  # type: ignore[arg-type]
                     f"{100 * rel:+.1f} % |")
    (out / "headroom.md").write_text("\n".join(lines) + "\n")
    fig, ax = plt.subplots(figsize=(6, 4))
    for v in dict.fromkeys(str(r["variant"]) for r in rows):
        pts = [(int(r["epoch"]), float(r["val_l1"])) for r in rows if r["variant"] == v]  # type: ignore[call-overload]
        if len(pts) > 1:
            ax.plot(*zip(*pts, strict=True), marker="o", label=v)
    ax.axhline(float(rows[0]["val_l1_instant"]), color="k", ls="--", label="π_I (Instant)")  # type: ignore[arg-type]
    ax.set_xlabel("epoch")
    ax.set_ylabel("validation L1 of the refined plan")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "headroom.png", dpi=120)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
