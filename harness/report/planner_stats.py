"""``planner_stats.csv``: per route run, the planner's compute and IPC time (written beside routes.csv).
"""

from __future__ import annotations

from pathlib import Path

from harness.run.planner.remote import PlannerStats

# ---------------------------------------------------------------- planner_stats.csv

PLANNER_STATS_COLUMNS = ("route_id", "seed", "compute_ms_mean", "ipc_ms_mean", "calls")


def append_planner_stats(path: Path | str, route_id: str, seed: int, stats: PlannerStats) -> None:
    """Append one route run's planner timing to planner_stats.csv (atomic, as routes.csv)."""
    from harness.report.csv_files import append_csv, encode_csv_line

    Path(path).parent.mkdir(parents=True, exist_ok=True)
    append_csv(path, PLANNER_STATS_COLUMNS,
            encode_csv_line((route_id, int(seed), float(stats.compute_ms_mean), float(stats.ipc_ms_mean), int(stats.calls))))


def read_planner_stats(path: Path | str) -> list[dict[str, str]]:
    """The complete rows of a planner_stats.csv ([] if missing)."""
    from harness.report.csv_files import read_csv_records

    return read_csv_records(path, PLANNER_STATS_COLUMNS)


def prune_planner_stats(path: Path | str, finished: set[tuple[str, int]]) -> None:
    """Keep only rows of finished (route_id, seed) route runs (``--resume``), rewriting atomically."""
    from harness.report.csv_files import encode_csv_line, write_atomic

    rows = read_planner_stats(path)
    keep = [r for r in rows if (r["route_id"], int(r["seed"])) in finished]
    if len(keep) != len(rows):
        body = b"".join(encode_csv_line(r[c] for c in PLANNER_STATS_COLUMNS) for r in keep)
        write_atomic(path, encode_csv_line(PLANNER_STATS_COLUMNS) + body)
