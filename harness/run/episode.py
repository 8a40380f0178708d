"""run_episode: one route, one seed, one policy (SPEC §1)."""

from __future__ import annotations

import math
import time
from collections import deque
from dataclasses import dataclass, field, replace
from typing import Any, Protocol

import numpy as np

from harness.act.control import Controller, bicycle_step, reproject_waypoints
from harness.api import Observation, Plan, PlanError, Policy, RouteInfo
from harness.metrics.criteria import Criteria
from harness.metrics.statuses import DIALECT_LB10, route_status
from harness.records import EgoState, InfractionEvent, Snapshot
from harness.route import Route
from harness.run.dagger import HandoverSchedule, expert_drives
from harness.sense.bev import CHANNELS, BevRenderer
from harness.sense.observation import RouteTracker
from harness.suite import LATENCY_NONE, parse_latency

HISTORY_TICKS = 21  # snapshots kept for the BEV's -0.5 s / -1.0 s channels at 20 Hz
FRAME_EVERY_PLANS = 2  # video frames keep every n-th plan (10 Hz planning -> 5 fps)
TIME_LIMIT_MARGIN_S = 2.0  # [s] hard stop beyond the route timeout, should the criteria not end it
EFFECT_EPS_S = 1e-6  # [s] a plan due at t takes effect on a tick whose clock reads t up to float rounding


class WorldLike(Protocol):
    def insert_ego(self, route: Route, controlled: bool) -> EgoState: ...
    def snapshot(self) -> Snapshot: ...
    def apply_ego(self, s: EgoState) -> None: ...
    def step(self) -> None: ...
    def steer_noise(self, t: float) -> float: ...
    def handover(self, controlled: bool, route_index: int) -> bool: ...


class PlannerFailure(RuntimeError):
    """The policy raised, timed out or returned an invalid plan."""


class PlannerSetupFailure(PlannerFailure):
    """The policy could not be reset for the route (the leaderboard's agent set-up)."""


@dataclass(frozen=True)
class EpisodeConfig:
    step_length: float = 0.05  # [s]
    plan_every: int = 2  # [ticks]
    keep_snapshots: bool = False  # keep every snapshot in the log (data collection)
    record_frames: bool = False  # keep (bev, plan) per planning tick (videos)
    handover: HandoverSchedule | None = None  # DAgger collection: the autopilot takes over at times
    latency: str = LATENCY_NONE  # planner latency (harness.suite.parse_latency; docs/latency.md)
    stop_s: float | None = None  # [s] replay: end the episode after the tick at this sim time (None: no stop)


@dataclass
class EpisodeLog:
    route: Route
    seed: int
    status: str = "Completed"  # leaderboard-1.0 status (statuses.route_status); the row gets its dialect's
    termination: str = ""  # criteria termination, or "" for a failure before it
    failure: str = ""  # "" | a statuses.FAILURE_KINDS key: agent_setup, agent_crashed, simulation_crashed
    reason: str = ""  # our own words for the failure (exception text), "" without one
    events: list[InfractionEvent] = field(default_factory=list)
    route_completion: float = 0.0  # [%]
    metres_completed: float = 0.0  # [m]
    outside_m: float = 0.0  # [m]
    ticks: int = 0
    sim_time_s: float = 0.0
    wall_time_s: float = 0.0
    ego_track: list[tuple[float, float, float, float, float]] = field(default_factory=list)  # (t, x, y, yaw, v)
    plan_modes: list[str] = field(default_factory=list)
    planner_ms: list[float] = field(default_factory=list)
    expert_ticks: list[bool] = field(default_factory=list)  # per tick: SUMO's driver drove the ego (handover)
    snapshots: list[Snapshot] = field(default_factory=list)
    frames: list[tuple[float, np.ndarray, Plan]] = field(default_factory=list)  # (t, bit-packed BEV, plan)
    request_t: list[float] = field(default_factory=list)  # [s] sim time of each planner call's observation
    effect_t: list[float] = field(default_factory=list)  # [s] sim time each plan took effect (latency: later)
    diagnostics: dict[str, float] = field(default_factory=dict)  # the latest plan's Plan.diagnostics ({}: none came)


def route_info(route: Route, suite: str, seed: int) -> RouteInfo:
    return RouteInfo(route.id, suite, route.points.astype(np.float32), route.commands.copy(), route.length_m, seed)


def _ask(policy: Policy, obs: Observation) -> Plan:
    try:
        plan = policy.plan(obs)
    except PlanError as exc:
        raise PlannerFailure(f"planner invalid plan: {exc}") from exc
    except PlannerFailure:
        raise
    except Exception as exc:  # noqa: BLE001 - any policy error ends the route as a failed row
        raise PlannerFailure(f"planner exception: {type(exc).__name__}: {exc}") from exc
    if not isinstance(plan, Plan):
        raise PlannerFailure(f"planner invalid plan: returned {type(plan).__name__}, not Plan")
    if not np.isfinite(plan.waypoints).all():  # a validated Plan whose array was changed afterwards
        try:
            Plan(plan.waypoints, plan.mode, plan.think_score)  # the same check and words as the planner process
        except PlanError as exc:
            raise PlannerFailure(f"planner invalid plan: {exc}") from exc
    return plan


def run_episode(world: WorldLike, policy: Policy, route: Route, criteria: Criteria, renderer: BevRenderer | None,
                cfg: EpisodeConfig, info: RouteInfo) -> EpisodeLog:
    """Drive one route to its end; failures become the log's status, never exceptions."""
    ep = Episode(world, route, criteria, renderer, cfg, info.seed, controlled=not getattr(policy, "privileged", False))
    try:
        ep.begin()
        try:
            policy.reset(info)
        except PlannerFailure as exc:  # e.g. its planner process could not be restarted
            raise PlannerSetupFailure(str(exc)) from exc
        except Exception as exc:  # noqa: BLE001 - a policy that cannot start this route fails its row
            raise PlannerSetupFailure(f"planner reset failed: {type(exc).__name__}: {exc}") from exc
        obs = ep.advance()
        while obs is not None:
            t0 = time.perf_counter()
            plan = _ask(policy, obs)
            obs = ep.step(plan, (time.perf_counter() - t0) * 1e3)
    except PlannerSetupFailure as exc:
        ep.fail("agent_setup", str(exc))
    except PlannerFailure as exc:
        ep.fail("agent_crashed", str(exc))
    except Exception as exc:  # noqa: BLE001 - a SUMO error ends the route as a failed row
        ep.fail("simulation_crashed", f"simulation error: {type(exc).__name__}: {exc}")
    return ep.finish()


@dataclass(frozen=True)
class _Pending:
    """A plan on its way to the controller (latency): it takes effect on the first tick at or after ``effect_t``."""

    plan: Plan
    pose: EgoState  # ego state the plan was made at
    effect_t: float  # [s] sim time it takes effect


class Episode:
    """The episode's tick loop as a stepper: ``advance()`` runs ticks until the planner is asked (it returns that
    Observation) or the route ends (None); ``step(plan)`` hands the answer back and advances again.

    :func:`run_episode` drives it with a policy; ``harness.gym`` drives it with an agent's actions. World errors
    propagate; the caller records them with :meth:`fail`. :meth:`finish` closes the log once.
    """

    def __init__(self, world: WorldLike, route: Route, criteria: Criteria, renderer: BevRenderer | None,
                 cfg: EpisodeConfig, seed: int, controlled: bool = True) -> None:
        self.world, self.route, self.criteria, self.renderer, self.cfg = world, route, criteria, renderer, cfg
        self.controlled = controlled
        self.log = EpisodeLog(route=route, seed=seed)
        self.latency = parse_latency(cfg.latency)
        self.wall0 = time.perf_counter()
        self.history: deque[Snapshot] = deque(maxlen=HISTORY_TICKS)
        self.tracker = RouteTracker(route)
        self.controller = Controller()
        self.plan: Plan | None = None  # the plan the controller follows
        self.plan_pose: EgoState | None = None  # ego state the current plan was made at
        self.pending: _Pending | None = None  # a computed plan not yet in effect (latency only)
        self.direct: tuple[float, float] | None = None  # (steer [rad], accel [m/s^2]) from step_control (gym)
        self.max_ticks = int(math.ceil((route.time_limit_s + TIME_LIMIT_MARGIN_S) / cfg.step_length))
        if cfg.stop_s is not None:  # replay: no need to drive past the moment of interest
            self.max_ticks = min(self.max_ticks, int(math.floor(cfg.stop_s / cfg.step_length + 1e-9)) + 1)
        self.switches = None
        if cfg.handover is not None and controlled:
            self.switches = cfg.handover.switch_times(route.time_limit_s + TIME_LIMIT_MARGIN_S)  # [S] [s]
        self.expert = not controlled  # who drives now: SUMO's driver model (True) or the policy via the controller
        self.tick = 0
        self.snap: Snapshot | None = None  # this tick's snapshot, while the tick is under way
        self.done = False
        self._obs: Observation | None = None  # the observation advance() returned; step() must answer it

    def begin(self) -> None:
        """Insert the ego (before the policy's reset, as the leaderboard does)."""
        self.world.insert_ego(self.route, self.controlled)

    def advance(self) -> Observation | None:
        """Run ticks until the planner must be asked (its Observation) or the route ended (None)."""
        log, cfg, world = self.log, self.cfg, self.world
        while not self.done and self.tick < self.max_ticks:
            if self.snap is None:  # a new tick: observe, judge, decide whether to ask
                snap = self.snap = world.snapshot()
                ego = snap.ego
                log.events.extend(self.criteria.update(snap))
                log.ego_track.append((snap.t, ego.x, ego.y, ego.yaw, ego.speed))
                if cfg.keep_snapshots:
                    log.snapshots.append(snap)
                log.ticks = self.tick + 1
                if self.criteria.termination is not None:
                    self.done = True
                    return None
                self.tracker.update(ego)
                self._handover(snap)
                log.expert_ticks.append(self.expert)
                if not self.expert:
                    self._take_effect(snap.t)
                    first = self.plan is None and self.direct is None
                    if self.pending is None and (first or self.tick % cfg.plan_every == 0):
                        self._obs = _observe(snap, self.tracker, self.renderer, self.history)
                        return self._obs
            self._drive(self.snap)
        if not self.done:
            self.log.termination = self.criteria.termination or "route_timeout"
            self.done = True
        return None

    def step(self, plan: Plan, planner_ms: float) -> Observation | None:
        """The answer to the observation ``advance`` returned, computed in ``planner_ms`` [ms]; advance again."""
        obs, snap, log = self._obs, self.snap, self.log
        if obs is None or snap is None:
            raise RuntimeError("Episode.step() without an observation to answer (call advance() first)")
        self._obs = None
        log.planner_ms.append(planner_ms)
        log.plan_modes.append(plan.mode)
        log.request_t.append(snap.t)
        if plan.diagnostics is not None:  # a policy's running per-route aggregates: the latest are the route's
            log.diagnostics = dict(plan.diagnostics)
        if self.cfg.record_frames and len(log.planner_ms) % FRAME_EVERY_PLANS == 1:
            log.frames.append((snap.t, np.packbits(obs.bev > 0, axis=0), plan))
        if self.latency.synchronous:
            self.plan, self.plan_pose = plan, snap.ego
            log.effect_t.append(snap.t)
        else:
            effect_t = snap.t + self.latency.delay_s(plan.mode, planner_ms)
            self.pending = _Pending(plan, snap.ego, effect_t)
            self._take_effect(snap.t)
        return self.advance()

    def step_control(self, steer: float, accel: float) -> Observation | None:
        """Answer the observation with a direct (steer [rad], accel [m/s^2]) held until the next planning tick
        (the Gymnasium env's ``action="control"``): no plan, no controller, no latency."""
        if self._obs is None or self.snap is None:
            raise RuntimeError("Episode.step_control() without an observation to answer (call advance() first)")
        self._obs = None
        self.log.request_t.append(self.snap.t)
        self.log.effect_t.append(self.snap.t)
        self.direct = (float(steer), float(accel))
        return self.advance()

    def fail(self, failure: str, reason: str) -> None:
        self.log.failure, self.log.reason = failure, reason
        self.done = True

    def finish(self) -> EpisodeLog:
        """Close the log: the criteria's last word, status, completion, times."""
        log, criteria = self.log, self.criteria
        log.events.extend(criteria.finish())  # the outside-lanes event, also for failed routes
        log.termination = criteria.termination or log.termination
        log.status = route_status(DIALECT_LB10, log.termination, log.failure)
        log.route_completion = criteria.route_completion
        log.metres_completed = criteria.lane_metres_passed  # the leaderboard's IS denominator
        log.outside_m = criteria.outside_m
        log.sim_time_s = log.ego_track[-1][0] if log.ego_track else 0.0
        log.wall_time_s = time.perf_counter() - self.wall0
        return log

    # ------------------------------------------------------------ one tick's parts

    def _handover(self, snap: Snapshot) -> None:
        if self.switches is not None and expert_drives(self.switches, snap.t) != self.expert:
            if self.world.handover(self.expert, self.tracker.index):
                self.expert = not self.expert
                if not self.expert:  # the policy takes over: plan now, from a fresh controller
                    self.plan, self.pending = None, None
                    self.controller.reset()

    def _take_effect(self, t: float) -> None:
        """A pending plan whose time has come (first tick at or after its effect time) replaces the current one."""
        if self.pending is not None and t >= self.pending.effect_t - EFFECT_EPS_S:
            self.plan, self.plan_pose = self.pending.plan, self.pending.pose
            self.log.effect_t.append(t)
            self.pending = None

    def _drive(self, snap: Snapshot) -> None:
        """Steer the ego along the current plan (or hold it still before the first plan), then step the world."""
        cfg, world = self.cfg, self.world
        ego = snap.ego
        if not self.expert:
            if self.direct is not None:
                steer, accel = self.direct
                world.apply_ego(bicycle_step(ego, steer + world.steer_noise(snap.t), accel, cfg.step_length))
            elif self.plan is None:  # latency: the episode's first plan is not in effect yet; the ego stands still
                world.apply_ego(replace(ego, speed=0.0))
            else:
                assert self.plan_pose is not None
                waypoints = reproject_waypoints(self.plan.waypoints, self.plan_pose, ego)  # [T, 2|3] current ego frame
                steer, accel = self.controller.step(waypoints, ego, cfg.step_length)
                steer += world.steer_noise(snap.t)
                world.apply_ego(bicycle_step(ego, steer, accel, cfg.step_length))
        self.history.append(snap)
        world.step()
        self.tick += 1
        self.snap = None


def _observe(snap: Snapshot, tracker: RouteTracker, renderer: BevRenderer | None, history: Any) -> Observation:
    ego = snap.ego
    if renderer is not None:
        bev = renderer.render(snap, tracker.route_ahead_world(), list(history))
        channels = CHANNELS
    else:
        bev = np.zeros((0, 0, 0), dtype=np.uint8)
        channels = ()
    return Observation(bev=bev, channels=channels, speed=ego.speed, target_point=tracker.target_point(ego),
                       command=tracker.command(), route_ahead=tracker.route_ahead(ego), t=snap.t)
