"""95 % intervals on the numbers of a run's summary (summary.csv, summary.png, the text after ``run``).

One ``GroupIntervals`` per suite x policy x mode x scoring group of route runs, computed by
``group_intervals`` with the statistics of ``harness.metrics`` (``bootstrap``, ``exact_intervals``; docs/statistics.md):

- DS, RC, IS: bootstrap of the plain mean over rows (the leaderboard's average) under the
  chosen ``Design``; ``routes-fixed`` (default) resamples seeds within each route,
  ``routes-sampled`` also resamples routes. NaN bounds with a note when the design leaves
  the interval undefined (one seed on every route under routes-fixed).
- Infractions per km (Ped ... Block except OR): routes-fixed: exact Poisson on the pooled
  count over the pooled km driven (exact for fixed routes: a sum of Poisson counts is Poisson);
  routes-sampled: the bootstrap of the ratio of sums (routes resampled too).
- OR (% of km driven outside the route lanes, a ratio of metres): bootstrap of the ratio of sums.
- success rate [%] (Bench2Drive: the route completed with no infraction; ``route_success``):
  routes-fixed: exact Clopper-Pearson on the pooled count (conservative for fixed routes);
  routes-sampled: bootstrap of the 0/1 mean.

Every bootstrap is seeded (``BOOTSTRAP_SEED``), so a rebuilt report has identical numbers.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import get_args

from harness.metrics.bootstrap import bootstrap_mean, bootstrap_ratio
from harness.metrics.design import Design, Interval
from harness.metrics.exact_intervals import binomial_proportion, poisson_rate
from harness.metrics.statuses import STATUS_COMPLETED, STATUS_PERFECT
from harness.report.rows import RouteRow, km_driven

LEVEL = 0.95  # two-sided level of every interval in a run's summary
N_BOOT = 4000  # bootstrap replicates
BOOTSTRAP_SEED = 0  # PCG64 seed of every summary bootstrap: rebuilding a report gives identical numbers
DEFAULT_DESIGN: Design = "routes-fixed"
DESIGNS: tuple[str, ...] = get_args(Design)
SUCCESS_STATUSES = (STATUS_COMPLETED, STATUS_PERFECT)  # leaderboard-1.0 / leaderboard-2.0 strings of a finished route
RC_COMPLETE = 100.0 - 1e-9  # [%] route completion counted as complete
#: routes.csv count columns that must all be 0 for a success (Bench2Drive: no infraction but minimum speed)
SUCCESS_ZERO_COUNTS = ("collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light",
                       "stop_infraction", "route_dev", "route_timeout", "vehicle_blocked", "scenario_timeouts")
#: summary per-km column -> routes.csv count column (OR is a ratio of metres, handled apart)
COUNT_RATE_COLUMNS: tuple[tuple[str, str], ...] = (
    ("Ped", "collisions_pedestrian"),
    ("Veh", "collisions_vehicle"),
    ("Stat", "collisions_layout"),
    ("Red", "red_light"),
    ("Stop", "stop_infraction"),
    ("Dev", "route_dev"),
    ("TO", "route_timeout"),
    ("Block", "vehicle_blocked"),
)
DESIGN_WORDS: dict[str, str] = {
    "routes-fixed": "the suite's routes fixed, seeds resampled within each route",
    "routes-sampled": "routes resampled too, as a sample of routes",
}


def check_design(design: str) -> Design:
    """``design`` as a ``Design``; ValueError naming the choices otherwise."""
    if design not in DESIGNS:
        raise ValueError(f"--intervals must be one of {', '.join(DESIGNS)}, got {design!r}")
    return design  # type: ignore[return-value]


def route_success(row: RouteRow) -> bool:
    """Bench2Drive's success: the route completed (status and RC 100) with no infraction (minimum speed aside).

    A routes.csv with a ``success`` column (1.0 / 0.0, ``harness.metrics.bench2drive``) is read as written;
    without one (older files, NaN) it is computed from the columns every routes.csv has: no collision,
    red light, stop sign, deviation, timeout or blocking, and no metre outside the route lanes.
    """
    recorded = float(getattr(row, "success", math.nan))
    if math.isfinite(recorded):
        return recorded >= 0.5
    return (row.status in SUCCESS_STATUSES and row.RC >= RC_COMPLETE and row.outside_route_lanes_m == 0.0
            and all(getattr(row, name) == 0 for name in SUCCESS_ZERO_COUNTS))


@dataclass(frozen=True)
class GroupIntervals:
    """The intervals of one summary group (units: DS, RC, success rate in %, IS 0-1, rates per km, OR %)."""

    design: Design
    scores: dict[str, Interval]  # "DS", "RC", "IS"
    success_rate: Interval  # [%]
    rates: dict[str, Interval]  # summary per-km column (Ped ... Block, OR) -> interval
    bench2drive: dict[str, Interval]  # "efficiency" [%], "smoothness" [0-1]: mean over the rows where finite
    n_rows: int
    n_routes: int
    seeds_per_route: tuple[int, int]  # (fewest, most) seeds of a route

    @property
    def note(self) -> str:
        """Why the DS interval is undefined or what it leaves out ("" when nothing)."""
        return self.scores["DS"].note


def _scaled(iv: Interval, k: float) -> Interval:
    return replace(iv, estimate=k * iv.estimate, low=k * iv.low, high=k * iv.high)


def _score_interval(rows: Sequence[RouteRow], name: str, design: Design) -> Interval:
    """Bootstrap of the mean of a score over the rows where it is finite (as ``mean_finite``)."""
    kept = [r for r in rows if math.isfinite(getattr(r, name))]
    return bootstrap_mean([getattr(r, name) for r in kept], [r.route_id for r in kept], design=design,
                          level=LEVEL, n_boot=N_BOOT, seed=BOOTSTRAP_SEED)


def _count_rate(rows: Sequence[RouteRow], column: str, design: Design) -> Interval:
    km = [km_driven(r) for r in rows]
    if design == "routes-fixed":
        return poisson_rate(sum(int(getattr(r, column)) for r in rows), math.fsum(km), level=LEVEL)
    return bootstrap_ratio([float(getattr(r, column)) for r in rows], km, [r.route_id for r in rows], design=design,
                           level=LEVEL, n_boot=N_BOOT, seed=BOOTSTRAP_SEED)


def _or_rate(rows: Sequence[RouteRow], design: Design) -> Interval:
    """OR [% of km]: 100 * km outside the route lanes / km driven, bootstrap of the ratio of sums."""
    return bootstrap_ratio([r.outside_route_lanes_m / 1000.0 for r in rows], [km_driven(r) for r in rows],
                           [r.route_id for r in rows], design=design, level=LEVEL, n_boot=N_BOOT,
                           seed=BOOTSTRAP_SEED, scale=100.0)


def _success(rows: Sequence[RouteRow], design: Design) -> Interval:
    ok = [route_success(r) for r in rows]
    if design == "routes-fixed":
        return _scaled(binomial_proportion(sum(ok), len(ok), level=LEVEL), 100.0)
    return bootstrap_mean([100.0 * x for x in ok], [r.route_id for r in rows], design=design, level=LEVEL,
                          n_boot=N_BOOT, seed=BOOTSTRAP_SEED)


def group_intervals(rows: Sequence[RouteRow], design: Design = DEFAULT_DESIGN) -> GroupIntervals:
    """Every interval of one group of route runs (one suite x policy x mode x scoring).

    Rows are put in (route, seed) order first, so the intervals do not depend on the order in
    which route runs finished (workers, --resume).
    """
    design = check_design(design)
    rows = sorted(rows, key=lambda r: (r.route_id, r.seed))
    per_route: dict[str, int] = {}
    for r in rows:
        per_route[r.route_id] = per_route.get(r.route_id, 0) + 1
    rates = {name: _count_rate(rows, column, design) for name, column in COUNT_RATE_COLUMNS}
    rates["OR"] = _or_rate(rows, design)
    return GroupIntervals(
        design=design,
        scores={name: _score_interval(rows, name, design) for name in ("DS", "RC", "IS")},
        success_rate=_success(rows, design),
        rates=rates,
        bench2drive={name: _score_interval(rows, name, design) for name in ("efficiency", "smoothness")},
        n_rows=len(rows),
        n_routes=len(per_route),
        seeds_per_route=(min(per_route.values(), default=0), max(per_route.values(), default=0)),
    )


# ---------------------------------------------------------------- text


def format_interval(iv: Interval, digits: int = 1) -> str:
    """``56.2 [44.3, 68.1]``, or ``56.2 [no interval]`` when the bounds are NaN."""
    if math.isnan(iv.estimate):
        return "n/a"
    bounds = "no interval" if math.isnan(iv.low) else f"{iv.low:.{digits}f}, {iv.high:.{digits}f}"
    return f"{iv.estimate:.{digits}f} [{bounds}]"


def describe_design(design: str) -> str:
    """One line naming the design and its resampling, for printed summaries."""
    return (f"{design} ({DESIGN_WORDS[design]}; {N_BOOT} replicates, seed {BOOTSTRAP_SEED}); "
            f"intervals at {LEVEL:.0%}")


def summary_lines(label: str, iv: GroupIntervals) -> list[str]:
    """The printed summary of one group: DS/RC/IS, success rate and per-km rates, each with its interval."""
    lo, hi = iv.seeds_per_route
    seeds = f"{lo}" if lo == hi else f"{lo}-{hi}"
    lines = [f"{label}: {iv.n_rows} route runs, {iv.n_routes} routes x {seeds} seeds",
             "  " + "   ".join(f"{name} {format_interval(iv.scores[name], 2 if name == 'IS' else 1)}"
                              for name in ("DS", "RC", "IS")),
             f"  success rate {format_interval(iv.success_rate)} %   "
             f"(completed with no infraction; {iv.success_rate.method.split(',')[0]})"]
    per_km = [f"{name} {format_interval(rate, 2)}" for name, rate in iv.rates.items() if name != "OR"]
    kind = "exact Poisson" if iv.design == "routes-fixed" else "bootstrap"
    lines.append(f"  per km ({kind}): " + "   ".join(per_km[:4]))
    lines.append(" " * len(f"  per km ({kind}): ") + "   ".join(per_km[4:]))
    lines.append(f"  OR {format_interval(iv.rates['OR'], 2)} % of km (bootstrap)")
    if math.isnan(iv.scores["DS"].low):
        hint = ("; run more seeds per route (e.g. --seeds 0,1,2) or choose --intervals routes-sampled"
                if iv.design == "routes-fixed" else "; run more routes")
        lines.append(f"  no DS/RC/IS interval: {iv.note}{hint}")
    elif iv.note:
        lines.append(f"  note: {iv.note}")
    return lines


def policy_label(policy: str) -> str:
    """``path/to/file.py:Class`` -> ``file.py:Class``; built-in names unchanged."""
    target, sep, cls = policy.rpartition(":")
    return f"{Path(target).name}:{cls}" if sep and target.endswith(".py") else policy


def summary_text(rows: Sequence[RouteRow], design: Design = DEFAULT_DESIGN) -> str:
    """Every group's means with their intervals and the design's name (printed after ``run`` and by ``report``)."""
    groups: dict[tuple[str, str, str, str], list[RouteRow]] = {}
    for r in rows:
        groups.setdefault((r.suite, r.policy, r.mode, r.scoring), []).append(r)
    lines: list[str] = []
    for (suite, policy, mode, scoring), g in sorted(groups.items()):
        lines += summary_lines(f"{suite} · {policy_label(policy)}:{mode} · {scoring}", group_intervals(g, design))
    lines.append(f"intervals: {describe_design(design)}")
    return "\n".join(lines)
