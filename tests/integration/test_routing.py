"""resolve_route on tiny real SUMO networks (sumolib), and one libsumo frame round trip.

The grid is netgenerate's 3 x 3, 100 m apart: junction ``A0`` at (0, 0), ``B0`` at (100, 0),
``A1`` at (0, 100) ...; edge ``A0B0`` runs from A0 to B0. With --sidewalks.guess lane 0 of
every edge is a sidewalk and lane 1 the car lane.
"""

from __future__ import annotations

import math
import subprocess
import sys
import textwrap
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from harness.geometry import resample_polyline
from harness.route import COMMAND_LANE_FOLLOW, COMMAND_LEFT, COMMAND_RIGHT, COMMAND_STRAIGHT, Route
from harness.suite import Suite, SuiteError, load_suite
from harness.sumo.frames import centre_from_front, front_from_centre, sumo_angle_from_yaw, yaw_from_sumo_angle
from harness.sumo.routing import COMMAND_HORIZON_M, read_net, resolve_route

pytestmark = pytest.mark.integration

BIN = Path(sys.executable).parent  # netgenerate / netconvert ship in the venv (eclipse-sumo wheel)

# A0B0 east, left at B0 (T-junction: straight or left), straight at B1 (cross), right at B2
# (T-junction: left or right), then C2 (a corner: one way on, so no command), ending on C2C1.
TURNS = [A, B, C, D, E] = ["A0B0", "B0B1", "B1B2", "B2C2", "C2C1"]
EXPECTED_COMMAND = {"B0": COMMAND_LEFT, "B1": COMMAND_STRAIGHT, "B2": COMMAND_RIGHT, "C2": COMMAND_LANE_FOLLOW}


def _tool(name: str) -> Path:
    exe = BIN / name
    if not exe.exists():
        pytest.skip(f"{name} not found in {BIN}")
    return exe


def _grid(out: Path, junction_type: str = "traffic_light", sidewalks: bool = True) -> Path:
    cmd = [str(_tool("netgenerate")), "--grid", "--grid.number", "3", "--grid.length", "100",
           "--default.lanenumber", "1", "-j", junction_type, "--no-turnarounds", "-o", str(out)]
    if sidewalks:
        cmd += ["--sidewalks.guess", "--crossings.guess"]
    subprocess.run(cmd, check=True, capture_output=True, timeout=60)
    return out


@pytest.fixture(scope="module", params=["traffic_light", "priority"])
def grid(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Path:
    return _grid(tmp_path_factory.mktemp(f"grid_{request.param}") / "grid.net.xml", request.param)


@pytest.fixture(scope="module")
def split_net(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Two one-way roads that never meet: 'east' along y = 0 and 'west' along y = 50."""
    d = tmp_path_factory.mktemp("split")
    (d / "n.nod.xml").write_text(
        '<nodes>\n  <node id="n0" x="0" y="0"/><node id="n1" x="100" y="0"/>\n'
        '  <node id="n2" x="0" y="50"/><node id="n3" x="100" y="50"/>\n</nodes>\n')
    (d / "n.edg.xml").write_text(
        '<edges>\n  <edge id="east" from="n0" to="n1" numLanes="1" speed="13.89"/>\n'
        '  <edge id="west" from="n3" to="n2" numLanes="1" speed="13.89"/>\n</edges>\n')
    out = d / "split.net.xml"
    subprocess.run([str(_tool("netconvert")), "-n", str(d / "n.nod.xml"), "-e", str(d / "n.edg.xml"),
                    "-o", str(out)], check=True, capture_output=True, timeout=60)
    return out


def _suite(net: Path, routes_yaml: str) -> Suite:
    path = net.parent / f"suite_{abs(hash(routes_yaml))}.yaml"
    path.write_text(f"name: tiny\nnetwork: {net.name}\nroutes:\n" + textwrap.indent(textwrap.dedent(routes_yaml), "  "))
    return load_suite(path)


def _resolve(net: Path, routes_yaml: str) -> Route:
    suite = _suite(net, routes_yaml)
    return resolve_route(suite, suite.routes[0])


def _resolve_error(net: Path, routes_yaml: str) -> tuple[SuiteError, Suite]:
    suite = _suite(net, routes_yaml)
    with pytest.raises(SuiteError) as info:
        resolve_route(suite, suite.routes[0])
    return info.value, suite


def _assert_names(err: SuiteError, suite: Suite, route_id: str, field: str, value: str) -> None:
    msg = str(err)
    assert str(suite.path) in msg, msg
    assert repr(route_id) in msg, msg
    assert repr(field) in msg, msg
    assert value in msg, msg
    assert (err.route_id, err.field) == (route_id, field)


def _shape(net: Any, lane_id: str) -> np.ndarray:
    return np.asarray(net.getLane(lane_id).getShape(), dtype=np.float64)  # [P, 2]


def _lane_midpoint(net: Any, lane_id: str) -> list[float]:
    s = _shape(net, lane_id)
    return [float(v) for v in 0.5 * (s[0] + s[-1])]


# --- an edge path ----------------------------------------------------------------------------------


def test_edge_path_lanes_include_internal_lanes_that_chain_end_to_start(grid: Path) -> None:
    route = _resolve(grid, f"- id: turns\n  edges: {TURNS}\n")
    net = read_net(str(grid))
    assert route.edges == tuple(TURNS)
    normal = [ln for ln in route.lanes if not ln.startswith(":")]
    assert [net.getLane(ln).getEdge().getID() for ln in normal] == TURNS
    assert all(net.getLane(ln).allows("passenger") for ln in route.lanes)  # never the sidewalk
    for node in ("B0", "B1", "B2", "C2"):
        assert any(ln.startswith(f":{node}_") for ln in route.lanes), node
    assert route.lanes[0] == normal[0] and route.lanes[-1] == normal[-1]
    for a, b in zip(route.lanes, route.lanes[1:]):  # each lane ends where the next begins
        np.testing.assert_allclose(_shape(net, a)[-1], _shape(net, b)[0], atol=0.05, err_msg=f"{a} -> {b}")


def test_left_turn_keeps_both_internal_lanes(grid: Path) -> None:
    # regression: a left turn through an internal junction has two internal lanes; the second was
    # dropped and the route cut across the junction in a straight line
    route = _resolve(grid, "- id: left\n  edges: [A0B0, B0B1]\n")
    net = read_net(str(grid))
    (conn,) = [c for c in net.getEdge("A0B0").getConnections(net.getEdge("B0B1"))
               if c.getFromLane().allows("passenger")]
    internal = [ln for ln in route.lanes if ln.startswith(":")]
    # netgenerate gives the left turn at B0 an internal junction (for both junction types): the first
    # internal lane ends at the waiting position, a second one leads on to B0B1
    (onward,) = [c for c in net.getLane(conn.getViaLaneID()).getOutgoing()
                 if c.getToLane().getEdge().getID() == "B0B1"]
    second = onward.getViaLaneID()
    assert second.startswith(":B0_"), "the fixture lost its internal junction: this test would test nothing"
    assert internal == [conn.getViaLaneID(), second]
    # and the route's points run along the second lane instead of cutting across the junction
    along = resample_polyline(_shape(net, second), 0.5)  # [P, 2] the lane every 0.5 m
    gap = np.array([np.min(np.linalg.norm(route.points - p, axis=1)) for p in along])  # [P] [m]
    assert gap.max() < 0.6, gap  # route points lie on the lane, 1 m apart


def test_edge_path_length_is_the_sum_of_its_lanes(grid: Path) -> None:
    route = _resolve(grid, f"- id: turns\n  edges: {TURNS}\n")
    net = read_net(str(grid))
    lane_sum = sum(net.getLane(ln).getLength() for ln in route.lanes)  # [m] lanes + internal lanes
    assert route.length_m == pytest.approx(lane_sum, rel=0.005)
    np.testing.assert_allclose(route.points[0], _shape(net, route.lanes[0])[0], atol=1e-6)
    np.testing.assert_allclose(route.points[-1], _shape(net, route.lanes[-1])[-1], atol=1e-6)


def test_edge_path_points_are_1_m_apart(grid: Path) -> None:
    route = _resolve(grid, f"- id: turns\n  edges: {TURNS}\n")
    gaps = np.linalg.norm(np.diff(route.points, axis=0), axis=1)  # [M-1]
    assert route.points.shape[1] == 2 and route.points.dtype == np.float64
    assert gaps[:-1] == pytest.approx(np.ones(len(gaps) - 1), abs=0.05)  # 1 m of arc: chords a bit shorter
    assert 0.0 < gaps[-1] <= 1.0 + 1e-9
    assert route.commands.shape == route.lane_of_point.shape == (len(route.points),)
    assert route.commands.dtype == np.int8 and route.lane_of_point.dtype == np.int32


def test_lane_of_point_indexes_the_lane_under_each_point(grid: Path) -> None:
    route = _resolve(grid, f"- id: turns\n  edges: {TURNS}\n")
    net = read_net(str(grid))
    assert route.lane_of_point[0] == 0 and route.lane_of_point[-1] == len(route.lanes) - 1
    assert (np.diff(route.lane_of_point) >= 0).all()
    for p, k in zip(route.points, route.lane_of_point):
        shape = _shape(net, route.lanes[k])
        seg = [np.linalg.norm(p - (a + np.clip(np.dot(p - a, b - a) / max(np.dot(b - a, b - a), 1e-12), 0, 1)
                                   * (b - a))) for a, b in zip(shape, shape[1:])]
        assert min(seg) < 0.5, (p, route.lanes[k])


def test_commands_before_turns_at_junctions_with_a_choice(grid: Path) -> None:
    route = _resolve(grid, f"- id: turns\n  edges: {TURNS}\n")
    net = read_net(str(grid))
    lengths = np.array([net.getLane(ln).getLength() for ln in route.lanes])
    s_start = np.concatenate([[0.0], np.cumsum(lengths)])  # [len(lanes) + 1] arc length of each lane start
    s_pts = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(route.points, axis=0), axis=1))])  # [M]
    covered = np.zeros(len(s_pts), dtype=bool)
    for node, cmd in EXPECTED_COMMAND.items():
        ks = [k for k, ln in enumerate(route.lanes) if ln.startswith(f":{node}_")]
        entry, exit_ = s_start[ks[0]], s_start[ks[-1] + 1]  # [m] junction entry and exit along the route
        before = (s_pts > entry - COMMAND_HORIZON_M + 2.0) & (s_pts < exit_ - 1.0)
        assert (route.commands[before] == cmd).all(), (node, route.commands[before])
        covered |= (s_pts > entry - COMMAND_HORIZON_M - 2.0) & (s_pts < exit_ + 1.0)
    assert (route.commands[~covered] == COMMAND_LANE_FOLLOW).all()  # lane-follow everywhere else
    assert set(np.unique(route.commands)) == {0, 1, 2, 3}


def test_single_edge_route_is_all_lane_follow(grid: Path) -> None:
    route = _resolve(grid, "- id: one\n  edges: [B0B1]\n")
    net = read_net(str(grid))
    assert route.lanes == ("B0B1_1",)
    assert route.length_m == pytest.approx(net.getLane("B0B1_1").getLength(), rel=0.005)
    assert (route.commands == COMMAND_LANE_FOLLOW).all()


# --- waypoints -----------------------------------------------------------------------------------


def test_waypoints_are_joined_by_the_router(grid: Path) -> None:
    net = read_net(str(grid))
    wps = [_lane_midpoint(net, "A0B0_1"), _lane_midpoint(net, "B1B2_1"), _lane_midpoint(net, "B2C2_1")]
    wps[1][0] += 3.0  # a waypoint need not lie on the lane
    route = _resolve(grid, f"- id: sparse\n  waypoints: {wps}\n")
    assert route.edges == ("A0B0", "B0B1", "B1B2", "B2C2")  # B0B1 found by the router
    same = _resolve(grid, "- id: sparse\n  edges: [A0B0, B0B1, B1B2, B2C2]\n")
    assert route.lanes == same.lanes
    np.testing.assert_allclose(route.points, same.points)
    np.testing.assert_array_equal(route.commands, same.commands)


def test_waypoints_on_one_edge(grid: Path) -> None:
    net = read_net(str(grid))
    s = _shape(net, "A0B0_1")
    wps = [[float(s[0][0]) + 10, float(s[0][1])], [float(s[0][0]) + 60, float(s[0][1])]]
    assert _resolve(grid, f"- id: short\n  waypoints: {wps}\n").edges == ("A0B0",)


def test_waypoint_just_inside_a_junction_snaps_to_a_normal_edge(grid: Path) -> None:
    # regression: a waypoint on a junction's internal lane snapped to the internal edge, which the
    # edge-path check then rejected as disconnected
    net = read_net(str(grid))
    end = _shape(net, "A0B0_1")[-1]
    wps = [_lane_midpoint(net, "A0B0_1"), [float(end[0]) + 1.0, float(end[1])], _lane_midpoint(net, "B0C0_1")]
    route = _resolve(grid, f"- id: through\n  waypoints: {wps}\n")
    assert route.edges == ("A0B0", "B0C0")


# --- errors name file, route id, field and value ---------------------------------------------------------


def test_unknown_edge(grid: Path) -> None:
    err, suite = _resolve_error(grid, "- id: bad\n  edges: [A0B0, B0B1, NOPE]\n")
    _assert_names(err, suite, "bad", "edges[2]", "'NOPE'")


def test_pedestrian_only_edge_is_rejected(grid: Path) -> None:
    net = read_net(str(grid))
    walk = next(e.getID() for e in net.getEdges() if e.getFunction() == "walkingarea"
                or (not e.getID().startswith(":") and not any(ln.allows("passenger") for ln in e.getLanes())))
    err, suite = _resolve_error(grid, f"- id: walk\n  edges: ['{walk}']\n")
    _assert_names(err, suite, "walk", "edges[0]", repr(walk))


@pytest.mark.parametrize("edges", [["A0B0", "B1B2"], ["A0B0", "B0A0"], ["B0B1", "A0B0"]],
                         ids=["gap", "u-turn", "backwards"])
def test_disconnected_edges(grid: Path, edges: list[str]) -> None:
    err, suite = _resolve_error(grid, f"- id: gap\n  edges: {edges}\n")
    _assert_names(err, suite, "gap", "edges[1]", repr(edges[1]))
    assert "not connected" in str(err)


def test_waypoint_far_from_any_lane(grid: Path) -> None:
    net = read_net(str(grid))
    err, suite = _resolve_error(grid, f"- id: far\n  waypoints: [{_lane_midpoint(net, 'A0B0_1')}, [50, 50]]\n")
    _assert_names(err, suite, "far", "waypoints[1]", "[50.0, 50.0]")


def test_unroutable_waypoints(split_net: Path) -> None:
    err, suite = _resolve_error(split_net, "- id: island\n  waypoints: [[50, -1.6], [50, 51.6]]\n")
    _assert_names(err, suite, "island", "waypoints[0..1]", "[[50.0, -1.6], [50.0, 51.6]]")


def test_disconnected_edges_on_a_split_network(split_net: Path) -> None:
    err, suite = _resolve_error(split_net, "- id: island\n  edges: [east, west]\n")
    _assert_names(err, suite, "island", "edges[1]", "'west'")


# --- SUMO frame round trip through libsumo ------------------------------------------------------------


def test_libsumo_move_to_xy_round_trip(tmp_path: Path) -> None:
    """moveToXY at front_from_centre / sumo_angle_from_yaw, step, read back: the commanded centre and yaw."""
    import libsumo

    net = _grid(tmp_path / "plain.net.xml", sidewalks=False)
    libsumo.start(["sumo", "-n", str(net), "--no-step-log", "true", "--no-warnings", "true",
                   "--step-length", "0.05", "--collision.action", "none"])
    try:
        libsumo.route.add("r", ["A0B0", "B0B1"])
        libsumo.vehicle.add("ego", "r", departSpeed="0")
        libsumo.simulationStep()
        length = libsumo.vehicle.getLength("ego")  # [m]
        poses = [(50.0, -1.6, 0.0), (101.6, 40.0, math.pi / 2), (60.3, 3.7, 2.5), (130.0, -40.0, -2.0),
                 (70.0, 5.0, -math.pi), (20.0, 20.0, math.radians(359.99 - 270.0))]
        for x, y, yaw in poses:
            fx, fy = front_from_centre(x, y, yaw, length)
            libsumo.vehicle.moveToXY("ego", "", -1, fx, fy, sumo_angle_from_yaw(yaw), keepRoute=2)
            libsumo.simulationStep()
            px, py = libsumo.vehicle.getPosition("ego")
            yaw_back = yaw_from_sumo_angle(libsumo.vehicle.getAngle("ego"))
            cx, cy = centre_from_front(px, py, yaw_back, length)
            assert (cx, cy) == pytest.approx((x, y), abs=1e-6)
            assert abs(math.remainder(yaw_back - yaw, 2 * math.pi)) < 1e-6
    finally:
        libsumo.close()
