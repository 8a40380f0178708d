"""The planner process itself: builds the policy with ``policies.make_policy`` and answers one request at a time
(``harness.run.planner.wire`` messages), until CLOSE or until its parent is gone.
"""

from __future__ import annotations

import json
import os
import signal
import struct
import sys
import threading
import time
from multiprocessing.connection import Connection
from multiprocessing.shared_memory import SharedMemory
from typing import Any

from harness.api import Plan, PlanError
from harness.run.planner.wire import (
    ERR_BUILD,
    ERR_EXCEPTION,
    ERR_INVALID,
    ERR_PROTOCOL,
    MSG_CLOSE,
    MSG_PLAN,
    MSG_RESET,
    PARENT_POLL_S,
    PREFIX,
    WireError,
    observation_from,
    pack_error,
    pack_ok,
    pack_plan_reply,
    pack_ready,
    read_bev,
    unpack_plan_request,
    unpack_reset,
)

# ---------------------------------------------------------------- the child process


def _watch_parent(parent_pid: int) -> None:
    """Exit when the parent is gone (it was SIGKILLed and cannot close us).

    A spawned child's parent is ``parent_pid``. A child of the fork server (remote.planner_context) has the
    server as its parent, which exits when ``parent_pid`` does: either way, the parent process changing means
    the one that started us is gone. (Waiting for a request, the child also sees the pipe close.)"""
    start_ppid = os.getppid()
    if start_ppid != parent_pid and not _alive(parent_pid):
        os._exit(0)
    while True:
        time.sleep(PARENT_POLL_S)
        if os.getppid() != start_ppid:
            os._exit(0)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # it exists, under another user
        return True
    return True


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
                reply = pack_error(PREFIX.unpack_from(msg)[1] if len(msg) >= PREFIX.size else 0, ERR_PROTOCOL,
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


def child_main(conn: Connection, spec: str, kwargs_json: str, torch_threads: int, parent_pid: int) -> None:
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
