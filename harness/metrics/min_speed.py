"""Minimum speed (leaderboard-2.0 ``MinimumSpeedRouteTest``) and scenario timeouts (``ScenarioTimeoutTest``), pure.

MinimumSpeed (SR leaderboard-2.0 ``srunner/scenariomanager/scenarioatomics/atomic_criteria.py``,
``MinimumSpeedRouteTest``): the dense route is cut into ``checkpoints`` stretches of equal length
(``_checkpoint_dist = accum_dist[-1] / checkpoints``). Every tick, first the route index advances (the
same window-2 dot-product rule as route completion, so the caller passes RouteCompletion's index); a
checkpoint closes when the route metres since the last one exceed ``_checkpoint_dist``; then, if any
reference vehicle exists this tick, the ego's speed and the mean speed of the reference vehicles are
added. A closed checkpoint's value is p = round(ego mean / (RATIO · traffic mean) · 100, 2), or 100 with
no data (or a traffic mean of 0). At the end (``terminate``) one more checkpoint closes when the index is
past 95 % of the route. LB-2.0 reports a ``MIN_SPEED_INFRACTION`` for each checkpoint with p < 100
(``checkpoints=4``, leaderboard ``route_scenario.py``); Bench2Drive reports every checkpoint
(``checkpoints=20``, no ``p >= 100`` branch) and averages them into its driving efficiency.

The reference vehicles are CARLA's ``role_name == 'background'`` vehicles, which Background Activity keeps
within ~30-45 m (+1.7 s × speed) of the ego; ours are the background vehicles of the snapshot, i.e. those
within the sensing radius (60 m) of the ego (the caller says which ids are background). Scenario actors
are not background upstream either.

ScenarioTimeouts (SR leaderboard-2.0 ``atomic_behaviors.py`` ``ScenarioTimeout``, ``atomic_criteria.py``
``ScenarioTimeoutTest``): a scenario that blocks the route runs a ``ScenarioTimeout(240 s)`` in parallel with
its end condition; while it runs the blocked test is off (``AC_SwitchActorBlockedTest``) and switching it
on again restarts the blocked clock; if 240 s pass first, one ``SCENARIO_TIMEOUT`` event is counted and the
scenario ends. Our counterpart is ``parked_obstacle`` (upstream ``ParkedObstacle``): the window opens where
our director arms it and closes once the ego is ``SCENARIO_END_DISTANCE_M`` past the obstacle.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from harness.records import InfractionEvent, Snapshot

MIN_SPEED_CHECKPOINTS_LB20 = 4  # (LB-2.0) leaderboard/scenarios/route_scenario.py MinimumSpeedRouteTest(checkpoints=4)
MIN_SPEED_CHECKPOINTS_B2D = 20  # (B2D) leaderboard/scenarios/route_scenario.py MinimumSpeedRouteTest(checkpoints=20)
MIN_SPEED_RATIO = 1.0  # (LB-2.0) atomic_criteria.py MinimumSpeedRouteTest.RATIO
MIN_SPEED_SUCCESS_PCT = 100.0  # [%] (LB-2.0) atomic_criteria.py MinimumSpeedRouteTest success_value
MIN_SPEED_FINAL_FRACTION = 0.95  # (LB-2.0) atomic_criteria.py MinimumSpeedRouteTest.terminate: last checkpoint
MIN_SPEED_ROUND = 2  # (LB-2.0) atomic_criteria.py MinimumSpeedRouteTest._set_traffic_event round(..., 2)

SCENARIO_TIMEOUT_S = 240.0  # [s] (SR-2.0) srunner/scenarios/route_obstacles.py ParkedObstacle._scenario_timeout
SCENARIO_END_DISTANCE_M = 50.0  # [m] (SR-2.0) srunner/scenarios/route_obstacles.py ParkedObstacle._end_distance

#: scenario types of ours with a leaderboard-2.0 ScenarioTimeout counterpart
SCENARIO_TIMEOUT_TYPES: tuple[str, ...] = ("parked_obstacle",)


class MinimumSpeed:
    """MinimumSpeedRouteTest over the route's cumulative metres ``accum`` [M] and a per-tick route index."""

    def __init__(self, accum: np.ndarray, checkpoints: int, is_reference: Callable[[str], bool] | None = None) -> None:
        if checkpoints < 1:
            raise ValueError(f"checkpoints must be >= 1, got {checkpoints}")
        self._accum = np.asarray(accum, dtype=np.float64)  # [M] [m]
        self._length = float(self._accum[-1]) if len(self._accum) else 0.0  # [m]
        self._checkpoint_m = self._length / checkpoints  # [m]
        self._is_reference = is_reference or (lambda _id: True)
        self._index = 0
        self._current_m = 0.0  # [m] route metres at the last checkpoint
        self._ego_sum = 0.0  # [m/s] summed over frames with traffic
        self._traffic_sum = 0.0  # [m/s]
        self._frames = 0
        self._finished = False
        self.values: list[float] = []  # [%] every closed checkpoint
        self.closed_at: list[tuple[float, float, float]] = []  # (t [s], x [m], y [m]) of each closure

    @property
    def actual_value(self) -> float:
        """[%] the criterion's ``actual_value``: mean of the checkpoint values rounded to 2, 100 with none."""
        return round(sum(self.values) / len(self.values), MIN_SPEED_ROUND) if self.values else MIN_SPEED_SUCCESS_PCT

    def traffic_mean(self, snap: Snapshot) -> float | None:
        """[m/s] this tick's mean |speed| of the reference vehicles, None without any."""
        v = snap.vehicles
        ref = [k for k, vid in enumerate(v.ids) if self._is_reference(vid)]
        return float(np.abs(v.speed[ref]).mean()) if ref else None

    def update(self, snap: Snapshot, index: int) -> list[float]:
        """One tick; ``index`` = the route-completion index after this tick. Returns the values closed now."""
        return self.step(snap, index, self.traffic_mean(snap))

    def step(self, snap: Snapshot, index: int, traffic_mean: float | None) -> list[float]:
        """``update`` with this tick's reference speed [m/s] already known (None: no reference vehicle)."""
        self._index = max(self._index, int(index))
        closed: list[float] = []
        if float(self._accum[self._index]) - self._current_m > self._checkpoint_m:
            closed.append(self._close(snap))
            self._current_m = float(self._accum[self._index])
        if traffic_mean is not None:
            self._traffic_sum += traffic_mean
            self._ego_sum += abs(snap.ego.speed)
            self._frames += 1
        return closed

    def finish(self, snap: Snapshot | None) -> list[float]:
        """``terminate``: the last checkpoint when past 95 % of the route (once)."""
        if self._finished:
            return []
        self._finished = True
        if self._length > 0 and float(self._accum[self._index]) / self._length > MIN_SPEED_FINAL_FRACTION:
            return [self._close(snap)]
        return []

    def _close(self, snap: Snapshot | None) -> float:
        if self._frames > 0 and self._traffic_sum:
            ego_mean = self._ego_sum / self._frames
            traffic_mean = self._traffic_sum / self._frames
            value = round(ego_mean / (MIN_SPEED_RATIO * traffic_mean) * 100.0, MIN_SPEED_ROUND)
        else:
            value = MIN_SPEED_SUCCESS_PCT
        self.values.append(value)
        where = (snap.t, snap.ego.x, snap.ego.y) if snap is not None else (0.0, 0.0, 0.0)
        self.closed_at.append(where)
        self._ego_sum = self._traffic_sum = 0.0
        self._frames = 0
        return value


def min_speed_event(value: float, t: float, x: float, y: float) -> InfractionEvent:
    """One LB-2.0 MIN_SPEED_INFRACTION (value = the checkpoint's percentage)."""
    return InfractionEvent("min_speed_infractions", t, x, y, "", "route", value)


@dataclass(frozen=True)
class ScenarioWindow:
    """Where a route-blocking scenario runs, in route metres: from its trigger to its end condition."""

    name: str  # e.g. "parked_obstacle@250"
    start_m: float  # [m] route progress that starts the scenario (and its ScenarioTimeout)
    end_m: float  # [m] route progress that ends it (WaitUntilInFrontPosition of its end waypoint)
    timeout_s: float = SCENARIO_TIMEOUT_S  # [s]


class ScenarioTimeouts:
    """ScenarioTimeout + ScenarioTimeoutTest per window; ``blocked_paused`` mirrors AC_SwitchActorBlockedTest."""

    def __init__(self, windows: Sequence[ScenarioWindow]) -> None:
        self._pending = sorted(windows, key=lambda w: w.start_m)
        self._active: list[tuple[ScenarioWindow, float]] = []  # (window, start time [s])
        self.switched = False  # the blocked test was switched on or off at the last update

    @property
    def blocked_paused(self) -> bool:
        return bool(self._active)

    def update(self, snap: Snapshot, progress_m: float) -> list[InfractionEvent]:
        """One tick at route progress ``progress_m`` [m]; returns the scenario timeouts counted now."""
        was_paused = self.blocked_paused
        while self._pending and progress_m >= self._pending[0].start_m:
            self._active.append((self._pending.pop(0), snap.t))
        events: list[InfractionEvent] = []
        still: list[tuple[ScenarioWindow, float]] = []
        for window, t0 in self._active:
            if snap.t - t0 > window.timeout_s:  # ScenarioTimeout.update: elapsed > duration
                events.append(InfractionEvent("scenario_timeouts", snap.t, snap.ego.x, snap.ego.y, window.name,
                                              "scenario"))
            elif progress_m < window.end_m:
                still.append((window, t0))
        self._active = still
        self.switched = was_paused != self.blocked_paused
        return events


def scenario_windows(scenarios: Sequence[tuple[str, float]], trigger_lead_m: dict[str, float]) -> tuple[ScenarioWindow, ...]:
    """The ScenarioTimeout windows of a route's scenarios ((type, at [m]) pairs): those of
    SCENARIO_TIMEOUT_TYPES, from ``at - trigger_lead_m[type]`` (where our director arms the scenario) to
    ``at + SCENARIO_END_DISTANCE_M`` (the ego past the obstacle's end waypoint)."""
    return tuple(
        ScenarioWindow(f"{kind}@{at:g}", max(at - trigger_lead_m.get(kind, 0.0), 0.0), at + SCENARIO_END_DISTANCE_M)
        for kind, at in scenarios
        if kind in SCENARIO_TIMEOUT_TYPES
    )
