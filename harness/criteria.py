"""Per-tick infraction detectors over snapshots (pure: numpy, shapely and harness.* only).

``Criteria(route, static_map).update(snapshot)`` is called once per tick, in order, and
returns the infractions newly counted at that tick; ``finish()`` closes a run that ended
without a termination; ``evaluate`` folds both over a log. The rules are SPEC §7, with the
CARLA leaderboard's constants (marked ``(LB)``: scenario_runner 0.9.10
``atomic_criteria.py``, leaderboard-1.0 ``route_scenario.py``; the route timeout
int(0.8 s/m × length + 5 s) is TransFuser's ``route_scenario_local.py``, in harness.route).

Semantics pinned to the leaderboard
-----------------------------------
- Collisions (``CollisionTest``): the LB remembers ONE last actor id, set at each counted
  collision; it is cleared once more than 5 s have passed since that registration (a
  contact that goes on does not extend it), so hitting A, then B, lets A count again at
  once. Each counted collision also registers the *ego* position; a collision while the
  ego is within 3 m of a registered position is ignored, and registered positions are
  dropped once the ego is more than 5 m away. Because every contact of one tick shares the
  ego position, at most one collision counts per tick. Map layout (``.poly.xml`` polygons)
  plays the role of the LB's actor id 0: never remembered by id, only by position. Event
  x, y = ego position (as the LB). Order within a tick: pedestrians, vehicles, obstacles,
  polygons, then actors only SUMO reported.
- Route completion (``RouteCompletionTest``): the window is the current point and the next
  2; the index jumps to the *last* point of the window with (ego - p)·forward(p) > 0.
  Completed when RC > 99 % and the ego is < 10 m from the last point.
- Outside route lanes (``OutsideRouteLanesTest``): its own passage index over the next 3
  points, adding chord lengths; a tick's passed metres count as outside when the ego is
  outside at that tick (state checked before the passage, as the LB). The LB emits ONE
  event at the end of the route (``terminate``) with the total metres, and IS uses
  ``1 - outside / that tracker's metres passed`` (``lane_metres_passed``). We do the same:
  the event comes out of ``finish()`` (called for you on termination and by ``evaluate``),
  value = metres, x, y = where the ego first accumulated outside metres.
- Route deviation (``InRouteTest``, ``offroad_max=30``): nearest of the current and next 5
  points only (ties: the later; the index never goes back); deviation when that distance
  is >= 30 m, or when the route
  metres advanced while the last nearest distance was >= 15 m exceed 30 % of the route.
- Blocked (``ActorSpeedAboveThresholdTest(0.1, 180)``): |speed| < 0.1 m/s and more than
  180 s since the last tick at or above 0.1 m/s (the first tick starts the clock).
- Red light (``RunningRedLightTest``): red only (a yellow is not red), once per signal
  until a different one has been run (``_last_red_light_id``).

Where SPEC §7 and the leaderboard differ (we follow SPEC)
---------------------------------------------------------
- Red light: the LB measures 15 m from the light's trigger-volume centre and detects the
  crossing by the car's tail line intersecting the stop line. We use SUMO's link: the
  ego's front-bumper distance to the stop line at the last tick before it entered the
  junction must be <= 15 m. Entering = the ego's lane becomes an internal lane (``:``),
  or a lane of another edge once it has travelled at least the remaining distance (2 m
  slack); a lane change on the same edge is not a crossing.
- Stop sign: the LB 0.9.10 accepts a halt anywhere while a stop's trigger volume lies in
  a 20 m waypoint horizon (50 m coarse test); SPEC takes leaderboard-2.0's 4 m: the ego
  must be below 0.1 m/s while its front bumper is within 4 m of the stop line of that
  link. Memory is per incoming lane. Red-light / stop event x, y = the stop line's
  midpoint (the LB reports the light's / sign's location), else the ego position.
- Outside lanes: the LB uses the nearest driving or parking waypoint and a stateful
  wrong-lane toggle (150° waypoint jumps). SPEC: the ego centre is outside when no
  drivable lane's centreline is within width/2 + 1.3 m; it is on a wrong lane when the
  angle between the nearest lane's direction and the ego heading is in [120°, 240°] and
  the ego is not in a junction (nearest lane internal, or centre inside a junction
  outline).
- Timeout: the LB ``Timeout`` fires at elapsed >= limit; SPEC says t > limit.
- Several route-ending rules on one tick: all their events are emitted; the termination
  is the first of completed, route_deviation, vehicle_blocked, route_timeout. After the
  termination ``update`` ignores further snapshots.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator

import numpy as np
import shapely

from harness.geometry import box_corners, boxes_overlap
from harness.records import Boxes, EgoState, InfractionEvent, LinkAhead, Snapshot
from harness.route import Route
from harness.static_map import StaticMap

INFRACTION_KINDS: tuple[str, ...] = (
    "collisions_pedestrian",
    "collisions_vehicle",
    "collisions_layout",
    "red_light",
    "stop_infraction",
    "outside_route_lanes",
    "route_dev",
    "route_timeout",
    "vehicle_blocked",
)
TERMINATIONS: tuple[str, ...] = ("completed", "route_deviation", "vehicle_blocked", "route_timeout")
#: the infraction kind recorded for each ending termination
TERMINATION_KIND: dict[str, str] = {"route_deviation": "route_dev", "vehicle_blocked": "vehicle_blocked",
                                    "route_timeout": "route_timeout"}

# --- collisions -------------------------------------------------------------------------
COLLISION_MIN_AREA_M = 3.0  # [m] (LB) atomic_criteria.py CollisionTest.MIN_AREA_OF_COLLISION
COLLISION_MAX_AREA_M = 5.0  # [m] (LB) atomic_criteria.py CollisionTest.MAX_AREA_OF_COLLISION
COLLISION_MAX_ID_TIME_S = 5.0  # [s] (LB) atomic_criteria.py CollisionTest.MAX_ID_TIME
# [m] pedestrian collision boxes are at least this big: CARLA's walker bounding box is ~0.37 m
# across, SUMO's default pedestrian 0.215 x 0.478 m (the BEV inflates them to 0.8 m, SPEC §5)
PEDESTRIAN_MIN_SIZE_M = 0.4

# --- traffic lights and stop signs ------------------------------------------------------
RED_LIGHT_DISTANCE_M = 15.0  # [m] (LB) atomic_criteria.py RunningRedLightTest.DISTANCE_LIGHT
RED_STATES = frozenset("rR")  # SUMO link states counted as red (LB: TrafficLightState.Red)
STOP_PROXIMITY_M = 4.0  # [m] (LB-2.0) atomic_criteria.py RunningStopTest.PROXIMITY_THRESHOLD
STOP_SPEED_MPS = 0.1  # [m/s] (LB) atomic_criteria.py RunningStopTest.SPEED_THRESHOLD
STOP_STATES = frozenset("sw")  # SUMO link states of stop-controlled links (SPEC §7)
CROSSING_SLACK_M = 2.0  # [m] ours: travel slack when the lane jumps straight to the next edge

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


def _edge_of(lane_id: str) -> str:
    """SUMO lane id -> its edge id ("E1_0" -> "E1", ":J0_2_0" -> ":J0_2")."""
    return lane_id.rsplit("_", 1)[0]


class _RoutePath:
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


class _Completion:
    """RouteCompletionTest: RC from the last passed point."""

    def __init__(self, path: _RoutePath) -> None:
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
        return 100.0 * self.metres / self._path.length if self._path.length > 0 else 0.0

    def update(self, xy: np.ndarray) -> bool:
        """Advance; True on the tick the route is completed."""
        passed = self._path.passed(self.index, self.index + COMPLETION_WINDOW + 1, xy)
        if len(passed):
            self.index = int(passed[-1])
        to_end = float(np.hypot(*(xy - self._path.points[-1])))
        self.done = self.percent > COMPLETION_PERCENT and to_end < COMPLETION_DISTANCE_M
        return self.done


class _LaneProgress:
    """OutsideRouteLanesTest's own passage index: chord metres passed per tick."""

    def __init__(self, path: _RoutePath) -> None:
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


class _InRoute:
    """InRouteTest: distance to the nearest point of a small window ahead."""

    def __init__(self, path: _RoutePath) -> None:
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


def _touching(
    ego_corners: np.ndarray, ego_xy: np.ndarray, ego_radius: float, groups: list[tuple[Boxes, float]]
) -> list[np.ndarray]:
    """Per (boxes, min side [m]) group, the ascending indices of boxes overlapping the ego box.

    All groups at once: a circle prefilter, then one separating-axis test of the near boxes.
    """
    counts = [len(boxes) for boxes, _ in groups]
    hit = np.zeros(sum(counts), dtype=bool)  # [N]
    if len(hit):
        xy = np.concatenate([boxes.xy for boxes, _ in groups])  # [N, 2] [m]
        length = np.concatenate([np.maximum(boxes.length, m) for boxes, m in groups])  # [N] [m]
        width = np.concatenate([np.maximum(boxes.width, m) for boxes, m in groups])  # [N] [m]
        reach = ego_radius + 0.5 * np.sqrt(length * length + width * width)  # [N] [m]
        rel = xy - ego_xy  # [N, 2]
        near = np.nonzero((rel * rel).sum(axis=1) <= reach * reach)[0]  # [K]
        if len(near):
            yaw = np.concatenate([boxes.yaw for boxes, _ in groups])[near]  # [K] [rad]
            corners = box_corners(xy[near], yaw, length[near], width[near])  # [K, 4, 2]
            hit[near] = boxes_overlap(ego_corners, corners)
    ends = np.cumsum(counts)
    return [np.nonzero(hit[end - n : end])[0] for n, end in zip(counts, ends, strict=True)]


def _polygon(shape: np.ndarray) -> shapely.Geometry | None:
    """A closed outline [P, 2] -> a valid shapely geometry (1-2 points get 0.1 m), or None."""
    pts = np.asarray(shape, dtype=np.float64).reshape(-1, 2)
    if len(pts) >= 3:
        return shapely.make_valid(shapely.Polygon(pts))
    if len(pts) == 2:
        return shapely.LineString(pts).buffer(0.1)
    return shapely.Point(pts[0]).buffer(0.1) if len(pts) else None


# (kind, actor type) of pedestrians, vehicles, obstacles: the order contacts are considered in
_BOX_GROUP_LABELS = (
    ("collisions_pedestrian", "pedestrian"),
    ("collisions_vehicle", "vehicle"),
    ("collisions_layout", "static"),
)


class _Collisions:
    """CollisionTest: own box test plus SUMO's reports, with the LB's de-duplication."""

    def __init__(self, static_map: StaticMap) -> None:
        shaped = [(p, _polygon(p.shape)) for p in static_map.polygons]
        self._polys = [p for p, g in shaped if g is not None]
        geoms = [g for _, g in shaped if g is not None]
        self._tree = shapely.STRtree(geoms) if geoms else None
        self._last_id: str | None = None
        self._last_time = -math.inf  # [s]
        self._places = np.zeros((0, 2))  # [K, 2] registered ego positions [m]

    def update(self, snap: Snapshot) -> list[InfractionEvent]:
        ego_xy = np.array([snap.ego.x, snap.ego.y])
        self._forget(snap.t, ego_xy)
        for kind, actor_id, actor_type, by_id in self._contacts(snap, ego_xy):
            if actor_id == self._last_id:
                continue
            if self._near_registered(ego_xy):
                return []  # every later contact of this tick shares the ego position
            self._last_time = snap.t
            self._places = np.vstack([self._places, ego_xy])
            if by_id:
                self._last_id = actor_id
            return [InfractionEvent(kind, snap.t, snap.ego.x, snap.ego.y, actor_id, actor_type)]
        return []

    def _near_registered(self, ego_xy: np.ndarray) -> bool:
        rel = self._places - ego_xy  # [K, 2]
        return bool(np.any((rel * rel).sum(axis=1) <= COLLISION_MIN_AREA_M**2))

    def _forget(self, t: float, ego_xy: np.ndarray) -> None:
        if len(self._places):
            rel = self._places - ego_xy  # [K, 2]
            self._places = self._places[(rel * rel).sum(axis=1) <= COLLISION_MAX_AREA_M**2]
        if self._last_id is not None and t - self._last_time > COLLISION_MAX_ID_TIME_S:
            self._last_id = None

    def _contacts(self, snap: Snapshot, ego_xy: np.ndarray) -> Iterator[tuple[str, str, str, bool]]:
        """(kind, actor id, actor type, remembered by id) of every contact, fixed order."""
        ego = snap.ego
        corners = _ego_corners(ego)  # [4, 2]
        radius = 0.5 * math.hypot(ego.length, ego.width)  # [m]
        seen: set[str] = set()
        groups = [(snap.pedestrians, PEDESTRIAN_MIN_SIZE_M), (snap.vehicles, 0.0), (snap.obstacles, 0.0)]
        hits = _touching(corners, ego_xy, radius, groups)
        for (boxes, _), (kind, actor_type), idx in zip(groups, _BOX_GROUP_LABELS, hits, strict=True):
            for i in idx:
                seen.add(boxes.ids[i])
                yield kind, boxes.ids[i], actor_type, True
        if self._tree is not None:
            for j in np.sort(self._tree.query(shapely.Polygon(corners), predicate="intersects")):
                yield "collisions_layout", self._polys[j].id, self._polys[j].kind, False
        for other_id, other_type in snap.sumo_collisions:
            if other_id not in seen:
                seen.add(other_id)
                yield _sumo_kind(snap, other_id, other_type)


def _ego_corners(ego: EgoState) -> np.ndarray:
    """Ego box corners float [4, 2] [m], the order of geometry.box_corners (CCW, front-left)."""
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    fx, fy = 0.5 * ego.length * c, 0.5 * ego.length * s  # centre -> front [m]
    lx, ly = -0.5 * ego.width * s, 0.5 * ego.width * c  # centre -> left side [m]
    x, y = ego.x, ego.y
    return np.array(
        [
            [x + fx + lx, y + fy + ly],
            [x - fx + lx, y - fy + ly],
            [x - fx - lx, y - fy - ly],
            [x + fx - lx, y + fy - ly],
        ]
    )


def _sumo_kind(snap: Snapshot, other_id: str, other_type: str) -> tuple[str, str, str, bool]:
    """Classify a SUMO-reported collision partner."""
    if other_type == "pedestrian":
        return "collisions_pedestrian", other_id, "pedestrian", True
    if other_id in snap.obstacles.ids:
        return "collisions_layout", other_id, "static", True
    return "collisions_vehicle", other_id, "vehicle", True


class _LaneIndex:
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
        junctions = [g for g in map(_polygon, static_map.junctions) if g is not None]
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


class _Junctions:
    """RunningRedLightTest / RunningStopTest on SUMO's link ahead."""

    def __init__(self, static_map: StaticMap) -> None:
        self._stop_xy = {sl.lane_id: 0.5 * (sl.a + sl.b) for sl in static_map.stop_lines}
        self._link: LinkAhead | None = None  # last link seen, until crossed
        self._link_xy = np.zeros(2)  # [m] ego position when it was seen
        self._last_red: str | None = None
        self._stop_lane = ""  # incoming lane the stop memory refers to
        self._stopped = False

    def update(self, snap: Snapshot) -> list[InfractionEvent]:
        events: list[InfractionEvent] = []
        if self._link is not None and self._crossed(self._link, snap):
            events = self._judge(self._link, snap)
            self._link = None
        if snap.link_ahead is not None:
            self._link, self._link_xy = snap.link_ahead, np.array([snap.ego.x, snap.ego.y])
        self._watch_stop(snap)
        return events

    def _crossed(self, link: LinkAhead, snap: Snapshot) -> bool:
        lane = snap.ego_lane
        if lane == "" or _edge_of(lane) == _edge_of(link.from_lane):
            return False
        if lane.startswith(":"):
            return True
        travelled = float(np.hypot(snap.ego.x - self._link_xy[0], snap.ego.y - self._link_xy[1]))
        return travelled >= link.dist - CROSSING_SLACK_M

    def _judge(self, link: LinkAhead, snap: Snapshot) -> list[InfractionEvent]:
        x, y = self._stop_xy.get(link.from_lane, (snap.ego.x, snap.ego.y))
        events: list[InfractionEvent] = []
        red = link.tls_id != "" and link.state in RED_STATES and link.dist <= RED_LIGHT_DISTANCE_M
        if red and link.tls_id != self._last_red:
            self._last_red = link.tls_id
            events.append(InfractionEvent("red_light", snap.t, float(x), float(y), link.tls_id, "traffic_light"))
        if link.state in STOP_STATES and not (self._stopped and self._stop_lane == link.from_lane):
            events.append(InfractionEvent("stop_infraction", snap.t, float(x), float(y), link.from_lane, "stop_sign"))
        self._stop_lane, self._stopped = "", False
        return events

    def _watch_stop(self, snap: Snapshot) -> None:
        link = snap.link_ahead
        if link is None or link.state not in STOP_STATES:
            return
        if link.from_lane != self._stop_lane:
            self._stop_lane, self._stopped = link.from_lane, False
        if link.dist <= STOP_PROXIMITY_M and abs(snap.ego.speed) < STOP_SPEED_MPS:
            self._stopped = True


class _Blocked:
    """ActorSpeedAboveThresholdTest(speed_threshold=0.1, below_threshold_max_time=180)."""

    def __init__(self) -> None:
        self._last_moving: float | None = None  # [s]

    def blocked(self, snap: Snapshot) -> bool:
        if abs(snap.ego.speed) < BLOCKED_SPEED_MPS and self._last_moving is not None:
            return snap.t - self._last_moving > BLOCKED_TIME_S
        self._last_moving = snap.t
        return False


class Criteria:
    """All SPEC §7 rules for one route run; feed it every snapshot in order."""

    def __init__(self, route: Route, static_map: StaticMap) -> None:
        path = _RoutePath(route.points)
        self._completion = _Completion(path)
        self._lane_progress = _LaneProgress(path)
        self._in_route = _InRoute(path)
        self._collisions = _Collisions(static_map)
        self._lanes = _LaneIndex(static_map)
        self._junctions = _Junctions(static_map)
        self._blocked = _Blocked()
        self._route_length_m = path.length  # [m]
        self._time_limit_s = route.time_limit_s  # [s] cached: Route recomputes its length
        self._outside_m = 0.0  # [m]
        self._outside_xy: tuple[float, float] | None = None  # where outside metres began
        self._last_t = 0.0  # [s]
        self._finished = False
        self._termination: str | None = None
        self.events: list[InfractionEvent] = []  # every counted infraction so far, in order

    @property
    def termination(self) -> str | None:
        """None while running, else one of TERMINATIONS."""
        return self._termination

    @property
    def route_completion(self) -> float:
        """RC [%], 100 once completed."""
        return self._completion.percent

    @property
    def metres_passed(self) -> float:
        """Route metres passed by the route-completion index [m]."""
        return self._completion.metres

    @property
    def outside_m(self) -> float:
        """Route metres passed while outside the route lanes [m]."""
        return self._outside_m

    @property
    def lane_metres_passed(self) -> float:
        """Route metres passed by the outside-lanes index [m]: the LB's denominator of IS."""
        return self._lane_progress.total_m

    @property
    def route_length_m(self) -> float:
        return self._route_length_m

    def update(self, snap: Snapshot) -> list[InfractionEvent]:
        """Process one tick; returns the infractions newly counted at this tick."""
        if self._termination is not None:
            return []
        self._last_t = snap.t
        xy = np.array([snap.ego.x, snap.ego.y])  # [2] [m]
        completed = self._completion.update(xy)
        self._track_outside(snap, xy)
        new = self._collisions.update(snap) + self._junctions.update(snap)
        ends = {
            "completed": completed,
            "route_deviation": self._in_route.deviated(xy),
            "vehicle_blocked": self._blocked.blocked(snap),
            "route_timeout": snap.t > self._time_limit_s,
        }
        new += [InfractionEvent(TERMINATION_KIND[k], snap.t, snap.ego.x, snap.ego.y) for k in TERMINATIONS[1:] if ends[k]]
        self._termination = next((k for k in TERMINATIONS if ends[k]), None)
        self.events.extend(new)
        if self._termination is not None:
            new += self.finish()
        return new

    def finish(self) -> list[InfractionEvent]:
        """End of the run: the single outside_route_lanes event (LB ``terminate``), once.

        Called by ``update`` on a termination and by ``evaluate``; a caller that stops early
        (planner error, SUMO error) calls it itself before scoring.
        """
        if self._finished:
            return []
        self._finished = True
        if self._outside_m <= 0.0 or self._outside_xy is None:
            return []
        x, y = self._outside_xy
        event = InfractionEvent("outside_route_lanes", self._last_t, x, y, value=self._outside_m)
        self.events.append(event)
        return [event]

    def _track_outside(self, snap: Snapshot, xy: np.ndarray) -> None:
        outside = self._lanes.outside(snap.ego)  # state before the passage, as the LB
        metres = self._lane_progress.step(xy)
        if outside and metres > 0.0:
            self._outside_m += metres
            if self._outside_xy is None:
                self._outside_xy = (snap.ego.x, snap.ego.y)


def evaluate(route: Route, static_map: StaticMap, snapshots: Iterable[Snapshot]) -> Criteria:
    """Pure fold: run ``update`` over the snapshots until a termination, then ``finish``."""
    crit = Criteria(route, static_map)
    for snap in snapshots:
        crit.update(snap)
        if crit.termination is not None:
            break
    crit.finish()
    return crit
