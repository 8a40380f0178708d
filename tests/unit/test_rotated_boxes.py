"""Oriented boxes at yaws other than 0: harness.geometry's corners and separating-axis test, and the
collision rule (harness.metrics.collisions) through Criteria.

Box A, used throughout: 4 m x 2 m centred at the origin, heading east (x in ±2, y in ±1).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely

from harness.geometry import box_corners, boxes_overlap
from harness.metrics import collisions as CO
from harness.metrics.criteria import Criteria
from harness.records import Boxes, EgoState, Snapshot
from harness.route import Route
from harness.sense.static_map import LaneGeom, StaticMap

SQRT2 = math.sqrt(2.0)


def corners(x: float, y: float, yaw_deg: float, length: float, width: float) -> np.ndarray:
    """float [4, 2] corners of one box (yaw in degrees)."""
    return box_corners(np.array([[x, y]]), np.array([math.radians(yaw_deg)]), np.array([length]),
                       np.array([width]))[0]


A = corners(0.0, 0.0, 0.0, 4.0, 2.0)


def overlap(a: np.ndarray, b: np.ndarray) -> bool:
    (hit,) = boxes_overlap(a, b[None])
    return bool(hit)


def aabb_overlap(a: np.ndarray, b: np.ndarray) -> bool:
    return bool((a.min(0) <= b.max(0)).all() and (b.min(0) <= a.max(0)).all())


# ---------------------------------------------------------------- corners


def test_corners_at_90_degrees_are_counter_clockwise_from_front_left() -> None:
    # heading north: the front is +y, the left is -x
    np.testing.assert_allclose(corners(10.0, 20.0, 90.0, 4.0, 2.0),
                               [[9.0, 22.0], [9.0, 18.0], [11.0, 18.0], [11.0, 22.0]], atol=1e-12)


def test_corners_at_30_degrees_by_hand() -> None:
    c, s = math.cos(math.radians(30.0)), math.sin(math.radians(30.0))
    front, left = 2.0 * np.array([c, s]), 1.0 * np.array([-s, c])  # half length / width along each axis
    want = [front + left, -front + left, -front - left, front - left]
    np.testing.assert_allclose(corners(0.0, 0.0, 30.0, 4.0, 2.0), want, atol=1e-12)


@pytest.mark.parametrize("yaw_deg", [0.0, 30.0, 45.0, 90.0, 135.0, -60.0, 180.0])
def test_ego_corners_of_the_collision_rule_are_box_corners(yaw_deg: float) -> None:
    ego = EgoState(3.0, -4.0, math.radians(yaw_deg), 0.0)
    want = corners(3.0, -4.0, yaw_deg, ego.length, ego.width)
    np.testing.assert_allclose(CO._ego_corners(ego), want, atol=1e-12)


# ---------------------------------------------------------------- separating axes


def test_45_degree_square_clear_of_a_corner_though_the_bounding_boxes_overlap() -> None:
    # a 2 m square turned 45° (a diamond, half-diagonal √2) up and right of A's corner (2, 1): along the
    # diamond's axis (1, 1)/√2 A reaches 3/√2 = 2.121 m, the diamond starts at (3.3 + 1.3)/√2 − 1 = 2.253 m
    b = corners(3.3, 1.3, 45.0, 2.0, 2.0)
    assert aabb_overlap(A, b), "the axis-aligned bounds do overlap"
    assert not overlap(A, b), "0.13 m apart along the diagonal"
    closer = corners(3.3 - 0.2 / SQRT2, 1.3 - 0.2 / SQRT2, 45.0, 2.0, 2.0)  # 0.2 m nearer along the diagonal
    assert overlap(A, closer)


@pytest.mark.parametrize("yaw_deg, centre", [(90.0, (0.0, 3.5)), (30.0, (3.5, 2.0))])
def test_thin_box_overlaps_only_when_drawn_with_its_yaw(yaw_deg: float, centre: tuple[float, float]) -> None:
    # a 6 m x 0.5 m pole whose rear end reaches into A: turned, it touches; laid east (yaw 0) it would not
    b = corners(*centre, yaw_deg, 6.0, 0.5)
    assert overlap(A, b)
    assert not overlap(A, corners(*centre, 0.0, 6.0, 0.5))


def test_side_by_side_boxes_at_90_degrees_are_apart_by_their_widths_not_their_lengths() -> None:
    a = corners(0.0, 0.0, 90.0, 4.9, 2.1)  # x in ±1.05
    assert not overlap(a, corners(2.0, 0.0, 90.0, 4.5, 1.8)), "x from 1.10: a 5 cm gap"
    assert overlap(a, corners(1.9, 0.0, 90.0, 4.5, 1.8)), "x from 1.00: 5 cm into each other"


def test_separating_axis_test_agrees_with_shapely_at_random_yaws() -> None:
    rng = np.random.default_rng(7)
    n = 400
    xy = rng.uniform(-5.0, 5.0, (n, 2))  # [N, 2] [m]
    yaw = rng.uniform(-math.pi, math.pi, n)  # [N] [rad]
    length, width = rng.uniform(0.4, 6.0, n), rng.uniform(0.3, 2.5, n)  # [N] [m]
    b = box_corners(xy, yaw, length, width)  # [N, 4, 2]
    a = corners(0.3, -0.2, 37.0, 4.9, 2.1)
    a_poly = shapely.Polygon(a)
    truth = np.array([a_poly.intersects(shapely.Polygon(q)) for q in b])  # [N]
    dist = np.array([a_poly.distance(shapely.Polygon(q)) for q in b])  # [N] [m]
    clear = (dist > 1e-6) | truth  # leave out boxes that only just touch
    got = boxes_overlap(a, b)
    assert 0.2 < truth.mean() < 0.8, "both outcomes drawn"
    assert np.array_equal(got[clear], truth[clear])
    assert np.array_equal(got, [overlap(q, a[None][0]) for q in b]), "symmetric: B against A gives the same"


# ---------------------------------------------------------------- the collision rule through Criteria


def _criteria_north() -> Criteria:
    """A route north along x = 0 (1 m points, 100 m) on one lane."""
    ys = np.arange(0.0, 101.0)
    pts = np.stack([np.zeros_like(ys), ys], axis=1)  # [M, 2]
    route = Route("north", 0, ("N",), ("N_0",), pts, np.zeros(len(pts), np.int8), np.zeros(len(pts), np.int32))
    lane = LaneGeom("N_0", "N", 0, pts.copy(), 3.2, 13.9, "normal", True, False)
    return Criteria(route, StaticMap("toy.net.xml", (lane,), (), (), (), (-10.0, 0.0, 10.0, 100.0)))


def _tick(crit: Criteria, ego_yaw_deg: float, car_xy: tuple[float, float], car_yaw_deg: float) -> list[str]:
    car = Boxes(("car",), np.array([car_xy], dtype=np.float64), np.array([math.radians(car_yaw_deg)]),
                np.array([4.5]), np.array([1.8]), np.array([0.0]))
    snap = Snapshot(t=0.0, ego=EgoState(0.0, 10.0, math.radians(ego_yaw_deg), 3.0), ego_lane="N_0", link_ahead=None,
                    vehicles=car, pedestrians=Boxes.empty(), obstacles=Boxes.empty())
    return [e.kind for e in crit.update(snap)]


def test_car_alongside_a_northbound_ego_is_no_collision_until_the_boxes_touch() -> None:
    # ego heading north at (0, 10): x in ±1.05; a northbound car beside it
    assert _tick(_criteria_north(), 90.0, (2.0, 10.0), 90.0) == [], "5 cm gap"
    assert _tick(_criteria_north(), 90.0, (1.9, 10.0), 90.0) == ["collisions_vehicle"]


def test_car_at_45_degrees_off_the_ego_front_is_no_collision_though_the_bounding_boxes_overlap() -> None:
    # the ego at (0, 10) heading 45°; an eastbound 4.5 x 1.8 car whose south-west (rear-right) corner is at
    # (2.0, 12.0): 2 √2 = 2.83 m along the ego's heading, beyond its 2.45 m half-length, in the empty corner
    # of the ego's bounding box (x, y up to 2.47, 12.47). At (1.6, 11.6) the corner is 2.26 m ahead: inside.
    ego_box = corners(0.0, 10.0, 45.0, 4.9, 2.1)
    clear, into = (2.0 + 2.25, 12.0 + 0.9), (1.6 + 2.25, 11.6 + 0.9)  # car centres
    assert aabb_overlap(ego_box, corners(*clear, 0.0, 4.5, 1.8))
    assert not overlap(ego_box, corners(*clear, 0.0, 4.5, 1.8)) and overlap(ego_box, corners(*into, 0.0, 4.5, 1.8))
    assert _tick(_criteria_north(), 45.0, clear, 0.0) == []
    assert _tick(_criteria_north(), 45.0, into, 0.0) == ["collisions_vehicle"]
