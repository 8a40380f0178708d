"""Scripted misbehaving / rule-following policies for the closed-loop integration tests."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from harness import Observation, Plan, RouteInfo

_HERE = str(Path(__file__).resolve().parent)
if _HERE not in sys.path:
    sys.path.insert(0, _HERE)
from signal_ignorer import HORIZON, along_route  # noqa: E402

EGO_HALF_LENGTH_M = 2.45  # [m] centre -> front bumper (4.9 m ego box)
EGO_START_M = 3.0  # [m] the ego's centre starts this far along the route (World.insert_ego)


class NeverMoving:
    """Every waypoint at the ego's centre: the controller brakes and the ego never moves."""

    privileged = False

    def reset(self, route: RouteInfo) -> None:
        pass

    def plan(self, obs: Observation) -> Plan:
        return Plan(np.zeros((HORIZON, 2), dtype=np.float32))


class StraightAhead:
    """Plans straight along its current heading at a constant speed, whatever the route does."""

    privileged = False

    def __init__(self, speed: float = 8.0) -> None:
        self.speed = float(speed)  # [m/s]

    def reset(self, route: RouteInfo) -> None:
        pass

    def plan(self, obs: Observation) -> Plan:
        x = self.speed * 0.5 * np.arange(1, HORIZON + 1)  # [T] [m]
        return Plan(np.stack([x, np.zeros_like(x)], axis=1).astype(np.float32))


class StopThenGo:
    """Follows the route; halts with its front bumper ``gap_m`` before a stop line, waits, goes on.

    ``stop_at_m``: the stop line's arc distance along the route [m] (given by the test). The
    ego's own route progress is dead-reckoned from the observed speed (trapezoidal rule).
    """

    privileged = False

    def __init__(self, stop_at_m: float, gap_m: float = 1.5, wait_s: float = 1.0, speed: float = 8.0,
                 decel: float = 2.0) -> None:
        self.stop_at_m, self.gap_m, self.wait_s = float(stop_at_m), float(gap_m), float(wait_s)
        self.speed, self.decel = float(speed), float(decel)  # [m/s], [m/s^2]
        self.reset(None)

    def reset(self, route: RouteInfo | None) -> None:
        self.s = EGO_START_M  # [m] dead-reckoned centre progress along the route
        self._last: tuple[float, float] | None = None  # (t, speed) of the previous call
        self._halted_at: float | None = None  # [s]
        self.done = False  # halted long enough: drive on

    def plan(self, obs: Observation) -> Plan:
        if self._last is not None:
            t0, v0 = self._last
            self.s += 0.5 * (v0 + obs.speed) * (obs.t - t0)
        self._last = (obs.t, obs.speed)
        to_go = self.stop_at_m - self.gap_m - EGO_HALF_LENGTH_M - self.s  # [m] centre to the halt point
        if not self.done:
            if obs.speed < 0.05 and to_go < 1.0:
                self._halted_at = obs.t if self._halted_at is None else self._halted_at
                self.done = obs.t - self._halted_at >= self.wait_s
        if not self.done:
            if to_go < 0.5 or self._halted_at is not None:
                return Plan(np.zeros((HORIZON, 2), dtype=np.float32))  # stop request: full brake
            v = max(min(self.speed, math.sqrt(2.0 * self.decel * to_go)), 0.5)  # [m/s] braking profile
        else:
            v = self.speed
        # the controller's target speed is |w1 - w0| / 0.5 s = v
        return Plan(along_route(obs.route_ahead, v * 0.5 * np.arange(1, HORIZON + 1)))


def forbid_pickle() -> None:
    """From now on, in this process, anything that pickles or unpickles raises (the wire must not need it)."""
    import pickle
    from multiprocessing.connection import Connection
    from multiprocessing.reduction import ForkingPickler

    def refuse(*args: object, **kwargs: object) -> None:
        raise AssertionError("pickle used in the planner process")

    for name in ("dumps", "loads", "dump", "load", "Pickler", "Unpickler"):
        setattr(pickle, name, refuse)
    ForkingPickler.dumps = refuse  # type: ignore[method-assign, assignment]
    ForkingPickler.loads = refuse  # type: ignore[method-assign, assignment]
    Connection.send = refuse  # type: ignore[method-assign, assignment]  # send/recv pickle; send_bytes does not
    Connection.recv = refuse  # type: ignore[method-assign, assignment]


class PickleFree(StraightAhead):
    """StraightAhead, built in a process where pickle then raises (see ``forbid_pickle``)."""

    def __init__(self, speed: float = 8.0) -> None:
        super().__init__(speed)
        forbid_pickle()


class WorkerRecorder:
    """Follows the route at ``speed``; each reset appends "route_id seed pid" to ``log`` (with an in-process
    planner, the pid of the worker process that runs the route)."""

    privileged = False

    def __init__(self, log: str, speed: float = 8.0) -> None:
        self.log = str(log)
        self.speed = float(speed)  # [m/s]

    def reset(self, route: RouteInfo) -> None:
        import os

        with open(self.log, "a") as f:
            f.write(f"{route.route_id} {route.seed} {os.getpid()}\n")

    def plan(self, obs: Observation) -> Plan:
        return Plan(along_route(obs.route_ahead, self.speed * 0.5 * np.arange(1, HORIZON + 1)))
