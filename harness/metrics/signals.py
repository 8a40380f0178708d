"""Red lights and stop signs (``RunningRedLightTest``, ``RunningStopTest``, SPEC §7), over SUMO's links ahead of
the ego. The semantics and where they differ from the leaderboard are written once, in ``harness.metrics.criteria``.
"""

from __future__ import annotations

import numpy as np

from harness.metrics.route_progress import edge_of
from harness.records import InfractionEvent, LinkAhead, Snapshot
from harness.sense.static_map import StaticMap

# --- traffic lights and stop signs ------------------------------------------------------
RED_LIGHT_DISTANCE_M = 15.0  # [m] (LB) atomic_criteria.py RunningRedLightTest.DISTANCE_LIGHT
RED_STATES = frozenset("rR")  # SUMO link states counted as red (LB: TrafficLightState.Red)
STOP_PROXIMITY_M = 4.0  # [m] (LB-2.0) atomic_criteria.py RunningStopTest.PROXIMITY_THRESHOLD
STOP_SPEED_MPS = 0.1  # [m/s] (LB) atomic_criteria.py RunningStopTest.SPEED_THRESHOLD
STOP_STATES = frozenset("sw")  # SUMO link states of stop-controlled links (SPEC §7)
CROSSING_SLACK_M = 2.0  # [m] ours: travel slack when the lane jumps straight to the next edge


class Junctions:
    """RunningRedLightTest / RunningStopTest on SUMO's link ahead."""

    def __init__(self, static_map: StaticMap) -> None:
        self._stop_xy = {sl.lane_id: 0.5 * (sl.a + sl.b) for sl in static_map.stop_lines}
        self._link: LinkAhead | None = None  # last link seen, until crossed
        self._link_xy = np.zeros(2)  # [m] ego position when it was seen
        self._last_red: str | None = None
        self._stop_lane = ""  # incoming lane the stop memory refers to
        self._stopped = False

    def update(self, snap: Snapshot) -> list[InfractionEvent]:
        events: list[InfractionEvent] = []
        if self._link is not None and self._crossed(self._link, snap):
            events = self._judge(self._link, snap)
            self._link = None
        if snap.link_ahead is not None:
            self._link, self._link_xy = snap.link_ahead, np.array([snap.ego.x, snap.ego.y])
        self._watch_stop(snap)
        return events

    def _crossed(self, link: LinkAhead, snap: Snapshot) -> bool:
        lane = snap.ego_lane
        if lane == "" or edge_of(lane) == edge_of(link.from_lane):
            return False
        if lane.startswith(":"):
            return True
        travelled = float(np.hypot(snap.ego.x - self._link_xy[0], snap.ego.y - self._link_xy[1]))
        return travelled >= link.dist - CROSSING_SLACK_M

    def _judge(self, link: LinkAhead, snap: Snapshot) -> list[InfractionEvent]:
        x, y = self._stop_xy.get(link.from_lane, (snap.ego.x, snap.ego.y))
        events: list[InfractionEvent] = []
        red = link.tls_id != "" and link.state in RED_STATES and link.dist <= RED_LIGHT_DISTANCE_M
        if red and link.tls_id != self._last_red:
            self._last_red = link.tls_id
            events.append(InfractionEvent("red_light", snap.t, float(x), float(y), link.tls_id, "traffic_light"))
        if link.state in STOP_STATES and not (self._stopped and self._stop_lane == link.from_lane):
            events.append(InfractionEvent("stop_infraction", snap.t, float(x), float(y), link.from_lane, "stop_sign"))
        self._stop_lane, self._stopped = "", False
        return events

    def _watch_stop(self, snap: Snapshot) -> None:
        link = snap.link_ahead
        if link is None or link.state not in STOP_STATES:
            return
        if link.from_lane != self._stop_lane:
            self._stop_lane, self._stopped = link.from_lane, False
        if link.dist <= STOP_PROXIMITY_M and abs(snap.ego.speed) < STOP_SPEED_MPS:
            self._stopped = True
