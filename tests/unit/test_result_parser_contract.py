"""What TransFuser's ``tools/result_parser.py`` (branch 2022) relies on in our run directories, pinned without
vendoring the tool: the names it looks up and the sort key it applies (line numbers of its result_parser.py).

It reads ``routes.xml`` (every ``<route id= town=>``) and every ``*.json`` below ``--results``; it joins a record
to its route by the digits of ``route_id`` (:223), draws each located infraction on ``town_maps[town]`` for
Town01-Town06 only (:23, :358-363) with a colour per infraction key (:31-39), sorts every filter value (route,
town, weather, daytime, status) by ``int(x.split('_')[-1])`` when it has a '_' (:302), reads the off-lane
metres as the first ``\\d+\\.\\d+`` of the message (:169), replaces the labels it knows by pooled per-km rates
(:200-218), and silently aborts (exit 0, no output) on three exact statuses (:151-159).
"""

from __future__ import annotations

import json
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from harness.metrics import statuses as ST
from harness.report.leaderboard import (
    LEADERBOARD_INFRACTION_KEYS,
    LEADERBOARD_LABELS,
    build_simulation_results,
    write_routes_xml,
)
from harness.suite import BUNDLED_SUITES_DIR, RESULT_PARSER_TOWNS, SuiteError, load_suite
from tests.unit.test_report import hand_infractions, hand_rows

BUNDLED = sorted(p.stem for p in BUNDLED_SUITES_DIR.glob("*.yaml"))
#: result_parser.py:31-39 infraction_to_symbol keys (the only keys it can draw)
PARSER_INFRACTION_KEYS = {"collisions_layout", "collisions_pedestrian", "collisions_vehicle", "outside_route_lanes",
                          "red_light", "route_dev", "route_timeout", "stop_infraction", "vehicle_blocked"}
#: result_parser.py:151-159: a record with exactly one of these makes it print an error and exit(0) with no output
PARSER_ABORT_STATUSES = {"Failed - Agent couldn't be set up", "Failed", "Failed - Simulation crashed"}


def parser_sort_key(x: str) -> int:
    """result_parser.py:302, the key of every table it writes."""
    return int(x.split("_")[-1]) if len(x.split("_")) >= 2 else -1


def parser_route_to_id(route_id: str) -> str:
    """result_parser.py:223."""
    return "".join(i for i in route_id if i.isdigit())


def test_parser_towns_are_carlas_first_six() -> None:
    assert RESULT_PARSER_TOWNS == ("Town01", "Town02", "Town03", "Town04", "Town05", "Town06")  # :23 towns


@pytest.mark.parametrize("name", BUNDLED)
def test_every_bundled_suite_names_a_town_the_parser_has_a_map_for(name: str) -> None:
    suite = load_suite(name)
    assert suite.carla_town in RESULT_PARSER_TOWNS, name
    parser_sort_key(suite.carla_town)  # no ValueError


def test_bundled_towns() -> None:
    towns = {n: load_suite(n).carla_town for n in BUNDLED}
    assert towns == {"ci": "Town01", "town01_like": "Town01", "town05_like": "Town05",
                     "train_town01_like": "Town01", "train_town02_like": "Town02",
                     "train_town03_like": "Town03", "train_town05_like": "Town05"}


def test_suite_town_key_is_validated_and_unknown_keys_still_rejected(tmp_path: Path) -> None:
    net = BUNDLED_SUITES_DIR / "ci_town.net.xml"
    base = f"name: s\nnetwork: {net}\nroutes:\n  - id: r\n    edges: [e_c]\n"
    (tmp_path / "ok.yaml").write_text(base + "carla_town: Town10HD\n")
    assert load_suite(tmp_path / "ok.yaml").carla_town == "Town10HD"
    (tmp_path / "bad.yaml").write_text(base + "carla_town: town01_like\n")
    with pytest.raises(SuiteError, match="carla_town"):
        load_suite(tmp_path / "bad.yaml")
    (tmp_path / "typo.yaml").write_text(base + "carla_towns: Town01\n")
    with pytest.raises(SuiteError, match="unknown key"):
        load_suite(tmp_path / "typo.yaml")


def test_routes_xml_ids_are_digits_and_the_town_is_the_carla_town(tmp_path: Path) -> None:
    path = tmp_path / "routes.xml"
    write_routes_xml(path, "town01_like", [(i, [(0.0, 0.0), (1.0, 0.0)]) for i in range(12)], town="Town01")
    routes = list(ET.parse(path).getroot().iter("route"))
    assert all(r.attrib["id"].isdigit() and r.attrib["town"] == "Town01" for r in routes)
    assert not any(e.tag == "weather" for e in ET.parse(path).getroot().iter())  # else :105-112 needs CamelCase ids
    ids = {r.attrib["id"] for r in routes}
    for i in range(12):  # the JSON's record ids find their route
        assert parser_route_to_id(f"RouteScenario_{i}") in ids
        parser_sort_key(f"RouteScenario_{i}")


def test_every_filter_value_of_a_run_sorts_with_the_parsers_key() -> None:
    data = build_simulation_results([r for r in hand_rows() if r.policy == "futurex"], hand_infractions(), "s")
    values = {"Clear", "Noon"} | set(RESULT_PARSER_TOWNS)  # weather / daytime without <weather>: :116-117
    values |= {rec["route_id"] for rec in data["_checkpoint"]["records"]}
    values |= {rec["status"] for rec in data["_checkpoint"]["records"]}
    values |= {ST.STATUS_COMPLETED} | {ST.FAILED_PREFIX + m for m in ST.FAILURE_KINDS.values()}
    values |= {ST.FAILED_PREFIX + m for m in ST.TERMINATION_FAILURE.values()}
    for v in values:
        parser_sort_key(v)  # raises ValueError for a '_' not followed by an integer


def test_only_crashes_make_the_parser_abort() -> None:
    for termination in ("completed", "route_deviation", "vehicle_blocked", "route_timeout", ""):
        for dialect in ("longest6", "leaderboard-1.0"):
            assert ST.route_status(dialect, termination) not in PARSER_ABORT_STATUSES
    assert ST.route_status("longest6", "", "agent_crashed") not in PARSER_ABORT_STATUSES
    # the leaderboard's own crash statuses are the ones it refuses to average in (as upstream)
    assert ST.route_status("longest6", "", "simulation_crashed") in PARSER_ABORT_STATUSES
    assert ST.route_status("longest6", "", "agent_setup") in PARSER_ABORT_STATUSES


def test_json_keys_labels_and_messages_the_parser_reads() -> None:
    data = json.loads(json.dumps(build_simulation_results(
        [r for r in hand_rows() if r.policy == "futurex"], hand_infractions(), "s")))
    assert set(data["_checkpoint"]["global_record"]["infractions"]) == PARSER_INFRACTION_KEYS  # :145, :166
    assert set(LEADERBOARD_INFRACTION_KEYS) == PARSER_INFRACTION_KEYS
    assert len(data["values"]) == len(data["labels"]) and all(float(v) == float(v) for v in data["values"])  # :182
    parser_labels = {"Collisions with pedestrians", "Collisions with vehicles", "Collisions with layout",
                     "Red lights infractions", "Stop sign infractions", "Off-road infractions", "Route deviations",
                     "Route timeouts", "Agent blocked"}  # :200-218
    assert parser_labels <= set(data["labels"]) and data["labels"] == list(LEADERBOARD_LABELS)
    for rec in data["_checkpoint"]["records"]:
        assert isinstance(rec["route_id"], str)  # :150 concatenates it
        assert set(rec["infractions"]) == PARSER_INFRACTION_KEYS  # :261 one shape for every record
        _ = rec["scores"]["score_route"], rec["scores"]["score_composed"], rec["meta"]["route_length"]
        _ = rec["meta"]["duration_game"]
        off = rec["infractions"]["outside_route_lanes"]
        if off:  # :169 the metres are the first decimal number of the message
            metres = float(re.findall(r"\d+\.\d+", off[0])[0])
            assert f"about {metres} meters" in off[0] or f"about {metres:g} meters" in off[0]
