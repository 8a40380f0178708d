"""`futurex-sumo suites`: each suite's routes (lengths, junctions, scenarios), optionally as maps."""

from __future__ import annotations

import argparse
from pathlib import Path

NAME = "suites"
HELP = "print each suite's routes (lengths, junctions, scenarios); optionally draw maps"


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The ``suites`` subcommand's flags."""
    p.add_argument("routes", nargs="*", help="suites (default: town01_like town05_like ci)")
    p.add_argument("--plot", type=Path, default=None, help="folder for a PNG map per suite")


def main(args: argparse.Namespace) -> int:
    from harness.report.suite_info import describe_suite, plot_suite

    for name in args.routes or ["town01_like", "town05_like", "ci"]:
        print(describe_suite(name))
        if args.plot is not None:
            args.plot.mkdir(parents=True, exist_ok=True)
            print(f"wrote {plot_suite(name, args.plot / (Path(name).stem + '.png'))}")
    return 0
