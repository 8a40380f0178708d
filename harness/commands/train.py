"""`futurex-sumo train`: FutureX or the ltf baseline on collected episodes (``policies.futurex.train``)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

NAME = "train"
HELP = 'train FutureX or the ltf baseline on collected episodes'


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The ``train`` subcommand's flags."""
    p.add_argument("--config", type=Path, default=None, help="train config YAML (policies/futurex/configs/*.yaml)")
    p.add_argument("--kind", choices=["futurex", "ltf"], default=None)
    p.add_argument("--name", default=None, help="checkpoint name (futurex_k2, ltf, ...)")
    p.add_argument("--k", type=int, choices=[2, 4], default=None, help="CoT segments K")
    p.add_argument("--epochs", type=int, default=None)
    p.add_argument("--max-minutes", dest="max_minutes", type=float, default=None)
    p.add_argument("--data-root", dest="data_root", default=None)
    p.add_argument("--device", default=None, help="cpu (default) or cuda")
    p.add_argument("--seed", type=int, default=None)
    p.add_argument("--resume", action="store_true",
                   help="continue after the last finished epoch of an interrupted run of the same config")


def main(args: argparse.Namespace) -> int:
    from policies.futurex.train import train  # torch: imported only for this command
    from policies.futurex.train_config import config_from_args

    cfg = config_from_args(args)
    if cfg.stage == "world":  # f and π frozen: W, E_traj, S, G on the frozen encoder's latents (minutes)
        from policies.futurex.world_stage import train_world

        if args.resume:
            print(f"{cfg.name}: the world stage is not resumable; it starts again", file=sys.stderr)
        path = train_world(cfg)
    elif cfg.stage == "instant":  # every module frozen but a new head for mode "instant" (minutes)
        from policies.futurex.instant_stage import train_instant

        if args.resume:
            print(f"{cfg.name}: the instant stage is not resumable; it starts again", file=sys.stderr)
        path = train_instant(cfg)
    else:
        path = train(cfg, resume=bool(args.resume))
    print(f"shipped {path}")
    return 0
