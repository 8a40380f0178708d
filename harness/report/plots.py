"""Report figures (SPEC §8): ``summary.png`` for a run directory and a map PNG per route run.

One cohesive thing, hence its length: every matplotlib figure a run directory or a comparison holds.

matplotlib (Agg) only; no SUMO. ``summary_png`` reads the run's routes.csv and draws every group mean
with its 95 % interval (``harness.report.intervals``) as error bars; ``paired_differences_png`` draws a
``compare`` of two runs; ``route_map_png`` draws the network (``harness.sumo.netmap.load_static_map``, sumolib
only), the route, the ego track when one is given and the route run's infractions.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from harness.metrics.design import Design, Interval
from harness.metrics.statuses import STATUS_COMPLETED, STATUS_PERFECT
from harness.report.intervals import (
    DEFAULT_DESIGN,
    LEVEL,
    GroupIntervals,
    format_interval,
    group_intervals,
    policy_label,
)
from harness.report.rows import RouteRow, read_route_rows
from harness.report.summary import PER_KM_COLUMNS, summarize
from harness.route import Route
from harness.suite import Suite

SUMMARY_NAME = "summary.png"
ROUTE_MAPS_DIR = "routes"
MAP_MARGIN_M = 40.0  # [m] around the route (and track) in a route map
ARROW_EVERY_M = 100  # [m] direction arrows along the route
DPI = 110
MAX_BARS_LABELLED = 60  # route-run bars beyond this lose their tick labels

# status colours (DS bars)
COLOUR_COMPLETED = "#2e8b57"
COLOUR_AGENT_FAILED = "#e8a33d"  # deviated / blocked / timed out: the driving ended it
COLOUR_FAULT = "#c0392b"  # planner / simulation / worker failure
# map colours
COLOUR_ROAD = "#d0d0d0"
COLOUR_JUNCTION = "#c4c4c4"
COLOUR_WALK = "#ecebe4"
COLOUR_POLYGON = "#d9c7a7"
COLOUR_ROUTE = "#1f6fd1"
COLOUR_TRACK = "#111111"

#: infraction kind -> (marker, colour, label)
INFRACTION_STYLE: dict[str, tuple[str, str, str]] = {
    "collisions_pedestrian": ("X", "#d62728", "pedestrian collision"),
    "collisions_vehicle": ("o", "#d62728", "vehicle collision"),
    "collisions_layout": ("s", "#8c564b", "layout collision"),
    "red_light": ("^", "#ff1493", "red light"),
    "stop_infraction": ("h", "#ff7f0e", "stop sign"),
    "outside_route_lanes": ("D", "#9467bd", "outside route lanes"),
    "route_dev": ("P", "#7f3fbf", "route deviation"),
    "route_timeout": ("*", "#555555", "route timeout"),
    "vehicle_blocked": ("v", "#000000", "blocked"),
}
AGENT_ENDINGS = ("Failed - Agent deviated", "Failed - Agent got blocked", "Failed - Agent timed out")


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def status_colour(status: str) -> str:
    if status in (STATUS_COMPLETED, STATUS_PERFECT):
        return COLOUR_COMPLETED
    if status.startswith(AGENT_ENDINGS):
        return COLOUR_AGENT_FAILED
    return COLOUR_FAULT


def route_map_path(out_dir: Path | str, route_id: str, seed: int) -> Path:
    return Path(out_dir) / ROUTE_MAPS_DIR / f"{route_id}_seed{seed}.png"


# ---------------------------------------------------------------- summary.png


def summary_png(out_dir: Path | str, rows: Sequence[RouteRow] | None = None,
                design: Design = DEFAULT_DESIGN) -> Path | None:
    """``out_dir/summary.png``: DS per route run; group means, infractions per km and OR with 95 % intervals.

    design: the intervals' resampling (``harness.report.intervals``); None without rows.
    """
    out = Path(out_dir)
    rows = list(rows) if rows is not None else read_route_rows(out / "routes.csv")
    if not rows:
        return None
    plt = _pyplot()
    rows = sorted(rows, key=lambda r: (r.policy, r.mode, r.route_index, r.route_id, r.seed))
    groups = summarize(rows, design)
    intervals = [group_intervals([r for r in rows if _group_key_of(r) == _group_key(g)], design) for g in groups]
    width = min(max(10.0, 0.35 * len(rows) + 5.0), 30.0)
    fig = plt.figure(figsize=(width, 7.5))
    grid = fig.add_gridspec(2, 6, height_ratios=[1.15, 1.0], hspace=0.5, wspace=1.2)
    _ds_bars(fig.add_subplot(grid[0, :]), rows)
    _mean_bars(fig.add_subplot(grid[1, :2]), groups, intervals)
    _per_km_bars(fig.add_subplot(grid[1, 2:5]), groups, intervals)
    _or_bars(fig.add_subplot(grid[1, 5]), groups, intervals)
    title = "\n".join(f"{g['suite']} · {policy_label(str(g['policy']))} · {g['mode']}: "
                      f"DS {format_interval(iv.scores['DS'])} (RC {float(g['RC_mean']):.1f}, IS {float(g['IS_mean']):.2f}) "
                      f"over {g['routes']} runs" for g, iv in zip(groups, intervals))
    fig.suptitle(title + f"\n[{LEVEL:.0%} intervals, {design}]", fontsize=10)
    path = out / SUMMARY_NAME
    _save(fig, path)
    plt.close(fig)
    return path


def _group_key(g: dict[str, Any]) -> tuple[str, str, str, str]:
    return (str(g["suite"]), str(g["policy"]), str(g["mode"]), str(g["scoring"]))


def _group_key_of(r: RouteRow) -> tuple[str, str, str, str]:
    return (r.suite, r.policy, r.mode, r.scoring)


def _yerr(ivs: Sequence[Interval], scale: float = 1.0) -> np.ndarray:
    """Asymmetric error bars [2, n] from intervals (0 where the bounds are NaN)."""
    err = np.array([[iv.estimate - iv.low, iv.high - iv.estimate] for iv in ivs], dtype=np.float64).T * scale
    return np.where(np.isfinite(err), np.maximum(err, 0.0), 0.0).reshape(2, len(ivs))


def _mean_bars(ax: Any, groups: Sequence[dict[str, Any]], intervals: Sequence[GroupIntervals]) -> None:
    """DS, RC, 100 x IS and success rate per group, each with its interval (none drawn where undefined)."""
    names = ["DS", "RC", "IS x 100", "success %"]
    x = np.arange(len(names))
    w = 0.8 / max(len(groups), 1)
    for i, (g, iv) in enumerate(zip(groups, intervals)):
        ivs = [iv.scores["DS"], iv.scores["RC"], iv.scores["IS"], iv.success_rate]
        scale = np.array([1.0, 1.0, 100.0, 1.0])
        est = np.array([v.estimate for v in ivs]) * scale
        err = _yerr(ivs) * scale
        ax.bar(x + (i - (len(groups) - 1) / 2) * w, np.nan_to_num(est), w, yerr=err, capsize=3,
               error_kw={"elinewidth": 1.0}, label=_group_label(g))
    ax.set_xticks(x, names, fontsize=8)
    ax.set_ylim(0, 110)
    ax.set_ylabel("mean [0–100]")
    ax.set_title(f"means with {LEVEL:.0%} intervals", fontsize=9)
    ax.grid(axis="y", alpha=0.3)
    if len(groups) > 1:
        ax.legend(fontsize=7)


def _ds_bars(ax: Any, rows: Sequence[RouteRow]) -> None:
    x = np.arange(len(rows))
    ax.bar(x, [r.RC for r in rows], color="none", edgecolor="#888888", linewidth=0.8, label="RC")
    ax.bar(x, [r.DS for r in rows], color=[status_colour(r.status) for r in rows], width=0.6, label="DS")
    for xi, r in zip(x, rows):
        ax.text(xi, r.DS + 1.5, f"{r.DS:.0f}", ha="center", va="bottom", fontsize=7)
    policies = {(r.policy, r.mode) for r in rows}
    labels = [f"{r.route_id}/s{r.seed}" + (f"\n{policy_label(r.policy)}:{r.mode}" if len(policies) > 1 else "")
              for r in rows]
    if len(rows) <= MAX_BARS_LABELLED:
        ax.set_xticks(x, labels, rotation=35, ha="right", fontsize=7)
    else:
        ax.set_xticks([])
    ax.set_ylim(0, 110)
    ax.set_ylabel("score [0–100]")
    ax.set_title("driving score per route run (filled: DS, outline: RC)", fontsize=9)
    from matplotlib.patches import Patch

    handles = [Patch(color=COLOUR_COMPLETED, label="completed"),
               Patch(color=COLOUR_AGENT_FAILED, label="deviated / blocked / timed out"),
               Patch(color=COLOUR_FAULT, label="failed (planner / simulation)"),
               Patch(facecolor="none", edgecolor="#888888", label="RC")]
    ax.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False)
    ax.grid(axis="y", alpha=0.3)


def _group_label(g: dict[str, Any]) -> str:
    return f"{policy_label(str(g['policy']))}:{g['mode']}"


def _per_km_bars(ax: Any, groups: Sequence[dict[str, Any]], intervals: Sequence[GroupIntervals]) -> None:
    names = [n for n, key in PER_KM_COLUMNS if key != "outside_route_lanes"]
    x = np.arange(len(names))
    w = 0.8 / max(len(groups), 1)
    tops: list[float] = []
    for i, (g, iv) in enumerate(zip(groups, intervals)):
        ivs = [iv.rates[n] for n in names]
        mine = [float(g[n]) for n in names]
        err = _yerr(ivs)
        tops += [v + e for v, e in zip(mine, err[1])]
        bars = ax.bar(x + (i - (len(groups) - 1) / 2) * w, [v if math.isfinite(v) else 0.0 for v in mine], w,
                      yerr=err, capsize=2, error_kw={"elinewidth": 0.8}, label=_group_label(g))
        for b, v, e in zip(bars, mine, err[1]):
            if math.isfinite(v) and v > 0:
                ax.text(b.get_x() + b.get_width() / 2, b.get_height() + e, f"{v:.2f}", ha="center", va="bottom",
                        fontsize=7)
    ax.set_xticks(x, names, fontsize=8)
    ax.set_ylabel("infractions / km")
    km = sum(float(g["km_driven"]) for g in groups)
    kind = "exact Poisson" if not intervals or intervals[0].design == "routes-fixed" else "bootstrap"
    ax.set_title(f"infractions per km driven ({km:.2f} km in all; {LEVEL:.0%} {kind})", fontsize=9)
    ax.grid(axis="y", alpha=0.3)
    if len(groups) > 1:
        ax.legend(fontsize=7)
    _floor_axis(ax, tops)


def _or_bars(ax: Any, groups: Sequence[dict[str, Any]], intervals: Sequence[GroupIntervals]) -> None:
    vals = [float(g["OR"]) for g in groups]
    err = _yerr([iv.rates["OR"] for iv in intervals])
    x = np.arange(len(groups))
    ax.bar(x, [v if math.isfinite(v) else 0.0 for v in vals], 0.6, color="#9467bd", yerr=err, capsize=3)
    for xi, v, e in zip(x, vals, err[1]):
        ax.text(xi, (v if math.isfinite(v) else 0.0) + e, f"{v:.1f}" if math.isfinite(v) else "n/a", ha="center",
                va="bottom", fontsize=7)
    ax.set_xticks(x, [_group_label(g) for g in groups], rotation=20, ha="right", fontsize=7)
    ax.set_ylabel("OR [% of km]")
    ax.set_title("outside route lanes", fontsize=9)
    _floor_axis(ax, [v + e for v, e in zip(vals, err[1])])
    ax.grid(axis="y", alpha=0.3)


def _floor_axis(ax: Any, values: Sequence[float]) -> None:
    """y from 0; an all-zero panel gets 0..1 rather than matplotlib's ±0.05."""
    top = max((v for v in values if math.isfinite(v)), default=0.0)
    ax.set_ylim(0, top * 1.15 if top > 0 else 1.0)


def _save(fig: Any, path: Path) -> None:
    """Write atomically: a reader never sees half a PNG."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    fig.savefig(tmp, dpi=DPI, bbox_inches="tight", format="png")
    tmp.replace(path)


# ---------------------------------------------------------------- compare A B: paired_differences.png


def paired_differences_png(path: Path | str, comparison: Any, a: Sequence[RouteRow], b: Sequence[RouteRow]) -> Path:
    """``compare A B``'s figure: ΔDS per route (each pair a dot, the route's mean a bar), A vs B, per-km Δ.

    comparison: a ``harness.report.paired.Comparison``; a, b: the rows compared (for the unpaired panels).
    """
    plt = _pyplot()
    c = comparison
    fig = plt.figure(figsize=(15.0, 5.6))
    grid = fig.add_gridspec(1, 9, wspace=2.0)
    _delta_by_route(fig.add_subplot(grid[0, :4]), c, a, b)
    _a_vs_b(fig.add_subplot(grid[0, 4:6]), c, a, b)
    _rate_deltas(fig.add_subplot(grid[0, 6:]), c)
    ds = c.metric("DS")
    fig.suptitle(f"A = {c.name_a}, B = {c.name_b} ({c.suite})\n"
                 f"ΔDS = B − A {ds.delta.estimate:+.1f} {format_interval(ds.delta).partition(' ')[2]} "
                 f"({LEVEL:.0%}, {c.design}{'' if c.paired else ', unpaired'}): verdict {c.verdict}", fontsize=10)
    out = Path(path)
    _save(fig, out)
    plt.close(fig)
    return out


def _delta_by_route(ax: Any, c: Any, a: Sequence[RouteRow], b: Sequence[RouteRow]) -> None:
    routes = sorted({r.route_id for r in a} | {r.route_id for r in b})
    x = {r: i for i, r in enumerate(routes)}
    means: list[float] = []
    for route in routes:
        if c.paired:
            d = [p.b.DS - p.a.DS for p in c.pairs if p.route_id == route]
            ax.scatter([x[route]] * len(d), d, s=22, color="#1f6fd1", zorder=3, alpha=0.8)
            means.append(float(np.mean(d)))
        else:
            da, db = [r.DS for r in a if r.route_id == route], [r.DS for r in b if r.route_id == route]
            means.append(float(np.mean(db) - np.mean(da)))
    ax.bar(np.arange(len(routes)), means, 0.6, color="#bbbbbb", edgecolor="#555555", zorder=2,
           label="route mean of B − A")
    ds = c.metric("DS").delta
    ax.axhline(0.0, color="black", lw=0.8)
    ax.axhline(ds.estimate, color="#c0392b", lw=1.2, label=f"mean ΔDS {ds.estimate:+.1f}")
    if math.isfinite(ds.low):
        ax.axhspan(ds.low, ds.high, color="#c0392b", alpha=0.15, label=f"{LEVEL:.0%} interval")
    ax.set_xticks(np.arange(len(routes)), routes, rotation=30, ha="right", fontsize=7)
    ax.set_ylim(-105, 105)
    ax.set_ylabel("ΔDS = DS_B − DS_A")
    ax.set_title("paired differences per route (dots: one seed)" if c.paired else "route means, B − A", fontsize=9)
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=7, loc="best", framealpha=0.8)


def _a_vs_b(ax: Any, c: Any, a: Sequence[RouteRow], b: Sequence[RouteRow]) -> None:
    if c.paired:
        ax.scatter([p.a.DS for p in c.pairs], [p.b.DS for p in c.pairs], s=18, color="#1f6fd1", alpha=0.8)
        ax.set_title(f"DS per pair (r = {c.correlation:.2f})", fontsize=9)
    else:
        routes = sorted({r.route_id for r in a})
        ax.scatter([float(np.mean([r.DS for r in a if r.route_id == x])) for x in routes],
                   [float(np.mean([r.DS for r in b if r.route_id == x])) for x in routes], s=18, color="#1f6fd1")
        ax.set_title("DS route means", fontsize=9)
    ax.plot([0, 100], [0, 100], color="#888888", lw=0.8, ls="--")
    ax.set_xlim(-3, 103)
    ax.set_ylim(-3, 103)
    ax.set_aspect("equal")
    ax.set_xlabel("DS of A", fontsize=8)
    ax.set_ylabel("DS of B", fontsize=8)
    ax.tick_params(labelsize=7)


def _rate_deltas(ax: Any, c: Any) -> None:
    rates = [m for m in c.metrics if m.role == "secondary"]
    y = np.arange(len(rates))[::-1]
    est = np.array([m.delta.estimate for m in rates])
    err = _yerr([m.delta for m in rates])
    colours = ["#c0392b" if math.isfinite(m.p_holm) and m.p_holm < 1.0 - LEVEL else "#555555" for m in rates]
    for i, colour in enumerate(colours):
        ax.errorbar(np.nan_to_num(est[i : i + 1]), y[i : i + 1], xerr=err[:, i : i + 1], fmt="o", ms=4, color=colour,
                    ecolor=colour, capsize=3, lw=1.0)
    ax.axvline(0.0, color="black", lw=0.8)
    ax.set_yticks(y, [m.name + (" [%]" if m.name == "OR" else "") for m in rates], fontsize=8)
    ax.set_xlabel("B − A per km", fontsize=8)
    ax.set_title(f"per-km rates, {LEVEL:.0%} (red: Holm p < {1 - LEVEL:.2f})", fontsize=9)
    ax.tick_params(labelsize=7)
    ax.grid(axis="x", alpha=0.3)


# ---------------------------------------------------------------- routes/<route_id>_seed<s>.png


def _in_view(shape: np.ndarray, view: tuple[float, float, float, float]) -> bool:
    xmin, ymin, xmax, ymax = view
    return bool(len(shape) and shape[:, 0].max() >= xmin and shape[:, 0].min() <= xmax
                and shape[:, 1].max() >= ymin and shape[:, 1].min() <= ymax)


def _view(points: np.ndarray) -> tuple[float, float, float, float]:
    lo, hi = points.min(axis=0) - MAP_MARGIN_M, points.max(axis=0) + MAP_MARGIN_M
    span = float(max(hi - lo))  # square view: the network's metres look square
    mid = (lo + hi) / 2
    return (float(mid[0] - span / 2), float(mid[1] - span / 2), float(mid[0] + span / 2), float(mid[1] + span / 2))


def _draw_network(ax: Any, smap: Any, view: tuple[float, float, float, float], metres_to_points: float) -> None:
    from matplotlib.collections import LineCollection, PolyCollection

    polys = [p.shape for p in smap.polygons if _in_view(p.shape, view)]
    if polys:
        ax.add_collection(PolyCollection(polys, facecolors=COLOUR_POLYGON, edgecolors="none", zorder=1))
    junctions = [j for j in smap.junctions if len(j) >= 3 and _in_view(j, view)]
    if junctions:
        ax.add_collection(PolyCollection(junctions, facecolors=COLOUR_JUNCTION, edgecolors="none", zorder=2))
    for drivable, colour, z in ((False, COLOUR_WALK, 2), (True, COLOUR_ROAD, 3)):
        lanes = [ln for ln in smap.lanes if ln.drivable == drivable and (drivable or ln.walkable)
                 and _in_view(ln.shape, view)]
        if lanes:  # lanes drawn at their real width
            widths = [max(ln.width * metres_to_points, 0.5) for ln in lanes]
            ax.add_collection(LineCollection([ln.shape for ln in lanes], linewidths=widths, colors=colour,
                                             capstyle="butt", zorder=z))


def route_map_png(out_dir: Path | str, suite: Suite, route: Route, infractions: Sequence[Any], seed: int = 0,
                  track: np.ndarray | Sequence[Sequence[float]] | None = None, row: RouteRow | None = None) -> Path:
    """``out_dir/routes/<route_id>_seed<seed>.png``: lanes, the route, the ego track, infractions by kind.

    ``infractions``: objects with ``kind``, ``x``, ``y`` (InfractionRow / InfractionEvent);
    ``track``: float [N, ≥3] rows (t, x, y, ...) of the ego, world frame [m] (optional);
    ``row``: the route run's routes.csv row, for the title.
    """
    from harness.sumo.netmap import load_static_map

    plt = _pyplot()
    smap = load_static_map(Path(suite.network), Path(suite.poly) if suite.poly else None)
    pts = np.asarray(route.points, dtype=np.float64)  # [M, 2] world [m]
    trk = np.asarray(track, dtype=np.float64) if track is not None and len(track) else np.zeros((0, 3))  # [N, ≥3]
    extent = np.vstack([pts, trk[:, 1:3]]) if len(trk) else pts
    view = _view(extent)
    size_in = 8.0
    fig, ax = plt.subplots(figsize=(size_in, size_in))
    metres_to_points = size_in * 72.0 / (view[2] - view[0]) * 0.88  # axes ≈ 88 % of the figure
    _draw_network(ax, smap, view, metres_to_points)
    ax.plot(pts[:, 0], pts[:, 1], color=COLOUR_ROUTE, lw=max(2.5, 1.2 * metres_to_points), alpha=0.75,
            solid_capstyle="round", zorder=4, label="route")
    for k in range(ARROW_EVERY_M // 2, len(pts) - 3, ARROW_EVERY_M):  # driving direction (1 m points)
        ax.annotate("", xy=pts[k + 3], xytext=pts[k], zorder=6,
                    arrowprops={"arrowstyle": "-|>", "color": COLOUR_ROUTE, "lw": 1.2, "mutation_scale": 13})
    ax.plot(*pts[0], marker="o", ms=9, color=COLOUR_ROUTE, mec="white", zorder=7, ls="none", label="start")
    ax.plot(*pts[-1], marker="s", ms=9, color="white", mec=COLOUR_ROUTE, mew=2.5, zorder=7, ls="none", label="end")
    if len(trk):
        ax.plot(trk[:, 1], trk[:, 2], color=COLOUR_TRACK, lw=1.2, ls="--", zorder=5, label="ego track")
    _draw_infractions(ax, infractions)
    ax.set_xlim(view[0], view[2])
    ax.set_ylim(view[1], view[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.tick_params(labelsize=7)
    title = f"{suite.name} · {route.id} · seed {seed} · {route.length_m:.0f} m"
    if row is not None:
        import textwrap

        title += (f"\n{policy_label(row.policy)}:{row.mode} · DS {row.DS:.1f} (RC {row.RC:.1f}, IS {row.IS:.2f})\n"
                  + textwrap.shorten(row.status, 110, placeholder=" …"))
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False, borderaxespad=0.0)
    path = route_map_path(out_dir, route.id, seed)
    _save(fig, path)
    plt.close(fig)
    return path


def _draw_infractions(ax: Any, infractions: Sequence[Any]) -> None:
    by_kind: dict[str, list[tuple[float, float]]] = {}
    for ev in infractions:
        x, y = float(ev.x), float(ev.y)
        if math.isfinite(x) and math.isfinite(y):
            by_kind.setdefault(ev.kind, []).append((x, y))
    for kind, xy in by_kind.items():
        marker, colour, label = INFRACTION_STYLE.get(kind, ("x", "#333333", kind))
        arr = np.asarray(xy)  # [K, 2]
        ax.scatter(arr[:, 0], arr[:, 1], marker=marker, s=110, c=colour, edgecolors="white", linewidths=1.0,
                   zorder=8, label=f"{label} ({len(xy)})")
