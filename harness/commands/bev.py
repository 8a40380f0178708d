"""`futurex-sumo bev`: drive a route with the autopilot for a while and save the BEV as a PNG."""

from __future__ import annotations

import argparse
from collections import deque
from pathlib import Path

from harness.records import Snapshot
from harness.sense.bev import BevRenderer, BevSpec, save_bev_png
from harness.sense.observation import RouteTracker
from harness.suite import SuiteError, load_suite
from harness.sumo.netmap import load_static_map
from harness.sumo.routing import resolve_route

NAME = "bev"
HELP = 'write a BEV PNG of a route at a given time, for a person to look at'


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The ``bev`` subcommand's flags."""
    p.add_argument("--routes", required=True)
    p.add_argument("--route-id", required=True)
    p.add_argument("--time", type=float, default=10.0, help="[s] sim time after the ego's start (autopilot drives)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, default=Path("bev.png"))


HISTORY_TICKS = 21


def render_route_bev(routes: str, route_id: str, time_s: float, seed: int, out: Path) -> Path:
    """Let SUMO drive the ego ``time_s`` seconds along the route, then write the BEV PNG."""
    from harness.sumo.world import World, WorldConfig

    suite = load_suite(routes)
    spec = next((r for r in suite.routes if r.id == route_id), None)
    if spec is None:
        raise SuiteError(suite.path, f"unknown route id; the suite has {[r.id for r in suite.routes]}",
                         route_id, "--route-id", route_id)
    route = resolve_route(suite, spec)
    smap = load_static_map(suite.network, suite.poly)
    renderer = BevRenderer(smap, BevSpec())
    world = World(WorldConfig(suite.network, suite.poly, suite.step_length, seed, spec.traffic.vehicles,
                              spec.traffic.pedestrians), route=route, scenarios=spec.scenarios)
    try:
        world.insert_ego(route, controlled=False)
        history: deque[Snapshot] = deque(maxlen=HISTORY_TICKS)
        tracker = RouteTracker(route)
        snap = world.snapshot()
        while snap.t < time_s:
            history.append(snap)
            world.step()
            snap = world.snapshot()
            tracker.update(snap.ego)
        bev = renderer.render(snap, tracker.route_ahead_world(), list(history))
    finally:
        world.close()
    out.parent.mkdir(parents=True, exist_ok=True)
    save_bev_png(out, bev)
    return out


def main(args: argparse.Namespace) -> int:
    path = render_route_bev(args.routes, args.route_id, args.time, args.seed, args.out)
    print(f"wrote {path}")
    return 0
