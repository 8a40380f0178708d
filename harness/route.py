"""A resolved route: edges, lanes and a 1 m centreline, world frame (pure data)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

ROUTE_POINT_SPACING_M = 1.0  # [m] SPEC §7: route densified to 1 m points
TIMEOUT_S_PER_M = 0.8  # [s/m] (LB) route timeout = int(0.8 * length + 5)
TIMEOUT_OFFSET_S = 5.0  # [s] (LB)

COMMAND_LANE_FOLLOW = 0
COMMAND_LEFT = 1
COMMAND_RIGHT = 2
COMMAND_STRAIGHT = 3


def route_time_limit(length_m: float) -> float:
    """SPEC §7 / leaderboard RouteTimeoutTest: int(0.8 s/m * length + 5 s) [s]."""
    return float(int(TIMEOUT_S_PER_M * length_m + TIMEOUT_OFFSET_S))


@dataclass(frozen=True)
class Route:
    id: str
    index: int  # position in its suite (leaderboard "RouteScenario_<index>")
    edges: tuple[str, ...]  # SUMO edge path (normal edges only)
    lanes: tuple[str, ...]  # lane sequence driven, internal junction lanes included
    points: np.ndarray  # float64 [M, 2] centreline at 1 m spacing [m], world frame
    commands: np.ndarray  # int8 [M] navigation command at each point (COMMAND_*)
    lane_of_point: np.ndarray  # int32 [M] index into ``lanes`` of each point

    @property
    def length_m(self) -> float:
        return float(np.linalg.norm(np.diff(self.points, axis=0), axis=1).sum())

    @property
    def time_limit_s(self) -> float:
        return route_time_limit(self.length_m)

    @property
    def start_yaw(self) -> float:
        d = self.points[min(2, len(self.points) - 1)] - self.points[0]
        return math.atan2(float(d[1]), float(d[0]))
