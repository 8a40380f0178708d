"""FutureX planner (paper §4, SPEC §10) and the ltf baseline; the only place that imports torch.

Importing this package is cheap: torch is imported when one of the names below is first used.

- ``model``:  FutureXConfig, FutureX (f, π, E_traj, W, S, G), FutureXOutput
- ``losses``: futurex_loss, ltf_loss and their parts (SPEC §10)
- ``policy``: FutureXPolicy, LTFPolicy (harness Policy contract), save_checkpoint, load_checkpoint
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "FutureXConfig": "model",
    "FutureX": "model",
    "FutureXOutput": "model",
    "futurex_loss": "losses",
    "ltf_loss": "losses",
    "FutureXPolicy": "policy",
    "LTFPolicy": "policy",
    "save_checkpoint": "policy",
    "load_checkpoint": "policy",
    "CheckpointError": "policy",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name not in _EXPORTS:
        raise AttributeError(f"module 'policies.futurex' has no attribute {name!r}")
    return getattr(importlib.import_module(f"policies.futurex.{_EXPORTS[name]}"), name)
