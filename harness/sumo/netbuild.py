"""Build the bundled SUMO networks: plain XML sources -> ``<town>.net.xml`` + ``<town>.poly.xml``.

``build_networks(Path("networks/src"), Path("networks"))`` is what the ``build-networks``
subcommand runs.  For every town directory ``<src_root>/<town>/`` holding
``<town>.nod.xml`` and ``<town>.edg.xml`` (optionally ``.con.xml`` / ``.tll.xml``) it

1. runs the ``netconvert`` of the running Python environment with :data:`NETCONVERT_OPTIONS`
   (coordinates kept as given, guessed sidewalks and crossings, no turnarounds, static
   signal programs) and replaces netconvert's ``generated on <date>`` / configuration
   header by a fixed comment, so two builds give byte-identical files;
2. places layout obstacles beside the roads -- ``building`` blocks (rectangles set back
   >= :data:`BUILDING_SETBACK_M` from every lane, sidewalk, crossing and junction area)
   and ``pole`` squares (:data:`POLE_SIZE_M`, 1-2 m outside the outermost lane / sidewalk
   edge) -- deterministically from the built net (sumolib + shapely), verifies that no
   polygon touches a lane or junction shape, and writes ``<town>.poly.xml``.

Failures raise :class:`NetBuildError` naming the file and the reason.
"""

from __future__ import annotations

import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

# fmt: off
NETCONVERT_OPTIONS: tuple[str, ...] = (
    "--offset.disable-normalization",  # keep the source coordinates (x east, y north) [m]
    "--sidewalks.guess",  # sidewalks on edges with 5.8 <= speed <= 13.89 m/s (lane 0)
    "--default.sidewalk-width", "2.0",
    "--crossings.guess",  # pedestrian crossings (+ walking areas) at junctions
    "--no-turnarounds",
    "--default.junctions.radius", "8",  # [m] kerb radius: CARLA-like corners (SUMO's 4 m made 3 m turns)
    "--tls.default-type", "static",
    "--junctions.corner-detail", "5",
    "--output.original-names", "false",
    "--xml-validation", "never",
)
# fmt: on
BUILDING_SETBACK_M = 3.0  # [m] min. clearance of a building from any lane / sidewalk / junction
BUILDING_NEAR_OFFSET_M = 3.5  # [m] nominal distance of a building's road-side face from the outermost lane edge
BUILDING_LENGTH_M = (16.0, 32.0)  # [m] along the road
BUILDING_DEPTH_M = (10.0, 20.0)  # [m] away from the road
BUILDING_GAP_M = (4.0, 9.0)  # [m] between neighbouring buildings
BUILDING_SPACING_M = 1.0  # [m] min. clearance between two buildings
POLE_SIZE_M = 0.3  # [m] side of a pole's square
POLE_OFFSET_M = 1.5  # [m] pole centre beyond the outermost lane edge (face at 1.35 m)
POLE_CLEARANCE_M = 1.0  # [m] min. clearance of a pole from any lane / junction shape
POLE_SPACING_M = 30.0  # [m] along the road
_ROUNDING_MARGIN_M = 0.05  # [m] so the clearances still hold after rounding to 0.01 m
POLY_COLORS = {"building": "180,170,150", "pole": "80,80,80"}

_HEADER_RE = re.compile(r"<!-- generated on .*? by Eclipse SUMO netconvert (?P<version>\S+)\n.*?-->\n", re.S)


class NetBuildError(RuntimeError):
    """A network could not be built; the message names the file and the reason."""

    def __init__(self, file: str | Path, reason: str):
        super().__init__(f"{file}: {reason}")
        self.file, self.reason = str(file), reason


def find_netconvert() -> Path:
    """The netconvert next to the running interpreter (venv ``bin/``), else the one on PATH."""
    exe = "netconvert.exe" if os.name == "nt" else "netconvert"
    local = Path(sys.executable).parent / exe
    if local.is_file():
        return local
    found = shutil.which("netconvert")
    if found:
        return Path(found)
    raise NetBuildError(
        local,
        "netconvert not found next to the Python interpreter nor on PATH; "
        "install the 'eclipse-sumo' wheel into this environment (pip install eclipse-sumo==1.28.0)",
    )


def list_towns(src_root: Path) -> list[str]:
    """Town names = sub-directories of ``src_root`` holding ``<name>.nod.xml``."""
    return sorted(p.name for p in Path(src_root).iterdir() if p.is_dir() and (p / f"{p.name}.nod.xml").is_file())


def build_networks(src_root: Path, out_root: Path, towns: list[str] | None = None) -> list[Path]:
    """Build ``<out_root>/<town>.net.xml`` and ``<out_root>/<town>.poly.xml`` for each town.

    ``towns`` defaults to every town directory under ``src_root``.  Returns the written
    paths (net, poly for each town, in order).
    """
    src_root, out_root = Path(src_root), Path(out_root)
    if not src_root.is_dir():
        raise NetBuildError(src_root, "network source directory does not exist")
    names = list_towns(src_root) if towns is None else list(towns)
    if not names:
        raise NetBuildError(src_root, "no town sources (<town>/<town>.nod.xml) found")
    out_root.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    for town in names:
        net_path = build_net(src_root / town, out_root / f"{town}.net.xml")
        poly_path = build_poly(net_path, out_root / f"{town}.poly.xml")
        written += [net_path, poly_path]
    return written


def build_net(town_dir: Path, out_path: Path) -> Path:
    """Run netconvert on the plain-XML files of ``town_dir``; write ``out_path`` deterministically."""
    town_dir, out_path = Path(town_dir), Path(out_path)
    town = town_dir.name
    inputs = {"--node-files": f"{town}.nod.xml", "--edge-files": f"{town}.edg.xml"}
    optional = {"--connection-files": f"{town}.con.xml", "--tllogic-files": f"{town}.tll.xml"}
    for name in inputs.values():
        if not (town_dir / name).is_file():
            raise NetBuildError(town_dir / name, "missing network source file")
    inputs.update({opt: name for opt, name in optional.items() if (town_dir / name).is_file()})
    netconvert = find_netconvert()
    out_path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="netbuild-") as tmp:
        tmp_out = Path(tmp) / f"{town}.net.xml"
        cmd = [str(netconvert)]
        for opt, name in inputs.items():
            cmd += [opt, name]
        cmd += list(NETCONVERT_OPTIONS) + ["--output-file", str(tmp_out)]
        try:
            proc = subprocess.run(cmd, cwd=town_dir, capture_output=True, text=True, timeout=300)
        except (OSError, subprocess.TimeoutExpired) as exc:
            raise NetBuildError(town_dir, f"could not run netconvert ({netconvert}): {exc}") from exc
        if proc.returncode != 0 or not tmp_out.is_file():
            tail = "\n".join((proc.stderr or proc.stdout or "").strip().splitlines()[-15:])
            raise NetBuildError(
                town_dir / inputs["--edge-files"], f"netconvert failed (exit {proc.returncode}):\n{tail}"
            )
        text = tmp_out.read_text(encoding="utf-8")
    m = _HEADER_RE.search(text)
    if m is None:
        raise NetBuildError(out_path, "unexpected netconvert output: no 'generated on' header to normalise")
    header = (
        f"<!-- {town}.net.xml: built by harness.sumo.netbuild from networks/src/{town}/ "
        f"with netconvert {m.group('version')}, options: {_options_for_comment()} -->\n"
    )
    text = text[: m.start()] + header + text[m.end() :]
    _write_atomic(out_path, text)
    return out_path


def _options_for_comment() -> str:
    """NETCONVERT_OPTIONS as ``name[=value]`` words (an XML comment may not contain '--')."""
    words: list[str] = []
    for opt in NETCONVERT_OPTIONS:
        if opt.startswith("--"):
            words.append(opt[2:])
        else:
            words[-1] += f"={opt}"
    return " ".join(words)


# --------------------------------------------------------------------------- polygons
def road_area(net):
    """Union of every lane (normal, internal, sidewalk, crossing, walking area) and junction shape."""
    from shapely.geometry import LineString, Polygon
    from shapely.ops import unary_union

    parts = []
    for edge in net.getEdges(withInternal=True):
        walkingarea = edge.getFunction() == "walkingarea"
        for lane in edge.getLanes():
            shape = lane.getShape()
            if walkingarea and len(shape) >= 3:
                parts.append(Polygon(shape).buffer(0))
            elif len(shape) >= 2:
                parts.append(LineString(shape).buffer(lane.getWidth() / 2.0, cap_style="flat"))
    for node in net.getNodes():
        shape = node.getShape()
        if len(shape) >= 3:
            parts.append(Polygon(shape).buffer(0))
    return unary_union([p for p in parts if not p.is_empty])


def _frame_at(line, s: float):
    """Point and unit tangent of ``line`` at arc length ``s``."""
    import math

    p = line.interpolate(s)
    q = line.interpolate(min(line.length, s + 0.5))
    o = line.interpolate(max(0.0, s - 0.5))
    dx, dy = q.x - o.x, q.y - o.y
    n = math.hypot(dx, dy) or 1.0
    return (p.x, p.y), (dx / n, dy / n)


def _rect(p, t, length: float, near: float, far: float):
    """Rectangle right of the road: from ``p`` along tangent ``t`` for ``length``, at offsets near..far."""
    from shapely.geometry import Polygon

    nx, ny = t[1], -t[0]  # right-hand normal
    x0, y0 = p
    x1, y1 = x0 + t[0] * length, y0 + t[1] * length
    return Polygon(
        [
            (x0 + nx * near, y0 + ny * near),
            (x1 + nx * near, y1 + ny * near),
            (x1 + nx * far, y1 + ny * far),
            (x0 + nx * far, y0 + ny * far),
        ]
    )


def place_polygons(net, seed: str) -> list[tuple[str, str, list[tuple[float, float]]]]:
    """Deterministic buildings and poles beside every normal edge: ``[(id, type, shape)]``."""
    from shapely.geometry import LineString
    from shapely.strtree import STRtree

    road = road_area(net)
    road_bld = road.buffer(BUILDING_SETBACK_M + _ROUNDING_MARGIN_M)
    road_pole = road.buffer(POLE_CLEARANCE_M + _ROUNDING_MARGIN_M)
    buildings: list = []
    poles: list = []
    edges = sorted((e for e in net.getEdges(withInternal=False) if e.getFunction() == ""), key=lambda e: e.getID())
    for edge in edges:
        lane0 = edge.getLane(0)  # rightmost lane: the sidewalk where there is one
        line = LineString(lane0.getShape())
        half = lane0.getWidth() / 2.0
        rng = random.Random(f"{seed}:{edge.getID()}")
        # buildings
        s = rng.uniform(*BUILDING_GAP_M)
        while s < line.length:
            length = rng.uniform(*BUILDING_LENGTH_M)
            depth = rng.uniform(*BUILDING_DEPTH_M)
            p, t = _frame_at(line, s)
            placed = False
            for frac in (1.0, 0.6):
                ln = length * frac
                if s + ln > line.length:
                    continue
                near = half + BUILDING_NEAR_OFFSET_M
                cand = _rect(p, t, ln, near, near + depth)
                if cand.intersects(road_bld):
                    continue
                grown = cand.buffer(BUILDING_SPACING_M)
                if any(grown.intersects(b) for b in buildings):
                    continue
                buildings.append(cand)
                s += ln + rng.uniform(*BUILDING_GAP_M)
                placed = True
                break
            if not placed:
                s += 5.0
        # poles
        s = POLE_SPACING_M / 2.0
        while s < line.length:
            p, t = _frame_at(line, s)
            c = half + POLE_OFFSET_M
            h = POLE_SIZE_M / 2.0
            q = (p[0] - t[0] * h, p[1] - t[1] * h)
            cand = _rect(q, t, POLE_SIZE_M, c - h, c + h)
            ok = not cand.intersects(road_pole)
            ok = ok and not any(cand.buffer(0.5).intersects(b) for b in buildings)
            ok = ok and not any(cand.buffer(2.0).intersects(o) for o in poles)
            if ok:
                poles.append(cand)
            s += POLE_SPACING_M
    out = []
    for kind, polys in (("building", buildings), ("pole", poles)):
        for i, poly in enumerate(polys):
            coords = [(round(x, 2), round(y, 2)) for x, y in poly.exterior.coords]
            out.append((f"{kind}_{i:04d}", kind, coords))
    # verify: nothing touches the road area (after rounding), polygons do not overlap
    from shapely.geometry import Polygon

    shapes = [Polygon(c) for _, _, c in out]
    for (pid, _, _), poly in zip(out, shapes, strict=True):
        if poly.intersects(road):
            raise NetBuildError(pid, "generated polygon overlaps a lane or junction shape")
    tree = STRtree(shapes)
    for i, poly in enumerate(shapes):
        for j in tree.query(poly, predicate="intersects"):
            if int(j) != i:
                raise NetBuildError(out[i][0], f"generated polygon overlaps {out[int(j)][0]}")
    return out


def build_poly(net_path: Path, out_path: Path) -> Path:
    """Write ``out_path`` (SUMO additional file of ``<poly>``s) for the network at ``net_path``."""
    import sumolib

    net_path, out_path = Path(net_path), Path(out_path)
    try:
        net = sumolib.net.readNet(str(net_path), withInternal=True, withPedestrianConnections=True)
    except Exception as exc:  # sumolib raises plain exceptions on malformed files
        raise NetBuildError(net_path, f"sumolib could not read the network: {exc}") from exc
    town = net_path.name.removesuffix(".net.xml")
    polys = place_polygons(net, seed=town)
    n_b = sum(1 for _, k, _ in polys if k == "building")
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>\n',
        f"<!-- {out_path.name}: layout obstacles for {net_path.name}, generated by harness.sumo.netbuild: "
        f"{n_b} buildings (>= {BUILDING_SETBACK_M:g} m from every lane, sidewalk and junction), "
        f"{len(polys) - n_b} poles ({POLE_SIZE_M:g} m squares, {POLE_OFFSET_M:g} m outside the road edge) -->\n",
        '<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
        'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">\n',
    ]
    for pid, kind, coords in polys:
        shape = " ".join(f"{_fmt(x)},{_fmt(y)}" for x, y in coords)
        layer = "1" if kind == "building" else "2"
        lines.append(
            f'    <poly id="{pid}" type="{kind}" color="{POLY_COLORS[kind]}" fill="1" layer="{layer}" shape="{shape}"/>\n'
        )
    lines.append("</additional>\n")
    _write_atomic(out_path, "".join(lines))
    return out_path


def _fmt(v: float) -> str:
    s = f"{v:.2f}"
    return "0.00" if s == "-0.00" else s


def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)
