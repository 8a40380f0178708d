"""The public Policy API (SPEC §4): Observation, Plan, Policy, RouteInfo."""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

PLAN_DT_S = 0.5  # [s] waypoint spacing in time (TransFuser)
DEFAULT_HORIZON = 8  # T waypoints
PLAN_MODES = ("instant", "thinking")
MAX_DIAGNOSTICS = 256  # Plan.diagnostics holds at most this many named scalars
MAX_DIAGNOSTIC_NAME = 64  # [characters] of one diagnostic's name (an ASCII identifier)


class PlanError(ValueError):
    """A planner returned something that is not a valid Plan."""


@dataclass(frozen=True)
class RouteInfo:
    """What a policy is told once per episode."""

    route_id: str
    suite: str
    points: np.ndarray  # float32 [M, 2] route centreline at 1 m, world frame [m]
    commands: np.ndarray  # int8 [M] command per point (0 follow, 1 left, 2 right, 3 straight)
    length_m: float  # [m]
    seed: int


@dataclass(frozen=True)
class Observation:
    """What a policy sees every planning tick (ego frame: x forward, y left, metres)."""

    bev: np.ndarray  # uint8 [C, H, W] (see harness.sense.bev.CHANNELS)
    channels: tuple[str, ...]  # [C] channel names
    speed: float  # [m/s]
    target_point: np.ndarray  # float32 [2] ego frame [m]
    command: int  # 0 lane-follow, 1 left, 2 right, 3 straight
    route_ahead: np.ndarray  # float32 [M, 2] route centreline ahead at 1 m, ego frame [m]
    t: float  # [s] since the episode started


@dataclass(frozen=True)
class Plan:
    """Future ego poses at 0.5·k s, k = 1..T, in the ego frame at planning time."""

    waypoints: np.ndarray  # float32 [T, 2] (x, y) [m] or [T, 3] (x, y, heading [rad])
    mode: str = "instant"  # "instant" | "thinking"
    think_score: float | None = None  # auto-think switch output d_t in [0, 1]
    initial_waypoints: np.ndarray | None = None  # float32 [T, 2|3] w before refinement (for videos)
    # small named scalars the harness may record (e.g. FutureX's imagination error, policies/futurex/imagination.py):
    # ASCII identifiers -> float, each finite or NaN; stored as a plain dict copy; None: the policy reports none
    diagnostics: Mapping[str, float] | None = None

    def __post_init__(self) -> None:
        try:
            w = np.asarray(self.waypoints, dtype=np.float64)
        except (TypeError, ValueError) as exc:
            raise PlanError(f"plan waypoints must be numeric: {exc}") from exc
        if w.ndim != 2 or w.shape[0] < 1 or w.shape[1] not in (2, 3):
            raise PlanError(f"plan waypoints must have shape [T, 2] or [T, 3], got {w.shape}")
        with np.errstate(over="ignore"):
            w32 = w.astype(np.float32)  # [T, 2|3]; finite float64 beyond float32 range becomes inf here
        if not np.isfinite(w32).all():
            raise PlanError("plan waypoints contain NaN or inf (or values beyond float32 range)")
        if self.mode not in PLAN_MODES:
            raise PlanError(f"plan mode must be one of {PLAN_MODES}, got {self.mode!r}")
        if self.think_score is not None:
            if not isinstance(self.think_score, numbers.Real):
                raise PlanError(f"think_score must be a number, got {self.think_score!r}")
            score = float(self.think_score)
            if not math.isfinite(score):
                raise PlanError(f"think_score must be finite, got {self.think_score!r}")
            object.__setattr__(self, "think_score", score)
        if self.diagnostics is not None:
            object.__setattr__(self, "diagnostics", check_diagnostics(self.diagnostics))
        object.__setattr__(self, "waypoints", w32)


def check_diagnostics(diagnostics: Mapping[str, float]) -> dict[str, float]:
    """A plain ``{name: float}`` copy of ``diagnostics``; PlanError for a bad name, value or size."""
    if not isinstance(diagnostics, Mapping):
        raise PlanError(f"plan diagnostics must be a mapping of names to numbers, got {type(diagnostics).__name__}")
    if len(diagnostics) > MAX_DIAGNOSTICS:
        raise PlanError(f"plan diagnostics has {len(diagnostics)} entries, at most {MAX_DIAGNOSTICS} are allowed")
    out: dict[str, float] = {}
    for name, value in diagnostics.items():
        if not (isinstance(name, str) and name.isascii() and name.isidentifier()
                and len(name) <= MAX_DIAGNOSTIC_NAME):
            raise PlanError(f"plan diagnostics name {name!r} must be an ASCII identifier of at most "
                            f"{MAX_DIAGNOSTIC_NAME} characters")
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise PlanError(f"plan diagnostics {name!r} must be a number, got {value!r}")
        v = float(value)
        if math.isinf(v):
            raise PlanError(f"plan diagnostics {name!r} must be finite or NaN, got {value!r}")
        out[name] = v
    return out


@runtime_checkable
class Policy(Protocol):
    """A driving policy: told the route once, then asked for a plan every planning tick."""

    def reset(self, route: RouteInfo) -> None: ...

    def plan(self, obs: Observation) -> Plan: ...


class PrivilegedPolicy(Protocol):
    """Marker: a policy with ``privileged = True`` lets SUMO drive the ego (the autopilot)."""

    privileged: bool
