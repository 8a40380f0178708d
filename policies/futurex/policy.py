"""FutureX and ltf as harness policies (SPEC §4, §9, §10), and their checkpoint format.

A checkpoint is two files side by side:

- ``<name>.pt``: a plain state dict (tensors only), read with ``torch.load(weights_only=True)``;
- ``<name>.json``: the manifest: ``format``, ``kind`` (futurex | ltf), ``model`` (FutureXConfig
  fields), ``T``, ``K``, ``bev`` (harness.sense.bev.BevSpec.manifest() of the training data),
  ``parameters``, ``torch``, ``commit``, and whatever the trainer adds (``training_data`` …).

Loading checks the BEV manifest against this harness's renderer (channel names and order,
version) and every observation against the checkpoint (channels, shape, dtype), and names
the field that differs.
"""

from __future__ import annotations

import dataclasses
import json
import os
import subprocess
import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import torch

from harness import Observation, Plan, RouteInfo
from harness.api import PLAN_DT_S
from harness.sense.bev import BEV_VERSION, BevSpec
from policies.futurex.creep import StuckDetector, creep_waypoints
from policies.futurex.imagination import ImaginationTracker
from policies.futurex.model import MODES, FutureX, FutureXConfig, count_parameters

CHECKPOINT_FORMAT = "futurex-checkpoint-v1"
WEIGHTS_DIR = Path(__file__).resolve().parent / "weights"  # bundled weights (written by `futurex-sumo train`)
RESERVED_KEYS = ("format", "kind", "model", "T", "K", "parameters")  # set by save_checkpoint only
# The checkpoint each policy loads without a ``weights`` argument (stems in WEIGHTS_DIR). K = 2 and
# ltf: behaviour cloning (futurex_k2 / ltf) then two DAgger rounds (configs/*_dagger2.yaml), the
# best in closed loop (README, "The paper's Table 3"); K = 4 only has its behaviour-cloning weights.
# FutureX K = 2 is futurex_k2_dagger2 with an instant head (configs/futurex_k2_dagger2_instant.yaml): every module
# of futurex_k2_dagger2 to the bit, so Thinking and Auto plan as it does, and mode instant plans with π_I.
DEFAULT_WEIGHTS = {"futurex_k2": "futurex_k2_dagger2_instant", "futurex_k4": "futurex_k4", "ltf": "ltf_dagger2"}


def default_weights(policy: str, k: int = 2) -> Path:
    """The bundled checkpoint ``policy`` ('futurex' with its K, or 'ltf') loads by default."""
    key = "ltf" if policy == "ltf" else f"futurex_k{k}"
    if key not in DEFAULT_WEIGHTS:
        raise ValueError(f"no default weights for policy {policy!r} with k={k}")
    return WEIGHTS_DIR / f"{DEFAULT_WEIGHTS[key]}.pt"


class CheckpointError(ValueError):
    """A checkpoint or its manifest does not fit this harness or this observation."""


def manifest_path(weights: Path | str) -> Path:
    """The JSON manifest beside a ``.pt`` file."""
    return Path(weights).with_suffix(".json")


def _git_commit() -> str:
    try:
        res = subprocess.run(["git", "rev-parse", "HEAD"], cwd=Path(__file__).resolve().parent,
                             capture_output=True, text=True, timeout=5, check=False)
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return res.stdout.strip() if res.returncode == 0 and res.stdout.strip() else "unknown"


def _atomic_write_bytes(path: Path, write: Any) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def save_checkpoint(path: Path | str, model: FutureX, cfg: FutureXConfig | None = None,
                    extra_manifest: Mapping[str, Any] | None = None) -> Path:
    """Write ``path`` (.pt, state dict) and its JSON manifest atomically; returns the manifest path.

    ``extra_manifest`` adds fields (``training_data``, ``epochs``, ``commit``, a ``bev`` manifest
    when the BEV is not BevSpec(size_px=cfg.bev_size)); it may not set RESERVED_KEYS.
    """
    path = Path(path)
    cfg = cfg or model.cfg
    if cfg != model.cfg:
        raise CheckpointError(f"save_checkpoint: cfg differs from the model's own config:\n{cfg}\n{model.cfg}")
    extra = dict(extra_manifest or {})
    clash = sorted(set(extra) & set(RESERVED_KEYS))
    if clash:
        raise CheckpointError(f"save_checkpoint: extra_manifest may not set {clash}")
    manifest: dict[str, Any] = {
        "format": CHECKPOINT_FORMAT,
        "kind": "futurex" if cfg.world_model else "ltf",
        "model": cfg.to_dict(),
        "T": cfg.horizon,
        "K": cfg.segments if cfg.world_model else None,
        "parameters": count_parameters(model),
        "bev": BevSpec(size_px=cfg.bev_size).manifest(),
        "torch": torch.__version__,
        "commit": _git_commit(),
    }
    manifest.update(extra)
    state = {k: v.detach().cpu().clone() for k, v in model.state_dict().items()}  # plain tensors only
    _atomic_write_bytes(path, lambda f: torch.save(state, f))
    mpath = manifest_path(path)
    _atomic_write_bytes(mpath, lambda f: f.write((json.dumps(manifest, indent=2, sort_keys=True) + "\n").encode()))
    return mpath


def check_bev_manifest(manifest: Mapping[str, Any], cfg: FutureXConfig, where: str = "checkpoint") -> BevSpec:
    """The checkpoint's BevSpec, after checking it against this renderer and the model config."""
    bev = manifest.get("bev")
    if not isinstance(bev, Mapping):
        raise CheckpointError(f"{where}: manifest lacks field 'bev' (the BEV channel manifest)")
    try:
        spec = BevSpec.from_manifest(bev)  # channel names and order must be harness.sense.bev.CHANNELS
    except ValueError as exc:
        raise CheckpointError(f"{where}: {exc}") from None
    if spec.version != BEV_VERSION:
        raise CheckpointError(f"{where}: BEV manifest field 'version' is {spec.version!r}, "
                              f"this renderer has {BEV_VERSION!r}")
    if spec.size_px != cfg.bev_size:
        raise CheckpointError(f"{where}: BEV manifest field 'size_px' is {spec.size_px}, "
                              f"the model config has bev_size {cfg.bev_size}")
    if len(spec.channels) != cfg.bev_channels:
        raise CheckpointError(f"{where}: BEV manifest field 'channels' has {len(spec.channels)} names, "
                              f"the model config has bev_channels {cfg.bev_channels}")
    return spec


def load_checkpoint(path: Path | str) -> tuple[FutureX, FutureXConfig, dict[str, Any]]:
    """(model in eval mode, its config, its manifest) from ``path`` (.pt) and the JSON beside it."""
    path = Path(path)
    mpath = manifest_path(path)
    for p, what in ((path, "weights"), (mpath, "manifest")):
        if not p.is_file():
            raise FileNotFoundError(f"FutureX {what} not found: {p}. Train a model with `futurex-sumo train` "
                                    "(it writes <name>.pt and <name>.json), or pass weights=PATH.")
    try:
        manifest = json.loads(mpath.read_text())
    except json.JSONDecodeError as exc:
        raise CheckpointError(f"{mpath}: not valid JSON: {exc}") from None
    if manifest.get("format") != CHECKPOINT_FORMAT:
        raise CheckpointError(f"{mpath}: manifest field 'format' is {manifest.get('format')!r}, "
                              f"expected {CHECKPOINT_FORMAT!r}")
    if not isinstance(manifest.get("model"), Mapping):
        raise CheckpointError(f"{mpath}: manifest lacks field 'model' (the FutureXConfig)")
    try:
        cfg = FutureXConfig.from_dict(manifest["model"])
    except (TypeError, ValueError) as exc:
        raise CheckpointError(f"{mpath}: manifest field 'model': {exc}") from None
    if manifest.get("T") != cfg.horizon:
        raise CheckpointError(f"{mpath}: manifest field 'T' is {manifest.get('T')!r}, model.horizon is {cfg.horizon}")
    if cfg.world_model and manifest.get("K") != cfg.segments:
        raise CheckpointError(f"{mpath}: manifest field 'K' is {manifest.get('K')!r}, "
                              f"model.segments is {cfg.segments}")
    check_bev_manifest(manifest, cfg, str(mpath))
    model = FutureX(cfg)
    state = torch.load(path, map_location="cpu", weights_only=True)
    try:
        model.load_state_dict(state, strict=True)
    except RuntimeError as exc:
        raise CheckpointError(f"{path}: weights do not fit the manifest's model config: {exc}") from None
    model.eval()
    return model, cfg, manifest


def check_observation(obs: Observation, spec: BevSpec, where: str = "checkpoint") -> None:
    """Raise CheckpointError naming the first field where ``obs`` differs from the checkpoint's BEV."""
    want = tuple(spec.channels)
    got = tuple(obs.channels)
    if got != want:
        i = next((i for i, (a, b) in enumerate(zip(got, want)) if a != b), min(len(got), len(want)))
        raise CheckpointError(f"{where}: observation field 'channels' differs at index {i}: "
                              f"got {got[i] if i < len(got) else '<none>'!r}, "
                              f"the model was trained with {want[i] if i < len(want) else '<none>'!r}")
    shape = (len(want), spec.size_px, spec.size_px)
    if tuple(obs.bev.shape) != shape:
        raise CheckpointError(f"{where}: observation field 'bev' has shape {tuple(obs.bev.shape)}, "
                              f"the model was trained on {shape}")
    if obs.bev.dtype != np.uint8:
        raise CheckpointError(f"{where}: observation field 'bev' has dtype {obs.bev.dtype}, expected uint8")


class _TorchPolicy:
    privileged = False

    def __init__(self, weights: Path | str, threads: int, creep: bool = True) -> None:
        if threads < 1:
            raise ValueError(f"threads must be >= 1, got {threads}")
        torch.set_num_threads(threads)
        self.threads = threads
        self.weights = Path(weights)
        self.model, self.cfg, self.manifest = load_checkpoint(self.weights)
        self.bev_spec = BevSpec.from_manifest(self.manifest["bev"])  # what the harness must render
        self.stuck = StuckDetector() if creep else None  # TransFuser-style creeping when stuck

    def _creep_plan(self, obs: Observation, think_score: float | None) -> Plan | None:
        """The creep plan when the stuck detector fires, else None."""
        if self.stuck is None or not self.stuck.creep(obs):
            return None
        w = creep_waypoints(obs.route_ahead, self.cfg.horizon)  # [T, 3]
        return Plan(waypoints=w, mode="instant", think_score=think_score, initial_waypoints=w)

    def reset(self, route: RouteInfo) -> None:
        """Only the stuck detector keeps state between plans."""
        if self.stuck is not None:
            self.stuck.reset()

    def _forward(self, obs: Observation, mode: str, auto_instant: bool = False) -> Any:
        check_observation(obs, self.bev_spec, str(manifest_path(self.weights)))
        bev = channels_last_bev(obs.bev)  # uint8 [1, C, H, W]
        speed = torch.tensor([float(obs.speed)], dtype=torch.float32)  # [1]
        tp = torch.tensor(np.asarray(obs.target_point, dtype=np.float32).reshape(1, 2))  # [1, 2]
        cmd = torch.tensor([int(obs.command)], dtype=torch.long)  # [1]
        with torch.inference_mode():
            return self.model(bev, speed, tp, cmd, mode, auto_instant)


def channels_last_bev(bev: np.ndarray) -> torch.Tensor:
    """uint8 BEV [C, H, W] -> uint8 tensor [1, C, H, W] in channels-last memory, the layout the encoder's convs
    run in (``SceneEncoder.forward``). OpenCV's channel merge interleaves the planes about twice as fast at batch 1
    as torch's uint8 permute; same values, same layout, so the same plans to the last bit."""
    c, h, w = bev.shape
    hwc = cv2.merge(list(bev)).reshape(h, w, c)  # [H, W, C] (merge returns [H, W] for one channel)
    return torch.from_numpy(hwc)[None].permute(0, 3, 1, 2)  # strides (H·W·C, 1, W·C, C), as .contiguous(channels_last)


class FutureXPolicy(_TorchPolicy):
    """FutureX planner: ``mode`` instant | thinking | auto (refine only where d > 0.5).

    With a checkpoint that has an instant head (``policies/futurex/instant_stage.py``) mode instant plans with π_I;
    ``auto_instant`` makes Auto's calls that do not think plan with π_I too (default: π's draft, as without the head).

    Every plan carries ``diagnostics``: the route's imagination error so far (policies/futurex/imagination.py).
    A call that thinks registers its rollout (conditioned on w; the ego drives w_ref); every call's z⁰ is the
    target of the rollouts made k segments before it. A creep plan (stuck detector) registers no rollout: the
    ego drives neither w nor w_ref then.
    """

    def __init__(self, mode: str = "auto", weights: str | None = None, k: int = 2, threads: int = 1,
                 creep: bool = True, auto_instant: bool = False) -> None:
        if mode not in MODES:
            raise ValueError(f"FutureXPolicy mode must be one of {MODES}, got {mode!r}")
        k = int(k)
        if k not in (2, 4):
            raise ValueError(f"FutureXPolicy k must be 2 or 4, got {k}")
        super().__init__(weights if weights is not None else default_weights("futurex", k), int(threads), bool(creep))
        where = str(manifest_path(self.weights))
        if not self.cfg.world_model:
            raise CheckpointError(f"{where}: manifest field 'kind' is 'ltf' (no world model); use the ltf policy")
        if self.cfg.segments != k:
            raise CheckpointError(f"{where}: manifest field 'K' is {self.cfg.segments}, but k={k} was asked")
        if isinstance(auto_instant, str):  # --policy-arg auto_instant=true
            if auto_instant.lower() not in ("true", "false", "1", "0"):
                raise ValueError(f"FutureXPolicy auto_instant must be true or false, got {auto_instant!r}")
            auto_instant = auto_instant.lower() in ("true", "1")
        if auto_instant and not self.cfg.instant_head:
            raise CheckpointError(f"{where}: auto_instant needs a checkpoint with an instant head "
                                  "(manifest field 'model.instant_head'); train one with 'stage: instant'")
        self.mode = mode
        self.k = k
        self.auto_instant = bool(auto_instant) and mode == "auto"  # Auto's calls that do not think plan with π_I
        self.imagination = ImaginationTracker(self.cfg.segments, self.cfg.seg_len * PLAN_DT_S)

    def reset(self, route: RouteInfo) -> None:
        super().reset(route)
        self.imagination.reset()

    def plan(self, obs: Observation) -> Plan:
        out = self._forward(obs, self.mode, self.auto_instant)
        refined = bool(out.refined[0])
        z0 = out.z0[0].numpy()  # float32 [L, C]
        self.imagination.observe(obs.t, z0)  # the target of earlier rollouts
        creep = self._creep_plan(obs, float(out.d[0]))
        if creep is not None:
            return dataclasses.replace(creep, diagnostics=self.imagination.summary())
        waypoints = out.waypoints[0].numpy().astype(np.float32)  # [T, 3] w_ref when refined, else w
        initial = out.w[0].numpy().astype(np.float32)  # [T, 3] w
        if refined:
            rollout = np.stack([z[0].numpy() for z in out.z_chain])  # float32 [K, L, C], W on w
            self.imagination.add(obs.t, z0, rollout, initial, waypoints)
        return Plan(
            waypoints=waypoints,
            mode="thinking" if refined else "instant",
            think_score=float(out.d[0]),
            initial_waypoints=initial,
            diagnostics=self.imagination.summary(),
        )


class LTFPolicy(_TorchPolicy):
    """The ltf baseline: the same encoder and policy head, no world model; always instant."""

    def __init__(self, weights: str | None = None, threads: int = 1, mode: str = "instant", creep: bool = True) -> None:
        if mode != "instant":
            raise ValueError(f"LTFPolicy has no world model and only runs mode 'instant', got {mode!r}")
        super().__init__(weights if weights is not None else default_weights("ltf"), int(threads), bool(creep))
        if self.cfg.world_model:
            raise CheckpointError(f"{manifest_path(self.weights)}: manifest field 'kind' is 'futurex'; "
                                  "use the futurex policy (mode instant) for it")
        self.mode = mode

    def plan(self, obs: Observation) -> Plan:
        out = self._forward(obs, "instant")
        w = out.w[0].numpy().astype(np.float32)  # [T, 3]
        return self._creep_plan(obs, None) or Plan(waypoints=w, mode="instant", think_score=None, initial_waypoints=w)
