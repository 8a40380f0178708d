"""Background vehicles and pedestrians, kept alive at a target count, on common random numbers.

Common random numbers (issue 12): for one (suite, route, seed) every policy should meet the same world, so
nothing the ego does may shift the random draws of actors it never met. Each background actor therefore
lives in a numbered *slot* with its own random stream, ``actor_stream(seed, kind, slot)``, from which that
slot draws every trip it drives (origin, destination, start offset, speed factor), one after the other.
When the actor in slot i arrives (or is removed), slot i draws its next trip from its own stream: an ego
that delays one car changes when that slot respawns, never what any other slot does. Actor ids name their
slot and generation (``bg_v12.3``), so the same actor has the same id in two runs.

SUMO's own randomness is decoupled too (``World`` sets the options; measured in
``benchmarks/common_random_numbers.py``): speed factors of cars and pedestrians come from our streams (their
vTypes' deviation is 0, so SUMO's loading RNG, consumed in insertion order, draws nothing per actor); each lane
gets its own driving-dynamics RNG (``--thread-rngs``), so a car's dawdling depends only on what happened on its
lanes; and the pedestrians' random slow-downs, drawn from one shared generator, are off.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

BG_VEHICLE_PREFIX = "bg_v"
BG_PERSON_PREFIX = "bg_p"
MIN_TRIP_EDGES = 3  # background vehicle trips shorter than this are redrawn
TRIP_TRIES = 10  # draws per trip before the slot waits a tick

# streams: the second entropy word of ``actor_stream`` (never reuse one for another purpose)
STREAM_VEHICLES = 1
STREAM_PEDESTRIANS = 2
STREAM_SCENARIOS = 3

# background car speed factors: SUMO's passenger default normc(1.0, 0.1, 0.2, 2.0), drawn from our streams
SPEED_FACTOR_MEAN = 1.0
SPEED_FACTOR_DEV = 0.1
SPEED_FACTOR_MIN = 0.2
SPEED_FACTOR_MAX = 2.0


def actor_stream(seed: int, kind: int, slot: int) -> np.random.Generator:
    """The independent random stream of one actor slot (or of the scenarios: slot 0 of STREAM_SCENARIOS)."""
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence([int(seed), int(kind), int(slot)])))


def _speed_factor(rng: np.random.Generator) -> float:
    """SUMO's ``normc``: a normal draw, redrawn until inside [min, max]."""
    while True:
        f = float(rng.normal(SPEED_FACTOR_MEAN, SPEED_FACTOR_DEV))
        if SPEED_FACTOR_MIN <= f <= SPEED_FACTOR_MAX:
            return f


@dataclass
class _Slot:
    rng: np.random.Generator
    actor: str = ""  # the current actor's id, "" while empty
    generation: int = 0  # actors this slot has spawned


@dataclass
class BackgroundTraffic:
    """Seeded random trips over the network's drivable edges and sidewalks, one stream per actor slot.

    ``sim`` is the libsumo module (passed in so that only the adapter imports it). ``vehicles`` and
    ``persons`` are the ids alive now; removing an id from them (the world clearing the ego's start, a
    scenario making room) frees its slot, which respawns on the next ``replenish``.
    """

    sim: Any
    seed: int
    drive_edges: list[str]  # edges with a passenger lane
    walk_edges: list[str]  # edges with a pedestrian lane (sidewalks)
    n_vehicles: int
    n_pedestrians: int
    vehicles: set[str] = field(default_factory=set)
    persons: set[str] = field(default_factory=set)
    _vehicle_slots: list[_Slot] = field(default_factory=list)
    _person_slots: list[_Slot] = field(default_factory=list)

    def __post_init__(self) -> None:
        self._vehicle_slots = [_Slot(actor_stream(self.seed, STREAM_VEHICLES, i)) for i in range(self.n_vehicles)]
        self._person_slots = [_Slot(actor_stream(self.seed, STREAM_PEDESTRIANS, i)) for i in range(self.n_pedestrians)]

    @staticmethod
    def _next_id(prefix: str, index: int, slot: _Slot) -> str:
        slot.generation += 1
        return f"{prefix}{index}.{slot.generation}"

    def _add_vehicle(self, index: int, slot: _Slot, depart_pos: str) -> None:
        for _ in range(TRIP_TRIES):
            a, b = slot.rng.choice(len(self.drive_edges), size=2, replace=False)
            stage = self.sim.simulation.findRoute(self.drive_edges[a], self.drive_edges[b], vType="bg_car")
            if len(stage.edges) >= MIN_TRIP_EDGES:
                break
        else:
            return
        speed_factor = _speed_factor(slot.rng)
        vid = self._next_id(BG_VEHICLE_PREFIX, index, slot)
        self.sim.route.add(f"r_{vid}", list(stage.edges))
        self.sim.vehicle.add(vid, f"r_{vid}", typeID="bg_car", departPos=depart_pos, departLane="best",
                             departSpeed="max" if depart_pos == "random" else "0")
        self.sim.vehicle.setSpeedFactor(vid, speed_factor)
        slot.actor = vid
        self.vehicles.add(vid)

    def _add_person(self, index: int, slot: _Slot) -> None:
        for _ in range(TRIP_TRIES):
            a, b = slot.rng.choice(len(self.walk_edges), size=2, replace=False)
            stages = self.sim.simulation.findIntermodalRoute(self.walk_edges[a], self.walk_edges[b], modes="")
            if stages and len(stages[0].edges) >= 2:
                break
        else:
            return
        start = float(slot.rng.uniform(0.0, 1.0))  # share of the first edge's length
        speed_factor = _speed_factor(slot.rng)
        pid = self._next_id(BG_PERSON_PREFIX, index, slot)
        edge = self.walk_edges[a]
        length = self.sim.lane.getLength(f"{edge}_0")
        self.sim.person.add(pid, edge, start * max(length - 0.1, 0.0), depart=-3)
        self.sim.person.appendWalkingStage(pid, list(stages[0].edges), -1.0)
        self.sim.person.setSpeedFactor(pid, speed_factor)
        slot.actor = pid
        self.persons.add(pid)

    def populate(self) -> None:
        """Insert the initial actors spread over the network."""
        if len(self.drive_edges) >= 2:
            for i, slot in enumerate(self._vehicle_slots):
                self._add_vehicle(i, slot, "random")
        if len(self.walk_edges) >= 2:
            for i, slot in enumerate(self._person_slots):
                self._add_person(i, slot)

    def replenish(self) -> None:
        """Respawn the slots whose actor arrived or was removed (call once per tick, after simulationStep)."""
        for vid in self.sim.simulation.getArrivedIDList():
            self.vehicles.discard(vid)
        for pid in self.sim.simulation.getArrivedPersonIDList():
            self.persons.discard(pid)
        if len(self.drive_edges) >= 2 and len(self.vehicles) < self.n_vehicles:
            for i, slot in enumerate(self._vehicle_slots):
                if slot.actor not in self.vehicles:
                    self._add_vehicle(i, slot, "base")
        if len(self.walk_edges) >= 2 and len(self.persons) < self.n_pedestrians:
            for i, slot in enumerate(self._person_slots):
                if slot.actor not in self.persons:
                    self._add_person(i, slot)
