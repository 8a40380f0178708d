"""argparse value types and exit codes shared by the subcommands."""

from __future__ import annotations

import argparse
from typing import Any

EXIT_BAD_INPUT = 2  # bad input: a missing file, an unknown key, a malformed flag


def seeds_list(text: str) -> list[int]:
    """argparse type of --seeds: comma-separated integers."""
    try:
        return [int(s) for s in text.split(",") if s.strip()]
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"--seeds must be comma-separated integers, got {text!r}") from exc


def positive_int(text: str) -> int:
    """argparse type of a count that must be at least 1."""
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be an integer >= 1, got {text!r}")
    return value


def policy_arg(text: str) -> tuple[str, Any]:
    """argparse type of --policy-arg / --learner-arg: KEY=VALUE, the value typed as in YAML."""
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"--policy-arg must be key=value, got {text!r}")
    import yaml

    return key, yaml.safe_load(value)
