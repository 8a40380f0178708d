"""Leaderboard-2.0's MinimumSpeedRouteTest and ScenarioTimeout(Test) on hand-made ticks, and how the 2.x rules
put them (and the paused blocked test) into Criteria (harness.metrics.min_speed, harness.metrics.criteria)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from harness.metrics import min_speed as MS
from harness.metrics.criteria import Criteria, rules_for
from harness.metrics.min_speed import MinimumSpeed, ScenarioTimeouts, ScenarioWindow, scenario_windows
from harness.metrics.scoring import PROFILES, score_route
from harness.records import Boxes, EgoState, InfractionEvent, Snapshot
from tests.unit.test_criteria import MAP, toy_route

ACCUM = np.arange(101, dtype=np.float64)  # a 100 m route of 1 m points: 4 checkpoints of 25 m


def traffic(*speeds: float, prefix: str = "bg_v") -> Boxes:
    n = len(speeds)
    return Boxes(tuple(f"{prefix}{i}" for i in range(n)), np.zeros((n, 2)), np.zeros(n), np.full(n, 4.5),
                 np.full(n, 1.8), np.array(speeds, dtype=np.float64))


def tick(t: float, ego_speed: float, vehicles: Boxes | None = None, x: float = 0.0) -> Snapshot:
    return Snapshot(t, EgoState(x, 0.0, 0.0, ego_speed), "E0_0", None, vehicles or Boxes.empty(), Boxes.empty(),
                    Boxes.empty())


def test_constants_are_leaderboard_2_0s() -> None:
    # SR leaderboard-2.0 atomic_criteria.py MinimumSpeedRouteTest: RATIO = 1, success_value = 100, round(.., 2),
    # terminate: > 0.95; LB-2.0 route_scenario.py checkpoints=4; Bench2Drive route_scenario.py checkpoints=20
    assert (MS.MIN_SPEED_RATIO, MS.MIN_SPEED_SUCCESS_PCT, MS.MIN_SPEED_ROUND) == (1.0, 100.0, 2)
    assert (MS.MIN_SPEED_FINAL_FRACTION, MS.MIN_SPEED_CHECKPOINTS_LB20, MS.MIN_SPEED_CHECKPOINTS_B2D) == (0.95, 4, 20)
    # SR leaderboard-2.0 srunner/scenarios/route_obstacles.py ParkedObstacle: _scenario_timeout, _end_distance
    assert (MS.SCENARIO_TIMEOUT_S, MS.SCENARIO_END_DISTANCE_M) == (240.0, 50.0)


def test_checkpoint_value_is_ego_mean_over_traffic_mean() -> None:
    ms = MinimumSpeed(ACCUM, 4)
    closed: list[float] = []
    for k in range(27):  # index k: the checkpoint closes at index 26 (26 m - 0 > 25 m)
        closed += ms.update(tick(0.05 * k, 5.0, traffic(8.0, 12.0)), k)
    # ticks 0..25 were accumulated before the close: 5 / mean(8, 12) = 50 %; tick 26's speeds start the next one
    assert closed == [50.0] and ms.values == [50.0]
    assert ms.closed_at[0][0] == pytest.approx(1.3)


def test_frames_without_traffic_are_skipped_and_no_data_is_100() -> None:
    ms = MinimumSpeed(ACCUM, 4, is_reference=lambda vid: vid.startswith("bg_v"))
    for k in range(13):
        ms.update(tick(0.05 * k, 3.0, traffic(6.0)), k)  # 3 / 6
    for k in range(13, 27):
        ms.update(tick(0.05 * k, 30.0, traffic(1.0, prefix="scn_")), k)  # a scenario car is not background
    assert ms.values == [50.0]
    for k in range(27, 53):
        ms.update(tick(0.05 * k, 5.0), k)  # nobody around: 100
    assert ms.values == [50.0, 100.0]
    for k in range(53, 79):
        ms.update(tick(0.05 * k, 5.0, traffic(0.0, 0.0)), k)  # traffic standing: mean 0 -> 100
    assert ms.values == [50.0, 100.0, 100.0]


def test_rounding_to_two_digits_and_actual_value() -> None:
    ms = MinimumSpeed(ACCUM, 4)
    for k in range(27):
        ms.update(tick(0.05 * k, 1.0, traffic(3.0)), k)  # 33.333..%
    assert ms.values == [33.33]
    assert ms.actual_value == 33.33
    assert MinimumSpeed(ACCUM, 4).actual_value == 100.0  # no checkpoint: the criterion's initial 100


def test_last_checkpoint_only_past_95_percent() -> None:
    ms = MinimumSpeed(ACCUM, 4)
    for k in range(96):
        ms.update(tick(0.05 * k, 2.0, traffic(4.0)), k)
    assert ms.values == [50.0, 50.0, 50.0]  # closed at 26, 52, 78 m
    assert ms.finish(tick(5.0, 2.0)) == [] and ms.values == [50.0] * 3  # index 95: 0.95 is not > 0.95
    ms2 = MinimumSpeed(ACCUM, 4)
    for k in range(97):
        ms2.update(tick(0.05 * k, 2.0, traffic(4.0)), k)
    assert ms2.finish(tick(5.0, 2.0)) == [50.0] and ms2.finish(None) == []  # once


def test_min_speed_penalty_2_0_product_and_2_1_weights() -> None:
    events = [MS.min_speed_event(50.0, 1.0, 0.0, 0.0), MS.min_speed_event(80.0, 2.0, 0.0, 0.0)]
    # 2.0: (1 - 0.3 * 0.5) * (1 - 0.3 * 0.2) = 0.85 * 0.94 = 0.799
    s20 = score_route(events, 100.0, 0.0, 100.0, 100.0, PROFILES["leaderboard-2.0"])
    assert s20.is_ == pytest.approx(0.799) and s20.counts["min_speed_infractions"] == 2
    # 2.1: 1 / (1 + 0.4 * 0.5 + 0.4 * 0.2) = 1 / 1.28 = 0.78125
    assert score_route(events, 100.0, 0.0, 100.0, 100.0, PROFILES["leaderboard-2.1"]).is_ == pytest.approx(0.78125)
    # recorded, not penalised, by the 1.0 dialects
    assert score_route(events, 100.0, 0.0, 100.0, 100.0, PROFILES["longest6"]).is_ == 1.0


def _slow_route_ticks(n: int = 130) -> list[Snapshot]:
    """The toy route from x = 0, the ego at 2 m/s among 4 m/s traffic, 1 m per tick."""
    return [tick(0.5 * k, 2.0, traffic(4.0), x=float(k)) for k in range(n)]


def test_criteria_emit_min_speed_events_under_2x_rules_only() -> None:
    route = toy_route(120.0)  # 4 checkpoints of 30 m
    c10 = Criteria(route, MAP)
    c20 = Criteria(route, MAP, rules_for("leaderboard-2.0"))
    for snap in _slow_route_ticks():
        c10.update(snap)
        c20.update(snap)
    c10.finish()
    c20.finish()
    assert c10.min_speed.values == c20.min_speed.values == [50.0, 50.0, 50.0, 50.0]
    assert [e.kind for e in c10.events if e.kind == "min_speed_infractions"] == []
    speed = [e for e in c20.events if e.kind == "min_speed_infractions"]
    assert [e.value for e in speed] == [50.0] * 4
    # Bench2Drive's 20 checkpoints of 6 m close only when > 6 m were passed, i.e. every 7 points (7, 14, ...,
    # 119 = the completing tick): 17, plus the final one at finish. As upstream, not 20.
    assert len(c20.b2d_min_speed.values) == 18


def test_scenario_timeout_after_240s_in_its_window() -> None:
    sc = ScenarioTimeouts([ScenarioWindow("parked_obstacle@30", 10.0, 60.0)])
    assert sc.update(tick(0.0, 0.0), 5.0) == [] and not sc.blocked_paused
    assert sc.update(tick(1.0, 0.0), 10.0) == [] and sc.blocked_paused and sc.switched  # started at t = 1
    assert sc.update(tick(241.0, 0.0), 30.0) == []  # 240 s: not > 240
    (event,) = sc.update(tick(241.05, 0.0), 30.0)
    assert (event.kind, event.actor_id, event.actor_type) == ("scenario_timeouts", "parked_obstacle@30", "scenario")
    assert not sc.blocked_paused and sc.switched
    assert sc.update(tick(500.0, 0.0), 30.0) == []  # once


def test_scenario_passed_in_time_has_no_timeout() -> None:
    sc = ScenarioTimeouts([ScenarioWindow("parked_obstacle@30", 10.0, 60.0)])
    sc.update(tick(0.0, 5.0), 10.0)
    assert sc.update(tick(20.0, 5.0), 60.0) == [] and not sc.blocked_paused  # the ego reached its end
    assert sc.update(tick(400.0, 5.0), 80.0) == []


def test_scenario_windows_only_for_route_blocking_scenarios() -> None:
    windows = scenario_windows([("lead_brake", 100.0), ("parked_obstacle", 250.0)], {"parked_obstacle": 80.0})
    assert windows == (ScenarioWindow("parked_obstacle@250", 170.0, 300.0),)


def test_blocked_test_is_off_in_a_scenario_window_under_2x_rules() -> None:
    route = toy_route(600.0)  # route timeout int(0.8 * 600 + 5) = 485 s
    windows = [ScenarioWindow("parked_obstacle@30", 0.0, 80.0)]
    ticks = [tick(0.0, 1.0, x=5.0)] + [tick(float(t), 0.0, x=5.0) for t in range(1, 430)]

    def run(dialect: str) -> Criteria:
        crit = Criteria(route, MAP, rules_for(dialect), windows)
        for s in ticks:
            crit.update(s)
            if crit.termination:
                break
        return crit

    c10 = run("leaderboard-1.0")  # no scenario timeouts: blocked once 180 s have passed
    assert c10.termination == "vehicle_blocked" and [e.kind for e in c10.events] == ["vehicle_blocked"]
    assert c10.events[0].t == 181.0
    c20 = run("leaderboard-2.0")  # paused for the scenario; its timeout at 241 s restarts the blocked clock
    assert [(e.kind, e.t) for e in c20.events] == [("scenario_timeouts", 241.0), ("vehicle_blocked", 422.0)]
    assert c20.termination == "vehicle_blocked"


def test_scenario_timeout_penalty() -> None:
    ev = InfractionEvent("scenario_timeouts", 0.0, 0.0, 0.0)
    assert score_route([ev], 100.0, 0.0, 1.0, 1.0, PROFILES["leaderboard-2.0"]).is_ == pytest.approx(0.7)
    assert score_route([ev], 100.0, 0.0, 1.0, 1.0, PROFILES["leaderboard-2.1"]).is_ == pytest.approx(1 / 1.4)
    assert math.isclose(PROFILES["leaderboard-2.0"].event_penalty(ev), 0.7)
