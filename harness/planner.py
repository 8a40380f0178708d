"""The planner process: ``RemotePolicy`` runs a policy in its own process (SPEC §1, §9).

``RemotePolicy(spec, kwargs)`` has the Policy contract (``reset(route)`` / ``plan(obs)``);
behind it a child process (multiprocessing ``spawn``) builds the policy with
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
  flags, T and dims of ``initial_waypoints``, then float32 waypoints [T, dims] and the
  initial waypoints; decoded into ``harness.api.Plan``, whose validation turns NaN/inf or a
  wrong shape into ``PlanError``;
- ``RESET`` request: length [m], seed, M, route id and suite (UTF-8), then points
  float32 [M, 2] and commands int8 [M];
- ``ERROR`` reply: kind (exception / invalid plan / build) and a UTF-8 message.

Faults become ``harness.episode.PlannerFailure`` with a reason the route's row keeps
(``Failed - planner ...``): the child died (``planner crashed (exit code -9, SIGKILL)``),
a plan took longer than ``timeout_s`` (``planner timed out after 1.0 s``, the child is
killed), the policy raised (``planner exception: ...``) or its plan is invalid
(``planner invalid plan: ...``). After any failure the child is gone; the next ``reset``
starts a fresh one.
"""

from __future__ import annotations

import json
import math
import os
import signal
import struct
import sys
import threading
import time
import weakref
from collections.abc import Sequence
from dataclasses import dataclass
from multiprocessing import get_context
from multiprocessing.connection import Connection, wait
from multiprocessing.shared_memory import SharedMemory
from pathlib import Path
from typing import Any

import numpy as np

from harness.api import PLAN_MODES, Observation, Plan, PlanError, RouteInfo

WIRE_VERSION = 1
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
READY_PRIVILEGED = 1  # READY: the policy is privileged (SUMO drives)

_PREFIX = struct.Struct("<BI")  # type, seq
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
    if len(msg) < _PREFIX.size:
        raise WireError(f"message of {len(msg)} bytes is shorter than its {_PREFIX.size}-byte prefix")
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
    mode = _MODE_CODES.get(plan.mode, _UNKNOWN_MODE)
    head = _PLAN_REP.pack(MSG_PLAN_OK, seq, float(compute_ms), w.shape[0], w.shape[1], mode, score, flags,
                          init.shape[0], init.shape[1])
    return head + w.tobytes() + init.tobytes()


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
    if end != len(msg):
        raise WireError(f"PLAN_OK message has {len(msg) - end} trailing bytes")
    if mode >= len(PLAN_MODES):
        raise PlanError(f"plan mode must be one of {PLAN_MODES}, got an unknown mode (code {mode})")
    think = float(score) if flags & REP_THINK_SCORE else None
    plan = Plan(waypoints=waypoints, mode=PLAN_MODES[mode], think_score=think, initial_waypoints=initial)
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
    _, seq, kind = _ERROR.unpack_from(msg)
    return seq, kind, msg[_ERROR.size:].decode("utf-8", errors="replace")


def pack_ok(seq: int, compute_ms: float) -> bytes:
    return _OK.pack(MSG_OK, seq, float(compute_ms))


def pack_ready(privileged: bool) -> bytes:
    return _READY.pack(MSG_READY, 0, WIRE_VERSION, READY_PRIVILEGED if privileged else 0)


def unpack_ready(msg: bytes) -> bool:
    """The policy's ``privileged`` flag; WireError for another wire version."""
    _take(msg, 0, _READY.size, "READY")
    _, _, version, flags = _READY.unpack_from(msg)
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


# ---------------------------------------------------------------- the child process


def _watch_parent(parent_pid: int) -> None:
    """Exit when the parent is gone (it was SIGKILLed and cannot close us)."""
    while True:
        time.sleep(PARENT_POLL_S)
        if os.getppid() != parent_pid:
            os._exit(0)


def _limit_threads(n: int) -> None:
    """Fixed thread counts (determinism, SPEC §9): for libraries imported later, and torch if loaded."""
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        os.environ[var] = str(n)


def _set_torch_threads(n: int, kwargs: dict[str, Any]) -> None:
    torch = sys.modules.get("torch")  # only if the policy uses it: importing torch costs ≈ 2 s
    if torch is not None and "threads" not in kwargs:
        torch.set_num_threads(n)


def _error_text(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}"


class _Child:
    """The child's request loop around one policy."""

    def __init__(self, conn: Connection, policy: Any) -> None:
        self.conn = conn
        self.policy = policy
        self.shm: SharedMemory | None = None
        self.channels: tuple[str, ...] = ()

    def serve(self) -> None:
        while True:
            try:
                msg = self.conn.recv_bytes()
            except (EOFError, OSError):
                return
            kind = msg[0] if msg else -1
            if kind == MSG_CLOSE:
                return
            try:
                reply = self._reset(msg) if kind == MSG_RESET else self._plan(msg) if kind == MSG_PLAN else None
            except (WireError, ValueError, struct.error) as exc:
                reply = pack_error(_PREFIX.unpack_from(msg)[1] if len(msg) >= _PREFIX.size else 0, ERR_PROTOCOL,
                                   _error_text(exc))
            if reply is None:
                reply = pack_error(0, ERR_PROTOCOL, f"unknown message type {kind}")
            self.conn.send_bytes(reply)

    def close(self) -> None:
        if self.shm is not None:
            self.shm.close()
            self.shm = None

    def _reset(self, msg: bytes) -> bytes:
        seq, info = unpack_reset(msg)
        t0 = time.perf_counter()
        try:
            self.policy.reset(info)
        except Exception as exc:  # noqa: BLE001 - reported to the parent, which fails the route
            return pack_error(seq, ERR_EXCEPTION, _error_text(exc))
        return pack_ok(seq, (time.perf_counter() - t0) * 1e3)

    def _plan(self, msg: bytes) -> bytes:
        req = unpack_plan_request(msg)
        if req.shm_name is not None:
            self.close()
            self.shm = SharedMemory(name=req.shm_name)
        if req.channels is not None:
            self.channels = req.channels
        bev = read_bev(self.shm.buf if self.shm is not None else None, req.bev_shape)  # uint8 [C, H, W]
        obs = observation_from(req, bev, self.channels)
        t0 = time.perf_counter()
        try:
            plan = self.policy.plan(obs)
        except PlanError as exc:
            return pack_error(req.seq, ERR_INVALID, str(exc))
        except Exception as exc:  # noqa: BLE001 - reported to the parent, which fails the route
            return pack_error(req.seq, ERR_EXCEPTION, _error_text(exc))
        compute_ms = (time.perf_counter() - t0) * 1e3
        if not isinstance(plan, Plan):
            return pack_error(req.seq, ERR_INVALID, f"returned {type(plan).__name__}, not Plan")
        try:
            return pack_plan_reply(req.seq, plan, compute_ms)
        except (PlanError, ValueError, TypeError) as exc:
            return pack_error(req.seq, ERR_INVALID, str(exc))


def _child_main(conn: Connection, spec: str, kwargs_json: str, torch_threads: int, parent_pid: int) -> None:
    """Entry point of the planner process."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl+C is for the parent, which then closes us
    threading.Thread(target=_watch_parent, args=(parent_pid,), daemon=True, name="parent-watch").start()
    _limit_threads(torch_threads)
    kwargs = json.loads(kwargs_json)
    try:
        from policies import make_policy

        policy = make_policy(spec, kwargs)
        _set_torch_threads(torch_threads, kwargs)
    except Exception as exc:  # noqa: BLE001 - reported to the parent
        conn.send_bytes(pack_error(0, ERR_BUILD, _error_text(exc)))
        return
    conn.send_bytes(pack_ready(bool(getattr(policy, "privileged", False))))
    child = _Child(conn, policy)
    try:
        child.serve()
    finally:
        child.close()
        close = getattr(policy, "close", None)
        if callable(close):
            close()


# ---------------------------------------------------------------- the parent side


@dataclass(frozen=True)
class PlannerStats:
    """Per-route timing of a RemotePolicy (harness-side latency is in routes.csv planner_ms_*)."""

    calls: int
    compute_ms_mean: float  # [ms] inside the child, around policy.plan()
    ipc_ms_mean: float  # [ms] round trip minus compute: encode, shm copy, pipe, decode, validation


def _release(proc: Any, conn: Connection, shm: SharedMemory | None) -> None:
    """Kill the child and free the block (also run by the finalizer of a RemotePolicy never closed)."""
    try:
        conn.close()
    except OSError:
        pass
    if proc.is_alive():
        proc.kill()
    proc.join(timeout=CLOSE_TIMEOUT_S)
    if shm is not None:
        shm.close()
        try:
            shm.unlink()
        except FileNotFoundError:
            pass


class RemotePolicy:
    """A policy in its own process, with a timeout per call (SPEC §1, §9; STYLE lesson 5).

    ``spec`` and ``kwargs`` are what ``policies.make_policy`` takes (kwargs must be
    JSON-serializable: they cross the process boundary as JSON). ``timeout_s`` bounds
    every ``plan()``; ``torch_threads`` fixes the child's intra-op threads.
    """

    def __init__(self, spec: str, kwargs: dict[str, Any] | None = None, timeout_s: float = DEFAULT_TIMEOUT_S,
                 torch_threads: int = 1, start_timeout_s: float = START_TIMEOUT_S) -> None:
        if not timeout_s > 0:
            raise ValueError(f"timeout_s must be > 0, got {timeout_s}")
        if torch_threads < 1:
            raise ValueError(f"torch_threads must be >= 1, got {torch_threads}")
        self.spec = spec
        self.kwargs = dict(kwargs or {})
        try:
            self._kwargs_json = json.dumps(self.kwargs)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"policy kwargs must be JSON-serializable to reach the planner process: {exc}") from exc
        self.timeout_s = float(timeout_s)
        self.torch_threads = int(torch_threads)
        self.start_timeout_s = float(start_timeout_s)
        self.privileged = False
        self._proc: Any = None
        self._conn: Connection | None = None
        self._shm: SharedMemory | None = None
        self._finalizer: Any = None
        self._sent_channels: tuple[str, ...] | None = None
        self._seq = 0
        self._compute_ms: list[float] = []
        self._rtt_ms: list[float] = []
        self.restarts = 0  # children started after the first
        self._start()

    # ------------------------------------------------------------ lifecycle

    def _start(self) -> None:
        ctx = get_context("spawn")
        parent, child = ctx.Pipe(duplex=True)
        proc = ctx.Process(target=_child_main, name=f"planner:{self.spec}", daemon=True,
                           args=(child, self.spec, self._kwargs_json, self.torch_threads, os.getpid()))
        proc.start()
        child.close()
        self._proc, self._conn = proc, parent
        self._shm = None
        self._sent_channels = None
        self._finalizer = weakref.finalize(self, _release, proc, parent, None)
        try:
            msg = self._recv(self.start_timeout_s, "starting")
            if message_type(msg) == MSG_ERROR:
                raise PlannerStartError(unpack_error(msg)[2])
            if message_type(msg) != MSG_READY:
                raise PlannerStartError(f"planner process sent message type {message_type(msg)} instead of READY")
            self.privileged = unpack_ready(msg)
        except BaseException as exc:
            self._stop()
            if isinstance(exc, PlannerStartError):
                raise
            raise PlannerStartError(str(exc)) from exc

    def _stop(self) -> None:
        """Kill the child now (after a failure); the next reset() starts a new one."""
        if self._proc is None:
            return
        if self._finalizer is not None:
            self._finalizer.detach()
        assert self._conn is not None
        _release(self._proc, self._conn, self._shm)
        self._proc = self._conn = self._shm = None

    def close(self) -> None:
        """Ask the child to exit, then make sure it did; frees the shared memory. Idempotent."""
        if self._proc is None:
            return
        assert self._conn is not None
        try:
            self._conn.send_bytes(_PREFIX.pack(MSG_CLOSE, self._seq))
        except (BrokenPipeError, OSError):
            pass
        self._proc.join(timeout=CLOSE_TIMEOUT_S)
        self._stop()

    def __enter__(self) -> RemotePolicy:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def pid(self) -> int | None:
        return None if self._proc is None else int(self._proc.pid)

    # ------------------------------------------------------------ transport

    def _fail(self, reason: str) -> Exception:
        from harness.episode import PlannerFailure

        self._stop()
        return PlannerFailure(reason)

    def _send(self, msg: bytes) -> None:
        assert self._conn is not None and self._proc is not None
        try:
            self._conn.send_bytes(msg)
        except (BrokenPipeError, ConnectionResetError, OSError):
            self._proc.join(timeout=CLOSE_TIMEOUT_S)
            raise self._fail(exit_reason(self._proc.exitcode)) from None

    def _recv(self, timeout_s: float, what: str) -> bytes:
        assert self._conn is not None and self._proc is not None
        ready = wait([self._conn, self._proc.sentinel], timeout_s)
        if self._conn in ready:
            try:
                return self._conn.recv_bytes()
            except (EOFError, OSError):
                pass
        elif not ready:
            if what == "starting":
                raise PlannerStartError(f"planner process did not start within {timeout_s!r} s")
            raise self._fail(f"planner timed out after {float(timeout_s)!r} s" + ("" if what == "plan" else f" ({what})"))
        self._proc.join(timeout=CLOSE_TIMEOUT_S)  # the child died (EOF or its sentinel)
        if what == "starting":
            raise PlannerStartError(exit_reason(self._proc.exitcode))
        raise self._fail(exit_reason(self._proc.exitcode))

    def _reply(self, msg: bytes, seq: int, expected: int) -> bytes:
        kind = message_type(msg)
        if kind == MSG_ERROR:
            _, err, text = unpack_error(msg)
            raise self._fail(failure_reason(err, text))
        if kind != expected or _PREFIX.unpack_from(msg)[1] != seq:
            raise self._fail(f"planner protocol error: got message type {kind} seq {_PREFIX.unpack_from(msg)[1]}, "
                             f"expected type {expected} seq {seq}")
        return msg

    # ------------------------------------------------------------ Policy contract

    def reset(self, route: RouteInfo) -> None:
        if self._proc is None:
            self.restarts += 1
            try:
                self._start()
            except PlannerStartError as exc:
                raise self._fail(f"planner could not be restarted: {exc}") from exc
        self._compute_ms.clear()
        self._rtt_ms.clear()
        self._seq += 1
        self._send(pack_reset(self._seq, route))
        self._reply(self._recv(max(RESET_TIMEOUT_S, self.timeout_s), "reset"), self._seq, MSG_OK)

    def plan(self, obs: Observation) -> Plan:
        if self._proc is None:
            from harness.episode import PlannerFailure

            raise PlannerFailure("planner not running (it failed before; call reset() to restart it)")
        t0 = time.perf_counter()
        self._seq += 1
        msg = pack_plan_request(self._seq, obs, *self._prepare(obs))
        self._send(msg)
        reply = self._reply(self._recv(self.timeout_s, "plan"), self._seq, MSG_PLAN_OK)
        try:
            _, compute_ms, plan = unpack_plan_reply(reply)
        except (PlanError, WireError) as exc:
            raise self._fail(f"planner invalid plan: {exc}") from exc
        self._rtt_ms.append((time.perf_counter() - t0) * 1e3)
        self._compute_ms.append(compute_ms)
        return plan

    def _prepare(self, obs: Observation) -> tuple[tuple[str, ...] | None, str | None]:
        """Write the BEV into shared memory; (channels to send or None, new shm name or None)."""
        channels = tuple(obs.channels)
        send_channels = channels if channels != self._sent_channels else None
        self._sent_channels = channels
        bev = np.asarray(obs.bev)  # uint8 [C, H, W]
        new_name = None
        if bev.size > 0:
            if self._shm is None or self._shm.size < bev.size:
                old = self._shm
                self._shm = SharedMemory(create=True, size=bev.size)
                new_name = self._shm.name
                assert self._finalizer is not None and self._proc is not None and self._conn is not None
                self._finalizer.detach()
                self._finalizer = weakref.finalize(self, _release, self._proc, self._conn, self._shm)
                if old is not None:  # the child re-attaches to the new block by name before using it
                    old.close()
                    old.unlink()
            write_bev(self._shm.buf, bev)
        return send_channels, new_name

    # ------------------------------------------------------------ statistics

    def stats(self) -> PlannerStats:
        """Timing of the plan() calls since the last reset()."""
        n = len(self._rtt_ms)
        if n == 0:
            return PlannerStats(0, math.nan, math.nan)
        compute = np.asarray(self._compute_ms)  # [n] [ms]
        ipc = np.asarray(self._rtt_ms) - compute  # [n] [ms]
        return PlannerStats(n, float(compute.mean()), float(ipc.mean()))


# ---------------------------------------------------------------- planner_stats.csv

PLANNER_STATS_COLUMNS = ("route_id", "seed", "compute_ms_mean", "ipc_ms_mean", "calls")


def append_planner_stats(path: Path | str, route_id: str, seed: int, stats: PlannerStats) -> None:
    """Append one route run's planner timing to planner_stats.csv (atomic, as routes.csv)."""
    from harness.report import _append, _encode

    Path(path).parent.mkdir(parents=True, exist_ok=True)
    _append(path, PLANNER_STATS_COLUMNS,
            _encode((route_id, int(seed), float(stats.compute_ms_mean), float(stats.ipc_ms_mean), int(stats.calls))))


def read_planner_stats(path: Path | str) -> list[dict[str, str]]:
    """The complete rows of a planner_stats.csv ([] if missing)."""
    from harness.report import _read_records

    return _read_records(path, PLANNER_STATS_COLUMNS)


def prune_planner_stats(path: Path | str, finished: set[tuple[str, int]]) -> None:
    """Keep only rows of finished (route_id, seed) route runs (``--resume``), rewriting atomically."""
    from harness.report import _encode, _write_atomic

    rows = read_planner_stats(path)
    keep = [r for r in rows if (r["route_id"], int(r["seed"])) in finished]
    if len(keep) != len(rows):
        body = b"".join(_encode(r[c] for c in PLANNER_STATS_COLUMNS) for r in keep)
        _write_atomic(path, _encode(PLANNER_STATS_COLUMNS) + body)
