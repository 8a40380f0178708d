"""Bench2Drive-style route metrics (pure: numpy, scipy): success, driving efficiency, driving smoothness.

Bench2Drive 0.0.4 (tools unchanged since 0.0.3), ``tools/merge_route_json.py``,
``tools/efficiency_smoothness_benchmark.py``:

- **Success** (``merge_route_json``): status ``Completed`` or ``Perfect`` and every infraction list empty
  except ``min_speed_infractions``. Ours: the route completed (RC = 100) and every infraction count of
  the run's dialect zero (collisions, red lights, stop signs — also under ``longest6``, where they are
  recorded but not penalised —, metres outside the route lanes, scenario timeouts), min speed excepted.
- **Efficiency** (``read_from_json``): per route, the mean of the percentages in its
  ``min_speed_infractions`` messages, values above 1000 skipped; Bench2Drive's ``MinimumSpeedRouteTest``
  (``checkpoints=20``) writes one message per checkpoint whatever p is. Ours: the 20-checkpoint values of
  ``Criteria.b2d_min_speed`` (``harness.metrics.min_speed``), NaN when there are none.
- **Smoothness** (``seg_compute_comfort_metric``): the ego's samples cut into non-overlapping windows of
  20 (a trailing partial window dropped; an episode of ≤ 20 samples is one window), a window comfortable
  when six Savitzky–Golay-smoothed signals (window 7, order 2) stay strictly inside nuPlan's comfort
  bounds at every sample; the route's value is the comfortable fraction.

Their script's quirks, and what we do (``quirks=True`` reproduces them):

1. It hard-codes ``time_interval = 0.1`` s for the jerk derivatives, but Bench2Drive's agents record
   ``metric_info`` every ``run_step`` at the evaluator's 20 Hz, so its jerks are half the physical value
   and a window is 1 s of driving. We resample our 20 Hz ego track to 10 Hz, where 0.1 s is true, so a
   window is 2 s. (quirks: the 20 Hz track as is, delta 0.1 s.)
2. Its "yaw acceleration" is the smoothed yaw *rate* (``savgol_filter`` without ``deriv``), so the
   1.93 rad/s² bound tests the yaw rate. We differentiate (``deriv=1``). (quirks: the smoothed rate.)
3. CARLA's ``get_angular_velocity()`` is in deg/s and the script compares it with rad/s bounds. We use
   rad/s. (quirks: deg/s.)

Our signals come from the ego track (t, x, y, yaw, v) of ``EpisodeLog``: velocity v·(cos yaw, sin yaw)
differentiated (``np.gradient``) for the acceleration that CARLA's ``get_acceleration()`` gives, projected
on the forward / right vectors; yaw rate = d(unwrapped yaw)/dt.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping, Sequence

import numpy as np
from scipy.signal import savgol_filter

# nuPlan ego_is_comfortable bounds, as Bench2Drive's efficiency_smoothness_benchmark.py (:9-26)
MAX_ABS_MAG_JERK = 8.37  # [m/s^3] ego_jerk_metric
MAX_ABS_LAT_ACCEL = 4.89  # [m/s^2] ego_lat_acceleration_metric
MAX_LON_ACCEL = 2.40  # [m/s^2] ego_lon_acceleration_metric
MIN_LON_ACCEL = -4.05  # [m/s^2] ego_lon_acceleration_metric
MAX_ABS_YAW_ACCEL = 1.93  # [rad/s^2] ego_yaw_acceleration_metric
MAX_ABS_LON_JERK = 4.13  # [m/s^3] ego_lon_jerk_metric
MAX_ABS_YAW_RATE = 0.95  # [rad/s] ego_yaw_rate_metric
SG_WINDOW = 7  # (B2D) compute_comfort_metric window_size (min(7, n))
SG_POLYORDER = 2  # (B2D) compute_comfort_metric poly_order
B2D_TIME_INTERVAL_S = 0.1  # [s] (B2D) compute_comfort_metric time_interval (the derivatives' delta)
B2D_RATE_HZ = 1.0 / B2D_TIME_INTERVAL_S  # [Hz] the rate that delta is true for: we resample to it
WINDOW_SAMPLES = 20  # (B2D) seg_compute_comfort_metric per_step
EFFICIENCY_MAX_PCT = 1000.0  # [%] (B2D) read_from_json: larger checkpoint values are skipped
SUCCESS_STATUSES = frozenset({"Completed", "Perfect"})  # (B2D) merge_route_json.py
SUCCESS_EXEMPT_KINDS = frozenset({"min_speed_infractions"})  # (B2D) merge_route_json.py


def success(status: str, counts: Mapping[str, int], outside_m: float = 0.0) -> bool:
    """Bench2Drive's success: completed, and no infraction but minimum speed (counts per kind; metres off lanes)."""
    if status not in SUCCESS_STATUSES or outside_m > 0.0:
        return False
    return all(n == 0 for kind, n in counts.items() if kind not in SUCCESS_EXEMPT_KINDS)


def efficiency(checkpoint_values: Sequence[float]) -> float:
    """[%] Bench2Drive's driving efficiency of one route: mean of its checkpoint values ≤ 1000 (NaN if none)."""
    kept = [float(v) for v in checkpoint_values if float(v) <= EFFICIENCY_MAX_PCT]
    return math.fsum(kept) / len(kept) if kept else math.nan


def resample(track: np.ndarray, rate_hz: float) -> np.ndarray:
    """track float [N, 5] (t [s], x [m], y [m], yaw [rad], v [m/s]) -> [K, 5] at ``rate_hz`` from the first t.

    Linear interpolation (yaw unwrapped first); K = floor((t_end - t_0) · rate) + 1.
    """
    tr = np.asarray(track, dtype=np.float64).reshape(-1, 5)
    if len(tr) < 2:
        return tr.copy()
    t = tr[:, 0]
    n = int(math.floor((t[-1] - t[0]) * rate_hz + 1e-9)) + 1
    ts = t[0] + np.arange(n) / rate_hz  # [K] [s]
    yaw = np.unwrap(tr[:, 3])
    cols = [ts] + [np.interp(ts, t, c) for c in (tr[:, 1], tr[:, 2], yaw, tr[:, 4])]
    return np.stack(cols, axis=1)  # [K, 5]


def comfort_signals(track: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(acceleration float [N, 2] world [m/s^2], forward [N, 2], yaw rate [N] [rad/s]) of a uniform track [N, 5]."""
    tr = np.asarray(track, dtype=np.float64).reshape(-1, 5)
    dt = float(np.mean(np.diff(tr[:, 0])))  # [s]
    fwd = np.stack([np.cos(tr[:, 3]), np.sin(tr[:, 3])], axis=1)  # [N, 2]
    vel = tr[:, 4:5] * fwd  # [N, 2] [m/s]
    acc = np.gradient(vel, dt, axis=0)  # [N, 2] [m/s^2]
    yaw_rate = np.gradient(np.unwrap(tr[:, 3]), dt)  # [N] [rad/s]
    return acc, fwd, yaw_rate


@functools.lru_cache(maxsize=32)
def _sg_operator(n: int, deriv: int) -> np.ndarray:
    """float [n, n]: Bench2Drive's ``savgol_filter(x, min(7, n), 2, deriv, delta=0.1)`` (mode 'interp') as a
    matrix. The filter is linear in x, so its columns are the filter of the unit vectors; applying it is
    one matrix product per signal and all windows at once instead of a scipy call per window."""
    win = min(SG_WINDOW, n)
    eye = np.eye(n)
    cols = [savgol_filter(eye[j], window_length=win, polyorder=SG_POLYORDER, deriv=deriv, delta=B2D_TIME_INTERVAL_S)
            for j in range(n)]
    op = np.stack(cols, axis=1)  # [n, n]
    op.setflags(write=False)
    return op


def _inside(x: np.ndarray, low: float, high: float) -> np.ndarray:
    return np.all((x > low) & (x < high), axis=-1)  # (B2D) _within_bound: strict, every sample


def windows_comfortable(acc: np.ndarray, fwd: np.ndarray, yaw_rate: np.ndarray, quirks: bool = False) -> np.ndarray:
    """compute_comfort_metric per window: acc [W, n, 2] [m/s^2], fwd [W, n, 2] unit, yaw_rate [W, n] [rad/s]
    -> bool [W]. Six Savitzky-Golay-smoothed signals strictly inside nuPlan's bounds at every sample."""
    n = yaw_rate.shape[-1]
    if not SG_POLYORDER < min(SG_WINDOW, n):
        raise ValueError(f"a window of {n} samples is too short for order {SG_POLYORDER}")
    right = np.stack([fwd[..., 1], -fwd[..., 0]], axis=-1)  # [W, n, 2]
    lon = np.einsum("wij,wij->wi", acc, fwd)  # [W, n]
    lat = np.einsum("wij,wij->wi", acc, right)  # [W, n]
    mag = np.hypot(acc[..., 0], acc[..., 1])  # [W, n]
    rate = np.degrees(yaw_rate) if quirks else yaw_rate  # CARLA's angular velocity is in deg/s
    s0, s1 = _sg_operator(n, 0).T, _sg_operator(n, 1).T  # [n, n] each, right-multiplied: x @ S.T
    lon_s, rate_s = lon @ s0, rate @ s0
    yaw_acc = rate_s if quirks else rate @ s1  # the script's "yaw acceleration" is the smoothed rate
    return (
        _inside(lon_s, MIN_LON_ACCEL, MAX_LON_ACCEL)
        & _inside(lat @ s0, -MAX_ABS_LAT_ACCEL, MAX_ABS_LAT_ACCEL)
        & _inside((mag @ s0) @ s1, -MAX_ABS_MAG_JERK, MAX_ABS_MAG_JERK)
        & _inside(lon_s @ s1, -MAX_ABS_LON_JERK, MAX_ABS_LON_JERK)
        & _inside(yaw_acc, -MAX_ABS_YAW_ACCEL, MAX_ABS_YAW_ACCEL)
        & _inside(rate_s, -MAX_ABS_YAW_RATE, MAX_ABS_YAW_RATE)
    )


def window_comfortable(acc: np.ndarray, fwd: np.ndarray, yaw_rate: np.ndarray, quirks: bool = False) -> bool:
    """compute_comfort_metric on one window: acc [n, 2], fwd [n, 2] unit, yaw_rate [n] [rad/s]."""
    return bool(windows_comfortable(acc[None], fwd[None], yaw_rate[None], quirks)[0])


def smoothness(track: np.ndarray, quirks: bool = False) -> float:
    """[0-1] Bench2Drive's driving smoothness of one route from its ego track float [N, 5] (t, x, y, yaw, v).

    quirks=False: resampled to 10 Hz, physical yaw acceleration, rad/s; quirks=True: Bench2Drive's script
    as it computes on 20 Hz data (see the module docstring). NaN with fewer than 3 samples.
    """
    tr = np.asarray(track, dtype=np.float64).reshape(-1, 5)
    if not quirks:
        tr = resample(tr, B2D_RATE_HZ)
    if len(tr) <= SG_POLYORDER:
        return math.nan
    acc, fwd, rate = comfort_signals(tr)
    n = len(tr)
    if n <= WINDOW_SAMPLES:  # (B2D) the whole episode is one window
        return 1.0 if window_comfortable(acc, fwd, rate, quirks) else 0.0
    w = n // WINDOW_SAMPLES  # full windows; the trailing partial one is dropped
    k = w * WINDOW_SAMPLES
    ok = windows_comfortable(acc[:k].reshape(w, WINDOW_SAMPLES, 2), fwd[:k].reshape(w, WINDOW_SAMPLES, 2),
                             rate[:k].reshape(w, WINDOW_SAMPLES), quirks)
    return float(np.mean(ok))
