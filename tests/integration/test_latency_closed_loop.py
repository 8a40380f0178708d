"""Planner latency on a real SUMO route: ``fixed:100`` and ``none`` give different rows, each reproducible."""

from __future__ import annotations

from dataclasses import asdict

import pytest

from harness.run.jobs import RouteJob, config_hash, execute_job

pytestmark = pytest.mark.integration

# what decides a run's outcome (not wall time, planner timing or the realtime factor)
METRIC_COLUMNS = ("status", "termination", "DS", "RC", "IS", "km_driven", "collisions_pedestrian",
                  "collisions_vehicle", "collisions_layout", "red_light", "stop_infraction", "outside_route_lanes_m",
                  "route_dev", "route_timeout", "vehicle_blocked", "ticks", "sim_time_s", "smoothness", "efficiency")


def _metrics(job: RouteJob) -> tuple[object, ...]:
    row = asdict(execute_job(job).row)
    return tuple(row[c] for c in METRIC_COLUMNS)


def test_fixed_latency_differs_from_none_and_each_is_reproducible(suites) -> None:
    base = RouteJob(str(suites.grid), "turns_empty", 0, "constant-velocity", "instant", "longest6")
    late = RouteJob(str(suites.grid), "turns_empty", 0, "constant-velocity", "instant", "longest6", latency="fixed:100")
    none_a, none_b = _metrics(base), _metrics(base)
    late_a, late_b = _metrics(late), _metrics(late)
    assert none_a == none_b
    assert late_a == late_b
    assert none_a != late_a
    row = execute_job(late).row
    assert (row.latency, row.reproducible) == ("fixed:100", 1)
    assert config_hash(late) != config_hash(base)
    measured = execute_job(RouteJob(str(suites.grid), "turns_empty", 0, "constant-velocity", "instant", "longest6",
                                    latency="measured:2")).row
    assert (measured.latency, measured.reproducible) == ("measured:2", 0)
