"""Why the ego stands still, as the BEV shows it: the operational "visible cause" of an expert stop.

A stop frame has a visible cause when a set pixel of a cause channel lies in the *path corridor*:

- corridor: points within ``HALF_WIDTH_M[channel]`` of the route ahead (the centreline the BEV's
  ``route`` channel draws, in the ego frame, shifted sideways to run through the ego's centre:
  harness/sense/corridor.py), at arc length along it in ``(0, visible_reach_m(speed)]``;
- reach: ``ego half length + VISIBLE_MARGIN_M + speed^2 / (2 VISIBLE_DECEL_MPS2)`` [m], the
  stopping distance at a comfortable deceleration plus a standstill margin;
- cause channels, in the order they are reported: ``tl_red`` (red, yellow, red-yellow),
  ``stop_lines`` (stop signs), ``pedestrians``, ``obstacles``, ``vehicles`` (a leader or a car
  crossing the path).

Pure numpy over one BEV (harness/sense/bev.py's channels and pixel convention); no SUMO. The
autopilot's guard (harness/sumo/guard.py) only holds the ego for actors inside this corridor, so
every guard stop is visible by construction; docs/expert_stops.md states the rule and its numbers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harness.records import EGO_LENGTH_M
from harness.sense.bev import CH, BevSpec, pixel_to_pose
from harness.sense.corridor import path_coordinates, through_ego

HALF_WIDTH_M: dict[str, float] = {  # [m] per cause channel: pixel centres this close to the corridor's centreline
    "tl_red": 1.7, "stop_lines": 1.7,  # lines across the ego's lane
    "pedestrians": 2.3,  # the guard's 1.7 m for a pedestrian's centre, plus slack (bev.py inflates peds)
    "obstacles": 1.7, "vehicles": 1.7,  # the guard's 1.3 m for a box's nearest point, plus slack
}  # (a car in the neighbouring lane, centre 3.2 m off, has its near side at 2.15 m: out)
VISIBLE_MARGIN_M = 10.0  # [m] beyond the ego's front bumper at standstill
VISIBLE_DECEL_MPS2 = 4.0  # [m/s^2] the reach grows by the braking distance at this deceleration
CAUSE_CHANNELS: tuple[str, ...] = ("tl_red", "stop_lines", "pedestrians", "obstacles", "vehicles")
CAUSE_NAMES: dict[str, str] = {  # channel -> the cause reported
    "tl_red": "red_light", "stop_lines": "stop_line", "pedestrians": "pedestrian",
    "obstacles": "obstacle", "vehicles": "vehicle",
}
NO_CAUSE = "none"


@dataclass(frozen=True)
class VisibleCause:
    """The first cause found (``NO_CAUSE`` when none) and the arc distance to it [m] (inf when none)."""

    cause: str
    distance_m: float

    @property
    def visible(self) -> bool:
        return self.cause != NO_CAUSE


def visible_reach_m(speed: float, ego_length: float = EGO_LENGTH_M) -> float:
    """[m] arc length from the ego centre that the corridor reaches at ``speed`` [m/s]."""
    v = max(float(speed), 0.0)
    return 0.5 * ego_length + VISIBLE_MARGIN_M + v * v / (2.0 * VISIBLE_DECEL_MPS2)


def find_visible_cause(bev: np.ndarray, spec: BevSpec, speed: float, route_ego: np.ndarray,
                       ego_length: float = EGO_LENGTH_M) -> VisibleCause:
    """The visible cause of a stop in ``bev`` uint8 [C, H, W] (bev.py's CHANNELS) at ego ``speed``
    [m/s], with ``route_ego`` float [P, 2] the route ahead in the ego frame [m] (x forward, y left).

    Without a route (P < 2) the corridor runs straight along the ego's heading.
    """
    path = through_ego(route_ego, np.zeros(2), 0.0, spec.size_px * spec.m_per_px)  # [P, 2] ego frame [m]
    reach = visible_reach_m(speed, ego_length)
    best = VisibleCause(NO_CAUSE, float("inf"))
    for name in CAUSE_CHANNELS:
        rows, cols = np.nonzero(bev[CH[name]])  # [n] each
        if not len(rows):
            continue
        x, y = pixel_to_pose(spec, cols.astype(np.float64), rows.astype(np.float64))
        ahead = x > -0.5 * ego_length  # pixels behind the ego's rear bumper are never a cause
        if not ahead.any():
            continue
        arc, off = path_coordinates(path, np.stack([x[ahead], y[ahead]], axis=1))  # [n'] each
        hit = (arc > 0.0) & (arc <= reach) & (np.abs(off) <= HALF_WIDTH_M[name])
        if hit.any():
            return VisibleCause(CAUSE_NAMES[name], float(arc[hit].min()))
    return best
