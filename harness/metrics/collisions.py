"""Collisions (``CollisionTest``, SPEC §7): the ego's box against pedestrians, vehicles, obstacles and the map's
polygons, de-duplicated as the leaderboard does. The semantics are written once, in ``harness.metrics.criteria``.
"""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import shapely

from harness.geometry import box_corners, boxes_overlap
from harness.records import Boxes, EgoState, InfractionEvent, Snapshot
from harness.sense.static_map import StaticMap

# --- collisions -------------------------------------------------------------------------
COLLISION_MIN_AREA_M = 3.0  # [m] (LB) atomic_criteria.py CollisionTest.MIN_AREA_OF_COLLISION
COLLISION_MAX_AREA_M = 5.0  # [m] (LB) atomic_criteria.py CollisionTest.MAX_AREA_OF_COLLISION
COLLISION_MAX_ID_TIME_S = 5.0  # [s] (LB) atomic_criteria.py CollisionTest.MAX_ID_TIME
# [m] pedestrian collision boxes are at least this big: CARLA's walker bounding box is ~0.37 m
# across, SUMO's default pedestrian 0.215 x 0.478 m (the BEV inflates them to 0.8 m, SPEC §5)
PEDESTRIAN_MIN_SIZE_M = 0.4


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


def polygon_of(shape: np.ndarray) -> shapely.Geometry | None:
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


class Collisions:
    """CollisionTest: own box test plus SUMO's reports, with the LB's de-duplication."""

    def __init__(self, static_map: StaticMap) -> None:
        shaped = [(p, polygon_of(p.shape)) for p in static_map.polygons]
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
