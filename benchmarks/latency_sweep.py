"""Is thinking worth its latency? The paper's Table 3 cells in a closed loop where a plan takes time to arrive.

    python benchmarks/latency_sweep.py [--routes ci] [--seeds 0,1,2,3] [--workers 2] [--out results/latency]
                                       [--fixed-ms 50,100,200,400] [--auto-thinking-ms 100,200,400]
                                       [--measured 10,30] [--futurex-weights PT] [--ltf-weights PT]
                                       [--report-only]

Every cell (LTF, FutureX Instant, All = thinking, Auto; default weights unless --*-weights) runs the same suite and seeds under:

- ``none``: the synchronous loop (the leaderboard's; thinking is free), the reference every row is paired with;
- ``fixed:MS`` for every call. Anything below one tick (50 ms at 20 Hz) lands on the next tick, so ``fixed:50``
  *is* the paper's own H20 figures (LTF 2.3 ms, All 17.0 ms: ``paper-h20``) and this CPU's 3-10 ms; ``fixed:0``
  drives exactly as ``none`` (tests/unit/test_latency_episode.py pins both), so neither is run again;
- Auto only, ``instant=2.3,thinking=MS``: thinking costs MS, an instant call LTF's 2.3 ms (the next tick), which
  is where Auto can win back what All loses (All always thinks, so for All this setting is ``fixed:MS``);
- ``measured:K``: the planner's own measured time × K, a K-times slower computer (not reproducible: rows say so).

Each (cell, setting) is one ``futurex-sumo run`` into OUT/<cell>/<setting>/ with --resume. The report pairs
rows by (route, seed) exactly as ``futurex-sumo compare`` does (routes fixed, seeds resampled) and writes
OUT/routes.csv, OUT/paired.csv, OUT/table.md and OUT/ds_vs_latency.png:

1. each setting against ``none`` of the same cell (what latency costs that planner);
2. at each thinking latency, All and Auto against Instant and LTF at their own latency (``fixed:50``): the
   paper's question, does thinking still pay once it costs time, and does Auto win it back.

A benchmark, not a test: it runs many route runs (≈ 15 s each on the CI suite, one core).
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
from collections.abc import Sequence
from pathlib import Path

from harness.commands.run import RunRequest, run_suite
from harness.report.csv_files import encode_csv_line, write_atomic
from harness.report.paired import Comparison, compare_paired, pair_runs
from harness.report.rows import ROUTE_CSV_HEADER, RouteRow, read_route_rows
from harness.suite import parse_latency

CELLS = (("LTF", "ltf", "instant"), ("Instant", "futurex", "instant"), ("All", "futurex", "thinking"),
         ("Auto", "futurex", "auto"))
NEXT_TICK = "fixed:50"  # every latency below one tick, the paper's H20 figures and this CPU's included
INSTANT_COST_MS = 2.3  # [ms] the paper's Table 6 LTF latency, used for Auto's instant calls


@dataclasses.dataclass(frozen=True)
class Setting:
    latency: str  # canonical --latency text
    thinking_ms: float  # [ms] what a thinking call costs under it (NaN for measured)
    label: str

    @property
    def slug(self) -> str:
        return self.latency.replace(":", "-").replace(",", "_").replace("=", "")


def settings_for(cell: str, fixed: Sequence[float], auto_thinking: Sequence[float],
                 measured: Sequence[float]) -> list[Setting]:
    out = [Setting("none", 0.0, "none (synchronous)")]
    out += [Setting(parse_latency(f"fixed:{ms:g}").text, ms, f"fixed {ms:g} ms") for ms in fixed]
    if cell == "Auto":
        out += [Setting(parse_latency(f"instant={INSTANT_COST_MS:g},thinking={ms:g}").text, ms,
                        f"instant {INSTANT_COST_MS:g} / thinking {ms:g} ms") for ms in auto_thinking]
    out += [Setting(parse_latency(f"measured:{k:g}").text, float("nan"), f"measured x{k:g}") for k in measured]
    return out


def run_all(args: argparse.Namespace) -> dict[tuple[str, str], list[RouteRow]]:
    rows: dict[tuple[str, str], list[RouteRow]] = {}
    for cell, policy, mode in CELLS:
        for s in settings_for(cell, args.fixed_ms, args.auto_thinking_ms, args.measured):
            out = args.out / cell / s.slug
            if f"{cell}/{s.slug}" in args.skip:
                continue
            if not args.report_only and not _complete(out, args):
                print(f"== {cell} ({policy}:{mode}) latency {s.latency} -> {out}", flush=True)
                weights = args.futurex_weights if policy == "futurex" else args.ltf_weights
                kwargs = (("weights", str(weights)),) if weights else ()
                run_suite(RunRequest(routes=args.routes, policy=policy, mode=mode, seeds=args.seeds,
                                     route_ids=args.route_ids, workers=args.workers, out=out, resume=True,
                                     latency=s.latency, quiet=True, policy_kwargs=kwargs))
            if (out / "routes.csv").is_file():
                rows[(cell, s.latency)] = [r for r in read_route_rows(out / "routes.csv") if r.seed in args.seeds]
    return rows


def _complete(out: Path, args: argparse.Namespace) -> bool:
    """True when OUT/routes.csv already holds every (route, seed) of the sweep: such a cell is not run again, so
    the sweep continues after a commit (``--resume`` refuses rows of another harness commit, rightly, but a finished
    cell needs nothing resumed; a half-finished one from another commit must be removed and run again)."""
    from harness.suite import load_suite, resolve_suite_path

    if not (out / "routes.csv").is_file():
        return False
    ids = args.route_ids or tuple(r.id for r in load_suite(resolve_suite_path(args.routes)).routes)
    have = {(r.route_id, r.seed) for r in read_route_rows(out / "routes.csv")}
    return all((rid, seed) in have for rid in ids for seed in args.seeds)


def _cmp(a: list[RouteRow], b: list[RouteRow], na: str, nb: str) -> Comparison:
    return compare_paired(pair_runs(a, b, (na, nb)), name_a=na, name_b=nb)


def _row(question: str, c: Comparison, thinking_ms: float) -> dict[str, object]:
    ds = c.metric("DS")
    return {"question": question, "A": c.name_a, "B": c.name_b, "thinking_ms": thinking_ms, "pairs": c.n_a,
            "DS_A": round(ds.a, 2), "DS_B": round(ds.b, 2), "dDS": round(ds.delta.estimate, 2),
            "dDS_low": round(ds.delta.low, 2), "dDS_high": round(ds.delta.high, 2), "p": round(ds.p_value, 4),
            "verdict": c.verdict, "mde": round(c.mde, 1), "corr": round(c.correlation, 2),
            "RC_B": round(c.metric("RC").b, 1), "think_B": _think(c)}


def _think(c: Comparison) -> float:
    ratios = [p.b.think_ratio for p in c.pairs if p.b.think_ratio == p.b.think_ratio]
    return round(100.0 * sum(ratios) / len(ratios), 1) if ratios else float("nan")


def analyse(rows: dict[tuple[str, str], list[RouteRow]], args: argparse.Namespace) -> list[dict[str, object]]:
    out: list[dict[str, object]] = []
    for cell, _, _ in CELLS:  # 1. what latency costs each planner
        base = rows.get((cell, "none"))
        for s in settings_for(cell, args.fixed_ms, args.auto_thinking_ms, args.measured)[1:]:
            if base and (cell, s.latency) in rows:
                out.append(_row("latency cost", _cmp(base, rows[(cell, s.latency)], f"{cell} none",
                                                     f"{cell} {s.latency}"), s.thinking_ms))
    ref = {name: rows.get((name, NEXT_TICK)) for name in ("Instant", "LTF")}  # 2. does thinking pay at its cost
    for ms in sorted(set(args.fixed_ms) | set(args.auto_thinking_ms)):
        candidates = [("All", parse_latency(f"fixed:{ms:g}").text)]
        auto = (parse_latency(f"instant={INSTANT_COST_MS:g},thinking={ms:g}").text if ms in args.auto_thinking_ms
                else parse_latency(f"fixed:{ms:g}").text)
        candidates.append(("Auto", auto))
        for cell, setting in candidates:
            for name, base in ref.items():
                if base and (cell, setting) in rows:
                    out.append(_row("thinking at its cost", _cmp(base, rows[(cell, setting)], f"{name} {NEXT_TICK}",
                                                                 f"{cell} {setting}"), ms))
    return out


def table_markdown(results: list[dict[str, object]], seeds: Sequence[int], routes: str) -> str:
    head = ("| B − A | thinking latency | pairs | DS A | DS B | ΔDS [95 %] | p | verdict | MDE | think % |\n"
            "|---|---|---|---|---|---|---|---|---|---|\n")
    lines = [f"Suite `{routes}`, seeds {','.join(map(str, seeds))}; paired by (route, seed), routes fixed.\n"]
    for question in ("latency cost", "thinking at its cost"):
        lines.append(f"\n**{question}**\n\n" + head)
        for r in (r for r in results if r["question"] == question):
            ms = float(r["thinking_ms"])  # type: ignore[arg-type]
            lines.append(f"| {r['B']} − {r['A']} | {'measured' if ms != ms else f'{ms:g} ms'} | {r['pairs']} | "
                         f"{r['DS_A']} | {r['DS_B']} | {float(r['dDS']):+.1f} [{r['dDS_low']}, {r['dDS_high']}] | "
                         f"{r['p']} | {r['verdict']} | {r['mde']} | {r['think_B']} |\n")
    return "".join(lines)


def plot(rows: dict[tuple[str, str], list[RouteRow]], args: argparse.Namespace, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from harness.report.intervals import group_intervals

    fig, ax = plt.subplots(figsize=(7, 4.2))
    for i, (cell, _, _) in enumerate(CELLS):
        xs, ys, lo, hi = [], [], [], []
        for s in settings_for(cell, args.fixed_ms, [], []):
            if (cell, s.latency) not in rows:
                continue
            iv = group_intervals(rows[(cell, s.latency)]).scores["DS"]
            xs.append(s.thinking_ms + (i - 1.5) * 4)
            ys.append(iv.estimate)
            lo.append(iv.estimate - iv.low if iv.low == iv.low else 0.0)
            hi.append(iv.high - iv.estimate if iv.high == iv.high else 0.0)
        ax.errorbar(xs, ys, yerr=np.array([lo, hi]), marker="o", capsize=3, label=cell)
    auto = [(ms, rows.get(("Auto", parse_latency(f"instant={INSTANT_COST_MS:g},thinking={ms:g}").text)))
            for ms in args.auto_thinking_ms]
    auto = [(ms, r) for ms, r in auto if r]
    if auto:
        ax.plot([ms for ms, _ in auto], [sum(x.DS for x in r) / len(r) for _, r in auto], "k--", marker="s",
                label=f"Auto, instant calls {INSTANT_COST_MS:g} ms")
    ax.set_xlabel("planner latency of every call [ms] (0 = synchronous)")
    ax.set_ylabel("mean DS (95 % interval, routes fixed)")
    ax.set_title(f"DS against planner latency, suite {args.routes}")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _floats(text: str) -> list[float]:
    return [float(x) for x in text.split(",") if x.strip()]


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--routes", default="ci")
    p.add_argument("--seeds", type=lambda s: tuple(int(x) for x in s.split(",")), default=(0, 1, 2, 3))
    p.add_argument("--route-ids", type=lambda s: tuple(x for x in s.split(",") if x), default=(),
                   help="a subset of the suite's routes (default all)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--out", type=Path, default=Path("results/latency"))
    p.add_argument("--fixed-ms", type=_floats, default=[50.0, 100.0, 200.0, 400.0])
    p.add_argument("--auto-thinking-ms", type=_floats, default=[100.0, 200.0, 400.0])
    p.add_argument("--measured", type=_floats, default=[10.0, 30.0])
    p.add_argument("--skip", type=lambda s: {x for x in s.split(",") if x}, default=set(),
                   help="CELL/SETTING directories not to run now, e.g. Auto/fixed-200 (the report uses what exists)")
    p.add_argument("--futurex-weights", type=Path, default=None,
                   help="FutureX checkpoint for Instant / All / Auto (default: the policy's default weights)")
    p.add_argument("--ltf-weights", type=Path, default=None, help="ltf checkpoint (default: the policy's default)")
    p.add_argument("--report-only", action="store_true", help="only rebuild the report from OUT")
    args = p.parse_args(argv)
    rows = run_all(args)
    args.out.mkdir(parents=True, exist_ok=True)
    all_rows = [r for rs in rows.values() for r in rs]
    if all_rows:
        write_atomic(args.out / "routes.csv",
                     encode_csv_line(ROUTE_CSV_HEADER) + b"".join(encode_csv_line(dataclasses.astuple(r)) for r in all_rows))
    results = analyse(rows, args)
    if results:
        with (args.out / "paired.csv").open("w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(results[0]))
            w.writeheader()
            w.writerows(results)
    md = table_markdown(results, args.seeds, args.routes)
    (args.out / "table.md").write_text(md)
    plot(rows, args, args.out / "ds_vs_latency.png")
    print(md)
    print(f"wrote {args.out}/routes.csv paired.csv table.md ds_vs_latency.png")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
