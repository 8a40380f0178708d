"""Short open-loop ablations of FutureX's world model and losses (issue 13, item 2).

    .venv/bin/python benchmarks/world_model_ablation.py --data /tmp/fx_data --variants asis,nmse_ema,... \
        --minutes 4 --out /tmp/fx_ablation [--seed 0]
    .venv/bin/python benchmarks/world_model_ablation.py --probe --weights policies/futurex/weights/futurex_k2.pt ...

Two kinds of experiment, both on the same route split of one small dataset (policies.futurex.data):

``--probe`` (frozen latents): the encoder and π of a trained checkpoint are frozen, their latents of every
frame precomputed once, and a fresh E_traj + W is trained on L_lat alone. It asks whether W *can*
predict the +2 s / +4 s latents better than copying z^(0), separating W's capacity and its conditioning
(π's plan w vs the expert's w_gt) from the joint training.

joint (default): short training runs from scratch of the whole model, constructed here (no edit of
policies/futurex/), with the loss of policies.futurex.losses re-assembled so that each variant changes
one thing. Each run stops after ``--minutes`` of wall time and reports, on the validation routes: L1 of
w and w_ref (SPEC's mean over T × 3), the error of the TransFuser target speed ||w1 − w0|| / 0.5 s that
the controller drives, stop recall (expert target speed < 0.4 m/s and the plan's too), and the
imagination error of benchmarks/imagination_error.py (rollout on w vs copy-z^(0), normalised by the
targets' total variance, with the targets' effective rank), at a few points along training.
"""

from __future__ import annotations

import argparse
import copy
import csv
import dataclasses
import glob
import json
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from imagination_error import (  # benchmarks/ (script dir)
    collect_latents,
    effective_rank,
    heldout_routes,
    nerr,
    total_variance,
)

from policies.futurex.data import DatasetArrays, root_cache, split_by_route, thin_standing
from policies.futurex.dataset import load_caches
from policies.futurex.losses import auto_loss, improvement_ratio, think_flag, traj_l1, traj_loss
from policies.futurex.model import FutureX, FutureXConfig, LatentWorldModel, TrajectoryEncoder
from policies.futurex.policy import load_checkpoint
from policies.futurex.train import Batcher

REPO = Path(__file__).resolve().parents[1]  # the repository root
PLAN_DT_S = 0.5  # [s] waypoint spacing
BRAKE_SPEED_MPS = 0.4  # [m/s] the controller brakes below this target speed (harness.act.control)


@dataclass(frozen=True)
class Variant:
    """One joint-training ablation; the defaults are today's futurex_k2 training (README, train.py)."""

    name: str
    lambda_lat: float = 0.1  # λ1
    lambda_auto: float = 0.1  # λ2
    latent_loss: str = "l1"  # "l1" (SPEC: mean |ẑ − z|) | "nmse" (||ẑ − z||² / running total variance of ẑ)
    target: str = "online"  # "online" (SPEC: the current encoder, no grad) | "ema" (EMA copy of the encoder)
    ema_decay: float = 0.99  # EMA target encoder momentum per step
    detach_z0: bool = False  # feed z0.detach() to W: L_lat cannot shape the encoder
    cond: str = "w"  # W's plan in training: "w" (π's, detached: as today) | "wgt" (the expert's, for L_lat AND S:
    #   leaks w_gt into S's input, so w_ref is not valid) | "wgt_lat" (L_lat on a w_gt rollout, S on a w rollout)
    refine_all_weight: float = 0.25  # β (train.py)
    decouple_beta: bool = False  # the β term (and S's e_ref) sees w.detach() + offsets: β cannot move π
    pose_weights: tuple[float, ...] = ()  # [T] per-pose weights of the trajectory L1 (normalised to mean 1); () = equal
    n_world_layers: int = 2  # W's depth


VARIANTS = {
    "asis": Variant("asis"),
    "nmse_ema": Variant("nmse_ema", latent_loss="nmse", target="ema"),
    "nmse_ema_wgt": Variant("nmse_ema_wgt", latent_loss="nmse", target="ema", cond="wgt"),
    "lat1": Variant("lat1", lambda_lat=1.0),
    "near": Variant("near", pose_weights=(4, 4, 2, 2, 1, 1, 1, 1)),
    "beta1": Variant("beta1", refine_all_weight=1.0),
    "beta1_dec": Variant("beta1_dec", refine_all_weight=1.0, decouple_beta=True),
    "lat1_nmse_ema_wgt": Variant("lat1_nmse_ema_wgt", lambda_lat=1.0, latent_loss="nmse", target="ema", cond="wgt"),
    "lat1_nmse_ema_wgtlat": Variant("lat1_nmse_ema_wgtlat", lambda_lat=1.0, latent_loss="nmse", target="ema",
                                    cond="wgt_lat"),
    "nmse_ema_wgt_near_dec": Variant("nmse_ema_wgt_near_dec", latent_loss="nmse", target="ema", cond="wgt",
                                     pose_weights=(4, 4, 2, 2, 1, 1, 1, 1), refine_all_weight=1.0, decouple_beta=True),
}


class TargetStats:
    """Running (EMA) per-entry mean and variance of the latent targets, for the scale-free "nmse" L_lat."""

    def __init__(self, decay: float = 0.99) -> None:
        self.decay, self.mean, self.var = decay, None, None  # [L, C] each once seen

    def update(self, t: torch.Tensor) -> float:
        """t [B, L, C] (detached); returns the current total variance Σ_d Var_d."""
        m, v = t.mean(0), t.var(0, unbiased=False)  # [L, C]
        if self.mean is None:
            self.mean, self.var = m, v
        else:
            self.mean = self.decay * self.mean + (1 - self.decay) * m
            self.var = self.decay * self.var + (1 - self.decay) * (v + (m - self.mean) ** 2)
        assert self.var is not None
        return float(self.var.sum())


def rollout(model: FutureX, z0: torch.Tensor, plan: torch.Tensor) -> list[torch.Tensor]:
    """z^(1..K) [B, L, C] each, from z0 [B, L, C] and a plan [B, T, 3] (detached), as FutureX.think."""
    return model.rollout(z0, plan.detach())


def step_loss(model: FutureX, target_enc: torch.nn.Module, b: dict, v: Variant, stats: TargetStats,
              pose_w: torch.Tensor | None) -> tuple[torch.Tensor, dict[str, float]]:
    """The variant's total loss of one batch; parts as floats."""
    assert model.summarizer is not None and model.switch is not None
    z0 = model.encode(*b["x"])  # [B, L, C]
    w = model.policy(z0)  # [B, T, 3]
    w_gt = b["w_gt"]  # [B, T, 3]
    plan = w_gt if v.cond == "wgt" else w  # W's conditioning in training
    z_in = z0.detach() if v.detach_z0 else z0  # [B, L, C]
    chain_s = rollout(model, z_in, plan)  # K × [B, L, C]: what S reads
    chain = rollout(model, z_in, w_gt) if v.cond == "wgt_lat" else chain_s  # K × [B, L, C]: what L_lat supervises
    offsets = model.summarizer([z0, *chain_s], w.detach())  # [B, T, 3]
    w_ref = w + offsets  # [B, T, 3] (π keeps its gradient, as FutureX.think)
    w_ref_s = w.detach() + offsets if v.decouple_beta else w_ref  # what the e_ref terms see
    with torch.no_grad():
        z_t = [target_enc(*f) for f in b["future"]]  # K × [B, L, C] detached targets
    e_init = traj_l1(w, w_gt, pose_w)  # [B]
    e_ref = traj_l1(w_ref_s, w_gt, pose_w)  # [B]
    g = think_flag(improvement_ratio(e_init, e_ref))  # [B]
    l_traj = traj_loss(e_init, e_ref, g) if not v.decouple_beta else (e_init.mean() + (g * e_ref).mean())
    tv = stats.update(torch.stack(z_t).flatten(0, 1)) if v.latent_loss == "nmse" else 1.0
    terms = []
    for zp, zt in zip(chain, z_t):
        if v.latent_loss == "nmse":
            terms.append((zp - zt).pow(2).flatten(1).sum(1).mean() / max(tv, 1e-6))
        else:
            terms.append((zp - zt).abs().mean())
    l_lat = torch.stack(terms).mean()
    l_auto = auto_loss(model.switch(z0), g)
    total = l_traj + v.lambda_lat * l_lat + v.lambda_auto * l_auto + v.refine_all_weight * e_ref.mean()
    with torch.no_grad():
        lat_l1 = torch.stack([(zp - zt).abs().mean() for zp, zt in zip(chain, z_t)]).mean()
    return total, {"total": float(total.detach()), "traj": float(l_traj.detach()), "lat": float(l_lat.detach()),
                   "auto": float(l_auto.detach()), "lat_l1": float(lat_l1), "g": float(g.mean())}


@torch.no_grad()
def evaluate(model: FutureX, data: DatasetArrays, val_idx: np.ndarray, batch_size: int = 64) -> dict[str, float]:
    """Validation metrics (clean inputs): trajectory L1s, target-speed error, stop recall, imagination error."""
    model.eval()
    val_idx = val_idx[:: max(1, len(val_idx) // 800)]  # [≤ 2·800] fixed stride
    batcher = Batcher(data, model.cfg.seg_len, model.cfg.segments, torch.device("cpu"))
    sums: dict[str, float] = {}
    stops = hits = 0
    for a in range(0, len(val_idx), batch_size):
        b = batcher.batch(val_idx[a:a + batch_size], None)
        out = model(*b["x"], mode="thinking")
        gt = b["w_gt"]  # [B, T, 3]
        v_gt = (gt[:, 1, :2] - gt[:, 0, :2]).norm(dim=-1) / PLAN_DT_S  # [B] [m/s]
        assert out.w_ref is not None
        for name, p in (("w", out.w), ("wref", out.w_ref)):
            v_p = (p[:, 1, :2] - p[:, 0, :2]).norm(dim=-1) / PLAN_DT_S  # [B] [m/s]
            parts = {f"l1_{name}": traj_l1(p, gt, None), f"l1near_{name}": (p[:, :2] - gt[:, :2]).abs().mean((1, 2)),
                     f"speed_err_{name}": (v_p - v_gt).abs(), f"speed_bias_{name}": v_p - v_gt}
            for k, t in parts.items():
                sums[k] = sums.get(k, 0.0) + float(t.sum())
            if name == "w":
                stop = v_gt < BRAKE_SPEED_MPS
                stops += int(stop.sum())
                hits += int((stop & (v_p < BRAKE_SPEED_MPS)).sum())
            else:
                stop = v_gt < BRAKE_SPEED_MPS
                sums["stop_hits_wref"] = sums.get("stop_hits_wref", 0.0) + float((stop & (v_p < BRAKE_SPEED_MPS)).sum())
    n = len(val_idx)
    res = {k: v / n for k, v in sums.items() if k != "stop_hits_wref"}
    res["stop_recall_w"] = hits / max(stops, 1)
    res["stop_recall_wref"] = sums.get("stop_hits_wref", 0.0) / max(stops, 1)
    lat = collect_latents(model, data, val_idx[:: max(1, len(val_idx) // 400)], batch_size)
    for k in range(lat.targets.shape[0]):
        t = lat.targets[k]  # [n, L, C]
        tv = total_variance(t)
        res[f"k{k + 1}_nerr_rollout_w"] = nerr(lat.rollout_w[k], t, tv)
        res[f"k{k + 1}_nerr_rollout_wgt"] = nerr(lat.rollout_wgt[k], t, tv)
        res[f"k{k + 1}_nerr_copy"] = nerr(lat.z0, t, tv)
        res[f"k{k + 1}_target_var"] = tv
        res[f"k{k + 1}_erank_flat"] = effective_rank(t.flatten(1))
        res[f"k{k + 1}_erank_token"] = effective_rank(t[:200].flatten(0, 1))
        res[f"k{k + 1}_l1_rollout_w"] = float((lat.rollout_w[k] - t).abs().mean())
        res[f"k{k + 1}_l1_copy"] = float((lat.z0 - t).abs().mean())
    model.train()
    return res


def load_split(root: Path, seed: int, init: Path | None,
               keep_standing: float = 0.25) -> tuple[DatasetArrays, np.ndarray, np.ndarray]:
    """Dataset and (train, val) frame indices. With ``init``, validation = the routes that checkpoint was
    not trained on (its own validation split, benchmarks/imagination_error.heldout_routes), so that
    fine-tuning from it is validated on unseen routes; else split_by_route(0.15, seed)."""
    cache, data = root_cache(root, 8, seed=0)
    data = data if data is not None else load_caches([cache], 8)
    if init is not None:
        manifest = json.loads(init.with_suffix(".json").read_text())
        held = heldout_routes(manifest, sorted(glob.glob(str(REPO / "networks" / "train_*.yaml"))))
        if not held & set(data.route_key):
            raise ValueError(f"{root}: none of {init}'s held-out routes {sorted(held)} is in the dataset")
        is_val = np.isin(np.array(data.route_key), sorted(held))[data.episode]  # [N]
        idx = np.flatnonzero(data.valid)
        train_idx, val_idx = idx[~is_val[idx]], idx[is_val[idx]]
    else:
        train_idx, val_idx = split_by_route(data, 0.15, seed)
    train_idx = thin_standing(data, train_idx, keep_standing, seed)
    return data, train_idx, val_idx


def run_variant(v: Variant, data: DatasetArrays, train_idx: np.ndarray, val_idx: np.ndarray, seed: int,
                minutes: float, eval_every_min: float, out: Path, init: Path | None,
                lr: float, eval_init: bool = True) -> list[dict[str, object]]:
    """Train one variant (from scratch, or fine-tune ``init``) for ``minutes``; evaluate at 0, every
    ``eval_every_min`` and at the end."""
    if init is not None:
        model, cfg, _ = load_checkpoint(init)
        model.train()
    else:
        gen = torch.Generator().manual_seed(seed)
        cfg = FutureXConfig(segments=2, n_world_layers=v.n_world_layers)
        with torch.random.fork_rng():
            torch.manual_seed(int(torch.randint(0, 2**31 - 1, (1,), generator=gen)))  # init seeded by the argument
            model = FutureX(cfg)
    target_enc = copy.deepcopy(model.encoder).requires_grad_(False) if v.target == "ema" else model.encoder
    rng = np.random.default_rng(seed)
    batcher = Batcher(data, cfg.seg_len, cfg.segments, torch.device("cpu"))
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    pose_w = None
    if v.pose_weights:
        pw = torch.tensor(v.pose_weights, dtype=torch.float32)  # [T]
        pose_w = pw / pw.mean()
    stats = TargetStats()
    rows: list[dict[str, object]] = []
    if init is not None and eval_init:
        row0: dict[str, object] = {"variant": v.name, "seed": seed, "step": 0, "minutes": 0.0, "init": init.stem}
        rows.append(row0 | evaluate(model, data, val_idx))
        print(json.dumps(rows[-1]), file=sys.stderr, flush=True)
    t0, next_eval, step = time.perf_counter(), eval_every_min, 0
    train_sums: dict[str, float] = {}
    n_sums = 0
    while True:
        idx = rng.choice(train_idx, 64, replace=False)
        b = batcher.batch(idx, rng.random(64) < 0.5)
        loss, parts = step_loss(model, target_enc, b, v, stats, pose_w)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 5.0)
        opt.step()
        if v.target == "ema":
            with torch.no_grad():
                for pt, po in zip(target_enc.parameters(), model.encoder.parameters()):
                    pt.lerp_(po, 1.0 - v.ema_decay)
        step += 1
        for k, x in parts.items():
            train_sums[k] = train_sums.get(k, 0.0) + x
        n_sums += 1
        elapsed = (time.perf_counter() - t0) / 60.0
        if elapsed >= next_eval or elapsed >= minutes:
            row: dict[str, object] = {"variant": v.name, "seed": seed, "step": step, "minutes": round(elapsed, 2),
                                      "init": init.stem if init is not None else "scratch"}
            row |= {f"train_{k}": x / n_sums for k, x in train_sums.items()}
            row |= evaluate(model, data, val_idx)
            rows.append(row)
            print(json.dumps({k: (round(x, 4) if isinstance(x, float) else x) for k, x in row.items()}),
                  file=sys.stderr, flush=True)
            train_sums, n_sums = {}, 0
            next_eval += eval_every_min
            if elapsed >= minutes:
                break
    write_rows(rows, out / "joint.csv")
    return rows


# ---------------------------------------------------------------- probe: W on frozen latents


@torch.no_grad()
def frozen_latents(model: FutureX, data: DatasetArrays, idx: np.ndarray) -> dict[str, torch.Tensor]:
    """z0 [N, L, C], targets [K, N, L, C], π's plan w [N, T, 3] and the expert's w_gt [N, T, 3] of frames idx."""
    batcher = Batcher(data, model.cfg.seg_len, model.cfg.segments, torch.device("cpu"))
    z0s, tg, ws, gts = [], [], [], []
    for a in range(0, len(idx), 64):
        b = batcher.batch(idx[a:a + 64], None)
        z0 = model.encode(*b["x"])  # [B, L, C]
        z0s.append(z0)
        ws.append(model.policy(z0))
        gts.append(b["w_gt"])
        tg.append(torch.stack([model.encode(*f) for f in b["future"]]))  # [K, B, L, C]
    return {"z0": torch.cat(z0s), "targets": torch.cat(tg, 1), "w": torch.cat(ws), "w_gt": torch.cat(gts)}


def probe(weights: Path, data: DatasetArrays, train_idx: np.ndarray, val_idx: np.ndarray, seed: int,
          minutes: float, out: Path, max_train: int) -> list[dict[str, object]]:
    """Fresh E_traj + W (depth 2 or 4, plain or residual, on w or w_gt) trained on L_lat over frozen latents."""
    model, cfg, _ = load_checkpoint(weights)
    tr = frozen_latents(model, data, train_idx[:: max(1, len(train_idx) // max_train)])
    va = frozen_latents(model, data, val_idx[:: max(1, len(val_idx) // 600)])
    rows: list[dict[str, object]] = []
    settings = [("shipped_W", None), ("l1_w_d2", ("l1", "w", 2)), ("l1_wgt_d2", ("l1", "w_gt", 2)),
                ("nmse_wgt_d2", ("nmse", "w_gt", 2)), ("nmse_wgt_d4", ("nmse", "w_gt", 4))]
    for name, s in settings:
        if s is None:
            te, wm = model.traj_encoder, model.world
        else:
            loss_kind, cond, depth = s
            gen = torch.Generator().manual_seed(seed)
            c2 = dataclasses.replace(cfg, n_world_layers=depth)
            with torch.random.fork_rng():
                torch.manual_seed(int(torch.randint(0, 2**31 - 1, (1,), generator=gen)))
                te, wm = TrajectoryEncoder(c2), LatentWorldModel(c2)
            params = list(te.parameters()) + list(wm.parameters())
            opt = torch.optim.Adam(params, lr=3e-4)
            tv_train = [total_variance(tr["targets"][k]) for k in range(cfg.segments)]
            rng = np.random.default_rng(seed)
            t0 = time.perf_counter()
            te.train()
            wm.train()
            while (time.perf_counter() - t0) / 60.0 < minutes:
                i = torch.from_numpy(rng.choice(len(tr["z0"]), 64, replace=False))
                plan = tr[cond][i]  # [B, T, 3]
                c = te(plan.reshape(len(i), cfg.segments, cfg.seg_len, 3))  # [B, K, C]
                z = tr["z0"][i]  # [B, L, C]
                terms = []
                for k in range(cfg.segments):
                    z = wm(z, c[:, k:k + 1])  # [B, L, C]
                    t = tr["targets"][k, i]  # [B, L, C]
                    terms.append((z - t).abs().mean() if loss_kind == "l1"
                                 else (z - t).pow(2).flatten(1).sum(1).mean() / tv_train[k])
                loss = torch.stack(terms).mean()
                opt.zero_grad(set_to_none=True)
                loss.backward()
                opt.step()
        assert te is not None and wm is not None
        te.eval()
        wm.eval()
        with torch.no_grad():
            for cond_eval in ("w", "w_gt"):
                c = te(va[cond_eval].reshape(len(va["z0"]), cfg.segments, cfg.seg_len, 3))  # [N, K, C]
                z = va["z0"]
                for k in range(cfg.segments):
                    z = wm(z, c[:, k:k + 1])  # [N, L, C]
                    t = va["targets"][k]  # [N, L, C]
                    tv = total_variance(t)
                    rows.append({"weights": weights.stem, "probe": name, "eval_cond": cond_eval, "k": k + 1,
                                 "frames": len(t), "nerr_rollout": nerr(z, t, tv), "nerr_copy": nerr(va["z0"], t, tv),
                                 "l1_rollout": float((z - t).abs().mean()), "l1_copy": float((va["z0"] - t).abs().mean()),
                                 "target_var": tv, "minutes": minutes if s else 0.0})
                    print(json.dumps(rows[-1]), file=sys.stderr, flush=True)
    write_rows(rows, out / f"probe_{weights.stem}.csv")
    return rows


# ---------------------------------------------------------------- inspect: gradients into W, what S reads


def grad_norm(loss: torch.Tensor, params: list[torch.nn.Parameter]) -> float:
    """||∂loss/∂params||₂ (graph kept)."""
    grads = torch.autograd.grad(loss, params, retain_graph=True, allow_unused=True)
    return float(torch.sqrt(sum((g * g).sum() for g in grads if g is not None)))


def inspect(weights: Path, data: DatasetArrays, train_idx: np.ndarray, val_idx: np.ndarray, seed: int,
            out: Path, beta: float, n_batches: int = 4) -> list[dict[str, object]]:
    """(1) Gradient norms on W + E_traj and on the encoder from λ1·L_lat vs from the trajectory terms
    (L_traj + β·mean e_ref, which reach W through S); (2) validation L1 of w_ref when S reads the
    rollout, the chain [z0, z0, z0] (no imagination) or the real future latents (oracle)."""
    model, cfg, _ = load_checkpoint(weights)
    assert model.world is not None and model.traj_encoder is not None and model.summarizer is not None
    batcher = Batcher(data, cfg.seg_len, cfg.segments, torch.device("cpu"))
    rng = np.random.default_rng(seed)
    wm_params = list(model.world.parameters()) + list(model.traj_encoder.parameters())
    enc_params = list(model.encoder.parameters())
    rows: list[dict[str, object]] = []
    model.train()
    sums: dict[str, float] = {}
    for _ in range(n_batches):
        b = batcher.batch(rng.choice(train_idx, 64, replace=False), rng.random(64) < 0.5)
        z0 = model.encode(*b["x"])  # [B, L, C]
        w = model.policy(z0)  # [B, T, 3]
        chain = rollout(model, z0, w)  # K × [B, L, C]
        w_ref = w + model.summarizer([z0, *chain], w.detach())  # [B, T, 3]
        with torch.no_grad():
            z_t = [model.encode(*f) for f in b["future"]]
        e_init, e_ref = traj_l1(w, b["w_gt"], None), traj_l1(w_ref, b["w_gt"], None)  # [B]
        g = think_flag(improvement_ratio(e_init, e_ref))
        l_traj = traj_loss(e_init, e_ref, g) + beta * e_ref.mean()
        l_lat = 0.1 * torch.stack([(zp - zt).abs().mean() for zp, zt in zip(chain, z_t)]).mean()
        for name, loss in (("traj", l_traj), ("lat", l_lat)):
            sums[f"gradW_{name}"] = sums.get(f"gradW_{name}", 0.0) + grad_norm(loss, wm_params) / n_batches
            sums[f"gradEnc_{name}"] = sums.get(f"gradEnc_{name}", 0.0) + grad_norm(loss, enc_params) / n_batches
    model.eval()
    vi = val_idx[:: max(1, len(val_idx) // 800)]
    acc: dict[str, float] = {}
    with torch.no_grad():
        for a in range(0, len(vi), 64):
            b = batcher.batch(vi[a:a + 64], None)
            z0 = model.encode(*b["x"])
            w = model.policy(z0)
            z_t = [model.encode(*f) for f in b["future"]]
            chains = {"rollout_w": rollout(model, z0, w), "rollout_wgt": rollout(model, z0, b["w_gt"]),
                      "copy_z0": [z0] * cfg.segments, "oracle_future": z_t}
            acc["l1_w"] = acc.get("l1_w", 0.0) + float(traj_l1(w, b["w_gt"], None).sum())
            for name, ch in chains.items():
                w_ref = w + model.summarizer([z0, *ch], w)  # [B, T, 3]
                acc[f"l1_wref_{name}"] = acc.get(f"l1_wref_{name}", 0.0) + float(
                    traj_l1(w_ref, b["w_gt"], None).sum())
    row: dict[str, object] = {"weights": weights.stem, "beta": beta} | sums | {k: v / len(vi) for k, v in acc.items()}
    rows.append(row)
    print(json.dumps(row), file=sys.stderr, flush=True)
    write_rows(rows, out / "inspect.csv")
    return rows


def write_rows(rows: list[dict[str, object]], path: Path) -> None:
    """Append rows to a CSV (header from the first row of a new file)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    keys: list[str] = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    new = not path.is_file()
    if not new:
        with path.open() as f:
            old = next(csv.reader(f), [])
        keys = old + [k for k in keys if k not in old]
    with path.open("a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        if new:
            w.writeheader()
        w.writerows(rows)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, required=True)
    ap.add_argument("--out", type=Path, default=Path("/tmp/fx_ablation"))
    ap.add_argument("--variants", default="asis", help=f"comma-separated, of {sorted(VARIANTS)}")
    ap.add_argument("--minutes", type=float, default=4.0, help="[min] wall time per run")
    ap.add_argument("--eval-every", type=float, default=2.0, help="[min]")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--probe", action="store_true", help="frozen-latent probe of W instead of joint runs")
    ap.add_argument("--inspect", action="store_true", help="gradient norms into W and what S reads, of --weights")
    ap.add_argument("--beta", type=float, default=0.25, help="inspect: β of --weights' training")
    ap.add_argument("--init", type=Path, default=None, help="joint: fine-tune this checkpoint (validate on its held-out routes)")
    ap.add_argument("--lr", type=float, default=3e-4)
    ap.add_argument("--weights", type=Path, default=Path("policies/futurex/weights/futurex_k2.pt"))
    ap.add_argument("--max-train", type=int, default=3000, help="probe: frames of precomputed training latents")
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    data, train_idx, val_idx = load_split(args.data, args.seed, args.init if args.init else
                                          (args.weights if args.probe or args.inspect else None))
    print(f"{len(train_idx)} train / {len(val_idx)} val frames", file=sys.stderr)
    if args.inspect:
        inspect(args.weights, data, train_idx, val_idx, args.seed, args.out, args.beta)
        return 0
    if args.probe:
        probe(args.weights, data, train_idx, val_idx, args.seed, args.minutes, args.out, args.max_train)
        return 0
    for i, name in enumerate(args.variants.split(",")):
        run_variant(VARIANTS[name], data, train_idx, val_idx, args.seed, args.minutes, args.eval_every, args.out,
                    args.init, args.lr, eval_init=i == 0)  # every variant starts from the same init: evaluate it once
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
