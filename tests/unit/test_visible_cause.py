"""The visible-cause rule (harness/sense/visible_cause.py) on hand-made BEVs: what explains an expert stop."""

from __future__ import annotations

import numpy as np

from harness.sense.bev import CH, CHANNELS, ON, BevSpec, pose_to_pixel
from harness.sense.visible_cause import NO_CAUSE, find_visible_cause, visible_reach_m

SPEC = BevSpec()
STRAIGHT = np.stack([np.arange(0.0, 64.0), np.zeros(64)], axis=1)  # [64, 2] route ahead, ego frame [m]


def _bev() -> np.ndarray:
    return np.zeros((len(CHANNELS), SPEC.size_px, SPEC.size_px), dtype=np.uint8)


def _paint(bev: np.ndarray, channel: str, x0: float, x1: float, y0: float, y1: float) -> np.ndarray:
    """Set the pixels of ``channel`` whose centres lie in the ego-frame box [x0, x1] x [y0, y1] [m]."""
    c_lo, r_hi = pose_to_pixel(SPEC, x0, y1)
    c_hi, r_lo = pose_to_pixel(SPEC, x1, y0)
    r0, r1 = int(np.ceil(min(r_lo, r_hi))), int(np.floor(max(r_lo, r_hi)))
    c0, c1 = int(np.ceil(min(c_lo, c_hi))), int(np.floor(max(c_lo, c_hi)))
    bev[CH[channel], r0: r1 + 1, c0: c1 + 1] = ON
    return bev


def test_stop_behind_leader_in_corridor_has_visible_cause() -> None:
    bev = _paint(_bev(), "vehicles", 5.0, 10.0, -1.0, 1.0)  # a car 2.5 m beyond the front bumper
    cause = find_visible_cause(bev, SPEC, 0.0, STRAIGHT)
    assert cause.cause == "vehicle" and 4.5 < cause.distance_m < 5.5


def test_stop_for_pedestrian_outside_corridor_has_no_visible_cause() -> None:
    bev = _paint(_bev(), "pedestrians", 6.0, 6.5, 3.5, 4.0)  # on the kerb, 3.5 m left of the path
    assert find_visible_cause(bev, SPEC, 0.0, STRAIGHT).cause == NO_CAUSE


def test_stop_for_pedestrian_in_corridor_has_visible_cause() -> None:
    bev = _paint(_bev(), "pedestrians", 6.0, 6.5, -2.0, -1.5)
    assert find_visible_cause(bev, SPEC, 0.0, STRAIGHT).cause == "pedestrian"


def test_car_in_the_neighbouring_lane_is_no_cause() -> None:
    bev = _paint(_bev(), "vehicles", 3.0, 8.0, 2.15, 4.25)  # centre 3.2 m left, 2.1 m wide
    assert find_visible_cause(bev, SPEC, 0.0, STRAIGHT).cause == NO_CAUSE


def test_red_light_on_the_path_is_a_cause_and_a_green_one_is_not() -> None:
    green = _paint(_bev(), "tl_green", 3.0, 3.5, -1.7, 1.7)
    assert find_visible_cause(green, SPEC, 0.0, STRAIGHT).cause == NO_CAUSE
    red = _paint(_bev(), "tl_red", 3.0, 3.5, -1.7, 1.7)
    assert find_visible_cause(red, SPEC, 0.0, STRAIGHT).cause == "red_light"


def test_stop_sign_line_on_the_path_is_a_cause() -> None:
    bev = _paint(_bev(), "stop_lines", 3.0, 3.5, -1.7, 1.7)
    assert find_visible_cause(bev, SPEC, 0.0, STRAIGHT).cause == "stop_line"


def test_leader_beyond_the_standstill_reach_explains_only_a_fast_ego() -> None:
    bev = _paint(_bev(), "vehicles", 20.0, 25.0, -1.0, 1.0)
    assert visible_reach_m(0.0) < 20.0 < visible_reach_m(10.0)
    assert find_visible_cause(bev, SPEC, 0.0, STRAIGHT).cause == NO_CAUSE
    assert find_visible_cause(bev, SPEC, 10.0, STRAIGHT).cause == "vehicle"


def test_things_behind_the_ego_are_no_cause() -> None:
    bev = _paint(_bev(), "vehicles", -10.0, -5.0, -1.0, 1.0)
    assert find_visible_cause(bev, SPEC, 0.0, STRAIGHT).cause == NO_CAUSE


def _right_turn() -> np.ndarray:
    """Route ahead in the ego frame: 4 m straight, then a right turn of radius 6 m, then south. [P, 2]."""
    straight = np.stack([np.arange(0.0, 4.0), np.zeros(4)], axis=1)
    a = np.linspace(np.pi / 2, 0.0, 10)
    arc = np.stack([4.0 + 6.0 * np.cos(a), -6.0 + 6.0 * np.sin(a)], axis=1)
    south = np.stack([np.full(30, 10.0), -6.0 - np.arange(1.0, 31.0)], axis=1)
    return np.concatenate([straight, arc, south])


def test_corridor_follows_the_route_round_a_corner() -> None:
    beyond = _paint(_bev(), "pedestrians", 11.5, 12.0, -0.5, 0.5)  # straight ahead, off the turning path
    assert find_visible_cause(beyond, SPEC, 0.0, _right_turn()).cause == NO_CAUSE
    assert find_visible_cause(beyond, SPEC, 0.0, STRAIGHT).cause == "pedestrian"
    on_turn = _paint(_bev(), "pedestrians", 9.5, 10.0, -4.5, -4.0)  # on the road it turns into
    assert find_visible_cause(on_turn, SPEC, 0.0, _right_turn()).cause == "pedestrian"


def test_corridor_runs_through_the_ego_when_it_drives_the_neighbouring_lane() -> None:
    route_lane = STRAIGHT + np.array([0.0, 3.2])  # the route's points follow the lane to the ego's left
    leader = _paint(_bev(), "vehicles", 5.0, 10.0, -1.0, 1.0)  # in the ego's own lane
    assert find_visible_cause(leader, SPEC, 0.0, route_lane).cause == "vehicle"
    other = _paint(_bev(), "vehicles", 5.0, 10.0, 2.2, 4.2)  # in the route's lane, beside the ego's
    assert find_visible_cause(other, SPEC, 0.0, route_lane).cause == NO_CAUSE
