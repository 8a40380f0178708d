"""Closed-loop episodes on the real SUMO (libsumo), tiny networks from conftest.py, no mocks.

Each test drives one short route (≈ 190–280 m) with a built-in or a scripted plug-in policy
(tests/integration/plugins/) and checks the row the harness writes for it.
"""

from __future__ import annotations

import csv
import math
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from harness.commands.run import RunRequest, run_suite
from harness.report.rows import read_infractions, read_route_rows
from harness.run.jobs import JobResult, RouteJob, execute_job
from harness.suite import load_suite
from harness.sumo.routing import resolve_route
from harness.sumo.world import EGO_ID, World

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]
PLUGINS = Path(__file__).resolve().parent / "plugins"
SIGNAL_IGNORER = f"{PLUGINS / 'signal_ignorer.py'}:SignalIgnorer"
NEVER_MOVING = f"{PLUGINS / 'scripted.py'}:NeverMoving"
STRAIGHT_AHEAD = f"{PLUGINS / 'scripted.py'}:StraightAhead"
STOP_THEN_GO = f"{PLUGINS / 'scripted.py'}:StopThenGo"

# SPEC §8 routes.csv columns, copied from the spec (not from harness.report.rows)
SPEC_ROUTE_COLUMNS = (
    "suite route_id seed policy mode scoring status termination DS RC IS route_length_m km_driven "
    "collisions_pedestrian collisions_vehicle collisions_layout red_light stop_infraction outside_route_lanes_m "
    "route_dev route_timeout vehicle_blocked think_ratio planner_ms_mean planner_ms_p95 ticks sim_time_s "
    "wall_time_s realtime_factor harness_version sumo_version config_hash"
).split()
COUNT_COLUMNS = ("collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light", "stop_infraction",
                 "route_dev", "route_timeout", "vehicle_blocked")
METRIC_COLUMNS = ("DS", "RC", "IS", *COUNT_COLUMNS, "outside_route_lanes_m", "km_driven", "ticks", "sim_time_s",
                  "termination", "status")


def run(suite: Path, route_id: str, policy: str, *, seed: int = 0, scoring: str = "longest6",
        kwargs: tuple[tuple[str, object], ...] = (), world_factory: object = None) -> JobResult:
    job = RouteJob(str(suite), route_id, seed, policy, "instant", scoring, kwargs)
    return execute_job(job, world_factory=world_factory)


# IS factor per counted event, written out from the leaderboard's statistics_manager.py (not read from
# harness.metrics.scoring): collisions 0.50 / 0.60 / 0.65, red light 0.70, stop sign 0.80 under
# leaderboard-1.0 and 1.0 under TransFuser's Longest6 (statistics_manager_local.py); a route deviation,
# timeout or block ends the route without a factor.
LB10_FACTOR = {"collisions_pedestrian": 0.50, "collisions_vehicle": 0.60, "collisions_layout": 0.65,
               "red_light": 0.70, "stop_infraction": 0.80, "route_dev": 1.0, "route_timeout": 1.0,
               "vehicle_blocked": 1.0}
HAND_FACTOR = {"leaderboard-1.0": LB10_FACTOR, "longest6": LB10_FACTOR | {"stop_infraction": 1.0}}


def assert_score_consistent(res: JobResult, scoring: str = "longest6") -> None:
    """DS = RC × IS; IS = Π of the hand-written leaderboard factor of each counted event (no metres
    outside the lanes in these tests); every count column = the number of its events."""
    row = res.row
    assert row.DS == pytest.approx(row.RC * row.IS, abs=1e-9)
    assert row.outside_route_lanes_m == 0.0, f"unexpected metres outside the route lanes: {row}"
    factors = [HAND_FACTOR[scoring][e.kind] for e in res.events]  # KeyError: an event kind this table lacks
    assert res.penalties == pytest.approx(factors, abs=1e-12)
    assert row.IS == pytest.approx(math.prod(factors), abs=1e-12)
    for kind in COUNT_COLUMNS:
        assert getattr(row, kind) == sum(e.kind == kind for e in res.events), kind


def describe(res: JobResult) -> str:
    r = res.row
    return (f"status={r.status!r} termination={r.termination!r} DS={r.DS:.1f} RC={r.RC:.1f} IS={r.IS:.3f} "
            f"t={r.sim_time_s:.2f}s events={[(e.kind, round(e.t, 2), e.actor_id) for e in res.events]}")


# ---------------------------------------------------------------- 1. the expert


def test_autopilot_completes_route_with_high_ds(suites, tmp_path: Path) -> None:
    out = run_suite(RunRequest(str(suites.grid), policy="autopilot", route_ids=("turns",), workers=0, quiet=True,
                               out=tmp_path / "out"))
    with open(out / "routes.csv", newline="") as f:
        header = next(csv.reader(f))
    missing = [c for c in SPEC_ROUTE_COLUMNS if c not in header]
    assert not missing, f"routes.csv lacks SPEC §8 columns {missing}"
    assert header[: len(SPEC_ROUTE_COLUMNS)] == SPEC_ROUTE_COLUMNS, "SPEC §8 column order"
    (row,) = read_route_rows(out / "routes.csv")
    infractions = read_infractions(out / "infractions.csv") if (out / "infractions.csv").exists() else []
    assert row.status == "Completed", row
    assert row.termination == "completed"
    assert row.RC == 100.0
    assert row.DS >= 95.0, (row, infractions)
    assert row.DS == pytest.approx(row.RC * row.IS, abs=1e-9)
    assert row.outside_route_lanes_m == 0.0, "the autopilot drove outside its lanes (IS would get a factor)"
    assert row.IS == pytest.approx(math.prod(HAND_FACTOR["longest6"][i.kind] for i in infractions), abs=1e-12)
    for kind in COUNT_COLUMNS:
        assert getattr(row, kind) == sum(i.kind == kind for i in infractions), kind
    suite = load_suite(suites.grid)
    assert row.route_length_m == pytest.approx(resolve_route(suite, suite.routes[0]).length_m)
    assert 200.0 < row.route_length_m < 400.0
    assert row.ticks > 0 and row.sim_time_s > 0 and row.sumo_version and row.config_hash
    for name in ("summary.csv", "simulation_results.json", "routes.xml"):
        assert (out / name).is_file(), name


# ---------------------------------------------------------------- 2. red light


def test_red_light_runner_gets_exactly_one_red_light(suites) -> None:
    res = run(suites.cross_tls, "through_red", SIGNAL_IGNORER)
    row = res.row
    assert row.red_light == 1, describe(res)
    (event,) = [e for e in res.events if e.kind == "red_light"]
    assert event.actor_id == "C"
    assert math.hypot(event.x - 100.0, event.y - 0.0) < 15.0, "event at C's stop line"
    assert row.status == "Completed", describe(res)
    assert row.collisions_vehicle == row.collisions_pedestrian == row.collisions_layout == 0
    assert row.IS == pytest.approx(0.70), "one red light (LB)"
    assert_score_consistent(res)


# ---------------------------------------------------------------- 3. blocked


def test_never_moving_policy_is_blocked_after_180s(suites) -> None:
    res = run(suites.grid, "turns_empty", NEVER_MOVING)
    row = res.row
    assert row.termination == "vehicle_blocked", describe(res)
    assert row.status == "Failed - Agent got blocked"
    assert row.sim_time_s == pytest.approx(180.0, abs=1.0)
    assert row.vehicle_blocked == 1 and row.route_timeout == 0 and row.route_dev == 0
    assert row.RC < 5.0
    assert_score_consistent(res)


def test_autopilot_waiting_at_a_red_light_is_never_teleported(suites) -> None:
    # cross_tls's light stays red for 10 000 s; SUMO teleports cars that wait 120 s
    # (--time-to-teleport), which would carry the ego over the red light it waits at
    res = run(suites.cross_tls, "through_red", "autopilot")
    row = res.row
    # it waits at the light until the route's time limit (161 s here), never carried over it
    assert row.termination == "route_timeout", describe(res)
    assert row.red_light == 0 and row.RC < 50.0, describe(res)


# ---------------------------------------------------------------- 4. route deviation


def test_driving_straight_off_a_turning_route_deviates(suites) -> None:
    res = run(suites.grid, "turns_empty", STRAIGHT_AHEAD)
    row = res.row
    assert row.termination == "route_deviation", describe(res)
    assert row.status == "Failed - Agent deviated from the route"
    assert row.route_dev == 1
    # the route turns left at B0 (≈ 95 m): the ego leaves it there, 30 m later it has deviated
    assert 20.0 < row.RC < 60.0, describe(res)
    assert row.sim_time_s < 30.0


# ---------------------------------------------------------------- 5. vehicle collision


STOPPED_ID = "stopped_car"
STOPPED_AHEAD_M = 40.0  # [m] ahead of the ego's front bumper, on its lane


class WorldWithStoppedCar(World):
    """A World that puts one standing SUMO car on the ego's lane 40 m ahead, after the ego."""

    def insert_ego(self, route, controlled):  # type: ignore[no-untyped-def]
        ego = super().insert_ego(route, controlled)
        lane = self.sim.vehicle.getLaneID(EGO_ID)
        pos = self.sim.vehicle.getLanePosition(EGO_ID) + STOPPED_AHEAD_M
        self.sim.route.add("stopped_route", list(route.edges))
        self.sim.vehicle.add(STOPPED_ID, "stopped_route", typeID="bg_car", departLane=lane.rsplit("_", 1)[1],
                             departPos=f"{pos:.2f}", departSpeed="0")
        self.sim.vehicle.setSpeedMode(STOPPED_ID, 0)
        self.sim.vehicle.setSpeed(STOPPED_ID, 0.0)
        self.scenario_vehicles.add(STOPPED_ID)
        return ego


def test_ramming_a_stopped_car_counts_one_vehicle_collision(suites) -> None:
    res = run(suites.cross_stop, "main", SIGNAL_IGNORER, world_factory=WorldWithStoppedCar)
    row = res.row
    hits = [e for e in res.events if e.kind == "collisions_vehicle"]
    assert [e.actor_id for e in hits] == [STOPPED_ID], describe(res)
    assert 5.0 < hits[0].t < 15.0, "the contact happens ≈ 40 m after the start"
    assert row.collisions_vehicle == 1
    assert row.collisions_layout == 0 and row.collisions_pedestrian == 0
    assert row.status == "Completed", describe(res)
    assert row.IS == pytest.approx(0.60), "one vehicle collision (LB)"
    assert_score_consistent(res)


# ---------------------------------------------------------------- 6. stop sign


def _stop_line_arc_m(suite_path: Path, route_id: str) -> float:
    """Arc length [m] along the route at which it first enters the junction (the stop line)."""
    suite = load_suite(suite_path)
    route = resolve_route(suite, next(r for r in suite.routes if r.id == route_id))
    first_internal = next(i for i, k in enumerate(route.lane_of_point) if route.lanes[k].startswith(":"))
    return float(first_internal)  # 1 m points


def test_stop_sign_runner_gets_stop_infraction(suites) -> None:
    res = run(suites.cross_stop, "minor", SIGNAL_IGNORER, scoring="leaderboard-1.0")
    assert res.row.stop_infraction == 1, describe(res)
    assert res.row.red_light == 0
    assert res.row.status == "Completed", describe(res)
    assert res.row.IS == pytest.approx(0.80), "leaderboard-1.0 penalises a stop infraction"
    assert_score_consistent(res, "leaderboard-1.0")

    stop_at = _stop_line_arc_m(suites.cross_stop, "minor")
    assert 80.0 < stop_at < 100.0
    res = run(suites.cross_stop, "minor", STOP_THEN_GO, scoring="leaderboard-1.0", kwargs=(("stop_at_m", stop_at),))
    assert res.row.stop_infraction == 0, describe(res)
    assert res.row.status == "Completed", describe(res)
    assert res.row.IS == 1.0 and res.row.DS == 100.0


# ---------------------------------------------------------------- 7. determinism


def test_same_seed_twice_gives_identical_metrics(suites, tmp_path: Path) -> None:
    """In this process, then in a spawned worker process (another PYTHONHASHSEED): same metrics."""
    first = run(suites.grid, "turns", "autopilot", seed=3).row
    out = run_suite(RunRequest(str(suites.grid), policy="autopilot", mode="instant", seeds=(3,), route_ids=("turns",),
                               workers=1, quiet=True, out=tmp_path / "out"))
    (second,) = read_route_rows(out / "routes.csv")
    a = {c: getattr(first, c) for c in METRIC_COLUMNS}
    b = {c: getattr(second, c) for c in METRIC_COLUMNS}
    assert a == b
    assert first.ticks > 100


# ---------------------------------------------------------------- 8. plug-in file outside the repo


def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "harness", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=120)


# appended to the copied plug-in: each construction notes the name of the process it happens in
PLUGIN_MARKER = """

import multiprocessing as _mp
from pathlib import Path as _Path


class MarkedSignalIgnorer(SignalIgnorer):
    def __init__(self, speed: float = 8.0) -> None:
        super().__init__(speed)
        with _Path(__file__).with_suffix(".built").open("a") as f:
            f.write(_mp.current_process().name + "\\n")
"""


def test_plugin_from_file_outside_repo_loads(suites, tmp_path: Path) -> None:
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    plugin = elsewhere / "my_policy.py"
    plugin.write_text((PLUGINS / "signal_ignorer.py").read_text() + PLUGIN_MARKER)
    assert ROOT not in plugin.resolve().parents
    out = tmp_path / "out"
    spec = f"{plugin}:MarkedSignalIgnorer"
    res = _cli("run", "--routes", str(suites.cross_stop), "--route-ids", "main", "--policy", spec,
               "--policy-arg", "speed=6", "--planner-timeout", "30", "--workers", "0", "--quiet", "--out", str(out),
               cwd=elsewhere)
    assert res.returncode == 0, res.stderr
    (row,) = read_route_rows(out / "routes.csv")
    assert row.policy == spec
    assert row.status == "Completed", row
    built_in = plugin.with_suffix(".built").read_text().splitlines()
    assert f"planner:{spec}" in built_in, f"the plug-in was not built in its planner process: {built_in}"
    # speed=6 reached the plug-in: from rest to 6 m/s, then 6 m/s to the end (measured 5.89 m/s: 196 m in
    # 33.25 s); at its default 8 m/s it would be above 7
    mean_speed = row.km_driven * 1000.0 / row.sim_time_s  # [m/s]
    assert 5.0 < mean_speed < 6.0, mean_speed


# ---------------------------------------------------------------- 9. bad input


def _bad_suite(tmp_path: Path, net: Path, route: dict, network: str | None = None) -> Path:
    path = tmp_path / "bad.yaml"
    doc = {"name": "bad", "network": network or str(net), "traffic": {"vehicles": 0, "pedestrians": 0},
           "routes": [route]}
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


BAD_INPUTS = {  # case -> (route, network override, texts the message must contain besides the file)
    "unknown_edge": ({"id": "r_unknown", "edges": ["WC", "NOPE"]}, None, ["r_unknown", "edges[1]", "NOPE"]),
    "disconnected": ({"id": "r_gap", "edges": ["WC", "NC"]}, None, ["r_gap", "edges[1]", "'NC'"]),
    "unknown_scenario": ({"id": "r_scn", "edges": ["WC", "CE"], "scenarios": [{"type": "teleport", "at": 10}]},
                         None, ["r_scn", "scenarios[0].type", "teleport"]),
    "unknown_key": ({"id": "r_key", "edges": ["WC", "CE"], "speed_limit": 3}, None, ["r_key", "speed_limit"]),
    "missing_network": ({"id": "r_net", "edges": ["WC", "CE"]}, "no_such.net.xml", ["network", "no_such.net.xml"]),
}


@pytest.mark.parametrize("case", list(BAD_INPUTS))
def test_bad_suite_inputs_exit_nonzero_with_clear_message(suites, tmp_path: Path, case: str) -> None:
    route, network, needles = BAD_INPUTS[case]
    path = _bad_suite(tmp_path, suites.cross_stop_net, route, network)
    res = _cli("run", "--routes", str(path), "--policy", "autopilot", "--workers", "0", "--quiet",
               "--out", str(tmp_path / "out"), cwd=tmp_path)
    assert res.returncode == 2, (res.returncode, res.stderr)
    assert "Traceback" not in res.stderr, res.stderr
    assert str(path) in res.stderr, res.stderr
    for needle in needles:
        assert needle in res.stderr, (needle, res.stderr)
    assert not (tmp_path / "out" / "routes.csv").exists()


def test_route_ending_at_a_dead_end_completes(suites, tmp_path: Path) -> None:
    # E -> E2 ends at the network's edge: SUMO removes a car that reaches the end of its last
    # lane, so the route stops DEAD_END_TRIM_M short of it and the ego completes before that
    suite = tmp_path / "dead_end.yaml"
    shutil.copy(suites.cross_stop_net, tmp_path / suites.cross_stop_net.name)
    suite.write_text(yaml.safe_dump({
        "name": "dead_end", "network": suites.cross_stop_net.name, "traffic": {"vehicles": 0, "pedestrians": 0},
        "routes": [{"id": "to_the_end", "edges": ["WC", "CE", "EE2"]}]}))
    loaded = load_suite(suite)
    route = resolve_route(loaded, loaded.routes[0])
    full = 300.0  # [m] three 100 m edges
    assert route.length_m < full - 4.0  # trimmed (the lanes end a few metres inside the junctions too)
    for policy in ("autopilot", str(PLUGINS / "signal_ignorer.py") + ":SignalIgnorer"):
        res = run(suite, "to_the_end", policy)
        assert res.row.status == "Completed", describe(res)
        assert res.row.RC == 100.0
