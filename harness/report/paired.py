"""Paired comparison of two runs, B - A, on the same (route, seed) pairs (``futurex-sumo compare A B``).

One cohesive thing, hence its length: pairing and its errors, the rule, and the three outputs (text, CSVs, figure).

The rule is fixed here, before any data (docs/statistics.md):

- **DS is the primary metric.** The verdict reads only the 95 % paired bootstrap interval of
  mean ΔDS = mean(DS_B - DS_A) over the pairs (``routes-fixed`` by default): ``better`` when it
  lies above 0, ``worse`` when below, else ``no detectable difference``.
- RC and IS get the same interval and a two-sided paired sign-flip p-value; they are
  descriptive and never change the verdict.
- Every per-km rate (Ped ... Block, OR) is secondary: Δ of the pooled rate (sum of counts /
  sum of km driven on the pairs) with a paired bootstrap interval and a paired permutation
  p-value (A and B swap within a pair), Holm-corrected over the nine rates.
- Also reported: the smallest ΔDS the design detects at 80 % power (two-sided 5 %), and the
  pairing correlation of DS (how much the pairing helps).

Under ``routes-sampled`` the p-values flip whole routes (per-route mean differences / per-route
sums) instead of single pairs. ``compare_unpaired`` is the explicit fallback for runs on the same
suite and routes whose seeds or rows do not match: independent bootstraps, and labels permuted
within each route for the p-values.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from harness.metrics.bootstrap import bootstrap_mean, paired_ratio_difference, unpaired_ratio_difference
from harness.metrics.design import Design, Interval, Verdict
from harness.metrics.power import correlation, detectable_from_se, min_detectable_difference, standard_error
from harness.metrics.significance import (
    holm,
    paired_ratio_pvalue,
    sign_flip_pvalue,
    stratified_permutation_pvalue,
    verdict,
)
from harness.report.csv_files import PathLike, encode_csv_line, write_atomic
from harness.report.intervals import DESIGN_WORDS, check_design
from harness.report.rows import RouteRow, km_driven
from harness.report.summary import PER_KM_COLUMNS

LEVEL = 0.95  # two-sided level of every interval and of the verdict
POWER = 0.80  # power of the reported minimum detectable ΔDS
N_BOOT = 4000  # bootstrap replicates
N_PERM = 10000  # Monte Carlo permutations (exact enumeration up to 16 pairs)
SEED = 0  # PCG64 seed of every bootstrap and permutation: the same inputs give the same numbers
PRIMARY = "DS"
SCORES = ("DS", "RC", "IS")

PAIRS_CSV = "pairs.csv"
COMPARISON_CSV = "comparison.csv"
ROUTE_MEANS_CSV = "route_means.csv"
FIGURE_PNG = "paired_differences.png"


class PairingError(ValueError):
    """Two runs cannot be paired (or compared at all); the message names what differs."""


@dataclass(frozen=True)
class Pair:
    """The two runs of one (route, seed)."""

    route_id: str
    seed: int
    a: RouteRow
    b: RouteRow


@dataclass(frozen=True)
class MetricDelta:
    """B - A for one metric: values of A and B, the interval of the difference and its p-value."""

    name: str  # DS, RC, IS, or a per-km column (Ped ... Block, OR)
    role: str  # "primary" (DS, the verdict) | "descriptive" (RC, IS) | "secondary" (per-km rates, Holm)
    a: float  # A's mean (scores) or pooled rate (per km; OR in % of km)
    b: float
    delta: Interval  # of B - A
    p_value: float  # two-sided permutation p-value
    p_holm: float = math.nan  # Holm-adjusted over the secondary family; NaN for DS, RC, IS


@dataclass(frozen=True)
class Comparison:
    """Everything ``compare A B`` prints and writes."""

    name_a: str
    name_b: str
    suite: str
    scoring: str
    design: Design
    paired: bool
    metrics: tuple[MetricDelta, ...]
    verdict: Verdict
    mde: float  # [DS points] smallest true ΔDS detected with POWER by a two-sided test at 1 - LEVEL
    correlation: float  # Pearson correlation of DS_A and DS_B over the pairs (NaN unpaired)
    n_a: int  # route runs of A used
    n_b: int
    n_routes: int
    pairs: tuple[Pair, ...] = ()  # empty unpaired

    def metric(self, name: str) -> MetricDelta:
        return next(m for m in self.metrics if m.name == name)


# ---------------------------------------------------------------- pairing


def _one_group(rows: Sequence[RouteRow], name: str) -> tuple[str, str]:
    """(suite, scoring) of a run; PairingError unless it holds one suite x policy x mode x scoring."""
    if not rows:
        raise PairingError(f"{name} has no route runs")
    groups = sorted({(r.suite, r.policy, r.mode, r.scoring) for r in rows})
    if len(groups) > 1:
        listed = "; ".join("/".join(g) for g in groups)
        raise PairingError(f"{name} holds {len(groups)} suite/policy/mode/scoring groups ({listed}): "
                           f"compare one run against one")
    return groups[0][0], groups[0][3]


def _keyed(rows: Sequence[RouteRow], name: str) -> dict[tuple[str, int], RouteRow]:
    out: dict[tuple[str, int], RouteRow] = {}
    for r in rows:
        key = (r.route_id, r.seed)
        if key in out:
            raise PairingError(f"{name} has two route runs of route {r.route_id} seed {r.seed}")
        out[key] = r
    return out


def listing(items: Sequence[object], limit: int = 8) -> str:
    shown = ", ".join(str(i) for i in items[:limit])
    return shown + (f" and {len(items) - limit} more" if len(items) > limit else "")


def check_same_benchmark(a: Sequence[RouteRow], b: Sequence[RouteRow], names: tuple[str, str] = ("A", "B")
                         ) -> tuple[str, str]:
    """(suite, scoring) shared by both runs; PairingError naming the suite or scoring that differs."""
    (suite_a, scoring_a), (suite_b, scoring_b) = _one_group(a, names[0]), _one_group(b, names[1])
    if suite_a != suite_b:
        raise PairingError(f"suite differs: {names[0]} ran {suite_a!r}, {names[1]} ran {suite_b!r}")
    if scoring_a != scoring_b:
        raise PairingError(f"scoring differs: {names[0]} scored {scoring_a!r}, {names[1]} {scoring_b!r}")
    return suite_a, scoring_a


def _check_route_lengths(pairs: Sequence[Pair], names: tuple[str, str]) -> None:
    for p in pairs:
        la, lb = p.a.route_length_m, p.b.route_length_m
        if abs(la - lb) > 1e-6 * max(1.0, abs(la)):
            raise PairingError(f"route {p.route_id} is {la:.1f} m long in {names[0]} and {lb:.1f} m in {names[1]}: "
                               f"another version of the suite")


def key_difference(keys_a: set[tuple[str, int]], keys_b: set[tuple[str, int]], names: tuple[str, str]) -> str:
    """What differs between two sets of (route, seed): seeds, routes, or single route runs ("" if none)."""
    seeds_a, seeds_b = {s for _, s in keys_a}, {s for _, s in keys_b}
    routes_a, routes_b = {r for r, _ in keys_a}, {r for r, _ in keys_b}
    parts: list[str] = []
    if seeds_a != seeds_b:
        parts.append(f"seeds differ: {names[0]} has {listing(sorted(seeds_a))}, {names[1]} has {listing(sorted(seeds_b))}")
    if routes_a != routes_b:
        only_a, only_b = sorted(routes_a - routes_b), sorted(routes_b - routes_a)
        parts.append("routes differ: " + "; ".join(
            f"only in {n}: {listing(only)}" for n, only in ((names[0], only_a), (names[1], only_b)) if only))
    if not parts:
        for n, missing in ((names[1], sorted(keys_a - keys_b)), (names[0], sorted(keys_b - keys_a))):
            if missing:
                parts.append(f"route runs missing from {n}: " + listing([f"{r} seed {s}" for r, s in missing]))
    return "; ".join(parts)


def pair_runs(a: Sequence[RouteRow], b: Sequence[RouteRow], names: tuple[str, str] = ("A", "B")) -> list[Pair]:
    """Pairs by (route, seed), in (route, seed) order; PairingError naming what differs.

    Both runs must hold one suite x policy x mode x scoring each, the same suite and scoring,
    exactly the same (route, seed) set, and the same route lengths.
    """
    check_same_benchmark(a, b, names)
    ka, kb = _keyed(a, names[0]), _keyed(b, names[1])
    diff = key_difference(set(ka), set(kb), names)
    if diff:
        raise PairingError(f"cannot pair {names[0]} and {names[1]} by (route, seed): {diff} "
                           f"(run the missing ones, or use --unpaired)")
    pairs = [Pair(r, s, ka[(r, s)], kb[(r, s)]) for r, s in sorted(ka)]
    _check_route_lengths(pairs, names)
    return pairs


# ---------------------------------------------------------------- paired statistics


def _finite(values: Sequence[float], what: str) -> list[float]:
    bad = [v for v in values if not math.isfinite(v)]
    if bad:
        raise PairingError(f"{what} is not finite in {len(bad)} route runs")
    return list(values)


def _route_sums(pairs: Sequence[Pair], columns: Sequence[Sequence[float]]) -> tuple[list[str], np.ndarray]:
    """Per-route sums of each column [k, n] over the pairs -> (routes [G], sums [k, G])."""
    routes = sorted({p.route_id for p in pairs})
    index = {r: i for i, r in enumerate(routes)}
    sums = np.zeros((len(columns), len(routes)))
    for j, p in enumerate(pairs):
        for i, col in enumerate(columns):
            sums[i, index[p.route_id]] += col[j]
    return routes, sums


def _score_delta(pairs: Sequence[Pair], name: str, design: Design) -> MetricDelta:
    a = _finite([float(getattr(p.a, name)) for p in pairs], f"{name} of A")
    b = _finite([float(getattr(p.b, name)) for p in pairs], f"{name} of B")
    diffs = np.array(b) - np.array(a)  # [n]
    groups = [p.route_id for p in pairs]
    iv = bootstrap_mean(diffs, groups, design=design, level=LEVEL, n_boot=N_BOOT, seed=SEED)
    if design == "routes-fixed":
        p_value = sign_flip_pvalue(diffs, n_perm=N_PERM, seed=SEED)
    else:  # routes as the unit: one mean difference per route
        _, sums = _route_sums(pairs, [diffs.tolist(), [1.0] * len(pairs)])
        p_value = sign_flip_pvalue(sums[0] / sums[1], n_perm=N_PERM, seed=SEED)
    role = "primary" if name == PRIMARY else "descriptive"
    return MetricDelta(name, role, float(np.mean(a)), float(np.mean(b)), iv, p_value)


def rate_columns(rows: Sequence[RouteRow], key: str) -> list[float]:
    """Per-row numerator of a per-km column: the count, or for OR 100 x km outside the route lanes."""
    if key == "outside_route_lanes":
        return [100.0 * r.outside_route_lanes_m / 1000.0 for r in rows]
    return [float(getattr(r, key)) for r in rows]


def _ratio(numer: Sequence[float], denom: Sequence[float]) -> float:
    d = math.fsum(denom)
    return math.fsum(numer) / d if d > 0 else math.nan


def _rate_delta(pairs: Sequence[Pair], name: str, key: str, design: Design) -> MetricDelta:
    na, nb = rate_columns([p.a for p in pairs], key), rate_columns([p.b for p in pairs], key)
    da, db = [km_driven(p.a) for p in pairs], [km_driven(p.b) for p in pairs]
    iv = paired_ratio_difference(na, da, nb, db, [p.route_id for p in pairs], design=design, level=LEVEL,
                                 n_boot=N_BOOT, seed=SEED)
    if design == "routes-fixed":
        p_value = paired_ratio_pvalue(na, da, nb, db, n_perm=N_PERM, seed=SEED)
    else:
        _, s = _route_sums(pairs, [na, da, nb, db])
        p_value = paired_ratio_pvalue(s[0], s[1], s[2], s[3], n_perm=N_PERM, seed=SEED)
    return MetricDelta(name, "secondary", _ratio(na, da), _ratio(nb, db), iv, p_value)


def _with_holm(metrics: list[MetricDelta]) -> tuple[MetricDelta, ...]:
    """Holm over the secondary metrics with a defined p-value; the others keep p_holm NaN."""
    family = [i for i, m in enumerate(metrics) if m.role == "secondary" and math.isfinite(m.p_value)]
    adjusted = holm([metrics[i].p_value for i in family]) if family else []
    out = list(metrics)
    for i, p in zip(family, adjusted):
        m = out[i]
        out[i] = MetricDelta(m.name, m.role, m.a, m.b, m.delta, m.p_value, p)
    return tuple(out)


def compare_paired(pairs: Sequence[Pair], *, name_a: str = "A", name_b: str = "B",
                   design: Design = "routes-fixed") -> Comparison:
    """The paired comparison B - A over ``pairs`` (see the module docstring for the rule)."""
    design = check_design(design)
    if not pairs:
        raise PairingError("no pairs to compare")
    metrics = [_score_delta(pairs, name, design) for name in SCORES]
    metrics += [_rate_delta(pairs, name, key, design) for name, key in PER_KM_COLUMNS]
    ds = metrics[0]
    diffs = [p.b.DS - p.a.DS for p in pairs]
    groups = [p.route_id for p in pairs]
    return Comparison(
        name_a=name_a, name_b=name_b, suite=pairs[0].a.suite, scoring=pairs[0].a.scoring, design=design, paired=True,
        metrics=_with_holm(metrics), verdict=verdict(ds.delta),
        mde=min_detectable_difference(diffs, groups, design=design, alpha=1.0 - LEVEL, power=POWER),
        correlation=correlation([p.a.DS for p in pairs], [p.b.DS for p in pairs]),
        n_a=len(pairs), n_b=len(pairs), n_routes=len(set(groups)), pairs=tuple(pairs),
    )


# ---------------------------------------------------------------- unpaired fallback


def _unpaired_delta(a: Sequence[RouteRow], b: Sequence[RouteRow], name: str, key: str | None,
                    design: Design) -> MetricDelta:
    """B - A of a score (key None: plain mean) or a per-km column (key: its count column), unpaired."""
    if key is None:
        na = _finite([float(getattr(r, name)) for r in a], f"{name} of A")
        nb = _finite([float(getattr(r, name)) for r in b], f"{name} of B")
        da, db = [1.0] * len(a), [1.0] * len(b)
    else:
        na, nb = rate_columns(a, key), rate_columns(b, key)
        da, db = [km_driven(r) for r in a], [km_driven(r) for r in b]
    ga, gb = [r.route_id for r in a], [r.route_id for r in b]
    iv = unpaired_ratio_difference(na, da, ga, nb, db, gb, design=design, level=LEVEL, n_boot=N_BOOT, seed=SEED)
    if design == "routes-fixed":
        p_value = stratified_permutation_pvalue(na + nb, da + db, [False] * len(a) + [True] * len(b), ga + gb,
                                                n_perm=N_PERM, seed=SEED)
    else:  # routes as the unit: the per-route ratios of A and B, paired by route
        routes = sorted(set(ga))
        ra = [_ratio([n for n, g in zip(na, ga) if g == r], [d for d, g in zip(da, ga) if g == r]) for r in routes]
        rb = [_ratio([n for n, g in zip(nb, gb) if g == r], [d for d, g in zip(db, gb) if g == r]) for r in routes]
        both = [(x, y) for x, y in zip(ra, rb) if math.isfinite(x) and math.isfinite(y)]
        p_value = sign_flip_pvalue([y - x for x, y in both], n_perm=N_PERM, seed=SEED) if both else math.nan
    role = "primary" if name == PRIMARY else ("descriptive" if key is None else "secondary")
    return MetricDelta(name, role, _ratio(na, da), _ratio(nb, db), iv, p_value)


def compare_unpaired(a: Sequence[RouteRow], b: Sequence[RouteRow], *, name_a: str = "A", name_b: str = "B",
                     design: Design = "routes-fixed") -> Comparison:
    """B - A without pairing: same suite, scoring and routes; seeds and row counts may differ."""
    design = check_design(design)
    suite, scoring = check_same_benchmark(a, b, (name_a, name_b))
    _keyed(a, name_a)
    _keyed(b, name_b)
    routes_a, routes_b = {r.route_id for r in a}, {r.route_id for r in b}
    if routes_a != routes_b:
        diff = key_difference({(r, 0) for r in routes_a}, {(r, 0) for r in routes_b}, (name_a, name_b))
        raise PairingError(f"{diff}: even unpaired, both runs must cover the same routes")
    a = sorted(a, key=lambda r: (r.route_id, r.seed))
    b = sorted(b, key=lambda r: (r.route_id, r.seed))
    metrics = [_unpaired_delta(a, b, name, None, design) for name in SCORES]
    metrics += [_unpaired_delta(a, b, name, key, design) for name, key in PER_KM_COLUMNS]
    se = [standard_error([r.DS for r in side], [r.route_id for r in side], design=design) for side in (a, b)]
    return Comparison(
        name_a=name_a, name_b=name_b, suite=suite, scoring=scoring, design=design, paired=False,
        metrics=_with_holm(metrics), verdict=verdict(metrics[0].delta),
        mde=detectable_from_se(math.hypot(se[0], se[1]), alpha=1.0 - LEVEL, power=POWER),
        correlation=math.nan, n_a=len(a), n_b=len(b), n_routes=len(routes_a),
    )


# ---------------------------------------------------------------- text and files


def _num(x: float, digits: int = 2, sign: bool = False) -> str:
    if not math.isfinite(x):
        return "n/a"
    return f"{x:+.{digits}f}" if sign else f"{x:.{digits}f}"


def _p(x: float) -> str:
    if not math.isfinite(x):
        return "n/a"
    return f"{x:.4f}" if x >= 1e-4 else f"{x:.1e}"


def _bounds(iv: Interval, digits: int) -> str:
    if math.isnan(iv.low):
        return "no interval"
    return f"[{iv.low:+.{digits}f}, {iv.high:+.{digits}f}]"


def format_comparison(c: Comparison) -> str:
    """The text ``compare A B`` prints: the tables, the design, the power, the verdict line."""
    pct = f"{LEVEL:.0%}"
    if c.paired:
        seeds = sorted({p.seed for p in c.pairs})
        what = (f"paired by (route, seed): {len(c.pairs)} pairs, {c.n_routes} routes x seeds "
                f"{listing(seeds)}")
    else:
        what = f"UNPAIRED: {c.n_a} route runs of A, {c.n_b} of B, {c.n_routes} routes"
    lines = [f"A = {c.name_a}", f"B = {c.name_b}", f"suite {c.suite}, scoring {c.scoring}; {what}",
             f"intervals: {c.design} ({DESIGN_WORDS[c.design]}), {pct}, {N_BOOT} replicates, seed {SEED}", ""]
    head = f"{'metric':<8} {'A':>9} {'B':>9} {'B - A':>9}  {pct + ' interval':<22} {'p':>8}"
    lines += [head + "   (p: paired sign-flip permutation, two-sided)" if c.paired else head + "   (p: permutation)"]
    for m in c.metrics:
        if m.role == "secondary":
            continue
        d = 2 if m.name == "IS" else 1
        lines.append(f"{m.name:<8} {_num(m.a, d):>9} {_num(m.b, d):>9} {_num(m.delta.estimate, d, True):>9}  "
                     f"{_bounds(m.delta, d):<22} {_p(m.p_value):>8}" + ("   primary" if m.role == "primary" else ""))
    lines += ["", f"per km (secondary; OR in % of km; Holm over {sum(m.role == 'secondary' for m in c.metrics)} rates)",
              f"{'rate':<8} {'A':>9} {'B':>9} {'B - A':>9}  {pct + ' interval':<22} {'p':>8} {'p Holm':>8}"]
    for m in c.metrics:
        if m.role == "secondary":
            lines.append(f"{m.name:<8} {_num(m.a):>9} {_num(m.b):>9} {_num(m.delta.estimate, 2, True):>9}  "
                         f"{_bounds(m.delta, 2):<22} {_p(m.p_value):>8} {_p(m.p_holm):>8}")
    ds = c.metric(PRIMARY)
    lines.append("")
    if c.paired:
        lines.append(f"pairing correlation of DS: {_num(c.correlation)}")
    lines.append(f"smallest ΔDS this design detects at {POWER:.0%} power (two-sided {1 - LEVEL:.0%}): {_num(c.mde, 1)}")
    if ds.delta.note:
        lines.append(f"note: {ds.delta.note}")
    lines.append(verdict_line(c))
    return "\n".join(lines)


VERDICT_WORDS = {"better": "B is better than A", "worse": "B is worse than A",
                 "no detectable difference": "no detectable difference between B and A"}


def verdict_line(c: Comparison) -> str:
    """``verdict: worse (B is worse than A: ΔDS -30.0 [-41.2, -18.8], 95%, routes-fixed)``."""
    ds = c.metric(PRIMARY).delta
    return (f"verdict: {c.verdict} ({VERDICT_WORDS[c.verdict]}: ΔDS {_num(ds.estimate, 1, True)} {_bounds(ds, 1)}, "
            f"{LEVEL:.0%}, {c.design}{'' if c.paired else ', unpaired'})")


PAIR_COUNT_COLUMNS = ("collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light",
                      "stop_infraction", "outside_route_lanes_m", "route_dev", "route_timeout", "vehicle_blocked")


def write_pairs_csv(path: PathLike, pairs: Sequence[Pair]) -> None:
    """One line per (route, seed): A's and B's DS, RC, IS, km, status and counts, and B - A of DS, RC, IS."""
    head = ["route_id", "seed"]
    for name in SCORES:
        head += [f"{name}_A", f"{name}_B", f"{name}_diff"]
    head += ["km_driven_A", "km_driven_B", "status_A", "status_B"]
    head += [f"{c}_{side}" for c in PAIR_COUNT_COLUMNS for side in ("A", "B")]
    body = [encode_csv_line(head)]
    for p in pairs:
        vals: list[object] = [p.route_id, p.seed]
        for name in SCORES:
            va, vb = float(getattr(p.a, name)), float(getattr(p.b, name))
            vals += [va, vb, vb - va]
        vals += [km_driven(p.a), km_driven(p.b), p.a.status, p.b.status]
        vals += [getattr(row, c) for c in PAIR_COUNT_COLUMNS for row in (p.a, p.b)]
        body.append(encode_csv_line(vals))
    write_atomic(path, b"".join(body))


COMPARISON_COLUMNS = ("metric", "role", "A", "B", "delta", "delta_low", "delta_high", "p_value", "p_holm", "note",
                      "verdict", "mde_DS", "correlation_DS", "design", "level", "paired", "n_A", "n_B", "routes",
                      "suite", "scoring", "run_A", "run_B")


def write_comparison_csv(path: PathLike, c: Comparison) -> None:
    """One line per metric (DS, RC, IS, then the per-km rates), with the run-level verdict, power and design."""
    body = [encode_csv_line(COMPARISON_COLUMNS)]
    for m in c.metrics:
        body.append(encode_csv_line([
            m.name, m.role, m.a, m.b, m.delta.estimate, m.delta.low, m.delta.high, m.p_value, m.p_holm, m.delta.note,
            c.verdict, c.mde, c.correlation, c.design, LEVEL, int(c.paired), c.n_a, c.n_b, c.n_routes, c.suite,
            c.scoring, c.name_a, c.name_b,
        ]))
    write_atomic(path, b"".join(body))


def route_means(a: Sequence[RouteRow], b: Sequence[RouteRow]) -> list[tuple[str, int, int, float, float]]:
    """(route, runs of A, runs of B, mean DS of A, mean DS of B) per route, in route order."""
    out = []
    for route in sorted({r.route_id for r in a} | {r.route_id for r in b}):
        da, db = [r.DS for r in a if r.route_id == route], [r.DS for r in b if r.route_id == route]
        out.append((route, len(da), len(db), float(np.mean(da)) if da else math.nan,
                    float(np.mean(db)) if db else math.nan))
    return out


def write_route_means_csv(path: PathLike, a: Sequence[RouteRow], b: Sequence[RouteRow]) -> None:
    body = [encode_csv_line(("route_id", "runs_A", "runs_B", "DS_mean_A", "DS_mean_B", "DS_diff"))]
    body += [encode_csv_line((r, na, nb, ma, mb, mb - ma)) for r, na, nb, ma, mb in route_means(a, b)]
    write_atomic(path, b"".join(body))


def write_outputs(out_dir: Path, c: Comparison, a: Sequence[RouteRow], b: Sequence[RouteRow]) -> list[Path]:
    """comparison.csv, pairs.csv (paired) or route_means.csv (unpaired), and the figure; returns the paths."""
    from harness.report.plots import paired_differences_png

    out_dir.mkdir(parents=True, exist_ok=True)
    written = [out_dir / COMPARISON_CSV]
    write_comparison_csv(written[0], c)
    if c.paired:
        written.append(out_dir / PAIRS_CSV)
        write_pairs_csv(written[-1], c.pairs)
    else:
        written.append(out_dir / ROUTE_MEANS_CSV)
        write_route_means_csv(written[-1], a, b)
    written.append(paired_differences_png(out_dir / FIGURE_PNG, c, a, b))
    return written
