"""One route run (route × seed × policy × mode) executed in the current process.

The local pool, the Ray backend and data collection all call :func:`execute_job`.
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from harness.metrics.bench2drive import efficiency, smoothness, success
from harness.metrics.criteria import Criteria, rules_for
from harness.metrics.min_speed import MIN_SPEED_SUCCESS_PCT, scenario_windows
from harness.metrics.scoring import PROFILES, RouteScore, score_route
from harness.metrics.statuses import DIALECT_LB10, route_status
from harness.records import InfractionEvent
from harness.report.rows import RouteRow, diagnostic_columns
from harness.route import Route
from harness.run.dagger import HandoverSchedule, expert_steps
from harness.run.episode import EpisodeConfig, EpisodeLog, route_info, run_episode
from harness.run.provenance import DIGEST_CHARS, Digests, file_digest, harness_commit, kwargs_text
from harness.sense.bev import BevRenderer, BevSpec
from harness.sense.static_map import StaticMap
from harness.suite import LATENCY_NONE, RouteSpec, Suite, load_suite, parse_latency, per_km_length_m
from harness.sumo.netmap import load_static_map
from harness.sumo.routing import resolve_route
from harness.sumo.scenarios import TRIGGER_LEAD_M
from harness.sumo.traffic import BG_VEHICLE_PREFIX


@dataclass(frozen=True)
class RouteJob:
    suite_path: str  # resolved suite YAML
    route_id: str
    seed: int
    policy: str  # built-in name or plug-in spec
    mode: str  # "instant" | "thinking" | "auto" (passed to policies that take it)
    scoring: str  # "longest6" | "leaderboard-1.0" | "leaderboard-2.0" | "leaderboard-2.1"
    policy_kwargs: tuple[tuple[str, Any], ...] = ()
    record_frames: bool = False
    keep_snapshots: bool = False
    collect_dir: str = ""  # when set: write the episode's snapshots (every collect_every ticks) there
    collect_every: int = 10  # [ticks] 10 = 0.5 s at 20 Hz
    planner_process: bool = False  # run the policy in its own process (harness.run.planner.remote.RemotePolicy)
    planner_timeout_s: float = 1.0  # [s] per plan() call, planner process only (SPEC §9)
    planner_stats_csv: str = ""  # when set (planner process): append this run's planner timing there
    handover: HandoverSchedule | None = None  # DAgger collection: the autopilot takes over at times
    weights_digest: str = ""  # sha256 of the policy's weights file (harness.run.provenance), "" if none
    latency: str = ""  # planner latency (harness.suite.parse_latency); "" = the suite's ``latency`` key
    stop_s: float | None = None  # [s] replay: end the episode at this sim time (None: drive the route to its end)

    @property
    def key(self) -> tuple[str, int, str, str]:
        return (self.route_id, self.seed, self.policy, self.mode)


@dataclass
class JobResult:
    row: RouteRow
    events: list[InfractionEvent]
    penalties: list[float]
    log: EpisodeLog | None = None  # only kept when asked (frames / snapshots)
    points: np.ndarray | None = field(default=None, repr=False)  # float [M, 2] route, for plots


def harness_version() -> str:
    from harness import __version__

    return __version__


def config_digests(job: RouteJob) -> Digests:
    """The digests a row records (harness.run.provenance): suite, network, weights, harness commit, kwargs."""
    suite = _suite(job.suite_path)
    network = file_digest(suite.network) + (f"+{file_digest(suite.poly)}" if suite.poly else "")
    return Digests(suite_digest=file_digest(job.suite_path), network_digest=network,
                   weights_digest=job.weights_digest, harness_commit=harness_commit(),
                   policy_kwargs=kwargs_text(job.policy_kwargs))


def job_latency(job: RouteJob) -> str:
    """The latency setting a job runs under (canonical): its own, else its suite's (``none`` by default)."""
    return parse_latency(job.latency).text if job.latency else _suite(job.suite_path).latency


def config_hash(job: RouteJob) -> str:
    """Digest of everything that decides a route run's outcome besides its seed (``--resume`` keys on it)."""
    parts = dict(config_digests(job)) | {"route_id": job.route_id, "policy": job.policy, "mode": job.mode,
                                   "scoring": job.scoring, "harness_version": harness_version()}
    latency = job_latency(job)
    if latency != LATENCY_NONE:  # synchronous runs keep the hash they always had
        parts["latency"] = latency
    return hashlib.sha256(json.dumps(parts, sort_keys=True).encode()).hexdigest()[:DIGEST_CHARS]


@functools.lru_cache(maxsize=4)
def _suite(path: str) -> Suite:
    return load_suite(path)


@functools.lru_cache(maxsize=64)
def _route(path: str, route_id: str) -> Route:
    suite = _suite(path)
    spec = next(r for r in suite.routes if r.id == route_id)
    return resolve_route(suite, spec)


@functools.lru_cache(maxsize=4)
def _map_and_renderer(net: str, poly: str | None) -> tuple[StaticMap, BevRenderer]:
    smap = load_static_map(Path(net), Path(poly) if poly else None)
    return smap, BevRenderer(smap, BevSpec())


def _policy(job: RouteJob) -> Any:
    from policies import make_policy

    kwargs = dict(job.policy_kwargs)
    if job.mode and _accepts_mode(job.policy):
        kwargs.setdefault("mode", job.mode)
    if job.planner_process:
        from harness.run.planner.remote import RemotePolicy

        return RemotePolicy(job.policy, kwargs, timeout_s=job.planner_timeout_s)
    return make_policy(job.policy, kwargs)


def _close_policy(job: RouteJob, policy: Any) -> None:
    """Close the policy (a planner process: after appending its timing to planner_stats.csv)."""
    from harness.report.planner_stats import append_planner_stats
    from harness.run.planner.remote import RemotePolicy

    try:
        if isinstance(policy, RemotePolicy) and job.planner_stats_csv:
            append_planner_stats(job.planner_stats_csv, job.route_id, job.seed, policy.stats())
    finally:
        close = getattr(policy, "close", None)
        if callable(close):
            close()


def _accepts_mode(policy: str) -> bool:
    return policy in ("futurex",)


def _is_background(vehicle_id: str) -> bool:
    """Background traffic for the minimum speed (LB-2.0: role_name 'background'; not scenario actors)."""
    return vehicle_id.startswith(BG_VEHICLE_PREFIX)


def make_criteria(job: RouteJob, spec: RouteSpec, route: Route, smap: StaticMap) -> Criteria:
    """The route's Criteria under its dialect's rules (2.x: red-light line, min speed, scenario timeouts)."""
    windows = scenario_windows([(s.type, s.at) for s in spec.scenarios], dict(TRIGGER_LEAD_M))
    return Criteria(route, smap, rules_for(job.scoring), windows, _is_background)


def execute_job(job: RouteJob, world_factory: Any = None) -> JobResult:
    """Run one route run to its row. Never raises for route-level failures."""
    from harness.sumo.world import World, WorldConfig

    suite = _suite(job.suite_path)
    spec = next(r for r in suite.routes if r.id == job.route_id)
    route = _route(job.suite_path, job.route_id)
    smap, renderer = _map_and_renderer(str(suite.network), str(suite.poly) if suite.poly else None)
    cfg = EpisodeConfig(suite.step_length, suite.plan_every, job.keep_snapshots or bool(job.collect_dir),
                        job.record_frames, job.handover, job_latency(job), stop_s=job.stop_s)
    info = route_info(route, suite.name, job.seed)
    criteria = make_criteria(job, spec, route, smap)
    sumo_version = ""
    try:
        policy = _policy(job)
    except Exception as exc:  # noqa: BLE001 - a policy that cannot be built fails its rows
        log = EpisodeLog(route=route, seed=job.seed, status=route_status(DIALECT_LB10, "", "agent_setup"),
                         failure="agent_setup", reason=f"planner could not be built: {exc}")
    else:
        factory = world_factory or World
        world = factory(WorldConfig(suite.network, suite.poly, suite.step_length, job.seed,
                                    spec.traffic.vehicles, spec.traffic.pedestrians), route=route, scenarios=spec.scenarios)
        try:
            sumo_version = world.sumo_version()
            log = run_episode(world, policy, route, criteria, renderer, cfg, info)
        finally:
            world.close()
            _close_policy(job, policy)
    profile = PROFILES[job.scoring]
    length_m = per_km_length_m(suite, spec, route.length_m)  # [m] what per-km rates and the JSON use
    score = score_route(log.events, log.route_completion, log.outside_m, log.metres_completed, length_m, profile)
    row = make_row(job, suite, route, log, score, sumo_version, criteria)
    penalties = [profile.event_penalty(e) for e in log.events]
    if job.collect_dir:
        _save_collected(job, suite, route, log, row)
    keep = job.record_frames or job.keep_snapshots
    return JobResult(row, list(log.events), penalties, log if keep else None, route.points)


def _save_collected(job: RouteJob, suite: Suite, route: Route, log: EpisodeLog, row: RouteRow) -> None:
    from harness.run.episode_io import save_episode

    meta = {"suite": suite.name, "suite_path": str(suite.path), "route_id": job.route_id, "seed": job.seed,
            "policy": job.policy, "step_length": suite.step_length, "sample_every_ticks": job.collect_every,
            "status": row.status, "reason": row.reason, "DS": row.DS, "RC": row.RC, "harness_version": harness_version()}
    path = Path(job.collect_dir) / f"{job.route_id}_seed{job.seed}.npz"
    extra = {"route_points": route.points, "route_commands": route.commands}  # [M, 2] [m], int8 [M]
    if job.handover is not None:  # which saved steps the autopilot drove: only those give labels
        meta["handover"] = asdict(job.handover) | {"mode": job.mode, "policy_kwargs": dict(job.policy_kwargs)}
        ticks = np.zeros(len(log.snapshots), dtype=bool)  # [N] the last tick (termination) drives nothing
        ticks[: len(log.expert_ticks)] = log.expert_ticks
        extra["expert_step"] = expert_steps(ticks, job.collect_every)  # bool [F], F = saved snapshots
    save_episode(path, log.snapshots[:: job.collect_every], meta, extra)
    log.snapshots.clear()


def make_row(job: RouteJob, suite: Suite, route: Route, log: EpisodeLog, score: RouteScore, sumo_version: str,
             criteria: Criteria | None = None) -> RouteRow:
    c = score.counts
    thinking = [m == "thinking" for m in log.plan_modes]
    ms = np.asarray(log.planner_ms, dtype=np.float64)
    status = route_status(job.scoring, log.termination, log.failure, sum(c.values()))
    ran = criteria is not None and log.ticks > 0
    speed_values = criteria.min_speed.values if ran and criteria is not None else []
    return RouteRow(
        suite=suite.name, route_id=route.id, seed=job.seed, policy=job.policy, mode=job.mode, scoring=job.scoring,
        status=status, termination=log.termination,
        DS=score.ds, RC=score.rc, IS=score.is_, route_length_m=score.route_length_m, km_driven=score.km_driven,
        collisions_pedestrian=c["collisions_pedestrian"], collisions_vehicle=c["collisions_vehicle"],
        collisions_layout=c["collisions_layout"], red_light=c["red_light"], stop_infraction=c["stop_infraction"],
        outside_route_lanes_m=score.outside_route_lanes_m, route_dev=c["route_dev"],
        route_timeout=c["route_timeout"], vehicle_blocked=c["vehicle_blocked"],
        think_ratio=float(np.mean(thinking)) if thinking else math.nan,
        planner_ms_mean=float(ms.mean()) if len(ms) else math.nan,
        planner_ms_p95=float(np.percentile(ms, 95)) if len(ms) else math.nan,
        ticks=log.ticks, sim_time_s=log.sim_time_s, wall_time_s=log.wall_time_s,
        realtime_factor=log.sim_time_s / log.wall_time_s if log.wall_time_s > 0 else math.nan,
        harness_version=harness_version(), sumo_version=sumo_version, config_hash=config_hash(job),
        **config_digests(job), suite_path=str(Path(job.suite_path).resolve()),
        route_index=route.index, reason=log.reason, carla_town=suite.carla_town, route_length_dense_m=route.length_m,
        min_speed=criteria.min_speed.actual_value if ran and criteria is not None else math.nan,
        min_speed_infractions=sum(v < MIN_SPEED_SUCCESS_PCT for v in speed_values),
        scenario_timeouts=c["scenario_timeouts"],
        success=float(success(status, c, score.outside_route_lanes_m)),
        efficiency=efficiency(criteria.b2d_min_speed.values) if ran and criteria is not None else math.nan,
        smoothness=smoothness(np.asarray(log.ego_track, dtype=np.float64)) if log.ego_track else math.nan,
        latency=job_latency(job), reproducible=int(parse_latency(job_latency(job)).reproducible),
        **diagnostic_columns(log.diagnostics),
    )
