"""Background traffic's per-slot random streams (common random numbers), on a fake libsumo: pure bookkeeping."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

from harness.sumo.traffic import BackgroundTraffic, actor_stream

EDGES = [f"e{i}" for i in range(12)]


class FakeSim:
    """Just enough of libsumo for BackgroundTraffic: routes always long enough, arrivals set by the test."""

    def __init__(self) -> None:
        self.added: list[tuple[str, tuple[str, ...], float]] = []  # (id, edges, speed factor)
        self.arrived: list[str] = []
        self.arrived_persons: list[str] = []
        self.persons: list[tuple[str, str, float]] = []
        sim = self
        self.simulation = SimpleNamespace(
            findRoute=lambda a, b, vType: SimpleNamespace(edges=(a, "mid", "mid2", b)),
            findIntermodalRoute=lambda a, b, modes: [SimpleNamespace(edges=(a, b))],
            getArrivedIDList=lambda: sim._pop("arrived"),
            getArrivedPersonIDList=lambda: sim._pop("arrived_persons"),
        )
        self._routes: dict[str, tuple[str, ...]] = {}
        self.route = SimpleNamespace(add=lambda rid, edges: self._routes.__setitem__(rid, tuple(edges)))
        self.vehicle = SimpleNamespace(add=self._add_vehicle, setSpeedFactor=self._speed_factor)
        self.lane = SimpleNamespace(getLength=lambda lane: 100.0)
        self.person = SimpleNamespace(add=lambda pid, edge, pos, depart: self.persons.append((pid, edge, pos)),
                                      setSpeedFactor=lambda pid, f: None,
                                      appendWalkingStage=lambda pid, edges, arrival: None)

    def _pop(self, name: str) -> list[str]:
        out = list(getattr(self, name))
        setattr(self, name, [])
        return out

    def _add_vehicle(self, vid: str, rid: str, **_kw: Any) -> None:
        self.added.append((vid, self._routes[rid], float("nan")))

    def _speed_factor(self, vid: str, f: float) -> None:
        i = next(i for i, a in enumerate(self.added) if a[0] == vid)
        self.added[i] = (vid, self.added[i][1], f)


def _traffic(seed: int, n: int = 5) -> tuple[BackgroundTraffic, FakeSim]:
    sim = FakeSim()
    t = BackgroundTraffic(sim, seed, EDGES, EDGES, n, 3)
    t.populate()
    return t, sim


def _trips(sim: FakeSim) -> dict[str, tuple[tuple[str, ...], float]]:
    return {vid: (edges, f) for vid, edges, f in sim.added}


def test_actor_ids_name_their_slot_and_generation() -> None:
    t, sim = _traffic(0)
    assert sorted(t.vehicles) == [f"bg_v{i}.1" for i in range(5)]
    assert sorted(t.persons) == [f"bg_p{i}.1" for i in range(3)]


def test_a_slot_respawns_from_its_own_stream_whatever_the_others_do() -> None:
    """Slot 2's second trip is the same whether slot 0 arrived before it or not."""
    t1, sim1 = _traffic(7)
    sim1.arrived = ["bg_v2.1"]
    t1.replenish()
    t2, sim2 = _traffic(7)
    sim2.arrived = ["bg_v0.1"]  # another actor arrives first in this run ...
    t2.replenish()
    sim2.arrived = ["bg_v2.1", "bg_v0.2"]  # ... twice, before slot 2's does
    t2.replenish()
    assert _trips(sim1)["bg_v2.2"] == _trips(sim2)["bg_v2.2"]
    assert _trips(sim1)["bg_v0.1"] == _trips(sim2)["bg_v0.1"]


def test_removed_actor_frees_its_slot() -> None:
    t, sim = _traffic(3)
    t.vehicles.discard("bg_v4.1")  # the world cleared the ego's start, or a scenario made room
    t.replenish()
    assert "bg_v4.2" in t.vehicles and len(t.vehicles) == 5


def test_different_seeds_draw_different_trips_and_speed_factors() -> None:
    _, a = _traffic(0)
    _, b = _traffic(1)
    assert _trips(a) != _trips(b)
    assert {f for _e, f in _trips(a).values()} != {f for _e, f in _trips(b).values()}


def test_speed_factors_follow_sumos_passenger_distribution_bounds() -> None:
    sim = FakeSim()
    t = BackgroundTraffic(sim, 0, EDGES, EDGES, 400, 0)
    t.populate()
    fs = [f for _v, _e, f in sim.added]
    assert all(0.2 <= f <= 2.0 for f in fs)
    mean = sum(fs) / len(fs)
    assert 0.98 < mean < 1.02 and 0.08 < (sum((f - mean) ** 2 for f in fs) / len(fs)) ** 0.5 < 0.12


def test_streams_are_independent_per_kind_and_slot() -> None:
    draws = {(k, s): actor_stream(5, k, s).random() for k in (1, 2, 3) for s in (0, 1)}
    assert len(set(draws.values())) == len(draws)
    assert actor_stream(5, 1, 0).random() == draws[(1, 0)]
