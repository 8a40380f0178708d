"""run_episode: one route, one seed, one policy (SPEC §1)."""

from __future__ import annotations

import math
import time
from collections import deque
from dataclasses import dataclass, field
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

HISTORY_TICKS = 21  # snapshots kept for the BEV's -0.5 s / -1.0 s channels at 20 Hz
FRAME_EVERY_PLANS = 2  # video frames keep every n-th plan (10 Hz planning -> 5 fps)
TIME_LIMIT_MARGIN_S = 2.0  # [s] hard stop beyond the route timeout, should the criteria not end it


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
    controlled = not getattr(policy, "privileged", False)
    log = EpisodeLog(route=route, seed=info.seed)
    wall0 = time.perf_counter()
    history: deque[Snapshot] = deque(maxlen=HISTORY_TICKS)
    tracker = RouteTracker(route)
    controller = Controller()
    plan: Plan | None = None
    plan_pose: EgoState | None = None  # ego state the current plan was made at
    max_ticks = int(math.ceil((route.time_limit_s + TIME_LIMIT_MARGIN_S) / cfg.step_length))
    switches = None
    if cfg.handover is not None and controlled:
        switches = cfg.handover.switch_times(route.time_limit_s + TIME_LIMIT_MARGIN_S)  # [S] [s]
    expert = not controlled  # who drives now: SUMO's driver model (True) or the policy via the controller
    try:
        ego = world.insert_ego(route, controlled)
        try:
            policy.reset(info)
        except PlannerFailure as exc:  # e.g. its planner process could not be restarted
            raise PlannerSetupFailure(str(exc)) from exc
        except Exception as exc:  # noqa: BLE001 - a policy that cannot start this route fails its row
            raise PlannerSetupFailure(f"planner reset failed: {type(exc).__name__}: {exc}") from exc
        for tick in range(max_ticks):
            snap = world.snapshot()
            ego = snap.ego
            log.events.extend(criteria.update(snap))
            log.ego_track.append((snap.t, ego.x, ego.y, ego.yaw, ego.speed))
            if cfg.keep_snapshots:
                log.snapshots.append(snap)
            log.ticks = tick + 1
            if criteria.termination is not None:
                break
            tracker.update(ego)
            if switches is not None and expert_drives(switches, snap.t) != expert:
                # the new controlled flag is the old `expert`; refused off the route: try next tick
                if world.handover(expert, tracker.index):
                    expert = not expert
                    if not expert:  # the policy takes over: plan now, from a fresh controller
                        plan = None
                        controller.reset()
            log.expert_ticks.append(expert)
            if not expert:
                if plan is None or tick % cfg.plan_every == 0:
                    obs = _observe(snap, tracker, renderer, history)
                    t0 = time.perf_counter()
                    plan = _ask(policy, obs)
                    log.planner_ms.append((time.perf_counter() - t0) * 1e3)
                    log.plan_modes.append(plan.mode)
                    plan_pose = ego
                    if cfg.record_frames and len(log.planner_ms) % FRAME_EVERY_PLANS == 1:
                        log.frames.append((snap.t, np.packbits(obs.bev > 0, axis=0), plan))
                assert plan is not None and plan_pose is not None
                waypoints = reproject_waypoints(plan.waypoints, plan_pose, ego)  # [T, 2|3] current ego frame
                steer, accel = controller.step(waypoints, ego, cfg.step_length)
                steer += world.steer_noise(snap.t)
                world.apply_ego(bicycle_step(ego, steer, accel, cfg.step_length))
            history.append(snap)
            world.step()
        else:
            log.termination = criteria.termination or "route_timeout"
    except PlannerSetupFailure as exc:
        log.failure, log.reason = "agent_setup", str(exc)
    except PlannerFailure as exc:
        log.failure, log.reason = "agent_crashed", str(exc)
    except Exception as exc:  # noqa: BLE001 - a SUMO error ends the route as a failed row
        log.failure, log.reason = "simulation_crashed", f"simulation error: {type(exc).__name__}: {exc}"
    log.events.extend(criteria.finish())  # the outside-lanes event, also for failed routes
    log.termination = criteria.termination or log.termination
    log.status = route_status(DIALECT_LB10, log.termination, log.failure)
    log.route_completion = criteria.route_completion
    log.metres_completed = criteria.lane_metres_passed  # the leaderboard's IS denominator
    log.outside_m = criteria.outside_m
    log.sim_time_s = log.ego_track[-1][0] if log.ego_track else 0.0
    log.wall_time_s = time.perf_counter() - wall0
    return log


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
