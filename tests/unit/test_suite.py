"""Suite YAML -> frozen Suite / RouteSpec / ScenarioSpec, and every bad input named (SPEC §3)."""

from __future__ import annotations

import dataclasses
import textwrap
from pathlib import Path

import pytest

from harness.suite import (
    BUNDLED_SUITES_DIR,
    RouteSpec,
    ScenarioSpec,
    Suite,
    SuiteError,
    TrafficSpec,
    load_suite,
    resolve_suite_path,
)

VALID = """\
name: tiny
network: tiny.net.xml
traffic: {vehicles: 150, pedestrians: 80}
routes:
  - id: r0
    edges: [E1, E2, E3]
    traffic: {vehicles: 200}
    scenarios:
      - {type: lead_brake, at: 350}
      - {type: ped_crossing, at: 620.5}
  - id: r1
    waypoints: [[0, 0], [100.5, 20]]
"""


def _write(tmp_path: Path, text: str, network: bool = True) -> Path:
    if network:
        (tmp_path / "tiny.net.xml").write_text("<net/>\n")  # only has to exist for load_suite
    path = tmp_path / "suite.yaml"
    path.write_text(textwrap.dedent(text))
    return path


def _route_yaml(route_body: str) -> str:
    """A valid suite whose single route has the given YAML body (indented under '- ')."""
    lines = textwrap.dedent(route_body).strip().splitlines()
    body = "\n".join(["  - " + lines[0]] + ["    " + ln for ln in lines[1:]])
    return f"name: tiny\nnetwork: tiny.net.xml\nroutes:\n{body}\n"


def _error(tmp_path: Path, text: str, network: bool = True) -> SuiteError:
    path = _write(tmp_path, text, network)
    with pytest.raises(SuiteError) as info:
        load_suite(path)
    return info.value


def _assert_names(err: SuiteError, file: Path, route_id: str, field: str, value: str) -> None:
    msg = str(err)
    assert str(file) in msg, msg
    if route_id:
        assert repr(route_id) in msg, msg
        assert err.route_id == route_id
    assert field in msg, msg
    assert value in msg, msg


# --- a valid suite ------------------------------------------------------------------------------


def test_valid_suite_loads_into_frozen_dataclasses_with_defaults(tmp_path: Path) -> None:
    path = _write(tmp_path, VALID)
    suite = load_suite(path)
    assert isinstance(suite, Suite)
    assert suite.name == "tiny"
    assert suite.path == path.resolve()
    assert suite.network == (tmp_path / "tiny.net.xml").resolve()
    assert suite.poly is None  # no tiny.poly.xml beside the network
    assert suite.step_length == 0.05  # default [s]
    assert suite.plan_every == 2  # default [ticks]
    assert suite.traffic == TrafficSpec(vehicles=150, pedestrians=80)
    r0, r1 = suite.routes
    assert isinstance(r0, RouteSpec)
    assert (r0.id, r0.index, r0.edges, r0.waypoints) == ("r0", 0, ("E1", "E2", "E3"), ())
    assert r0.scenarios == (ScenarioSpec("lead_brake", 350.0), ScenarioSpec("ped_crossing", 620.5))
    assert isinstance(r0.scenarios[0].at, float)
    assert (r1.id, r1.index, r1.edges, r1.waypoints) == ("r1", 1, (), ((0.0, 0.0), (100.5, 20.0)))
    assert r1.scenarios == ()
    for obj in (suite, r0, r0.traffic, r0.scenarios[0]):
        with pytest.raises(dataclasses.FrozenInstanceError):
            obj.name = "x"  # type: ignore[misc, union-attr]


def test_route_traffic_override_keeps_unset_fields_from_the_suite(tmp_path: Path) -> None:
    suite = load_suite(_write(tmp_path, VALID))
    r0, r1 = suite.routes
    assert r0.traffic == TrafficSpec(vehicles=200, pedestrians=80)  # only vehicles overridden
    assert r1.traffic == suite.traffic  # no override: the suite's traffic


def test_explicit_step_length_and_plan_every(tmp_path: Path) -> None:
    text = VALID.replace("traffic: {vehicles: 150, pedestrians: 80}\n", "step_length: 0.1\nplan_every: 4\n", 1)
    suite = load_suite(_write(tmp_path, text))
    assert (suite.step_length, suite.plan_every) == (0.1, 4)
    assert suite.traffic == TrafficSpec(0, 0)  # no traffic given: none


def test_poly_file_beside_the_network_is_found(tmp_path: Path) -> None:
    (tmp_path / "tiny.poly.xml").write_text("<additional/>\n")
    suite = load_suite(_write(tmp_path, VALID))
    assert suite.poly == (tmp_path / "tiny.poly.xml").resolve()


def test_network_without_net_xml_suffix_is_not_its_own_poly_file(tmp_path: Path) -> None:
    # regression: ".net.xml" -> ".poly.xml" replacement on a name without it gave the network itself
    (tmp_path / "plain.xml").write_text("<net/>\n")
    suite = load_suite(_write(tmp_path, VALID.replace("tiny.net.xml", "plain.xml"), network=False))
    assert suite.network == (tmp_path / "plain.xml").resolve()
    assert suite.poly is None


# --- bad input: every message names file, route id, field and value -----------------------------------


def test_unknown_top_level_key(tmp_path: Path) -> None:
    err = _error(tmp_path, VALID + "step_lenght: 0.1\n")
    _assert_names(err, tmp_path / "suite.yaml", "", "step_lenght", "'step_lenght'")
    assert err.field == "step_lenght"


def test_unknown_route_key(tmp_path: Path) -> None:
    err = _error(tmp_path, _route_yaml("id: r7\nedges: [E1]\nedgez: [E2]"))
    _assert_names(err, tmp_path / "suite.yaml", "r7", "edgez", "'edgez'")


def test_unknown_scenario_key(tmp_path: Path) -> None:
    err = _error(tmp_path, _route_yaml("id: r7\nedges: [E1]\nscenarios:\n  - {type: cut_in, at: 5, when: 3}"))
    _assert_names(err, tmp_path / "suite.yaml", "r7", "when", "'when'")
    assert "scenarios[0]" in str(err)


def test_unknown_scenario_type(tmp_path: Path) -> None:
    err = _error(tmp_path, _route_yaml("id: r7\nedges: [E1]\nscenarios:\n  - {type: meteor_strike, at: 5}"))
    _assert_names(err, tmp_path / "suite.yaml", "r7", "scenarios[0].type", "'meteor_strike'")


def test_negative_at(tmp_path: Path) -> None:
    err = _error(tmp_path, _route_yaml("id: r7\nedges: [E1]\nscenarios:\n  - {type: cut_in, at: 5}\n"
                                       "  - {type: lead_brake, at: -3}"))
    _assert_names(err, tmp_path / "suite.yaml", "r7", "scenarios[1].at", "-3")


@pytest.mark.parametrize("value", [".nan", ".inf", "'far'", "true"])
def test_non_finite_or_non_numeric_at(tmp_path: Path, value: str) -> None:
    err = _error(tmp_path, _route_yaml(f"id: r7\nedges: [E1]\nscenarios:\n  - {{type: cut_in, at: {value}}}"))
    _assert_names(err, tmp_path / "suite.yaml", "r7", "scenarios[0].at", "value:")


def test_both_edges_and_waypoints(tmp_path: Path) -> None:
    err = _error(tmp_path, _route_yaml("id: r7\nedges: [E1, E2]\nwaypoints: [[0, 0], [1, 1]]"))
    _assert_names(err, tmp_path / "suite.yaml", "r7", "edges", "['E1', 'E2']")
    assert "waypoints" in str(err)


def test_neither_edges_nor_waypoints(tmp_path: Path) -> None:
    err = _error(tmp_path, _route_yaml("id: r7\nscenarios: []"))
    _assert_names(err, tmp_path / "suite.yaml", "r7", "edges", "waypoints")


@pytest.mark.parametrize("edges", ["[]", "E1", "[E1, 3]"])
def test_bad_edge_list(tmp_path: Path, edges: str) -> None:
    err = _error(tmp_path, _route_yaml(f"id: r7\nedges: {edges}"))
    _assert_names(err, tmp_path / "suite.yaml", "r7", "edges", "value:")


@pytest.mark.parametrize("wps", ["[[0, 0]]", "[[0, 0], [1]]", "[[0, 0], [1, a]]"])
def test_bad_waypoints(tmp_path: Path, wps: str) -> None:
    err = _error(tmp_path, _route_yaml(f"id: r7\nwaypoints: {wps}"))
    _assert_names(err, tmp_path / "suite.yaml", "r7", "waypoints", "value:")


def test_missing_network_file(tmp_path: Path) -> None:
    err = _error(tmp_path, VALID.replace("tiny.net.xml", "nowhere.net.xml"))
    _assert_names(err, tmp_path / "suite.yaml", "", "network", "'nowhere.net.xml'")


def test_duplicate_route_id(tmp_path: Path) -> None:
    err = _error(tmp_path, VALID.replace("id: r1", "id: r0"))
    _assert_names(err, tmp_path / "suite.yaml", "r0", "id", "'r0'")
    assert "duplicate" in str(err)


@pytest.mark.parametrize("value", ["1.5", "-2", "many", "true"])
def test_non_integer_traffic(tmp_path: Path, value: str) -> None:
    err = _error(tmp_path, VALID.replace("{vehicles: 200}", f"{{vehicles: {value}}}"))
    _assert_names(err, tmp_path / "suite.yaml", "r0", "traffic.vehicles", "value:")


def test_non_integer_suite_traffic(tmp_path: Path) -> None:
    err = _error(tmp_path, VALID.replace("pedestrians: 80", "pedestrians: 8.5"))
    _assert_names(err, tmp_path / "suite.yaml", "", "traffic.pedestrians", "8.5")


def test_unknown_traffic_key(tmp_path: Path) -> None:
    err = _error(tmp_path, VALID.replace("{vehicles: 200}", "{cars: 200}"))
    _assert_names(err, tmp_path / "suite.yaml", "r0", "cars", "'cars'")


def test_bad_yaml(tmp_path: Path) -> None:
    err = _error(tmp_path, "name: tiny\nroutes: [\n  - id: {\n")
    assert str(tmp_path / "suite.yaml") in str(err)
    assert "YAML" in str(err)


@pytest.mark.parametrize(
    ("old", "new", "field"),
    [
        ("name: tiny\n", "name: tiny\nstep_length: 0\n", "step_length"),
        ("name: tiny\n", "name: tiny\nplan_every: 0\n", "plan_every"),
        ("name: tiny\n", "name: 12\n", "name"),
    ],
)
def test_bad_suite_field(tmp_path: Path, old: str, new: str, field: str) -> None:
    err = _error(tmp_path, VALID.replace(old, new, 1))
    _assert_names(err, tmp_path / "suite.yaml", "", field, "value:")


def test_missing_suite_file_is_a_suite_error(tmp_path: Path) -> None:
    with pytest.raises(SuiteError, match="not found"):
        load_suite(tmp_path / "absent.yaml")


# --- bundled suites ---------------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["town05_like", "town05_like.yaml"])
def test_bundled_suite_resolves_by_bare_name(name: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    bundled = BUNDLED_SUITES_DIR / "town05_like.yaml"
    if not bundled.is_file():
        pytest.skip(f"{bundled} not built")
    monkeypatch.chdir(tmp_path)  # from anywhere, not only the repository root
    assert resolve_suite_path(name) == bundled


def test_existing_path_wins_over_a_bundled_name(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    local = _write(tmp_path, VALID).rename(tmp_path / "town05_like.yaml")
    monkeypatch.chdir(tmp_path)
    assert resolve_suite_path("town05_like.yaml") == local.resolve()
