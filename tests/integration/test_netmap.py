"""load_static_map on tiny netgenerate grids (real SUMO files, sumolib), then a BEV on them."""

from __future__ import annotations

import math
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from harness.records import Boxes, EgoState, Snapshot
from harness.sense.bev import CH, ON, BevRenderer, BevSpec, pose_to_pixel
from harness.sense.static_map import StaticMap
from harness.sumo.netmap import load_static_map

pytestmark = pytest.mark.integration

BIN = Path(sys.executable).parent  # netgenerate ships in the venv (eclipse-sumo wheel)


def _netgenerate(out: Path, junction_type: str, lanes: int = 1) -> Path:
    exe = BIN / "netgenerate"
    if not exe.exists():
        pytest.skip(f"netgenerate not found in {BIN}")
    cmd = [
        str(exe),
        "--grid",
        "--grid.number",
        "3",
        "--grid.length",
        "100",
        "--default.lanenumber",
        str(lanes),
        "-j",
        junction_type,
        "--sidewalks.guess",
        "--crossings.guess",
        "--no-turnarounds",
        "-o",
        str(out),
    ]
    subprocess.run(cmd, check=True, capture_output=True, timeout=60)
    return out


@pytest.fixture(scope="module")
def tls_net(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return _netgenerate(tmp_path_factory.mktemp("tls") / "grid.net.xml", "traffic_light")


@pytest.fixture(scope="module")
def tls_map(tls_net: Path) -> StaticMap:
    return load_static_map(tls_net)


def _connections(net: Path) -> list[ET.Element]:
    """The net's connections out of normal lanes, read independently of sumolib."""
    return [c for c in ET.parse(net).getroot().iter("connection") if not c.get("from", "").startswith(":")]


def test_lanes_functions_and_flags(tls_map: StaticMap) -> None:
    functions = {lane.function for lane in tls_map.lanes}
    assert functions == {"normal", "internal", "crossing", "walkingarea"}
    normal = [lane for lane in tls_map.lanes if lane.function == "normal"]
    assert len(normal) == 2 * 24  # 12 two-way streets = 24 edges, sidewalk + one car lane each
    for lane in normal:  # with --sidewalks.guess lane 0 is the sidewalk
        assert (lane.walkable, lane.drivable) == ((True, False) if lane.index == 0 else (False, True)), lane.id
        assert lane.shape.shape[1] == 2 and len(lane.shape) >= 2 and lane.width > 0 and lane.speed > 0
    for lane in tls_map.lanes:
        if lane.function in ("crossing", "walkingarea"):
            assert lane.walkable and not lane.drivable, lane.id
        if lane.function == "internal":
            assert lane.id.startswith(":") and lane.edge_id.startswith(":")
    assert len(tls_map.junctions) == 9 and all(j.shape[1] == 2 and len(j) >= 3 for j in tls_map.junctions)
    xmin, ymin, xmax, ymax = tls_map.bounds
    assert (xmin, ymin, xmax, ymax) == pytest.approx((0.0, 0.0, 200.0, 200.0))


def test_tls_stop_lines_match_the_net_file(tls_net: Path, tls_map: StaticMap) -> None:
    expected: dict[str, tuple[str, set[int]]] = {}  # lane -> (tls id, link indices)
    for c in _connections(tls_net):
        if c.get("tl") and c.get("via") and c.get("fromLane") != "0":  # car links (lane 0 = sidewalk)
            lane = f"{c.get('from')}_{c.get('fromLane')}"
            expected.setdefault(lane, (str(c.get("tl")), set()))[1].add(int(str(c.get("linkIndex"))))
    assert expected
    got = {sl.lane_id: (sl.tls_id, set(sl.link_indices)) for sl in tls_map.stop_lines}
    assert got == expected
    assert all(sl.kind == "tls" for sl in tls_map.stop_lines)


def test_stop_line_geometry(tls_map: StaticMap) -> None:
    for sl in tls_map.stop_lines:
        lane = tls_map.lane(sl.lane_id)
        assert np.linalg.norm(sl.a - sl.b) == pytest.approx(lane.width)
        np.testing.assert_allclose(0.5 * (sl.a + sl.b), lane.shape[-1], atol=1e-9)
        d = lane.shape[-1] - lane.shape[-2]  # driving direction
        assert d[0] * (sl.a - sl.b)[1] - d[1] * (sl.a - sl.b)[0] > 0  # a is on the left of b


def test_priority_stop_only_minor_approaches(tmp_path: Path) -> None:
    net = _netgenerate(tmp_path / "ps.net.xml", "priority_stop", lanes=2)
    smap = load_static_map(net)
    stop_lanes = {f"{c.get('from')}_{c.get('fromLane')}" for c in _connections(net) if c.get("state") == "s"}
    car_lanes = {f"{c.get('from')}_{c.get('fromLane')}" for c in _connections(net) if c.get("via")}
    assert stop_lanes and car_lanes - stop_lanes  # SUMO made some approaches major
    assert {sl.lane_id for sl in smap.stop_lines} == stop_lanes
    assert all(sl.kind == "stop" and sl.tls_id == "" and sl.link_indices == () for sl in smap.stop_lines)


def test_allway_stop_every_approach(tmp_path: Path) -> None:
    net = _netgenerate(tmp_path / "aw.net.xml", "allway_stop")
    smap = load_static_map(net)
    car_lanes = {f"{c.get('from')}_{c.get('fromLane')}" for c in _connections(net) if c.get("via")}
    assert {sl.lane_id for sl in smap.stop_lines} == car_lanes
    assert all(sl.kind == "stop" for sl in smap.stop_lines)


def test_polygons_and_cache(tls_net: Path, tmp_path: Path) -> None:
    poly = tmp_path / "grid.poly.xml"
    poly.write_text(
        '<additional>\n  <poly id="b0" type="building" color="red" fill="1" '
        'shape="20,20 80,20 80,80 20,80 20,20"/>\n  <poly id="p0" type="pole" color="0,0,0" '
        'shape="12,12 12.3,12 12.3,12.3 12,12.3"/>\n</additional>\n'
    )
    smap = load_static_map(tls_net, poly)
    assert [(p.id, p.kind) for p in smap.polygons] == [("b0", "building"), ("p0", "pole")]
    assert smap.polygons[0].shape.shape == (5, 2)
    assert load_static_map(tls_net, poly) is smap  # cached on (path, mtime)
    assert not smap.lanes[0].shape.flags.writeable  # shared object: arrays are read-only
    with pytest.raises(FileNotFoundError):
        load_static_map(tmp_path / "missing.net.xml")


def test_bev_on_the_grid(tls_map: StaticMap) -> None:
    """An ego on a car lane, 30 m before a signalized junction: road under it, signal ahead."""
    lane = next(
        la
        for la in tls_map.lanes
        if la.function == "normal" and la.drivable and any(sl.lane_id == la.id for sl in tls_map.stop_lines)
    )
    end, d = lane.shape[-1], lane.shape[-1] - lane.shape[-2]
    yaw = math.atan2(d[1], d[0])
    pos = end - 30.0 * d / np.linalg.norm(d)  # [2] 30 m before the stop line
    ego = EgoState(float(pos[0]), float(pos[1]), yaw, 8.0)
    line = next(sl for sl in tls_map.stop_lines if sl.lane_id == lane.id)
    state = "r" * (max(line.link_indices) + 1)
    e = Boxes.empty()
    renderer = BevRenderer(tls_map, BevSpec())
    bev = renderer.render(Snapshot(0.0, ego, lane.id, None, e, e, e, {line.tls_id: state}), None, [])
    assert bev[CH["road"], 96, 64] == ON
    assert bev[CH["ego"], 96, 64] == ON
    col, row = pose_to_pixel(renderer.spec, 30.0, 0.0)  # the stop line, 60 px ahead
    assert bev[CH["tl_red"], int(row) - 1 : int(row) + 2, int(col)].any()
    assert not bev[CH["tl_green"]].any()
    assert bev[CH["lane_lines"]].any() and not bev[CH["stop_lines"]].any()
