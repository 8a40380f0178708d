"""Inference forwards of the pre-norm Transformer stacks, with the same parameters and math.

At batch 1 on one CPU core, ``nn.TransformerEncoderLayer``'s native fast path spends a sixth of
its time outside the matrix products (bias/rescale kernels, a separate softmax), and
``nn.TransformerDecoderLayer`` has no fast path at all. These functions run the same layers
(pre-norm, GELU, no dropout, no masks) through ``F.scaled_dot_product_attention``; the outputs
equal the modules' to float rounding (``tests/unit/test_fused_layers.py``). The state dict is
the modules', so checkpoints are unchanged. Used when the model is in eval mode; training keeps
the modules' own forward. Cross-attention of few queries over many tokens (the policy head, the
summarizer) runs ``query_side_attention``, which never projects the many tokens.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import Tensor, nn


def _check(layer: nn.TransformerEncoderLayer | nn.TransformerDecoderLayer) -> None:
    if not layer.norm_first or layer.activation is not F.gelu:
        raise ValueError("fused_layers: only pre-norm (norm_first=True) GELU layers are supported")


def _self_attention(mha: nn.MultiheadAttention, x: Tensor) -> Tensor:
    """Multi-head self-attention of x [B, L, C] -> [B, L, C]."""
    b, n, c = x.shape
    h = mha.num_heads
    qkv = F.linear(x, mha.in_proj_weight, mha.in_proj_bias)  # [B, L, 3C]
    q, k, v = qkv.view(b, n, 3, h, c // h).permute(2, 0, 3, 1, 4)  # 3 × [B, H, L, C/H]
    o = F.scaled_dot_product_attention(q, k, v).transpose(1, 2).reshape(b, n, c)  # [B, L, C]
    return F.linear(o, mha.out_proj.weight, mha.out_proj.bias)


def query_side_attention(mha: nn.MultiheadAttention, q_in: Tensor, kv_in: Tensor) -> Tensor:
    """``mha(q_in, kv_in, kv_in)`` for few queries q_in [B, Lq, C] over many tokens kv_in [B, Lk, C].

    The key and value projections are moved to the query side, so the Lk tokens are never
    projected: per head h, q_h · (W_k,h x + b_k,h) = (q_h W_k,h) · x + q_h · b_k,h, whose last
    term is the same for every token and cancels in the softmax, and Σ_j p_j (W_v,h x_j + b_v,h)
    = W_v,h (Σ_j p_j x_j) + b_v,h because the p_j sum to 1. Cheaper when H · Lq < Lk (the
    policy head: 4 · 8 queries over 65 tokens; the summarizer: over (K + 1) · 65).
    """
    b, lq, c = q_in.shape
    h = mha.num_heads
    d = c // h
    w, bias = mha.in_proj_weight, mha.in_proj_bias  # [3C, C], [3C]
    q = F.linear(q_in, w[:c], bias[:c]).view(b, lq, h, d).transpose(1, 2)  # [B, H, Lq, d]
    qk = torch.matmul(q * d**-0.5, w[c:2 * c].view(h, d, c))  # [B, H, Lq, C] = q_h W_k,h / √d
    p = torch.matmul(qk.reshape(b, h * lq, c), kv_in.transpose(1, 2)).softmax(dim=-1)  # [B, H·Lq, Lk]
    pm = torch.matmul(p, kv_in).view(b, h, lq, c)  # [B, H, Lq, C] = Σ_j p_j x_j
    o = torch.matmul(pm, w[2 * c:].view(h, d, c).transpose(1, 2)) + bias[2 * c:].view(h, 1, d)  # [B, H, Lq, d]
    return F.linear(o.transpose(1, 2).reshape(b, lq, c), mha.out_proj.weight, mha.out_proj.bias)  # [B, Lq, C]


def _norm(ln: nn.Module, x: Tensor) -> Tensor:
    assert isinstance(ln, nn.LayerNorm)
    return F.layer_norm(x, ln.normalized_shape, ln.weight, ln.bias, ln.eps)


def _feed_forward(layer: nn.TransformerEncoderLayer | nn.TransformerDecoderLayer, x: Tensor) -> Tensor:
    return layer.linear2(F.gelu(layer.linear1(x)))


def encoder_forward(encoder: nn.TransformerEncoder, x: Tensor) -> Tensor:
    """``encoder(x)`` for x [B, L, C], pre-norm layers then the final norm."""
    for layer in encoder.layers:
        _check(layer)
        x = x + _self_attention(layer.self_attn, _norm(layer.norm1, x))
        x = x + _feed_forward(layer, _norm(layer.norm2, x))
    return _norm(encoder.norm, x) if encoder.norm is not None else x


def decoder_forward(decoder: nn.TransformerDecoder, q: Tensor, memory: Tensor) -> Tensor:
    """``decoder(q, memory)`` for queries q [B, Lq, C] over memory [B, Lm, C] (no masks)."""
    x = q
    for layer in decoder.layers:
        _check(layer)
        x = x + _self_attention(layer.self_attn, _norm(layer.norm1, x))
        x = x + query_side_attention(layer.multihead_attn, _norm(layer.norm2, x), memory)
        x = x + _feed_forward(layer, _norm(layer.norm3, x))
    return _norm(decoder.norm, x) if decoder.norm is not None else x
