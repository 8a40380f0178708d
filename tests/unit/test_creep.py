"""The stuck detector creeps only after standing long enough with a free corridor."""

from __future__ import annotations

import numpy as np

from harness import Observation
from harness.sense.bev import CHANNELS
from policies.futurex.creep import CREEP_FOR_S, STUCK_AFTER_S, StuckDetector, creep_waypoints

ROUTE = np.stack([np.arange(64.0), np.zeros(64)], axis=1).astype(np.float32)  # straight ahead, ego frame


def obs(t: float, speed: float = 0.0, blocked_by: str = "") -> Observation:
    bev = np.zeros((len(CHANNELS), 128, 128), np.uint8)
    if blocked_by:
        bev[CHANNELS.index(blocked_by), 80:84, 62:66] = 255  # 6–8 m ahead of the ego (row 96), centred
    return Observation(bev, CHANNELS, speed, np.array([20.0, 0.0], np.float32), 0, ROUTE, t)


def test_no_creep_before_the_stuck_time() -> None:
    d = StuckDetector()
    assert not any(d.creep(obs(t)) for t in np.arange(0.0, STUCK_AFTER_S - 0.1, 0.1))


def test_creeps_after_standing_with_a_free_corridor_then_stops_creeping() -> None:
    d = StuckDetector()
    for t in np.arange(0.0, STUCK_AFTER_S, 0.1):
        d.creep(obs(t))
    assert d.creep(obs(STUCK_AFTER_S + 0.05))
    assert d.creep(obs(STUCK_AFTER_S + CREEP_FOR_S - 0.1, speed=1.0))  # keeps creeping for CREEP_FOR_S
    assert not d.creep(obs(STUCK_AFTER_S + CREEP_FOR_S + 0.1, speed=1.0))


def test_never_creeps_into_a_vehicle_or_a_red_light() -> None:
    for channel in ("vehicles", "pedestrians", "tl_red"):
        d = StuckDetector()
        assert not any(d.creep(obs(t, blocked_by=channel)) for t in np.arange(0.0, 2 * STUCK_AFTER_S, 0.1))


def test_moving_resets_the_standing_clock() -> None:
    d = StuckDetector()
    for t in np.arange(0.0, STUCK_AFTER_S - 1.0, 0.1):
        d.creep(obs(t))
    d.creep(obs(STUCK_AFTER_S - 0.9, speed=3.0))
    assert not d.creep(obs(STUCK_AFTER_S + 0.5))


def test_creep_plan_is_slow_along_the_route() -> None:
    w = creep_waypoints(ROUTE, 8)
    assert w.shape == (8, 3)
    np.testing.assert_allclose(w[:, 0], 1.0 * np.arange(1, 9), atol=1e-5)  # 2 m/s · 0.5 s steps
    np.testing.assert_allclose(w[:, 1:], 0.0, atol=1e-6)
