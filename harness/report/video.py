"""Per-route BEV GIFs with the plan drawn: initial w (orange) and refined w_ref (cyan)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import numpy as np

from harness.api import Plan
from harness.run.episode import EpisodeLog
from harness.sense.bev import CHANNELS, BevSpec, bev_to_rgb, ego_to_pixels

VIDEO_SCALE = 3  # output pixels per BEV pixel
MAX_FRAMES = 900  # longer episodes are subsampled evenly
COLOUR_INITIAL = (255, 160, 0)  # RGB: w (instant)
COLOUR_REFINED = (0, 230, 255)  # RGB: w_ref (thinking)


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
