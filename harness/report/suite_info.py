"""Human-readable summaries of a route suite: a text table and a map (no libsumo).

- :func:`describe_suite` lists every route as the harness resolves it
  (:func:`harness.sumo.routing.resolve_route`): id, length [m] (``Route.length_m``, the
  1 m centreline the criteria and the route-completion score use), number of edges, the
  signalized junctions it passes, the stop signs it must stop at, its left/right turns and
  its scenario triggers.
- :func:`plot_suite` draws the town (road surface, lane centrelines, sidewalks,
  junctions, buildings and poles from the ``.poly.xml``) and each route in its own colour,
  its start (numbered circle) and end (square) marked, and its scenario triggers as markers
  labelled with the route number and a short scenario code.

Both take a suite path or the bare name of a bundled suite (``town05_like``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from harness.route import Route
from harness.suite import RouteSpec, Suite, load_suite
from harness.sumo.routing import read_net, resolve_route

STOP_STATES = "sw"  # SUMO link states of stop-sign links (priority_stop / allway_stop)

# short codes and marker shapes of the scenario types on the map
SCENARIO_CODES = {
    "lead_brake": ("LB", "v"),
    "ped_crossing": ("PED", "P"),
    "parked_obstacle": ("PARK", "s"),
    "red_light_runner": ("RLR", "^"),
    "junction_crossing": ("JX", "X"),
    "cut_in": ("CUT", ">"),
    "control_loss": ("CL", "*"),
}


@dataclass(frozen=True)
class JunctionPass:
    node: str  # SUMO junction id
    type: str  # node type: traffic_light, priority, priority_stop, allway_stop, ...
    state: str  # SUMO link state of the route's connection (o / s / w / M / m / =)
    direction: str  # SUMO connection direction: s, l, r, L, R, t
    s: float  # [m] route distance of the junction entry


@dataclass(frozen=True)
class RouteSummary:
    spec: RouteSpec
    route: Route
    junctions: tuple[JunctionPass, ...]

    @property
    def signals(self) -> int:
        return sum(j.type.startswith("traffic_light") for j in self.junctions)

    @property
    def stops(self) -> int:
        """Stop signs the route itself must stop at (link state s / w)."""
        return sum(j.state in STOP_STATES for j in self.junctions)

    @property
    def turns(self) -> tuple[int, int]:
        return (sum(j.direction in ("l", "L") for j in self.junctions),
                sum(j.direction in ("r", "R") for j in self.junctions))


def _junctions(net: Any, route: Route) -> tuple[JunctionPass, ...]:
    """The junctions the route drives through, from its lane sequence (internal lanes ':<node>_...')."""
    out: list[JunctionPass] = []
    s_of_lane: dict[int, float] = {}
    for i, k in enumerate(route.lane_of_point):
        s_of_lane.setdefault(int(k), float(i))  # 1 m points
    k = 0
    lanes = route.lanes
    while k < len(lanes):
        if not lanes[k].startswith(":") or k == 0:
            k += 1
            continue
        from_lane = net.getLane(lanes[k - 1])
        conn = next((c for c in from_lane.getOutgoing() if c.getViaLaneID() == lanes[k]), None)
        node = from_lane.getEdge().getToNode()
        out.append(JunctionPass(
            node=node.getID(), type=node.getType(), state=conn.getState() if conn is not None else "",
            direction=conn.getDirection() if conn is not None else "", s=s_of_lane.get(k, float("nan"))))
        while k < len(lanes) and lanes[k].startswith(":"):
            k += 1
    return tuple(out)


def summarise_suite(path_or_name: str | Path) -> tuple[Suite, list[RouteSummary]]:
    suite = load_suite(path_or_name)
    net = read_net(str(suite.network))
    out = []
    for spec in suite.routes:
        route = resolve_route(suite, spec)
        out.append(RouteSummary(spec, route, _junctions(net, route)))
    return suite, out


def describe_suite(path_or_name: str | Path) -> str:
    """A text table of the suite's routes (see the module docstring)."""
    suite, rows = summarise_suite(path_or_name)
    t = suite.traffic
    lines = [
        f"suite {suite.name} ({suite.path})",
        f"  network {suite.network.name}, {len(rows)} routes, step {suite.step_length:g} s, "
        f"plan every {suite.plan_every} ticks, traffic {t.vehicles} vehicles / {t.pedestrians} pedestrians",
    ]
    if not rows:
        return "\n".join(lines) + "\n"
    idw = max(8, *(len(r.spec.id) for r in rows))
    lines.append(f"  {'route':<{idw}} {'length_m':>9} {'edges':>5} {'signals':>7} {'stops':>5} {'turns L/R':>9}  "
                 f"scenarios (type@m)")
    for r in rows:
        left, right = r.turns
        scen = ", ".join(f"{s.type}@{s.at:g}" for s in r.spec.scenarios) or "-"
        tr = r.spec.traffic
        extra = f"  [traffic {tr.vehicles}/{tr.pedestrians}]" if tr != t else ""
        lines.append(f"  {r.spec.id:<{idw}} {r.route.length_m:9.1f} {len(r.route.edges):5d} {r.signals:7d} "
                     f"{r.stops:5d} {f'{left}/{right}':>9}  {scen}{extra}")
    lengths = np.array([r.route.length_m for r in rows])
    n_scen = sum(len(r.spec.scenarios) for r in rows)
    lines.append(f"  lengths: min {lengths.min():.1f} / mean {lengths.mean():.1f} / max {lengths.max():.1f} m, "
                 f"total {lengths.sum() / 1000.0:.2f} km; {n_scen} scenario triggers")
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------- map
ROAD_COLOUR = "#b9b9b9"
SIDEWALK_COLOUR = "#e4e0d8"
JUNCTION_COLOUR = "#a9a9a9"
BUILDING_COLOUR = "#c9b99a"
POLE_COLOUR = "#404040"
ROUTE_OFFSET_M = 1.0  # [m] lateral spacing of overlapping routes ...
START_MERGE_M = 4.0  # [m] route starts closer than this share one marker
ROUTE_SPREAD_M = 3.0  # [m] ... all of them within this band around the lane centre


def _offset(points: np.ndarray, d: float) -> np.ndarray:
    """Points [M, 2] shifted d metres to the left of their direction of travel."""
    if len(points) < 2 or d == 0.0:
        return points
    t = np.gradient(points, axis=0)  # [M, 2]
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-9)
    return points + d * np.stack([-t[:, 1], t[:, 0]], axis=1)


def _road_layers(net_path: Path) -> tuple[Any, Any, list[np.ndarray], list[np.ndarray]]:
    """(road surface, sidewalks) as shapely geometries, plus lane centrelines and junction outlines."""
    from shapely.geometry import LineString, Polygon
    from shapely.ops import unary_union

    from harness.sumo.netmap import load_static_map

    smap = load_static_map(net_path)
    road, walk, centres = [], [], []
    for lane in smap.lanes:
        if len(lane.shape) < 2:
            continue
        if lane.function == "walkingarea":
            if len(lane.shape) >= 3:
                walk.append(Polygon(lane.shape).buffer(0))
            continue
        geom = LineString(lane.shape).buffer(lane.width / 2.0, cap_style="flat")
        if lane.drivable:
            road.append(geom)
            if lane.function == "normal":
                centres.append(np.asarray(lane.shape))
        elif lane.walkable and lane.function != "crossing":
            walk.append(geom)
    junctions = [np.asarray(j) for j in smap.junctions]
    road_u = unary_union(road + [Polygon(j).buffer(0) for j in junctions if len(j) >= 3])
    return road_u, unary_union(walk), centres, junctions


def _fill(ax: Any, geom: Any, colour: str, z: float, edge: str = "none", lw: float = 0.0) -> None:
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path as MPath

    polys = getattr(geom, "geoms", [geom])
    for p in polys:
        if p.is_empty or p.geom_type != "Polygon":
            continue
        rings = [np.asarray(p.exterior.coords)] + [np.asarray(r.coords) for r in p.interiors]
        verts = np.concatenate(rings)
        codes = np.concatenate([[MPath.MOVETO] + [MPath.LINETO] * (len(r) - 2) + [MPath.CLOSEPOLY] for r in rings])
        ax.add_patch(PathPatch(MPath(verts, codes), facecolor=colour, edgecolor=edge, lw=lw, zorder=z))


MAP_INCHES = 11.0  # [in] the longer side of the map
FONT_PT = 7.5  # label font size [pt]


class _LabelPlacer:
    """Greedy label placement: the first candidate offset whose box hits no marker and no earlier label."""

    OFFSETS_PT = [(r * math.cos(a), r * math.sin(a)) for r in (16.0, 26.0, 38.0, 52.0)
                  for a in np.deg2rad([45, 135, -45, -135, 90, -90, 0, 180, 22, 158, -22, -158])]

    def __init__(self, m_per_pt: float):
        self.k = m_per_pt
        self.boxes: list[tuple[float, float, float, float]] = []  # (x0, y0, x1, y1) [m]

    def block(self, x: float, y: float, half_pt: float) -> None:
        r = half_pt * self.k
        self.boxes.append((x - r, y - r, x + r, y + r))

    def _free(self, b: tuple[float, float, float, float]) -> bool:
        return all(b[2] < o[0] or b[0] > o[2] or b[3] < o[1] or b[1] > o[3] for o in self.boxes)

    def place(self, x: float, y: float, text: str, font_pt: float) -> tuple[float, float]:
        half_w = (0.62 * font_pt * len(text) + 4.0) / 2.0 * self.k
        half_h = (font_pt + 4.0) / 2.0 * self.k
        best = self.OFFSETS_PT[0]
        for dx, dy in self.OFFSETS_PT:
            cx, cy = x + dx * self.k, y + dy * self.k
            b = (cx - half_w, cy - half_h, cx + half_w, cy + half_h)
            if self._free(b):
                best = (dx, dy)
                break
        cx, cy = x + best[0] * self.k, y + best[1] * self.k
        self.boxes.append((cx - half_w, cy - half_h, cx + half_w, cy + half_h))
        return best


def plot_suite(path_or_name: str | Path, out_png: str | Path, dpi: int = 130) -> Path:
    """Draw the suite's town and routes (see the module docstring) into ``out_png``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    from harness.sumo.netmap import load_static_map

    suite, rows = summarise_suite(path_or_name)
    road, walk, centres, _junctions_out = _road_layers(suite.network)
    smap = load_static_map(suite.network, suite.poly if suite.poly and suite.poly.is_file() else None)
    xmin, ymin, xmax, ymax = smap.bounds
    pad = 12.0
    w, h = xmax - xmin + 2 * pad, ymax - ymin + 2 * pad
    scale = MAP_INCHES / max(w, h)  # [in/m]
    left_in, bottom_in, top_in, legend_in = 0.65, 0.5, 0.45, 3.4
    fig_w, fig_h = left_in + w * scale + legend_in, bottom_in + max(h * scale, 5.5) + top_in
    fig = plt.figure(figsize=(fig_w, fig_h))
    ax = fig.add_axes((left_in / fig_w, bottom_in / fig_h, w * scale / fig_w, h * scale / fig_h))
    ax.set_facecolor("#f6f6f3")
    labels = _LabelPlacer(m_per_pt=1.0 / (72.0 * scale))

    _fill(ax, walk, SIDEWALK_COLOUR, 1)
    _fill(ax, road, ROAD_COLOUR, 2)
    for c in centres:
        ax.plot(c[:, 0], c[:, 1], color="white", lw=0.4, ls=(0, (4, 4)), zorder=3)
    for poly in smap.polygons:
        if poly.kind == "pole":
            ctr = poly.shape.mean(axis=0)
            ax.plot(ctr[0], ctr[1], "o", ms=1.6, color=POLE_COLOUR, zorder=4, mew=0)
        else:
            ax.fill(poly.shape[:, 0], poly.shape[:, 1], color=BUILDING_COLOUR, ec="#9c8c6e", lw=0.4, zorder=4)

    cmap = plt.get_cmap("tab10" if len(rows) <= 10 else "tab20")
    n = len(rows)
    handles = []
    triggers: list[tuple[float, float, str, Any]] = []  # (x, y, label, colour)
    starts: list[tuple[float, float, list[int], Any]] = []  # (x, y, route numbers, colour)
    for i, r in enumerate(rows):
        colour = cmap(i % cmap.N)
        spacing = min(ROUTE_OFFSET_M, ROUTE_SPREAD_M / max(n - 1, 1))
        pts = _offset(r.route.points, spacing * (i - (n - 1) / 2.0))
        ax.plot(pts[:, 0], pts[:, 1], color="white", lw=4.2, alpha=0.8, zorder=5, solid_capstyle="round")
        ax.plot(pts[:, 0], pts[:, 1], color=colour, lw=2.4, zorder=6, solid_capstyle="round")
        # direction arrows every 150 m
        for k in range(75, len(pts) - 5, 150):
            ax.annotate("", xy=pts[k + 3], xytext=pts[k], zorder=7,
                        arrowprops={"arrowstyle": "-|>", "color": colour, "lw": 1.4, "mutation_scale": 14})
        x0, y0 = pts[0]
        group = next((g for g in starts if math.hypot(g[0] - x0, g[1] - y0) < START_MERGE_M), None)
        if group is None:
            starts.append((x0, y0, [i], colour))
        else:
            group[2].append(i)  # routes sharing a start: one marker numbered "1,2"
        ax.plot(*pts[-1], "s", ms=9, color=colour, mec="black", mew=1.0, zorder=9)
        for sc in r.spec.scenarios:
            k = int(np.clip(round(sc.at), 0, len(pts) - 1))
            code, marker = SCENARIO_CODES.get(sc.type, (sc.type, "o"))
            x, y = pts[k]
            ax.plot(x, y, marker, ms=10, color=colour, mec="black", mew=0.9, zorder=11)
            triggers.append((x, y, f"{i}:{code}", colour))
            labels.block(x, y, 5.0)
        labels.block(x0, y0, 8.0)
        handles.append(Line2D([], [], color=colour, lw=3, marker="o", ms=7, mec="black",
                              label=f"{i}  {r.spec.id}: {r.route.length_m:.0f} m, {r.signals} sig, {r.stops} stop"))
    for x, y, nums, colour in starts:
        text = ",".join(str(k) for k in nums)
        ax.plot(x, y, "o", ms=11 + 4 * len(text) ** 0.5 + (0 if len(nums) == 1 else 3), color=colour, mec="black",
                mew=1.0, zorder=9)
        ax.text(x, y, text, ha="center", va="center", fontsize=8 if len(nums) == 1 else 6.5, weight="bold",
                color="white", zorder=10)
    for x, y, text, colour in triggers:  # labels last, placed clear of every marker and earlier label
        dx, dy = labels.place(x, y, text, FONT_PT)
        ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points", fontsize=FONT_PT, weight="bold",
                    ha="center", va="center", color="black", zorder=12,
                    arrowprops={"arrowstyle": "-", "color": colour, "lw": 0.8, "shrinkA": 0, "shrinkB": 4},
                    bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": colour, "lw": 1.0, "alpha": 0.92})
    ax.set_xlim(xmin - pad, xmax + pad)
    ax.set_ylim(ymin - pad, ymax + pad)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=7)
    ax.set_xlabel("x [m]", fontsize=8)
    ax.set_ylabel("y [m]", fontsize=8)
    ax.grid(True, color="#dddddd", lw=0.4, zorder=0)
    lengths = [r.route.length_m for r in rows]
    title = f"{suite.name}: {n} routes on {suite.network.name}"
    if lengths:
        title += f" ({min(lengths):.0f}-{max(lengths):.0f} m, mean {np.mean(lengths):.0f} m)"
    ax.set_title(title, fontsize=11)

    used = sorted({s.type for r in rows for s in r.spec.scenarios}, key=list(SCENARIO_CODES).index)
    scen_handles = [Line2D([], [], ls="none", marker=SCENARIO_CODES[t][1], ms=9, color="white", mec="black",
                           label=f"{SCENARIO_CODES[t][0]:<5} {t}") for t in used]
    key_handles = [
        Line2D([], [], ls="none", marker="o", ms=11, color="#888888", mec="black", label="start (route number)"),
        Line2D([], [], ls="none", marker="s", ms=8, color="#888888", mec="black", label="end"),
        Line2D([], [], ls="none", marker="o", ms=3, color=POLE_COLOUR, label="pole"),
        Line2D([], [], ls="none", marker="s", ms=9, color=BUILDING_COLOUR, mec="#9c8c6e", label="building"),
    ]
    legend_x = ax.get_position().x1 + 0.1 / fig_w
    top = ax.get_position().y1
    leg1 = fig.legend(handles=handles, loc="upper left", bbox_to_anchor=(legend_x, top), fontsize=7.5,
                      title="routes", title_fontsize=8.5, frameon=False)
    fig.add_artist(leg1)
    leg2 = fig.legend(handles=scen_handles, loc="upper left", bbox_to_anchor=(legend_x, top - 0.42 * (top - 0.1)), fontsize=7.5,
                      title="scenario triggers (route:code)", title_fontsize=8.5, frameon=False,
                      prop={"family": "monospace", "size": 7.5})
    fig.add_artist(leg2)
    fig.legend(handles=key_handles, loc="upper left", bbox_to_anchor=(legend_x, top - 0.75 * (top - 0.1)), fontsize=7.5,
               frameon=False)
    out = Path(out_png)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi)
    plt.close(fig)
    return out
