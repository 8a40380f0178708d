#!/usr/bin/env python3
"""Write the bundled route suites (``networks/*.yaml``, SPEC §3) from the built networks.

    .venv/bin/python networks/src/generate_suites.py

Deterministic: seeded random walks over each built ``networks/<town>.net.xml`` give a pool
of candidate edge paths (no U-turns, no repeated edge); for every wanted route length the
best-scoring candidate that meets the suite's requirements (signalized and stop-controlled
junctions passed, left and right turns, start/end edge pair not used by another route or
by the evaluation suite of the same town) is kept, and scenario triggers are placed on it
by the rules of ``networks/check_suites.py`` (which re-checks the written files).
Background traffic is sized from the network's vehicle lane-km (see each file's header).
"""

from __future__ import annotations

import bisect
import random
import sys
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

NETWORKS_DIR = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(NETWORKS_DIR))

import check_suites as cs  # noqa: E402

ALL_TYPES = cs.SCENARIO_TYPES


@dataclass(frozen=True)
class FixedRoute:
    """A route written as given (no search, no scenario placement), after the suite's chosen routes."""

    id: str  # route id (fixed, so a route's rows stay its own when the chosen routes change)
    edges: tuple[str, ...]
    vehicles: int | None  # the route's own background vehicle count (route-level ``traffic``), None: the suite's
    note: str  # why it is there, written above it


@dataclass
class SuiteSpec:
    file: str
    town: str
    title: str
    carla_town: str  # the CARLA town the suite imitates (suite key carla_town; TransFuser's result_parser maps)
    targets: list[float]  # wanted route lengths [m]
    tolerance: float  # [m] accepted |length - target|
    density: float  # background vehicles per vehicle lane-km
    pedestrians: int
    min_tls: int = 3
    min_stop: int = 1  # stop signs the route must stop at (link state s / w)
    min_turns: int = 1  # left turns and right turns each
    min_fast_m: float = 0.0  # [m] driven on edges faster than FAST_SPEED (the Town05 ring road)
    min_scenarios: int = 3
    max_scenarios: int = 6
    types: tuple[str, ...] = ALL_TYPES
    vehicles: int | None = None  # fixed vehicle count (overrides density)
    exclude_pairs_from: tuple[str, ...] = ()  # suite files whose (start, end) pairs must not be reused
    walks_per_edge: int = 40
    examine: int = 60  # candidates per target whose scenario placement is tried
    density_note: str = ""
    fixed_routes: tuple[FixedRoute, ...] = ()  # hand-designed routes appended after the chosen ones
    routes: list[dict] = field(default_factory=list)


FAST_SPEED = 20.0  # [m/s]


def fast_metres(net, info: cs.RouteInfo) -> float:
    return sum(net.getEdge(e).getLength() for e in info.edges if net.getEdge(e).getSpeed() > FAST_SPEED)


def _spread(lo: float, hi: float, n: int) -> list[float]:
    return [round(lo + (hi - lo) * i / (n - 1)) for i in range(n)]


DENSE_NOTE = (
    "Longest6 runs CARLA's dense background traffic; {d:g} vehicles per vehicle lane-km "
    "(within the 15-25 /lane-km of a busy town; one car every {gap:.0f} m of lane)"
)

SUITES = [
    SuiteSpec(
        "town01_like.yaml",
        "town01_like",
        "evaluation suite on town01_like (CARLA Town01 analogue: Longest6 Town01 routes are 686-1130 m, mean ~900 m)",
        carla_town="Town01",
        targets=[697, 790, 868, 935, 990, 1120],
        tolerance=6,
        density=20,
        pedestrians=60,
    ),
    SuiteSpec(
        "town05_like.yaml",
        "town05_like",
        "evaluation suite on town05_like (CARLA Town05 analogue: Longest6 Town05 routes are 1018-2101 m, mean ~1445 m)",
        carla_town="Town05",
        targets=[1032, 1200, 1330, 1465, 1560, 2083],
        tolerance=6,
        density=15,
        pedestrians=100,
        min_fast_m=200,
        density_note="town05_like is the biggest town; 15 /lane-km (the low end of dense) keeps a step well under 2 ms",
    ),
    SuiteSpec(
        "ci.yaml",
        "ci_town",
        "CI suite on ci_town: short routes past a signal and a stop sign with ped_crossing and lead_brake",
        carla_town="Town01",  # single-lane two-way roads at 13.89 m/s, like town01_like; a result_parser map
        # two routes through traffic: a third (ci_02, 450 m, w_c -> c_n -> n_nw) shared ci_01's approach and
        # world, so its DS moved with ci_01's; it was retired in session 19 to make room for ci_03 in
        # .ci/run's 10 minutes, which also brought the gate's false alarms under its alpha
        targets=[400, 440],
        tolerance=60,
        density=0,
        pedestrians=20,
        vehicles=30,
        min_tls=1,
        min_stop=1,
        min_turns=0,
        min_scenarios=2,
        max_scenarios=2,
        types=("ped_crossing", "lead_brake"),
        density_note="modest traffic to keep CI fast (fixed 30 vehicles, 20 pedestrians)",
        # The gate's red-light check (issue 12): on the traffic routes a background car is queued at c's red ahead of the
        # ego on most seeds, so a red-light runner meets the red first on ~1 seed in 3. With no background
        # vehicles the ego reaches c's stop line alone during the east-west red (0-45 s) on every seed.
        fixed_routes=(FixedRoute("ci_03", ("w_c", "c_e"), vehicles=0,
                                 note="signal compliance: no background vehicles, the ego alone at c's red"),),
    ),
    SuiteSpec(
        "train_town01_like.yaml",
        "town01_like",
        "training suite on town01_like (start/end pairs disjoint from the evaluation suite)",
        carla_town="Town01",
        # town01_like's long blocks (larger kerb radii since junction radius 8 m) leave no
        # ~460 m path with 2 signals, a stop sign, both turns and 3 triggers: start at 520 m
        targets=_spread(520, 1180, 10),
        tolerance=25,
        density=20,
        pedestrians=60,
        min_tls=2,
        exclude_pairs_from=("town01_like.yaml",),
    ),
    SuiteSpec(
        "train_town02_like.yaml",
        "town02_like",
        "training suite on town02_like (small dense grid)",
        carla_town="Town02",
        targets=_spread(450, 1180, 12),
        tolerance=25,
        density=20,
        pedestrians=50,
        min_tls=2,
    ),
    SuiteSpec(
        "train_town03_like.yaml",
        "town03_like",
        "training suite on town03_like (roundabout, curved and multi-lane roads)",
        carla_town="Town03",
        targets=_spread(520, 1180, 12),
        tolerance=25,
        density=18,
        pedestrians=70,
        min_tls=2,
    ),
    SuiteSpec(
        "train_town05_like.yaml",
        "town05_like",
        "training suite on town05_like (start/end pairs disjoint from the evaluation suite)",
        carla_town="Town05",
        targets=_spread(480, 1190, 10),
        tolerance=25,
        density=15,
        pedestrians=100,
        min_tls=2,
        exclude_pairs_from=("town05_like.yaml",),
        walks_per_edge=25,
    ),
]


# ----------------------------------------------------------------------------- candidates
def _is_reverse(a, b) -> bool:
    return a.getFromNode() == b.getToNode() and a.getToNode() == b.getFromNode()


def candidate_pool(net, seed: str, max_len: float, min_len: float, walks_per_edge: int) -> list[tuple[str, ...]]:
    """Edge paths (prefixes of seeded random walks) with a rough length in [min_len, max_len]."""
    edges = sorted(
        (e for e in net.getEdges(withInternal=False) if e.getFunction() == "" and cs.vehicle_lanes(e)),
        key=lambda e: e.getID(),
    )
    pool: set[tuple[str, ...]] = set()
    for start in edges:
        for k in range(walks_per_edge):
            rng = random.Random(f"{seed}:{start.getID()}:{k}")
            path, used, length = [start], {start.getID()}, start.getLength()
            while length < max_len:
                last = path[-1]
                nxt = sorted(
                    (
                        n
                        for n in last.getOutgoing()
                        if n.getFunction() == "" and n.getID() not in used and not _is_reverse(last, n)
                    ),
                    key=lambda e: e.getID(),
                )
                if not nxt:
                    break
                n = rng.choice(nxt)
                length += cs.via_length(net, last.getConnections(n)[0]) + n.getLength()
                path.append(n)
                used.add(n.getID())
                if min_len <= length <= max_len:
                    pool.add(tuple(e.getID() for e in path))
    return sorted(pool)


# ----------------------------------------------------------------------------- scenarios
def valid_positions(net, info: cs.RouteInfo, stype: str) -> list[int]:
    lo, hi = int(cs.START_MARGIN_M), int(info.length - cs.END_MARGIN_M)
    if stype in ("red_light_runner", "junction_crossing"):
        cands = set()
        for j in info.junctions:
            for d in range(int(cs.JUNCTION_LEAD_M[0]), int(cs.JUNCTION_LEAD_M[1]) + 1):
                cands.add(int(round(j.entry)) - d)
        cands = sorted(p for p in cands if lo <= p <= hi)
    else:
        cands = list(range(lo, hi + 1, 5))
    return [p for p in cands if not cs.scenario_problem(net, info, stype, float(p))]


def place_scenarios(
    net, info: cs.RouteInfo, types: tuple[str, ...], n_max: int, usage: Counter
) -> list[tuple[str, int]]:
    """Most (then least-used-type-first) triggers that fit the rules, spread along the route."""
    cands = {t: valid_positions(net, info, t) for t in types}
    cands = {t: v for t, v in cands.items() if v}
    order = sorted(cands, key=lambda t: (usage[t], types.index(t)))
    weight = {t: len(order) - i for i, t in enumerate(order)}
    best: list = [(-1, 0), []]

    def dfs(last: float, used: frozenset, seq: list) -> None:
        score = (len(seq), sum(weight[t] for t, _ in seq))
        if score > best[0]:
            best[0], best[1] = score, list(seq)
        if len(seq) == n_max:
            return
        for t in order:
            if t in used:
                continue
            v = cands[t]
            i = bisect.bisect_left(v, last + cs.TRIGGER_SPACING_M)
            if i < len(v):
                dfs(v[i], used | {t}, seq + [(t, v[i])])

    dfs(-1e9, frozenset(), [])
    seq = best[1]
    if not seq:
        return []
    # spread: latest feasible positions backwards, then closest to even spacing forwards
    n = len(seq)
    latest = [0] * n
    for i in range(n - 1, -1, -1):
        cap = latest[i + 1] - cs.TRIGGER_SPACING_M if i + 1 < n else 1e9
        latest[i] = max(p for p in cands[seq[i][0]] if p <= cap)
    out, prev = [], -1e9
    span0, span1 = cs.START_MARGIN_M, info.length - cs.END_MARGIN_M
    for i, (t, _) in enumerate(seq):
        ideal = span0 + (span1 - span0) * (i + 0.5) / n
        ok = [p for p in cands[t] if p >= prev + cs.TRIGGER_SPACING_M and p <= latest[i]]
        p = min(ok, key=lambda p: (abs(p - ideal), p))
        out.append((t, p))
        prev = p
    return out


# ----------------------------------------------------------------------------- selection
def route_score(info: cs.RouteInfo) -> tuple:
    tls_nodes = {j.node for j in info.junctions if j.type in cs.SIGNALIZED}
    stop_nodes = {j.node for j in info.junctions if j.type in cs.STOP_CONTROLLED}
    left, right = info.turns()
    return (min(len(tls_nodes), 6) + min(len(stop_nodes), 2) + min(left, 3) + min(right, 3),)


def _choose(net, spec: SuiteSpec, infos: list, target: float, tol: float, rng: tuple[float, float],
            used_pairs: set, used_starts: set, usage: Counter):
    """(info, scenarios) of the best candidate within ``tol`` of ``target``, or None."""
    lo, hi = rng
    near = [
        i
        for i in infos
        if abs(i.length - target) <= tol and lo <= i.length <= hi and (i.edges[0], i.edges[-1]) not in used_pairs
    ]
    fresh = [i for i in near if i.edges[0] not in used_starts] or near
    fresh.sort(key=lambda i: (tuple(-x for x in route_score(i)), abs(i.length - target), i.edges))
    chosen, chosen_key = None, None
    for info in fresh[: spec.examine]:
        n_max = min(spec.max_scenarios, max(spec.min_scenarios, int(info.length // 230)))
        scen = place_scenarios(net, info, spec.types, n_max, usage)
        if len(scen) < spec.min_scenarios:
            continue
        # most triggers, then the least-used scenario types, then the richer route
        key = (len(scen), -sum(usage[t] for t, _ in scen), len({t for t, _ in scen}), route_score(info))
        if chosen_key is None or key > chosen_key:
            chosen, chosen_key = (info, scen), key
    return chosen


def build_suite(spec: SuiteSpec, done: dict[str, SuiteSpec]) -> None:
    net_path = NETWORKS_DIR / f"{spec.town}.net.xml"
    net = cs.load_net(str(net_path))
    has_stop = any(n.getType() in cs.STOP_CONTROLLED for n in net.getNodes())
    lo, hi = cs.length_range(spec.file)
    # pool covers the widest tolerance tried below (a superset: the walks do not depend on it)
    lo_t = max(min(spec.targets) - 4 * spec.tolerance, lo)
    hi_t = min(max(spec.targets) + 4 * spec.tolerance, hi)
    pool = candidate_pool(net, spec.file, hi_t, lo_t, spec.walks_per_edge)
    infos = []
    for edges in pool:
        info = cs.analyse_route(net, list(edges))
        if info.errors:
            continue
        c = info.counts()
        left, right = info.turns()
        n_tls = sum(v for k, v in c.items() if k in cs.SIGNALIZED)
        n_stop = info.stops()  # stop signs the route itself must stop at
        if n_tls < spec.min_tls or (has_stop and n_stop < spec.min_stop) or min(left, right) < spec.min_turns:
            continue
        if fast_metres(net, info) < spec.min_fast_m:
            continue
        infos.append(info)
    used_pairs = {(r["edges"][0], r["edges"][-1]) for f in spec.exclude_pairs_from for r in done[f].routes}
    used_starts: set[str] = set()
    usage: Counter = Counter()
    for k, target in enumerate(spec.targets):
        chosen = None
        # the suite's tolerance first; where no candidate fits, widen it (x2, x4), never
        # beyond the suite's length range
        for tol in (spec.tolerance, 2 * spec.tolerance, 4 * spec.tolerance):
            chosen = _choose(net, spec, infos, target, tol, (lo, hi), used_pairs, used_starts, usage)
            if chosen is not None:
                break
        if chosen is None:
            raise SystemExit(
                f"{spec.file}: no candidate route for target {target} m within +-{4 * spec.tolerance:g} m "
                f"(pool {len(infos)} routes meeting the junction/turn requirements)"
            )
        info, scen = chosen
        usage.update(t for t, _ in scen)
        used_pairs.add((info.edges[0], info.edges[-1]))
        used_starts.add(info.edges[0])
        spec.routes.append(
            {"id": f"{spec.file.removesuffix('.yaml')}_{k:02d}", "info": info, "scenarios": scen, "edges": info.edges}
        )
    for fixed in spec.fixed_routes:
        info = cs.analyse_route(net, list(fixed.edges))
        if info.errors or not (lo <= info.length <= hi):
            raise SystemExit(f"{spec.file}: fixed route {fixed.edges}: {info.errors or f'length {info.length:.1f} m'}")
        spec.routes.append({"id": fixed.id, "info": info, "scenarios": [], "edges": info.edges, "fixed": fixed})


# ----------------------------------------------------------------------------- YAML
def _scenario_note(net, info: cs.RouteInfo, stype: str, at: int) -> str:
    since, to_next, nxt = cs.junction_gaps(info, float(at))
    edge, _ = cs._locate(info, net, float(at))
    if stype in ("red_light_runner", "junction_crossing"):
        return f"{to_next:.0f} m before {nxt.type} junction {nxt.node}"
    after = "the start" if since >= at - 1e-6 else "a junction"
    before = "a junction" if nxt is not None else "the end"
    where = f"on {edge.getID()}, {since:.0f} m after {after} / {to_next:.0f} m before {before}"
    if stype == "cut_in":
        where += f", {len(cs.vehicle_lanes(edge))} lanes"
    return where


def _wrap_list(items: list[str], indent: int, width: int = 100) -> str:
    lines, cur = [], ""
    for i, it in enumerate(items):
        tok = it + ("," if i + 1 < len(items) else "")
        if cur and len(cur) + 1 + len(tok) + indent > width:
            lines.append(cur)
            cur = tok
        else:
            cur = f"{cur} {tok}" if cur else tok
    lines.append(cur)
    pad = " " * indent
    return "[" + ("\n" + pad).join(lines) + "]"


def write_suite(spec: SuiteSpec) -> Path:
    net = cs.load_net(str(NETWORKS_DIR / f"{spec.town}.net.xml"))
    lane_km = cs.vehicle_lane_km(net)
    if spec.vehicles is not None:
        vehicles = spec.vehicles
        dens = f"{vehicles} vehicles on {lane_km:.2f} lane-km = {vehicles / lane_km:.1f} /lane-km"
    else:
        vehicles = int(round(spec.density * lane_km / 5.0)) * 5
        dens = (
            f"{spec.density:g} vehicles per lane-km x {lane_km:.2f} vehicle lane-km "
            f"(normal edges, sidewalks excluded) = {spec.density * lane_km:.0f} -> {vehicles}"
        )
    note = spec.density_note or DENSE_NOTE.format(d=spec.density, gap=1000.0 / max(spec.density, 1e-9))
    lengths = [r["info"].length for r in spec.routes]
    out = [
        f"# {spec.file}: {spec.title}.",
        "# Generated by networks/src/generate_suites.py from the built network; checked by",
        "# networks/check_suites.py. Route lengths = edges + junction-internal lanes [m]:",
        f"#   {len(lengths)} routes, min {min(lengths):.0f} / mean {sum(lengths) / len(lengths):.0f} / max {max(lengths):.0f} m.",
        f"# Traffic: {dens}.",
        f"#   {note}.",
        f"#   Pedestrians: {spec.pedestrians} (walking the sidewalks and crossings).",
        f"name: {spec.file.removesuffix('.yaml')}",
        f"network: {spec.town}.net.xml",
        f"carla_town: {spec.carla_town}",
        "step_length: 0.05",
        "plan_every: 2",
        f"traffic: {{vehicles: {vehicles}, pedestrians: {spec.pedestrians}}}",
        "routes:",
    ]
    for r in spec.routes:
        info: cs.RouteInfo = r["info"]
        counts = ", ".join(f"{v} {k}" for k, v in sorted(info.counts().items()))
        left, right = info.turns()
        fixed: FixedRoute | None = r.get("fixed")
        if fixed is not None:
            out.append(f"  # {fixed.note}")
        out.append(
            f"  # {info.length:.1f} m, {len(info.edges)} edges; junctions: {counts}; "
            f"stops at {info.stops()}; turns: {left} left, {right} right"
        )
        out.append(f"  - id: {r['id']}")
        out.append(f"    edges: {_wrap_list(list(info.edges), 12)}")
        if fixed is not None and fixed.vehicles is not None:
            out.append(f"    traffic: {{vehicles: {fixed.vehicles}}}")
        if not r["scenarios"]:
            continue
        out.append("    scenarios:")
        for t, at in r["scenarios"]:
            entry = f"      - {{type: {t}, at: {at}}}"
            out.append(f"{entry:<52}# {_scenario_note(net, info, t, at)}")
    path = NETWORKS_DIR / spec.file
    path.write_text("\n".join(out) + "\n", encoding="utf-8")
    return path


def main() -> int:
    done: dict[str, SuiteSpec] = {}
    for spec in SUITES:
        build_suite(spec, done)
        done[spec.file] = spec
        p = write_suite(spec)
        print(f"wrote {p.relative_to(NETWORKS_DIR.parent)}: {len(spec.routes)} routes")
    return cs.main([str(NETWORKS_DIR / s.file) for s in SUITES])


if __name__ == "__main__":
    sys.exit(main())
