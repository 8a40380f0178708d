"""``RemotePolicy``: a policy in its own process (started from a fork server, else ``spawn``), with the Policy contract and a
timeout per call (SPEC §1, §9).

Faults become ``harness.run.episode.PlannerFailure`` with a reason the route's row keeps
(``Failed - planner ...``): the child died (``planner crashed (exit code -9, SIGKILL)``),
a plan took longer than ``timeout_s`` (``planner timed out after 1.0 s``, the child is
killed), the policy raised (``planner exception: ...``) or its plan is invalid
(``planner invalid plan: ...``). After any failure the child is gone; the next ``reset``
starts a fresh one.
"""

from __future__ import annotations

import json
import math
import multiprocessing
import os
import time
import weakref
from dataclasses import dataclass
from multiprocessing import get_context
from multiprocessing.connection import Connection, wait
from multiprocessing.shared_memory import SharedMemory
from typing import Any

import numpy as np

from harness.api import Observation, Plan, PlanError, RouteInfo
from harness.run.planner.child import child_main
from harness.run.planner.wire import (
    CLOSE_TIMEOUT_S,
    DEFAULT_TIMEOUT_S,
    MSG_CLOSE,
    MSG_ERROR,
    MSG_OK,
    MSG_PLAN_OK,
    MSG_READY,
    PREFIX,
    RESET_TIMEOUT_S,
    START_TIMEOUT_S,
    PlannerStartError,
    WireError,
    exit_reason,
    failure_reason,
    message_type,
    pack_plan_request,
    pack_reset,
    unpack_error,
    unpack_plan_reply,
    unpack_ready,
    write_bev,
)

# ---------------------------------------------------------------- the parent side

# What the planner processes' fork server imports once, so that each planner process starts without paying for
# it (torch's import is ≈ 1.6 s of CPU, every route): the heavy dependencies of the learned policies.
FORKSERVER_PRELOAD = ("numpy", "torch", "cv2")


def planner_context() -> Any:
    """The multiprocessing context planner processes start from: a fork server (POSIX) that has imported
    FORKSERVER_PRELOAD, one per process that starts planners, started with the first; else ``spawn``.

    Each route still gets a process of its own, with nothing of another route's policy in it: the fork server
    only imports modules and never runs a policy, so a plan is the same bit for bit either way (pinned by
    tests/integration/test_planner_start.py). The child sets its thread counts itself (child.py)."""
    if "forkserver" not in multiprocessing.get_all_start_methods():
        return get_context("spawn")
    ctx = get_context("forkserver")
    ctx.set_forkserver_preload(list(FORKSERVER_PRELOAD))  # read when the fork server starts (once)
    return ctx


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
        ctx = planner_context()
        parent, child = ctx.Pipe(duplex=True)
        proc = ctx.Process(target=child_main, name=f"planner:{self.spec}", daemon=True,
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
            self._conn.send_bytes(PREFIX.pack(MSG_CLOSE, self._seq))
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
        from harness.run.episode import PlannerFailure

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
        if kind != expected or PREFIX.unpack_from(msg)[1] != seq:
            raise self._fail(f"planner protocol error: got message type {kind} seq {PREFIX.unpack_from(msg)[1]}, "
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
            from harness.run.episode import PlannerFailure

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
