"""Closed-loop tests of harness.act.control without any simulator.

A toy planner re-plans from a reference path every control tick (or every 2 ticks,
re-projected, as the harness does at plan_every = 2): the next 8 path points at 0.5 s
spacing at the desired speed, measured along the path from the ego's projection, in the
ego frame. The kinematic bicycle closes the loop; dt = 0.05 s.

Measured with the default ControllerConfig (k = 0.4 s, L0 = 3 m, L in [2, 10] m, P-only
speed loop Kp = 1/s), cross-track error of the geometric centre:
- straight, 8 m/s, start at rest 1 m off the line: |v - 8| < 0.3 m/s after 3.95 s,
  cross-track < 0.1 m after 2.35 s, 0.000 m / 8.000 m/s after 10 s, no speed overshoot.
- 90 deg turn (30 m straight, arc, 80 m straight, the last 4.5 s of path unused),
  max over the run / RMS over the run / RMS over the arc only:
  R = 10 m, 8 m/s: 0.424 / 0.168 / 0.286 m;   R = 12 m, 8 m/s: 0.347 / 0.138 / 0.219 m;
  R = 12 m, 6 m/s: 0.263 / 0.091 / 0.147 m;   R = 15 m, 7 m/s: 0.237 / 0.087 / 0.130 m.
  With plan_every = 2 and re-projection (as the harness runs): R = 12 m, 8 m/s:
  0.361 / 0.141 / 0.230 m. Speed stays within 0.044 m/s of the target through the arc; the
  final heading is 90 deg to 1e-4 rad. (The look-ahead was 0.1 s / 2 m before ltf needed a
  longer one; that tracked ideal plans tighter, R = 10 m: 0.31 / 0.11 / 0.24 m.)
- stop (all waypoints collapse onto the ego) from 8 m/s: full brake, stopped after
  4.0 m (v^2 / 2|a_min| = 4.0 m), speed never negative, never moves backwards.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from harness.act.control import (
    MAX_STEER_RAD,
    Controller,
    ControllerConfig,
    bicycle_step,
    lookahead_point,
    pure_pursuit_steer,
    reproject_waypoints,
    target_speed,
)
from harness.geometry import point_segment_distance, world_to_ego
from harness.records import EgoState

DT = 0.05  # [s]


# ---------------------------------------------------------------- helpers


def straight_path(length: float = 400.0, step: float = 0.05) -> np.ndarray:
    x = np.arange(0.0, length, step)
    return np.stack([x, np.zeros_like(x)], axis=1)  # [P, 2]


def turn_path(radius: float, pre: float = 30.0, post: float = 80.0, step: float = 0.05) -> np.ndarray:
    """Straight along +x to the origin, a 90 deg left arc of ``radius``, straight along +y."""
    pts = [(x, 0.0) for x in np.arange(-pre, 0.0, step)]
    pts += [(radius * math.sin(a), radius * (1 - math.cos(a))) for a in np.arange(0.0, math.pi / 2, step / radius)]
    pts += [(radius, y) for y in np.arange(radius, radius + post, step)]
    return np.array(pts)  # [P, 2]


class PathPlanner:
    """8 waypoints at 0.5 s spacing along ``path`` at ``speed``, from the ego's projection."""

    def __init__(self, path: np.ndarray, speed: float) -> None:
        self.path = path
        self.s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])  # [P]
        self.speed = speed
        self.idx = 0
        self.stop_at: float | None = None  # arc length [m] the waypoints must not pass

    def project(self, st: EgoState) -> float:
        lo, hi = max(self.idx - 50, 0), min(self.idx + 400, len(self.path))
        d = np.linalg.norm(self.path[lo:hi] - [st.x, st.y], axis=1)
        self.idx = lo + int(np.argmin(d))
        return float(self.s[self.idx])

    def plan(self, st: EgoState) -> np.ndarray:
        s_targets = self.project(st) + self.speed * 0.5 * np.arange(1, 9)  # [8]
        if self.stop_at is not None:
            s_targets = np.minimum(s_targets, self.stop_at)
        wp = np.stack([np.interp(s_targets, self.s, self.path[:, 0]), np.interp(s_targets, self.s, self.path[:, 1])], 1)
        return world_to_ego(wp, st.x, st.y, st.yaw)  # [8, 2]

    def cross_track(self, st: EgoState) -> float:
        lo, hi = max(self.idx - 50, 0), min(self.idx + 400, len(self.path))
        return point_segment_distance(np.array([st.x, st.y]), self.path[lo:hi])


def drive(
    planner: PathPlanner,
    state: EgoState,
    seconds: float,
    plan_every: int = 1,
    cfg: ControllerConfig | None = None,
) -> tuple[np.ndarray, np.ndarray, list[EgoState]]:
    """Closed loop until ``seconds`` or 4.5 s before the path ends: (cte [N], speed [N], states)."""
    ctl = Controller(cfg)
    ctes, speeds, states = [], [], [state]
    plan, plan_state = None, state
    for k in range(int(round(seconds / DT))):
        if planner.project(state) > planner.s[-1] - planner.speed * 4.5:
            break
        if k % plan_every == 0:
            plan, plan_state = planner.plan(state), state
        assert plan is not None
        steer, accel = ctl.step(reproject_waypoints(plan, plan_state, state), state, DT)
        state = bicycle_step(state, steer, accel, DT)
        states.append(state)
        ctes.append(planner.cross_track(state))
        speeds.append(state.speed)
    return np.array(ctes), np.array(speeds), states


def rms(a: np.ndarray) -> float:
    return float(np.sqrt(np.mean(a**2)))


# ---------------------------------------------------------------- (1) straight line


def test_straight_line_converges_to_speed_and_line() -> None:
    planner = PathPlanner(straight_path(), speed=8.0)
    start = EgoState(x=0.0, y=1.0, yaw=0.0, speed=0.0)  # at rest, 1 m left of the line
    cte, speed, _ = drive(planner, start, seconds=30.0)
    t = np.arange(1, len(speed) + 1) * DT
    settled = t > 10.0
    assert settled.sum() > 100
    assert np.all(np.abs(speed[settled] - 8.0) < 0.3)
    assert np.all(cte[settled] < 0.1)
    assert speed.max() < 8.3  # no overshoot beyond the tolerance
    assert cte[t > 5.0].max() < 0.1


# ---------------------------------------------------------------- (2) 90 degree turn


TURN_MARGIN = 1.10  # limits = the errors measured in the module docstring + 10 %: tracking 10 % worse fails


@pytest.mark.parametrize(
    ("radius", "speed", "plan_every", "measured"),
    [  # measured (max, RMS, RMS over the arc) cross-track error [m] with the default gains
        (10.0, 8.0, 1, (0.424, 0.168, 0.286)),
        (12.0, 8.0, 1, (0.347, 0.138, 0.219)),
        (12.0, 6.0, 1, (0.263, 0.091, 0.147)),
        (15.0, 7.0, 1, (0.237, 0.087, 0.130)),
        (12.0, 8.0, 2, (0.361, 0.141, 0.230)),
    ],
)
def test_ninety_degree_turn_tracking(radius: float, speed: float, plan_every: int,
                                     measured: tuple[float, float, float]) -> None:
    path = turn_path(radius)
    planner = PathPlanner(path, speed=speed)
    start = EgoState(x=float(path[0, 0]), y=0.0, yaw=0.0, speed=speed)
    cte, v, states = drive(planner, start, seconds=30.0, plan_every=plan_every)
    assert states[-1].y > radius + 5.0, "the ego must have completed the turn"
    assert abs(states[-1].yaw - math.pi / 2) < 1e-3
    in_arc = np.array([s.x > -1.0 and s.y < radius + 1.0 for s in states[1:]])  # [N]
    assert in_arc.sum() > 20
    max_cte, rms_cte, rms_arc = measured
    assert cte.max() < TURN_MARGIN * max_cte
    assert rms(cte) < TURN_MARGIN * rms_cte
    assert rms(cte[in_arc]) < TURN_MARGIN * rms_arc
    assert np.all(np.abs(v - speed) < 0.05)  # measured <= 0.044 m/s: the chord-based target speed barely drops


# ---------------------------------------------------------------- (3) stop


def test_collapsed_waypoints_stop_within_braking_distance_and_never_reverse() -> None:
    """All 8 waypoints on the ego centre (desired 0 < 0.4 m/s): full brake, -8 m/s^2.

    From 8 m/s the ideal distance is v^2 / (2 * 8) = 4.0 m; allow 4.5 m.
    """
    ctl = Controller()
    st = EgoState(x=0.0, y=0.0, yaw=0.0, speed=8.0)
    xs, speeds = [st.x], [st.speed]
    for _ in range(100):
        steer, accel = ctl.step(np.zeros((8, 2)), st, DT)
        assert steer == 0.0
        assert ctl.last_brake
        st = bicycle_step(st, steer, accel, DT)
        xs.append(st.x)
        speeds.append(st.speed)
    speeds_a, xs_a = np.array(speeds), np.array(xs)
    stopped = int(np.argmax(speeds_a < 0.1))
    assert speeds_a[stopped] < 0.1
    assert xs_a[stopped] < 4.5
    assert np.all(speeds_a >= 0.0)
    assert np.all(np.diff(xs_a) >= -1e-12), "never moves backwards"
    assert xs_a[-1] == pytest.approx(4.0, abs=1e-9)  # stopped exactly where v reached 0


def test_stop_at_a_point_ahead_on_the_path() -> None:
    """The planner clamps its waypoints at a stop point 30 m ahead (driving at 8 m/s).

    As the stop point comes within 1.0 s of travel the first waypoint pair shortens
    (proportional overspeed braking), within 0.5 s it collapses (full brake). The ego
    stops before the stop point (measured: 27.4 m), never reverses, and stays stopped.
    """
    planner = PathPlanner(straight_path(), speed=8.0)
    planner.stop_at = 30.0
    st = EgoState(x=0.0, y=0.0, yaw=0.0, speed=8.0)
    _, speed, states = drive(planner, st, seconds=10.0)
    xs = np.array([s.x for s in states])
    assert speed[-1] == 0.0
    assert np.all(speed >= 0.0)
    assert np.all(np.diff(xs) >= -1e-12)
    assert 26.0 < xs[-1] < 31.0


# ---------------------------------------------------------------- (4) steering limit


def test_steer_clipped_at_35_degrees() -> None:
    cfg = ControllerConfig()
    sharp_left = np.array([[0.5, 3.0], [0.0, 6.0], [-1.0, 9.0]])  # [3, 2] hard left
    assert pure_pursuit_steer(sharp_left, 5.0, cfg) == pytest.approx(MAX_STEER_RAD)
    assert pure_pursuit_steer(sharp_left * [1.0, -1.0], 5.0, cfg) == pytest.approx(-MAX_STEER_RAD)
    steer, _ = Controller().step(sharp_left, EgoState(0.0, 0.0, 0.0, 5.0), DT)
    assert abs(steer) <= math.radians(35.0) + 1e-12
    assert MAX_STEER_RAD == pytest.approx(math.radians(35.0))


def test_pure_pursuit_steer_by_hand() -> None:
    """delta = atan(2 L sin(alpha) / L_d), alpha measured at the rear axle (-1.45, 0).

    speed 0 -> L_d = 2.0 m. A plan straight ahead gives 0. One waypoint (3, 1): the
    polyline is the segment from the centre (0, 0) to (3, 1); its point p = t (3, 1) at
    distance 2 from the rear axle solves |(1.45 + 3 t, t)| = 2, i.e.
    10 t^2 + 8.7 t + 2.1025 - 4 = 0, t = 0.18061, p = (0.5418, 0.1806),
    alpha = atan2(0.1806, 1.9918) = 0.09043 rad, delta = atan(2 * 2.9 * sin(alpha) / 2) = 0.2561 rad.
    (L0 = 2 m set explicitly; the default look-ahead is longer.)
    """
    cfg = ControllerConfig(lookahead_gain_s=0.1, lookahead_offset_m=2.0)
    assert pure_pursuit_steer(np.array([[4.0, 0.0], [8.0, 0.0]]), 0.0, cfg) == 0.0
    w = np.array([[3.0, 1.0]])
    rear = np.array([-1.45, 0.0])
    p = lookahead_point(np.vstack([[0.0, 0.0], w]), rear, 2.0)
    assert p is not None
    t = (-8.7 + math.sqrt(8.7**2 + 4 * 10.0 * 1.8975)) / (2 * 10.0)
    assert t == pytest.approx(0.18061, abs=1e-5)
    assert p == pytest.approx([3.0 * t, 1.0 * t])
    alpha = math.atan2(t, 1.45 + 3.0 * t)
    delta = math.atan(2 * 2.9 * math.sin(alpha) / 2.0)
    assert delta == pytest.approx(0.2561, abs=1e-4)
    assert pure_pursuit_steer(w, 0.0, cfg) == pytest.approx(delta)
    assert pure_pursuit_steer(w * [1.0, -1.0], 0.0, cfg) == pytest.approx(-delta)  # right is negative


def test_lookahead_extrapolates_a_short_polyline() -> None:
    """A polyline that ends inside the circle: its last segment is extended to meet it."""
    p = lookahead_point(np.array([[0.0, 0.0], [0.5, 0.0]]), np.array([-1.45, 0.0]), 3.0)
    assert p == pytest.approx([1.55, 0.0])
    assert lookahead_point(np.zeros((3, 2)), np.array([-1.45, 0.0]), 3.0) is None


def test_target_speed_is_transfusers_first_pair_spacing() -> None:
    """TransFuser: ||w[0] - w[1]|| * 2 (the origin is not used)."""
    w = np.array([[1.0, 0.0], [4.0, 4.0], [10.0, 4.0]])
    assert target_speed(w) == pytest.approx(10.0)
    assert target_speed(np.array([[2.0, 0.0]])) == pytest.approx(4.0)
    ctl = Controller()
    ctl.step(np.array([[1.0, 0.0], [1.1, 0.0]]), EgoState(0.0, 0.0, 0.0, 1.0), DT)
    assert ctl.last_target_speed == pytest.approx(0.2) and ctl.last_brake  # < 0.4 m/s: stop
    ctl.step(np.array([[2.0, 0.0], [4.0, 0.0]]), EgoState(0.0, 0.0, 0.0, 4.5), DT)
    assert ctl.last_brake  # 4.5 > 1.1 * 4.0
    _, accel = ctl.step(np.array([[2.0, 0.0], [4.0, 0.0]]), EgoState(0.0, 0.0, 0.0, 4.3), DT)
    assert not ctl.last_brake and accel == pytest.approx(-0.3)  # P only: Kp (4 - 4.3)


def test_accel_limits() -> None:
    ctl = Controller()
    _, accel = ctl.step(np.array([[10.0, 0.0], [20.0, 0.0]]), EgoState(0.0, 0.0, 0.0, 0.0), DT)
    assert accel == 3.0
    _, accel = ctl.step(np.array([[2.0, 0.0], [4.0, 0.0]]), EgoState(0.0, 0.0, 0.0, 15.0), DT)
    assert accel == -8.0  # overspeed: brake_kp * (4 - 15) = -22 -> clipped


def test_invalid_waypoints_rejected() -> None:
    ctl = Controller()
    with pytest.raises(ValueError):
        ctl.step(np.array([[np.nan, 0.0]]), EgoState(0.0, 0.0, 0.0, 1.0), DT)
    with pytest.raises(ValueError):
        ctl.step(np.zeros((4, 4)), EgoState(0.0, 0.0, 0.0, 1.0), DT)
    with pytest.raises(ValueError):
        ControllerConfig(lookahead_min_m=1.0)  # inside wheelbase / 2


# ---------------------------------------------------------------- (5) bicycle by hand


def test_bicycle_straight_line_by_hand() -> None:
    """v 10 m/s, a 2 m/s^2, 0.5 s: v1 = 11, distance (10 + 11) / 2 * 0.5 = 5.25 m."""
    st = EgoState(x=1.0, y=2.0, yaw=0.0, speed=10.0)
    nxt = bicycle_step(st, 0.0, 2.0, 0.5)
    assert (nxt.x, nxt.y, nxt.yaw, nxt.speed) == pytest.approx((6.25, 2.0, 0.0, 11.0))
    # along yaw = 90 deg: moves along +y
    st = EgoState(x=0.0, y=0.0, yaw=math.pi / 2, speed=4.0)
    nxt = bicycle_step(st, 0.0, 0.0, 1.0)
    assert (nxt.x, nxt.y) == pytest.approx((0.0, 4.0), abs=1e-12)
    assert nxt.length == st.length and nxt.width == st.width


def test_bicycle_braking_stops_mid_step_without_reverse() -> None:
    """v 2 m/s, a -8 m/s^2, 1 s: stops after 0.25 s, distance 2^2 / 16 = 0.25 m."""
    nxt = bicycle_step(EgoState(0.0, 0.0, 0.0, 2.0), 0.0, -8.0, 1.0)
    assert nxt.speed == 0.0
    assert nxt.x == pytest.approx(0.25)
    again = bicycle_step(nxt, 0.3, -8.0, 1.0)
    assert (again.x, again.y, again.yaw, again.speed) == (nxt.x, nxt.y, nxt.yaw, 0.0)


def test_bicycle_constant_curvature_quarter_turn_by_hand() -> None:
    """tan(delta) / L = 1 / R with R = 10 m about the rear axle.

    Start: centre (0, 0), yaw 0, rear axle (-1.45, 0); centre of rotation (-1.45, 10).
    After the rear axle travels R * pi / 2 (at 10 m/s for pi / 2 s): rear axle at
    (-1.45 + 10, 10) = (8.55, 10), yaw pi / 2, centre 1.45 m ahead: (8.55, 11.45).
    In 100 steps or in 1 step: the integration is exact.
    """
    steer = math.atan(2.9 / 10.0)
    for n in (1, 100):
        st = EgoState(x=0.0, y=0.0, yaw=0.0, speed=10.0)
        for _ in range(n):
            st = bicycle_step(st, steer, 0.0, (math.pi / 2) / n)
        assert (st.x, st.y, st.yaw, st.speed) == pytest.approx((8.55, 11.45, math.pi / 2, 10.0), abs=1e-9)
    # the centre itself stays on the circle of radius sqrt(R^2 + (L/2)^2) about (-1.45, 10)
    st = EgoState(x=0.0, y=0.0, yaw=0.0, speed=10.0)
    for _ in range(37):
        st = bicycle_step(st, steer, 0.0, 0.05)
        assert math.hypot(st.x + 1.45, st.y - 10.0) == pytest.approx(math.hypot(10.0, 1.45))


def test_reproject_waypoints_round_trip() -> None:
    """A world point planned from one pose reads the same from another pose."""
    a = EgoState(x=1.0, y=2.0, yaw=0.3, speed=5.0)
    b = EgoState(x=2.0, y=2.5, yaw=0.4, speed=5.0)
    world = np.array([[10.0, 5.0], [12.0, 7.0]])
    wa = world_to_ego(world, a.x, a.y, a.yaw)
    wb = reproject_waypoints(wa, a, b)
    assert wb == pytest.approx(world_to_ego(world, b.x, b.y, b.yaw))
    w3 = np.hstack([wa, [[0.1], [0.2]]])
    assert reproject_waypoints(w3, a, b)[:, 2] == pytest.approx([0.0, 0.1])
