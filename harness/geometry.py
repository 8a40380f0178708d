"""Frames, oriented boxes and polylines (pure numpy)."""

from __future__ import annotations

import math

import numpy as np


def wrap_angle(a: float) -> float:
    """Wrap an angle to [-pi, pi) [rad]."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def world_to_ego(points: np.ndarray, x: float, y: float, yaw: float) -> np.ndarray:
    """World points float [N, 2] -> ego frame (x forward, y left) float [N, 2] [m]."""
    c, s = math.cos(yaw), math.sin(yaw)
    d = np.asarray(points, dtype=np.float64) - np.array([x, y])  # [N, 2]
    return np.stack([d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c], axis=1)


def ego_to_world(points: np.ndarray, x: float, y: float, yaw: float) -> np.ndarray:
    """Ego-frame points float [N, 2] -> world frame float [N, 2] [m]."""
    c, s = math.cos(yaw), math.sin(yaw)
    p = np.asarray(points, dtype=np.float64)  # [N, 2]
    return np.stack([x + p[:, 0] * c - p[:, 1] * s, y + p[:, 0] * s + p[:, 1] * c], axis=1)


def box_corners(
    xy: np.ndarray, yaw: np.ndarray, length: np.ndarray, width: np.ndarray
) -> np.ndarray:
    """Corners of N oriented boxes, float64 [N, 4, 2] [m], counter-clockwise from front-left.

    xy [N, 2] centres, yaw [N] [rad], length/width [N] [m].
    """
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    c, s = np.cos(yaw), np.sin(yaw)  # [N]
    hl, hw = 0.5 * np.asarray(length), 0.5 * np.asarray(width)  # [N]
    local = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])  # [4, 2]
    lx = local[None, :, 0] * hl[:, None]  # [N, 4]
    ly = local[None, :, 1] * hw[:, None]  # [N, 4]
    wx = xy[:, None, 0] + lx * c[:, None] - ly * s[:, None]  # [N, 4]
    wy = xy[:, None, 1] + lx * s[:, None] + ly * c[:, None]  # [N, 4]
    return np.stack([wx, wy], axis=2)


def boxes_overlap(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Separating-axis test of one convex quad against N quads.

    a: float [4, 2] corners; b: float [N, 4, 2] corners. Returns bool [N]:
    True where the boxes overlap (touching edges count as overlap).
    """
    b = np.asarray(b, dtype=np.float64).reshape(-1, 4, 2)
    if len(b) == 0:
        return np.zeros(0, dtype=bool)
    a = np.asarray(a, dtype=np.float64)
    edges_a = np.roll(a, -1, axis=0) - a  # [4, 2]
    edges_b = np.roll(b, -1, axis=1) - b  # [N, 4, 2]
    axes_a = np.broadcast_to(np.stack([-edges_a[:, 1], edges_a[:, 0]], 1), (len(b), 4, 2))
    axes_b = np.stack([-edges_b[..., 1], edges_b[..., 0]], axis=2)  # [N, 4, 2]
    axes = np.concatenate([axes_a, axes_b], axis=1)  # [N, 8, 2]
    proj_a = np.einsum("nkd,pd->nkp", axes, a)  # [N, 8, 4]
    proj_b = np.einsum("nkd,npd->nkp", axes, b)  # [N, 8, 4]
    separated = (proj_a.max(2) < proj_b.min(2)) | (proj_b.max(2) < proj_a.min(2))  # [N, 8]
    return ~separated.any(axis=1)


def polyline_length(points: np.ndarray) -> float:
    """Length of a polyline float [P, 2] [m]."""
    if len(points) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())


def resample_polyline(points: np.ndarray, spacing: float) -> np.ndarray:
    """Points float [P, 2] -> float [M, 2] at ``spacing`` [m] along the arc, ends kept."""
    pts = np.asarray(points, dtype=np.float64)
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)  # [P-1]
    keep = np.concatenate([[True], seg > 1e-9])
    pts = pts[keep]
    if len(pts) < 2:
        return pts.copy()
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])  # [P]
    n = max(int(math.floor(s[-1] / spacing)), 1)
    targets = np.arange(n + 1) * spacing  # [M]
    if s[-1] - targets[-1] > 1e-6:
        targets = np.append(targets, s[-1])
    x = np.interp(targets, s, pts[:, 0])
    y = np.interp(targets, s, pts[:, 1])
    return np.stack([x, y], axis=1)


def polyline_headings(points: np.ndarray) -> np.ndarray:
    """Heading at each point of a polyline float [P, 2] -> float [P] [rad] (forward difference)."""
    d = np.diff(points, axis=0)  # [P-1, 2]
    d = np.vstack([d, d[-1:]])  # [P, 2]
    return np.arctan2(d[:, 1], d[:, 0])


def nearest_point_on_polyline(p: np.ndarray, polyline: np.ndarray) -> np.ndarray:
    """The point float [2] of a polyline [P, 2] nearest to a point [2] [m] (its first point when P = 1)."""
    a = polyline[:-1]  # [S, 2]
    b = polyline[1:]  # [S, 2]
    if len(a) == 0:
        return np.asarray(polyline[0], dtype=np.float64)
    ab = b - a
    t = np.clip(np.einsum("sd,sd->s", p - a, ab) / np.maximum(np.einsum("sd,sd->s", ab, ab), 1e-12), 0, 1)
    proj = a + t[:, None] * ab  # [S, 2] the foot on each segment
    return proj[int(np.argmin(np.linalg.norm(proj - p, axis=1)))]


def point_segment_distance(p: np.ndarray, polyline: np.ndarray) -> float:
    """Euclidean distance from a point [2] to a polyline [P, 2] [m]."""
    return float(np.linalg.norm(nearest_point_on_polyline(p, polyline) - p))
