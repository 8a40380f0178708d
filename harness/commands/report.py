"""`futurex-sumo report RUN_DIR`: rebuild summary.csv and summary.png from the run's routes.csv.

The intervals are seeded (``harness.report.intervals.BOOTSTRAP_SEED``) and computed in (route, seed)
order, so a rebuild of an unchanged routes.csv gives byte-identical files. Without ``--intervals`` the
design already recorded in the run's summary.csv is kept (routes-fixed when there is none).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from harness.metrics.design import Design
from harness.report.intervals import DEFAULT_DESIGN, DESIGNS, check_design, summary_text
from harness.report.rows import RouteRow, read_route_rows
from harness.report.summary import recorded_design, write_summary

NAME = "report"
HELP = "rebuild summary.csv and summary.png (with 95 % intervals) from a run directory's routes.csv"


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The ``report`` subcommand's flags."""
    p.add_argument("run_dir", type=Path, metavar="RUN_DIR", help="a run directory (holds routes.csv)")
    p.add_argument("--intervals", choices=DESIGNS, default=None,
                   help="routes-fixed or routes-sampled (default: as recorded in summary.csv, else routes-fixed)")


def rebuild(run_dir: Path, design: Design) -> list[RouteRow]:
    """Write run_dir/summary.csv and summary.png from run_dir/routes.csv; returns the rows."""
    from harness.report.plots import summary_png

    rows = read_route_rows(run_dir / "routes.csv")
    write_summary(run_dir / "summary.csv", rows, design)
    summary_png(run_dir, rows, design)
    return rows


def main(args: argparse.Namespace) -> int:
    run_dir: Path = args.run_dir
    if not (run_dir / "routes.csv").is_file():
        raise FileNotFoundError(f"{run_dir}: no routes.csv")
    design = check_design(args.intervals) if args.intervals else (recorded_design(run_dir / "summary.csv")
                                                                  or DEFAULT_DESIGN)
    rows = rebuild(run_dir, design)
    print(summary_text(rows, design))
    print(f"wrote {run_dir / 'summary.csv'} {run_dir / 'summary.png'}")
    return 0
