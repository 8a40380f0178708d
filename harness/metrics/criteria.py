"""Per-tick infraction detectors over snapshots (pure: numpy, shapely and harness.* only).

``Criteria(route, static_map).update(snapshot)`` is called once per tick, in order, and
returns the infractions newly counted at that tick; ``finish()`` closes a run that ended
without a termination; ``evaluate`` folds both over a log. The rules are SPEC §7, with the
CARLA leaderboard's constants (marked ``(LB)``: scenario_runner 0.9.10
``atomic_criteria.py``, leaderboard-1.0 ``route_scenario.py``; the route timeout
int(0.8 s/m × length + 5 s) is TransFuser's ``route_scenario_local.py``, in harness.route).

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
- Red light (``RunningRedLightTest``): red only (a yellow is not red), once per signal
  until a different one has been run (``_last_red_light_id``).

Where SPEC §7 and the leaderboard differ (we follow SPEC)
---------------------------------------------------------
- Red light: the LB measures 15 m from the light's trigger-volume centre and detects the
  crossing by the car's tail line intersecting the stop line. We use SUMO's link: the
  ego's front-bumper distance to the stop line at the last tick before it entered the
  junction must be <= 15 m. Entering = the ego's lane becomes an internal lane (``:``),
  or a lane of another edge once it has travelled at least the remaining distance (2 m
  slack); a lane change on the same edge is not a crossing.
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
- Timeout: the LB ``Timeout`` fires at elapsed >= limit; SPEC says t > limit.
- Several route-ending rules on one tick: all their events are emitted; the termination
  is the first of completed, route_deviation, vehicle_blocked, route_timeout. After the
  termination ``update`` ignores further snapshots.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from harness.metrics.collisions import Collisions
from harness.metrics.route_progress import Blocked, Completion, InRoute, LaneIndex, LaneProgress, RoutePath
from harness.metrics.signals import Junctions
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
TERMINATIONS: tuple[str, ...] = ("completed", "route_deviation", "vehicle_blocked", "route_timeout")
#: the infraction kind recorded for each ending termination
TERMINATION_KIND: dict[str, str] = {"route_deviation": "route_dev", "vehicle_blocked": "vehicle_blocked",
                                    "route_timeout": "route_timeout"}


class Criteria:
    """All SPEC §7 rules for one route run; feed it every snapshot in order."""

    def __init__(self, route: Route, static_map: StaticMap) -> None:
        path = RoutePath(route.points)
        self._completion = Completion(path)
        self._lane_progress = LaneProgress(path)
        self._in_route = InRoute(path)
        self._collisions = Collisions(static_map)
        self._lanes = LaneIndex(static_map)
        self._junctions = Junctions(static_map)
        self._blocked = Blocked()
        self._route_length_m = path.length  # [m]
        self._time_limit_s = route.time_limit_s  # [s] cached: Route recomputes its length
        self._outside_m = 0.0  # [m]
        self._outside_xy: tuple[float, float] | None = None  # where outside metres began
        self._last_t = 0.0  # [s]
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
        xy = np.array([snap.ego.x, snap.ego.y])  # [2] [m]
        completed = self._completion.update(xy)
        self._track_outside(snap, xy)
        new = self._collisions.update(snap) + self._junctions.update(snap)
        ends = {
            "completed": completed,
            "route_deviation": self._in_route.deviated(xy),
            "vehicle_blocked": self._blocked.blocked(snap),
            "route_timeout": snap.t > self._time_limit_s,
        }
        new += [InfractionEvent(TERMINATION_KIND[k], snap.t, snap.ego.x, snap.ego.y) for k in TERMINATIONS[1:] if ends[k]]
        self._termination = next((k for k in TERMINATIONS if ends[k]), None)
        self.events.extend(new)
        if self._termination is not None:
            new += self.finish()
        return new

    def finish(self) -> list[InfractionEvent]:
        """End of the run: the single outside_route_lanes event (LB ``terminate``), once.

        Called by ``update`` on a termination and by ``evaluate``; a caller that stops early
        (planner error, SUMO error) calls it itself before scoring.
        """
        if self._finished:
            return []
        self._finished = True
        if self._outside_m <= 0.0 or self._outside_xy is None:
            return []
        x, y = self._outside_xy
        event = InfractionEvent("outside_route_lanes", self._last_t, x, y, value=self._outside_m)
        self.events.append(event)
        return [event]

    def _track_outside(self, snap: Snapshot, xy: np.ndarray) -> None:
        outside = self._lanes.outside(snap.ego)  # state before the passage, as the LB
        metres = self._lane_progress.step(xy)
        if outside and metres > 0.0:
            self._outside_m += metres
            if self._outside_xy is None:
                self._outside_xy = (snap.ego.x, snap.ego.y)


def evaluate(route: Route, static_map: StaticMap, snapshots: Iterable[Snapshot]) -> Criteria:
    """Pure fold: run ``update`` over the snapshots until a termination, then ``finish``."""
    crit = Criteria(route, static_map)
    for snap in snapshots:
        crit.update(snap)
        if crit.termination is not None:
            break
    crit.finish()
    return crit
