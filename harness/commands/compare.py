"""`futurex-sumo compare`: B against A on the same (route, seed) pairs, or the CI gate against a reference.

Two forms (docs/statistics.md):

- ``compare A B``: two run directories (or routes.csv files) of the same suite and seeds. Prints ΔDS,
  ΔRC, ΔIS with paired bootstrap intervals and sign-flip p-values, Δ of every per-km rate (Holm), the
  pairing correlation, the smallest detectable ΔDS and one verdict line; writes comparison.csv,
  pairs.csv and paired_differences.png into ``--out`` (default ``results/compare/<A>_vs_<B>/``, never
  into the run directories). Exit 0 for any verdict, 2 for runs that cannot be paired.
- ``compare --reference REF.csv --candidate DIR``: the regression gate (``harness.report.compare``);
  exit 1 for a regression, 2 for bad input.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from harness.commands.args import EXIT_BAD_INPUT
from harness.report.compare import compare_rows, ds_interval_line, format_checks
from harness.report.intervals import DEFAULT_DESIGN, DESIGNS, check_design
from harness.report.paired import (
    PairingError,
    compare_paired,
    compare_unpaired,
    format_comparison,
    pair_runs,
    write_outputs,
)
from harness.report.rows import RouteRow, read_route_rows

NAME = "compare"
HELP = "compare run B with run A on the same (route, seed) pairs, or gate a candidate against a reference"
EXIT_REGRESSION = 1
COMPARE_ROOT = Path("results") / "compare"  # default --out is COMPARE_ROOT / "<A>_vs_<B>"


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The ``compare`` subcommand's flags."""
    p.add_argument("runs", nargs="*", type=Path, metavar="RUN",
                   help="A and B: two run directories (or routes.csv files); B - A is reported")
    p.add_argument("--intervals", choices=DESIGNS, default=DEFAULT_DESIGN,
                   help="A B form: routes-fixed (default: seeds resampled within each route) or routes-sampled")
    p.add_argument("--unpaired", action="store_true",
                   help="compare runs whose seeds or rows do not match (same suite and routes): unpaired bootstrap")
    p.add_argument("--out", type=Path, default=None,
                   help=f"where comparison.csv, pairs.csv and the figure go (default {COMPARE_ROOT}/<A>_vs_<B>)")
    p.add_argument("--reference", type=Path, default=None, help="gate form: reference routes.csv")
    p.add_argument("--candidate", type=Path, default=None, help="gate form: candidate run directory or routes.csv")
    p.add_argument("--verbose", action="store_true", help="gate form: print every check, not only the failed ones")


def routes_csv(path: Path) -> Path:
    """A run directory's routes.csv, or the file itself; FileNotFoundError (exit 2) when there is none."""
    csv = path / "routes.csv" if path.is_dir() else path
    if not csv.is_file():
        raise FileNotFoundError(f"{path}: no routes.csv")
    return csv


def run_name(path: Path) -> str:
    """The name a run goes by in outputs: its directory's name (a routes.csv's parent)."""
    return (path.parent if path.is_file() or path.suffix == ".csv" else path).resolve().name


def _read(path: Path) -> list[RouteRow]:
    rows = read_route_rows(routes_csv(path))
    if not rows:
        raise FileNotFoundError(f"{routes_csv(path)}: no route runs")
    return rows


def _bad(message: str) -> int:
    print(f"futurex-sumo compare: error: {message}", file=sys.stderr)
    return EXIT_BAD_INPUT


def main(args: argparse.Namespace) -> int:
    if args.reference is not None or args.candidate is not None:
        if args.runs or args.unpaired or args.out is not None:
            return _bad("use either RUN_A RUN_B or --reference/--candidate, not both")
        if args.reference is None or args.candidate is None:
            return _bad("the gate needs both --reference and --candidate")
        return gate(args.reference, args.candidate, args.verbose)
    if len(args.runs) != 2:
        return _bad(f"give two runs, A and B (got {len(args.runs)}), or --reference REF --candidate DIR")
    return compare_two(args.runs[0], args.runs[1], check_design(args.intervals), args.unpaired, args.out)


def compare_two(path_a: Path, path_b: Path, design: str, unpaired: bool, out: Path | None) -> int:
    """``compare A B``: print the comparison and write its files; 0 for any verdict, 2 for bad input."""
    a, b = _read(path_a), _read(path_b)
    name_a, name_b = run_name(path_a), run_name(path_b)
    d = check_design(design)
    try:
        if unpaired:
            comparison = compare_unpaired(a, b, name_a=name_a, name_b=name_b, design=d)
        else:
            comparison = compare_paired(pair_runs(a, b), name_a=name_a, name_b=name_b, design=d)
    except PairingError as exc:
        return _bad(str(exc))
    print(format_comparison(comparison))
    written = write_outputs(out or COMPARE_ROOT / f"{name_a}_vs_{name_b}", comparison, a, b)
    print("wrote " + " ".join(str(p) for p in written))
    return 0


def gate(reference: Path, candidate: Path, verbose: bool) -> int:
    """The CI gate: 0 pass, 1 regression, 2 bad input."""
    ref, cand = _read(reference), _read(candidate)
    try:
        checks = compare_rows(ref, cand)
        interval = ds_interval_line(ref, cand)
    except PairingError as exc:
        return _bad(str(exc))
    print(format_checks(checks, only_failed=not verbose))
    print(interval)
    bad = [c for c in checks if not c.ok]
    n_ref = len({r.seed for r in ref})
    print(f"{len(checks) - len(bad)}/{len(checks)} checks passed (reference: {len(ref)} route runs over "
          f"{n_ref} seed{'s' if n_ref != 1 else ''}; candidate: {len(cand)} route runs)")
    if bad:
        print("REGRESSION: " + "; ".join(c.what for c in bad))
        return EXIT_REGRESSION
    return 0
