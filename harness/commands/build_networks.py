"""`futurex-sumo build-networks`: the bundled networks from their plain-XML sources (netconvert)."""

from __future__ import annotations

import argparse
from pathlib import Path

NAME = "build-networks"
HELP = 'build networks/*.net.xml and *.poly.xml from networks/src'


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The ``build-networks`` subcommand's flags."""
    p.add_argument("--towns", default="", help="comma-separated towns (default all)")
    p.add_argument("--src", type=Path, default=None)
    p.add_argument("--out", type=Path, default=None)


def main(args: argparse.Namespace) -> int:
    from harness.suite import BUNDLED_SUITES_DIR
    from harness.sumo.netbuild import build_networks

    towns = [t for t in args.towns.split(",") if t] or None
    out = build_networks(args.src or BUNDLED_SUITES_DIR / "src", args.out or BUNDLED_SUITES_DIR, towns)
    for path in out:
        print(path)
    return 0
