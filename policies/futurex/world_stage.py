"""FutureX's world stage: f and π frozen, W, E_traj, S and G trained on the deployed encoder's own latents.

Why (issue 13, item 2; ``docs/research/world_model_diagnosis.md``). The joint stage (``train.py``) trains W
against the latents of an EMA copy of the encoder, while the policy that drives has only the online encoder:
the online z⁰ and its own future encodings are what a thinking call meets in closed loop. Measured on
futurex2_k2's behaviour cloning (``benchmarks/imagination_error.py``, the model's own encoder on both sides,
1986 frames), its rollout was 38 % *worse* than copying z⁰ at +2 s (nerr 0.234 vs 0.170) and 28 % worse at
+4 s (0.410 vs 0.320), worst where the ego stands (0.112 vs 0.017): W had learnt the EMA encoder's space, which
lags the online one. Freezing the encoder removes the gap by construction: the targets are the deployed encoder's encodings.

What this stage does, from ``init_weights`` (a joint-stage FutureX checkpoint), or with f and π taken from
``perception_weights`` (e.g. the ltf baseline: ``world_stage_model``):

1. Encodes every frame of the data once with the frozen encoder (eval mode, as a planning call does):
   Z [N, L, C], and π's plan w = π(z⁰) [N, T, 3]. The BEV never goes through the CNN again, so an epoch costs
   seconds, not minutes. With ``world_augment`` it also encodes the shifted/rotated copy (±1 m, ±10°, the joint
   stage's augmentation) of every training and validation frame: Z_aug, w_aug and the labels in that frame.
   Why: π was trained on both copies and has learnt to steer back to the lane from an offset; an S trained on
   clean frames only never sees such a state and undoes the recovery (futurex2_k2_on_ltf2_dagger2 on augmented
   frames: w_ref's lateral error at +0.5 s 0.44 m vs w's 0.29 m, on clean ones 0.04 vs 0.17), and in closed loop,
   where the ego is always a little off the expert's path, it swung wide in right turns into the oncoming lane
   (``results/diagnosis/futurex_all_oncoming_lane.md``).
2. Trains, per batch of valid frames i with targets ẑ^(k) = Z[i + k·N]:
   - L_lat = (1/K) Σ_k ||W-rollout on w_gt − ẑ^(k)||² / V_k (``latent_nmse``; V_k the training targets' exact
     total variance): W learns the future the expert's motion produced (``latent_plan: w_gt`` of the joint
     stage); the rollout on π's own plan w, which a thinking call makes, is what validation scores;
   - S reads the rollout on w **detached**, so W is trained by L_lat alone (in the joint stage S's trajectory
     gradient into W was 7-35x L_lat's: W served S as an extra feature layer, not as a predictor);
     e_ref = L1(w + S(z⁰, rollout on w; w), w_gt), L_traj = mean(g·e_ref) + β·mean(e_ref) (β =
     ``refine_all_weight``; π is frozen, so this is the decoupled form), g = 1[r > α];
   - L_auto = BCE(G(z⁰), g), G on the frozen z⁰.
   With ``world_augment`` a share ``augment_share`` of the samples takes z⁰, w and w_gt from the augmented copy;
   those rows count in L_traj and L_auto, not in L_lat (their future latents are the clean frames', seen from
   where the expert really was).
3. Validates on the held-out routes of the joint stage's split (same seed, same routes) and ships the epoch
   with the lowest val_l1_wref, as the joint stage does (``train.ship_best``); with ``world_augment`` the lowest
   val_l1_wref_mix, the mean of the clean and the augmented validation frames' (each metric also as ``*_aug``).

Not resumable: an interrupted stage starts again (it takes minutes); ``--resume`` is accepted and ignored.
"""

from __future__ import annotations

import dataclasses
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

from policies.futurex.curves import plot_curves, write_loss_rows
from policies.futurex.data import DatasetArrays, FrameInputs, unpack_bev
from policies.futurex.dataset import cache_files, load_augmented_rows, load_caches
from policies.futurex.losses import auto_loss, improvement_ratio, latent_nmse, pose_weight_tensor, traj_l1
from policies.futurex.model import THINK_THRESHOLD, FutureX, FutureXConfig
from policies.futurex.policy import load_checkpoint, save_checkpoint
from policies.futurex.train import epoch_samples, extra_root_mask, ship_best, train_val_frames
from policies.futurex.train_config import TrainConfig

TRAINED = ("traj_encoder", "world", "summarizer", "switch")  # the modules this stage trains; f and π stay frozen


@dataclasses.dataclass
class FrozenLatents:
    """The frozen encoder's latents of every frame and π's plans on them (float32, CPU); with the augmented copy
    of some frames (``world_augment``) its latents, plans and labels too."""

    z: torch.Tensor  # [N, L, C] f(x_i), clean frames
    w: torch.Tensor  # [N, T, 3] π(z_i)
    w_gt: torch.Tensor  # [N, T, 3] the expert's future, clean ego frame
    aug_row: np.ndarray | None = None  # int64 [N]: row of frame i in z_aug, -1 for a frame without its copy
    z_aug: torch.Tensor | None = None  # [A, L, C] f of the shifted/rotated copy
    w_aug: torch.Tensor | None = None  # [A, T, 3] π on it
    w_gt_aug: torch.Tensor | None = None  # [A, T, 3] the expert's future in the shifted/rotated ego frame

    def with_augmented(self, rows: np.ndarray, z: torch.Tensor, w: torch.Tensor, w_gt: torch.Tensor) -> FrozenLatents:
        """These latents plus the augmented copy of frames ``rows`` (int [A]) as z [A, L, C], w and w_gt [A, T, 3]."""
        aug_row = np.full(len(self.z), -1, np.int64)
        aug_row[rows] = np.arange(len(rows))
        return dataclasses.replace(self, aug_row=aug_row, z_aug=z, w_aug=w, w_gt_aug=w_gt)


@torch.no_grad()
def encode_inputs(model: FutureX, inputs: FrameInputs, channels: int, batch_size: int = 128, quiet: bool = False,
                  desc: str = "encode frames") -> tuple[torch.Tensor, torch.Tensor]:
    """(z [N, L, C], π's plan w [N, T, 3]) of N frames' inputs (eval mode: the planner's own forward)."""
    from tqdm import tqdm

    model.eval()
    n = len(inputs.speed)
    cfg = model.cfg
    z = torch.empty((n, cfg.grid * cfg.grid + 1, cfg.token_dim))  # [N, L, C]
    w = torch.empty((n, cfg.horizon, 3))  # [N, T, 3]
    for a in tqdm(range(0, n, batch_size), desc=desc, unit="batch", file=sys.stderr, disable=quiet, mininterval=5):
        sl = slice(a, min(a + batch_size, n))
        zb = model.encode(torch.from_numpy(unpack_bev(inputs.bev[sl], channels)),  # uint8 [B, C, H, W]
                          torch.from_numpy(np.asarray(inputs.speed[sl], np.float32)),
                          torch.from_numpy(np.asarray(inputs.target_point[sl], np.float32)),
                          torch.from_numpy(np.asarray(inputs.command[sl], np.int64)))  # [B, L, C]
        z[sl] = zb
        w[sl] = model.policy(zb)
    return z, w


def encode_frames(model: FutureX, data: DatasetArrays, batch_size: int = 128, quiet: bool = False) -> FrozenLatents:
    """Z and π's plans for all N clean frames."""
    z, w = encode_inputs(model, data.clean, data.channels, batch_size, quiet)
    return FrozenLatents(z, w, torch.from_numpy(np.asarray(data.labels_clean, np.float32)))


def trainable_parameters(model: FutureX) -> list[torch.nn.Parameter]:
    """Freeze f and π; the parameters of W, E_traj, S and G (``TRAINED``), which stay trainable."""
    model.requires_grad_(False)
    params = [p for name in TRAINED for p in getattr(model, name).parameters()]
    for p in params:
        p.requires_grad_(True)
    return params


def target_variances(lat: FrozenLatents, idx: np.ndarray, seg_len: int, segments: int) -> list[float]:
    """V_k = Σ_d Var(ẑ^(k)_d) over the frames idx (population), k = 1..K."""
    out = []
    for k in range(segments):
        t = lat.z[idx + (k + 1) * seg_len].double().flatten(1)  # [n, L·C]
        out.append(float(t.var(dim=0, unbiased=False).sum()))
    return out


class WorldObjective:
    """One batch's loss of the world stage (module docstring, item 2)."""

    def __init__(self, cfg: TrainConfig, model: FutureX, total_var: list[float]) -> None:
        self.cfg = cfg
        self.model = model
        self.total_var = total_var  # [K]
        self.pose_weights = pose_weight_tensor(cfg.pose_weights, model.cfg.horizon)  # [T] or None

    def batch(self, lat: FrozenLatents, idx: np.ndarray, use_aug: np.ndarray | None = None) -> dict[str, Any]:
        """Frames ``idx`` [B]; rows where ``use_aug`` (bool [B]) take z⁰, w and w_gt from the augmented copy
        (every such frame must have one). ``clean`` [B] marks the rows L_lat scores."""
        n = self.model.cfg.seg_len
        t = torch.from_numpy(idx)
        b: dict[str, Any] = {"z0": lat.z[t], "w": lat.w[t], "w_gt": lat.w_gt[t],
                             "clean": torch.ones(len(idx), dtype=torch.bool),
                             "targets": [lat.z[t + (k + 1) * n] for k in range(self.model.cfg.segments)]}
        if use_aug is not None and use_aug.any():
            assert lat.aug_row is not None and lat.z_aug is not None
            assert lat.w_aug is not None and lat.w_gt_aug is not None
            rows = lat.aug_row[idx[use_aug]]
            if (rows < 0).any():
                raise ValueError(f"frames {idx[use_aug][rows < 0][:5].tolist()} have no augmented copy")
            mask, r = torch.from_numpy(use_aug), torch.from_numpy(rows)
            for key, src in (("z0", lat.z_aug), ("w", lat.w_aug), ("w_gt", lat.w_gt_aug)):
                b[key] = b[key].index_put((mask,), src[r])  # the clean rows' tensor with the copy's rows put in
            b["clean"] = ~mask
        return b

    def forward(self, b: dict[str, Any]) -> dict[str, Any]:
        """Rollouts on w_gt of the clean rows (for L_lat) and on w (S's input, detached), the refined plan and the
        switch logit."""
        m = self.model
        assert m.summarizer is not None and m.switch is not None
        clean = b["clean"]
        on_gt = m.rollout(b["z0"][clean], b["w_gt"][clean]) if bool(clean.any()) else []  # K × [B_clean, L, C]
        with torch.no_grad():
            on_w = m.rollout(b["z0"], b["w"])  # K × [B, L, C]
        w_ref = b["w"] + m.summarizer([b["z0"], *on_w], b["w"])  # [B, T, 3]
        return {"on_gt": on_gt, "on_w": on_w, "w_ref": w_ref, "d_logit": m.switch(b["z0"])}

    def loss(self, b: dict[str, Any]) -> tuple[torch.Tensor, dict[str, float]]:
        cfg = self.cfg
        out = self.forward(b)
        e_init = traj_l1(b["w"], b["w_gt"], self.pose_weights)  # [B], constant: π is frozen
        e_ref = traj_l1(out["w_ref"], b["w_gt"], self.pose_weights)  # [B]
        g = (improvement_ratio(e_init, e_ref) > cfg.alpha).float()  # [B]
        l_traj = (g * e_ref).mean() + cfg.refine_all_weight * e_ref.mean()
        clean = b["clean"]
        l_lat = (latent_nmse(out["on_gt"], [t[clean] for t in b["targets"]], self.total_var) if bool(clean.any())
                 else torch.zeros(()))
        l_auto = auto_loss(out["d_logit"], g)
        total = l_traj + cfg.lambda_lat * l_lat + 0.1 * l_auto  # λ2 = 0.1 (SPEC §10)
        return total, {"total": float(total.detach()), "traj": float(l_traj.detach()), "lat": float(l_lat.detach()),
                       "auto": float(l_auto.detach()), "e_init": float(e_init.mean()),
                       "e_ref": float(e_ref.detach().mean()), "think_ratio": float(g.mean())}

    @torch.no_grad()
    def validate(self, lat: FrozenLatents, idx: np.ndarray) -> dict[str, float]:
        """Held-out metrics: trajectory L1 (poses alike, as the joint stage's validation), the switch, and the
        imagination error of the rollout on w (what a thinking call makes) against copying z⁰, both scored on
        the deployed encoder's own future latents and divided by the targets' total variance. With the
        augmented copy, the trajectory and switch metrics of the copy as ``*_aug`` and ``val_l1_wref_mix``,
        the mean of val_l1_wref and val_l1_wref_aug."""
        row = self._validate(lat, idx, aug=False)
        if lat.aug_row is not None:
            aug = self._validate(lat, idx, aug=True)
            row |= {f"{k}_aug": v for k, v in aug.items()}
            row["val_l1_wref_mix"] = 0.5 * (row["val_l1_wref"] + row["val_l1_wref_aug"])
        return row

    def _validate(self, lat: FrozenLatents, idx: np.ndarray, aug: bool) -> dict[str, float]:
        cfg, m = self.cfg, self.model
        m.eval()
        k_segs = 0 if aug else m.cfg.segments  # latents are scored on clean frames only
        sums: dict[str, float] = {}
        for a in range(0, len(idx), cfg.batch_size):
            bi = idx[a:a + cfg.batch_size]
            b = self.batch(lat, bi, np.ones(len(bi), bool) if aug else None)
            out = self.forward(b)
            e_init, e_ref = traj_l1(b["w"], b["w_gt"]), traj_l1(out["w_ref"], b["w_gt"])  # [B]
            g = (improvement_ratio(e_init, e_ref) > cfg.alpha).float()
            think = torch.sigmoid(out["d_logit"]) > THINK_THRESHOLD  # [B]
            parts = {"val_l1_w": e_init, "val_l1_wref": e_ref, "val_l1_auto": torch.where(think, e_ref, e_init),
                     "val_think_share": think.float(), "val_g_share": g,
                     "val_switch_acc": (think.float() == g).float()}
            for k in range(k_segs):
                tgt = b["targets"][k].flatten(1)  # [B, L·C]
                parts[f"val_sse_rollout_k{k + 1}"] = (out["on_w"][k].flatten(1) - tgt).pow(2).sum(1)
                parts[f"val_sse_rollout_wgt_k{k + 1}"] = (out["on_gt"][k].flatten(1) - tgt).pow(2).sum(1)
                parts[f"val_sse_copy_k{k + 1}"] = (b["z0"].flatten(1) - tgt).pow(2).sum(1)
            for key, v in parts.items():
                sums[key] = sums.get(key, 0.0) + float(v.double().sum())
        m.train()
        n = max(len(idx), 1)
        row = {key: v / n for key, v in sums.items() if not key.startswith("val_sse_")}
        if not k_segs:
            return row
        var = target_variances(lat, idx, m.cfg.seg_len, k_segs)
        for k in range(k_segs):
            for what in ("rollout", "rollout_wgt", "copy"):
                row[f"val_nerr_{what}_k{k + 1}"] = sums[f"val_sse_{what}_k{k + 1}"] / n / max(var[k], 1e-9)
            row[f"val_target_var_k{k + 1}"] = var[k]
        return row


def world_stage_model(cfg: TrainConfig) -> tuple[FutureX, FutureXConfig, dict[str, Any]]:
    """The model the world stage starts from, and the manifest of where it came from.

    ``init_weights`` (a FutureX checkpoint) gives the architecture and every module's start; without it the model
    is built fresh from ``cfg.model`` (W, E_traj, S, G from their initialisation, seeded). ``perception_weights``
    (a FutureX or ltf checkpoint) then replaces f and π, which this stage freezes: a world stage on top of an ltf
    baseline makes FutureX's Instant that baseline's plans exactly, so Thinking − Instant is the effect of
    thinking alone."""
    where = f"train config {cfg.name!r}"
    if cfg.init_weights:
        model, model_cfg, manifest = load_checkpoint(cfg.init_weights)
        if not model_cfg.world_model:
            raise ValueError(f"{where}: init_weights {cfg.init_weights} is an ltf checkpoint")
    elif cfg.perception_weights:
        model_cfg = FutureXConfig.from_dict(cfg.model | {"world_model": True})
        model, manifest = FutureX(model_cfg), {}
    else:
        raise ValueError(f"{where}: 'stage: world' needs 'init_weights' (a FutureX checkpoint) or "
                         "'perception_weights' (the checkpoint whose f and π it freezes)")
    if cfg.perception_weights:
        donor, _, donor_manifest = load_checkpoint(cfg.perception_weights)
        for name in ("encoder", "policy"):
            try:
                getattr(model, name).load_state_dict(getattr(donor, name).state_dict())
            except RuntimeError as exc:
                raise ValueError(f"{where}: perception_weights {cfg.perception_weights}: its {name} does not fit the "
                                 f"world stage's model ({exc})") from None
        manifest = {"perception": {k: donor_manifest.get(k) for k in ("kind", "training_data", "epochs")}} | {
            k: manifest.get(k) for k in ("training_data", "epochs", "train_config") if k in manifest}
    return model, model_cfg, manifest


def record_epoch(cfg: TrainConfig, rows: list[dict[str, float]], model: FutureX, model_cfg: FutureXConfig,
                 samples: tuple[int, int], init_manifest: dict[str, Any]) -> None:
    """After an epoch of a frozen-encoder stage (this one, the instant stage): the loss rows (``rows[-1]`` the epoch's)
    to ``<out_dir>/<name>_losses.csv`` and its curves, the epoch's checkpoint with its manifest (``samples``: the
    (train, validation) sample counts), and a line on stderr."""
    out_dir = Path(cfg.out_dir)
    row = rows[-1]
    epoch = int(row["epoch"])
    write_loss_rows(out_dir / f"{cfg.name}_losses.csv", rows)
    plot_curves(out_dir / f"{cfg.name}_losses.csv", out_dir / f"{cfg.name}_curves.png")
    manifest = {
        "training_data": {"root": cfg.data_root, "extra_roots": list(cfg.extra_data_roots),
                          "init_weights": cfg.init_weights, "train_samples": int(samples[0]),
                          "val_samples": int(samples[1])},
        "epochs": epoch, "train_config": dataclasses.asdict(cfg), "started_from": init_manifest}
    save_checkpoint(out_dir / f"{cfg.name}_epoch{epoch}.pt", model, model_cfg, manifest)
    print(f"epoch {epoch}: " + ", ".join(f"{k}={v:.4g}" for k, v in row.items() if isinstance(v, float)),
          file=sys.stderr)


def train_world(cfg: TrainConfig, quiet: bool = False) -> Path:
    """Run the world stage of ``cfg`` (``stage: world``); returns the shipped checkpoint."""
    if cfg.kind != "futurex":
        raise ValueError(f"train config {cfg.name!r}: 'stage: world' needs kind 'futurex', got {cfg.kind!r}")
    if cfg.latent_loss != "nmse" or cfg.latent_plan != "w_gt":
        raise ValueError(f"train config {cfg.name!r}: the world stage trains L_lat as 'latent_loss: nmse' on "
                         f"'latent_plan: w_gt' only, got {cfg.latent_loss!r} / {cfg.latent_plan!r}")
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    torch.set_num_threads(cfg.threads)
    model, model_cfg, init_manifest = world_stage_model(cfg)
    caches = cache_files(cfg)
    # the clean copy only (five roots' BEVs are 17.8 GB with the augmented one, which beside z's 33 KB a frame would
    # not fit 24 GiB); the augmented copy of the frames trained and validated on is read afterwards
    data = load_caches(caches, int(model_cfg.horizon), augmented=False)
    train_idx, val_idx = train_val_frames(cfg, data)  # the joint stage's split, so the same validation set
    extra = extra_root_mask(data, train_idx)  # [N_train] from a DAgger round
    t0 = time.perf_counter()
    lat = encode_frames(model, data, quiet=quiet)
    speed, command, channels = data.clean.speed, data.clean.command, data.channels
    del data  # the BEVs are not needed again
    if cfg.world_augment:
        copied = np.union1d(train_idx, val_idx)  # [A] ascending
        bev_a, tp_a, lab_a = load_augmented_rows(caches, copied)
        z_a, w_a = encode_inputs(model, FrameInputs(bev_a, speed[copied], tp_a, command[copied]), channels,
                                 quiet=quiet, desc="encode augmented frames")
        del bev_a
        lat = lat.with_augmented(copied, z_a, w_a, torch.from_numpy(np.asarray(lab_a, np.float32)))
    copies = 0 if lat.z_aug is None else len(lat.z_aug)
    print(f"{cfg.name}: encoded {len(lat.z)} frames" + (f" and {copies} augmented copies" if copies else "") +
          f" in {time.perf_counter() - t0:.0f} s; {len(train_idx)} train ({int(extra.sum())} from extra roots) / "
          f"{len(val_idx)} val samples", file=sys.stderr)
    params = trainable_parameters(model)
    model.train()
    objective = WorldObjective(cfg, model, target_variances(lat, train_idx, model_cfg.seg_len, model_cfg.segments))
    opt = torch.optim.Adam(params, lr=cfg.lr, weight_decay=cfg.weight_decay)
    Path(cfg.out_dir).mkdir(parents=True, exist_ok=True)
    rows: list[dict[str, float]] = [{"epoch": 0, "minutes": 0.0, "samples": 0} | objective.validate(lat, val_idx)]
    print("epoch 0 (init): " + ", ".join(f"{k}={v:.4g}" for k, v in rows[0].items() if isinstance(v, float)),
          file=sys.stderr)
    t0 = time.perf_counter()
    for epoch in range(1, cfg.epochs + 1):
        perm = epoch_samples(cfg, rng, train_idx, extra)
        use_aug = rng.random(len(perm)) < cfg.augment_share if cfg.world_augment else None  # bool [S]
        sums: dict[str, float] = {}
        steps = 0
        for a in range(0, len(perm) - cfg.batch_size + 1, cfg.batch_size):
            sl = slice(a, a + cfg.batch_size)
            loss, parts = objective.loss(objective.batch(lat, perm[sl], None if use_aug is None else use_aug[sl]))
            opt.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(params, 5.0)
            opt.step()
            for k, v in parts.items():
                sums[k] = sums.get(k, 0.0) + v
            steps += 1
        minutes = (time.perf_counter() - t0) / 60.0
        row = {"epoch": epoch, "minutes": round(minutes, 2), "samples": steps * cfg.batch_size}
        row |= {k: v / max(steps, 1) for k, v in sums.items()} | objective.validate(lat, val_idx)
        rows.append(row)
        record_epoch(cfg, rows, model, model_cfg, (len(train_idx), len(val_idx)), init_manifest)
        if minutes > cfg.max_minutes:
            break
    return ship_best(cfg, rows[1:], "val_l1_wref_mix" if cfg.world_augment else None)

