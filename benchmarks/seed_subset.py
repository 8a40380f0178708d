"""Copy a run's routes.csv keeping only some seeds, so that `futurex-sumo compare` can pair it with a run of those
seeds (compare pairs by (route, seed) and refuses runs whose seeds differ).

    python benchmarks/seed_subset.py RUN_DIR_OR_ROUTES_CSV --seeds 0,1,2 --out DIR    # writes DIR/routes.csv

Rows are copied as text, byte for byte (header first); nothing is re-encoded.
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path


def subset(src: Path, seeds: set[int], out: Path) -> int:
    """Write the rows of ``src`` (a routes.csv) whose seed is in ``seeds`` to ``out``/routes.csv; returns their count."""
    lines = src.read_text().splitlines(keepends=True)
    if not lines:
        raise ValueError(f"{src}: empty file")
    header = next(csv.reader([lines[0]]))
    if "seed" not in header:
        raise ValueError(f"{src}: no 'seed' column in its header")
    col = header.index("seed")
    kept = []
    for i, ln in enumerate(lines[1:], start=2):
        if not ln.strip():
            continue
        row = next(csv.reader([ln]))
        if len(row) != len(header):
            raise ValueError(f"{src}: line {i} has {len(row)} fields, the header {len(header)} (a field across lines?)")
        if int(row[col]) in seeds:
            kept.append(ln)
    out.mkdir(parents=True, exist_ok=True)
    (out / "routes.csv").write_text(lines[0] + "".join(kept))
    return len(kept)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run", type=Path, help="run directory or routes.csv")
    p.add_argument("--seeds", required=True, help="comma-separated seeds to keep")
    p.add_argument("--out", type=Path, required=True, help="folder for the subset's routes.csv")
    args = p.parse_args(argv)
    src = args.run / "routes.csv" if args.run.is_dir() else args.run
    try:
        seeds = {int(s) for s in args.seeds.split(",") if s.strip()}
        n = subset(src, seeds, args.out)
    except (OSError, ValueError) as exc:
        print(f"seed_subset: {exc}", file=sys.stderr)
        return 2
    print(f"{n} rows of seeds {sorted(seeds)} -> {args.out / 'routes.csv'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
