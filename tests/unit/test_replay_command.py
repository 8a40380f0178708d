"""`replay`: its commands, argument errors (exit 2) and the reproduction check, without SUMO."""

from __future__ import annotations

import shlex
from dataclasses import fields
from pathlib import Path

import pytest

from harness.cli import build_parser
from harness.cli import main as cli_main
from harness.commands.replay import ReplayError, build_job, find_match, resolve_target
from harness.records import InfractionEvent
from harness.report.replay_commands import indexed_infractions, replay_command
from harness.report.rows import InfractionRow, RouteRow, append_infractions, append_route_row

SIGNAL_IGNORER = f"{Path(__file__).resolve().parents[1] / 'integration/plugins/signal_ignorer.py'}:SignalIgnorer"
_BLANK = {"str": "", "int": 0, "float": 0.0}


def route_row(**over: object) -> RouteRow:
    values = {f.name: _BLANK[str(f.type)] for f in fields(RouteRow)}
    values |= {"suite": "it_suite", "route_id": "r1", "seed": 0, "policy": SIGNAL_IGNORER, "mode": "instant",
               "scoring": "longest6", "latency": "none", "policy_kwargs": '{"speed": 4.0}'}
    return RouteRow(**(values | over))  # type: ignore[arg-type]


def infraction(kind: str = "red_light", t: float = 12.75, seed: int = 0) -> InfractionRow:
    return InfractionRow("r1", seed, kind, t, 92.8, -1.6, "C", "traffic_light", 0.7)


@pytest.fixture()
def run_dir(tmp_path: Path) -> Path:
    append_route_row(tmp_path / "routes.csv", route_row())
    append_infractions(tmp_path / "infractions.csv", [infraction(t=3.0), infraction(seed=1), infraction("stop_infraction")])
    (tmp_path / "suite.yaml").write_text("name: it_suite\n")
    return tmp_path


def test_replay_command_round_trips_through_the_parser() -> None:
    cmd = replay_command(Path("results/a b"), "r1", 3, 2, "/x/suite.yaml")
    argv = shlex.split(cmd)
    assert argv[:2] == ["futurex-sumo", "replay"]
    args = build_parser().parse_args(argv[1:])
    assert (args.run_dir, args.route_id, args.seed, args.infraction, args.at, args.suite) == (
        Path("results/a b"), "r1", 3, 2, None, "/x/suite.yaml")
    assert (args.before, args.after) == (5.0, 2.0)


def test_a_suite_under_the_working_directory_is_written_relative_so_another_clone_can_run_it(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    cmd = replay_command(Path("results/x"), "r1", 0, 0, tmp_path / "networks" / "s.yaml")
    assert shlex.split(cmd)[-2:] == ["--suite", "networks/s.yaml"]


def test_indices_count_per_route_and_seed_in_file_order() -> None:
    rows = [infraction(t=3.0), infraction(seed=1), infraction("stop_infraction", t=1.0)]
    assert [i for i, _ in indexed_infractions(rows)] == [0, 0, 1]


@pytest.mark.parametrize("argv", [["replay", "d", "--route-id", "r", "--seed", "0"],  # neither moment
                                  ["replay", "d", "--route-id", "r", "--seed", "0", "--infraction", "0", "--at", "1"],
                                  ["replay", "d", "--seed", "0", "--at", "1"]])
def test_bad_arguments_exit_2(argv: list[str]) -> None:
    with pytest.raises(SystemExit) as exc:
        build_parser().parse_args(argv)
    assert exc.value.code == 2


def test_target_picks_the_nth_infraction_of_its_route_and_seed(run_dir: Path) -> None:
    t = resolve_target(run_dir, "r1", 0, 1, None, 2.0, str(run_dir / "suite.yaml"))
    assert (t.expected[0].kind, t.moment, t.label) == ("stop_infraction", 12.75, "infraction 1")
    at = resolve_target(run_dir, "r1", 0, None, 5.0, 2.0, str(run_dir / "suite.yaml"))
    assert [r.t for r in at.expected] == [3.0]  # the recorded infractions up to t + after


@pytest.mark.parametrize(("argv", "words"), [
    (["--route-id", "nope", "--seed", "0", "--infraction", "0"], "no row for route 'nope' seed 0"),
    (["--route-id", "r1", "--seed", "0", "--infraction", "2"], "no infraction 2 for route 'r1' seed 0"),
    (["--route-id", "r1", "--seed", "0", "--infraction", "0", "--suite", "gone.yaml"], "gone.yaml no longer exists"),
    (["--route-id", "r1", "--seed", "0", "--infraction", "0"], "not a bundled suite; pass --suite"),
])
def test_missing_inputs_exit_2_naming_what_is_missing(run_dir: Path, argv: list[str], words: str,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    assert cli_main(["replay", str(run_dir), *argv]) == 2
    assert words in capsys.readouterr().err


def test_no_run_directory_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli_main(["replay", str(tmp_path / "none"), "--route-id", "r1", "--seed", "0", "--at", "1"]) == 2
    assert "routes.csv: no such file" in capsys.readouterr().err


def test_job_is_rebuilt_from_the_row(tmp_path: Path) -> None:
    job = build_job(route_row(latency="fixed:100"), tmp_path / "s.yaml", stop_s=15.0)
    assert (job.policy, job.mode, job.scoring, job.seed, job.latency, job.stop_s) == (
        SIGNAL_IGNORER, "instant", "longest6", 0, "fixed:100", 15.0)
    assert job.policy_kwargs == (("speed", 4.0),)
    assert job.record_frames and not job.planner_process
    with pytest.raises(ReplayError, match="not JSON"):
        build_job(route_row(policy_kwargs="{oops"), tmp_path / "s.yaml")
    with pytest.raises(ReplayError, match="cannot be built today"):
        build_job(route_row(policy_kwargs='{"wings": 2}'), tmp_path / "s.yaml")


def test_match_needs_kind_actor_and_time_within_one_tick() -> None:
    rec = infraction(t=12.75)
    ok = InfractionEvent("red_light", 12.80, 0.0, 0.0, "C", "traffic_light")
    assert find_match(rec, [ok], 0.05) is ok
    assert find_match(rec, [InfractionEvent("red_light", 12.85, 0.0, 0.0, "C")], 0.05) is None
    assert find_match(rec, [InfractionEvent("red_light", 12.75, 0.0, 0.0, "D")], 0.05) is None
    assert find_match(rec, [InfractionEvent("stop_infraction", 12.75, 0.0, 0.0, "C")], 0.05) is None
