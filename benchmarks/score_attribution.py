"""Where each run's driving score went (issue 13: why FutureX-All misses 70 / 50 DS).

    python benchmarks/score_attribution.py RUN_DIR [RUN_DIR ...] [--label NAME ...] [--seeds 0,1,2] [--out FILE.md]

For each run folder (its ``routes.csv`` and ``infractions.csv``), the mean over its route runs of the DS points each
class gives back when forgiven alone (``harness.report.score_attribution``: a collision class by the other
actor's origin, scripted ``scn_*`` or background ``bg_*``; red lights, stop signs, outside the lanes; finishing an
unfinished route at its own IS), with the runs that have the class and its events per run. Classes are
ordered by their cost in the first folder. Prints a Markdown table; ``--out`` writes it too.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from harness.report.rows import read_infractions, read_route_rows
from harness.report.score_attribution import EVERYTHING, ClassCost, attribute_runs, summarise


def cell_costs(folder: Path, seeds: set[int] | None) -> tuple[int, float, dict[str, ClassCost]]:
    """(route runs, mean DS, class -> ClassCost) of one run folder."""
    rows = read_route_rows(folder / "routes.csv")
    if not rows:
        sys.exit(f"{folder / 'routes.csv'}: no route rows")
    if seeds is not None:
        rows = [r for r in rows if r.seed in seeds]
    runs = attribute_runs(rows, read_infractions(folder / "infractions.csv"))
    return len(runs), sum(r.ds for r in runs) / max(len(runs), 1), {c.cls: c for c in summarise(runs)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folders", nargs="+", type=Path)
    ap.add_argument("--label", action="append", default=[], help="a column name per folder (default: its name)")
    ap.add_argument("--seeds", default="", help="comma-separated seeds to keep (default: all)")
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--plot", type=Path, default=None, help="a bar chart of the costs (PNG)")
    args = ap.parse_args()
    if args.label and len(args.label) != len(args.folders):
        ap.error(f"--label: {len(args.label)} given for {len(args.folders)} folders")
    seeds = {int(s) for s in args.seeds.split(",")} if args.seeds else None
    labels = args.label or [f.name for f in args.folders]
    cells = [cell_costs(f, seeds) for f in args.folders]
    order = [c for c in cells[0][2] if c != EVERYTHING]
    order += sorted({c for cell in cells for c in cell[2]} - set(order) - {EVERYTHING}) + [EVERYTHING]
    lines = ["DS points each class gives back when forgiven alone (mean over route runs; runs with it, events per "
             "run). Costs do not add up: DS is a product.", "",
             "| class | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels),
             "| route runs, mean DS | " + " | ".join(f"{n}, {ds:.1f}" for n, ds, _ in cells) + " |"]
    for cls in order:
        parts = []
        for n, _, costs in cells:
            c = costs.get(cls)
            parts.append("—" if c is None else f"**{c.mean_cost:.1f}**" + (
                "" if cls == EVERYTHING else f" ({c.runs_with}/{n}; {c.events_per_run:.2f})"))
        lines.append(f"| {cls} | " + " | ".join(parts) + " |")
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(text)
    if args.plot:
        plot_costs(args.plot, labels, cells, [c for c in order if c != EVERYTHING])


def plot_costs(path: Path, labels: list[str], cells: list[tuple[int, float, dict[str, ClassCost]]],
               classes: list[str]) -> None:
    """Grouped horizontal bars: one group per class, one bar per folder, the mean DS points it costs."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    y = np.arange(len(classes))  # [n_classes]
    height = 0.8 / len(cells)
    fig, ax = plt.subplots(figsize=(8, 0.45 * len(classes) * max(1, len(cells) / 2) + 1.2))
    for i, (label, (_, ds, costs)) in enumerate(zip(labels, cells, strict=True)):
        vals = [costs[c].mean_cost if c in costs else 0.0 for c in classes]
        ax.barh(y + i * height, vals, height, label=f"{label} (DS {ds:.1f})")
    ax.set_yticks(y + 0.4 - height / 2, classes)
    ax.invert_yaxis()
    ax.set_xlabel("DS points given back when forgiven alone (mean over route runs)")
    ax.legend(loc="lower right")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
