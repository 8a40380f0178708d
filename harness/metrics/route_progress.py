"""The ego's progress along its route (SPEC §7): route completion, route deviation, metres outside the route
lanes and the blocked clock. The semantics are written once, in ``harness.metrics.criteria``.
"""

from __future__ import annotations

import math

import numpy as np
import shapely

from harness.metrics.collisions import polygon_of
from harness.records import EgoState, Snapshot
from harness.sense.static_map import StaticMap

# --- outside route lanes ----------------------------------------------------------------
OUTSIDE_ALLOWED_M = 1.3  # [m] (LB) atomic_criteria.py OutsideRouteLanesTest.ALLOWED_OUT_DISTANCE
# (LB) atomic_criteria.py OutsideRouteLanesTest.MAX_ALLOWED_VEHICLE_ANGLE:
WRONG_WAY_MIN_DEG = 120.0  # [deg] wrong way when the vehicle-lane angle is in [120, 240]
OUTSIDE_WINDOW = 3  # [points] (LB) atomic_criteria.py OutsideRouteLanesTest.WINDOWS_SIZE

# --- route completion and deviation -----------------------------------------------------
COMPLETION_WINDOW = 2  # [points] (LB) atomic_criteria.py RouteCompletionTest.WINDOWS_SIZE
COMPLETION_DISTANCE_M = 10.0  # [m] (LB) atomic_criteria.py RouteCompletionTest.DISTANCE_THRESHOLD
COMPLETION_PERCENT = 99.0  # [%] (LB) atomic_criteria.py RouteCompletionTest.update
IN_ROUTE_WINDOW = 5  # [points] (LB) atomic_criteria.py InRouteTest.WINDOWS_SIZE
ROUTE_DEVIATION_M = 30.0  # [m] (LB) route_scenario.py InRouteTest(offroad_max=30)
ROUTE_UNSAFE_M = 15.0  # [m] (LB) atomic_criteria.py InRouteTest offroad_min = offroad_max / 2
ROUTE_MAX_OUT_PERCENT = 30.0  # [%] (LB) atomic_criteria.py InRouteTest.MAX_ROUTE_PERCENTAGE

# --- blocked (route timeout: harness.route.TIMEOUT_S_PER_M / TIMEOUT_OFFSET_S) -----------
BLOCKED_SPEED_MPS = 0.1  # [m/s] (LB) route_scenario.py AgentBlockedTest speed_threshold
BLOCKED_TIME_S = 180.0  # [s] (LB) route_scenario.py AgentBlockedTest below_threshold_max_time


def edge_of(lane_id: str) -> str:
    """SUMO lane id -> its edge id ("E1_0" -> "E1", ":J0_2_0" -> ":J0_2")."""
    return lane_id.rsplit("_", 1)[0]


class RoutePath:
    """The route's 1 m points with their forward directions and arc lengths."""

    def __init__(self, points: np.ndarray) -> None:
        self.points = np.asarray(points, dtype=np.float64).reshape(-1, 2)  # [M, 2] [m]
        d = np.diff(self.points, axis=0)  # [M-1, 2]
        seg = np.linalg.norm(d, axis=1)  # [M-1] [m]
        d = np.vstack([d, d[-1:]]) if len(d) else np.array([[1.0, 0.0]])  # [M, 2]
        self.forward = d / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-12)  # [M, 2]
        self.accum = np.concatenate([[0.0], np.cumsum(seg)])  # [M] [m]
        self.length = float(self.accum[-1])  # [m]

    def passed(self, start: int, stop: int, xy: np.ndarray) -> np.ndarray:
        """Indices in [start, stop) whose point the ego is past: (xy - p)·forward(p) > 0."""
        stop = min(stop, len(self.points))
        rel = xy - self.points[start:stop]  # [W, 2]
        dots = (rel * self.forward[start:stop]).sum(axis=1)  # [W]
        return start + np.nonzero(dots > 0.0)[0]


class Completion:
    """RouteCompletionTest: RC from the last passed point."""

    def __init__(self, path: RoutePath) -> None:
        self._path = path
        self.index = 0
        self.done = False

    @property
    def metres(self) -> float:
        return float(self._path.accum[self.index])

    @property
    def percent(self) -> float:
        if self.done:
            return 100.0
        if self._path.length <= 0:
            return 0.0
        # the LB's 100·accum[index]/accum[-1]; at the last point that can round to 100.00000000000001 (a route of
        # 3.96 m does), which is no completion above 100 %: clamp (score_route refuses RC outside [0, 100])
        return min(100.0, 100.0 * self.metres / self._path.length)

    def update(self, xy: np.ndarray) -> bool:
        """Advance; True on the tick the route is completed."""
        passed = self._path.passed(self.index, self.index + COMPLETION_WINDOW + 1, xy)
        if len(passed):
            self.index = int(passed[-1])
        to_end = float(np.hypot(*(xy - self._path.points[-1])))
        self.done = self.percent > COMPLETION_PERCENT and to_end < COMPLETION_DISTANCE_M
        return self.done


class LaneProgress:
    """OutsideRouteLanesTest's own passage index: chord metres passed per tick."""

    def __init__(self, path: RoutePath) -> None:
        self._path = path
        self.index = 0
        self.total_m = 0.0  # [m]

    def step(self, xy: np.ndarray) -> float:
        passed = self._path.passed(self.index + 1, self.index + OUTSIDE_WINDOW + 1, xy)
        if not len(passed):
            return 0.0
        chain = self._path.points[np.concatenate([[self.index], passed])]  # [K+1, 2]
        metres = float(np.linalg.norm(np.diff(chain, axis=0), axis=1).sum())
        self.index = int(passed[-1])
        self.total_m += metres
        return metres


class InRoute:
    """InRouteTest: distance to the nearest point of a small window ahead."""

    def __init__(self, path: RoutePath) -> None:
        self._path = path
        self.index = 0
        self.out_m = 0.0  # [m] route metres advanced while >= 15 m off
        self._safe = True

    def deviated(self, xy: np.ndarray) -> bool:
        stop = min(self.index + IN_ROUTE_WINDOW + 1, len(self._path.points))
        rel = self._path.points[self.index : stop] - xy  # [W, 2]
        d2 = (rel * rel).sum(axis=1)  # [W] [m^2]
        k = len(d2) - 1 - int(np.argmin(d2[::-1]))  # ties -> later point (LB "<=")
        dist = math.sqrt(float(d2[k]))  # [m]
        off = True
        if dist < ROUTE_DEVIATION_M:
            off = False
            self._safe = dist < ROUTE_UNSAFE_M
        closest = self.index + k
        if closest != self.index:
            if not self._safe and self._path.length > 0:
                self.out_m += float(self._path.accum[closest] - self._path.accum[self.index])
                off = off or 100.0 * self.out_m / self._path.length > ROUTE_MAX_OUT_PERCENT
            self.index = closest
        return off


class LaneIndex:
    """Drivable lane centrelines (STRtree) for the outside-lanes and wrong-way tests."""

    def __init__(self, static_map: StaticMap) -> None:
        lanes = [ln for ln in static_map.lanes if ln.drivable and len(ln.shape) >= 2]
        self._geoms = np.array([shapely.LineString(ln.shape) for ln in lanes], dtype=object)
        self._allowed = np.array([0.5 * ln.width + OUTSIDE_ALLOWED_M for ln in lanes])  # [L] [m]
        self._internal = [ln.function == "internal" or ln.edge_id.startswith(":") for ln in lanes]
        steps = [np.diff(np.asarray(ln.shape, dtype=np.float64), axis=0) for ln in lanes]
        self._arc = [np.concatenate([[0.0], np.cumsum(np.hypot(d[:, 0], d[:, 1]))]) for d in steps]
        self._yaw = [np.arctan2(d[:, 1], d[:, 0]) for d in steps]  # each [P-1] [rad]
        self._tree = shapely.STRtree(self._geoms) if lanes else None
        self._reach = float(self._allowed.max()) if lanes else 0.0  # [m]
        junctions = [g for g in map(polygon_of, static_map.junctions) if g is not None]
        self._junctions = shapely.STRtree(junctions) if junctions else None

    def outside(self, ego: EgoState) -> bool:
        """Ego centre off every drivable lane, or on a lane against its direction."""
        if self._tree is None:
            return True
        pt = shapely.Point(ego.x, ego.y)
        idx = self._tree.query(pt, predicate="dwithin", distance=self._reach)
        if not len(idx):
            return True
        dist = shapely.distance(self._geoms[idx], pt)  # [K] [m]
        if not np.any(dist <= self._allowed[idx]):
            return True
        k = int(idx[np.argmin(dist)])
        if self._internal[k]:
            return False
        return self._against(k, pt, ego.yaw) and not self._in_junction(pt)

    def _in_junction(self, pt: shapely.Point) -> bool:
        return self._junctions is not None and len(self._junctions.query(pt, predicate="intersects")) > 0

    def _against(self, k: int, pt: shapely.Point, yaw: float) -> bool:
        s = float(shapely.line_locate_point(self._geoms[k], pt))  # [m] along lane k
        seg = int(np.searchsorted(self._arc[k], s, side="right")) - 1
        seg = min(max(seg, 0), len(self._yaw[k]) - 1)
        angle = math.degrees(float(self._yaw[k][seg]) - yaw) % 360.0  # [deg]
        return WRONG_WAY_MIN_DEG <= angle <= 360.0 - WRONG_WAY_MIN_DEG


class Blocked:
    """ActorSpeedAboveThresholdTest(speed_threshold=0.1, below_threshold_max_time=180)."""

    def __init__(self) -> None:
        self._last_moving: float | None = None  # [s]

    def blocked(self, snap: Snapshot) -> bool:
        if abs(snap.ego.speed) < BLOCKED_SPEED_MPS and self._last_moving is not None:
            return snap.t - self._last_moving > BLOCKED_TIME_S
        self._last_moving = snap.t
        return False
