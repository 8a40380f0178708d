"""Scripted scenario actors (SPEC §3), triggered by the ego's distance along its route.

Each scenario arms when the ego's route progress reaches ``at − lead`` metres and then runs
a small deterministic script through libsumo. The director is owned by ``World``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from harness.observation import RouteTracker
from harness.records import Boxes, EgoState
from harness.route import Route
from harness.suite import ScenarioSpec
from harness.sumo.frames import front_from_centre, sumo_angle_from_yaw

if TYPE_CHECKING:
    from harness.sumo.world import World

LEAD_BRAKE_GAP_M = 22.0  # [m] leader inserted this far ahead of the ego
LEAD_BRAKE_AFTER_S = 2.5  # [s] the leader brakes this long after insertion
LEAD_BRAKE_DECEL = 8.0  # [m/s^2] its deceleration (≥ 6 m/s^2: a hard brake)
LEAD_BRAKE_HOLD_S = 5.0  # [s] it stands this long, then drives on
LEAD_BRAKE_MAX_LEADER_M = 45.0  # [m] an existing leader this close becomes the braking car
PED_SPEED = 1.6  # [m/s] crossing speed
PED_ENTER_AHEAD_M = 20.0  # [m] ego distance when the pedestrian reaches the ego lane (10–25 m)
PED_MAX_AHEAD_M = 55.0  # [m] cap on the spawn distance ahead
PED_LANE_HALF_WIDTH_M = 1.75  # [m]
PED_START_OFFSET_M = 4.5  # [m] lateral start offset right of the route centreline
PARKED_LATERAL_M = 2.3  # [m] parked car centre right of the lane centre (protrudes into the lane)
RUNNER_SPEED = 12.0  # [m/s]
CONTROL_LOSS_S = 1.0  # [s] duration of the steering noise
CONTROL_LOSS_AMPLITUDE = 0.12  # [rad]
TRIGGER_LEAD_M = {  # [m] how far before ``at`` each scenario arms
    "lead_brake": 30.0, "ped_crossing": 0.0, "parked_obstacle": 80.0,
    "red_light_runner": 0.0, "junction_crossing": 0.0, "cut_in": 25.0, "control_loss": 0.0,
}


@dataclass
class _Active:
    spec: ScenarioSpec
    t0: float  # [s] trigger time
    actor: str = ""
    state: str = "start"
    data: dict[str, Any] = field(default_factory=dict)


class ScenarioDirector:
    def __init__(self, world: World, route: Route, specs: tuple[ScenarioSpec, ...], rng: np.random.Generator):
        self.world, self.sim, self.route, self.rng = world, world.sim, route, rng
        self.tracker = RouteTracker(route)
        self.waiting = sorted(specs, key=lambda s: s.at)
        self.active: list[_Active] = []
        self.static_boxes: list[tuple[str, float, float, float, float, float]] = []  # (id, x, y, yaw, l, w)
        self._n = 0
        self._noise_window: tuple[float, float] | None = None

    # -------------------------------------------------------------- public
    def update(self, t: float, ego: EgoState) -> None:
        self.tracker.update(ego)
        s = float(self.tracker.index)  # [m] route progress (1 m points)
        while self.waiting and s >= self.waiting[0].at - TRIGGER_LEAD_M[self.waiting[0].type]:
            spec = self.waiting.pop(0)
            act = _Active(spec, t)
            getattr(self, f"_start_{spec.type}")(act, ego)
            self.active.append(act)
        for act in self.active:
            step = getattr(self, f"_step_{act.spec.type}", None)
            if step is not None and act.state != "done":
                step(act, t, ego)

    def steer_noise(self, t: float) -> float:
        if self._noise_window is None:
            return 0.0
        t0, t1 = self._noise_window
        if not t0 <= t <= t1:
            return 0.0
        return CONTROL_LOSS_AMPLITUDE * math.sin(2.0 * math.pi * (t - t0) / CONTROL_LOSS_S * 1.5)

    def obstacles(self) -> Boxes:
        if not self.static_boxes:
            return Boxes.empty()
        a = np.array([b[1:] for b in self.static_boxes], dtype=np.float64)  # [N, 5]
        return Boxes(tuple(b[0] for b in self.static_boxes), a[:, :2], a[:, 2], a[:, 3], a[:, 4], np.zeros(len(a)))

    # -------------------------------------------------------------- helpers
    def _new_id(self, kind: str) -> str:
        self._n += 1
        return f"scn_{kind}_{self._n}"

    def _point(self, s: float) -> tuple[float, float, float]:
        """Route point and heading at route distance s [m]."""
        pts = self.route.points
        i = int(np.clip(round(s), 0, len(pts) - 2))
        d = pts[i + 1] - pts[i]
        return float(pts[i, 0]), float(pts[i, 1]), math.atan2(float(d[1]), float(d[0]))

    def _edges_from(self, s: float) -> list[str]:
        lane = self.route.lanes[self.route.lane_of_point[int(np.clip(s, 0, len(self.route.points) - 1))]]
        edge = lane.rsplit("_", 1)[0]
        if edge.startswith(":"):
            return []
        k = self.route.edges.index(edge) if edge in self.route.edges else -1
        return list(self.route.edges[k:]) if k >= 0 else []

    def _add_vehicle_at(self, s: float, speed: float, kind: str) -> str:
        edges = self._edges_from(s)
        x, y, yaw = self._point(s)
        vid = self._new_id(kind)
        if not edges:
            return ""
        self.sim.route.add(f"r_{vid}", edges)
        self.sim.vehicle.add(vid, f"r_{vid}", typeID="bg_car", departSpeed="0")
        fx, fy = front_from_centre(x, y, yaw, 4.5)
        self.sim.vehicle.moveToXY(vid, "", -1, fx, fy, sumo_angle_from_yaw(yaw), keepRoute=1)
        self.sim.vehicle.setSpeed(vid, max(speed, 0.0))
        self.world.scenario_vehicles.add(vid)
        return vid

    def _alive(self, vid: str) -> bool:
        return bool(vid) and vid in self.sim.vehicle.getIDList()

    # -------------------------------------------------------------- lead_brake (S2)
    def _start_lead_brake(self, act: _Active, ego: EgoState) -> None:
        """The ego's leader (or a car inserted ahead if the lane is free) will brake hard."""
        leader = self.sim.vehicle.getLeader("ego", LEAD_BRAKE_MAX_LEADER_M)
        if leader and leader[0] and leader[0] not in self.world.static_ids:
            act.actor = leader[0]
            return
        act.actor = self._add_vehicle_at(self.tracker.index + LEAD_BRAKE_GAP_M, max(ego.speed, 6.0), "lead")

    def _step_lead_brake(self, act: _Active, t: float, ego: EgoState) -> None:
        if not self._alive(act.actor):
            act.state = "done"
            return
        v = self.sim.vehicle
        if act.state == "start" and t - act.t0 >= LEAD_BRAKE_AFTER_S:
            v.setDecel(act.actor, LEAD_BRAKE_DECEL)
            v.setEmergencyDecel(act.actor, LEAD_BRAKE_DECEL + 1.0)
            v.slowDown(act.actor, 0.0, max(v.getSpeed(act.actor) / LEAD_BRAKE_DECEL, 0.05))
            act.state, act.data["t_brake"] = "braking", t
        elif act.state == "braking" and t - act.data["t_brake"] >= LEAD_BRAKE_HOLD_S:
            v.setSpeed(act.actor, -1.0)
            v.setDecel(act.actor, 4.5)
            act.state = "done"

    # -------------------------------------------------------------- ped_crossing (S3)
    def _start_ped_crossing(self, act: _Active, ego: EgoState) -> None:
        # place the pedestrian so that it steps into the ego lane when the ego is PED_ENTER_AHEAD_M away
        t_enter = (PED_START_OFFSET_M - PED_LANE_HALF_WIDTH_M) / PED_SPEED  # [s]
        ahead = min(PED_ENTER_AHEAD_M + max(ego.speed, 0.0) * t_enter, PED_MAX_AHEAD_M)
        x, y, yaw = self._point(self.tracker.index + ahead)
        nx, ny = math.sin(yaw), -math.cos(yaw)  # unit vector to the right of the route
        start = (x + PED_START_OFFSET_M * nx, y + PED_START_OFFSET_M * ny)
        walk = (-nx, -ny)  # towards the left
        walkable = [e for e in self.world.walk_edges if e]
        if not walkable:
            return
        pid = self._new_id("ped")
        self.sim.person.add(pid, walkable[0], 0.0, depart=-3)
        self.sim.person.appendWaitingStage(pid, 1000.0)
        act.actor = pid
        act.data.update(start=start, walk=walk, dist=2 * PED_START_OFFSET_M + 2.0)
        self.world.scenario_persons.add(pid)

    def _step_ped_crossing(self, act: _Active, t: float, ego: EgoState) -> None:
        if not act.actor:
            act.state = "done"
            return
        d = min(PED_SPEED * (t - act.t0), act.data["dist"])
        sx, sy = act.data["start"]
        wx, wy = act.data["walk"]
        x, y = sx + wx * d, sy + wy * d
        angle = sumo_angle_from_yaw(math.atan2(wy, wx))
        try:
            self.sim.person.moveToXY(act.actor, "", x, y, angle, keepRoute=2)
        except self.sim.TraCIException:
            act.state = "done"
            return
        if d >= act.data["dist"]:
            self.sim.person.remove(act.actor)
            self.world.scenario_persons.discard(act.actor)
            act.state = "done"

    # -------------------------------------------------------------- parked_obstacle (S5/S6)
    def _start_parked_obstacle(self, act: _Active, ego: EgoState) -> None:
        x, y, yaw = self._point(act.spec.at)
        nx, ny = math.sin(yaw), -math.cos(yaw)
        self.static_boxes.append((self._new_id("parked"), x + PARKED_LATERAL_M * nx, y + PARKED_LATERAL_M * ny,
                                  yaw, 4.5, 1.9))
        act.state = "done"

    # -------------------------------------------------------------- red_light_runner (S7–9)
    def _start_red_light_runner(self, act: _Active, ego: EgoState) -> None:
        act.data["junction"] = self._next_junction_lane(kind="tls")

    def _step_red_light_runner(self, act: _Active, t: float, ego: EgoState) -> None:
        self._crossing_step(act, ego, ignore_rules=True)

    # -------------------------------------------------------------- junction_crossing (S10)
    def _start_junction_crossing(self, act: _Active, ego: EgoState) -> None:
        act.data["junction"] = self._next_junction_lane(kind="any")

    def _step_junction_crossing(self, act: _Active, t: float, ego: EgoState) -> None:
        self._crossing_step(act, ego, ignore_rules=False)

    def _next_junction_lane(self, kind: str) -> tuple[str, float] | None:
        """(internal lane id of the route at its next junction, route distance of the entry)."""
        start = self.tracker.index
        for i in range(start, len(self.route.points)):
            lane = self.route.lanes[self.route.lane_of_point[i]]
            if lane.startswith(":"):
                if kind == "tls" and lane not in self.world.via_tls:
                    continue
                return lane, float(i)
        return None

    def _crossing_step(self, act: _Active, ego: EgoState, ignore_rules: bool) -> None:
        """Spawn a crossing car on a foe approach so that it reaches the junction with the ego."""
        j = act.data.get("junction")
        if j is None:
            act.state = "done"
            return
        via, s_entry = j
        dist = s_entry - self.tracker.index  # [m] ego to junction
        if act.state == "start":
            eta = dist / max(ego.speed, 3.0)  # [s]
            if eta > 3.5:
                return
            foe = self._foe_lane(via)
            if foe is None:
                act.state = "done"
                return
            lane, to_edge = foe
            length = self.sim.lane.getLength(lane)
            pos = max(length - RUNNER_SPEED * eta, 0.5)
            vid = self._new_id("runner" if ignore_rules else "cross")
            edge = lane.rsplit("_", 1)[0]
            try:
                self.sim.route.add(f"r_{vid}", [edge, to_edge])
                self.sim.vehicle.add(vid, f"r_{vid}", typeID="bg_car", departLane=lane.rsplit("_", 1)[1],
                                     departPos=f"{pos:.2f}", departSpeed=f"{RUNNER_SPEED:.2f}")
            except self.sim.TraCIException:
                act.state = "done"
                return
            if ignore_rules:
                self.sim.vehicle.setSpeedMode(vid, 0b00110)  # ignore lights and right of way
                self.sim.vehicle.setSpeed(vid, RUNNER_SPEED)
            self.world.scenario_vehicles.add(vid)
            act.actor, act.state = vid, "done"

    def _foe_lane(self, via: str) -> tuple[str, str] | None:
        """An incoming lane and its straight exit whose path crosses ``via``."""
        junction = via[1:].rsplit("_", 2)[0]
        my_edge = self._incoming_of(via).rsplit("_", 1)[0]
        for in_lane in self._junction_incoming_lanes(junction):
            if in_lane.rsplit("_", 1)[0] == my_edge:
                continue
            for to_lane, _prio, _open, _foe, v, _state, direction, _len in self.sim.lane.getLinks(in_lane):
                if direction == "s" and v and self._crosses(v, via):
                    return in_lane, to_lane.rsplit("_", 1)[0]
        return None

    def _incoming_of(self, via: str) -> str:
        for in_lane in self._junction_incoming_lanes(via[1:].rsplit("_", 2)[0]):
            for link in self.sim.lane.getLinks(in_lane):
                if link[4] == via:
                    return in_lane
        return ""

    def _junction_incoming_lanes(self, junction: str) -> list[str]:
        lanes = []
        for e in self.sim.junction.getIncomingEdges(junction):
            if e.startswith(":"):
                continue
            for i in range(self.sim.edge.getLaneNumber(e)):
                lane = f"{e}_{i}"
                if "passenger" in self.sim.lane.getAllowed(lane) or not self.sim.lane.getAllowed(lane):
                    lanes.append(lane)
        return lanes

    def _crosses(self, via_a: str, via_b: str) -> bool:
        from shapely.geometry import LineString

        a = LineString(self.sim.lane.getShape(via_a))
        b = LineString(self.sim.lane.getShape(via_b))
        return bool(a.intersects(b))

    # -------------------------------------------------------------- cut_in
    def _start_cut_in(self, act: _Active, ego: EgoState) -> None:
        lane = self.sim.vehicle.getLaneID("ego")
        if not lane or lane.startswith(":"):
            return
        edge, idx = lane.rsplit("_", 1)
        n = self.sim.edge.getLaneNumber(edge)
        side = int(idx) + 1 if int(idx) + 1 < n else int(idx) - 1
        if side < 0 or side == int(idx) or "passenger" not in (self.sim.lane.getAllowed(f"{edge}_{side}") or ["passenger"]):
            return
        vid = self._new_id("cutin")
        edges = self._edges_from(self.tracker.index)
        if not edges:
            return
        pos = min(self.sim.vehicle.getLanePosition("ego") + 12.0, self.sim.lane.getLength(lane) - 1.0)
        self.sim.route.add(f"r_{vid}", edges)
        self.sim.vehicle.add(vid, f"r_{vid}", typeID="bg_car", departLane=str(side), departPos=f"{pos:.2f}",
                             departSpeed=f"{max(ego.speed + 1.0, 5.0):.2f}")
        self.sim.vehicle.setLaneChangeMode(vid, 0)
        act.actor = vid
        act.data["target"] = int(idx)
        self.world.scenario_vehicles.add(vid)

    def _step_cut_in(self, act: _Active, t: float, ego: EgoState) -> None:
        if not self._alive(act.actor):
            act.state = "done"
            return
        if t - act.t0 >= 1.0:
            self.sim.vehicle.changeLane(act.actor, act.data["target"], 2.0)
            act.state = "done"

    # -------------------------------------------------------------- control_loss (S1)
    def _start_control_loss(self, act: _Active, ego: EgoState) -> None:
        self._noise_window = (act.t0, act.t0 + CONTROL_LOSS_S)
        act.state = "done"
