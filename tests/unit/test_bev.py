"""BEV rasterizer on a hand-built map (no SUMO): pixel convention, channels, manifest."""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np
import pytest

from harness.records import Boxes, EgoState, LinkAhead, Snapshot
from harness.sense.bev import (
    CH,
    CHANNELS,
    ON,
    BevRenderer,
    BevSpec,
    bev_to_rgb,
    ego_to_pixels,
    pixel_to_pose,
    pose_to_pixel,
    save_bev_png,
)
from harness.sense.static_map import LaneGeom, StaticMap, StopLine

LANE_W = 3.5  # [m]
EGO = EgoState(x=0.0, y=-1.5, yaw=0.0, speed=5.0)  # near the centre of lane e_0, facing +x


def _lane(
    lane_id: str, pts: list[tuple[float, float]], drivable: bool = True, function: str = "normal", width: float = LANE_W
) -> LaneGeom:
    return LaneGeom(
        lane_id,
        lane_id.rsplit("_", 1)[0],
        0,
        np.array(pts, dtype=np.float64),
        width,
        13.9,
        function,
        drivable,
        not drivable,
    )


def _toy_map() -> StaticMap:
    """Two 3.5 m lanes eastbound along y in [-3.5, 3.5], a sidewalk south of them, a tls stop
    line across e_0 at x = 20 m, a stop-sign line across e_1 at x = 30 m, and a junction."""
    lanes = (
        _lane("e_0", [(-100.0, -1.75), (100.0, -1.75)]),
        _lane("e_1", [(-100.0, 1.75), (100.0, 1.75)]),
        _lane("s_0", [(-100.0, -4.5), (100.0, -4.5)], drivable=False, width=2.0),
        _lane(":j_0", [(60.0, -1.75), (70.0, -1.75)], function="internal"),
        _lane(":j_w0", [(60.0, -10.0), (64.0, -10.0), (64.0, -6.0), (60.0, -6.0)], False, "walkingarea"),
    )
    stop_lines = (
        StopLine("e_0", np.array([20.0, 0.0]), np.array([20.0, -3.5]), "tls", "J", (0, 1)),
        StopLine("e_1", np.array([30.0, 3.5]), np.array([30.0, 0.0]), "stop", "", ()),
    )
    junctions = (
        np.array([(60.0, -10.0), (70.0, -10.0), (70.0, 4.0), (60.0, 4.0)]),  # touches :j_0
        np.array([(-60.0, -30.0), (-50.0, -30.0), (-50.0, -20.0), (-60.0, -20.0)]),  # no lane
    )
    return StaticMap("toy.net.xml", lanes, junctions, stop_lines, (), (-100.0, -10.0, 100.0, 4.0))


@pytest.fixture(scope="module")
def renderer() -> BevRenderer:
    return BevRenderer(_toy_map(), BevSpec())


def _boxes(xy: list[tuple[float, float]], yaw: float = 0.0, length: float = 4.9, width: float = 2.1) -> Boxes:
    n = len(xy)
    return Boxes(
        tuple(f"a{i}" for i in range(n)),
        np.array(xy, dtype=np.float64).reshape(n, 2),
        np.full(n, yaw),
        np.full(n, length),
        np.full(n, width),
        np.zeros(n),
    )


def _snap(
    ego: EgoState = EGO,
    t: float = 1.0,
    vehicles: Boxes | None = None,
    pedestrians: Boxes | None = None,
    obstacles: Boxes | None = None,
    tls: dict[str, str] | None = None,
    link_ahead: LinkAhead | None = None,
) -> Snapshot:
    e = Boxes.empty()
    return Snapshot(t, ego, "e_0", link_ahead, vehicles or e, pedestrians or e, obstacles or e, tls or {})


def _centre(mask: np.ndarray) -> tuple[float, float]:
    """(col, row) centroid of the set pixels [px]."""
    rows, cols = np.nonzero(mask)
    assert len(rows), "channel is empty"
    return float(cols.mean()), float(rows.mean())


# --- spec, manifest, pixels ------------------------------------------------------------


def test_spec_defaults_scale_with_size() -> None:
    assert (BevSpec().ego_col, BevSpec().ego_row) == (64, 96)
    assert (BevSpec(size_px=256).ego_col, BevSpec(size_px=256).ego_row) == (128, 192)
    assert BevSpec(size_px=64, ego_row=40).ego_row == 40
    with pytest.raises(ValueError, match="ego_row"):
        BevSpec(ego_row=128)


def test_render_shape_dtype_values_and_channels(renderer: BevRenderer) -> None:
    bev = renderer.render(_snap(vehicles=_boxes([(10.0, -1.5)])), np.array([[0.0, -1.5], [40.0, -1.5]]), [])
    assert bev.shape == (14, 128, 128) and bev.dtype == np.uint8
    assert set(np.unique(bev).tolist()) <= {0, ON}
    assert len(CHANNELS) == 14 and CHANNELS[0] == "road" and CHANNELS[-1] == "ego"
    assert BevSpec().manifest()["channels"] == list(CHANNELS)


def test_manifest_round_trip_and_rejects_wrong_size() -> None:
    spec = BevSpec()
    manifest = spec.manifest()
    spec.check_manifest(manifest)
    assert BevSpec.from_manifest(manifest) == spec
    with pytest.raises(ValueError, match="size_px"):
        spec.check_manifest({**manifest, "size_px": 256})
    with pytest.raises(ValueError, match="m_per_px"):
        spec.check_manifest({**manifest, "m_per_px": 0.25})
    with pytest.raises(ValueError, match="channels"):
        spec.check_manifest({**manifest, "channels": list(CHANNELS[::-1])})
    with pytest.raises(ValueError, match="version"):
        spec.check_manifest({k: v for k, v in manifest.items() if k != "version"})


def test_pose_to_pixel_and_inverse() -> None:
    spec = BevSpec()
    assert pose_to_pixel(spec, 0.0, 0.0) == (64.0, 96.0)
    assert pose_to_pixel(spec, 10.0, 0.0) == (64.0, 76.0)  # 10 m ahead -> 20 px up
    assert pose_to_pixel(spec, 0.0, 4.0) == (56.0, 96.0)  # 4 m left -> 8 px left
    assert pose_to_pixel(spec, -2.0, -3.0) == (70.0, 100.0)  # behind and right
    for x, y in [(1.25, -7.5), (-16.0, 30.0), (47.9, 0.1)]:
        col, row = pose_to_pixel(spec, x, y)
        assert pixel_to_pose(spec, col, row) == pytest.approx((x, y))
    pts = np.array([[10.0, 0.0], [0.0, 4.0]])
    np.testing.assert_allclose(ego_to_pixels(spec, pts), [[64.0, 76.0], [56.0, 96.0]])


# --- actors ----------------------------------------------------------------------------


def test_ego_box_centred_and_pointing_up(renderer: BevRenderer) -> None:
    ego = renderer.render(_snap(), None, [])[CH["ego"]]
    assert _centre(ego) == (64.0, 96.0)
    rows, cols = np.nonzero(ego)
    assert rows.max() - rows.min() > 2 * (cols.max() - cols.min())  # long axis vertical = heading up
    assert (rows.min(), rows.max(), cols.min(), cols.max()) == (91, 101, 62, 66)  # 4.9 x 2.1 m


def test_vehicle_10m_ahead_is_20px_above_ego(renderer: BevRenderer) -> None:
    veh = renderer.render(_snap(vehicles=_boxes([(10.0, -1.5)])), None, [])[CH["vehicles"]]
    assert _centre(veh) == (64.0, 76.0)  # exact: one pixel off fails
    rows, _ = np.nonzero(veh)
    assert (rows.min(), rows.max()) == (71, 81)


def test_vehicle_4m_left_is_8px_left(renderer: BevRenderer) -> None:
    veh = renderer.render(_snap(vehicles=_boxes([(0.0, 2.5)])), None, [])[CH["vehicles"]]
    assert _centre(veh) == (56.0, 96.0)


def test_rotated_actor_box_follows_relative_heading(renderer: BevRenderer) -> None:
    # a car 10 m ahead driving across (world yaw +90 deg = to the ego's left): a horizontal box
    veh = renderer.render(_snap(vehicles=_boxes([(10.0, -1.5)], yaw=math.pi / 2)), None, [])[CH["vehicles"]]
    rows, cols = np.nonzero(veh)
    assert _centre(veh) == (64.0, 76.0)
    assert cols.max() - cols.min() > 2 * (rows.max() - rows.min())


def test_pedestrians_inflated_and_obstacles(renderer: BevRenderer) -> None:
    peds = _boxes([(6.0, -1.5)], length=0.3, width=0.3)
    bev = renderer.render(_snap(pedestrians=peds, obstacles=_boxes([(20.0, 2.5)])), None, [])
    rows, cols = np.nonzero(bev[CH["pedestrians"]])
    assert rows.max() - rows.min() + 1 >= 0.8 / 0.5 and cols.max() - cols.min() + 1 >= 0.8 / 0.5
    assert _centre(bev[CH["pedestrians"]]) == (64.0, 84.0)
    assert _centre(bev[CH["obstacles"]]) == (56.0, 56.0)
    assert not bev[CH["vehicles"]].any()


def test_actor_out_of_view_is_not_drawn(renderer: BevRenderer) -> None:
    bev = renderer.render(_snap(vehicles=_boxes([(-30.0, -1.5), (200.0, 0.0)])), None, [])
    assert not bev[CH["vehicles"]].any()


def test_history_channels_show_old_positions(renderer: BevRenderer) -> None:
    # a car ahead moving at 10 m/s: at t it is at x = 10 + 10 t; now t = 1.0 (x = 20)
    history = [
        _snap(
            t=0.05 * k,
            vehicles=_boxes([(10.0 + 0.5 * k, -1.5)]),
            pedestrians=_boxes([(5.0, 0.5 + 0.05 * k)], length=0.5, width=0.5),
        )
        for k in range(20)
    ]
    now = _snap(t=1.0, vehicles=_boxes([(20.0, -1.5)]), pedestrians=_boxes([(5.0, 1.5)], length=0.5, width=0.5))
    bev = renderer.render(now, None, history)
    assert _centre(bev[CH["vehicles"]]) == (64.0, 56.0)  # x = 20 m
    assert _centre(bev[CH["vehicles_-0.5s"]]) == (64.0, 66.0)  # x = 15 m (t = 0.5)
    assert _centre(bev[CH["vehicles_-1.0s"]]) == (64.0, 76.0)  # x = 10 m (t = 0.0)
    assert _centre(bev[CH["pedestrians"]]) == (58.0, 86.0)  # y = 1.5 -> 3 m left of the ego
    assert _centre(bev[CH["pedestrians_-0.5s"]]) == (59.0, 86.0)  # y = 0.5 + 0.5 = 1.0
    assert _centre(bev[CH["pedestrians_-1.0s"]]) == (60.0, 86.0)  # y = 0.5
    # no history: the history channels stay empty
    assert not renderer.render(now, None, [])[CH["vehicles_-0.5s"]].any()


def test_history_drawn_in_current_ego_frame(renderer: BevRenderer) -> None:
    parked = _boxes([(10.0, -1.5)])
    history = [_snap(ego=EgoState(-5.0, -1.5, 0.0, 5.0), t=0.5, vehicles=parked)]
    bev = renderer.render(_snap(t=1.0, vehicles=parked), None, history)
    np.testing.assert_array_equal(bev[CH["vehicles_-0.5s"]], bev[CH["vehicles"]])


# --- static layers and signals ---------------------------------------------------------


def test_static_layers(renderer: BevRenderer) -> None:
    bev = renderer.render(_snap(), None, [])
    road, lines, stops = bev[CH["road"]], bev[CH["lane_lines"]], bev[CH["stop_lines"]]
    assert road[96, 64] == ON  # under the ego
    assert road[96, 64 + 8] == 0  # 4 m right of the ego: the sidewalk (y = -5.5)
    assert road[96, 64 - 8] == ON  # 4 m left: lane e_1
    assert lines[96, 61] == ON  # y = 0: between e_0 and e_1 (1.5 m left of the ego)
    assert lines[96, 64] == 0
    # stop sign line across e_1 at x = 30 m -> row 36, columns of y in [0, 3.5]
    rows, cols = np.nonzero(stops)
    assert rows.min() >= 35 and rows.max() <= 37 and cols.min() >= 53 and cols.max() <= 62
    assert not bev[CH["tl_red"]].any() and not bev[CH["tl_green"]].any()  # no signal states


def test_junction_area_is_road_only_where_drivable_lanes_are(renderer: BevRenderer) -> None:
    bev = renderer.render(_snap(ego=EgoState(55.0, -1.5, 0.0, 0.0)), None, [])
    road = bev[CH["road"]]
    col, row = pose_to_pixel(renderer.spec, 10.0, 5.0)  # world (65, 3.5): inside the junction
    assert road[int(row), int(col)] == ON
    col, row = pose_to_pixel(renderer.spec, 7.0, -6.5)  # world (62, -8): its walking area
    assert road[int(row), int(col)] == 0
    col, row = pose_to_pixel(renderer.spec, 12.0, -6.5)  # world (67, -8): junction, not walking area
    assert road[int(row), int(col)] == ON
    bev = renderer.render(_snap(ego=EgoState(-55.0, -25.0, 0.0, 0.0)), None, [])
    assert bev[CH["road"]][96, 64] == 0  # inside a junction that no drivable lane touches


@pytest.mark.parametrize(
    ("state", "red", "green"),
    [("rr", True, False), ("yy", True, False), ("GG", False, True), ("gr", True, True), ("oo", False, False)],
)
def test_tls_stop_line_channel_follows_state(renderer: BevRenderer, state: str, red: bool, green: bool) -> None:
    bev = renderer.render(_snap(tls={"J": state}), None, [])
    assert bev[CH["tl_red"]].any() == red and bev[CH["tl_green"]].any() == green
    if red:  # across e_0 at x = 20 m -> row 56; e_0 spans y in [-3.5, 0] -> cols 61..68
        rows, cols = np.nonzero(bev[CH["tl_red"]])
        assert rows.min() >= 55 and rows.max() <= 57 and cols.min() >= 60 and cols.max() <= 69
        assert 56 in rows


def test_own_lane_uses_the_link_ahead(renderer: BevRenderer) -> None:
    ahead = LinkAhead("e_0", ":J_1_0", "G", "J", 17.5)
    bev = renderer.render(_snap(tls={"J": "rG"}, link_ahead=ahead), None, [])
    assert bev[CH["tl_green"]].any() and not bev[CH["tl_red"]].any()


def test_route_channel(renderer: BevRenderer) -> None:
    route = np.array([[0.0, -1.5], [20.0, -1.5], [30.0, 1.5]])
    r = renderer.render(_snap(), route, [])[CH["route"]]
    assert r[86, 64] == ON and r[86, 64 - 3] == ON and r[86, 64 + 3] == ON  # ~7 px wide
    assert r[86, 64 + 6] == 0 and r[86, 64 - 6] == 0
    assert not renderer.render(_snap(), None, [])[CH["route"]].any()


def test_rotating_the_ego_rotates_the_world(renderer: BevRenderer) -> None:
    """Ego facing +y instead of +x: what was ahead is now on its right (clockwise rot90)."""
    cars = Boxes(
        ("a", "b"),
        np.array([[10.0, -1.5], [-3.0, 6.0]]),
        np.array([0.0, math.pi / 2]),
        np.array([4.9, 4.5]),
        np.array([2.1, 1.8]),
        np.zeros(2),
    )
    a = renderer.render(_snap(vehicles=cars, tls={"J": "r"}), None, [])
    b = renderer.render(_snap(ego=EgoState(0.0, -1.5, math.pi / 2, 5.0), vehicles=cars, tls={"J": "r"}), None, [])
    win = np.s_[96 - 31 : 96 + 32, 64 - 31 : 64 + 32]  # 63 x 63 around the ego pixel
    for name in ("road", "lane_lines", "vehicles", "stop_lines"):
        np.testing.assert_array_equal(b[CH[name]][win], np.rot90(a[CH[name]][win], k=-1), err_msg=name)
    assert _centre(b[CH["vehicles"]] * (np.arange(128)[None, :] > 70)) == (84.0, 96.0)  # 10 m to the right


def test_render_is_pure(renderer: BevRenderer) -> None:
    snap = _snap(vehicles=_boxes([(10.0, -1.5)]), tls={"J": "r"})
    route = np.array([[0.0, -1.5], [40.0, -1.5]])
    route_copy = route.copy()
    np.testing.assert_array_equal(renderer.render(snap, route, [snap]), renderer.render(snap, route, [snap]))
    np.testing.assert_array_equal(route, route_copy)


# --- for humans ------------------------------------------------------------------------


def test_rgb_and_png(renderer: BevRenderer, tmp_path: Path) -> None:
    bev = renderer.render(_snap(vehicles=_boxes([(10.0, -1.5)])), np.array([[0.0, -1.5], [40.0, -1.5]]), [])
    rgb = bev_to_rgb(bev)
    assert rgb.shape == (128, 128, 3) and rgb.dtype == np.uint8
    assert tuple(rgb[96, 64]) == (0, 230, 0) and tuple(rgb[91, 64]) == (255, 255, 255)  # ego fill, outline
    assert tuple(rgb[76, 64]) == (40, 90, 255)  # vehicle blue
    save_bev_png(tmp_path / "bev.png", bev, scale=4)
    img = cv2.imread(str(tmp_path / "bev.png"))
    assert img is not None and img.shape == (512, 512, 3)
    with pytest.raises(ValueError):
        bev_to_rgb(bev[:3])
