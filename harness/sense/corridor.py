"""The path corridor: the route ahead as the ego will drive it, and where points lie along and across it.

Pure numpy, shared by the autopilot's guard (harness/sumo/guard.py) and the visible-cause rule
(harness/sense/visible_cause.py), so that what stops the expert and what explains a stop in the BEV
measure distance the same way. Route points are one lane's centreline; SUMO's driver may drive the
ego in a neighbouring lane of the same edge, so the corridor is the route shifted sideways to run
through the ego's centre (:func:`through_ego`).
"""

from __future__ import annotations

import numpy as np

MIN_VERTEX_GAP_M = 0.05  # [m] route vertices closer than this ahead of the ego are dropped (no zero-length segment)


def _vertex_normals(path: np.ndarray) -> np.ndarray:
    """Unit left normals float [P, 2] at the vertices of ``path`` float [P, 2] (averaged at joins)."""
    seg = np.diff(path, axis=0)  # [P-1, 2]
    seg = seg / np.maximum(np.linalg.norm(seg, axis=1, keepdims=True), 1e-9)
    n = np.stack([-seg[:, 1], seg[:, 0]], axis=1)  # [P-1, 2]
    nv = np.vstack([n[:1], n[:-1] + n[1:], n[-1:]])  # [P, 2]
    return nv / np.maximum(np.linalg.norm(nv, axis=1, keepdims=True), 1e-9)


def path_coordinates(path: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points float [N, 2] -> (arc length along ``path`` [N], signed offset, + left [N]) [m].

    ``path`` float [P, 2], P >= 2. A point whose foot falls before the path's start gets arc
    -inf, beyond its end +inf.
    """
    seg = np.diff(path, axis=0)  # [P-1, 2]
    seg_len = np.maximum(np.linalg.norm(seg, axis=1), 1e-9)  # [P-1]
    cum = np.concatenate([[0.0], np.cumsum(seg_len)])  # [P]
    rel = points[:, None, :] - path[None, :-1, :]  # [N, P-1, 2]
    u_raw = (rel * seg[None]).sum(-1) / seg_len[None] ** 2  # [N, P-1]
    u = np.clip(u_raw, 0.0, 1.0)
    foot = path[None, :-1, :] + u[..., None] * seg[None]  # [N, P-1, 2]
    dist = np.linalg.norm(points[:, None, :] - foot, axis=-1)  # [N, P-1]
    k = np.argmin(dist, axis=1)  # [N] nearest segment
    n = np.arange(len(points))
    arc = cum[k] + u[n, k] * seg_len[k]  # [N]
    cross = seg[k, 0] * rel[n, k, 1] - seg[k, 1] * rel[n, k, 0]  # [N] > 0: left of the path
    before = (k == 0) & (u_raw[n, k] < 0.0)
    after = (k == len(seg) - 1) & (u_raw[n, k] > 1.0)
    arc = np.where(before, -np.inf, np.where(after, np.inf, arc))
    return arc, np.where(cross >= 0.0, 1.0, -1.0) * dist[n, k]


def through_ego(path: np.ndarray, ego_xy: np.ndarray, ego_yaw: float, length_m: float) -> np.ndarray:
    """The corridor's centreline float [P', 2]: ``path`` float [P, 2] (the route ahead, from about the
    ego on; may be empty) shifted sideways by the ego's offset from it, starting at the ego's centre.

    With fewer than 2 route points: a straight line of ``length_m`` along the ego's heading.
    """
    ego_xy = np.asarray(ego_xy, dtype=np.float64).reshape(2)
    path = np.asarray(path, dtype=np.float64).reshape(-1, 2)
    if len(path) < 2:
        return np.stack([ego_xy, ego_xy + length_m * np.array([np.cos(ego_yaw), np.sin(ego_yaw)])])
    arc, off = path_coordinates(path, ego_xy[None])
    shifted = path + off[0] * _vertex_normals(path)  # [P, 2]
    seg_len = np.linalg.norm(np.diff(shifted, axis=0), axis=1)  # [P-1]
    cum = np.concatenate([[0.0], np.cumsum(seg_len)])  # [P]
    start = arc[0] if np.isfinite(arc[0]) else 0.0  # -inf: the ego before the path's start
    keep = cum > start + MIN_VERTEX_GAP_M  # the vertices ahead of the ego
    return np.vstack([ego_xy, shifted[keep]]) if keep.any() else np.stack([ego_xy, shifted[-1]])
