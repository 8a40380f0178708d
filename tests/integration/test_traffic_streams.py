"""Background traffic on the real SUMO: seeds give different worlds, one seed the same world, and an ego that
behaves differently leaves the traffic far from it untouched (common random numbers)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from harness.records import EgoState
from harness.suite import load_suite, resolve_suite_path
from harness.sumo.routing import resolve_route
from harness.sumo.world import World, WorldConfig

pytestmark = pytest.mark.integration

TICKS = 1200  # 60 s at 20 Hz
FAR_M = 50.0  # [m] actors farther than this from both egos must not notice which ego it was
# Measured on town01_like, 3 seeds, 60 s: 81 % of far actors agree within 0.1 m (one shared RNG per kind, as
# before common random numbers: 55 %). Actors that met an ego and drove on legitimately differ.
MIN_AGREEING_SHARE = 0.7


def _world(seed: int, with_route: bool = False, suite_name: str = "ci") -> tuple[World, object]:
    suite = load_suite(resolve_suite_path(suite_name))
    spec = suite.routes[0]
    route = resolve_route(suite, spec) if with_route else None
    world = World(WorldConfig(suite.network, suite.poly, suite.step_length, seed, spec.traffic.vehicles,
                              spec.traffic.pedestrians), route=route)
    return world, route


def test_different_seeds_give_different_traffic() -> None:
    positions = []
    for seed in (0, 1):
        world, _ = _world(seed)
        try:
            positions.append(world.background_positions())
        finally:
            world.close()
    a, b = positions
    shared = set(a) & set(b)
    assert shared, "both seeds spawn the same slots"
    moved = [k for k in shared if math.dist(a[k], b[k]) > 1.0]
    assert len(moved) > 0.8 * len(shared)


def test_same_seed_gives_the_same_traffic() -> None:
    positions = []
    for _ in range(2):
        world, _ = _world(3)
        try:
            world.step_n(100)
            positions.append(world.background_positions())
        finally:
            world.close()
    assert positions[0] == positions[1]


def _drive(seed: int, speed: float) -> tuple[dict[str, tuple[float, float]], tuple[float, float]]:
    """30 s with the ego moved along its route at ``speed`` [m/s] (0: it stands at the start)."""
    world, route = _world(seed, with_route=True, suite_name="town01_like")
    try:
        ego = world.insert_ego(route, controlled=True)  # type: ignore[arg-type]
        pts = route.points  # type: ignore[attr-defined]
        s = float(np.argmin(np.linalg.norm(pts - [ego.x, ego.y], axis=1)))
        for _ in range(TICKS):
            s = min(s + speed * 0.05, len(pts) - 2)
            i = int(s)
            d = pts[i + 1] - pts[i]
            world.apply_ego(EgoState(float(pts[i, 0]), float(pts[i, 1]), math.atan2(d[1], d[0]), speed))
            world.step()
        return world.background_positions(), (float(pts[int(s), 0]), float(pts[int(s), 1]))
    finally:
        world.close()


def test_far_traffic_does_not_depend_on_what_the_ego_does() -> None:
    """A standing ego and one driving 8 m/s through everything: far traffic stays the same."""
    same = far = 0
    for seed in (0, 1, 2):
        (a, ego_a), (b, ego_b) = _drive(seed, 0.0), _drive(seed, 8.0)
        keys = [k for k in set(a) & set(b)
                if min(math.dist(a[k], ego_a), math.dist(a[k], ego_b), math.dist(b[k], ego_a), math.dist(b[k], ego_b)) > FAR_M]
        far += len(keys)
        same += sum(math.dist(a[k], b[k]) <= 0.1 for k in keys)
    assert far >= 100
    assert same >= MIN_AGREEING_SHARE * far, f"{same}/{far} far actors agree"
