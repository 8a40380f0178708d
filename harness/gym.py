"""A Gymnasium environment on one route of a suite: ``gymnasium.make("harness.gym:Route-v0", suite=..., route_id=...,
seed=...)`` (needs ``pip install -e '.[gym]'``; docs/gym.md).

The registration below is this module's only import-time effect, and it lives nowhere else: Gymnasium's
module-qualified id ``harness.gym:Route-v0`` imports this module, which registers ``Route-v0``.

One env step is one planning period (``plan_every`` ticks): the action answers the observation of a planning tick,
exactly as a policy's ``plan()`` would, through the same :class:`harness.run.episode.Episode` stepper that
``run_episode`` uses, the same Criteria and the same scoring. Rewards telescope to the route's DS:
``r_t = DS_t - DS_{t-1}`` with ``DS_t = RC_t x IS_t`` the running score (``= ΔRC_t·IS_t + RC_{t-1}·ΔIS_t``),
and the last step's DS is the routes.csv row's.
"""

from __future__ import annotations

import math
from dataclasses import asdict
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from harness.act.control import MAX_STEER_RAD
from harness.api import Observation, Plan, PlanError, RouteInfo
from harness.metrics.scoring import PROFILES, score_route
from harness.records import InfractionEvent
from harness.run.episode import Episode, EpisodeConfig, route_info
from harness.run.jobs import RouteJob, _map_and_renderer, _route, _suite, make_criteria, make_row
from harness.sense.bev import CHANNELS, BevSpec
from harness.suite import LATENCY_NONE, parse_latency, per_km_length_m, resolve_suite_path

ENV_ID = "Route-v0"
ACTION_WAYPOINTS = "waypoints"  # Box [T, 2]: the plan's waypoints (x, y) [m] in the ego frame at 0.5·k s
ACTION_CONTROL = "control"  # Box [2]: (steer [rad], acceleration [m/s^2]) held for the planning period
ACTIONS = (ACTION_WAYPOINTS, ACTION_CONTROL)
HORIZON = 8  # T waypoints by default (the bundled policies' horizon)
WAYPOINT_LIMIT_M = 100.0  # [m] |x|, |y| bound of a waypoint action
ACCEL_RANGE_MPS2 = (-8.0, 4.0)  # [m/s^2] bounds of a control action's acceleration
SPEED_LIMIT_MPS = 100.0  # [m/s] bound of the speed observation
TARGET_LIMIT_M = 1e4  # [m] bound of the target-point observation
COMMANDS = 4  # 0 lane-follow, 1 left, 2 right, 3 straight
GYM_POLICY = "gym"  # the row's policy name for an env episode


class RouteEnv(gymnasium.Env[dict[str, Any], np.ndarray]):
    """One route of a suite, scored as ``futurex-sumo run`` scores it. ``harness_observation`` holds the last
    planning tick's harness :class:`~harness.api.Observation` (route ahead included) and ``harness_route`` the
    :class:`~harness.api.RouteInfo`, so bundled policies can drive the env; the last step's ``info["row"]`` is
    the route's routes.csv row as a dict (``info["events"]`` its infractions)."""

    metadata: dict[str, Any] = {"render_modes": []}

    def __init__(self, suite: str = "ci", route_id: str = "", seed: int = 0, scoring: str = "longest6",
                 action: str = ACTION_WAYPOINTS, horizon: int = HORIZON, latency: str = LATENCY_NONE,
                 policy_name: str = GYM_POLICY, world_factory: Any = None) -> None:
        if action not in ACTIONS:
            raise ValueError(f"RouteEnv: action must be one of {ACTIONS}, got {action!r}")
        if scoring not in PROFILES:
            raise ValueError(f"RouteEnv: scoring must be one of {sorted(PROFILES)}, got {scoring!r}")
        if horizon < 1:
            raise ValueError(f"RouteEnv: horizon must be >= 1, got {horizon}")
        self.suite_path = str(resolve_suite_path(suite))
        known = [r.id for r in _suite(self.suite_path).routes]
        route_id = route_id or known[0]
        if route_id not in known:
            raise ValueError(f"RouteEnv: unknown route id {route_id!r}; the suite has {known}")
        self.route_id, self.route_seed, self.scoring, self.action_kind = route_id, int(seed), scoring, action
        self.latency = parse_latency(latency).text
        self.policy_name = policy_name
        self.world_factory = world_factory
        spec = BevSpec()
        self.observation_space = spaces.Dict({
            "bev": spaces.Box(0, 255, (len(CHANNELS), spec.size_px, spec.size_px), np.uint8),  # uint8 [C, H, W]
            "speed": spaces.Box(-SPEED_LIMIT_MPS, SPEED_LIMIT_MPS, (1,), np.float32),  # [m/s]
            "target_point": spaces.Box(-TARGET_LIMIT_M, TARGET_LIMIT_M, (2,), np.float32),  # [m] ego frame
            "command": spaces.Discrete(COMMANDS),
        })
        if action == ACTION_WAYPOINTS:
            self.action_space: spaces.Box = spaces.Box(-WAYPOINT_LIMIT_M, WAYPOINT_LIMIT_M, (horizon, 2), np.float32)
        else:
            lo, hi = ACCEL_RANGE_MPS2
            self.action_space = spaces.Box(np.array([-MAX_STEER_RAD, lo], np.float32),
                                           np.array([MAX_STEER_RAD, hi], np.float32), dtype=np.float32)
        self._world: Any = None
        self._episode: Episode | None = None
        self._last_obs: dict[str, Any] | None = None
        self._prev_ds = 0.0
        self._sumo_version = ""
        self.harness_observation: Observation | None = None  # the last planning tick's Observation (route ahead...)
        self.harness_route: RouteInfo | None = None  # RouteInfo of the route (what Policy.reset takes), set by reset()

    # ------------------------------------------------------------ gymnasium API

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[dict[str, Any],
                                                                                                  dict[str, Any]]:
        """Start the route; ``seed`` (when given) is the route run's seed: traffic, scenarios, noise."""
        super().reset(seed=seed)
        if seed is not None:
            self.route_seed = int(seed)
        self._close_world()
        from harness.sumo.world import World, WorldConfig

        job = self.job()
        suite = _suite(self.suite_path)
        spec = next(r for r in suite.routes if r.id == self.route_id)
        route = _route(self.suite_path, self.route_id)
        smap, renderer = _map_and_renderer(str(suite.network), str(suite.poly) if suite.poly else None)
        cfg = EpisodeConfig(suite.step_length, suite.plan_every, latency=self.latency)
        factory = self.world_factory or World
        self._world = factory(WorldConfig(suite.network, suite.poly, suite.step_length, self.route_seed,
                                          spec.traffic.vehicles, spec.traffic.pedestrians), route=route,
                              scenarios=spec.scenarios)
        self._sumo_version = self._world.sumo_version()
        self._criteria = make_criteria(job, spec, route, smap)
        self._length_m = per_km_length_m(suite, spec, route.length_m)
        self._episode = Episode(self._world, route, self._criteria, renderer, cfg, self.route_seed)
        self.harness_route = route_info(route, suite.name, self.route_seed)
        self._prev_ds = 0.0
        self._episode.begin()
        obs = self._episode.advance()
        if obs is None:
            raise RuntimeError(f"RouteEnv: route {self.route_id!r} ended before its first planning tick")
        self._last_obs = self._space_obs(obs)
        self.harness_observation = obs
        return self._last_obs, {"t": obs.t}

    def step(self, action: np.ndarray) -> tuple[dict[str, Any], float, bool, bool, dict[str, Any]]:
        ep = self._episode
        if ep is None or ep.done:
            raise RuntimeError("RouteEnv.step() after the episode ended: call reset()")
        obs: Observation | None = None
        try:
            a = np.asarray(action, dtype=np.float32)
            if self.action_kind == ACTION_WAYPOINTS:
                obs = ep.step(Plan(a, mode="instant"), 0.0)
            else:
                obs = ep.step_control(float(a[0]), float(a[1]))
        except PlanError as exc:
            ep.fail("agent_crashed", f"planner invalid plan: {exc}")
        except Exception as exc:  # noqa: BLE001 - a SUMO error ends the route as a failed row, as in run_episode
            ep.fail("simulation_crashed", f"simulation error: {type(exc).__name__}: {exc}")
        info: dict[str, Any] = {}
        if obs is not None:
            ds = self._running_ds(ep.log.events)
            self._last_obs = self._space_obs(obs)
            self.harness_observation = obs
            info["t"] = obs.t
            terminated = truncated = False
        else:
            log = ep.finish()
            row = self._row(log)
            ds = row.DS
            info["row"] = asdict(row)
            info["events"] = list(log.events)
            truncated = log.termination == "route_timeout"  # the route's time limit
            terminated = not truncated  # completed, deviation, blocked, a failure
            self._close_world()
        reward = ds - self._prev_ds
        self._prev_ds = ds
        assert self._last_obs is not None
        return self._last_obs, float(reward), terminated, truncated, info

    def close(self) -> None:
        self._close_world()
        super().close()

    # ------------------------------------------------------------ parts

    def job(self) -> RouteJob:
        """The RouteJob this env's episode is scored as (its row, its config_hash)."""
        return RouteJob(self.suite_path, self.route_id, self.route_seed, self.policy_name, "instant", self.scoring,
                        latency=self.latency)

    def _running_ds(self, events: list[InfractionEvent]) -> float:
        c = self._criteria
        return score_route(events, c.route_completion, c.outside_m, c.lane_metres_passed, self._length_m,
                           PROFILES[self.scoring]).ds

    def _row(self, log: Any) -> Any:
        score = score_route(log.events, log.route_completion, log.outside_m, log.metres_completed, self._length_m,
                            PROFILES[self.scoring])
        suite = _suite(self.suite_path)
        return make_row(self.job(), suite, _route(self.suite_path, self.route_id), log, score, self._sumo_version,
                        self._criteria)

    def _space_obs(self, obs: Observation) -> dict[str, Any]:
        tp = np.clip(np.asarray(obs.target_point, dtype=np.float32).reshape(2), -TARGET_LIMIT_M, TARGET_LIMIT_M)
        speed = float(np.clip(obs.speed, -SPEED_LIMIT_MPS, SPEED_LIMIT_MPS)) if math.isfinite(obs.speed) else 0.0
        return {"bev": np.ascontiguousarray(obs.bev, dtype=np.uint8),  # uint8 [C, H, W]
                "speed": np.array([speed], dtype=np.float32),  # [1] [m/s]
                "target_point": tp,  # float32 [2] [m]
                "command": int(obs.command)}

    def _close_world(self) -> None:
        if self._world is not None:
            world, self._world = self._world, None
            world.close()


gymnasium.register(id=ENV_ID, entry_point="harness.gym:RouteEnv", disable_env_checker=True)
