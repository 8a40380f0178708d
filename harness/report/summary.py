"""``summary.csv``: one line per suite x policy x mode x scoring (SPEC §8).

DS/RC/IS means are plain means over all route runs of the group (LB); their std is the sample std
(ddof = 1) over seeds of the per-seed means (NaN with one seed). Per-km rates are pooled as TransFuser's
``tools/result_parser.py``: ``sum(count) / sum(km_driven)`` with ``km_driven = route_length_m / 1000 * RC / 100``
recomputed from each row (the definition result_parser applies to our JSON, so both agree);
``OR = 100 * sum(outside_route_lanes_m / 1000) / sum(km_driven)``; a group with no km driven gets NaN rates.
Groups are suite x policy x mode, with ``scoring`` added to the key so that two scoring profiles are never
averaged together.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

try:  # POSIX advisory locks; without them appends are still atomic, headers may repeat
    import fcntl
except ImportError:  # pragma: no cover - non-POSIX
    fcntl = None  # type: ignore[assignment]
from harness.report.csv_files import PathLike, encode_csv_line, write_atomic
from harness.report.rows import RouteRow, km_driven

#: summary per-km columns (the paper's Table 2) -> leaderboard key (= routes.csv count
#: column, except outside_route_lanes: routes.csv outside_route_lanes_m, reported as OR)
PER_KM_COLUMNS: tuple[tuple[str, str], ...] = (
    ("Ped", "collisions_pedestrian"),
    ("Veh", "collisions_vehicle"),
    ("Stat", "collisions_layout"),
    ("Red", "red_light"),
    ("Stop", "stop_infraction"),
    ("OR", "outside_route_lanes"),
    ("Dev", "route_dev"),
    ("TO", "route_timeout"),
    ("Block", "vehicle_blocked"),
)


def mean_finite(values: Sequence[float]) -> float:
    finite = [v for v in values if not math.isnan(v)]
    return math.fsum(finite) / len(finite) if finite else math.nan


def _sample_std(values: Sequence[float]) -> float:
    if len(values) < 2:
        return math.nan
    m = math.fsum(values) / len(values)
    return math.sqrt(math.fsum((v - m) ** 2 for v in values) / (len(values) - 1))


def per_km_rates(rows: Sequence[RouteRow]) -> dict[str, float]:
    km = math.fsum(km_driven(r) for r in rows)
    out: dict[str, float] = {}
    for name, key in PER_KM_COLUMNS:
        if key == "outside_route_lanes":
            total = 100.0 * math.fsum(r.outside_route_lanes_m / 1000.0 for r in rows)
        else:
            total = math.fsum(getattr(r, key) for r in rows)
        out[name] = total / km if km > 0 else math.nan
    return out


SUMMARY_COLUMNS: tuple[str, ...] = (
    ("suite", "policy", "mode", "scoring", "routes", "seeds")
    + ("DS_mean", "DS_std", "RC_mean", "RC_std", "IS_mean", "IS_std", "km_driven")
    + tuple(name for name, _ in PER_KM_COLUMNS)
    + ("think_ratio", "realtime_factor")
)


def summarize(rows: Sequence[RouteRow]) -> list[dict[str, float | int | str]]:
    """summary.csv rows (SUMMARY_COLUMNS), one per suite x policy x mode (x scoring), sorted."""
    groups: dict[tuple[str, str, str, str], list[RouteRow]] = {}
    for r in rows:
        groups.setdefault((r.suite, r.policy, r.mode, r.scoring), []).append(r)
    out: list[dict[str, float | int | str]] = []
    for key in sorted(groups):
        g = groups[key]
        seeds = sorted({r.seed for r in g})
        rec: dict[str, float | int | str] = dict(zip(("suite", "policy", "mode", "scoring"), key, strict=True))
        rec["routes"] = len(g)
        rec["seeds"] = len(seeds)
        for score in ("DS", "RC", "IS"):
            per_seed = [mean_finite([getattr(r, score) for r in g if r.seed == s]) for s in seeds]
            rec[f"{score}_mean"] = mean_finite([getattr(r, score) for r in g])
            rec[f"{score}_std"] = _sample_std(per_seed)
        rec["km_driven"] = math.fsum(km_driven(r) for r in g)
        rec.update(per_km_rates(g))
        rec["think_ratio"] = mean_finite([r.think_ratio for r in g])
        rec["realtime_factor"] = mean_finite([r.realtime_factor for r in g])
        out.append(rec)
    return out


def write_summary(path: PathLike, rows: Sequence[RouteRow]) -> None:
    """Write summary.csv atomically (see ``summarize``)."""
    body = encode_csv_line(SUMMARY_COLUMNS) + b"".join(encode_csv_line(rec[c] for c in SUMMARY_COLUMNS) for rec in summarize(rows))
    write_atomic(path, body)
