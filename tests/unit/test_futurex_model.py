"""FutureX model, checkpoints and policy (SPEC §4, §5, §10): shapes, auto-think skipping, save/load."""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import torch

from harness import Observation, Plan
from harness.sense.bev import CHANNELS
from policies.futurex.losses import futurex_loss
from policies.futurex.model import FutureX, FutureXConfig, count_parameters, parameter_breakdown
from policies.futurex.policy import (
    CheckpointError,
    FutureXPolicy,
    LTFPolicy,
    default_weights,
    load_checkpoint,
    manifest_path,
    save_checkpoint,
)

SMALL = FutureXConfig(bev_size=64, token_dim=32, grid=4, enc_widths=(8, 16), n_heads=2, n_world_layers=1)


def _inputs(cfg: FutureXConfig, b: int, seed: int = 0) -> tuple[torch.Tensor, ...]:
    g = torch.Generator().manual_seed(seed)
    bev = (torch.rand(b, cfg.bev_channels, cfg.bev_size, cfg.bev_size, generator=g) > 0.8).to(torch.uint8) * 255
    speed = torch.rand(b, generator=g) * 10.0  # [B] [m/s]
    tp = torch.randn(b, 2, generator=g) * 20.0  # [B, 2] [m]
    cmd = torch.randint(0, 4, (b,), generator=g)  # [B]
    return bev, speed, tp, cmd


def _model(cfg: FutureXConfig = SMALL, seed: int = 0) -> FutureX:
    torch.manual_seed(seed)
    return FutureX(cfg).eval()


@pytest.fixture(autouse=True)
def _keep_torch_threads() -> Iterator[None]:
    """FutureXPolicy sets torch's thread count for the process; put it back after each test."""
    before = torch.get_num_threads()
    yield
    torch.set_num_threads(before)


def _force_d(model: FutureX, logit: float) -> None:
    """Make G output ``logit`` for every input."""
    assert model.switch is not None
    last = model.switch.mlp[-1]
    assert isinstance(last, torch.nn.Linear)
    with torch.no_grad():
        last.weight.zero_()
        last.bias.fill_(logit)


def _boom(*args: object, **kwargs: object) -> None:
    raise AssertionError("W / S must not run")


# --- config ------------------------------------------------------------------------------


def test_config_defaults_and_derived_sizes() -> None:
    cfg = FutureXConfig()
    assert cfg.bev_channels == len(CHANNELS) == 14 and cfg.bev_size == 128
    assert cfg.horizon == 8 and cfg.segments == 2 and cfg.seg_len == 4 and cfg.n_tokens == 65


@pytest.mark.parametrize("kw, match", [
    ({"segments": 3}, "2 or 4"),
    ({"segments": 4, "horizon": 6}, "divide"),
    ({"token_dim": 30, "n_heads": 4}, "n_heads"),
    ({"bev_size": 16}, "grid"),
])
def test_config_rejects_bad_values(kw: dict[str, Any], match: str) -> None:
    with pytest.raises(ValueError, match=match):
        FutureXConfig(**kw)


def test_config_dict_round_trip_and_unknown_keys() -> None:
    cfg = dataclasses.replace(SMALL, segments=4)
    d = json.loads(json.dumps(cfg.to_dict()))
    assert FutureXConfig.from_dict(d) == cfg
    with pytest.raises(ValueError, match="bogus"):
        FutureXConfig.from_dict(d | {"bogus": 1})


# --- shapes --------------------------------------------------------------------------------


@pytest.mark.parametrize("k", [2, 4])
@pytest.mark.parametrize("mode", ["instant", "thinking", "auto"])
def test_forward_shapes(mode: str, k: int) -> None:
    cfg = dataclasses.replace(SMALL, segments=k)
    model = _model(cfg)
    b, t, n_tok, c = 3, cfg.horizon, cfg.n_tokens, cfg.token_dim
    out = model(*_inputs(cfg, b), mode=mode)
    assert out.w.shape == (b, t, 3) and out.waypoints.shape == (b, t, 3)
    assert out.z0.shape == (b, n_tok, c) and out.refined.shape == (b,) and out.refined.dtype == torch.bool
    assert out.d is not None and out.d_logit is not None and out.d.shape == (b,)
    assert bool(((out.d >= 0) & (out.d <= 1)).all())
    if mode == "instant":
        assert out.w_ref is None and out.z_chain == [] and not bool(out.refined.any())
    if mode == "thinking":
        assert out.w_ref is not None and out.w_ref.shape == (b, t, 3) and bool(out.refined.all())
        assert len(out.z_chain) == k and all(z.shape == (b, n_tok, c) for z in out.z_chain)
        torch.testing.assert_close(out.waypoints, out.w_ref)


def test_default_model_shapes_and_parameter_budget() -> None:
    cfg = FutureXConfig()
    model = _model(cfg)
    parts = parameter_breakdown(model)
    print("FutureX parameters:", parts)
    assert parts["total"] == count_parameters(model) <= 5_000_000
    assert parts["total"] == sum(v for name, v in parts.items() if name != "total")
    out = model(*_inputs(cfg, 2), mode="thinking")
    assert out.w.shape == (2, 8, 3) and out.z0.shape == (2, 65, cfg.token_dim) and len(out.z_chain) == 2
    k4 = FutureX(dataclasses.replace(cfg, segments=4))
    assert count_parameters(k4) <= 5_000_000


def test_encode_matches_z0_and_is_deterministic_in_eval() -> None:
    model = _model()
    x = _inputs(SMALL, 2)
    torch.testing.assert_close(model.encode(*x), model(*x, mode="instant").z0)


def test_encoder_wants_uint8_bev() -> None:
    bev, speed, tp, cmd = _inputs(SMALL, 1)
    with pytest.raises(TypeError, match="uint8"):
        _model().encode(bev.float() / 255.0, speed, tp, cmd)


def test_state_dict_layout_is_stable() -> None:
    # Trained checkpoints (results/training/*.pt) name the first conv encoder.cnn.0 with a 5 × 5
    # kernel; renaming or reshaping a module makes them unloadable (load_state_dict is strict).
    sd = FutureX(FutureXConfig()).state_dict()
    assert sd["encoder.cnn.0.weight"].shape == (16, 14, 5, 5)
    assert sd["encoder.cnn.6.weight"].shape == (128, 64, 3, 3)


def test_bad_mode_is_rejected() -> None:
    with pytest.raises(ValueError, match="mode"):
        _model()(*_inputs(SMALL, 1), mode="fast")


# --- auto-think ----------------------------------------------------------------------------


@pytest.mark.parametrize("b", [1, 3])
def test_auto_with_low_d_skips_world_model_and_summarizer(b: int, monkeypatch: pytest.MonkeyPatch) -> None:
    model = _model()
    _force_d(model, -10.0)  # d = 4.5e-5 <= 0.5
    assert model.world is not None and model.summarizer is not None and model.traj_encoder is not None
    monkeypatch.setattr(model.world, "forward", _boom)
    monkeypatch.setattr(model.summarizer, "forward", _boom)
    monkeypatch.setattr(model.traj_encoder, "forward", _boom)
    out = model(*_inputs(SMALL, b), mode="auto")
    assert not bool(out.refined.any()) and out.w_ref is None and out.z_chain == []
    torch.testing.assert_close(out.waypoints, out.w)


def test_auto_with_high_d_runs_them_and_equals_thinking() -> None:
    model = _model()
    _force_d(model, 10.0)
    assert model.world is not None
    calls: list[int] = []
    model.world.register_forward_hook(lambda *a: calls.append(1))
    x = _inputs(SMALL, 2)
    out = model(*x, mode="auto")
    assert len(calls) == SMALL.segments and bool(out.refined.all())
    torch.testing.assert_close(out.waypoints, model(*x, mode="thinking").waypoints)


def test_auto_refines_per_row(monkeypatch: pytest.MonkeyPatch) -> None:
    model = _model()
    assert model.switch is not None
    monkeypatch.setattr(model.switch, "forward", lambda z: torch.tensor([5.0, -5.0, 5.0]))
    x = _inputs(SMALL, 3)
    out = model(*x, mode="auto")
    think = model(*x, mode="thinking")
    assert out.refined.tolist() == [True, False, True]
    assert out.z_chain[0].shape[0] == 2  # only the refined rows went through W
    assert out.w_ref is not None and think.w_ref is not None
    torch.testing.assert_close(out.waypoints[[0, 2]], think.w_ref[[0, 2]], rtol=1e-5, atol=1e-5)
    torch.testing.assert_close(out.waypoints[1], out.w[1])


# --- ltf baseline and training ----------------------------------------------------------------


def test_ltf_has_encoder_and_policy_only() -> None:
    ltf = FutureX(SMALL, world_model=False)
    assert ltf.cfg.world_model is False
    assert ltf.world is None and ltf.summarizer is None and ltf.switch is None and ltf.traj_encoder is None
    assert set(parameter_breakdown(ltf)) == {"encoder", "policy", "total"}
    out = ltf(*_inputs(SMALL, 2), mode="instant")
    assert out.w.shape == (2, 8, 3) and out.d is None and out.w_ref is None
    with pytest.raises(ValueError, match="instant"):
        ltf(*_inputs(SMALL, 2), mode="thinking")


def test_training_step_reaches_every_component() -> None:
    torch.manual_seed(0)
    model = FutureX(SMALL).train()
    x = _inputs(SMALL, 4)
    with torch.no_grad():
        targets = [model.encode(*_inputs(SMALL, 4, seed=k + 1)) for k in range(SMALL.segments)]
    out = model(*x, mode="thinking")
    w_gt = out.w.detach() + 1.0
    total, parts = futurex_loss(out, w_gt, targets)
    total.backward()
    assert set(parts) >= {"traj", "lat", "auto", "total"}
    for name in ("encoder", "world", "traj_encoder", "switch"):
        grads = [p.grad for p in getattr(model, name).parameters()]
        assert any(g is not None and bool(g.abs().sum() > 0) for g in grads), name


def test_latent_loss_does_not_move_the_policy_head_when_plan_is_detached() -> None:
    model = _model()
    out = model(*_inputs(SMALL, 2), mode="thinking")
    sum(z.abs().mean() for z in out.z_chain).backward()
    assert all(p.grad is None or bool(p.grad.abs().sum() == 0) for p in model.policy.parameters())


# --- checkpoints -------------------------------------------------------------------------------


def test_checkpoint_round_trip_gives_identical_outputs(tmp_path: Path) -> None:
    model = _model(dataclasses.replace(SMALL, segments=4))
    path = tmp_path / "fx.pt"
    mpath = save_checkpoint(path, model, extra_manifest={"training_data": "unit-test"})
    assert mpath == tmp_path / "fx.json"
    assert all(isinstance(v, torch.Tensor) for v in torch.load(path, weights_only=True).values())
    manifest = json.loads(mpath.read_text())
    assert manifest["T"] == 8 and manifest["K"] == 4 and manifest["kind"] == "futurex"
    assert manifest["bev"]["channels"] == list(CHANNELS) and manifest["training_data"] == "unit-test"
    loaded, cfg, m2 = load_checkpoint(path)
    assert cfg == model.cfg and m2 == manifest and not loaded.training
    x = _inputs(cfg, 3)
    for mode in ("instant", "thinking", "auto"):
        a, b = model(*x, mode=mode), loaded(*x, mode=mode)
        assert torch.equal(a.waypoints, b.waypoints) and torch.equal(a.w, b.w), mode


def test_save_rejects_reserved_manifest_keys(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="K"):
        save_checkpoint(tmp_path / "x.pt", _model(), extra_manifest={"K": 4})


def _edit_manifest(path: Path, edit: dict[str, object]) -> None:
    mpath = manifest_path(path)
    m = json.loads(mpath.read_text())
    m["bev"].update(edit)
    mpath.write_text(json.dumps(m))


@pytest.mark.parametrize("edit, field", [
    ({"channels": [CHANNELS[1], CHANNELS[0], *CHANNELS[2:]]}, "channels"),
    ({"version": "bev-v0"}, "version"),
    ({"size_px": 96}, "size_px"),
])
def test_bev_manifest_mismatch_names_the_field(tmp_path: Path, edit: dict[str, object], field: str) -> None:
    path = tmp_path / "fx.pt"
    save_checkpoint(path, _model())
    _edit_manifest(path, edit)
    with pytest.raises(CheckpointError, match=f"'{field}'"):
        load_checkpoint(path)


def test_model_config_mismatch_names_the_field(tmp_path: Path) -> None:
    path = tmp_path / "fx.pt"
    save_checkpoint(path, _model())
    mpath = manifest_path(path)
    m = json.loads(mpath.read_text())
    m["K"] = 4
    mpath.write_text(json.dumps(m))
    with pytest.raises(CheckpointError, match="'K'"):
        load_checkpoint(path)


def test_missing_weights_tell_the_user_to_train(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match="futurex-sumo train"):
        FutureXPolicy(weights=str(tmp_path / "nope.pt"))
    with pytest.raises(FileNotFoundError, match="futurex-sumo train"):
        LTFPolicy(weights=str(tmp_path / "nope.pt"))


# --- policy ------------------------------------------------------------------------------------


def _obs(cfg: FutureXConfig, seed: int = 0, channels: tuple[str, ...] = CHANNELS) -> Observation:
    rng = np.random.default_rng(seed)
    bev = (rng.random((len(channels), cfg.bev_size, cfg.bev_size)) > 0.9).astype(np.uint8) * 255  # [C, H, W]
    route = np.stack([np.arange(60.0), np.zeros(60)], axis=1).astype(np.float32)  # [M, 2]
    return Observation(bev=bev, channels=channels, speed=5.0, target_point=np.array([20.0, 1.0], np.float32),
                       command=0, route_ahead=route, t=1.0)


@pytest.fixture
def ckpt(tmp_path: Path) -> Path:
    path = tmp_path / "futurex_k2.pt"
    save_checkpoint(path, _model(FutureXConfig()))
    return path


@pytest.mark.parametrize("mode", ["instant", "thinking", "auto"])
def test_futurex_policy_returns_a_valid_plan(ckpt: Path, mode: str) -> None:
    policy = FutureXPolicy(mode=mode, weights=str(ckpt), threads=1)
    assert torch.get_num_threads() == 1
    plan = policy.plan(_obs(FutureXConfig()))
    assert isinstance(plan, Plan) and plan.waypoints.shape == (8, 3) and plan.waypoints.dtype == np.float32
    assert plan.think_score is not None and 0.0 <= plan.think_score <= 1.0
    assert plan.initial_waypoints is not None and plan.initial_waypoints.shape == (8, 3)
    if mode == "instant":
        assert plan.mode == "instant"
        np.testing.assert_array_equal(plan.waypoints, plan.initial_waypoints)
    elif mode == "thinking":
        assert plan.mode == "thinking"
    else:
        assert plan.mode == ("thinking" if plan.think_score > 0.5 else "instant")


def test_policy_rejects_observation_with_other_channels(ckpt: Path) -> None:
    policy = FutureXPolicy(weights=str(ckpt))
    swapped = (CHANNELS[0], CHANNELS[1], CHANNELS[3], CHANNELS[2], *CHANNELS[4:])
    with pytest.raises(CheckpointError, match="'channels' differs at index 2"):
        policy.plan(_obs(FutureXConfig(), channels=swapped))
    small = _obs(SMALL)  # 64 × 64 BEV for a 128 × 128 model
    with pytest.raises(CheckpointError, match="'bev' has shape"):
        policy.plan(small)


def test_policy_k_and_kind_must_match_the_checkpoint(ckpt: Path, tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="'K'"):
        FutureXPolicy(weights=str(ckpt), k=4)
    with pytest.raises(ValueError, match="mode"):
        FutureXPolicy(mode="fast", weights=str(ckpt))
    with pytest.raises(CheckpointError, match="'kind'"):
        LTFPolicy(weights=str(ckpt))
    ltf_path = tmp_path / "ltf.pt"
    save_checkpoint(ltf_path, FutureX(SMALL, world_model=False))
    with pytest.raises(CheckpointError, match="'kind'"):
        FutureXPolicy(weights=str(ltf_path))


def test_ltf_policy_plans_instant(tmp_path: Path) -> None:
    path = tmp_path / "ltf.pt"
    save_checkpoint(path, FutureX(SMALL, world_model=False).eval())
    assert json.loads(manifest_path(path).read_text())["kind"] == "ltf"
    plan = LTFPolicy(weights=str(path)).plan(_obs(SMALL))
    assert plan.mode == "instant" and plan.think_score is None and plan.waypoints.shape == (8, 3)


@pytest.mark.parametrize(("policy", "k", "kind", "segments"), [("futurex", 2, "futurex", 2), ("futurex", 4, "futurex", 4),
                                                              ("ltf", 2, "ltf", None)])
def test_default_weights_are_bundled_and_fit_their_policy(policy: str, k: int, kind: str, segments: int | None) -> None:
    path = default_weights(policy, k)
    manifest = json.loads(manifest_path(path).read_text())
    assert path.is_file() and manifest["kind"] == kind
    if segments is not None:
        assert manifest["K"] == segments


def test_default_weights_of_k2_and_ltf_are_the_dagger_fine_tunes() -> None:
    """The defaults are the closed-loop best (README): two DAgger rounds on top of behaviour cloning; FutureX's
    with an instant head and every other parameter futurex_k2_dagger2's, so its Thinking and Auto are that model's."""
    assert default_weights("futurex", 2).stem == "futurex_k2_dagger2_instant"
    assert default_weights("ltf").stem == "ltf_dagger2"
    shipped, cfg, _ = load_checkpoint(default_weights("futurex", 2))
    base, _, _ = load_checkpoint(default_weights("futurex", 2).with_name("futurex_k2_dagger2.pt"))
    assert cfg.instant_head
    own = shipped.state_dict()
    assert all(torch.equal(own[k], v) for k, v in base.state_dict().items())
    with pytest.raises(ValueError, match="k=3"):
        default_weights("futurex", 3)


def test_patchify_stem_gives_the_token_grid_without_pooling() -> None:
    cfg = FutureXConfig(stem_kernel=4, stem_stride=4, enc_widths=(32, 64))
    model = FutureX(cfg).eval()
    bev = torch.zeros(1, cfg.bev_channels, cfg.bev_size, cfg.bev_size, dtype=torch.uint8)
    grid = model.encoder.cnn(bev.float())  # [1, C, G, G]: 128 px / 4 / 2 / 2 = 8
    assert tuple(grid.shape) == (1, cfg.token_dim, cfg.grid, cfg.grid)
    assert model.encoder.cnn[0].padding == (0, 0)


def test_default_stem_is_the_shipped_5x5_stride_2_layer() -> None:
    stem = FutureX(FutureXConfig()).encoder.cnn[0]
    assert (stem.kernel_size, stem.stride, stem.padding) == ((5, 5), (2, 2), (2, 2))


@pytest.mark.parametrize("kw", [{"stem_stride": 8, "stem_kernel": 4}, {"stem_kernel": 0},
                                {"stem_kernel": 4, "stem_stride": 4, "enc_widths": (32, 64, 64)}])
def test_bad_stem_config_is_refused(kw: dict[str, object]) -> None:
    with pytest.raises(ValueError, match="stem|grid"):
        FutureXConfig(**kw)  # type: ignore[arg-type]


def test_bench_times_the_checkpoints_architecture_and_refuses_a_wrong_k(tmp_path: Path) -> None:
    from policies.futurex.latency import _model
    from policies.futurex.policy import WEIGHTS_DIR

    k2 = WEIGHTS_DIR / "futurex_k2.pt"  # shipped, the 5 x 5 / 2 stem
    assert _model(2, k2).cfg.stem_stride == 2
    with pytest.raises(ValueError, match="K = 2, timed as K = 4"):
        _model(4, k2)
    with pytest.raises(FileNotFoundError, match="nope.pt"):
        _model(2, tmp_path / "nope.pt")
