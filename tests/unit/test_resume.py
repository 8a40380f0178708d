"""--resume keys route runs on their configuration: rows of another configuration are refused, not mixed in."""

from __future__ import annotations

import dataclasses
import math
import subprocess
from pathlib import Path

import pytest

from harness.report.rows import RouteRow, append_route_row
from harness.run.jobs import RouteJob, config_digests, config_hash
from harness.run.provenance import file_digest, harness_commit, kwargs_text, source_commit
from harness.run.runner import ResumeMismatch, pending_jobs
from harness.suite import resolve_suite_path

CI = str(resolve_suite_path("ci"))


def _row(job: RouteJob, **over: object) -> RouteRow:
    values: dict[str, object] = {}
    for f in dataclasses.fields(RouteRow):
        kind = str(f.type)
        values[f.name] = "" if kind == "str" else 0 if kind == "int" else math.nan
    values.update(suite="ci", route_id=job.route_id, seed=job.seed, policy=job.policy, mode=job.mode,
                  scoring=job.scoring, status="Completed", DS=100.0, RC=100.0, IS=1.0, route_index=0,
                  config_hash=config_hash(job), **dict(config_digests(job)))
    values.update(over)
    return RouteRow(**values)  # type: ignore[arg-type]


def _job(seed: int = 0, **kw: object) -> RouteJob:
    return RouteJob(CI, "ci_00", seed, "constant-velocity", "instant", "longest6", **kw)  # type: ignore[arg-type]


def test_resume_skips_route_runs_of_the_same_configuration(tmp_path: Path) -> None:
    append_route_row(tmp_path / "routes.csv", _row(_job(0)))
    todo = pending_jobs([_job(0), _job(1)], tmp_path, resume=True)
    assert [j.seed for j in todo] == [1]


def test_resume_refuses_rows_of_other_policy_kwargs(tmp_path: Path) -> None:
    old = _job(0, policy_kwargs=(("speed", 6.0),))
    append_route_row(tmp_path / "routes.csv", _row(old))
    with pytest.raises(ResumeMismatch, match="policy_kwargs"):
        pending_jobs([_job(0, policy_kwargs=(("speed", 8.0),))], tmp_path, resume=True)


def test_resume_refuses_rows_of_other_weights(tmp_path: Path) -> None:
    append_route_row(tmp_path / "routes.csv", _row(_job(0, weights_digest="aaaaaaaaaaaa")))
    with pytest.raises(ResumeMismatch, match="weights_digest"):
        pending_jobs([_job(0, weights_digest="bbbbbbbbbbbb")], tmp_path, resume=True)


def test_resume_refuses_rows_of_another_harness_commit(tmp_path: Path) -> None:
    job = _job(0)
    append_route_row(tmp_path / "routes.csv", _row(job, harness_commit="0" * 40, config_hash="0123456789ab"))
    with pytest.raises(ResumeMismatch, match="harness_commit"):
        pending_jobs([job], tmp_path, resume=True)


def test_without_resume_nothing_is_checked(tmp_path: Path) -> None:
    append_route_row(tmp_path / "routes.csv", _row(_job(0), config_hash="0123456789ab"))
    assert len(pending_jobs([_job(0)], tmp_path, resume=False)) == 1


def test_config_hash_covers_suite_network_kwargs_weights_and_commit() -> None:
    d = config_digests(_job(0, policy_kwargs=(("b", 1), ("a", 2)), weights_digest="cafe"))
    assert d["suite_digest"] == file_digest(CI) and len(d["suite_digest"]) == 12
    assert d["network_digest"].count("+") == 1  # the ci network has polygons: both files
    assert d["policy_kwargs"] == kwargs_text((("a", 2), ("b", 1))) == '{"a": 2, "b": 1}'
    assert d["weights_digest"] == "cafe" and d["harness_commit"] == harness_commit()
    assert config_hash(_job(0)) != config_hash(_job(0, weights_digest="cafe"))
    assert config_hash(_job(0)) == config_hash(_job(1))  # the seed is the row's own column, not configuration


def test_a_commit_of_results_only_keeps_the_source_commit_rows_record(tmp_path: Path) -> None:
    """Rows record the last commit that changed the source, so committing a table's results, new weights or a
    training config mid-way does not make ``--resume`` refuse its own rows; a source edit does change it
    (``+dirty``)."""
    def git(*args: str) -> str:
        return subprocess.run(["git", "-C", str(tmp_path), *args], capture_output=True, text=True,
                              check=True).stdout.strip()

    git("init", "-q")
    git("config", "user.email", "t@t")
    git("config", "user.name", "t")
    (tmp_path / "harness").mkdir()
    (tmp_path / "harness" / "a.py").write_text("x = 1\n")
    git("add", "-A")
    git("commit", "-qm", "source")
    code = git("rev-parse", "HEAD")
    (tmp_path / "results").mkdir()
    (tmp_path / "results" / "routes.csv").write_text("a\n")
    for kept in ("weights/new.pt", "configs/new.yaml"):  # a checkpoint and the recipe that trained it
        (tmp_path / "policies" / "futurex" / kept).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / "policies" / "futurex" / kept).write_text("w\n")
    git("add", "-A")
    git("commit", "-qm", "results, weights and a training config")
    assert git("rev-parse", "HEAD") != code and source_commit(tmp_path) == code
    (tmp_path / "policies" / "futurex" / "configs" / "new.yaml").write_text("w2\n")
    assert source_commit(tmp_path) == code
    git("commit", "-qam", "a config edit")
    assert source_commit(tmp_path) == code
    (tmp_path / "results" / "routes.csv").write_text("a\nb\n")  # a table being written: not a source change
    assert source_commit(tmp_path) == code
    (tmp_path / "harness" / "a.py").write_text("x = 2\n")
    assert source_commit(tmp_path) == f"{code}+dirty"
    assert source_commit(tmp_path / "nowhere") == "unknown"
