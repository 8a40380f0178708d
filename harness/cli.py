"""futurex-sumo command line: parse, call, print (SPEC §2)."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

EXIT_BAD_INPUT = 2


def _seeds(text: str) -> list[int]:
    try:
        return [int(s) for s in text.split(",") if s.strip()]
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"--seeds must be comma-separated integers, got {text!r}") from exc


def policy_arg(text: str) -> tuple[str, Any]:
    """argparse type of --policy-arg / --learner-arg: KEY=VALUE, the value typed as in YAML."""
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"--policy-arg must be key=value, got {text!r}")
    import yaml

    return key, yaml.safe_load(value)


def _default_workers() -> int:
    import os

    return max(os.cpu_count() or 1, 1)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="futurex-sumo", description="Closed-loop driving evaluation on SUMO.")
    sub = p.add_subparsers(dest="command", required=True)

    r = sub.add_parser("run", help="run a route suite with a policy and write CSV driving-score reports")
    r.add_argument("--routes", required=True, help="suite YAML path, or a bundled suite name (town05_like)")
    r.add_argument("--policy", default="futurex",
                   help="built-in (futurex, ltf, autopilot, constant-velocity) or package.module:Class / file.py:Class")
    r.add_argument("--policy-arg", action="append", type=policy_arg, default=[], metavar="KEY=VALUE",
                   help="keyword argument for the policy constructor (repeatable)")
    r.add_argument("--mode", default="auto", choices=["instant", "thinking", "auto"])
    r.add_argument("--seeds", type=_seeds, default=[0], help="comma-separated seeds (default 0)")
    r.add_argument("--route-ids", default="", help="comma-separated subset of route ids")
    r.add_argument("--workers", type=int, default=None, help="worker processes (default: cores; 0 = in-process)")
    r.add_argument("--out", type=Path, default=None, help="output dir (default results/<suite>-<policy>-<mode>-<time>)")
    r.add_argument("--resume", action="store_true", help="skip route runs already in OUT/routes.csv")
    r.add_argument("--scoring", default="longest6", choices=["longest6", "leaderboard-1.0"])
    r.add_argument("--video", action="store_true", help="write a BEV GIF per route")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    r.add_argument("--backend", default="local", choices=["local", "ray"],
                   help="local worker processes (default) or one Ray task per route run (pip install 'futurex-sumo[ray]')")
    r.add_argument("--ray-address", default=None, metavar="ADDR",
                   help="Ray cluster to join (auto, host:6379, ray://host:10001); default: start a local Ray")
    r.add_argument("--planner-timeout", type=float, default=1.0, metavar="S",
                   help="[s] per plan() call; a slower planner fails its route (default 1.0)")
    r.add_argument("--in-process-planner", action="store_true",
                   help="run the policy inside the route's process (no planner process, no timeout, no isolation)")

    b = sub.add_parser("bev", help="write a BEV PNG of a route at a given time, for a person to look at")
    b.add_argument("--routes", required=True)
    b.add_argument("--route-id", required=True)
    b.add_argument("--time", type=float, default=10.0, help="[s] sim time after the ego's start (autopilot drives)")
    b.add_argument("--seed", type=int, default=0)
    b.add_argument("--out", type=Path, default=Path("bev.png"))

    n = sub.add_parser("build-networks", help="build networks/*.net.xml and *.poly.xml from networks/src")
    n.add_argument("--towns", default="", help="comma-separated towns (default all)")
    n.add_argument("--src", type=Path, default=None)
    n.add_argument("--out", type=Path, default=None)

    c = sub.add_parser("collect", help="run the autopilot (or, with --learner, a policy with autopilot "
                       "take-overs: DAgger) on training suites, store object-level episode logs")
    c.add_argument("--routes", default="", help="comma-separated suites (default: every bundled train_*.yaml)")
    c.add_argument("--seeds", type=_seeds, default=[0, 1, 2])
    c.add_argument("--out", type=Path, default=Path("data/expert"))
    c.add_argument("--workers", type=int, default=None)
    c.add_argument("--every", type=int, default=10, help="[ticks] snapshot spacing stored (10 = 0.5 s)")
    c.add_argument("--learner", default="", metavar="POLICY",
                   help="DAgger collection: this policy drives between autopilot take-overs (e.g. futurex); "
                        "only the autopilot's stretches give labels (default: the autopilot drives all)")
    c.add_argument("--learner-mode", default="instant", choices=["instant", "thinking", "auto"])
    c.add_argument("--learner-arg", action="append", type=policy_arg, default=[], metavar="KEY=VALUE",
                   help="keyword argument for the learner's constructor (repeatable)")
    c.add_argument("--learner-s", default="2,5", metavar="MIN,MAX",
                   help="[s] learner window, uniform in MIN..MAX (default 2,5)")
    c.add_argument("--expert-s", type=float, default=6.0, help="[s] autopilot window after each (default 6)")
    c.add_argument("--quiet", action="store_true")

    cmp = sub.add_parser("compare", help="exit 1 if a candidate run regressed against a reference routes.csv")
    cmp.add_argument("--reference", type=Path, required=True, help="reference routes.csv (several seeds)")
    cmp.add_argument("--candidate", type=Path, required=True, help="candidate run directory or routes.csv")
    cmp.add_argument("--verbose", action="store_true", help="print every check, not only the failed ones")

    si = sub.add_parser("suites", help="print each suite's routes (lengths, junctions, scenarios); optionally draw maps")
    si.add_argument("routes", nargs="*", help="suites (default: town01_like town05_like ci)")
    si.add_argument("--plot", type=Path, default=None, help="folder for a PNG map per suite")

    t = sub.add_parser("train", help="train FutureX or the ltf baseline on collected episodes")
    t.add_argument("--config", type=Path, default=None, help="train config YAML (policies/futurex/configs/*.yaml)")
    t.add_argument("--kind", choices=["futurex", "ltf"], default=None)
    t.add_argument("--name", default=None, help="checkpoint name (futurex_k2, ltf, ...)")
    t.add_argument("--k", type=int, choices=[2, 4], default=None, help="CoT segments K")
    t.add_argument("--epochs", type=int, default=None)
    t.add_argument("--max-minutes", dest="max_minutes", type=float, default=None)
    t.add_argument("--data-root", dest="data_root", default=None)
    t.add_argument("--device", default=None, help="cpu (default) or cuda")
    t.add_argument("--seed", type=int, default=None)

    bench = sub.add_parser("bench", help="benchmark the harness tick cost")
    bench.add_argument("--routes", default="", help="suite (default: a generated grid)")
    bench.add_argument("--ticks", type=int, default=2000)
    bench.add_argument("--vehicles", type=int, default=100)
    bench.add_argument("--pedestrians", type=int, default=60)
    bench.add_argument("--out", type=Path, default=None, help="folder for components.csv, scaling.csv, closed_loop.csv")
    bench.add_argument("--calls", type=int, default=200, help="planner calls timed per mode")
    bench.add_argument("--ticks-only", action="store_true", help="only the harness tick components")
    bench.add_argument("--loop-routes", default="ci", help="suite of the closed-loop real-time-factor runs")
    bench.add_argument("--loop-route-id", default="ci_00")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    from harness.suite import SuiteError

    try:
        if args.command == "run":
            from harness.run_command import run_command

            return run_command(args)
        if args.command == "bev":
            from harness.bev_command import bev_command

            return bev_command(args)
        if args.command == "build-networks":
            from harness.netbuild import build_networks
            from harness.suite import BUNDLED_SUITES_DIR

            towns = [t for t in args.towns.split(",") if t] or None
            out = build_networks(args.src or BUNDLED_SUITES_DIR / "src", args.out or BUNDLED_SUITES_DIR, towns)
            for path in out:
                print(path)
            return 0
        if args.command == "collect":
            from harness.collect import collect_command

            return collect_command(args)
        if args.command == "compare":
            from harness.compare import compare_command

            return compare_command(args)
        if args.command == "suites":
            from harness.suite_info import describe_suite, plot_suite

            for name in args.routes or ["town01_like", "town05_like", "ci"]:
                print(describe_suite(name))
                if args.plot is not None:
                    args.plot.mkdir(parents=True, exist_ok=True)
                    print(f"wrote {plot_suite(name, args.plot / (Path(name).stem + '.png'))}")
            return 0
        if args.command == "train":
            from policies.futurex.train import train_command

            return train_command(args)
        if args.command == "bench":
            from harness.bench import bench_command

            return bench_command(args)
    except SuiteError as exc:
        print(f"futurex-sumo: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except FileNotFoundError as exc:
        print(f"futurex-sumo: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return EXIT_BAD_INPUT
