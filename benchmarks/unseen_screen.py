"""Screen planner weights in closed loop on networks no one tuned on, paired against a baseline.

    python benchmarks/unseen_screen.py --candidates "LTF=ltf:instant:W1.pt,All=futurex:thinking:W2.pt" \
        [--nets 3] [--routes-per-net 2] [--seeds 0,1] [--net-seed-base 300] [--workers 2] \
        [--out results/unseen_screen] [--report-only]

Why: checkpoints chosen on offline validation loss can drive badly (futurex2_k2_on_ltf2_dagger2: val L1 of
w_ref below w's, yet FutureX-All left the route's lanes after every right turn on town01_like), and choosing
them on the evaluation suites would tune on the numbers we report. So a candidate is screened on fresh random
networks: net k is ``netgenerate --seed NET_SEED_BASE + k`` with benchmarks/autopilot_unseen.py's options and
suite writer (1-2 lanes a direction, signals and stop signs, background traffic and pedestrians, a scripted
pedestrian crossing and a braking leader on every route). The default base 300 is not the autopilot check's 100.

Each candidate ``NAME=POLICY:MODE:WEIGHTS`` runs every net's suite with ``futurex-sumo run --resume`` into
OUT/NAME/<net>/; then every candidate is paired with the first by (route, seed) over all nets (routes fixed,
seeds resampled, as ``futurex-sumo compare``), and OUT/screen.md gets the table: DS, RC, IS, vehicle
collisions and metres outside the route lanes per km (pooled over ``rows.km_driven``, as ``compare`` and
summary.csv count km), and ΔDS with its 95 % interval. ``--report-only`` rebuilds the table from the rows on disk.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

from autopilot_unseen import netgenerate, random_routes, write_suite

from harness.report.paired import Pair, compare_paired
from harness.report.rows import RouteRow, km_driven, read_route_rows


@dataclass(frozen=True)
class Candidate:
    name: str
    policy: str
    mode: str
    weights: str


def parse_candidates(text: str) -> list[Candidate]:
    out = []
    for item in text.split(","):
        name, sep, spec = item.partition("=")
        parts = spec.split(":", 2)
        if not sep or len(parts) != 3 or not name:
            raise SystemExit(f"--candidates: {item!r} is not NAME=POLICY:MODE:WEIGHTS")
        if not Path(parts[2]).is_file():
            raise SystemExit(f"--candidates: {name}'s weights {parts[2]!r} do not exist")
        out.append(Candidate(name, parts[0], parts[1], parts[2]))
    if len({c.name for c in out}) != len(out):
        raise SystemExit("--candidates: names must differ")
    return out


def build_suites(work: Path, nets: int, routes_per_net: int, length_m: float, base: int) -> list[Path]:
    work.mkdir(parents=True, exist_ok=True)
    suites = []
    for k in range(nets):
        suite = work / f"screen_{base + k}.yaml"
        if not suite.is_file():
            net = netgenerate(work / f"screen_{base + k}.net.xml", base + k)
            write_suite(suite, net, random_routes(net, routes_per_net, length_m, base + k), length_m)
        suites.append(suite)
    return suites


def run_candidate(c: Candidate, suite: Path, seeds: str, workers: int, out: Path, report_only: bool = False
                  ) -> list[RouteRow]:
    if report_only:
        return read_route_rows(out / "routes.csv")
    cmd = [sys.executable, "-m", "harness", "run", "--routes", str(suite), "--policy", c.policy, "--mode", c.mode,
           "--policy-arg", f"weights={c.weights}", "--seeds", seeds, "--workers", str(workers), "--out", str(out),
           "--resume", "--quiet"]
    print(f"== {c.name} on {suite.stem} -> {out}", flush=True)
    subprocess.run(cmd, check=True)
    return read_route_rows(out / "routes.csv")


def per_km(rows: list[RouteRow], attr: str) -> float:
    km = max(sum(km_driven(r) for r in rows), 1e-3)
    return sum(float(getattr(r, attr)) for r in rows) / km


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--candidates", required=True, help="NAME=POLICY:MODE:WEIGHTS,... (the first is the baseline)")
    p.add_argument("--nets", type=int, default=3)
    p.add_argument("--routes-per-net", type=int, default=2)
    p.add_argument("--seeds", default="0,1")
    p.add_argument("--length", type=float, default=600.0, help="[m] route length (at least)")
    p.add_argument("--net-seed-base", type=int, default=300, help="netgenerate --seed of net 0")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--out", type=Path, default=Path("results/unseen_screen"))
    p.add_argument("--work", type=Path, default=None, help="generated networks and suites (default OUT/networks)")
    p.add_argument("--report-only", action="store_true", help="rebuild screen.md from the runs on disk")
    args = p.parse_args()
    cands = parse_candidates(args.candidates)
    suites = build_suites(args.work or args.out / "networks", args.nets, args.routes_per_net, args.length,
                          args.net_seed_base)
    rows = {c.name: [r for s in suites for r in run_candidate(c, s, args.seeds, args.workers,
                                                              args.out / c.name / s.stem, args.report_only)]
            for c in cands}
    base = cands[0].name
    keyed = {n: {(r.route_id, r.seed): r for r in rs} for n, rs in rows.items()}
    lines = [f"Closed-loop screen on {len(suites)} unseen networks (netgenerate seeds {args.net_seed_base}.."
             f"{args.net_seed_base + len(suites) - 1}), seeds {args.seeds}; ΔDS paired with {base} by (route, seed), "
             "95 % interval (routes fixed).", "",
             "| candidate | runs | DS | RC | IS | Veh /km | OR m/km | ΔDS vs " + base + " |", "|---|---|---|---|---|---|---|---|"]
    for c in cands:
        rs = rows[c.name]
        n = max(len(rs), 1)
        delta = "–"
        if c.name != base:
            common = sorted(set(keyed[base]) & set(keyed[c.name]))
            pairs = [Pair(r, s, keyed[base][(r, s)], keyed[c.name][(r, s)]) for r, s in common]
            m = compare_paired(pairs, name_a=base, name_b=c.name).metric("DS")
            delta = f"{m.delta.estimate:+.1f} [{m.delta.low:+.1f}, {m.delta.high:+.1f}], p = {m.p_value:.2g}"
        lines.append(f"| {c.name} | {len(rs)} | {sum(r.DS for r in rs) / n:.1f} | {sum(r.RC for r in rs) / n:.1f} | "
                     f"{sum(r.IS for r in rs) / n:.2f} | {per_km(rs, 'collisions_vehicle'):.2f} | "
                     f"{per_km(rs, 'outside_route_lanes_m'):.1f} | {delta} |")
    text = "\n".join(lines) + "\n"
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "screen.md").write_text(text)
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
