"""Tests of harness.report (csv_files, rows, summary, leaderboard): durable CSV appends, summary numbers by hand, leaderboard JSON."""

from __future__ import annotations

import json
import math
import multiprocessing
import os
import re
import signal
import sys
import xml.etree.ElementTree as ET
from dataclasses import astuple, fields, replace
from pathlib import Path

import numpy as np
import pytest

from harness.metrics.statuses import STATUS_COMPLETED, STATUS_DEVIATED
from harness.records import InfractionEvent
from harness.report.leaderboard import (
    LB20_INFRACTION_KEYS,
    LB20_LABELS,
    LEADERBOARD_INFRACTION_KEYS,
    LEADERBOARD_LABELS,
    build_simulation_results,
    write_routes_xml,
    write_simulation_results,
)
from harness.report.rows import (
    INFRACTION_COLUMNS,
    ROUTE_COLUMNS,
    ROUTE_CSV_HEADER,
    InfractionRow,
    RouteRow,
    append_infractions,
    append_route_row,
    done_run_keys,
    group_infractions,
    read_infractions,
    read_route_rows,
    run_key,
)
from harness.report.summary import summarize, write_summary

SPEC_ROUTE_COLUMNS = (
    "suite, route_id, seed, policy, mode, scoring, status, termination, DS, RC, IS, route_length_m, km_driven, "
    "collisions_pedestrian, collisions_vehicle, collisions_layout, red_light, stop_infraction, "
    "outside_route_lanes_m, route_dev, route_timeout, vehicle_blocked, think_ratio, planner_ms_mean, "
    "planner_ms_p95, ticks, sim_time_s, wall_time_s, realtime_factor, harness_version, sumo_version, config_hash"
).split(", ")


def make_row(**kw: object) -> RouteRow:
    base: dict[str, object] = dict(
        suite="town05_like",
        route_id="town05_like_00",
        seed=0,
        policy="futurex",
        mode="auto",
        scoring="longest6",
        status=STATUS_COMPLETED,
        termination="completed",
        DS=100.0,
        RC=100.0,
        IS=1.0,
        route_length_m=1000.0,
        km_driven=1.0,
        collisions_pedestrian=0,
        collisions_vehicle=0,
        collisions_layout=0,
        red_light=0,
        stop_infraction=0,
        outside_route_lanes_m=0.0,
        route_dev=0,
        route_timeout=0,
        vehicle_blocked=0,
        think_ratio=0.25,
        planner_ms_mean=3.5,
        planner_ms_p95=5.25,
        ticks=2000,
        sim_time_s=100.0,
        wall_time_s=20.0,
        realtime_factor=5.0,
        harness_version="0.1.0",
        sumo_version="1.28.0",
        config_hash="abc123",
        route_index=0,
        carla_town="Town05",
        route_length_dense_m=1000.0,
        min_speed=100.0,
        success=1.0,
        efficiency=98.5,
        smoothness=0.75,
    )
    base.update(kw)
    return RouteRow(**base)  # type: ignore[arg-type]


def same_row(a: RouteRow, b: RouteRow) -> bool:
    """Field-wise equality with NaN == NaN (dataclass ``==`` says nan != nan)."""
    return all(x == y or (isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y))
               for x, y in zip(astuple(a), astuple(b), strict=True))


# ---------------------------------------------------------------- columns


NEW_ROUTE_COLUMNS = (
    "route_index", "reason", "carla_town", "route_length_dense_m", "min_speed", "min_speed_infractions",
    "scenario_timeouts", "success", "efficiency", "smoothness",
    "suite_digest", "network_digest", "weights_digest", "harness_commit", "policy_kwargs",
    "latency", "reproducible", "suite_path",
    "imag_segment_s", "imag_predictions", "imag_calls", "imag_calls_near", "imag_plan_gap_m",
    "imag_nerr_rollout_k1", "imag_nerr_copy_k1", "imag_nerr_rollout_k2", "imag_nerr_copy_k2",
    "imag_nerr_rollout_near_k1", "imag_nerr_copy_near_k1", "imag_nerr_rollout_near_k2", "imag_nerr_copy_near_k2",
    "imag_target_var_k1", "imag_target_var_k2", "imag_erank", "imag_erank_flat",
)


def test_route_columns_are_specs_in_order_then_ours() -> None:
    assert list(ROUTE_COLUMNS) == SPEC_ROUTE_COLUMNS
    assert ROUTE_CSV_HEADER == (*ROUTE_COLUMNS, *NEW_ROUTE_COLUMNS)  # ours only after SPEC's
    assert list(INFRACTION_COLUMNS) == "route_id seed kind t x y actor_id actor_type penalty".split()


def test_row_coerces_numpy_scalars_and_rejects_bad_counts() -> None:
    row = make_row(DS=np.float32(50.5), seed=np.int64(3), collisions_vehicle=np.int64(2), ticks=7.0)
    assert type(row.DS) is float and type(row.seed) is int and type(row.ticks) is int
    with pytest.raises(TypeError):
        make_row(red_light=1.5)
    with pytest.raises(TypeError):
        make_row(policy=3)


# ---------------------------------------------------------------- append / read


def test_round_trip_append_read(tmp_path: Path) -> None:
    path = tmp_path / "routes.csv"
    rows = [
        make_row(),
        make_row(
            route_id='odd, "quoted" id',
            seed=2,
            DS=0.1 + 0.2,  # not exactly representable in decimal: repr round-trips it
            status="Failed - Agent crashed: line1\nline2",
            think_ratio=math.nan,
            planner_ms_mean=math.nan,
            planner_ms_p95=math.inf,
            route_index=7,
        ),
    ]
    for r in rows:
        append_route_row(path, r)
    back = read_route_rows(path)
    assert same_row(back[0], rows[0])  # NaN only in the imag_* defaults
    assert back[1].route_id == 'odd, "quoted" id'
    assert back[1].DS == 0.1 + 0.2
    assert back[1].status == "Failed - Agent crashed: line1 line2"  # one line per row
    assert math.isnan(back[1].think_ratio) and math.isnan(back[1].planner_ms_mean)
    assert back[1].planner_ms_p95 == math.inf and back[1].route_index == 7
    lines = path.read_text().splitlines()
    assert lines[0] == ",".join(ROUTE_CSV_HEADER)
    assert len(lines) == 3


def test_missing_file_reads_empty(tmp_path: Path) -> None:
    assert read_route_rows(tmp_path / "nope.csv") == []
    assert done_run_keys(tmp_path / "nope.csv") == set()


def test_truncated_last_line_is_skipped_and_isolated(tmp_path: Path) -> None:
    path = tmp_path / "routes.csv"
    append_route_row(path, make_row(seed=0))
    append_route_row(path, make_row(seed=1))
    full = path.read_bytes()
    with open(path, "ab") as fh:  # a crash in the middle of a third row
        fh.write(full.splitlines(keepends=True)[-1][:40])
    assert [r.seed for r in read_route_rows(path)] == [0, 1]
    # the next append starts on a fresh line: the partial line becomes a skipped malformed line
    append_route_row(path, make_row(seed=2))
    with pytest.warns(UserWarning, match="fields instead of"):
        rows = read_route_rows(path)
    assert [r.seed for r in rows] == [0, 1, 2]


def test_header_mismatch_refuses_to_append(tmp_path: Path) -> None:
    path = tmp_path / "routes.csv"
    path.write_text("a,b,c\n1,2,3\n")
    with pytest.raises(ValueError, match="header"):
        append_route_row(path, make_row())


def test_file_without_route_index_reads_minus_one(tmp_path: Path) -> None:
    path = tmp_path / "ci_reference.csv"
    row = make_row()
    values = [getattr(row, c) for c in ROUTE_COLUMNS]
    path.write_text(
        ",".join(ROUTE_COLUMNS) + "\n" + ",".join(repr(v) if isinstance(v, float) else str(v) for v in values) + "\n"
    )
    (back,) = read_route_rows(path)
    defaults = {f.name: f.default for f in fields(RouteRow) if f.name in NEW_ROUTE_COLUMNS[1:]}
    assert same_row(back, replace(row, route_index=-1, **defaults))
    assert back.reason == "" and math.isnan(back.success) and back.min_speed_infractions == 0


def test_file_with_route_index_but_not_the_newer_columns_reads_defaults(tmp_path: Path) -> None:
    path = tmp_path / "old_routes.csv"
    row = make_row(route_index=4)
    cols = (*ROUTE_COLUMNS, "route_index")
    values = [getattr(row, c) for c in cols]
    path.write_text(",".join(cols) + "\n" + ",".join(repr(v) if isinstance(v, float) else str(v) for v in values) + "\n")
    (back,) = read_route_rows(path)
    assert back.route_index == 4 and back.carla_town == "" and math.isnan(back.smoothness)


def test_file_before_the_imagination_columns_reads_nan_and_zero_counts(tmp_path: Path) -> None:
    path = tmp_path / "old_routes.csv"
    row = make_row(route_index=2, suite_path="/x/ci.yaml")
    cols = ROUTE_CSV_HEADER[:ROUTE_CSV_HEADER.index("imag_segment_s")]  # every column up to suite_path
    values = [getattr(row, c) for c in cols]
    path.write_text(",".join(cols) + "\n" + ",".join(repr(v) if isinstance(v, float) else str(v) for v in values) + "\n")
    (back,) = read_route_rows(path)
    assert back.suite_path == "/x/ci.yaml" and back.imag_calls == 0 and back.imag_calls_near == 0
    assert math.isnan(back.imag_nerr_rollout_k1) and math.isnan(back.imag_erank) and math.isnan(back.imag_segment_s)


def test_imagination_columns_come_from_plan_diagnostics_by_name() -> None:
    from harness.report.rows import IMAG_COLUMNS, diagnostic_columns

    assert diagnostic_columns({}) == {}
    diag = {"imag_calls": 7.0, "imag_nerr_rollout_k1": 0.3, "imag_nerr_rollout_k3": 0.9, "other": 1.0}
    assert diagnostic_columns(diag) == {"imag_calls": 7.0, "imag_nerr_rollout_k1": 0.3}, "unknown names dropped"
    assert diagnostic_columns({"imag_calls": math.nan, "imag_calls_near": 2.5}) == {}, "counts must be whole"
    row = make_row(**diagnostic_columns(diag))
    assert row.imag_calls == 7 and type(row.imag_calls) is int and row.imag_nerr_rollout_k1 == 0.3
    assert set(IMAG_COLUMNS) == {c for c in NEW_ROUTE_COLUMNS if c.startswith("imag_")}


def _append_many(path: str, worker: int, n: int) -> None:
    for i in range(n):
        append_route_row(path, make_row(route_id=f"r{worker}_{i}", seed=worker, ticks=i, config_hash="x" * 500))


def _append_then_sigkill(path: str, n: int) -> None:
    for i in range(n):
        append_route_row(path, make_row(route_id=f"k{i}"))
    os.kill(os.getpid(), signal.SIGKILL)


@pytest.mark.skipif(sys.platform == "win32", reason="fork / SIGKILL")
def test_two_processes_append_concurrently(tmp_path: Path) -> None:
    path = str(tmp_path / "routes.csv")
    ctx = multiprocessing.get_context("fork")
    procs = [ctx.Process(target=_append_many, args=(path, w, 60)) for w in (1, 2)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(30)
        assert p.exitcode == 0
    rows = read_route_rows(path)
    assert len(rows) == 120
    assert {r.route_id for r in rows} == {f"r{w}_{i}" for w in (1, 2) for i in range(60)}
    assert all(r.config_hash == "x" * 500 for r in rows)
    text = Path(path).read_text()
    assert text.count("suite,route_id") == 1  # exactly one header
    assert text.endswith("\n")


@pytest.mark.skipif(sys.platform == "win32", reason="fork / SIGKILL")
def test_sigkill_loses_nothing_already_appended(tmp_path: Path) -> None:
    path = str(tmp_path / "routes.csv")
    p = multiprocessing.get_context("fork").Process(target=_append_then_sigkill, args=(path, 5))
    p.start()
    p.join(30)
    assert p.exitcode == -signal.SIGKILL
    assert [r.route_id for r in read_route_rows(path)] == [f"k{i}" for i in range(5)]


def test_resume_keys(tmp_path: Path) -> None:
    path = tmp_path / "routes.csv"
    a = make_row(route_id="r0", seed=0, policy="futurex", mode="thinking")
    b = make_row(route_id="r0", seed=1, policy="futurex", mode="thinking")
    append_route_row(path, a)
    append_route_row(path, b)
    assert run_key(a) == ("r0", 0, "futurex", "thinking")
    keys = done_run_keys(path)
    assert keys == {("r0", 0, "futurex", "thinking"), ("r0", 1, "futurex", "thinking")}
    assert run_key(replace(a, mode="instant")) not in keys
    assert run_key(replace(a, DS=3.0, status="Failed - Agent crashed")) in keys  # scores are not identity


def test_infractions_round_trip(tmp_path: Path) -> None:
    path = tmp_path / "infractions.csv"
    ev = InfractionEvent(kind="collisions_vehicle", t=12.5, x=100.25, y=-3.5, actor_id="veh7", actor_type="vehicle")
    rows = [
        InfractionRow.from_event("r0", 0, ev, 0.6),
        InfractionRow.from_event("r0", 0, InfractionEvent("outside_route_lanes", 20.0, 1.0, 2.0, value=12.5), 0.99),
    ]
    append_infractions(path, rows)
    append_infractions(path, [])
    append_infractions(path, [InfractionRow.from_event("r1", 2, ev, 0.6)])
    back = read_infractions(path)
    assert back[:2] == rows
    assert back[1].value == 12.5
    assert path.read_text().splitlines()[0] == ",".join((*INFRACTION_COLUMNS, "value"))
    grouped = group_infractions(back)
    assert set(grouped) == {("r0", 0), ("r1", 2)}


# ---------------------------------------------------------------- summary by hand


def hand_rows() -> list[RouteRow]:
    """Two seeds x two routes of one group, plus one row of another policy.

    seed 0: A 1000 m RC 100 DS 60 IS 0.6, 1 vehicle collision, 20 m outside lanes
            B 2000 m RC  50 DS 40 IS 0.8, 1 red light, 1 blocked
    seed 1: A 1000 m RC 100 DS 80 IS 0.8, 1 pedestrian collision
            B 2000 m RC  25 DS 20 IS 0.8, 1 route deviation, 30 m outside lanes
    km driven: 1.0 + 1.0 + 1.0 + 0.5 = 3.5 km
    DS mean (4 runs) = (60 + 40 + 80 + 20) / 4 = 50; per-seed means 50 and 50 -> std 0
    RC mean = (100 + 50 + 100 + 25) / 4 = 68.75; per-seed 75, 62.5 -> sample std 8.8388...
    IS mean = (0.6 + 0.8 + 0.8 + 0.8) / 4 = 0.75; per-seed 0.7, 0.8 -> std 0.0707...
    per km: Ped 1/3.5, Veh 1/3.5, Red 1/3.5, Dev 1/3.5, Block 1/3.5, Stat = Stop = TO = 0,
            OR = 100 * (0.020 + 0.030) / 3.5 = 1.428571...
    think_ratio: NaN on one row -> mean of 0.2, 0.4, 0.6 = 0.4; realtime_factor mean 5.
    """
    a, b = (
        dict(route_id="A", route_index=0, route_length_m=1000.0),
        dict(route_id="B", route_index=1, route_length_m=2000.0),
    )
    return [
        make_row(**a, seed=0, RC=100.0, DS=60.0, IS=0.6, collisions_vehicle=1, outside_route_lanes_m=20.0, think_ratio=0.2),
        make_row(**b, seed=0, RC=50.0, DS=40.0, IS=0.8, red_light=1, vehicle_blocked=1, think_ratio=0.4,
                 status="Failed - Agent got blocked", termination="vehicle_blocked"),
        make_row(**a, seed=1, RC=100.0, DS=80.0, IS=0.8, collisions_pedestrian=1, think_ratio=math.nan),
        make_row(**b, seed=1, RC=25.0, DS=20.0, IS=0.8, route_dev=1, outside_route_lanes_m=30.0, think_ratio=0.6,
                 status=STATUS_DEVIATED, termination="route_deviation"),
        make_row(route_id="A", policy="ltf", seed=0, DS=10.0),
    ]  # fmt: skip


def test_summary_pooled_per_km_by_hand(tmp_path: Path) -> None:
    summary = summarize(hand_rows())
    assert [(s["policy"], s["routes"], s["seeds"]) for s in summary] == [("futurex", 4, 2), ("ltf", 1, 1)]
    s = summary[0]
    assert s["DS_mean"] == pytest.approx(50.0) and s["DS_std"] == pytest.approx(0.0)
    assert s["RC_mean"] == pytest.approx(68.75) and s["RC_std"] == pytest.approx(12.5 / math.sqrt(2))
    assert s["IS_mean"] == pytest.approx(0.75) and s["IS_std"] == pytest.approx(0.1 / math.sqrt(2))
    assert s["km_driven"] == pytest.approx(3.5)
    for col in ("Ped", "Veh", "Red", "Dev", "Block"):
        assert s[col] == pytest.approx(1 / 3.5), col
    for col in ("Stat", "Stop", "TO"):
        assert s[col] == 0.0, col
    assert s["OR"] == pytest.approx(100 * 0.05 / 3.5)
    assert s["think_ratio"] == pytest.approx(0.4)
    assert s["realtime_factor"] == pytest.approx(5.0)
    assert math.isnan(float(summary[1]["DS_std"]))  # one seed: no std

    path = tmp_path / "summary.csv"
    write_summary(path, hand_rows())
    lines = path.read_text().splitlines()
    assert lines[0].startswith("suite,policy,mode,scoring,routes,seeds,DS_mean,DS_std")
    assert len(lines) == 3
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


def test_summary_zero_km_gives_nan_rates() -> None:
    (s,) = summarize([make_row(RC=0.0, DS=0.0, collisions_vehicle=1)])
    assert math.isnan(float(s["Veh"])) and math.isnan(float(s["OR"]))


# ---------------------------------------------------------------- simulation_results.json


def result_parser_read(json_paths: list[Path], xml_path: Path) -> dict[str, float]:
    """Every key access of TransFuser's tools/result_parser.py main(), in its order and logic."""
    root = ET.parse(xml_path).getroot()
    route_matching = {r.attrib["id"]: {"town": r.attrib["town"]} for r in root.iter("route")}
    route_evaluation: list[dict] = []
    total_score_values: list[list[float]] = []
    total_km = 0.0
    total_inf: dict[str, float] = {}
    labels: list[str] = []
    for f in json_paths:
        data = json.loads(f.read_text())
        if not total_inf:
            total_inf = {k: 0.0 for k in data["_checkpoint"]["global_record"]["infractions"]}
        for record in data["_checkpoint"]["records"]:
            _ = record["scores"]["score_route"], record["status"], record["route_id"]
            km = record["scores"]["score_route"] / 100.0 * record["meta"]["route_length"] / 1000.0
            total_km += km
            for name in data["_checkpoint"]["global_record"]["infractions"]:
                if name == "outside_route_lanes":
                    if len(record["infractions"][name]) > 0:
                        metres = re.findall(r"\d+\.\d+", record["infractions"][name][0])[0]
                        total_inf[name] += float(metres) / 1000.0
                else:
                    total_inf[name] += len(record["infractions"][name])
        route_evaluation += data["_checkpoint"]["records"]
        labels = data["labels"]
        total_score_values += [[float(v) * len(data["_checkpoint"]["records"]) for v in data["values"]]]
    per_km = {k: v / total_km for k, v in total_inf.items()}
    per_km["outside_route_lanes"] *= 100.0
    assert len(route_evaluation) % len(route_matching) == 0
    values = np.array(total_score_values).sum(axis=0) / len(route_evaluation)
    out = dict(zip(labels, values.tolist(), strict=True))
    for route in route_evaluation:
        rid = "".join(ch for ch in route["route_id"] if ch.isdigit())
        _ = route_matching[rid]["town"], route["meta"]["duration_game"], route["meta"]["route_length"]
        _ = route["scores"]["score_composed"], route["scores"]["score_route"], route["status"]
        for _key, items in route["infractions"].items():
            for desc in items:  # get_infraction_coords
                found = re.findall(r"\(x=.*\)", desc)
                if found:
                    [float(c[2:]) for c in found[0][1:-1].split(", ")]
    infractions_shape = np.array([[len(i) for i in r["infractions"].values()] for r in route_evaluation])
    assert infractions_shape.ndim == 2  # every record has the same infraction keys
    out.update({f"per_km:{k}": v for k, v in per_km.items()})
    return out


def hand_infractions() -> dict[tuple[str, int], list[InfractionRow]]:
    evs = [
        InfractionRow("A", 0, "collisions_vehicle", 5.0, 10.5, -2.25, "veh3", "vehicle", 0.6),
        InfractionRow("A", 0, "outside_route_lanes", 6.0, 11.0, -2.0, "", "", 0.98, 20.0),
        InfractionRow("B", 0, "red_light", 7.0, 50.0, 60.0, "tls_J3", "traffic_light", 0.7),
        InfractionRow("B", 0, "vehicle_blocked", 190.0, 80.0, 60.0, "", "", 1.0),
        InfractionRow("A", 1, "collisions_pedestrian", 3.0, 1.0, 2.0, "ped9", "pedestrian", 0.5),
        # B seed 1's route deviation was not recorded as an event: padded, no location
    ]
    return group_infractions(evs)


def test_simulation_results_has_every_key_result_parser_reads(tmp_path: Path) -> None:
    rows = [r for r in hand_rows() if r.policy == "futurex"]
    json_path, xml_path = tmp_path / "simulation_results.json", tmp_path / "routes.xml"
    write_simulation_results(json_path, rows, hand_infractions(), "town05_like")
    write_routes_xml(xml_path, "town05_like", [(0, [(0.0, 0.0), (1000.0, 0.0)]), (1, [(0.0, 5.0), (0.0, 2005.0)])])
    parsed = result_parser_read([json_path], xml_path)
    s = summarize(rows)[0]
    assert parsed["Avg. driving score"] == pytest.approx(s["DS_mean"])
    assert parsed["Avg. route completion"] == pytest.approx(s["RC_mean"])
    assert parsed["Avg. infraction penalty"] == pytest.approx(s["IS_mean"])
    for name, key in (("Ped", "collisions_pedestrian"), ("Veh", "collisions_vehicle"), ("Red", "red_light"),
                      ("Dev", "route_dev"), ("Block", "vehicle_blocked"), ("OR", "outside_route_lanes")):  # fmt: skip
        assert parsed[f"per_km:{key}"] == pytest.approx(s[name]), name

    data = json.loads(json_path.read_text())
    assert data["labels"] == list(LEADERBOARD_LABELS)
    assert data["entry_status"] == "Finished with agent errors" and data["eligible"] is True
    assert data["_checkpoint"]["progress"] == [4, 4]
    recs = data["_checkpoint"]["records"]
    assert [(r["route_id"], r["index"], r["meta"]["seed"]) for r in recs] == [
        ("RouteScenario_0", 0, 0), ("RouteScenario_1", 1, 0), ("RouteScenario_0", 2, 1), ("RouteScenario_1", 3, 1)
    ]  # fmt: skip
    for r in recs:
        assert set(r["infractions"]) == set(LEADERBOARD_INFRACTION_KEYS)  # sort_keys, as the leaderboard
        assert set(r["scores"]) == {"score_route", "score_penalty", "score_composed"}
        assert {"route_length", "duration_game", "duration_system"} <= set(r["meta"])
    inf0 = recs[0]["infractions"]
    assert inf0["collisions_vehicle"] == [
        "Agent collided against object with type=vehicle.sumo and id=veh3 at (x=10.5, y=-2.25, z=0.0)"
    ]
    assert inf0["outside_route_lanes"] == [
        "Agent went outside its route lanes for about 20.0 meters (2.0% of the completed route)"
    ]
    assert recs[1]["infractions"]["red_light"] == ["Agent ran a red light tls_J3 at (x=50.0, y=60.0, z=0.0)"]
    assert recs[1]["infractions"]["vehicle_blocked"] == ["Agent got blocked at (x=80.0, y=60.0, z=0.0)"]
    assert recs[1]["status"] == "Failed - Agent got blocked"
    assert recs[2]["infractions"]["collisions_pedestrian"][0].startswith(
        "Agent collided against object with type=walker.pedestrian.sumo and id=ped9"
    )
    assert recs[3]["infractions"]["route_dev"] == ["Agent deviated from the route (location not recorded)"]
    assert recs[3]["infractions"]["outside_route_lanes"] == [
        "Agent went outside its route lanes for about 30.0 meters (6.0% of the completed route)"
    ]
    g = data["_checkpoint"]["global_record"]
    assert g["status"] == "Failed" and len(g["meta"]["exceptions"]) == 2
    assert g["scores"]["score_composed"] == pytest.approx(50.0)
    assert float(data["values"][0]) == pytest.approx(50.0)


def test_simulation_results_statuses_and_missing_data() -> None:
    rows = [
        make_row(route_id="A", route_index=0),
        make_row(route_id="B", route_index=1, status="weird", termination="route_timeout", route_timeout=1, RC=40.0),
    ]
    data = build_simulation_results(rows, {}, "s", total_routes=3)
    recs = data["_checkpoint"]["records"]
    assert recs[0]["status"] == "Completed"
    assert recs[1]["status"] == "Failed - Agent timed out"
    assert recs[1]["infractions"]["route_timeout"] == ["Route timeout."]
    assert data["entry_status"] == "Finished with missing data" and data["eligible"] is False
    assert data["_checkpoint"]["progress"] == [2, 3]
    exceptions = data["_checkpoint"]["global_record"]["meta"]["exceptions"]
    assert [list(e) for e in exceptions] == [["RouteScenario_1", 1, "Failed - Agent timed out"]]
    with pytest.raises(ValueError, match="one policy"):
        build_simulation_results([rows[0], replace(rows[1], policy="ltf")], {}, "s")
    with pytest.raises(ValueError, match="route_index"):
        build_simulation_results([replace(rows[0], route_index=-1)], {}, "s")


def test_routes_xml_layout(tmp_path: Path) -> None:
    path = tmp_path / "routes.xml"
    write_routes_xml(path, "town01_like", [(1, [(3.5, 4.25)]), (0, [(0.0, 0.0), (10.0, -2.0)])])
    root = ET.parse(path).getroot()
    assert root.tag == "routes"
    routes = list(root.iter("route"))
    assert [(r.attrib["id"], r.attrib["town"]) for r in routes] == [("0", "town01_like"), ("1", "town01_like")]
    wps = [w.attrib for w in routes[0].iter("waypoint")]
    assert wps == [{"x": "0.0", "y": "0.0", "z": "0.0"}, {"x": "10.0", "y": "-2.0", "z": "0.0"}]
    assert path.read_bytes().startswith(b"<?xml")


# ---------------------------------------------------------------- dialects, statuses, reasons


def test_json_keeps_our_reason_apart_and_names_the_town() -> None:
    rows = [make_row(route_id="A", route_index=0),
            make_row(route_id="B", route_index=1, status="Failed - Agent crashed", termination="", RC=30.0,
                     reason="planner invalid plan: plan waypoints contain NaN")]
    data = build_simulation_results(rows, {}, "town05_like")
    recs = data["_checkpoint"]["records"]
    assert recs[1]["status"] == "Failed - Agent crashed"
    assert recs[1]["meta"]["reason"] == "planner invalid plan: plan waypoints contain NaN"
    assert recs[0]["meta"]["town"] == "Town05" and data["harness"]["carla_town"] == "Town05"
    assert data["entry_status"] == "Finished with agent errors" and data["eligible"] is True


def test_json_maps_old_statuses_with_our_words_to_the_leaderboards() -> None:
    rows = [make_row(route_id="A", route_index=0, status="Failed - planner exception: RuntimeError: x", termination=""),
            make_row(route_id="B", route_index=1, status="Failed - simulation error: TraCIException: y", termination="")]
    recs = build_simulation_results(rows, {}, "s")["_checkpoint"]["records"]
    assert [r["status"] for r in recs] == ["Failed - Agent crashed", "Failed - Simulation crashed"]


def test_a_simulation_crash_makes_the_entry_crashed() -> None:
    rows = [make_row(route_id="A", route_index=0),
            make_row(route_id="B", route_index=1, status="Failed - Simulation crashed", termination="", RC=0.0,
                     reason="worker died (exit code -9)")]
    data = build_simulation_results(rows, {}, "s")
    assert (data["entry_status"], data["eligible"]) == ("Crashed", False)  # leaderboard_evaluator.py:358


def lb20_rows() -> list[RouteRow]:
    rows = [replace(r, scoring="leaderboard-2.0") for r in hand_rows() if r.policy == "futurex"]
    return rows


def test_leaderboard_2_0_layout_by_hand() -> None:
    """hand_rows as leaderboard-2.0: km 3.5; DS 60, 40, 80, 20 -> mean 50, sample std sqrt(2000 / 3) = 25.820."""
    data = build_simulation_results(lb20_rows(), hand_infractions(), "s")
    recs = data["_checkpoint"]["records"]
    assert [(r["route_id"], r["index"]) for r in recs] == [
        ("RouteScenario_0_rep0", 0), ("RouteScenario_0_rep1", 1), ("RouteScenario_1_rep0", 2), ("RouteScenario_1_rep1", 3)
    ]  # route-major (RouteIndexer: i * repetitions + rep), _rep as leaderboard_evaluator.py:258
    assert list(recs[0]["infractions"]) == list(LB20_INFRACTION_KEYS)
    assert recs[0]["num_infractions"] == 2  # a vehicle collision and the off-lane event
    assert data["labels"] == list(LB20_LABELS) and len(data["values"]) == 15
    g = data["_checkpoint"]["global_record"]
    assert g["scores_mean"] == {"score_composed": 50.0, "score_route": 68.75, "score_penalty": 0.75}
    assert g["scores_std_dev"]["score_composed"] == 25.82
    assert g["infractions"]["collisions_vehicle"] == round(1 / 3.5, 3)  # pooled per km
    assert g["infractions"]["outside_route_lanes"] == 0.05  # km outside (20 m + 30 m), not divided
    assert g["infractions"]["min_speed_infractions"] == 0.0
    assert g["status"] == "Failed" and len(g["meta"]["exceptions"]) == 2
    assert g["meta"]["total_length"] == 6000.0
    assert data["values"][0] == "50.0" and data["values"][8] == "0.05"  # str(), not '{:.3f}'
    assert (data["entry_status"], data["eligible"]) == ("Finished", True)
    assert build_simulation_results(lb20_rows(), {}, "s", total_routes=5)["entry_status"] == "Invalid"


def test_leaderboard_2_0_min_speed_and_scenario_timeout_messages() -> None:
    row = make_row(route_id="A", route_index=0, scoring="leaderboard-2.0", status="Completed",
                   min_speed_infractions=1, scenario_timeouts=1)
    evs = group_infractions([
        InfractionRow("A", 0, "min_speed_infractions", 9.0, 1.0, 2.0, "", "route", 0.8485, 49.5),
        InfractionRow("A", 0, "scenario_timeouts", 250.0, 1.0, 2.0, "parked_obstacle@300", "scenario", 0.7),
    ])
    rec = build_simulation_results([row], evs, "s")["_checkpoint"]["records"][0]
    assert rec["infractions"]["min_speed_infractions"] == ["Average speed is 49.5% of the surrounding traffic's one"]
    assert rec["infractions"]["scenario_timeouts"] == ["Agent timed out a scenario"]
    assert rec["infractions"]["yield_emergency_vehicle_infractions"] == []
    perfect = make_row(route_id="A", route_index=0, scoring="leaderboard-2.0", status="Perfect")
    data = build_simulation_results([perfect], {}, "s")
    assert data["_checkpoint"]["records"][0]["status"] == "Perfect"
    assert data["_checkpoint"]["global_record"]["status"] == "Perfect"


def test_routes_xml_writes_the_carla_town(tmp_path: Path) -> None:
    path = tmp_path / "routes.xml"
    write_routes_xml(path, "town01_like", [(0, [(0.0, 0.0)])], town="Town01")
    assert [r.attrib["town"] for r in ET.parse(path).getroot().iter("route")] == ["Town01"]
