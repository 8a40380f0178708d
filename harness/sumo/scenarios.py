"""Scripted scenario actors (SPEC §3), triggered by the ego's distance along its route.

Each scenario arms when the ego's route progress reaches ``at − lead`` metres and then runs
a small deterministic script through libsumo. The director is owned by ``World``.

One cohesive thing, hence its length: the director and one small state machine per scenario type (seven),
which share its spawning, clearing and timing helpers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from harness.records import Boxes, EgoState
from harness.route import Route
from harness.sense.observation import RouteTracker
from harness.suite import ScenarioSpec
from harness.sumo.frames import front_from_centre, sumo_angle_from_yaw
from harness.sumo.traffic import BackgroundTraffic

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
RUNNER_SPEED = 12.0  # [m/s] red-light runner / crossing car speed (capped by the lane's limit)
RUNNER_RED_MARGIN_S = 1.0  # [s] the runner's light stays red this long after it reaches the stop line
SPAWN_WAIT_S = 0.5  # [s] a crossing car not inserted by then is removed and tried again ...
SPAWN_TRIES = 3  # ... at most this often
CLEAR_BEHIND_M = 10.0  # [m] background cars from this far behind the insertion point to the stop line are removed
INSERT_STOP_MARGIN_M = 1.0  # [m] a crossing car is inserted at least its braking distance + this before the line
CONTROL_LOSS_S = 1.0  # [s] duration of the steering noise
CONTROL_LOSS_AMPLITUDE = 0.12  # [rad]
TRIGGER_LEAD_M = {  # [m] how far before ``at`` each scenario arms
    "lead_brake": 30.0, "ped_crossing": 0.0, "parked_obstacle": 80.0,
    "red_light_runner": 0.0, "junction_crossing": 0.0, "cut_in": 25.0, "control_loss": 0.0,
}


class ScenarioHost(Protocol):
    """What a ScenarioDirector needs of the world it stages scenarios in (``harness.sumo.world.World``).

    A protocol, so that this module does not import the world that imports it."""

    sim: Any  # the libsumo module
    via_tls: dict[str, str]  # internal (via) lane id -> id of the signal controlling it
    walk_edges: list[str]  # edges pedestrians may walk
    traffic: BackgroundTraffic
    static_ids: set[str]  # parked/static scenario vehicles (obstacles)
    scenario_vehicles: set[str]
    scenario_persons: set[str]

    @property
    def time(self) -> float: ...  # [s] simulation time


@dataclass
class _Active:
    spec: ScenarioSpec
    t0: float  # [s] trigger time
    actor: str = ""
    state: str = "start"
    data: dict[str, Any] = field(default_factory=dict)


class ScenarioDirector:
    def __init__(self, world: ScenarioHost, route: Route, specs: tuple[ScenarioSpec, ...], rng: np.random.Generator):
        self.world, self.sim, self.route, self.rng = world, world.sim, route, rng
        self.tracker = RouteTracker(route)
        self.waiting = sorted(specs, key=lambda s: s.at)
        self.active: list[_Active] = []
        self.static_boxes: list[tuple[str, float, float, float, float, float]] = []  # (id, x, y, yaw, l, w)
        self._n = 0
        self._noise_window: tuple[float, float] | None = None
        self._added_now: set[str] = set()  # actor ids added during the current update

    # -------------------------------------------------------------- public
    def update(self, t: float, ego: EgoState) -> None:
        self._added_now.clear()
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

    def walking_speeds(self) -> dict[str, float]:
        """[m/s] the speed of each scripted actor the director moves itself with moveToXY (the crossing
        pedestrians), by id. SUMO reports speed 0 for a moved person; its heading is already the walking
        direction (moveToXY sets the angle). The world reports this speed instead, so the autopilot's guard
        sees a scripted crosser walk as it sees a background pedestrian (one rule per kind)."""
        return {act.actor: PED_SPEED for act in self.active
                if act.spec.type == "ped_crossing" and act.actor and act.state != "done"}

    def obstacles(self) -> Boxes:
        if not self.static_boxes:
            return Boxes.empty()
        a = np.array([b[1:] for b in self.static_boxes], dtype=np.float64)  # [N, 5]
        return Boxes(tuple(b[0] for b in self.static_boxes), a[:, :2], a[:, 2], a[:, 3], a[:, 4], np.zeros(len(a)))

    # -------------------------------------------------------------- helpers
    def _new_id(self, kind: str) -> str:
        self._n += 1
        vid = f"scn_{kind}_{self._n}"
        self._added_now.add(vid)
        return vid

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
        # never above the first edge's limit: SUMO refuses a departure speed above limit x speed factor (1.0 for
        # scenario cars), and a learned ego may drive faster than the limit (town05_like_02: "Simulation crashed")
        limit = max(self.sim.lane.getMaxSpeed(f"{edges[0]}_{i}") for i in range(self.sim.edge.getLaneNumber(edges[0])))
        self.sim.vehicle.add(vid, f"r_{vid}", typeID="bg_car", departSpeed=f"{min(max(speed, 0.0), limit):.2f}")
        fx, fy = front_from_centre(x, y, yaw, 4.5)
        self.sim.vehicle.moveToXY(vid, "", -1, fx, fy, sumo_angle_from_yaw(yaw), keepRoute=1)
        self.sim.vehicle.setSpeed(vid, max(speed, 0.0))
        self.world.scenario_vehicles.add(vid)
        return vid

    def _alive(self, vid: str) -> bool:
        """The vehicle is in the network or still waiting for its insertion.

        A vehicle added in this update is in neither getIDList() nor getPendingVehicles()
        before the next simulation step, hence ``_added_now``.
        """
        return bool(vid) and (vid in self._added_now or vid in self.sim.vehicle.getIDList()
                              or vid in self.sim.simulation.getPendingVehicles())

    def _driving(self, vid: str) -> bool:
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
        if not self._driving(act.actor):
            return
        if act.state == "start" and t - act.t0 >= LEAD_BRAKE_AFTER_S:
            v.setDecel(act.actor, LEAD_BRAKE_DECEL)
            v.setEmergencyDecel(act.actor, LEAD_BRAKE_DECEL + 1.0)
            # setSpeed(0) brakes at the vehicle's decel and holds it (slowDown would release it
            # again once stopped, after v / decel seconds, instead of LEAD_BRAKE_HOLD_S)
            v.setSpeed(act.actor, 0.0)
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
        lateral = PARKED_LATERAL_M + self._kerb_lane_offset(act.spec.at, x, y, nx, ny)
        self.static_boxes.append((self._new_id("parked"), x + lateral * nx, y + lateral * ny, yaw, 4.5, 1.9))
        act.state = "done"

    def _kerb_lane_offset(self, s: float, x: float, y: float, nx: float, ny: float) -> float:
        """[m] how far right of the route point the centre of the edge's rightmost vehicle lane lies.

        0 where the route runs on that lane's centreline. Where the route runs in an inner
        lane, or changes lanes along the edge (``resolve_route`` blends the two lane shapes,
        so its points lie between the lanes), the car parks at the kerb, not across the
        outer lane to the route's right (where SUMO's autopilot, driving the outer lane,
        waited behind it until SUMO teleported it: a route deviation).
        """
        from shapely.geometry import LineString, Point

        lane = self.route.lanes[self.route.lane_of_point[int(np.clip(round(s), 0, len(self.route.points) - 1))]]
        if lane.startswith(":"):
            return 0.0
        edge = lane.rsplit("_", 1)[0]
        for i in range(self.sim.edge.getLaneNumber(edge)):
            cand = f"{edge}_{i}"
            allowed = self.sim.lane.getAllowed(cand)
            if allowed and "passenger" not in allowed:
                continue
            line = LineString(self.sim.lane.getShape(cand))
            p = line.interpolate(line.project(Point(x, y)))
            return max(0.0, (p.x - x) * nx + (p.y - y) * ny)
        return 0.0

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

    def _route_vias(self, via: str) -> list[str]:
        """The route's internal lanes at the junction of ``via`` (a left turn may have two)."""
        k = self.route.lanes.index(via)
        out = []
        while k < len(self.route.lanes) and self.route.lanes[k].startswith(":"):
            out.append(self.route.lanes[k])
            k += 1
        return out

    def _crossing_step(self, act: _Active, ego: EgoState, ignore_rules: bool) -> None:
        """Spawn a crossing car on a foe approach so that it reaches the junction with the ego.

        The red-light runner goes on a foe approach whose signal is red now and stays red
        until it has crossed (a path crossing the route's if there is one, else any red
        approach of the junction: at a T-junction nothing crosses a right turn off the main
        road). While there is none (the ego waits at its own red light and the crossing road
        has green), it waits for the lights to change.
        """
        j = act.data.get("junction")
        if j is None:
            act.state = "done"
            return
        via, s_entry = j
        dist = s_entry - self.tracker.index  # [m] ego to junction
        if act.state == "spawned":  # added last step(s): inserted, or give the try up and retry
            if self._driving(act.actor):
                act.state = "done"
            elif self.world.time - act.data["t_spawn"] > SPAWN_WAIT_S:
                try:
                    self.sim.vehicle.remove(act.actor)
                except self.sim.TraCIException:
                    pass
                self.world.scenario_vehicles.discard(act.actor)
                act.actor = ""
                act.state = "start" if act.data.get("tries", 0) < SPAWN_TRIES else "done"
            return
        if act.state != "start":
            return
        if dist < 0.0:  # the ego is already in the junction: too late
            act.state = "done"
            return
        eta = dist / max(ego.speed, 3.0)  # [s]
        if eta > 3.5:
            return
        foes = self._foe_lanes(via, any_path=ignore_rules)
        if not foes:
            act.state = "done"
            return
        spawn = []
        for k, (lane, to_edge, foe_via) in enumerate(foes):
            speed, pos = self._approach(lane, eta)
            if ignore_rules:
                travel = (self.sim.lane.getLength(lane) - pos) / max(speed, 1.0) + RUNNER_RED_MARGIN_S
                if not self._red_for(foe_via, travel):
                    continue
            # an approach without a queue in the way first (else the queue is cleared)
            spawn.append((bool(self._blocking(lane, pos)), k, lane, to_edge, speed, pos))
        if not spawn:
            return  # red-light runner: wait for a red on a crossing approach
        _busy, _k, lane, to_edge, speed, pos = min(spawn)
        for bg in self._blocking(lane, pos):  # waiting at the red / the stop sign: not for the scenario car
            self.sim.vehicle.remove(bg)
            self.world.traffic.vehicles.discard(bg)
        vid = self._new_id("runner" if ignore_rules else "cross")
        edge = lane.rsplit("_", 1)[0]
        try:
            self.sim.route.add(f"r_{vid}", [edge, to_edge])
            self.sim.vehicle.add(vid, f"r_{vid}", typeID="bg_car", departLane=lane.rsplit("_", 1)[1],
                                 departPos=f"{pos:.2f}", departSpeed=f"{speed:.2f}")
        except self.sim.TraCIException:
            act.state = "done"
            return
        if ignore_rules:
            self.sim.vehicle.setSpeedMode(vid, 0b00110)  # ignore lights and right of way
            self.sim.vehicle.setSpeed(vid, speed)
        self.world.scenario_vehicles.add(vid)
        act.actor, act.state = vid, "spawned"
        act.data["t_spawn"], act.data["tries"] = self.world.time, act.data.get("tries", 0) + 1

    def _blocking(self, lane: str, pos: float) -> list[str]:
        """Background vehicles on ``lane`` at or ahead of ``pos`` - CLEAR_BEHIND_M (where the car is inserted)."""
        v = self.sim.vehicle
        return [b for b in self.sim.lane.getLastStepVehicleIDs(lane)
                if b in self.world.traffic.vehicles and v.getLanePosition(b) >= pos - CLEAR_BEHIND_M]

    def _approach(self, lane: str, eta: float) -> tuple[float, float]:
        """(depart speed [m/s], depart position [m]) on ``lane`` to reach its end in ``eta`` seconds.

        SUMO refuses (for good: "never switches to 'G'" / "unpriorised junction") to insert a
        vehicle with a fixed speed that could not stop before a closed link ahead, so the car
        starts at least its braking distance before the stop line (arriving a little later
        than the ego if need be), slower on a short lane.
        """
        length = self.sim.lane.getLength(lane)
        speed = min(RUNNER_SPEED, self.sim.lane.getMaxSpeed(lane))
        decel = self.sim.vehicletype.getDecel("bg_car")
        room = max(length - INSERT_STOP_MARGIN_M - 0.5, 0.0)
        speed = min(speed, math.sqrt(2.0 * decel * room))
        pos = max(length - speed * eta, 0.5)
        pos = min(pos, length - speed * speed / (2.0 * decel) - INSERT_STOP_MARGIN_M)
        return speed, max(pos, 0.5)

    def _link_index(self, via: str) -> tuple[str, int]:
        """(traffic light, index into its state string) of the link through internal lane ``via``."""
        tls = self.world.via_tls.get(via, "")
        if not tls:
            return "", -1
        for i, links in enumerate(self.sim.trafficlight.getControlledLinks(tls)):
            if any(link[2] == via for link in links):
                return tls, i
        return tls, -1

    def _link_state(self, via: str) -> str:
        """Current signal state of the link through internal lane ``via`` ('' if unsignalized)."""
        tls, i = self._link_index(via)
        if i < 0:
            return ""
        state = self.sim.trafficlight.getRedYellowGreenState(tls)
        return state[i] if i < len(state) else ""

    def _red_for(self, via: str, seconds: float) -> bool:
        """The link through ``via`` shows red now and for at least the next ``seconds`` (by its program)."""
        tl = self.sim.trafficlight
        tls, i = self._link_index(via)
        if i < 0:
            return False
        state = tl.getRedYellowGreenState(tls)
        if i >= len(state) or state[i] not in "rR":
            return False
        program = tl.getProgram(tls)
        logic = next((lg for lg in tl.getAllProgramLogics(tls) if lg.programID == program), None)
        if logic is None or not logic.phases:
            return False
        k = tl.getPhase(tls)
        ahead = tl.getNextSwitch(tls) - self.sim.simulation.getTime()  # [s] left of the current phase
        for _ in range(2 * len(logic.phases)):
            if ahead >= seconds:
                return True
            k = (k + 1) % len(logic.phases)
            phase_state = logic.phases[k].state
            if i >= len(phase_state) or phase_state[i] not in "rR":
                return False
            ahead += logic.phases[k].duration
        return ahead >= seconds

    def _via_chain(self, via: str, to_lane: str) -> list[str]:
        """The internal lanes of the link through ``via`` towards ``to_lane``, in order."""
        out = [via]
        while len(out) < 4:
            nxt = [lk[4] for lk in self.sim.lane.getLinks(out[-1]) if lk[4] and lk[0] == to_lane]
            if not nxt:
                break
            out.append(nxt[0])
        return out

    def _foe_lanes(self, via: str, any_path: bool = False) -> list[tuple[str, str, str]]:
        """(incoming lane, exit edge, first internal lane) of the foe approaches whose path through
        the junction of ``via`` meets the route's: crossing paths first (straight ones before
        turning ones), then paths that only merge with the route's; with ``any_path`` also the
        other approaches of the junction, nearest path first."""
        from shapely.geometry import LineString

        junction = via[1:].rsplit("_", 2)[0]
        my_edge = self._incoming_of(via).rsplit("_", 1)[0]
        mine = LineString([p for v in self._route_vias(via) for p in self.sim.lane.getShape(v)])
        ranked = []
        for in_lane in self._junction_incoming_lanes(junction):
            if in_lane.rsplit("_", 1)[0] == my_edge:
                continue
            for to_lane, _prio, _open, _foe, v, _state, direction, _len in self.sim.lane.getLinks(in_lane):
                if not v or direction in ("t", "T"):
                    continue
                theirs = LineString([p for w in self._via_chain(v, to_lane) for p in self.sim.lane.getShape(w)])
                if mine.intersects(theirs):
                    rank = (0 if mine.crosses(theirs) else 1, direction != "s", 0.0)
                elif any_path:
                    rank = (2, False, round(mine.distance(theirs), 3))
                else:
                    continue
                ranked.append(((*rank, in_lane, v), (in_lane, to_lane.rsplit("_", 1)[0], v)))
        return [r[1] for r in sorted(ranked)]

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
        # a bit faster than the ego, but never above the lane's limit: SUMO refuses (raises) a departure speed
        # above limit x speed factor, and scenario cars keep the vType's factor 1.0 (traffic.py)
        speed = min(max(ego.speed + 1.0, 5.0), self.sim.lane.getMaxSpeed(f"{edge}_{side}"))
        self.sim.route.add(f"r_{vid}", edges)
        self.sim.vehicle.add(vid, f"r_{vid}", typeID="bg_car", departLane=str(side), departPos=f"{pos:.2f}",
                             departSpeed=f"{speed:.2f}")
        self.sim.vehicle.setLaneChangeMode(vid, 0)
        act.actor = vid
        act.data["target"] = int(idx)
        self.world.scenario_vehicles.add(vid)

    def _step_cut_in(self, act: _Active, t: float, ego: EgoState) -> None:
        if not self._alive(act.actor):
            act.state = "done"
            return
        if not self._driving(act.actor):  # added this step, inserted with the next one
            return
        if t - act.t0 >= 1.0:
            self.sim.vehicle.changeLane(act.actor, act.data["target"], 2.0)
            act.state = "done"

    # -------------------------------------------------------------- control_loss (S1)
    def _start_control_loss(self, act: _Active, ego: EgoState) -> None:
        self._noise_window = (act.t0, act.t0 + CONTROL_LOSS_S)
        act.state = "done"
