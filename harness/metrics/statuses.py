"""The leaderboards' route status strings, entry statuses and how our route endings map onto them (pure).

Every string is the upstream one, character for character (``tests/unit/test_statuses.py`` pins each
with its file and line). Sources: leaderboard-1.0 (commit 2165f5e) ``leaderboard/leaderboard_evaluator.py``
(``_load_and_run_scenario``: the crash messages) and ``leaderboard/utils/statistics_manager.py``
(``compute_route_statistics``: the criteria messages and ``'Completed'`` / ``'Failed'``;
``save_global_record``: the entry status); leaderboard-2.0 (a87a341) / 2.1 (cfecdc8)
``statistics_manager.py`` (``FAILURE_MESSAGES``, ``'Perfect'``, ``compute_global_statistics``,
``validate_and_write_statistics``). TransFuser's Longest6 (``statistics_manager_local.py``,
``leaderboard_evaluator_local.py``) writes exactly leaderboard-1.0's strings, so ``longest6`` shares them.

A route's status is composed as the leaderboard does: ``Completed`` (2.x: ``Perfect`` when the route has
no infraction at all, min-speed ones included) when the target was reached, else ``Failed - <message>``,
where the message starts as the crash message (ours: :data:`FAILURE_KINDS`) and is overwritten by the
route timeout, then by a route deviation or a block. Our own words for a failure (the planner's exception,
SUMO's error) never go into the status: they are the row's ``reason``.

We never write a bare ``Failed``: upstream it means "not completed and no message", which our harness
cannot produce (every route ends by a criterion, the tick cap = the route timeout, or a crash), and
TransFuser's ``result_parser.py`` aborts on it.
"""

from __future__ import annotations

from collections.abc import Sequence
from types import MappingProxyType

# ---------------------------------------------------------------- route statuses (leaderboard-1.0)

STATUS_COMPLETED = "Completed"  # LB-1.0 statistics_manager.py compute_route_statistics (:200)
STATUS_FAILED = "Failed"  # LB-1.0 statistics_manager.py compute_route_statistics (:202); never written alone
STATUS_PERFECT = "Perfect"  # LB-2.0 statistics_manager.py:401 compute_route_statistics (target reached, 0 infractions)
FAILED_PREFIX = "Failed - "  # LB-1.0 statistics_manager.py (:204): status += ' - ' + failure

# criteria failure messages (LB-1.0 statistics_manager.py compute_route_statistics; 2.x identical)
FAILURE_TIMED_OUT = "Agent timed out"  # LB-1.0 statistics_manager.py:145
FAILURE_DEVIATED = "Agent deviated from the route"  # LB-1.0 statistics_manager.py:173
FAILURE_BLOCKED = "Agent got blocked"  # LB-1.0 statistics_manager.py:181
# crash messages (LB-1.0 leaderboard_evaluator.py _load_and_run_scenario; 2.x FAILURE_MESSAGES)
FAILURE_SENSORS_INVALID = "Agent's sensors were invalid"  # LB-1.0 leaderboard_evaluator.py:283 (never ours)
FAILURE_AGENT_SETUP = "Agent couldn't be set up"  # LB-1.0 leaderboard_evaluator.py:296
FAILURE_SIMULATION_CRASHED = "Simulation crashed"  # LB-1.0 leaderboard_evaluator.py:327, :357
FAILURE_AGENT_CRASHED = "Agent crashed"  # LB-1.0 leaderboard_evaluator.py:350

STATUS_DEVIATED = FAILED_PREFIX + FAILURE_DEVIATED
STATUS_BLOCKED = FAILED_PREFIX + FAILURE_BLOCKED
STATUS_TIMED_OUT = FAILED_PREFIX + FAILURE_TIMED_OUT
STATUS_AGENT_CRASHED = FAILED_PREFIX + FAILURE_AGENT_CRASHED
STATUS_AGENT_SETUP = FAILED_PREFIX + FAILURE_AGENT_SETUP
STATUS_SIMULATION_CRASHED = FAILED_PREFIX + FAILURE_SIMULATION_CRASHED

# ---------------------------------------------------------------- entry statuses

ENTRY_STARTED = "Started"  # LB-1.0 leaderboard_evaluator.py:250 (while running)
ENTRY_FINISHED = "Finished"  # LB-1.0 statistics_manager.py:322
ENTRY_MISSING_DATA = "Finished with missing data"  # LB-1.0 statistics_manager.py:332
ENTRY_AGENT_ERRORS = "Finished with agent errors"  # LB-1.0 statistics_manager.py:338
ENTRY_CRASHED = "Crashed"  # LB-1.0 leaderboard_evaluator.py:328, :358 (then sys.exit)
ENTRY_REJECTED = "Rejected"  # LB-1.0 leaderboard_evaluator.py:284 (then sys.exit)
ENTRY_INVALID = "Invalid"  # LB-2.0 statistics_manager.py validate_and_write_statistics
#: LB-2.0 statistics_manager.py ELIGIBLE_VALUES (:55)
ELIGIBLE_2X: MappingProxyType[str, bool] = MappingProxyType(
    {ENTRY_STARTED: False, ENTRY_FINISHED: True, ENTRY_REJECTED: False, ENTRY_CRASHED: False, ENTRY_INVALID: False}
)

# ---------------------------------------------------------------- dialects

DIALECT_LONGEST6 = "longest6"
DIALECT_LB10 = "leaderboard-1.0"
DIALECT_LB20 = "leaderboard-2.0"
DIALECT_LB21 = "leaderboard-2.1"
DIALECTS: tuple[str, ...] = (DIALECT_LONGEST6, DIALECT_LB10, DIALECT_LB20, DIALECT_LB21)
DIALECTS_2X = frozenset({DIALECT_LB20, DIALECT_LB21})

#: our failure kinds (``EpisodeLog.failure``) -> the leaderboard's crash message
FAILURE_KINDS: MappingProxyType[str, str] = MappingProxyType(
    {
        "agent_setup": FAILURE_AGENT_SETUP,  # the policy could not be built / its process not started
        "agent_crashed": FAILURE_AGENT_CRASHED,  # plan() raised, timed out, died, returned an invalid plan (NaN)
        "simulation_crashed": FAILURE_SIMULATION_CRASHED,  # SUMO raised, the worker or Ray task died
    }
)

#: our ``termination`` values -> the criteria's failure message ("completed" has none)
TERMINATION_FAILURE: MappingProxyType[str, str] = MappingProxyType(
    {"route_deviation": FAILURE_DEVIATED, "vehicle_blocked": FAILURE_BLOCKED, "route_timeout": FAILURE_TIMED_OUT}
)

#: our ``termination`` values -> leaderboard-1.0 status (kept for readers of the old map)
TERMINATION_STATUS: MappingProxyType[str, str] = MappingProxyType(
    {
        "completed": STATUS_COMPLETED,
        "route_deviation": STATUS_DEVIATED,
        "vehicle_blocked": STATUS_BLOCKED,
        "route_timeout": STATUS_TIMED_OUT,
        "error": STATUS_SIMULATION_CRASHED,
    }
)


def check_dialect(dialect: str) -> str:
    if dialect not in DIALECTS:
        raise ValueError(f"unknown scoring dialect {dialect!r}; known: {', '.join(DIALECTS)}")
    return dialect


def route_status(dialect: str, termination: str, failure: str = "", num_infractions: int = 0) -> str:
    """The route's status string in ``dialect``.

    termination: our criteria termination ("completed", "route_deviation", "vehicle_blocked",
    "route_timeout") or "" when the route ended by a failure; failure: a key of FAILURE_KINDS or "";
    num_infractions: every infraction entry of the route (2.x ``num_infractions``: min-speed ones too),
    only used to tell ``Perfect`` from ``Completed``.
    """
    check_dialect(dialect)
    if termination == "completed":
        if dialect in DIALECTS_2X and num_infractions == 0:
            return STATUS_PERFECT
        return STATUS_COMPLETED
    if failure and failure not in FAILURE_KINDS:
        raise ValueError(f"unknown failure kind {failure!r}; known: {', '.join(FAILURE_KINDS)}")
    # LB: failure = crash message, overwritten by the timeout, then by deviation / blocked
    message = FAILURE_KINDS.get(failure, "")
    message = TERMINATION_FAILURE.get(termination, message)
    # a route cut without an ending or a crash ran into the episode's tick cap: the route timeout
    return FAILED_PREFIX + (message or FAILURE_TIMED_OUT)


def legacy_failure(status: str) -> str:
    """The failure kind of a status written before the leaderboard strings (``Failed - planner …``), else ""."""
    if status.startswith("Failed - planner could not be built"):
        return "agent_setup"
    if status.startswith("Failed - planner"):
        return "agent_crashed"
    if status.startswith(("Failed - simulation", "Failed - worker", "Failed - ray")):
        return "simulation_crashed"
    return ""


def is_leaderboard_status(status: str) -> bool:
    """True for a status some dialect writes (so that old rows with our own words can be told apart)."""
    if status in (STATUS_COMPLETED, STATUS_PERFECT):
        return True
    messages = set(FAILURE_KINDS.values()) | set(TERMINATION_FAILURE.values()) | {FAILURE_SENSORS_INVALID}
    return status.startswith(FAILED_PREFIX) and status.removeprefix(FAILED_PREFIX) in messages


def entry_status(dialect: str, statuses: Sequence[str], expected: int) -> tuple[str, bool]:
    """(entry_status, eligible) of a finished run with these route statuses, ``expected`` route runs planned.

    leaderboard-1.0 / longest6: a simulation crash (or invalid sensors) stops the leaderboard with
    ``Crashed`` (``Rejected``), not eligible; else missing routes give ``Finished with missing data``
    (not eligible); else any status naming the agent (``"Agent" in status``: crashes, but also time-outs,
    deviations and blocks) gives ``Finished with agent errors`` (eligible); else ``Finished``.
    We run on after a crash (the leaderboard exits), so every route still has its record.
    leaderboard-2.x: ``Finished``, ``Crashed`` if any status names a simulation crash, ``Rejected`` for
    invalid sensors (the last one wins); ``Invalid`` when not crashed and records are missing; eligible
    from ELIGIBLE_VALUES.
    """
    check_dialect(dialect)
    if dialect in DIALECTS_2X:
        entry = ENTRY_FINISHED
        for s in statuses:  # LB-2.0 compute_global_statistics: no break, the last one wins
            if FAILURE_SIMULATION_CRASHED in s:
                entry = ENTRY_CRASHED
            elif FAILURE_SENSORS_INVALID in s:
                entry = ENTRY_REJECTED
        if entry != ENTRY_CRASHED and len(statuses) != expected:
            entry = ENTRY_INVALID  # LB-2.0 validate_and_write_statistics: progress does not match
        return entry, ELIGIBLE_2X[entry]
    if any(FAILURE_SIMULATION_CRASHED in s for s in statuses):
        return ENTRY_CRASHED, False
    if any(FAILURE_SENSORS_INVALID in s for s in statuses):
        return ENTRY_REJECTED, False
    if len(statuses) != expected:
        return ENTRY_MISSING_DATA, False
    if any("Agent" in s for s in statuses):
        return ENTRY_AGENT_ERRORS, True
    return ENTRY_FINISHED, True


def global_status(dialect: str, statuses: Sequence[str]) -> str:
    """The global record's status: 1.0 ``Completed`` unless a route is not ``Completed`` (``Failed``);
    2.x ``Perfect`` downgraded to ``Completed`` then ``Failed`` (LB-2.0 compute_global_statistics)."""
    check_dialect(dialect)
    if dialect not in DIALECTS_2X:
        return STATUS_COMPLETED if all(s == STATUS_COMPLETED for s in statuses) else STATUS_FAILED
    result = STATUS_PERFECT
    for s in statuses:
        if STATUS_FAILED in s:
            return STATUS_FAILED
        if result == STATUS_PERFECT and s != STATUS_PERFECT:
            result = s
    return result
