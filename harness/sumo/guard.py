"""The autopilot's privileged perception of what SUMO's driver model does not see.

SUMO's car-following model ignores pedestrians off its lanes (walking areas, scripted
crossers placed with moveToXY) and our kerb-side parked obstacles; the autopilot, like
CARLA's privileged expert, stops for them. Pure function of one snapshot's boxes.
"""

from __future__ import annotations

import numpy as np

from harness.records import Boxes, EgoState

CLOSE_AHEAD_M = 9.0  # [m] any pedestrian this close ahead in the ego's corridor stops it
CORRIDOR_MARGIN_M = 0.7  # [m] lateral margin beyond the half widths
SCRIPTED_AHEAD_M = 45.0  # [m] a scripted crossing pedestrian this far ahead stops it ...
SCRIPTED_LATERAL_M = 5.0  # [m] ... when this close to its path (it has seen it step out)
OBSTACLE_AHEAD_M = 20.0  # [m] an obstacle overlapping the ego's corridor this far ahead stops it


def _ego_frame(ego: EgoState, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World points float [N, 2] -> (ahead [N], lateral [N]) in the ego frame [m]."""
    c, s = np.cos(ego.yaw), np.sin(ego.yaw)
    d = xy - np.array([ego.x, ego.y])  # [N, 2]
    return d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c


def autopilot_hazard(ego: EgoState, pedestrians: Boxes, scripted: set[str], obstacles: Boxes) -> bool:
    """True when the autopilot must stand still this tick."""
    if len(pedestrians):
        ahead, lat = _ego_frame(ego, pedestrians.xy)
        half = 0.5 * ego.width + 0.5 * np.maximum(pedestrians.width, pedestrians.length) + CORRIDOR_MARGIN_M
        close = (ahead > 0.0) & (ahead < 0.5 * ego.length + CLOSE_AHEAD_M) & (np.abs(lat) < half)
        is_scripted = np.array([pid in scripted for pid in pedestrians.ids])
        far = is_scripted & (ahead > 0.0) & (ahead < SCRIPTED_AHEAD_M) & (np.abs(lat) < SCRIPTED_LATERAL_M)
        if bool((close | far).any()):
            return True
    if len(obstacles):
        ahead, lat = _ego_frame(ego, obstacles.xy)
        half = 0.5 * ego.width + 0.5 * obstacles.width
        if bool(((ahead > 0.0) & (ahead < OBSTACLE_AHEAD_M) & (np.abs(lat) < half)).any()):
            return True
    return False
