#!/usr/bin/env python3
"""Write the plain-XML sources (``<town>.nod.xml`` / ``<town>.edg.xml``) of the bundled towns.

Deterministic (no randomness, fixed float formatting): running it again reproduces the
committed files byte for byte.  ``harness.netbuild.build_networks`` turns them into
``networks/<town>.net.xml`` (+ ``.poly.xml``) with netconvert.

    .venv/bin/python networks/src/generate_sources.py        # rewrite networks/src/<town>/

Towns (right-hand traffic, coordinates in metres, x east, y north, origin bottom-left):

* ``town01_like`` -- CARLA Town01: ~400 m x 330 m, one 4.0 m lane per direction at
  13.89 m/s, only T-junctions in a loose grid with long streets, rounded outer corners,
  every street part of a loop (no dead ends); 7 signalized T-junctions, 3 stop-controlled.
* ``town02_like`` -- CARLA Town02 flavour: a small dense grid (300 m x 260 m, 100 m x 85 m
  blocks), one 3.5 m lane per direction at 11.11 m/s, signals, stop signs and an all-way stop.
* ``town03_like`` -- CARLA Town03 flavour: a central roundabout fed by four two-lane arms,
  a curved outer circle road, two straight chords; signals, stop signs, an all-way stop.
* ``town05_like`` -- CARLA Town05: ~620 m x 500 m grid of avenues (two 3.5 m lanes per
  direction, 13.89 m/s) with 9 signalized crossings, three one-lane stop-controlled minor
  streets, and a two-lane-per-direction outer ring road at 22.22 m/s (no sidewalks) that the
  avenues join at signalized or priority T-junctions.
* ``ci_town`` -- 340 m x 260 m, for the CI suite: one signalized crossing, two
  stop-controlled T-junctions, a 340 m straight main street.

Every node has an explicit ``type``.  At ``priority_stop`` nodes the minor approach gets
a lower edge ``priority`` than the through road, so SUMO gives its links state ``s``.
Every road is two-way (two edges ``<a>_<b>`` and ``<b>_<a>``) except the roundabout ring.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

SRC_ROOT = Path(__file__).resolve().parent

NODE_TYPES = ("traffic_light", "priority", "priority_stop", "allway_stop")

# Road classes: (lanes per direction, lane width [m], speed [m/s], edge priority)
URBAN_4M = (1, 4.0, 13.89)  # Town01 streets
TOWN02 = (1, 3.5, 11.11)
AVENUE = (2, 3.5, 13.89)  # Town05 / Town03 multi-lane urban roads
MINOR = (1, 3.5, 11.11)  # one-lane minor streets (stop-controlled)
RING = (2, 3.5, 22.22)  # Town05 outer ring road (80 km/h, above the sidewalk-guess limit)
STREET = (1, 3.5, 13.89)
ROUNDABOUT = (1, 4.5, 8.33)


def _fmt(v: float) -> str:
    s = f"{v:.2f}"
    return "0.00" if s == "-0.00" else s


def arc(
    cx: float, cy: float, r: float, a0_deg: float, a1_deg: float, step_deg: float = 5.0
) -> list[tuple[float, float]]:
    """Points on a circle from angle a0 to a1 (degrees, counter-clockwise positive), ends included."""
    n = max(2, int(math.ceil(abs(a1_deg - a0_deg) / step_deg)) + 1)
    pts = []
    for i in range(n):
        a = math.radians(a0_deg + (a1_deg - a0_deg) * i / (n - 1))
        pts.append((cx + r * math.cos(a), cy + r * math.sin(a)))
    return pts


def fillet(points: list[tuple[float, float]], radius: float, step_deg: float = 10.0) -> list[tuple[float, float]]:
    """A polyline through ``points`` whose interior corners are rounded with circular arcs."""
    out = [points[0]]
    for i in range(1, len(points) - 1):
        p0, p1, p2 = points[i - 1], points[i], points[i + 1]
        d0 = (p0[0] - p1[0], p0[1] - p1[1])
        d2 = (p2[0] - p1[0], p2[1] - p1[1])
        l0, l2 = math.hypot(*d0), math.hypot(*d2)
        u0, u2 = (d0[0] / l0, d0[1] / l0), (d2[0] / l2, d2[1] / l2)
        cos_t = max(-1.0, min(1.0, u0[0] * u2[0] + u0[1] * u2[1]))
        theta = math.acos(cos_t)  # angle between the two legs at the corner
        t = radius / math.tan(theta / 2.0)  # tangent length
        a = (p1[0] + u0[0] * t, p1[1] + u0[1] * t)
        b = (p1[0] + u2[0] * t, p1[1] + u2[1] * t)
        bis = (u0[0] + u2[0], u0[1] + u2[1])
        lb = math.hypot(*bis)
        dc = radius / math.sin(theta / 2.0)
        c = (p1[0] + bis[0] / lb * dc, p1[1] + bis[1] / lb * dc)
        a_start = math.degrees(math.atan2(a[1] - c[1], a[0] - c[0]))
        a_end = math.degrees(math.atan2(b[1] - c[1], b[0] - c[0]))
        sweep = (a_end - a_start + 180.0) % 360.0 - 180.0
        out.extend(arc(c[0], c[1], radius, a_start, a_start + sweep, step_deg))
    out.append(points[-1])
    return out


@dataclass
class Town:
    name: str
    comment: str
    nodes: dict[str, tuple[float, float, str]] = field(default_factory=dict)
    edges: list[dict] = field(default_factory=list)

    def node(self, nid: str, x: float, y: float, ntype: str) -> str:
        assert ntype in NODE_TYPES, ntype
        assert nid not in self.nodes, nid
        self.nodes[nid] = (round(x, 2), round(y, 2), ntype)
        return nid

    def _shape(self, a: str, b: str, via: list[tuple[float, float]] | None) -> list[tuple[float, float]] | None:
        if not via:
            return None
        pa, pb = self.nodes[a][:2], self.nodes[b][:2]
        return [pa, *via, pb]

    def road(
        self, a: str, b: str, cls: tuple, priority: int, via: list | None = None, corner_radius: float = 0.0
    ) -> None:
        """A two-way road a<->b: edges ``a_b`` and ``b_a``; ``via`` = geometry points between."""
        shape = self._shape(a, b, via)
        if shape is not None and corner_radius > 0:
            shape = fillet(shape, corner_radius)
        self._edge(a, b, cls, priority, shape)
        self._edge(b, a, cls, priority, None if shape is None else shape[::-1])

    def oneway(self, a: str, b: str, cls: tuple, priority: int, shape: list | None = None) -> None:
        self._edge(a, b, cls, priority, shape)

    def _edge(self, a: str, b: str, cls: tuple, priority: int, shape: list | None) -> None:
        lanes, width, speed = cls
        eid = f"{a}_{b}"
        assert all(e["id"] != eid for e in self.edges), eid
        if shape is not None:
            pa, pb = self.nodes[a][:2], self.nodes[b][:2]
            shape = [pa, *shape[1:-1], pb]  # endpoints exactly on the nodes
        self.edges.append(
            dict(id=eid, frm=a, to=b, lanes=lanes, width=width, speed=speed, priority=priority, shape=shape)
        )

    def check(self) -> None:
        """Every node has >= 1 incoming and >= 1 outgoing edge and >= 2 neighbours (no dead ends)."""
        for nid in self.nodes:
            ins = [e for e in self.edges if e["to"] == nid]
            outs = [e for e in self.edges if e["frm"] == nid]
            nbrs = {e["frm"] for e in ins} | {e["to"] for e in outs}
            assert ins and outs and len(nbrs) >= 2, f"{self.name}: node {nid} is a dead end"

    def write(self, root: Path) -> list[Path]:
        self.check()
        d = root / self.name
        d.mkdir(parents=True, exist_ok=True)
        head = f"<!-- {self.name}: generated by networks/src/generate_sources.py; {self.comment} -->\n"
        nod = [head, "<nodes>\n"]
        for nid in sorted(self.nodes):
            x, y, t = self.nodes[nid]
            nod.append(f'    <node id="{nid}" x="{_fmt(x)}" y="{_fmt(y)}" type="{t}"/>\n')
        nod.append("</nodes>\n")
        edg = [head, "<edges>\n"]
        for e in sorted(self.edges, key=lambda e: e["id"]):
            attrs = (
                f'id="{e["id"]}" from="{e["frm"]}" to="{e["to"]}" priority="{e["priority"]}" '
                f'numLanes="{e["lanes"]}" speed="{e["speed"]:.2f}" width="{e["width"]:.2f}"'
            )
            if e["shape"] is not None:
                attrs += ' shape="' + " ".join(f"{_fmt(x)},{_fmt(y)}" for x, y in e["shape"]) + '"'
            edg.append(f"    <edge {attrs}/>\n")
        edg.append("</edges>\n")
        paths = [d / f"{self.name}.nod.xml", d / f"{self.name}.edg.xml"]
        for p, lines in zip(paths, (nod, edg), strict=True):
            p.write_text("".join(lines), encoding="utf-8")
        return paths


# ----------------------------------------------------------------------------- Town01
def town01_like() -> Town:
    """T-junction loose grid: border loop with rounded corners; H1 (y=130) crosses the whole town.

    Streets: H1 y=130 (x 0-400), V1 x=140 (y 0-130), V3 x=270 (y 130-330),
    H2 y=230 (x 0-270), V4 x=130 (y 230-330).  Every junction is a T; the through road of
    each stop-controlled T has priority 3, the stopping stem priority 1.
    """
    t = Town("town01_like", "CARLA Town01-like: 1 x 4.0 m lane per direction, 13.89 m/s, T-junctions only")
    TL, ST = "traffic_light", "priority_stop"
    t.node("b1", 140, 0, TL)  # V1 meets the bottom border
    t.node("l1", 0, 130, TL)  # H1 meets the left border
    t.node("l2", 0, 230, TL)  # H2 meets the left border
    t.node("r1", 400, 130, TL)  # H1 meets the right border
    t.node("h1a", 140, 130, TL)  # V1 meets H1 from below
    t.node("h1b", 270, 130, TL)  # V3 meets H1 from above
    t.node("v3m", 270, 230, ST)  # H2 stops at V3
    t.node("h2a", 130, 230, ST)  # V4 stops at H2
    t.node("t1", 270, 330, TL)  # V3 meets the top border
    t.node("t4", 130, 330, ST)  # V4 stops at the top border
    c = URBAN_4M
    # border loop (priority 3)
    t.road("l1", "b1", c, 3, via=[(0, 0)], corner_radius=18)
    t.road("b1", "r1", c, 3, via=[(400, 0)], corner_radius=18)
    t.road("r1", "t1", c, 3, via=[(400, 330)], corner_radius=18)
    t.road("t1", "t4", c, 3)
    t.road("t4", "l2", c, 3, via=[(0, 330)], corner_radius=18)
    t.road("l2", "l1", c, 3)
    # H1 (priority 3)
    t.road("l1", "h1a", c, 3)
    t.road("h1a", "h1b", c, 3)
    t.road("h1b", "r1", c, 3)
    # V1, V3 (priority 3: V3 is the through road at v3m)
    t.road("b1", "h1a", c, 2)
    t.road("h1b", "v3m", c, 3)
    t.road("v3m", "t1", c, 3)
    # H2 (priority 2: through road at h2a, stem at v3m)
    t.road("l2", "h2a", c, 2)
    t.road("h2a", "v3m", c, 2)
    # V4 (minor, stops at both ends)
    t.road("h2a", "t4", c, 1)
    return t


# ----------------------------------------------------------------------------- Town02
def town02_like() -> Town:
    """Small dense grid: rows y=90/175, columns x=100 (full height) and x=200 (upper half)."""
    t = Town("town02_like", "CARLA Town02-like small dense grid: 1 x 3.5 m lane per direction, 11.11 m/s")
    TL, PR, ST, AW = "traffic_light", "priority", "priority_stop", "allway_stop"
    t.node("b1", 100, 0, TL)
    t.node("l1", 0, 90, TL)
    t.node("l2", 0, 175, ST)  # row y=175 stops at the left border
    t.node("r1", 300, 90, PR)
    t.node("r2", 300, 175, TL)
    t.node("x11", 100, 90, TL)
    t.node("x21", 200, 90, ST)  # column x=200 stops at row y=90
    t.node("x12", 100, 175, TL)
    t.node("x22", 200, 175, AW)
    t.node("t1", 100, 260, ST)  # column x=100 stops at the top street
    t.node("t2", 200, 260, TL)
    c = TOWN02
    t.road("l1", "b1", c, 3, via=[(0, 0)], corner_radius=15)
    t.road("b1", "r1", c, 3, via=[(300, 0)], corner_radius=15)
    t.road("r1", "r2", c, 3)
    t.road("r2", "t2", c, 3, via=[(300, 260)], corner_radius=15)
    t.road("t2", "t1", c, 3)
    t.road("t1", "l2", c, 3, via=[(0, 260)], corner_radius=15)
    t.road("l2", "l1", c, 3)
    t.road("l1", "x11", c, 2)  # row y=90
    t.road("x11", "x21", c, 2)
    t.road("x21", "r1", c, 2)
    t.road("l2", "x12", c, 1)  # row y=175
    t.road("x12", "x22", c, 1)
    t.road("x22", "r2", c, 1)
    t.road("b1", "x11", c, 2)  # column x=100
    t.road("x11", "x12", c, 2)
    t.road("x12", "t1", c, 1)
    t.road("x21", "x22", c, 1)  # column x=200
    t.road("x22", "t2", c, 1)
    return t


# ----------------------------------------------------------------------------- Town03
def town03_like() -> Town:
    """Roundabout (r = 22 m) at (250, 250), four two-lane arms, outer circle road (r = 200 m), two chords."""
    t = Town("town03_like", "CARLA Town03-like: roundabout, 2-lane arms, curved outer road, chords")
    TL, PR, ST, AW = "traffic_light", "priority", "priority_stop", "allway_stop"
    cx = cy = 250.0
    rr, ro = 22.0, 200.0
    # roundabout nodes (E, N, W, S)
    for nid, ang in (("re", 0), ("rn", 90), ("rw", 180), ("rs", 270)):
        t.node(nid, cx + rr * math.cos(math.radians(ang)), cy + rr * math.sin(math.radians(ang)), PR)
    # outer circle: arm ends and chord ends
    chord_dy = 110.0
    chord_da = math.degrees(math.asin(chord_dy / ro))  # 33.4 deg
    outer = {
        "je": (0.0, TL),
        "mne": (chord_da, ST),  # chord stops at the circle road
        "jn": (90.0, ST),  # north arm stops at the circle road
        "mnw": (180.0 - chord_da, ST),
        "jw": (180.0, TL),
        "msw": (180.0 + chord_da, ST),
        "js": (270.0, TL),
        "mse": (360.0 - chord_da, ST),
    }
    for nid, (ang, typ) in outer.items():
        t.node(nid, cx + ro * math.cos(math.radians(ang)), cy + ro * math.sin(math.radians(ang)), typ)
    t.node("xn", cx, cy + chord_dy, TL)  # chord x north arm
    t.node("xs", cx, cy - chord_dy, AW)  # chord x south arm
    # roundabout ring: one-way, counter-clockwise, higher priority than the arms
    ring = ["re", "rn", "rw", "rs"]
    for i, a in enumerate(ring):
        b = ring[(i + 1) % 4]
        a0 = 90.0 * i
        t.oneway(a, b, ROUNDABOUT, 4, shape=arc(cx, cy, rr, a0, a0 + 90.0, 10.0))
    # arms (2 lanes per direction)
    t.road("re", "je", AVENUE, 2)
    t.road("rw", "jw", AVENUE, 2)
    t.road("rn", "xn", AVENUE, 2)
    t.road("xn", "jn", AVENUE, 1)  # minor against the circle road (stop at jn)
    t.road("rs", "xs", AVENUE, 2)
    t.road("xs", "js", AVENUE, 2)
    # outer circle road (counter-clockwise order of nodes), one lane per direction
    order = ["je", "mne", "jn", "mnw", "jw", "msw", "js", "mse"]
    for i, a in enumerate(order):
        b = order[(i + 1) % len(order)]
        a0 = outer[a][0]
        a1 = outer[b][0] if outer[b][0] > a0 else outer[b][0] + 360.0
        shape = arc(cx, cy, ro, a0, a1, 5.0)
        t.road(a, b, STREET, 3, via=shape[1:-1])
    # chords (one lane per direction, minor at the circle road, major at the arm crossings)
    t.road("mnw", "xn", STREET, 2)
    t.road("xn", "mne", STREET, 2)
    t.road("msw", "xs", STREET, 2)
    t.road("xs", "mse", STREET, 2)
    return t


# ----------------------------------------------------------------------------- Town05
def town05_like() -> Town:
    """Avenue grid x = 155/310/465, y = 125/250/375 inside a ring road 0..620 x 0..500."""
    t = Town(
        "town05_like", "CARLA Town05-like: 2 x 3.5 m avenues at 13.89 m/s, minor stop streets, ring road at 22.22 m/s"
    )
    TL, PR, ST = "traffic_light", "priority", "priority_stop"
    xs = (155.0, 310.0, 465.0)
    ys = (125.0, 250.0, 375.0)
    W, H = 620.0, 500.0
    for i, x in enumerate(xs):
        for j, y in enumerate(ys):
            t.node(f"g{i}{j}", x, y, TL)
    # ring T-junctions: the middle avenues' ones signalized, the others priority (avenue yields)
    for i, x in enumerate(xs):
        t.node(f"rb{i}", x, 0, TL if i == 1 else PR)
        t.node(f"rt{i}", x, H, TL if i == 1 else PR)
    for j, y in enumerate(ys):
        t.node(f"rl{j}", 0, y, TL if j == 1 else PR)
        t.node(f"rr{j}", W, y, TL if j == 1 else PR)
    # minor-street T-junctions (stop for the minor street)
    t.node("m1a", 232.5, 250, ST)  # minor m1: x=232.5 between avenues y=250 and y=375
    t.node("m1b", 232.5, 375, ST)
    t.node("m2a", 310, 187.5, ST)  # minor m2: y=187.5 between avenues x=310 and x=465
    t.node("m2b", 465, 187.5, ST)
    t.node("m3a", 387.5, 0, ST)  # minor m3: x=387.5 from the ring road to avenue y=125
    t.node("m3b", 387.5, 125, ST)
    r = 40.0
    # ring road (priority 4), counter-clockwise starting bottom-left
    t.road("rb0", "rb1", RING, 4)
    t.road("rb1", "m3a", RING, 4)
    t.road("m3a", "rb2", RING, 4)
    t.road("rb2", "rr0", RING, 4, via=[(W, 0)], corner_radius=r)
    t.road("rr0", "rr1", RING, 4)
    t.road("rr1", "rr2", RING, 4)
    t.road("rr2", "rt2", RING, 4, via=[(W, H)], corner_radius=r)
    t.road("rt2", "rt1", RING, 4)
    t.road("rt1", "rt0", RING, 4)
    t.road("rt0", "rl2", RING, 4, via=[(0, H)], corner_radius=r)
    t.road("rl2", "rl1", RING, 4)
    t.road("rl1", "rl0", RING, 4)
    t.road("rl0", "rb0", RING, 4, via=[(0, 0)], corner_radius=r)
    # vertical avenues (priority 3)
    for i in range(3):
        chain = [f"rb{i}", f"g{i}0", f"g{i}1", f"g{i}2", f"rt{i}"]
        if i == 1:
            chain = [f"rb{i}", f"g{i}0", "m2a", f"g{i}1", f"g{i}2", f"rt{i}"]
        if i == 2:
            chain = [f"rb{i}", f"g{i}0", "m2b", f"g{i}1", f"g{i}2", f"rt{i}"]
        for a, b in zip(chain, chain[1:], strict=False):
            t.road(a, b, AVENUE, 3)
    # horizontal avenues (priority 3)
    for j in range(3):
        chain = [f"rl{j}", f"g0{j}", f"g1{j}", f"g2{j}", f"rr{j}"]
        if j == 0:
            chain = [f"rl{j}", f"g0{j}", f"g1{j}", "m3b", f"g2{j}", f"rr{j}"]
        if j == 1:
            chain = [f"rl{j}", f"g0{j}", "m1a", f"g1{j}", f"g2{j}", f"rr{j}"]
        if j == 2:
            chain = [f"rl{j}", f"g0{j}", "m1b", f"g1{j}", f"g2{j}", f"rr{j}"]
        for a, b in zip(chain, chain[1:], strict=False):
            t.road(a, b, AVENUE, 3)
    # minor streets (priority 1, one lane)
    t.road("m1a", "m1b", MINOR, 1)
    t.road("m2a", "m2b", MINOR, 1)
    t.road("m3a", "m3b", MINOR, 1)
    return t


# ----------------------------------------------------------------------------- CI town
def ci_town() -> Town:
    """3 x 3 lattice 340 m x 260 m: signal at the centre, stop signs at two border T's."""
    t = Town("ci_town", "CI town: 1 x 3.5 m lane per direction, 13.89 m/s; one signal, two stop T-junctions")
    TL, PR, ST = "traffic_light", "priority", "priority_stop"
    t.node("sw", 0, 0, PR)
    t.node("s", 170, 0, PR)
    t.node("se", 340, 0, PR)
    t.node("w", 0, 130, PR)
    t.node("c", 170, 130, TL)
    t.node("e", 340, 130, ST)  # main street stops at the right border road
    t.node("nw", 0, 260, PR)
    t.node("n", 170, 260, ST)  # north street stops at the top border road
    t.node("ne", 340, 260, PR)
    c = STREET
    for a, b in (
        ("sw", "s"),
        ("s", "se"),
        ("se", "e"),
        ("e", "ne"),
        ("ne", "n"),
        ("n", "nw"),
        ("nw", "w"),
        ("w", "sw"),
    ):
        t.road(a, b, c, 3)  # border loop
    t.road("w", "c", c, 2)  # main street (340 m straight through the signal)
    t.road("c", "e", c, 2)
    t.road("s", "c", c, 2)  # north-south street
    t.road("c", "n", c, 2)
    return t


TOWNS = {f.__name__: f for f in (town01_like, town02_like, town03_like, town05_like, ci_town)}


def main() -> None:
    for make in TOWNS.values():
        for p in make().write(SRC_ROOT):
            print(p.relative_to(SRC_ROOT.parent.parent))


if __name__ == "__main__":
    main()
