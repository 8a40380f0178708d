"""What a route run's row must record to be told apart from another configuration, or replayed exactly.

``config_hash`` (routes.csv) is the digest of everything that decides a route run's outcome besides its seed:
the suite file, the network (and its polygons), the route, policy, mode, scoring, the policy's keyword
arguments, its weights file's bytes, and the harness commit. ``--resume`` refuses to mix rows of two
configurations, and ``replay`` says which of these differ when a replay does not reproduce its row.
"""

from __future__ import annotations

import functools
import hashlib
import json
import subprocess
from pathlib import Path
from typing import Any, TypedDict


class Digests(TypedDict):
    """The provenance columns of a routes.csv row (harness.report.rows.RouteRow)."""

    suite_digest: str  # sha256 of the suite YAML
    network_digest: str  # sha256 of the .net.xml (+ of the .poly.xml)
    weights_digest: str  # sha256 of the policy's weights file, "" if none
    harness_commit: str  # git commit (+dirty) of the harness source, "unknown" outside a checkout
    policy_kwargs: str  # the policy's keyword arguments as canonical JSON


DIGEST_CHARS = 12  # hex characters kept of a sha256 digest
UNKNOWN_COMMIT = "unknown"  # not a git checkout (an installed wheel), or git not available


@functools.lru_cache(maxsize=64)
def _digest_cached(path: str, size: int, mtime_ns: int) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()[:DIGEST_CHARS]


def file_digest(path: Path | str | None) -> str:
    """sha256 of a file's bytes (12 hex characters); "" for no file."""
    if path is None or str(path) == "":
        return ""
    p = Path(path)
    if not p.is_file():
        return ""
    st = p.stat()
    return _digest_cached(str(p.resolve()), st.st_size, st.st_mtime_ns)


# What decides a run besides its digested inputs (suite, network, weights): the code. A commit that adds only
# results, weights or training configs (recipes: a run reads the weights they made, by digest) keeps the commit
# runs record, so a table resumed across such commits keeps its rows.
SOURCE_PATHS = ("harness", "policies", "benchmarks", "pyproject.toml", ":(exclude)policies/futurex/weights",
                ":(exclude)policies/futurex/configs")


def source_commit(root: Path) -> str:
    """The last git commit of the checkout at ``root`` that changed its source (``SOURCE_PATHS``), ``+dirty``
    when tracked source files changed since; "unknown" outside a checkout."""
    def git(*args: str) -> str:
        return subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True, timeout=10,
                              check=True).stdout.strip()

    try:
        head = git("log", "-1", "--format=%H", "--", *SOURCE_PATHS) or git("rev-parse", "HEAD")
        dirty = git("status", "--porcelain", "--untracked-files=no", "--", *SOURCE_PATHS)
    except (OSError, subprocess.SubprocessError):
        return UNKNOWN_COMMIT
    return f"{head}+dirty" if dirty else head


@functools.lru_cache(maxsize=1)
def harness_commit() -> str:
    """This harness's source commit (``source_commit`` of its checkout), "unknown" outside one."""
    return source_commit(Path(__file__).resolve().parents[2])


def policy_weights(policy: Any) -> str:
    """The weights file a built policy loaded (its ``weights`` attribute), "" when it has none."""
    weights = getattr(policy, "weights", None)
    return str(weights) if isinstance(weights, (str, Path)) and str(weights) else ""


def kwargs_text(kwargs: tuple[tuple[str, Any], ...]) -> str:
    """Policy keyword arguments as canonical JSON (sorted keys): what a row records and a replay passes back."""
    return json.dumps(dict(kwargs), sort_keys=True, default=str)
