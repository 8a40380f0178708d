"""benchmarks/gate_regressions.py's latency-jitter plug-in, with a recording stand-in for FutureX."""

from __future__ import annotations

import functools
import importlib.util
import sys
from pathlib import Path

import numpy as np

from harness import Plan, RouteInfo

PATH = Path(__file__).resolve().parents[2] / "benchmarks" / "gate_regressions.py"


@functools.cache
def _module():
    spec = importlib.util.spec_from_file_location("gate_regressions_under_test", PATH)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod


class _Recorder:
    """Plans from whatever observation it is given and remembers which (observations are ints here)."""

    def __init__(self) -> None:
        self.seen: list[int] = []

    def reset(self, route: RouteInfo) -> None:
        self.seen.clear()

    def plan(self, obs: int) -> Plan:
        self.seen.append(obs)
        return Plan(waypoints=np.zeros((8, 2), dtype=np.float32))


def _policy(share: float, monkeypatch, seed: int = 0):
    mod = _module()
    monkeypatch.setattr(mod, "FutureXPolicy", lambda **_kw: _Recorder())  # the wrapper is under test, not FutureX
    return mod.StaleSometimes(share=share, lag=2, seed=seed)


def _route(seed: int, route_id: str = "ci_00") -> RouteInfo:
    return RouteInfo(route_id=route_id, suite="ci", points=np.zeros((2, 2), dtype=np.float32),
                     commands=np.zeros(2, dtype=np.int8), length_m=1.0, seed=seed)


def _drive(p, route: RouteInfo, calls: int = 200) -> list[int]:
    p.reset(route)
    for t in range(calls):
        p.plan(t)
    return list(p.inner.seen)


def test_share_zero_plans_from_the_current_observation_and_share_one_from_two_calls_ago(monkeypatch):
    assert _drive(_policy(0.0, monkeypatch=monkeypatch), _route(0)) == list(range(200))
    assert _drive(_policy(1.0, monkeypatch=monkeypatch), _route(0)) == [0, 0, 0] + list(range(1, 198))


def test_stale_calls_are_the_drawn_share_and_repeat_for_the_same_route_run(monkeypatch):
    p = _policy(0.3, monkeypatch=monkeypatch)
    a = _drive(p, _route(5))
    stale = sum(seen != t for t, seen in enumerate(a) if t >= 2)
    assert 0.2 < stale / 198 < 0.4
    assert _drive(p, _route(5)) == a, "reset re-seeds: the same route run draws the same calls"
    assert _drive(p, _route(6)) != a, "another seed draws other calls"
    assert _drive(p, _route(5, "ci_01")) != a, "another route draws other calls"
