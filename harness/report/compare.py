"""`futurex-sumo compare`: did a candidate run regress against a reference routes.csv?

Closed-loop driving is chaotic (NOTES.md, determinism): a last-bit float difference on
another machine can flip a yield decision. So the gate compares *means over seeds* per
route with tolerances built from the reference's own seed-to-seed spread, never exact
equality. Rules (a candidate regresses if any fails):

1. suite DS:  mean_cand ≥ mean_ref − max(SUITE_DS_SIGMAS · σ_suite, SUITE_DS_FLOOR)
2. route DS:  mean_cand(r) ≥ mean_ref(r) − max(ROUTE_DS_SIGMAS · σ_ref(r), ROUTE_DS_FLOOR)
3. infractions per route and kind (red lights, stop signs, collisions):
             mean_cand(r, k) ≤ mean_ref(r, k) + max(COUNT_SIGMAS · σ_ref(r, k), COUNT_FLOOR)
4. no candidate row failed for a planner/simulation error ("Failed - planner …", "Failed - simulation …")
where σ is the sample std over the reference's seeds (0 with one seed).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harness.report.rows import RouteRow

SUITE_DS_SIGMAS = 2.0
SUITE_DS_FLOOR = 8.0  # [DS points]
ROUTE_DS_SIGMAS = 3.0
ROUTE_DS_FLOOR = 20.0  # [DS points] one extra collision costs 40 DS on a route: a route may wobble by less
COUNT_SIGMAS = 3.0
COUNT_FLOOR = 0.5  # [infractions per route run] a kind the reference never commits may not appear in most seeds
COUNT_KINDS = ("red_light", "stop_infraction", "collisions_pedestrian", "collisions_vehicle", "collisions_layout")
ERROR_STATUSES = ("Failed - planner", "Failed - simulation", "Failed - worker", "Failed - ray")


@dataclass(frozen=True)
class Check:
    what: str
    reference: float
    candidate: float
    limit: float
    ok: bool


def _std(values: list[float]) -> float:
    return float(np.std(values, ddof=1)) if len(values) > 1 else 0.0


def _by_route(rows: list[RouteRow]) -> dict[str, list[RouteRow]]:
    out: dict[str, list[RouteRow]] = {}
    for r in rows:
        out.setdefault(r.route_id, []).append(r)
    return out


def compare_rows(ref: list[RouteRow], cand: list[RouteRow]) -> list[Check]:
    """Every check of the gate (see the module docstring)."""
    checks: list[Check] = []
    ref_by, cand_by = _by_route(ref), _by_route(cand)
    ref_seed_means = [float(np.mean([r.DS for r in ref if r.seed == s])) for s in sorted({r.seed for r in ref})]
    sigma = _std(ref_seed_means)
    ref_mean, cand_mean = float(np.mean([r.DS for r in ref])), float(np.mean([r.DS for r in cand]))
    limit = ref_mean - max(SUITE_DS_SIGMAS * sigma, SUITE_DS_FLOOR)
    checks.append(Check("suite mean DS", ref_mean, cand_mean, limit, cand_mean >= limit))
    for rid, rrows in sorted(ref_by.items()):
        crows = cand_by.get(rid, [])
        if not crows:
            checks.append(Check(f"{rid}: route run present", 1, 0, 1, False))
            continue
        ds_ref = [r.DS for r in rrows]
        lim = float(np.mean(ds_ref)) - max(ROUTE_DS_SIGMAS * _std(ds_ref), ROUTE_DS_FLOOR)
        c = float(np.mean([r.DS for r in crows]))
        checks.append(Check(f"{rid}: mean DS", float(np.mean(ds_ref)), c, lim, c >= lim))
        for kind in COUNT_KINDS:
            vr = [float(getattr(r, kind)) for r in rrows]
            lim = float(np.mean(vr)) + max(COUNT_SIGMAS * _std(vr), COUNT_FLOOR)
            vc = float(np.mean([getattr(r, kind) for r in crows]))
            checks.append(Check(f"{rid}: mean {kind}", float(np.mean(vr)), vc, lim, vc <= lim))
    errors = [r for r in cand if r.status.startswith(ERROR_STATUSES)]
    checks.append(Check("route runs failed by an error", 0, len(errors), 0, not errors))
    return checks


def format_checks(checks: list[Check], only_failed: bool = False) -> str:
    lines = [f"{'check':<46} {'reference':>10} {'candidate':>10} {'limit':>9}  result"]
    for c in checks:
        if only_failed and c.ok:
            continue
        lines.append(f"{c.what:<46} {c.reference:>10.2f} {c.candidate:>10.2f} {c.limit:>9.2f}  "
                     f"{'ok' if c.ok else 'REGRESSED'}")
    return "\n".join(lines)
