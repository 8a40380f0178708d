"""Resolve a suite's RouteSpec against its network into a Route (sumolib, no libsumo).

Edge paths are checked edge by edge; waypoints are snapped to the nearest drivable lane
and joined by the shortest passenger path (sumolib's Dijkstra over the SUMO network,
as CARLA interpolates sparse waypoints with its global route planner).
"""

from __future__ import annotations

import dataclasses
import functools
import warnings
from typing import Any

import numpy as np

from harness.geometry import resample_polyline
from harness.route import (
    COMMAND_LANE_FOLLOW,
    COMMAND_LEFT,
    COMMAND_RIGHT,
    COMMAND_STRAIGHT,
    ROUTE_POINT_SPACING_M,
    Route,
)
from harness.suite import RouteSpec, Suite, SuiteError

DEAD_END_TRIM_M = 5.0  # [m] a route ending at a dead end stops this short of the lane end (ego length)
COMMAND_HORIZON_M = 30.0  # [m] a junction command is shown this far before the junction
_DIRECTION_TO_COMMAND = {"l": COMMAND_LEFT, "L": COMMAND_LEFT, "t": COMMAND_LEFT,
                         "r": COMMAND_RIGHT, "R": COMMAND_RIGHT, "s": COMMAND_STRAIGHT}


@functools.lru_cache(maxsize=8)
def read_net(path: str) -> Any:
    """The sumolib network with internal lanes (cached per process)."""
    import sumolib

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "rtree not available": the brute-force fallback is fine
        return sumolib.net.readNet(path, withInternal=True)


def _drivable(lane: Any) -> bool:
    return bool(lane.allows("passenger"))


def _edges_from_waypoints(net: Any, suite: Suite, spec: RouteSpec) -> list[str]:
    edges: list[str] = []
    snapped = []
    for i, (x, y) in enumerate(spec.waypoints):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # "rtree not available", again on every call
            near = net.getNeighboringLanes(x, y, 10.0, includeJunctions=False)  # real lane shapes only
        cands = [(d, ln) for ln, d in near
                 if _drivable(ln) and not ln.getID().startswith(":")]  # snap to normal edges, not junction lanes
        if not cands:
            raise SuiteError(suite.path, "no drivable lane within 10 m", spec.id, f"waypoints[{i}]", [x, y])
        snapped.append(min(cands, key=lambda c: c[0])[1].getEdge())
    for i in range(len(snapped) - 1):
        a, b = snapped[i], snapped[i + 1]
        if a.getID() == b.getID():
            if not edges:
                edges.append(a.getID())
            continue
        path, _cost = net.getShortestPath(a, b, vClass="passenger")
        if not path:
            raise SuiteError(suite.path, "waypoints cannot be joined by a drivable path", spec.id,
                             f"waypoints[{i}..{i + 1}]", [list(spec.waypoints[i]), list(spec.waypoints[i + 1])])
        ids = [e.getID() for e in path]
        edges.extend(ids[1:] if edges and edges[-1] == ids[0] else ids)
    return edges


def _check_edges(net: Any, suite: Suite, spec: RouteSpec, edges: list[str]) -> list[Any]:
    objs = []
    for i, eid in enumerate(edges):
        if not net.hasEdge(eid):
            raise SuiteError(suite.path, "unknown edge in the network", spec.id, f"edges[{i}]", eid)
        e = net.getEdge(eid)
        if not any(_drivable(ln) for ln in e.getLanes()):
            raise SuiteError(suite.path, "edge has no lane for passenger cars", spec.id, f"edges[{i}]", eid)
        objs.append(e)
    for i in range(len(objs) - 1):
        if not [c for c in objs[i].getConnections(objs[i + 1]) if _drivable(c.getFromLane())]:
            raise SuiteError(suite.path, f"edge {edges[i]!r} is not connected to the next edge", spec.id,
                             f"edges[{i + 1}]", edges[i + 1])
    return objs


def _via_chain(net: Any, conn: Any) -> list[Any]:
    """The internal lanes of a connection, in order (left turns may have two).

    SUMO writes an internal lane's onward connection with the final target lane as ``to``
    and the next internal lane, if any, as ``via``.
    """
    chain = []
    via_id = conn.getViaLaneID()
    target = conn.getToLane().getID()
    while via_id:
        lane = net.getLane(via_id)
        chain.append(lane)
        via_id = ""
        for c in lane.getOutgoing():
            if c.getToLane().getID() == target:
                via_id = c.getViaLaneID() or ""
                break
    return chain


def _pick_connections(edges: list[Any]) -> list[Any]:
    """One connection per consecutive edge pair, chosen backwards to avoid lane changes."""
    conns: list[Any] = [None] * (len(edges) - 1)
    want: int | None = None  # lane index wanted at the end of edges[i + 1]
    for i in range(len(edges) - 2, -1, -1):
        cands = [c for c in edges[i].getConnections(edges[i + 1]) if _drivable(c.getFromLane())]
        if want is None:
            best = min(cands, key=lambda c: (c.getToLane().getIndex(), c.getFromLane().getIndex()))
        else:
            best = min(cands, key=lambda c: (abs(c.getToLane().getIndex() - want), c.getFromLane().getIndex()))
        conns[i] = best
        want = best.getFromLane().getIndex()
    return conns


def _blend(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Polyline that starts on lane shape a and ends on b (a lane change over the middle)."""
    ra, rb = resample_polyline(a, 1.0), resample_polyline(b, 1.0)
    n = min(len(ra), len(rb))
    w = np.clip((np.linspace(0.0, 1.0, n) - 0.2) / 0.6, 0.0, 1.0)[:, None]  # [n, 1]
    return (1.0 - w) * ra[:n] + w * rb[:n]


def resolve_route(suite: Suite, spec: RouteSpec) -> Route:
    """RouteSpec -> Route with 1 m points, lanes and commands; SuiteError on bad input."""
    net = read_net(str(suite.network))
    edge_ids = list(spec.edges) if spec.edges else _edges_from_waypoints(net, suite, spec)
    edges = _check_edges(net, suite, spec, edge_ids)
    conns = _pick_connections(edges) if len(edges) > 1 else []
    pieces: list[tuple[str, np.ndarray, int]] = []  # (lane id, shape [P, 2], command)
    for i, edge in enumerate(edges):
        start: Any
        start = conns[i - 1].getToLane() if i > 0 else (conns[0].getFromLane() if conns else None)
        end = conns[i].getFromLane() if i < len(conns) else start
        if start is None:
            start = end = min((ln for ln in edge.getLanes() if _drivable(ln)), key=lambda ln: ln.getIndex())
        shape = np.asarray(start.getShape(), dtype=np.float64)
        if end.getID() != start.getID():
            shape = _blend(shape, np.asarray(end.getShape(), dtype=np.float64))
        cmd = COMMAND_LANE_FOLLOW
        if i < len(conns):
            choices = {c.getToLane().getEdge().getID() for cs in edge.getOutgoing().values()
                       for c in cs if c.getDirection() != "t" and _drivable(c.getToLane())}
            if len(choices) >= 2:
                cmd = _DIRECTION_TO_COMMAND.get(conns[i].getDirection(), COMMAND_STRAIGHT)
        pieces.append((end.getID(), shape, cmd))
        if i < len(conns):
            for via in _via_chain(net, conns[i]):
                pieces.append((via.getID(), np.asarray(via.getShape(), dtype=np.float64), cmd))
    route = _assemble(spec, tuple(edge_ids), pieces)
    if _dead_end(edges[-1]):
        route = _trim_end(route, DEAD_END_TRIM_M)
    return route


def _dead_end(edge: Any) -> bool:
    """No drivable way on from this edge (the ego would leave the network at its end)."""
    return not any(_drivable(c.getToLane()) and c.getDirection() != "t"
                   for cs in edge.getOutgoing().values() for c in cs)


def _trim_end(route: Route, metres: float) -> Route:
    """The route without its last ``metres``: on a dead end the ego's centre can't reach the lane end."""
    keep = max(len(route.points) - int(round(metres / ROUTE_POINT_SPACING_M)), 2)
    return dataclasses.replace(route, points=route.points[:keep], commands=route.commands[:keep],
                               lane_of_point=route.lane_of_point[:keep])


def _assemble(spec: RouteSpec, edge_ids: tuple[str, ...], pieces: list[tuple[str, np.ndarray, int]]) -> Route:
    lanes = tuple(p[0] for p in pieces)
    raw_pts: list[np.ndarray] = []  # float [P, 2] per piece
    raw_lane: list[np.ndarray] = []  # int32 [P]
    raw_cmd: list[np.ndarray] = []  # int8 [P]
    for k, (_lane, shape, cmd) in enumerate(pieces):
        pts = resample_polyline(shape, 0.25)
        if raw_pts and np.linalg.norm(raw_pts[-1][-1] - pts[0]) < 1e-6:
            pts = pts[1:]
        raw_pts.append(pts)
        raw_lane.append(np.full(len(pts), k, dtype=np.int32))
        raw_cmd.append(np.full(len(pts), cmd, dtype=np.int8))
    dense = np.concatenate(raw_pts)  # [Q, 2]
    lane_idx = np.concatenate(raw_lane)  # [Q]
    cmd_dense = np.concatenate(raw_cmd)  # [Q]
    s_dense = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(dense, axis=0), axis=1))])  # [Q]
    points = resample_polyline(dense, ROUTE_POINT_SPACING_M)  # [M, 2]
    s_pts = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])  # [M]
    j = np.clip(np.searchsorted(s_dense, s_pts), 0, len(dense) - 1)
    lane_of_point = lane_idx[j].astype(np.int32)
    commands = _point_commands(s_pts, s_dense, lane_idx, cmd_dense, lanes)
    return Route(spec.id, spec.index, edge_ids, lanes, points, commands, lane_of_point)


def _point_commands(s_pts: np.ndarray, s_dense: np.ndarray, lane_idx: np.ndarray, cmd_dense: np.ndarray,
                    lanes: tuple[str, ...]) -> np.ndarray:
    """Command per route point: the next junction's turn within COMMAND_HORIZON_M, else lane-follow."""
    internal = np.array([lanes[k].startswith(":") for k in lane_idx])  # [Q]
    # arc length of the next junction entry at or after each dense point
    entry = np.where(internal & ~np.concatenate([[False], internal[:-1]]))[0]  # dense indices of junction entries
    out = np.zeros(len(s_pts), dtype=np.int8)
    for e in entry:
        s_e = s_dense[e]
        s_exit = s_dense[e:][~internal[e:]][0] if (~internal[e:]).any() else s_dense[-1]
        mask = (s_pts >= s_e - COMMAND_HORIZON_M) & (s_pts <= s_exit)
        out[mask & (out == 0)] = cmd_dense[e]
    return out
