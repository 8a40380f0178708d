"""SUMO's frame <-> ours, at the adapter boundary.

SUMO: position = front-bumper centre [m], angle = compass degrees (0 = north, clockwise).
Ours: position = geometric centre [m], yaw = counter-clockwise from +x (east) [rad].
Both share the network's x (east) / y (north) metric coordinates.
"""

from __future__ import annotations

import math

from harness.geometry import wrap_angle


def yaw_from_sumo_angle(angle_deg: float) -> float:
    """SUMO compass degrees -> yaw [rad] in [-pi, pi)."""
    return wrap_angle(math.radians(90.0 - angle_deg))


def sumo_angle_from_yaw(yaw: float) -> float:
    """Yaw [rad] -> SUMO compass degrees in [0, 360)."""
    angle = (90.0 - math.degrees(yaw)) % 360.0
    return 0.0 if angle >= 360.0 else angle  # a tiny negative % 360.0 rounds to 360.0


def centre_from_front(x_front: float, y_front: float, yaw: float, length: float) -> tuple[float, float]:
    """SUMO front-bumper position -> geometric centre [m]."""
    return x_front - 0.5 * length * math.cos(yaw), y_front - 0.5 * length * math.sin(yaw)


def front_from_centre(x: float, y: float, yaw: float, length: float) -> tuple[float, float]:
    """Geometric centre -> SUMO front-bumper position [m]."""
    return x + 0.5 * length * math.cos(yaw), y + 0.5 * length * math.sin(yaw)
