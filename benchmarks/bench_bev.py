"""Time BevRenderer.render on a tiny signalized grid with 60 random actors (one core).

    python benchmarks/bench_bev.py [--calls 2000] [--actors 60] [--size 128] [--png out.png]

Each call renders a different tick: the ego and actors move, and the history
(20 snapshots at 0.05 s) feeds the -0.5 s / -1.0 s channels, as in an episode.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

from harness.records import Boxes, EgoState, Snapshot
from harness.sense.bev import BevRenderer, BevSpec, save_bev_png
from harness.sumo.netmap import load_static_map

DT = 0.05  # [s] tick


def _grid(tmp: Path) -> Path:
    net = tmp / "grid.net.xml"
    cmd = [
        str(Path(sys.executable).parent / "netgenerate"),
        "--grid",
        "--grid.number",
        "3",
        "--grid.length",
        "100",
        "--default.lanenumber",
        "2",
        "-j",
        "traffic_light",
        "--sidewalks.guess",
        "--crossings.guess",
        "-o",
        str(net),
    ]
    subprocess.run(cmd, check=True, capture_output=True)
    return net


def _boxes(rng: np.random.Generator, n: int, size: tuple[float, float]) -> Boxes:
    """n random boxes; xy holds offsets from the ego [m], so that they stay in view."""
    xy = rng.uniform(-30.0, 30.0, (n, 2)) + [0.0, 15.0]  # [n, 2] [m] mostly ahead (north)
    return Boxes(
        tuple(f"a{i}" for i in range(n)),
        xy,
        rng.uniform(-np.pi, np.pi, n),
        np.full(n, size[0]),
        np.full(n, size[1]),
        rng.uniform(0.0, 10.0, n),
    )


def _at(b: Boxes, ego: np.ndarray, k: int) -> Boxes:
    """The boxes at tick k: around the ego, each moving along its heading (1 s period)."""
    step = (b.speed * DT * (k % 20))[:, None] * np.stack([np.cos(b.yaw), np.sin(b.yaw)], axis=1)  # [n, 2]
    return Boxes(b.ids, ego + b.xy + step, b.yaw, b.length, b.width, b.speed)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=2000)
    ap.add_argument("--actors", type=int, default=60, help="vehicles + pedestrians (2:1)")
    ap.add_argument("--size", type=int, default=128, help="BEV size [px]")
    ap.add_argument("--png", type=Path, default=None, help="save the last BEV here")
    args = ap.parse_args()
    cv2.setNumThreads(1)  # the budget is per core
    rng = np.random.default_rng(0)
    with tempfile.TemporaryDirectory() as tmp:
        smap = load_static_map(_grid(Path(tmp)))
    t0 = time.perf_counter()
    renderer = BevRenderer(smap, BevSpec(size_px=args.size))
    build_ms = (time.perf_counter() - t0) * 1e3
    lane = next(la for la in smap.lanes if la.function == "normal" and la.drivable and la.id.startswith("A0A1"))
    start, yaw = lane.shape[0], np.pi / 2  # driving north on A0 -> A1
    n_veh = (2 * args.actors) // 3
    veh = _boxes(rng, n_veh, (4.6, 1.9))
    ped = _boxes(rng, args.actors - n_veh, (0.5, 0.5))
    obs = _boxes(rng, 2, (4.6, 1.9))
    route = np.stack([np.full(200, start[0]), start[1] + np.arange(200.0)], axis=1)  # [200, 2]
    history: list[Snapshot] = []
    times = np.zeros(args.calls)  # [s]
    bev = None
    for k in range(args.calls):
        ego = EgoState(float(start[0]), float(start[1] + (k % 1200) * 0.05), yaw, 1.0)  # 1 m/s north
        at = np.array([ego.x, ego.y])  # [2] [m]
        tls = {"A1": "rrGGyyrrGGyyrrGGrrGG", "B1": "GGGGrrrrGGGGrrrrGGGGrrrrr"}
        snap = Snapshot(k * DT, ego, lane.id, None, _at(veh, at, k), _at(ped, at, k), _at(obs, at, 0), tls)
        t = time.perf_counter()
        bev = renderer.render(snap, route[route[:, 1] >= ego.y - 1.0], history)
        times[k] = time.perf_counter() - t
        history = (history + [snap])[-20:]
    ms = times * 1e3
    print(
        f"BEV {renderer.spec.shape} at {renderer.spec.m_per_px} m/px, {args.actors} actors "
        f"(+ 2 history frames), static raster {renderer.static.image.shape} built in {build_ms:.1f} ms"
    )
    print(
        f"render(): median {np.median(ms):.3f} ms, p95 {np.percentile(ms, 95):.3f} ms, "
        f"max {ms.max():.3f} ms over {args.calls} calls (1 cv2 thread)"
    )
    if args.png is not None and bev is not None:
        save_bev_png(args.png, bev)


if __name__ == "__main__":
    main()
