"""`futurex-sumo run`: validate the input, build the route runs, run them, write reports."""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harness.commands.args import policy_arg, seeds_list
from harness.metrics.design import Design
from harness.report.intervals import DEFAULT_DESIGN, DESIGNS, check_design, summary_text
from harness.report.leaderboard import write_routes_xml, write_simulation_results
from harness.report.rows import RouteRow, group_infractions, read_infractions, read_route_rows
from harness.report.summary import write_summary
from harness.route import Route
from harness.run.jobs import JobResult, RouteJob
from harness.run.provenance import file_digest, policy_weights
from harness.run.runner import (
    BackendError,
    check_backend,
    default_workers,
    now_stamp,
    pending_jobs,
    run_jobs,
    write_result,
)
from harness.suite import LatencyError, Suite, SuiteError, load_suite, parse_latency
from harness.sumo.routing import resolve_route

NAME = "run"
HELP = 'run a route suite with a policy and write CSV driving-score reports'


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The ``run`` subcommand's flags."""
    p.add_argument("--routes", required=True, help="suite YAML path, or a bundled suite name (town05_like)")
    p.add_argument("--policy", default="futurex",
                   help="built-in (futurex, ltf, autopilot, constant-velocity) or package.module:Class / file.py:Class")
    p.add_argument("--policy-arg", action="append", type=policy_arg, default=[], metavar="KEY=VALUE",
                   help="keyword argument for the policy constructor (repeatable)")
    p.add_argument("--mode", default="auto", choices=["instant", "thinking", "auto"])
    p.add_argument("--seeds", type=seeds_list, default=[0], help="comma-separated seeds (default 0)")
    p.add_argument("--route-ids", default="", help="comma-separated subset of route ids")
    p.add_argument("--workers", type=int, default=None, help="worker processes (default: cores; 0 = in-process)")
    p.add_argument("--out", type=Path, default=None, help="output dir (default results/<suite>-<policy>-<mode>-<time>)")
    p.add_argument("--resume", action="store_true", help="skip route runs already in OUT/routes.csv")
    p.add_argument("--scoring", default="longest6", choices=["longest6", "leaderboard-1.0", "leaderboard-2.0", "leaderboard-2.1"])
    p.add_argument("--video", action="store_true", help="write a BEV GIF per route")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--backend", default="local", choices=["local", "ray"],
                   help="local worker processes (default) or one Ray task per route run (pip install 'futurex-sumo[ray]')")
    p.add_argument("--ray-address", default=None, metavar="ADDR",
                   help="Ray cluster to join (auto, host:6379, ray://host:10001); default: start a local Ray")
    p.add_argument("--planner-timeout", type=float, default=1.0, metavar="S",
                   help="[s] per plan() call; a slower planner fails its route (default 1.0)")
    p.add_argument("--in-process-planner", action="store_true",
                   help="run the policy inside the route's process (no planner process, no timeout, no isolation)")
    p.add_argument("--latency", type=latency_arg, default=None, metavar="SETTING",
                   help="planner latency: none (default: synchronous), fixed:MS, instant=MS,thinking=MS, paper-h20 "
                        "(the FutureX paper's Table 6; paper-h20:k4 for K = 4), measured[:FACTOR] (not reproducible); "
                        "overrides the suite's latency key (docs/latency.md)")
    p.add_argument("--intervals", choices=DESIGNS, default=DEFAULT_DESIGN,
                   help="95 %% intervals of summary.csv/png: routes-fixed (default: seeds resampled within each "
                        "route) or routes-sampled (routes resampled too)")


@dataclass(frozen=True)
class RunRequest:
    routes: str  # suite path or bundled name
    policy: str = "futurex"
    mode: str = "auto"
    seeds: tuple[int, ...] = (0,)
    route_ids: tuple[str, ...] = ()
    workers: int = 1
    out: Path | None = None
    resume: bool = False
    scoring: str = "longest6"
    video: bool = False
    policy_kwargs: tuple[tuple[str, object], ...] = ()
    quiet: bool = False
    backend: str = "local"  # "local" (worker processes) | "ray" (one Ray task per route run)
    ray_address: str | None = None  # Ray cluster to join; None = a local Ray instance
    planner_timeout_s: float = 1.0  # [s] per plan() call (SPEC §9), planner process only
    in_process_planner: bool = False  # run the policy inside the route's process (no timeout, no isolation)
    intervals: Design = DEFAULT_DESIGN  # how summary.csv/png's intervals resample (harness.report.intervals)
    latency: str = ""  # planner latency setting (harness.suite.parse_latency); "" = the suite's latency key


def latency_arg(text: str) -> str:
    """argparse type of --latency: the canonical setting (harness.suite.parse_latency)."""
    try:
        return parse_latency(text).text
    except LatencyError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from exc


SINGLE_MODE_POLICIES = {"ltf": "instant"}  # built-ins with one mode only


def _select(suite: Suite, ids: tuple[str, ...]) -> list[str]:
    known = [r.id for r in suite.routes]
    for rid in ids:
        if rid not in known:
            raise SuiteError(suite.path, f"unknown route id; the suite has {known}", rid, "--route-ids", rid)
    return list(ids) if ids else known


def run_suite(req: RunRequest) -> Path:
    """Run every (route, seed) of the request; returns the output directory."""
    suite = load_suite(req.routes)
    ids = _select(suite, req.route_ids)
    if req.policy in SINGLE_MODE_POLICIES:  # their rows say what they ran, whatever --mode defaulted to
        req = dataclasses.replace(req, mode=SINGLE_MODE_POLICIES[req.policy])
    routes = {spec.id: resolve_route(suite, spec) for spec in suite.routes if spec.id in ids}  # fail early
    from policies import make_policy

    check_backend(req.backend)
    if req.ray_address and req.backend != "ray":
        raise BackendError(f"--ray-address {req.ray_address!r} needs --backend ray")
    if not req.planner_timeout_s > 0:
        raise BackendError(f"--planner-timeout must be > 0 seconds, got {req.planner_timeout_s}")
    probe = make_policy(req.policy, dict(req.policy_kwargs) | ({"mode": req.mode} if req.policy == "futurex" else {}))
    planner_process = not req.in_process_planner and not getattr(probe, "privileged", False)
    weights_digest = file_digest(policy_weights(probe))  # recorded in every row and its config_hash
    close = getattr(probe, "close", None)
    if callable(close):
        close()
    out = req.out or Path("results") / f"{suite.name}-{req.policy.replace('/', '_').replace(':', '_')}-{req.mode}-{now_stamp()}"
    out.mkdir(parents=True, exist_ok=True)
    write_routes_xml(out / "routes.xml", suite.name,
                     [(routes[i].index, [(float(x), float(y)) for x, y in routes[i].points[::50]]) for i in ids],
                     town=suite.carla_town)
    stats_csv = str((out / "planner_stats.csv").resolve()) if planner_process else ""
    jobs = [RouteJob(str(suite.path), rid, seed, req.policy, req.mode, req.scoring, req.policy_kwargs, req.video,
                     planner_process=planner_process, planner_timeout_s=req.planner_timeout_s,
                     planner_stats_csv=stats_csv, weights_digest=weights_digest,
                     latency=parse_latency(req.latency).text if req.latency else "")
            for seed in req.seeds for rid in ids]
    todo = pending_jobs(jobs, out, req.resume)
    meta = {j.key: (suite.name, routes[j.route_id].length_m, routes[j.route_id].index) for j in jobs}
    bar = _progress(len(jobs), len(jobs) - len(todo), req.quiet)
    ds: list[float] = []
    sim_wall = [0.0, 0.0]

    def on_result(job: RouteJob, res: JobResult) -> None:
        write_result(out, res)
        if req.video and res.log is not None:
            from harness.report.video import write_route_gif

            write_route_gif(out / "videos" / f"{job.route_id}_seed{job.seed}.gif", res.log)
        _route_map(out, suite, routes[job.route_id], job.seed, res.row, res.events,
                   res.log.ego_track if res.log is not None else None)  # the track is only kept with --video
        ds.append(res.row.DS)
        sim_wall[0] += res.row.sim_time_s
        sim_wall[1] += res.row.wall_time_s
        if bar is not None:
            bar.set_postfix(DS=f"{sum(ds) / len(ds):.1f}", sim_wall=f"{sim_wall[0] / max(sim_wall[1], 1e-9):.1f}x")
            bar.update(1)

    run_jobs(todo, req.workers, on_result, meta, backend=req.backend, ray_address=req.ray_address)
    if bar is not None:
        bar.close()
    rows = read_route_rows(out / "routes.csv")
    write_summary(out / "summary.csv", rows, req.intervals)
    infraction_rows = read_infractions(out / "infractions.csv") if (out / "infractions.csv").is_file() else []
    infractions = group_infractions(infraction_rows)
    from harness.report.replay_commands import write_replay_commands

    write_replay_commands(out, infraction_rows, suite.path)  # one replay command per infractions.csv row
    write_simulation_results(out / "simulation_results.json", rows, infractions, suite.name, len(jobs))
    from harness.report.plots import route_map_path, summary_png

    for row in rows:  # a resumed run: maps its killed predecessor had no time to draw
        if row.route_id in routes and not route_map_path(out, row.route_id, row.seed).exists():
            _route_map(out, suite, routes[row.route_id], row.seed, row, infractions.get((row.route_id, row.seed), []))
    summary_png(out, rows, req.intervals)
    return out


def _route_map(out: Path, suite: Suite, route: Route, seed: int, row: RouteRow, infractions: Sequence[Any],
               track: Any = None) -> None:
    """routes/<route_id>_seed<s>.png; a figure that cannot be drawn costs a warning, never the row."""
    from harness.report.plots import route_map_png

    try:
        route_map_png(out, suite, route, infractions, seed=seed, track=track, row=row)
    except Exception as exc:  # noqa: BLE001 - the row is written already; the figure is optional
        print(f"futurex-sumo: warning: route map for {route.id} seed {seed} failed: {exc}", file=sys.stderr)


def _progress(total: int, done: int, quiet: bool):  # type: ignore[no-untyped-def]
    if quiet:
        return None
    from tqdm import tqdm

    return tqdm(total=total, initial=done, desc="routes", unit="route", file=sys.stderr, dynamic_ncols=True)


def main(args: argparse.Namespace) -> int:
    req = RunRequest(
        routes=args.routes, policy=args.policy, mode=args.mode, seeds=tuple(args.seeds),
        route_ids=tuple(r for r in args.route_ids.split(",") if r), workers=default_workers() if args.workers is None else args.workers,
        out=args.out, resume=args.resume, scoring=args.scoring, video=args.video,
        policy_kwargs=tuple(args.policy_arg), quiet=args.quiet,
        backend=args.backend, ray_address=args.ray_address, planner_timeout_s=args.planner_timeout,
        in_process_planner=args.in_process_planner, intervals=check_design(args.intervals), latency=args.latency or "",
    )
    from policies import PolicyLoadError

    try:
        out = run_suite(req)
    except (PolicyLoadError, BackendError) as exc:
        print(f"futurex-sumo: error: {exc}", file=sys.stderr)
        return 2
    _print_summary(out, req.intervals)
    return 0


def _print_summary(out: Path, design: Design = DEFAULT_DESIGN) -> None:
    rows = read_route_rows(out / "routes.csv")
    print(f"{'route':<22} {'seed':>4} {'status':<28} {'DS':>6} {'RC':>6} {'IS':>5}")
    for r in rows:
        print(f"{r.route_id:<22} {r.seed:>4} {r.status[:28]:<28} {r.DS:6.1f} {r.RC:6.1f} {r.IS:5.2f}")
    if rows:
        mean = sum(r.DS for r in rows) / len(rows)
        print(f"mean DS {mean:.1f} over {len(rows)} route runs" + ("" if math.isfinite(mean) else ""))
        print(summary_text(rows, design))
    print(f"reports: {out}/routes.csv summary.csv summary.png infractions.csv simulation_results.json routes/")
