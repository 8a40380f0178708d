"""`futurex-sumo collect`: run the autopilot on training suites and store object-level episode logs."""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harness.commands.args import policy_arg, seeds_list
from harness.run.dagger import HandoverSchedule
from harness.run.jobs import JobResult, RouteJob
from harness.run.runner import default_workers, run_jobs
from harness.suite import BUNDLED_SUITES_DIR, load_suite, resolve_suite_path
from harness.sumo.routing import resolve_route

NAME = "collect"
HELP = 'run the autopilot (or, with --learner, a policy with autopilot take-overs: DAgger) on training suites, store object-level episode logs'


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The ``collect`` subcommand's flags."""
    p.add_argument("--routes", default="", help="comma-separated suites (default: every bundled train_*.yaml)")
    p.add_argument("--seeds", type=seeds_list, default=[0, 1, 2])
    p.add_argument("--out", type=Path, default=Path("data/expert"))
    p.add_argument("--workers", type=int, default=None)
    p.add_argument("--every", type=int, default=10, help="[ticks] snapshot spacing stored (10 = 0.5 s)")
    p.add_argument("--learner", default="", metavar="POLICY",
                   help="DAgger collection: this policy drives between autopilot take-overs (e.g. futurex); "
                        "only the autopilot's stretches give labels (default: the autopilot drives all)")
    p.add_argument("--learner-mode", default="instant", choices=["instant", "thinking", "auto"])
    p.add_argument("--learner-arg", action="append", type=policy_arg, default=[], metavar="KEY=VALUE",
                   help="keyword argument for the learner's constructor (repeatable)")
    p.add_argument("--learner-s", default="2,5", metavar="MIN,MAX",
                   help="[s] learner window, uniform in MIN..MAX (default 2,5)")
    p.add_argument("--expert-s", type=float, default=6.0, help="[s] autopilot window after each (default 6)")
    p.add_argument("--quiet", action="store_true")


DEFAULT_OUT = Path("data/expert")


def default_training_suites() -> list[str]:
    return [str(p) for p in sorted(BUNDLED_SUITES_DIR.glob("train_*.yaml"))]


@dataclass(frozen=True)
class Learner:
    """DAgger collection: who drives between the autopilot's take-overs, and when."""

    policy: str  # built-in name or plug-in spec
    mode: str = "instant"
    kwargs: tuple[tuple[str, Any], ...] = ()
    learner_s: tuple[float, float] = (2.0, 5.0)  # [s] learner window, uniform
    expert_s: float = 6.0  # [s] autopilot window

    def schedule(self, seed: int) -> HandoverSchedule:
        return HandoverSchedule(self.learner_s[0], self.learner_s[1], self.expert_s, seed)


def collect(suites: list[str], seeds: list[int], out: Path, workers: int, every: int, quiet: bool = False,
            learner: Learner | None = None) -> list[Path]:
    """Run every (suite, route, seed) with the autopilot (or, with ``learner``, the learner with
    autopilot take-overs); one .npz per episode under out/<suite>/."""
    jobs = []
    for name in suites:
        suite = load_suite(name)
        for spec in suite.routes:
            resolve_route(suite, spec)  # fail early on bad input
        for seed in seeds:
            for spec in suite.routes:
                policy, mode, kwargs, handover = (("autopilot", "auto", (), None) if learner is None else
                                                  (learner.policy, learner.mode, learner.kwargs, learner.schedule(seed)))
                jobs.append(RouteJob(str(resolve_suite_path(name)), spec.id, seed, policy, mode, "longest6",
                                     policy_kwargs=kwargs, collect_dir=str(out / suite.name), collect_every=every,
                                     handover=handover))
    for stale in out.glob("*/*.tmp.npz"):  # an interrupted collection's half-written episode: written again below
        stale.unlink()
    todo = [j for j in jobs if not (Path(j.collect_dir) / f"{j.route_id}_seed{j.seed}.npz").is_file()]
    from tqdm import tqdm

    bar = None if quiet else tqdm(total=len(jobs), initial=len(jobs) - len(todo), desc="collect", unit="episode",
                                  file=sys.stderr)
    failed: list[str] = []

    def on_result(job: RouteJob, res: JobResult) -> None:
        if not res.row.status.startswith("Completed"):
            failed.append(f"{job.route_id} seed {job.seed}: {res.row.status}")
        if bar is not None:
            bar.update(1)

    run_jobs(todo, workers, on_result, {})
    if bar is not None:
        bar.close()
    for line in failed:
        print(f"note: episode did not complete (kept, labels are still the expert's): {line}", file=sys.stderr)
    return sorted(out.glob("*/*.npz"))


def main(args: argparse.Namespace) -> int:
    suites = [s for s in args.routes.split(",") if s] if args.routes else default_training_suites()
    learner = None
    if args.learner:
        try:
            lo, hi = (float(v) for v in args.learner_s.split(","))
            HandoverSchedule(lo, hi, args.expert_s)
        except ValueError as exc:
            print(f"error: --learner-s {args.learner_s!r} / --expert-s {args.expert_s!r}: {exc}", file=sys.stderr)
            return 2
        learner = Learner(args.learner, args.learner_mode, tuple(args.learner_arg), (lo, hi), args.expert_s)
    paths = collect(suites, args.seeds, args.out, default_workers() if args.workers is None else args.workers,
                    args.every, args.quiet, learner)
    size = sum(p.stat().st_size for p in paths)
    print(f"{len(paths)} episodes, {size / 1e6:.1f} MB under {args.out}")
    return 0
