"""Bench2Drive's success, driving efficiency and driving smoothness on hand-made values and trajectories
(harness.metrics.bench2drive)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from harness.metrics import bench2drive as B

COUNTS0 = dict.fromkeys(("collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light",
                         "stop_infraction", "outside_route_lanes", "route_dev", "route_timeout", "vehicle_blocked",
                         "min_speed_infractions", "yield_emergency_vehicle_infractions", "scenario_timeouts"), 0)


def track(t: np.ndarray, speed: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """float [N, 5] (t, x, y, yaw, v), positions integrated from speed and heading."""
    dt = np.diff(t, prepend=t[0])
    x = np.cumsum(speed * np.cos(yaw) * dt)
    y = np.cumsum(speed * np.sin(yaw) * dt)
    return np.stack([t, x, y, yaw, speed], axis=1)


def t20(seconds: float) -> np.ndarray:
    return np.round(np.arange(0.0, seconds + 1e-9, 0.05), 10)  # our 20 Hz ticks


def test_constants_are_bench2drives() -> None:
    # Bench2Drive tools/efficiency_smoothness_benchmark.py:10-26 (nuPlan ego_is_comfortable), :46-50, :269
    assert (B.MAX_ABS_MAG_JERK, B.MAX_ABS_LAT_ACCEL, B.MAX_LON_ACCEL, B.MIN_LON_ACCEL) == (8.37, 4.89, 2.40, -4.05)
    assert (B.MAX_ABS_YAW_ACCEL, B.MAX_ABS_LON_JERK, B.MAX_ABS_YAW_RATE) == (1.93, 4.13, 0.95)
    assert (B.SG_WINDOW, B.SG_POLYORDER, B.B2D_TIME_INTERVAL_S, B.WINDOW_SAMPLES) == (7, 2, 0.1, 20)
    assert B.EFFICIENCY_MAX_PCT == 1000.0


def test_success_is_completed_with_no_infraction_but_min_speed() -> None:
    assert B.success("Completed", COUNTS0)
    assert B.success("Perfect", COUNTS0)
    assert B.success("Completed", COUNTS0 | {"min_speed_infractions": 3})  # merge_route_json.py: exempt
    assert not B.success("Completed", COUNTS0 | {"stop_infraction": 1})  # recorded-only under longest6: still one
    assert not B.success("Completed", COUNTS0 | {"scenario_timeouts": 1})
    assert not B.success("Completed", COUNTS0, outside_m=0.5)
    assert not B.success("Failed - Agent timed out", COUNTS0)


def test_efficiency_is_the_mean_checkpoint_value_up_to_1000() -> None:
    assert B.efficiency([50.0, 120.0, 2000.0]) == pytest.approx(85.0)  # 2000 % skipped (read_from_json:269)
    assert math.isnan(B.efficiency([]))
    assert math.isnan(B.efficiency([1500.0]))


def test_resample_to_10hz_with_unwrapped_yaw() -> None:
    t = t20(1.0)  # 21 ticks
    yaw = np.where(t < 0.5, math.pi - 0.01, -math.pi + 0.01)  # crosses the ±pi seam
    tr = np.stack([t, 2.0 * t, 0 * t, yaw, 2.0 + 0 * t], axis=1)
    out = B.resample(tr, 10.0)
    assert out.shape == (11, 5)
    np.testing.assert_allclose(out[:, 0], np.arange(11) / 10.0)
    np.testing.assert_allclose(out[:, 1], 2.0 * out[:, 0])
    assert np.all(np.abs(np.diff(out[:, 3])) < 0.03)  # no 2 pi jump


def test_constant_speed_straight_line_is_smooth() -> None:
    t = t20(60.0)
    tr = track(t, np.full_like(t, 8.0), np.zeros_like(t))
    assert B.smoothness(tr) == 1.0
    assert B.smoothness(tr, quirks=True) == 1.0


def test_one_hard_brake_spoils_one_2s_window() -> None:
    # 30 s at 10 m/s, braking at 6 m/s^2 (< -4.05) from t = 10.6 s to 11.4 s: 301 samples at 10 Hz,
    # 15 full windows of 2 s; only the window 10-12 s holds the brake
    t = t20(30.0)
    speed = 10.0 - 6.0 * np.clip(t - 10.6, 0.0, 0.8)
    tr = track(t, speed, np.zeros_like(t))
    assert B.smoothness(tr) == pytest.approx(14 / 15)


def test_jerky_speed_within_acceleration_bounds_fails_on_jerk() -> None:
    # acceleration flipping between +2 and -2 m/s^2 every 0.5 s (within -4.05..2.40), jerk ~ 8 m/s^3 > 4.13
    t = t20(20.0)
    acc = np.where(np.floor(t / 0.5) % 2 == 0, 2.0, -2.0)
    speed = 8.0 + np.cumsum(acc) * 0.05
    assert B.smoothness(track(t, speed, np.zeros_like(t))) == 0.0


def test_gentle_turn_is_smooth_in_rad_per_s_but_not_in_carlas_deg_per_s() -> None:
    # 5 m/s on a circle at 0.5 rad/s: lateral 2.5 m/s^2, yaw rate 0.5 < 0.95 rad/s; CARLA's deg/s: 28.6 > 0.95
    t = t20(20.0)
    tr = track(t, np.full_like(t, 5.0), 0.5 * t)
    assert B.smoothness(tr) == 1.0
    assert B.smoothness(tr, quirks=True) == 0.0


def test_fast_swerve_fails_on_yaw_rate() -> None:
    t = t20(20.0)
    tr = track(t, np.full_like(t, 5.0), 0.4 * np.sin(2 * math.pi * 0.5 * t))  # peak yaw rate 1.26 rad/s
    assert B.smoothness(tr) == 0.0


def test_short_episodes() -> None:
    t = t20(1.5)  # 16 samples at 10 Hz: the whole episode is one window (seg_compute_comfort_metric:52-54)
    assert B.smoothness(track(t, np.full_like(t, 3.0), np.zeros_like(t))) == 1.0
    assert math.isnan(B.smoothness(track(t20(0.1), np.ones(3), np.zeros(3))))  # 2 samples at 10 Hz


def test_trailing_partial_window_is_dropped() -> None:
    # 4.5 s at 10 Hz = 46 samples: windows 0-19, 20-39 scored, 40-45 dropped (where the brake is)
    t = t20(4.5)
    speed = 10.0 - 6.0 * np.clip(t - 4.1, 0.0, 0.4)
    assert B.smoothness(track(t, speed, np.zeros_like(t))) == 1.0


def test_matrix_filter_equals_scipys_savgol_per_window() -> None:
    from scipy.signal import savgol_filter

    rng = np.random.default_rng(0)
    for n in (20, 7, 5):
        x = rng.normal(size=n)
        for deriv in (0, 1):
            want = savgol_filter(x, min(7, n), 2, deriv=deriv, delta=0.1)
            np.testing.assert_allclose(B._sg_operator(n, deriv) @ x, want, rtol=1e-10, atol=1e-10)


def test_windows_match_the_per_window_scripted_check() -> None:
    t = t20(30.0)
    speed = 10.0 - 6.0 * np.clip(t - 10.6, 0.0, 0.8)
    tr = B.resample(track(t, speed, 0.3 * np.sin(0.4 * t)), 10.0)
    acc, fwd, rate = B.comfort_signals(tr)
    per_window = [B.window_comfortable(acc[s : s + 20], fwd[s : s + 20], rate[s : s + 20]) for s in range(0, 281, 20)]
    assert B.smoothness(track(t, speed, 0.3 * np.sin(0.4 * t))) == pytest.approx(np.mean(per_window))
