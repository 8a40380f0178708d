"""The leaderboard's route status strings and the map from our ``termination`` values to them.
"""

from __future__ import annotations

try:  # POSIX advisory locks; without them appends are still atomic, headers may repeat
    import fcntl
except ImportError:  # pragma: no cover - non-POSIX
    fcntl = None  # type: ignore[assignment]


# leaderboard-1.0 route status strings (leaderboard_evaluator.py / statistics_manager.py)


STATUS_COMPLETED = "Completed"
STATUS_FAILED = "Failed"
STATUS_DEVIATED = "Failed - Agent deviated from the route"
STATUS_BLOCKED = "Failed - Agent got blocked"
STATUS_TIMED_OUT = "Failed - Agent timed out"
STATUS_AGENT_CRASHED = "Failed - Agent crashed"
STATUS_SIMULATION_CRASHED = "Failed - Simulation crashed"

#: our ``termination`` values -> leaderboard status, used when ``status`` is not one already
TERMINATION_STATUS: dict[str, str] = {
    "completed": STATUS_COMPLETED,
    "route_deviation": STATUS_DEVIATED,
    "vehicle_blocked": STATUS_BLOCKED,
    "route_timeout": STATUS_TIMED_OUT,
    "error": STATUS_SIMULATION_CRASHED,
}
