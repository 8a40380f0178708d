"""`futurex-sumo replay`: re-run one recorded route run up to a moment, write its BEV clip, check the infraction.

The row in RUN_DIR/routes.csv gives the policy, mode, scoring, policy kwargs, latency and seed; the suite is
``--suite PATH`` (replay_commands.csv's commands carry it) or else the row's suite name as a bundled suite.
Exit 0: the replay reproduced the recorded infraction(s); 1: it did not (the provenance fields that differ
between the row and the current configuration are named); 2: bad input. See docs/replay.md.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path

from harness.commands.args import EXIT_BAD_INPUT
from harness.records import InfractionEvent
from harness.report.rows import InfractionRow, RouteRow, read_infractions, read_route_rows
from harness.run.jobs import RouteJob, config_digests, config_hash
from harness.suite import SuiteError, load_suite, resolve_suite_path

NAME = "replay"
HELP = "re-run one recorded route run up to an infraction (or a time) and write its BEV clip"

EXIT_REPRODUCED = 0
EXIT_NOT_REPRODUCED = 1
PROVENANCE_FIELDS = ("config_hash", "suite_digest", "network_digest", "weights_digest", "harness_commit",
                     "policy_kwargs")
TIME_EPS_S = 1e-6  # [s] float rounding on top of the one-tick tolerance


class ReplayError(Exception):
    """Bad replay input (exit 2): a missing row, infraction index or suite file."""


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("run_dir", type=Path, help="a run directory written by `futurex-sumo run`")
    p.add_argument("--route-id", required=True)
    p.add_argument("--seed", type=int, required=True)
    moment = p.add_mutually_exclusive_group(required=True)
    moment.add_argument("--infraction", type=int, metavar="N",
                        help="the N-th infraction (from 0, infractions.csv order) of this route and seed")
    moment.add_argument("--at", type=float, metavar="T", help="[s] a sim time of interest")
    p.add_argument("--out", type=Path, default=None, help="clip folder (default RUN_DIR/replays)")
    p.add_argument("--before", type=float, default=5.0, metavar="S", help="[s] clip start before the moment (5)")
    p.add_argument("--after", type=float, default=2.0, metavar="S", help="[s] clip end after the moment (2)")
    p.add_argument("--suite", default=None, metavar="PATH",
                   help="suite YAML of the run (default: the row's suite name as a bundled suite)")
    p.add_argument("--full", action="store_true", help="drive the route to its end (no early stop)")


@dataclass(frozen=True)
class Target:
    """What to replay: the recorded row, its suite, the moment [s], and the infractions to reproduce."""

    row: RouteRow
    suite_path: Path
    moment: float  # [s]
    expected: tuple[InfractionRow, ...]  # recorded infractions the replay must reproduce
    label: str  # "infraction 0" | "t=12.3s"


def find_row(run_dir: Path, route_id: str, seed: int) -> RouteRow:
    path = run_dir / "routes.csv"
    if not path.is_file():
        raise ReplayError(f"{path}: no such file (not a run directory?)")
    rows = [r for r in read_route_rows(path) if r.route_id == route_id and r.seed == seed]
    if not rows:
        raise ReplayError(f"{path}: no row for route {route_id!r} seed {seed}")
    if len(rows) > 1:
        raise ReplayError(f"{path}: {len(rows)} rows for route {route_id!r} seed {seed} (several policies/modes); "
                          "replay one run directory per configuration")
    return rows[0]


def route_infractions(run_dir: Path, route_id: str, seed: int) -> list[InfractionRow]:
    """This (route, seed)'s infractions.csv rows in file order ([] when the file is missing)."""
    path = run_dir / "infractions.csv"
    return [r for r in read_infractions(path) if r.route_id == route_id and r.seed == seed] if path.is_file() else []


def suite_path_for(row: RouteRow, suite_arg: str | None) -> Path:
    """The suite YAML to replay with: ``--suite``, else the row's ``suite_path``, else its suite name as a bundled suite."""
    if suite_arg:
        p = Path(suite_arg)
        if not p.is_file():
            raise ReplayError(f"suite file {p} no longer exists (row suite {row.suite!r})")
        return p.resolve()
    recorded = Path(getattr(row, "suite_path", "") or "")
    if str(recorded) not in ("", ".") and recorded.is_file():
        return recorded.resolve()
    try:
        return resolve_suite_path(row.suite)
    except SuiteError as exc:
        raise ReplayError(f"suite {row.suite!r} is not a bundled suite; pass --suite PATH ({exc})") from exc


def resolve_target(run_dir: Path, route_id: str, seed: int, infraction: int | None, at: float | None,
                   after: float, suite_arg: str | None) -> Target:
    row = find_row(run_dir, route_id, seed)
    recorded = route_infractions(run_dir, route_id, seed)
    if infraction is not None:
        if not 0 <= infraction < len(recorded):
            raise ReplayError(f"{run_dir / 'infractions.csv'}: no infraction {infraction} for route {route_id!r} "
                              f"seed {seed} (it has {len(recorded)}: indices 0..{len(recorded) - 1})"
                              if recorded else
                              f"{run_dir / 'infractions.csv'}: route {route_id!r} seed {seed} has no infractions")
        rec = recorded[infraction]
        return Target(row, suite_path_for(row, suite_arg), rec.t, (rec,), f"infraction {infraction}")
    assert at is not None
    if not math.isfinite(at) or at < 0:
        raise ReplayError(f"--at must be a sim time >= 0, got {at}")
    return Target(row, suite_path_for(row, suite_arg), at, tuple(r for r in recorded if r.t <= at + after + TIME_EPS_S), f"t={at:g}s")


def build_job(row: RouteRow, suite_path: Path, stop_s: float | None = None) -> RouteJob:
    """The RouteJob the row was recorded with (in-process planner, frames and snapshots kept)."""
    try:
        kwargs = json.loads(row.policy_kwargs) if row.policy_kwargs else {}
    except json.JSONDecodeError as exc:
        raise ReplayError(f"routes.csv policy_kwargs is not JSON: {row.policy_kwargs!r}") from exc
    if not isinstance(kwargs, dict):
        raise ReplayError(f"routes.csv policy_kwargs is not a JSON object: {row.policy_kwargs!r}")
    return RouteJob(str(suite_path), row.route_id, row.seed, row.policy, row.mode, row.scoring,
                    tuple(sorted(kwargs.items())), record_frames=True, keep_snapshots=True,
                    weights_digest=_weights_digest(row.policy, row.mode, kwargs), latency=row.latency, stop_s=stop_s)


def _weights_digest(policy: str, mode: str, kwargs: dict[str, object]) -> str:
    """The digest of the weights the policy loads today (as ``run`` records it)."""
    from harness.run.provenance import file_digest, policy_weights
    from policies import PolicyLoadError, make_policy

    try:
        probe = make_policy(policy, dict(kwargs) | ({"mode": mode} if policy == "futurex" else {}))
    except PolicyLoadError as exc:
        raise ReplayError(f"the row's policy cannot be built today: {exc}") from exc
    try:
        return file_digest(policy_weights(probe))
    finally:
        close = getattr(probe, "close", None)
        if callable(close):
            close()


def provenance_diff(row: RouteRow, job: RouteJob) -> list[str]:
    """The provenance fields whose recorded value differs from the current configuration's: 'name (row -> now)'."""
    now = dict(config_digests(job)) | {"config_hash": config_hash(job)}
    return [f"{k} ({getattr(row, k) or '-'} -> {now[k] or '-'})" for k in PROVENANCE_FIELDS
            if getattr(row, k) != now[k]]


def find_match(rec: InfractionRow, events: list[InfractionEvent], step_length: float) -> InfractionEvent | None:
    """The replayed event that reproduces ``rec``: same kind and actor, time within one tick."""
    for e in events:
        if e.kind == rec.kind and e.actor_id == rec.actor_id and abs(e.t - rec.t) <= step_length + TIME_EPS_S:
            return e
    return None


def _describe(e: InfractionRow | InfractionEvent) -> str:
    return f"{e.kind} at t={e.t:.2f}s actor {e.actor_id or '-'} ({e.x:.1f}, {e.y:.1f})"


def replay(run_dir: Path, route_id: str, seed: int, infraction: int | None = None, at: float | None = None,
           out: Path | None = None, before: float = 5.0, after: float = 2.0, suite: str | None = None,
           full: bool = False) -> int:
    """Replay one moment of a recorded run; print the verdict; the exit code (0, 1; ReplayError for 2)."""
    from harness.report.video import Mark, write_clip_gif
    from harness.run.jobs import execute_job

    if before < 0 or after < 0:
        raise ReplayError(f"--before/--after must be >= 0, got {before}, {after}")
    target = resolve_target(run_dir, route_id, seed, infraction, at, after, suite)
    s = load_suite(target.suite_path)
    if s.name != target.row.suite:
        raise ReplayError(f"suite {target.suite_path} is named {s.name!r}, the row's suite is {target.row.suite!r}")
    if route_id not in [r.id for r in s.routes]:
        raise ReplayError(f"suite {target.suite_path} has no route {route_id!r} any more")
    step = s.step_length
    # stop shortly after the moment, unless the moment is the route's end (events made when it finishes)
    at_end = target.row.sim_time_s - step <= target.moment
    stop = None if full or at_end else target.moment + max(after, 2 * step) + step
    job = build_job(target.row, target.suite_path, stop)
    print(f"replaying {route_id} seed {seed} ({target.label}, {target.row.policy} {target.row.mode}, "
          f"{target.row.scoring}, latency {target.row.latency}) with {target.suite_path}", flush=True)
    res = execute_job(job)
    events = [e for e in res.events if stop is None or e.t <= stop + TIME_EPS_S]
    if res.row.reason:
        print(f"replay: the route run ended with: {res.row.reason}")
    marks = [Mark(r.x, r.y, f"{r.kind} {r.actor_id}".strip(), cross=True) for r in target.expected]
    caption = "; ".join(_describe(r) for r in target.expected) or f"moment t={target.moment:.2f}s"
    clip_dir = out or run_dir / "replays"
    name = f"{route_id}_seed{seed}_" + (f"inf{infraction}" if infraction is not None else f"t{target.moment:g}")
    gif = write_clip_gif(clip_dir / f"{name}.gif", res.log, target.moment - before, target.moment + after, marks,
                         [r.actor_id for r in target.expected if r.actor_id], target.moment,
                         caption[:70]) if res.log is not None else None
    print(f"clip: {gif}" if gif is not None else "clip: none (no frame in the window)")
    missing = []
    for rec in target.expected:
        hit = find_match(rec, events, step)
        print(f"  recorded {_describe(rec)}: " + (f"reproduced ({_describe(hit)})" if hit else "NOT reproduced"))
        if hit is None:
            missing.append(rec)
            near = [e for e in events if e.kind == rec.kind] or events
            print("    replay had: " + ("; ".join(_describe(e) for e in near[:5]) or "no infractions"))
    if not missing:
        print(f"reproduced: {len(target.expected)} recorded infraction(s) of {route_id} seed {seed}")
        return EXIT_REPRODUCED
    differs = provenance_diff(target.row, job)
    print(f"NOT reproduced: {len(missing)} of {len(target.expected)} recorded infraction(s) did not recur.")
    if differs:
        print("provenance that differs between the row and this configuration: " + ", ".join(differs))
    else:
        print("no provenance field differs (same code, inputs and config): another machine, SUMO version "
              f"(row {target.row.sumo_version}, now {res.row.sumo_version}) or a non-deterministic policy")
    return EXIT_NOT_REPRODUCED


def main(args: argparse.Namespace) -> int:
    try:
        return replay(args.run_dir, args.route_id, args.seed, args.infraction, args.at, args.out, args.before,
                      args.after, args.suite, args.full)
    except ReplayError as exc:
        print(f"futurex-sumo: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
