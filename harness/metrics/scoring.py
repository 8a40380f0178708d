"""RC / IS / DS per route, pooled infractions per km, suite statistics (pure).

Penalties and the outside-lanes factor are the leaderboard's (``statistics_manager.py``):
IS = Π penalty^count × (1 − outside metres / metres completed), DS = max(RC × IS, 0). The
``longest6`` profile is TransFuser's ``statistics_manager_local.py`` (stop penalty 1.0: stop
infractions recorded, not penalised); ``leaderboard-1.0`` keeps 0.80. Route deviation,
timeout and blocked end the route without a penalty.

Per-km rates follow TransFuser's ``tools/result_parser.py``: pooled Σ counts / Σ km driven
with km driven = route length [km] × RC / 100, and OR = 100 × Σ km outside lanes / Σ km
driven. result_parser divides by zero when nothing was driven; we return NaN instead.
The leaderboard's own per-route floor (``max(km, 0.001)`` in ``compute_global_statistics``)
is not used (SPEC §8 names result_parser).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from harness.metrics.criteria import INFRACTION_KINDS, Criteria
from harness.records import InfractionEvent

PENALTY_COLLISION_PEDESTRIAN = 0.50  # (LB) leaderboard/utils/statistics_manager.py
PENALTY_COLLISION_VEHICLE = 0.60  # (LB) leaderboard/utils/statistics_manager.py
PENALTY_COLLISION_STATIC = 0.65  # (LB) leaderboard/utils/statistics_manager.py
PENALTY_TRAFFIC_LIGHT = 0.70  # (LB) leaderboard/utils/statistics_manager.py
PENALTY_STOP = 0.80  # (LB) leaderboard/utils/statistics_manager.py
PENALTY_STOP_LONGEST6 = 1.00  # (LB) TransFuser leaderboard/utils/statistics_manager_local.py
KM_PER_M = 1e-3

# summary.csv per-km column -> infraction kind (None: OR, from metres outside lanes)
PER_KM_COLUMNS: Mapping[str, str | None] = MappingProxyType(
    {
        "Ped": "collisions_pedestrian",
        "Veh": "collisions_vehicle",
        "Stat": "collisions_layout",
        "Red": "red_light",
        "Stop": "stop_infraction",
        "OR": None,
        "Dev": "route_dev",
        "TO": "route_timeout",
        "Block": "vehicle_blocked",
    }
)


@dataclass(frozen=True)
class ScoringProfile:
    """Multiplicative IS penalty per infraction kind (1.0: recorded, not penalised)."""

    name: str
    collision_pedestrian: float = PENALTY_COLLISION_PEDESTRIAN
    collision_vehicle: float = PENALTY_COLLISION_VEHICLE
    collision_layout: float = PENALTY_COLLISION_STATIC
    red_light: float = PENALTY_TRAFFIC_LIGHT
    stop_infraction: float = PENALTY_STOP

    def __post_init__(self) -> None:
        for kind, value in self.penalties().items():
            if not 0.0 < value <= 1.0:
                raise ValueError(f"scoring profile {self.name!r}: {kind} penalty {value} not in (0, 1]")

    def penalties(self) -> dict[str, float]:
        """Penalised kinds -> penalty factor."""
        return {
            "collisions_pedestrian": self.collision_pedestrian,
            "collisions_vehicle": self.collision_vehicle,
            "collisions_layout": self.collision_layout,
            "red_light": self.red_light,
            "stop_infraction": self.stop_infraction,
        }


PROFILES: Mapping[str, ScoringProfile] = MappingProxyType(
    {
        "longest6": ScoringProfile("longest6", stop_infraction=PENALTY_STOP_LONGEST6),
        "leaderboard-1.0": ScoringProfile("leaderboard-1.0"),
    }
)


def get_profile(name: str) -> ScoringProfile:
    """PROFILES[name] with an error naming the known profiles."""
    if name not in PROFILES:
        raise ValueError(f"unknown scoring profile {name!r}; known: {', '.join(PROFILES)}")
    return PROFILES[name]


@dataclass(frozen=True)
class RouteScore:
    ds: float  # driving score [0-100]
    rc: float  # route completion [%]
    is_: float  # infraction score [0-1]
    counts: dict[str, int]  # per INFRACTION_KINDS; outside_route_lanes as 0/1
    outside_route_lanes_m: float  # [m] route metres passed outside the route lanes
    route_length_m: float  # [m]
    km_driven: float  # [km] route length × RC / 100


def _counts(events: Iterable[InfractionEvent], outside_m: float) -> dict[str, int]:
    counts = dict.fromkeys(INFRACTION_KINDS, 0)
    for event in events:
        if event.kind not in counts:
            raise ValueError(f"unknown infraction kind {event.kind!r}")
        counts[event.kind] += 1
    counts["outside_route_lanes"] = int(outside_m > 0.0)
    return counts


def score_route(
    events: Iterable[InfractionEvent],
    route_completion: float,
    outside_m: float,
    metres_completed: float,
    route_length_m: float,
    profile: ScoringProfile = PROFILES["longest6"],
) -> RouteScore:
    """One route run's scores. ``metres_completed`` [m] is the outside factor's denominator
    (the LB's OutsideRouteLanesTest distance: ``Criteria.lane_metres_passed``)."""
    if not 0.0 <= route_completion <= 100.0:
        raise ValueError(f"route completion {route_completion} not in [0, 100]")
    counts = _counts(events, outside_m)
    penalty = math.prod(p ** counts[k] for k, p in profile.penalties().items())
    outside = 1.0 - outside_m / metres_completed if metres_completed > 0.0 else 1.0
    is_ = penalty * min(max(outside, 0.0), 1.0)
    return RouteScore(
        ds=max(route_completion * is_, 0.0),
        rc=route_completion,
        is_=is_,
        counts=counts,
        outside_route_lanes_m=outside_m,
        route_length_m=route_length_m,
        km_driven=route_length_m * KM_PER_M * route_completion / 100.0,
    )


def score_criteria(crit: Criteria, profile: ScoringProfile = PROFILES["longest6"]) -> RouteScore:
    """score_route wired to a finished Criteria."""
    return score_route(
        crit.events,
        crit.route_completion,
        crit.outside_m,
        crit.lane_metres_passed,
        crit.route_length_m,
        profile,
    )


def infractions_per_km(scores: Sequence[RouteScore]) -> dict[str, float]:
    """Pooled per-km rates for PER_KM_COLUMNS (NaN when no distance was driven)."""
    km = sum(s.km_driven for s in scores)  # [km]
    if km <= 0.0:
        return dict.fromkeys(PER_KM_COLUMNS, math.nan)
    rates: dict[str, float] = {}
    for column, kind in PER_KM_COLUMNS.items():
        if kind is None:
            outside_km = sum(s.outside_route_lanes_m for s in scores) * KM_PER_M
            rates[column] = 100.0 * outside_km / km
        else:
            rates[column] = sum(s.counts[kind] for s in scores) / km
    return rates


def suite_stats(values: Iterable[float]) -> tuple[float, float]:
    """(plain mean, sample std with ddof=1; 0 for one value; NaN, NaN for none)."""
    arr = np.asarray(list(values), dtype=np.float64)  # [R]
    if arr.size == 0:
        return math.nan, math.nan
    std = float(arr.std(ddof=1)) if arr.size > 1 else 0.0
    return float(arr.mean()), std
