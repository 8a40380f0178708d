"""``.net.xml`` (+ ``.poly.xml``) -> :class:`harness.sense.static_map.StaticMap`, through sumolib.

sumolib only (a pure-Python XML reader), never libsumo, so the map can be built in any
process (the planner, the data loader) without a running simulation.

Stop lines. For every normal lane that allows passenger cars, the connections out of it
(to lanes that allow passenger cars) decide:

- ``kind="tls"`` when a connection is controlled by a traffic light (``tl`` attribute:
  junctions of type ``traffic_light*``); ``tls_id`` is that light and ``link_indices``
  the sorted ``linkIndex`` values of the lane's connections, i.e. the characters of
  ``getRedYellowGreenState(tls_id)`` that belong to this lane.
- ``kind="stop"`` when a connection has state ``s`` (``priority_stop``) or ``w``
  (``allway_stop``). SUMO's own junction logic writes those states: at a
  ``priority_stop`` junction only the minor approaches get ``s`` (the major ones get
  ``M``/``m``), so reading the state, rather than guessing from edge priorities, gives
  exactly the approaches where SUMO's drivers stop.
- otherwise the lane gets no stop line.

The line lies across the lane at the end of its shape (the stop position of SUMO's own
vehicles), ``a`` on the lane's left edge, ``b`` on its right edge.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
import sumolib

from harness.sense.static_map import LaneGeom, StaticMap, StaticPolygon, StopLine

DRIVABLE_VCLASS = "passenger"  # a lane is drivable when it allows this SUMO vClass
WALKABLE_VCLASS = "pedestrian"  # ... and walkable when it allows this one
STOP_STATES = "sw"  # SUMO link states of stop-sign links (priority_stop / allway_stop)

_FileKey = tuple[str, int]  # (resolved path, mtime [ns])


def load_static_map(net_path: Path, poly_path: Path | None = None) -> StaticMap:
    """Read a network (and optionally its polygons) into a frozen :class:`StaticMap`.

    Cached per (resolved path, modification time) of both files; the arrays of the
    returned map are read-only because the object is shared between callers.
    """
    net_key = _file_key(Path(net_path))
    poly_key = _file_key(Path(poly_path)) if poly_path is not None else None
    return _load_cached(net_key, poly_key)


def _file_key(path: Path) -> _FileKey:
    if not path.is_file():
        raise FileNotFoundError(f"network file not found: {path}")
    resolved = path.resolve()
    return str(resolved), resolved.stat().st_mtime_ns


@functools.lru_cache(maxsize=8)
def _load_cached(net_key: _FileKey, poly_key: _FileKey | None) -> StaticMap:
    net = sumolib.net.readNet(net_key[0], withInternal=True, withPedestrianConnections=True)
    xmin, ymin, xmax, ymax = (float(v) for v in net.getBoundary())
    return StaticMap(
        net_path=net_key[0],
        lanes=tuple(_lanes(net)),
        junctions=tuple(_junctions(net)),
        stop_lines=tuple(_stop_lines(net)),
        polygons=tuple(_polygons(poly_key[0])) if poly_key is not None else (),
        bounds=(xmin, ymin, xmax, ymax),
    )


def _frozen(points: object) -> np.ndarray:
    """Sequence of (x, y[, z]) -> read-only float64 [P, 2] [m]."""
    arr = np.asarray(points, dtype=np.float64)[:, :2].copy()
    arr.setflags(write=False)
    return arr


def _lanes(net: sumolib.net.Net) -> list[LaneGeom]:
    out: list[LaneGeom] = []
    for edge in net.getEdges(withInternal=True):
        function = edge.getFunction() or "normal"
        for lane in edge.getLanes():
            out.append(
                LaneGeom(
                    id=lane.getID(),
                    edge_id=edge.getID(),
                    index=lane.getIndex(),
                    shape=_frozen(lane.getShape()),
                    width=float(lane.getWidth()),
                    speed=float(lane.getSpeed()),
                    function=function,
                    drivable=bool(lane.allows(DRIVABLE_VCLASS)),
                    walkable=bool(lane.allows(WALKABLE_VCLASS)),
                )
            )
    return out


def _junctions(net: sumolib.net.Net) -> list[np.ndarray]:
    """Outlines of the network's junctions (sumolib skips SUMO's internal junctions)."""
    return [_frozen(node.getShape()) for node in net.getNodes() if len(node.getShape()) >= 3]


def _stop_lines(net: sumolib.net.Net) -> list[StopLine]:
    out: list[StopLine] = []
    for edge in net.getEdges(withInternal=False):
        if edge.getFunction():  # crossings / walking areas are not approaches
            continue
        for lane in edge.getLanes():
            if not lane.allows(DRIVABLE_VCLASS):
                continue
            conns = [c for c in lane.getOutgoing() if c.getToLane().allows(DRIVABLE_VCLASS)]
            line = _stop_line(lane, conns)
            if line is not None:
                out.append(line)
    return out


def _stop_line(lane: sumolib.net.lane.Lane, conns: list) -> StopLine | None:
    tls_conns = [c for c in conns if c.getTLSID()]
    if tls_conns:
        kind, tls_id = "tls", str(tls_conns[0].getTLSID())
        indices = tuple(sorted({int(c.getTLLinkIndex()) for c in tls_conns if c.getTLSID() == tls_id}))
        indices = tuple(i for i in indices if i >= 0)
    elif any(c.getState() in STOP_STATES for c in conns):
        kind, tls_id, indices = "stop", "", ()
    else:
        return None
    a, b = _across_end(np.asarray(lane.getShape(), dtype=np.float64)[:, :2], float(lane.getWidth()))
    return StopLine(lane_id=lane.getID(), a=a, b=b, kind=kind, tls_id=tls_id, link_indices=indices)


def _across_end(shape: np.ndarray, width: float) -> tuple[np.ndarray, np.ndarray]:
    """Left and right ends [2] [m] of a segment across a lane (shape [P, 2]) at its end."""
    d = shape[-1] - shape[-2]  # [2] last segment, driving direction
    d = d / max(float(np.linalg.norm(d)), 1e-9)
    left = np.array([-d[1], d[0]])  # [2] unit normal to the left
    a = shape[-1] + 0.5 * width * left
    b = shape[-1] - 0.5 * width * left
    a.setflags(write=False)
    b.setflags(write=False)
    return a, b


def _polygons(poly_path: str) -> list[StaticPolygon]:
    out: list[StaticPolygon] = []
    for poly in sumolib.shapes.polygon.read(poly_path):
        if str(poly.geo).lower() in ("1", "true"):
            raise ValueError(
                f"{poly_path}: polygon {poly.id!r} uses geo coordinates (geo=1); "
                "convert it to network coordinates with polyconvert"
            )
        out.append(StaticPolygon(id=str(poly.id), kind=str(poly.type or ""), shape=_frozen(poly.shape)))
    return out
