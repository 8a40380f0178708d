"""The leaderboards' status strings, pinned one by one to the upstream source (file:line), and how our
route endings, failures and runs map onto them per dialect (harness.metrics.statuses)."""

from __future__ import annotations

import pytest

from harness.metrics import statuses as ST
from harness.metrics.statuses import entry_status, global_status, legacy_failure, route_status

LB10, L6, LB20, LB21 = "leaderboard-1.0", "longest6", "leaderboard-2.0", "leaderboard-2.1"


def test_route_status_strings_are_leaderboard_1_0s() -> None:
    assert ST.STATUS_COMPLETED == "Completed"  # leaderboard-1.0 leaderboard/utils/statistics_manager.py:200
    assert ST.STATUS_FAILED == "Failed"  # leaderboard-1.0 statistics_manager.py:202
    assert ST.FAILED_PREFIX == "Failed - "  # leaderboard-1.0 statistics_manager.py:204 (' - ' + failure)
    assert ST.FAILURE_TIMED_OUT == "Agent timed out"  # leaderboard-1.0 statistics_manager.py:145
    assert ST.FAILURE_DEVIATED == "Agent deviated from the route"  # leaderboard-1.0 statistics_manager.py:173
    assert ST.FAILURE_BLOCKED == "Agent got blocked"  # leaderboard-1.0 statistics_manager.py:181
    assert ST.FAILURE_SENSORS_INVALID == "Agent's sensors were invalid"  # leaderboard-1.0 leaderboard_evaluator.py:283
    assert ST.FAILURE_AGENT_SETUP == "Agent couldn't be set up"  # leaderboard-1.0 leaderboard_evaluator.py:296
    assert ST.FAILURE_SIMULATION_CRASHED == "Simulation crashed"  # leaderboard-1.0 leaderboard_evaluator.py:327, :357
    assert ST.FAILURE_AGENT_CRASHED == "Agent crashed"  # leaderboard-1.0 leaderboard_evaluator.py:350
    assert ST.STATUS_AGENT_CRASHED == "Failed - Agent crashed"
    assert ST.STATUS_SIMULATION_CRASHED == "Failed - Simulation crashed"
    assert ST.STATUS_AGENT_SETUP == "Failed - Agent couldn't be set up"
    assert ST.STATUS_DEVIATED == "Failed - Agent deviated from the route"
    assert ST.STATUS_BLOCKED == "Failed - Agent got blocked"
    assert ST.STATUS_TIMED_OUT == "Failed - Agent timed out"


def test_leaderboard_2x_strings() -> None:
    assert ST.STATUS_PERFECT == "Perfect"  # leaderboard-2.0 statistics_manager.py:401 (2.1: :401)
    # leaderboard-2.0 statistics_manager.py:58-63 FAILURE_MESSAGES: the same four crash messages as 1.0
    assert {ST.FAILURE_SIMULATION_CRASHED, ST.FAILURE_SENSORS_INVALID, ST.FAILURE_AGENT_SETUP,
            ST.FAILURE_AGENT_CRASHED} == {"Simulation crashed", "Agent's sensors were invalid",
                                         "Agent couldn't be set up", "Agent crashed"}
    # leaderboard-2.0 statistics_manager.py:55 ELIGIBLE_VALUES (2.1: :49)
    assert dict(ST.ELIGIBLE_2X) == {"Started": False, "Finished": True, "Rejected": False, "Crashed": False,
                                    "Invalid": False}


def test_entry_status_strings() -> None:
    assert ST.ENTRY_STARTED == "Started"  # leaderboard-1.0 leaderboard_evaluator.py:250
    assert ST.ENTRY_FINISHED == "Finished"  # leaderboard-1.0 statistics_manager.py:322
    assert ST.ENTRY_MISSING_DATA == "Finished with missing data"  # leaderboard-1.0 statistics_manager.py:332
    assert ST.ENTRY_AGENT_ERRORS == "Finished with agent errors"  # leaderboard-1.0 statistics_manager.py:338
    assert ST.ENTRY_CRASHED == "Crashed"  # leaderboard-1.0 leaderboard_evaluator.py:328, :358
    assert ST.ENTRY_REJECTED == "Rejected"  # leaderboard-1.0 leaderboard_evaluator.py:284
    assert ST.ENTRY_INVALID == "Invalid"  # leaderboard-2.0 statistics_manager.py:575


@pytest.mark.parametrize("dialect", [L6, LB10, LB20, LB21])
def test_route_status_from_endings_and_failures(dialect: str) -> None:
    assert route_status(dialect, "route_deviation") == "Failed - Agent deviated from the route"
    assert route_status(dialect, "vehicle_blocked") == "Failed - Agent got blocked"
    assert route_status(dialect, "route_timeout") == "Failed - Agent timed out"
    assert route_status(dialect, "", "agent_crashed") == "Failed - Agent crashed"
    assert route_status(dialect, "", "simulation_crashed") == "Failed - Simulation crashed"
    assert route_status(dialect, "", "agent_setup") == "Failed - Agent couldn't be set up"
    # the LB overwrites the crash message with the criteria's (timeout, then deviation / blocked)
    assert route_status(dialect, "route_deviation", "agent_crashed") == "Failed - Agent deviated from the route"
    # never a bare "Failed" (result_parser aborts on it): a cut route is the tick cap, the route timeout
    assert route_status(dialect, "") == "Failed - Agent timed out"


def test_completed_and_perfect() -> None:
    assert route_status(LB10, "completed", num_infractions=0) == "Completed"  # 1.0 has no Perfect
    assert route_status(L6, "completed", num_infractions=3) == "Completed"
    assert route_status(LB20, "completed", num_infractions=0) == "Perfect"
    assert route_status(LB21, "completed", num_infractions=0) == "Perfect"
    assert route_status(LB20, "completed", num_infractions=1) == "Completed"  # a min-speed entry counts too


def test_bad_dialect_and_failure_kind() -> None:
    with pytest.raises(ValueError, match="dialect"):
        route_status("carla-3.0", "completed")
    with pytest.raises(ValueError, match="failure kind"):
        route_status(LB10, "", "planner_oops")


def test_entry_status_leaderboard_1_0() -> None:
    ok = ["Completed", "Completed"]
    assert entry_status(LB10, ok, 2) == ("Finished", True)
    # any status naming the agent, also a time-out / deviation / block (statistics_manager.py:335-339)
    assert entry_status(LB10, ["Completed", "Failed - Agent timed out"], 2) == ("Finished with agent errors", True)
    assert entry_status(L6, ["Failed - Agent crashed", "Completed"], 2) == ("Finished with agent errors", True)
    assert entry_status(LB10, ok, 3) == ("Finished with missing data", False)
    # a simulation crash stops the leaderboard with entry_status "Crashed" (leaderboard_evaluator.py:358, :381)
    assert entry_status(LB10, ["Completed", "Failed - Simulation crashed"], 2) == ("Crashed", False)
    assert entry_status(LB10, ["Failed - Simulation crashed"], 5) == ("Crashed", False)


def test_entry_status_leaderboard_2_x() -> None:
    assert entry_status(LB20, ["Perfect", "Failed - Agent crashed"], 2) == ("Finished", True)
    assert entry_status(LB20, ["Perfect", "Failed - Simulation crashed"], 2) == ("Crashed", False)
    assert entry_status(LB21, ["Perfect"], 2) == ("Invalid", False)  # progress does not match the records
    assert entry_status(LB20, ["Failed - Simulation crashed"], 2) == ("Crashed", False)  # crashed: not Invalid


def test_global_status() -> None:
    assert global_status(LB10, ["Completed", "Completed"]) == "Completed"
    assert global_status(LB10, ["Completed", "Failed - Agent got blocked"]) == "Failed"
    assert global_status(LB20, ["Perfect", "Perfect"]) == "Perfect"
    assert global_status(LB20, ["Perfect", "Completed", "Perfect"]) == "Completed"
    assert global_status(LB20, ["Completed", "Failed - Agent crashed", "Perfect"]) == "Failed"


def test_old_statuses_with_our_words_map_to_failure_kinds() -> None:
    assert legacy_failure("Failed - planner exception: RuntimeError: x") == "agent_crashed"
    assert legacy_failure("Failed - planner timed out after 1.0 s") == "agent_crashed"
    assert legacy_failure("Failed - planner invalid plan: plan waypoints contain NaN") == "agent_crashed"
    assert legacy_failure("Failed - planner could not be built: boom") == "agent_setup"
    assert legacy_failure("Failed - simulation error: TraCIException: x") == "simulation_crashed"
    assert legacy_failure("Failed - worker died (exit code -9)") == "simulation_crashed"
    assert legacy_failure("Failed - ray task failed: X") == "simulation_crashed"
    assert legacy_failure("Failed - Agent got blocked") == ""
    assert ST.is_leaderboard_status("Failed - Agent crashed") and ST.is_leaderboard_status("Perfect")
    assert not ST.is_leaderboard_status("Failed - planner exception: RuntimeError: x")


def test_no_status_string_contains_an_underscore() -> None:
    # TransFuser's result_parser.py:302 sorts every filter value (status included) by int(x.split('_')[-1])
    # when it contains '_': a status with '_' and no trailing integer would raise ValueError
    strings = [ST.STATUS_COMPLETED, ST.STATUS_PERFECT] + [ST.FAILED_PREFIX + m for m in ST.FAILURE_KINDS.values()]
    strings += [ST.FAILED_PREFIX + m for m in ST.TERMINATION_FAILURE.values()]
    assert all("_" not in s for s in strings)
