"""constant-velocity: follows the route centreline at a constant 8 m/s, ignores everyone."""

from __future__ import annotations

import numpy as np

from harness import Observation, Plan, RouteInfo

SPEED_MPS = 8.0  # [m/s]
HORIZON = 8  # T waypoints at 0.5 s


def waypoints_along(route_ahead: np.ndarray, speed: float, horizon: int = HORIZON) -> np.ndarray:
    """float32 [T, 2] points at speed·0.5·k m along the route ahead (ego frame), k = 1..T."""
    pts = np.asarray(route_ahead, dtype=np.float64)  # [M, 2]
    if len(pts) < 2:
        return np.zeros((horizon, 2), dtype=np.float32)
    # beyond the route's end, go straight on (so the ego drives past the end instead of stopping short)
    d = pts[-1] - pts[-2]
    pts = np.vstack([pts, pts[-1] + d / max(float(np.linalg.norm(d)), 1e-9) * speed * 0.5 * horizon])
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])  # [M]
    s0 = s[int(np.argmin(np.linalg.norm(pts, axis=1)))]  # arc length at the point nearest the ego
    targets = s0 + speed * 0.5 * np.arange(1, horizon + 1)  # [T]
    x = np.interp(targets, s, pts[:, 0])
    y = np.interp(targets, s, pts[:, 1])
    return np.stack([x, y], axis=1).astype(np.float32)


class ConstantVelocityPolicy:
    privileged = False

    def reset(self, route: RouteInfo) -> None:
        pass

    def plan(self, obs: Observation) -> Plan:
        return Plan(waypoints_along(obs.route_ahead, SPEED_MPS), mode="instant")
