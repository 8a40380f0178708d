"""Closed-loop imagination error of FutureX's world model (issue 13, item 1): pure numpy bookkeeping, no torch.

A planning call that thinks at time t rolls W out on π's own plan w (detached, ``FutureX.think``) and
predicts the latents z^(k) [L, C] of the scene k segments later, k = 1..K (a segment is N·0.5 s: K = 2
gives the +2 s and +4 s latents). The ego then drives w_ref = w + S(…), the refined plan (``Plan.waypoints``
of a thinking call). The target of z^(k) is the encoding z⁰ = f(x) of the observation actually met at
t + k·N·0.5 s, i.e. the z⁰ of the planning call whose observation time lies within half a planning period
of it (the planning period is the shortest interval seen between calls of the route, or ``tolerance_s``).
The copy baseline predicts the call's own z⁰ for every k.

:class:`ImaginationTracker` keeps the predictions waiting for their targets (a deque, bounded both by time:
a prediction whose next target time has passed without a matching observation is dropped, and by count),
and, per route, running sums over the **scored** calls (those whose K targets were all met, so every k
averages the same calls):

- Σ‖z^(k) − ẑ^(k)‖² (rollout) and Σ‖z⁰ − ẑ^(k)‖² (copy) per k, over all scored calls and over the
  **near** calls, where w and w_ref nearly agree: the mean over the T poses of the (x, y) distance between
  w and w_ref is below ``near_m`` (default 0.5 m), so the plan the rollout was conditioned on is close to
  the plan the ego drove;
- the targets' Σẑ [L, C] and Σ‖ẑ‖² per k, for their total variance V_k = Σ_d Var(ẑ_d) (population);
- for the effective rank of the k = 1 targets: the exact token scatter Σ x xᵀ [C, C] and Σ x [C] over
  their n·L token rows, and a bounded, deterministic sample (every s-th scored call, s doubling when the
  sample is full) of the flattened targets [L·C]. Both ranks are refreshed at 2, 4, 8, 16, 32 and 64 scored calls,
  then every ``ERANK_EVERY`` = 64, so the route's value may miss its last ≤ 63 scored calls (of ~500-1300):
  an eigen-decomposition per planning call would cost milliseconds of planner time.

nerr_k = mean ‖p − ẑ^(k)‖² / V_k, so predicting the targets' mean scores 1 and a perfect rollout 0, and a
collapsed latent (small V_k) cannot look good. The near errors are divided by the same V_k of all scored
calls (one denominator per k, so near and all compare errors, not variances). Effective rank = exp of the
entropy of the normalised singular values of the centred rows (as ``benchmarks/imagination_error.py``).

:meth:`ImaginationTracker.summary` gives these as named floats, the names of ``harness.report.rows``'s
``imag_*`` routes.csv columns (documented in docs/imagination.md).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

import numpy as np

NEAR_AGREE_M = 0.5  # [m] w and w_ref "nearly agree": mean (x, y) distance over the T poses below this
MAX_PENDING = 256  # predictions waiting for targets (K·N·0.5 s / planning period = 40 at K = 2, 10 Hz)
RANK_SAMPLE_ROWS = 64  # flattened k = 1 targets kept for the flat effective rank
ERANK_EVERY = 64  # the effective ranks are refreshed every this many scored calls (the flat rank's Gram costs ~10 ms)
TOKEN_BATCH = 16  # k = 1 targets buffered per update of the running token scatter (one matrix product)
TIME_EPS_S = 1e-6  # [s] float rounding of observation times


def plan_gap_m(w: np.ndarray, w_ref: np.ndarray) -> float:
    """[m] mean over the T poses of the (x, y) distance between two plans [T, 2|3]."""
    d = np.asarray(w, np.float64)[:, :2] - np.asarray(w_ref, np.float64)[:, :2]  # [T, 2]
    return float(np.linalg.norm(d, axis=1).mean())


def total_variance_from_sums(sum_x: object, sum_sq: float, n: int) -> float:
    """Σ_d Var(x_d), the population variance summed over the entries of rows x, from running sums:
    ``sum_x`` = Σ x (array-like of the row shape), ``sum_sq`` = Σ ||x||², ``n`` rows. NaN for n = 0, >= 0."""
    if n == 0:
        return math.nan
    mean = np.asarray(sum_x, np.float64) / n
    return max(float(sum_sq / n - np.square(mean).sum()), 0.0)


def effective_rank_from_eigs(eig: np.ndarray) -> float:
    """exp(entropy of the normalised singular values) given the eigenvalues of the centred scatter/Gram matrix."""
    s = np.sqrt(np.clip(np.asarray(eig, np.float64), 0.0, None))  # singular values of the centred rows
    total = s.sum()
    if total <= 0.0:
        return math.nan
    p = s[s > 0] / total
    return float(np.exp(-(p * np.log(p)).sum()))


@dataclass
class _Prediction:
    t: float  # [s] observation time of the thinking call
    z0: np.ndarray  # float32 [L, C] its own latent (the copy baseline)
    rollout: np.ndarray  # float32 [K, L, C] z^(1..K), W rolled out on w
    near: bool  # w and w_ref nearly agree
    gap_m: float  # [m] plan_gap_m(w, w_ref)
    targets: list[np.ndarray] = field(default_factory=list)  # the targets met so far, k = 1.., each [L, C]


class ImaginationTracker:
    """Per-route imagination error of thinking calls against the latents of the observations met later."""

    def __init__(self, segments: int, segment_s: float, near_m: float = NEAR_AGREE_M,
                 tolerance_s: float | None = None, max_pending: int = MAX_PENDING,
                 rank_rows: int = RANK_SAMPLE_ROWS) -> None:
        if segments < 1 or segment_s <= 0.0:
            raise ValueError(f"ImaginationTracker: segments {segments} must be >= 1 and segment_s {segment_s} > 0")
        if rank_rows < 2 or max_pending < 1:
            raise ValueError(f"ImaginationTracker: rank_rows {rank_rows} must be >= 2, max_pending {max_pending} >= 1")
        self.segments = int(segments)  # K
        self.segment_s = float(segment_s)  # [s] N·0.5 s
        self.near_m = float(near_m)  # [m]
        self.tolerance_s = tolerance_s  # [s] None: half the planning period seen
        self.max_pending = int(max_pending)
        self.rank_rows = int(rank_rows)
        self.reset()

    def reset(self) -> None:
        """A new route: forget every prediction and every sum."""
        k = self.segments
        self.pending: deque[_Prediction] = deque(maxlen=self.max_pending)
        self.last_t: float | None = None  # [s] the previous observation's time
        self.period_s = math.inf  # [s] shortest interval between observations seen
        self.predictions = 0  # thinking calls registered
        self.missed = 0  # predictions dropped: a target time passed without an observation
        self.n = 0  # scored calls
        self.n_near = 0
        self.gap_sum = 0.0  # [m] Σ plan_gap_m over scored calls
        self.sse_rollout = np.zeros(k)  # [K] Σ ||z^(k) − ẑ^(k)||²
        self.sse_copy = np.zeros(k)  # [K] Σ ||z⁰ − ẑ^(k)||²
        self.sse_rollout_near = np.zeros(k)  # [K] the same over near calls
        self.sse_copy_near = np.zeros(k)  # [K]
        self.sum_t: list[np.ndarray | float] = [0.0] * k  # K × Σ ẑ^(k), float64 [L, C]
        self.sum_t2 = np.zeros(k)  # [K] Σ ||ẑ^(k)||²
        self.tok_rows = 0  # token rows of the k = 1 targets (n · L)
        self.tok_sum: np.ndarray | float = 0.0  # float64 [C] Σ x
        self.tok_scatter: np.ndarray | float = 0.0  # float64 [C, C] Σ x xᵀ
        self.tok_buf: list[np.ndarray] = []  # k = 1 targets not yet in the scatter, float64 [L, C] each
        self.sample: list[np.ndarray] = []  # ≤ rank_rows flattened k = 1 targets, float32 [L·C]
        self.sample_every = 1  # keep every sample_every-th scored call
        self._ranks: tuple[int, float, float] = (-1, math.nan, math.nan)  # (scored calls, token, flat) when last computed
        self._summary: dict[str, float] | None = None

    # ------------------------------------------------------------ updates

    def observe(self, t: float, z0: np.ndarray) -> None:
        """The latent z0 [L, C] of the observation met at time t [s] (every planning call, thinking or not,
        before its own prediction is added): the target of the predictions made k segments earlier."""
        t = float(t)
        if self.last_t is not None and t - self.last_t > TIME_EPS_S:
            self.period_s = min(self.period_s, t - self.last_t)
        self.last_t = t
        tol = self._tolerance()
        z = np.array(z0, np.float32)  # own copy [L, C]
        kept: deque[_Prediction] = deque(maxlen=self.max_pending)
        if self.pending:
            self._summary = None
        for p in self.pending:
            due = p.t + (len(p.targets) + 1) * self.segment_s  # [s] the next target's time
            if abs(t - due) <= tol:
                p.targets.append(z)
                if len(p.targets) == self.segments:
                    self._score(p)
                    continue
            elif t > due + tol:  # its target time passed unobserved (a handover, a skipped call)
                self.missed += 1
                continue
            kept.append(p)
        self.pending = kept

    def add(self, t: float, z0: np.ndarray, rollout: np.ndarray, w: np.ndarray, w_ref: np.ndarray) -> None:
        """A thinking call at time t [s]: its latent z0 [L, C], the rollout z^(1..K) [K, L, C] on w, the plan w
        the rollout was conditioned on and the refined plan w_ref the ego drives (each [T, 2|3])."""
        z = np.array(z0, np.float32)  # own copy [L, C]
        r = np.array(rollout, np.float32)  # [K, L, C]
        if r.shape != (self.segments, *z.shape):
            raise ValueError(f"ImaginationTracker.add: rollout shape {r.shape}, expected {(self.segments, *z.shape)}")
        gap = plan_gap_m(w, w_ref)
        if len(self.pending) == self.max_pending:
            self.missed += 1  # the deque drops its oldest
        self.pending.append(_Prediction(float(t), z, r, gap < self.near_m, gap))
        self.predictions += 1
        self._summary = None

    def _tolerance(self) -> float:
        if self.tolerance_s is not None:
            return self.tolerance_s + TIME_EPS_S
        return 0.5 * self.period_s + TIME_EPS_S if math.isfinite(self.period_s) else TIME_EPS_S

    def _score(self, p: _Prediction) -> None:
        z0 = p.z0.astype(np.float64)  # [L, C]
        for k, target in enumerate(p.targets):
            tgt = target.astype(np.float64)  # [L, C]
            e_r = float(np.square(p.rollout[k].astype(np.float64) - tgt).sum())
            e_c = float(np.square(z0 - tgt).sum())
            self.sse_rollout[k] += e_r
            self.sse_copy[k] += e_c
            if p.near:
                self.sse_rollout_near[k] += e_r
                self.sse_copy_near[k] += e_c
            self.sum_t[k] = self.sum_t[k] + tgt
            self.sum_t2[k] += float(np.square(tgt).sum())
        self.tok_buf.append(p.targets[0].astype(np.float64))  # [L, C] the k = 1 target
        if len(self.tok_buf) >= TOKEN_BATCH:
            self._flush_tokens()
        if self.n % self.sample_every == 0:
            self._sample(p.targets[0].reshape(-1))
        self.n += 1
        self.n_near += int(p.near)
        self.gap_sum += p.gap_m
        self._summary = None

    def _flush_tokens(self) -> None:
        """Add the buffered k = 1 targets' token rows to the running scatter (one matrix product per batch)."""
        if not self.tok_buf:
            return
        x = np.concatenate(self.tok_buf)  # [b·L, C]
        self.tok_rows += x.shape[0]
        self.tok_sum = self.tok_sum + x.sum(axis=0)  # [C]
        self.tok_scatter = self.tok_scatter + x.T @ x  # [C, C]
        self.tok_buf = []

    def _sample(self, x: np.ndarray) -> None:
        """Add a flattened target [D] to the rank sample; when full, keep every other row and sample half as often."""
        if len(self.sample) == self.rank_rows:
            self.sample = self.sample[::2]
            self.sample_every *= 2
            if self.n % self.sample_every:
                return  # the new stride skips this call
        self.sample.append(np.array(x, np.float32))

    # ------------------------------------------------------------ results

    def total_variance(self, k: int) -> float:
        """V_k = Σ_d Var(ẑ^(k)_d) over the scored calls' targets of segment k (0-based), NaN without calls."""
        return total_variance_from_sums(self.sum_t[k], float(self.sum_t2[k]), self.n)

    def erank_token(self) -> float:
        """Effective rank of the k = 1 targets' token rows [n·L, C] (exact, from the running scatter)."""
        self._flush_tokens()
        if self.tok_rows < 2:
            return math.nan
        mu = np.asarray(self.tok_sum) / self.tok_rows  # [C]
        centred = np.asarray(self.tok_scatter) - self.tok_rows * np.outer(mu, mu)  # [C, C]
        return effective_rank_from_eigs(np.linalg.eigvalsh(centred))

    def erank_flat(self) -> float:
        """Effective rank of the sampled flattened k = 1 targets [m, L·C] (m ≤ rank_rows)."""
        m = len(self.sample)
        if m < 2:
            return math.nan
        x = np.stack(self.sample).astype(np.float64)  # [m, L·C]
        x -= x.mean(axis=0)
        return effective_rank_from_eigs(np.linalg.eigvalsh(x @ x.T))  # the centred Gram's eigenvalues [m]

    def _eranks(self) -> tuple[float, float]:
        """(token, flat) effective ranks, refreshed at 2, 4, 8, 16, 32, 64 scored calls, then every ERANK_EVERY."""
        n, token, flat = self._ranks
        last = max(n, 0)
        if self.n >= 2 and (last < 2 or self.n - last >= min(ERANK_EVERY, last)):  # at 2, 4, ..., 64, then every 64
            n, token, flat = self.n, self.erank_token(), self.erank_flat()
            self._ranks = (n, token, flat)
        return token, flat

    def summary(self) -> dict[str, float]:
        """The route's aggregates so far, named as routes.csv's imag_* columns (k = 1..K); NaN where undefined."""
        if self._summary is not None:
            return dict(self._summary)
        nan = math.nan
        out: dict[str, float] = {
            "imag_segment_s": self.segment_s, "imag_predictions": float(self.predictions),
            "imag_calls": float(self.n), "imag_calls_near": float(self.n_near), "imag_missed": float(self.missed),
            "imag_plan_gap_m": self.gap_sum / self.n if self.n else nan,
        }
        for k in range(self.segments):
            v = self.total_variance(k)
            scale = v if self.n and v > 0 else nan
            out[f"imag_nerr_rollout_k{k + 1}"] = self.sse_rollout[k] / self.n / scale if self.n else nan
            out[f"imag_nerr_copy_k{k + 1}"] = self.sse_copy[k] / self.n / scale if self.n else nan
            out[f"imag_nerr_rollout_near_k{k + 1}"] = (self.sse_rollout_near[k] / self.n_near / scale
                                                       if self.n_near else nan)
            out[f"imag_nerr_copy_near_k{k + 1}"] = self.sse_copy_near[k] / self.n_near / scale if self.n_near else nan
            out[f"imag_target_var_k{k + 1}"] = v
        out["imag_erank"], out["imag_erank_flat"] = self._eranks()
        self._summary = out
        return dict(out)
