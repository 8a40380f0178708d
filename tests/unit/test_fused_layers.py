"""The fused inference forwards equal nn.Transformer*'s own, so shipped checkpoints drive the same."""

import numpy as np
import pytest
import torch
from torch import nn

from policies.futurex.fused_layers import decoder_forward, encoder_forward, query_side_attention
from policies.futurex.model import FutureX, FutureXConfig


def _layers(seed: int) -> tuple[nn.TransformerEncoder, nn.TransformerDecoder]:
    torch.manual_seed(seed)
    enc = nn.TransformerEncoder(nn.TransformerEncoderLayer(32, 4, 64, 0.0, activation="gelu", batch_first=True,
                                                           norm_first=True), 2, norm=nn.LayerNorm(32),
                                enable_nested_tensor=False).eval()
    dec = nn.TransformerDecoder(nn.TransformerDecoderLayer(32, 4, 64, 0.0, activation="gelu", batch_first=True,
                                                           norm_first=True), 2, norm=nn.LayerNorm(32)).eval()
    for p in [*enc.parameters(), *dec.parameters()]:  # away from the LayerNorm's (1, 0) init
        p.data += 0.1 * torch.randn_like(p)
    return enc, dec


@pytest.mark.parametrize("batch", [1, 3])
def test_fused_encoder_equals_module(batch: int) -> None:
    enc, _ = _layers(0)
    x = torch.randn(batch, 11, 32)
    with torch.inference_mode():
        torch.testing.assert_close(encoder_forward(enc, x), enc(x), atol=1e-5, rtol=1e-5)


@pytest.mark.parametrize("batch", [1, 3])
def test_fused_decoder_equals_module(batch: int) -> None:
    _, dec = _layers(1)
    q, memory = torch.randn(batch, 5, 32), torch.randn(batch, 17, 32)
    with torch.inference_mode():
        torch.testing.assert_close(decoder_forward(dec, q, memory), dec(q, memory), atol=1e-5, rtol=1e-5)


@pytest.mark.parametrize("batch", [1, 3])
def test_query_side_attention_equals_multihead_attention(batch: int) -> None:
    """Key/value projections moved to the query side (b_k cancels in the softmax) change nothing."""
    torch.manual_seed(3)
    mha = nn.MultiheadAttention(32, 4, batch_first=True).eval()
    for p in mha.parameters():  # non-zero biases, so the b_k / b_v algebra is exercised
        p.data += 0.2 * torch.randn_like(p)
    q, kv = torch.randn(batch, 5, 32), torch.randn(batch, 23, 32)
    with torch.inference_mode():
        ref, _ = mha(q, kv, kv, need_weights=False)
        torch.testing.assert_close(query_side_attention(mha, q, kv), ref, atol=1e-5, rtol=1e-5)


def test_fused_encoder_rejects_post_norm_layer() -> None:
    enc = nn.TransformerEncoder(nn.TransformerEncoderLayer(32, 4, 64, 0.0, batch_first=True), 1,
                                enable_nested_tensor=False)
    with pytest.raises(ValueError, match="pre-norm"):
        encoder_forward(enc, torch.randn(1, 3, 32))


def test_eval_forward_equals_train_forward_of_futurex() -> None:
    """eval() switches FutureX to the fused layers; its waypoints match the modules' (dropout 0)."""
    torch.manual_seed(2)
    model = FutureX(FutureXConfig(segments=2))
    bev = (torch.rand(2, 14, 128, 128) > 0.9).to(torch.uint8) * 255
    x = (bev, torch.tensor([5.0, 2.0]), torch.tensor([[20.0, 1.0], [10.0, -3.0]]), torch.tensor([0, 2]))
    with torch.no_grad():
        ref = model.train()(*x, mode="thinking")
        out = model.eval()(*x, mode="thinking")
    torch.testing.assert_close(out.w, ref.w, atol=1e-5, rtol=1e-4)
    assert out.w_ref is not None and ref.w_ref is not None
    torch.testing.assert_close(out.w_ref, ref.w_ref, atol=1e-5, rtol=1e-4)


def test_channels_last_bev_gives_the_encoders_layout_and_the_same_plans_to_the_last_bit() -> None:
    from policies.futurex.policy import channels_last_bev

    g = torch.Generator().manual_seed(3)
    bev = ((torch.rand(14, 128, 128, generator=g) > 0.9).to(torch.uint8) * 255).numpy()  # [C, H, W]
    fast = channels_last_bev(bev)
    plain = torch.tensor(bev)[None].contiguous(memory_format=torch.channels_last)
    assert torch.equal(fast, plain) and fast.stride() == plain.stride()
    for cfg in (FutureXConfig(), FutureXConfig(stem_kernel=4, stem_stride=4, enc_widths=(32, 64))):
        model = FutureX(cfg).eval()
        args = (torch.tensor([5.0]), torch.tensor([[20.0, 1.0]]), torch.tensor([0]))
        with torch.inference_mode():
            a = model(torch.tensor(bev)[None], *args, mode="thinking")
            b = model(fast, *args, mode="thinking")
        assert torch.equal(a.waypoints, b.waypoints) and torch.equal(a.z0, b.z0)
    assert channels_last_bev(np.full((1, 4, 5), 7, np.uint8)).shape == (1, 1, 4, 5)  # one channel too
