"""FutureX losses, exactly SPEC §10 (paper Eqs. 8–13).

Conventions (decided here, pinned by tests/unit/test_futurex_losses.py):

- ``‖a − b‖₁`` of two trajectories [T, 3] is the **mean** absolute difference over the T × 3
  entries (x [m], y [m], heading [rad] weighted alike), per sample: the paper's sum divided
  by 3T. The ratio r is scale-free, so only the balance against λ1·L_lat and λ2·L_auto
  depends on this choice (it matches TransFuser's mean L1 waypoint loss).
- Heading differences are wrapped to [−π, π) before the absolute value.
- ``‖ẑ − z‖₁`` of two latents [L, C] is the mean over L × C; L_lat averages it over the batch
  and the K steps. The targets ẑ are detached here, whatever the caller passes.
- The thinking flag g = 1[r > α] is computed without gradient; L_traj and L_auto are batch means.

Caveat: S gets gradient only through rows with g = 1 (L_lat and L_auto do not reach it), and
on randomly initialised models r > α held for 0–1.2 % of rows (measured over 3 seeds), so
with the exact loss S (and the thinking path) may never start learning. The opt-in
``ref_weight_min`` (default 0 = exactly SPEC §10) puts weight max(g, ref_weight_min) on e_ref
and the rest on e_init, e.g. 0.5 for a warm-up; the flag g and L_auto are unchanged.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import torch
import torch.nn.functional as F
from torch import Tensor

from policies.futurex.model import FutureXOutput

ALPHA = 0.25  # α: refinement must cut the L1 error by more than this fraction to count as "think"
EPS = 1e-6  # ε in r = (e_init − e_ref) / (e_init + ε)
LAMBDA_LAT = 0.1  # λ1
LAMBDA_AUTO = 0.1  # λ2


def wrap_angle(a: Tensor) -> Tensor:
    """Angles [rad] wrapped to [−π, π)."""
    return torch.remainder(a + math.pi, 2.0 * math.pi) - math.pi


def traj_l1(w: Tensor, w_gt: Tensor, pose_weights: Tensor | None = None) -> Tensor:
    """Per-sample L1 error [B]: mean over T × 3 of |w − w_gt|, heading difference wrapped.

    ``pose_weights`` [T] (mean 1, see ``pose_weight_tensor``) weighs the T poses; None weighs them alike (SPEC)."""
    if w.shape != w_gt.shape or w.shape[-1] != 3:
        raise ValueError(f"traj_l1: expected two [B, T, 3] trajectories, got {tuple(w.shape)} and {tuple(w_gt.shape)}")
    diff = w - w_gt  # [B, T, 3]
    diff = torch.cat([diff[..., :2], wrap_angle(diff[..., 2:])], dim=-1).abs()  # [B, T, 3]
    if pose_weights is not None:
        diff = diff * pose_weights.to(diff)[None, :, None]
    return diff.mean(dim=(1, 2))  # [B]


def pose_weight_tensor(weights: Sequence[float], horizon: int) -> Tensor | None:
    """Per-pose weights [T] scaled to mean 1 (so the loss keeps its scale), or None for ``()``."""
    if not weights:
        return None
    if len(weights) != horizon or min(weights) < 0 or sum(weights) <= 0:
        raise ValueError(f"pose weights must be {horizon} non-negative numbers with a positive sum, got {list(weights)}")
    t = torch.tensor([float(x) for x in weights], dtype=torch.float32)  # [T]
    return t / t.mean()


def improvement_ratio(e_init: Tensor, e_ref: Tensor, eps: float = EPS) -> Tensor:
    """r = (e_init − e_ref) / (e_init + ε) [B], no gradient."""
    with torch.no_grad():
        return (e_init - e_ref) / (e_init + eps)


def think_flag(r: Tensor, alpha: float = ALPHA) -> Tensor:
    """g = 1[r > α] as float [B], no gradient."""
    return (r.detach() > alpha).float()


def traj_loss(e_init: Tensor, e_ref: Tensor, g: Tensor, ref_weight_min: float = 0.0) -> Tensor:
    """L_traj = mean_B(a·e_ref + (1 − a)·e_init), a = max(g, ref_weight_min); a = g is SPEC §10."""
    if not 0.0 <= ref_weight_min <= 1.0:
        raise ValueError(f"ref_weight_min must be in [0, 1], got {ref_weight_min}")
    a = g.detach().clamp(min=ref_weight_min)  # [B]
    return (a * e_ref + (1.0 - a) * e_init).mean()


def latent_loss(z_pred: Sequence[Tensor], z_targets: Sequence[Tensor]) -> Tensor:
    """L_lat = (1/K) Σ_k mean|ẑ^(k) − z^(k)|; z_pred K × [B, L, C], z_targets K × [B, L, C] (detached here)."""
    if len(z_pred) != len(z_targets) or not z_pred:
        raise ValueError(f"latent_loss: {len(z_pred)} predicted latents but {len(z_targets)} targets")
    terms = []
    for k, (zp, zt) in enumerate(zip(z_pred, z_targets)):
        if zp.shape != zt.shape:
            raise ValueError(f"latent_loss: step {k + 1} predicted {tuple(zp.shape)}, target {tuple(zt.shape)}")
        terms.append((zp - zt.detach()).abs().mean())
    return torch.stack(terms).mean()


def latent_nmse(z_pred: Sequence[Tensor], z_targets: Sequence[Tensor], total_var: Sequence[float]) -> Tensor:
    """Scale-free L_lat (a deviation from SPEC §10, issue 13): (1/K) Σ_k mean_B ||ẑ^(k) − z^(k)||² / V_k.

    V_k is the targets' total variance Σ_d Var(ẑ_d) (a running estimate, ``LatentStats``), so predicting
    the targets' mean scores 1 whatever the latents' scale, and a collapsing latent cannot make it small."""
    if not (len(z_pred) == len(z_targets) == len(total_var)) or not z_pred:
        raise ValueError(f"latent_nmse: {len(z_pred)} predictions, {len(z_targets)} targets, {len(total_var)} variances")
    terms = [(zp - zt.detach()).pow(2).flatten(1).sum(1).mean() / max(float(v), 1e-6)
             for zp, zt, v in zip(z_pred, z_targets, total_var)]
    return torch.stack(terms).mean()


class LatentStats:
    """Running (exponential) per-entry mean and variance of each segment's latent targets [L, C]."""

    def __init__(self, segments: int, decay: float = 0.99) -> None:
        self.decay = decay
        self.mean: list[Tensor | None] = [None] * segments  # K × [L, C]
        self.var: list[Tensor | None] = [None] * segments

    def update(self, z_targets: Sequence[Tensor]) -> list[float]:
        """Fold in a batch of targets K × [B, L, C]; returns each segment's total variance V_k."""
        out = []
        for k, t in enumerate(z_targets):
            t = t.detach().float()
            m, v = t.mean(0), t.var(0, unbiased=False)  # [L, C]
            old_m, old_v = self.mean[k], self.var[k]
            if old_m is None or old_v is None:
                self.mean[k], self.var[k] = m, v
            else:
                new_m = self.decay * old_m + (1.0 - self.decay) * m
                self.var[k] = self.decay * old_v + (1.0 - self.decay) * (v + (m - new_m) ** 2)
                self.mean[k] = new_m
            var = self.var[k]
            assert var is not None
            out.append(float(var.sum()))
        return out

    def state_dict(self) -> dict[str, list[Tensor | None]]:
        return {"mean": list(self.mean), "var": list(self.var)}

    def load_state_dict(self, state: dict[str, list[Tensor | None]]) -> None:
        self.mean, self.var = list(state["mean"]), list(state["var"])


def auto_loss(d_logit: Tensor, g: Tensor) -> Tensor:
    """L_auto = mean_B BCE(sigmoid(d_logit), g), computed from the logit for stability."""
    return F.binary_cross_entropy_with_logits(d_logit, g.detach())


def futurex_loss(out: FutureXOutput, w_gt: Tensor, z_targets: Sequence[Tensor], *, alpha: float = ALPHA,
                 lambda_lat: float = LAMBDA_LAT, lambda_auto: float = LAMBDA_AUTO,
                 ref_weight_min: float = 0.0, z_pred: Sequence[Tensor] | None = None,
                 target_var: Sequence[float] | None = None, decouple_refine: bool = False,
                 pose_weights: Tensor | None = None) -> tuple[Tensor, dict[str, float]]:
    """Total L_traj + λ1·L_lat + λ2·L_auto of a ``thinking`` forward pass.

    ``w_gt`` [B, T, 3] expert trajectory; ``z_targets`` K × [B, L, C] encoder latents of the real
    BEV k·N·0.5 s later (k = 1..K). Returns (total, parts) with parts as floats for logging.
    The defaults are SPEC §10. Deviations (issue 13, docs/research/world_model_diagnosis.md):
    ``ref_weight_min`` > 0 (see the module docstring); ``z_pred`` supervises these K × [B, L, C] latents
    instead of the forward pass's own rollout (e.g. W rolled out on the expert's plan); ``target_var``
    (the targets' total variances V_k) makes L_lat the scale-free ``latent_nmse``; ``decouple_refine``
    scores w_ref as w.detach() + offsets, so e_ref trains S only and π learns from e_init on every row
    (L_traj = mean(e_init) + mean(g·e_ref)); ``pose_weights`` [T] weighs the poses of every L1.
    """
    if out.w_ref is None or out.d_logit is None or len(out.z_chain) == 0:
        raise ValueError("futurex_loss needs a 'thinking' forward pass of FutureX (w_ref, z_chain, d_logit)")
    if not bool(out.refined.all()):
        raise ValueError("futurex_loss needs every row refined: run the model in mode 'thinking' for training")
    w_ref = out.w.detach() + (out.w_ref - out.w) if decouple_refine else out.w_ref  # [B, T, 3]
    e_init = traj_l1(out.w, w_gt, pose_weights)  # [B]
    e_ref = traj_l1(w_ref, w_gt, pose_weights)  # [B]
    r = improvement_ratio(e_init, e_ref)  # [B]
    g = think_flag(r, alpha)  # [B]
    l_traj = (e_init.mean() + (g * e_ref).mean()) if decouple_refine else traj_loss(e_init, e_ref, g, ref_weight_min)
    chain = out.z_chain if z_pred is None else z_pred
    l_lat = latent_loss(chain, z_targets) if target_var is None else latent_nmse(chain, z_targets, target_var)
    l_auto = auto_loss(out.d_logit, g)
    total = l_traj + lambda_lat * l_lat + lambda_auto * l_auto
    parts = {
        "total": float(total.detach()),
        "traj": float(l_traj.detach()),
        "lat": float(l_lat.detach()),
        "auto": float(l_auto.detach()),
        "e_init": float(e_init.detach().mean()),
        "e_ref": float(e_ref.detach().mean()),
        "think_ratio": float(g.mean()),  # fraction of rows with g = 1
    }
    return total, parts


def ltf_loss(out: FutureXOutput, w_gt: Tensor, pose_weights: Tensor | None = None) -> tuple[Tensor, dict[str, float]]:
    """The ltf baseline: L_traj on w only, i.e. mean_B e_init (poses weighted by ``pose_weights`` [T] if given)."""
    e_init = traj_l1(out.w, w_gt, pose_weights)  # [B]
    total = e_init.mean()
    return total, {"total": float(total.detach()), "traj": float(total.detach()), "e_init": float(total.detach())}
