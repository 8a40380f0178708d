"""RC / IS / DS per route, pooled infractions per km, suite statistics (pure).

Penalties and the outside-lanes factor are the leaderboard's (``statistics_manager.py``):
IS = Π penalty^count × (1 − outside metres / metres completed), DS = max(RC × IS, 0). The
``longest6`` profile is TransFuser's ``statistics_manager_local.py`` (stop penalty 1.0: stop
infractions recorded, not penalised); ``leaderboard-1.0`` keeps 0.80. Route deviation,
timeout and blocked end the route without a penalty.

``leaderboard-2.0`` (branch ``leaderboard-2.0``, a87a341, ``statistics_manager.py``
``compute_route_statistics``) multiplies the same factors plus 0.7 per scenario timeout and per
failure to yield to an emergency vehicle, and 1 − 0.3 · (1 − p/100) per minimum-speed checkpoint
with p < 100 % (``PENALTY_PERC_DICT``, 'decreases'); the off-lane factor is unchanged. Scores are
rounded to 6 digits (``ROUND_DIGITS_SCORE``). ``leaderboard-2.1`` (cfecdc8) adds up *weights*
instead: IS = (1 − outside fraction) / (1 + Σ w), w = 1.0 pedestrian, 0.7 vehicle, 0.6 layout,
0.4 red light, 0.25 stop, 0.4 scenario timeout, 0.4 yield, 0.4 · (1 − p/100) per min-speed checkpoint.

Per-km rates follow TransFuser's ``tools/result_parser.py``: pooled Σ counts / Σ km driven
with km driven = route length [km] × RC / 100, and OR = 100 × Σ km outside lanes / Σ km
driven. result_parser divides by zero when nothing was driven; we return NaN instead.
leaderboard-1.0's own ``compute_global_statistics`` instead sums per-route rates (skipping routes
with RC 0); leaderboard-2.0 pools like result_parser but floors the km at 0.001 and reports the off-lane
km undivided. Neither is used here (SPEC §8 names result_parser); ``harness.report.leaderboard``
writes 2.0's own global values into a 2.x JSON.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from harness.metrics.criteria import ALL_INFRACTION_KINDS, Criteria
from harness.records import InfractionEvent

PENALTY_COLLISION_PEDESTRIAN = 0.50  # (LB) leaderboard/utils/statistics_manager.py
PENALTY_COLLISION_VEHICLE = 0.60  # (LB) leaderboard/utils/statistics_manager.py
PENALTY_COLLISION_STATIC = 0.65  # (LB) leaderboard/utils/statistics_manager.py
PENALTY_TRAFFIC_LIGHT = 0.70  # (LB) leaderboard/utils/statistics_manager.py
PENALTY_STOP = 0.80  # (LB) leaderboard/utils/statistics_manager.py
PENALTY_STOP_LONGEST6 = 1.00  # (LB) TransFuser leaderboard/utils/statistics_manager_local.py
# leaderboard-2.0 statistics_manager.py PENALTY_VALUE_DICT / PENALTY_PERC_DICT (compute_route_statistics)
PENALTY_SCENARIO_TIMEOUT_LB20 = 0.70  # (LB-2.0) TrafficEventType.SCENARIO_TIMEOUT
PENALTY_YIELD_EMERGENCY_LB20 = 0.70  # (LB-2.0) TrafficEventType.YIELD_TO_EMERGENCY_VEHICLE
PENALTY_MIN_SPEED_LB20 = 0.70  # (LB-2.0) MIN_SPEED_INFRACTION [0.7, 'decreases']: 1 - (1 - 0.7)(1 - p/100)
# leaderboard-2.1 statistics_manager.py PENALTY_VALUE_DICT: weights added to Σw, IS = 1 / (1 + Σw)
WEIGHT_COLLISION_PEDESTRIAN_LB21 = 1.0  # (LB-2.1) COLLISION_PEDESTRIAN
WEIGHT_COLLISION_VEHICLE_LB21 = 0.7  # (LB-2.1) COLLISION_VEHICLE
WEIGHT_COLLISION_STATIC_LB21 = 0.6  # (LB-2.1) COLLISION_STATIC
WEIGHT_TRAFFIC_LIGHT_LB21 = 0.4  # (LB-2.1) TRAFFIC_LIGHT_INFRACTION
WEIGHT_STOP_LB21 = 0.25  # (LB-2.1) STOP_INFRACTION
WEIGHT_SCENARIO_TIMEOUT_LB21 = 0.4  # (LB-2.1) SCENARIO_TIMEOUT
WEIGHT_YIELD_EMERGENCY_LB21 = 0.4  # (LB-2.1) YIELD_TO_EMERGENCY_VEHICLE
WEIGHT_MIN_SPEED_LB21 = 0.4  # (LB-2.1) MIN_SPEED_INFRACTION: w = 0.4 * (1 - p/100)
ROUND_DIGITS_SCORE_LB2X = 6  # (LB-2.0/2.1) statistics_manager.py ROUND_DIGITS_SCORE
KM_PER_M = 1e-3

COMBINE_PRODUCT = "product"  # IS = Π factors (leaderboard-1.0, Longest6, leaderboard-2.0)
COMBINE_INVERSE_SUM = "inverse-sum"  # IS = 1 / (1 + Σ weights) (leaderboard-2.1)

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
    """IS penalty per infraction kind: a factor in (0, 1] (``product``; 1.0 = recorded, not penalised)
    or a weight ≥ 0 (``inverse-sum``; 0 = not penalised). ``min_speed`` is the per-checkpoint value of
    a min-speed infraction (2.0's 0.7, 2.1's 0.4), scaled by (1 − p/100)."""

    name: str
    collision_pedestrian: float = PENALTY_COLLISION_PEDESTRIAN
    collision_vehicle: float = PENALTY_COLLISION_VEHICLE
    collision_layout: float = PENALTY_COLLISION_STATIC
    red_light: float = PENALTY_TRAFFIC_LIGHT
    stop_infraction: float = PENALTY_STOP
    scenario_timeout: float = 1.0
    yield_emergency: float = 1.0
    min_speed: float = 1.0
    combine: str = COMBINE_PRODUCT
    round_digits: int | None = None  # scores rounded as the dialect does (None: not rounded)

    def __post_init__(self) -> None:
        if self.combine not in (COMBINE_PRODUCT, COMBINE_INVERSE_SUM):
            raise ValueError(f"scoring profile {self.name!r}: unknown combine {self.combine!r}")
        values = self.penalties() | {"min_speed_infractions": self.min_speed}
        for kind, value in values.items():
            if self.combine == COMBINE_PRODUCT and not 0.0 < value <= 1.0:
                raise ValueError(f"scoring profile {self.name!r}: {kind} penalty {value} not in (0, 1]")
            if self.combine == COMBINE_INVERSE_SUM and not 0.0 <= value:
                raise ValueError(f"scoring profile {self.name!r}: {kind} weight {value} < 0")

    def penalties(self) -> dict[str, float]:
        """Penalised count kinds -> penalty factor (product) or weight (inverse-sum)."""
        return {
            "collisions_pedestrian": self.collision_pedestrian,
            "collisions_vehicle": self.collision_vehicle,
            "collisions_layout": self.collision_layout,
            "red_light": self.red_light,
            "stop_infraction": self.stop_infraction,
            "scenario_timeouts": self.scenario_timeout,
            "yield_emergency_vehicle_infractions": self.yield_emergency,
        }

    def event_penalty(self, event: InfractionEvent) -> float:
        """What one event costs: its IS factor (product; 1.0 = none) or its weight (inverse-sum; 0 = none)."""
        neutral = 1.0 if self.combine == COMBINE_PRODUCT else 0.0
        if event.kind == "min_speed_infractions":
            shortfall = 1.0 - event.value / 100.0  # LB-2.0: 'decreases', the ideal value is 100
            if self.combine == COMBINE_PRODUCT:
                return 1.0 - (1.0 - self.min_speed) * shortfall
            return self.min_speed * shortfall
        return float(self.penalties().get(event.kind, neutral))


PROFILES: Mapping[str, ScoringProfile] = MappingProxyType(
    {
        "longest6": ScoringProfile("longest6", stop_infraction=PENALTY_STOP_LONGEST6),
        "leaderboard-1.0": ScoringProfile("leaderboard-1.0"),
        "leaderboard-2.0": ScoringProfile(
            "leaderboard-2.0",
            scenario_timeout=PENALTY_SCENARIO_TIMEOUT_LB20,
            yield_emergency=PENALTY_YIELD_EMERGENCY_LB20,
            min_speed=PENALTY_MIN_SPEED_LB20,
            round_digits=ROUND_DIGITS_SCORE_LB2X,
        ),
        "leaderboard-2.1": ScoringProfile(
            "leaderboard-2.1",
            collision_pedestrian=WEIGHT_COLLISION_PEDESTRIAN_LB21,
            collision_vehicle=WEIGHT_COLLISION_VEHICLE_LB21,
            collision_layout=WEIGHT_COLLISION_STATIC_LB21,
            red_light=WEIGHT_TRAFFIC_LIGHT_LB21,
            stop_infraction=WEIGHT_STOP_LB21,
            scenario_timeout=WEIGHT_SCENARIO_TIMEOUT_LB21,
            yield_emergency=WEIGHT_YIELD_EMERGENCY_LB21,
            min_speed=WEIGHT_MIN_SPEED_LB21,
            combine=COMBINE_INVERSE_SUM,
            round_digits=ROUND_DIGITS_SCORE_LB2X,
        ),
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
    counts: dict[str, int]  # per ALL_INFRACTION_KINDS; outside_route_lanes as 0/1
    outside_route_lanes_m: float  # [m] route metres passed outside the route lanes
    route_length_m: float  # [m]
    km_driven: float  # [km] route length × RC / 100


def _counts(events: Iterable[InfractionEvent], outside_m: float) -> dict[str, int]:
    counts = dict.fromkeys(ALL_INFRACTION_KINDS, 0)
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
    events = list(events)
    counts = _counts(events, outside_m)
    speed = [profile.event_penalty(e) for e in events if e.kind == "min_speed_infractions"]
    if profile.combine == COMBINE_PRODUCT:  # per kind p**count, in this order (bit-identical to before 2.x)
        penalty = math.prod(p ** counts[k] for k, p in profile.penalties().items()) * math.prod(speed)
    else:
        weights = math.fsum(w * counts[k] for k, w in profile.penalties().items()) + math.fsum(speed)
        penalty = 1.0 / (1.0 + weights)
    outside = 1.0 - outside_m / metres_completed if metres_completed > 0.0 else 1.0
    is_ = penalty * min(max(outside, 0.0), 1.0)
    rc = route_completion
    if profile.round_digits is not None:  # LB-2.x: score_route, score_penalty rounded, then the product
        rc, is_ = round(rc, profile.round_digits), round(is_, profile.round_digits)
    ds = max(rc * is_, 0.0)
    if profile.round_digits is not None:
        ds = round(ds, profile.round_digits)
    return RouteScore(
        ds=ds,
        rc=rc,
        is_=is_,
        counts=counts,
        outside_route_lanes_m=outside_m,
        route_length_m=route_length_m,
        km_driven=route_length_m * KM_PER_M * rc / 100.0,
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
