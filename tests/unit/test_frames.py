"""SUMO frame (front bumper, compass degrees) <-> ours (centre, CCW yaw) at the adapter boundary."""

from __future__ import annotations

import math

import numpy as np
import pytest

from harness.sumo.frames import centre_from_front, front_from_centre, sumo_angle_from_yaw, yaw_from_sumo_angle

NAMED_ANGLES = [0.0, 90.0, 180.0, 270.0, 359.99, 0.01, 45.0, 135.0, 225.0, 315.0]  # [deg]
SUMO_ANGLES = [*NAMED_ANGLES, *np.linspace(0.0, 359.9, 721)]  # [deg] every 0.5 deg


def _angle_diff_deg(a: float, b: float) -> float:
    return abs((a - b + 180.0) % 360.0 - 180.0)


@pytest.mark.parametrize(
    ("sumo_deg", "yaw"),
    [(0.0, math.pi / 2), (90.0, 0.0), (180.0, -math.pi / 2), (270.0, -math.pi), (45.0, math.pi / 4)],
)
def test_known_compass_values(sumo_deg: float, yaw: float) -> None:
    # north = 0 deg -> pi/2, east = 90 deg -> 0, south -> -pi/2, west -> -pi (wrapped to [-pi, pi))
    assert yaw_from_sumo_angle(sumo_deg) == pytest.approx(yaw, abs=1e-12)
    assert _angle_diff_deg(sumo_angle_from_yaw(yaw), sumo_deg) < 1e-9


def test_yaw_is_wrapped_and_sumo_angle_in_range() -> None:
    for a in SUMO_ANGLES:
        assert -math.pi <= yaw_from_sumo_angle(a) < math.pi
    for yaw in np.linspace(-4 * math.pi, 4 * math.pi, 2001):
        assert 0.0 <= sumo_angle_from_yaw(float(yaw)) < 360.0


def test_sumo_angle_just_below_north_is_not_360() -> None:
    # regression: (90 - degrees(yaw)) % 360 with a tiny negative operand gave exactly 360.0
    yaw = math.nextafter(math.pi / 2, 4.0)
    angle = sumo_angle_from_yaw(yaw)
    assert 0.0 <= angle < 360.0
    assert _angle_diff_deg(angle, 0.0) < 1e-9


def test_compass_to_yaw_round_trip() -> None:
    for sumo_deg in SUMO_ANGLES:
        back = sumo_angle_from_yaw(yaw_from_sumo_angle(float(sumo_deg)))
        assert back == pytest.approx(sumo_deg, abs=1e-9), sumo_deg


def test_yaw_to_compass_round_trip() -> None:
    for yaw in np.linspace(-math.pi, math.pi, 1001, endpoint=False):
        back = yaw_from_sumo_angle(sumo_angle_from_yaw(float(yaw)))
        assert abs(math.remainder(back - yaw, 2 * math.pi)) < 1e-12


def test_clockwise_compass_is_counter_clockwise_yaw() -> None:
    # turning right in SUMO (angle grows) is turning clockwise (yaw shrinks) in ours
    assert yaw_from_sumo_angle(100.0) < yaw_from_sumo_angle(90.0)


@pytest.mark.parametrize("length", [4.9, 5.0, 12.0])
def test_front_bumper_centre_round_trip(length: float) -> None:
    rng = np.random.default_rng(0)
    for x, y, yaw in zip(rng.uniform(-500, 500, 50), rng.uniform(-500, 500, 50), rng.uniform(-math.pi, math.pi, 50)):
        fx, fy = front_from_centre(x, y, yaw, length)
        assert math.hypot(fx - x, fy - y) == pytest.approx(length / 2)
        cx, cy = centre_from_front(fx, fy, yaw, length)
        assert (cx, cy) == pytest.approx((x, y), abs=1e-9)


def test_front_bumper_is_ahead_along_the_heading() -> None:
    # heading north (SUMO 0 deg): the front bumper is half a length north of the centre
    yaw = yaw_from_sumo_angle(0.0)
    assert front_from_centre(10.0, 20.0, yaw, 5.0) == pytest.approx((10.0, 22.5))
    # heading east (SUMO 90 deg): half a length east
    yaw = yaw_from_sumo_angle(90.0)
    assert centre_from_front(10.0, 20.0, yaw, 4.0) == pytest.approx((8.0, 20.0))
