"""Real runs on conftest.py's tiny grid: intervals in summary.csv, `report` rebuilds them identically,
`compare` of a run with itself, and of a policy that ignores signals and traffic against the autopilot."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from harness.cli import main as cli_main
from harness.commands.run import RunRequest, run_suite
from harness.report.csv_files import read_csv_records

pytestmark = pytest.mark.integration

# three short routes on the signalized grid (≈ 200–280 m) with a little traffic: a network no policy was trained on
ROUTES = [{"id": "turns", "edges": ["A0B0", "B0B1", "B1C1"]},
          {"id": "east", "edges": ["A0B0", "B0C0"]},
          {"id": "north", "edges": ["A0A1", "A1A2"]}]
SEEDS = (0, 1)


@pytest.fixture(scope="module")
def runs(suites, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:  # type: ignore[no-untyped-def]
    folder = tmp_path_factory.mktemp("compare_runs")
    doc = {"name": "it_compare", "network": str(suites.grid_net), "step_length": 0.05, "plan_every": 2,
           "traffic": {"vehicles": 6, "pedestrians": 4}, "routes": ROUTES}
    suite = folder / "compare.yaml"
    suite.write_text(yaml.safe_dump(doc, sort_keys=False))
    out = {}
    for policy in ("autopilot", "constant-velocity"):
        out[policy] = run_suite(RunRequest(str(suite), policy=policy, mode="instant", seeds=SEEDS, workers=2,
                                           in_process_planner=True, quiet=True, out=folder / policy))
    return out


def test_summary_has_intervals_and_report_rebuilds_it_identically(runs: dict[str, Path],
                                                                 capsys: pytest.CaptureFixture[str]) -> None:
    run = runs["constant-velocity"]
    (rec,) = read_csv_records(run / "summary.csv", ("DS_mean", "DS_low", "DS_high", "intervals", "success_rate"))
    assert rec["intervals"] == "routes-fixed"
    assert float(rec["DS_low"]) <= float(rec["DS_mean"]) <= float(rec["DS_high"])
    before = {name: (run / name).read_bytes() for name in ("summary.csv", "summary.png")}
    assert cli_main(["report", str(run)]) == 0
    assert {name: (run / name).read_bytes() for name in before} == before
    assert "DS " in capsys.readouterr().out


def test_a_run_compared_with_itself(runs: dict[str, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    run = runs["autopilot"]
    assert cli_main(["compare", str(run), str(run), "--out", str(tmp_path / "self")]) == 0
    text = capsys.readouterr().out
    assert "DS " in text and "+0.0  [+0.0, +0.0]" in text
    assert "verdict: no detectable difference" in text


def test_a_policy_that_ignores_signals_and_traffic_is_worse_than_the_autopilot(
        runs: dict[str, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    expert, ignorer = runs["autopilot"], runs["constant-velocity"]  # constant-velocity ignores lights and actors
    assert cli_main(["compare", str(expert), str(ignorer), "--out", str(tmp_path / "cmp")]) == 0
    text = capsys.readouterr().out
    assert "verdict: worse" in text, text
    (ds,) = [r for r in read_csv_records(tmp_path / "cmp" / "comparison.csv", ("metric",)) if r["metric"] == "DS"]
    assert float(ds["delta_high"]) < 0.0
