"""Background vehicles and pedestrians, kept alive at a target count (seeded)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

BG_VEHICLE_PREFIX = "bg_v"
BG_PERSON_PREFIX = "bg_p"
MIN_TRIP_EDGES = 3  # background vehicle trips shorter than this are redrawn


@dataclass
class BackgroundTraffic:
    """Seeded random trips over the network's drivable edges and sidewalks.

    ``sim`` is the libsumo module (passed in so that only the adapter imports it).
    """

    sim: Any
    rng: np.random.Generator
    drive_edges: list[str]  # edges with a passenger lane
    walk_edges: list[str]  # edges with a pedestrian lane (sidewalks)
    n_vehicles: int
    n_pedestrians: int
    vehicles: set[str] = field(default_factory=set)
    persons: set[str] = field(default_factory=set)
    _next_id: int = 0

    def _new_id(self, prefix: str) -> str:
        self._next_id += 1
        return f"{prefix}{self._next_id}"

    def _add_vehicle(self, depart_pos: str) -> None:
        for _ in range(10):
            a, b = self.rng.choice(len(self.drive_edges), size=2, replace=False)
            stage = self.sim.simulation.findRoute(self.drive_edges[a], self.drive_edges[b], vType="bg_car")
            if len(stage.edges) >= MIN_TRIP_EDGES:
                break
        else:
            return
        vid = self._new_id(BG_VEHICLE_PREFIX)
        self.sim.route.add(f"r_{vid}", list(stage.edges))
        self.sim.vehicle.add(vid, f"r_{vid}", typeID="bg_car", departPos=depart_pos, departLane="best",
                             departSpeed="max" if depart_pos == "random" else "0")
        self.vehicles.add(vid)

    def _add_person(self) -> None:
        for _ in range(10):
            a, b = self.rng.choice(len(self.walk_edges), size=2, replace=False)
            stages = self.sim.simulation.findIntermodalRoute(self.walk_edges[a], self.walk_edges[b], modes="")
            if stages and len(stages[0].edges) >= 2:
                break
        else:
            return
        pid = self._new_id(BG_PERSON_PREFIX)
        edge = self.walk_edges[a]
        length = self.sim.lane.getLength(f"{edge}_0")
        self.sim.person.add(pid, edge, float(self.rng.uniform(0.0, max(length - 0.1, 0.0))), depart=-3)
        self.sim.person.appendWalkingStage(pid, list(stages[0].edges), -1.0)
        self.persons.add(pid)

    def populate(self) -> None:
        """Insert the initial actors spread over the network."""
        if len(self.drive_edges) >= 2:
            for _ in range(self.n_vehicles):
                self._add_vehicle("random")
        if len(self.walk_edges) >= 2:
            for _ in range(self.n_pedestrians):
                self._add_person()

    def replenish(self) -> None:
        """Replace arrived actors (call once per tick, after simulationStep)."""
        for vid in self.sim.simulation.getArrivedIDList():
            self.vehicles.discard(vid)
        for pid in self.sim.simulation.getArrivedPersonIDList():
            self.persons.discard(pid)
        if len(self.drive_edges) >= 2:
            while len(self.vehicles) < self.n_vehicles:
                self._add_vehicle("base")
        if len(self.walk_edges) >= 2:
            while len(self.persons) < self.n_pedestrians:
                self._add_person()
