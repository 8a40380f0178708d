"""Seed spreads, seeds needed and the paired differences of the paper table (docs/statistics.md's numbers).

    python benchmarks/paper_table_stats.py [--routes results/paper_table/routes.csv] [--split-into DIR]

Reads the paper table's combined routes.csv (one cell per suite x policy x mode; a policy is
tagged ``<policy>@<weights>``) and prints, as Markdown:

1. per cell: mean DS, its 95 % routes-fixed interval, the pooled within-route seed SD of DS and the
   seeds per route a +-5 / +-10 DS routes-fixed interval needs (``power.seeds_needed``);
2. per town, the paper's differences with the default (round-2 DAgger) weights, FutureX-All - LTF,
   FutureX-Auto - LTF, Thinking - Instant and Auto - All, on the seeds both cells ran (cells stop gaining
   seeds once their differences are decided), paired by (route, seed) exactly as ``futurex-sumo compare``
   pairs them: ΔDS with its routes-fixed and routes-sampled 95 % intervals, the sign-flip p, the smallest
   detectable ΔDS (80 % power), the pairing correlation, the within-route SD of the differences, the seeds
   a +-5 ΔDS interval needs and the verdict.

``--split-into DIR`` also writes every cell's rows as DIR/<suite>-<policy>-<mode>/routes.csv, run
directories that ``futurex-sumo compare`` and ``futurex-sumo report`` read. A benchmark, not a test.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from harness.metrics.bootstrap import bootstrap_mean
from harness.metrics.power import seeds_needed
from harness.report.csv_files import encode_csv_line, write_atomic
from harness.report.paired import compare_paired, pair_runs
from harness.report.rows import ROUTE_CSV_HEADER, RouteRow, read_route_rows

DEFAULT_WEIGHTS = {"futurex": "futurex@futurex_k2_dagger2", "ltf": "ltf@ltf_dagger2"}
#: (label, B cell, A cell), cells as (policy, mode) with the default weights
DIFFERENCES = (
    ("FutureX-All − LTF", ("futurex", "thinking"), ("ltf", "instant")),
    ("FutureX-Auto − LTF", ("futurex", "auto"), ("ltf", "instant")),
    ("Thinking − Instant", ("futurex", "thinking"), ("futurex", "instant")),
    ("Auto − All", ("futurex", "auto"), ("futurex", "thinking")),
)
HALF_WIDTHS = (5.0, 10.0)  # [DS points] target interval half-widths


def within_route_sd(values: Sequence[float], routes: Sequence[str]) -> float:
    """Pooled within-route SD: sqrt(sum of within-route squared deviations / sum (n_g - 1))."""
    ss, df = 0.0, 0
    for r in sorted(set(routes)):
        v = np.array([x for x, g in zip(values, routes) if g == r])
        ss += float(np.sum((v - v.mean()) ** 2))
        df += v.size - 1
    return math.sqrt(ss / df) if df > 0 else math.nan


def cells(rows: Sequence[RouteRow]) -> dict[tuple[str, str, str], list[RouteRow]]:
    out: dict[tuple[str, str, str], list[RouteRow]] = {}
    for r in rows:
        out.setdefault((r.suite, r.policy, r.mode), []).append(r)
    return out


def cell_table(by_cell: dict[tuple[str, str, str], list[RouteRow]]) -> list[str]:
    head = "| town | policy | mode | runs | DS | 95 % interval (routes fixed) | within-route SD | " + " | ".join(
        f"seeds for ±{h:.0f}" for h in HALF_WIDTHS) + " |"
    lines = [head, "|" + "---|" * (7 + len(HALF_WIDTHS))]
    for (suite, policy, mode), g in sorted(by_cell.items()):
        ds, routes = [r.DS for r in g], [r.route_id for r in g]
        iv = bootstrap_mean(ds, routes)
        sd = within_route_sd(ds, routes)
        need = [str(seeds_needed(sd, len(set(routes)), h)) for h in HALF_WIDTHS]
        lines.append(f"| {suite} | {policy} | {mode} | {len(g)} | {iv.estimate:.1f} | {iv.low:.1f} … {iv.high:.1f} | "
                     f"{sd:.1f} | " + " | ".join(need) + " |")
    return lines


def difference_table(by_cell: dict[tuple[str, str, str], list[RouteRow]]) -> list[str]:
    lines = ["| town | B − A | seeds | pairs | ΔDS | 95 % routes fixed | 95 % routes sampled | p (sign-flip) | "
             "detectable at 80 % | pair correlation | within-route SD of ΔDS | seeds for ±5 | verdict |",
             "|" + "---|" * 13]
    for suite in sorted({k[0] for k in by_cell}):
        for label, (pb, mb), (pa, ma) in DIFFERENCES:
            a, b = by_cell.get((suite, DEFAULT_WEIGHTS[pa], ma)), by_cell.get((suite, DEFAULT_WEIGHTS[pb], mb))
            if not a or not b:
                continue
            common = {r.seed for r in a} & {r.seed for r in b}  # a decided difference keeps its cells' seeds
            a, b = [r for r in a if r.seed in common], [r for r in b if r.seed in common]
            pairs = pair_runs(a, b)
            fixed = compare_paired(pairs, design="routes-fixed")
            sampled = compare_paired(pairs, design="routes-sampled")
            d = [p.b.DS - p.a.DS for p in pairs]
            routes = [p.route_id for p in pairs]
            sd = within_route_sd(d, routes)
            f, s = fixed.metric("DS"), sampled.metric("DS")
            lines.append(
                f"| {suite} | {label} | {len(common)} | {len(pairs)} | {f.delta.estimate:+.1f} | "
                f"{f.delta.low:+.1f} … {f.delta.high:+.1f} | {s.delta.low:+.1f} … {s.delta.high:+.1f} | "
                f"{f.p_value:.3f} | {fixed.mde:.1f} | {fixed.correlation:+.2f} | "
                f"{sd:.1f} | {seeds_needed(sd, len(set(routes)), 5.0)} | {fixed.verdict} |")
    return lines


def split(by_cell: dict[tuple[str, str, str], list[RouteRow]], root: Path) -> None:
    """Every cell's rows as root/<suite>-<policy>-<mode>/routes.csv (policy '@' -> '-')."""
    from dataclasses import astuple

    for (suite, policy, mode), g in by_cell.items():
        folder = root / f"{suite}-{policy.replace('@', '-')}-{mode}"
        folder.mkdir(parents=True, exist_ok=True)
        write_atomic(folder / "routes.csv",
                     encode_csv_line(ROUTE_CSV_HEADER) + b"".join(encode_csv_line(astuple(r)) for r in g))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--routes", type=Path, default=Path("results/paper_table/routes.csv"))
    p.add_argument("--split-into", type=Path, default=None, help="write each cell as a run directory here")
    args = p.parse_args()
    by_cell = cells(read_route_rows(args.routes))
    print("\n".join(cell_table(by_cell)))
    print()
    print("\n".join(difference_table(by_cell)))
    if args.split_into is not None:
        split(by_cell, args.split_into)
        print(f"\nwrote {len(by_cell)} run directories under {args.split_into}")


if __name__ == "__main__":
    main()
