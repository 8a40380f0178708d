"""The SUMO world through libsumo: the only module that starts, steps and reads SUMO.

One simulation per process (libsumo is a process-global singleton). Units and frames are
converted here (see ``frames.py``); everything returned is in our frame and SI units.

One cohesive thing, hence its length: the World's life cycle (start, insert the ego, step, snapshot,
hand over, close) around one libsumo simulation.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from harness.geometry import nearest_point_on_polyline, world_to_ego
from harness.records import EGO_LENGTH_M, Boxes, EgoState, LinkAhead, Snapshot
from harness.route import Route
from harness.sense.observation import RouteTracker
from harness.suite import ScenarioSpec
from harness.sumo.frames import centre_from_front, front_from_centre, sumo_angle_from_yaw, yaw_from_sumo_angle
from harness.sumo.guard import OBSTACLE_MARGIN_M, autopilot_hazard, obstacles_in_path
from harness.sumo.scenarios import ScenarioDirector
from harness.sumo.traffic import STREAM_SCENARIOS, BackgroundTraffic, actor_stream

EGO_ID = "ego"
EGO_TYPE = "ego_type"  # defined in EGO_TYPE_FILE (never teleported), sized in World._define_types
EGO_TYPE_FILE = Path(__file__).with_name("ego_type.add.xml")
SENSING_RADIUS_M = 60.0  # [m] actors reported around the ego (covers the 64 m BEV's corners)
WARMUP_S = 5.0  # [s] background traffic runs this long before the ego is inserted
START_CLEAR_RADIUS_M = 20.0  # [m] background vehicles this close to the ego's start are removed
EGO_START_OFFSET_POINTS = 3  # [route points = m] the ego's centre starts this far along the route
GUARD_PATH_M = 60  # [m] route ahead the autopilot's guard watches: 4 s at up to 15 m/s; faster (town05's
#                    22.2 m/s ring) its predicted course stops at the path's end
EGO_AUTOPILOT_DECEL = 6.0  # [m/s^2] comfortable-hard braking of the autopilot ego
AVOID_AHEAD_M = 45.0  # [m] an obstacle in the autopilot ego's lane this far ahead of its centre: change lanes
AVOID_MIN_AHEAD_M = 0.5 * EGO_LENGTH_M + OBSTACLE_MARGIN_M  # [m] ... (at least the guard's standstill reach, so a held ego too)
AVOID_HOLD_S = 1.0  # [s] each lane-change request keeps the lane this long (renewed every tick until past it)
AVOID_PAST_M = 3.0  # [m] the request ends once the obstacle's front is this far behind the ego's rear
CROSSING_EDGE = re.compile(r"^:.+_c\d+$")  # netconvert's id of a pedestrian crossing (an internal edge)
CROSSING_SCENARIO_PREFIXES = ("scn_runner", "scn_cross")  # scenario cars that break the rules across the ego's path
CONTINUATION_EDGES = 3  # edges appended to the ego's SUMO route beyond the route's end
SUMO_PED_LENGTH_M = 0.215  # [m] SUMO's DEFAULT_PEDTYPE
SUMO_PED_WIDTH_M = 0.478  # [m]
SUMO_SPEED_MODE_MOVED = 32  # SPEC §6 / NOTES: speed mode for an externally moved ego
SUMO_LANE_CHANGE_MODE_OFF = 0
SUMO_SPEED_MODE_DEFAULT = 31  # SUMO's own: all safe-speed and right-of-way checks on
SUMO_LANE_CHANGE_MODE_DEFAULT = 1621  # SUMO's own lane-change mode
SUMO_EGO_SPEED_FACTOR = 2.0  # lets the moved ego exceed the lane limit without SUMO clamping its speed
# SUMO draws each vehicle's driving randomness (Krauss dawdling) from the RNG of the lane it drives on, one of
# --thread-rngs generators shared round-robin by the lanes (default 64). With at least one generator per lane,
# an ego that changes what happens on its lanes no longer shifts the draws of cars on lanes it never reached
# (common random numbers, benchmarks/common_random_numbers.py). The bundled towns have 152-779 lanes.
SUMO_THREAD_RNGS = 1024
# The striping model's random pedestrian slow-downs come from one generator shared by every pedestrian, so one
# pedestrian that meets the ego shifts every other's; without them a pedestrian still walks at its own speed
# factor, drawn from its slot's stream (traffic.py). SUMO's default is 0.2.
SUMO_PED_DAWDLING = 0.0
SUMO_COLLISION_SLACK_M = 1.0  # [m] a SUMO-reported ego collision needs the two boxes' circles this close
# moveToXY searches lanes within this radius of the moved ego (SUMO's default 100 m). The route ends at 30 m from
# its route (InRouteTest), so the lane SUMO maps the ego to always lies well inside 50 m, and the smaller search
# costs 0.06 ms a tick instead of 0.13 (town05_like; rows bit-identical, benchmarks/bench results in the README).
SUMO_MOVE_MATCH_RADIUS_M = 50.0


def _sumo_binary() -> str:
    """The ``sumo`` binary name for libsumo's argv[0] (libsumo never executes it)."""
    return "sumo"


@dataclass(frozen=True)
class WorldConfig:
    net_path: Path
    poly_path: Path | None
    step_length: float  # [s]
    seed: int
    vehicles: int  # background vehicles kept alive
    pedestrians: int  # background pedestrians kept alive


class World:
    """A running SUMO simulation with one ego vehicle.

    ``controlled=True``: the harness moves the ego (controller + bicycle model) every tick.
    ``controlled=False``: SUMO's driver model drives the ego on its route (the autopilot).
    """

    def __init__(self, cfg: WorldConfig, route: Route | None = None, scenarios: Sequence[ScenarioSpec] = ()):
        import libsumo

        self.sim: Any = libsumo
        self.cfg = cfg
        if self.sim.simulation.isLoaded():
            self.sim.close()
        args = [
            _sumo_binary(), "-n", str(cfg.net_path),
            "--step-length", f"{cfg.step_length}",
            "--seed", str(cfg.seed),
            "--collision.action", "warn", "--collision.check-junctions", "--collision.mingap-factor", "0",
            "--no-step-log", "true", "--no-warnings", "true", "--duration-log.disable", "true",
            "--time-to-teleport", "120", "--ignore-route-errors", "true",
            "--pedestrian.model", "striping", "--pedestrian.striping.dawdling", str(SUMO_PED_DAWDLING),
            "--thread-rngs", str(SUMO_THREAD_RNGS),
            "--additional-files", str(EGO_TYPE_FILE),
        ]
        self.sim.start(args)
        self._define_types()
        self._tls_ids: tuple[str, ...] = tuple(self.sim.trafficlight.getIDList())
        self.via_tls: dict[str, str] = {}
        for tls in self._tls_ids:
            for links in self.sim.trafficlight.getControlledLinks(tls):
                for _in, _out, via in links:
                    self.via_tls[via] = tls
        drive, walk = self._edge_classes()
        self.walk_edges = walk
        self._drive_set = set(drive)
        self.traffic = BackgroundTraffic(self.sim, cfg.seed, drive, walk, cfg.vehicles, cfg.pedestrians)
        self.traffic.populate()
        self.static_ids: set[str] = set()  # parked/static scenario vehicles -> obstacles
        self.scenario_vehicles: set[str] = set()
        self.scenario_persons: set[str] = set()
        self._t0 = 0.0
        self._ego: EgoState | None = None
        self.controlled = True
        self._route: Route | None = None
        self._autopilot_held = False  # the guard holds the autopilot ego
        self._guard_tracker: RouteTracker | None = None  # the autopilot ego's progress along its route
        self._crossings: list[tuple[np.ndarray, float]] | None = None  # pedestrian crossings, read on first guard call
        self._avoid: tuple[str, int] | None = None  # (edge, lane index) the autopilot ego keeps to pass an obstacle
        self._sumo_edges: list[str] = []  # the ego's SUMO route: ours plus a continuation
        self._lane_len: dict[str, float] = {}
        self._steps_since_route_check = 0
        self._scenario_specs = tuple(scenarios)
        self.director: Any = None  # scenario director, created when the ego is inserted
        self.step_n(int(round(WARMUP_S / cfg.step_length)))

    # ------------------------------------------------------------------ set-up
    def _define_types(self) -> None:
        vt = self.sim.vehicletype
        vt.copy("DEFAULT_VEHTYPE", "bg_car")
        vt.setLength("bg_car", 4.5)
        vt.setWidth("bg_car", 1.9)
        vt.setSpeedDeviation("bg_car", 0.0)  # speed factors come from the actors' own streams (traffic.py)
        vt.setSpeedDeviation("DEFAULT_PEDTYPE", 0.0)  # likewise for background pedestrians
        # EGO_TYPE itself comes from EGO_TYPE_FILE: libsumo cannot set a type's timeToTeleport
        vt.setLength(EGO_TYPE, 4.9)
        vt.setWidth(EGO_TYPE, 2.1)
        vt.setSpeedFactor(EGO_TYPE, 1.0)
        vt.setSpeedDeviation(EGO_TYPE, 0.0)
        vt.setColor(EGO_TYPE, (255, 0, 0, 255))
        vt.setDecel(EGO_TYPE, EGO_AUTOPILOT_DECEL)  # the autopilot may brake harder than background cars
        vt.setEmergencyDecel(EGO_TYPE, EGO_AUTOPILOT_DECEL + 2.0)

    def _edge_classes(self) -> tuple[list[str], list[str]]:
        drive, walk = [], []
        for e in self.sim.edge.getIDList():
            if e.startswith(":"):
                continue
            n = self.sim.edge.getLaneNumber(e)
            allowed = [self.sim.lane.getAllowed(f"{e}_{i}") for i in range(n)]
            disallowed = [self.sim.lane.getDisallowed(f"{e}_{i}") for i in range(n)]
            if any((not a or "passenger" in a) and "passenger" not in d for a, d in zip(allowed, disallowed)):
                drive.append(e)
            if allowed and "pedestrian" in allowed[0]:
                walk.append(e)
        return sorted(drive), sorted(walk)

    # ------------------------------------------------------------------ ego
    def insert_ego(self, route: Route, controlled: bool) -> EgoState:
        """Insert the ego at the route's start, standing, heading along the route."""
        self._route, self.controlled = route, controlled
        self._guard_tracker = None if controlled else RouteTracker(route)
        x0, y0 = (float(v) for v in route.points[0])
        yaw0 = route.start_yaw
        k = min(EGO_START_OFFSET_POINTS, len(route.points) - 1)
        cx, cy = (float(v) for v in route.points[k])  # rear bumper near the route start
        for vid in list(self.traffic.vehicles):
            try:
                vx, vy = self.sim.vehicle.getPosition(vid)
            except self.sim.TraCIException:
                continue
            if math.hypot(vx - x0, vy - y0) < START_CLEAR_RADIUS_M:
                self.sim.vehicle.remove(vid)
                self.traffic.vehicles.discard(vid)
        self._sumo_edges = list(route.edges) + self._continuation(route.edges[-1])
        self.sim.route.add("ego_route", self._sumo_edges)
        self.sim.vehicle.add(EGO_ID, "ego_route", typeID=EGO_TYPE, departSpeed="0", departPos="base", arrivalPos="max")
        self._sumo_speed_factor = float(self.sim.vehicle.getSpeedFactor(EGO_ID))  # the autopilot's own
        self._ego = EgoState(cx, cy, yaw0, 0.0)
        self._move_ego(self._ego)
        if controlled:
            self._set_moved_modes()
        self.step()
        self._t0 = self.sim.simulation.getTime()
        self.sim.vehicle.subscribeContext(EGO_ID, self.sim.constants.CMD_GET_VEHICLE_VARIABLE, SENSING_RADIUS_M,
                                          self._actor_vars())
        self.sim.vehicle.subscribeContext(EGO_ID, self.sim.constants.CMD_GET_PERSON_VARIABLE, SENSING_RADIUS_M,
                                          self._actor_vars())
        self.sim.simulationStep(self.sim.simulation.getTime())  # refresh subscriptions, no time advance
        if not controlled:
            self._ego = self._read_ego()
        if self._scenario_specs:
            self.director = ScenarioDirector(self, route, self._scenario_specs,
                                             actor_stream(self.cfg.seed, STREAM_SCENARIOS, 0))
        return self._ego

    def handover(self, controlled: bool, route_index: int) -> bool:
        """Change mid-episode who drives the ego (DAgger collection, harness.run.dagger).

        ``controlled=False`` hands the ego, where the harness left it and at its speed, to SUMO's
        driver model with the autopilot's guard (watching the route from ``route_index`` on);
        ``controlled=True`` takes it back where SUMO left it. Returns False, changing nothing,
        when SUMO cannot take the ego here (it is mapped to an edge off its route).
        """
        if controlled == self.controlled:
            return True
        assert self._route is not None, "handover needs an inserted ego"
        v = self.sim.vehicle
        if not controlled:
            edge = v.getRoadID(EGO_ID)
            if not edge or (not edge.startswith(":") and edge not in self._sumo_edges):
                return False
            self._keep_route()
            v.setSpeedMode(EGO_ID, SUMO_SPEED_MODE_DEFAULT)
            v.setLaneChangeMode(EGO_ID, SUMO_LANE_CHANGE_MODE_DEFAULT)
            v.setSpeedFactor(EGO_ID, self._sumo_speed_factor)
            v.setSpeed(EGO_ID, -1.0)
            self._guard_tracker = RouteTracker(self._route, index=int(route_index))
            self._autopilot_held = False
            self._avoid = None
            self.controlled = False
            return True
        v.setSpeed(EGO_ID, -1.0)  # release a guard hold
        self._autopilot_held = False
        self._guard_tracker = None
        self._ego = self._read_ego()
        self._set_moved_modes()
        self.controlled = True
        return True

    def _set_moved_modes(self) -> None:
        """SUMO settings for an ego the harness moves: no SUMO speed or lane-change decisions."""
        v = self.sim.vehicle
        v.setSpeedMode(EGO_ID, SUMO_SPEED_MODE_MOVED)
        v.setLaneChangeMode(EGO_ID, SUMO_LANE_CHANGE_MODE_OFF)
        v.setSpeedFactor(EGO_ID, SUMO_EGO_SPEED_FACTOR)

    def steer_noise(self, t: float) -> float:
        """[rad] steering disturbance of the control_loss scenario at time t (0 otherwise)."""
        return float(self.director.steer_noise(t)) if self.director is not None else 0.0

    def _continuation(self, last_edge: str) -> list[str]:
        """Edges beyond the route's end (straight on where possible), so the ego can drive past it."""
        out: list[str] = []
        edge = last_edge
        for _ in range(CONTINUATION_EDGES):
            succ: dict[str, str] = {}
            for i in range(self.sim.edge.getLaneNumber(edge)):
                for to_lane, *_r, direction, _len in self.sim.lane.getLinks(f"{edge}_{i}"):
                    to_edge = to_lane.rsplit("_", 1)[0]
                    if direction != "t" and to_edge in self._drive_set:
                        succ.setdefault(direction, to_edge)
            nxt = succ.get("s") or next(iter(sorted(succ.values())), "")
            if not nxt or nxt in out:
                break
            out.append(nxt)
            edge = nxt
        return out

    def _actor_vars(self) -> list[int]:
        c = self.sim.constants
        return [c.VAR_POSITION, c.VAR_ANGLE, c.VAR_SPEED, c.VAR_LENGTH, c.VAR_WIDTH]

    def _move_ego(self, s: EgoState) -> None:
        fx, fy = front_from_centre(s.x, s.y, s.yaw, s.length)
        self.sim.vehicle.moveToXY(EGO_ID, "", -1, fx, fy, sumo_angle_from_yaw(s.yaw), keepRoute=2,
                                  matchThreshold=SUMO_MOVE_MATCH_RADIUS_M)

    def apply_ego(self, s: EgoState) -> None:
        """Place the controlled ego for the next step (SPEC §6)."""
        self._ego = s
        self._move_ego(s)

    def _read_ego(self) -> EgoState:
        v = self.sim.vehicle
        fx, fy = v.getPosition(EGO_ID)
        yaw = yaw_from_sumo_angle(v.getAngle(EGO_ID))
        cx, cy = centre_from_front(fx, fy, yaw, 4.9)
        return EgoState(cx, cy, yaw, v.getSpeed(EGO_ID))

    def _keep_route(self) -> None:
        """Keep the ego's SUMO route = the rest of our route, so junction foes see it (SPEC §6)."""
        assert self._route is not None
        edge = self.sim.vehicle.getRoadID(EGO_ID)
        if not edge or edge.startswith(":") or edge not in self._sumo_edges:
            return
        k = self._sumo_edges.index(edge)
        want = tuple(self._sumo_edges[k:])
        if tuple(self.sim.vehicle.getRoute(EGO_ID))[self.sim.vehicle.getRouteIndex(EGO_ID):] != want:
            try:
                self.sim.vehicle.setRoute(EGO_ID, list(want))
            except self.sim.TraCIException:
                pass

    # ------------------------------------------------------------------ stepping
    def step(self) -> None:
        self.sim.simulationStep()
        self.traffic.replenish()
        if self.director is not None and self._ego is not None:
            self.director.update(self.time, self._ego)
        if self._route is not None and EGO_ID in self.sim.simulation.getArrivedIDList():
            raise RuntimeError("the ego left the network at the end of its SUMO route (a dead end after the route)")
        if self._route is not None and self.controlled:
            self.sim.vehicle.setPreviousSpeed(EGO_ID, max(self._ego.speed, 0.0) if self._ego else 0.0)
            self._keep_route()

    def step_n(self, n: int) -> None:
        for _ in range(n):
            self.step()

    @property
    def time(self) -> float:
        """[s] since the ego was inserted."""
        return self.sim.simulation.getTime() - self._t0

    def ego_present(self) -> bool:
        return EGO_ID in self.sim.vehicle.getIDList()

    # ------------------------------------------------------------------ snapshot
    def snapshot(self) -> Snapshot:
        sim = self.sim
        ego = self._ego if self.controlled else self._read_ego()
        assert ego is not None
        if not self.controlled:
            self._ego = ego
        lane = sim.vehicle.getLaneID(EGO_ID)
        link = self._link_ahead(lane)
        res = sim.vehicle.getContextSubscriptionResults(EGO_ID)
        persons = self.traffic.persons | self.scenario_persons
        movers = self.traffic.vehicles | self.scenario_vehicles
        veh = [(k, r) for k, r in res.items() if k in movers and k not in self.static_ids]
        ped = [(k, r) for k, r in res.items() if k in persons]
        obs = [(k, r) for k, r in res.items() if k in self.static_ids]
        tls_states = {t: sim.trafficlight.getRedYellowGreenState(t) for t in self._tls_ids}
        collisions = []
        for c in sim.simulation.getCollisions():
            other = c.victim if c.collider == EGO_ID else (c.collider if c.victim == EGO_ID else "")
            if other and self._may_touch_ego(ego, res.get(other)):
                collisions.append((other, "pedestrian" if other in persons else "vehicle"))
        snap = Snapshot(
            t=self.time, ego=ego, ego_lane=lane, link_ahead=link,
            vehicles=self._boxes(veh), pedestrians=self._pedestrians(ped), obstacles=self._obstacles(obs),
            tls_states=tls_states, sumo_collisions=tuple(collisions),
        )
        if not self.controlled:
            self._guard_autopilot(snap)
        return snap

    def _guard_autopilot(self, snap: Snapshot) -> None:
        """Hold the autopilot ego for hazards SUMO's driver model does not perceive."""
        crossers = {v for v in self.scenario_vehicles if v.startswith(CROSSING_SCENARIO_PREFIXES)}
        scripted = self.scenario_persons | crossers
        path = None
        if self._guard_tracker is not None:
            self._guard_tracker.update(snap.ego)
            i = self._guard_tracker.index
            path = self._guard_tracker.route.points[i: i + GUARD_PATH_M + 1]  # [P, 2] the route ahead [m]
        self._avoid_obstacle(snap, path)
        hazard = autopilot_hazard(snap.ego, snap.pedestrians, scripted, snap.obstacles, snap.vehicles, path,
                                  self._crossings_near(snap.ego) if len(snap.pedestrians) else (),
                                  in_junction=snap.ego_lane.startswith(":"),
                                  junction_end_m=self._junction_end(snap.link_ahead))
        if hazard != self._autopilot_held:
            self.sim.vehicle.setSpeed(EGO_ID, 0.0 if hazard else -1.0)
            self._autopilot_held = hazard

    def _junction_end(self, link: LinkAhead | None) -> float | None:
        """[m] from the ego's front bumper to the far end of the link's internal lane (None without a link)."""
        if link is None:
            return None
        if link.via_lane and link.via_lane not in self._lane_len:
            self._lane_len[link.via_lane] = self.sim.lane.getLength(link.via_lane)
        return link.dist + self._lane_len.get(link.via_lane, 0.0)

    def _crossings_near(self, ego: EgoState) -> list[tuple[np.ndarray, float]]:
        """(centreline float [K, 2] [m], width [m]) of the pedestrian crossings within GUARD_PATH_M of the ego."""
        if self._crossings is None:
            self._crossings = []
            for e in self.sim.edge.getIDList():
                if CROSSING_EDGE.match(e):
                    lane = f"{e}_0"
                    shape = np.asarray(self.sim.lane.getShape(lane), dtype=np.float64)  # [K, 2]
                    if len(shape) >= 2:
                        self._crossings.append((shape, float(self.sim.lane.getWidth(lane))))
        xy = np.array([ego.x, ego.y])
        return [c for c in self._crossings if np.linalg.norm(c[0] - xy, axis=1).min() < GUARD_PATH_M]

    def _avoid_obstacle(self, snap: Snapshot, path: np.ndarray | None) -> None:
        """Send the autopilot ego round a static obstacle in its lane that SUMO does not see.

        Scenario obstacles are boxes only (SUMO's driver model never sees them), so where one lies in the
        corridor of the ego's lane within AVOID_AHEAD_M and the corridor of a neighbouring lane is free,
        ask SUMO to change to that lane (left first: cars park on the right), and keep asking until the
        obstacle is behind the ego. Without a free lane the guard holds the ego, as before.
        """
        obs, ego, lane = snap.obstacles, snap.ego, snap.ego_lane
        if not len(obs) or not lane or lane.startswith(":"):
            if not len(obs):
                self._avoid = None
            return
        edge, idx = lane.rsplit("_", 1)
        if self._avoid is not None:
            if self._avoid[0] == edge and self._obstacle_not_passed(ego, obs):
                self.sim.vehicle.changeLane(EGO_ID, self._avoid[1], AVOID_HOLD_S)
                return
            self._avoid = None
        ahead = max(AVOID_AHEAD_M, AVOID_MIN_AHEAD_M + max(ego.speed, 0.0) ** 2 / 8.0)  # [m]
        if not obstacles_in_path(ego, obs, path, ahead).any():
            return
        for cand in (int(idx) + 1, int(idx) - 1):
            beside = self._on_lane(ego, edge, cand)
            if beside is not None and not obstacles_in_path(beside, obs, path, ahead).any():
                self._avoid = (edge, cand)
                self.sim.vehicle.changeLane(EGO_ID, cand, AVOID_HOLD_S)
                return

    def _obstacle_not_passed(self, ego: EgoState, obs: Boxes) -> bool:
        """Some obstacle's front is not yet AVOID_PAST_M behind the ego's rear (along the ego's heading)."""
        rel = world_to_ego(obs.xy, ego.x, ego.y, ego.yaw)  # [N, 2] [m]
        along, lateral = rel[:, 0], np.abs(rel[:, 1])  # [N] each
        near = lateral < 0.5 * ego.width + 0.5 * obs.width + 3.5  # one lane width beyond touching
        return bool((near & (along + 0.5 * obs.length > -0.5 * ego.length - AVOID_PAST_M)
                     & (along < AVOID_AHEAD_M)).any())

    def _on_lane(self, ego: EgoState, edge: str, index: int) -> EgoState | None:
        """The ego moved sideways onto lane ``index`` of ``edge`` (its centreline's nearest point), None where
        that lane does not exist or cars may not drive it."""
        if not 0 <= index < self.sim.edge.getLaneNumber(edge):
            return None
        lane = f"{edge}_{index}"
        allowed = self.sim.lane.getAllowed(lane)
        if (allowed and "passenger" not in allowed) or "passenger" in self.sim.lane.getDisallowed(lane):
            return None
        shape = np.asarray(self.sim.lane.getShape(lane), dtype=np.float64)  # [K, 2]
        if len(shape) < 2:
            return None
        foot = nearest_point_on_polyline(np.array([ego.x, ego.y]), shape)  # [2]
        return EgoState(float(foot[0]), float(foot[1]), ego.yaw, ego.speed)

    def _may_touch_ego(self, ego: EgoState, r: dict[int, Any] | None) -> bool:
        """False when SUMO reports an ego collision with an actor too far away to touch the ego.

        After the moved ego is placed through a car on its lane, SUMO keeps that car as the
        ego's leader (the lane's vehicle order is not updated by moveToXY), so with
        ``--collision.action warn`` it reports the same "collision" every step until the ego
        leaves the lane, tens of metres later. An actor outside the subscription radius (no
        geometry here) is kept.
        """
        if r is None:
            return True
        c = self.sim.constants
        length = r.get(c.VAR_LENGTH, SUMO_PED_LENGTH_M)
        width = r.get(c.VAR_WIDTH, SUMO_PED_WIDTH_M)
        yaw = yaw_from_sumo_angle(r[c.VAR_ANGLE])
        fx, fy = r[c.VAR_POSITION]
        x, y = centre_from_front(fx, fy, yaw, length)
        reach = 0.5 * (math.hypot(ego.length, ego.width) + math.hypot(length, width)) + SUMO_COLLISION_SLACK_M
        return math.hypot(x - ego.x, y - ego.y) <= reach

    def _pedestrians(self, items: list[tuple[str, dict[int, Any]]]) -> Boxes:
        """Pedestrian boxes; a scripted crosser (moved with moveToXY, so SUMO reports speed 0) gets the
        scenario director's walking speed."""
        boxes = self._boxes(items)
        walking = self.director.walking_speeds() if self.director is not None else {}
        if not walking or not any(pid in walking for pid in boxes.ids):
            return boxes
        speed = np.array([walking.get(pid, v) for pid, v in zip(boxes.ids, boxes.speed)], dtype=np.float64)
        return Boxes(boxes.ids, boxes.xy, boxes.yaw, boxes.length, boxes.width, speed)

    def _obstacles(self, items: list[tuple[str, dict[int, Any]]]) -> Boxes:
        boxes = self._boxes(items)
        if self.director is None:
            return boxes
        extra = self.director.obstacles()
        if not len(extra):
            return boxes
        return Boxes(boxes.ids + extra.ids, np.vstack([boxes.xy, extra.xy]), np.concatenate([boxes.yaw, extra.yaw]),
                     np.concatenate([boxes.length, extra.length]), np.concatenate([boxes.width, extra.width]),
                     np.concatenate([boxes.speed, extra.speed]))

    def _link_ahead(self, lane: str) -> LinkAhead | None:
        if not lane or lane.startswith(":"):
            return None
        links = self.sim.vehicle.getNextLinks(EGO_ID)
        if not links:
            return None
        # libsumo: (to lane, has priority, is open, has foe, via lane, state, direction, length)
        _to, _prio, _open, _foe, via, state, _dir, _len = links[0]
        if lane not in self._lane_len:
            self._lane_len[lane] = self.sim.lane.getLength(lane)
        dist = self._lane_len[lane] - self.sim.vehicle.getLanePosition(EGO_ID)
        return LinkAhead(lane, via, state, self.via_tls.get(via, ""), float(dist))

    def _boxes(self, items: list[tuple[str, dict[int, Any]]]) -> Boxes:
        if not items:
            return Boxes.empty()
        c = self.sim.constants
        n = len(items)
        xy = np.empty((n, 2))
        yaw = np.empty(n)
        length = np.empty(n)
        width = np.empty(n)
        speed = np.empty(n)
        for i, (_k, r) in enumerate(items):
            yaw[i] = yaw_from_sumo_angle(r[c.VAR_ANGLE])
            # persons report length/width per type, not per person: use SUMO's pedestrian defaults
            length[i] = r.get(c.VAR_LENGTH, SUMO_PED_LENGTH_M)
            width[i] = r.get(c.VAR_WIDTH, SUMO_PED_WIDTH_M)
            fx, fy = r[c.VAR_POSITION]
            xy[i] = centre_from_front(fx, fy, yaw[i], length[i])
            speed[i] = r[c.VAR_SPEED]
        return Boxes(tuple(k for k, _ in items), xy, yaw, length, width, speed)

    def background_positions(self) -> dict[str, tuple[float, float]]:
        """Every background vehicle's and pedestrian's SUMO position [m] (front bumper for vehicles), by id.

        Diagnostics for common random numbers (benchmarks/common_random_numbers.py): one libsumo call per
        actor, so not for every tick."""
        out: dict[str, tuple[float, float]] = {}
        for vid in sorted(self.traffic.vehicles):
            try:
                x, y = self.sim.vehicle.getPosition(vid)
            except self.sim.TraCIException:
                continue
            out[vid] = (float(x), float(y))
        for pid in sorted(self.traffic.persons):
            try:
                x, y = self.sim.person.getPosition(pid)
            except self.sim.TraCIException:
                continue
            out[pid] = (float(x), float(y))
        return out

    # ------------------------------------------------------------------ misc
    def sumo_version(self) -> str:
        return str(self.sim.getVersion()[1])

    def close(self) -> None:
        if self.sim.simulation.isLoaded():
            self.sim.close()
