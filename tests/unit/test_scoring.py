"""RC / IS / DS, profiles, per-km rates and suite statistics, computed by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from harness.metrics import scoring as S
from harness.metrics.criteria import ALL_INFRACTION_KINDS, INFRACTION_KINDS, evaluate
from harness.metrics.scoring import (
    PROFILES,
    RouteScore,
    ScoringProfile,
    get_profile,
    infractions_per_km,
    score_criteria,
    score_route,
    suite_stats,
)
from harness.records import Boxes, EgoState, InfractionEvent, Snapshot
from harness.route import Route
from harness.sense.static_map import LaneGeom, StaticMap

LB10 = PROFILES["leaderboard-1.0"]
L6 = PROFILES["longest6"]


def ev(kind: str, value: float = 1.0) -> InfractionEvent:
    return InfractionEvent(kind, 0.0, 0.0, 0.0, value=value)


def test_leaderboard_penalties() -> None:
    assert S.PENALTY_COLLISION_PEDESTRIAN == 0.50
    assert S.PENALTY_COLLISION_VEHICLE == 0.60
    assert S.PENALTY_COLLISION_STATIC == 0.65
    assert S.PENALTY_TRAFFIC_LIGHT == 0.70
    assert S.PENALTY_STOP == 0.80
    assert S.PENALTY_STOP_LONGEST6 == 1.00
    assert LB10.stop_infraction == 0.80 and L6.stop_infraction == 1.00


def test_ds_is_rc_times_is() -> None:
    # one vehicle collision: IS = 0.60; DS = 80 x 0.60 = 48
    score = score_route([ev("collisions_vehicle")], 80.0, 0.0, 400.0, 500.0, L6)
    assert score.is_ == pytest.approx(0.60)
    assert score.ds == pytest.approx(48.0)
    assert score.rc == 80.0


def test_is_is_penalty_product() -> None:
    # 0.50 (ped) x 0.60^2 (veh) x 0.65 (layout) x 0.70 (red) x 0.80 (stop, LB-1.0)
    #   = 0.5 x 0.36 x 0.65 x 0.7 x 0.8 = 0.06552; x (1 - 10 / 100) outside = 0.058968
    events = [
        ev(k)
        for k in (
            "collisions_pedestrian",
            "collisions_vehicle",
            "collisions_vehicle",
            "collisions_layout",
            "red_light",
            "stop_infraction",
        )
    ]
    score = score_route(events, 50.0, 10.0, 100.0, 200.0, LB10)
    assert score.is_ == pytest.approx(0.058968)
    assert score.ds == pytest.approx(50.0 * 0.058968)


def test_longest6_does_not_penalise_stop() -> None:
    l6 = score_route([ev("stop_infraction")], 100.0, 0.0, 100.0, 100.0, L6)
    lb = score_route([ev("stop_infraction")], 100.0, 0.0, 100.0, 100.0, LB10)
    assert l6.is_ == 1.0 and l6.counts["stop_infraction"] == 1  # recorded, not penalised
    assert lb.is_ == pytest.approx(0.80)


def test_outside_factor_is_metres_outside_over_metres_completed() -> None:
    # 25 m outside of 200 m completed: IS = 1 - 25 / 200 = 0.875, counted once
    score = score_route([ev("outside_route_lanes", 25.0)], 40.0, 25.0, 200.0, 500.0, L6)
    assert score.is_ == pytest.approx(0.875)
    assert score.counts["outside_route_lanes"] == 1
    assert score.outside_route_lanes_m == 25.0


def test_no_metres_completed_outside_factor_is_one() -> None:
    assert score_route([], 0.0, 0.0, 0.0, 100.0, L6).is_ == 1.0


def test_route_ending_infractions_are_not_penalised() -> None:
    events = [ev("route_dev"), ev("route_timeout"), ev("vehicle_blocked")]
    score = score_route(events, 30.0, 0.0, 30.0, 100.0, LB10)
    assert score.is_ == 1.0 and score.ds == pytest.approx(30.0)
    assert (score.counts["route_dev"], score.counts["route_timeout"]) == (1, 1)


def test_counts_cover_every_kind() -> None:
    score = score_route([], 100.0, 0.0, 100.0, 100.0, L6)
    assert tuple(score.counts) == ALL_INFRACTION_KINDS and not any(score.counts.values())
    assert ALL_INFRACTION_KINDS == INFRACTION_KINDS + (
        "min_speed_infractions", "yield_emergency_vehicle_infractions", "scenario_timeouts"
    )  # leaderboard-2.0 statistics_manager.py PENALTY_NAME_DICT adds these three


def test_km_driven_is_length_times_rc() -> None:
    assert score_route([], 40.0, 0.0, 480.0, 1200.0, L6).km_driven == pytest.approx(0.48)


def test_bad_inputs_rejected() -> None:
    with pytest.raises(ValueError, match="route completion"):
        score_route([], 101.0, 0.0, 1.0, 1.0, L6)
    with pytest.raises(ValueError, match="unknown infraction kind"):
        score_route([ev("speeding")], 50.0, 0.0, 1.0, 1.0, L6)
    with pytest.raises(ValueError, match="longest6"):
        get_profile("carla-2.0")
    with pytest.raises(ValueError, match="penalty"):
        ScoringProfile("bad", red_light=1.5)
    assert get_profile("leaderboard-1.0") is LB10


def _score(rc: float, length: float, counts: dict[str, int], outside_m: float = 0.0) -> RouteScore:
    full = dict.fromkeys(INFRACTION_KINDS, 0) | counts
    return RouteScore(1.0, rc, 1.0, full, outside_m, length, length / 1000.0 * rc / 100.0)


def test_per_km_pooled() -> None:
    # A: 1 km at RC 50 = 0.5 km, 1 vehicle hit, 20 m outside
    # B: 2 km at RC 75 = 1.5 km, 1 vehicle + 1 pedestrian hit, 1 timeout
    # pooled: Veh = 2 / 2.0 km = 1.0, Ped = 0.5, TO = 0.5, OR = 100 x 0.020 / 2.0 = 1.0
    # (a mean of per-route rates would give Veh = (2.0 + 0.667) / 2 = 1.33)
    a = _score(50.0, 1000.0, {"collisions_vehicle": 1, "outside_route_lanes": 1}, 20.0)
    b = _score(75.0, 2000.0, {"collisions_vehicle": 1, "collisions_pedestrian": 1, "route_timeout": 1})
    rates = infractions_per_km([a, b])
    assert list(rates) == ["Ped", "Veh", "Stat", "Red", "Stop", "OR", "Dev", "TO", "Block"]
    assert rates["Veh"] == pytest.approx(1.0)
    assert rates["Ped"] == pytest.approx(0.5)
    assert rates["TO"] == pytest.approx(0.5)
    assert rates["OR"] == pytest.approx(1.0)
    assert rates["Stat"] == rates["Red"] == rates["Stop"] == rates["Dev"] == rates["Block"] == 0.0


def test_per_km_nan_when_nothing_driven() -> None:
    rates = infractions_per_km([_score(0.0, 1000.0, {"vehicle_blocked": 1})])
    assert all(math.isnan(v) for v in rates.values())
    assert all(math.isnan(v) for v in infractions_per_km([]).values())


def test_suite_stats_mean_and_sample_std() -> None:
    mean, std = suite_stats([1.0, 2.0, 3.0, 4.0])
    assert mean == pytest.approx(2.5)
    assert std == pytest.approx(math.sqrt(5.0 / 3.0))  # Σ(x - 2.5)^2 = 5, / (4 - 1)
    assert suite_stats([7.0]) == (7.0, 0.0)
    assert all(math.isnan(v) for v in suite_stats([]))


def test_profiles_are_read_only() -> None:
    with pytest.raises(TypeError):
        PROFILES["mine"] = L6  # type: ignore[index]


def _one_lane_world() -> tuple[Route, StaticMap]:
    """Lane E0_0 (3.2 m wide) and a 300 m route along y = 0."""
    pts = np.stack([np.arange(301.0), np.zeros(301)], axis=1)  # [301, 2]
    lane = LaneGeom("E0_0", "E0", 0, pts[[0, -1]], 3.2, 13.9, "normal", True, False)
    static = StaticMap("toy.net.xml", (lane,), (), (), (), (0.0, -5.0, 300.0, 5.0))
    route = Route("r", 0, ("E0",), ("E0_0",), pts, np.zeros(301, np.int8), np.zeros(301, np.int32))
    return route, static


def _tick(t: float, x: float, y: float) -> Snapshot:
    e = Boxes.empty()
    return Snapshot(t, EgoState(x, y, 0.0, 5.0), "E0_0", None, e, e, e)


def test_score_criteria_uses_the_outside_lanes_denominator() -> None:
    # x = 0.5..20.5; off the lane (y = -4.6 > 1.6 + 1.3) up to x = 5.5: points 1..5 = 5 m
    # outside of 20 m passed: IS = 1 - 5 / 20 = 0.75, RC = 20 / 300
    route, static = _one_lane_world()
    ticks = [_tick(0.1 * k, 0.5 + k, -4.6 if k <= 5 else 0.0) for k in range(21)]
    crit = evaluate(route, static, ticks)
    score = score_criteria(crit, L6)
    assert crit.lane_metres_passed == pytest.approx(20.0) and crit.outside_m == pytest.approx(5.0)
    assert score.is_ == pytest.approx(1.0 - 5.0 / 20.0)
    assert score.rc == pytest.approx(100.0 * 20.0 / 300.0)
    assert score.km_driven == pytest.approx(0.3 * 20.0 / 300.0)
    assert score.counts["outside_route_lanes"] == 1


# ---------------------------------------------------------------- leaderboard-2.0 / 2.1

LB20 = PROFILES["leaderboard-2.0"]
LB21 = PROFILES["leaderboard-2.1"]


def test_leaderboard_2x_constants() -> None:
    # leaderboard-2.0 leaderboard/utils/statistics_manager.py PENALTY_VALUE_DICT / PENALTY_PERC_DICT (:21-37)
    assert (LB20.collision_pedestrian, LB20.collision_vehicle, LB20.collision_layout) == (0.5, 0.6, 0.65)
    assert (LB20.red_light, LB20.stop_infraction, LB20.scenario_timeout, LB20.yield_emergency) == (0.7, 0.8, 0.7, 0.7)
    assert S.PENALTY_MIN_SPEED_LB20 == 0.7 and S.ROUND_DIGITS_SCORE_LB2X == 6
    # leaderboard-2.1 statistics_manager.py PENALTY_VALUE_DICT (:21-31): weights
    assert (LB21.collision_pedestrian, LB21.collision_vehicle, LB21.collision_layout) == (1.0, 0.7, 0.6)
    assert (LB21.red_light, LB21.stop_infraction, LB21.scenario_timeout, LB21.yield_emergency) == (0.4, 0.25, 0.4, 0.4)
    assert LB21.min_speed == 0.4 and LB21.combine == "inverse-sum"


def test_leaderboard_2_0_product_by_hand() -> None:
    # ped 0.5 x veh 0.6 x stop 0.8 x scenario timeout 0.7 x min speed (1 - 0.3 x (1 - 0.9)) = 0.97
    #   = 0.16296; x (1 - 10 / 200) outside = 0.154812; DS = 80 x 0.154812 = 12.38496
    events = [ev("collisions_pedestrian"), ev("collisions_vehicle"), ev("stop_infraction"), ev("scenario_timeouts"),
              ev("min_speed_infractions", 90.0)]
    score = score_route(events, 80.0, 10.0, 200.0, 500.0, LB20)
    assert score.is_ == pytest.approx(0.154812, abs=1e-9)
    assert score.ds == pytest.approx(12.38496, abs=1e-9)
    assert score.counts["scenario_timeouts"] == 1 and score.counts["min_speed_infractions"] == 1


def test_leaderboard_2_1_inverse_sum_by_hand() -> None:
    # w = 1.0 (ped) + 0.7 (veh) + 0.25 (stop) + 0.4 (red) + 0.4 x (1 - 0.75) (min speed) = 2.45
    # IS = (1 - 10 / 200) / (1 + 2.45) = 0.95 / 3.45 = 0.275362...; rounded to 6 digits
    events = [ev("collisions_pedestrian"), ev("collisions_vehicle"), ev("stop_infraction"), ev("red_light"),
              ev("min_speed_infractions", 75.0)]
    score = score_route(events, 100.0, 10.0, 200.0, 500.0, LB21)
    assert score.is_ == round(0.95 / 3.45, 6)
    assert score.ds == round(100.0 * round(0.95 / 3.45, 6), 6)
    assert LB21.event_penalty(ev("red_light")) == 0.4  # infractions.csv: the weight
    assert LB21.event_penalty(ev("route_dev")) == 0.0
    assert LB20.event_penalty(ev("min_speed_infractions", 50.0)) == pytest.approx(0.85)


def test_leaderboard_1_0_scores_unchanged_by_the_2x_kinds() -> None:
    # the 2.x kinds are neutral in the 1.0 profiles, and the product keeps its per-kind order (bit-identical)
    events = [ev("collisions_vehicle"), ev("collisions_vehicle"), ev("red_light")]
    assert score_route(events, 90.0, 0.0, 1.0, 1.0, L6).is_ == 0.6**2 * 0.7
    assert score_route(events + [ev("scenario_timeouts")], 90.0, 0.0, 1.0, 1.0, LB10).is_ == 0.6**2 * 0.7


def test_inverse_sum_profiles_reject_negative_weights() -> None:
    with pytest.raises(ValueError, match="weight"):
        ScoringProfile("bad", red_light=-0.1, combine="inverse-sum")
    with pytest.raises(ValueError, match="combine"):
        ScoringProfile("bad", combine="max")
