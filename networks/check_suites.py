#!/usr/bin/env python3
"""Check the bundled route suites against their built networks (sumolib + PyYAML only, no libsumo).

    .venv/bin/python networks/check_suites.py                 # every networks/*.yaml
    .venv/bin/python networks/check_suites.py networks/ci.yaml

Prints, per suite, each route's id, length, junctions passed by type, the stop signs the
route must stop at (link state s / w), turns and scenarios,
and exits non-zero if any route is disconnected, makes a U-turn, repeats an edge, is out of
its suite's length range, or has a scenario trigger that breaks the placement rules below.

Route length [m] = sum of the edge lengths + the junction-internal lanes driven between
consecutive edges (the ``via`` chain of ``edge.getConnections(next)[0]``).

Scenario placement rules (``at`` = metres along the route):

* every trigger >= 80 m from the start, >= 60 m before the end, triggers >= 100 m apart,
  and on a normal edge (not inside a junction);
* ``red_light_runner``: 40-60 m before entering a signalized junction;
* ``junction_crossing``: 40-60 m before entering an unsignalized junction (priority,
  priority_stop, allway_stop) that joins >= 3 roads;
* ``lead_brake``, ``ped_crossing``, ``parked_obstacle``, ``cut_in``: on a straight stretch
  (heading change < 5 deg from 10 m behind to 40 m ahead), >= 60 m after the previous
  junction (or the route start) and >= 60 m before the next one; ``cut_in`` also needs
  >= 2 vehicle lanes in the ego's direction;
* ``control_loss``: on a straight stretch or a gentle curve (< 15 deg over the same window),
  >= 30 m from either junction.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field
from functools import cache, lru_cache
from pathlib import Path

import sumolib
import yaml

from harness.suite import SCENARIO_TYPES

NETWORKS_DIR = Path(__file__).resolve().parent

START_MARGIN_M = 80.0  # [m] first trigger at least this far along the route
END_MARGIN_M = 60.0  # [m] last trigger at least this far before the end
TRIGGER_SPACING_M = 100.0  # [m] min. distance between two triggers
JUNCTION_LEAD_M = (40.0, 60.0)  # [m] red_light_runner / junction_crossing: before the junction entry
STRAIGHT_CLEAR_M = 60.0  # [m] straight-stretch scenarios: clear of junctions both ways
CONTROL_LOSS_CLEAR_M = 30.0  # [m]
STRAIGHT_WINDOW_M = (10.0, 40.0)  # [m] behind / ahead of the trigger that must be straight
STRAIGHT_MAX_TURN_DEG = 5.0
CONTROL_LOSS_MAX_TURN_DEG = 15.0  # control_loss may also fire on a gentle curve
SIGNALIZED = ("traffic_light",)
STOP_CONTROLLED = ("priority_stop", "allway_stop")
UNSIGNALIZED = ("priority", "priority_stop", "allway_stop")
STOP_STATES = ("s", "w")  # SUMO link states of stop signs (priority_stop / allway_stop)
STRAIGHT_TYPES = ("lead_brake", "ped_crossing", "parked_obstacle", "cut_in")

# Route-length ranges [m] per suite file (inclusive).
LENGTH_RANGES = {
    "town01_like.yaml": (686.0, 1130.0),
    "town05_like.yaml": (1018.0, 2101.0),
    "ci.yaml": (300.0, 500.0),
}
TRAIN_LENGTH_RANGE = (400.0, 1200.0)  # train_*.yaml


def length_range(suite_file: str | Path) -> tuple[float, float]:
    name = Path(suite_file).name
    if name in LENGTH_RANGES:
        return LENGTH_RANGES[name]
    if name.startswith("train_"):
        return TRAIN_LENGTH_RANGE
    raise KeyError(f"{name}: no route-length range defined in check_suites.LENGTH_RANGES")


@lru_cache(maxsize=16)
def load_net(path: str):
    return sumolib.net.readNet(path, withInternal=True)


def vehicle_lanes(edge) -> list:
    return [ln for ln in edge.getLanes() if ln.allows("passenger")]


def vehicle_lane_km(net) -> float:
    """Length of all vehicle lanes on normal edges [km] (junction-internal lanes excluded)."""
    total = 0.0
    for e in net.getEdges(withInternal=False):
        if e.getFunction() == "":
            total += e.getLength() * len(vehicle_lanes(e))
    return total / 1000.0


@dataclass
class Junction:
    node: str
    type: str
    roads: int  # number of neighbouring nodes (3 = T-junction, 4 = crossing, 2 = bend)
    entry: float  # [m] route position where the route enters the junction
    exit: float  # [m] route position where it leaves it
    direction: str  # SUMO connection dir: s, l, r, L, R, t
    state: str  # SUMO link state of the ego's connection: o (signal), s / w (stop sign), M, m, =


@dataclass
class RouteInfo:
    edges: list[str]
    length: float
    edge_start: list[float]  # [m] route position of each edge's start
    junctions: list[Junction]
    errors: list[str] = field(default_factory=list)

    def counts(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for j in self.junctions:
            out[j.type] = out.get(j.type, 0) + 1
        return out

    def stops(self) -> int:
        """Stop-controlled junctions where the route itself must stop (link state s / w)."""
        return sum(1 for j in self.junctions if j.state in STOP_STATES)

    def turns(self) -> tuple[int, int]:
        left = sum(1 for j in self.junctions if j.direction in ("l", "L"))
        right = sum(1 for j in self.junctions if j.direction in ("r", "R"))
        return left, right


def _node_roads(node) -> int:
    nbrs = {e.getFromNode().getID() for e in node.getIncoming()} | {e.getToNode().getID() for e in node.getOutgoing()}
    return len(nbrs)


def via_length(net, conn) -> float:
    """Length of the junction-internal lanes of a connection (the whole ``via`` chain) [m]."""
    total, via = 0.0, conn.getViaLaneID()
    seen = set()
    while via and via not in seen:
        seen.add(via)
        lane = net.getLane(via)
        total += lane.getLength()
        nxt = [c for c in lane.getOutgoing() if c.getToLane().getEdge() == conn.getTo()]
        via = nxt[0].getViaLaneID() if nxt else ""
    return total


def _is_reverse(a, b) -> bool:
    return a.getFromNode() == b.getToNode() and a.getToNode() == b.getFromNode()


def analyse_route(net, edge_ids: list[str]) -> RouteInfo:
    """Length, junctions and connectivity problems of an edge path."""
    errors: list[str] = []
    edges = []
    for eid in edge_ids:
        if not net.hasEdge(eid):
            errors.append(f"unknown edge {eid!r}")
            continue
        e = net.getEdge(eid)
        if e.getFunction() != "" or not vehicle_lanes(e):
            errors.append(f"edge {eid!r} is not a normal vehicle edge")
        edges.append(e)
    if errors:
        return RouteInfo(list(edge_ids), 0.0, [], [], errors)
    if len(set(edge_ids)) != len(edge_ids):
        errors.append("route repeats an edge")
    roundabout_edges = {eid for r in net.getRoundabouts() for eid in r.getEdges()}
    pos, starts, junctions = 0.0, [], []
    for i, e in enumerate(edges):
        starts.append(pos)
        pos += e.getLength()
        if i + 1 == len(edges):
            break
        nxt = edges[i + 1]
        if nxt not in e.getOutgoing():
            errors.append(f"no connection {e.getID()} -> {nxt.getID()}")
            continue
        conn = e.getConnections(nxt)[0]
        if conn.getDirection() in ("t", "T") or _is_reverse(e, nxt):
            errors.append(f"U-turn {e.getID()} -> {nxt.getID()}")
        node = e.getToNode()
        vl = via_length(net, conn)
        junctions.append(
            Junction(
                node.getID(), node.getType(), _node_roads(node), pos, pos + vl, conn.getDirection(), conn.getState()
            )
        )
        pos += vl
    # a U-turn made by driving around a roundabout: e ... (ring edges only) ... reverse(e)
    for i, e in enumerate(edges):
        j = i + 1
        while j < len(edges) and edges[j].getID() in roundabout_edges:
            j += 1
        if j > i + 1 and j < len(edges) and _is_reverse(e, edges[j]):
            errors.append(f"U-turn through the roundabout {e.getID()} -> {edges[j].getID()}")
    return RouteInfo(list(edge_ids), pos, starts, junctions, errors)


def _locate(info: RouteInfo, net, at: float):
    """(edge, offset on edge [m]) of route position ``at``, or None inside a junction."""
    for i, s0 in enumerate(info.edge_start):
        e = net.getEdge(info.edges[i])
        if s0 <= at <= s0 + e.getLength():
            return e, at - s0
    return None


@cache
def _heading_change(net, edge, off0: float, off1: float) -> float:
    """Max heading difference [deg] along the edge's leftmost vehicle lane between two offsets."""
    from shapely.geometry import LineString

    lane = vehicle_lanes(edge)[-1]
    line = LineString(lane.getShape())
    scale = line.length / max(lane.getLength(), 1e-6)
    a, b = max(0.0, off0) * scale, min(lane.getLength(), off1) * scale
    heads = []
    n = max(2, int((b - a) / 2.0) + 1)
    for k in range(n):
        s = a + (b - a) * k / (n - 1)
        p, q = line.interpolate(max(0.0, s - 0.5)), line.interpolate(min(line.length, s + 0.5))
        heads.append(math.degrees(math.atan2(q.y - p.y, q.x - p.x)))
    worst = 0.0
    for h in heads:
        d = abs((h - heads[0] + 180.0) % 360.0 - 180.0)
        worst = max(worst, d)
    return worst


def junction_gaps(info: RouteInfo, at: float) -> tuple[float, float, Junction | None]:
    """(metres since the previous junction exit or the start, metres to the next junction entry, next junction)."""
    prev_exit, nxt = 0.0, None
    for j in info.junctions:
        if j.exit <= at:
            prev_exit = j.exit
        elif j.entry >= at and nxt is None:
            nxt = j
    to_next = (nxt.entry - at) if nxt is not None else (info.length - at)
    return at - prev_exit, to_next, nxt


def scenario_problem(net, info: RouteInfo, stype: str, at: float) -> str:
    """'' if a trigger of type ``stype`` at ``at`` follows the placement rules, else the reason."""
    if stype not in SCENARIO_TYPES:
        return f"unknown scenario type {stype!r}"
    if at < START_MARGIN_M or at > info.length - END_MARGIN_M:
        return f"trigger at {at:g} m not within [{START_MARGIN_M:g}, length - {END_MARGIN_M:g}]"
    loc = _locate(info, net, at)
    if loc is None:
        return f"trigger at {at:g} m lies inside a junction"
    edge, off = loc
    since, to_next, nxt = junction_gaps(info, at)
    if stype in ("red_light_runner", "junction_crossing"):
        if nxt is None:
            return "no junction ahead"
        want = SIGNALIZED if stype == "red_light_runner" else UNSIGNALIZED
        if nxt.type not in want or (stype == "junction_crossing" and nxt.roads < 3):
            return f"next junction {nxt.node} is {nxt.type} with {nxt.roads} roads"
        if not (JUNCTION_LEAD_M[0] <= to_next <= JUNCTION_LEAD_M[1]):
            return f"{to_next:.1f} m before junction {nxt.node}, want {JUNCTION_LEAD_M}"
        return ""
    clear = CONTROL_LOSS_CLEAR_M if stype == "control_loss" else STRAIGHT_CLEAR_M
    if since < clear or to_next < clear:
        return f"{since:.1f} m after / {to_next:.1f} m before a junction, want >= {clear:g}"
    max_turn = CONTROL_LOSS_MAX_TURN_DEG if stype == "control_loss" else STRAIGHT_MAX_TURN_DEG
    if _heading_change(net, edge, off - STRAIGHT_WINDOW_M[0], off + STRAIGHT_WINDOW_M[1]) > max_turn:
        return f"not on a straight stretch (heading changes > {max_turn:g} deg)"
    if stype == "cut_in" and len(vehicle_lanes(edge)) < 2:
        return f"edge {edge.getID()} has one vehicle lane"
    return ""


def check_suite(path: Path, verbose: bool = True) -> list[str]:
    """Problems of one suite file (empty list = fine); prints a report when ``verbose``."""
    path = Path(path)
    raw = yaml.safe_load(path.read_text(encoding="utf-8"))
    net_path = (path.parent / raw["network"]).resolve()
    net = load_net(str(net_path))
    lo, hi = length_range(path)
    problems: list[str] = []
    lengths = []
    if verbose:
        t = raw.get("traffic", {})
        print(
            f"== {path.name}: network {raw['network']} ({vehicle_lane_km(net):.2f} vehicle lane-km), "
            f"traffic {t}, {len(raw['routes'])} routes, length range {lo:g}-{hi:g} m"
        )
    ids = set()
    for r in raw["routes"]:
        rid = r["id"]
        if rid in ids:
            problems.append(f"{path.name}: duplicate route id {rid}")
        ids.add(rid)
        info = analyse_route(net, r["edges"])
        problems += [f"{path.name}: {rid}: {e}" for e in info.errors]
        if info.errors:
            continue
        lengths.append(info.length)
        if not (lo <= info.length <= hi):
            problems.append(f"{path.name}: {rid}: length {info.length:.1f} m outside [{lo:g}, {hi:g}]")
        scen = r.get("scenarios", [])
        ats = sorted(float(s["at"]) for s in scen)
        for a, b in zip(ats, ats[1:], strict=False):
            if b - a < TRIGGER_SPACING_M:
                problems.append(
                    f"{path.name}: {rid}: triggers at {a:g} and {b:g} m closer than {TRIGGER_SPACING_M:g} m"
                )
        for s in scen:
            why = scenario_problem(net, info, s["type"], float(s["at"]))
            if why:
                problems.append(f"{path.name}: {rid}: {s['type']} at {s['at']}: {why}")
        if verbose:
            counts = ", ".join(f"{k} {v}" for k, v in sorted(info.counts().items()))
            left, right = info.turns()
            sc = ", ".join(f"{s['type']}@{s['at']}" for s in scen)
            print(
                f"  {rid:<22} {info.length:7.1f} m  edges {len(info.edges):2d}  junctions: {counts}; "
                f"stops {info.stops()}; turns L{left}/R{right}\n  {'':<22} scenarios: {sc}"
            )
    if verbose and lengths:
        print(f"  lengths: min {min(lengths):.1f}  mean {sum(lengths) / len(lengths):.1f}  max {max(lengths):.1f} m")
    return problems


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    files = [Path(a) for a in args] or sorted(NETWORKS_DIR.glob("*.yaml"))
    problems: list[str] = []
    for f in files:
        problems += check_suite(f)
    if problems:
        print(f"\n{len(problems)} problem(s):")
        for p in problems:
            print("  " + p)
        return 1
    print(f"\nall {len(files)} suites OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
