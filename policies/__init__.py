"""Built-in policies and plug-in loading (SPEC §2, §4)."""

from __future__ import annotations

import importlib
import importlib.util
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from harness import Policy


class PolicyLoadError(ValueError):
    """A --policy value names nothing that can be built."""


def _autopilot() -> Any:
    from policies.autopilot import AutopilotPolicy

    return AutopilotPolicy


def _constant_velocity() -> Any:
    from policies.constant_velocity import ConstantVelocityPolicy

    return ConstantVelocityPolicy


def _futurex() -> Any:
    from policies.futurex.policy import FutureXPolicy

    return FutureXPolicy


def _ltf() -> Any:
    from policies.futurex.policy import LTFPolicy

    return LTFPolicy


BUILTINS: dict[str, Callable[[], Any]] = {
    "autopilot": _autopilot,
    "constant-velocity": _constant_velocity,
    "futurex": _futurex,
    "ltf": _ltf,
}


def _load_class(spec: str) -> Any:
    target, _, cls_name = spec.rpartition(":")
    if not target or not cls_name:
        raise PolicyLoadError(f"--policy {spec!r}: expected a built-in ({', '.join(BUILTINS)}) "
                              "or 'package.module:Class' or 'path/to/file.py:Class'")
    if target.endswith(".py"):
        path = Path(target).expanduser().resolve()
        if not path.is_file():
            raise PolicyLoadError(f"--policy {spec!r}: file not found: {path}")
        mod_name = f"futurex_plugin_{abs(hash(str(path)))}"
        mod_spec = importlib.util.spec_from_file_location(mod_name, path)
        if mod_spec is None or mod_spec.loader is None:
            raise PolicyLoadError(f"--policy {spec!r}: cannot import {path}")
        module = importlib.util.module_from_spec(mod_spec)
        sys.modules[mod_name] = module
        try:
            mod_spec.loader.exec_module(module)
        except Exception as exc:
            sys.modules.pop(mod_name, None)  # no half-imported module left behind
            raise PolicyLoadError(f"--policy {spec!r}: importing {path} failed: {type(exc).__name__}: {exc}") from exc
    else:
        try:
            module = importlib.import_module(target)
        except Exception as exc:  # ImportError, or the plug-in module itself raising while imported
            raise PolicyLoadError(f"--policy {spec!r}: cannot import module {target!r}: "
                                  f"{type(exc).__name__}: {exc}") from exc
    cls = getattr(module, cls_name, None)
    if cls is None:
        raise PolicyLoadError(f"--policy {spec!r}: {target!r} has no attribute {cls_name!r}")
    return cls


def make_policy(name: str, kwargs: dict[str, Any] | None = None) -> Policy:
    """Build a policy from a built-in name or a plug-in spec, with keyword arguments."""
    cls = BUILTINS[name]() if name in BUILTINS else _load_class(name)
    try:
        policy = cls(**(kwargs or {}))
    except TypeError as exc:
        raise PolicyLoadError(f"--policy {name!r}: cannot construct with {kwargs or {}}: {exc}") from exc
    if not (callable(getattr(policy, "reset", None)) and callable(getattr(policy, "plan", None))):
        raise PolicyLoadError(f"--policy {name!r}: {cls!r} has no reset(route) and plan(obs) methods")
    return policy
