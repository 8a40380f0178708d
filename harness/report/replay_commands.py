"""``replay_commands.csv``: one ``futurex-sumo replay`` command per row of a run's ``infractions.csv``.

A CSV, not a ``.json``: leaderboard tools read every ``.json`` in a run directory as results.
``index`` counts a (route, seed)'s infractions from 0 in ``infractions.csv`` file order, as ``replay --infraction``
does (docs/replay.md).
"""

from __future__ import annotations

import shlex
from collections.abc import Sequence
from pathlib import Path

from harness.report.csv_files import encode_csv_line, write_atomic
from harness.report.rows import InfractionRow

REPLAY_COMMANDS_CSV = "replay_commands.csv"
REPLAY_COMMAND_COLUMNS = ("route_id", "seed", "index", "kind", "t", "command")


def replay_command(run_dir: Path | str, route_id: str, seed: int, index: int, suite_path: Path | str = "") -> str:
    """The shell command that replays infraction ``index`` of (route_id, seed) in ``run_dir``."""
    parts = ["futurex-sumo", "replay", str(run_dir), "--route-id", route_id, "--seed", str(seed),
             "--infraction", str(index)]
    if str(suite_path):
        parts += ["--suite", _cwd_relative(Path(suite_path))]
    return shlex.join(parts)


def _cwd_relative(path: Path) -> str:
    """``path`` relative to the working directory when it lies under it (as the run directory is written), so a
    committed command still works in another clone; else as given."""
    try:
        return str(path.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def indexed_infractions(rows: Sequence[InfractionRow]) -> list[tuple[int, InfractionRow]]:
    """(index within its (route, seed), row) for every row, in file order."""
    seen: dict[tuple[str, int], int] = {}
    out = []
    for r in rows:
        i = seen.get((r.route_id, r.seed), 0)
        seen[(r.route_id, r.seed)] = i + 1
        out.append((i, r))
    return out


def write_replay_commands(run_dir: Path, rows: Sequence[InfractionRow], suite_path: Path | str = "") -> Path:
    """Write RUN_DIR/replay_commands.csv (header only when there are no infractions) atomically; its path."""
    path = run_dir / REPLAY_COMMANDS_CSV
    body = b"".join(encode_csv_line((r.route_id, r.seed, i, r.kind, r.t,
                                     replay_command(run_dir, r.route_id, r.seed, i, suite_path)))
                    for i, r in indexed_infractions(rows))
    write_atomic(path, encode_csv_line(REPLAY_COMMAND_COLUMNS) + body)
    return path
