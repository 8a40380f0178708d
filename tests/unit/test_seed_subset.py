"""benchmarks/seed_subset.py: a routes.csv cut to some seeds, its rows copied as text."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "benchmarks" / "seed_subset.py"
_spec = importlib.util.spec_from_file_location("seed_subset", SCRIPT)
assert _spec is not None and _spec.loader is not None
seed_subset = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(seed_subset)


def test_rows_of_the_kept_seeds_are_copied_byte_for_byte(tmp_path: Path) -> None:
    src = tmp_path / "routes.csv"
    src.write_text('route_id,seed,DS\nr0,0,100.0\n"r,1",1,12.50\nr0,2,7\n')
    assert seed_subset.subset(src, {0, 1}, tmp_path / "out") == 2
    assert (tmp_path / "out" / "routes.csv").read_text() == 'route_id,seed,DS\nr0,0,100.0\n"r,1",1,12.50\n'


def test_a_file_without_a_seed_column_or_with_a_broken_row_is_refused(tmp_path: Path) -> None:
    src = tmp_path / "routes.csv"
    src.write_text("route_id,DS\nr0,1\n")
    with pytest.raises(ValueError, match="no 'seed' column"):
        seed_subset.subset(src, {0}, tmp_path / "out")
    src.write_text('route_id,seed,reason\nr0,0,"two\nlines"\n')
    with pytest.raises(ValueError, match="line 3 has"):
        seed_subset.subset(src, {0}, tmp_path / "out")
    assert seed_subset.main([str(tmp_path / "missing.csv"), "--seeds", "0", "--out", str(tmp_path / "o")]) == 2
