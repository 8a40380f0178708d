"""The training config of ``futurex-sumo train`` (both stages): a frozen dataclass loaded from YAML, unknown keys
rejected, and the CLI's overrides on top."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml


@dataclass(frozen=True)
class TrainConfig:
    name: str = "futurex_k2"  # checkpoint file stem
    kind: str = "futurex"  # "futurex" | "ltf"
    data_root: str = "data/expert"  # collected episodes
    out_dir: str = "results/training"  # logs, curves, checkpoints per epoch
    weights_dir: str = "policies/futurex/weights"  # the shipped checkpoint is copied here
    model: dict[str, Any] = field(default_factory=dict)  # FutureXConfig overrides
    epochs: int = 10
    max_minutes: float = 60.0  # [min] wall-clock budget; training stops after the epoch that passes it
    batch_size: int = 64
    lr: float = 1e-4  # Adam (SPEC §10)
    weight_decay: float = 0.0
    augment_share: float = 0.5  # probability a sample uses its shifted/rotated copy
    val_fraction: float = 0.15
    threads: int = 2  # torch intra-op threads
    device: str = "cpu"
    seed: int = 0
    max_val_samples: int = 3000
    refine_all_weight: float = 0.25  # β: + β·mean(e_ref) over ALL rows (0 = SPEC §10 exactly; see README)
    keep_standing: float = 0.25  # share of "expert stands still all horizon" samples kept (see data.thin_standing)
    samples_per_epoch: int = 0  # 0 = every training sample once per epoch; else a random subset of this size
    extra_data_roots: tuple[str, ...] = ()  # more collected roots (e.g. data/dagger), appended to data_root
    init_weights: str = ""  # fine-tune this checkpoint (.pt with its manifest) instead of a fresh model
    extra_share: float = 0.0  # share of each epoch's samples drawn from extra_data_roots (0 = uniform over all)
    # Deviations from SPEC §10 (issue 13, docs/research/world_model_diagnosis.md); the defaults are SPEC's:
    alpha: float = 0.25  # α of the thinking flag g = 1[r > α]
    lambda_lat: float = 0.1  # λ1
    latent_loss: str = "l1"  # "l1" (SPEC: mean |ẑ − z|) | "nmse" (||ẑ − z||² / running total target variance)
    target_encoder: str = "online"  # latent targets from "online" (SPEC: the encoder, no grad) | "ema" (an EMA copy)
    ema_decay: float = 0.99  # per step, of the "ema" target encoder
    latent_plan: str = "w"  # W's plan for L_lat: "w" (π's, as S reads it: SPEC) | "w_gt" (the expert's, which
    #                         drove the real future; S still reads the rollout on w, so w_gt never reaches S)
    decouple_refine: bool = False  # e_ref (and β's term) score w.detach() + offsets: π learns from e_init only
    pose_weights: tuple[float, ...] = ()  # per-pose weights [T] of every trajectory L1, scaled to mean 1 (() = alike)
    perception_weights: str = ""  # world stage only: take the frozen f and π from this checkpoint (FutureX or ltf)
    stage: str = "joint"  # "joint": every module together (policies/futurex/train.py) | "world": f and π frozen from init_weights,
    #                       W, E_traj, S, G on the frozen encoder's own latents (policies/futurex/world_stage.py)
    #                       | "instant": every module of init_weights frozen, a head π_I of its own for mode
    #                       "instant" trained on the frozen encoder's latents (policies/futurex/instant_stage.py)
    world_augment: bool = False  # world stage: S and G also train on the shifted/rotated copy (augment_share of the
    #                              samples; L_lat on clean rows only) and the shipped epoch is the best on clean and
    #                              augmented validation frames alike (policies/futurex/world_stage.py)

    def __post_init__(self) -> None:
        if self.kind not in ("futurex", "ltf"):
            raise ValueError(f"train config field 'kind' must be 'futurex' or 'ltf', got {self.kind!r}")
        object.__setattr__(self, "extra_data_roots", tuple(str(r) for r in self.extra_data_roots))
        if not 0.0 <= self.extra_share < 1.0:
            raise ValueError(f"train config field 'extra_share' must be in [0, 1), got {self.extra_share!r}")
        if self.extra_share > 0.0 and not (self.extra_data_roots and self.samples_per_epoch):
            raise ValueError("train config field 'extra_share' needs 'extra_data_roots' and 'samples_per_epoch'")
        if self.batch_size < 1 or self.epochs < 1:
            raise ValueError("train config fields 'batch_size' and 'epochs' must be >= 1")
        object.__setattr__(self, "pose_weights", tuple(float(x) for x in self.pose_weights))
        choices = {"latent_loss": ("l1", "nmse"), "target_encoder": ("online", "ema"), "latent_plan": ("w", "w_gt"),
                   "stage": ("joint", "world", "instant")}
        for key, allowed in choices.items():
            if getattr(self, key) not in allowed:
                raise ValueError(f"train config field {key!r} must be one of {allowed}, got {getattr(self, key)!r}")
        if self.perception_weights and self.stage != "world":
            raise ValueError("train config field 'perception_weights' is for 'stage: world' only")
        if self.world_augment and self.stage != "world":
            raise ValueError("train config field 'world_augment' is for 'stage: world' only (the joint stage always "
                             "augments augment_share of its samples)")
        if not 0.0 <= self.ema_decay < 1.0:
            raise ValueError(f"train config field 'ema_decay' must be in [0, 1), got {self.ema_decay!r}")


def load_train_config(path: Path | None, overrides: dict[str, Any] | None = None) -> TrainConfig:
    raw: dict[str, Any] = {}
    if path is not None:
        loaded = yaml.safe_load(path.read_text()) or {}
        if not isinstance(loaded, dict):
            raise ValueError(f"{path}: a train config must be a mapping")
        raw = loaded
    raw |= overrides or {}
    known = {f.name for f in dataclasses.fields(TrainConfig)}
    for key in raw:
        if key not in known:
            raise ValueError(f"{path}: unknown train config field {key!r}; known: {sorted(known)}")
    return TrainConfig(**raw)


def config_from_args(args: Any) -> TrainConfig:
    """The train config of ``futurex-sumo train``'s arguments (the YAML, then the flags given)."""
    overrides: dict[str, Any] = {}
    for key in ("kind", "name", "epochs", "max_minutes", "data_root", "device", "seed"):
        v = getattr(args, key, None)
        if v is not None:
            overrides[key] = v
    cfg = load_train_config(args.config, overrides)
    if getattr(args, "k", None):
        cfg = dataclasses.replace(cfg, model=cfg.model | {"segments": int(args.k)})
    return cfg
