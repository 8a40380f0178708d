"""`futurex-sumo compare A B`: pairing by (route, seed), the verdict rule, its files and exit codes."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from harness.cli import main as cli_main
from harness.report.csv_files import read_csv_records
from harness.report.paired import (
    COMPARISON_CSV,
    FIGURE_PNG,
    PAIRS_CSV,
    PairingError,
    compare_paired,
    compare_unpaired,
    format_comparison,
    pair_runs,
)
from harness.report.rows import RouteRow, append_route_row
from tests.unit.test_report import make_row

ROUTES = ("r0", "r1", "r2")
SEEDS = (0, 1, 2)


def run_rows(policy: str = "futurex", shift: float = 0.0, **kw: object) -> list[RouteRow]:
    """3 routes x 3 seeds; DS varies by route and seed (40 ... 96), minus ``shift``, floored at 0."""
    rows = []
    for i, route in enumerate(ROUTES):
        for seed in SEEDS:
            ds = max(0.0, 40.0 + 20.0 * i + 8.0 * seed - shift)
            rows.append(make_row(route_id=route, route_index=i, seed=seed, policy=policy, DS=ds, IS=ds / 100, **kw))
    return rows


def write_run(folder: Path, rows: list[RouteRow]) -> Path:
    folder.mkdir(parents=True)
    for r in rows:
        append_route_row(folder / "routes.csv", r)
    return folder


def test_a_run_compared_with_itself_gives_zero_and_no_detectable_difference() -> None:
    rows = run_rows()
    c = compare_paired(pair_runs(rows, rows))
    ds = c.metric("DS")
    assert (ds.delta.estimate, ds.delta.low, ds.delta.high) == (0.0, 0.0, 0.0)
    assert ds.p_value == 1.0 and c.verdict == "no detectable difference"
    assert all(m.delta.estimate == 0.0 for m in c.metrics if math.isfinite(m.delta.estimate))
    assert "verdict: no detectable difference" in format_comparison(c)


def test_a_clearly_worse_b_is_worse_and_a_better_one_better() -> None:
    a = run_rows()
    b = [replace(r, DS=max(0.0, r.DS - 30.0 - 2.0 * r.seed), collisions_vehicle=1) for r in a]
    c = compare_paired(pair_runs(a, b))
    assert c.verdict == "worse"
    ds = c.metric("DS")
    assert ds.delta.high < 0.0 and ds.delta.estimate == pytest.approx(-32.0)
    assert ds.p_value == pytest.approx(2 / 512)  # all 9 differences negative: 2 of 2^9 sign patterns
    veh = c.metric("Veh")  # one vehicle collision per km on every pair, none in A
    assert veh.delta.estimate == pytest.approx(1.0) and veh.role == "secondary" and veh.p_holm >= veh.p_value
    assert compare_paired(pair_runs(b, a)).verdict == "better"
    assert "verdict: worse" in format_comparison(c)


def test_pairing_correlation_and_detectable_difference_are_reported() -> None:
    a = run_rows()
    b = [replace(r, DS=r.DS + (5.0 if r.seed == 1 else -5.0)) for r in a]
    c = compare_paired(pair_runs(a, b))
    assert 0.9 < c.correlation <= 1.0
    assert math.isfinite(c.mde) and c.mde > 0.0
    text = format_comparison(c)
    assert "pairing correlation of DS" in text and "smallest ΔDS" in text


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda rows: [replace(r, suite="town01_like") for r in rows], "suite differs"),
        (lambda rows: [replace(r, scoring="leaderboard-1.0") for r in rows], "scoring differs"),
        (lambda rows: [replace(r, seed=r.seed + 3) for r in rows], "seeds differ"),
        (lambda rows: [r for r in rows if r.route_id != "r2"], "routes differ: only in A: r2"),
        (lambda rows: rows[:-1], "route runs missing from B: r2 seed 2"),
        (lambda rows: rows + [replace(rows[0], policy="ltf")], "groups"),
        (lambda rows: rows + [rows[0]], "two route runs of route r0 seed 0"),
        (lambda rows: [replace(r, route_length_m=1234.0) if r.route_id == "r1" else r for r in rows],
         "route r1 is 1000.0 m long in A and 1234.0 m in B"),
    ],
)
def test_pairing_errors_name_what_differs(change, message: str) -> None:  # type: ignore[no-untyped-def]
    rows = run_rows()
    with pytest.raises(PairingError, match=message):
        pair_runs(rows, change(rows))


def test_unpaired_mode_compares_other_seeds_but_not_other_routes() -> None:
    a = run_rows()
    b = [replace(r, seed=r.seed + 10, DS=max(0.0, r.DS - 35.0)) for r in a]
    c = compare_unpaired(a, b)
    assert not c.paired and c.verdict == "worse" and math.isnan(c.correlation)
    assert c.metric("DS").delta.estimate == pytest.approx(sum(r.DS - s.DS for r, s in zip(b, a)) / len(a))
    assert 0.0 < c.metric("DS").p_value < 0.01
    assert "UNPAIRED" in format_comparison(c)
    with pytest.raises(PairingError, match="same routes"):
        compare_unpaired(a, [r for r in b if r.route_id != "r0"])
    sampled = compare_unpaired(a, b, design="routes-sampled")
    assert sampled.design == "routes-sampled" and math.isfinite(sampled.metric("DS").delta.low)


def test_cli_exit_codes_files_and_no_json(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    a = write_run(tmp_path / "A", run_rows())
    b = write_run(tmp_path / "B", run_rows(shift=30.0))
    out = tmp_path / "cmp"
    assert cli_main(["compare", str(a), str(b), "--out", str(out)]) == 0  # a verdict, any verdict: 0
    text = capsys.readouterr().out
    assert "verdict: worse" in text
    assert {p.name for p in out.iterdir()} == {COMPARISON_CSV, PAIRS_CSV, FIGURE_PNG}
    assert not list(a.glob("*.json")) and not list(b.glob("*.json")) and not list(out.glob("*.json"))
    pairs = read_csv_records(out / PAIRS_CSV, ("route_id", "seed", "DS_diff"))
    assert len(pairs) == 9 and {float(p["DS_diff"]) for p in pairs} == {-30.0}
    summary = read_csv_records(out / COMPARISON_CSV, ("metric", "verdict"))
    assert summary[0]["metric"] == "DS" and summary[0]["verdict"] == "worse" and summary[0]["design"] == "routes-fixed"
    assert cli_main(["compare", str(a), str(a), "--out", str(tmp_path / "self")]) == 0
    assert "verdict: no detectable difference" in capsys.readouterr().out
    assert cli_main(["compare", str(a), str(b), "--intervals", "routes-sampled", "--out", str(out)]) == 0
    assert "routes-sampled" in capsys.readouterr().out


def test_cli_bad_input_exits_2_and_names_it(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    a = write_run(tmp_path / "A", run_rows())
    other = write_run(tmp_path / "other_seeds", [replace(r, seed=r.seed + 5) for r in run_rows()])
    assert cli_main(["compare", str(a), str(other), "--out", str(tmp_path / "x")]) == 2
    err = capsys.readouterr().err
    assert "seeds differ: A has 0, 1, 2, B has 5, 6, 7" in err and "--unpaired" in err
    assert not (tmp_path / "x").exists()
    assert cli_main(["compare", str(a), str(other), "--unpaired", "--out", str(tmp_path / "u")]) == 0
    assert cli_main(["compare", str(a), str(tmp_path / "missing")]) == 2
    assert cli_main(["compare", str(a)]) == 2
    assert cli_main(["compare", str(a), str(a), "--reference", str(a / "routes.csv")]) == 2


def test_default_out_is_results_compare(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    a = write_run(tmp_path / "runA", run_rows())
    b = write_run(tmp_path / "runB", run_rows(shift=5.0))
    monkeypatch.chdir(tmp_path)
    assert cli_main(["compare", str(a), str(b / "routes.csv")]) == 0
    assert (tmp_path / "results" / "compare" / "runA_vs_runB" / COMPARISON_CSV).is_file()
    assert {p.name for p in b.iterdir()} == {"routes.csv"}  # nothing written into the run directories
