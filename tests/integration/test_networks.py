"""The bundled networks and route suites (networks/): connectivity, lengths, scenarios, rebuilds, polygons.

sumolib + shapely only (no libsumo); building ci_town with netconvert takes about a second.
"""

from __future__ import annotations

import importlib.util
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml

import harness.suite

sumolib = pytest.importorskip("sumolib")
shapely = pytest.importorskip("shapely")
from shapely.geometry import LineString, Polygon  # noqa: E402
from shapely.strtree import STRtree  # noqa: E402

from harness.sumo.netbuild import NetBuildError, build_networks, find_netconvert  # noqa: E402

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]
NETWORKS = ROOT / "networks"
SRC = NETWORKS / "src"
TOWNS = ("ci_town", "town01_like", "town02_like", "town03_like", "town05_like")
EVAL_SUITES = {"town01_like.yaml": (686.0, 1130.0), "town05_like.yaml": (1018.0, 2101.0)}
TRAIN_SUITES = ("train_town01_like.yaml", "train_town02_like.yaml", "train_town03_like.yaml", "train_town05_like.yaml")
ALL_SUITES = (*EVAL_SUITES, *TRAIN_SUITES, "ci.yaml")
SCENARIO_TYPES = set(harness.suite.SCENARIO_TYPES)


def _load_checker():
    spec = importlib.util.spec_from_file_location("check_suites", NETWORKS / "check_suites.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("check_suites", mod)
    spec.loader.exec_module(mod)
    return mod


cs = _load_checker()


def _suite(name: str) -> dict:
    return yaml.safe_load((NETWORKS / name).read_text(encoding="utf-8"))


def _net(suite: dict):
    return cs.load_net(str(NETWORKS / suite["network"]))


@pytest.mark.parametrize("name", ALL_SUITES)
def test_suite_routes_are_connected_paths(name):
    suite = _suite(name)
    assert set(suite) <= {"name", "network", "step_length", "plan_every", "traffic", "routes", "carla_town",
                          "route_length"}
    assert suite["step_length"] == 0.05 and suite["plan_every"] == 2
    net = _net(suite)
    for route in suite["routes"]:
        edges = [net.getEdge(e) for e in route["edges"]]
        assert all(e.getFunction() == "" for e in edges), route["id"]
        for a, b in zip(edges, edges[1:], strict=False):
            assert b in a.getOutgoing(), f"{name}: {route['id']}: no connection {a.getID()} -> {b.getID()}"
            assert a.getConnections(b)[0].getDirection() not in ("t", "T"), f"{route['id']}: U-turn"
            assert not (a.getFromNode() == b.getToNode() and a.getToNode() == b.getFromNode()), route["id"]
        assert len(set(route["edges"])) == len(route["edges"]), f"{route['id']} repeats an edge"


@pytest.mark.parametrize("name", ALL_SUITES)
def test_suite_passes_the_checker(name):
    """Lengths within the suite's range, scenario triggers placed by the rules of check_suites.py."""
    assert cs.check_suite(NETWORKS / name, verbose=False) == []


@pytest.mark.parametrize("name", list(EVAL_SUITES))
def test_eval_route_lengths(name):
    lo, hi = EVAL_SUITES[name]
    suite = _suite(name)
    net = _net(suite)
    lengths = [cs.analyse_route(net, r["edges"]).length for r in suite["routes"]]
    assert len(lengths) == 6
    assert all(lo <= x <= hi for x in lengths), lengths
    mean = sum(lengths) / len(lengths)
    assert abs(mean - {"town01_like.yaml": 900.0, "town05_like.yaml": 1445.0}[name]) < 25.0, mean
    for r in suite["routes"]:
        assert len(r["scenarios"]) >= 3, r["id"]


def test_all_scenario_types_in_the_eval_suites():
    used = {s["type"] for name in EVAL_SUITES for r in _suite(name)["routes"] for s in r["scenarios"]}
    assert used == SCENARIO_TYPES


def test_training_suites_are_disjoint_from_evaluation():
    pairs = {}
    for name in EVAL_SUITES:
        s = _suite(name)
        pairs.setdefault(s["network"], set()).update((r["edges"][0], r["edges"][-1]) for r in s["routes"])
    total = 0
    for name in TRAIN_SUITES:
        s = _suite(name)
        total += len(s["routes"])
        own = [(r["edges"][0], r["edges"][-1]) for r in s["routes"]]
        assert len(set(own)) == len(own)
        assert not set(own) & pairs.get(s["network"], set()), name
        assert {sc["type"] for r in s["routes"] for sc in r["scenarios"]} <= SCENARIO_TYPES
    assert total >= 40


def test_ci_suite_covers_signal_stop_and_scenarios():
    suite = _suite("ci.yaml")
    net = _net(suite)
    assert 2 <= len(suite["routes"]) <= 3
    types = set()
    for r in suite["routes"]:
        info = cs.analyse_route(net, r["edges"])
        assert 300.0 <= info.length <= 500.0
        types |= {j.type for j in info.junctions}
    assert "traffic_light" in types and types & {"priority_stop", "allway_stop"}
    assert {s["type"] for r in suite["routes"] for s in r.get("scenarios", [])} >= {"ped_crossing", "lead_brake"}


def test_ci_suite_has_a_signal_route_the_ego_drives_alone():
    """The gate's red-light check needs the ego first at a red on every seed: one route past the signal, no
    background vehicles (the suite's pedestrians stay), starting on an approach that is red for the first 45 s."""
    suite = _suite("ci.yaml")
    net = _net(suite)
    alone = [r for r in suite["routes"] if r.get("traffic", {}).get("vehicles") == 0]
    assert len(alone) == 1
    info = cs.analyse_route(net, alone[0]["edges"])
    assert [j.type for j in info.junctions] == ["traffic_light"]
    approach, exit_edge = (net.getEdge(e) for e in alone[0]["edges"][:2])
    conn = approach.getConnections(exit_edge)[0]
    root = ET.parse(NETWORKS / suite["network"]).getroot()
    logic = next(t for t in root.iter("tlLogic") if t.get("id") == conn.getTLSID())
    first = next(logic.iter("phase"))
    assert first.get("state")[conn.getTLLinkIndex()] == "r" and float(first.get("duration")) >= 30


def test_suites_load_with_the_harness_loader():
    suite_mod = pytest.importorskip("harness.suite")
    for name in ALL_SUITES:
        s = suite_mod.load_suite(NETWORKS / name)
        assert s.network.is_file() and s.poly is not None


@pytest.mark.parametrize("town", TOWNS)
def test_nodes_typed_and_stop_links(town):
    net = sumolib.net.readNet(str(NETWORKS / f"{town}.net.xml"))
    for node in net.getNodes():
        assert node.getType() in ("traffic_light", "priority", "priority_stop", "allway_stop"), node.getID()
        if node.getType() == "priority_stop":
            states = {c.getState() for e in node.getIncoming() for ln in e.getLanes() for c in ln.getOutgoing()}
            assert "s" in states, node.getID()


def test_rebuild_ci_town_is_byte_identical(tmp_path):
    try:
        find_netconvert()
    except NetBuildError as exc:
        pytest.skip(str(exc))
    written = build_networks(SRC, tmp_path, ["ci_town"])
    assert [p.name for p in written] == ["ci_town.net.xml", "ci_town.poly.xml"]
    for p in written:
        assert p.read_bytes() == (NETWORKS / p.name).read_bytes(), p.name


def test_build_reports_bad_sources(tmp_path):
    try:
        find_netconvert()
    except NetBuildError as exc:
        pytest.skip(str(exc))
    town = tmp_path / "src" / "broken"
    town.mkdir(parents=True)
    (town / "broken.nod.xml").write_text('<nodes><node id="a" x="0" y="0" type="priority"/></nodes>\n')
    (town / "broken.edg.xml").write_text('<edges><edge id="ab" from="a" to="missing"/></edges>\n')
    with pytest.raises(NetBuildError, match="broken.edg.xml"):
        build_networks(tmp_path / "src", tmp_path / "out")


def _road_shapes(net) -> list:
    shapes = []
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            sh = lane.getShape()
            if edge.getFunction() == "walkingarea" and len(sh) >= 3:
                shapes.append(Polygon(sh).buffer(0))
            elif len(sh) >= 2:
                shapes.append(LineString(sh).buffer(lane.getWidth() / 2.0, cap_style="flat"))
    for node in net.getNodes():
        if len(node.getShape()) >= 3:
            shapes.append(Polygon(node.getShape()).buffer(0))
    return [s for s in shapes if not s.is_empty]


@pytest.mark.parametrize("town", TOWNS)
def test_polygons_clear_of_lanes_and_junctions(town):
    net = sumolib.net.readNet(str(NETWORKS / f"{town}.net.xml"), withInternal=True, withPedestrianConnections=True)
    tree = STRtree(_road_shapes(net))
    kinds = set()
    polys = ET.parse(NETWORKS / f"{town}.poly.xml").getroot().findall("poly")
    assert polys
    for p in polys:
        kinds.add(p.get("type"))
        poly = Polygon([tuple(map(float, xy.split(","))) for xy in p.get("shape").split()])
        assert poly.is_valid and poly.area > 0.05, p.get("id")
        hits = tree.query(poly, predicate="intersects")
        assert len(hits) == 0, f"{town}: {p.get('id')} overlaps a lane or junction"
    assert kinds == {"building", "pole"}


@pytest.mark.parametrize("town", TOWNS)
def test_polygon_clearances(town):
    """Buildings >= 3 m from every lane / sidewalk / junction; poles 1-2 m outside the road edge."""
    from harness.sumo.netbuild import road_area

    net = sumolib.net.readNet(str(NETWORKS / f"{town}.net.xml"), withInternal=True, withPedestrianConnections=True)
    road = road_area(net)
    for p in ET.parse(NETWORKS / f"{town}.poly.xml").getroot().findall("poly"):
        poly = Polygon([tuple(map(float, xy.split(","))) for xy in p.get("shape").split()])
        d = poly.distance(road)
        if p.get("type") == "building":
            assert d >= 3.0, (p.get("id"), d)
        else:
            assert 1.0 <= d <= 2.0, (p.get("id"), d)
            assert max(poly.bounds[2] - poly.bounds[0], poly.bounds[3] - poly.bounds[1]) < 0.5


def test_describe_suite_lists_every_route_as_the_harness_measures_it():
    from harness.report.suite_info import describe_suite, summarise_suite
    from harness.suite import load_suite
    from harness.sumo.routing import resolve_route

    text = describe_suite("ci")
    suite = load_suite("ci")
    _suite_obj, rows = summarise_suite("ci")
    for spec, row in zip(suite.routes, rows, strict=True):
        line = next(ln for ln in text.splitlines() if ln.strip().startswith(spec.id + " "))
        assert f"{resolve_route(suite, spec).length_m:.1f}" in line
        assert all(f"{s.type}@{s.at:g}" in line for s in spec.scenarios)
        # ci routes: the signal c and one stop sign; the signal route without background vehicles has no stop sign
        assert row.signals == 1 and row.stops == (0 if spec.traffic.vehicles == 0 else 1), line


def test_plot_suite_writes_a_png(tmp_path):
    pytest.importorskip("matplotlib")
    from harness.report.suite_info import plot_suite

    out = plot_suite("ci", tmp_path / "ci.png", dpi=40)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
