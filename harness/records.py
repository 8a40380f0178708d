"""Frozen per-tick records: what the SUMO adapter hands to the rest of the harness.

Everything here is in *our* world frame (see docs/coordinate_frames.md):
x east, y north [m] in the network's coordinates, positions at the geometric centre
of an actor, yaw counter-clockwise from +x [rad]. SUMO's front-bumper positions and
compass degrees never leave ``harness/sumo/``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

EGO_LENGTH_M = 4.9  # [m] SPEC §6
EGO_WIDTH_M = 2.1  # [m] SPEC §6


@dataclass(frozen=True)
class EgoState:
    """Ego pose and speed at the geometric centre, world frame."""

    x: float  # [m]
    y: float  # [m]
    yaw: float  # [rad] CCW from +x
    speed: float  # [m/s] signed along the heading
    length: float = EGO_LENGTH_M  # [m]
    width: float = EGO_WIDTH_M  # [m]


@dataclass(frozen=True)
class Boxes:
    """N oriented boxes (vehicles, pedestrians or static obstacles), world frame."""

    ids: tuple[str, ...]  # [N] SUMO ids
    xy: np.ndarray  # float64 [N, 2] centre [m]
    yaw: np.ndarray  # float64 [N] [rad]
    length: np.ndarray  # float64 [N] [m] along the heading
    width: np.ndarray  # float64 [N] [m]
    speed: np.ndarray  # float64 [N] [m/s]

    def __len__(self) -> int:
        return len(self.ids)

    @staticmethod
    def empty() -> Boxes:
        z = np.zeros(0, dtype=np.float64)
        return Boxes((), np.zeros((0, 2), dtype=np.float64), z, z, z, z)


@dataclass(frozen=True)
class LinkAhead:
    """The junction link the ego will take out of its current (non-internal) lane."""

    from_lane: str  # SUMO lane id the ego is on
    via_lane: str  # SUMO internal lane id of the link ("" if none)
    state: str  # SUMO link state char: r R y Y g G s w o O m M = ...
    tls_id: str  # controlling traffic light id, "" if unsignalized
    dist: float  # [m] from the ego's front bumper to the stop line (end of from_lane)


@dataclass(frozen=True)
class Snapshot:
    """Everything one tick of the simulation tells the harness."""

    t: float  # [s] sim time since the ego was inserted
    ego: EgoState
    ego_lane: str  # SUMO lane id the ego is mapped to, "" if none
    link_ahead: LinkAhead | None  # None while in a junction or with no junction ahead
    vehicles: Boxes  # moving/background vehicles within the sensing radius
    pedestrians: Boxes  # persons within the sensing radius
    obstacles: Boxes  # parked or static vehicles (layout collisions)
    tls_states: dict[str, str] = field(default_factory=dict)  # tls id -> RYG state string
    sumo_collisions: tuple[tuple[str, str], ...] = ()  # (other id, "vehicle"|"pedestrian")


@dataclass(frozen=True)
class InfractionEvent:
    """One counted infraction (after de-duplication)."""

    kind: str  # one of criteria.INFRACTION_KINDS
    t: float  # [s]
    x: float  # [m] world
    y: float  # [m] world
    actor_id: str = ""
    actor_type: str = ""  # "vehicle" | "pedestrian" | "static" | "polygon" | "traffic_light" | ...
    value: float = 1.0  # count (1) or metres for outside_route_lanes
