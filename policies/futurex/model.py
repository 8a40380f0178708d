"""FutureX (paper §4, Algorithm 1; SPEC §10): scene encoder f, policy π, trajectory encoder
E_traj, latent world model W, summarizer S and auto-think switch G, plus the ``ltf`` baseline
(the same f and π, nothing else).

Shapes: B batch, C_in = 14 BEV channels, H = W = ``bev_size`` px, L = grid² + 1 tokens (an
8 × 8 grid of BEV tokens, then one state token), C = ``token_dim``, T waypoints at 0.5 s,
K segments of N = T / K waypoints. Waypoints are (x forward [m], y left [m], heading [rad])
in the ego frame at planning time, as harness.Plan.

Forward passes (``FutureX.forward(..., mode)``):

- ``instant``: z = f(x), w = π(z), d = G(z). Nothing else runs.
- ``thinking``: also z^(k) = W(z^(k−1), E_traj(w^(k))) for k = 1..K, then
  w_ref = w + S([z^(0) … z^(K)], w).
- ``auto``: like instant, then W and S run on the rows with d > 0.5 only; a batch where no
  row has d > 0.5 (e.g. batch 1, an easy scene) never calls W or S.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from policies.futurex.fused_layers import decoder_forward, encoder_forward, query_side_attention

MODES = ("instant", "thinking", "auto")
THINK_THRESHOLD = 0.5  # auto mode refines where d > this (SPEC §10)
N_COMMANDS = 4  # 0 lane-follow, 1 left, 2 right, 3 straight (harness.Observation.command)


@dataclass(frozen=True)
class FutureXConfig:
    """Architecture of FutureX / LTF; saved as JSON beside every checkpoint."""

    bev_channels: int = 14  # C_in, len(harness.sense.bev.CHANNELS)
    bev_size: int = 128  # [px] H = W of the BEV
    token_dim: int = 128  # C, width of every latent token
    grid: int = 8  # BEV tokens per side (grid² of the L tokens)
    enc_widths: tuple[int, ...] = (16, 32, 64)  # conv widths of the stages before the last (→ C); the first is the stem
    stem_kernel: int = 5  # [px] kernel of the stem conv (the first stage), padding (kernel − stride + 1) // 2
    stem_stride: int = 2  # [px] its stride; every later stage is a 3 × 3 stride-2 conv
    n_encoder_layers: int = 1  # Transformer layers mixing the L tokens inside f
    horizon: int = 8  # T waypoints at 0.5 s
    segments: int = 2  # K CoT segments (N = T / K waypoints each); 2 or 4
    n_world_layers: int = 2  # Transformer layers of W
    n_summary_layers: int = 1  # Transformer decoder layers of S
    n_heads: int = 4  # attention heads everywhere
    ff_mult: int = 2  # feed-forward width = ff_mult · C
    dropout: float = 0.0  # in every Transformer layer
    speed_scale: float = 10.0  # [m/s] speed input is divided by this
    target_scale: float = 50.0  # [m] target-point input is divided by this
    step_scale: float = 2.0  # [m] unit of π's per-step (x, y) displacement outputs
    heading_step_scale: float = 0.1  # [rad] unit of π's per-step heading change outputs
    traj_scale: float = 20.0  # [m] waypoint (x, y) are divided by this when fed to E_traj / S
    offset_scale: float = 1.0  # [m] unit of S's (x, y) offset outputs
    heading_offset_scale: float = 0.1  # [rad] unit of S's heading offset outputs
    world_model: bool = True  # False: the ltf baseline (f and π only: no E_traj, W, S, G)
    detach_plan: bool = True  # feed w.detach() to E_traj / S, so L_lat does not move π (w_ref = w + offsets keeps π's gradient)
    instant_head: bool = False  # FutureX only: mode "instant" plans with its own head π_I (trained on the frozen f by
    #                             the instant stage, policies/futurex/instant_stage.py); Thinking and Auto keep π's draft

    def __post_init__(self) -> None:
        object.__setattr__(self, "enc_widths", tuple(int(c) for c in self.enc_widths))
        if self.segments not in (2, 4):
            raise ValueError(f"FutureXConfig.segments (K) must be 2 or 4, got {self.segments}")
        if self.horizon % self.segments:
            raise ValueError(f"FutureXConfig.segments (K = {self.segments}) must divide horizon (T = {self.horizon})")
        if self.token_dim % self.n_heads:
            raise ValueError(f"FutureXConfig.n_heads ({self.n_heads}) must divide token_dim ({self.token_dim})")
        for name in ("bev_channels", "bev_size", "token_dim", "grid", "horizon", "n_heads", "ff_mult"):
            if getattr(self, name) <= 0:
                raise ValueError(f"FutureXConfig.{name} must be > 0, got {getattr(self, name)}")
        if not self.enc_widths or min(self.enc_widths) <= 0:
            raise ValueError(f"FutureXConfig.enc_widths must be positive widths, got {self.enc_widths}")
        if self.stem_kernel < 1 or self.stem_stride < 1 or self.stem_stride > self.stem_kernel:
            raise ValueError(f"FutureXConfig: stem_kernel {self.stem_kernel} / stem_stride {self.stem_stride} must be "
                             "positive with stride <= kernel")
        if (self.bev_size // self.stem_stride) >> len(self.enc_widths) < self.grid:
            raise ValueError(f"FutureXConfig: bev_size {self.bev_size} px through the stem (stride {self.stem_stride}) "
                             f"and {len(self.enc_widths)} stride-2 stages is smaller than grid {self.grid}")
        if not 0.0 <= self.dropout < 1.0:
            raise ValueError(f"FutureXConfig.dropout must be in [0, 1), got {self.dropout}")

    @property
    def seg_len(self) -> int:
        """N = T / K waypoints per segment."""
        return self.horizon // self.segments

    @property
    def n_tokens(self) -> int:
        """L = grid² BEV tokens + 1 state token."""
        return self.grid * self.grid + 1

    def to_dict(self) -> dict[str, Any]:
        """JSON-friendly fields."""
        d = dataclasses.asdict(self)
        d["enc_widths"] = list(self.enc_widths)
        return d

    @staticmethod
    def from_dict(d: Mapping[str, Any]) -> FutureXConfig:
        """Inverse of to_dict; unknown keys are an error naming them."""
        known = {f.name for f in dataclasses.fields(FutureXConfig)}
        unknown = sorted(set(d) - known)
        if unknown:
            raise ValueError(f"FutureXConfig: unknown field(s) {unknown}")
        kw = dict(d)
        if "enc_widths" in kw:
            kw["enc_widths"] = tuple(kw["enc_widths"])
        return FutureXConfig(**kw)


@dataclass
class FutureXOutput:
    """What one forward pass returns (tensors keep their graph in training)."""

    w: Tensor  # [B, T, 3] initial trajectory π(z); mode "instant" of a model with an instant head: π_I(z)
    waypoints: Tensor  # [B, T, 3] the mode's answer: w (instant), w_ref (thinking), per row (auto)
    refined: Tensor  # bool [B] rows whose waypoints are w_ref
    z0: Tensor  # [B, L, C] scene latent z^(0) = f(x)
    w_ref: Tensor | None = None  # [B, T, 3] w + S(Z_CoT, w); None in instant; auto: rows not refined hold w
    z_chain: list[Tensor] = field(default_factory=list)  # K × [B', L, C] z^(1..K); auto: refined rows only (B' ≤ B)
    d_logit: Tensor | None = None  # [B] G's logit (None for ltf)
    d: Tensor | None = None  # [B] sigmoid(d_logit) in [0, 1] (None for ltf)


def _layer(cfg: FutureXConfig) -> nn.TransformerEncoderLayer:
    return nn.TransformerEncoderLayer(cfg.token_dim, cfg.n_heads, cfg.ff_mult * cfg.token_dim, cfg.dropout,
                                      activation="gelu", batch_first=True, norm_first=True)


def _encoder(cfg: FutureXConfig, n_layers: int) -> nn.TransformerEncoder:
    return nn.TransformerEncoder(_layer(cfg), n_layers, norm=nn.LayerNorm(cfg.token_dim), enable_nested_tensor=False)


class SceneEncoder(nn.Module):
    """f: (BEV uint8 [B, C_in, H, W], speed [B], target point [B, 2], command [B]) -> z [B, L, C]."""

    def __init__(self, cfg: FutureXConfig) -> None:
        super().__init__()
        self.cfg = cfg
        widths = (cfg.bev_channels, *cfg.enc_widths, cfg.token_dim)
        convs: list[nn.Module] = []
        for i, (cin, cout) in enumerate(zip(widths[:-1], widths[1:])):
            if i == 0:  # the stem; the default 5 × 5 / 2 / padding 2 is the shipped checkpoints' layer
                pad = (cfg.stem_kernel - cfg.stem_stride + 1) // 2
                convs.append(nn.Conv2d(cin, cout, cfg.stem_kernel, stride=cfg.stem_stride, padding=pad))
            else:
                convs.append(nn.Conv2d(cin, cout, 3, stride=2, padding=1))
            if i < len(widths) - 2:
                convs.append(nn.ReLU(inplace=True))
        self.cnn = nn.Sequential(*convs)  # [B, C_in, H, W] -> [B, C, H/2^S, W/2^S]; cnn[0] sees bev / 255
        self.pool = nn.AdaptiveAvgPool2d(cfg.grid)  # identity when H/2^S == grid (128 px, 4 stages)
        self.pos = nn.Parameter(torch.zeros(1, cfg.grid * cfg.grid, cfg.token_dim))  # [1, G², C]
        nn.init.normal_(self.pos, std=0.02)
        self.state = nn.Sequential(nn.Linear(3 + N_COMMANDS, cfg.token_dim), nn.GELU(),
                                   nn.Linear(cfg.token_dim, cfg.token_dim))  # (speed, tp, one-hot cmd) -> C
        self.mix = _encoder(cfg, cfg.n_encoder_layers) if cfg.n_encoder_layers > 0 else nn.LayerNorm(cfg.token_dim)

    def forward(self, bev: Tensor, speed: Tensor, target_point: Tensor, command: Tensor) -> Tensor:
        cfg = self.cfg
        if bev.dtype != torch.uint8:
            raise TypeError(f"SceneEncoder: bev must be uint8 [B, C, H, W] (0 / 255), got {bev.dtype}")
        # Channels-last (NHWC in memory) makes oneDNN's conv forward + backward ≈ 1.7× faster on
        # CPU; the permute is done on uint8 and the 1/255 is folded into the first conv's weights,
        # because converting and scaling a float copy of the BEV cost ≈ 25 % of a training step.
        # (The state dict is unchanged by this: checkpoints of the plain cnn(bev / 255) still load.)
        x = bev.contiguous(memory_format=torch.channels_last).float()  # [B, C_in, H, W] in {0 … 255}
        stem = self.cnn[0]
        assert isinstance(stem, nn.Conv2d)
        h = F.conv2d(x, stem.weight * (1.0 / 255.0), stem.bias, stem.stride, stem.padding)  # = cnn[0](x / 255)
        g = self.pool(self.cnn[1:](h))  # [B, C, G, G]
        grid = g.flatten(2).transpose(1, 2) + self.pos  # [B, G², C]
        s = torch.cat([
            (speed.float() / cfg.speed_scale)[:, None],  # [B, 1]
            target_point.float() / cfg.target_scale,  # [B, 2]
            F.one_hot(command.long().clamp(0, N_COMMANDS - 1), N_COMMANDS).float(),  # [B, 4]
        ], dim=1)  # [B, 7]
        state = self.state(s)[:, None]  # [B, 1, C]
        tokens = torch.cat([grid, state], dim=1)  # [B, L, C]
        if isinstance(self.mix, nn.TransformerEncoder) and not self.training:
            return encoder_forward(self.mix, tokens)  # = self.mix(tokens), faster at batch 1
        return self.mix(tokens)  # [B, L, C]


class PolicyHead(nn.Module):
    """π: z [B, L, C] -> w [B, T, 3]; T learned queries attend over z, then per-step deltas are summed."""

    def __init__(self, cfg: FutureXConfig) -> None:
        super().__init__()
        self.cfg = cfg
        c = cfg.token_dim
        self.queries = nn.Parameter(torch.randn(1, cfg.horizon, c) * 0.02)  # [1, T, C]
        self.attn = nn.MultiheadAttention(c, cfg.n_heads, dropout=cfg.dropout, batch_first=True)
        self.norm_q = nn.LayerNorm(c)
        self.mlp = nn.Sequential(nn.LayerNorm(c), nn.Linear(c, c), nn.GELU(), nn.Linear(c, 3))
        self.register_buffer("unit", torch.tensor([cfg.step_scale, cfg.step_scale, cfg.heading_step_scale]),
                             persistent=False)  # [3]

    def forward(self, z: Tensor) -> Tensor:
        q = self.norm_q(self.queries.expand(z.shape[0], -1, -1))  # [B, T, C]
        if self.training:
            h, _ = self.attn(q, z, z, need_weights=False)  # [B, T, C]
        else:
            h = query_side_attention(self.attn, q, z)  # = self.attn(q, z, z), faster at batch 1
        delta = self.mlp(h + q) * self.unit  # [B, T, 3] per-step (dx [m], dy [m], dθ [rad])
        return delta.cumsum(dim=1)  # [B, T, 3] cumulative poses


def _traj_features(cfg: FutureXConfig, w: Tensor) -> Tensor:
    """Waypoints [..., 3] (m, m, rad) -> normalised features [..., 3]."""
    return torch.cat([w[..., :2] / cfg.traj_scale, w[..., 2:]], dim=-1)


class TrajectoryEncoder(nn.Module):
    """E_traj: the K segments w^(1..K) [B, K, N, 3] -> c^(1..K) [B, K, C], one MLP call for all."""

    def __init__(self, cfg: FutureXConfig) -> None:
        super().__init__()
        self.cfg = cfg
        c = cfg.token_dim
        self.mlp = nn.Sequential(nn.Linear(cfg.seg_len * 3, c), nn.GELU(), nn.Linear(c, c))
        self.seg = nn.Parameter(torch.randn(cfg.segments, c) * 0.02)  # [K, C] which segment this is

    def forward(self, segs: Tensor) -> Tensor:
        f = _traj_features(self.cfg, segs).flatten(2)  # [B, K, N·3]
        return self.mlp(f) + self.seg  # [B, K, C]


class LatentWorldModel(nn.Module):
    """W: (z^(k−1) [B, L, C], c^(k) [B, 1, C]) -> z^(k) [B, L, C] (first L outputs of the layers)."""

    def __init__(self, cfg: FutureXConfig) -> None:
        super().__init__()
        self.layers = _encoder(cfg, cfg.n_world_layers)

    def forward(self, z: Tensor, c: Tensor) -> Tensor:
        x = torch.cat([z, c], dim=1)  # [B, L + 1, C]
        out = self.layers(x) if self.training else encoder_forward(self.layers, x)  # [B, L + 1, C]
        return out[:, : z.shape[1]]  # [B, L, C]


class Summarizer(nn.Module):
    """S: (Z_CoT = K+1 × [B, L, C], w [B, T, 3]) -> offsets [B, T, 3]."""

    def __init__(self, cfg: FutureXConfig) -> None:
        super().__init__()
        self.cfg = cfg
        c = cfg.token_dim
        self.embed = nn.Linear(3, c)  # waypoint -> query
        self.step = nn.Parameter(torch.randn(1, cfg.horizon, c) * 0.02)  # [1, T, C]
        self.chain = nn.Parameter(torch.randn(cfg.segments + 1, 1, c) * 0.02)  # [K+1, 1, C] thought index
        layer = nn.TransformerDecoderLayer(c, cfg.n_heads, cfg.ff_mult * c, cfg.dropout, activation="gelu",
                                           batch_first=True, norm_first=True)
        self.decoder = nn.TransformerDecoder(layer, cfg.n_summary_layers, norm=nn.LayerNorm(c))
        self.out = nn.Linear(c, 3)
        self.register_buffer("unit", torch.tensor([cfg.offset_scale, cfg.offset_scale, cfg.heading_offset_scale]),
                             persistent=False)  # [3]

    def forward(self, chain: list[Tensor], w: Tensor) -> Tensor:
        memory = torch.cat([z + self.chain[k] for k, z in enumerate(chain)], dim=1)  # [B, (K+1)·L, C]
        q = self.embed(_traj_features(self.cfg, w)) + self.step  # [B, T, C]
        h = self.decoder(q, memory) if self.training else decoder_forward(self.decoder, q, memory)  # [B, T, C]
        return self.out(h) * self.unit  # [B, T, 3]


class ThinkSwitch(nn.Module):
    """G: z [B, L, C] -> difficulty logit [B] (d = sigmoid(logit))."""

    def __init__(self, cfg: FutureXConfig) -> None:
        super().__init__()
        c = cfg.token_dim
        self.mlp = nn.Sequential(nn.LayerNorm(2 * c), nn.Linear(2 * c, c), nn.GELU(), nn.Linear(c, 1))

    def forward(self, z: Tensor) -> Tensor:
        h = torch.cat([z[:, :-1].mean(dim=1), z[:, -1]], dim=-1)  # [B, 2C] pooled grid, state token
        return self.mlp(h).squeeze(-1)  # [B]


class FutureX(nn.Module):
    """FutureX, or with ``world_model=False`` the ltf baseline (encoder + policy head only)."""

    def __init__(self, cfg: FutureXConfig | None = None, world_model: bool | None = None) -> None:
        super().__init__()
        cfg = cfg or FutureXConfig()
        if world_model is not None and world_model != cfg.world_model:
            cfg = dataclasses.replace(cfg, world_model=world_model)
        self.cfg = cfg
        self.encoder = SceneEncoder(cfg)
        self.policy = PolicyHead(cfg)
        self.traj_encoder: TrajectoryEncoder | None = None
        self.world: LatentWorldModel | None = None
        self.summarizer: Summarizer | None = None
        self.switch: ThinkSwitch | None = None
        if cfg.world_model:
            self.traj_encoder = TrajectoryEncoder(cfg)
            self.world = LatentWorldModel(cfg)
            self.summarizer = Summarizer(cfg)
            self.switch = ThinkSwitch(cfg)
        self.instant_policy: PolicyHead | None = PolicyHead(cfg) if cfg.world_model and cfg.instant_head else None

    def encode(self, bev: Tensor, speed: Tensor, target_point: Tensor, command: Tensor) -> Tensor:
        """z = f(x) [B, L, C]; also the latent targets ẑ^(k) of future frames."""
        return self.encoder(bev, speed, target_point, command)

    def rollout(self, z: Tensor, plan: Tensor) -> list[Tensor]:
        """The world model's imagined latents [z^(1) … z^(K)], each [B, L, C], from z [B, L, C] along ``plan``
        [B, T, 3] (K segments of N waypoints): z^(k) = W(z^(k−1), E_traj(plan^(k)))."""
        assert self.traj_encoder is not None and self.world is not None
        cfg = self.cfg
        segs = plan.reshape(plan.shape[0], cfg.segments, cfg.seg_len, 3)  # [B, K, N, 3]
        c = self.traj_encoder(segs)  # [B, K, C]
        chain = [z]
        for k in range(cfg.segments):
            chain.append(self.world(chain[-1], c[:, k:k + 1]))  # [B, L, C]
        return chain[1:]

    def think(self, z: Tensor, w: Tensor) -> tuple[Tensor, list[Tensor]]:
        """Latent CoT (Algorithm 1): z [B, L, C], w [B, T, 3] -> (w_ref [B, T, 3], [z^(1) … z^(K)])."""
        assert self.summarizer is not None
        plan = w.detach() if self.cfg.detach_plan else w  # [B, T, 3]
        imagined = self.rollout(z, plan)  # K × [B, L, C]
        return w + self.summarizer([z, *imagined], plan), imagined

    def forward(self, bev: Tensor, speed: Tensor, target_point: Tensor, command: Tensor,
                mode: str = "thinking", auto_instant: bool = False) -> FutureXOutput:
        """``auto_instant`` (a model with an instant head, mode "auto"): the calls that do not think plan with π_I,
        as mode "instant" would, instead of π's draft; the calls that think still refine the draft."""
        if mode not in MODES:
            raise ValueError(f"FutureX mode must be one of {MODES}, got {mode!r}")
        if auto_instant and self.instant_policy is None:
            raise ValueError("auto_instant needs a model with an instant head (FutureXConfig.instant_head)")
        if not self.cfg.world_model and mode != "instant":
            raise ValueError(f"the ltf baseline (world_model=False) only runs mode 'instant', got {mode!r}")
        z = self.encode(bev, speed, target_point, command)  # [B, L, C]
        if mode == "instant" and self.instant_policy is not None:  # π_I: a plan of its own, not a draft to refine
            w_i = self.instant_policy(z)  # [B, T, 3]
            no = torch.zeros(w_i.shape[0], dtype=torch.bool, device=w_i.device)
            d_i = None if self.switch is None else self.switch(z)  # [B]
            return FutureXOutput(w=w_i, waypoints=w_i, refined=no, z0=z, d_logit=d_i,
                                 d=None if d_i is None else torch.sigmoid(d_i))
        w = self.policy(z)  # [B, T, 3]
        b = w.shape[0]
        if self.switch is None:
            return FutureXOutput(w=w, waypoints=w, refined=torch.zeros(b, dtype=torch.bool, device=w.device), z0=z)
        d_logit = self.switch(z)  # [B]
        d = torch.sigmoid(d_logit)  # [B]
        out = FutureXOutput(w=w, waypoints=w, refined=torch.zeros(b, dtype=torch.bool, device=w.device), z0=z,
                            d_logit=d_logit, d=d)
        if mode == "thinking":
            out.w_ref, out.z_chain = self.think(z, w)
            out.waypoints = out.w_ref
            out.refined = torch.ones(b, dtype=torch.bool, device=w.device)
        elif mode == "auto":
            mask = d > THINK_THRESHOLD  # [B]
            if bool(mask.any()):
                if bool(mask.all()):
                    w_ref, out.z_chain = self.think(z, w)  # [B, T, 3]
                else:
                    w_sub, out.z_chain = self.think(z[mask], w[mask])  # [B', T, 3]
                    w_ref = w.index_put((mask,), w_sub)  # [B, T, 3]
                out.w_ref = out.waypoints = w_ref
                out.refined = mask
            if auto_instant and not bool(mask.all()):
                assert self.instant_policy is not None
                w_i = self.instant_policy(z)  # [B, T, 3]
                keep = mask[:, None, None]  # [B, 1, 1]
                out.w = torch.where(keep, w, w_i)  # the draft where it is refined, else π_I's plan
                out.waypoints = torch.where(keep, out.waypoints, w_i)
        return out


def count_parameters(module: nn.Module) -> int:
    """Number of trainable scalars."""
    return sum(p.numel() for p in module.parameters() if p.requires_grad)


def parameter_breakdown(model: FutureX) -> dict[str, int]:
    """Parameters per component (f, π, E_traj, W, S, G) and in total."""
    parts = {"encoder": model.encoder, "policy": model.policy, "traj_encoder": model.traj_encoder,
             "world": model.world, "summarizer": model.summarizer, "switch": model.switch,
             "instant_policy": model.instant_policy}
    out = {name: count_parameters(m) for name, m in parts.items() if m is not None}
    out["total"] = count_parameters(model)
    return out

