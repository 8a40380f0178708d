"""The network's static geometry as plain arrays, world frame (pure data, no SUMO).

Built once per network by ``harness.sumo.netmap.load_static_map`` from the ``.net.xml``
(and ``.poly.xml`` if present); consumed by the BEV renderer and the infraction criteria.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class LaneGeom:
    id: str  # SUMO lane id
    edge_id: str  # SUMO edge id (internal edges start with ':')
    index: int  # lane index on its edge (0 = rightmost)
    shape: np.ndarray  # float64 [P, 2] centreline [m], in driving direction
    width: float  # [m]
    speed: float  # [m/s] lane speed limit
    function: str  # "normal" | "internal" | "crossing" | "walkingarea"
    drivable: bool  # allows passenger vehicles
    walkable: bool  # allows pedestrians (sidewalks, crossings, walking areas)


@dataclass(frozen=True)
class StopLine:
    """The end of an incoming lane at a junction: where the ego must stop."""

    lane_id: str  # incoming SUMO lane id
    a: np.ndarray  # float64 [2] left end of the line [m]
    b: np.ndarray  # float64 [2] right end of the line [m]
    kind: str  # "tls" | "stop" (priority_stop / allway_stop)
    tls_id: str  # "" for stop signs
    link_indices: tuple[int, ...]  # indices into the tls state string of this lane's links


@dataclass(frozen=True)
class StaticPolygon:
    id: str
    kind: str  # the .poly.xml ``type`` (e.g. "building", "pole")
    shape: np.ndarray  # float64 [P, 2] closed outline [m]


@dataclass(frozen=True)
class StaticMap:
    net_path: str
    lanes: tuple[LaneGeom, ...]
    junctions: tuple[np.ndarray, ...]  # float64 [P, 2] junction outlines [m]
    stop_lines: tuple[StopLine, ...]
    polygons: tuple[StaticPolygon, ...]  # layout obstacles from .poly.xml
    bounds: tuple[float, float, float, float]  # (xmin, ymin, xmax, ymax) [m]

    def lane(self, lane_id: str) -> LaneGeom:
        for lane in self.lanes:
            if lane.id == lane_id:
                return lane
        raise KeyError(lane_id)
