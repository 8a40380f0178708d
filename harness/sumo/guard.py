"""The autopilot's privileged perception of what SUMO's driver model does not see.

SUMO's car-following model ignores pedestrians off its lanes (walking areas, scripted crossers
placed with moveToXY), our kerb-side parked obstacles, and foes that break the junction's rules;
the autopilot, like CARLA's privileged expert, stops for them. Pure function of one snapshot's boxes.

One rule per kind of actor, the same for scripted (scenario) and background actors
(docs/expert_stops.md). Every rule looks at the *path corridor*: the route ahead shifted to run
through the ego's centre (harness/sense/corridor.py), out to a reach that grows with speed,
``ego half length + margin + v^2 / (2 GUARD_DECEL_MPS2)``, and never beyond the reach of the
visible-cause rule (harness/sense/visible_cause.py), so a guard stop is always explained by the BEV:

- pedestrian: its centre, now or walking on at constant velocity for up to ``PED_PREDICT_S``, within
  ``0.5 ego width + 0.5 its size + PED_LATERAL_MARGIN_M`` of the corridor's centreline, ahead within
  the reach (margin ``PED_MARGIN_M``). Decided before a junction: approaching one, the reach covers the
  junction out to its far side (within the visible reach), so the ego stops at its stop line rather than
  on a crossing; inside a junction the lateral margin shrinks to ``PED_COMMITTED_LATERAL_MARGIN_M``;
- pedestrian on a crossing: a crossing the corridor enters ahead of the front bumper, within the
  pedestrian reach, has a pedestrian's centre on it (now or walking on for up to ``PED_PREDICT_S``): the
  ego stops before the crossing instead of on it (a standing ego on a crossing is walked into, and blocks
  the pedestrians it waits for); a crossing the bumper is already on is left to the pedestrian rule;
- static obstacle: a point of its box within ``0.5 ego width + OBSTACLE_LATERAL_MARGIN_M``, ahead
  within the reach (margin ``OBSTACLE_MARGIN_M``);
- vehicle: a point of its box within ``0.5 ego width + VEHICLE_LATERAL_MARGIN_M``, ahead within the
  reach at the *closing* speed (margin ``VEHICLE_MARGIN_M``: a leader SUMO follows never trips it),
  or on a collision course: ahead of the ego's centre, moving, and at constant velocity its box
  overlaps the ego's (driving on along the route) within ``COURSE_BASE_S + v / GUARD_DECEL_MPS2`` s.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from harness.records import Boxes, EgoState
from harness.sense.corridor import path_coordinates, through_ego
from harness.sense.visible_cause import visible_reach_m

GUARD_DECEL_MPS2 = 4.0  # [m/s^2] the reach grows by the braking distance at this deceleration (SUMO brakes at 6)
PED_MARGIN_M = 9.0  # [m] a pedestrian this far beyond the front bumper stops a standing ego (as before)
PED_LATERAL_MARGIN_M = 0.4  # [m] lateral margin beyond the two half widths (0.7 stopped the ego hard for a pedestrian walking the pavement 1 m beside it)
PED_COMMITTED_LATERAL_MARGIN_M = 0.1  # [m] ... inside a junction, where the ego is committed: only what it would
#                                       touch stops it (0.4 stopped it on a crossing for a pedestrian waiting at
#                                       the far kerb 1.4 m from the path, and another walked into it: town05_like_02)
PED_PREDICT_S = 2.0  # [s] a walking pedestrian is also checked where it will be (constant velocity) this far ahead
OBSTACLE_MARGIN_M = 8.0  # [m] as PED_MARGIN_M, for a static obstacle
OBSTACLE_LATERAL_MARGIN_M = 0.1  # [m] a parked car protruding to 0.3 m of the ego's side is passed
VEHICLE_MARGIN_M = 2.0  # [m] below SUMO's minGap (2.5 m): the queue SUMO keeps never trips it
VEHICLE_LATERAL_MARGIN_M = 0.1  # [m]
COURSE_BASE_S = 1.5  # [s] the collision-course horizon at standstill ...
COURSE_MAX_S = 4.0  # [s] ... growing with the ego's stopping time up to this
COURSE_STEP_S = 0.25  # [s]
COURSE_LON_MARGIN_M = 1.0  # [m] boxes this close along the ego's predicted heading ...
COURSE_LAT_MARGIN_M = VEHICLE_LATERAL_MARGIN_M  # [m] ... and across it overlap (the corridor's width)
COURSE_MIN_ACTOR_SPEED_MPS = 0.5  # [m/s] only a moving car can be on a collision course
COURSE_MIN_EGO_SPEED_MPS = 2.0  # [m/s] a standing ego is predicted to start at this speed (so it stays put)
CROSSING_END_MARGIN_M = 0.3  # [m] a pedestrian counts as on a crossing between its kerbs shrunk by this ...
CROSSING_SIDE_MARGIN_M = 0.3  # [m] ... and within half its width + this of its centreline (now or walking on)
CROSSING_NOSE_SLACK_M = 0.3  # [m] a crossing whose entry the front bumper has passed by more than this is the ego's
CROSSING_SAMPLE_M = 0.5  # [m] spacing of the points along a crossing where the corridor meets it
CORRIDOR_LENGTH_M = 60.0  # [m] a corridor without a route runs this far along the heading


def reach_m(ego: EgoState, margin_m: float, closing_mps: float | np.ndarray | None = None) -> np.ndarray:
    """[m] arc length from the ego centre a rule watches: ``0.5 L + margin + v^2 / (2 a)``, with v the
    ego's speed or the given closing speed(s), capped at the visible-cause reach."""
    v = np.maximum(ego.speed if closing_mps is None else closing_mps, 0.0)
    reach = 0.5 * ego.length + margin_m + v * v / (2.0 * GUARD_DECEL_MPS2)
    return np.minimum(reach, visible_reach_m(ego.speed, ego.length))


def _box_samples(boxes: Boxes) -> np.ndarray:
    """Corners, edge midpoints and centre of each box: float [N, 9, 2] world [m]."""
    c, s = np.cos(boxes.yaw), np.sin(boxes.yaw)  # [N]
    f = np.array([-0.5, 0.0, 0.5])
    u, w = np.meshgrid(f, f, indexing="ij")  # [3, 3] fractions of length, width
    dx = u.reshape(1, -1) * boxes.length[:, None]  # [N, 9]
    dy = w.reshape(1, -1) * boxes.width[:, None]  # [N, 9]
    x = boxes.xy[:, 0:1] + dx * c[:, None] - dy * s[:, None]
    y = boxes.xy[:, 1:2] + dx * s[:, None] + dy * c[:, None]
    return np.stack([x, y], axis=-1)


def _boxes_in_path(corridor: np.ndarray, boxes: Boxes, half_m: float, reach: np.ndarray) -> np.ndarray:
    """bool [N]: some sample point of a box lies within ``half_m`` of the corridor, at arc (0, reach [N]]."""
    pts = _box_samples(boxes)  # [N, 9, 2]
    arc, off = path_coordinates(corridor, pts.reshape(-1, 2))
    arc, off = arc.reshape(len(boxes), -1), off.reshape(len(boxes), -1)  # [N, 9]
    return ((arc > 0.0) & (arc <= reach[:, None]) & (np.abs(off) <= half_m)).any(axis=1)


def _heading_along(corridor: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """Unit direction float [N, 2] of the corridor's segment nearest to each point float [N, 2]."""
    seg = np.diff(corridor, axis=0)  # [P-1, 2]
    mid = 0.5 * (corridor[1:] + corridor[:-1])  # [P-1, 2]
    k = np.argmin(np.linalg.norm(xy[:, None, :] - mid[None], axis=-1), axis=1)  # [N]
    d = seg[k]
    return d / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)


def _ego_course(ego: EgoState, corridor: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The ego's predicted centre float [S, 2] and heading float [S] at times t [S] [s], driving along the
    corridor at its current speed (at least COURSE_MIN_EGO_SPEED_MPS)."""
    v = max(ego.speed, COURSE_MIN_EGO_SPEED_MPS)
    seg = np.diff(corridor, axis=0)  # [P-1, 2]
    cum = np.concatenate([[0.0], np.cumsum(np.maximum(np.linalg.norm(seg, axis=1), 1e-9))])  # [P]
    s = np.minimum(v * t, cum[-1])  # [S]
    xy = np.stack([np.interp(s, cum, corridor[:, 0]), np.interp(s, cum, corridor[:, 1])], axis=1)  # [S, 2]
    k = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)  # [S]
    return xy, np.arctan2(seg[k, 1], seg[k, 0])


def on_collision_course(ego: EgoState, corridor: np.ndarray, vehicles: Boxes) -> np.ndarray:
    """bool [N]: moving at constant velocity, does each vehicle's box overlap the ego's (driving on along
    the corridor) within the horizon COURSE_BASE_S + v / GUARD_DECEL_MPS2 (at most COURSE_MAX_S)?"""
    horizon = min(COURSE_BASE_S + max(ego.speed, 0.0) / GUARD_DECEL_MPS2, COURSE_MAX_S)
    t = np.arange(0.0, horizon + 1e-9, COURSE_STEP_S)  # [S] [s]
    exy, eyaw = _ego_course(ego, corridor, t)  # [S, 2], [S]
    vx, vy = vehicles.speed * np.cos(vehicles.yaw), vehicles.speed * np.sin(vehicles.yaw)  # [N]
    ax = vehicles.xy[None, :, 0] + vx[None] * t[:, None]  # [S, N]
    ay = vehicles.xy[None, :, 1] + vy[None] * t[:, None]
    c, s = np.cos(eyaw)[:, None], np.sin(eyaw)[:, None]  # [S, 1]
    dx = (ax - exy[:, 0:1]) * c + (ay - exy[:, 1:2]) * s  # [S, N] along the ego's predicted heading
    dy = -(ax - exy[:, 0:1]) * s + (ay - exy[:, 1:2]) * c  # [S, N] across it
    rel = vehicles.yaw[None, :] - eyaw[:, None]  # [S, N] relative heading
    ext_x = 0.5 * (np.abs(vehicles.length * np.cos(rel)) + np.abs(vehicles.width * np.sin(rel)))  # [S, N]
    ext_y = 0.5 * (np.abs(vehicles.length * np.sin(rel)) + np.abs(vehicles.width * np.cos(rel)))
    hit = (np.abs(dx) < 0.5 * ego.length + ext_x + COURSE_LON_MARGIN_M) & \
          (np.abs(dy) < 0.5 * ego.width + ext_y + COURSE_LAT_MARGIN_M)
    ahead = dx[0] > 0.0  # [N] cars behind the ego's centre now are not what braking avoids
    moving = vehicles.speed >= COURSE_MIN_ACTOR_SPEED_MPS  # [N] a standing car is the corridor rule's
    return np.asarray(hit[1:].any(axis=0) & ahead & moving)  # t = 0 is where they stand now: the corridor rule's business


def _pedestrian_in_path(ego: EgoState, corridor: np.ndarray, peds: Boxes, reach: float,
                        margin_m: float) -> np.ndarray:
    """bool [N]: the pedestrian's centre, now or walking on at constant velocity for up to PED_PREDICT_S,
    lies within the pedestrian half width (lateral ``margin_m``) of the corridor and ahead within ``reach`` [m]."""
    t = np.arange(0.0, PED_PREDICT_S + 1e-9, COURSE_STEP_S)  # [S] [s]
    vx, vy = peds.speed * np.cos(peds.yaw), peds.speed * np.sin(peds.yaw)  # [N]
    xy = peds.xy[None] + t[:, None, None] * np.stack([vx, vy], axis=1)[None]  # [S, N, 2]
    arc, off = path_coordinates(corridor, xy.reshape(-1, 2))
    arc, off = arc.reshape(len(t), -1), off.reshape(len(t), -1)  # [S, N]
    half = 0.5 * ego.width + 0.5 * np.maximum(peds.width, peds.length) + margin_m  # [N]
    return np.asarray(((arc > 0.0) & (arc <= reach) & (np.abs(off) < half[None])).any(axis=0))


def _peds_on_crossing(peds: Boxes, shape: np.ndarray, width: float) -> bool:
    """Is a pedestrian's centre, now or walking on at constant velocity for up to PED_PREDICT_S, on the
    crossing with centreline ``shape`` float [K, 2] (kerb to kerb) and ``width`` [m]?"""
    a, b = shape[0], shape[-1]
    d = b - a
    length = float(np.linalg.norm(d))
    if length < 1e-6:
        return False
    u = d / length  # [2] along the crossing
    t = np.arange(0.0, PED_PREDICT_S + 1e-9, COURSE_STEP_S)  # [S] [s]
    vel = peds.speed[:, None] * np.stack([np.cos(peds.yaw), np.sin(peds.yaw)], axis=1)  # [N, 2]
    xy = peds.xy[None] + t[:, None, None] * vel[None]  # [S, N, 2]
    rel = xy - a  # [S, N, 2]
    along = rel @ u  # [S, N]
    across = np.abs(rel[..., 0] * u[1] - rel[..., 1] * u[0])  # [S, N]
    on = (along > CROSSING_END_MARGIN_M) & (along < length - CROSSING_END_MARGIN_M) & \
         (across < 0.5 * width + CROSSING_SIDE_MARGIN_M)
    return bool(on.any())


def _crossing_entry(ego: EgoState, corridor: np.ndarray, shape: np.ndarray, width: float) -> float:
    """[m] arc from the ego centre at which the corridor enters the crossing (inf where it does not cross it)."""
    seg = np.diff(shape, axis=0)  # [K-1, 2]
    n = np.maximum(np.ceil(np.linalg.norm(seg, axis=1) / CROSSING_SAMPLE_M).astype(int), 1)  # [K-1]
    pts = np.vstack([shape[i] + np.linspace(0.0, 1.0, n[i], endpoint=False)[:, None] * seg[i]
                     for i in range(len(seg))] + [shape[-1:]])  # [M, 2]
    arc, off = path_coordinates(corridor, pts)
    hit = np.isfinite(arc) & (arc > 0.0) & (np.abs(off) <= 0.5 * ego.width + 0.5 * CROSSING_SAMPLE_M)
    return float(arc[hit].min() - 0.5 * width) if hit.any() else float("inf")


def _crossing_occupied(ego: EgoState, corridor: np.ndarray, peds: Boxes,
                       crossings: Sequence[tuple[np.ndarray, float]]) -> bool:
    """A crossing the corridor enters ahead of the front bumper, within the pedestrian reach, has a
    pedestrian on it (now or walking on): stop before it, so the ego never stands on a crossing in the
    way of the pedestrians on it. A crossing the bumper is already on is left to the pedestrian rule."""
    reach = float(reach_m(ego, PED_MARGIN_M))
    nose = 0.5 * ego.length
    for shape, width in crossings:
        entry = _crossing_entry(ego, corridor, shape, width)
        if nose - CROSSING_NOSE_SLACK_M < entry <= reach and _peds_on_crossing(peds, shape, width):
            return True
    return False


def _closing_speed(ego: EgoState, corridor: np.ndarray, vehicles: Boxes) -> np.ndarray:
    """[m/s] float [N]: the ego's speed minus each vehicle's velocity along the corridor where it is."""
    d = _heading_along(corridor, vehicles.xy)  # [N, 2]
    along = vehicles.speed * (np.cos(vehicles.yaw) * d[:, 0] + np.sin(vehicles.yaw) * d[:, 1])  # [N]
    return max(ego.speed, 0.0) - along


def corridor_of(ego: EgoState, path: np.ndarray | None) -> np.ndarray:
    """The path corridor float [P, 2] world [m]: ``path`` (the route ahead) shifted through the ego's centre."""
    return through_ego(path if path is not None else np.zeros((0, 2)), np.array([ego.x, ego.y]), ego.yaw,
                       CORRIDOR_LENGTH_M)


def obstacles_in_path(ego: EgoState, obstacles: Boxes, path: np.ndarray | None, ahead_m: float) -> np.ndarray:
    """bool [N]: the static obstacle rule's corridor test out to ``ahead_m`` [m] of arc from the ego centre
    (the world also asks it of the lane beside the ego, to change lanes before it has to stop)."""
    if not len(obstacles):
        return np.zeros(0, dtype=bool)
    corridor = corridor_of(ego, path)
    return _boxes_in_path(corridor, obstacles, 0.5 * ego.width + OBSTACLE_LATERAL_MARGIN_M,
                          np.full(len(obstacles), float(ahead_m)))


def autopilot_hazard(ego: EgoState, pedestrians: Boxes, scripted: set[str], obstacles: Boxes,
                     vehicles: Boxes | None = None, path: np.ndarray | None = None,
                     crossings: Sequence[tuple[np.ndarray, float]] = (), in_junction: bool = False,
                     junction_end_m: float | None = None) -> bool:
    """True when the autopilot must stand still this tick.

    ``path`` float [P, 2] is the route ahead of the ego [m] (1 m spacing, from about the ego on);
    without it the corridor runs straight along the ego's heading. ``scripted`` (the scenario actors'
    ids) is accepted for the world's call but changes nothing: every actor of a kind gets one rule.
    ``crossings``: (centreline float [K, 2] kerb to kerb [m], width [m]) of the pedestrian crossings near
    the ego. ``in_junction``: the ego is on a junction's internal lane (the pedestrian margin shrinks).
    ``junction_end_m`` [m]: from the front bumper to the far side of the junction ahead (None inside one
    or with none ahead): the pedestrian reach covers it.
    """
    del scripted  # one rule per kind, scripted or background (docs/expert_stops.md)
    corridor = corridor_of(ego, path)  # [P, 2] world [m]
    across = None if junction_end_m is None or in_junction else \
        min(0.5 * ego.length + junction_end_m, visible_reach_m(ego.speed, ego.length))  # [m] the junction ahead
    ped_reach = float(reach_m(ego, PED_MARGIN_M)) if across is None else max(float(reach_m(ego, PED_MARGIN_M)), across)
    ped_margin = PED_COMMITTED_LATERAL_MARGIN_M if in_junction else PED_LATERAL_MARGIN_M
    if len(pedestrians) and _pedestrian_in_path(ego, corridor, pedestrians, ped_reach, ped_margin).any():
        return True
    if len(pedestrians) and crossings and _crossing_occupied(ego, corridor, pedestrians, crossings):
        return True
    if len(obstacles):
        reach = np.full(len(obstacles), reach_m(ego, OBSTACLE_MARGIN_M))
        if _boxes_in_path(corridor, obstacles, 0.5 * ego.width + OBSTACLE_LATERAL_MARGIN_M, reach).any():
            return True
    if vehicles is not None and len(vehicles):
        reach = reach_m(ego, VEHICLE_MARGIN_M, _closing_speed(ego, corridor, vehicles))  # [N]
        if _boxes_in_path(corridor, vehicles, 0.5 * ego.width + VEHICLE_LATERAL_MARGIN_M, reach).any():
            return True
        if on_collision_course(ego, corridor, vehicles).any():
            return True
    return False
