"""Public Policy API: Plan validation, frozen Observation / RouteInfo (SPEC §4)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import harness
from harness.api import DEFAULT_HORIZON, Observation, Plan, PlanError, Policy, RouteInfo


def _wps(t: int = DEFAULT_HORIZON, d: int = 2) -> np.ndarray:
    w = np.zeros((t, d))  # [T, d]
    w[:, 0] = 4.0 * np.arange(1, t + 1)
    return w


@pytest.mark.parametrize("d", [2, 3])
def test_plan_accepts_t2_and_t3_and_casts_to_float32(d: int) -> None:
    w = _wps(d=d)  # float64
    plan = Plan(w)
    assert plan.waypoints.dtype == np.float32
    assert plan.waypoints.shape == (DEFAULT_HORIZON, d)
    np.testing.assert_allclose(plan.waypoints, w)
    assert plan.mode == "instant" and plan.think_score is None


def test_plan_accepts_lists_ints_and_one_waypoint() -> None:
    plan = Plan([[1, 0]], mode="thinking", think_score=0.7)  # type: ignore[arg-type]
    assert plan.waypoints.dtype == np.float32 and plan.waypoints.shape == (1, 2)
    assert plan.mode == "thinking" and plan.think_score == pytest.approx(0.7)


def test_plan_accepts_numpy_think_score() -> None:
    score: float = np.float32(0.25)  # type: ignore[assignment]
    assert Plan(_wps(), think_score=score).think_score == pytest.approx(0.25)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_waypoints_are_a_plan_error(bad: float) -> None:
    w = _wps()
    w[3, 1] = bad
    with pytest.raises(PlanError, match="NaN or inf"):
        Plan(w)


def test_waypoints_beyond_float32_range_are_a_plan_error() -> None:
    # regression: finite float64 1e39 became inf in the float32 cast after the finiteness check
    w = _wps()
    w[0, 0] = 1e39
    with pytest.raises(PlanError):
        Plan(w)


@pytest.mark.parametrize(
    "w",
    [
        np.zeros(8),  # [T]
        np.zeros((8, 4)),  # [T, 4]
        np.zeros((8, 1)),  # [T, 1]
        np.zeros((0, 2)),  # empty
        np.zeros((2, 8, 2)),  # batched
        np.zeros(()),  # scalar
        [],
    ],
    ids=["T", "T4", "T1", "empty", "batched", "scalar", "empty-list"],
)
def test_wrong_shapes_are_a_plan_error(w: np.ndarray) -> None:
    with pytest.raises(PlanError, match="shape"):
        Plan(w)


@pytest.mark.parametrize("w", [[["a", "b"]], np.full((8, 2), None), None])
def test_non_numeric_waypoints_are_a_plan_error(w: object) -> None:
    # regression: strings / objects raised a bare TypeError from np.isfinite
    with pytest.raises(PlanError):
        Plan(w)  # type: ignore[arg-type]


@pytest.mark.parametrize("mode", ["auto", "Instant", "", None])
def test_bad_mode_is_a_plan_error(mode: object) -> None:
    with pytest.raises(PlanError, match="mode"):
        Plan(_wps(), mode=mode)  # type: ignore[arg-type]


@pytest.mark.parametrize("score", [float("nan"), float("inf"), -float("inf"), "0.5", [0.5]])
def test_non_finite_or_non_numeric_think_score_is_a_plan_error(score: object) -> None:
    with pytest.raises(PlanError, match="think_score"):
        Plan(_wps(), think_score=score)  # type: ignore[arg-type]


def test_plan_diagnostics_are_optional_and_copied_as_plain_floats() -> None:
    assert Plan(_wps()).diagnostics is None
    src = {"imag_nerr_rollout_k1": np.float32(0.25), "imag_calls": 12, "missing": float("nan")}
    plan = Plan(_wps(), diagnostics=src)
    assert plan.diagnostics == {"imag_nerr_rollout_k1": 0.25, "imag_calls": 12.0, "missing": plan.diagnostics["missing"]}
    assert all(type(v) is float for v in plan.diagnostics.values()) and np.isnan(plan.diagnostics["missing"])
    src["imag_calls"] = 99
    assert plan.diagnostics["imag_calls"] == 12.0, "the plan keeps its own copy"
    assert Plan(_wps(), diagnostics={}).diagnostics == {}


@pytest.mark.parametrize("diagnostics, match", [
    ({"x": float("inf")}, "finite or NaN"),
    ({"x": -float("inf")}, "finite or NaN"),
    ({"x": "0.5"}, "must be a number"),
    ({"x": True}, "must be a number"),
    ({"x": [1.0]}, "must be a number"),
    ({"not an identifier": 1.0}, "ASCII identifier"),
    ({"n\u00e9": 1.0}, "ASCII identifier"),
    ({"": 1.0}, "ASCII identifier"),
    ({"x" * 65: 1.0}, "ASCII identifier"),
    ({3: 1.0}, "ASCII identifier"),
    ({f"d{i}": 0.0 for i in range(257)}, "at most"),
    ([("x", 1.0)], "mapping"),
])
def test_bad_plan_diagnostics_are_a_plan_error(diagnostics: object, match: str) -> None:
    with pytest.raises(PlanError, match=match):
        Plan(_wps(), diagnostics=diagnostics)  # type: ignore[arg-type]


def test_plan_error_is_a_value_error_and_public() -> None:
    assert issubclass(PlanError, ValueError)
    assert harness.PlanError is PlanError and harness.Plan is Plan


def test_plan_is_frozen() -> None:
    plan = Plan(_wps())
    with pytest.raises(dataclasses.FrozenInstanceError):
        plan.mode = "thinking"  # type: ignore[misc]


def _obs() -> Observation:
    return Observation(
        bev=np.zeros((3, 8, 8), dtype=np.uint8),  # [C, H, W]
        channels=("road", "route", "ego"),
        speed=3.0,
        target_point=np.array([20.0, 1.0], dtype=np.float32),  # [2]
        command=0,
        route_ahead=np.zeros((5, 2), dtype=np.float32),  # [M, 2]
        t=1.5,
    )


def test_observation_is_frozen() -> None:
    obs = _obs()
    for name in ("bev", "speed", "target_point", "command", "route_ahead", "t", "channels"):
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(obs, name, None)


def test_route_info_is_frozen() -> None:
    info = RouteInfo("r0", "tiny", np.zeros((3, 2), np.float32), np.zeros(3, np.int8), 2.0, seed=0)
    for name in ("route_id", "suite", "points", "commands", "length_m", "seed"):
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(info, name, None)


def test_one_method_policy_satisfies_the_protocol() -> None:
    class Still:
        def reset(self, route: RouteInfo) -> None:
            pass

        def plan(self, obs: Observation) -> Plan:
            return Plan(np.zeros((8, 2)))

    assert isinstance(Still(), Policy)
    assert not isinstance(object(), Policy)
    assert isinstance(Still().plan(_obs()), Plan)
