"""FutureX's forward latency at batch 1 on one thread, per mode, untrained weights (``futurex-sumo bench``)."""

from __future__ import annotations

import time

import numpy as np
import torch

from policies.futurex.model import FutureX, FutureXConfig


def forward_latency_ms(calls: int) -> dict[str, np.ndarray]:
    """FutureX forward latency [ms] at batch 1 on one thread: instant, thinking K = 2 and K = 4."""
    torch.set_num_threads(1)
    out: dict[str, np.ndarray] = {}
    g = torch.Generator().manual_seed(0)
    for k in (2, 4):
        model = FutureX(FutureXConfig(segments=k)).eval()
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
