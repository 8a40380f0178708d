"""Planner latency in the episode loop (harness.run.episode.Episode) and its setting (harness.suite.parse_latency).

A plan computed from the observation at sim time t takes effect on the first tick at or after t + latency; until
then the controller follows the previous plan (before the first: the ego stands still); the planner is asked
again on the first planning tick at or after its previous answer took effect. Fake world of test_run_episode.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from harness.api import Observation, Plan
from harness.metrics.criteria import Criteria
from harness.run.episode import EpisodeConfig, EpisodeLog, route_info, run_episode
from harness.suite import LatencyError, SuiteError, load_suite, parse_latency
from tests.unit.test_run_episode import HORIZON, Ahead, FakeWorld, map_under, straight

DT = 0.05  # [s]


class Modal(Ahead):
    """Plans ahead at 8 m/s; every ``think_every``-th call is a thinking plan, the others instant."""

    def __init__(self, think_every: int = 0, speeds: tuple[float, ...] = ()) -> None:
        super().__init__()
        self.think_every = think_every
        self.speeds = speeds  # per call [m/s], to tell plans apart; default 8 m/s for all

    def plan(self, obs: Observation) -> Plan:
        k = len(self.times)
        self.times.append(obs.t)
        v = self.speeds[k] if k < len(self.speeds) else self.speed
        x = v * 0.5 * np.arange(1, HORIZON + 1)  # [T] [m]
        mode = "thinking" if self.think_every and (k + 1) % self.think_every == 0 else "instant"
        return Plan(np.stack([x, np.zeros_like(x)], axis=1), mode=mode)


def drive(policy: object, latency: str, *, ticks_route_m: float = 60.0, plan_every: int = 2) -> tuple[EpisodeLog,
                                                                                                       FakeWorld]:
    route = straight(ticks_route_m)
    world = FakeWorld(DT)
    log = run_episode(world, policy, route, Criteria(route, map_under(route)), None,  # type: ignore[arg-type]
                      EpisodeConfig(step_length=DT, plan_every=plan_every, latency=latency), route_info(route, "f", 0))
    return log, world


def speeds(log: EpisodeLog) -> list[float]:
    return [v for (_, _, _, _, v) in log.ego_track]


# ---------------------------------------------------------------- the setting


@pytest.mark.parametrize(("text", "canonical", "instant", "thinking"), [
    ("none", "none", 0.0, 0.0), ("fixed:100", "fixed:100", 100.0, 100.0), ("FIXED:2.5", "fixed:2.5", 2.5, 2.5),
    ("instant=0,thinking=200", "instant=0,thinking=200", 0.0, 200.0),
    ("thinking=50, instant=10", "instant=10,thinking=50", 10.0, 50.0),
    ("paper-h20", "paper-h20", 2.3, 17.0), ("paper-h20:k4", "paper-h20:k4", 2.3, 31.3),
])
def test_latency_settings_parse_to_canonical_delays(text: str, canonical: str, instant: float, thinking: float) -> None:
    lat = parse_latency(text)
    assert (lat.text, lat.instant_ms, lat.thinking_ms, lat.reproducible) == (canonical, instant, thinking, True)
    assert lat.delay_s("thinking", 999.0) == pytest.approx(thinking / 1e3)
    assert lat.delay_s("instant", 999.0) == pytest.approx(instant / 1e3)


def test_measured_latency_scales_the_measured_time_and_is_not_reproducible() -> None:
    assert parse_latency("measured").text == "measured:1"
    lat = parse_latency("measured:2.0")
    assert (lat.text, lat.reproducible) == ("measured:2", False)
    assert lat.delay_s("instant", 30.0) == pytest.approx(0.060)


@pytest.mark.parametrize("bad", ["", "fixed", "fixed:", "fixed:-1", "fixed:nan", "fixed:1ms", "instant=5",
                                 "instant=5,thinking=5,instant=5", "auto=5,thinking=5", "measured:0", "measured:x",
                                 "paper-h100", "100"])
def test_malformed_latency_names_the_value(bad: str) -> None:
    with pytest.raises(LatencyError, match="latency"):
        parse_latency(bad)


def test_suite_latency_key_is_validated_with_file_and_field(tmp_path: object) -> None:
    import pathlib

    base = pathlib.Path(__file__).resolve().parents[2] / "networks" / "ci.yaml"
    text = base.read_text()
    d = pathlib.Path(str(tmp_path))
    good, bad = d / "good.yaml", d / "bad.yaml"
    net = (base.parent / load_suite(base).network.name).resolve()
    for p, value in ((good, "fixed:100"), (bad, "fixed:soon")):
        p.write_text(text.replace("network:", f"latency: {value}\nnetwork:", 1).replace(
            load_suite(base).network.name, str(net), 1))
    assert load_suite(good).latency == "fixed:100"
    with pytest.raises(SuiteError, match=r"bad\.yaml.*field 'latency'.*fixed:soon"):
        load_suite(bad)


# ---------------------------------------------------------------- the loop


def test_latency_none_is_the_synchronous_loop() -> None:
    a, _ = drive(Modal(), "none")
    b, _ = drive(Modal(), "fixed:0")  # zero delay: every plan takes effect on the tick it was asked
    assert a.ego_track == b.ego_track and a.request_t == b.request_t
    assert a.effect_t == a.request_t  # synchronous: in effect at once
    assert a.request_t[:3] == pytest.approx([0.0, 0.1, 0.2])  # every plan_every = 2 ticks, as before


def test_sub_tick_latency_lands_on_the_next_tick() -> None:
    for text in ("fixed:2.3", "paper-h20", "fixed:49.9"):
        log, _ = drive(Modal(think_every=2), text)
        assert log.request_t[:4] == pytest.approx([0.0, 0.1, 0.2, 0.3])  # the cadence is unchanged
        assert log.effect_t[:4] == pytest.approx([0.05, 0.15, 0.25, 0.35])  # each one tick later


def test_first_plan_the_ego_stands_still_until_it_takes_effect() -> None:
    log, _ = drive(Modal(), "fixed:200")  # 4 ticks
    assert log.effect_t[0] == pytest.approx(0.2)
    v = speeds(log)
    assert v[:5] == [0.0] * 5  # ticks 0..4: standing (the tick at 0.2 s steers, its snapshot is still at rest)
    assert v[5] > 0.0


def test_plan_takes_effect_at_t_plus_latency_and_next_request_waits_for_it() -> None:
    log, _ = drive(Modal(), "fixed:100")  # 2 ticks, equal to plan_every
    assert log.request_t[:4] == pytest.approx([0.0, 0.1, 0.2, 0.3])
    assert log.effect_t[:4] == pytest.approx([0.1, 0.2, 0.3, 0.4])
    log, _ = drive(Modal(), "fixed:150")  # 3 ticks: in effect at an odd tick, asked again at the next even one
    assert log.request_t[:3] == pytest.approx([0.0, 0.2, 0.4])
    assert log.effect_t[:3] == pytest.approx([0.15, 0.35, 0.55])


def test_between_request_and_effect_the_controller_follows_the_previous_plan() -> None:
    # call 0 plans at 8 m/s, call 1 at 0 m/s (stop): with 400 ms the ego keeps accelerating on plan 0 past 0.1 s
    policy = Modal(speeds=(8.0, 0.0, 0.0, 0.0, 0.0, 0.0))
    log, _ = drive(policy, "fixed:400")
    t = [row[0] for row in log.ego_track]
    v = speeds(log)
    assert log.request_t[:2] == pytest.approx([0.0, 0.4]) and log.effect_t[:2] == pytest.approx([0.4, 0.8])
    i_effect0 = next(i for i, x in enumerate(t) if x >= 0.4 - 1e-9)
    i_effect1 = next(i for i, x in enumerate(t) if x >= 0.8 - 1e-9)
    assert all(x == 0.0 for x in v[: i_effect0 + 1])  # no plan yet
    assert all(b > a for a, b in zip(v[i_effect0 + 1: i_effect1 + 1], v[i_effect0 + 2: i_effect1 + 1]))  # plan 0
    assert v[i_effect1 + 3] < v[i_effect1 + 1]  # the stop plan brakes only once it is in effect


def test_per_mode_latency_uses_the_mode_each_call_returned() -> None:
    log, _ = drive(Modal(think_every=2), "instant=0,thinking=150")  # thinking: 3 ticks
    assert log.plan_modes[:4] == ["instant", "thinking", "instant", "thinking"]
    # instant at 0.0 s: at once; thinking at 0.1 s: in effect 0.25 s, so the next call waits for the planning
    # tick at 0.3 s; instant at 0.3 s: at once, asked again at 0.4 s; thinking at 0.4 s: in effect 0.55 s
    assert log.request_t[:5] == pytest.approx([0.0, 0.1, 0.3, 0.4, 0.6])
    assert log.effect_t[:4] == pytest.approx([0.0, 0.25, 0.3, 0.55])


def test_latency_runs_are_deterministic_and_differ_from_synchronous() -> None:
    a, _ = drive(Modal(), "fixed:100")
    b, _ = drive(Modal(), "fixed:100")
    c, _ = drive(Modal(), "none")
    assert a.ego_track == b.ego_track
    assert a.ego_track != c.ego_track
    assert math.isclose(a.route_completion, b.route_completion)
