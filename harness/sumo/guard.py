"""The autopilot's privileged perception of what SUMO's driver model does not see.

SUMO's car-following model ignores pedestrians off its lanes (walking areas, scripted
crossers placed with moveToXY) and our kerb-side parked obstacles; the autopilot, like
CARLA's privileged expert, stops for them. Pure function of one snapshot's boxes.
"""

from __future__ import annotations

import numpy as np

from harness.records import Boxes, EgoState

CLOSE_AHEAD_M = 9.0  # [m] any pedestrian this close ahead in the ego's corridor stops it
GUARD_DECEL_MPS2 = 5.0  # [m/s^2] the corridor reaches the ego's braking distance at this deceleration further
CORRIDOR_MARGIN_M = 0.7  # [m] lateral margin beyond the half widths
SCRIPTED_AHEAD_M = 45.0  # [m] a scripted crossing pedestrian this far ahead stops it ...
SCRIPTED_LATERAL_M = 5.0  # [m] ... when this close to its path (it has seen it step out)
COURSE_HORIZON_S = 4.0  # [s] a scripted runner / crossing car predicted (constant velocity) this far ahead ...
COURSE_STEP_S = 0.25  # [s]
COURSE_MIN_GAP_M = 4.5  # [m] ... that comes this close to the ego's predicted centre stops the autopilot
COURSE_MIN_EGO_SPEED_MPS = 2.0  # [m/s] a standing ego is predicted to start at this speed (so it stays put)
OBSTACLE_AHEAD_M = 20.0  # [m] an obstacle overlapping the ego's corridor this far ahead stops it


def _ego_frame(ego: EgoState, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World points float [N, 2] -> (ahead [N], lateral [N]) in the ego frame [m]."""
    c, s = np.cos(ego.yaw), np.sin(ego.yaw)
    d = xy - np.array([ego.x, ego.y])  # [N, 2]
    return d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c


def _arc_lengths(seg_len: np.ndarray) -> np.ndarray:
    """Segment lengths float [P-1] -> arc length at each point of the path float [P] [m]."""
    return np.concatenate([[0.0], np.cumsum(seg_len)])


def _path_frame(path: np.ndarray, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points float [N, 2] -> (arc length along ``path`` [N], distance from it [N]) [m].

    ``path`` float [P, 2] is the route ahead of the ego (first point at the ego, 1 m spacing).
    A point beyond either end gets arc -1 (behind) or +inf (further than the path reaches).
    """
    seg = np.diff(path, axis=0)  # [P-1, 2]
    seg_len = np.maximum(np.linalg.norm(seg, axis=1), 1e-9)  # [P-1]
    cum = _arc_lengths(seg_len)  # [P]
    rel = xy[:, None, :] - path[None, :-1, :]  # [N, P-1, 2]
    u = np.clip((rel * seg[None]).sum(-1) / seg_len[None] ** 2, 0.0, 1.0)  # [N, P-1] position on each segment
    foot = path[None, :-1, :] + u[..., None] * seg[None]  # [N, P-1, 2]
    dist = np.linalg.norm(xy[:, None, :] - foot, axis=-1)  # [N, P-1]
    k = np.argmin(dist, axis=1)  # [N] nearest segment
    n = np.arange(len(xy))
    arc = cum[k] + u[n, k] * seg_len[k]  # [N]
    before = (k == 0) & (u[n, k] <= 0.0)
    after = (k == len(seg) - 1) & (u[n, k] >= 1.0)
    return np.where(before, -1.0, np.where(after, np.inf, arc)), dist[n, k]


def _corridor(ego: EgoState, xy: np.ndarray, path: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """(distance ahead [N], lateral offset [N]) of points from the ego's corridor [m]: along the
    route ahead when given (so a turning ego looks round the corner, not straight over the
    kerb), else along the ego's heading."""
    ahead, lat = _ego_frame(ego, xy)
    if path is None or len(path) < 2:
        return ahead, np.abs(lat)
    arc, dist = _path_frame(path, xy)
    close = (ahead > 0.0) & (ahead < 0.5 * ego.length + 1.0)  # right at the bumper: the heading decides
    return np.where(close, ahead, arc), np.where(close, np.minimum(np.abs(lat), dist), dist)


def _ego_course(ego: EgoState, t: np.ndarray, path: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """The ego's predicted centre at times t [S, 1] [s]: along the route ahead at its current
    speed (at least COURSE_MIN_EGO_SPEED_MPS), else straight along its heading. -> x, y [S, 1]."""
    v = max(ego.speed, COURSE_MIN_EGO_SPEED_MPS)
    if path is None or len(path) < 2:
        return ego.x + v * np.cos(ego.yaw) * t, ego.y + v * np.sin(ego.yaw) * t
    cum = _arc_lengths(np.maximum(np.linalg.norm(np.diff(path, axis=0), axis=1), 1e-9))  # [P]
    s = np.minimum(v * t[:, 0], cum[-1])  # [S]
    return np.interp(s, cum, path[:, 0])[:, None], np.interp(s, cum, path[:, 1])[:, None]


def _on_collision_course(ego: EgoState, xy: np.ndarray, yaw: np.ndarray, speed: np.ndarray,
                         path: np.ndarray | None = None) -> bool:
    """Constant-velocity prediction: will any actor (xy [N, 2], yaw [N], speed [N]) come within
    COURSE_MIN_GAP_M of the ego centre in the next COURSE_HORIZON_S?"""
    t = np.arange(0.0, COURSE_HORIZON_S + 1e-9, COURSE_STEP_S)[:, None]  # [S, 1] [s]
    ego_x, ego_y = _ego_course(ego, t, path)  # [S, 1]
    ax = xy[None, :, 0] + speed[None, :] * np.cos(yaw)[None, :] * t  # [S, N]
    ay = xy[None, :, 1] + speed[None, :] * np.sin(yaw)[None, :] * t
    return bool((np.hypot(ax - ego_x, ay - ego_y) < COURSE_MIN_GAP_M).any())


def autopilot_hazard(ego: EgoState, pedestrians: Boxes, scripted: set[str], obstacles: Boxes,
                     vehicles: Boxes | None = None, path: np.ndarray | None = None) -> bool:
    """True when the autopilot must stand still this tick.

    ``scripted`` holds the ids of scenario actors; scripted vehicles in ``vehicles`` (red-light
    runners, crossing cars) are watched like scripted pedestrians: SUMO's junction model
    assumes every foe keeps the rules, so it would drive into a runner. ``path`` float [P, 2]
    is the route ahead of the ego [m] (1 m spacing, from the ego on); without it the corridor
    runs straight along the ego's heading.
    """
    if vehicles is not None and len(vehicles):
        sel = np.array([vid in scripted for vid in vehicles.ids])
        if sel.any() and _on_collision_course(ego, vehicles.xy[sel], vehicles.yaw[sel], vehicles.speed[sel], path):
            return True
    if len(pedestrians):
        ahead, lat = _corridor(ego, pedestrians.xy, path)
        half = 0.5 * ego.width + 0.5 * np.maximum(pedestrians.width, pedestrians.length) + CORRIDOR_MARGIN_M
        reach = 0.5 * ego.length + CLOSE_AHEAD_M + max(ego.speed, 0.0) ** 2 / (2.0 * GUARD_DECEL_MPS2)  # [m]
        close = (ahead > 0.0) & (ahead < reach) & (lat < half)
        is_scripted = np.array([pid in scripted for pid in pedestrians.ids])
        far = is_scripted & (ahead > 0.0) & (ahead < SCRIPTED_AHEAD_M) & (lat < SCRIPTED_LATERAL_M)
        if bool((close | far).any()):
            return True
    if len(obstacles):
        ahead, lat = _corridor(ego, obstacles.xy, path)
        half = 0.5 * ego.width + 0.5 * obstacles.width
        if bool(((ahead > 0.0) & (ahead < OBSTACLE_AHEAD_M) & (lat < half)).any()):
            return True
    return False
