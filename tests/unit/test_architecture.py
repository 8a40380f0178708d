"""The layout's rules (docs/architecture.md): no import cycles, libsumo only in harness/sumo/, torch only under
policies/, and the public API where users import it. Static: the modules are parsed, not imported."""

from __future__ import annotations

import ast
from functools import cache
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _module_name(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


@cache
def _modules() -> dict[str, Path]:
    files = sorted((ROOT / "harness").rglob("*.py")) + sorted((ROOT / "policies").rglob("*.py"))
    return {_module_name(p): p for p in files}


@cache
def _imports(path: Path) -> frozenset[str]:
    """Every module named by an import anywhere in the file (module level or inside functions)."""
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module)
            out.update(f"{node.module}.{a.name}" for a in node.names)
    return frozenset(out)


@cache
def _graph() -> dict[str, set[str]]:  # parsed once per session: every test reads the same files
    mods = _modules()
    return {m: {d for d in _imports(p) if d in mods and d != m} for m, p in mods.items()}


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan, iterative enough for this size)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            scc = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                scc.append(w)
                if w == v:
                    break
            if len(scc) > 1:
                found.append(sorted(scc))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_cycle_finder_finds_a_planted_cycle() -> None:
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_no_import_cycles() -> None:
    assert _cycles(_graph()) == []


@pytest.mark.parametrize("library, allowed", [("libsumo", "harness.sumo"), ("traci", "harness.sumo"),
                                              ("torch", "policies.futurex")])
def test_library_imported_only_in_its_room(library: str, allowed: str) -> None:
    offenders = [m for m, p in _modules().items()
                 if any(d == library or d.startswith(library + ".") for d in _imports(p))
                 and not (m == allowed or m.startswith(allowed + "."))]
    assert offenders == []


def test_metrics_and_sense_and_act_never_reach_the_simulator_or_the_runner() -> None:
    pure = [m for m in _modules() if m.split(".")[:2] in (["harness", "metrics"], ["harness", "sense"], ["harness", "act"])]
    assert pure, "the pure packages moved?"
    for m in pure:
        bad = {d for d in _graph()[m] if d.startswith(("harness.sumo", "harness.run", "harness.report", "harness.commands"))}
        assert not bad, f"{m} imports {sorted(bad)}"


def test_public_api_is_importable_from_the_package() -> None:
    import harness

    for name in ("Observation", "Plan", "Policy", "RouteInfo"):
        assert hasattr(harness, name), name
