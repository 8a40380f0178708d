"""The world stage trains W, E_traj, S and G only, against the frozen encoder's own latents (pure torch, no data)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import torch

from policies.futurex.data import DatasetArrays, FrameInputs
from policies.futurex.model import FutureX, FutureXConfig
from policies.futurex.policy import save_checkpoint
from policies.futurex.train_config import TrainConfig
from policies.futurex.world_stage import (
    FrozenLatents,
    WorldObjective,
    encode_frames,
    target_variances,
    trainable_parameters,
    world_stage_model,
)

CFG = FutureXConfig(token_dim=32, grid=2, enc_widths=(8, 16), n_heads=2)


def _latents(n: int, seed: int) -> FrozenLatents:
    g = torch.Generator().manual_seed(seed)
    lat = CFG.grid * CFG.grid + 1
    return FrozenLatents(torch.randn(n, lat, CFG.token_dim, generator=g), torch.randn(n, CFG.horizon, 3, generator=g),
                         torch.randn(n, CFG.horizon, 3, generator=g))


def test_a_world_step_moves_w_s_g_and_leaves_the_encoder_and_policy_head_alone() -> None:
    torch.manual_seed(0)
    model = FutureX(CFG)
    frozen = {k: v.clone() for k, v in model.state_dict().items() if k.startswith(("encoder.", "policy."))}
    before = {k: v.clone() for k, v in model.state_dict().items() if k.startswith(("world.", "summarizer."))}
    lat = _latents(40, 1)
    idx = np.arange(0, 40 - 2 * CFG.seg_len)
    obj = WorldObjective(TrainConfig(alpha=0.1, lambda_lat=1.0, refine_all_weight=1.0), model,
                         target_variances(lat, idx, CFG.seg_len, CFG.segments))
    opt = torch.optim.Adam(trainable_parameters(model), lr=1e-2)
    for _ in range(3):
        loss, parts = obj.loss(obj.batch(lat, idx[:16]))
        opt.zero_grad()
        loss.backward()
        opt.step()
    state = model.state_dict()
    assert all(torch.equal(state[k], v) for k, v in frozen.items())
    assert any(not torch.equal(state[k], v) for k, v in before.items() if k.startswith("world."))
    assert any(not torch.equal(state[k], v) for k, v in before.items() if k.startswith("summarizer."))
    assert set(parts) >= {"lat", "traj", "auto", "think_ratio"}


def test_validation_scores_copy_against_the_frames_k_segments_later() -> None:
    model = FutureX(CFG)
    lat = _latents(30, 2)
    idx = np.arange(0, 30 - 2 * CFG.seg_len)
    obj = WorldObjective(TrainConfig(batch_size=7), model, [1.0, 1.0])
    row = obj.validate(lat, idx)
    for k in (1, 2):
        tgt = lat.z[idx + k * CFG.seg_len].double().flatten(1)
        expect = float((lat.z[idx].double().flatten(1) - tgt).pow(2).sum(1).mean() / tgt.var(0, unbiased=False).sum())
        assert abs(row[f"val_nerr_copy_k{k}"] - expect) < 1e-6 * expect
        assert row[f"val_target_var_k{k}"] == target_variances(lat, idx, CFG.seg_len, CFG.segments)[k - 1]
    assert row["val_l1_w"] > 0 and 0.0 <= row["val_think_share"] <= 1.0


def test_perception_weights_put_an_ltf_baselines_f_and_pi_under_a_fresh_world_model(tmp_path: Path) -> None:

    ltf = FutureX(dataclasses.replace(CFG, world_model=False))
    save_checkpoint(tmp_path / "ltf.pt", ltf)
    cfg = TrainConfig(stage="world", perception_weights=str(tmp_path / "ltf.pt"), model=CFG.to_dict())
    model, model_cfg, manifest = world_stage_model(cfg)
    assert model_cfg.world_model and model.world is not None
    for name in ("encoder", "policy"):
        mine, theirs = getattr(model, name).state_dict(), getattr(ltf, name).state_dict()
        assert all(torch.equal(mine[k], theirs[k]) for k in theirs)
    assert manifest["perception"]["kind"] == "ltf"
    wider = FutureX(dataclasses.replace(CFG, world_model=False, token_dim=64))
    save_checkpoint(tmp_path / "wide.pt", wider)
    with pytest.raises(ValueError, match="does not fit"):
        world_stage_model(dataclasses.replace(cfg, perception_weights=str(tmp_path / "wide.pt")))
    with pytest.raises(ValueError, match="'stage: world' only"):
        TrainConfig(perception_weights="x.pt")


def test_encoding_without_the_augmented_copy_gives_the_same_latents() -> None:
    """train_world loads the caches without the augmented copy (memory); the clean encoding must not need it."""
    rng = np.random.default_rng(3)
    n, h, channels = 12, CFG.bev_size, CFG.bev_channels

    def frames() -> FrameInputs:
        return FrameInputs(rng.integers(0, 256, (n, (channels + 7) // 8, h, h), dtype=np.uint8),
                           rng.uniform(0, 8, n).astype(np.float32), rng.normal(size=(n, 2)).astype(np.float32),
                           rng.integers(0, 3, n))

    labels = rng.normal(size=(n, CFG.horizon, 3)).astype(np.float32)
    data = DatasetArrays(frames(), frames(), labels, labels + 1, np.ones(n, bool), np.zeros(n, np.int32), ["s/r"],
                         channels)
    torch.manual_seed(0)
    model = FutureX(CFG)
    full = encode_frames(model, data, batch_size=5, quiet=True)
    clean = encode_frames(model, dataclasses.replace(data, aug=None, labels_aug=None), batch_size=5, quiet=True)
    assert torch.equal(full.z, clean.z) and torch.equal(full.w, clean.w)
    assert not torch.equal(full.z[0], torch.zeros_like(full.z[0]))


def _with_copy(lat: FrozenLatents, rows: np.ndarray, seed: int) -> FrozenLatents:
    g = torch.Generator().manual_seed(seed)
    a = len(rows)
    return lat.with_augmented(rows, torch.randn(a, *lat.z.shape[1:], generator=g),
                              torch.randn(a, CFG.horizon, 3, generator=g), torch.randn(a, CFG.horizon, 3, generator=g))


def test_augmented_rows_give_s_the_copy_and_stay_out_of_the_latent_loss() -> None:
    """world_augment: a row on its shifted/rotated copy takes z0, w and w_gt from it; L_lat scores clean rows only."""
    torch.manual_seed(0)
    model = FutureX(CFG)
    lat = _latents(40, 4)
    idx = np.arange(0, 40 - 2 * CFG.seg_len)
    lat = _with_copy(lat, idx[::2], 5)  # every other frame has a copy
    obj = WorldObjective(TrainConfig(alpha=0.1, lambda_lat=1.0), model,
                         target_variances(lat, idx, CFG.seg_len, CFG.segments))
    batch_idx = idx[:8]
    use = np.array([True, False, True, False, False, False, True, False])
    b = obj.batch(lat, batch_idx, use)
    assert lat.z_aug is not None and lat.w_gt_aug is not None and lat.aug_row is not None
    assert torch.equal(b["z0"][0], lat.z_aug[0]) and torch.equal(b["w_gt"][2], lat.w_gt_aug[1])
    assert torch.equal(b["z0"][1], lat.z[1]) and b["clean"].tolist() == (~use).tolist()
    assert all(torch.equal(t, lat.z[torch.from_numpy(batch_idx) + (k + 1) * CFG.seg_len])
               for k, t in enumerate(b["targets"]))
    # L_lat of the mixed batch is L_lat of its clean rows alone (the rollout on w_gt is made for those only)
    mixed = obj.loss(b)[1]["lat"]
    clean_only = obj.loss(obj.batch(lat, batch_idx[~use]))[1]["lat"]
    assert abs(mixed - clean_only) < 1e-5 * max(clean_only, 1.0)
    with pytest.raises(ValueError, match=r"frames \[1\] have no augmented copy"):
        obj.batch(lat, batch_idx[:2], np.array([False, True]))
    everything_augmented = obj.loss(obj.batch(lat, idx[::2][:4], np.ones(4, bool)))[1]
    assert everything_augmented["lat"] == 0.0 and everything_augmented["traj"] > 0.0


def test_validation_with_the_copy_scores_it_apart_and_ships_on_the_mix() -> None:
    model = FutureX(CFG)
    lat = _latents(30, 6)
    idx = np.arange(0, 30 - 2 * CFG.seg_len)
    obj = WorldObjective(TrainConfig(batch_size=5), model, [1.0, 1.0])
    plain = obj.validate(lat, idx)
    row = obj.validate(_with_copy(lat, idx, 7), idx)
    assert all(row[k] == v for k, v in plain.items())  # the clean metrics do not change
    assert {"val_l1_w_aug", "val_l1_wref_aug", "val_think_share_aug"} <= set(row)
    assert not any(k.startswith("val_nerr") and k.endswith("_aug") for k in row)  # latents: clean frames only
    assert row["val_l1_wref_aug"] != row["val_l1_wref"]
    assert row["val_l1_wref_mix"] == pytest.approx(0.5 * (row["val_l1_wref"] + row["val_l1_wref_aug"]))
