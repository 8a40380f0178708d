"""`futurex-sumo train`: train FutureX (or the ltf baseline) on collected expert episodes.

Seeded; writes checkpoints (state dict + JSON manifest), a CSV of losses and validation
metrics per epoch and a PNG of the curves. CPU by default; ``device: cuda`` where there is one.
"""

from __future__ import annotations

import copy
import dataclasses
import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

from policies.futurex.curves import plot_curves, write_loss_rows
from policies.futurex.data import (
    DatasetArrays,
    split_by_route,
    thin_standing,
    unpack_bev,
)
from policies.futurex.dataset import cached_arrays
from policies.futurex.imagination import total_variance_from_sums
from policies.futurex.losses import LatentStats, futurex_loss, ltf_loss, pose_weight_tensor, traj_l1
from policies.futurex.model import FutureX, FutureXConfig
from policies.futurex.policy import load_checkpoint, save_checkpoint
from policies.futurex.train_config import TrainConfig


def _init_model(cfg: TrainConfig, model_cfg: FutureXConfig, device: torch.device) -> FutureX:
    """A fresh model, or (``init_weights``) the checkpoint to fine-tune, whose config must match."""
    if not cfg.init_weights:
        return FutureX(model_cfg).to(device)
    model, got, _ = load_checkpoint(cfg.init_weights)
    if got != model_cfg:
        raise ValueError(f"train config field 'init_weights': {cfg.init_weights} has model config {got}, "
                         f"this training builds {model_cfg}")
    return model.train().to(device)


class Batcher:
    """Index batches -> tensors (inputs, labels, latent-target inputs at f + k·N)."""

    def __init__(self, data: DatasetArrays, seg_len: int, segments: int, device: torch.device):
        self.d, self.seg_len, self.segments, self.device = data, seg_len, segments, device

    def _inputs(self, idx: np.ndarray, aug: np.ndarray | None) -> tuple[torch.Tensor, ...]:
        d = self.d
        if aug is None:  # clean frames only (the latent targets' future frames): no augmented copy needed
            packed, tp = d.clean.bev[idx], d.clean.target_point[idx]  # [B, C/8, H, W], [B, 2]
        else:
            assert d.aug is not None
            packed = np.where(aug[:, None, None, None], d.aug.bev[idx], d.clean.bev[idx])  # [B, C/8, H, W]
            tp = np.where(aug[:, None], d.aug.target_point[idx], d.clean.target_point[idx])  # [B, 2]
        bev = torch.from_numpy(unpack_bev(packed, d.channels))  # uint8 [B, C, H, W]
        return (bev.to(self.device), torch.from_numpy(d.clean.speed[idx]).to(self.device),
                torch.from_numpy(tp.astype(np.float32)).to(self.device),
                torch.from_numpy(d.clean.command[idx].astype(np.int64)).to(self.device))

    def batch(self, idx: np.ndarray, aug: np.ndarray | None) -> dict[str, Any]:
        d = self.d
        assert d.labels_aug is not None
        use_aug = aug if aug is not None else np.zeros(len(idx), bool)
        labels = np.where(use_aug[:, None, None], d.labels_aug[idx], d.labels_clean[idx])  # [B, T, 3]
        future = [self._inputs(idx + (k + 1) * self.seg_len, None) for k in range(self.segments)]
        return {"x": self._inputs(idx, use_aug), "w_gt": torch.from_numpy(labels).to(self.device), "future": future}


class ImaginationError:
    """Validation imagination error per segment k: the rollout on w and copying z⁰, against the encoding of the
    real future, each divided by the targets' total variance (so predicting their mean scores 1; issue 13)."""

    def __init__(self, segments: int) -> None:
        self.sq_rollout = [0.0] * segments  # Σ ||z^(k) − ẑ^(k)||² over frames
        self.sq_copy = [0.0] * segments  # Σ ||z⁰ − ẑ^(k)||²
        self.sum_t: list[torch.Tensor | float] = [0.0] * segments  # Σ ẑ [L, C]
        self.sum_t2 = [0.0] * segments  # Σ ||ẑ||²
        self.n = 0

    def add(self, z_now: torch.Tensor, rollout: list[torch.Tensor], targets: list[torch.Tensor]) -> None:
        """z_now [B, L, C]: the target encoder's latent of the current frame (the copy baseline); rollout and
        targets K × [B, L, C]."""
        for k, (zp, zt) in enumerate(zip(rollout, targets, strict=True)):
            self.sq_rollout[k] += float((zp - zt).pow(2).sum())
            self.sq_copy[k] += float((z_now - zt).pow(2).sum())
            self.sum_t[k] = self.sum_t[k] + zt.sum(0)
            self.sum_t2[k] += float(zt.pow(2).sum())
        self.n += len(z_now)

    def metrics(self) -> dict[str, float]:
        out: dict[str, float] = {}
        for k in range(len(self.sq_rollout)):
            total_var = total_variance_from_sums(self.sum_t[k], self.sum_t2[k], self.n)  # np.asarray reads the tensor
            scale = max(total_var, 1e-9) * max(self.n, 1)
            out[f"val_nerr_rollout_k{k + 1}"] = self.sq_rollout[k] / scale
            out[f"val_nerr_copy_k{k + 1}"] = self.sq_copy[k] / scale
            out[f"val_target_var_k{k + 1}"] = total_var
        return out


def _val_metrics(model: FutureX, batcher: Batcher, idx: np.ndarray, cfg: TrainConfig,
                 target_encoder: torch.nn.Module | None = None) -> dict[str, float]:
    model.eval()
    sums: dict[str, float] = {}
    n = 0
    imagination = ImaginationError(model.cfg.segments) if model.cfg.world_model else None
    encode = target_encoder if target_encoder is not None else model.encoder
    with torch.no_grad():
        for a in range(0, len(idx), cfg.batch_size):
            b = batcher.batch(idx[a:a + cfg.batch_size], None)
            mode = "thinking" if model.cfg.world_model else "instant"
            out = model(*b["x"], mode=mode)
            if imagination is not None:
                # copy baseline: the *target* encoder's latent of now (with an EMA target the online z⁰ lives in a
                # slightly different space, which would flatter the rollout)
                imagination.add(encode(*b["x"]), out.z_chain, [encode(*f) for f in b["future"]])
            gt = b["w_gt"]
            parts: dict[str, torch.Tensor] = {
                "val_l1_w": traj_l1(out.w, gt),
                "val_ade_w": (out.w[..., :2] - gt[..., :2]).norm(dim=-1).mean(-1),
                "val_fde_w": (out.w[:, -1, :2] - gt[:, -1, :2]).norm(dim=-1),
            }
            if out.w_ref is not None and out.d is not None:
                e_init, e_ref = parts["val_l1_w"], traj_l1(out.w_ref, gt)
                g = ((e_init - e_ref) / (e_init + 1e-6) > 0.25).float()
                parts |= {
                    "val_l1_wref": e_ref,
                    "val_ade_wref": (out.w_ref[..., :2] - gt[..., :2]).norm(dim=-1).mean(-1),
                    "val_fde_wref": (out.w_ref[:, -1, :2] - gt[:, -1, :2]).norm(dim=-1),
                    "val_switch_acc": ((out.d > 0.5).float() == g).float(),
                    "val_think_share": (out.d > 0.5).float(),
                    "val_g_share": g,
                }
            for k, v in parts.items():
                sums[k] = sums.get(k, 0.0) + float(v.sum())
            n += len(gt)
    model.train()
    return {k: v / max(n, 1) for k, v in sums.items()} | (imagination.metrics() if imagination is not None else {})


class Objective:
    """One training step's loss for the config's kind, and the state it carries between steps (an EMA target
    encoder, the running latent-target statistics of the scale-free L_lat)."""

    def __init__(self, cfg: TrainConfig, model: FutureX) -> None:
        self.cfg = cfg
        self.pose_weights = pose_weight_tensor(cfg.pose_weights, model.cfg.horizon)  # [T] or None
        self.stats = LatentStats(model.cfg.segments) if cfg.latent_loss == "nmse" else None
        self.target_encoder: torch.nn.Module | None = None  # None: the online encoder
        if cfg.kind == "futurex" and cfg.target_encoder == "ema":
            self.target_encoder = copy.deepcopy(model.encoder).requires_grad_(False)

    def loss(self, model: FutureX, b: dict[str, Any]) -> tuple[torch.Tensor, dict[str, float]]:
        cfg = self.cfg
        if cfg.kind != "futurex":
            return ltf_loss(model(*b["x"], mode="instant"), b["w_gt"], self.pose_weights)
        encode = self.target_encoder if self.target_encoder is not None else model.encoder
        with torch.no_grad():
            z_targets = [encode(*f) for f in b["future"]]  # K × [B, L, C], detached
        out = model(*b["x"], mode="thinking")
        z_pred = None
        if cfg.latent_plan == "w_gt":  # L_lat on W rolled out on the plan that produced the real future
            z_pred = model.rollout(out.z0, b["w_gt"])  # K × [B, L, C]
        target_var = self.stats.update(z_targets) if self.stats is not None else None
        loss, parts = futurex_loss(out, b["w_gt"], z_targets, alpha=cfg.alpha, lambda_lat=cfg.lambda_lat,
                                   z_pred=z_pred, target_var=target_var, decouple_refine=cfg.decouple_refine,
                                   pose_weights=self.pose_weights)
        if cfg.refine_all_weight > 0.0:  # dense supervision of S, so that g = 1 can happen at all
            assert out.w_ref is not None
            w_ref = out.w.detach() + (out.w_ref - out.w) if cfg.decouple_refine else out.w_ref  # [B, T, 3]
            loss = loss + cfg.refine_all_weight * traj_l1(w_ref, b["w_gt"], self.pose_weights).mean()
        return loss, parts

    def after_step(self, model: FutureX) -> None:
        if self.target_encoder is not None:
            with torch.no_grad():
                for pt, po in zip(self.target_encoder.parameters(), model.encoder.parameters(), strict=True):
                    pt.lerp_(po, 1.0 - self.cfg.ema_decay)

    def state_dict(self) -> dict[str, Any]:
        return {"target_encoder": None if self.target_encoder is None else self.target_encoder.state_dict(),
                "stats": None if self.stats is None else self.stats.state_dict()}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        if self.target_encoder is not None and state.get("target_encoder") is not None:
            self.target_encoder.load_state_dict(state["target_encoder"])
        if self.stats is not None and state.get("stats") is not None:
            self.stats.load_state_dict(state["stats"])


RESUME_FORMAT = "futurex-train-resume-v1"


def _resume_paths(cfg: TrainConfig) -> tuple[Path, Path]:
    """(optimizer + torch RNG state .pt, JSON of epoch / rows / numpy RNG / minutes) written after every epoch."""
    base = Path(cfg.out_dir) / f"{cfg.name}_resume"
    return base.with_suffix(".pt"), base.with_suffix(".json")


def _save_resume(cfg: TrainConfig, opt: torch.optim.Optimizer, objective: Objective, rng: np.random.Generator,
                 epoch: int, rows: list[dict[str, float]], minutes: float) -> None:
    """What ``train(resume=True)`` needs to continue after ``epoch`` exactly as an unbroken run would."""
    pt, js = _resume_paths(cfg)
    tmp = pt.with_suffix(".pt.tmp")
    torch.save({"opt": opt.state_dict(), "torch_rng": torch.get_rng_state(), "objective": objective.state_dict()},
               tmp)
    tmp.replace(pt)
    state = {"format": RESUME_FORMAT, "epoch": epoch, "rows": rows, "minutes": minutes,
             "np_rng": rng.bit_generator.state, "train_config": dataclasses.asdict(cfg)}
    tmp = js.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(state, indent=1, default=str) + "\n")
    tmp.replace(js)


def _load_resume(cfg: TrainConfig, model: FutureX, opt: torch.optim.Optimizer, objective: Objective,
                 rng: np.random.Generator) -> tuple[int, list[dict[str, float]], float]:
    """Restore model, optimizer and RNGs from the last finished epoch -> (epoch, rows, minutes); (0, [], 0) if none."""
    pt, js = _resume_paths(cfg)
    if not (pt.is_file() and js.is_file()):
        return 0, [], 0.0
    state = json.loads(js.read_text())
    if state.get("format") != RESUME_FORMAT:
        raise ValueError(f"{js}: field 'format' is {state.get('format')!r}, expected {RESUME_FORMAT!r}")
    saved = dict(state["train_config"])
    now = json.loads(json.dumps(dataclasses.asdict(cfg), default=str))
    differ = sorted(k for k in now if k not in ("epochs", "max_minutes") and saved.get(k) != now[k])
    if differ:
        raise ValueError(f"{js}: cannot resume, the train config differs in {differ} "
                         "(delete the resume files to start over)")
    epoch = int(state["epoch"])
    weights, _, _ = load_checkpoint(Path(cfg.out_dir) / f"{cfg.name}_epoch{epoch}.pt")
    model.load_state_dict(weights.state_dict())
    blob = torch.load(pt, map_location="cpu", weights_only=True)
    opt.load_state_dict(blob["opt"])
    objective.load_state_dict(blob["objective"])
    torch.set_rng_state(blob["torch_rng"])
    rng.bit_generator.state = state["np_rng"]
    return epoch, list(state["rows"]), float(state["minutes"])


def train_val_frames(cfg: TrainConfig, data: DatasetArrays) -> tuple[np.ndarray, np.ndarray]:
    """(train, validation) frame indices of ``data``: split by route over the expert root's routes, so every
    DAgger round and every stage validates on one set (the expert's own frames of held-out routes, never trained
    on); most standing frames thinned out of training; validation cut to about ``max_val_samples``."""
    expert_routes = (None if data.episode_root is None else
                     [k for k, r in zip(data.route_key, data.episode_root.tolist(), strict=True) if r == 0])
    train_idx, val_idx = split_by_route(data, cfg.val_fraction, cfg.seed, expert_routes)
    if data.episode_root is not None:
        val_idx = val_idx[data.episode_root[data.episode[val_idx]] == 0]
    if cfg.keep_standing < 1.0:
        train_idx = thin_standing(data, train_idx, cfg.keep_standing, cfg.seed)
    return train_idx, val_idx[:: max(1, len(val_idx) // cfg.max_val_samples)]


def extra_root_mask(data: DatasetArrays, idx: np.ndarray) -> np.ndarray:
    """bool [len(idx)]: the frame comes from an extra root (a DAgger round), not from data_root."""
    if data.episode_root is None:
        return np.zeros(len(idx), dtype=bool)
    return data.episode_root[data.episode[idx]] > 0


def epoch_samples(cfg: TrainConfig, rng: np.random.Generator, train_idx: np.ndarray, extra: np.ndarray) -> np.ndarray:
    """One epoch's training frames in order: ``extra_share`` of ``samples_per_epoch`` from the extra roots
    (``extra`` [N_train] bool, drawn with replacement only if they are too few), the rest from data_root;
    without extra_share a permutation of every frame (cut to samples_per_epoch if set)."""
    if cfg.extra_share > 0.0:
        n_extra = int(round(cfg.extra_share * cfg.samples_per_epoch))
        return rng.permutation(np.concatenate([
            rng.choice(train_idx[extra], n_extra, replace=n_extra > int(extra.sum())),
            rng.permutation(train_idx[~extra])[: cfg.samples_per_epoch - n_extra]]))
    perm = rng.permutation(train_idx)
    return perm[: cfg.samples_per_epoch] if cfg.samples_per_epoch else perm


def train(cfg: TrainConfig, resume: bool = False) -> Path:
    """Train, checkpoint every epoch, ship the best epoch to weights_dir; returns the shipped .pt.

    ``resume``: continue after the last finished epoch of an interrupted run of the same config
    (``<out_dir>/<name>_resume.{pt,json}``); the result equals an unbroken run's on the same machine."""
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    torch.set_num_threads(cfg.threads)
    device = torch.device(cfg.device)
    data = cached_arrays(cfg)
    model_cfg = FutureXConfig.from_dict(cfg.model | {"world_model": cfg.kind == "futurex"})
    model = _init_model(cfg, model_cfg, device)
    train_idx, val_idx = train_val_frames(cfg, data)
    batcher = Batcher(data, model_cfg.seg_len, model_cfg.segments, device)
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    out_dir = Path(cfg.out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    csv_path, png_path = out_dir / f"{cfg.name}_losses.csv", out_dir / f"{cfg.name}_curves.png"
    extra = extra_root_mask(data, train_idx)  # [N_train] sample from an extra root (DAgger)
    print(f"{cfg.name}: {len(train_idx)} train ({int(extra.sum())} from extra roots) / {len(val_idx)} val samples, "
          f"{sum(p.numel() for p in model.parameters())} parameters", file=sys.stderr)
    objective = Objective(cfg, model)
    rows: list[dict[str, float]] = []
    done, minutes0 = 0, 0.0
    if resume:
        done, rows, minutes0 = _load_resume(cfg, model, opt, objective, rng)
        if done:
            print(f"{cfg.name}: resuming after epoch {done} ({minutes0:.1f} min so far)", file=sys.stderr)
    t0 = time.perf_counter() - 60.0 * minutes0
    from tqdm import tqdm

    if done and (done >= cfg.epochs or minutes0 > cfg.max_minutes):
        return ship_best(cfg, rows)
    for epoch in range(done + 1, cfg.epochs + 1):
        perm = epoch_samples(cfg, rng, train_idx, extra)
        sums: dict[str, float] = {}
        steps = 0
        bar = tqdm(range(0, len(perm) - cfg.batch_size + 1, cfg.batch_size), desc=f"epoch {epoch}", file=sys.stderr,
                   unit="batch", mininterval=5)
        for a in bar:
            idx = perm[a:a + cfg.batch_size]
            b = batcher.batch(idx, rng.random(len(idx)) < cfg.augment_share)
            loss, parts = objective.loss(model, b)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), 5.0)
            opt.step()
            objective.after_step(model)
            for k, v in parts.items():
                sums[k] = sums.get(k, 0.0) + v
            steps += 1
            if steps % 20 == 0:
                bar.set_postfix(loss=f"{sums['total'] / steps:.3f}")
        minutes = (time.perf_counter() - t0) / 60.0
        row = {"epoch": epoch, "minutes": round(minutes, 2), "samples": steps * cfg.batch_size}
        row |= {k: v / max(steps, 1) for k, v in sums.items()}
        row |= _val_metrics(model, batcher, val_idx, cfg, objective.target_encoder)
        rows.append(row)
        write_loss_rows(csv_path, rows)
        plot_curves(csv_path, png_path)
        manifest = {"training_data": {"root": cfg.data_root, "extra_roots": list(cfg.extra_data_roots),
                                      "init_weights": cfg.init_weights, "episodes": len(data.route_key),
                                      "train_samples": int(len(train_idx)), "val_samples": int(len(val_idx))},
                    "epochs": epoch, "train_config": dataclasses.asdict(cfg)}
        save_checkpoint(out_dir / f"{cfg.name}_epoch{epoch}.pt", model, model_cfg, manifest)
        _save_resume(cfg, opt, objective, rng, epoch, rows, minutes)
        print(f"epoch {epoch}: " + ", ".join(f"{k}={v:.4g}" for k, v in row.items() if isinstance(v, float)),
              file=sys.stderr)
        if minutes > cfg.max_minutes:
            break
    return ship_best(cfg, rows)


def ship_best(cfg: TrainConfig, rows: list[dict[str, float]], key: str | None = None) -> Path:
    """Copy the epoch checkpoint with the lowest validation L1 of the answer the policy drives
    with (``key``; by default w_ref for FutureX, w for ltf) to weights_dir/<name>.pt (+ .json)."""
    import shutil

    key = key or ("val_l1_wref" if cfg.kind == "futurex" else "val_l1_w")
    best = min(rows, key=lambda r: r[key])
    src = Path(cfg.out_dir) / f"{cfg.name}_epoch{int(best['epoch'])}.pt"
    shipped = Path(cfg.weights_dir) / f"{cfg.name}.pt"
    shipped.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(src, shipped)
    shutil.copyfile(src.with_suffix(".json"), shipped.with_suffix(".json"))
    print(f"{cfg.name}: shipping epoch {int(best['epoch'])} ({key} = {best[key]:.4f})", file=sys.stderr)
    return shipped
