"""FutureX losses (SPEC §10) on tiny tensors whose values are worked out by hand in the comments."""

from __future__ import annotations

import math

import pytest
import torch

from policies.futurex.losses import (
    ALPHA,
    EPS,
    LAMBDA_AUTO,
    LAMBDA_LAT,
    auto_loss,
    futurex_loss,
    improvement_ratio,
    latent_loss,
    ltf_loss,
    think_flag,
    traj_l1,
    traj_loss,
    wrap_angle,
)
from policies.futurex.model import FutureXOutput


def test_spec_constants() -> None:
    assert ALPHA == 0.25 and EPS == 1e-6 and LAMBDA_LAT == 0.1 and LAMBDA_AUTO == 0.1


def test_traj_l1_is_mean_over_t_and_the_three_dims() -> None:
    w = torch.zeros(1, 2, 3)  # [B=1, T=2, 3]
    w_gt = torch.tensor([[[0.6, 0.0, 0.0], [0.0, 0.6, 0.0]]])
    # |diff| sums to 1.2 over 2 × 3 = 6 entries -> 0.2
    assert traj_l1(w, w_gt).tolist() == pytest.approx([0.2])


def test_traj_l1_wraps_heading_differences() -> None:
    w = torch.tensor([[[0.0, 0.0, 3.1]]])  # [1, 1, 3]
    w_gt = torch.tensor([[[0.0, 0.0, -3.1]]])
    # raw difference 6.2 rad wraps to 6.2 − 2π = −0.08319 rad; mean over 3 entries -> 0.02773
    assert traj_l1(w, w_gt).item() == pytest.approx((2 * math.pi - 6.2) / 3, abs=1e-6)


def test_wrap_angle_range_is_half_open() -> None:
    a = torch.tensor([math.pi, -math.pi, 0.5, 2 * math.pi + 0.5, -0.5 - 4 * math.pi])
    out = wrap_angle(a)
    assert out.tolist() == pytest.approx([-math.pi, -math.pi, 0.5, 0.5, -0.5], abs=1e-5)
    assert bool((out >= -math.pi).all()) and bool((out < math.pi).all())


def test_traj_l1_rejects_wrong_shapes() -> None:
    with pytest.raises(ValueError, match="T, 3"):
        traj_l1(torch.zeros(1, 8, 2), torch.zeros(1, 8, 2))


def test_ratio_flag_and_traj_loss_by_hand() -> None:
    e_init = torch.tensor([0.4, 0.4, 0.4, 0.0])
    e_ref = torch.tensor([0.2, 0.36, 0.3, 0.0])
    r = improvement_ratio(e_init, e_ref)
    # 0.2 / 0.400001 = 0.4999988; 0.04 / 0.400001 = 0.1; 0.1 / 0.400001 = 0.2499994 (just below α
    # because of ε: the flag is strict, r > α); 0 / 1e-6 = 0 (no NaN for a perfect plan)
    assert r.tolist() == pytest.approx([0.2 / 0.400001, 0.04 / 0.400001, 0.1 / 0.400001, 0.0], rel=1e-5)
    g = think_flag(r)
    assert g.tolist() == [1.0, 0.0, 0.0, 0.0]
    # rows: g=1 -> e_ref 0.2; g=0 -> e_init 0.4, 0.4, 0.0; mean = 1.0 / 4 = 0.25
    assert traj_loss(e_init, e_ref, g).item() == pytest.approx(0.25)


def test_single_row_cases_from_the_spec() -> None:
    # e_init 0.4, e_ref 0.2 -> r ≈ 0.5 -> g = 1 -> L_traj = e_ref = 0.2
    e_i, e_r = torch.tensor([0.4]), torch.tensor([0.2])
    assert traj_loss(e_i, e_r, think_flag(improvement_ratio(e_i, e_r))).item() == pytest.approx(0.2)
    # e_init 0.4, e_ref 0.36 -> r = 0.1 -> g = 0 -> L_traj = e_init = 0.4
    e_r = torch.tensor([0.36])
    assert traj_loss(e_i, e_r, think_flag(improvement_ratio(e_i, e_r))).item() == pytest.approx(0.4)


def test_flag_carries_no_gradient_and_traj_loss_routes_it() -> None:
    e_init = torch.tensor([0.4, 0.4], requires_grad=True)
    e_ref = torch.tensor([0.2, 0.36], requires_grad=True)
    g = think_flag(improvement_ratio(e_init, e_ref))
    assert not g.requires_grad
    traj_loss(e_init, e_ref, g).backward()
    # row 0 (g=1) trains e_ref only, row 1 (g=0) e_init only; each with weight 1/B = 0.5
    assert e_init.grad is not None and e_ref.grad is not None
    assert e_init.grad.tolist() == pytest.approx([0.0, 0.5])
    assert e_ref.grad.tolist() == pytest.approx([0.5, 0.0])


def test_latent_loss_averages_steps_and_detaches_targets() -> None:
    z1 = torch.full((2, 3, 4), 0.5, requires_grad=True)  # [B, L, C]
    z2 = torch.full((2, 3, 4), 1.5, requires_grad=True)
    t1 = torch.zeros(2, 3, 4, requires_grad=True)
    t2 = torch.zeros(2, 3, 4, requires_grad=True)
    loss = latent_loss([z1, z2], [t1, t2])
    # step 1: mean |0.5 − 0| = 0.5; step 2: 1.5; (1/K) Σ = (0.5 + 1.5) / 2 = 1.0
    assert loss.item() == pytest.approx(1.0)
    loss.backward()
    assert t1.grad is None and t2.grad is None  # targets detached
    assert z1.grad is not None and torch.allclose(z1.grad, torch.full_like(z1, 1.0 / (2 * 24)))


def test_latent_loss_rejects_mismatched_steps() -> None:
    with pytest.raises(ValueError, match="targets"):
        latent_loss([torch.zeros(1, 2, 3)], [])
    with pytest.raises(ValueError, match="step 1"):
        latent_loss([torch.zeros(1, 2, 3)], [torch.zeros(1, 2, 4)])


def test_auto_loss_bce_by_hand() -> None:
    # logit 0 -> d = 0.5 -> BCE = ln 2 whatever g
    assert auto_loss(torch.tensor([0.0]), torch.tensor([1.0])).item() == pytest.approx(math.log(2))
    # logit ln 3 -> d = 0.75; g = 1: −ln 0.75 = 0.287682; g = 0: −ln 0.25 = 1.386294; mean 0.836988
    d_logit = torch.full((2,), math.log(3.0))
    assert auto_loss(d_logit, torch.tensor([1.0, 0.0])).item() == pytest.approx(
        (-math.log(0.75) - math.log(0.25)) / 2, rel=1e-6)


def _hand_output() -> tuple[FutureXOutput, torch.Tensor, list[torch.Tensor]]:
    """B = 2, T = 2, K = 2, L = 3, C = 4; every number below is checked in the test."""
    w = torch.zeros(2, 2, 3, requires_grad=True)  # [B, T, 3]
    w_gt = torch.zeros(2, 2, 3)
    w_gt[:, :, 0] = 1.2  # e_init = |1.2| · 2 / 6 = 0.4 for both rows
    w_ref = torch.zeros(2, 2, 3)
    w_ref[0, :, 0] = 0.6  # e_ref row 0 = 0.6 · 2 / 6 = 0.2 -> r ≈ 0.5 -> g = 1
    w_ref[1, :, 0] = 0.12  # e_ref row 1 = 1.08 · 2 / 6 = 0.36 -> r = 0.1 -> g = 0
    w_ref.requires_grad_(True)
    z_chain = [torch.full((2, 3, 4), 0.5, requires_grad=True) for _ in range(2)]  # |0.5 − 0| -> L_lat = 0.5
    d_logit = torch.full((2,), math.log(3.0), requires_grad=True)  # d = 0.75
    out = FutureXOutput(w=w, waypoints=w_ref, refined=torch.ones(2, dtype=torch.bool), z0=torch.zeros(2, 3, 4),
                        w_ref=w_ref, z_chain=z_chain, d_logit=d_logit, d=torch.sigmoid(d_logit))
    return out, w_gt, [torch.zeros(2, 3, 4), torch.zeros(2, 3, 4)]


def test_futurex_loss_total_by_hand() -> None:
    out, w_gt, targets = _hand_output()
    total, parts = futurex_loss(out, w_gt, targets)
    # L_traj = (0.2 + 0.4) / 2 = 0.3; L_lat = 0.5; L_auto = (−ln 0.75 − ln 0.25) / 2 = 0.836988
    l_auto = (-math.log(0.75) - math.log(0.25)) / 2
    assert parts["traj"] == pytest.approx(0.3, rel=1e-5)
    assert parts["lat"] == pytest.approx(0.5)
    assert parts["auto"] == pytest.approx(l_auto, rel=1e-6)
    assert parts["think_ratio"] == pytest.approx(0.5)
    assert parts["e_init"] == pytest.approx(0.4) and parts["e_ref"] == pytest.approx(0.28)
    # total = 0.3 + 0.1 · 0.5 + 0.1 · 0.836988 = 0.433699
    assert total.item() == pytest.approx(0.3 + 0.05 + 0.1 * l_auto, rel=1e-5)
    assert parts["total"] == pytest.approx(total.item())
    total.backward()
    # ∂total/∂d_logit_i = λ2 · (d − g_i) / B: (0.75 − 1) · 0.05 = −0.0125, 0.75 · 0.05 = 0.0375
    assert out.d_logit is not None and out.d_logit.grad is not None
    assert out.d_logit.grad.tolist() == pytest.approx([-0.0125, 0.0375], rel=1e-5)


def test_futurex_loss_lambda_weighting() -> None:
    out, w_gt, targets = _hand_output()
    total, _ = futurex_loss(out, w_gt, targets, lambda_lat=1.0, lambda_auto=0.0)
    assert total.item() == pytest.approx(0.3 + 0.5, rel=1e-5)  # L_traj + 1 · L_lat + 0 · L_auto
    total, _ = futurex_loss(out, w_gt, targets, lambda_lat=0.0, lambda_auto=2.0)
    assert total.item() == pytest.approx(0.3 + 2.0 * (-math.log(0.75) - math.log(0.25)) / 2, rel=1e-5)


def test_ref_weight_min_is_off_by_default_and_blends_when_set() -> None:
    e_init, e_ref, g = torch.tensor([0.4, 0.4]), torch.tensor([0.2, 0.36]), torch.tensor([1.0, 0.0])
    assert traj_loss(e_init, e_ref, g).item() == pytest.approx(0.3)  # SPEC: (0.2 + 0.4) / 2
    # a = max(g, 0.5) = [1, 0.5]: row 0 -> 0.2; row 1 -> 0.5 · 0.36 + 0.5 · 0.4 = 0.38; mean 0.29
    assert traj_loss(e_init, e_ref, g, ref_weight_min=0.5).item() == pytest.approx(0.29)
    out, w_gt, targets = _hand_output()
    _, parts = futurex_loss(out, w_gt, targets, ref_weight_min=0.5)
    assert parts["traj"] == pytest.approx(0.29, rel=1e-5) and parts["think_ratio"] == pytest.approx(0.5)
    with pytest.raises(ValueError, match="ref_weight_min"):
        traj_loss(e_init, e_ref, g, ref_weight_min=1.5)


def test_futurex_loss_needs_a_thinking_pass() -> None:
    out, w_gt, targets = _hand_output()
    instant = FutureXOutput(w=out.w, waypoints=out.w, refined=torch.zeros(2, dtype=torch.bool), z0=out.z0,
                            d_logit=out.d_logit, d=out.d)
    with pytest.raises(ValueError, match="thinking"):
        futurex_loss(instant, w_gt, targets)


def test_ltf_loss_is_mean_initial_error() -> None:
    out, w_gt, _ = _hand_output()
    total, parts = ltf_loss(out, w_gt)
    assert total.item() == pytest.approx(0.4) and parts["traj"] == pytest.approx(0.4)  # e_init of both rows


def test_decoupled_refinement_gives_the_policy_head_no_gradient_from_e_ref() -> None:
    import policies.futurex.losses as L
    from policies.futurex.model import FutureXOutput

    w = torch.zeros(2, 8, 3, requires_grad=True)  # π's plan
    offsets = torch.full((2, 8, 3), 0.5, requires_grad=True)  # S's output
    w_gt = torch.ones(2, 8, 3)
    z = [torch.zeros(2, 3, 4, requires_grad=True)]
    out = FutureXOutput(w=w, waypoints=w + offsets, refined=torch.ones(2, dtype=torch.bool), z0=z[0],
                        w_ref=w + offsets, z_chain=z, d_logit=torch.zeros(2))
    loss, _ = L.futurex_loss(out, w_gt, [torch.zeros(2, 3, 4)], decouple_refine=True, lambda_lat=0.0,
                             lambda_auto=0.0, alpha=-1.0)  # alpha -1: every row g = 1
    loss.backward()
    assert w.grad is not None and offsets.grad is not None
    # d/dw of mean(e_init) only: every entry |0 - 1| -> sign -1 / (B·T·3); the g·e_ref term adds nothing to w
    assert torch.allclose(w.grad, torch.full_like(w, -1.0 / (2 * 8 * 3)))
    assert torch.allclose(offsets.grad, torch.full_like(offsets, -1.0 / (2 * 8 * 3)))


def test_scale_free_latent_loss_scores_the_target_mean_one() -> None:
    import policies.futurex.losses as L

    g = torch.Generator().manual_seed(0)
    t = torch.randn(512, 5, 6, generator=g) * 3.0 + 1.0  # [B, L, C] targets of any scale
    stats = L.LatentStats(1)
    var = stats.update([t])
    mean = t.mean(0, keepdim=True).expand_as(t)
    assert abs(float(L.latent_nmse([mean], [t], var)) - 1.0) < 1e-4
    assert float(L.latent_nmse([t], [t], var)) == 0.0


def test_pose_weights_are_scaled_to_mean_one_and_checked() -> None:
    import policies.futurex.losses as L

    w = L.pose_weight_tensor((4, 4, 2, 2, 1, 1, 1, 1), 8)
    assert w is not None and abs(float(w.mean()) - 1.0) < 1e-6 and float(w[0]) / float(w[-1]) == 4.0
    assert L.pose_weight_tensor((), 8) is None
    with pytest.raises(ValueError, match="8 non-negative"):
        L.pose_weight_tensor((1, 2), 8)
