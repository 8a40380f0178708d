"""run_episode (harness.run.episode) on a fake world: no SUMO, real records, real Criteria.

The fake world (:class:`FakeWorld`) has no other actors: its ego is wherever ``apply_ego`` put it,
its clock advances by ``dt`` per ``step()``. Routes are hand-made 1 m polylines with one drivable
lane under them (:func:`straight` east along y = 0, :func:`ell` east then north), so the real
:class:`harness.metrics.criteria.Criteria` judges the run. The policies are in this file.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pytest

from harness.api import Observation, Plan, RouteInfo
from harness.metrics.criteria import Criteria
from harness.records import Boxes, EgoState, InfractionEvent, Snapshot
from harness.route import Route
from harness.run.episode import EpisodeConfig, EpisodeLog, route_info, run_episode
from harness.sense.static_map import LaneGeom, StaticMap

START_INDEX = 3  # the fake world inserts the ego at the route's 4th point (3 m along), as World does
HORIZON = 8  # waypoints at 0.5 s


# ---------------------------------------------------------------- hand-made routes and map


def _route(points: np.ndarray, route_id: str = "fake_00") -> Route:
    n = len(points)
    return Route(route_id, 0, ("E",), ("E_0",), points.astype(np.float64), np.zeros(n, np.int8),
                 np.zeros(n, np.int32))


def straight(length_m: float) -> Route:
    """East along y = 0 from x = 0 to x = length_m, 1 m points."""
    xs = np.arange(0.0, length_m + 1e-9, 1.0)  # [M] [m]
    return _route(np.stack([xs, np.zeros_like(xs)], axis=1))


def ell(east_m: float = 20.0, north_m: float = 100.0) -> Route:
    """East to (east_m, 0), then north to (east_m, north_m), 1 m points."""
    a = np.stack([np.arange(0.0, east_m), np.zeros(int(east_m))], axis=1)  # [E, 2]
    b = np.stack([np.full(int(north_m) + 1, east_m), np.arange(0.0, north_m + 1e-9)], axis=1)  # [N + 1, 2]
    return _route(np.concatenate([a, b]))


def map_under(route: Route) -> StaticMap:
    """One drivable 3.2 m lane along the route's centreline, nothing else."""
    lane = LaneGeom("E_0", "E", 0, route.points.copy(), 3.2, 13.9, "normal", True, False)
    lo, hi = route.points.min(axis=0), route.points.max(axis=0)
    return StaticMap("fake.net.xml", (lane,), (), (), (), (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])))


# ---------------------------------------------------------------- the fake world


@dataclass
class FakeWorld:
    """WorldLike without SUMO. ``fail_in`` names a method that raises RuntimeError on its ``fail_at``-th call."""

    dt: float  # [s] per step()
    fail_in: str = ""
    fail_at: int = 0
    t: float = 0.0  # [s] since the ego was inserted
    ego: EgoState | None = None
    calls: dict[str, int] = field(default_factory=dict)

    def _count(self, name: str) -> None:
        k = self.calls.get(name, 0)
        self.calls[name] = k + 1
        if name == self.fail_in and k == self.fail_at:
            raise RuntimeError(f"boom in {name}")

    def insert_ego(self, route: Route, controlled: bool) -> EgoState:
        self._count("insert_ego")
        x, y = route.points[START_INDEX]
        self.ego = EgoState(float(x), float(y), route.start_yaw, 0.0)
        return self.ego

    def snapshot(self) -> Snapshot:
        self._count("snapshot")
        assert self.ego is not None
        return Snapshot(t=self.t, ego=self.ego, ego_lane="E_0", link_ahead=None, vehicles=Boxes.empty(),
                        pedestrians=Boxes.empty(), obstacles=Boxes.empty())

    def apply_ego(self, s: EgoState) -> None:
        self._count("apply_ego")
        self.ego = s

    def step(self) -> None:
        self._count("step")
        self.t = round(self.t + self.dt, 9)

    def steer_noise(self, t: float) -> float:
        return 0.0

    def handover(self, controlled: bool, route_index: int) -> bool:
        return True


# ---------------------------------------------------------------- policies


class Ahead:
    """Plans straight ahead of the ego at ``speed`` [m/s]; records the sim time of every call."""

    privileged = False

    def __init__(self, speed: float = 8.0) -> None:
        self.speed = speed
        self.times: list[float] = []
        self.resets = 0

    def reset(self, route: RouteInfo) -> None:
        self.resets += 1

    def plan(self, obs: Observation) -> Plan:
        self.times.append(obs.t)
        x = self.speed * 0.5 * np.arange(1, HORIZON + 1)  # [T] [m]
        return Plan(np.stack([x, np.zeros_like(x)], axis=1))


class Standing(Ahead):
    def __init__(self) -> None:
        super().__init__(speed=0.0)


class RaisingAfter(Ahead):
    def __init__(self, calls: int) -> None:
        super().__init__()
        self.calls = calls

    def plan(self, obs: Observation) -> Plan:
        if len(self.times) >= self.calls:
            raise RuntimeError(f"scripted failure after {self.calls} calls")
        return super().plan(obs)


class NaNAfter(Ahead):
    """Returns NaN waypoints after ``calls`` calls: its own Plan(...) raises PlanError."""

    def __init__(self, calls: int) -> None:
        super().__init__()
        self.calls = calls

    def plan(self, obs: Observation) -> Plan:
        plan = super().plan(obs)
        if len(self.times) > self.calls:
            return Plan(np.full_like(plan.waypoints, np.nan))
        return plan


class NotAPlan(Ahead):
    def plan(self, obs: Observation) -> Plan:
        super().plan(obs)
        return {"waypoints": np.zeros((HORIZON, 2))}  # type: ignore[return-value]


class NeverEnding:
    """A criteria object that never terminates and counts what run_episode asked of it."""

    termination: str | None = None
    route_completion = 12.5  # [%]
    lane_metres_passed = 7.0  # [m]
    outside_m = 0.0  # [m]

    def __init__(self) -> None:
        self.updates = 0
        self.finishes = 0

    def update(self, snap: Snapshot) -> list[InfractionEvent]:
        self.updates += 1
        return []

    def finish(self) -> list[InfractionEvent]:
        self.finishes += 1
        return []


# ---------------------------------------------------------------- helpers


def drive(route: Route, policy: object, *, dt: float = 0.05, plan_every: int = 2, world: FakeWorld | None = None,
          criteria: object = None) -> tuple[EpisodeLog, FakeWorld, object]:
    world = world or FakeWorld(dt)
    crit = criteria if criteria is not None else Criteria(route, map_under(route))
    log = run_episode(world, policy, route, crit, None,  # type: ignore[arg-type]
                      EpisodeConfig(step_length=dt, plan_every=plan_every), route_info(route, "fake", 0))
    return log, world, crit


def failure_words(log: EpisodeLog) -> str:
    """The failure's own words: in the status today; also in a ``reason`` field should the log grow one."""
    return " | ".join(str(v) for v in (log.status, getattr(log, "reason", "")) if v)


# ---------------------------------------------------------------- plan cadence


@pytest.mark.parametrize("plan_every", [1, 2, 5])
def test_policy_is_asked_every_plan_every_ticks_and_the_plan_drives_every_tick(plan_every: int) -> None:
    policy = Ahead()
    log, world, _ = drive(straight(60.0), policy, plan_every=plan_every)
    assert log.termination == "completed", log.status
    driven = log.ticks - 1  # the last tick ends the route before anyone plans or drives
    expected = [round(k * 0.05, 9) for k in range(0, driven, plan_every)]  # plans at ticks 0, n, 2n, ...
    assert policy.times == pytest.approx(expected, abs=1e-9)
    assert len(log.planner_ms) == len(log.plan_modes) == len(expected)
    assert world.calls["apply_ego"] == driven, "a plan drives every tick until the next one"
    assert world.calls["step"] == driven and world.calls["snapshot"] == log.ticks
    assert policy.resets == 1 and world.calls["insert_ego"] == 1


# ---------------------------------------------------------------- the hard tick limit


def test_criteria_that_never_end_stop_at_the_time_limit_plus_margin_as_route_timeout() -> None:
    route = straight(10.0)  # time limit int(0.8 s/m * 10 m + 5 s) = 13 s; hard stop 2 s later
    assert route.time_limit_s == 13.0
    crit = NeverEnding()
    log, world, _ = drive(route, Standing(), criteria=crit)
    assert log.termination == "route_timeout"
    assert log.status == "Failed - Agent timed out"
    assert log.ticks in (300, 301), "15 s at 20 Hz"  # ceil(15 / 0.05) in floating point
    assert log.sim_time_s == pytest.approx(15.0, abs=0.051)
    assert crit.updates == log.ticks and world.calls["step"] == log.ticks
    assert crit.finishes == 1
    assert log.route_completion == 12.5 and log.metres_completed == 7.0  # read off the criteria


# ---------------------------------------------------------------- status mapping (real Criteria)


def test_reaching_the_end_is_completed() -> None:
    log, _, _ = drive(straight(40.0), Ahead(8.0))
    assert (log.status, log.termination) == ("Completed", "completed")
    assert log.route_completion == 100.0
    assert [e.kind for e in log.events] == []
    # 37 m from the start point at <= 8 m/s, with the speed controller's ramp up: 5-9 s
    assert 5.0 < log.sim_time_s < 9.0, log.sim_time_s


def test_driving_straight_past_a_turn_is_a_route_deviation() -> None:
    log, _, _ = drive(ell(), Ahead(8.0))
    assert log.termination == "route_deviation"
    assert log.status == "Failed - Agent deviated from the route"
    assert [e.kind for e in log.events].count("route_dev") == 1
    x_end = log.ego_track[-1][1]
    assert x_end > 20.0 + 30.0 - 1.0, "the ego went on east, ≥ 30 m away from the northbound leg"
    assert 0.0 < log.route_completion < 25.0


def test_standing_still_for_180_s_is_blocked() -> None:
    route = straight(250.0)  # time limit int(0.8 * 250 + 5) = 205 s, after the 180 s of the blocked test
    log, _, _ = drive(route, Standing(), dt=0.5, plan_every=1)  # 0.5 s ticks: the blocked clock is sim time
    assert log.termination == "vehicle_blocked"
    assert log.status == "Failed - Agent got blocked"
    assert log.sim_time_s == pytest.approx(180.5, abs=1e-6), "more than 180 s since the first tick"
    assert [e.kind for e in log.events] == ["vehicle_blocked"]


def test_standing_still_past_the_time_limit_is_a_route_timeout() -> None:
    log, _, _ = drive(straight(10.0), Standing())  # time limit 13 s
    assert log.termination == "route_timeout"
    assert log.status == "Failed - Agent timed out"
    assert log.sim_time_s == pytest.approx(13.05, abs=1e-6), "the first tick with t > 13 s"
    assert [e.kind for e in log.events] == ["route_timeout"]


# ---------------------------------------------------------------- failures become the row's status


@pytest.mark.parametrize("method, at", [("step", 5), ("snapshot", 7), ("apply_ego", 3), ("insert_ego", 0)])
def test_world_that_raises_gives_a_failed_simulation_status_not_an_exception(method: str, at: int) -> None:
    crit = NeverEnding()
    world = FakeWorld(0.05, fail_in=method, fail_at=at)
    log, _, _ = drive(straight(40.0), Ahead(), world=world, criteria=crit)
    assert log.status.startswith("Failed - "), log.status
    words = failure_words(log)
    assert "simulation" in words and f"RuntimeError: boom in {method}" in words, words
    assert log.termination == "", "no criterion ended the route"
    assert crit.finishes == 1, "the criteria are closed (outside-lanes event) on a failure too"
    assert log.route_completion == 12.5  # the partial scores are kept
    ticks = {"step": at + 1, "snapshot": at, "apply_ego": at + 1, "insert_ego": 0}[method]
    assert log.ticks == ticks


def test_policy_that_raises_gives_a_failed_planner_exception_status() -> None:
    policy = RaisingAfter(calls=4)
    log, _, _ = drive(straight(60.0), policy)
    assert log.status.startswith("Failed - "), log.status
    assert "planner exception: RuntimeError: scripted failure after 4 calls" in failure_words(log)
    assert log.ticks == 4 * 2 + 1, "the 5th plan (tick 8) raised"
    assert log.termination == "" and 0.0 < log.route_completion < 100.0


def test_policy_that_returns_nan_gives_a_failed_invalid_plan_status() -> None:
    log, _, _ = drive(straight(60.0), NaNAfter(calls=3))
    assert log.status.startswith("Failed - "), log.status
    assert "planner invalid plan: plan waypoints contain NaN" in failure_words(log)
    assert log.ticks == 3 * 2 + 1
    assert all(math.isfinite(v) for rec in log.ego_track for v in rec), "no NaN reached the ego"


def test_policy_that_returns_no_plan_gives_a_failed_invalid_plan_status() -> None:
    log, _, _ = drive(straight(60.0), NotAPlan())
    assert log.status.startswith("Failed - "), log.status
    assert "planner invalid plan: returned dict, not Plan" in failure_words(log)
    assert log.ticks == 1


class ResetRaises(Ahead):
    def reset(self, route: RouteInfo) -> None:
        raise ValueError(f"no weights for {route.route_id}")


def test_policy_whose_reset_raises_fails_its_row_before_the_first_tick() -> None:
    policy = ResetRaises()
    log, world, _ = drive(straight(60.0), policy)
    assert log.status.startswith("Failed - "), log.status
    assert "ValueError: no weights for fake_00" in failure_words(log)
    assert log.ticks == 0 and policy.times == [] and "snapshot" not in world.calls


# ---------------------------------------------------------------- plan diagnostics


class Diagnosing(Ahead):
    """Reports a running count as Plan.diagnostics on all but every third plan."""

    def plan(self, obs: Observation) -> Plan:
        plan = super().plan(obs)
        n = len(self.times)
        return plan if n % 3 == 0 else Plan(plan.waypoints, diagnostics={"imag_calls": float(n)})


def test_the_log_keeps_the_latest_plan_diagnostics_and_none_without_them() -> None:
    policy = Diagnosing()
    log, _, _ = drive(straight(60.0), policy)
    n = len(policy.times)
    last_with = max(i for i in range(1, n + 1) if i % 3)
    assert log.diagnostics == {"imag_calls": float(last_with)}, "a plan without diagnostics keeps the last ones"
    log, _, _ = drive(straight(60.0), Ahead())
    assert log.diagnostics == {}
