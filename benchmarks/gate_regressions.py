"""Injected regressions and a no-effect change of the shipped FutureX, for the CI gate's power study.

Plug-in policies (``--policy benchmarks/gate_regressions.py:Class --policy-arg key=value``), each the default
FutureX with one controlled change:

- ``Jittered``: a change that cannot matter (the null): every plan's first waypoint moves ``eps`` metres
  forward (default 1 mm). The policy is the same; closed-loop chaos makes its runs differ from the reference's.
- ``ScaledPlan``: every plan's distances scaled by ``scale`` (x, y multiplied; headings kept), so the ego
  drives faster (scale > 1) than the model asked.
- ``IgnoresRedLights``: the ``tl_red`` channel of every observation is blanked before the model sees it.
- ``Stale``: each plan is computed from the observation of ``lag`` planning calls ago (0.1 s each at the
  default cadence) and acted on as if it were fresh: late reactions, in a frame ``lag`` calls old.
- ``StaleSometimes``: latency jitter. A share ``share`` of the planning calls, drawn per call from a
  generator seeded by (``seed``, the route run's seed, its route id), plans from the observation of ``lag``
  calls ago; the others from the current one. Lag costs on the CI suite are cliffs on the tick grid (100 ms
  costs nothing, 150 ms about 22 DS); the share was meant to dial between them, but share 0.8 costs 9 DS
  (results/gate_power/README.md).

A weaker checkpoint is a weights file, not a class: ``python benchmarks/gate_regressions.py interpolate
--alpha 0.5 --out /tmp/weak.pt`` writes the parameters (1 - alpha) * default + alpha * behaviour-cloning
(with its manifest), to run as ``--policy futurex --policy-arg weights=/tmp/weak.pt``.
"""

from __future__ import annotations

import argparse
import dataclasses
import zlib
from collections import deque
from pathlib import Path
from typing import Any

import numpy as np

from harness import Observation, Plan, RouteInfo
from policies.futurex.policy import FutureXPolicy


class _Wrapped:
    """The default FutureX (mode, weights, k as ``futurex``) behind one transformation."""

    def __init__(self, mode: str = "auto", weights: str | None = None, k: int = 2) -> None:
        self.inner = FutureXPolicy(mode=mode, weights=weights, k=k)

    def reset(self, route: RouteInfo) -> None:
        self.inner.reset(route)

    def plan(self, obs: Observation) -> Plan:
        return self.inner.plan(obs)


class Jittered(_Wrapped):
    def __init__(self, eps: float = 1e-3, **kw: Any) -> None:
        super().__init__(**kw)
        self.eps = float(eps)  # [m]

    def plan(self, obs: Observation) -> Plan:
        p = self.inner.plan(obs)
        w = np.array(p.waypoints, dtype=np.float32)  # [T, 2|3]
        w[0, 0] += self.eps
        return dataclasses.replace(p, waypoints=w)


class ScaledPlan(_Wrapped):
    def __init__(self, scale: float = 1.1, **kw: Any) -> None:
        super().__init__(**kw)
        self.scale = float(scale)

    def plan(self, obs: Observation) -> Plan:
        p = self.inner.plan(obs)
        w = np.array(p.waypoints, dtype=np.float32)  # [T, 2|3]
        w[:, :2] *= self.scale
        return dataclasses.replace(p, waypoints=w)


class IgnoresRedLights(_Wrapped):
    def plan(self, obs: Observation) -> Plan:
        bev = obs.bev.copy()  # uint8 [C, H, W]
        bev[obs.channels.index("tl_red")] = 0
        return self.inner.plan(dataclasses.replace(obs, bev=bev))


class Stale(_Wrapped):
    def __init__(self, lag: int = 3, **kw: Any) -> None:
        super().__init__(**kw)
        self.lag = int(lag)  # [planning calls]
        self._past: deque[Observation] = deque(maxlen=self.lag + 1)

    def reset(self, route: RouteInfo) -> None:
        super().reset(route)
        self._past.clear()

    def plan(self, obs: Observation) -> Plan:
        self._past.append(obs)
        return self.inner.plan(self._past[0])  # the oldest kept: `lag` calls ago once the queue is full


class StaleSometimes(Stale):
    def __init__(self, share: float = 0.5, lag: int = 2, seed: int = 0, **kw: Any) -> None:
        super().__init__(lag=lag, **kw)
        self.share = float(share)  # [-] of the planning calls that act on a stale observation
        self.seed = int(seed)
        self._rng = np.random.default_rng(self.seed)

    def reset(self, route: RouteInfo) -> None:
        super().reset(route)
        self._rng = np.random.default_rng([self.seed, route.seed, zlib.crc32(route.route_id.encode())])

    def plan(self, obs: Observation) -> Plan:
        self._past.append(obs)
        stale = self._rng.random() < self.share
        return self.inner.plan(self._past[0] if stale else obs)


def interpolate(alpha: float, out: Path, start: str = "futurex_k2_dagger2", end: str = "futurex_k2") -> Path:
    """Weights (1 - alpha) * start + alpha * end, with start's manifest (same architecture)."""
    import json

    import torch

    from policies.futurex.policy import manifest_path

    wdir = Path(__file__).resolve().parents[1] / "policies" / "futurex" / "weights"
    sa = torch.load(wdir / f"{start}.pt", weights_only=True)  # plain state dicts (policies.futurex.policy)
    sb = torch.load(wdir / f"{end}.pt", weights_only=True)
    mixed = {k: ((1 - alpha) * v + alpha * sb[k]) if v.is_floating_point() else v for k, v in sa.items()}
    out.parent.mkdir(parents=True, exist_ok=True)
    torch.save(mixed, out)
    manifest = json.loads(manifest_path(wdir / f"{start}.pt").read_text())
    manifest["interpolated"] = {"start": start, "end": end, "alpha": alpha}
    manifest_path(out).write_text(json.dumps(manifest, indent=2, sort_keys=True))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description="write an interpolated (weaker) FutureX checkpoint")
    sub = ap.add_subparsers(dest="cmd", required=True)
    i = sub.add_parser("interpolate")
    i.add_argument("--alpha", type=float, required=True, help="0 = the default weights, 1 = behaviour cloning")
    i.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    print(interpolate(args.alpha, args.out))


if __name__ == "__main__":
    main()
