"""The scripted scenarios (SPEC §3) on the real SUMO (libsumo): each one really happens in
front of the ego, and the same seed reproduces it exactly.

Every test writes a small suite on a bundled town (ci_town, or town05_like for the
multi-lane cut-in), with one scenario triggered early on a short route and no background
traffic, runs it through :func:`harness.run.jobs.execute_job` with ``keep_snapshots=True`` and
inspects the snapshots in the ego frame. Junction scenarios also record, through the
``world_factory`` hook, the lane and next-signal state of every scenario vehicle per step
(a snapshot gives boxes, not lanes). The autopilot (SUMO drives the ego) is used unless the
scenario needs an ego that does not react (ped_crossing: a policy that keeps going; the
control_loss noise only acts on a harness-controlled ego): there the route-following
SignalIgnorer plug-in drives.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
import sumolib
import yaml

from harness.records import Snapshot
from harness.run.jobs import JobResult, RouteJob, execute_job
from harness.sumo.world import EGO_ID, World

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]
NETWORKS = ROOT / "networks"
SIGNAL_IGNORER = f"{Path(__file__).resolve().parent / 'plugins' / 'signal_ignorer.py'}:SignalIgnorer"
LANE_HALF_WIDTH_M = 1.75  # [m] |lateral| below this in the ego frame = in the ego's lane
STEP_S = 0.05  # [s] the suites' step length

# route id -> (town, edges, scenarios, policy); short routes with one early trigger
ROUTES: dict[str, tuple[str, list[str], list[dict], str]] = {
    # ci_town: e_c (147 m) -> signal c -> c_n (107 m) -> stop sign n -> n_ne
    "lead_brake": ("ci_town", ["e_c", "c_n", "n_ne"], [{"type": "lead_brake", "at": 40}], "autopilot"),
    "ped_crossing": ("ci_town", ["e_c", "c_n", "n_ne"], [{"type": "ped_crossing", "at": 60}], SIGNAL_IGNORER),
    "parked_obstacle": ("ci_town", ["e_c", "c_n", "n_ne"], [{"type": "parked_obstacle", "at": 90}], "autopilot"),
    "control_loss": ("ci_town", ["e_c", "c_n", "n_ne"], [{"type": "control_loss", "at": 60}], SIGNAL_IGNORER),
    "control_loss_off": ("ci_town", ["e_c", "c_n", "n_ne"], [], SIGNAL_IGNORER),
    # straight W -> E through the signal c, 50 m before its stop line
    "red_light_runner": ("ci_town", ["w_c", "c_e", "e_ne"], [{"type": "red_light_runner", "at": 97}], "autopilot"),
    # w_c, left at c, c_n, right at the stop sign n (a T: nw_n -> n_ne is the main road)
    "junction_crossing": ("ci_town", ["w_c", "c_n", "n_ne"], [{"type": "junction_crossing", "at": 224}],
                          "autopilot"),
    # town05_like avenue, 2 lanes per direction
    "cut_in": ("town05_like", ["g00_g10", "g10_m3b", "m3b_g20"], [{"type": "cut_in", "at": 45}], "autopilot"),
}
SCENARIO_ROUTES = [r for r in ROUTES if r != "control_loss_off"]
TRAFFIC = {"vehicles": 8, "pedestrians": 5}  # background traffic of the determinism runs ("<id>_traffic")
# [s] the determinism runs end here: a few seconds after the scenario has played out at seed 10 (measured, in s:
# the leader braked and stood by 15, the crosser gone at 15.5, the parked car passed by 25, the steering noise
# at ≈ 8, the runner gone at 19.7, the crossing car gone at 64.5, the cut-in done by 15); the whole routes take
# 55-78 s, so this halves the simulated time and keeps every scripted action
DETERMINISM_STOP_S = {"lead_brake": 30.0, "ped_crossing": 20.0, "parked_obstacle": 30.0, "control_loss": 20.0,
                      "red_light_runner": 25.0, "junction_crossing": 68.0, "cut_in": 30.0}


class RecordingWorld(World):
    """A World that records the scenario actors' SUMO lanes and signal states after every step."""

    last: RecordingWorld | None = None

    def __init__(self, *args, **kwargs):  # type: ignore[no-untyped-def]
        self.trace: list[tuple[float, str, dict[str, tuple[str, str]]]] = []  # (t, ego lane, id -> (lane, tls))
        super().__init__(*args, **kwargs)
        RecordingWorld.last = self

    def step(self) -> None:
        super().step()
        if self._route is None:
            return
        v = self.sim.vehicle
        present = set(v.getIDList())
        row = {}
        for vid in sorted(self.scenario_vehicles & present):
            tls = v.getNextTLS(vid)
            row[vid] = (v.getLaneID(vid), tls[0][3] if tls else "")
        self.trace.append((self.time, v.getLaneID(EGO_ID) if EGO_ID in present else "", row))


@dataclass
class Run:
    res: JobResult
    world: RecordingWorld

    @property
    def snaps(self) -> list[Snapshot]:
        assert self.res.log is not None
        return self.res.log.snapshots


@pytest.fixture(scope="module")
def suite_path(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("scenario_suites")
    out = {}
    for town in sorted({t for t, *_ in ROUTES.values()}):
        routes = [{"id": rid, "edges": edges, "scenarios": scen}
                  for rid, (t, edges, scen, _p) in ROUTES.items() if t == town]
        routes += [{"id": f"{r['id']}_traffic", "edges": r["edges"], "traffic": TRAFFIC, "scenarios": r["scenarios"]}
                   for r in routes if r["id"] in SCENARIO_ROUTES]
        doc = {"name": f"scn_{town}", "network": str(NETWORKS / f"{town}.net.xml"), "step_length": STEP_S,
               "plan_every": 2, "traffic": {"vehicles": 0, "pedestrians": 0}, "routes": routes}
        path = folder / f"scn_{town}.yaml"
        path.write_text(yaml.safe_dump(doc, sort_keys=False))
        out[town] = path
    return out


def _run(suite_path: dict[str, Path], rid: str, seed: int = 0, stop_s: float | None = None) -> Run:
    town, _edges, _scen, policy = ROUTES[rid.removesuffix("_traffic")]
    job = RouteJob(str(suite_path[town]), rid, seed, policy, "instant", "longest6", keep_snapshots=True,
                   stop_s=stop_s)
    res = execute_job(job, world_factory=RecordingWorld)
    assert RecordingWorld.last is not None
    assert res.log is not None and res.log.snapshots, res.row.status
    assert not res.row.status.startswith("Failed - simulation error"), res.row.status
    return Run(res, RecordingWorld.last)


@pytest.fixture(scope="module")
def runs(suite_path: dict[str, Path]) -> dict[str, Run]:
    """One run per route, shared by the checks (lazily: only the routes a test asks for)."""

    class Lazy(dict):
        def __missing__(self, rid: str) -> Run:
            self[rid] = _run(suite_path, rid)
            return self[rid]

    return Lazy()


def ego_frame(snap: Snapshot, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World points [N, 2] -> (ahead [N], lateral [N]) [m] in the ego frame (centre, x forward, y left)."""
    e = snap.ego
    c, s = math.cos(e.yaw), math.sin(e.yaw)
    d = np.atleast_2d(xy) - np.array([e.x, e.y])
    return d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c


def actor_rows(snaps: list[Snapshot], prefix: str, kind: str = "vehicles") -> list[tuple[Snapshot, int]]:
    """(snapshot, index into its boxes) for every sighting of an actor whose id starts with prefix."""
    out = []
    for snap in snaps:
        boxes = getattr(snap, kind)
        out += [(snap, i) for i, a in enumerate(boxes.ids) if a.startswith(prefix)]
    return out


def scenario_tracks(snaps: list[Snapshot]) -> list[tuple[float, str, float, float, float]]:
    """(t, id, x, y, speed) of every scenario actor (id 'scn_*') sighting, in snapshot order."""
    out = []
    for snap in snaps:
        for boxes in (snap.vehicles, snap.pedestrians, snap.obstacles):
            for i, a in enumerate(boxes.ids):
                if a.startswith("scn_"):
                    out.append((round(snap.t, 3), a, float(boxes.xy[i, 0]), float(boxes.xy[i, 1]),
                                float(boxes.speed[i])))
    return out


def first_entry(trace, vid_prefix: str, junction: str) -> tuple[float, str, str] | None:
    """(t, approach lane, signal state on the approach just before) of a scenario vehicle's
    first step on an internal lane of ``junction``."""
    prev: dict[str, tuple[str, str]] = {}
    for t, _ego_lane, row in trace:
        for vid, (lane, tls) in row.items():
            if not vid.startswith(vid_prefix):
                continue
            if lane.startswith(f":{junction}_") and vid in prev and not prev[vid][0].startswith(":"):
                return t, prev[vid][0], prev[vid][1]
            prev[vid] = (lane, tls)
    return None


def ego_entry(trace, junction: str) -> float | None:
    return next((t for t, ego_lane, _row in trace if ego_lane.startswith(f":{junction}_")), None)


# ----------------------------------------------------------------------------- the scenarios


def test_lead_brake_leader_brakes_hard_ahead_in_the_ego_lane(runs) -> None:
    snaps = runs["lead_brake"].snaps
    hard = []
    for a, b in zip(snaps, snaps[1:]):
        for i, vid in enumerate(b.vehicles.ids):
            if vid not in a.vehicles.ids:
                continue
            j = a.vehicles.ids.index(vid)
            decel = (a.vehicles.speed[j] - b.vehicles.speed[i]) / (b.t - a.t)
            ahead, lat = ego_frame(a, a.vehicles.xy[j])
            if decel >= 6.0 and 0.0 < ahead[0] <= 25.0 and abs(lat[0]) < LANE_HALF_WIDTH_M:
                hard.append((round(a.t, 2), vid, round(float(decel), 1), round(float(ahead[0]), 1)))
    assert hard, "no vehicle within 25 m ahead in the ego lane braked at >= 6 m/s^2"
    assert all(vid.startswith("scn_lead") for _t, vid, *_ in hard), hard
    # it brakes to a standstill and stands there (the hold), not just a short dip
    (vid,) = {h[1] for h in hard}
    t_brake = hard[0][0]
    stand = [s.t for s, i in actor_rows(snaps, vid) if s.vehicles.speed[i] < 0.1 and s.t > t_brake]
    assert stand and stand[-1] - stand[0] >= 3.0, "the leader did not hold its stop"


def test_ped_crossing_pedestrian_steps_into_the_ego_lane_10_to_25_m_ahead(runs) -> None:
    snaps = runs["ped_crossing"].snaps
    rows = actor_rows(snaps, "scn_ped", "pedestrians")
    assert rows, "no scripted pedestrian was seen"
    lats = []
    for snap, i in rows:
        ahead, lat = ego_frame(snap, snap.pedestrians.xy[i])
        lats.append((snap.t, float(ahead[0]), float(lat[0])))
    assert lats[0][2] < -LANE_HALF_WIDTH_M, f"it starts off the lane, on the right: {lats[0]}"
    t, ahead, lat = next(x for x in lats if abs(x[2]) < LANE_HALF_WIDTH_M)
    assert 10.0 <= ahead <= 25.0, f"entered the ego lane {ahead:.1f} m ahead at t={t:.2f}"
    assert any(x[2] > LANE_HALF_WIDTH_M for x in lats), "it crosses the whole lane"


def test_parked_obstacle_box_beside_the_route(runs) -> None:
    run = runs["parked_obstacle"]
    rows = actor_rows(run.snaps, "scn_parked", "obstacles")
    assert rows, "no parked obstacle in snap.obstacles"
    snap, i = rows[0]
    xy = snap.obstacles.xy[i]
    pts = run.res.points  # [M, 2] 1 m route points
    assert pts is not None
    d = np.linalg.norm(pts - xy, axis=1)
    k = int(np.argmin(d))
    assert 1.0 <= d[k] <= 3.0, f"{d[k]:.2f} m from the route"
    assert abs(k - ROUTES["parked_obstacle"][2][0]["at"]) <= 3, "placed at its trigger distance"
    # seen by the ego before it gets there, in front of it
    ahead, _lat = ego_frame(snap, xy)
    assert ahead[0] > 20.0
    assert run.res.row.collisions_layout == 0, "the autopilot passes it without touching it"


def test_red_light_runner_enters_on_red_while_the_ego_approaches(runs) -> None:
    run = runs["red_light_runner"]
    entry = first_entry(run.world.trace, "scn_runner", "c")
    assert entry is not None, "no red-light runner entered the junction c"
    t, approach, state = entry
    assert state in ("r", "R"), f"it entered from {approach} on {state!r}, not on red"
    assert not approach.startswith(("w_c", ":")), approach
    snap = min(run.snaps, key=lambda s: abs(s.t - t))
    cx, cy = sumolib.net.readNet(str(NETWORKS / "ci_town.net.xml")).getNode("c").getCoord()[:2]
    near = math.hypot(snap.ego.x - cx, snap.ego.y - cy)
    link = snap.link_ahead
    assert (link is not None and link.state in ("G", "g")) or near < 60.0, (link, near)


def test_junction_crossing_vehicle_crosses_just_before_or_after_the_ego(runs) -> None:
    run = runs["junction_crossing"]
    entry = first_entry(run.world.trace, "scn_cross", "n")
    assert entry is not None, "no crossing vehicle entered the junction n"
    t_cross, approach, _state = entry
    assert not approach.startswith("c_n"), "it comes from another road"
    t_ego = ego_entry(run.world.trace, "n")
    assert t_ego is not None
    assert abs(t_cross - t_ego) < 5.0, (t_cross, t_ego)


def test_cut_in_vehicle_changes_into_the_ego_lane_ahead(runs) -> None:
    run = runs["cut_in"]
    lanes = [(t, ego_lane, row[v][0]) for t, ego_lane, row in run.world.trace for v in row if v.startswith("scn_cutin")]
    assert lanes, "no cut-in vehicle"
    assert lanes[0][2] != lanes[0][1], "it starts beside the ego"
    t_in = next((t for t, ego_lane, lane in lanes if lane == ego_lane), None)
    assert t_in is not None, "it never entered the ego lane"
    snap = min(run.snaps, key=lambda s: abs(s.t - t_in))
    rows = [(s, i) for s, i in actor_rows([snap], "scn_cutin")]
    assert rows
    s, i = rows[0]
    ahead, _lat = ego_frame(s, s.vehicles.xy[i])
    assert 0.0 < ahead[0] < 30.0, f"cut in {ahead[0]:.1f} m ahead"
    # laterally: from the neighbour lane (>= 2.5 m off) to the ego lane
    lat = [float(ego_frame(s, s.vehicles.xy[i])[1][0]) for s, i in actor_rows(run.snaps, "scn_cutin")]
    assert abs(lat[0]) > 2.5 and min(abs(x) for x in lat) < 0.5, (lat[0], min(abs(x) for x in lat))


def test_control_loss_noise_for_one_second_deviates_the_heading(runs) -> None:
    on, off = runs["control_loss"], runs["control_loss_off"]
    t = np.arange(0.0, 60.0, STEP_S / 5)
    noise = np.array([on.world.steer_noise(x) for x in t])
    nz = t[np.abs(noise) > 1e-6]
    assert len(nz), "no steering noise"
    assert 0.9 <= nz[-1] - nz[0] <= 1.05, f"noise from {nz[0]:.2f} to {nz[-1]:.2f} s"
    assert np.abs(noise).max() > 0.05
    assert all(off.world.steer_noise(x) == 0.0 for x in t[::50])
    yaw_on = {round(s.t, 3): s.ego.yaw for s in on.snaps}
    yaw_off = {round(s.t, 3): s.ego.yaw for s in off.snaps}
    common = sorted(set(yaw_on) & set(yaw_off))
    diff = np.array([abs((yaw_on[k] - yaw_off[k] + math.pi) % (2 * math.pi) - math.pi) for k in common])
    before = np.array(common) < nz[0]
    assert diff[before].max() < 1e-9, "identical before the noise"
    window = (np.array(common) >= nz[0]) & (np.array(common) <= nz[0] + 3.0)
    assert diff[window].max() > math.radians(1.0), f"max heading deviation {math.degrees(diff[window].max()):.2f} deg"


# ----------------------------------------------------------------------------- determinism


@pytest.mark.parametrize("rid", SCENARIO_ROUTES)
def test_same_seed_gives_identical_scenario_actors(suite_path, rid: str) -> None:
    """Two runs with the same seed, with background traffic: the same scenario actors on the
    same trajectories, and the same ego trajectory (for control_loss, the disturbed one)."""
    # seed 10: with this seed's background traffic every scenario stages its own actor (with another seed a
    # background leader may become lead_brake's braking car, or the runner may find no gap to be inserted)
    stop = DETERMINISM_STOP_S[rid]
    first, again = (_run(suite_path, f"{rid}_traffic", seed=10, stop_s=stop) for _ in range(2))
    assert first.snaps[-1].t == pytest.approx(stop, abs=0.06), "the run ends at its stop time"
    if rid != "control_loss":
        assert scenario_tracks(first.snaps), f"{rid}: no scenario actor seen"
    assert scenario_tracks(first.snaps) == scenario_tracks(again.snaps)
    assert first.res.log is not None and again.res.log is not None
    assert first.res.log.ego_track == again.res.log.ego_track
