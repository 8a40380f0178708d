"""The DAgger hand-over schedule and the label masks built from it (pure code)."""

from __future__ import annotations

import numpy as np
import pytest

from harness.dagger import HandoverSchedule, expert_drives, expert_steps
from policies.futurex.data import DatasetArrays, FrameInputs, concat_arrays, label_ok_frames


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


def _arrays(n_frames: list[int], first_key: int) -> DatasetArrays:
    n = sum(n_frames)
    inp = FrameInputs(np.zeros((n, 2, 4, 4), np.uint8), np.arange(n, dtype=np.float32), np.zeros((n, 2), np.float32),
                      np.zeros(n, np.int64))
    episode = np.concatenate([np.full(k, i, np.int32) for i, k in enumerate(n_frames)])
    lab = np.zeros((n, 8, 3), np.float32)
    return DatasetArrays(inp, inp, lab, lab, np.ones(n, bool), episode,
                         [f"s/r{first_key + i}" for i in range(len(n_frames))], channels=14)


def test_concatenated_datasets_keep_their_episodes_apart() -> None:
    a, b = _arrays([3, 2], 0), _arrays([4], 10)
    b.label_ok = np.array([True, False, True, True])
    c = concat_arrays([a, b])
    assert c.episode.tolist() == [0, 0, 0, 1, 1, 2, 2, 2, 2]
    assert c.route_key == ["s/r0", "s/r1", "s/r10"]
    assert c.clean.speed.tolist() == [0, 1, 2, 3, 4, 0, 1, 2, 3]
    assert c.label_ok is not None and c.label_ok.tolist() == [True] * 5 + [True, False, True, True]
    assert c.episode_root is not None and c.episode_root.tolist() == [0, 0, 1]
