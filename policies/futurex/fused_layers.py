"""Inference forwards of the pre-norm Transformer stacks, with the same parameters and math.

At batch 1 on one CPU core, ``nn.TransformerEncoderLayer``'s native fast path spends a sixth of
its time outside the matrix products (bias/rescale kernels, a separate softmax), and
``nn.TransformerDecoderLayer`` has no fast path at all. These functions run the same layers
(pre-norm, GELU, no dropout, no masks) through ``F.scaled_dot_product_attention``; the outputs
equal the modules' to float rounding (``tests/unit/test_fused_layers.py``). The state dict is
the modules', so checkpoints are unchanged. Used when the model is in eval mode; training keeps
the modules' own forward.
"""

from __future__ import annotations

import torch.nn.functional as F
from torch import Tensor, nn


def _check(layer: nn.TransformerEncoderLayer | nn.TransformerDecoderLayer) -> None:
    if not layer.norm_first or layer.activation is not F.gelu:
        raise ValueError("fused_layers: only pre-norm (norm_first=True) GELU layers are supported")


def _attention(mha: nn.MultiheadAttention, q_in: Tensor, kv_in: Tensor, self_attention: bool) -> Tensor:
    """Multi-head attention of q_in [B, Lq, C] over kv_in [B, Lk, C] -> [B, Lq, C]."""
    b, lq, c = q_in.shape
    h = mha.num_heads
    w, bias = mha.in_proj_weight, mha.in_proj_bias  # [3C, C], [3C]
    if self_attention:
        q, k, v = F.linear(q_in, w, bias).view(b, lq, 3, h, c // h).permute(2, 0, 3, 1, 4)  # 3 × [B, H, Lq, C/H]
    else:
        q = F.linear(q_in, w[:c], bias[:c]).view(b, lq, h, c // h).transpose(1, 2)  # [B, H, Lq, C/H]
        lk = kv_in.shape[1]
        k, v = F.linear(kv_in, w[c:], bias[c:]).view(b, lk, 2, h, c // h).permute(2, 0, 3, 1, 4)  # [B, H, Lk, C/H]
    o = F.scaled_dot_product_attention(q, k, v).transpose(1, 2).reshape(b, lq, c)  # [B, Lq, C]
    return F.linear(o, mha.out_proj.weight, mha.out_proj.bias)


def _norm(ln: nn.Module, x: Tensor) -> Tensor:
    assert isinstance(ln, nn.LayerNorm)
    return F.layer_norm(x, ln.normalized_shape, ln.weight, ln.bias, ln.eps)


def _feed_forward(layer: nn.TransformerEncoderLayer | nn.TransformerDecoderLayer, x: Tensor) -> Tensor:
    return layer.linear2(F.gelu(layer.linear1(x)))


def encoder_forward(encoder: nn.TransformerEncoder, x: Tensor) -> Tensor:
    """``encoder(x)`` for x [B, L, C], pre-norm layers then the final norm."""
    for layer in encoder.layers:
        _check(layer)
        x = x + _attention(layer.self_attn, h := _norm(layer.norm1, x), h, self_attention=True)
        x = x + _feed_forward(layer, _norm(layer.norm2, x))
    return _norm(encoder.norm, x) if encoder.norm is not None else x


def decoder_forward(decoder: nn.TransformerDecoder, q: Tensor, memory: Tensor) -> Tensor:
    """``decoder(q, memory)`` for queries q [B, Lq, C] over memory [B, Lm, C] (no masks)."""
    x = q
    for layer in decoder.layers:
        _check(layer)
        x = x + _attention(layer.self_attn, h := _norm(layer.norm1, x), h, self_attention=True)
        x = x + _attention(layer.multihead_attn, _norm(layer.norm2, x), memory, self_attention=False)
        x = x + _feed_forward(layer, _norm(layer.norm3, x))
    return _norm(decoder.norm, x) if decoder.norm is not None else x
