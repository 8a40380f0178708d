"""RouteTracker: target point, command and route ahead on hand-made routes (SPEC §4)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from harness.records import EgoState
from harness.route import COMMAND_LANE_FOLLOW, COMMAND_LEFT, Route
from harness.sense.observation import ROUTE_AHEAD_POINTS, TARGET_MIN_DIST_M, TARGET_SPACING_M, RouteTracker


def _route(points: np.ndarray, commands: np.ndarray | None = None) -> Route:
    m = len(points)
    cmds = np.zeros(m, dtype=np.int8) if commands is None else commands.astype(np.int8)
    return Route("r", 0, ("e",), ("e_0",), points.astype(np.float64), cmds, np.zeros(m, dtype=np.int32))


def straight_route(length: int = 200) -> Route:
    """Along +x from (0, 0), 1 m points: index i is at (i, 0)."""
    return _route(np.stack([np.arange(length + 1.0), np.zeros(length + 1)], axis=1))


def l_route() -> Route:
    """East 100 m to (100, 0), then a left turn north 100 m to (100, 100); LEFT for 30 m before the corner."""
    east = np.stack([np.arange(101.0), np.zeros(101)], axis=1)  # index 0..100
    north = np.stack([np.full(100, 100.0), np.arange(1.0, 101.0)], axis=1)  # index 101..200
    cmds = np.zeros(201, dtype=np.int8)
    cmds[70:101] = COMMAND_LEFT
    return _route(np.concatenate([east, north]), cmds)


def _drive_to(tracker: RouteTracker, x: float, y: float, yaw: float, step: float = 0.5) -> EgoState:
    """Move the ego along the route's points up to (x, y) in small steps, as the episode loop would."""
    pts = tracker.route.points
    goal = int(np.argmin(np.linalg.norm(pts - np.array([x, y]), axis=1)))
    for i in range(tracker.index, goal):
        for f in np.arange(0.0, 1.0, step):
            p = pts[i] + f * (pts[i + 1] - pts[i])
            tracker.update(EgoState(float(p[0]), float(p[1]), yaw, 8.0))
    ego = EgoState(x, y, yaw, 8.0)
    tracker.update(ego)
    return ego


def test_constants_follow_transfuser() -> None:
    assert TARGET_SPACING_M == 50.0
    assert TARGET_MIN_DIST_M == 7.5


def test_target_point_at_start_is_the_50_m_point_not_the_start() -> None:
    tracker = RouteTracker(straight_route())
    ego = EgoState(0.0, 0.0, 0.0, 0.0)
    tracker.update(ego)
    tp = tracker.target_point(ego)
    assert tp.dtype == np.float32 and tp.shape == (2,)
    np.testing.assert_allclose(tp, [50.0, 0.0])


def test_target_point_is_in_the_ego_frame_x_forward_y_left() -> None:
    tracker = RouteTracker(straight_route())
    ego = _drive_to(tracker, 10.0, 0.4, 0.0)  # 0.4 m left of the centreline
    np.testing.assert_allclose(tracker.target_point(ego), [40.0, -0.4], atol=1e-5)


def test_target_point_kept_until_closer_than_7_5_m() -> None:
    tracker = RouteTracker(straight_route())
    ego = _drive_to(tracker, 42.5, 0.0, 0.0)  # exactly 7.5 m before the 50 m point: still the target
    np.testing.assert_allclose(tracker.target_point(ego), [7.5, 0.0], atol=1e-5)
    ego = _drive_to(tracker, 43.0, 0.0, 0.0)  # 7 m before it: skip to the next 50 m point
    np.testing.assert_allclose(tracker.target_point(ego), [57.0, 0.0], atol=1e-5)


def test_target_point_is_always_at_least_7_5_m_ahead_until_the_end() -> None:
    tracker = RouteTracker(straight_route())
    for x in np.arange(0.0, 192.0, 0.5):
        ego = EgoState(float(x), 0.0, 0.0, 8.0)
        tracker.update(ego)
        tp = tracker.target_point(ego)
        assert TARGET_MIN_DIST_M <= tp[0] <= TARGET_SPACING_M + TARGET_MIN_DIST_M, x
        assert (x + tp[0]) % TARGET_SPACING_M == pytest.approx(0.0, abs=1e-4)  # one of the 50 m points
        assert tp[1] == pytest.approx(0.0, abs=1e-6)


def test_target_point_stays_on_the_last_route_point_near_the_end() -> None:
    tracker = RouteTracker(straight_route())
    ego = _drive_to(tracker, 197.0, 0.0, 0.0)
    np.testing.assert_allclose(tracker.target_point(ego), [3.0, 0.0], atol=1e-5)


def test_target_point_with_the_ego_rotated_90_degrees() -> None:
    tracker = RouteTracker(straight_route())
    ego = _drive_to(tracker, 10.0, 0.0, math.pi / 2)  # facing north: a point east of the ego is on its right
    np.testing.assert_allclose(tracker.target_point(ego), [0.0, -40.0], atol=1e-5)
    ego = EgoState(10.0, 0.0, -math.pi / 2, 0.0)  # facing south: the same point is on its left
    np.testing.assert_allclose(tracker.target_point(ego), [0.0, 40.0], atol=1e-5)


def test_target_point_after_a_left_corner_is_on_the_left() -> None:
    tracker = RouteTracker(l_route())
    ego = _drive_to(tracker, 95.0, 0.0, 0.0)  # corner point (index 100) 5 m ahead is skipped
    np.testing.assert_allclose(tracker.target_point(ego), [5.0, 50.0], atol=1e-5)  # (100, 50)


def test_command_near_a_junction() -> None:
    tracker = RouteTracker(l_route())
    _drive_to(tracker, 60.0, 0.0, 0.0)
    assert tracker.command() == COMMAND_LANE_FOLLOW  # 40 m before the corner
    _drive_to(tracker, 75.0, 0.2, 0.0)
    assert tracker.command() == COMMAND_LEFT  # within the command horizon
    _drive_to(tracker, 100.0, 0.0, math.pi / 4)
    assert tracker.command() == COMMAND_LEFT  # in the corner
    _drive_to(tracker, 100.0, 20.0, math.pi / 2)
    assert tracker.command() == COMMAND_LANE_FOLLOW  # after it
    assert isinstance(tracker.command(), int)


def test_route_ahead_is_in_the_ego_frame_at_1_m() -> None:
    tracker = RouteTracker(l_route())
    ego = _drive_to(tracker, 95.0, 0.0, 0.0)
    ahead = tracker.route_ahead(ego)
    assert ahead.dtype == np.float32 and ahead.shape == (ROUTE_AHEAD_POINTS, 2)
    np.testing.assert_allclose(ahead[0], [0.0, 0.0], atol=1e-5)
    np.testing.assert_allclose(ahead[5], [5.0, 0.0], atol=1e-5)  # the corner
    np.testing.assert_allclose(ahead[15], [5.0, 10.0], atol=1e-5)  # after a left turn: y > 0
    np.testing.assert_allclose(np.linalg.norm(np.diff(ahead, axis=0), axis=1), 1.0, atol=1e-5)


def test_route_ahead_sign_convention_with_the_ego_rotated_90_degrees() -> None:
    tracker = RouteTracker(l_route())
    ego = _drive_to(tracker, 95.0, 0.0, math.pi / 2)  # same place, facing north
    ahead = tracker.route_ahead(ego)
    np.testing.assert_allclose(ahead[5], [0.0, -5.0], atol=1e-5)  # corner (100, 0): 5 m to the right
    np.testing.assert_allclose(ahead[15], [10.0, -5.0], atol=1e-5)  # (100, 10): ahead and to the right
    # after the corner, facing north, the route runs straight ahead
    ego = _drive_to(tracker, 100.0, 20.0, math.pi / 2)
    ahead = tracker.route_ahead(ego)
    np.testing.assert_allclose(ahead[:, 1], 0.0, atol=1e-5)
    np.testing.assert_allclose(ahead[:10, 0], np.arange(10.0), atol=1e-5)


def test_route_ahead_is_shorter_near_the_end() -> None:
    tracker = RouteTracker(straight_route())
    ego = _drive_to(tracker, 190.0, 0.0, 0.0)
    ahead = tracker.route_ahead(ego)
    assert ahead.shape == (11, 2)
    np.testing.assert_allclose(ahead[-1], [10.0, 0.0], atol=1e-5)


def test_progress_does_not_go_backwards() -> None:
    tracker = RouteTracker(straight_route())
    _drive_to(tracker, 30.0, 0.0, 0.0)
    assert tracker.index == 30
    tracker.update(EgoState(20.0, 0.0, 0.0, -1.0))  # reversing: progress is kept
    assert tracker.index == 30
