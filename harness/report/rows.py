"""The rows of ``routes.csv`` and ``infractions.csv`` (SPEC §8): their dataclasses, columns, readers and writers.

- ``routes.csv`` has exactly SPEC §8's 32 columns in order, **then trailing columns of ours**
  (``ROUTE_EXTRA_COLUMNS``): ``route_index`` (the route's position in its suite, needed for the
  leaderboard's ``RouteScenario_<n>``), ``reason`` (our own words for a failure: the planner's
  exception, SUMO's error; ``status`` holds only the leaderboard's string), ``carla_town`` (the CARLA
  town the suite imitates), ``route_length_dense_m`` (the dense route's length; ``route_length_m`` is
  the per-km length, the leaderboard's straight lines between waypoints where the suite asks for it),
  LB-2.0's ``min_speed`` / ``min_speed_infractions`` / ``scenario_timeouts``, and Bench2Drive's
  ``success`` / ``efficiency`` / ``smoothness`` (``harness.metrics.bench2drive``), the provenance
  digests, and last the ``imag_*`` columns (FutureX's closed-loop imagination error, filled by name
  from the route's last ``Plan.diagnostics``; docs/imagination.md). Readers map columns
  by header name; a file without the trailing columns reads with their defaults (``route_index = -1``,
  NaN, 0, ""). A writer appends only to a file with its own header (an older routes.csv: a new ``--out``).
- ``infractions.csv`` has SPEC §8's 9 columns plus a trailing ``value`` (1 for counted
  events, metres for ``outside_route_lanes``), so the file is self-contained.
- Appends are durable and atomic per line (``harness.report.csv_files``).
"""

from __future__ import annotations

import math
import os
import warnings
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import astuple, dataclass, fields
from typing import Any

from harness.records import InfractionEvent
from harness.report.csv_files import PathLike, append_csv, encode_csv_line, read_csv_records

# ---------------------------------------------------------------- rows


@dataclass(frozen=True)
class RouteRow:
    """One route x seed x policy x mode run: one line of routes.csv (SPEC §8 order)."""

    suite: str
    route_id: str
    seed: int
    policy: str
    mode: str  # instant | thinking | auto
    scoring: str  # longest6 | leaderboard-1.0 | leaderboard-2.0 | leaderboard-2.1
    status: str  # the dialect's leaderboard string: "Completed" | "Perfect" (2.x) | "Failed - <LB message>"
    termination: str  # completed | route_deviation | vehicle_blocked | route_timeout | "" (a failure)
    DS: float  # [0-100] driving score
    RC: float  # [0-100] route completion
    IS: float  # [0-1] infraction score (penalty)
    route_length_m: float  # [m] the length per-km rates use (dense, or the waypoints' straight lines)
    km_driven: float  # [km] route_length_km * RC / 100
    collisions_pedestrian: int  # count
    collisions_vehicle: int  # count
    collisions_layout: int  # count
    red_light: int  # count
    stop_infraction: int  # count
    outside_route_lanes_m: float  # [m] driven outside the route lanes
    route_dev: int  # count (0/1)
    route_timeout: int  # count (0/1)
    vehicle_blocked: int  # count (0/1)
    think_ratio: float  # [0-1] fraction of plans in thinking mode; NaN if not applicable
    planner_ms_mean: float  # [ms] NaN if no planner (autopilot)
    planner_ms_p95: float  # [ms] NaN if no planner
    ticks: int  # simulation steps
    sim_time_s: float  # [s]
    wall_time_s: float  # [s]
    realtime_factor: float  # [-] sim_time_s / wall_time_s
    harness_version: str
    sumo_version: str
    config_hash: str
    route_index: int  # position of the route in its suite; NOT a SPEC column (trailing extras from here)
    reason: str = ""  # our own words for a failure ("planner exception: ...", "simulation error: ..."), else ""
    carla_town: str = ""  # the CARLA town the suite imitates (suite key carla_town), "" if none
    route_length_dense_m: float = math.nan  # [m] the dense (1 m) route's length
    min_speed: float = math.nan  # [%] LB-2.0 MinimumSpeedRouteTest actual_value (mean of its 4 checkpoints)
    min_speed_infractions: int = 0  # count of LB-2.0 checkpoints below 100 % (penalised under 2.x only)
    scenario_timeouts: int = 0  # count (LB-2.0 ScenarioTimeoutTest; 2.x dialects only)
    success: float = math.nan  # 1.0 / 0.0: Bench2Drive success; NaN when not known (older files)
    efficiency: float = math.nan  # [%] Bench2Drive driving efficiency (20 checkpoints); NaN if none
    smoothness: float = math.nan  # [0-1] Bench2Drive driving smoothness (comfortable 2 s windows)
    suite_digest: str = ""  # sha256 (12 hex) of the suite YAML (harness.run.provenance)
    network_digest: str = ""  # sha256 of the .net.xml (+ the .poly.xml's)
    weights_digest: str = ""  # sha256 of the policy's weights file, "" if it has none
    harness_commit: str = ""  # git commit of the harness source (+dirty), "unknown" outside a checkout
    policy_kwargs: str = ""  # the policy's keyword arguments as JSON (sorted keys)
    latency: str = "none"  # planner latency setting (harness.suite.parse_latency; docs/latency.md)
    reproducible: int = 1  # 1: deterministic (same machine and versions give the same row); 0: latency ``measured``
    suite_path: str = ""  # the suite YAML the run read (absolute), for replay; "" in older files
    # Imagination error (docs/imagination.md; FutureX's policies/futurex/imagination.py): taken from the route's
    # last Plan.diagnostics, NaN (counts 0) for policies that report none. Rollout on w, the ego drives w_ref;
    # nerr = mean ||p - z_target||^2 / imag_target_var_k over the scored thinking calls; "near": w, w_ref within 0.5 m
    imag_segment_s: float = math.nan  # [s] one world-model segment, N·0.5 s (k = 1: +imag_segment_s, k = 2: +2x)
    imag_predictions: int = 0  # count of thinking calls whose rollout was registered
    imag_calls: int = 0  # count of thinking calls scored (all their K targets observed)
    imag_calls_near: int = 0  # count of scored calls where w and w_ref nearly agree
    imag_plan_gap_m: float = math.nan  # [m] mean over scored calls of the mean (x, y) distance of w and w_ref
    imag_nerr_rollout_k1: float = math.nan  # [-] rollout z^(1) vs the latent met one segment later
    imag_nerr_copy_k1: float = math.nan  # [-] copy baseline z^(0) vs the same target
    imag_nerr_rollout_k2: float = math.nan  # [-] rollout z^(2) vs the latent met two segments later
    imag_nerr_copy_k2: float = math.nan  # [-]
    imag_nerr_rollout_near_k1: float = math.nan  # [-] as imag_nerr_rollout_k1 over the near calls only
    imag_nerr_copy_near_k1: float = math.nan  # [-]
    imag_nerr_rollout_near_k2: float = math.nan  # [-]
    imag_nerr_copy_near_k2: float = math.nan  # [-]
    imag_target_var_k1: float = math.nan  # total variance sum_d Var of the k = 1 targets (the nerr denominator)
    imag_target_var_k2: float = math.nan  # of the k = 2 targets
    imag_erank: float = math.nan  # effective rank of the k = 1 targets' token rows [n·L, C] (of C)
    imag_erank_flat: float = math.nan  # effective rank of <= 64 sampled flattened k = 1 targets [m, L·C]

    def __post_init__(self) -> None:
        _coerce_fields(self)


IMAG_COLUMNS: tuple[str, ...] = tuple(f.name for f in fields(RouteRow) if f.name.startswith("imag_"))
_IMAG_COUNTS = frozenset(f.name for f in fields(RouteRow) if f.name in IMAG_COLUMNS and str(f.type) == "int")


def diagnostic_columns(diagnostics: Mapping[str, float]) -> dict[str, Any]:
    """The imag_* columns a plan's diagnostics fill (their names are the columns'; other names are not recorded;
    counts become ints, and a count that is not a whole number keeps its default 0)."""
    out: dict[str, Any] = {}
    for name in IMAG_COLUMNS:
        if name in diagnostics:
            v = float(diagnostics[name])
            if name in _IMAG_COUNTS:
                if math.isfinite(v) and v.is_integer():
                    out[name] = int(v)
                continue
            out[name] = v
    return out


@dataclass(frozen=True)
class InfractionRow:
    """One counted infraction: one line of infractions.csv."""

    route_id: str
    seed: int
    kind: str  # one of LEADERBOARD_INFRACTION_KEYS (criteria.INFRACTION_KINDS)
    t: float  # [s]
    x: float  # [m] world
    y: float  # [m] world
    actor_id: str  # other actor's id; the tls id for red_light, the stop's id for stop_infraction
    actor_type: str
    penalty: float  # [-] IS factor of this event (1.0 = none); leaderboard-2.1: its weight in Σw (0 = none)
    value: float = 1.0  # count (1) or metres (outside_route_lanes); NOT a SPEC column

    def __post_init__(self) -> None:
        _coerce_fields(self)

    @staticmethod
    def from_event(route_id: str, seed: int, event: InfractionEvent, penalty: float) -> InfractionRow:
        return InfractionRow(
            route_id=route_id,
            seed=seed,
            kind=event.kind,
            t=event.t,
            x=event.x,
            y=event.y,
            actor_id=event.actor_id,
            actor_type=event.actor_type,
            penalty=penalty,
            value=event.value,
        )


RunKey = tuple[str, int, str, str]  # (route_id, seed, policy, mode)

SPEC_ROUTE_COLUMN_COUNT = 32
ROUTE_COLUMNS: tuple[str, ...] = tuple(f.name for f in fields(RouteRow))[:SPEC_ROUTE_COLUMN_COUNT]  # SPEC §8
ROUTE_EXTRA_COLUMNS: tuple[str, ...] = tuple(f.name for f in fields(RouteRow))[SPEC_ROUTE_COLUMN_COUNT:]
ROUTE_CSV_HEADER: tuple[str, ...] = ROUTE_COLUMNS + ROUTE_EXTRA_COLUMNS
INFRACTION_COLUMNS: tuple[str, ...] = tuple(f.name for f in fields(InfractionRow))[:-1]  # the 9 SPEC columns
INFRACTION_CSV_HEADER: tuple[str, ...] = INFRACTION_COLUMNS + ("value",)

_CONVERTERS: dict[str, Any] = {"str": str, "int": int, "float": float}


def _coerce_fields(obj: Any) -> None:
    """Coerce numpy scalars etc. to the annotated plain type (``str``, ``int``, ``float``)."""
    for f in fields(obj):
        value = getattr(obj, f.name)
        kind = str(f.type)
        if kind == "str":
            if not isinstance(value, str):
                raise TypeError(f"{type(obj).__name__}.{f.name} must be str, got {value!r}")
        elif kind == "int":
            if isinstance(value, float) and not value.is_integer():
                raise TypeError(f"{type(obj).__name__}.{f.name} must be an integer, got {value!r}")
            object.__setattr__(obj, f.name, int(value))
        else:
            object.__setattr__(obj, f.name, float(value))


def run_key(row: RouteRow) -> RunKey:
    """The identity of a route run for ``--resume``: (route_id, seed, policy, mode)."""
    return (row.route_id, row.seed, row.policy, row.mode)


def done_run_keys(path: PathLike) -> set[RunKey]:
    """Run keys already in a routes.csv (empty if the file does not exist)."""
    return {run_key(r) for r in read_route_rows(path)}


def _parse(cls: Any, record: Mapping[str, str], defaults: Mapping[str, object]) -> Any:
    kwargs: dict[str, object] = {}
    for f in fields(cls):
        if f.name in record:
            kwargs[f.name] = _CONVERTERS[str(f.type)](record[f.name])
        elif f.name in defaults:
            kwargs[f.name] = defaults[f.name]
    return cls(**kwargs)


def _parse_all(cls: Any, path: PathLike, records: list[dict[str, str]], defaults: Mapping[str, object]) -> list[Any]:
    out = []
    for rec in records:
        try:
            out.append(_parse(cls, rec, defaults))
        except (TypeError, ValueError) as exc:
            warnings.warn(f"{os.fspath(path)}: malformed row skipped ({exc})", stacklevel=3)
    return out


# ---------------------------------------------------------------- routes.csv / infractions.csv


def append_route_row(path: PathLike, row: RouteRow) -> None:
    """Append one row to routes.csv atomically and durably (header if the file is new)."""
    append_csv(path, ROUTE_CSV_HEADER, encode_csv_line(astuple(row)))


def read_route_rows(path: PathLike) -> list[RouteRow]:
    """All complete rows of a routes.csv ([] if missing); a truncated last line is skipped."""
    records = read_csv_records(path, ROUTE_COLUMNS)
    rows: list[RouteRow] = _parse_all(RouteRow, path, records, {"route_index": -1})
    return rows


def append_infractions(path: PathLike, rows: Sequence[InfractionRow]) -> None:
    """Append infraction rows to infractions.csv in one atomic write (no-op if empty)."""
    if not rows:
        return
    append_csv(path, INFRACTION_CSV_HEADER, b"".join(encode_csv_line(astuple(r)) for r in rows))


def read_infractions(path: PathLike) -> list[InfractionRow]:
    """All complete rows of an infractions.csv ([] if missing)."""
    records = read_csv_records(path, INFRACTION_COLUMNS)
    rows: list[InfractionRow] = _parse_all(InfractionRow, path, records, {"value": 1.0})
    return rows


def group_infractions(rows: Iterable[InfractionRow]) -> dict[tuple[str, int], list[InfractionRow]]:
    """Infractions keyed by (route_id, seed), each list in time order."""
    out: dict[tuple[str, int], list[InfractionRow]] = {}
    for r in rows:
        out.setdefault((r.route_id, r.seed), []).append(r)
    for v in out.values():
        v.sort(key=lambda r: r.t)
    return out


def km_driven(row: RouteRow) -> float:
    """[km] route_length_km * RC / 100 (result_parser's definition; ``route_length_m`` is the per-km length
    the JSON's ``meta.route_length`` carries too, so summary.csv and result_parser agree)."""
    return row.route_length_m / 1000.0 * row.RC / 100.0
