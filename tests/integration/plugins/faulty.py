"""Misbehaving plug-in policies for the fault tests: each drives along the route, then fails.

``RaiseAfter`` raises, ``SleepAfter`` hangs past the planner timeout, ``NaNAfter`` returns
NaN waypoints (it corrupts a validated Plan in place, so the harness's own validation of
the decoded plan must catch it), ``KillSelfAfter`` SIGKILLs its own process (the planner
process, or with an in-process planner the worker running the route).
"""

from __future__ import annotations

import os
import signal
import sys
import time
from pathlib import Path

import numpy as np

from harness import Observation, Plan, RouteInfo

_HERE = str(Path(__file__).resolve().parent)
if _HERE not in sys.path:
    sys.path.insert(0, _HERE)
from signal_ignorer import HORIZON, along_route  # noqa: E402

SPEED_MPS = 8.0  # [m/s]


class _Driver:
    """Follows the route at 8 m/s; counts plan() calls per route; fails only on ``route_id`` if given."""

    privileged = False

    def __init__(self, calls: int = 5, route_id: str = "") -> None:
        self.after_calls = int(calls)
        self.only_route = str(route_id)
        self.calls = 0
        self.route = ""

    def reset(self, route: RouteInfo) -> None:
        self.calls = 0
        self.route = route.route_id

    def _due(self) -> bool:
        self.calls += 1
        return self.calls > self.after_calls and (not self.only_route or self.route == self.only_route)

    def _drive(self, obs: Observation) -> Plan:
        return Plan(along_route(obs.route_ahead, SPEED_MPS * 0.5 * np.arange(1, HORIZON + 1)))

    def plan(self, obs: Observation) -> Plan:
        return self._drive(obs)


class RaiseAfter(_Driver):
    def plan(self, obs: Observation) -> Plan:
        if self._due():
            raise RuntimeError(f"scripted failure after {self.after_calls} calls")
        return self._drive(obs)


class SleepAfter(_Driver):
    """Hangs for ``seconds``; with ``marker`` set it first appends its process id to that file, so a test
    can tell the moment it hangs (and stand in for the timeout's clock)."""

    def __init__(self, calls: int = 5, seconds: float = 30.0, route_id: str = "", marker: str = "") -> None:
        super().__init__(calls, route_id)
        self.seconds = float(seconds)  # [s]
        self.marker = str(marker)

    def plan(self, obs: Observation) -> Plan:
        if self._due():
            if self.marker:
                with open(self.marker, "a") as f:
                    f.write(f"{os.getpid()}\n")
            time.sleep(self.seconds)
        return self._drive(obs)


class NaNAfter(_Driver):
    def __init__(self, after_s: float = 2.0, route_id: str = "") -> None:
        super().__init__(0, route_id)
        self.after_s = float(after_s)  # [s] sim time

    def plan(self, obs: Observation) -> Plan:
        plan = self._drive(obs)
        if obs.t > self.after_s and (not self.only_route or self.route == self.only_route):
            plan.waypoints[3:] = np.nan  # the validated Plan's array, corrupted afterwards
        return plan


class KillSelfAfter(_Driver):
    def plan(self, obs: Observation) -> Plan:
        if self._due():
            os.kill(os.getpid(), signal.SIGKILL)
        return self._drive(obs)
