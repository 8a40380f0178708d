"""The autopilot's privileged guard: what SUMO's driver model does not perceive stops it."""

from __future__ import annotations

import math

import numpy as np

from harness.records import Boxes, EgoState
from harness.sumo.guard import autopilot_hazard

EGO = EgoState(0.0, 0.0, 0.0, 12.0)  # heading east at 12 m/s


def boxes(ids: tuple[str, ...], xy: list[tuple[float, float]], yaw: list[float], speed: list[float],
          size: float = 4.5) -> Boxes:
    n = len(ids)
    return Boxes(ids, np.array(xy, float), np.array(yaw, float), np.full(n, size), np.full(n, 1.9), np.array(speed, float))


def test_red_light_runner_on_a_collision_course_stops_the_autopilot() -> None:
    # the runner comes from the right (south), 30 m ahead and 30 m to the side, at 12 m/s: both
    # reach (30, 0) in 2.5 s
    runner = boxes(("scn_runner_1",), [(30.0, -30.0)], [math.pi / 2], [12.0])
    assert autopilot_hazard(EGO, Boxes.empty(), {"scn_runner_1"}, Boxes.empty(), runner)


def test_runner_that_passes_well_ahead_does_not_stop_it() -> None:
    runner = boxes(("scn_runner_1",), [(30.0, -5.0)], [math.pi / 2], [12.0])  # crosses 2 s before the ego arrives
    assert not autopilot_hazard(EGO, Boxes.empty(), {"scn_runner_1"}, Boxes.empty(), runner)


def test_background_car_on_a_collision_course_stops_it_like_a_scripted_runner() -> None:
    car = boxes(("bg_v1",), [(30.0, -30.0)], [math.pi / 2], [12.0])  # one rule per kind (issue 13)
    assert autopilot_hazard(EGO, Boxes.empty(), set(), Boxes.empty(), car)


def test_pedestrian_in_the_corridor_close_ahead_stops_it() -> None:
    ped = boxes(("bg_p1",), [(6.0, 0.5)], [0.0], [1.0], size=0.5)
    assert autopilot_hazard(EGO, ped, set(), Boxes.empty())
    far_side = boxes(("bg_p1",), [(6.0, 4.0)], [0.0], [1.0], size=0.5)
    assert not autopilot_hazard(EGO, far_side, set(), Boxes.empty())


def test_kerb_side_obstacle_only_stops_it_when_it_overlaps_the_corridor() -> None:
    beside = boxes(("parked",), [(15.0, -2.3)], [0.0], [0.0])  # 2.3 m right: 0.3 m clearance
    assert not autopilot_hazard(EGO, Boxes.empty(), set(), beside)
    blocking = boxes(("parked",), [(15.0, -1.5)], [0.0], [0.0])
    assert autopilot_hazard(EGO, Boxes.empty(), set(), blocking)


def _right_turn_path() -> np.ndarray:
    """Route ahead of EGO: 8 m east, then a right turn of radius 6 m, then south. [P, 2] at ~1 m."""
    straight = np.stack([np.arange(0.0, 8.0), np.zeros(8)], axis=1)
    a = np.linspace(np.pi / 2, 0.0, 10)  # quarter circle round (8, -6)
    arc = np.stack([8.0 + 6.0 * np.cos(a), -6.0 + 6.0 * np.sin(a)], axis=1)
    south = np.stack([np.full(30, 14.0), -6.0 - np.arange(1.0, 31.0)], axis=1)
    return np.concatenate([straight, arc, south])


def test_turning_autopilot_ignores_a_pedestrian_standing_straight_ahead_beyond_the_corner() -> None:
    # the pedestrian waits on the corner 12 m straight ahead, 3.1 m outside the route's right turn
    ped = boxes(("bg_p1",), [(12.0, 2.2)], [0.0], [0.0], size=0.5)
    slow = EgoState(0.0, 0.0, 0.0, 3.0)
    assert autopilot_hazard(slow, ped, set(), Boxes.empty())  # a straight corridor would stop it
    assert not autopilot_hazard(slow, ped, set(), Boxes.empty(), path=_right_turn_path())


def test_turning_autopilot_stops_for_a_pedestrian_on_the_road_it_turns_into() -> None:
    ped = boxes(("bg_p1",), [(13.2, -3.0)], [0.0], [0.0], size=0.5)  # in the turn, 14.3 m along the route
    ego = EgoState(0.0, 0.0, 0.0, 6.0)  # reach 2.45 + 9 + 3.6 = 15.05 m
    assert not autopilot_hazard(ego, ped, set(), Boxes.empty())  # 3 m right of a straight corridor
    assert autopilot_hazard(ego, ped, set(), Boxes.empty(), path=_right_turn_path())
