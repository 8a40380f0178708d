"""Follows the route centreline ahead at a constant speed and ignores signals, signs and actors.

Self-contained (numpy + the public harness API only), so a test can copy this file
anywhere and load it as ``path/to/signal_ignorer.py:SignalIgnorer``.
"""

from __future__ import annotations

import numpy as np

from harness import Observation, Plan, RouteInfo

HORIZON = 8  # T waypoints at 0.5 s


def along_route(route_ahead: np.ndarray, distances: np.ndarray) -> np.ndarray:
    """float32 [T, 2] points at the given arc distances [m] beyond the route point nearest the ego.

    route_ahead: float [M, 2] route centreline ahead, ego frame [m]; distances: float [T] [m].
    """
    pts = np.asarray(route_ahead, dtype=np.float64)  # [M, 2]
    if len(pts) < 2:
        return np.zeros((len(distances), 2), dtype=np.float32)
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])  # [M] [m]
    s0 = s[int(np.argmin(np.linalg.norm(pts, axis=1)))]  # arc length of the point nearest the ego
    target = s0 + np.asarray(distances, dtype=np.float64)  # [T] [m]
    x = np.interp(target, s, pts[:, 0])  # [T]
    y = np.interp(target, s, pts[:, 1])  # [T]
    beyond = np.maximum(target - s[-1], 0.0)  # [T] [m] past the route's last point: drive on straight
    d = (pts[-1] - pts[-2]) / max(float(np.linalg.norm(pts[-1] - pts[-2])), 1e-9)  # [2] last direction
    return np.stack([x + beyond * d[0], y + beyond * d[1]], axis=1).astype(np.float32)


class SignalIgnorer:
    privileged = False

    def __init__(self, speed: float = 8.0) -> None:
        self.speed = float(speed)  # [m/s]

    def reset(self, route: RouteInfo) -> None:
        pass

    def plan(self, obs: Observation) -> Plan:
        return Plan(along_route(obs.route_ahead, self.speed * 0.5 * np.arange(1, HORIZON + 1)))
