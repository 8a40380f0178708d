"""`futurex-sumo train --resume` continues an interrupted run exactly as an unbroken run would (issue 13's
training chain runs across sessions). A tiny model on a tiny synthetic dataset, CPU, a few seconds."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import torch

import policies.futurex.train as train_mod
from policies.futurex.data import DatasetArrays, FrameInputs
from policies.futurex.policy import load_checkpoint
from policies.futurex.train import train
from policies.futurex.train_config import TrainConfig

TINY_MODEL = {"bev_size": 32, "enc_widths": [8], "token_dim": 16, "grid": 4, "n_heads": 2, "n_world_layers": 1}


def _dataset(seed: int = 0) -> DatasetArrays:
    """6 episodes (6 routes) x 14 frames of random bit-packed 14-channel 32 px BEVs and random labels."""
    rng = np.random.default_rng(seed)
    n_ep, per = 6, 14
    n = n_ep * per
    episode = np.repeat(np.arange(n_ep, dtype=np.int32), per)  # [N]
    pos = np.tile(np.arange(per), n_ep)  # [N] frame index within its episode

    def inputs() -> FrameInputs:
        return FrameInputs(rng.integers(0, 256, (n, 2, 32, 32), dtype=np.uint8),
                           rng.uniform(0, 8, n).astype(np.float32), rng.normal(0, 10, (n, 2)).astype(np.float32),
                           rng.integers(0, 4, n).astype(np.int64))

    clean, aug = inputs(), inputs()
    aug = dataclasses.replace(aug, speed=clean.speed, command=clean.command)
    labels = np.cumsum(rng.uniform(0, 2, (n, 8, 3)), axis=1).astype(np.float32)  # [N, T, 3]
    return DatasetArrays(clean, aug, labels, labels + 0.1, pos + 8 < per, episode,
                         [f"s/r{i}" for i in range(n_ep)], 14)


def _cfg(tmp: Path, epochs: int) -> TrainConfig:
    return TrainConfig(name="tiny", kind="futurex", out_dir=str(tmp / "out"), weights_dir=str(tmp / "weights"),
                       model=dict(TINY_MODEL), epochs=epochs, batch_size=8, lr=1e-3, threads=1, seed=3,
                       max_val_samples=20, keep_standing=1.0)


@pytest.fixture
def tiny_data(monkeypatch: pytest.MonkeyPatch) -> None:
    data = _dataset()
    monkeypatch.setattr(train_mod, "cached_arrays", lambda cfg: data)


def _weights(path: Path) -> dict[str, torch.Tensor]:
    model, _, _ = load_checkpoint(path)
    return model.state_dict()


def test_interrupted_then_resumed_training_equals_an_unbroken_run(tmp_path: Path, tiny_data: None) -> None:
    train(_cfg(tmp_path / "a", 3))
    train(_cfg(tmp_path / "b", 1))  # "interrupted" after epoch 1
    train(_cfg(tmp_path / "b", 3), resume=True)
    a = _weights(tmp_path / "a" / "out" / "tiny_epoch3.pt")
    b = _weights(tmp_path / "b" / "out" / "tiny_epoch3.pt")
    assert a.keys() == b.keys()
    assert all(torch.equal(a[k], b[k]) for k in a)
    assert (tmp_path / "a/out/tiny_losses.csv").read_text().count("\n") == 4  # header + 3 epochs
    rows_a = (tmp_path / "a/out/tiny_losses.csv").read_text().splitlines()
    rows_b = (tmp_path / "b/out/tiny_losses.csv").read_text().splitlines()
    assert [r.split(",")[3:] for r in rows_a] == [r.split(",")[3:] for r in rows_b]  # losses equal, minutes aside


def test_resume_without_state_starts_from_scratch(tmp_path: Path, tiny_data: None) -> None:
    train(_cfg(tmp_path, 1), resume=True)
    assert (tmp_path / "out" / "tiny_epoch1.pt").is_file()


def test_resume_refuses_another_config_naming_the_field(tmp_path: Path, tiny_data: None) -> None:
    train(_cfg(tmp_path, 1))
    other = dataclasses.replace(_cfg(tmp_path, 2), lr=5e-4)
    with pytest.raises(ValueError, match="'lr'"):
        train(other, resume=True)


ISSUE13_SWITCHES = {"latent_loss": "nmse", "target_encoder": "ema", "latent_plan": "w_gt", "decouple_refine": True,
                    "pose_weights": (4, 4, 2, 2, 1, 1, 1, 1), "lambda_lat": 1.0, "alpha": 0.1, "refine_all_weight": 1.0}


def test_resume_with_the_world_model_switches_keeps_ema_encoder_and_target_statistics(
        tmp_path: Path, tiny_data: None) -> None:
    def cfg(sub: str, epochs: int) -> TrainConfig:
        return dataclasses.replace(_cfg(tmp_path / sub, epochs), **ISSUE13_SWITCHES)  # type: ignore[arg-type]

    train(cfg("a", 2))
    train(cfg("b", 1))
    train(cfg("b", 2), resume=True)
    a = _weights(tmp_path / "a" / "out" / "tiny_epoch2.pt")
    b = _weights(tmp_path / "b" / "out" / "tiny_epoch2.pt")
    assert all(torch.equal(a[k], b[k]) for k in a)
    header = (tmp_path / "a/out/tiny_losses.csv").read_text().splitlines()[0]
    assert "val_nerr_rollout_k1" in header and "val_nerr_copy_k2" in header
