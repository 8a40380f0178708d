"""Open-loop diagnosis of a shipped FutureX / ltf checkpoint on the validation routes: does it
slow down where the expert does?

    python benchmarks/open_loop_braking.py [--weights futurex_k2,ltf] [--config policies/futurex/configs/futurex_k2.yaml]

Uses the training cache (run `futurex-sumo collect` and `train` first), the same split by route as
training. For every validation frame it compares the TransFuser target speed of the plan
(harness.act.control.target_speed: ||w0 - w1|| / 0.5 s) with the expert's, overall and in the frames
that matter for the collisions we see in closed loop: a vehicle box in the BEV 2.5–15 m straight
ahead within ±1.5 m of the ego's axis. Prints a table; writes nothing.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from harness.act.control import BRAKE_SPEED_MPS, target_speed
from harness.sense.bev import CH, BevSpec
from policies.futurex.data import split_by_route, unpack_bev
from policies.futurex.dataset import cached_arrays
from policies.futurex.policy import WEIGHTS_DIR, load_checkpoint
from policies.futurex.train import Batcher
from policies.futurex.train_config import load_train_config

AHEAD_M = (2.5, 15.0)  # [m] the "leader close ahead" box, along the ego's heading
HALF_WIDTH_M = 1.5  # [m] ... and across


def leader_ahead(bev_packed: np.ndarray, channels: int) -> np.ndarray:
    """bool [N]: any vehicle pixel in the box straight ahead of the ego (BEV forward = up)."""
    spec = BevSpec()
    veh = unpack_bev(bev_packed, channels)[:, CH["vehicles"]]  # uint8 [N, H, W]
    r0, r1 = spec.ego_row - int(AHEAD_M[1] / spec.m_per_px), spec.ego_row - int(AHEAD_M[0] / spec.m_per_px)
    c0 = spec.ego_col - int(HALF_WIDTH_M / spec.m_per_px)
    c1 = spec.ego_col + int(HALF_WIDTH_M / spec.m_per_px) + 1
    return np.asarray((veh[:, r0:r1, c0:c1] > 0).any(axis=(1, 2)))


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--weights", default="futurex_k2,ltf")
    p.add_argument("--config", type=Path, default=Path("policies/futurex/configs/futurex_k2.yaml"))
    p.add_argument("--max-frames", type=int, default=3000)
    args = p.parse_args()
    torch.set_num_threads(1)
    cfg = load_train_config(args.config)
    data = cached_arrays(cfg)
    _train, val = split_by_route(data, cfg.val_fraction, cfg.seed)
    val = val[:: max(1, len(val) // args.max_frames)]
    expert = np.array([target_speed(w) for w in data.labels_clean[val]])  # [N] [m/s]
    ahead = leader_ahead(data.clean.bev[val], data.channels)  # [N]
    speed = data.clean.speed[val]
    print(f"{len(val)} validation frames; leader 2.5-15 m ahead in {ahead.mean():.0%}")
    print(f"{'weights':<12} {'mode':<9} {'case':<26} {'frames':>6} {'expert v*':>9} {'plan v*':>8} "
          f"{'stop recall':>11} {'false stop':>10}")
    for name in args.weights.split(","):
        model, _cfg, _manifest = load_checkpoint(WEIGHTS_DIR / f"{name}.pt")
        batcher = Batcher(data, model.cfg.seg_len, model.cfg.segments, torch.device("cpu"))
        for mode in (("instant", "thinking") if model.cfg.world_model else ("instant",)):
            plans = []
            with torch.inference_mode():
                for a in range(0, len(val), 64):
                    out = model(*batcher.batch(val[a:a + 64], None)["x"], mode=mode)
                    plans.append(out.waypoints.numpy())
            plan = np.array([target_speed(w) for w in np.concatenate(plans)])  # [N] [m/s]
            cases = {"all": np.ones(len(val), bool), "leader ahead": ahead,
                     "leader ahead, expert slows": ahead & (expert < speed - 0.5)}
            for case, m in cases.items():
                stop, pstop = expert[m] < BRAKE_SPEED_MPS, plan[m] < BRAKE_SPEED_MPS
                recall = (pstop & stop).sum() / max(stop.sum(), 1)
                false = (pstop & ~stop).sum() / max((~stop).sum(), 1)
                print(f"{name:<12} {mode:<9} {case:<26} {m.sum():>6} {expert[m].mean():>9.2f} {plan[m].mean():>8.2f} "
                      f"{recall:>11.0%} {false:>10.0%}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
