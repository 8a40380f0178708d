"""The guard's crossing rule and the obstacle test the world asks of the lane beside the ego (pure numpy)."""

from __future__ import annotations

import numpy as np

from harness.records import Boxes, EgoState
from harness.sumo.guard import autopilot_hazard, obstacles_in_path

CROSSING = (np.array([[15.0, -7.0], [15.0, 7.0]]), 4.0)  # kerb to kerb across the road 15 m ahead, 4 m wide


def ped(x: float, y: float, yaw: float = 0.0, speed: float = 0.0) -> Boxes:
    return Boxes(("bg_p1",), np.array([[x, y]]), np.array([yaw]), np.array([0.215]), np.array([0.478]),
                 np.array([speed]))


def test_pedestrian_on_a_crossing_ahead_stops_the_ego_before_it() -> None:
    ego = EgoState(0.0, 0.0, 0.0, 5.0)  # pedestrian reach 2.45 + 9 + 3.1 = 14.6 m; the crossing's entry at 13 m
    far_half = ped(15.0, 5.0)  # on the crossing, 5 m left of the path: outside the pedestrian rule's width
    assert not autopilot_hazard(ego, far_half, set(), Boxes.empty())
    assert autopilot_hazard(ego, far_half, set(), Boxes.empty(), crossings=[CROSSING])


def test_a_crossing_the_bumper_is_already_on_is_left_to_the_pedestrian_rule() -> None:
    on_it = EgoState(11.0, 0.0, 0.0, 2.0)  # front bumper at 13.45 m, past the entry at 13 m
    assert not autopilot_hazard(on_it, ped(15.0, 5.0), set(), Boxes.empty(), crossings=[CROSSING])


def test_pedestrian_waiting_at_the_kerb_does_not_stop_it_until_it_walks_on() -> None:
    ego = EgoState(0.0, 0.0, 0.0, 5.0)
    waiting = ped(15.0, 7.5)  # on the pavement beyond the crossing's end, standing
    assert not autopilot_hazard(ego, waiting, set(), Boxes.empty(), crossings=[CROSSING])
    stepping_on = ped(15.0, 7.5, yaw=-np.pi / 2, speed=1.4)  # walks onto it within the 2 s prediction
    assert autopilot_hazard(ego, stepping_on, set(), Boxes.empty(), crossings=[CROSSING])


def test_the_lane_beside_a_protruding_obstacle_is_free() -> None:
    parked = Boxes(("scn_parked_1",), np.array([[20.0, -1.6]]), np.array([0.0]), np.array([4.5]), np.array([1.9]),
                   np.zeros(1))
    path = np.stack([np.arange(0.0, 60.0), np.zeros(60)], axis=1)  # the route ahead along the ego's lane
    assert obstacles_in_path(EgoState(0.0, 0.0, 0.0, 8.0), parked, path, 45.0).all()  # in the ego's lane
    assert not obstacles_in_path(EgoState(0.0, 3.2, 0.0, 8.0), parked, path, 45.0).any()  # the lane to its left
