"""Result files (SPEC §8): routes.csv, infractions.csv, summary.csv, the leaderboard-1.0
``simulation_results.json`` and a leaderboard-style ``routes.xml``. Pure I/O; no SUMO.

Durability. ``append_route_row`` / ``append_infractions`` open the file with
``O_APPEND``, take an exclusive ``flock`` (so concurrent workers never interleave and
exactly one writes the header), issue one ``write()`` of the whole encoded line(s),
then ``fsync``. A SIGKILL therefore loses nothing already appended, and a crash mid-write
can leave at most one unterminated last line, which the readers skip (and which the
next append isolates by starting with a newline). Whole-file outputs (summary, JSON,
XML) are written to a temporary file in the same folder and ``os.replace``-d.

Deliberate choices, documented once:

- ``routes.csv`` has exactly SPEC §8's 32 columns in order, **plus one trailing column
  ``route_index``** (the route's position in its suite, needed for the leaderboard's
  ``RouteScenario_<n>``). Readers map columns by header name; a file without
  ``route_index`` reads as ``route_index = -1``.
- ``infractions.csv`` has SPEC §8's 9 columns plus a trailing ``value`` (1 for counted
  events, metres for ``outside_route_lanes``), so the file is self-contained.
- String fields are written on one line: CR/LF inside a string become spaces.
- Floats are written with ``repr`` (exact round trip); NaN is ``nan``.
- Summary: DS/RC/IS means are plain means over all route runs of the group (LB);
  their std is the sample std (ddof = 1) over seeds of the per-seed means (NaN with one
  seed). Per-km rates are pooled as TransFuser's ``tools/result_parser.py``:
  ``sum(count) / sum(km_driven)`` with ``km_driven = route_length_m / 1000 * RC / 100``
  recomputed from each row (the definition result_parser applies to our JSON, so both
  agree); ``OR = 100 * sum(outside_route_lanes_m / 1000) / sum(km_driven)``; a group
  with no km driven gets NaN rates. Groups are suite x policy x mode, with ``scoring``
  added to the key so that two scoring profiles are never averaged together.
- JSON: infraction messages use the exact scenario_runner 0.9.10 / leaderboard-1.0
  strings, with our world coordinates (x east, y north, SUMO's frame; *not* CARLA's
  flipped y) and ``z=0.0``. Collision ``type=`` uses CARLA-like type ids
  (``walker.pedestrian.sumo``, ``vehicle.sumo``, ``static.sumo.<actor_type>``) so that
  CARLA's classification by substring still holds. The global record's infraction rates
  are the pooled per-km rates above (result_parser's numbers), not leaderboard-1.0's own
  ``compute_global_statistics`` (which sums per-route rates and divides by RC in percent).
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import tempfile
import warnings
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import astuple, dataclass, fields
from pathlib import Path
from typing import Any

from harness.records import InfractionEvent

try:  # POSIX advisory locks; without them appends are still atomic, headers may repeat
    import fcntl
except ImportError:  # pragma: no cover - non-POSIX
    fcntl = None  # type: ignore[assignment]

PathLike = str | os.PathLike[str]

# ---------------------------------------------------------------- leaderboard constants

#: leaderboard-1.0 RouteRecord.infractions keys, in the leaderboard's order
LEADERBOARD_INFRACTION_KEYS: tuple[str, ...] = (
    "collisions_pedestrian",
    "collisions_vehicle",
    "collisions_layout",
    "red_light",
    "stop_infraction",
    "outside_route_lanes",
    "route_dev",
    "route_timeout",
    "vehicle_blocked",
)

#: leaderboard-1.0 StatisticsManager.save_global_record labels (values follow this order)
LEADERBOARD_LABELS: tuple[str, ...] = (
    "Avg. driving score",
    "Avg. route completion",
    "Avg. infraction penalty",
    "Collisions with pedestrians",
    "Collisions with vehicles",
    "Collisions with layout",
    "Red lights infractions",
    "Stop sign infractions",
    "Off-road infractions",
    "Route deviations",
    "Route timeouts",
    "Agent blocked",
)

# leaderboard-1.0 route status strings (leaderboard_evaluator.py / statistics_manager.py)
REPORT_FILE_MODE = 0o644
STATUS_COMPLETED = "Completed"
STATUS_FAILED = "Failed"
STATUS_DEVIATED = "Failed - Agent deviated from the route"
STATUS_BLOCKED = "Failed - Agent got blocked"
STATUS_TIMED_OUT = "Failed - Agent timed out"
STATUS_AGENT_CRASHED = "Failed - Agent crashed"
STATUS_SIMULATION_CRASHED = "Failed - Simulation crashed"

#: our ``termination`` values -> leaderboard status, used when ``status`` is not one already
TERMINATION_STATUS: dict[str, str] = {
    "completed": STATUS_COMPLETED,
    "route_deviation": STATUS_DEVIATED,
    "vehicle_blocked": STATUS_BLOCKED,
    "route_timeout": STATUS_TIMED_OUT,
    "error": STATUS_SIMULATION_CRASHED,
}

#: CARLA-like type ids for collision messages (CARLA classifies by substring)
COLLISION_TYPE_ID: dict[str, str] = {
    "collisions_pedestrian": "walker.pedestrian.sumo",
    "collisions_vehicle": "vehicle.sumo",
    "collisions_layout": "static.sumo",
}

#: summary per-km columns (the paper's Table 2) -> leaderboard key (= routes.csv count
#: column, except outside_route_lanes: routes.csv outside_route_lanes_m, reported as OR)
PER_KM_COLUMNS: tuple[tuple[str, str], ...] = (
    ("Ped", "collisions_pedestrian"),
    ("Veh", "collisions_vehicle"),
    ("Stat", "collisions_layout"),
    ("Red", "red_light"),
    ("Stop", "stop_infraction"),
    ("OR", "outside_route_lanes"),
    ("Dev", "route_dev"),
    ("TO", "route_timeout"),
    ("Block", "vehicle_blocked"),
)

# ---------------------------------------------------------------- rows


@dataclass(frozen=True)
class RouteRow:
    """One route x seed x policy x mode run: one line of routes.csv (SPEC §8 order)."""

    suite: str
    route_id: str
    seed: int
    policy: str
    mode: str  # instant | thinking | auto
    scoring: str  # longest6 | leaderboard-1.0
    status: str  # "Completed" | "Failed - <reason>" (leaderboard strings, STATUS_*)
    termination: str  # completed | route_deviation | blocked | timeout | error
    DS: float  # [0-100] driving score
    RC: float  # [0-100] route completion
    IS: float  # [0-1] infraction score (penalty)
    route_length_m: float  # [m]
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
    route_index: int  # position of the route in its suite; NOT a SPEC column (trailing extra)

    def __post_init__(self) -> None:
        _coerce_fields(self)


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
    penalty: float  # [-] multiplicative IS factor applied for this event (1.0 = none)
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

ROUTE_COLUMNS: tuple[str, ...] = tuple(f.name for f in fields(RouteRow))[:-1]  # the 32 SPEC columns
ROUTE_CSV_HEADER: tuple[str, ...] = ROUTE_COLUMNS + ("route_index",)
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


# ---------------------------------------------------------------- encoding


def _format(value: object) -> str:
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, str):
        return value.replace("\r\n", " ").replace("\r", " ").replace("\n", " ")
    return str(value)


def _encode(values: Iterable[object]) -> bytes:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow([_format(v) for v in values])
    return buf.getvalue().encode("utf-8")


def _append(path: PathLike, header: Sequence[str], body: bytes) -> None:
    """Append ``body`` (complete lines) with one write(); header first if the file is empty."""
    head = _encode(header)
    fd = os.open(path, os.O_RDWR | os.O_APPEND | os.O_CREAT, 0o644)
    try:
        if fcntl is not None:
            fcntl.flock(fd, fcntl.LOCK_EX)
        size = os.fstat(fd).st_size
        if size == 0:
            data = head + body
        else:
            first = os.pread(fd, len(head), 0)
            if first != head:
                raise ValueError(
                    f"{os.fspath(path)}: existing header {first[:200]!r} differs from {head!r}; write to a new file"
                )
            # a crash may have left an unterminated line: start ours on a fresh line
            data = body if os.pread(fd, 1, size - 1) == b"\n" else b"\n" + body
        view = memoryview(data)
        while view:  # one write() for a regular file; the loop only guards short writes
            view = view[os.write(fd, view) :]
        os.fsync(fd)
    finally:
        if fcntl is not None:
            fcntl.flock(fd, fcntl.LOCK_UN)
        os.close(fd)
    if size == 0:
        _fsync_dir(Path(path).parent)


def _fsync_dir(folder: Path) -> None:
    try:
        dfd = os.open(folder, os.O_RDONLY)
    except OSError:  # pragma: no cover - platforms without directory fds
        return
    try:
        os.fsync(dfd)
    except OSError:  # pragma: no cover
        pass
    finally:
        os.close(dfd)


def _read_records(path: PathLike, required: Sequence[str]) -> list[dict[str, str]]:
    """Complete lines of a CSV as dicts; unterminated / malformed lines are skipped."""
    p = Path(path)
    if not p.exists():
        return []
    data = p.read_bytes()
    lines = data.split(b"\n")[:-1]  # the last piece is b"" or an unterminated partial line
    out: list[dict[str, str]] = []
    header: list[str] | None = None
    for number, raw in enumerate(lines, start=1):
        if not raw.strip():
            continue
        try:
            values = next(csv.reader([raw.decode("utf-8")]))
        except (UnicodeDecodeError, csv.Error, StopIteration):
            warnings.warn(f"{p}:{number}: unreadable line skipped", stacklevel=3)
            continue
        if header is None:
            missing = [c for c in required if c not in values]
            if missing:
                raise ValueError(f"{p}: header lacks columns {missing}")
            header = values
            continue
        if values == header:
            continue
        if len(values) != len(header):
            warnings.warn(f"{p}:{number}: {len(values)} fields instead of {len(header)}, skipped", stacklevel=3)
            continue
        out.append(dict(zip(header, values, strict=True)))
    return out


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
    _append(path, ROUTE_CSV_HEADER, _encode(astuple(row)))


def read_route_rows(path: PathLike) -> list[RouteRow]:
    """All complete rows of a routes.csv ([] if missing); a truncated last line is skipped."""
    records = _read_records(path, ROUTE_COLUMNS)
    rows: list[RouteRow] = _parse_all(RouteRow, path, records, {"route_index": -1})
    return rows


def append_infractions(path: PathLike, rows: Sequence[InfractionRow]) -> None:
    """Append infraction rows to infractions.csv in one atomic write (no-op if empty)."""
    if not rows:
        return
    _append(path, INFRACTION_CSV_HEADER, b"".join(_encode(astuple(r)) for r in rows))


def read_infractions(path: PathLike) -> list[InfractionRow]:
    """All complete rows of an infractions.csv ([] if missing)."""
    records = _read_records(path, INFRACTION_COLUMNS)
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


# ---------------------------------------------------------------- atomic whole files


def _write_atomic(path: PathLike, data: bytes) -> None:
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, REPORT_FILE_MODE)  # mkstemp creates 0600; reports are for everyone to read
        os.replace(tmp, p)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    _fsync_dir(p.parent)


# ---------------------------------------------------------------- summary


def km_driven(row: RouteRow) -> float:
    """[km] route_length_km * RC / 100 (result_parser's definition)."""
    return row.route_length_m / 1000.0 * row.RC / 100.0


def _mean(values: Sequence[float]) -> float:
    finite = [v for v in values if not math.isnan(v)]
    return math.fsum(finite) / len(finite) if finite else math.nan


def _sample_std(values: Sequence[float]) -> float:
    if len(values) < 2:
        return math.nan
    m = math.fsum(values) / len(values)
    return math.sqrt(math.fsum((v - m) ** 2 for v in values) / (len(values) - 1))


def _per_km(rows: Sequence[RouteRow]) -> dict[str, float]:
    km = math.fsum(km_driven(r) for r in rows)
    out: dict[str, float] = {}
    for name, key in PER_KM_COLUMNS:
        if key == "outside_route_lanes":
            total = 100.0 * math.fsum(r.outside_route_lanes_m / 1000.0 for r in rows)
        else:
            total = math.fsum(getattr(r, key) for r in rows)
        out[name] = total / km if km > 0 else math.nan
    return out


SUMMARY_COLUMNS: tuple[str, ...] = (
    ("suite", "policy", "mode", "scoring", "routes", "seeds")
    + ("DS_mean", "DS_std", "RC_mean", "RC_std", "IS_mean", "IS_std", "km_driven")
    + tuple(name for name, _ in PER_KM_COLUMNS)
    + ("think_ratio", "realtime_factor")
)


def summarize(rows: Sequence[RouteRow]) -> list[dict[str, float | int | str]]:
    """summary.csv rows (SUMMARY_COLUMNS), one per suite x policy x mode (x scoring), sorted."""
    groups: dict[tuple[str, str, str, str], list[RouteRow]] = {}
    for r in rows:
        groups.setdefault((r.suite, r.policy, r.mode, r.scoring), []).append(r)
    out: list[dict[str, float | int | str]] = []
    for key in sorted(groups):
        g = groups[key]
        seeds = sorted({r.seed for r in g})
        rec: dict[str, float | int | str] = dict(zip(("suite", "policy", "mode", "scoring"), key, strict=True))
        rec["routes"] = len(g)
        rec["seeds"] = len(seeds)
        for score in ("DS", "RC", "IS"):
            per_seed = [_mean([getattr(r, score) for r in g if r.seed == s]) for s in seeds]
            rec[f"{score}_mean"] = _mean([getattr(r, score) for r in g])
            rec[f"{score}_std"] = _sample_std(per_seed)
        rec["km_driven"] = math.fsum(km_driven(r) for r in g)
        rec.update(_per_km(g))
        rec["think_ratio"] = _mean([r.think_ratio for r in g])
        rec["realtime_factor"] = _mean([r.realtime_factor for r in g])
        out.append(rec)
    return out


def write_summary(path: PathLike, rows: Sequence[RouteRow]) -> None:
    """Write summary.csv atomically (see ``summarize``)."""
    body = _encode(SUMMARY_COLUMNS) + b"".join(_encode(rec[c] for c in SUMMARY_COLUMNS) for rec in summarize(rows))
    _write_atomic(path, body)


# ---------------------------------------------------------------- simulation_results.json


def leaderboard_status(row: RouteRow) -> str:
    """The row's status if it is a leaderboard status already, else one from ``termination``."""
    if row.status == STATUS_COMPLETED or row.status.startswith(STATUS_FAILED):
        return row.status
    return TERMINATION_STATUS.get(row.termination, f"{STATUS_FAILED} - {row.status or row.termination}")


def _loc(x: float, y: float) -> str:
    return f"(x={round(x, 3)}, y={round(y, 3)}, z=0.0)"


def _collision_type(kind: str, actor_type: str) -> str:
    base = COLLISION_TYPE_ID[kind]
    if kind == "collisions_layout" and actor_type and actor_type != "static":
        return f"{base}.{actor_type}"
    return base


def infraction_message(ev: InfractionRow) -> str:
    """The leaderboard's message string for one event (scenario_runner 0.9.10 wording)."""
    loc = _loc(ev.x, ev.y)
    if ev.kind in COLLISION_TYPE_ID:
        return (
            f"Agent collided against object with type={_collision_type(ev.kind, ev.actor_type)} "
            f"and id={ev.actor_id} at {loc}"
        )
    if ev.kind == "red_light":
        return f"Agent ran a red light {ev.actor_id} at {loc}"
    if ev.kind == "stop_infraction":
        return f"Agent ran a stop with id={ev.actor_id} at {loc}"
    if ev.kind == "route_dev":
        return f"Agent deviated from the route at {loc}"
    if ev.kind == "vehicle_blocked":
        return f"Agent got blocked at {loc}"
    if ev.kind == "route_timeout":
        return "Route timeout."
    raise ValueError(f"no leaderboard message for infraction kind {ev.kind!r}")


def _unlocated_message(kind: str) -> str:
    """A message for a counted infraction whose event was not recorded (no coordinates)."""
    if kind == "route_timeout":
        return "Route timeout."
    if kind in COLLISION_TYPE_ID:
        prefix = f"Agent collided against object with type={COLLISION_TYPE_ID[kind]}"
    else:
        prefix = {
            "red_light": "Agent ran a red light",
            "stop_infraction": "Agent ran a stop",
            "route_dev": "Agent deviated from the route",
            "vehicle_blocked": "Agent got blocked",
        }[kind]
    return f"{prefix} (location not recorded)"


def outside_lanes_message(metres: float, completed_m: float) -> str:
    """OutsideRouteLanesTest's message; result_parser reads the metres back from it."""
    percentage = 100.0 * metres / completed_m if completed_m > 0 else 0.0
    return (
        f"Agent went outside its route lanes for about {round(float(metres), 3)} meters "
        f"({round(percentage, 2)}% of the completed route)"
    )


def _record_infractions(row: RouteRow, events: Sequence[InfractionRow]) -> dict[str, list[str]]:
    """The nine message lists; their lengths are the row's counts (events give locations)."""
    out: dict[str, list[str]] = {}
    known = set(LEADERBOARD_INFRACTION_KEYS)
    for ev in events:
        if ev.kind not in known:
            warnings.warn(
                f"{row.route_id} seed {row.seed}: infraction kind {ev.kind!r} has no leaderboard key", stacklevel=3
            )
    for key in LEADERBOARD_INFRACTION_KEYS:
        if key == "outside_route_lanes":
            m = row.outside_route_lanes_m
            out[key] = [outside_lanes_message(m, 1000.0 * km_driven(row))] if m > 0 else []
            continue
        count = int(getattr(row, key))
        msgs = [infraction_message(e) for e in events if e.kind == key][:count]
        msgs += [_unlocated_message(key)] * (count - len(msgs))
        out[key] = msgs
    return out


def _scores(rows: Sequence[RouteRow]) -> dict[str, float]:
    return {
        "score_composed": _mean([r.DS for r in rows]),
        "score_route": _mean([r.RC for r in rows]),
        "score_penalty": _mean([r.IS for r in rows]),
    }


def build_simulation_results(
    rows: Sequence[RouteRow],
    infractions_by_run: Mapping[tuple[str, int], Sequence[InfractionRow]],
    suite_name: str,
    total_routes: int | None = None,
) -> dict[str, Any]:
    """The leaderboard-1.0 ``simulation_results.json`` content for one policy x mode.

    rows: the route runs (any seeds), ordered here by (seed, route_index); every row
    needs ``route_index >= 0``. infractions_by_run: events keyed by (route_id, seed)
    (``group_infractions``). total_routes: runs expected (default ``len(rows)``); fewer
    rows give ``entry_status = "Finished with missing data"``.
    """
    if len({(r.policy, r.mode) for r in rows}) > 1:
        raise ValueError("simulation_results.json holds one policy x mode; got several")
    bad = [r.route_id for r in rows if r.route_index < 0]
    if bad:
        raise ValueError(f"rows without route_index (needed for RouteScenario_<n>): {bad[:5]}")
    ordered = sorted(rows, key=lambda r: (r.seed, r.route_index))
    records: list[dict[str, Any]] = []
    for i, r in enumerate(ordered):
        records.append(
            {
                "route_id": f"RouteScenario_{r.route_index}",
                "index": i,
                "status": leaderboard_status(r),
                "infractions": _record_infractions(r, infractions_by_run.get((r.route_id, r.seed), ())),
                "scores": {"score_route": r.RC, "score_penalty": r.IS, "score_composed": max(r.DS, 0.0)},
                "meta": {
                    "route_length": r.route_length_m,
                    "duration_game": r.sim_time_s,
                    "duration_system": r.wall_time_s,
                    "route_name": r.route_id,
                    "seed": r.seed,
                },
            }
        )
    per_km = _per_km(ordered)
    global_infractions = {key: per_km[name] for name, key in PER_KM_COLUMNS}
    scores = _scores(ordered)
    failed = [(rec["route_id"], rec["index"], rec["status"]) for rec in records if rec["status"] != STATUS_COMPLETED]
    global_record: dict[str, Any] = {
        "route_id": -1,
        "index": -1,
        "status": STATUS_FAILED if failed else STATUS_COMPLETED,
        "infractions": {key: global_infractions[key] for key in LEADERBOARD_INFRACTION_KEYS},
        "scores": scores,
        "meta": {"exceptions": failed} if failed else {},
    }
    total = len(records) if total_routes is None else int(total_routes)
    if len(records) != total:
        entry_status, eligible = "Finished with missing data", False
    elif any("Agent" in rec["status"] for rec in records):
        entry_status, eligible = "Finished with agent errors", True
    else:
        entry_status, eligible = "Finished", True
    values = [scores["score_composed"], scores["score_route"], scores["score_penalty"]]
    values += [global_infractions[key] for key in LEADERBOARD_INFRACTION_KEYS]  # labels[3:] order
    first = ordered[0] if ordered else None
    return {
        "_checkpoint": {"global_record": global_record, "progress": [len(records), total], "records": records},
        "entry_status": entry_status,
        "eligible": eligible,
        "labels": list(LEADERBOARD_LABELS),
        "values": [f"{v:.3f}" for v in values],
        "sensors": [],
        "harness": {
            "suite": suite_name,
            "policy": first.policy if first else "",
            "mode": first.mode if first else "",
            "scoring": sorted({r.scoring for r in ordered}),
            "harness_version": sorted({r.harness_version for r in ordered}),
            "sumo_version": sorted({r.sumo_version for r in ordered}),
            "config_hash": sorted({r.config_hash for r in ordered}),
        },
    }


def write_simulation_results(
    path: PathLike,
    rows: Sequence[RouteRow],
    infractions_by_run: Mapping[tuple[str, int], Sequence[InfractionRow]],
    suite_name: str,
    total_routes: int | None = None,
) -> None:
    """Write ``simulation_results.json`` atomically (see ``build_simulation_results``).

    NaN (e.g. per-km rates with no km driven) is written as JSON ``NaN``, which Python's
    ``json`` (and so result_parser) reads back.
    """
    data = build_simulation_results(rows, infractions_by_run, suite_name, total_routes)
    _write_atomic(path, (json.dumps(data, indent=4, sort_keys=True) + "\n").encode("utf-8"))


# ---------------------------------------------------------------- routes.xml


def write_routes_xml(
    path: PathLike, suite_name: str, routes: Sequence[tuple[int, Sequence[tuple[float, float]]]]
) -> None:
    """A leaderboard-style routes file: ``<routes><route id="n" town="<suite>"><waypoint x= y= z="0.0"/>``.

    routes: (route_index, [(x, y), ...] world-frame waypoints [m]) per route. The ids are
    the indices, matching the JSON's ``RouteScenario_<n>`` (result_parser joins them by
    the digits of the route id, so ``suite_name`` must be used as the town, not the id).
    """
    root = ET.Element("routes")
    for index, waypoints in sorted(routes, key=lambda r: r[0]):
        route = ET.SubElement(root, "route", {"id": str(int(index)), "town": suite_name})
        for x, y in waypoints:
            ET.SubElement(route, "waypoint", {"x": repr(float(x)), "y": repr(float(y)), "z": "0.0"})
    ET.indent(root)
    data = ET.tostring(root, encoding="utf-8", xml_declaration=True) + b"\n"
    _write_atomic(path, data)
