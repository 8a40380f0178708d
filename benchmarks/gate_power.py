"""The CI gate's measured power: false alarms under a change that cannot matter, detection of injected regressions.

Each condition is a pool of route runs on the CI suite over many seeds (``--pools``: run directories named
after the condition, one of them ``reference``), made with ``benchmarks/gate_regressions.py``'s plug-ins, e.g.

    futurex-sumo run --routes ci --seeds 0,...,23 --policy futurex --mode auto --out POOLS/reference
    futurex-sumo run --routes ci --seeds 0,...,23 --policy benchmarks/gate_regressions.py:Jittered --out POOLS/null_jitter

A resampled gate draws ``--gate-seeds`` seeds without replacement from the seeds both pools share, pairs the
condition's route runs with the reference's on those seeds, and applies the gate exactly as ``.ci/run`` does
(``harness.report.compare.compare_rows``: any failed check is a regression). Reported per condition: the
share of ``--resamples`` gates that flag a regression (for ``null_*`` conditions: the false-alarm rate), with
an exact binomial interval, and the condition's cost, its paired mean ΔDS over the whole pool with a
routes-fixed interval. Resampled gates share seeds, so the rates carry less information than their count
suggests: the pool size bounds it.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
from pathlib import Path

import numpy as np

from harness.metrics.bootstrap import bootstrap_mean
from harness.metrics.exact_intervals import binomial_proportion
from harness.report.compare import compare_rows
from harness.report.rows import RouteRow, read_route_rows


def _by_seed(rows: list[RouteRow]) -> dict[int, list[RouteRow]]:
    out: dict[int, list[RouteRow]] = {}
    for r in rows:
        out.setdefault(r.seed, []).append(r)
    return out


def gate_rate(ref: list[RouteRow], cand: list[RouteRow], gate_seeds: int, resamples: int, seed: int) -> tuple[int, int]:
    """(gates that flag a regression, gates) over resampled seed sets of the candidate's complete seeds."""
    ref_s, cand_s = _by_seed(ref), _by_seed(cand)
    n_routes = len({r.route_id for r in ref})
    shared = sorted(s for s in set(ref_s) & set(cand_s) if len(cand_s[s]) == n_routes)  # a pool still running
    if len(shared) < gate_seeds:
        raise SystemExit(f"only {len(shared)} shared seeds, fewer than --gate-seeds {gate_seeds}")
    rng = np.random.Generator(np.random.PCG64(seed))
    flagged = 0
    for _ in range(resamples):
        seeds = rng.choice(shared, size=gate_seeds, replace=False)
        c = [row for s in seeds for row in cand_s[int(s)]]
        flagged += any(not check.ok for check in compare_rows(ref, c))  # the whole reference, as .ci/run
    return flagged, resamples


def cost(ref: list[RouteRow], cand: list[RouteRow]) -> tuple[float, float, float, int]:
    """Paired mean ΔDS (cand - ref) over all shared (route, seed), with its routes-fixed 95 % interval."""
    by = {(r.route_id, r.seed): r for r in ref}
    pairs = [(by[(c.route_id, c.seed)], c) for c in cand if (c.route_id, c.seed) in by]
    diffs = [c.DS - r.DS for r, c in pairs]
    iv = bootstrap_mean(diffs, [r.route_id for r, _ in pairs])
    return iv.estimate, iv.low, iv.high, len(pairs)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pools", type=Path, required=True, help="folder of run directories, one per condition")
    ap.add_argument("--gate-seeds", type=int, default=8, help="seeds per resampled gate (.ci/run's count)")
    ap.add_argument("--resamples", type=int, default=200)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", type=Path, default=None, help="CSV of the rates")
    ap.add_argument("--conditions", default="", help="comma-separated pool names (default: every pool but reference)")
    ap.add_argument("--machine-null", default="", help="pool of the reference policy unchanged on the machine that "
                    "ran the conditions: each condition's cost is also given against it (the injection alone, "
                    "without the other machine's drift)")
    ap.add_argument("--rate-reference-extra", default="", help="comma-separated pools of the reference policy whose "
                    "route runs join the reference for the infraction rates only (re-seeded so they never pair): "
                    "emulates a reference of more seeds")
    args = ap.parse_args()
    ref = read_route_rows(args.pools / "reference" / "routes.csv")
    for k, extra in enumerate(e for e in args.rate_reference_extra.split(",") if e):
        ref += [dataclasses.replace(r, seed=r.seed + 1_000_000 * (k + 1), policy=ref[0].policy)  # one policy
                for r in read_route_rows(args.pools / extra / "routes.csv")]
    null = read_route_rows(args.pools / args.machine_null / "routes.csv") if args.machine_null else None
    wanted = [c for c in args.conditions.split(",") if c]
    missing = [c for c in wanted if not (args.pools / c / "routes.csv").is_file()]
    if missing:
        raise SystemExit(f"--conditions: no pool {missing} under {args.pools} (each needs a routes.csv)")
    rows = []
    pools = [args.pools / c for c in wanted] if wanted else sorted(
        p for p in args.pools.iterdir() if (p / "routes.csv").is_file() and p.name != "reference")
    for d in pools:
        cand = read_route_rows(d / "routes.csv")
        flagged, n = gate_rate(ref, cand, args.gate_seeds, args.resamples, args.seed)
        rate = binomial_proportion(flagged, n)
        d_mean, d_low, d_high, pairs = cost(ref, cand)
        rows.append({"condition": d.name, "rate_reference_runs": len(ref), "gates": n, "flagged": flagged, "rate": flagged / n,
                     "rate_low": rate.low, "rate_high": rate.high, "cost_DS": d_mean, "cost_low": d_low,
                     "cost_high": d_high, "pairs": pairs, "gate_seeds": args.gate_seeds})
        line = (f"{d.name:<16} flagged {flagged:4d}/{n} = {flagged / n:6.1%} [{rate.low:.1%}, {rate.high:.1%}]   "
                f"cost ΔDS {d_mean:+6.1f} [{d_low:+.1f}, {d_high:+.1f}] over {pairs} pairs")
        if null is not None:
            n_mean, n_low, n_high, _ = cost(null, cand)
            rows[-1].update({"cost_vs_null": n_mean, "cost_vs_null_low": n_low, "cost_vs_null_high": n_high})
            line += f"; vs {args.machine_null} {n_mean:+6.1f} [{n_low:+.1f}, {n_high:+.1f}]"
        print(line)
    if args.out is not None and rows:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        with args.out.open("w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
