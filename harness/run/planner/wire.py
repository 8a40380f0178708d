"""The planner process's wire format: pure encode/decode of every message, tested without processes (SPEC §9).

``RemotePolicy(spec, kwargs)`` has the Policy contract (``reset(route)`` / ``plan(obs)``);
behind it a child process (remote.planner_context: a fork server, else ``spawn``) builds the policy with
``policies.make_policy(spec, kwargs)`` and answers one request at a time.

Wire format (no pickle of observations, plans or route info):

- one ``multiprocessing`` Pipe carries small byte messages (``send_bytes`` / ``recv_bytes``);
  each starts with ``<BI`` = (message type, sequence number), then a fixed ``struct`` header
  for its type, then variable parts whose lengths the header gives;
- the BEV goes through one ``multiprocessing.shared_memory`` block that the parent allocates
  for ``C·H·W`` uint8 (re-allocated, and its name re-sent, only when a larger BEV comes);
- ``PLAN`` request: speed, t [f64], command [i32], target point [2 × f32], BEV shape
  [3 × u16], route-ahead length M [u32], flags (channel names / shm name follow), then the
  channel names (UTF-8, ``\\n``-joined, only when they changed), the shm name (only when it
  changed) and the route ahead (float32 [M, 2]);
- ``PLAN_OK`` reply: the child's compute time [ms, f64], T, dims, mode code, think_score,
  flags, T and dims of ``initial_waypoints``, then float32 waypoints [T, dims], the
  initial waypoints and, only with flag ``REP_DIAGNOSTICS``, the plan's diagnostics: their
  count D [u16], D name lengths [u8 each], the names (ASCII, concatenated) and D float64
  values; decoded into ``harness.api.Plan``, whose validation turns NaN/inf or a wrong shape
  (or a bad diagnostic name or value) into ``PlanError``;
- ``RESET`` request: length [m], seed, M, route id and suite (UTF-8), then points
  float32 [M, 2] and commands int8 [M];
- ``ERROR`` reply: kind (exception / invalid plan / build) and a UTF-8 message.
"""

from __future__ import annotations

import math
import signal
import struct
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from harness.api import PLAN_MODES, Observation, Plan, PlanError, RouteInfo

WIRE_VERSION = 2  # 2: PLAN_OK may carry the plan's diagnostics (REP_DIAGNOSTICS)
DEFAULT_TIMEOUT_S = 1.0  # [s] per plan() call (SPEC §9 planner_timeout_s)
START_TIMEOUT_S = 120.0  # [s] for the child to import and build its policy (torch, weights)
RESET_TIMEOUT_S = 30.0  # [s] for reset(route); at least the per-call timeout
CLOSE_TIMEOUT_S = 2.0  # [s] for the child to exit after CLOSE before it is killed
PARENT_POLL_S = 0.5  # [s] how often the child checks that its parent is still alive
MAX_TEXT_BYTES = 4000  # error messages are cut to this many UTF-8 bytes

# message types
MSG_RESET = 1  # parent -> child
MSG_PLAN = 2  # parent -> child
MSG_CLOSE = 3  # parent -> child
MSG_READY = 10  # child -> parent, once, after the policy was built
MSG_OK = 11  # child -> parent, reset done
MSG_PLAN_OK = 12  # child -> parent
MSG_ERROR = 13  # child -> parent

# ERROR kinds
ERR_EXCEPTION = 0  # the policy raised
ERR_INVALID = 1  # the policy returned no valid Plan
ERR_BUILD = 2  # make_policy failed
ERR_PROTOCOL = 3  # the child could not read a request

# flags
REQ_CHANNELS = 1  # PLAN: channel names follow
REQ_SHM = 2  # PLAN: a (new) shared-memory block name follows
REP_THINK_SCORE = 1  # PLAN_OK: think_score is set
REP_INITIAL = 2  # PLAN_OK: initial_waypoints follow
REP_DIAGNOSTICS = 4  # PLAN_OK: the plan's diagnostics follow (count, name lengths, names, float64 values)
READY_PRIVILEGED = 1  # READY: the policy is privileged (SUMO drives)

PREFIX = struct.Struct("<BI")  # type, seq
# PLAN: type, seq, speed [m/s], t [s], command, target x, target y [m], C, H, W [px], M, flags
_PLAN_REQ = struct.Struct("<BIddiffHHHIB")
# PLAN_OK: type, seq, compute [ms], T, dims, mode code, think_score, flags, T_init, dims_init
_PLAN_REP = struct.Struct("<BIdHBBdBHB")
# RESET: type, seq, length [m], seed, M, len(route_id), len(suite) [bytes]
_RESET_REQ = struct.Struct("<BIdqIHH")
_OK = struct.Struct("<BId")  # type, seq, compute [ms]
_READY = struct.Struct("<BIBB")  # type, seq, wire version, flags
_ERROR = struct.Struct("<BIB")  # type, seq, kind; UTF-8 text follows
_U16 = struct.Struct("<H")

_MODE_CODES = {m: i for i, m in enumerate(PLAN_MODES)}  # "instant" 0, "thinking" 1
_UNKNOWN_MODE = 255


class WireError(ValueError):
    """A message that does not follow the wire format."""


class PlannerStartError(RuntimeError):
    """The planner process could not build its policy (or did not start in time)."""


# ---------------------------------------------------------------- codec (pure, tested without processes)


def message_type(msg: bytes) -> int:
    if len(msg) < PREFIX.size:
        raise WireError(f"message of {len(msg)} bytes is shorter than its {PREFIX.size}-byte prefix")
    return int(msg[0])


def _text(s: str) -> bytes:
    return s.encode("utf-8")[:MAX_TEXT_BYTES]


def _take(msg: bytes, offset: int, n: int, what: str) -> tuple[bytes, int]:
    end = offset + n
    if n < 0 or end > len(msg):
        raise WireError(f"message truncated: {what} needs bytes {offset}..{end}, message has {len(msg)}")
    return msg[offset:end], end


def _f32(data: bytes, shape: tuple[int, ...]) -> np.ndarray:
    return np.frombuffer(data, dtype="<f4").reshape(shape).astype(np.float32)  # own, writable copy


@dataclass(frozen=True)
class PlanRequest:
    """A decoded PLAN header (the BEV itself lies in shared memory)."""

    seq: int
    speed: float  # [m/s]
    t: float  # [s]
    command: int
    target_point: np.ndarray  # float32 [2]
    bev_shape: tuple[int, int, int]  # (C, H, W)
    route_ahead: np.ndarray  # float32 [M, 2]
    channels: tuple[str, ...] | None  # None: unchanged since the last request
    shm_name: str | None  # None: the same block as before


def bev_nbytes(shape: Sequence[int]) -> int:
    return int(np.prod(shape, dtype=np.int64)) if len(shape) == 3 else 0


def pack_plan_request(seq: int, obs: Observation, channels: tuple[str, ...] | None = None,
                      shm_name: str | None = None) -> bytes:
    """The PLAN header of ``obs``; the BEV is written separately (``write_bev``)."""
    bev = obs.bev
    if bev.ndim != 3:
        raise WireError(f"observation bev must be [C, H, W], got shape {bev.shape}")
    c, h, w = (int(v) for v in bev.shape)
    if max(c, h, w) > 0xFFFF:
        raise WireError(f"observation bev shape {bev.shape} exceeds the wire's 65535 per dimension")
    tp = np.asarray(obs.target_point, dtype=np.float32).reshape(2)  # [2]
    ra = np.ascontiguousarray(obs.route_ahead, dtype="<f4").reshape(-1, 2)  # [M, 2]
    flags = (REQ_CHANNELS if channels is not None else 0) | (REQ_SHM if shm_name is not None else 0)
    parts = [_PLAN_REQ.pack(MSG_PLAN, seq, float(obs.speed), float(obs.t), int(obs.command), float(tp[0]),
                            float(tp[1]), c, h, w, len(ra), flags)]
    if channels is not None:
        names = "\n".join(channels).encode("utf-8")
        parts += [_U16.pack(len(names)), names]
    if shm_name is not None:
        name = shm_name.encode("utf-8")
        parts += [_U16.pack(len(name)), name]
    parts.append(ra.tobytes())
    return b"".join(parts)


def unpack_plan_request(msg: bytes) -> PlanRequest:
    _, end = _take(msg, 0, _PLAN_REQ.size, "PLAN header")
    kind, seq, speed, t, command, tx, ty, c, h, w, m, flags = _PLAN_REQ.unpack_from(msg)
    if kind != MSG_PLAN:
        raise WireError(f"expected a PLAN message, got type {kind}")
    channels: tuple[str, ...] | None = None
    shm_name: str | None = None
    if flags & REQ_CHANNELS:
        raw, end = _take(msg, end, _U16.size, "channel names length")
        names, end = _take(msg, end, _U16.unpack(raw)[0], "channel names")
        text = names.decode("utf-8")
        channels = tuple(text.split("\n")) if text else ()
    if flags & REQ_SHM:
        raw, end = _take(msg, end, _U16.size, "shm name length")
        name, end = _take(msg, end, _U16.unpack(raw)[0], "shm name")
        shm_name = name.decode("utf-8")
    data, end = _take(msg, end, m * 8, "route_ahead")
    if end != len(msg):
        raise WireError(f"PLAN message has {len(msg) - end} trailing bytes")
    return PlanRequest(seq, speed, t, command, np.array([tx, ty], dtype=np.float32), (c, h, w), _f32(data, (m, 2)),
                       channels, shm_name)


def write_bev(buf: Any, bev: np.ndarray) -> None:
    """Copy uint8 [C, H, W] ``bev`` into the start of ``buf`` (a shared-memory buffer)."""
    n = bev.size
    if n == 0:
        return
    if bev.dtype != np.uint8:
        raise WireError(f"observation bev must be uint8, got {bev.dtype}")
    np.copyto(np.ndarray(bev.shape, dtype=np.uint8, buffer=buf[:n]), bev)


def read_bev(buf: Any, shape: tuple[int, int, int]) -> np.ndarray:
    """An own copy of the uint8 [C, H, W] BEV at the start of ``buf`` (the block is reused)."""
    n = bev_nbytes(shape)
    if n == 0:
        return np.zeros(shape, dtype=np.uint8)
    if buf is None or len(buf) < n:
        raise WireError(f"BEV of shape {shape} needs {n} bytes of shared memory, "
                        f"the block has {0 if buf is None else len(buf)}")
    return np.ndarray(shape, dtype=np.uint8, buffer=buf[:n]).copy()


def observation_from(req: PlanRequest, bev: np.ndarray, channels: tuple[str, ...]) -> Observation:
    return Observation(bev=bev, channels=channels, speed=req.speed, target_point=req.target_point,
                       command=req.command, route_ahead=req.route_ahead, t=req.t)


def _plan_array(value: Any, what: str) -> np.ndarray:
    arr = np.asarray(value, dtype="<f4")
    if arr.ndim != 2:
        raise PlanError(f"plan {what} must have shape [T, 2] or [T, 3], got {arr.shape}")
    if arr.shape[0] > 0xFFFF or arr.shape[1] > 0xFF:
        raise PlanError(f"plan {what} shape {arr.shape} is too large")
    return np.ascontiguousarray(arr)


def _pack_diagnostics(diagnostics: Mapping[str, float]) -> bytes:
    """count [u16], name lengths [u8 × D], names (ASCII), values float64 [D]; PlanError if not encodable."""
    names = [str(n).encode("ascii", errors="replace") for n in diagnostics]
    if len(names) > 0xFFFF or any(len(n) > 0xFF for n in names):
        raise PlanError(f"plan diagnostics ({len(names)} names) too large for the wire")
    values = np.array([float(v) for v in diagnostics.values()], dtype="<f8")  # [D]
    return b"".join((_U16.pack(len(names)), bytes(len(n) for n in names), *names, values.tobytes()))


def _unpack_diagnostics(msg: bytes, offset: int) -> tuple[dict[str, float], int]:
    raw, end = _take(msg, offset, _U16.size, "diagnostics count")
    n = _U16.unpack(raw)[0]
    lengths, end = _take(msg, end, n, "diagnostics name lengths")
    names: list[str] = []
    for length in lengths:
        name, end = _take(msg, end, length, "diagnostics name")
        try:
            names.append(name.decode("ascii"))
        except UnicodeDecodeError:
            raise PlanError(f"plan diagnostics name {name!r} is not ASCII") from None
    data, end = _take(msg, end, 8 * n, "diagnostics values")
    values = np.frombuffer(data, dtype="<f8")  # [D]
    out = dict(zip(names, (float(v) for v in values), strict=True))
    if len(out) != n:
        raise WireError(f"PLAN_OK diagnostics repeat a name: {names}")
    return out, end


def pack_plan_reply(seq: int, plan: Plan, compute_ms: float) -> bytes:
    """PLAN_OK for ``plan``; raises PlanError if its arrays cannot be encoded (not 2-D)."""
    w = _plan_array(plan.waypoints, "waypoints")  # [T, dims]
    flags = 0
    init = np.zeros((0, 0), dtype="<f4")
    if plan.initial_waypoints is not None:
        init = _plan_array(plan.initial_waypoints, "initial_waypoints")  # [T', dims']
        flags |= REP_INITIAL
    score = math.nan
    if plan.think_score is not None:
        score = float(plan.think_score)
        flags |= REP_THINK_SCORE
    diag = b""
    if plan.diagnostics is not None:
        diag = _pack_diagnostics(plan.diagnostics)
        flags |= REP_DIAGNOSTICS
    mode = _MODE_CODES.get(plan.mode, _UNKNOWN_MODE)
    head = _PLAN_REP.pack(MSG_PLAN_OK, seq, float(compute_ms), w.shape[0], w.shape[1], mode, score, flags,
                          init.shape[0], init.shape[1])
    return head + w.tobytes() + init.tobytes() + diag


def unpack_plan_reply(msg: bytes) -> tuple[int, float, Plan]:
    """(seq, child compute time [ms], Plan); PlanError for an invalid plan, WireError for a bad message."""
    _, end = _take(msg, 0, _PLAN_REP.size, "PLAN_OK header")
    kind, seq, compute_ms, t, dims, mode, score, flags, t0, dims0 = _PLAN_REP.unpack_from(msg)
    if kind != MSG_PLAN_OK:
        raise WireError(f"expected a PLAN_OK message, got type {kind}")
    data, end = _take(msg, end, t * dims * 4, "waypoints")
    waypoints = _f32(data, (t, dims))  # [T, dims]
    initial = None
    if flags & REP_INITIAL:
        data, end = _take(msg, end, t0 * dims0 * 4, "initial_waypoints")
        initial = _f32(data, (t0, dims0))  # [T', dims']
    diagnostics = None
    if flags & REP_DIAGNOSTICS:
        diagnostics, end = _unpack_diagnostics(msg, end)
    if end != len(msg):
        raise WireError(f"PLAN_OK message has {len(msg) - end} trailing bytes")
    if mode >= len(PLAN_MODES):
        raise PlanError(f"plan mode must be one of {PLAN_MODES}, got an unknown mode (code {mode})")
    think = float(score) if flags & REP_THINK_SCORE else None
    plan = Plan(waypoints=waypoints, mode=PLAN_MODES[mode], think_score=think, initial_waypoints=initial,
                diagnostics=diagnostics)
    return seq, compute_ms, plan


def pack_reset(seq: int, info: RouteInfo) -> bytes:
    pts = np.ascontiguousarray(info.points, dtype="<f4").reshape(-1, 2)  # [M, 2]
    cmds = np.ascontiguousarray(info.commands, dtype=np.int8).reshape(-1)  # [M]
    if len(cmds) != len(pts):
        raise WireError(f"route info has {len(pts)} points but {len(cmds)} commands")
    rid, suite = info.route_id.encode("utf-8"), info.suite.encode("utf-8")
    head = _RESET_REQ.pack(MSG_RESET, seq, float(info.length_m), int(info.seed), len(pts), len(rid), len(suite))
    return b"".join((head, rid, suite, pts.tobytes(), cmds.tobytes()))


def unpack_reset(msg: bytes) -> tuple[int, RouteInfo]:
    _, end = _take(msg, 0, _RESET_REQ.size, "RESET header")
    kind, seq, length_m, seed, m, n_rid, n_suite = _RESET_REQ.unpack_from(msg)
    if kind != MSG_RESET:
        raise WireError(f"expected a RESET message, got type {kind}")
    rid, end = _take(msg, end, n_rid, "route id")
    suite, end = _take(msg, end, n_suite, "suite")
    pts, end = _take(msg, end, m * 8, "route points")
    cmds, end = _take(msg, end, m, "route commands")
    if end != len(msg):
        raise WireError(f"RESET message has {len(msg) - end} trailing bytes")
    info = RouteInfo(route_id=rid.decode("utf-8"), suite=suite.decode("utf-8"), points=_f32(pts, (m, 2)),
                     commands=np.frombuffer(cmds, dtype=np.int8).copy(), length_m=length_m, seed=seed)
    return seq, info


def pack_error(seq: int, kind: int, text: str) -> bytes:
    return _ERROR.pack(MSG_ERROR, seq, kind) + _text(text)


def unpack_error(msg: bytes) -> tuple[int, int, str]:
    _take(msg, 0, _ERROR.size, "ERROR header")
    mtype, seq, kind = _ERROR.unpack_from(msg)
    if mtype != MSG_ERROR:
        raise WireError(f"expected an ERROR message ({MSG_ERROR}), got type {mtype}")
    return seq, kind, msg[_ERROR.size:].decode("utf-8", errors="replace")


def pack_ok(seq: int, compute_ms: float) -> bytes:
    return _OK.pack(MSG_OK, seq, float(compute_ms))


def pack_ready(privileged: bool) -> bytes:
    return _READY.pack(MSG_READY, 0, WIRE_VERSION, READY_PRIVILEGED if privileged else 0)


def unpack_ready(msg: bytes) -> bool:
    """The policy's ``privileged`` flag; WireError for another wire version."""
    _take(msg, 0, _READY.size, "READY")
    mtype, _, version, flags = _READY.unpack_from(msg)
    if mtype != MSG_READY:
        raise WireError(f"expected a READY message ({MSG_READY}), got type {mtype}")
    if version != WIRE_VERSION:
        raise WireError(f"planner process speaks wire version {version}, this harness {WIRE_VERSION}")
    return bool(flags & READY_PRIVILEGED)


def failure_reason(kind: int, text: str) -> str:
    """The PlannerFailure reason for an ERROR reply."""
    if kind == ERR_INVALID:
        return f"planner invalid plan: {text}"
    if kind == ERR_BUILD:
        return f"planner could not be built: {text}"
    if kind == ERR_PROTOCOL:
        return f"planner protocol error: {text}"
    return f"planner exception: {text}"


def exit_reason(exitcode: int | None) -> str:
    """``planner crashed (exit code -9, SIGKILL)``."""
    if exitcode is not None and exitcode < 0:
        try:
            return f"planner crashed (exit code {exitcode}, {signal.Signals(-exitcode).name})"
        except ValueError:
            pass
    return f"planner crashed (exit code {exitcode})"
