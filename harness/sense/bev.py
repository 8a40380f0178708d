"""Bird's-eye-view rasterizer (SPEC §5): Snapshot -> uint8 [14, H, W]. Pure numpy + cv2.

One cohesive thing, hence its length: the channel manifest, the pixel convention, the static layers'
pre-rendering and the per-tick actor drawing of one rasterizer.

Pixel convention (tested in tests/unit/test_bev.py):

- Ego frame: x forward, y left [m], origin at the ego's geometric centre.
- Image: ``bev[c, row, col]``; the ego centre is the centre of pixel (``ego_col``,
  ``ego_row``) = (64, 96) at the defaults; heading up: row decreases going forward
  (+x ego), column increases going right (−y ego). Pixel centres sit at integer
  (col, row); ``pose_to_pixel`` / ``pixel_to_pose`` convert, 1 px = ``m_per_px`` m.
- Values are 0 or 255 (``ON``), so a channel is a valid 8-bit PNG as it is.
- Boxes are filled with ``cv2.fillConvexPoly`` at 1/8 px precision (``shift=3``);
  OpenCV's fill rule sets the pixels a box touches, so a box looks ≈ 1 px larger than
  its footprint (a 4.9 m car centred on a pixel spans 11 rows, symmetric about it).

Static layers (road, lane_lines, stop_lines) are rasterised once per (map, spec) into a
north-up world image whose bit k holds layer k (:class:`StaticRaster`); each tick one
nearest-neighbour ``cv2.warpAffine`` brings that image into the ego frame.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar, TypeVar

import cv2
import numpy as np

from harness.geometry import box_corners, world_to_ego
from harness.records import Boxes, EgoState, Snapshot
from harness.sense.static_map import StaticMap, StopLine

BEV_VERSION = "bev-v1"  # bump whenever what a channel means or how it is drawn changes
CHANNELS: tuple[str, ...] = (
    "road",
    "lane_lines",
    "route",
    "vehicles",
    "vehicles_-0.5s",
    "vehicles_-1.0s",
    "pedestrians",
    "pedestrians_-0.5s",
    "pedestrians_-1.0s",
    "obstacles",
    "tl_red",
    "tl_green",
    "stop_lines",
    "ego",
)
CH: dict[str, int] = {name: i for i, name in enumerate(CHANNELS)}  # channel name -> index
ON = 255  # value of a set pixel (0 elsewhere)

ROUTE_WIDTH_M = 3.5  # [m] width the route polyline is drawn with (about one lane)
PEDESTRIAN_MIN_SIZE_M = 0.8  # [m] pedestrian boxes inflated to at least this (as Roach)
STOP_LINE_PX = 2  # [px] thickness of stop lines (static and signal ones)
HISTORY_OFFSETS_S = (0.5, 1.0)  # [s] look-back of the *_-0.5s / *_-1.0s channels
RED_STATES = "rRyYu"  # SUMO signal chars drawn in tl_red (red, yellow, red-yellow)
GREEN_STATES = "gG"  # SUMO signal chars drawn in tl_green
STATIC_BITS: dict[str, int] = {"road": 1, "lane_lines": 2, "stop_lines": 4}  # bit masks

_UNPACK_LUT: dict[str, np.ndarray] = {  # uint8 [256]: bit image value -> 0 / ON, per layer
    name: np.where(np.arange(256) & bit, ON, 0).astype(np.uint8) for name, bit in STATIC_BITS.items()
}
_SHIFT = 3  # cv2 fractional bits
_SUB = float(1 << _SHIFT)  # sub-pixel scale
_MAX_RASTER_PX = 32767  # cv2.warpAffine/remap coordinate limit


@dataclass(frozen=True)
class BevSpec:
    """Size, resolution and ego placement of the BEV; saved with every model checkpoint."""

    size_px: int = 128  # [px] H = W
    m_per_px: float = 0.5  # [m/px]
    ego_col: int = -1  # [px] column of the ego centre; -1 -> size_px // 2 (64)
    ego_row: int = -1  # [px] row of the ego centre; -1 -> size_px * 3 // 4 (96)
    version: str = BEV_VERSION
    channels: ClassVar[tuple[str, ...]] = CHANNELS

    def __post_init__(self) -> None:
        if self.size_px <= 0 or self.m_per_px <= 0:
            raise ValueError(f"BevSpec: size_px and m_per_px must be > 0, got {self.size_px}, {self.m_per_px}")
        if self.ego_col == -1:
            object.__setattr__(self, "ego_col", self.size_px // 2)
        if self.ego_row == -1:
            object.__setattr__(self, "ego_row", self.size_px * 3 // 4)
        for name in ("ego_col", "ego_row"):
            if not 0 <= getattr(self, name) < self.size_px:
                raise ValueError(f"BevSpec.{name} = {getattr(self, name)} is outside [0, {self.size_px})")

    @property
    def shape(self) -> tuple[int, int, int]:
        """(C, H, W) of a rendered BEV."""
        return len(CHANNELS), self.size_px, self.size_px

    def manifest(self) -> dict[str, object]:
        """JSON-friendly description, saved with model checkpoints."""
        return {
            "channels": list(CHANNELS),
            "size_px": self.size_px,
            "m_per_px": self.m_per_px,
            "ego_col": self.ego_col,
            "ego_row": self.ego_row,
            "version": self.version,
        }

    def check_manifest(self, manifest: Mapping[str, object]) -> None:
        """Raise ValueError naming the first field where ``manifest`` differs from this spec."""
        for key, want in self.manifest().items():
            if key not in manifest:
                raise ValueError(f"BEV manifest lacks field {key!r} (expected {want!r})")
            got = manifest[key]
            same = (
                isinstance(got, (int, float)) and math.isclose(float(got), float(want), rel_tol=1e-9)
                if key == "m_per_px" and isinstance(want, float)
                else (list(got) if isinstance(got, (list, tuple)) else got) == want
            )
            if not same:
                raise ValueError(f"BEV manifest field {key!r} is {got!r}, this renderer has {want!r}")

    @staticmethod
    def from_manifest(manifest: Mapping[str, object]) -> BevSpec:
        """The spec a checkpoint was trained with (its channel list must be ours)."""
        try:
            spec = BevSpec(
                size_px=int(manifest["size_px"]),  # type: ignore[call-overload]
                m_per_px=float(manifest["m_per_px"]),  # type: ignore[arg-type]
                ego_col=int(manifest["ego_col"]),  # type: ignore[call-overload]
                ego_row=int(manifest["ego_row"]),  # type: ignore[call-overload]
                version=str(manifest["version"]),
            )
        except KeyError as e:
            raise ValueError(f"BEV manifest lacks field {e.args[0]!r}") from None
        spec.check_manifest(manifest)
        return spec


# --- pixel <-> ego frame -------------------------------------------------------------


def pose_to_pixel(spec: BevSpec, x_ego: float, y_ego: float) -> tuple[float, float]:
    """Ego-frame point [m] -> (col, row) [px] (float; pixel centres are integers)."""
    return spec.ego_col - y_ego / spec.m_per_px, spec.ego_row - x_ego / spec.m_per_px


_Px = TypeVar("_Px", float, np.ndarray)


def pixel_to_pose(spec: BevSpec, col: _Px, row: _Px) -> tuple[_Px, _Px]:
    """(col, row) [px] -> ego-frame point (x forward, y left) [m]; inverse of pose_to_pixel. Scalars or
    float arrays of one shape (then arrays of that shape)."""
    return (spec.ego_row - row) * spec.m_per_px, (spec.ego_col - col) * spec.m_per_px


def ego_to_pixels(spec: BevSpec, points: np.ndarray) -> np.ndarray:
    """Ego-frame points float [..., 2] [m] -> (col, row) float [..., 2] [px]."""
    p = np.asarray(points, dtype=np.float64)
    return np.stack([spec.ego_col - p[..., 1] / spec.m_per_px, spec.ego_row - p[..., 0] / spec.m_per_px], -1)


def _fixed(px: np.ndarray) -> np.ndarray:
    """Float pixel coordinates [..., 2] -> int32 [..., 2] with _SHIFT fractional bits."""
    return np.rint(px * _SUB).astype(np.int32)


# --- static layers -------------------------------------------------------------------


def _offset_polyline(points: np.ndarray, d: float) -> np.ndarray:
    """Polyline float [P, 2] shifted by ``d`` to its left (negative: right), mitred joins."""
    seg = np.diff(points, axis=0)  # [P-1, 2]
    seg = seg / np.maximum(np.linalg.norm(seg, axis=1, keepdims=True), 1e-9)
    n = np.stack([-seg[:, 1], seg[:, 0]], axis=1)  # [P-1, 2] left normals
    nv = np.vstack([n[:1], n[:-1] + n[1:], n[-1:]])  # [P, 2] vertex normals (unnormalised)
    nv /= np.maximum(np.linalg.norm(nv, axis=1, keepdims=True), 1e-9)
    cos_half = np.einsum("pd,pd->p", nv, np.vstack([n[:1], n]))  # [P] cos of half the turn
    return points + nv * (d / np.maximum(cos_half, 0.5))[:, None]


class StaticRaster:
    """Static layers of one map, bit-packed (STATIC_BITS) into a north-up world image.

    World point (X, Y) lies at raster (col, row) = ((X − x0) / m, (y1 − Y) / m), m = m_per_px.
    """

    def __init__(self, static_map: StaticMap, spec: BevSpec, margin_m: float = 5.0) -> None:
        self.spec = spec
        m = spec.m_per_px
        pts = [lane.shape for lane in static_map.lanes] + list(static_map.junctions)
        allp = np.vstack(pts) if pts else np.zeros((1, 2))  # [P, 2] [m]
        lo, hi = allp.min(0) - margin_m, allp.max(0) + margin_m
        self.x0 = math.floor(lo[0] / m) * m  # [m] world x of raster column 0 (grid-aligned)
        self.y1 = math.ceil(hi[1] / m) * m  # [m] world y of raster row 0
        w = int(math.ceil((hi[0] - self.x0) / m)) + 1
        h = int(math.ceil((self.y1 - lo[1]) / m)) + 1
        if max(w, h) > _MAX_RASTER_PX:
            raise ValueError(f"network is too large for a {m} m/px static raster ({w} x {h} px)")
        road = self._road(static_map, (h, w))
        lines = np.zeros((h, w), np.uint8)
        for lane in static_map.lanes:
            if lane.function == "normal" and lane.drivable and len(lane.shape) >= 2:
                for side in (0.5, -0.5):
                    px = _fixed(self.to_raster(_offset_polyline(lane.shape, side * lane.width)))
                    cv2.polylines(lines, [px.reshape(-1, 1, 2)], False, 1, 1, cv2.LINE_8, _SHIFT)
        stops = np.zeros((h, w), np.uint8)
        for sl in static_map.stop_lines:
            if sl.kind == "stop":
                a, b = _fixed(self.to_raster(np.stack([sl.a, sl.b])))
                cv2.line(stops, tuple(a), tuple(b), 1, STOP_LINE_PX, cv2.LINE_8, _SHIFT)
        self.image = (  # uint8 [h, w] bit-packed static layers
            road * STATIC_BITS["road"] | lines * STATIC_BITS["lane_lines"] | stops * STATIC_BITS["stop_lines"]
        ).astype(np.uint8)

    def to_raster(self, xy: np.ndarray) -> np.ndarray:
        """World points float [..., 2] [m] -> raster (col, row) float [..., 2] [px]."""
        m = self.spec.m_per_px
        return np.stack([(xy[..., 0] - self.x0) / m, (self.y1 - xy[..., 1]) / m], axis=-1)

    def _fill_lane(self, mask: np.ndarray, shape: np.ndarray, width: float) -> None:
        """Lane polygon (flat caps, round joins) of a centreline [P, 2] into ``mask``."""
        left = _fixed(self.to_raster(_offset_polyline(shape, 0.5 * width)))  # [P, 2]
        right = _fixed(self.to_raster(_offset_polyline(shape, -0.5 * width)))  # [P, 2]
        for i in range(len(shape) - 1):
            quad = np.stack([left[i], left[i + 1], right[i + 1], right[i]])  # [4, 2]
            cv2.fillConvexPoly(mask, quad, 1, cv2.LINE_8, _SHIFT)
        radius = int(round(0.5 * width / self.spec.m_per_px * _SUB))
        for c in _fixed(self.to_raster(shape[1:-1])):
            cv2.circle(mask, (int(c[0]), int(c[1])), radius, 1, -1, cv2.LINE_8, _SHIFT)

    def _road(self, static_map: StaticMap, hw: tuple[int, int]) -> np.ndarray:
        """uint8 [h, w] 0/1: drivable lanes + areas of junctions that drivable lanes touch,
        less walking areas (kerb corners inside the junction outline)."""
        lanes = np.zeros(hw, np.uint8)
        for lane in static_map.lanes:
            if lane.drivable and len(lane.shape) >= 2:
                self._fill_lane(lanes, lane.shape, lane.width)
        area = np.zeros(hw, np.uint8)
        for outline in static_map.junctions:
            px = _fixed(self.to_raster(outline))
            (c0, r0), (c1, r1) = px.min(0) >> _SHIFT, (px.max(0) >> _SHIFT) + 1
            c0, r0, c1, r1 = max(c0, 0), max(r0, 0), min(c1, hw[1] - 1), min(r1, hw[0] - 1)
            one = np.zeros((r1 - r0 + 1, c1 - c0 + 1), np.uint8)  # crop around the junction
            cv2.fillPoly(one, [px - (np.array([c0, r0]) << _SHIFT)], 1, cv2.LINE_8, _SHIFT)
            if np.any(one & lanes[r0 : r1 + 1, c0 : c1 + 1]):
                area[r0 : r1 + 1, c0 : c1 + 1] |= one
        for lane in static_map.lanes:
            if lane.function == "walkingarea" and len(lane.shape) >= 3:
                cv2.fillPoly(area, [_fixed(self.to_raster(lane.shape))], 0, cv2.LINE_8, _SHIFT)
        return area | lanes

    def warp(self, ego: EgoState) -> np.ndarray:
        """The bit image in the ego frame, uint8 [H, W] (nearest neighbour)."""
        s, m = self.spec, self.spec.m_per_px
        sn, cs = math.sin(ego.yaw), math.cos(ego.yaw)
        # BEV pixel (c, r) -> raster (col, row); see pixel_to_pose and to_raster.
        tx = (ego.x - self.x0) / m + cs * s.ego_row - sn * s.ego_col
        ty = (self.y1 - ego.y) / m - sn * s.ego_row - cs * s.ego_col
        mat = np.array([[sn, -cs, tx], [cs, sn, ty]])  # [2, 3]
        return cv2.warpAffine(
            self.image,
            mat,
            (s.size_px, s.size_px),
            flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP,
            borderMode=cv2.BORDER_CONSTANT,
            borderValue=0,
        )


# --- the renderer --------------------------------------------------------------------


def _closest_snapshot(history: Sequence[Snapshot], t: float, now: float) -> Snapshot | None:
    """The snapshot of ``history`` (oldest first) with time closest to ``t``, before ``now``."""
    best: Snapshot | None = None
    best_dt = math.inf
    for i in range(len(history) - 1, -1, -1):  # newest first; stop once moving away
        snap = history[i]
        if snap.t >= now:
            continue
        dt = abs(snap.t - t)
        if dt < best_dt:
            best, best_dt = snap, dt
        elif snap.t < t:
            break
    return best


class BevRenderer:
    """render(snapshot, route, history) -> uint8 [14, H, W] (values 0 / 255), pure."""

    def __init__(self, static_map: StaticMap, spec: BevSpec | None = None) -> None:
        self.spec = spec if spec is not None else BevSpec()
        self.static = StaticRaster(static_map, self.spec)
        s = self.spec
        far = max(s.ego_row, s.size_px - s.ego_row, s.ego_col, s.size_px - s.ego_col)
        self._view_m = math.sqrt(2.0) * far * s.m_per_px + 10.0  # [m] cull radius
        self._tls: list[StopLine] = [sl for sl in static_map.stop_lines if sl.kind == "tls"]
        ends = np.array([[sl.a, sl.b] for sl in self._tls], dtype=np.float64).reshape(-1, 2, 2)
        self._tls_ends = ends  # float64 [K, 2, 2] world [m]
        self._tls_mid = ends.mean(axis=1)  # float64 [K, 2] world [m]
        self._route_px = max(int(round(ROUTE_WIDTH_M / s.m_per_px)), 1)  # [px]

    def render(self, snap: Snapshot, route_points: np.ndarray | None, history: Sequence[Snapshot] = ()) -> np.ndarray:
        """BEV of ``snap``: uint8 [14, H, W], ``CHANNELS`` order, 0 / 255.

        route_points: float [M, 2] world route centreline ahead [m] (None: no route).
        history: earlier snapshots, oldest first; the *_-0.5s / *_-1.0s channels use the one
        whose t is closest to snap.t − 0.5 s / − 1.0 s (the oldest there is early on; none
        if empty), drawn in the current ego frame.
        """
        s, ego = self.spec, snap.ego
        out = np.zeros(s.shape, dtype=np.uint8)  # [C, H, W]
        warped = self.static.warp(ego)  # uint8 [H, W] bits
        for name, lut in _UNPACK_LUT.items():
            cv2.LUT(warped, lut, dst=out[CH[name]])  # in place into the contiguous channel
        if route_points is not None and len(route_points) >= 2:
            px = _fixed(ego_to_pixels(s, world_to_ego(route_points, ego.x, ego.y, ego.yaw)))
            cv2.polylines(out[CH["route"]], [px.reshape(-1, 1, 2)], False, ON, self._route_px, cv2.LINE_8, _SHIFT)
        layers: list[tuple[int, Boxes, float]] = [
            (CH["vehicles"], snap.vehicles, 0.0),
            (CH["pedestrians"], snap.pedestrians, PEDESTRIAN_MIN_SIZE_M),
            (CH["obstacles"], snap.obstacles, 0.0),
        ]
        names = (("vehicles_-0.5s", "pedestrians_-0.5s"), ("vehicles_-1.0s", "pedestrians_-1.0s"))
        for dt, (veh, ped) in zip(HISTORY_OFFSETS_S, names, strict=True):
            old = _closest_snapshot(history, snap.t - dt, snap.t)
            if old is not None:
                layers += [(CH[veh], old.vehicles, 0.0), (CH[ped], old.pedestrians, PEDESTRIAN_MIN_SIZE_M)]
        self._draw_boxes(out, ego, layers)
        self._draw_signals(out, snap)
        ego_box = box_corners(np.zeros((1, 2)), np.zeros(1), np.array([ego.length]), np.array([ego.width]))
        cv2.fillConvexPoly(out[CH["ego"]], _fixed(ego_to_pixels(s, ego_box[0])), ON, cv2.LINE_8, _SHIFT)
        return out

    def _draw_boxes(self, out: np.ndarray, ego: EgoState, layers: list[tuple[int, Boxes, float]]) -> None:
        """Fill every box of every (channel, boxes, min size [m]) layer, in one vectorised pass."""
        layers = [layer for layer in layers if len(layer[1])]
        if not layers:
            return
        xy = np.concatenate([b.xy for _, b, _ in layers])  # [N, 2] world [m]
        yaw = np.concatenate([b.yaw for _, b, _ in layers]) - ego.yaw  # [N] ego frame [rad]
        length = np.concatenate([np.maximum(b.length, m) for _, b, m in layers])  # [N] [m]
        width = np.concatenate([np.maximum(b.width, m) for _, b, m in layers])  # [N] [m]
        chan = np.concatenate([np.full(len(b), c) for c, b, _ in layers])  # [N]
        rel = world_to_ego(xy, ego.x, ego.y, ego.yaw)  # [N, 2] [m]
        near = np.hypot(rel[:, 0], rel[:, 1]) - 0.5 * np.hypot(length, width) < self._view_m
        if not near.any():
            return
        corners = box_corners(rel[near], yaw[near], length[near], width[near])  # [n, 4, 2]
        polys = _fixed(ego_to_pixels(self.spec, corners))  # int32 [n, 4, 2]
        views = list(out)  # [C] x uint8 [H, W]
        fill = cv2.fillConvexPoly
        for c, poly in zip(chan[near].tolist(), list(polys), strict=True):
            fill(views[c], poly, ON, cv2.LINE_8, _SHIFT)

    def _draw_signals(self, out: np.ndarray, snap: Snapshot) -> None:
        """Signal stop lines into tl_red / tl_green by their current state.

        The ego's own lane uses the state of the link it takes (``snap.link_ahead``); any
        other lane is red if any of its links is red/yellow and green if any is green
        (a lane whose turns differ is drawn in both).
        """
        if not self._tls:
            return
        ego, ahead = snap.ego, snap.link_ahead
        dist = np.hypot(self._tls_mid[:, 0] - ego.x, self._tls_mid[:, 1] - ego.y)  # [K] [m]
        near = np.flatnonzero(dist < self._view_m)  # [k]
        if not len(near):
            return
        ends = world_to_ego(self._tls_ends[near].reshape(-1, 2), ego.x, ego.y, ego.yaw)  # [2k, 2] [m]
        px = _fixed(ego_to_pixels(self.spec, ends)).reshape(-1, 4).tolist()  # k x [ca, ra, cb, rb]
        red, green = out[CH["tl_red"]], out[CH["tl_green"]]
        for k, (ca, ra, cb, rb) in zip(near.tolist(), px, strict=True):
            line = self._tls[k]
            if ahead is not None and ahead.from_lane == line.lane_id and ahead.tls_id == line.tls_id:
                chars = ahead.state
            else:
                state = snap.tls_states.get(line.tls_id, "")
                chars = "".join(state[i] for i in line.link_indices if i < len(state))
            for img, states in ((red, RED_STATES), (green, GREEN_STATES)):
                if any(ch in states for ch in chars):
                    cv2.line(img, (ca, ra), (cb, rb), ON, STOP_LINE_PX, cv2.LINE_8, _SHIFT)


# --- for humans ----------------------------------------------------------------------

_COLOURS: tuple[tuple[str, tuple[int, int, int]], ...] = (  # painted in this order, RGB
    ("road", (70, 70, 70)),
    ("lane_lines", (235, 235, 235)),
    ("stop_lines", (255, 215, 0)),
    ("tl_red", (230, 20, 20)),
    ("tl_green", (20, 200, 20)),
    ("vehicles_-1.0s", (20, 30, 110)),
    ("vehicles_-0.5s", (30, 55, 170)),
    ("vehicles", (40, 90, 255)),
    ("pedestrians_-1.0s", (110, 0, 110)),
    ("pedestrians_-0.5s", (170, 0, 170)),
    ("pedestrians", (255, 0, 255)),
    ("obstacles", (255, 140, 0)),
)
_ROUTE_RGB = np.array([140, 200, 255], dtype=np.float32)  # light blue, blended 50 %


def bev_to_rgb(bev: np.ndarray) -> np.ndarray:
    """uint8 [14, H, W] BEV -> uint8 [H, W, 3] RGB colour composite."""
    if bev.ndim != 3 or bev.shape[0] != len(CHANNELS):
        raise ValueError(f"expected a BEV of shape [{len(CHANNELS)}, H, W], got {bev.shape}")
    rgb = np.zeros((*bev.shape[1:], 3), dtype=np.uint8)  # [H, W, 3]
    on = bev > 0  # [C, H, W] bool
    rgb[on[CH["road"]]] = (70, 70, 70)
    route = on[CH["route"]]
    rgb[route] = (0.5 * rgb[route] + 0.5 * _ROUTE_RGB).astype(np.uint8)
    for name, colour in _COLOURS[1:]:
        rgb[on[CH[name]]] = colour
    ego = on[CH["ego"]].astype(np.uint8)  # [H, W]
    rgb[ego > 0] = (255, 255, 255)  # outline ...
    rgb[cv2.erode(ego, np.ones((3, 3), np.uint8)) > 0] = (0, 230, 0)  # ... around a green fill
    return rgb


def save_bev_png(path: Path | str, bev: np.ndarray, scale: int = 4) -> None:
    """Write the colour composite of ``bev`` as a PNG, enlarged ``scale`` times (nearest)."""
    rgb = bev_to_rgb(bev)
    big = cv2.resize(rgb, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
    if not cv2.imwrite(str(path), cv2.cvtColor(big, cv2.COLOR_RGB2BGR)):
        raise OSError(f"could not write {path}")
