"""Red lights and stop signs (``RunningRedLightTest``, ``RunningStopTest``, SPEC §7), over the static map's stop
lines and SUMO's links ahead of the ego. The semantics and where they differ from the leaderboard are written
once, in ``harness.metrics.criteria``.
"""

from __future__ import annotations

import math

import numpy as np

from harness.metrics.route_progress import edge_of
from harness.records import InfractionEvent, LinkAhead, Snapshot
from harness.sense.static_map import StaticMap

# --- traffic lights ---------------------------------------------------------------------
RED_LIGHT_DISTANCE_M = 15.0  # [m] (LB) atomic_criteria.py RunningRedLightTest.DISTANCE_LIGHT
RED_STATES = frozenset("rR")  # SUMO link states counted as red (LB: TrafficLightState.Red; yellow is not red)
# the "tail" segment behind the vehicle's centre that must cross the stop line (LB RunningRedLightTest.update):
TAIL_CLOSE_HALF_LENGTHS = 0.8  # [half lengths] tail_close_pt = location - 0.8 * extent.x (SR 0.9.10 and 2.0)
TAIL_FAR_BEYOND_M = 1.0  # [m] tail_far_pt = location - (extent.x + 1) (SR 0.9.10 and 2.0)
STOP_LINE_HALF_WIDTH_LB10 = 0.4  # [lane widths] SR 0.9.10 RunningRedLightTest.update: 0.4 * lane_width
STOP_LINE_HALF_WIDTH_LB20 = 0.6  # [lane widths] SR leaderboard-2.0 RunningRedLightTest.update: 0.6 * lane_width

# --- stop signs -------------------------------------------------------------------------
STOP_PROXIMITY_M = 4.0  # [m] (LB-2.0) atomic_criteria.py RunningStopTest.PROXIMITY_THRESHOLD
STOP_SPEED_MPS = 0.1  # [m/s] (LB) atomic_criteria.py RunningStopTest.SPEED_THRESHOLD
STOP_STATES = frozenset("sw")  # SUMO link states of stop-controlled links (SPEC §7)
CROSSING_SLACK_M = 2.0  # [m] ours: travel slack when the lane jumps straight to the next edge


def tail_segment(x: float, y: float, yaw: float, length: float) -> tuple[np.ndarray, np.ndarray]:
    """The LB's tail: (tail_close, tail_far) [2] [m], 0.8 half-lengths and half-length + 1 m behind the centre."""
    f = np.array([math.cos(yaw), math.sin(yaw)])  # [2] heading
    half = 0.5 * length  # [m] extent.x
    c = np.array([x, y])
    return c - TAIL_CLOSE_HALF_LENGTHS * half * f, c - (half + TAIL_FAR_BEYOND_M) * f


class RedLights:
    """RunningRedLightTest over the static map's signalized stop lines, one "light" per signal link.

    Every tick, for each signalized stop line whose midpoint is within 15 m of the ego centre (the LB's
    prefilter), skipping the light run last: the light must be red *at this tick*, the ego must head the
    lane's way (dot > 0), its tail_far point must lie on that lane (lateral offset ≤ width / 2, the LB's
    ``get_waypoint(tail_far_pt)`` lane check), and the tail segment must intersect the stop line
    (``half_width`` lane widths either side of the lane centre). The light is the signal link the ego
    takes out of that lane: its index into the tls state string is the one whose character matched
    ``LinkAhead.state`` on every approach tick (a lane with one signalized link needs no matching); if
    several always matched (links of one signal group) all of them must be red; with no approach seen,
    all of the lane's links.
    """

    def __init__(self, static_map: StaticMap, half_width: float = STOP_LINE_HALF_WIDTH_LB10) -> None:
        lines = [sl for sl in static_map.stop_lines if sl.kind == "tls" and sl.tls_id and sl.link_indices]
        self._lanes = [sl.lane_id for sl in lines]
        self._tls = [sl.tls_id for sl in lines]
        self._indices = [sl.link_indices for sl in lines]
        a = np.array([sl.a for sl in lines], dtype=np.float64).reshape(-1, 2)  # [S, 2] left ends [m]
        b = np.array([sl.b for sl in lines], dtype=np.float64).reshape(-1, 2)  # [S, 2] right ends [m]
        self._mid = 0.5 * (a + b)  # [S, 2] lane centre at the line [m]
        width = np.linalg.norm(a - b, axis=1)  # [S] lane width [m]
        self._normal = (a - b) / np.maximum(width, 1e-9)[:, None]  # [S, 2] unit, to the lane's left
        self._forward = np.stack([self._normal[:, 1], -self._normal[:, 0]], axis=1)  # [S, 2] driving direction
        self._lane_half = 0.5 * width  # [S] [m]
        self._line_half = half_width * width  # [S] [m] half length of the tested stop line
        self._by_lane = {lane: i for i, lane in enumerate(self._lanes)}
        self._matched: dict[str, tuple[str, frozenset[int]]] = {}  # from lane -> (via lane, candidate indices)
        self._last_light: tuple[str, int] | None = None  # LB _last_red_light_id

    def update(self, snap: Snapshot) -> list[InfractionEvent]:
        self._match_link(snap)
        if not len(self._mid):
            return []
        ego = snap.ego
        close, far = tail_segment(ego.x, ego.y, ego.yaw, ego.length)
        heading = np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
        centre = np.array([ego.x, ego.y])
        near = np.nonzero(np.linalg.norm(self._mid - centre, axis=1) <= RED_LIGHT_DISTANCE_M)[0]
        events: list[InfractionEvent] = []
        for i in near:
            light, red = self._light_state(int(i), snap)
            if light is None or light == self._last_light or not red:
                continue
            if not self._tail_crosses(int(i), close, far, heading):
                continue
            self._last_light = light
            x, y = self._mid[i]
            events.append(InfractionEvent("red_light", snap.t, float(x), float(y), self._tls[i], "traffic_light"))
        return events

    def _tail_crosses(self, i: int, close: np.ndarray, far: np.ndarray, heading: np.ndarray) -> bool:
        fwd, nrm, mid = self._forward[i], self._normal[i], self._mid[i]
        if float(heading @ fwd) <= 0.0:
            return False
        if abs(float((far - mid) @ nrm)) > self._lane_half[i]:  # tail_far on another lane
            return False
        s_close, s_far = float((close - mid) @ fwd), float((far - mid) @ fwd)  # [m] along the lane, 0 at the line
        if s_close < 0.0 or s_far > 0.0:  # the tail lies wholly before or wholly past the line
            return False
        u = s_close / (s_close - s_far) if s_close != s_far else 0.0
        cross = close + u * (far - close)  # [2] where the tail meets the line's supporting line
        return abs(float((cross - mid) @ nrm)) <= self._line_half[i]

    def _light_state(self, i: int, snap: Snapshot) -> tuple[tuple[str, int] | None, bool]:
        """(light = (tls id, link index), red at this tick) for stop line i."""
        tls, lane = self._tls[i], self._lanes[i]
        matched = self._matched.get(lane)
        indices = sorted(matched[1]) if matched else list(self._indices[i])
        state = snap.tls_states.get(tls)
        if state is None or max(indices) >= len(state):
            return None, False
        return (tls, indices[0]), all(state[k] in RED_STATES for k in indices)

    def _match_link(self, snap: Snapshot) -> None:
        """Narrow which signal link of the lane the ego takes, from LinkAhead.state vs the tls state string."""
        link = snap.link_ahead
        if link is None or not link.tls_id:
            return
        i = self._by_lane.get(link.from_lane)
        state = snap.tls_states.get(link.tls_id)
        if i is None or state is None or self._tls[i] != link.tls_id:
            return
        now = frozenset(k for k in self._indices[i] if k < len(state) and state[k] == link.state)
        via, before = self._matched.get(link.from_lane, (link.via_lane, frozenset(self._indices[i])))
        kept = (before & now) if via == link.via_lane else now
        self._matched[link.from_lane] = (link.via_lane, kept or now or frozenset(self._indices[i]))


class StopSigns:
    """RunningStopTest on SUMO's link ahead (SPEC §7: leaderboard-2.0's 4 m rule)."""

    def __init__(self, static_map: StaticMap) -> None:
        self._stop_xy = {sl.lane_id: 0.5 * (sl.a + sl.b) for sl in static_map.stop_lines}
        self._link: LinkAhead | None = None  # last link seen, until crossed
        self._link_xy = np.zeros(2)  # [m] ego position when it was seen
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
