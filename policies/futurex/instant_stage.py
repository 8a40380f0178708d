"""FutureX's instant stage: every module of a FutureX checkpoint frozen, a head π_I of its own for mode "instant".

Why (issue 13, "Instant: RC ≥ 90, a usable mode"). The default weights' π was trained with β = 1.0 through
w_ref = w + offsets: it learnt to be the draft that the summarizer refines, not a plan to drive. Open loop it plans
2.49 m/s where the expert plans 2.81 m/s, and in closed loop Instant times out and gets blocked (RC 32.3 on
town01_like, 25.1 on town05_like, 10 seeds). Retraining π would change every thinking plan too (S was trained on
this draft), so this stage leaves π, W, E_traj, S and G as they are (Thinking and Auto plan to the bit as before)
and trains a second policy head on the frozen encoder, on L_traj of its own plan alone (β = 0: nothing refines it).
A deviation from the paper, where Instant is π's plan: here Instant is π_I's and Thinking refines π's draft. Auto's
calls that do not think keep the draft, as before, or, with ``FutureXPolicy(auto_instant=True)``
(``--policy-arg auto_instant=true``), plan with π_I as Instant does.

What it does, from ``init_weights`` (a FutureX checkpoint, with or without an instant head):

1. Encodes the training and validation frames once with the frozen encoder (eval mode, as a planning call does),
   and their shifted/rotated copy (±1 m, ±10°; π was trained on both and steers back to its lane from an
   offset, which a head trained on clean frames alone would not learn): z [A, L, C] and z_aug, the labels in
   each frame.
2. Trains π_I, initialised from π, per batch: L = mean over rows of L1(π_I(z), w_gt) with the config's pose weights,
   a share ``augment_share`` of the rows taken from the augmented copy.
3. Validates on the joint stage's held-out routes (the same split) and ships the epoch with the lowest
   ``val_l1_instant_mix``, the mean of the clean and the augmented validation frames' L1 (each also alone, and π's
   draft's beside them).

Not resumable: an interrupted stage starts again (minutes); ``--resume`` is accepted and ignored.
"""

from __future__ import annotations

import dataclasses
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

from policies.futurex.data import DatasetArrays, FrameInputs
from policies.futurex.dataset import cache_files, load_augmented_rows, load_caches
from policies.futurex.losses import pose_weight_tensor, traj_l1
from policies.futurex.model import FutureX, FutureXConfig, PolicyHead
from policies.futurex.policy import load_checkpoint
from policies.futurex.train import epoch_samples, extra_root_mask, ship_best, train_val_frames
from policies.futurex.train_config import TrainConfig
from policies.futurex.world_stage import encode_inputs, record_epoch


@dataclasses.dataclass
class InstantLatents:
    """The frozen encoder's latents of A frames (train and validation), clean and shifted/rotated, with π's draft
    and the expert's future in each frame (float32, CPU). Row r is frame ``frames[r]`` of the dataset."""

    frames: np.ndarray  # int64 [A] ascending dataset frame indices
    z: torch.Tensor  # [A, L, C]
    w: torch.Tensor  # [A, T, 3] π's draft
    w_gt: torch.Tensor  # [A, T, 3]
    z_aug: torch.Tensor  # [A, L, C]
    w_aug: torch.Tensor  # [A, T, 3]
    w_gt_aug: torch.Tensor  # [A, T, 3] in the shifted/rotated ego frame

    def rows(self, idx: np.ndarray) -> np.ndarray:
        """Rows of dataset frames ``idx`` (each must be among ``frames``)."""
        r = np.searchsorted(self.frames, idx)
        if (r >= len(self.frames)).any() or (self.frames[np.minimum(r, len(self.frames) - 1)] != idx).any():
            raise ValueError("frames outside the encoded train and validation frames")
        return r

    def batch(self, rows: np.ndarray, use_aug: np.ndarray) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(z [B, L, C], w [B, T, 3], w_gt [B, T, 3]) of ``rows``, where ``use_aug`` (bool [B]) from the copy."""
        t, m = torch.from_numpy(rows), torch.from_numpy(use_aug)
        out = []
        for clean, aug in ((self.z, self.z_aug), (self.w, self.w_aug), (self.w_gt, self.w_gt_aug)):
            x = clean[t]
            out.append(x.index_put((m,), aug[t[m]]) if bool(m.any()) else x)
        return out[0], out[1], out[2]


def instant_model(cfg: TrainConfig) -> tuple[FutureX, FutureXConfig, dict[str, Any]]:
    """``init_weights`` with an instant head added (initialised from π) unless it has one."""
    where = f"train config {cfg.name!r}"
    if not cfg.init_weights:
        raise ValueError(f"{where}: 'stage: instant' needs 'init_weights' (the FutureX checkpoint it adds π_I to)")
    model, model_cfg, manifest = load_checkpoint(cfg.init_weights)
    if not model_cfg.world_model:
        raise ValueError(f"{where}: init_weights {cfg.init_weights} is an ltf checkpoint; its plan is already instant")
    if not model_cfg.instant_head:  # every parameter loaded strictly: π's copied under instant_policy.*
        model_cfg = dataclasses.replace(model_cfg, instant_head=True)
        state = model.state_dict() | {f"instant_policy.{k}": v for k, v in model.policy.state_dict().items()}
        model = FutureX(model_cfg)
        model.load_state_dict(state)
    return model, model_cfg, manifest


def trainable_parameters(model: FutureX) -> list[torch.nn.Parameter]:
    """Freeze every module but π_I; its parameters."""
    assert model.instant_policy is not None
    model.requires_grad_(False)
    model.instant_policy.requires_grad_(True)
    return list(model.instant_policy.parameters())


@torch.no_grad()
def validate(head: PolicyHead, lat: InstantLatents, rows: np.ndarray, batch_size: int) -> dict[str, float]:
    """Trajectory L1 (poses alike, as every stage validates) of π_I and of π's draft on the clean and the
    augmented copy of ``rows``, and their mean for π_I (the shipping key)."""
    head.eval()
    sums = {k: 0.0 for k in ("val_l1_instant", "val_l1_w", "val_l1_instant_aug", "val_l1_w_aug")}
    for a in range(0, len(rows), batch_size):
        r = rows[a:a + batch_size]
        for aug in (False, True):
            z, w, w_gt = lat.batch(r, np.full(len(r), aug))
            tail = "_aug" if aug else ""
            sums["val_l1_instant" + tail] += float(traj_l1(head(z), w_gt).double().sum())
            sums["val_l1_w" + tail] += float(traj_l1(w, w_gt).double().sum())
    head.train()
    row = {k: v / max(len(rows), 1) for k, v in sums.items()}
    row["val_l1_instant_mix"] = 0.5 * (row["val_l1_instant"] + row["val_l1_instant_aug"])
    return row


def encode_latents(model: FutureX, data: DatasetArrays, caches: list[Path], frames: np.ndarray,
                   quiet: bool) -> InstantLatents:
    """The clean (from ``data``, the caches' clean frames) and the shifted/rotated copy (read from ``caches``) of
    dataset ``frames`` (int [A] ascending) through the frozen encoder."""
    speed, command = data.clean.speed[frames], data.clean.command[frames]  # [A], shared by both copies
    clean = FrameInputs(data.clean.bev[frames], speed, data.clean.target_point[frames], command)
    labels = torch.from_numpy(np.asarray(data.labels_clean[frames], np.float32))
    z, w = encode_inputs(model, clean, data.channels, quiet=quiet)
    del clean
    bev_a, tp_a, lab_a = load_augmented_rows(caches, frames)
    z_a, w_a = encode_inputs(model, FrameInputs(bev_a, speed, tp_a, command), data.channels, quiet=quiet,
                             desc="encode augmented frames")
    return InstantLatents(frames, z, w, labels, z_a, w_a, torch.from_numpy(np.asarray(lab_a, np.float32)))


def train_instant(cfg: TrainConfig, quiet: bool = False) -> Path:
    """Run the instant stage of ``cfg`` (``stage: instant``); returns the shipped checkpoint."""
    if cfg.kind != "futurex":
        raise ValueError(f"train config {cfg.name!r}: 'stage: instant' needs kind 'futurex', got {cfg.kind!r}")
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    torch.set_num_threads(cfg.threads)
    model, model_cfg, init_manifest = instant_model(cfg)
    caches = cache_files(cfg)
    data = load_caches(caches, int(model_cfg.horizon), augmented=False)  # the clean copy only
    train_idx, val_idx = train_val_frames(cfg, data)  # the joint stage's split, so the same validation set
    extra = extra_root_mask(data, train_idx)  # [N_train] from a DAgger round
    frames = np.union1d(train_idx, val_idx).astype(np.int64)  # [A]
    t0 = time.perf_counter()
    lat = encode_latents(model, data, caches, frames, quiet)
    del data  # the BEVs are not needed again
    print(f"{cfg.name}: encoded {len(frames)} frames and their augmented copies in {time.perf_counter() - t0:.0f} s; "
          f"{len(train_idx)} train ({int(extra.sum())} from extra roots) / {len(val_idx)} val samples", file=sys.stderr)
    head = model.instant_policy
    assert head is not None
    params = trainable_parameters(model)
    weights = pose_weight_tensor(cfg.pose_weights, model_cfg.horizon)  # [T] or None
    val_rows = lat.rows(val_idx)
    opt = torch.optim.Adam(params, lr=cfg.lr, weight_decay=cfg.weight_decay)
    Path(cfg.out_dir).mkdir(parents=True, exist_ok=True)
    head.train()
    rows: list[dict[str, float]] = [{"epoch": 0, "minutes": 0.0, "samples": 0} |
                                    validate(head, lat, val_rows, cfg.batch_size)]
    print("epoch 0 (init = π): " + ", ".join(f"{k}={v:.4g}" for k, v in rows[0].items() if isinstance(v, float)),
          file=sys.stderr)
    t0 = time.perf_counter()
    for epoch in range(1, cfg.epochs + 1):
        perm = lat.rows(epoch_samples(cfg, rng, train_idx, extra))
        use_aug = rng.random(len(perm)) < cfg.augment_share  # bool [S]
        total, steps = 0.0, 0
        for a in range(0, len(perm) - cfg.batch_size + 1, cfg.batch_size):
            sl = slice(a, a + cfg.batch_size)
            z, _, w_gt = lat.batch(perm[sl], use_aug[sl])
            loss = traj_l1(head(z), w_gt, weights).mean()
            opt.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(params, 5.0)
            opt.step()
            total += float(loss.detach())
            steps += 1
        minutes = (time.perf_counter() - t0) / 60.0
        row = {"epoch": epoch, "minutes": round(minutes, 2), "samples": steps * cfg.batch_size,
               "traj": total / max(steps, 1)} | validate(head, lat, val_rows, cfg.batch_size)
        rows.append(row)
        record_epoch(cfg, rows, model, model_cfg, (len(train_idx), len(val_idx)), init_manifest)
        if minutes > cfg.max_minutes:
            break
    return ship_best(cfg, rows[1:], "val_l1_instant_mix")
