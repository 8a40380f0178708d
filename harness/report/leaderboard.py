"""The leaderboard-1.0 result files: ``simulation_results.json`` and a leaderboard-style ``routes.xml`` (SPEC §8).

JSON: infraction messages use the exact scenario_runner 0.9.10 / leaderboard-1.0 strings, with our world
coordinates (x east, y north, SUMO's frame; *not* CARLA's flipped y) and ``z=0.0``. Collision ``type=``
uses CARLA-like type ids (``walker.pedestrian.sumo``, ``vehicle.sumo``, ``static.sumo.<actor_type>``) so
that CARLA's classification by substring still holds. The global record's infraction rates are the pooled
per-km rates of ``harness.report.summary`` (result_parser's numbers), not leaderboard-1.0's own
``compute_global_statistics`` (which sums per-route rates and divides by RC in percent).
"""

from __future__ import annotations

import json
import warnings
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from typing import Any

try:  # POSIX advisory locks; without them appends are still atomic, headers may repeat
    import fcntl
except ImportError:  # pragma: no cover - non-POSIX
    fcntl = None  # type: ignore[assignment]
from harness.metrics.statuses import STATUS_COMPLETED, STATUS_FAILED, TERMINATION_STATUS
from harness.report.csv_files import PathLike, write_atomic
from harness.report.rows import InfractionRow, RouteRow, km_driven
from harness.report.summary import PER_KM_COLUMNS, mean_finite, per_km_rates

# ---------------------------------------------------------------- leaderboard constants

#: leaderboard-1.0 RouteRecord.infractions keys, in the leaderboard's order
LEADERBOARD_INFRACTION_KEYS: tuple[str, ...] = (
    "collisions_pedestrian",
    "collisions_vehicle",
    "collisions_layout",
    "red_light",
    "stop_infraction",
    "outside_route_lanes",
    "route_dev",
    "route_timeout",
    "vehicle_blocked",
)

#: leaderboard-1.0 StatisticsManager.save_global_record labels (values follow this order)
LEADERBOARD_LABELS: tuple[str, ...] = (
    "Avg. driving score",
    "Avg. route completion",
    "Avg. infraction penalty",
    "Collisions with pedestrians",
    "Collisions with vehicles",
    "Collisions with layout",
    "Red lights infractions",
    "Stop sign infractions",
    "Off-road infractions",
    "Route deviations",
    "Route timeouts",
    "Agent blocked",
)


#: CARLA-like type ids for collision messages (CARLA classifies by substring)
COLLISION_TYPE_ID: dict[str, str] = {
    "collisions_pedestrian": "walker.pedestrian.sumo",
    "collisions_vehicle": "vehicle.sumo",
    "collisions_layout": "static.sumo",
}


# ---------------------------------------------------------------- simulation_results.json


def leaderboard_status(row: RouteRow) -> str:
    """The row's status if it is a leaderboard status already, else one from ``termination``."""
    if row.status == STATUS_COMPLETED or row.status.startswith(STATUS_FAILED):
        return row.status
    return TERMINATION_STATUS.get(row.termination, f"{STATUS_FAILED} - {row.status or row.termination}")


def _loc(x: float, y: float) -> str:
    return f"(x={round(x, 3)}, y={round(y, 3)}, z=0.0)"


def _collision_type(kind: str, actor_type: str) -> str:
    base = COLLISION_TYPE_ID[kind]
    if kind == "collisions_layout" and actor_type and actor_type != "static":
        return f"{base}.{actor_type}"
    return base


def infraction_message(ev: InfractionRow) -> str:
    """The leaderboard's message string for one event (scenario_runner 0.9.10 wording)."""
    loc = _loc(ev.x, ev.y)
    if ev.kind in COLLISION_TYPE_ID:
        return (
            f"Agent collided against object with type={_collision_type(ev.kind, ev.actor_type)} "
            f"and id={ev.actor_id} at {loc}"
        )
    if ev.kind == "red_light":
        return f"Agent ran a red light {ev.actor_id} at {loc}"
    if ev.kind == "stop_infraction":
        return f"Agent ran a stop with id={ev.actor_id} at {loc}"
    if ev.kind == "route_dev":
        return f"Agent deviated from the route at {loc}"
    if ev.kind == "vehicle_blocked":
        return f"Agent got blocked at {loc}"
    if ev.kind == "route_timeout":
        return "Route timeout."
    raise ValueError(f"no leaderboard message for infraction kind {ev.kind!r}")


def _unlocated_message(kind: str) -> str:
    """A message for a counted infraction whose event was not recorded (no coordinates)."""
    if kind == "route_timeout":
        return "Route timeout."
    if kind in COLLISION_TYPE_ID:
        prefix = f"Agent collided against object with type={COLLISION_TYPE_ID[kind]}"
    else:
        prefix = {
            "red_light": "Agent ran a red light",
            "stop_infraction": "Agent ran a stop",
            "route_dev": "Agent deviated from the route",
            "vehicle_blocked": "Agent got blocked",
        }[kind]
    return f"{prefix} (location not recorded)"


def outside_lanes_message(metres: float, completed_m: float) -> str:
    """OutsideRouteLanesTest's message; result_parser reads the metres back from it."""
    percentage = 100.0 * metres / completed_m if completed_m > 0 else 0.0
    return (
        f"Agent went outside its route lanes for about {round(float(metres), 3)} meters "
        f"({round(percentage, 2)}% of the completed route)"
    )


def _record_infractions(row: RouteRow, events: Sequence[InfractionRow]) -> dict[str, list[str]]:
    """The nine message lists; their lengths are the row's counts (events give locations)."""
    out: dict[str, list[str]] = {}
    known = set(LEADERBOARD_INFRACTION_KEYS)
    for ev in events:
        if ev.kind not in known:
            warnings.warn(
                f"{row.route_id} seed {row.seed}: infraction kind {ev.kind!r} has no leaderboard key", stacklevel=3
            )
    for key in LEADERBOARD_INFRACTION_KEYS:
        if key == "outside_route_lanes":
            m = row.outside_route_lanes_m
            out[key] = [outside_lanes_message(m, 1000.0 * km_driven(row))] if m > 0 else []
            continue
        count = int(getattr(row, key))
        msgs = [infraction_message(e) for e in events if e.kind == key][:count]
        msgs += [_unlocated_message(key)] * (count - len(msgs))
        out[key] = msgs
    return out


def _scores(rows: Sequence[RouteRow]) -> dict[str, float]:
    return {
        "score_composed": mean_finite([r.DS for r in rows]),
        "score_route": mean_finite([r.RC for r in rows]),
        "score_penalty": mean_finite([r.IS for r in rows]),
    }


def build_simulation_results(
    rows: Sequence[RouteRow],
    infractions_by_run: Mapping[tuple[str, int], Sequence[InfractionRow]],
    suite_name: str,
    total_routes: int | None = None,
) -> dict[str, Any]:
    """The leaderboard-1.0 ``simulation_results.json`` content for one policy x mode.

    rows: the route runs (any seeds), ordered here by (seed, route_index); every row
    needs ``route_index >= 0``. infractions_by_run: events keyed by (route_id, seed)
    (``group_infractions``). total_routes: runs expected (default ``len(rows)``); fewer
    rows give ``entry_status = "Finished with missing data"``.
    """
    if len({(r.policy, r.mode) for r in rows}) > 1:
        raise ValueError("simulation_results.json holds one policy x mode; got several")
    bad = [r.route_id for r in rows if r.route_index < 0]
    if bad:
        raise ValueError(f"rows without route_index (needed for RouteScenario_<n>): {bad[:5]}")
    ordered = sorted(rows, key=lambda r: (r.seed, r.route_index))
    records: list[dict[str, Any]] = []
    for i, r in enumerate(ordered):
        records.append(
            {
                "route_id": f"RouteScenario_{r.route_index}",
                "index": i,
                "status": leaderboard_status(r),
                "infractions": _record_infractions(r, infractions_by_run.get((r.route_id, r.seed), ())),
                "scores": {"score_route": r.RC, "score_penalty": r.IS, "score_composed": max(r.DS, 0.0)},
                "meta": {
                    "route_length": r.route_length_m,
                    "duration_game": r.sim_time_s,
                    "duration_system": r.wall_time_s,
                    "route_name": r.route_id,
                    "seed": r.seed,
                },
            }
        )
    per_km = per_km_rates(ordered)
    global_infractions = {key: per_km[name] for name, key in PER_KM_COLUMNS}
    scores = _scores(ordered)
    failed = [(rec["route_id"], rec["index"], rec["status"]) for rec in records if rec["status"] != STATUS_COMPLETED]
    global_record: dict[str, Any] = {
        "route_id": -1,
        "index": -1,
        "status": STATUS_FAILED if failed else STATUS_COMPLETED,
        "infractions": {key: global_infractions[key] for key in LEADERBOARD_INFRACTION_KEYS},
        "scores": scores,
        "meta": {"exceptions": failed} if failed else {},
    }
    total = len(records) if total_routes is None else int(total_routes)
    if len(records) != total:
        entry_status, eligible = "Finished with missing data", False
    elif any("Agent" in rec["status"] for rec in records):
        entry_status, eligible = "Finished with agent errors", True
    else:
        entry_status, eligible = "Finished", True
    values = [scores["score_composed"], scores["score_route"], scores["score_penalty"]]
    values += [global_infractions[key] for key in LEADERBOARD_INFRACTION_KEYS]  # labels[3:] order
    first = ordered[0] if ordered else None
    return {
        "_checkpoint": {"global_record": global_record, "progress": [len(records), total], "records": records},
        "entry_status": entry_status,
        "eligible": eligible,
        "labels": list(LEADERBOARD_LABELS),
        "values": [f"{v:.3f}" for v in values],
        "sensors": [],
        "harness": {
            "suite": suite_name,
            "policy": first.policy if first else "",
            "mode": first.mode if first else "",
            "scoring": sorted({r.scoring for r in ordered}),
            "harness_version": sorted({r.harness_version for r in ordered}),
            "sumo_version": sorted({r.sumo_version for r in ordered}),
            "config_hash": sorted({r.config_hash for r in ordered}),
        },
    }


def write_simulation_results(
    path: PathLike,
    rows: Sequence[RouteRow],
    infractions_by_run: Mapping[tuple[str, int], Sequence[InfractionRow]],
    suite_name: str,
    total_routes: int | None = None,
) -> None:
    """Write ``simulation_results.json`` atomically (see ``build_simulation_results``).

    NaN (e.g. per-km rates with no km driven) is written as JSON ``NaN``, which Python's
    ``json`` (and so result_parser) reads back.
    """
    data = build_simulation_results(rows, infractions_by_run, suite_name, total_routes)
    write_atomic(path, (json.dumps(data, indent=4, sort_keys=True) + "\n").encode("utf-8"))


# ---------------------------------------------------------------- routes.xml


def write_routes_xml(
    path: PathLike, suite_name: str, routes: Sequence[tuple[int, Sequence[tuple[float, float]]]]
) -> None:
    """A leaderboard-style routes file: ``<routes><route id="n" town="<suite>"><waypoint x= y= z="0.0"/>``.

    routes: (route_index, [(x, y), ...] world-frame waypoints [m]) per route. The ids are
    the indices, matching the JSON's ``RouteScenario_<n>`` (result_parser joins them by
    the digits of the route id, so ``suite_name`` must be used as the town, not the id).
    """
    root = ET.Element("routes")
    for index, waypoints in sorted(routes, key=lambda r: r[0]):
        route = ET.SubElement(root, "route", {"id": str(int(index)), "town": suite_name})
        for x, y in waypoints:
            ET.SubElement(route, "waypoint", {"x": repr(float(x)), "y": repr(float(y)), "z": "0.0"})
    ET.indent(root)
    data = ET.tostring(root, encoding="utf-8", xml_declaration=True) + b"\n"
    write_atomic(path, data)
