"""The leaderboard result files: ``simulation_results.json`` and a leaderboard-style ``routes.xml`` (SPEC §8).

One cohesive thing, hence its length: the leaderboard-1.0 and 2.0 record layouts share their message strings,
scores and global record, and routes.xml names the same routes.

JSON: infraction messages use the exact scenario_runner 0.9.10 / leaderboard-1.0 strings (2.0's for its
three new kinds), with our world coordinates (x east, y north, SUMO's frame; *not* CARLA's flipped y) and
``z=0.0``. Collision ``type=`` uses CARLA-like type ids (``walker.pedestrian.sumo``, ``vehicle.sumo``,
``static.sumo.<actor_type>``) so that CARLA's classification by substring still holds.

The layout follows the rows' dialect (``scoring``):

- ``longest6`` / ``leaderboard-1.0``: leaderboard-1.0's (``statistics_manager.py``): records
  ``RouteScenario_<route index>``, the nine infraction keys, 12 ``values`` / ``labels``. The global
  record's infraction rates are the pooled per-km rates of ``harness.report.summary`` (result_parser's
  numbers, so summary.csv, this JSON and result_parser agree), *not* leaderboard-1.0's own
  ``compute_global_statistics``, which sums each route's count / (RC/100 × length km), skipping RC 0.
  TransFuser's ``tools/result_parser.py`` reads it unchanged (``tests/unit/test_result_parser_contract.py``).
- ``leaderboard-2.0`` / ``-2.1``: leaderboard-2.0's (``compute_route_statistics``,
  ``compute_global_statistics``): records ``RouteScenario_<route index>_rep<k>`` (k = the seed's position),
  route-major, ``num_infractions``, the twelve infraction keys (``min_speed_infractions``,
  ``yield_emergency_vehicle_infractions``, ``scenario_timeouts`` added), scores rounded to 6 digits; global
  per-km values pooled over km driven floored at 0.001 km, except ``outside_route_lanes`` = km outside
  (not divided), all rounded to 3; 15 ``values`` (``str``) / ``labels``. result_parser does not read 2.x
  files (their ``_rep`` ids break its route matching), as upstream.

Each record's ``meta`` adds ``route_name``, ``seed``, ``town`` (the suite's ``carla_town``) and ``reason``
(our own words for a failure; the status holds only the leaderboard's string).
"""

from __future__ import annotations

import json
import math
import warnings
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from typing import Any

from harness.metrics.criteria import INFRACTION_KINDS
from harness.metrics.statuses import (
    DIALECT_LONGEST6,
    DIALECTS,
    DIALECTS_2X,
    STATUS_COMPLETED,
    STATUS_FAILED,
    entry_status,
    global_status,
    is_leaderboard_status,
    legacy_failure,
    route_status,
)
from harness.report.csv_files import PathLike, write_atomic
from harness.report.rows import InfractionRow, RouteRow, km_driven
from harness.report.summary import PER_KM_COLUMNS, mean_finite, per_km_rates

# ---------------------------------------------------------------- leaderboard constants

#: leaderboard-1.0 RouteRecord.infractions keys, in the leaderboard's order: our criteria's kinds are named and
#: ordered after them (tests/unit/test_result_parser_contract.py pins the strings result_parser reads)
LEADERBOARD_INFRACTION_KEYS: tuple[str, ...] = INFRACTION_KINDS

#: leaderboard-2.0 RouteRecord.infractions keys, in its order (PENALTY_NAME_DICT values, then route_timeout)
LB20_INFRACTION_KEYS: tuple[str, ...] = (
    "collisions_layout",
    "collisions_pedestrian",
    "collisions_vehicle",
    "red_light",
    "stop_infraction",
    "outside_route_lanes",
    "min_speed_infractions",
    "yield_emergency_vehicle_infractions",
    "scenario_timeouts",
    "route_dev",
    "vehicle_blocked",
    "route_timeout",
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
#: leaderboard-2.0 compute_global_statistics labels: 1.0's twelve, then three
LB20_LABELS: tuple[str, ...] = LEADERBOARD_LABELS + (
    "Yield emergency vehicles infractions",
    "Scenario timeouts",
    "Min speed infractions",
)
#: the global infraction keys behind labels[3:] (1.0 and 2.0 orders)
LB10_VALUE_KEYS: tuple[str, ...] = LEADERBOARD_INFRACTION_KEYS
LB20_VALUE_KEYS: tuple[str, ...] = LEADERBOARD_INFRACTION_KEYS + (
    "yield_emergency_vehicle_infractions", "scenario_timeouts", "min_speed_infractions",
)
LB20_KM_FLOOR = 0.001  # [km] (LB-2.0) compute_global_statistics: km_driven = max(km_driven, 0.001)
LB20_ROUND_DIGITS = 3  # (LB-2.0) statistics_manager.py ROUND_DIGITS
LB20_ROUND_DIGITS_SCORE = 6  # (LB-2.0) statistics_manager.py ROUND_DIGITS_SCORE
MIN_SPEED_MESSAGE = "Average speed is {}% of the surrounding traffic's one"  # SR-2.0 MinimumSpeedRouteTest
SCENARIO_TIMEOUT_MESSAGE = "Agent timed out a scenario"  # SR-2.0 ScenarioTimeoutTest.terminate
YIELD_EMERGENCY_MESSAGE = "Agent failed to yield to an emergency vehicle"  # SR-2.0 YieldToEmergencyVehicleTest


#: CARLA-like type ids for collision messages (CARLA classifies by substring)
COLLISION_TYPE_ID: dict[str, str] = {
    "collisions_pedestrian": "walker.pedestrian.sumo",
    "collisions_vehicle": "vehicle.sumo",
    "collisions_layout": "static.sumo",
}


# ---------------------------------------------------------------- simulation_results.json


def row_dialect(rows: Sequence[RouteRow]) -> str:
    """The one scoring dialect of these rows (a warning and the first one's if they mix)."""
    dialects = sorted({r.scoring for r in rows if r.scoring in DIALECTS})
    if len(dialects) > 1:
        warnings.warn(f"rows of several scoring dialects {dialects}: the JSON follows {rows[0].scoring!r}",
                      stacklevel=3)
    if not rows or rows[0].scoring not in DIALECTS:
        return dialects[0] if dialects else DIALECT_LONGEST6
    return rows[0].scoring


def _row_infraction_count(row: RouteRow) -> int:
    kinds = ("collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light", "stop_infraction",
             "route_dev", "route_timeout", "vehicle_blocked", "min_speed_infractions", "scenario_timeouts")
    return sum(int(getattr(row, k)) for k in kinds) + int(row.outside_route_lanes_m > 0)


def leaderboard_status(row: RouteRow, dialect: str | None = None) -> str:
    """The row's status if it is a leaderboard status already, else (files written before the leaderboard
    strings: ``Failed - planner …``) the dialect's status from its termination and failure words."""
    if is_leaderboard_status(row.status):
        return row.status
    return route_status(dialect or row_dialect([row]), row.termination, legacy_failure(row.status),
                        _row_infraction_count(row))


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
    if ev.kind == "min_speed_infractions":
        return MIN_SPEED_MESSAGE.format(round(ev.value, 2))
    if ev.kind == "scenario_timeouts":
        return SCENARIO_TIMEOUT_MESSAGE
    if ev.kind == "yield_emergency_vehicle_infractions":
        return YIELD_EMERGENCY_MESSAGE
    raise ValueError(f"no leaderboard message for infraction kind {ev.kind!r}")


def _unlocated_message(kind: str) -> str:
    """A message for a counted infraction whose event was not recorded (no coordinates)."""
    if kind == "route_timeout":
        return "Route timeout."
    if kind == "scenario_timeouts":
        return SCENARIO_TIMEOUT_MESSAGE
    if kind == "yield_emergency_vehicle_infractions":
        return YIELD_EMERGENCY_MESSAGE
    if kind == "min_speed_infractions":
        return "Average speed of a checkpoint (value not recorded)"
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


def _record_infractions(row: RouteRow, events: Sequence[InfractionRow],
                        keys: Sequence[str] = LEADERBOARD_INFRACTION_KEYS) -> dict[str, list[str]]:
    """The message lists of ``keys``; their lengths are the row's counts (events give locations)."""
    out: dict[str, list[str]] = {}
    known = set(keys)
    for ev in events:
        if ev.kind not in known:
            warnings.warn(
                f"{row.route_id} seed {row.seed}: infraction kind {ev.kind!r} has no leaderboard key", stacklevel=3
            )
    for key in keys:
        if key == "outside_route_lanes":
            m = row.outside_route_lanes_m
            out[key] = [outside_lanes_message(m, 1000.0 * km_driven(row))] if m > 0 else []
            continue
        count = int(getattr(row, key, 0))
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
    """The ``simulation_results.json`` content for one policy x mode, in the rows' dialect's layout.

    rows: the route runs (any seeds); every row needs ``route_index >= 0``. infractions_by_run: events
    keyed by (route_id, seed) (``group_infractions``). total_routes: runs expected (default
    ``len(rows)``); fewer rows give ``Finished with missing data`` (1.0) / ``Invalid`` (2.x).
    """
    if len({(r.policy, r.mode) for r in rows}) > 1:
        raise ValueError("simulation_results.json holds one policy x mode; got several")
    bad = [r.route_id for r in rows if r.route_index < 0]
    if bad:
        raise ValueError(f"rows without route_index (needed for RouteScenario_<n>): {bad[:5]}")
    dialect = row_dialect(rows)
    total = len(rows) if total_routes is None else int(total_routes)
    if dialect in DIALECTS_2X:
        data = _lb20_results(rows, infractions_by_run, dialect, total)
    else:
        data = _lb10_results(rows, infractions_by_run, dialect, total)
    first = rows[0] if rows else None
    data["harness"] = {
        "suite": suite_name,
        "carla_town": first.carla_town if first else "",
        "dialect": dialect,
        "policy": first.policy if first else "",
        "mode": first.mode if first else "",
        "scoring": sorted({r.scoring for r in rows}),
        "route_length": "per-km length: the dense route, or the suite's waypoints (suite key route_length)",
        "harness_version": sorted({r.harness_version for r in rows}),
        "sumo_version": sorted({r.sumo_version for r in rows}),
        "config_hash": sorted({r.config_hash for r in rows}),
    }
    return data


def _meta(r: RouteRow) -> dict[str, Any]:
    return {"route_name": r.route_id, "seed": r.seed, "town": r.carla_town, "reason": r.reason}


def _lb10_results(rows: Sequence[RouteRow], infractions_by_run: Mapping[tuple[str, int], Sequence[InfractionRow]],
                  dialect: str, total: int) -> dict[str, Any]:
    ordered = sorted(rows, key=lambda r: (r.seed, r.route_index))
    records: list[dict[str, Any]] = []
    for i, r in enumerate(ordered):
        records.append(
            {
                "route_id": f"RouteScenario_{r.route_index}",
                "index": i,
                "status": leaderboard_status(r, dialect),
                "infractions": _record_infractions(r, infractions_by_run.get((r.route_id, r.seed), ())),
                "scores": {"score_route": r.RC, "score_penalty": r.IS, "score_composed": max(r.DS, 0.0)},
                "meta": {
                    "route_length": r.route_length_m,
                    "duration_game": r.sim_time_s,
                    "duration_system": r.wall_time_s,
                }
                | _meta(r),
            }
        )
    per_km = per_km_rates(ordered)
    global_infractions = {key: per_km[name] for name, key in PER_KM_COLUMNS}
    scores = _scores(ordered)
    statuses = [rec["status"] for rec in records]
    failed = [(rec["route_id"], rec["index"], rec["status"]) for rec in records if rec["status"] != STATUS_COMPLETED]
    global_record: dict[str, Any] = {
        "route_id": -1,
        "index": -1,
        "status": global_status(dialect, statuses) if records else STATUS_COMPLETED,
        "infractions": {key: global_infractions[key] for key in LEADERBOARD_INFRACTION_KEYS},
        "scores": scores,
        "meta": {"exceptions": failed} if failed else {},
    }
    entry, eligible = entry_status(dialect, statuses, total)
    values = [scores["score_composed"], scores["score_route"], scores["score_penalty"]]
    values += [global_infractions[key] for key in LB10_VALUE_KEYS]  # labels[3:] order
    return {
        "_checkpoint": {"global_record": global_record, "progress": [len(records), total], "records": records},
        "entry_status": entry,
        "eligible": eligible,
        "labels": list(LEADERBOARD_LABELS),
        "values": [f"{v:.3f}" for v in values],
        "sensors": [],
    }


def _lb20_results(rows: Sequence[RouteRow], infractions_by_run: Mapping[tuple[str, int], Sequence[InfractionRow]],
                  dialect: str, total: int) -> dict[str, Any]:
    seeds = sorted({r.seed for r in rows})
    ordered = sorted(rows, key=lambda r: (r.route_index, r.seed))  # LB-2.0 RouteIndexer: i * reps + rep
    records: list[dict[str, Any]] = []
    for i, r in enumerate(ordered):
        messages = _record_infractions(r, infractions_by_run.get((r.route_id, r.seed), ()), LB20_INFRACTION_KEYS)
        records.append(
            {
                "index": i,
                "route_id": f"RouteScenario_{r.route_index}_rep{seeds.index(r.seed)}",
                "status": leaderboard_status(r, dialect),
                "num_infractions": sum(len(v) for v in messages.values()),
                "infractions": messages,
                "scores": {
                    "score_route": round(r.RC, LB20_ROUND_DIGITS_SCORE),
                    "score_penalty": round(r.IS, LB20_ROUND_DIGITS_SCORE),
                    "score_composed": round(max(r.DS, 0.0), LB20_ROUND_DIGITS_SCORE),
                },
                "meta": {
                    "route_length": round(r.route_length_m, LB20_ROUND_DIGITS),
                    "duration_game": round(r.sim_time_s, LB20_ROUND_DIGITS),
                    "duration_system": round(r.wall_time_s, LB20_ROUND_DIGITS),
                }
                | _meta(r),
            }
        )
    statuses = [rec["status"] for rec in records]
    n = max(total, 1)
    mean = {k: round(math.fsum(rec["scores"][k] for rec in records) / n, LB20_ROUND_DIGITS_SCORE)
            for k in ("score_composed", "score_route", "score_penalty")}
    if total <= 1:
        std = dict.fromkeys(mean, 0.0)
    else:
        std = {k: round(math.sqrt(math.fsum((rec["scores"][k] - mean[k]) ** 2 for rec in records) / (total - 1)),
                        LB20_ROUND_DIGITS) for k in mean}
    km = max(math.fsum(rec["meta"]["route_length"] / 1000 * rec["scores"]["score_route"] / 100 for rec in records),
             LB20_KM_FLOOR)
    per_km: dict[str, float] = {}
    for key in LB20_INFRACTION_KEYS:
        if key == "outside_route_lanes":  # km outside (from the message's metres), not divided
            value = math.fsum(float(rec["infractions"][key][0].split(" ")[8]) / 1000
                              for rec in records if rec["infractions"][key])
        else:
            value = math.fsum(len(rec["infractions"][key]) for rec in records) / km
        per_km[key] = round(value, LB20_ROUND_DIGITS)
    global_record: dict[str, Any] = {
        "index": -1,
        "route_id": -1,
        "status": global_status(dialect, statuses) if records else "Perfect",
        "infractions": per_km,
        "scores_mean": mean,
        "scores_std_dev": std,
        "meta": {
            "total_length": math.fsum(rec["meta"]["route_length"] for rec in records),
            "duration_game": math.fsum(rec["meta"]["duration_game"] for rec in records),
            "duration_system": math.fsum(rec["meta"]["duration_system"] for rec in records),
            "exceptions": [(rec["route_id"], rec["index"], rec["status"]) for rec in records
                           if STATUS_FAILED in rec["status"]],
        },
    }
    entry, eligible = entry_status(dialect, statuses, total)
    values = [mean["score_composed"], mean["score_route"], mean["score_penalty"]]
    values += [per_km[key] for key in LB20_VALUE_KEYS]
    return {
        "_checkpoint": {"global_record": global_record, "progress": [len(records), total], "records": records},
        "entry_status": entry,
        "eligible": eligible,
        "sensors": [],
        "values": [str(v) for v in values],
        "labels": list(LB20_LABELS),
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
    path: PathLike, suite_name: str, routes: Sequence[tuple[int, Sequence[tuple[float, float]]]],
    town: str = "",
) -> None:
    """A leaderboard-style routes file: ``<routes><route id="n" town="<town>"><waypoint x= y= z="0.0"/>``.

    routes: (route_index, [(x, y), ...] world-frame waypoints [m]) per route. The ids are the indices
    (digits only), matching the JSON's ``RouteScenario_<n>`` (result_parser joins them by the digits of the
    route id). town: the CARLA town the suite imitates (``Suite.carla_town``): result_parser draws every
    located infraction on ``town_maps[town]`` and knows only Town01-Town06, and sorts names containing
    ``_`` by their last ``_<int>``; without one the suite's name is written (then result_parser fails on
    a name like ``town01_like``).
    """
    root = ET.Element("routes")
    for index, waypoints in sorted(routes, key=lambda r: r[0]):
        route = ET.SubElement(root, "route", {"id": str(int(index)), "town": town or suite_name})
        for x, y in waypoints:
            ET.SubElement(route, "waypoint", {"x": repr(float(x)), "y": repr(float(y)), "z": "0.0"})
    ET.indent(root)
    data = ET.tostring(root, encoding="utf-8", xml_declaration=True) + b"\n"
    write_atomic(path, data)
