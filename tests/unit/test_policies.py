"""Policy loading (built-ins, plug-ins, clear errors) and the constant-velocity baseline (SPEC §2, §4)."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from harness import Observation, Plan, Policy
from policies import BUILTINS, PolicyLoadError, make_policy
from policies.autopilot import AutopilotPolicy
from policies.constant_velocity import HORIZON, SPEED_MPS, ConstantVelocityPolicy, waypoints_along

PLUGIN = """\
import numpy as np
from harness import Plan


class Creep:
    def __init__(self, speed: float = 1.0, label: str = "creep") -> None:
        self.speed = float(speed)
        self.label = label

    def reset(self, route) -> None:
        pass

    def plan(self, obs) -> Plan:
        return Plan(np.zeros((8, 2)))


class NoPlan:
    def reset(self, route) -> None:
        pass


NOT_A_CLASS = 3
"""


@pytest.fixture
def plugin_file(tmp_path: Path) -> Path:
    path = tmp_path / "my_plugin.py"
    path.write_text(PLUGIN)
    return path


# --- loading -------------------------------------------------------------------------------------


def test_builtins_by_name() -> None:
    assert isinstance(make_policy("constant-velocity"), ConstantVelocityPolicy)
    auto = make_policy("autopilot")
    assert isinstance(auto, AutopilotPolicy) and auto.privileged is True
    cv = make_policy("constant-velocity")
    assert isinstance(cv, ConstantVelocityPolicy) and cv.privileged is False
    for name in BUILTINS:
        assert isinstance(make_policy(name), Policy)


def test_package_module_class_spec() -> None:
    policy = make_policy("policies.constant_velocity:ConstantVelocityPolicy")
    assert isinstance(policy, ConstantVelocityPolicy)


def test_file_path_class_spec(plugin_file: Path) -> None:
    policy = make_policy(f"{plugin_file}:Creep")
    assert type(policy).__name__ == "Creep" and policy.speed == 1.0  # type: ignore[attr-defined]
    assert isinstance(policy.plan(None), Plan)  # type: ignore[arg-type]


def test_relative_file_path_class_spec(plugin_file: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(plugin_file.parent)
    assert type(make_policy("my_plugin.py:Creep")).__name__ == "Creep"


def test_policy_args_are_keyword_arguments(plugin_file: Path) -> None:
    policy = make_policy(f"{plugin_file}:Creep", {"speed": "2.5", "label": "slow"})
    assert policy.speed == 2.5 and policy.label == "slow"  # type: ignore[attr-defined]


def test_missing_file_is_a_policy_load_error(tmp_path: Path) -> None:
    with pytest.raises(PolicyLoadError, match="file not found") as info:
        make_policy(f"{tmp_path / 'absent.py'}:Creep")
    assert "absent.py" in str(info.value)


def test_missing_class_is_a_policy_load_error(plugin_file: Path) -> None:
    with pytest.raises(PolicyLoadError, match="'Missing'"):
        make_policy(f"{plugin_file}:Missing")
    with pytest.raises(PolicyLoadError, match="'Missing'"):
        make_policy("policies.constant_velocity:Missing")


def test_missing_module_is_a_policy_load_error() -> None:
    with pytest.raises(PolicyLoadError, match="cannot import module 'no_such_pkg.mod'"):
        make_policy("no_such_pkg.mod:Policy")


@pytest.mark.parametrize("spec", ["no-such-builtin", "policies.constant_velocity", "policies.constant_velocity:",
                                  ":ConstantVelocityPolicy", ""])
def test_bad_spec_is_a_policy_load_error_listing_the_forms(spec: str) -> None:
    with pytest.raises(PolicyLoadError) as info:
        make_policy(spec)
    msg = str(info.value)
    assert repr(spec) in msg
    assert "constant-velocity" in msg and "package.module:Class" in msg and "file.py:Class" in msg


def test_constructor_type_error_with_policy_args_is_a_policy_load_error(plugin_file: Path) -> None:
    with pytest.raises(PolicyLoadError, match="cannot construct") as info:
        make_policy("constant-velocity", {"speed": "3"})  # takes no arguments
    assert "speed" in str(info.value)
    with pytest.raises(PolicyLoadError, match="cannot construct"):
        make_policy(f"{plugin_file}:Creep", {"sped": "3"})  # misspelt keyword


def test_object_without_reset_and_plan_is_a_policy_load_error(plugin_file: Path) -> None:
    with pytest.raises(PolicyLoadError, match="reset"):
        make_policy(f"{plugin_file}:NoPlan")
    with pytest.raises(PolicyLoadError):
        make_policy(f"{plugin_file}:NOT_A_CLASS")  # not callable


def test_plugin_file_that_fails_to_import_is_a_policy_load_error(tmp_path: Path) -> None:
    path = tmp_path / "broken.py"
    path.write_text("raise RuntimeError('boom')\n")
    before = set(sys.modules)
    with pytest.raises(PolicyLoadError, match="RuntimeError: boom"):
        make_policy(f"{path}:Anything")
    assert set(sys.modules) == before  # no half-imported module left behind


def test_plugin_module_that_raises_on_import_is_a_policy_load_error(tmp_path: Path,
                                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    # regression: only ImportError was wrapped; a module raising anything else escaped as itself
    (tmp_path / "raising_plugin_mod.py").write_text("raise ValueError('bad config')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.raises(PolicyLoadError, match="ValueError: bad config"):
        make_policy("raising_plugin_mod:Anything")


# --- constant velocity -----------------------------------------------------------------------------


def _obs(route_ahead: np.ndarray) -> Observation:
    return Observation(
        bev=np.zeros((1, 4, 4), dtype=np.uint8),
        channels=("road",),
        speed=0.0,
        target_point=np.zeros(2, dtype=np.float32),
        command=0,
        route_ahead=route_ahead.astype(np.float32),
        t=0.0,
    )


def test_constant_velocity_waypoints_are_4_m_apart_on_a_straight() -> None:
    ahead = np.stack([0.3 + np.arange(64.0), np.full(64, 0.2)], axis=1)  # [64, 2] 1 m points ahead
    plan = ConstantVelocityPolicy().plan(_obs(ahead))
    assert isinstance(plan, Plan) and plan.mode == "instant"
    w = plan.waypoints
    assert w.shape == (HORIZON, 2) and w.dtype == np.float32
    step = SPEED_MPS * 0.5  # 4 m per 0.5 s
    np.testing.assert_allclose(w[:, 0], 0.3 + step * np.arange(1, HORIZON + 1), atol=1e-4)
    np.testing.assert_allclose(w[:, 1], 0.2, atol=1e-6)
    np.testing.assert_allclose(np.linalg.norm(np.diff(w, axis=0), axis=1), 4.0, atol=1e-4)


def test_constant_velocity_waypoints_follow_a_curve() -> None:
    r = 20.0  # [m] left curve around (0, 20), starting at the ego heading +x
    theta = np.arange(64.0) / r  # 1 m of arc per point
    ahead = np.stack([r * np.sin(theta), r - r * np.cos(theta)], axis=1)  # [64, 2]
    w = waypoints_along(ahead, SPEED_MPS).astype(np.float64)  # [8, 2]
    radius = np.linalg.norm(w - np.array([0.0, r]), axis=1)
    np.testing.assert_allclose(radius, r, atol=0.02)  # on the curve (chord error of 1 m points)
    arc = r * np.arctan2(w[:, 0], r - w[:, 1])  # arc length of each waypoint
    np.testing.assert_allclose(arc, 4.0 * np.arange(1, HORIZON + 1), atol=0.02)
    assert (np.diff(w[:, 1]) > 0).all()  # curving left


def test_constant_velocity_starts_from_the_route_point_nearest_the_ego() -> None:
    ahead = np.stack([np.arange(-3.0, 61.0), np.zeros(64)], axis=1)  # route ahead begins 3 m behind
    w = waypoints_along(ahead, SPEED_MPS)
    np.testing.assert_allclose(w[:, 0], 4.0 * np.arange(1, HORIZON + 1), atol=1e-4)


def test_constant_velocity_drives_straight_on_past_the_end_of_a_short_route() -> None:
    # the policy ignores everything, the route's end included: it keeps 8 m/s straight on,
    # so it can reach the completion point instead of stopping short of it
    ahead = np.stack([np.arange(10.0), np.zeros(10)], axis=1)  # 9 m left
    w = waypoints_along(ahead, SPEED_MPS)
    np.testing.assert_allclose(w[:, 0], [4.0, 8.0, 12.0, 16.0, 20.0, 24.0, 28.0, 32.0], atol=1e-4)
    np.testing.assert_allclose(w[:, 1], 0.0, atol=1e-6)


@pytest.mark.parametrize("n", [0, 1])
def test_constant_velocity_without_a_route_ahead_stands_still(n: int) -> None:
    plan = ConstantVelocityPolicy().plan(_obs(np.zeros((n, 2))))
    np.testing.assert_array_equal(plan.waypoints, np.zeros((HORIZON, 2), dtype=np.float32))
