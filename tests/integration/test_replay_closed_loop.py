"""`replay` on a real SUMO route: a recorded red light is reproduced and clipped; a tampered row is not."""

from __future__ import annotations

import csv
import dataclasses
import shutil
from pathlib import Path

import pytest

from harness.cli import main as cli_main
from harness.commands.run import RunRequest, run_suite
from harness.report.replay_commands import REPLAY_COMMAND_COLUMNS, REPLAY_COMMANDS_CSV
from harness.report.rows import append_route_row, read_infractions, read_route_rows

pytestmark = pytest.mark.integration

PLUGINS = Path(__file__).resolve().parent / "plugins"
SIGNAL_IGNORER = f"{PLUGINS / 'signal_ignorer.py'}:SignalIgnorer"


@pytest.fixture(scope="module")
def recorded(suites, tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("replay") / "run"
    run_suite(RunRequest(str(suites.cross_tls), policy=SIGNAL_IGNORER, mode="instant", route_ids=("through_red",),
                         workers=0, quiet=True, in_process_planner=True, out=out))
    return out


def test_run_writes_one_replay_command_per_infraction(recorded: Path, suites) -> None:
    with open(recorded / REPLAY_COMMANDS_CSV, newline="") as fh:
        rows = list(csv.reader(fh))
    assert tuple(rows[0]) == REPLAY_COMMAND_COLUMNS
    infractions = read_infractions(recorded / "infractions.csv")
    assert len(rows) - 1 == len(infractions) >= 1
    assert [r[3] for r in rows[1:]] == [i.kind for i in infractions]
    assert "--infraction 0" in rows[1][5] and str(suites.cross_tls) in rows[1][5]
    assert not list(recorded.glob("*replay*.json"))


def test_replay_reproduces_the_red_light_and_writes_the_clip(recorded: Path, suites, tmp_path: Path,
                                                             capsys: pytest.CaptureFixture[str]) -> None:
    kinds = [i.kind for i in read_infractions(recorded / "infractions.csv")]
    index = kinds.index("red_light")
    assert index == 0, kinds
    code = cli_main(["replay", str(recorded), "--route-id", "through_red", "--seed", "0", "--infraction", str(index),
                     "--suite", str(suites.cross_tls), "--out", str(tmp_path)])
    text = capsys.readouterr().out
    assert code == 0, text
    assert "reproduced: 1 recorded" in text
    (gif,) = tmp_path.glob("through_red_seed0_inf0.gif")
    import imageio.v2 as imageio

    frames = imageio.mimread(gif)
    assert 20 <= len(frames) <= 40  # ≈ 7 s at 5 fps


def test_replay_of_a_tampered_row_is_not_reproduced_and_names_the_config_hash(
        recorded: Path, suites, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    tampered = tmp_path / "run"
    tampered.mkdir()
    shutil.copy(recorded / "infractions.csv", tampered / "infractions.csv")
    (row,) = read_route_rows(recorded / "routes.csv")
    append_route_row(tampered / "routes.csv", dataclasses.replace(row, policy_kwargs='{"speed": 4.0}'))
    code = cli_main(["replay", str(tampered), "--route-id", "through_red", "--seed", "0", "--infraction", "0",
                     "--suite", str(suites.cross_tls)])
    text = capsys.readouterr().out
    assert code == 1, text
    assert "NOT reproduced" in text
    assert "config_hash (" in text
