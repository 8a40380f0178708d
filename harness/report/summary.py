"""``summary.csv``: one line per suite x policy x mode x scoring (SPEC §8).

DS/RC/IS means are plain means over all route runs of the group (LB); their std is the sample std
(ddof = 1) over seeds of the per-seed means (NaN with one seed). Per-km rates are pooled as TransFuser's
``tools/result_parser.py``: ``sum(count) / sum(km_driven)`` with ``km_driven = route_length_m / 1000 * RC / 100``
recomputed from each row (the definition result_parser applies to our JSON, so both agree);
``OR = 100 * sum(outside_route_lanes_m / 1000) / sum(km_driven)``; a group with no km driven gets NaN rates.
Groups are suite x policy x mode, with ``scoring`` added to the key so that two scoring profiles are never
averaged together.

After those columns (old readers keep working) come the 95 % intervals of ``harness.report.intervals``:
``intervals`` (the design, ``routes-fixed`` or ``routes-sampled``) and ``level``; ``DS_low, DS_high, RC_low,
RC_high, IS_low, IS_high``; ``success_rate`` [%] (Bench2Drive: completed with no infraction) with
``success_rate_low/high``; ``<rate>_low/high`` for every per-km column and OR; ``interval_note`` (why the DS
interval is NaN, or which routes it holds fixed). docs/statistics.md says how to read them.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from harness.metrics.design import Design
from harness.report.csv_files import PathLike, encode_csv_line, read_csv_records, write_atomic
from harness.report.intervals import DEFAULT_DESIGN, DESIGNS, LEVEL, check_design, group_intervals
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


INTERVAL_COLUMNS: tuple[str, ...] = (
    ("intervals", "level", "DS_low", "DS_high", "RC_low", "RC_high", "IS_low", "IS_high")
    + ("success_rate", "success_rate_low", "success_rate_high")
    + tuple(f"{name}_{end}" for name, _ in PER_KM_COLUMNS for end in ("low", "high"))
    + ("interval_note",)
    + ("efficiency", "efficiency_low", "efficiency_high", "smoothness", "smoothness_low", "smoothness_high")
)

SUMMARY_COLUMNS: tuple[str, ...] = (
    ("suite", "policy", "mode", "scoring", "routes", "seeds")
    + ("DS_mean", "DS_std", "RC_mean", "RC_std", "IS_mean", "IS_std", "km_driven")
    + tuple(name for name, _ in PER_KM_COLUMNS)
    + ("think_ratio", "realtime_factor")
    + INTERVAL_COLUMNS
)


def _interval_columns(rows: Sequence[RouteRow], design: Design) -> dict[str, float | int | str]:
    iv = group_intervals(rows, design)
    rec: dict[str, float | int | str] = {"intervals": design, "level": LEVEL}
    for score, interval in iv.scores.items():
        rec[f"{score}_low"], rec[f"{score}_high"] = interval.low, interval.high
    rec["success_rate"] = iv.success_rate.estimate
    rec["success_rate_low"], rec["success_rate_high"] = iv.success_rate.low, iv.success_rate.high
    for name, interval in iv.rates.items():
        rec[f"{name}_low"], rec[f"{name}_high"] = interval.low, interval.high
    rec["interval_note"] = iv.note
    for name, interval in iv.bench2drive.items():  # Bench2Drive's, per route run (harness.metrics.bench2drive)
        rec[name], rec[f"{name}_low"], rec[f"{name}_high"] = interval.estimate, interval.low, interval.high
    return rec


def summarize(rows: Sequence[RouteRow], design: Design = DEFAULT_DESIGN) -> list[dict[str, float | int | str]]:
    """summary.csv rows (SUMMARY_COLUMNS), one per suite x policy x mode (x scoring), sorted.

    design: how the interval columns resample (``harness.report.intervals``); recorded in ``intervals``.
    """
    design = check_design(design)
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
        rec.update(_interval_columns(g, design))
        out.append(rec)
    return out


def write_summary(path: PathLike, rows: Sequence[RouteRow], design: Design = DEFAULT_DESIGN) -> None:
    """Write summary.csv atomically (see ``summarize``)."""
    records = summarize(rows, design)
    body = encode_csv_line(SUMMARY_COLUMNS) + b"".join(encode_csv_line(rec[c] for c in SUMMARY_COLUMNS) for rec in records)
    write_atomic(path, body)


def recorded_design(path: PathLike) -> Design | None:
    """The interval design an existing summary.csv was written with (None: no file, or written before intervals)."""
    try:
        designs = {rec.get("intervals", "") for rec in read_csv_records(path, ("suite",))}
    except ValueError:  # not a summary.csv: no design to keep
        return None
    known = sorted(d for d in designs if d in DESIGNS)
    return check_design(known[0]) if len(known) == 1 and len(designs) == 1 else None
