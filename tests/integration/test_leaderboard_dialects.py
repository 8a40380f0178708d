"""The leaderboards' statuses and dialects on real SUMO runs (the tiny networks of conftest.py):
a NaN plan is ``Failed - Agent crashed`` with our reason apart; a policy that cannot be built is
``Failed - Agent couldn't be set up``; leaderboard-2.0 penalises a stop (x 0.8) and reports a minimum speed;
leaderboard-2.1 weighs a red light 0.4; a run directory holds one ``.json``, its leaderboard file."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from harness.commands.run import RunRequest, run_suite
from harness.report.rows import read_route_rows
from harness.run.jobs import RouteJob, execute_job

pytestmark = pytest.mark.integration

PLUGINS = Path(__file__).resolve().parent / "plugins"
NAN_AFTER = f"{PLUGINS / 'faulty.py'}:NaNAfter"
SIGNAL_IGNORER = f"{PLUGINS / 'signal_ignorer.py'}:SignalIgnorer"


def _job(suite: Path, route_id: str, policy: str, scoring: str = "longest6",
         kwargs: tuple[tuple[str, object], ...] = ()) -> RouteJob:
    return RouteJob(str(suite), route_id, 0, policy, "instant", scoring, kwargs)


def test_nan_plan_is_agent_crashed_with_the_reason_kept(suites, tmp_path: Path) -> None:
    out = run_suite(RunRequest(str(suites.grid), policy=NAN_AFTER, mode="instant", route_ids=("turns_empty",),
                               workers=0, quiet=True, out=tmp_path / "out", in_process_planner=True,
                               policy_kwargs=(("after_s", 1.0),)))
    (row,) = read_route_rows(out / "routes.csv")
    assert row.status == "Failed - Agent crashed", row
    assert row.reason.startswith("planner invalid plan: plan waypoints contain NaN"), row.reason
    assert row.termination == "" and 0.0 < row.RC < 100.0 and row.success == 0.0
    data = json.loads((out / "simulation_results.json").read_text())
    (rec,) = data["_checkpoint"]["records"]
    assert rec["status"] == "Failed - Agent crashed" and rec["meta"]["reason"] == row.reason
    assert data["entry_status"] == "Finished with agent errors" and data["eligible"] is True
    # result_parser reads every *.json below --results as a leaderboard file: only ours may be there
    assert sorted(p.relative_to(out).as_posix() for p in out.rglob("*.json")) == ["simulation_results.json"]


def test_policy_that_cannot_be_built_could_not_be_set_up(suites) -> None:
    res = execute_job(_job(suites.grid, "turns_empty", SIGNAL_IGNORER, kwargs=(("bogus", 1),)))
    assert res.row.status == "Failed - Agent couldn't be set up", res.row
    assert res.row.reason.startswith("planner could not be built"), res.row.reason
    assert res.row.RC == 0.0 and res.row.ticks == 0


def test_leaderboard_2_0_penalises_the_stop_and_reports_a_minimum_speed(suites) -> None:
    res = execute_job(_job(suites.cross_stop, "minor", SIGNAL_IGNORER, "leaderboard-2.0"))
    row = res.row
    assert row.stop_infraction == 1 and row.red_light == 0, row
    assert row.status == "Completed", row  # not Perfect: it has an infraction
    # no background traffic: every minimum-speed checkpoint is 100 % (no data), so only the stop costs
    assert row.min_speed == 100.0 and row.min_speed_infractions == 0
    assert row.IS == pytest.approx(0.8) and row.DS == pytest.approx(row.RC * 0.8)
    assert res.penalties == [0.8]
    assert row.success == 0.0  # a stop infraction is an infraction for Bench2Drive too
    assert 0.0 <= row.smoothness <= 1.0


def test_longest6_records_the_same_stop_without_penalty_and_no_min_speed_events(suites) -> None:
    res = execute_job(_job(suites.cross_stop, "minor", SIGNAL_IGNORER, "longest6"))
    assert res.row.stop_infraction == 1 and res.row.IS == 1.0 and res.row.status == "Completed"
    assert not [e for e in res.events if e.kind in ("min_speed_infractions", "scenario_timeouts")]


def test_leaderboard_2_1_weighs_a_red_light(suites) -> None:
    res = execute_job(_job(suites.cross_tls, "through_red", SIGNAL_IGNORER, "leaderboard-2.1"))
    assert res.row.red_light == 1, res.row
    assert res.row.IS == pytest.approx(round(1 / 1.4, 6))  # IS = 1 / (1 + 0.4)
    assert res.penalties == [0.4]


def test_leaderboard_2_0_json_layout_from_a_run(suites, tmp_path: Path) -> None:
    out = run_suite(RunRequest(str(suites.cross_stop), policy=SIGNAL_IGNORER, mode="instant", route_ids=("minor",),
                               workers=0, quiet=True, out=tmp_path / "out", scoring="leaderboard-2.0",
                               in_process_planner=True))
    data = json.loads((out / "simulation_results.json").read_text())
    (rec,) = data["_checkpoint"]["records"]
    assert rec["route_id"] == "RouteScenario_0_rep0" and rec["status"] == "Completed"
    assert len(rec["infractions"]["stop_infraction"]) == 1 and rec["num_infractions"] == 1
    assert data["labels"][-1] == "Min speed infractions" and data["entry_status"] == "Finished"


def test_waypoint_suite_can_use_the_leaderboards_straight_line_length(suites, tmp_path: Path) -> None:
    """route_length: waypoints -> per-km length = the straight lines between the waypoints (leaderboard-1.0's
    compute_route_length), the same in routes.csv, summary.csv and the JSON; the dense length is kept apart."""
    suite = tmp_path / "wp.yaml"
    suite.write_text(f"name: wp\nnetwork: {suites.cross_stop_net}\ncarla_town: Town01\nroute_length: waypoints\n"
                     "traffic: {vehicles: 0, pedestrians: 0}\n"
                     "routes:\n  - id: main\n    waypoints: [[10.0, -1.6], [60.0, -1.6], [140.0, -1.6], [190.0, -1.6]]\n")
    out = run_suite(RunRequest(str(suite), policy=SIGNAL_IGNORER, mode="instant", workers=0, quiet=True,
                               out=tmp_path / "out", in_process_planner=True))
    (row,) = read_route_rows(out / "routes.csv")
    assert row.route_length_m == pytest.approx(180.0)  # 50 m + 80 m + 50 m
    assert row.route_length_dense_m != pytest.approx(180.0, abs=1e-6) and row.route_length_dense_m > 100.0
    assert row.km_driven == pytest.approx(0.180 * row.RC / 100.0)
    assert row.carla_town == "Town01"
    (rec,) = json.loads((out / "simulation_results.json").read_text())["_checkpoint"]["records"]
    assert rec["meta"]["route_length"] == pytest.approx(180.0)
    with open(out / "summary.csv") as f:
        header, values = f.readline().strip().split(","), f.readline().strip().split(",")
    assert float(values[header.index("km_driven")]) == pytest.approx(row.km_driven)
