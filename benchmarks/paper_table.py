"""The paper's Table 3 in SUMO: ltf vs FutureX Instant / All (thinking) / Auto, seeds, both towns.

    python benchmarks/paper_table.py [--towns town01_like,town05_like] [--seeds 0,1,2] [--workers 2]
                                     [--cells futurex:thinking:2:futurex_k2_dagger2,...]
                                     [--out results/paper_table]

A cell is policy:mode[:K[:WEIGHTS]]: K = 4 is the K ablation; WEIGHTS names a checkpoint in
policies/futurex/weights/ (e.g. futurex:thinking:2:futurex_k2_dagger; left out: the policy's
default), and its rows are tagged policy "<policy>@<WEIGHTS>". The default --cells are the
README's table (15 cells per town, every one named after its weights).

Each cell (town × policy × mode) is one `futurex-sumo run` into OUT/<town>-<policy>-<mode>[-k4][-WEIGHTS]/
with --resume, so an interrupted table continues where it stopped and re-running one cell with
the same seeds reproduces its rows exactly (same machine and versions; see NOTES.md on
determinism). Writes OUT/routes.csv (all cells), OUT/summary.csv (mean ± std over seeds and the
per-km columns), OUT/table.md laid out like the paper's table and OUT/ds_per_route.png, and the
latency table (the paper's Table 6: FutureX Instant, Thinking K = 2 and K = 4 at batch 1 on one
thread, measured after the cells in the same invocation) as OUT/latency.csv and in table.md.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
from pathlib import Path

from harness.commands.run import RunRequest, run_suite
from harness.report.rows import RouteRow, read_route_rows
from harness.report.summary import summarize, write_summary

# The README's table: behaviour cloning ([futurex_k2], [ltf]), the K ablation, and each DAgger round
# (the third, FutureX-only, was run on town01_like only).
DEFAULT_CELLS = ",".join([
    "ltf:instant:2:ltf", "futurex:instant:2:futurex_k2", "futurex:thinking:2:futurex_k2", "futurex:auto:2:futurex_k2",
    "futurex:thinking:4",
    "ltf:instant:2:ltf_dagger", "futurex:instant:2:futurex_k2_dagger", "futurex:thinking:2:futurex_k2_dagger",
    "futurex:auto:2:futurex_k2_dagger",
    "ltf:instant:2:ltf_dagger2", "futurex:instant:2:futurex_k2_dagger2", "futurex:thinking:2:futurex_k2_dagger2",
    "futurex:auto:2:futurex_k2_dagger2",
    "futurex:thinking:2:futurex_k2_dagger3", "futurex:auto:2:futurex_k2_dagger3",
])
PAPER_COLUMNS = ("Ped", "Veh", "Stat", "Red", "Stop", "OR", "Dev", "TO", "Block")
LABELS = {("ltf", "instant"): "LTF", ("futurex", "instant"): "FutureX-Instant",
          ("futurex", "thinking"): "FutureX-All", ("futurex", "auto"): "FutureX-Auto",
          ("futurex-k4", "instant"): "FutureX-Instant (K = 4)", ("futurex-k4", "thinking"): "FutureX-All (K = 4)",
          ("futurex-k4", "auto"): "FutureX-Auto (K = 4)"}


@dataclasses.dataclass(frozen=True)
class Cell:
    policy: str  # futurex | ltf
    mode: str  # instant | thinking | auto
    k: int = 2  # CoT segments
    weights: str = ""  # checkpoint stem in policies/futurex/weights ("" = the policy's default)

    @staticmethod
    def parse(text: str) -> Cell:
        parts = text.split(":")
        if not 2 <= len(parts) <= 4:
            raise SystemExit(f"--cells: {text!r} is not policy:mode[:K[:WEIGHTS]]")
        return Cell(parts[0], parts[1], int(parts[2]) if len(parts) > 2 else 2, parts[3] if len(parts) > 3 else "")

    def dir(self, out: Path, town: str) -> Path:
        name = f"{town}-{self.policy}-{self.mode}" + (f"-k{self.k}" if self.k != 2 else "")
        return out / (name + (f"-{self.weights}" if self.weights else ""))

    def kwargs(self) -> tuple[tuple[str, object], ...]:
        from policies.futurex.policy import WEIGHTS_DIR

        kw: tuple[tuple[str, object], ...] = (("k", self.k),) if self.policy == "futurex" and self.k != 2 else ()
        return kw + ((("weights", str(WEIGHTS_DIR / f"{self.weights}.pt")),) if self.weights else ())

    def tag(self) -> str:
        """The policy name its table rows carry."""
        return self.policy + (f"-k{self.k}" if self.k != 2 else "") + (f"@{self.weights}" if self.weights else "")


def run_cells(towns: list[str], cells: list[Cell], seeds: tuple[int, ...], workers: int, out: Path,
              report_only: bool = False) -> list[RouteRow]:
    rows: list[RouteRow] = []
    for town in towns:
        for c in cells:
            cell = c.dir(out, town)
            if report_only:
                if not (cell / "routes.csv").is_file():
                    print(f"note: {cell} has not been run; left out of the table")
                    continue
            else:
                run_suite(RunRequest(routes=town, policy=c.policy, mode=c.mode, seeds=seeds, workers=workers,
                                     out=cell, resume=True, policy_kwargs=c.kwargs(), quiet=False))
            rows += [dataclasses.replace(r, policy=c.tag()) for r in read_route_rows(cell / "routes.csv")
                     if r.seed in seeds]
    return rows


def _label(policy: str, mode: str) -> str:
    """The paper's method name; a non-default checkpoint is named in brackets."""
    base, _, weights = policy.partition("@")
    label = LABELS.get((base, mode), f"{base} {mode}")
    return f"{label} [{weights}]" if weights else label


def _pm(mean: float, std: float, digits: int) -> str:
    """'mean ± std', or just the mean with one seed (no spread to show)."""
    return f"{mean:.{digits}f}" if std != std else f"{mean:.{digits}f} ± {std:.{digits}f}"


def table_markdown(rows: list[RouteRow]) -> str:
    lines = ["| town | method | DS ↑ | RC ↑ | IS ↑ | " + " | ".join(PAPER_COLUMNS) + " | think % | RTF |",
             "|---|---|---|---|---|" + "---|" * len(PAPER_COLUMNS) + "---|---|"]
    order = {key: i for i, key in enumerate(dict.fromkeys((r.suite, r.policy, r.mode) for r in rows))}  # --cells order
    for rec in sorted(summarize(rows), key=lambda rec: order[(str(rec["suite"]), str(rec["policy"]), str(rec["mode"]))]):
        label = _label(str(rec["policy"]), str(rec["mode"]))
        per_km = " | ".join(f"{float(rec[c]):.2f}" for c in PAPER_COLUMNS)
        think = float(rec["think_ratio"])
        lines.append(
            f"| {rec['suite']} | {label} | {_pm(float(rec['DS_mean']), float(rec['DS_std']), 1)} | "
            f"{_pm(float(rec['RC_mean']), float(rec['RC_std']), 1)} | {_pm(float(rec['IS_mean']), float(rec['IS_std']), 2)} | "
            f"{per_km} | {'' if think != think else f'{100 * think:.1f}'} | "
            f"{float(rec['realtime_factor']):.1f} |")
    return "\n".join(lines) + "\n"


def latency_table(calls: int) -> tuple[list[dict[str, object]], str]:
    """FutureX planner latency per mode [ms] (policies.futurex.latency.forward_latency_ms) -> (CSV rows, markdown)."""
    import numpy as np

    from policies.futurex.latency import forward_latency_ms

    ms = forward_latency_ms(calls)
    base = float(np.median(ms["planner_instant"]))
    names = {"planner_instant": ("Instant", 2), "planner_thinking_k2": ("Thinking", 2),
             "planner_thinking_k4": ("Thinking", 4)}
    rows: list[dict[str, object]] = []
    lines = ["| mode | K | median ms | p95 ms | × Instant |", "|---|---|---|---|---|"]
    for key, (mode, k) in names.items():
        med, p95 = float(np.median(ms[key])), float(np.percentile(ms[key], 95))
        rows.append({"mode": mode, "K": k, "median_ms": round(med, 3), "p95_ms": round(p95, 3),
                     "ratio_to_instant": round(med / base, 2)})
        lines.append(f"| {mode} | {'-' if mode == 'Instant' else k} | {med:.2f} | {p95:.2f} | {med / base:.2f} |")
    return rows, "\n".join(lines) + "\n"


def plot_ds_per_route(rows: list[RouteRow], path: Path) -> None:
    """One panel per town: a bar per method and route (DS mean over seeds), legend on the right."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    suites = sorted({r.suite for r in rows})
    kinds = list(dict.fromkeys((r.policy, r.mode) for r in rows))  # in --cells order
    width = 0.85 / max(1, len(kinds))
    n_routes = max(len({r.route_id for r in rows if r.suite == s}) for s in suites)
    fig, axes = plt.subplots(len(suites), 1, figsize=(max(9.0, 1.5 * n_routes + 3.5), 3.6 * len(suites)),
                             squeeze=False)
    colors = plt.get_cmap("tab20")(np.linspace(0, 1, max(2, len(kinds))))
    for ax, suite in zip(axes[:, 0], suites):
        routes = sorted({r.route_id for r in rows if r.suite == suite})
        for j, (policy, mode) in enumerate(kinds):
            means = [np.mean([r.DS for r in rows if (r.suite, r.route_id, r.policy, r.mode) == (suite, rid, policy, mode)]
                             or [np.nan]) for rid in routes]
            ax.bar(np.arange(len(routes)) + j * width, means, width, label=_label(policy, mode), color=colors[j])
        ax.set_xticks(np.arange(len(routes)) + 0.425 - width / 2, routes, rotation=20, ha="right")
        ax.set_ylabel("DS (mean over seeds)")
        ax.set_title(suite, fontsize=10)
        ax.set_ylim(0, 105)
        ax.grid(axis="y", alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--towns", default="town01_like,town05_like")
    p.add_argument("--seeds", default="0,1,2")
    p.add_argument("--cells", default=DEFAULT_CELLS, help="policy:mode[:K[:WEIGHTS]] list (default: the README table)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--out", type=Path, default=Path("results/paper_table"))
    p.add_argument("--latency-calls", type=int, default=300, help="planner calls per mode for the latency table")
    p.add_argument("--report-only", action="store_true",
                   help="run nothing: build the table from the cells already in OUT (missing ones are left out)")
    args = p.parse_args()
    cells = [Cell.parse(c) for c in args.cells.split(",")]
    seeds = tuple(int(s) for s in args.seeds.split(","))
    rows = run_cells(args.towns.split(","), cells, seeds, args.workers, args.out, args.report_only)
    args.out.mkdir(parents=True, exist_ok=True)
    from harness.report.rows import append_route_row

    combined = args.out / "routes.csv"
    combined.unlink(missing_ok=True)
    for r in rows:
        append_route_row(combined, r)
    write_summary(args.out / "summary.csv", rows)
    latency_rows, latency_md = latency_table(args.latency_calls)
    with open(args.out / "latency.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(latency_rows[0]))
        w.writeheader()
        w.writerows(latency_rows)
    text = table_markdown(rows) + "\nPlanner latency (batch 1, one thread, this machine):\n\n" + latency_md
    (args.out / "table.md").write_text(text)
    plot_ds_per_route(rows, args.out / "ds_per_route.png")
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
