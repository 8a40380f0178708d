"""The DAgger hand-over schedule and the label masks built from it (pure code)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from harness.run.dagger import HandoverSchedule, expert_drives, expert_steps
from policies.futurex.data import label_ok_frames
from policies.futurex.dataset import load_augmented_rows, load_caches


def test_learner_drives_first_then_the_expert_for_expert_s() -> None:
    sw = HandoverSchedule(2.0, 5.0, 6.0, seed=3).switch_times(100.0)
    assert 2.0 <= sw[0] <= 5.0
    assert np.allclose(sw[1::2] - sw[0::2], 6.0)  # every expert window is expert_s long
    learner = sw[2::2] - sw[1:-1:2]
    assert ((learner >= 2.0) & (learner <= 5.0)).all()
    assert sw[-1] > 100.0
    assert not expert_drives(sw, 0.0)
    assert expert_drives(sw, sw[0]) and expert_drives(sw, sw[1] - 0.01)
    assert not expert_drives(sw, sw[1])


def test_schedule_is_seeded() -> None:
    a = HandoverSchedule(seed=1).switch_times(60.0)
    assert np.array_equal(a, HandoverSchedule(seed=1).switch_times(60.0))
    assert not np.array_equal(a, HandoverSchedule(seed=2).switch_times(60.0))


@pytest.mark.parametrize("bad", [dict(learner_min_s=0.0), dict(learner_min_s=6.0), dict(expert_s=0.0)])
def test_bad_schedule_is_rejected(bad: dict[str, float]) -> None:
    with pytest.raises(ValueError, match="HandoverSchedule"):
        HandoverSchedule(**bad)


def test_a_step_counts_as_expert_only_if_every_tick_of_it_was() -> None:
    ticks = np.array([0, 0, 1, 1, 1, 1, 1, 0, 1], dtype=bool)  # 9 ticks, saved every 2
    # steps: ticks 0-1 learner, 2-3 expert, 4-5 expert, 6-7 mixed, 8 (last, partial) expert
    assert expert_steps(ticks, 2).tolist() == [False, True, True, False, True]


def test_label_needs_the_expert_over_the_whole_horizon() -> None:
    step = np.array([1, 1, 1, 0, 1, 1, 1, 1, 1, 1], dtype=bool)
    ok = label_ok_frames(step, 10, 3)
    # frame f needs steps f, f+1, f+2 expert and frame f+3 to exist
    assert ok.tolist() == [True, False, False, False, True, True, True, False, False, False]


def test_autopilot_episodes_label_every_frame_with_a_future() -> None:
    assert label_ok_frames(None, 5, 2).tolist() == [True, True, True, False, False]


def _cache(path: Path, n_frames: list[int], first_key: int, label_ok: np.ndarray | None = None) -> Path:
    """A dataset cache file as policies.futurex.data writes it (tiny, random-free)."""
    n = sum(n_frames)
    arrays = dict(bev=np.zeros((n, 2, 4, 4), np.uint8), speed=np.arange(n, dtype=np.float32),
                  tp=np.zeros((n, 2), np.float32), cmd=np.zeros(n, np.int64), bev_a=np.ones((n, 2, 4, 4), np.uint8),
                  tp_a=np.zeros((n, 2), np.float32), lab=np.zeros((n, 8, 3), np.float32),
                  lab_a=np.zeros((n, 8, 3), np.float32),
                  episode=np.concatenate([np.full(k, i, np.int32) for i, k in enumerate(n_frames)]),
                  route_key=np.array([f"s/r{first_key + i}" for i in range(len(n_frames))]), channels=14)
    if label_ok is not None:
        arrays["label_ok"] = label_ok
    np.savez(path, **arrays)
    return path


def test_caches_of_several_roots_load_as_one_dataset_with_episodes_kept_apart(tmp_path: Path) -> None:
    a = _cache(tmp_path / "a.npz", [10, 2], 0)  # an autopilot root: no label_ok stored
    ok = np.ones(10, bool)
    ok[1] = False  # a learner step at frame 1 of the DAgger episode
    b = _cache(tmp_path / "b.npz", [10], 10, label_ok=ok)
    c = load_caches([a, b], horizon=8)
    assert c.episode.tolist() == [0] * 10 + [1] * 2 + [2] * 10
    assert c.route_key == ["s/r0", "s/r1", "s/r10"]
    assert c.clean.speed.tolist() == list(range(12)) + list(range(10))
    assert c.episode_root is not None and c.episode_root.tolist() == [0, 0, 1]
    # 8 later frames needed: frames 0, 1 of each 10-frame episode; frame 1 of the DAgger one has no label
    assert np.flatnonzero(c.valid).tolist() == [0, 1, 12]


def test_caches_read_without_the_augmented_copy_hold_the_same_clean_frames_and_rows_of_the_copy_come_apart(
        tmp_path: Path) -> None:
    a = _cache(tmp_path / "a.npz", [10, 2], 0)
    b = _cache(tmp_path / "b.npz", [10], 10)
    with np.load(b) as f:  # make the copy tell its frames apart: frame i of root b has bev_a = i + 1
        arrays = {k: f[k] for k in f.files}
    arrays["bev_a"] = np.broadcast_to(np.arange(1, 11, dtype=np.uint8)[:, None, None, None], (10, 2, 4, 4)).copy()
    arrays["lab_a"] = np.arange(10 * 8 * 3, dtype=np.float32).reshape(10, 8, 3)
    np.savez(b, **arrays)
    full, clean = load_caches([a, b], horizon=8), load_caches([a, b], horizon=8, augmented=False)
    assert clean.aug is None and clean.labels_aug is None
    assert np.array_equal(full.clean.bev, clean.clean.bev) and np.array_equal(full.valid, clean.valid)
    assert np.array_equal(full.labels_clean, clean.labels_clean) and full.route_key == clean.route_key
    rows = np.array([3, 12, 15, 21])  # root a's frame 3, root b's frames 0, 3, 9
    bev_a, tp_a, lab_a = load_augmented_rows([a, b], rows)
    assert full.aug is not None and full.labels_aug is not None
    assert np.array_equal(bev_a, full.aug.bev[rows]) and np.array_equal(lab_a, full.labels_aug[rows])
    assert bev_a[1:, 0, 0, 0].tolist() == [1, 4, 10] and tp_a.shape == (4, 2)
    with pytest.raises(ValueError, match="caches hold 22 frames"):
        load_augmented_rows([a, b], np.array([3, 22]))


@pytest.mark.parametrize("learner_s", ["5,2", "3", "a,b"])
def test_collect_rejects_a_bad_learner_window_naming_it(learner_s: str, capsys: pytest.CaptureFixture[str]) -> None:
    from harness.cli import build_parser
    from harness.commands.collect import main as collect_command

    args = build_parser().parse_args(["collect", "--learner", "futurex", "--learner-s", learner_s])
    assert collect_command(args) == 2
    assert f"--learner-s {learner_s!r}" in capsys.readouterr().err


def test_collect_resumes_skipping_written_episodes_and_dropping_half_written_ones(tmp_path: Path) -> None:
    from harness.commands.collect import collect
    from harness.suite import load_suite

    suite = load_suite("ci")
    for spec in suite.routes:  # every episode of seed 0 already written: nothing is left to run
        (tmp_path / suite.name).mkdir(exist_ok=True)
        (tmp_path / suite.name / f"{spec.id}_seed0.npz").write_bytes(b"done")
    stale = tmp_path / suite.name / f"{suite.routes[0].id}_seed1.npz.tmp.npz"
    stale.write_bytes(b"half")
    files = collect(["ci"], [0], tmp_path, workers=1, every=10, quiet=True)
    assert not stale.exists()
    assert [f.name for f in files] == sorted(f"{s.id}_seed0.npz" for s in suite.routes)
