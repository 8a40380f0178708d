"""Route-derived parts of an Observation: target point, command, route ahead (pure)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harness.geometry import world_to_ego
from harness.records import EgoState
from harness.route import Route

TARGET_SPACING_M = 50.0  # [m] route downsampled for target points (TransFuser's route planner)
TARGET_MIN_DIST_M = 7.5  # [m] target points closer than this are skipped (TransFuser)
ROUTE_AHEAD_POINTS = 64  # route points (1 m) given to the policy
PROGRESS_WINDOW = 50  # route points searched ahead of the last progress index


@dataclass
class RouteTracker:
    """Tracks the nearest route point ahead of the ego (windowed, monotonic)."""

    route: Route
    index: int = 0
    target_index: int = 0

    def __post_init__(self) -> None:
        m = len(self.route.points)
        self._targets = np.unique(np.append(np.arange(0, m, int(TARGET_SPACING_M)), m - 1))  # [K]

    def update(self, ego: EgoState) -> None:
        pts = self.route.points
        hi = min(self.index + PROGRESS_WINDOW, len(pts))
        d = np.linalg.norm(pts[self.index:hi] - np.array([ego.x, ego.y]), axis=1)  # [W]
        self.index += int(np.argmin(d))
        while self.target_index < len(self._targets) - 1:
            p = pts[self._targets[self.target_index]]
            if self._targets[self.target_index] > self.index and np.hypot(p[0] - ego.x, p[1] - ego.y) >= TARGET_MIN_DIST_M:
                break
            self.target_index += 1

    def target_point(self, ego: EgoState) -> np.ndarray:
        """float32 [2] next target point in the ego frame [m]."""
        p = self.route.points[self._targets[self.target_index]][None, :]  # [1, 2]
        return world_to_ego(p, ego.x, ego.y, ego.yaw)[0].astype(np.float32)

    def command(self) -> int:
        return int(self.route.commands[self.index])

    def route_ahead_world(self) -> np.ndarray:
        """float64 [M, 2] route points from the current index on [m], world frame."""
        return self.route.points[self.index:self.index + ROUTE_AHEAD_POINTS]

    def route_ahead(self, ego: EgoState) -> np.ndarray:
        """float32 [M, 2] route points ahead in the ego frame [m]."""
        return world_to_ego(self.route_ahead_world(), ego.x, ego.y, ego.yaw).astype(np.float32)
