"""Tests of harness.report.score_attribution on hand-made route rows and infraction rows."""

from __future__ import annotations

import dataclasses
import math

import pytest

from harness.report.rows import InfractionRow, RouteRow
from harness.report.score_attribution import EVERYTHING, attribute_run, attribute_runs, event_class, summarise


def route(route_id: str = "r0", seed: int = 0, **over: object) -> RouteRow:
    """A completed, clean longest6 row; every other required field a zero of its type."""
    zero = {"int": 0, "float": 0.0, "str": ""}  # the annotations are strings (postponed evaluation)
    base: dict[str, object] = {f.name: zero[str(f.type)] for f in dataclasses.fields(RouteRow)
                               if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING}
    base |= {"route_id": route_id, "seed": seed, "scoring": "longest6", "termination": "completed",
             "DS": 100.0, "RC": 100.0, "IS": 1.0}
    return RouteRow(**(base | over))  # type: ignore[arg-type]


def hit(kind: str, actor: str, penalty: float, route_id: str = "r0", seed: int = 0) -> InfractionRow:
    return InfractionRow(route_id, seed, kind, 10.0, 0.0, 0.0, actor, "vehicle", penalty)


def test_collision_class_names_the_other_actors_origin() -> None:
    assert event_class(hit("collisions_vehicle", "bg_v12", 0.6)) == "collisions_vehicle:background"
    assert event_class(hit("collisions_pedestrian", "scn_ped_3", 0.5)) == "collisions_pedestrian:scripted_ped"
    assert event_class(hit("collisions_vehicle", "scn_lead_12", 0.6)) == "collisions_vehicle:scripted_lead"
    assert event_class(hit("collisions_layout", "pole_0082", 0.65)) == "collisions_layout:other"
    assert event_class(hit("red_light", "tls_7", 0.7)) == "red_light"


def test_forgiving_one_of_two_vehicle_classes_gives_back_its_factor_only() -> None:
    # IS = 0.6 (background car) × 0.5 (scripted pedestrian) = 0.3, RC 100
    run = attribute_run(route(DS=30.0, IS=0.3), [hit("collisions_vehicle", "bg_v1", 0.6),
                                                  hit("collisions_pedestrian", "scn_ped_1", 0.5)])
    assert run.cost("collisions_vehicle:background") == pytest.approx(50.0 - 30.0)
    assert run.cost("collisions_pedestrian:scripted_ped") == pytest.approx(60.0 - 30.0)
    assert run.cost(EVERYTHING) == pytest.approx(70.0)
    assert run.cost("red_light") == 0.0  # a class the run does not have costs nothing


def test_two_hits_of_one_class_are_forgiven_together_and_cost_more_than_twice_one() -> None:
    run = attribute_run(route(DS=36.0, IS=0.36), [hit("collisions_vehicle", "bg_v1", 0.6),
                                                  hit("collisions_vehicle", "bg_v2", 0.6)])
    assert run.events["collisions_vehicle:background"] == 2
    assert run.cost("collisions_vehicle:background") == pytest.approx(64.0)


def test_outside_lanes_is_the_residual_factor_after_the_events() -> None:
    # IS = 0.6 × (1 − 10 m / 100 m) = 0.54
    run = attribute_run(route(DS=54.0, IS=0.54), [hit("collisions_vehicle", "bg_v1", 0.6),
                                                  InfractionRow("r0", 0, "outside_route_lanes", 5.0, 0, 0, "", "", 1.0,
                                                                10.0)])
    assert run.cost("outside_route_lanes") == pytest.approx(60.0 - 54.0)
    assert run.cost("collisions_vehicle:background") == pytest.approx(90.0 - 54.0)


def test_a_blocked_run_costs_the_rest_of_its_route_at_its_own_is() -> None:
    run = attribute_run(route(DS=40.0, RC=50.0, IS=0.8, termination="vehicle_blocked"),
                        [hit("stop_infraction", "stop_1", 0.8), hit("vehicle_blocked", "", 1.0)])
    assert run.cost("incomplete:vehicle_blocked") == pytest.approx(80.0 - 40.0)
    assert run.cost("stop_infraction") == pytest.approx(50.0 - 40.0)
    assert "vehicle_blocked" not in run.events  # a penalty-free event is no class of its own


def test_a_forgiven_class_never_scores_above_100() -> None:
    run = attribute_run(route(DS=60.0, IS=0.6), [hit("collisions_vehicle", "bg_v1", 0.5)])  # inconsistent on purpose
    assert run.forgiven_ds["collisions_vehicle:background"] == 100.0


def test_inverse_sum_dialect_is_refused_with_the_run_named() -> None:
    with pytest.raises(ValueError, match="r0 seed 0.*leaderboard-2.1"):
        attribute_run(route(scoring="leaderboard-2.1"), [])


def test_events_of_another_run_are_refused() -> None:
    with pytest.raises(ValueError, match="r1 seed 0"):
        attribute_run(route(), [hit("red_light", "tls", 0.7, route_id="r1")])


def test_summary_means_over_all_runs_costliest_first_everything_last() -> None:
    rows = [route("r0", DS=60.0, IS=0.6), route("r1"), route("r2", DS=35.0, IS=0.35)]
    events = [hit("collisions_vehicle", "bg_v1", 0.6, "r0"), hit("red_light", "tls", 0.7, "r2"),
              hit("collisions_pedestrian", "bg_p1", 0.5, "r2")]
    table = summarise(attribute_runs(rows, events))
    assert [c.cls for c in table] == ["collisions_vehicle:background", "collisions_pedestrian:background",
                                      "red_light", EVERYTHING]
    by = {c.cls: c for c in table}
    assert by["collisions_vehicle:background"].mean_cost == pytest.approx(40.0 / 3)
    assert by["collisions_pedestrian:background"].mean_cost == pytest.approx(35.0 / 3)
    assert by["red_light"].mean_cost == pytest.approx(15.0 / 3)
    assert by["red_light"].runs_with == 1 and by["red_light"].events_per_run == pytest.approx(1 / 3)
    assert by[EVERYTHING].mean_cost == pytest.approx((40.0 + 0.0 + 65.0) / 3)
    assert not math.isnan(by[EVERYTHING].events_per_run)
