"""FutureX's forward latency at batch 1 on one thread, per mode (``futurex-sumo bench``).

The architecture timed is the default weights' (or the given checkpoints'), so a retrained generation with
another stem is timed as it drives; without weights on disk, the untrained default architecture."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import torch

from policies.futurex.model import FutureX, FutureXConfig


def _model(k: int, weights: Path | None) -> FutureX:
    """The checkpoint ``weights`` (its K must be k), else the default K = k weights, else an untrained default."""
    from policies.futurex.policy import default_weights, load_checkpoint

    path = weights if weights is not None else default_weights("futurex", k)
    if not path.is_file():
        if weights is not None:
            raise FileNotFoundError(f"bench: FutureX weights not found: {weights}")
        return FutureX(FutureXConfig(segments=k)).eval()
    model, cfg, _ = load_checkpoint(path)
    if cfg.segments != k:
        raise ValueError(f"bench: {path} has K = {cfg.segments}, timed as K = {k}")
    return model


def forward_latency_ms(calls: int, weights: dict[int, Path] | None = None) -> dict[str, np.ndarray]:
    """FutureX forward latency [ms] at batch 1 on one thread: instant, thinking K = 2 and K = 4.
    ``weights`` maps K to a checkpoint to time instead of the default weights."""
    torch.set_num_threads(1)
    out: dict[str, np.ndarray] = {}
    g = torch.Generator().manual_seed(0)
    for k in (2, 4):
        model = _model(k, (weights or {}).get(k))
        x = ((torch.rand(1, 14, 128, 128, generator=g) > 0.9).to(torch.uint8) * 255, torch.tensor([5.0]),
             torch.tensor([[20.0, 1.0]]), torch.tensor([0]))
        for mode in (("instant", "thinking") if k == 2 else ("thinking",)):
            ts = np.zeros(calls)
            with torch.inference_mode():
                for _ in range(5):
                    model(*x, mode=mode)
                for i in range(calls):
                    t0 = time.perf_counter()
                    model(*x, mode=mode)
                    ts[i] = (time.perf_counter() - t0) * 1e3
            out[f"planner_{mode}_k{k}" if mode == "thinking" else "planner_instant"] = ts
    return out
