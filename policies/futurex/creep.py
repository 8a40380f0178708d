"""A stuck detector with creeping, as TransFuser's agent has (its `stuck_detector` / `creep`).

Behaviour cloning learns "standing -> keep standing" (the inertia problem); TransFuser's
agent therefore creeps forward after standing still for a long time with nothing in front.
We do the same on the BEV: after STUCK_AFTER_S standing, if no vehicle, pedestrian or
obstacle is in the corridor just ahead and no red stop line is ahead, the plan becomes a
slow creep along the route for CREEP_FOR_S. Pure numpy over the Observation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harness import Observation

STUCK_SPEED_MPS = 0.1  # [m/s] below this the ego is standing
STUCK_AFTER_S = 20.0  # [s] standing this long (with a free corridor) triggers a creep
CREEP_FOR_S = 2.0  # [s] creep duration
CREEP_SPEED_MPS = 2.0  # [m/s] creep speed along the route
CORRIDOR_AHEAD_M = 12.0  # [m] corridor checked in front of the ego centre ...
CORRIDOR_HALF_WIDTH_M = 1.6  # [m] ... and to each side
M_PER_PX = 0.5  # [m/px] BEV resolution (checked against the observation's size)
EGO_ROW_FRACTION = 0.75  # the ego sits at 3/4 of the image height, heading up
BLOCKING_CHANNELS = ("vehicles", "pedestrians", "obstacles", "tl_red")


@dataclass
class StuckDetector:
    standing_since: float | None = None  # [s]
    creep_until: float = -1.0  # [s]

    def reset(self) -> None:
        self.standing_since, self.creep_until = None, -1.0

    def corridor_free(self, obs: Observation) -> bool:
        _, h, w = obs.bev.shape
        row0, col0 = EGO_ROW_FRACTION * h, 0.5 * w
        top = int(max(row0 - CORRIDOR_AHEAD_M / M_PER_PX, 0))
        half = int(np.ceil(CORRIDOR_HALF_WIDTH_M / M_PER_PX))
        box = (slice(top, int(row0)), slice(int(col0) - half, int(col0) + half + 1))
        for name in BLOCKING_CHANNELS:
            if name in obs.channels and obs.bev[obs.channels.index(name)][box].any():
                return False
        return True

    def creep(self, obs: Observation) -> bool:
        """True when this plan should be the creep plan."""
        if obs.t < self.creep_until:
            return True
        if obs.speed >= STUCK_SPEED_MPS:
            self.standing_since = None
            return False
        if self.standing_since is None:
            self.standing_since = obs.t
        if obs.t - self.standing_since >= STUCK_AFTER_S and self.corridor_free(obs):
            self.creep_until = obs.t + CREEP_FOR_S
            self.standing_since = None
            return True
        return False


def creep_waypoints(route_ahead: np.ndarray, horizon: int) -> np.ndarray:
    """float32 [T, 3] slow creep along the route ahead (ego frame)."""
    from policies.constant_velocity import waypoints_along

    xy = waypoints_along(route_ahead, CREEP_SPEED_MPS, horizon)  # [T, 2]
    d = np.diff(np.vstack([[0.0, 0.0], xy]), axis=0)  # [T, 2]
    heading = np.arctan2(d[:, 1], d[:, 0])  # [T]
    return np.concatenate([xy, heading[:, None]], axis=1).astype(np.float32)
