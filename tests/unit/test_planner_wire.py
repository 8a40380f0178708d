"""The planner wire format (harness.run.planner.wire): encode/decode round trips, no processes."""

from __future__ import annotations

import struct
from multiprocessing.shared_memory import SharedMemory

import numpy as np
import pytest

from harness.api import Observation, Plan, PlanError, RouteInfo
from harness.run.planner import wire
from harness.sense.bev import CHANNELS


def _obs(rng: np.random.Generator, c: int = len(CHANNELS), size: int = 32, m: int = 64) -> Observation:
    return Observation(
        bev=rng.integers(0, 256, (c, size, size), dtype=np.uint8),
        channels=CHANNELS[:c],
        speed=float(rng.uniform(0, 14)) + 1e-12,  # a float64 the wire must keep exactly
        target_point=rng.normal(size=2).astype(np.float32) * 30,
        command=3,
        route_ahead=rng.normal(size=(m, 2)).astype(np.float32) * 20,
        t=12.3456789012345,
    )


def _round_trip(obs: Observation, buf: bytearray, channels: tuple[str, ...] | None, shm: str | None
                ) -> tuple[wire.PlanRequest, Observation]:
    msg = wire.pack_plan_request(7, obs, channels, shm)
    wire.write_bev(memoryview(buf), obs.bev)
    req = wire.unpack_plan_request(msg)
    bev = wire.read_bev(memoryview(buf), req.bev_shape)
    return req, wire.observation_from(req, bev, req.channels if req.channels is not None else ())


def test_plan_request_round_trip_is_exact() -> None:
    obs = _obs(np.random.default_rng(0))
    buf = bytearray(obs.bev.size)
    req, back = _round_trip(obs, buf, tuple(obs.channels), "psm_test")
    assert req.seq == 7 and req.shm_name == "psm_test" and req.channels == tuple(CHANNELS)
    assert back.speed == obs.speed and back.t == obs.t and back.command == obs.command
    assert back.bev.dtype == np.uint8 and np.array_equal(back.bev, obs.bev)
    for name in ("target_point", "route_ahead"):
        a, b = getattr(back, name), getattr(obs, name)
        assert a.dtype == np.float32 and a.shape == b.shape and a.tobytes() == b.tobytes(), name
    assert back.channels == obs.channels


def test_plan_request_is_the_documented_struct_layout_byte_for_byte() -> None:
    obs = _obs(np.random.default_rng(1), m=5)
    msg = wire.pack_plan_request(1, obs)  # channels and shm unchanged: header + route only
    tp = obs.target_point
    # the module docstring's layout, written out here: type, seq, speed, t [f64], command [i32],
    # target x, y [f32], C, H, W [u16], M [u32], flags [u8], then the route ahead float32 [M, 2]
    head = struct.pack("<BIddiffHHHIB", 2, 1, obs.speed, obs.t, 3, float(tp[0]), float(tp[1]), len(CHANNELS), 32, 32,
                       5, 0)
    assert msg == head + obs.route_ahead.astype("<f4").tobytes()
    req = wire.unpack_plan_request(msg)
    assert req.channels is None and req.shm_name is None
    reply = wire.pack_plan_reply(1, Plan(np.ones((8, 2), np.float32)), 0.5)
    # type, seq, compute [ms, f64], T [u16], dims, mode [u8], think_score [f64], flags [u8], T', dims' [u16, u8]
    want = struct.pack("<BIdHBBdBHB", 12, 1, 0.5, 8, 2, 0, float("nan"), 0, 0, 0) + np.ones(16, "<f4").tobytes()
    assert reply == want


def _every_message() -> list[tuple[bytes, object]]:
    """(message, its decoder) for every message type the parent and the child exchange."""
    rng = np.random.default_rng(11)
    obs = _obs(rng)
    plan = Plan(rng.normal(size=(8, 3)).astype(np.float32), mode="thinking", think_score=0.4,
                initial_waypoints=rng.normal(size=(8, 3)).astype(np.float32))
    info = RouteInfo("r", "s", rng.normal(size=(30, 2)).astype(np.float32), np.zeros(30, np.int8), 29.0, 3)
    return [(wire.pack_plan_request(1, obs, tuple(obs.channels), "psm_x"), wire.unpack_plan_request),
            (wire.pack_plan_reply(2, plan, 3.5), wire.unpack_plan_reply),
            (wire.pack_reset(3, info), wire.unpack_reset),
            (wire.pack_ready(True), wire.unpack_ready),
            (wire.pack_error(4, wire.ERR_EXCEPTION, "RuntimeError: x"), wire.unpack_error),
            (wire.pack_ok(5, 1.0), lambda m: wire.PREFIX.unpack_from(m))]


def _forbid_pickle(monkeypatch: pytest.MonkeyPatch) -> None:
    import pickle
    from multiprocessing.reduction import ForkingPickler

    def refuse(*args: object, **kwargs: object) -> None:
        raise AssertionError("the wire format pickled or unpickled something")

    for name in ("dumps", "loads", "dump", "load", "Pickler", "Unpickler"):
        monkeypatch.setattr(pickle, name, refuse)
    monkeypatch.setattr(ForkingPickler, "dumps", refuse)
    monkeypatch.setattr(ForkingPickler, "loads", refuse)


def test_encoding_and_decoding_every_message_never_touches_pickle(monkeypatch: pytest.MonkeyPatch) -> None:
    _forbid_pickle(monkeypatch)
    for msg, decode in _every_message():
        assert isinstance(msg, bytes)
        decode(msg)  # type: ignore[operator]
    obs = _obs(np.random.default_rng(12))
    buf = bytearray(obs.bev.size)
    _, back = _round_trip(obs, buf, tuple(obs.channels), "psm_y")
    assert np.array_equal(back.bev, obs.bev)


@pytest.mark.parametrize("protocol", [2, 4, 5])
def test_decoders_refuse_a_pickled_object(protocol: int) -> None:
    import pickle

    rng = np.random.default_rng(13)
    obs = _obs(rng, size=4)
    plan = Plan(np.ones((8, 2), np.float32))
    info = RouteInfo("r", "s", np.zeros((3, 2), np.float32), np.zeros(3, np.int8), 2.0, 0)
    for decode, value in ((wire.unpack_plan_request, obs), (wire.unpack_plan_reply, plan),
                          (wire.unpack_reset, info), (wire.unpack_ready, True)):
        blob = pickle.dumps(value, protocol=protocol)
        with pytest.raises(wire.WireError):
            decode(blob)


def test_read_bev_copies_out_of_the_reused_block() -> None:
    obs = _obs(np.random.default_rng(2))
    buf = bytearray(obs.bev.size)
    _, back = _round_trip(obs, buf, None, None)
    buf[:] = b"\x00" * len(buf)  # the parent writes the next BEV into the same block
    assert np.array_equal(back.bev, obs.bev), "a policy keeping old observations must not see them change"


def test_bev_through_real_shared_memory() -> None:
    obs = _obs(np.random.default_rng(3), size=128)
    shm = SharedMemory(create=True, size=obs.bev.size)
    try:
        wire.write_bev(shm.buf, obs.bev)
        back = wire.read_bev(shm.buf, tuple(obs.bev.shape))  # type: ignore[arg-type]
        assert np.array_equal(back, obs.bev)
        with pytest.raises(wire.WireError, match="needs"):
            wire.read_bev(shm.buf, (len(CHANNELS) + 1, 128, 128))
    finally:
        shm.close()
        shm.unlink()


def test_empty_bev_and_route_ahead() -> None:
    obs = Observation(np.zeros((0, 0, 0), np.uint8), (), 0.0, np.zeros(2, np.float32), 0,
                      np.zeros((0, 2), np.float32), 0.0)
    req, back = _round_trip(obs, bytearray(0), (), None)
    assert req.channels == () and back.bev.shape == (0, 0, 0) and back.route_ahead.shape == (0, 2)


@pytest.mark.parametrize("dims", [2, 3])
@pytest.mark.parametrize("score", [None, 0.73])
def test_plan_reply_round_trip(dims: int, score: float | None) -> None:
    rng = np.random.default_rng(dims)
    w = rng.normal(size=(8, dims)).astype(np.float32)
    init = rng.normal(size=(8, dims)).astype(np.float32)
    plan = Plan(w, mode="thinking" if score else "instant", think_score=score, initial_waypoints=init)
    msg = wire.pack_plan_reply(9, plan, compute_ms=1.25)
    assert len(msg) == wire._PLAN_REP.size + 2 * 8 * dims * 4
    seq, compute_ms, back = wire.unpack_plan_reply(msg)
    assert (seq, compute_ms) == (9, 1.25)
    assert back.waypoints.tobytes() == plan.waypoints.tobytes() and back.waypoints.shape == (8, dims)
    assert back.mode == plan.mode and back.think_score == plan.think_score
    assert back.initial_waypoints is not None and back.initial_waypoints.tobytes() == init.tobytes()


@pytest.mark.parametrize("diagnostics", [None, {}, {"imag_nerr_rollout_k1": 0.123456789012345, "imag_calls": 41.0,
                                                    "imag_erank": float("nan"), "x" * 64: -1e300}])
def test_plan_reply_round_trip_with_and_without_diagnostics(diagnostics: dict[str, float] | None) -> None:
    w = np.random.default_rng(4).normal(size=(8, 3)).astype(np.float32)
    plan = Plan(w, mode="thinking", think_score=0.9, initial_waypoints=w, diagnostics=diagnostics)
    msg = wire.pack_plan_reply(3, plan, compute_ms=2.0)
    _, _, back = wire.unpack_plan_reply(msg)
    assert back.waypoints.tobytes() == w.tobytes() and back.think_score == 0.9
    if diagnostics is None:
        assert back.diagnostics is None
        assert msg == wire.pack_plan_reply(3, Plan(w, "thinking", 0.9, w), 2.0), "no diagnostics: the bytes of before"
        return
    assert back.diagnostics is not None and list(back.diagnostics) == list(diagnostics), "names and order kept"
    for name, value in diagnostics.items():  # float64 exactly, NaN stays NaN
        assert np.float64(back.diagnostics[name]).tobytes() == np.float64(value).tobytes(), name


def test_plan_reply_diagnostics_are_the_documented_layout_byte_for_byte() -> None:
    plan = Plan(np.ones((8, 2), np.float32), diagnostics={"ab": 1.5, "c": -2.0})
    msg = wire.pack_plan_reply(1, plan, 0.5)
    head = struct.pack("<BIdHBBdBHB", 12, 1, 0.5, 8, 2, 0, float("nan"), wire.REP_DIAGNOSTICS, 0, 0)
    # count [u16], name lengths [u8 each], the names, then float64 values
    tail = struct.pack("<H", 2) + bytes([2, 1]) + b"abc" + struct.pack("<dd", 1.5, -2.0)
    assert msg == head + np.ones(16, "<f4").tobytes() + tail


def test_truncated_padded_or_bad_diagnostics_are_errors() -> None:
    plan = Plan(np.ones((8, 2), np.float32), diagnostics={"ab": 1.5, "c": -2.0})
    msg = wire.pack_plan_reply(1, plan, 0.5)
    for bad in (msg[:-1], msg[:-16], msg + b"\x00"):
        with pytest.raises(wire.WireError):
            wire.unpack_plan_reply(bad)
    names = msg.index(b"abc")
    twice = msg[:names - 2] + bytes([1, 1]) + b"aa" + msg[names + 3:-16] + struct.pack("<dd", 1.0, 2.0)
    with pytest.raises(wire.WireError, match="repeat"):
        wire.unpack_plan_reply(twice)  # names "a", "a"
    with pytest.raises(PlanError, match="ASCII identifier"):
        wire.unpack_plan_reply(msg[:names] + b"a-c" + msg[names + 3:])  # "a-" is no identifier
    values = len(msg) - 16
    inf = msg[:values] + struct.pack("<dd", float("inf"), 0.0)
    with pytest.raises(PlanError, match="finite or NaN"):
        wire.unpack_plan_reply(inf)


def test_plan_reply_without_initial_waypoints() -> None:
    plan = Plan(np.ones((4, 2), np.float32))
    _, _, back = wire.unpack_plan_reply(wire.pack_plan_reply(1, plan, 0.0))
    assert back.initial_waypoints is None and back.think_score is None and back.mode == "instant"


def _corrupted(value: float) -> Plan:
    plan = Plan(np.ones((8, 2), np.float32))
    plan.waypoints[2, 1] = value  # a policy mutating its validated plan afterwards
    return plan


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_decoded_nan_or_inf_plan_is_a_plan_error(value: float) -> None:
    msg = wire.pack_plan_reply(1, _corrupted(value), 0.0)
    with pytest.raises(PlanError, match="NaN or inf"):
        wire.unpack_plan_reply(msg)


def test_decoded_wrong_shape_or_mode_is_a_plan_error() -> None:
    plan = Plan(np.ones((8, 2), np.float32))
    object.__setattr__(plan, "waypoints", np.ones((8, 4), np.float32))
    with pytest.raises(PlanError, match="shape"):
        wire.unpack_plan_reply(wire.pack_plan_reply(1, plan, 0.0))
    object.__setattr__(plan, "waypoints", np.ones(8, np.float32))
    with pytest.raises(PlanError, match="shape"):
        wire.pack_plan_reply(1, plan, 0.0)  # not 2-D: cannot even be encoded
    object.__setattr__(plan, "waypoints", np.ones((8, 2), np.float32))
    object.__setattr__(plan, "mode", "dreaming")
    with pytest.raises(PlanError, match="mode"):
        wire.unpack_plan_reply(wire.pack_plan_reply(1, plan, 0.0))


def test_route_info_round_trip() -> None:
    rng = np.random.default_rng(5)
    info = RouteInfo("tówn_05/route 3", "town05_like", rng.normal(size=(1234, 2)).astype(np.float32) * 300,
                     rng.integers(0, 4, 1234).astype(np.int8), 1233.4567, 42)
    seq, back = wire.unpack_reset(wire.pack_reset(3, info))
    assert seq == 3
    assert (back.route_id, back.suite, back.length_m, back.seed) == (info.route_id, info.suite, info.length_m, 42)
    assert back.points.dtype == np.float32 and back.points.tobytes() == info.points.tobytes()
    assert back.commands.dtype == np.int8 and np.array_equal(back.commands, info.commands)


def test_truncated_or_padded_messages_are_wire_errors() -> None:
    obs = _obs(np.random.default_rng(6))
    msgs = [wire.pack_plan_request(1, obs, tuple(obs.channels), "x"),
            wire.pack_plan_reply(1, Plan(np.ones((8, 3), np.float32)), 0.0),
            wire.pack_reset(1, RouteInfo("r", "s", np.zeros((3, 2), np.float32), np.zeros(3, np.int8), 2.0, 0))]
    decoders = [wire.unpack_plan_request, wire.unpack_plan_reply, wire.unpack_reset]
    for msg, decode in zip(msgs, decoders):
        for bad in (msg[:-1], msg[:5], msg + b"\x00"):
            with pytest.raises(wire.WireError):
                decode(bad)
    with pytest.raises(wire.WireError, match="PLAN"):
        wire.unpack_plan_request(msgs[1])


def test_error_messages_and_failure_reasons() -> None:
    seq, kind, text = wire.unpack_error(wire.pack_error(4, wire.ERR_EXCEPTION, "RuntimeError: boom ✗"))
    assert (seq, kind, text) == (4, wire.ERR_EXCEPTION, "RuntimeError: boom ✗")
    assert wire.failure_reason(wire.ERR_EXCEPTION, "RuntimeError: boom") == "planner exception: RuntimeError: boom"
    assert wire.failure_reason(wire.ERR_INVALID, "NaN").startswith("planner invalid plan: ")
    assert wire.exit_reason(-9) == "planner crashed (exit code -9, SIGKILL)"
    assert wire.exit_reason(3) == "planner crashed (exit code 3)"
    long = wire.pack_error(0, wire.ERR_EXCEPTION, "x" * 100_000)
    assert len(long) <= wire._ERROR.size + wire.MAX_TEXT_BYTES


def test_ready_carries_privileged_and_wire_version() -> None:
    assert wire.unpack_ready(wire.pack_ready(True)) is True
    assert wire.unpack_ready(wire.pack_ready(False)) is False
    other = wire._READY.pack(wire.MSG_READY, 0, wire.WIRE_VERSION + 1, 0)
    with pytest.raises(wire.WireError, match="wire version"):
        wire.unpack_ready(other)


def test_unpack_error_and_ready_refuse_another_message_type() -> None:
    ok = wire.pack_ok(3, 1.0)
    with pytest.raises(wire.WireError, match="expected an ERROR"):
        wire.unpack_error(ok + b"padding")
    with pytest.raises(wire.WireError, match="expected a READY"):
        wire.unpack_ready(wire.pack_error(0, wire.ERR_EXCEPTION, "x"))
