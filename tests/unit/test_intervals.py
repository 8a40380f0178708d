"""Intervals in summary.csv / summary.png / the text after a run, and `futurex-sumo report` rebuilding them."""

from __future__ import annotations

import math
from dataclasses import fields, replace
from pathlib import Path

import pytest

from harness.cli import main as cli_main
from harness.commands.run import _print_summary
from harness.metrics.bootstrap import bootstrap_mean
from harness.metrics.exact_intervals import binomial_proportion, poisson_rate
from harness.report.csv_files import read_csv_records
from harness.report.intervals import COUNT_RATE_COLUMNS, group_intervals, route_success
from harness.report.rows import RouteRow, append_route_row
from harness.report.summary import PER_KM_COLUMNS, SUMMARY_COLUMNS, recorded_design, summarize, write_summary
from tests.unit import test_report

HAS_SUCCESS = "success" in {f.name for f in fields(RouteRow)}  # routes.csv's Bench2Drive column (newer files)


def make_row(**kw: object) -> RouteRow:
    """test_report's row, with no recorded ``success`` unless given, so success is computed from the counts."""
    if HAS_SUCCESS:
        kw.setdefault("success", math.nan)
    return test_report.make_row(**kw)


OLD_COLUMNS = (
    "suite,policy,mode,scoring,routes,seeds,DS_mean,DS_std,RC_mean,RC_std,IS_mean,IS_std,km_driven,"
    "Ped,Veh,Stat,Red,Stop,OR,Dev,TO,Block,think_ratio,realtime_factor"
).split(",")


def three_seed_rows() -> list[RouteRow]:
    """Two routes x three seeds; route a: DS 40/60/80, one vehicle collision; route b: DS 100 and a red light."""
    rows = []
    for seed, (ds_a, ds_b) in enumerate(((40.0, 100.0), (60.0, 70.0), (80.0, 100.0))):
        rows.append(make_row(route_id="a", seed=seed, DS=ds_a, IS=ds_a / 100, collisions_vehicle=int(seed == 0)))
        rows.append(make_row(route_id="b", seed=seed, DS=ds_b, IS=ds_b / 100, route_index=1, red_light=int(seed == 1),
                             outside_route_lanes_m=10.0 * seed))
    return rows


def test_interval_columns_are_appended_after_the_old_ones() -> None:
    assert list(SUMMARY_COLUMNS[: len(OLD_COLUMNS)]) == OLD_COLUMNS
    for name in ("intervals", "level", "DS_low", "DS_high", "RC_low", "RC_high", "IS_low", "IS_high", "success_rate",
                 "success_rate_low", "success_rate_high", "OR_low", "Block_high", "interval_note"):
        assert name in SUMMARY_COLUMNS[len(OLD_COLUMNS):], name
    assert {n for n, _ in COUNT_RATE_COLUMNS} | {"OR"} == {n for n, _ in PER_KM_COLUMNS}


def test_summary_intervals_are_the_routes_fixed_bootstrap_and_exact_counts() -> None:
    rows = three_seed_rows()
    (s,) = summarize(rows)
    ordered = sorted(rows, key=lambda r: (r.route_id, r.seed))
    ds = bootstrap_mean([r.DS for r in ordered], [r.route_id for r in ordered])
    assert s["intervals"] == "routes-fixed" and s["level"] == 0.95
    assert (s["DS_mean"], s["DS_low"], s["DS_high"]) == (pytest.approx(ds.estimate), ds.low, ds.high)
    assert s["DS_low"] < s["DS_mean"] < s["DS_high"]
    veh = poisson_rate(1, 6.0)  # one collision over 6 km
    assert (s["Veh"], s["Veh_low"], s["Veh_high"]) == (pytest.approx(veh.estimate), veh.low, veh.high)
    assert s["Stat_low"] == 0.0 and s["Stat_high"] == pytest.approx(poisson_rate(0, 6.0).high)
    assert s["OR_low"] <= s["OR"] <= s["OR_high"]
    # success: a seeds 1, 2 and b seed 0 (a0 collided, b1 ran a red and b1, b2 left the lanes) -> 3 of 6
    sr = binomial_proportion(3, 6)
    assert s["success_rate"] == pytest.approx(50.0)
    assert (s["success_rate_low"], s["success_rate_high"]) == (pytest.approx(100 * sr.low), pytest.approx(100 * sr.high))
    assert s["interval_note"] == ""


def test_routes_sampled_design_is_recorded_and_wider(tmp_path: Path) -> None:
    rows = three_seed_rows()
    fixed, sampled = summarize(rows)[0], summarize(rows, "routes-sampled")[0]
    assert sampled["intervals"] == "routes-sampled"
    assert float(sampled["DS_high"]) - float(sampled["DS_low"]) > float(fixed["DS_high"]) - float(fixed["DS_low"])
    write_summary(tmp_path / "summary.csv", rows, "routes-sampled")
    assert recorded_design(tmp_path / "summary.csv") == "routes-sampled"
    assert recorded_design(tmp_path / "missing.csv") is None
    with pytest.raises(ValueError, match="routes-fixed"):
        summarize(rows, "routes-random")  # type: ignore[arg-type]


def test_one_seed_per_route_gives_nan_scores_and_a_note_but_exact_counts() -> None:
    rows = [r for r in three_seed_rows() if r.seed == 0]
    (s,) = summarize(rows)
    for name in ("DS", "RC", "IS", "OR"):
        assert math.isnan(float(s[f"{name}_low"])) and math.isnan(float(s[f"{name}_high"])), name
    assert "one seed per route" in str(s["interval_note"])
    assert math.isfinite(float(s["Veh_high"])) and math.isfinite(float(s["success_rate_high"]))


def test_intervals_do_not_depend_on_row_order() -> None:
    rows = three_seed_rows()
    assert summarize(rows) == summarize(rows[::-1])


def test_route_success_is_completed_with_no_infraction() -> None:
    ok = make_row()
    assert route_success(ok)
    assert route_success(replace(ok, status="Perfect"))
    for change in ({"collisions_pedestrian": 1}, {"stop_infraction": 1}, {"outside_route_lanes_m": 0.5},
                   {"RC": 99.0}, {"status": "Failed - Agent got blocked"}, {"status": "Failed - Agent crashed"}):
        assert not route_success(replace(ok, **change)), change  # type: ignore[arg-type]


@pytest.mark.skipif(not HAS_SUCCESS, reason="routes.csv without a success column")
def test_route_success_column_is_read_as_written() -> None:
    ok = make_row()
    assert not route_success(replace(ok, success=0.0))  # type: ignore[call-arg]
    assert route_success(replace(ok, success=1.0, stop_infraction=1))  # type: ignore[call-arg]
    assert route_success(replace(ok, success=math.nan))  # type: ignore[call-arg]  # NaN: computed


def test_group_intervals_counts_routes_and_seeds() -> None:
    iv = group_intervals(three_seed_rows())
    assert (iv.n_rows, iv.n_routes, iv.seeds_per_route) == (6, 2, (3, 3))


def _run_dir(tmp_path: Path, rows: list[RouteRow]) -> Path:
    out = tmp_path / "run"
    out.mkdir()
    for r in rows:
        append_route_row(out / "routes.csv", r)
    return out


def test_report_rebuilds_identical_files(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = _run_dir(tmp_path, three_seed_rows())
    assert cli_main(["report", str(out)]) == 0
    first = {name: (out / name).read_bytes() for name in ("summary.csv", "summary.png")}
    assert cli_main(["report", str(out)]) == 0
    assert {name: (out / name).read_bytes() for name in first} == first
    assert "DS 75.0 [" in capsys.readouterr().out
    # a routes-sampled rebuild is recorded and kept by the next plain rebuild
    assert cli_main(["report", str(out), "--intervals", "routes-sampled"]) == 0
    assert cli_main(["report", str(out)]) == 0
    assert {r["intervals"] for r in read_csv_records(out / "summary.csv", ("suite",))} == {"routes-sampled"}
    assert cli_main(["report", str(tmp_path / "nowhere")]) == 2


def test_summary_png_draws_both_designs_and_undefined_intervals(tmp_path: Path) -> None:
    from harness.report.plots import summary_png

    rows = three_seed_rows() + [make_row(policy="ltf", route_id="a", seed=0, DS=10.0)]
    for design in ("routes-fixed", "routes-sampled"):
        path = summary_png(tmp_path / design, rows, design)  # type: ignore[arg-type]
        assert path is not None and path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_printed_summary_after_run_gives_intervals_and_says_why_none(tmp_path: Path,
                                                                    capsys: pytest.CaptureFixture[str]) -> None:
    out = _run_dir(tmp_path, three_seed_rows())
    _print_summary(out)
    text = capsys.readouterr().out
    assert "DS 75.0 [" in text and "success rate 50.0 [" in text and "routes-fixed" in text
    single = tmp_path / "single"
    single.mkdir()
    for r in three_seed_rows()[:2]:
        append_route_row(single / "routes.csv", r)
    _print_summary(single)
    text = capsys.readouterr().out
    assert "DS 70.0 [no interval]" in text
    assert "one seed per route" in text and "--seeds" in text
