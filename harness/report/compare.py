"""The CI regression gate: a paired test of a candidate run against a reference routes.csv.

Closed-loop driving is chaotic (NOTES.md, determinism): a last-bit float difference on
another machine can flip a yield decision. So the gate never asks for equality; it pairs
the candidate's route runs with the reference's on the same (route, seed) and asks whether
the differences say the candidate is worse. A candidate regresses if any check fails:

1. every reference route ran for every candidate seed (a lost route run is not a pass);
2. **DS**: the one-sided paired sign-flip permutation test of mean ΔDS = mean(DS_cand - DS_ref)
   over the pairs rejects "no drop" at ``GATE_DS_ALPHA`` (p <= alpha: regression). Exact
   (all 2^n sign patterns) up to 16 pairs. ``GATE_DS_MARGIN`` tolerates a drop of that size.
3. **infractions**: for each kind of ``COUNT_KINDS``, the exact conditional Poisson test that
   the candidate's pooled rate per km is higher than the reference's, pooled over every reference
   route run on the candidate's routes (all the reference's seeds: rates need no pairing, and the
   reference's extra km are what lets a gate of few seeds see a rare infraction); p-values
   Holm-adjusted over the kinds, regression when an adjusted p <= ``GATE_INFRACTION_ALPHA``;
4. no candidate row crashed (``CRASH_STATUSES``: the leaderboard's agent / simulation crash
   strings, and the legacy ``Failed - planner ...`` / ``Failed - simulation ...`` ones).

The false-alarm budget is 5 %, split Bonferroni-style between the DS test (4 %) and the
infraction family (1 %); why a sign-flip test and not an interval: docs/statistics.md. The
reference may hold more seeds than the candidate (only the pairs count for DS); a candidate
(route, seed) that the reference lacks is bad input (``harness.report.paired.PairingError``).
The paired 90 % interval of ΔDS is printed beside the checks for reading, not for deciding.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from harness.metrics.bootstrap import bootstrap_mean
from harness.metrics.significance import holm, poisson_rate_comparison_pvalue, sign_flip_pvalue
from harness.metrics.statuses import STATUS_AGENT_CRASHED, STATUS_AGENT_SETUP, STATUS_SIMULATION_CRASHED
from harness.report.paired import Pair, PairingError, check_same_benchmark, listing
from harness.report.rows import RouteRow, km_driven

GATE_DS_ALPHA = 0.04  # one-sided false-alarm rate of the DS test (4 % of the gate's 5 %)
GATE_DS_MARGIN = 0.0  # [DS points] a true mean drop up to this size is tolerated (the test shifts ΔDS by it)
GATE_INFRACTION_ALPHA = 0.01  # family-wise false-alarm rate over COUNT_KINDS (Holm), one-sided
GATE_INTERVAL_LEVEL = 0.90  # two-sided level of the printed ΔDS interval (its upper bound = a one-sided 95 % bound)
GATE_N_PERM = 10000  # Monte Carlo sign patterns beyond 16 pairs
GATE_N_BOOT = 4000  # replicates of the printed interval
GATE_SEED = 0  # PCG64 seed of the permutations and the bootstrap
COUNT_KINDS = ("red_light", "stop_infraction", "collisions_pedestrian", "collisions_vehicle", "collisions_layout")
CRASH_STATUSES = (STATUS_AGENT_CRASHED, STATUS_SIMULATION_CRASHED, STATUS_AGENT_SETUP)
LEGACY_CRASH_PREFIXES = ("Failed - planner", "Failed - simulation", "Failed - worker", "Failed - ray")


@dataclass(frozen=True)
class Check:
    """One rule of the gate: ``value`` is held against ``limit`` (a p-value against alpha, a count against 0)."""

    what: str
    reference: float  # the reference's number on the pairs (mean DS, rate per km, ...)
    candidate: float
    value: float  # what decides: a p-value, or a count
    limit: float
    ok: bool


def is_crash(status: str) -> bool:
    """A row ended by a planner / simulation failure, not by the driving."""
    return status.startswith(CRASH_STATUSES) or status.startswith(LEGACY_CRASH_PREFIXES)


def gate_pairs(ref: Sequence[RouteRow], cand: Sequence[RouteRow]) -> tuple[list[Pair], list[tuple[str, int]]]:
    """(pairs in (route, seed) order, reference route runs the candidate lacks on its own seeds).

    PairingError (bad input) when suite or scoring differ, a side repeats a (route, seed), or a
    candidate (route, seed) is not in the reference.
    """
    names = ("the reference", "the candidate")
    check_same_benchmark(ref, cand, names)
    by_ref: dict[tuple[str, int], RouteRow] = {}
    for r in ref:
        by_ref.setdefault((r.route_id, r.seed), r)
    by_cand: dict[tuple[str, int], RouteRow] = {}
    for r in cand:
        if (r.route_id, r.seed) in by_cand:
            raise PairingError(f"the candidate has two route runs of route {r.route_id} seed {r.seed}")
        by_cand[(r.route_id, r.seed)] = r
    extra = set(by_cand) - set(by_ref)
    if extra:
        raise PairingError("the candidate has route runs the reference lacks, so they cannot be paired: "
                           + _extra_keys(set(by_ref), extra)
                           + " (run the candidate on the reference's seeds, or regenerate the reference)")
    seeds = {s for _, s in by_cand}
    missing = sorted(k for k in by_ref if k[1] in seeds and k not in by_cand)
    pairs = [Pair(k[0], k[1], by_ref[k], by_cand[k]) for k in sorted(by_cand)]
    return pairs, missing


def _extra_keys(ref_keys: set[tuple[str, int]], extra: set[tuple[str, int]]) -> str:
    """Name the candidate's unpaired route runs: by seed, by route, or one by one."""
    ref_seeds, ref_routes = sorted({s for _, s in ref_keys}), sorted({r for r, _ in ref_keys})
    new_seeds = sorted({s for _, s in extra} - set(ref_seeds))
    new_routes = sorted({r for r, _ in extra} - set(ref_routes))
    parts = []
    if new_seeds:
        parts.append(f"candidate seeds not in the reference: {listing(new_seeds)} (it has seeds {listing(ref_seeds)})")
    if new_routes:
        parts.append(f"candidate routes not in the reference: {listing(new_routes)} (it has {listing(ref_routes)})")
    if not parts:
        parts.append("reference lacks " + listing([f"{r} seed {s}" for r, s in sorted(extra)]))
    return "; ".join(parts)


def _ds_check(pairs: Sequence[Pair]) -> Check:
    """The one-sided paired sign-flip test of a DS drop; a non-finite DS on either side fails the check."""
    what = f"mean DS on {len(pairs)} pairs: sign-flip p (one-sided)"
    diffs = np.array([p.b.DS - p.a.DS for p in pairs])  # [n] candidate - reference
    ref_mean, cand_mean = float(np.mean([q.a.DS for q in pairs])), float(np.mean([q.b.DS for q in pairs]))
    if not np.all(np.isfinite(diffs)):
        return Check(what, ref_mean, cand_mean, math.nan, GATE_DS_ALPHA, False)
    p = sign_flip_pvalue(diffs + GATE_DS_MARGIN, n_perm=GATE_N_PERM, seed=GATE_SEED, alternative="less")
    return Check(what, ref_mean, cand_mean, p, GATE_DS_ALPHA, p > GATE_DS_ALPHA)


def _infraction_checks(ref: Sequence[RouteRow], cand: Sequence[RouteRow]) -> list[Check]:
    """Rates per km need no pairing: the reference's side is every reference route run on the candidate's
    routes, on all its seeds (a reference of more seeds than the gate runs is more km, and more power)."""
    routes = {r.route_id for r in cand}
    ref = [r for r in ref if r.route_id in routes]
    km_ref, km_cand = math.fsum(km_driven(r) for r in ref), math.fsum(km_driven(r) for r in cand)
    counts = [(sum(int(getattr(r, k)) for r in ref), sum(int(getattr(r, k)) for r in cand)) for k in COUNT_KINDS]
    raw = [poisson_rate_comparison_pvalue(cr, km_ref, cc, km_cand, alternative="greater") for cr, cc in counts]
    undefined = [not math.isfinite(p) for p in raw]  # a side drove no km: a rate cannot be compared
    adjusted = holm([1.0 if bad else p for p, bad in zip(raw, undefined)])
    checks = []
    for kind, (cr, cc), p, bad in zip(COUNT_KINDS, counts, adjusted, undefined):
        rate_ref = cr / km_ref if km_ref > 0 else math.nan
        rate_cand = cc / km_cand if km_cand > 0 else math.nan
        ok = not bad and p > GATE_INFRACTION_ALPHA
        checks.append(Check(f"{kind}/km, ref. {len(ref)} runs: Poisson p (Holm)", rate_ref, rate_cand,
                            math.nan if bad else p, GATE_INFRACTION_ALPHA, ok))
    return checks


def compare_rows(ref: Sequence[RouteRow], cand: Sequence[RouteRow]) -> list[Check]:
    """Every check of the gate (see the module docstring); PairingError on bad input."""
    pairs, missing = gate_pairs(ref, cand)
    expected = len(missing) + len(pairs)  # reference route runs on the candidate's seeds
    checks = [Check("reference route runs missing from the candidate", expected, len(pairs), len(missing), 0,
                    not missing)]
    checks.append(_ds_check(pairs))
    checks += _infraction_checks(ref, [p.b for p in pairs])
    crashed = [r for r in cand if is_crash(r.status)]
    checks.append(Check("candidate route runs crashed (agent / simulation)", 0, len(crashed), len(crashed), 0,
                        not crashed))
    return checks


def ds_interval_line(ref: Sequence[RouteRow], cand: Sequence[RouteRow]) -> str:
    """The paired routes-fixed ΔDS with its GATE_INTERVAL_LEVEL interval, for reading beside the checks."""
    pairs, _ = gate_pairs(ref, cand)
    diffs = [p.b.DS - p.a.DS for p in pairs]
    if not all(math.isfinite(d) for d in diffs):
        return "ΔDS (candidate - reference): not finite on every pair"
    iv = bootstrap_mean(diffs, [p.route_id for p in pairs], level=GATE_INTERVAL_LEVEL, n_boot=GATE_N_BOOT,
                        seed=GATE_SEED)
    bounds = "no interval" if math.isnan(iv.low) else f"[{iv.low:+.1f}, {iv.high:+.1f}]"
    return (f"ΔDS (candidate - reference) {iv.estimate:+.1f}, {GATE_INTERVAL_LEVEL:.0%} paired interval {bounds} "
            f"over {len(pairs)} pairs (routes fixed; for reading, the gate decides on the sign-flip test)"
            + (f"; {iv.note}" if iv.note else ""))


def format_checks(checks: Sequence[Check], only_failed: bool = False) -> str:
    lines = [f"{'check':<58} {'reference':>10} {'candidate':>10} {'value':>8} {'limit':>6}  result"]
    for c in checks:
        if only_failed and c.ok:
            continue
        is_p = 0.0 < c.limit < 1.0  # a p-value against alpha, else a count against 0
        value = "n/a" if not math.isfinite(c.value) else f"{c.value:.4f}" if is_p else f"{c.value:.0f}"
        lines.append(f"{c.what:<58} {c.reference:>10.2f} {c.candidate:>10.2f} {value:>8} {c.limit:>6.2f}  "
                     f"{'ok' if c.ok else 'REGRESSED'}")
    return "\n".join(lines)
