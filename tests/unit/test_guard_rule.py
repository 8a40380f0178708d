"""One guard rule per kind of actor (issue 13): scripted or background, the same answer; and every guard
stop is explained by the BEV the renderer draws (harness/sense/visible_cause.py)."""

from __future__ import annotations

import numpy as np
import pytest

from harness.geometry import world_to_ego
from harness.records import Boxes, EgoState, Snapshot
from harness.sense.bev import BevRenderer, BevSpec
from harness.sense.static_map import LaneGeom, StaticMap
from harness.sense.visible_cause import find_visible_cause
from harness.sumo.guard import PED_MARGIN_M, autopilot_hazard

PATH = np.stack([np.arange(0.0, 61.0), np.zeros(61)], axis=1)  # [61, 2] route ahead of an ego at the origin [m]
PED_SIZE = (0.215, 0.478)  # [m] SUMO's pedestrian length, width


def _boxes(ids: tuple[str, ...], xy: list[tuple[float, float]], yaw: float = 0.0, speed: float = 0.0,
           size: tuple[float, float] = (4.9, 2.0)) -> Boxes:
    n = len(ids)
    return Boxes(ids, np.array(xy, float).reshape(n, 2), np.full(n, yaw), np.full(n, size[0]), np.full(n, size[1]),
                 np.full(n, speed))


def _ped(pid: str, x: float, y: float) -> Boxes:
    return _boxes((pid,), [(x, y)], size=PED_SIZE)


@pytest.mark.parametrize("x, y", [(6.0, 0.0), (6.0, 1.9), (6.0, 2.5), (11.0, 0.0), (30.0, 3.0), (40.0, 0.5)])
def test_scripted_and_background_pedestrians_get_the_same_answer(x: float, y: float) -> None:
    ego = EgoState(0.0, 0.0, 0.0, 5.0)
    scripted = autopilot_hazard(ego, _ped("scn_ped_1", x, y), {"scn_ped_1"}, Boxes.empty(), path=PATH)
    background = autopilot_hazard(ego, _ped("bg_p1", x, y), set(), Boxes.empty(), path=PATH)
    assert scripted == background


def test_scripted_pedestrian_far_ahead_beside_the_path_no_longer_stops_the_autopilot() -> None:
    # the old rule held the ego for any scripted pedestrian <= 45 m ahead and < 5 m to the side
    ego = EgoState(0.0, 0.0, 0.0, 5.0)
    assert not autopilot_hazard(ego, _ped("scn_ped_1", 30.0, 3.0), {"scn_ped_1"}, Boxes.empty(), path=PATH)


def test_pedestrian_reach_grows_with_speed() -> None:
    ped = _ped("bg_p1", 20.0, 0.0)
    assert not autopilot_hazard(EgoState(0.0, 0.0, 0.0, 0.0), ped, set(), Boxes.empty(), path=PATH)
    assert autopilot_hazard(EgoState(0.0, 0.0, 0.0, 10.0), ped, set(), Boxes.empty(), path=PATH)
    near = _ped("bg_p1", 2.45 + PED_MARGIN_M - 0.5, 0.0)
    assert autopilot_hazard(EgoState(0.0, 0.0, 0.0, 0.0), near, set(), Boxes.empty(), path=PATH)


def test_leader_at_the_egos_speed_does_not_trip_the_guard() -> None:
    ego = EgoState(0.0, 0.0, 0.0, 10.0)
    leader = _boxes(("bg_v1",), [(2.45 + 12.0 + 2.45, 0.0)], speed=10.0)  # 12 m gap, same speed
    assert not autopilot_hazard(ego, Boxes.empty(), set(), Boxes.empty(), leader, PATH)


def test_stopped_car_in_the_path_stops_a_fast_ego_scripted_or_not() -> None:
    ego = EgoState(0.0, 0.0, 0.0, 10.0)
    for vid, scripted in (("bg_v1", set()), ("scn_cross_1", {"scn_cross_1"})):
        car = _boxes((vid,), [(16.0, 0.0)], yaw=np.pi / 2)  # across the lane, 12.5 m ahead of the bumper
        assert autopilot_hazard(ego, Boxes.empty(), scripted, Boxes.empty(), car, PATH)


def test_oncoming_car_in_the_neighbouring_lane_does_not_trip_the_guard() -> None:
    ego = EgoState(0.0, 0.0, 0.0, 10.0)
    oncoming = _boxes(("bg_v1",), [(25.0, 3.2)], yaw=np.pi, speed=10.0)
    assert not autopilot_hazard(ego, Boxes.empty(), set(), Boxes.empty(), oncoming, PATH)


def test_pedestrian_inside_a_junction_still_stops_the_ego() -> None:
    ego = EgoState(0.0, 0.0, 0.0, 5.0)
    assert autopilot_hazard(ego, _ped("bg_p1", 8.0, 0.5), set(), Boxes.empty(), path=PATH, in_junction=True)


def test_inside_a_junction_a_pedestrian_waiting_at_the_kerb_beside_the_path_does_not_stop_it() -> None:
    # town05_like_02 seed 0: inside the junction a pedestrian standing 1.4-1.5 m from the path's centreline
    # (0.1-0.2 m beyond touching the ego's box, 1.05 + 0.24 m) braked the ego to a stop on the crossing,
    # where another pedestrian walked into it; before the junction the wider margin still holds the ego
    ego = EgoState(0.0, 0.0, 0.0, 7.0)
    kerb = _ped("bg_p1", 10.0, -1.45)
    assert not autopilot_hazard(ego, kerb, set(), Boxes.empty(), path=PATH, in_junction=True)
    assert autopilot_hazard(ego, kerb, set(), Boxes.empty(), path=PATH)
    walking = Boxes(("bg_p1",), np.array([[10.0, -1.45]]), np.array([np.pi / 2]), np.array([PED_SIZE[0]]),
                    np.array([PED_SIZE[1]]), np.array([1.3]))  # steps out towards the path
    assert autopilot_hazard(ego, walking, set(), Boxes.empty(), path=PATH, in_junction=True)


def test_approaching_a_junction_the_pedestrian_reach_covers_it() -> None:
    # stop at the stop line, not on the crossing, for a pedestrian on the junction's far side
    ego = EgoState(0.0, 0.0, 0.0, 0.0)  # standstill reach 2.45 + 9 m; visible reach 2.45 + 10 m
    far = _ped("bg_p1", 12.2, 0.0)
    assert not autopilot_hazard(ego, far, set(), Boxes.empty(), path=PATH)
    assert autopilot_hazard(ego, far, set(), Boxes.empty(), path=PATH, junction_end_m=20.0)
    assert not autopilot_hazard(ego, far, set(), Boxes.empty(), path=PATH, junction_end_m=5.0)


def _map() -> StaticMap:
    lanes = (LaneGeom("e_0", "e", 0, np.array([(-100.0, 0.0), (100.0, 0.0)]), 3.2, 13.9, "normal", True, False),)
    return StaticMap("toy.net.xml", lanes, (), (), (), (-100.0, -10.0, 100.0, 10.0))


@pytest.mark.parametrize("speed", [0.0, 8.0])
def test_every_guard_stop_for_a_standing_actor_is_visible_in_the_bev(speed: float) -> None:
    renderer = BevRenderer(_map(), BevSpec())
    ego = EgoState(0.0, 0.0, 0.0, speed)
    checked = 0
    for x in np.arange(-2.0, 36.0, 1.3):
        for y in np.arange(-3.5, 3.6, 0.35):
            for kind in ("pedestrian", "obstacle", "vehicle"):
                box = _ped("bg_p1", x, y) if kind == "pedestrian" else _boxes(("o1",), [(x, y)], size=(4.0, 1.8))
                peds, obst, veh = ((box, Boxes.empty(), Boxes.empty()) if kind == "pedestrian" else
                                   (Boxes.empty(), box, Boxes.empty()) if kind == "obstacle" else
                                   (Boxes.empty(), Boxes.empty(), box))
                if not autopilot_hazard(ego, peds, set(), obst, veh, PATH):
                    continue
                snap = Snapshot(t=1.0, ego=ego, ego_lane="e_0", link_ahead=None, vehicles=veh, pedestrians=peds,
                                obstacles=obst, tls_states={}, sumo_collisions=())
                bev = renderer.render(snap, PATH)
                route_ego = world_to_ego(PATH, ego.x, ego.y, ego.yaw)
                assert find_visible_cause(bev, renderer.spec, speed, route_ego).visible, (kind, x, y)
                checked += 1
    assert checked > 50
