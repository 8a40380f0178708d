"""Per-tick infraction detectors over snapshots (pure: numpy, shapely and harness.* only).

``Criteria(route, static_map).update(snapshot)`` is called once per tick, in order, and
returns the infractions newly counted at that tick; ``finish()`` closes a run that ended
without a termination; ``evaluate`` folds both over a log. The rules are SPEC §7, with the
CARLA leaderboard's constants (marked ``(LB)``: scenario_runner 0.9.10
``atomic_criteria.py``, leaderboard-1.0 ``route_scenario.py``; the route timeout
int(0.8 s/m × length + 5 s) is leaderboard-1.0's ``route_scenario.py`` ``_estimate_route_timeout``,
kept by TransFuser's ``route_scenario_local.py``, in harness.route). The leaderboard-2.x variants
(``CriteriaRules``, ``rules_for``) change only what their names say.

Semantics pinned to the leaderboard
-----------------------------------
- Collisions (``CollisionTest``): the LB remembers ONE last actor id, set at each counted
  collision; it is cleared once more than 5 s have passed since that registration (a
  contact that goes on does not extend it), so hitting A, then B, lets A count again at
  once. Each counted collision also registers the *ego* position; a collision while the
  ego is within 3 m of a registered position is ignored, and registered positions are
  dropped once the ego is more than 5 m away. Because every contact of one tick shares the
  ego position, at most one collision counts per tick. Map layout (``.poly.xml`` polygons)
  plays the role of the LB's actor id 0: never remembered by id, only by position. Event
  x, y = ego position (as the LB). Order within a tick: pedestrians, vehicles, obstacles,
  polygons, then actors only SUMO reported.
- Route completion (``RouteCompletionTest``): the window is the current point and the next
  2; the index jumps to the *last* point of the window with (ego - p)·forward(p) > 0.
  Completed when RC > 99 % and the ego is < 10 m from the last point.
- Outside route lanes (``OutsideRouteLanesTest``): its own passage index over the next 3
  points, adding chord lengths; a tick's passed metres count as outside when the ego is
  outside at that tick (state checked before the passage, as the LB). The LB emits ONE
  event at the end of the route (``terminate``) with the total metres, and IS uses
  ``1 - outside / that tracker's metres passed`` (``lane_metres_passed``). We do the same:
  the event comes out of ``finish()`` (called for you on termination and by ``evaluate``),
  value = metres, x, y = where the ego first accumulated outside metres.
- Route deviation (``InRouteTest``, ``offroad_max=30``): nearest of the current and next 5
  points only (ties: the later; the index never goes back); deviation when that distance
  is >= 30 m, or when the route
  metres advanced while the last nearest distance was >= 15 m exceed 30 % of the route.
- Blocked (``ActorSpeedAboveThresholdTest(0.1, 180)``): |speed| < 0.1 m/s and more than
  180 s since the last tick at or above 0.1 m/s (the first tick starts the clock).
- Red light (``RunningRedLightTest``): every tick, per light (a SUMO signal link) whose stop line
  lies within 15 m of the ego centre (the LB's ``DISTANCE_LIGHT`` prefilter), skipping the light run
  last (``_last_red_light_id``: once per light until a different one has been run): the light must be
  red at *that* tick (a yellow is not red), the ego must head the lane's way (dot > 0), and the ego's
  tail segment, from 0.8 half-lengths to half-length + 1 m behind its centre, must intersect the stop
  line (0.4 lane widths either side of the lane centre; 0.6 under leaderboard-2.x) with the tail's far
  point on that lane. So the light's state counts when the *rear* crosses the line: a light turning
  red after that is not an infraction, one turning red between the front and the rear crossing is, and
  creeping over the line on red counts once.
- Minimum speed (LB-2.0 ``MinimumSpeedRouteTest``) and scenario timeouts (``ScenarioTimeoutTest``):
  ``harness.metrics.min_speed``. Both are always tracked (``min_speed``, ``b2d_min_speed``); they
  become infraction events only under the 2.x rules (``CriteriaRules``), where the blocked test is
  also off while a route-blocking scenario runs, as LB-2.0's ``AC_SwitchActorBlockedTest`` does.
- Route timeout: sim time > int(0.8 s/m × dense route length + 5 s); the LB's ``Timeout`` fires at
  elapsed ``>`` limit too (SR 0.9.10 ``timer.py``: ``greaterThan``), so this is no difference.

Where SPEC §7 and the leaderboard differ (we follow SPEC)
---------------------------------------------------------
- Red light: the LB's light is one actor per approach with a trigger volume; its stop line is the
  lane waypoint just before the junction. Ours is a signal link of the static map's stop line at the
  end of the incoming lane (the lane shape's end, where SUMO's own cars stop); which of the lane's
  links is the ego's is read off ``LinkAhead.state`` against the tls state string while approaching.
  The 15 m prefilter is measured from the stop line's midpoint (the LB: the trigger volume's centre,
  which may lie a few metres before the line); once the tail touches the line the ego centre is at
  most ~3.5 m + 0.4 lane widths from that midpoint, so the gate never rejects a crossing: like the
  LB's, it only limits which lights are tested. The tail's lane check compares the tail's lateral
  offset with half the lane width (the LB: the nearest lane waypoint of ``tail_far_pt``).
- Stop sign: the LB 0.9.10 accepts a halt anywhere while a stop's trigger volume lies in
  a 20 m waypoint horizon (50 m coarse test); SPEC takes leaderboard-2.0's 4 m: the ego
  must be below 0.1 m/s while its front bumper is within 4 m of the stop line of that
  link. Memory is per incoming lane. Red-light / stop event x, y = the stop line's
  midpoint (the LB reports the light's / sign's location), else the ego position.
- Outside lanes: the LB uses the nearest driving or parking waypoint and a stateful
  wrong-lane toggle (150° waypoint jumps). SPEC: the ego centre is outside when no
  drivable lane's centreline is within width/2 + 1.3 m; it is on a wrong lane when the
  angle between the nearest lane's direction and the ego heading is in [120°, 240°] and
  the ego is not in a junction (nearest lane internal, or centre inside a junction
  outline).
- leaderboard-2.x rules we keep from 0.9.10: the outside-lanes allowance (2.0: 0.5 m, ours 1.3 m),
  the route timeout (2.0: 300 s + 10 s per metre at the speed limit; ours int(0.8 s/m × length + 5 s),
  the episode's length is fixed before it starts). Yield to an emergency vehicle: not applicable
  (no emergency-vehicle scenario).
- Several route-ending rules on one tick: all their events are emitted; the termination
  is the first of completed, route_deviation, vehicle_blocked, route_timeout. After the
  termination ``update`` ignores further snapshots.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from harness.metrics.collisions import Collisions
from harness.metrics.min_speed import (
    MIN_SPEED_CHECKPOINTS_B2D,
    MIN_SPEED_CHECKPOINTS_LB20,
    MIN_SPEED_SUCCESS_PCT,
    MinimumSpeed,
    ScenarioTimeouts,
    ScenarioWindow,
    min_speed_event,
)
from harness.metrics.route_progress import Blocked, Completion, InRoute, LaneIndex, LaneProgress, RoutePath
from harness.metrics.signals import STOP_LINE_HALF_WIDTH_LB10, STOP_LINE_HALF_WIDTH_LB20, RedLights, StopSigns
from harness.metrics.statuses import DIALECTS, DIALECTS_2X, check_dialect
from harness.records import InfractionEvent, Snapshot
from harness.route import Route
from harness.sense.static_map import StaticMap

INFRACTION_KINDS: tuple[str, ...] = (
    "collisions_pedestrian",
    "collisions_vehicle",
    "collisions_layout",
    "red_light",
    "stop_infraction",
    "outside_route_lanes",
    "route_dev",
    "route_timeout",
    "vehicle_blocked",
)
#: the kinds leaderboard-2.0 adds (statistics_manager.py PENALTY_NAME_DICT); only its rules emit them
LB2_INFRACTION_KINDS: tuple[str, ...] = (
    "min_speed_infractions",
    "yield_emergency_vehicle_infractions",  # never emitted: we have no emergency-vehicle scenario
    "scenario_timeouts",
)
ALL_INFRACTION_KINDS: tuple[str, ...] = INFRACTION_KINDS + LB2_INFRACTION_KINDS
TERMINATIONS: tuple[str, ...] = ("completed", "route_deviation", "vehicle_blocked", "route_timeout")
#: the infraction kind recorded for each ending termination
TERMINATION_KIND: dict[str, str] = {"route_deviation": "route_dev", "vehicle_blocked": "vehicle_blocked",
                                    "route_timeout": "route_timeout"}


@dataclass(frozen=True)
class CriteriaRules:
    """What a scoring dialect changes in the per-tick rules (the default: leaderboard-1.0 / Longest6)."""

    red_light_half_width: float = STOP_LINE_HALF_WIDTH_LB10  # [lane widths] stop line, either side of the centre
    min_speed_events: bool = False  # LB-2.0 MIN_SPEED_INFRACTION events (checkpoints with p < 100)
    scenario_timeouts: bool = False  # LB-2.0 ScenarioTimeout windows, with the blocked test off inside them


RULES_LB10 = CriteriaRules()
RULES_LB20 = CriteriaRules(STOP_LINE_HALF_WIDTH_LB20, min_speed_events=True, scenario_timeouts=True)
RULES: MappingProxyType[str, CriteriaRules] = MappingProxyType(
    {d: (RULES_LB20 if d in DIALECTS_2X else RULES_LB10) for d in DIALECTS}
)


def rules_for(dialect: str) -> CriteriaRules:
    """The per-tick rules of a scoring dialect (``longest6``, ``leaderboard-1.0``, ``-2.0``, ``-2.1``)."""
    return RULES[check_dialect(dialect)]


class Criteria:
    """All SPEC §7 rules for one route run; feed it every snapshot in order.

    rules: the dialect's variants (``rules_for``); scenario_windows: the route's route-blocking
    scenarios (``min_speed.scenario_windows``), used under the 2.x rules only; is_background: which
    vehicle ids count as background traffic for the minimum speed (default: all in the snapshot).
    """

    def __init__(self, route: Route, static_map: StaticMap, rules: CriteriaRules = RULES_LB10,
                 scenario_windows: Sequence[ScenarioWindow] = (),
                 is_background: Callable[[str], bool] | None = None) -> None:
        path = RoutePath(route.points)
        self._rules = rules
        self._completion = Completion(path)
        self._lane_progress = LaneProgress(path)
        self._in_route = InRoute(path)
        self._collisions = Collisions(static_map)
        self._lanes = LaneIndex(static_map)
        self._red_lights = RedLights(static_map, rules.red_light_half_width)
        self._stops = StopSigns(static_map)
        self._blocked = Blocked()
        self._scenarios = ScenarioTimeouts(scenario_windows if rules.scenario_timeouts else ())
        self.min_speed = MinimumSpeed(path.accum, MIN_SPEED_CHECKPOINTS_LB20, is_background)  # LB-2.0
        self.b2d_min_speed = MinimumSpeed(path.accum, MIN_SPEED_CHECKPOINTS_B2D, is_background)  # Bench2Drive
        self._route_length_m = path.length  # [m]
        self._time_limit_s = route.time_limit_s  # [s] cached: Route recomputes its length
        self._outside_m = 0.0  # [m]
        self._outside_xy: tuple[float, float] | None = None  # where outside metres began
        self._last_t = 0.0  # [s]
        self._last_snap: Snapshot | None = None
        self._finished = False
        self._termination: str | None = None
        self.events: list[InfractionEvent] = []  # every counted infraction so far, in order

    @property
    def termination(self) -> str | None:
        """None while running, else one of TERMINATIONS."""
        return self._termination

    @property
    def route_completion(self) -> float:
        """RC [%], 100 once completed."""
        return self._completion.percent

    @property
    def metres_passed(self) -> float:
        """Route metres passed by the route-completion index [m]."""
        return self._completion.metres

    @property
    def outside_m(self) -> float:
        """Route metres passed while outside the route lanes [m]."""
        return self._outside_m

    @property
    def lane_metres_passed(self) -> float:
        """Route metres passed by the outside-lanes index [m]: the LB's denominator of IS."""
        return self._lane_progress.total_m

    @property
    def route_length_m(self) -> float:
        return self._route_length_m

    def update(self, snap: Snapshot) -> list[InfractionEvent]:
        """Process one tick; returns the infractions newly counted at this tick."""
        if self._termination is not None:
            return []
        self._last_t = snap.t
        self._last_snap = snap
        xy = np.array([snap.ego.x, snap.ego.y])  # [2] [m]
        completed = self._completion.update(xy)
        self._track_outside(snap, xy)
        new = self._collisions.update(snap) + self._red_lights.update(snap) + self._stops.update(snap)
        new += self._track_scenarios_and_speed(snap)
        ends = {
            "completed": completed,
            "route_deviation": self._in_route.deviated(xy),
            "vehicle_blocked": False if self._scenarios.blocked_paused else self._blocked.blocked(snap),
            "route_timeout": snap.t > self._time_limit_s,
        }
        new += [InfractionEvent(TERMINATION_KIND[k], snap.t, snap.ego.x, snap.ego.y) for k in TERMINATIONS[1:] if ends[k]]
        self._termination = next((k for k in TERMINATIONS if ends[k]), None)
        self.events.extend(new)
        if self._termination is not None:
            new += self.finish()
        return new

    def finish(self) -> list[InfractionEvent]:
        """End of the run: the single outside_route_lanes event (LB ``terminate``) and the last
        minimum-speed checkpoint, once.

        Called by ``update`` on a termination and by ``evaluate``; a caller that stops early
        (planner error, SUMO error) calls it itself before scoring.
        """
        if self._finished:
            return []
        self._finished = True
        out: list[InfractionEvent] = []
        self.b2d_min_speed.finish(self._last_snap)
        out += self._min_speed_events(self.min_speed.finish(self._last_snap))
        if self._outside_m > 0.0 and self._outside_xy is not None:
            x, y = self._outside_xy
            out.append(InfractionEvent("outside_route_lanes", self._last_t, x, y, value=self._outside_m))
        self.events.extend(out)
        return out

    def _track_scenarios_and_speed(self, snap: Snapshot) -> list[InfractionEvent]:
        new = self._scenarios.update(snap, self._completion.metres)
        if self._scenarios.switched:  # AC_SwitchActorBlockedTest: the blocked clock restarts
            self._blocked = Blocked()
        traffic = self.min_speed.traffic_mean(snap)  # [m/s] once for both trackers (same reference vehicles)
        self.b2d_min_speed.step(snap, self._completion.index, traffic)
        return new + self._min_speed_events(self.min_speed.step(snap, self._completion.index, traffic))

    def _min_speed_events(self, values: list[float]) -> list[InfractionEvent]:
        if not self._rules.min_speed_events or self._last_snap is None:
            return []
        ego = self._last_snap.ego
        return [min_speed_event(v, self._last_snap.t, ego.x, ego.y) for v in values if v < MIN_SPEED_SUCCESS_PCT]

    def _track_outside(self, snap: Snapshot, xy: np.ndarray) -> None:
        outside = self._lanes.outside(snap.ego)  # state before the passage, as the LB
        metres = self._lane_progress.step(xy)
        if outside and metres > 0.0:
            self._outside_m += metres
            if self._outside_xy is None:
                self._outside_xy = (snap.ego.x, snap.ego.y)


def evaluate(route: Route, static_map: StaticMap, snapshots: Iterable[Snapshot],
             rules: CriteriaRules = RULES_LB10) -> Criteria:
    """Pure fold: run ``update`` over the snapshots until a termination, then ``finish``."""
    crit = Criteria(route, static_map, rules)
    for snap in snapshots:
        crit.update(snap)
        if crit.termination is not None:
            break
    crit.finish()
    return crit
