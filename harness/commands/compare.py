"""`futurex-sumo compare`: the CI regression gate of a candidate run against a reference routes.csv."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from harness.report.compare import compare_rows, format_checks
from harness.report.rows import read_route_rows

NAME = "compare"
HELP = 'exit 1 if a candidate run regressed against a reference routes.csv'


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The ``compare`` subcommand's flags."""
    p.add_argument("--reference", type=Path, required=True, help="reference routes.csv (several seeds)")
    p.add_argument("--candidate", type=Path, required=True, help="candidate run directory or routes.csv")
    p.add_argument("--verbose", action="store_true", help="print every check, not only the failed ones")


def main(args: argparse.Namespace) -> int:
    ref = read_route_rows(args.reference)
    cand_path = args.candidate / "routes.csv" if args.candidate.is_dir() else args.candidate
    if not ref:
        raise FileNotFoundError(f"{args.reference}: no reference rows")
    if not cand_path.is_file():
        raise FileNotFoundError(f"{cand_path}: no candidate routes.csv")
    cand = read_route_rows(cand_path)
    checks = compare_rows(ref, cand)
    print(format_checks(checks, only_failed=not args.verbose))
    bad = [c for c in checks if not c.ok]
    n_ref = len({r.seed for r in ref})
    print(f"{len(checks) - len(bad)}/{len(checks)} checks passed (reference: {len(ref)} route runs over "
          f"{n_ref} seed{'s' if n_ref != 1 else ''}; candidate: {len(cand)} route runs)")
    if bad:
        print("REGRESSION: the candidate is worse than the reference beyond the stated tolerances")
        return 1
    return 0 if all(math.isfinite(c.candidate) for c in checks) else 1
