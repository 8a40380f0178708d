"""Ego controller (SPEC §6): pure pursuit for steering, a speed PID for acceleration,
and the kinematic bicycle that moves the ego. Pure numpy; no SUMO.

Frames. Waypoints are in the ego frame (x forward, y left [m]) whose origin is the
ego's geometric centre; the rear axle sits ``wheelbase_m / 2`` behind the centre
(a symmetric-wheelbase approximation of the 4.9 m ego box). Poses (``EgoState``)
are in the world frame at the geometric centre, yaw CCW from +x [rad].

Decisions (each a deliberate choice, documented here once):

- **Target speed as TransFuser** (``team_code_transfuser/model.py``, ``control_pid``):
  ``desired_speed = ||waypoints[0] - waypoints[1]|| * 2.0``, i.e. the distance between
  the *first two predicted* waypoints (t = 0.5 s and 1.0 s) divided by 0.5 s -- not the
  distance from the ego origin. A one-waypoint plan uses ``||w0|| / 0.5 s``.
- **Brake rule as TransFuser**: brake when ``desired < brake_speed`` (0.4 m/s) or
  ``speed > brake_ratio * desired`` (1.1). TransFuser then applies the full brake. We
  output a physical acceleration instead of a CARLA pedal, so:
  a *stop request* (``desired < brake_speed``) brakes at the full ``accel_min_mps2``
  (-8 m/s^2, TransFuser's brake = 1.0); an *overspeed* brakes proportionally,
  ``clip(brake_kp * (desired - speed), accel_min, 0)``, so that a planner that slows
  down gently is not answered with bang-bang -8 m/s^2 pulses.
  Otherwise a PID on ``desired - speed`` gives the acceleration, clipped to
  ``[accel_min, accel_max]``; the integrator is reset while braking and frozen while
  saturated. The default is P only (``speed_ki = speed_kd = 0``): the ego's speed is the
  exact integral of our acceleration (the harness, not SUMO, owns the ego's speed), so
  there is no drag or slope disturbance for an integrator to reject, and an integrator
  only adds overshoot (Ki = 0.1 gave a 0.2 m/s overshoot decaying over ~9 s).
- **Pure pursuit** (rear-axle reference): the origin (ego centre) is prepended to the
  waypoint polyline; the look-ahead point is the first point of that polyline, walking
  from its start, at Euclidean distance ``L_d`` from the rear axle (the standard
  circle-polyline intersection, linearly interpolated inside a segment). If the whole
  polyline lies within ``L_d``, its last non-degenerate segment is extrapolated.
  ``L_d = clip(k * v + L0, L_min, L_max)``; ``delta = atan(2 L sin(alpha) / L_d)``,
  clipped to ``+-max_steer_rad``. The heading column of a ``[T, 3]`` plan is ignored.
- **Kinematic bicycle** about the rear axle, integrated exactly over one step for
  constant steer and acceleration (arc of curvature ``tan(delta) / L``, distance from the
  trapezoidal speed profile, stopping mid-step if the speed would cross zero), then
  converted back to the geometric centre. Speed is clamped at >= 0: no reverse.

Measured closed-loop tracking (tests/unit/test_control.py, planner re-run every tick
on a reference path, dt = 0.05 s): see the test module's docstring.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from harness.geometry import ego_to_world, world_to_ego
from harness.records import EgoState

WHEELBASE_M = 2.9  # [m] SPEC §6
MAX_STEER_RAD = math.radians(35.0)  # [rad] SPEC §6, |delta| <= 35 deg
PLAN_DT_S = 0.5  # [s] time between plan waypoints (TransFuser; harness.api.PLAN_DT_S)
BRAKE_SPEED_MPS = 0.4  # [m/s] TransFuser config.brake_speed
BRAKE_RATIO = 1.1  # [-] TransFuser config.brake_ratio


@dataclass(frozen=True)
class ControllerConfig:
    """Controller parameters; defaults are SPEC §6 / TransFuser values, tuned in the tests."""

    wheelbase_m: float = WHEELBASE_M  # [m] rear axle to front axle
    max_steer_rad: float = MAX_STEER_RAD  # [rad] steering angle limit (front wheel)
    # k and L0: NOTES' k = 0.1 s, L0 = 2 m track ideal plans best, but a learned plan's first
    # waypoints are nearly straight even in a turn, and so short a look-ahead under-steered
    # (ltf deviated at 3 of 6 town01_like junctions); TransFuser aims at the mean of the first two
    # waypoints (~0.75 s ahead). k = 0.4 s, L0 = 3 m: every ltf route completed, ideal plans
    # still track within the tests' limits.
    lookahead_gain_s: float = 0.4  # [s] k in L_d = k*v + L0
    lookahead_offset_m: float = 3.0  # [m] L0
    lookahead_min_m: float = 2.0  # [m] L_min (> wheelbase/2, so the ego centre is inside)
    lookahead_max_m: float = 10.0  # [m] L_max
    speed_kp: float = 1.0  # [1/s] accel per m/s of speed error
    speed_ki: float = 0.0  # [1/s^2] accel per m of integrated speed error (see below)
    speed_kd: float = 0.0  # [-] accel per m/s^2 of (measured) speed change
    speed_integral_limit: float = 5.0  # [m] anti-windup clamp of the integrated error
    brake_kp: float = 2.0  # [1/s] decel per m/s of overspeed while braking
    accel_min_mps2: float = -8.0  # [m/s^2] strongest braking (full brake)
    accel_max_mps2: float = 3.0  # [m/s^2] strongest acceleration
    brake_speed_mps: float = BRAKE_SPEED_MPS  # [m/s] stop when the target speed is below
    brake_ratio: float = BRAKE_RATIO  # [-] brake when speed > ratio * target speed
    plan_dt_s: float = PLAN_DT_S  # [s] time between waypoints
    dt_s: float = 0.05  # [s] default control period (SPEC step_length)

    def __post_init__(self) -> None:
        positive = {
            "wheelbase_m": self.wheelbase_m,
            "max_steer_rad": self.max_steer_rad,
            "lookahead_min_m": self.lookahead_min_m,
            "plan_dt_s": self.plan_dt_s,
            "dt_s": self.dt_s,
            "brake_ratio": self.brake_ratio,
        }
        for name, value in positive.items():
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"ControllerConfig.{name} must be > 0, got {value!r}")
        if self.max_steer_rad >= math.pi / 2:
            raise ValueError(f"ControllerConfig.max_steer_rad must be < pi/2, got {self.max_steer_rad!r}")
        if self.lookahead_max_m < self.lookahead_min_m:
            raise ValueError(
                f"ControllerConfig.lookahead_max_m ({self.lookahead_max_m}) < lookahead_min_m ({self.lookahead_min_m})"
            )
        if self.lookahead_min_m <= 0.5 * self.wheelbase_m:
            raise ValueError(
                "ControllerConfig.lookahead_min_m must exceed wheelbase_m / 2 (the ego centre "
                f"must lie inside the look-ahead circle), got {self.lookahead_min_m!r}"
            )
        if not (self.accel_min_mps2 < 0 < self.accel_max_mps2):
            raise ValueError(
                f"ControllerConfig needs accel_min_mps2 < 0 < accel_max_mps2, got "
                f"{self.accel_min_mps2!r}, {self.accel_max_mps2!r}"
            )
        for name in ("speed_kp", "speed_ki", "speed_kd", "speed_integral_limit", "brake_kp"):
            if getattr(self, name) < 0:
                raise ValueError(f"ControllerConfig.{name} must be >= 0, got {getattr(self, name)!r}")


# ---------------------------------------------------------------- target speed


def target_speed(waypoints: np.ndarray, plan_dt_s: float = PLAN_DT_S) -> float:
    """TransFuser's desired speed [m/s]: ||w[0] - w[1]|| / plan_dt (||w[0]|| / plan_dt if T = 1).

    waypoints: float [T, 2|3] ego frame [m]; only x, y are used.
    """
    w = np.asarray(waypoints, dtype=np.float64)[:, :2]  # [T, 2]
    if len(w) >= 2:
        return float(np.linalg.norm(w[1] - w[0])) / plan_dt_s
    return float(np.linalg.norm(w[0])) / plan_dt_s


# ---------------------------------------------------------------- pure pursuit


def lookahead_distance(speed: float, cfg: ControllerConfig) -> float:
    """L_d = clip(k * v + L0, L_min, L_max) [m]."""
    ld = cfg.lookahead_gain_s * max(speed, 0.0) + cfg.lookahead_offset_m
    return float(min(max(ld, cfg.lookahead_min_m), cfg.lookahead_max_m))


def lookahead_point(polyline: np.ndarray, centre: np.ndarray, radius: float) -> np.ndarray | None:
    """First point of ``polyline`` at distance ``radius`` from ``centre``, walking from its start.

    polyline: float [P, 2]; centre: float [2]. Only crossings from inside the circle to
    outside count (the standard pure-pursuit intersection). When the whole polyline is
    inside the circle, the last segment longer than 1 mm is extrapolated beyond its end.
    Returns float [2], or None when the polyline has no such segment (all points equal).
    """
    p = np.asarray(polyline, dtype=np.float64)  # [P, 2]
    c = np.asarray(centre, dtype=np.float64)  # [2]
    a, b = p[:-1] - c, p[1:] - c  # [S, 2] segment ends relative to the centre
    outside = np.einsum("sd,sd->s", b, b) >= radius * radius  # [S] segment ends outside
    hits = np.nonzero(outside)[0]
    if len(hits) > 0:
        s = int(hits[0])
        t = _circle_exit(a[s], b[s] - a[s], radius)
        return c + a[s] + t * (b[s] - a[s])
    seg = np.linalg.norm(b - a, axis=1)  # [S]
    long = np.nonzero(seg > 1e-3)[0]
    if len(long) == 0:
        return None
    s = int(long[-1])
    d = b[s] - a[s]
    t = _circle_exit(b[s], d, radius)  # from the segment's end, along its direction
    return c + b[s] + t * d


def _circle_exit(start: np.ndarray, d: np.ndarray, radius: float) -> float:
    """Largest t >= 0 with ||start + t d|| = radius, for ``start`` inside the circle."""
    aa = float(d @ d)
    if aa < 1e-18:
        return 0.0
    bb = 2.0 * float(start @ d)
    cc = float(start @ start) - radius * radius  # <= 0 when start is inside
    disc = max(bb * bb - 4.0 * aa * cc, 0.0)
    return max((-bb + math.sqrt(disc)) / (2.0 * aa), 0.0)


def pure_pursuit_steer(waypoints: np.ndarray, speed: float, cfg: ControllerConfig) -> float:
    """Steering angle [rad] (positive = left) towards the plan, clipped to +-max_steer_rad.

    waypoints: float [T, 2|3] in the current ego frame (origin at the geometric centre).
    Returns 0.0 when the plan gives no direction (every waypoint at the ego centre).
    """
    w = np.asarray(waypoints, dtype=np.float64)[:, :2]  # [T, 2]
    poly = np.vstack([np.zeros((1, 2)), w])  # [T+1, 2] prepend the ego centre
    rear = np.array([-0.5 * cfg.wheelbase_m, 0.0])  # [2] rear axle in the ego frame
    ld = lookahead_distance(speed, cfg)
    target = lookahead_point(poly, rear, ld)
    if target is None:
        return 0.0
    v = target - rear  # [2]
    alpha = math.atan2(float(v[1]), float(v[0]))  # [rad] angle of the look-ahead vector
    dist = max(float(np.linalg.norm(v)), 1e-6)  # == ld up to rounding
    delta = math.atan(2.0 * cfg.wheelbase_m * math.sin(alpha) / dist)
    return float(min(max(delta, -cfg.max_steer_rad), cfg.max_steer_rad))


# ---------------------------------------------------------------- kinematic bicycle


def bicycle_step(state: EgoState, steer: float, accel: float, dt: float, wheelbase_m: float = WHEELBASE_M) -> EgoState:
    """Advance the ego by ``dt`` [s] with steer [rad] and accel [m/s^2] held constant.

    Rear-axle kinematic bicycle: the rear axle (``wheelbase_m / 2`` behind the centre)
    moves along its heading, yaw rate = v tan(steer) / L. Integrated exactly: the rear
    axle travels ds = trapezoidal distance on an arc of curvature tan(steer) / L; the
    returned pose is the geometric centre. Speed is clamped at >= 0 (no reverse): if
    braking would cross zero within the step, the ego stops where v reaches zero.
    """
    v0 = max(float(state.speed), 0.0)
    v1 = v0 + accel * dt
    if v1 >= 0.0:
        ds = 0.5 * (v0 + v1) * dt  # [m]
    else:
        ds = v0 * v0 / (2.0 * -accel)  # [m] stops within the step
        v1 = 0.0
    half = 0.5 * wheelbase_m
    yaw0 = float(state.yaw)
    xr = state.x - half * math.cos(yaw0)  # rear axle [m]
    yr = state.y - half * math.sin(yaw0)
    kappa = math.tan(steer) / wheelbase_m  # [1/m]
    dyaw = kappa * ds
    if abs(dyaw) < 1e-9:
        xr += ds * math.cos(yaw0 + 0.5 * dyaw)
        yr += ds * math.sin(yaw0 + 0.5 * dyaw)
    else:
        xr += (math.sin(yaw0 + dyaw) - math.sin(yaw0)) / kappa
        yr += (math.cos(yaw0) - math.cos(yaw0 + dyaw)) / kappa
    yaw1 = math.atan2(math.sin(yaw0 + dyaw), math.cos(yaw0 + dyaw))  # wrapped to (-pi, pi]
    return replace(
        state,
        x=xr + half * math.cos(yaw1),
        y=yr + half * math.sin(yaw1),
        yaw=yaw1,
        speed=v1,
    )


# ---------------------------------------------------------------- plan re-projection


def reproject_waypoints(waypoints: np.ndarray, plan_state: EgoState, state: EgoState) -> np.ndarray:
    """Waypoints planned in the ego frame of ``plan_state`` -> the ego frame of ``state``.

    Between planner calls (plan_every ticks) the ego moves; call this before
    ``Controller.step`` so the controller sees the plan from where the ego is now.
    waypoints: float [T, 2|3] -> float64 [T, 2|3] (a heading column is rotated too).
    """
    w = np.asarray(waypoints, dtype=np.float64)  # [T, 2|3]
    world = ego_to_world(w[:, :2], plan_state.x, plan_state.y, plan_state.yaw)  # [T, 2]
    out = w.copy()
    out[:, :2] = world_to_ego(world, state.x, state.y, state.yaw)
    if w.shape[1] == 3:
        dyaw = plan_state.yaw - state.yaw
        out[:, 2] = np.arctan2(np.sin(w[:, 2] + dyaw), np.cos(w[:, 2] + dyaw))
    return out


# ---------------------------------------------------------------- controller


class Controller:
    """Pure pursuit + speed PID (SPEC §6). One instance per episode; ``reset()`` between."""

    def __init__(self, cfg: ControllerConfig | None = None) -> None:
        self.cfg = cfg if cfg is not None else ControllerConfig()
        self._integral = 0.0  # [m] integrated speed error
        self._prev_speed: float | None = None  # [m/s] for the derivative term
        self.last_target_speed = 0.0  # [m/s] diagnostics of the last step
        self.last_brake = False

    def reset(self) -> None:
        self._integral = 0.0
        self._prev_speed = None
        self.last_target_speed = 0.0
        self.last_brake = False

    def step(self, plan_waypoints: np.ndarray, state: EgoState, dt: float | None = None) -> tuple[float, float]:
        """(steer [rad], accel [m/s^2]) for one control period.

        plan_waypoints: float [T, 2|3] in the *current* ego frame (see
        ``reproject_waypoints``), at 0.5 s spacing; state: the ego now; dt [s] defaults
        to ``cfg.dt_s``.
        """
        cfg = self.cfg
        dt = cfg.dt_s if dt is None else float(dt)
        w = np.asarray(plan_waypoints, dtype=np.float64)
        if w.ndim != 2 or w.shape[0] < 1 or w.shape[1] not in (2, 3):
            raise ValueError(f"plan waypoints must have shape [T, 2] or [T, 3], got {w.shape}")
        if not np.isfinite(w).all():
            raise ValueError("plan waypoints contain NaN or inf")
        speed = max(float(state.speed), 0.0)
        steer = pure_pursuit_steer(w, speed, cfg)
        accel = self._speed_control(target_speed(w, cfg.plan_dt_s), speed, dt)
        return steer, accel

    def _speed_control(self, desired: float, speed: float, dt: float) -> float:
        cfg = self.cfg
        prev = self._prev_speed
        self._prev_speed = speed
        self.last_target_speed = desired
        stop = desired < cfg.brake_speed_mps
        overspeed = speed > cfg.brake_ratio * desired
        self.last_brake = stop or overspeed
        if stop:
            self._integral = 0.0
            return cfg.accel_min_mps2
        if overspeed:
            self._integral = 0.0
            return min(max(cfg.brake_kp * (desired - speed), cfg.accel_min_mps2), 0.0)
        err = desired - speed  # [m/s]
        dspeed = 0.0 if prev is None or dt <= 0 else (speed - prev) / dt  # [m/s^2]
        integral = min(max(self._integral + err * dt, -cfg.speed_integral_limit), cfg.speed_integral_limit)
        raw = cfg.speed_kp * err + cfg.speed_ki * integral - cfg.speed_kd * dspeed
        accel = min(max(raw, cfg.accel_min_mps2), cfg.accel_max_mps2)
        if accel == raw or (raw > cfg.accel_max_mps2) != (err > 0):
            self._integral = integral  # conditional integration (anti-windup)
        return accel
