"""The instant head π_I: mode "instant" plans with it, Thinking and Auto keep π's draft to the bit, and the
instant stage trains π_I alone (pure torch, no data)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import torch

from policies.futurex.instant_stage import InstantLatents, instant_model, trainable_parameters, validate
from policies.futurex.losses import traj_l1
from policies.futurex.model import FutureX, FutureXConfig
from policies.futurex.policy import load_checkpoint, save_checkpoint
from policies.futurex.train_config import TrainConfig

CFG = FutureXConfig(token_dim=32, grid=2, enc_widths=(8, 16), n_heads=2)


def _inputs(b: int, seed: int) -> tuple[torch.Tensor, ...]:
    g = torch.Generator().manual_seed(seed)
    bev = (torch.rand(b, CFG.bev_channels, CFG.bev_size, CFG.bev_size, generator=g) > 0.9).to(torch.uint8) * 255
    return bev, torch.rand(b, generator=g) * 8, torch.randn(b, 2, generator=g) * 10, torch.randint(0, 4, (b,), generator=g)


def _saved(tmp_path: Path, cfg: FutureXConfig = CFG) -> Path:
    torch.manual_seed(0)
    path = tmp_path / "fx.pt"
    save_checkpoint(path, FutureX(cfg).eval(), cfg, {})
    return path


def test_a_checkpoint_without_an_instant_head_loads_and_plans_instant_with_pi(tmp_path: Path) -> None:
    model, cfg, _ = load_checkpoint(_saved(tmp_path))
    assert not cfg.instant_head and model.instant_policy is None
    with torch.inference_mode():
        out = model(*_inputs(3, 1), mode="instant")
        assert torch.equal(out.waypoints, model.policy(out.z0))


def test_the_instant_stage_adds_a_head_that_starts_as_pi_and_changes_no_other_mode(tmp_path: Path) -> None:
    path = _saved(tmp_path)
    before, _, _ = load_checkpoint(path)
    model, cfg, _ = instant_model(TrainConfig(name="t", stage="instant", init_weights=str(path)))
    assert cfg.instant_head and model.instant_policy is not None
    model.eval()
    x = _inputs(4, 2)
    with torch.inference_mode():
        assert torch.equal(model(*x, mode="instant").waypoints, before(*x, mode="instant").waypoints), "π_I starts as π"
        torch.nn.init.normal_(model.instant_policy.queries)  # π_I trained: instant moves, the other modes must not
        inst = model(*x, mode="instant")
        assert not torch.equal(inst.waypoints, before(*x, mode="instant").waypoints)
        assert torch.equal(inst.w, inst.waypoints) and not inst.refined.any() and inst.d is not None
        for mode in ("thinking", "auto"):
            a, b = model(*x, mode=mode), before(*x, mode=mode)
            assert torch.equal(a.waypoints, b.waypoints) and torch.equal(a.w, b.w), mode
            assert torch.equal(a.refined, b.refined)


def test_a_checkpoint_with_an_instant_head_round_trips(tmp_path: Path) -> None:
    cfg = dataclasses.replace(CFG, instant_head=True)
    model, loaded_cfg, _ = load_checkpoint(_saved(tmp_path, cfg))
    assert loaded_cfg.instant_head and model.instant_policy is not None
    assert FutureXConfig.from_dict(cfg.to_dict()) == cfg


def test_the_instant_stage_refuses_an_ltf_checkpoint(tmp_path: Path) -> None:
    path = _saved(tmp_path, dataclasses.replace(CFG, world_model=False))
    with pytest.raises(ValueError, match="ltf checkpoint"):
        instant_model(TrainConfig(name="t", stage="instant", init_weights=str(path)))
    with pytest.raises(ValueError, match="init_weights"):
        instant_model(TrainConfig(name="t", stage="instant"))


def _latents(n: int) -> InstantLatents:
    g = torch.Generator().manual_seed(3)
    lat = CFG.grid * CFG.grid + 1

    def r(*shape: int) -> torch.Tensor:
        return torch.randn(*shape, generator=g)

    return InstantLatents(np.arange(0, 2 * n, 2), r(n, lat, CFG.token_dim), r(n, CFG.horizon, 3), r(n, CFG.horizon, 3),
                          r(n, lat, CFG.token_dim), r(n, CFG.horizon, 3), r(n, CFG.horizon, 3))


def test_rows_take_the_augmented_copy_where_asked_and_refuse_frames_never_encoded() -> None:
    lat = _latents(6)
    rows = lat.rows(np.array([2, 6, 10]))
    assert rows.tolist() == [1, 3, 5]
    z, w, w_gt = lat.batch(rows, np.array([False, True, False]))
    assert torch.equal(z[0], lat.z[1]) and torch.equal(z[1], lat.z_aug[3]) and torch.equal(w_gt[2], lat.w_gt[5])
    assert torch.equal(w[1], lat.w_aug[3])
    with pytest.raises(ValueError, match="outside"):
        lat.rows(np.array([3]))
    with pytest.raises(ValueError, match="outside"):
        lat.rows(np.array([12]))


def test_an_instant_step_moves_pi_i_alone_and_validation_scores_both_copies(tmp_path: Path) -> None:
    model, _, _ = instant_model(TrainConfig(name="t", stage="instant", init_weights=str(_saved(tmp_path))))
    assert model.instant_policy is not None
    frozen = {k: v.clone() for k, v in model.state_dict().items() if not k.startswith("instant_policy.")}
    head_before = {k: v.clone() for k, v in model.instant_policy.state_dict().items()}
    lat = _latents(16)
    rows = np.arange(16)
    val0 = validate(model.instant_policy, lat, rows, 5)
    with torch.no_grad():
        assert val0["val_l1_instant"] == pytest.approx(float(traj_l1(model.instant_policy(lat.z), lat.w_gt).mean()))
    assert val0["val_l1_w_aug"] == pytest.approx(float(traj_l1(lat.w_aug, lat.w_gt_aug).mean()))
    assert val0["val_l1_instant_mix"] == pytest.approx(0.5 * (val0["val_l1_instant"] + val0["val_l1_instant_aug"]))
    params = trainable_parameters(model)
    opt = torch.optim.Adam(params, lr=1e-3)
    for step in range(20):  # the clean and the augmented copy in turn, as validation scores them
        z, _, w_gt = lat.batch(rows, np.full(len(rows), step % 2 == 1))
        loss = traj_l1(model.instant_policy(z), w_gt).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
    state = model.state_dict()
    assert all(torch.equal(state[k], v) for k, v in frozen.items()), "every other module stays frozen"
    assert any(not torch.equal(model.instant_policy.state_dict()[k], v) for k, v in head_before.items())
    assert validate(model.instant_policy, lat, rows, 5)["val_l1_instant_mix"] < val0["val_l1_instant_mix"]


def test_auto_instant_plans_with_pi_i_where_auto_does_not_think_and_refines_the_draft_where_it_does(
        tmp_path: Path) -> None:
    model, _, _ = instant_model(TrainConfig(name="t", stage="instant", init_weights=str(_saved(tmp_path))))
    assert model.instant_policy is not None and model.switch is not None
    model.eval()
    torch.nn.init.normal_(model.instant_policy.queries)
    x = _inputs(16, 4)
    with torch.inference_mode():
        z = model.encode(*x)
        model.switch.mlp[-1].bias -= float(model.switch(z).median())  # logit 0 at the median row: about half think
        mask = torch.sigmoid(model.switch(z)) > 0.5  # [B] the calls that think
        assert 0 < int(mask.sum()) < len(mask), mask
        plain, mixed = model(*x, mode="auto"), model(*x, mode="auto", auto_instant=True)
        w_i = model.instant_policy(z)
    assert torch.equal(mixed.refined, plain.refined) and torch.equal(mixed.refined, mask)
    assert torch.equal(mixed.waypoints[mask], plain.waypoints[mask]), "a call that thinks refines π's draft as before"
    assert torch.equal(mixed.w[mask], plain.w[mask])
    assert torch.equal(mixed.waypoints[~mask], w_i[~mask]) and torch.equal(mixed.w[~mask], w_i[~mask])
    assert not torch.equal(plain.waypoints[~mask], w_i[~mask])


def test_auto_instant_needs_an_instant_head(tmp_path: Path) -> None:
    from policies.futurex.policy import CheckpointError, FutureXPolicy

    model, _, _ = load_checkpoint(_saved(tmp_path))
    with pytest.raises(ValueError, match="instant head"):
        model(*_inputs(1, 5), mode="auto", auto_instant=True)
    with pytest.raises(CheckpointError, match="instant head"):
        FutureXPolicy(mode="auto", weights=str(tmp_path / "fx.pt"), auto_instant=True)
    with pytest.raises(ValueError, match="true or false"):
        FutureXPolicy(mode="auto", weights=str(tmp_path / "fx.pt"), auto_instant="maybe")


def test_an_epoch_is_recorded_as_losses_curves_and_a_checkpoint_with_its_manifest(tmp_path: Path) -> None:
    from policies.futurex.world_stage import record_epoch

    cfg = TrainConfig(name="t", stage="instant", init_weights=str(_saved(tmp_path)), out_dir=str(tmp_path / "out"))
    model, model_cfg, _ = instant_model(cfg)
    (tmp_path / "out").mkdir()
    rows = [{"epoch": 0, "minutes": 0.0, "samples": 0, "val_l1_instant_mix": 0.9},
            {"epoch": 1, "minutes": 0.1, "samples": 64, "val_l1_instant_mix": 0.8}]
    record_epoch(cfg, rows, model, model_cfg, (100, 7), {"from": "test"})
    assert (tmp_path / "out" / "t_losses.csv").read_text().count("\n") == 3
    assert (tmp_path / "out" / "t_curves.png").stat().st_size > 0
    loaded, loaded_cfg, manifest = load_checkpoint(tmp_path / "out" / "t_epoch1.pt")
    assert loaded_cfg.instant_head and manifest["epochs"] == 1 and manifest["started_from"] == {"from": "test"}
    assert manifest["training_data"]["train_samples"] == 100 and manifest["training_data"]["val_samples"] == 7
