"""Route-suite YAML (SPEC §3) -> frozen, validated dataclasses.

Every bad input raises :class:`SuiteError` naming the file, the route id, the field and
the value. Network-dependent checks (edges exist, path connected, waypoints routable)
happen in ``harness.sumo.routing`` when routes are resolved against the network.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

import yaml

SCENARIO_TYPES = (
    "lead_brake",
    "ped_crossing",
    "parked_obstacle",
    "red_light_runner",
    "junction_crossing",
    "cut_in",
    "control_loss",
)

BUNDLED_SUITES_DIR = Path(__file__).resolve().parent.parent / "networks"

#: CARLA towns a suite may name as the one it imitates (``carla_town``; CARLA 0.9.x maps)
CARLA_TOWNS = ("Town01", "Town02", "Town03", "Town04", "Town05", "Town06", "Town07", "Town10HD",
               "Town11", "Town12", "Town13", "Town15")
#: the towns TransFuser's tools/result_parser.py has map images for (its ``towns`` list)
RESULT_PARSER_TOWNS = ("Town01", "Town02", "Town03", "Town04", "Town05", "Town06")
#: ``route_length``: which length per-km rates use (and the JSON's ``meta.route_length``)
ROUTE_LENGTH_DENSE = "dense"  # the 1 m route (leaderboard-2.0's compute_route_length of the dense route)
ROUTE_LENGTH_WAYPOINTS = "waypoints"  # leaderboard-1.0: straight lines between the given waypoints
ROUTE_LENGTHS = (ROUTE_LENGTH_DENSE, ROUTE_LENGTH_WAYPOINTS)


class SuiteError(ValueError):
    """A suite file is malformed or does not match its network."""

    def __init__(self, file: str | Path, message: str, route_id: str = "", field: str = "", value: Any = None):
        parts = [str(file)]
        if route_id:
            parts.append(f"route {route_id!r}")
        if field:
            parts.append(f"field {field!r}")
        where = ", ".join(parts)
        tail = f" (value: {value!r})" if value is not None else ""
        super().__init__(f"{where}: {message}{tail}")
        self.file, self.route_id, self.field, self.value = str(file), route_id, field, value


@dataclass(frozen=True)
class TrafficSpec:
    vehicles: int = 0  # background vehicles kept alive
    pedestrians: int = 0  # background pedestrians kept alive


@dataclass(frozen=True)
class ScenarioSpec:
    type: str  # one of SCENARIO_TYPES
    at: float  # [m] trigger distance along the route


@dataclass(frozen=True)
class RouteSpec:
    id: str
    index: int  # position in the suite
    edges: tuple[str, ...]  # SUMO edge path, or () when waypoints are given
    waypoints: tuple[tuple[float, float], ...]  # [m] world frame, or ()
    traffic: TrafficSpec
    scenarios: tuple[ScenarioSpec, ...]


@dataclass(frozen=True)
class Suite:
    name: str
    path: Path  # the YAML file
    network: Path  # resolved .net.xml
    poly: Path | None  # resolved .poly.xml beside the network, if present
    step_length: float  # [s]
    plan_every: int  # planner period [ticks]
    traffic: TrafficSpec
    routes: tuple[RouteSpec, ...]
    carla_town: str = ""  # the CARLA town it imitates (one of CARLA_TOWNS), "" if none
    route_length: str = ROUTE_LENGTH_DENSE  # per-km length: "dense" | "waypoints" (ROUTE_LENGTHS)
    latency: str = "none"  # planner latency setting (parse_latency; docs/latency.md); --latency overrides it

    def __post_init__(self) -> None:
        if self.carla_town and self.carla_town not in CARLA_TOWNS:
            raise SuiteError(self.path, f"unknown CARLA town; known: {list(CARLA_TOWNS)}", field="carla_town",
                             value=self.carla_town)
        if self.route_length not in ROUTE_LENGTHS:
            raise SuiteError(self.path, f"must be one of {list(ROUTE_LENGTHS)}", field="route_length",
                             value=self.route_length)


def waypoint_length_m(waypoints: tuple[tuple[float, float], ...]) -> float:
    """[m] the leaderboard-1.0 route length: straight lines between consecutive waypoints
    (statistics_manager.py ``compute_route_length`` over ``config.trajectory``)."""
    return math.fsum(math.dist(a, b) for a, b in zip(waypoints, waypoints[1:], strict=False))


def per_km_length_m(suite: Suite, spec: RouteSpec, dense_length_m: float) -> float:
    """[m] the route length per-km rates use: the waypoints' straight lines when the suite says
    ``route_length: waypoints`` and the route is given by waypoints, else the dense length."""
    if suite.route_length == ROUTE_LENGTH_WAYPOINTS and len(spec.waypoints) >= 2:
        return waypoint_length_m(spec.waypoints)
    return dense_length_m


# ---------------------------------------------------------------- planner latency (docs/latency.md)

LATENCY_NONE = "none"  # synchronous: the world waits for the planner (today's loop, the default)
#: the FutureX paper's Table 6 (one NVIDIA H20 GPU) [ms]: LTF, FutureX-All at N = 4 (K = 2) and N = 2 (K = 4)
PAPER_H20_LTF_MS = 2.3
PAPER_H20_ALL_K2_MS = 17.0
PAPER_H20_ALL_K4_MS = 31.3


class LatencyError(ValueError):
    """A latency setting that does not parse (the message names the value and the grammar)."""


@dataclass(frozen=True)
class Latency:
    """How long a plan takes to reach the controller: a plan computed from the observation at sim time t takes
    effect on the first tick at or after t + delay (harness.run.episode). ``text`` is the canonical setting."""

    text: str = LATENCY_NONE  # canonical spelling, recorded in routes.csv's ``latency`` column
    instant_ms: float = 0.0  # [ms] delay of an instant-mode plan (fixed / per-mode / paper-h20)
    thinking_ms: float = 0.0  # [ms] delay of a thinking-mode plan
    measured_factor: float = 0.0  # [-] > 0: the delay is this times the planner's measured time (measured[:k])

    @property
    def synchronous(self) -> bool:
        return self.text == LATENCY_NONE

    @property
    def reproducible(self) -> bool:
        """Every setting but ``measured`` gives the same run on every machine."""
        return self.measured_factor == 0.0

    def delay_s(self, mode: str, measured_ms: float) -> float:
        """[s] the delay of one plan, known only after the call returned (its mode, its measured time)."""
        if self.measured_factor > 0.0:
            return self.measured_factor * measured_ms / 1e3
        return (self.thinking_ms if mode == "thinking" else self.instant_ms) / 1e3


LATENCY_GRAMMAR = ("none | fixed:MS | instant=MS,thinking=MS | paper-h20 | paper-h20:k4 | measured | measured:FACTOR")


def _ms(text: str, value: str) -> float:
    try:
        ms = float(value)
    except ValueError:
        raise LatencyError(f"latency {text!r}: {value!r} is not a number of milliseconds ({LATENCY_GRAMMAR})") from None
    if not math.isfinite(ms) or ms < 0:
        raise LatencyError(f"latency {text!r}: milliseconds must be finite and >= 0, got {value!r}")
    return ms


def _g(x: float) -> str:
    return f"{x:g}"


def parse_latency(text: str) -> Latency:
    """Parse a latency setting (the ``--latency`` flag, the suite's ``latency`` key); LatencyError if malformed."""
    raw = text.strip().lower() if isinstance(text, str) else text
    if not isinstance(raw, str) or not raw:
        raise LatencyError(f"latency {text!r}: expected one of {LATENCY_GRAMMAR}")
    if raw == LATENCY_NONE:
        return Latency()
    if raw == "paper-h20":
        return Latency(raw, PAPER_H20_LTF_MS, PAPER_H20_ALL_K2_MS)
    if raw == "paper-h20:k4":
        return Latency(raw, PAPER_H20_LTF_MS, PAPER_H20_ALL_K4_MS)
    head, sep, arg = raw.partition(":")
    if head == "fixed" and sep:
        ms = _ms(text, arg)
        return Latency(f"fixed:{_g(ms)}", ms, ms)
    if head == "measured":
        factor = 1.0
        if sep:
            try:
                factor = float(arg)
            except ValueError:
                factor = math.nan
            if not math.isfinite(factor) or factor <= 0:
                raise LatencyError(f"latency {text!r}: the measured factor must be a number > 0, got {arg!r}")
        return Latency(f"measured:{_g(factor)}", measured_factor=factor)
    if "=" in raw:
        parts: dict[str, float] = {}
        for item in raw.split(","):
            key, eq, value = item.strip().partition("=")
            if not eq or key not in ("instant", "thinking") or key in parts:
                raise LatencyError(f"latency {text!r}: per-mode latency is instant=MS,thinking=MS, got {item.strip()!r}")
            parts[key] = _ms(text, value)
        if len(parts) != 2:
            raise LatencyError(f"latency {text!r}: give both instant=MS and thinking=MS")
        return Latency(f"instant={_g(parts['instant'])},thinking={_g(parts['thinking'])}", parts["instant"],
                       parts["thinking"])
    raise LatencyError(f"latency {text!r}: expected one of {LATENCY_GRAMMAR}")


_SUITE_KEYS = {"name", "network", "step_length", "plan_every", "traffic", "routes", "carla_town", "route_length",
               "latency"}
_ROUTE_KEYS = {"id", "edges", "waypoints", "traffic", "scenarios"}
_TRAFFIC_KEYS = {f.name for f in fields(TrafficSpec)}
_SCENARIO_KEYS = {"type", "at"}


def resolve_suite_path(name_or_path: str | Path) -> Path:
    """A path, or the bare name of a bundled suite (``town05_like`` / ``town05_like.yaml``)."""
    p = Path(name_or_path)
    if p.is_file():
        return p.resolve()
    stem = p.name if p.suffix in (".yaml", ".yml") else p.name + ".yaml"
    bundled = BUNDLED_SUITES_DIR / stem
    if len(p.parts) <= 1 and bundled.is_file():
        return bundled
    raise SuiteError(p, "suite file not found (neither a path nor a bundled suite in networks/)")


def _reject_unknown(file: Path, got: dict[str, Any], allowed: set[str], route_id: str = "", where: str = "") -> None:
    for key in got:
        if key not in allowed:
            raise SuiteError(file, f"unknown key in {where or 'suite'}; allowed: {sorted(allowed)}", route_id, key, key)


def _traffic(file: Path, raw: Any, base: TrafficSpec, route_id: str = "") -> TrafficSpec:
    if raw is None:
        return base
    if not isinstance(raw, dict):
        raise SuiteError(file, "must be a mapping {vehicles, pedestrians}", route_id, "traffic", raw)
    _reject_unknown(file, raw, _TRAFFIC_KEYS, route_id, "traffic")
    values = {}
    for key in _TRAFFIC_KEYS:
        v = raw.get(key, getattr(base, key))
        if not isinstance(v, int) or isinstance(v, bool) or v < 0:
            raise SuiteError(file, "must be a non-negative integer", route_id, f"traffic.{key}", v)
        values[key] = v
    return TrafficSpec(**values)


def _scenario(file: Path, raw: Any, route_id: str, i: int) -> ScenarioSpec:
    field = f"scenarios[{i}]"
    if not isinstance(raw, dict):
        raise SuiteError(file, "must be a mapping {type, at}", route_id, field, raw)
    _reject_unknown(file, raw, _SCENARIO_KEYS, route_id, field)
    stype = raw.get("type")
    if stype not in SCENARIO_TYPES:
        raise SuiteError(file, f"unknown scenario type; known: {list(SCENARIO_TYPES)}", route_id, f"{field}.type", stype)
    at = raw.get("at")
    if not isinstance(at, (int, float)) or isinstance(at, bool) or not math.isfinite(at) or at < 0:
        raise SuiteError(file, "must be a non-negative number of metres", route_id, f"{field}.at", at)
    return ScenarioSpec(type=stype, at=float(at))


def _route(file: Path, raw: Any, index: int, base_traffic: TrafficSpec) -> RouteSpec:
    if not isinstance(raw, dict):
        raise SuiteError(file, "each route must be a mapping", field=f"routes[{index}]", value=raw)
    rid = raw.get("id")
    if not isinstance(rid, str) or not rid:
        raise SuiteError(file, "route needs a non-empty string id", field=f"routes[{index}].id", value=rid)
    _reject_unknown(file, raw, _ROUTE_KEYS, rid, "route")
    edges_raw, wps_raw = raw.get("edges"), raw.get("waypoints")
    if (edges_raw is None) == (wps_raw is None):
        raise SuiteError(file, "give exactly one of 'edges' or 'waypoints'", rid, "edges", edges_raw)
    edges: tuple[str, ...] = ()
    waypoints: tuple[tuple[float, float], ...] = ()
    if edges_raw is not None:
        if not isinstance(edges_raw, list) or not edges_raw or not all(isinstance(e, str) for e in edges_raw):
            raise SuiteError(file, "must be a non-empty list of edge ids", rid, "edges", edges_raw)
        edges = tuple(edges_raw)
    else:
        wps: list[Any] = wps_raw if isinstance(wps_raw, list) else []
        ok = len(wps) >= 2 and all(
            isinstance(w, list) and len(w) == 2 and all(isinstance(c, (int, float)) for c in w) for w in wps
        )
        if not ok:
            raise SuiteError(file, "must be a list of ≥ 2 [x, y] pairs", rid, "waypoints", wps_raw)
        waypoints = tuple((float(w[0]), float(w[1])) for w in wps)
    scen_raw = raw.get("scenarios") or []
    if not isinstance(scen_raw, list):
        raise SuiteError(file, "must be a list", rid, "scenarios", scen_raw)
    scenarios = tuple(_scenario(file, s, rid, i) for i, s in enumerate(scen_raw))
    return RouteSpec(rid, index, edges, waypoints, _traffic(file, raw.get("traffic"), base_traffic, rid), scenarios)


def load_suite(name_or_path: str | Path) -> Suite:
    """Load and validate a suite YAML (network-independent checks)."""
    file = resolve_suite_path(name_or_path)
    try:
        raw = yaml.safe_load(file.read_text())
    except yaml.YAMLError as exc:
        raise SuiteError(file, f"not valid YAML: {exc}") from exc
    if not isinstance(raw, dict):
        raise SuiteError(file, "top level must be a mapping")
    _reject_unknown(file, raw, _SUITE_KEYS)
    for key in ("name", "network", "routes"):
        if key not in raw:
            raise SuiteError(file, "missing required key", field=key)
    name = raw["name"]
    if not isinstance(name, str) or not name:
        raise SuiteError(file, "must be a non-empty string", field="name", value=name)
    net_raw = raw["network"]
    if not isinstance(net_raw, str):
        raise SuiteError(file, "must be a file name", field="network", value=net_raw)
    network = (file.parent / net_raw).resolve()
    if not network.is_file():
        raise SuiteError(file, f"network file not found: {network}", field="network", value=net_raw)
    poly = network.with_name(network.name.removesuffix(".net.xml") + ".poly.xml")  # never the network itself
    step = raw.get("step_length", 0.05)
    if not isinstance(step, (int, float)) or isinstance(step, bool) or not 0.001 <= step <= 1.0:
        raise SuiteError(file, "must be a number of seconds in [0.001, 1]", field="step_length", value=step)
    plan_every = raw.get("plan_every", 2)
    if not isinstance(plan_every, int) or isinstance(plan_every, bool) or plan_every < 1:
        raise SuiteError(file, "must be a positive integer", field="plan_every", value=plan_every)
    traffic = _traffic(file, raw.get("traffic"), TrafficSpec())
    routes_raw = raw["routes"]
    if not isinstance(routes_raw, list) or not routes_raw:
        raise SuiteError(file, "must be a non-empty list", field="routes", value=routes_raw)
    routes = tuple(_route(file, r, i, traffic) for i, r in enumerate(routes_raw))
    ids = [r.id for r in routes]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise SuiteError(file, "duplicate route id", dup[0], "id", dup[0])
    town = raw.get("carla_town", "")
    if not isinstance(town, str):
        raise SuiteError(file, "must be a CARLA town name", field="carla_town", value=town)
    length = raw.get("route_length", ROUTE_LENGTH_DENSE)
    if not isinstance(length, str):
        raise SuiteError(file, f"must be one of {list(ROUTE_LENGTHS)}", field="route_length", value=length)
    latency = raw.get("latency", LATENCY_NONE)
    try:
        latency = parse_latency(str(latency) if isinstance(latency, (int, float)) else latency).text
    except LatencyError as exc:
        raise SuiteError(file, str(exc), field="latency", value=raw.get("latency")) from None
    return Suite(name, file, network, poly if poly.is_file() else None, float(step), plan_every, traffic, routes,
                 carla_town=town, route_length=length, latency=latency)
