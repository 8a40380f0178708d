"""Tiny real SUMO networks and suites for the closed-loop integration tests (built once per session).

- ``grid``: netgenerate 3 × 3 grid, 100 m blocks, every junction signalized (SUMO's default
  static programs). Node ids A0..C2, edge ids "<from><to>" (A0B0, B0B1, ...).
- ``cross_tls``: a plain-XML cross W–C–E / N–C–S with arms of 100 m (plus one more edge
  beyond every arm, so that no route ends at a dead end). C is the only traffic light and
  its program is one all-red phase of 10 000 s, so a car arriving at C always faces red.
- ``cross_stop``: the same cross with C of type ``priority_stop``: W–E is the main road
  (edge priority 3), N–S the minor road (priority 1) whose links have SUMO state ``s``.
"""

from __future__ import annotations

import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest
import yaml

BIN = Path(sys.executable).parent  # netgenerate / netconvert ship in the venv (eclipse-sumo wheel)
NET_OPTIONS = ["--offset.disable-normalization", "--sidewalks.guess", "--crossings.guess", "--no-turnarounds"]
ALL_RED_S = 10000  # [s] duration of the single all-red phase of cross_tls's light

# cross nodes: (id, x, y) [m]; C is the junction under test
CROSS_NODES = (("C", 100, 0), ("W", 0, 0), ("E", 200, 0), ("N", 100, 100), ("S", 100, -100),
               ("W2", -100, 0), ("E2", 300, 0), ("N2", 100, 200), ("S2", 100, -200))
# cross roads: (from, to, priority), each built in both directions
CROSS_ROADS = (("W2", "W", 3), ("W", "C", 3), ("C", "E", 3), ("E", "E2", 3),
               ("N2", "N", 1), ("N", "C", 1), ("C", "S", 1), ("S", "S2", 1))


@dataclass(frozen=True)
class Suites:
    grid: Path  # suite YAML on the signalized grid
    cross_tls: Path  # suite YAML on the all-red cross
    cross_stop: Path  # suite YAML on the stop-controlled cross
    grid_net: Path
    cross_tls_net: Path
    cross_stop_net: Path


def _tool(name: str) -> str:
    exe = BIN / name
    if not exe.exists():
        pytest.skip(f"{name} not found in {BIN}")
    return str(exe)


def _run(cmd: list[str]) -> None:
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    if res.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({res.returncode}):\n{res.stdout}\n{res.stderr}")


def _grid(out: Path) -> Path:
    _run([_tool("netgenerate"), "--grid", "--grid.number", "3", "--grid.length", "100", "-j", "traffic_light",
          *NET_OPTIONS, "-o", str(out)])
    return out


def _cross_plain(folder: Path, centre_type: str) -> tuple[Path, Path]:
    nod = folder / "cross.nod.xml"
    edg = folder / "cross.edg.xml"
    nodes = [f'  <node id="{n}" x="{x}" y="{y}" type="{centre_type if n == "C" else "priority"}"/>'
             for n, x, y in CROSS_NODES]
    nod.write_text("<nodes>\n" + "\n".join(nodes) + "\n</nodes>\n")
    edges = [f'  <edge id="{a}{b}" from="{a}" to="{b}" priority="{p}" numLanes="1" speed="13.89"/>'
             for u, v, p in CROSS_ROADS for a, b in ((u, v), (v, u))]
    edg.write_text("<edges>\n" + "\n".join(edges) + "\n</edges>\n")
    return nod, edg


def _cross_stop(folder: Path) -> Path:
    nod, edg = _cross_plain(folder, "priority_stop")
    out = folder / "cross_stop.net.xml"
    _run([_tool("netconvert"), "-n", str(nod), "-e", str(edg), *NET_OPTIONS, "-o", str(out)])
    return out


def _cross_tls(folder: Path) -> Path:
    """Build the cross, then replace C's program by one all-red phase (as many 'r' as C has links)."""
    nod, edg = _cross_plain(folder, "traffic_light")
    raw = folder / "cross_tls_default.net.xml"
    _run([_tool("netconvert"), "-n", str(nod), "-e", str(edg), *NET_OPTIONS, "-o", str(raw)])
    m = re.search(r'<tlLogic id="C"[^>]*>\s*<phase[^>]*state="([^"]+)"', raw.read_text())
    assert m, "netconvert made no program for the traffic light C"
    tll = folder / "all_red.tll.xml"
    tll.write_text(f'<tlLogics>\n  <tlLogic id="C" type="static" programID="0" offset="0">\n'
                   f'    <phase duration="{ALL_RED_S}" state="{"r" * len(m.group(1))}"/>\n  </tlLogic>\n</tlLogics>\n')
    out = folder / "cross_tls.net.xml"
    _run([_tool("netconvert"), "--sumo-net-file", str(raw), "--tllogic-files", str(tll),
          "--offset.disable-normalization", "-o", str(out)])
    return out


def _write_suite(path: Path, name: str, net: Path, routes: list[dict], traffic: dict | None = None) -> Path:
    doc = {"name": name, "network": net.name, "step_length": 0.05, "plan_every": 2,
           "traffic": traffic or {"vehicles": 0, "pedestrians": 0}, "routes": routes}
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


NO_TRAFFIC = {"vehicles": 0, "pedestrians": 0}
GRID_TURNS = ["A0B0", "B0B1", "B1C1"]  # east, left at B0 (north), right at B1 (east); ≈ 280 m, ends before C1


@pytest.fixture(scope="session")
def suites(tmp_path_factory: pytest.TempPathFactory) -> Suites:
    folder = tmp_path_factory.mktemp("closed_loop_nets")
    grid_net = _grid(folder / "grid.net.xml")
    tls_net = _cross_tls(folder)
    stop_net = _cross_stop(folder)
    grid = _write_suite(folder / "grid.yaml", "it_grid", grid_net, [
        {"id": "turns", "edges": GRID_TURNS},  # with the suite's background traffic
        {"id": "turns_empty", "edges": GRID_TURNS, "traffic": NO_TRAFFIC},
    ], traffic={"vehicles": 10, "pedestrians": 5})
    cross_tls = _write_suite(folder / "cross_tls.yaml", "it_cross_tls", tls_net, [
        {"id": "through_red", "edges": ["WC", "CE"]},  # straight W -> E through the all-red C
    ])
    cross_stop = _write_suite(folder / "cross_stop.yaml", "it_cross_stop", stop_net, [
        {"id": "minor", "edges": ["NC", "CS"]},  # straight N -> S on the minor road: a stop at C
        {"id": "main", "edges": ["WC", "CE"]},  # straight W -> E on the main road: right of way
    ])
    return Suites(grid, cross_tls, cross_stop, grid_net, tls_net, stop_net)
