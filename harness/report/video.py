"""Per-route BEV GIFs with the plan drawn: initial w (orange) and refined w_ref (cyan)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from harness.api import Plan
from harness.geometry import world_to_ego
from harness.run.episode import EpisodeLog
from harness.sense.bev import CHANNELS, BevSpec, bev_to_rgb, ego_to_pixels

VIDEO_SCALE = 3  # output pixels per BEV pixel
MAX_FRAMES = 900  # longer episodes are subsampled evenly
COLOUR_INITIAL = (255, 160, 0)  # RGB: w (instant)
COLOUR_REFINED = (0, 230, 255)  # RGB: w_ref (thinking)
COLOUR_MARK = (255, 40, 200)  # RGB: an infraction's place and actor (replay clips)


@dataclass(frozen=True)
class Mark:
    """Something to point at in a frame (replay clips): a point in the world frame with a label."""

    x: float  # [m] world
    y: float  # [m] world
    label: str
    cross: bool = False  # True: an X (a place); False: a ring (an actor)


def _draw_path(img: np.ndarray, spec: BevSpec, waypoints: np.ndarray, colour: tuple[int, int, int]) -> None:
    pts = np.vstack([[0.0, 0.0], np.asarray(waypoints, dtype=np.float64)[:, :2]])  # [T+1, 2] ego frame
    px = ego_to_pixels(spec, pts) * VIDEO_SCALE + VIDEO_SCALE / 2  # [T+1, 2] (col, row)
    cv2.polylines(img, [np.round(px).astype(np.int32)], False, colour, 2, cv2.LINE_AA)
    for c, r in np.round(px[1:]).astype(np.int32):
        cv2.circle(img, (int(c), int(r)), 3, colour, -1, cv2.LINE_AA)


def render_frame(bev: np.ndarray, plan: Plan, t: float, spec: BevSpec | None = None) -> np.ndarray:
    """uint8 [C, H, W] BEV + plan -> uint8 [H·s, W·s, 3] RGB frame."""
    spec = spec or BevSpec(size_px=bev.shape[1])
    rgb = bev_to_rgb(bev)
    img = np.ascontiguousarray(cv2.resize(rgb, None, fx=VIDEO_SCALE, fy=VIDEO_SCALE, interpolation=cv2.INTER_NEAREST))
    refined = plan.mode == "thinking"
    initial = plan.initial_waypoints if plan.initial_waypoints is not None else plan.waypoints
    _draw_path(img, spec, initial, COLOUR_INITIAL)
    if refined:
        _draw_path(img, spec, plan.waypoints, COLOUR_REFINED)
    label = f"t={t:5.1f}s  {'Thinking' if refined else 'Instant'}"
    if plan.think_score is not None:
        label += f"  d={plan.think_score:.2f}"
    cv2.putText(img, label, (6, 18), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1, cv2.LINE_AA)
    return img


def _draw_marks(img: np.ndarray, spec: BevSpec, marks: Sequence[Mark], pose: tuple[float, float, float]) -> None:
    """Marks (world frame) drawn at their pixel for an ego at ``pose`` = (x, y, yaw) [m, m, rad]."""
    for m in marks:
        ego_xy = world_to_ego(np.array([[m.x, m.y]]), *pose)  # [1, 2]
        c, r = np.round(ego_to_pixels(spec, ego_xy)[0] * VIDEO_SCALE + VIDEO_SCALE / 2).astype(int)
        h, w = img.shape[:2]
        c, r = int(np.clip(c, 4, w - 5)), int(np.clip(r, 4, h - 5))  # off-image: pinned to the edge
        if m.cross:
            cv2.drawMarker(img, (c, r), COLOUR_MARK, cv2.MARKER_TILTED_CROSS, 18, 3, cv2.LINE_AA)
        else:
            cv2.circle(img, (c, r), 12, COLOUR_MARK, 2, cv2.LINE_AA)
        cv2.putText(img, m.label, (min(c + 10, w - 80), max(r - 10, 30)), cv2.FONT_HERSHEY_SIMPLEX, 0.45,
                    COLOUR_MARK, 1, cv2.LINE_AA)


def render_clip_frame(bev: np.ndarray, plan: Plan, t: float, speed: float, pose: tuple[float, float, float],
                      marks: Sequence[Mark] = (), caption: str = "", alert: bool = False) -> np.ndarray:
    """A replay frame: :func:`render_frame` plus the speed, world-frame marks, a caption, and a border
    when ``alert`` (the moment has come). uint8 [H·s, W·s, 3]."""
    spec = BevSpec(size_px=bev.shape[1])
    img = render_frame(bev, plan, t, spec)
    _draw_marks(img, spec, marks, pose)
    h, w = img.shape[:2]
    cv2.putText(img, f"v={speed:4.1f} m/s", (6, 36), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1, cv2.LINE_AA)
    if caption:
        cv2.putText(img, caption, (6, h - 10), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (255, 255, 255), 1, cv2.LINE_AA)
    if alert:
        cv2.rectangle(img, (1, 1), (w - 2, h - 2), COLOUR_MARK, 3)
    return img


def write_clip_gif(path: Path, log: EpisodeLog, t0: float, t1: float, marks: Sequence[Mark] = (),
                   actors: Sequence[str] = (), moment: float | None = None, caption: str = "",
                   fps: float = 5.0) -> Path | None:
    """The frames of ``log`` with t0 <= t <= t1 [s] as a GIF with speed, marks and a caption (replay).

    ``actors``: ids to ring wherever the log's snapshots (keep_snapshots) place them; ``moment``: frames from
    this time on get a border. None when no frame falls in the window.
    """
    import imageio.v2 as imageio

    track = {round(t, 6): (x, y, yaw, v) for t, x, y, yaw, v in log.ego_track}
    snaps = {round(s.t, 6): s for s in log.snapshots}
    frames: list[Any] = []  # uint8 [H, W, 3] each
    for t, packed, plan in log.frames:
        if not t0 - 1e-6 <= t <= t1 + 1e-6:
            continue
        x, y, yaw, v = track.get(round(t, 6), (0.0, 0.0, 0.0, 0.0))
        here = list(marks)
        snap = snaps.get(round(t, 6))
        if snap is not None:
            for boxes in (snap.vehicles, snap.pedestrians, snap.obstacles):
                here += [Mark(float(boxes.xy[i, 0]), float(boxes.xy[i, 1]), aid)
                         for i, aid in enumerate(boxes.ids) if aid in actors]
        bev = (np.unpackbits(packed, axis=0)[: len(CHANNELS)] * 255).astype(np.uint8)  # [C, H, W]
        frames.append(render_clip_frame(bev, plan, t, v, (x, y, yaw), here, caption,
                                        moment is not None and t >= moment - 1e-6))
    if not frames:
        return None
    path.parent.mkdir(parents=True, exist_ok=True)
    imageio.mimsave(path, frames, duration=1.0 / fps, loop=0)
    return path


def write_route_gif(path: Path, log: EpisodeLog, fps: float = 5.0) -> Path | None:
    """Write the episode's planning frames as a GIF; None when the episode kept no frames."""
    import imageio.v2 as imageio

    if not log.frames:
        return None
    path.parent.mkdir(parents=True, exist_ok=True)
    keep = np.unique(np.linspace(0, len(log.frames) - 1, min(len(log.frames), MAX_FRAMES)).astype(int))
    frames: list[Any] = []  # uint8 [H, W, 3] each
    for i in keep:
        t, packed, plan = log.frames[i]
        bev = (np.unpackbits(packed, axis=0)[: len(CHANNELS)] * 255).astype(np.uint8)  # [C, H, W]
        frames.append(render_frame(bev, plan, t))
    imageio.mimsave(path, frames, duration=1.0 / fps, loop=0)
    return path
