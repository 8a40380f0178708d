"""Infraction rules on hand-made snapshot sequences (SPEC §7, leaderboard constants).

Toy world (metres): lane E0_0 runs east along y = 0 from x = 0 to 100 into junction J1
(internal lane :J1_0_0, x = 100..110), then E1_0 to x = 300. -E0_0 runs west along y = 3.2.
N0_0 runs north along x = 105 from y = -100 into J1 at y = -5. J1 is a traffic light: E0_0's
stop line (x = 100) is its link 0, N0_0's (y = -5) its link 1; lanes are 3.2 m wide.
A sidewalk (not drivable) lies along y = -4.6, a 4 m square building "b1" at x 40..44,
y -12..-8. The toy route follows E0_0, J1, E1_0 at 1 m spacing (x = 0..300 unless a test says).
The ego box is 4.9 m x 2.1 m (front bumper 2.45 m ahead of its centre).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

import numpy as np
import pytest

from harness.metrics import collisions as CO
from harness.metrics import criteria as C
from harness.metrics import route_progress as RP
from harness.metrics import signals as SG
from harness.metrics.criteria import Criteria, evaluate
from harness.records import Boxes, EgoState, InfractionEvent, LinkAhead, Snapshot
from harness.route import Route, route_time_limit
from harness.sense.static_map import LaneGeom, StaticMap, StaticPolygon, StopLine


def _lane(lane_id: str, pts: list[tuple[float, float]], *, drivable: bool = True) -> LaneGeom:
    internal = lane_id.startswith(":")
    return LaneGeom(
        id=lane_id,
        edge_id=lane_id.rsplit("_", 1)[0],
        index=0,
        shape=np.array(pts, dtype=np.float64),
        width=3.2 if drivable else 2.0,
        speed=13.9,
        function="internal" if internal else "normal",
        drivable=drivable,
        walkable=not drivable,
    )


def toy_map() -> StaticMap:
    square = np.array([[40.0, -12.0], [44.0, -12.0], [44.0, -8.0], [40.0, -8.0]])
    junction = np.array([[100.0, -5.0], [110.0, -5.0], [110.0, 8.0], [100.0, 8.0]])
    return StaticMap(
        net_path="toy.net.xml",
        lanes=(
            _lane("E0_0", [(0.0, 0.0), (100.0, 0.0)]),
            _lane(":J1_0_0", [(100.0, 0.0), (110.0, 0.0)]),
            _lane("E1_0", [(110.0, 0.0), (300.0, 0.0)]),
            _lane("-E0_0", [(100.0, 3.2), (0.0, 3.2)]),
            _lane("E0_s_0", [(0.0, -4.6), (100.0, -4.6)], drivable=False),
            _lane("N0_0", [(105.0, -100.0), (105.0, -5.0)]),
        ),
        junctions=(junction,),
        stop_lines=(
            StopLine("E0_0", np.array([100.0, 1.6]), np.array([100.0, -1.6]), "tls", "J1", (0,)),
            StopLine("N0_0", np.array([103.4, -5.0]), np.array([106.6, -5.0]), "tls", "J1", (1,)),
        ),
        polygons=(StaticPolygon("b1", "building", square),),
        bounds=(0.0, -12.0, 300.0, 8.0),
    )


def toy_route(length: float = 300.0, start: float = 0.0) -> Route:
    """The route from x = start to x = length along y = 0 (1 m points, last one at length)."""
    xs = np.arange(start, length + 1e-9, 1.0)  # [M] [m]
    xs = np.append(xs, [length]) if length - xs[-1] > 1e-9 else xs
    pts = np.stack([xs, np.zeros_like(xs)], axis=1)  # [M, 2]
    return Route(
        id="toy_00",
        index=0,
        edges=("E0", "E1"),
        lanes=("E0_0", ":J1_0_0", "E1_0"),
        points=pts,
        commands=np.zeros(len(pts), dtype=np.int8),
        lane_of_point=np.zeros(len(pts), dtype=np.int32),
    )


MAP = toy_map()


def boxes(*items: tuple[str, float, float], length: float = 4.5, width: float = 1.8) -> Boxes:
    """Axis-aligned boxes (id, x, y) heading east."""
    n = len(items)
    return Boxes(
        ids=tuple(i[0] for i in items),
        xy=np.array([[i[1], i[2]] for i in items], dtype=np.float64).reshape(n, 2),
        yaw=np.zeros(n),
        length=np.full(n, length),
        width=np.full(n, width),
        speed=np.zeros(n),
    )


def snap(
    t: float,
    x: float,
    y: float = 0.0,
    *,
    yaw: float = 0.0,
    speed: float = 5.0,
    lane: str = "E0_0",
    link: LinkAhead | None = None,
    vehicles: Boxes | None = None,
    pedestrians: Boxes | None = None,
    obstacles: Boxes | None = None,
    sumo: tuple[tuple[str, str], ...] = (),
    tls: dict[str, str] | None = None,
) -> Snapshot:
    return Snapshot(
        t=t,
        ego=EgoState(x=x, y=y, yaw=yaw, speed=speed),
        ego_lane=lane,
        link_ahead=link,
        vehicles=vehicles or Boxes.empty(),
        pedestrians=pedestrians or Boxes.empty(),
        obstacles=obstacles or Boxes.empty(),
        tls_states=tls or {},
        sumo_collisions=sumo,
    )


def link(state: str, dist: float, *, tls: str = "J1", lane: str = "E0_0") -> LinkAhead:
    return LinkAhead(from_lane=lane, via_lane=":J1_0_0", state=state, tls_id=tls, dist=dist)


def run(snaps: Sequence[Snapshot], route: Route | None = None, start: float = 0.0) -> Criteria:
    """Feed the snapshots; the route starts at x = start (a first tick far from the start of
    the route would be a route deviation, as in the LB)."""
    crit = Criteria(route or toy_route(start=start), MAP)
    for s in snaps:
        crit.update(s)
    return crit


def run_j(snaps: Sequence[Snapshot]) -> Criteria:
    """run() with the route starting at x = 90, 10 m before the stop line of J1."""
    return run(snaps, start=90.0)


def kinds(crit: Criteria) -> list[str]:
    return [e.kind for e in crit.events]


def car_ahead(x: float, name: str = "v1") -> Boxes:
    """A car whose rear overlaps the front of an ego centred at x."""
    return boxes((name, x + 3.0, 0.0))


# --- collisions -------------------------------------------------------------------------


def test_vehicle_box_overlap_counts_collision_vehicle_at_ego_position() -> None:
    crit = run([snap(0.0, 10.0, vehicles=car_ahead(10.0))])
    assert crit.events == [InfractionEvent("collisions_vehicle", 0.0, 10.0, 0.0, "v1", "vehicle")]


def test_vehicle_not_touching_is_no_collision() -> None:
    # car rear at 10 + 5.0 - 2.25 = 12.75 > ego front 12.45
    crit = run([snap(0.0, 10.0, vehicles=boxes(("v1", 15.0, 0.0)))])
    assert crit.events == []


def test_pedestrian_box_inflated_to_0p4m() -> None:
    # 0.2 m pedestrian centred 0.15 m past the ego front (12.45): spans 12.5-12.7 as is,
    # 12.4-12.8 once inflated to 0.4 m, so it touches only once inflated
    assert CO.PEDESTRIAN_MIN_SIZE_M == 0.4
    ped = boxes(("p1", 12.6, 0.0), length=0.2, width=0.2)
    crit = run([snap(0.0, 10.0, pedestrians=ped)])
    assert kinds(crit) == ["collisions_pedestrian"]
    assert crit.events[0].actor_type == "pedestrian"


def test_obstacle_counts_collision_layout_static() -> None:
    crit = run([snap(0.0, 10.0, obstacles=car_ahead(10.0, "parked1"))])
    assert [(e.kind, e.actor_id, e.actor_type) for e in crit.events] == [("collisions_layout", "parked1", "static")]


def test_building_polygon_counts_collision_layout_with_polygon_kind() -> None:
    crit = run([snap(0.0, 42.0, -7.5)], start=40.0)  # ego bottom edge at y = -8.55 < -8
    assert [(e.kind, e.actor_id, e.actor_type) for e in crit.events] == [("collisions_layout", "b1", "building")]


def test_near_building_without_contact_is_no_collision() -> None:
    assert run([snap(0.0, 42.0, -6.9)], start=40.0).events == []  # bottom edge at -7.95


def test_sumo_reported_collision_counts_without_box_contact() -> None:
    crit = run([snap(0.0, 10.0, sumo=(("veh9", "vehicle"),))])
    assert [(e.kind, e.actor_id, e.x) for e in crit.events] == [("collisions_vehicle", "veh9", 10.0)]
    crit = run([snap(0.0, 10.0, sumo=(("ped3", "pedestrian"),))])
    assert kinds(crit) == ["collisions_pedestrian"]


def test_sumo_reported_obstacle_is_layout_collision() -> None:
    far = boxes(("parked1", 60.0, 0.0))
    crit = run([snap(0.0, 10.0, obstacles=far, sumo=(("parked1", "vehicle"),))])
    assert kinds(crit) == ["collisions_layout"]


def test_second_hit_on_same_car_within_5s_not_counted() -> None:
    # 4 m on (past the 3 m area) but the id is still remembered at t = 5.0 (not > 5 s)
    crit = run([snap(0.0, 10.0, vehicles=car_ahead(10.0)), snap(5.0, 14.0, vehicles=car_ahead(14.0))])
    assert kinds(crit) == ["collisions_vehicle"]


def test_hit_same_car_after_5s_counted_again() -> None:
    crit = run([snap(0.0, 10.0, vehicles=car_ahead(10.0)), snap(5.05, 14.0, vehicles=car_ahead(14.0))])
    assert kinds(crit) == ["collisions_vehicle", "collisions_vehicle"]


def test_ongoing_contact_does_not_extend_the_5s_id_memory() -> None:
    # LB: the id is forgotten 5 s after its registration, contact or not
    xs = [10.0, 11.0, 12.0, 13.0, 13.5, 14.0, 14.0]
    ts = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 5.5]
    crit = run([snap(t, x, vehicles=car_ahead(x)) for t, x in zip(ts, xs, strict=True)])
    assert [e.t for e in crit.events] == [0.0, 5.5]


def test_new_collision_within_3m_of_remembered_location_not_counted() -> None:
    crit = run(
        [
            snap(0.0, 10.0, vehicles=car_ahead(10.0, "v1")),
            snap(1.0, 13.0, vehicles=car_ahead(13.0, "v2")),  # 3.0 m: ignored (<= 3)
            snap(2.0, 13.5, vehicles=car_ahead(13.5, "v3")),  # 3.5 m: counted
        ]
    )
    assert [e.actor_id for e in crit.events] == ["v1", "v3"]


def test_remembered_location_forgotten_beyond_5m() -> None:
    crit = run(
        [
            snap(0.0, 10.0, vehicles=car_ahead(10.0, "v1")),
            snap(1.0, 15.5, speed=-1.0),  # 5.5 m away: location forgotten
            snap(2.0, 11.0, speed=-1.0, vehicles=car_ahead(11.0, "v2")),  # 1 m from it
        ]
    )
    assert [e.actor_id for e in crit.events] == ["v1", "v2"]


def test_location_within_5m_is_kept() -> None:
    crit = run(
        [
            snap(0.0, 10.0, vehicles=car_ahead(10.0, "v1")),
            snap(1.0, 15.0, speed=-1.0),  # exactly 5 m: kept
            snap(2.0, 11.0, speed=-1.0, vehicles=car_ahead(11.0, "v2")),
        ]
    )
    assert [e.actor_id for e in crit.events] == ["v1"]


def test_hitting_another_actor_frees_the_first_id() -> None:
    # LB keeps a single last id: A, then B, then A again (each > 3 m apart) all count
    crit = run(
        [
            snap(0.0, 10.0, vehicles=car_ahead(10.0, "A")),
            snap(1.0, 14.0, vehicles=car_ahead(14.0, "B")),
            snap(2.0, 18.0, vehicles=car_ahead(18.0, "A")),
        ]
    )
    assert [e.actor_id for e in crit.events] == ["A", "B", "A"]


def test_at_most_one_collision_per_tick() -> None:
    ped = boxes(("p1", 12.6, 1.0), length=0.5, width=0.5)
    crit = run([snap(0.0, 10.0, vehicles=car_ahead(10.0), pedestrians=ped)])
    assert kinds(crit) == ["collisions_pedestrian"]


def test_same_car_ignored_but_other_contact_of_tick_counts() -> None:
    crit = run(
        [
            snap(0.0, 10.0, pedestrians=boxes(("p1", 12.6, 0.0), length=0.5, width=0.5)),
            snap(
                1.0,
                14.0,
                pedestrians=boxes(("p1", 16.6, 0.0), length=0.5, width=0.5),
                vehicles=boxes(("v2", 14.0, -1.5)),
            ),
        ]
    )
    assert [e.actor_id for e in crit.events] == ["p1", "v2"]


def test_layout_polygon_not_remembered_by_id() -> None:
    # LB: map layout is actor id 0, never stored as last id; only the 3 m rule applies
    crit = run([snap(0.0, 40.0, -7.5), snap(1.0, 43.5, -7.5)], start=40.0)
    assert [e.actor_id for e in crit.events] == ["b1", "b1"]


# --- red lights ---------------------------------------------------------------------------
# RunningRedLightTest: the tail segment runs from 0.8 * 2.45 = 1.96 m to 2.45 + 1 = 3.45 m behind the
# ego centre, so on E0_0 it touches the stop line x = 100 while 101.96 <= x <= 103.45.


def _east(t: float, x: float, tls: str, *, y: float = 0.0, speed: float = 5.0) -> Snapshot:
    """The ego at x heading east on E0_0 (link ahead while the front is before the line), J1 showing ``tls``."""
    front = x + 2.45
    lane, lnk = ("E0_0", link(tls[0], 100.0 - front)) if front < 100.0 else (":J1_0_0", None)
    return snap(t, x, y, speed=speed, lane=lane, link=lnk, tls={"J1": tls})


def _north(t: float, y: float, tls: str) -> Snapshot:
    """The ego at y heading north on N0_0 into J1 (its link 1)."""
    front = y + 2.45
    lane, lnk = ("N0_0", LinkAhead("N0_0", ":J1_4_0", tls[1], "J1", -5.0 - front)) if front < -5.0 else (":J1_4_0", None)
    return snap(t, 105.0, y, yaw=math.pi / 2, lane=lane, link=lnk, tls={"J1": tls})


def _pass_east(t0: float, states: Sequence[str], xs: Sequence[float] = (95.0, 97.0, 99.0, 101.0, 102.5, 104.0)) -> list[Snapshot]:
    return [_east(t0 + 0.05 * k, x, st) for k, (x, st) in enumerate(zip(xs, states, strict=True))]


def test_red_light_counted_when_the_rear_crosses_the_line_on_red() -> None:
    ticks = _pass_east(0.0, ["rr"] * 6)
    crit = run_j(ticks[:4])
    assert crit.events == []  # the front is over the line (x = 99, 101), the tail is not yet
    crit = run_j(ticks)
    assert crit.events == [
        InfractionEvent("red_light", 0.2, 100.0, 0.0, "J1", "traffic_light")
    ]  # at x = 102.5 (tail 99.05-100.54), located at the stop line's midpoint


def test_light_turning_red_after_the_rear_crossed_is_not_counted() -> None:
    # green while the rear crosses (x = 102.5), red once the ego is halfway across the junction
    ticks = _pass_east(0.0, ["GG"] * 5 + ["rr"]) + [_east(0.3, 106.0, "rr"), _east(0.35, 108.0, "rr")]
    assert run_j(ticks).events == []


def test_light_turning_red_between_front_and_rear_crossing_is_counted() -> None:
    # the front crossed on yellow (x = 99); the rear crosses on red (x = 102.5): the LB counts it
    ticks = _pass_east(0.0, ["GG", "yy", "yy", "yy", "rr", "rr"])
    assert kinds(run_j(ticks)) == ["red_light"]


def test_yellow_is_not_red() -> None:
    assert run_j(_pass_east(0.0, ["yy"] * 6)).events == []
    assert run_j(_pass_east(0.0, ["GG"] * 6)).events == []


def test_two_approaches_of_one_junction_are_both_counted() -> None:
    first = _pass_east(0.0, ["rr"] * 6)
    second = [_north(1.0 + 0.05 * k, y, "rr") for k, y in enumerate((-9.0, -7.0, -5.0, -3.5, -2.0, -0.5))]
    crit = run_j(first + second)
    assert [(e.kind, e.actor_id, e.x, e.y) for e in crit.events] == [
        ("red_light", "J1", 100.0, 0.0),
        ("red_light", "J1", 105.0, -5.0),  # link 1: another light of the same tls
    ]


def test_creeping_over_the_line_on_red_counts_once() -> None:
    xs = np.arange(99.0, 105.0, 0.05)  # 0.05 m per tick: 30 ticks with the tail on the line
    ticks = [_east(0.05 * k, float(x), "rr", speed=1.0) for k, x in enumerate(xs)]
    crit = run_j(ticks)
    assert kinds(crit) == ["red_light"]
    assert 101.96 - 1e-9 <= xs[int(round(crit.events[0].t / 0.05))] <= 103.45


def test_same_light_counts_once_until_another_is_run() -> None:
    north = [_north(2.0 + 0.05 * k, y, "rr") for k, y in enumerate((-9.0, -7.0, -5.0, -3.5, -2.0, -0.5))]
    ticks = _pass_east(0.0, ["rr"] * 6) + _pass_east(1.0, ["rr"] * 6) + north + _pass_east(3.0, ["rr"] * 6)
    crit = run(ticks, start=90.0)
    assert [(round(e.t, 6), e.y) for e in crit.events] == [(0.2, 0.0), (2.2, -5.0), (3.2, 0.0)]


def test_waiting_at_red_then_crossing_on_green_not_counted() -> None:
    ticks = [_east(float(i), 97.0, "rr", speed=0.0) for i in range(5)]
    ticks += [_east(5.0 + 0.05 * k, x, "GG") for k, x in enumerate((98.0, 100.0, 102.0, 103.0, 104.0))]
    assert run_j(ticks).events == []


def test_tail_beyond_0p4_lane_widths_of_the_centre_misses_the_line() -> None:
    # 1.4 m left of the lane centre: the tail is still on the lane (< 1.6 m) but outside the line
    # (0.4 * 3.2 = 1.28 m); leaderboard-2.0's line is 0.6 * 3.2 = 1.92 m long each side
    ticks = [_east(0.05 * k, x, "rr", y=1.4) for k, x in enumerate((97.0, 99.0, 101.0, 102.5, 104.0))]
    assert run_j(ticks).events == []
    crit = Criteria(toy_route(start=90.0), MAP, C.rules_for("leaderboard-2.0"))
    for s_ in ticks:
        crit.update(s_)
    assert kinds(crit) == ["red_light"]


def test_driving_backwards_over_the_line_is_not_running_it() -> None:
    ticks = [snap(0.05 * k, x, yaw=math.pi, lane=":J1_0_0", tls={"J1": "rr"}) for k, x in enumerate((104.0, 102.5, 101.0))]
    assert run_j(ticks).events == []


def test_the_lanes_own_link_is_matched_from_link_ahead() -> None:
    # one lane, two signalized links: 0 (say a left turn) and 2 (straight), state string "rGG"
    two = replace(MAP, stop_lines=(StopLine("E0_0", np.array([100.0, 1.6]), np.array([100.0, -1.6]), "tls", "J1",
                                            (0, 2)),))

    def crossing(link_state: str) -> list[InfractionEvent]:
        crit = Criteria(toy_route(start=90.0), two)
        for k, x in enumerate((95.0, 97.0, 99.0, 101.0, 102.5, 104.0)):
            front = x + 2.45
            lnk = link(link_state, 100.0 - front) if front < 100.0 else None
            crit.update(snap(0.05 * k, x, lane="E0_0" if lnk else ":J1_0_0", link=lnk, tls={"J1": "rGG"}))
        return crit.events

    assert kinds_of(crossing("r")) == ["red_light"]  # the ego's link is 0: red
    assert crossing("G") == []  # the ego's link is 2: green


def test_no_signal_states_no_red_light() -> None:
    ticks = [replace(s_, tls_states={}) for s_ in _pass_east(0.0, ["rr"] * 6)]
    assert run_j(ticks).events == []


def kinds_of(events: Sequence[InfractionEvent]) -> list[str]:
    return [e.kind for e in events]


# --- stop signs ---------------------------------------------------------------------------


def _stop_approach(speeds_dists: list[tuple[float, float]], lane: str = "E0_0") -> list[Snapshot]:
    ticks = [
        snap(0.1 * i, 95.0 + 0.1 * i, speed=v, link=link("s", d, tls="", lane=lane))
        for i, (v, d) in enumerate(speeds_dists)
    ]
    return ticks + [snap(0.1 * len(ticks), 98.0, lane=":J1_0_0")]


def test_stop_without_halting_counted() -> None:
    crit = run_j(_stop_approach([(5.0, 6.0), (4.0, 3.0), (3.0, 0.5)]))
    assert [(e.kind, e.actor_id, e.actor_type) for e in crit.events] == [("stop_infraction", "E0_0", "stop_sign")]


def test_stop_after_halting_within_4m_not_counted() -> None:
    assert run_j(_stop_approach([(5.0, 6.0), (0.05, 3.5), (2.0, 0.5)])).events == []
    assert run_j(_stop_approach([(0.0, 4.0), (2.0, 0.5)])).events == []


def test_halting_farther_than_4m_does_not_count_as_a_stop() -> None:
    crit = run_j(_stop_approach([(0.0, 4.5), (3.0, 2.0)]))
    assert kinds(crit) == ["stop_infraction"]


def test_speed_of_0p1_is_not_a_halt() -> None:
    assert kinds(run_j(_stop_approach([(0.1, 2.0), (1.0, 0.5)]))) == ["stop_infraction"]


def test_allway_stop_state_w_is_a_stop_link() -> None:
    ticks = [snap(0.0, 97.0, link=LinkAhead("E0_0", ":J1_0_0", "w", "", 0.5))]
    assert kinds(run_j(ticks + [snap(0.05, 98.0, lane=":J1_0_0")])) == ["stop_infraction"]


def test_stop_memory_resets_per_link() -> None:
    first = _stop_approach([(0.0, 2.0), (2.0, 0.5)])  # halted: fine
    second = [  # the next approach, from the neighbouring lane: no halt there
        snap(10.0, 97.0, lane="E0_1", link=link("s", 3.0, tls="", lane="E0_1")),
        snap(10.1, 98.0, lane=":J1_1_0"),
    ]
    crit = run_j(first + second)
    assert [e.actor_id for e in crit.events] == ["E0_1"]


# --- outside route lanes ------------------------------------------------------------------


def _drive(
    xs: Sequence[float],
    y: float | Sequence[float] = 0.0,
    *,
    yaw: float = 0.0,
    dt: float = 0.1,
    lane: str = "E0_0",
) -> list[Snapshot]:
    ys = [y] * len(xs) if isinstance(y, float) else list(y)
    return [snap(dt * i, x, yy, yaw=yaw, lane=lane) for i, (x, yy) in enumerate(zip(xs, ys, strict=True))]


def test_outside_lanes_metres_accumulate() -> None:
    # on the sidewalk (y = -4.6 > 1.6 + 1.3 from E0_0) for x = 0.5..10.5, then back
    xs = [0.5 + k for k in range(30)]
    ys = [-4.6] * 11 + [0.0] * 19
    crit = run(_drive(xs, ys))
    assert crit.outside_m == pytest.approx(10.0)  # points x = 1..10 passed while outside
    assert crit.lane_metres_passed == pytest.approx(29.0)
    assert "outside_route_lanes" not in kinds(crit)  # the LB reports it at the end


def test_outside_lanes_single_event_at_finish_with_total_metres() -> None:
    xs = [0.5 + k for k in range(40)]
    ys = [-4.6] * 6 + [0.0] * 10 + [-4.6] * 5 + [0.0] * 19  # two episodes of 5 m
    crit = run(_drive(xs, ys))
    new = crit.finish()
    assert [(e.kind, e.value, e.x, e.y) for e in new] == [("outside_route_lanes", 5.0 + 5.0, 1.5, -4.6)]
    assert crit.finish() == []  # once
    assert kinds(crit).count("outside_route_lanes") == 1


def test_within_half_width_plus_1p3_is_inside() -> None:
    xs = [0.5 + k for k in range(10)]
    assert run(_drive(xs, -2.9)).outside_m == 0.0  # 1.6 + 1.3 exactly: inside
    assert run(_drive(xs, -2.95)).outside_m == pytest.approx(9.0)


def test_wrong_way_counts_as_outside() -> None:
    xs = [0.5 + k for k in range(10)]
    crit = run(_drive(xs, 3.2, lane="-E0_0"))  # eastwards on the westbound lane
    assert crit.outside_m == pytest.approx(9.0)
    # lane heading 180 deg: the angle lane - ego is 119 / 121 / 239 / 241 deg
    assert run(_drive(xs, 3.2, yaw=math.radians(61.0))).outside_m == 0.0
    assert run(_drive(xs, 3.2, yaw=math.radians(59.0))).outside_m == pytest.approx(9.0)
    assert run(_drive(xs, 3.2, yaw=math.radians(-59.0))).outside_m == pytest.approx(9.0)
    assert run(_drive(xs, 3.2, yaw=math.radians(-61.0))).outside_m == 0.0


def test_wrong_way_not_checked_in_junction() -> None:
    xs = [0.5 + k for k in range(109)]  # facing backwards only inside J1 (x > 100)
    ticks = [snap(0.1 * i, x, yaw=math.pi if x > 100.0 else 0.0) for i, x in enumerate(xs)]
    assert run(ticks).outside_m == 0.0
    ticks = [snap(0.1 * i, x, yaw=math.pi if x > 90.0 else 0.0) for i, x in enumerate(xs)]
    assert run(ticks).outside_m == pytest.approx(10.0)  # points 91..100 on E0_0


def test_no_outside_metres_without_passing_points() -> None:
    crit = run([snap(0.1 * i, 0.5, -8.0, speed=0.0) for i in range(20)])
    assert crit.outside_m == 0.0 and crit.finish() == []


# --- route completion, deviation, blocked, timeout ------------------------------------------


def test_route_completion_from_passed_points() -> None:
    crit = run(_drive([0.5 + k for k in range(51)]))
    assert crit.metres_passed == pytest.approx(50.0)
    assert crit.route_completion == pytest.approx(100.0 * 50.0 / 300.0)
    assert crit.termination is None


def test_route_completion_at_the_last_point_is_100_not_a_rounding_above_it() -> None:
    """100 * 3.96 / 3.96 is 100.00000000000001 in floating point; a route run that passed its last point without
    completing (it deviated there) crashed its worker in score_route (unseen screen, FutureX-All screen_300_00)."""
    path = RP.RoutePath(np.array([[0.0, 0.0], [3.96000000000000085, 0.0]]))
    assert 100.0 * path.length / path.length > 100.0  # the rounding itself
    completion = RP.Completion(path)
    completion.index = 1
    assert not completion.done and completion.percent == 100.0


def test_rc_window_advances_at_most_two_points_per_tick() -> None:
    crit = run(_drive([0.5, 10.5]))  # LB window: current + 2
    assert crit.metres_passed == pytest.approx(2.0)


def test_completion_requires_within_10m_of_end() -> None:
    xs = [0.5 + k for k in range(298)]  # up to 297.5: RC = 297 / 300 = 99.0 %, not > 99
    crit = run(_drive(xs))
    assert crit.termination is None and crit.route_completion == pytest.approx(99.0)
    crit.update(snap(30.0, 298.5, 10.5))  # RC 99.33 % but 10.6 m from the end
    assert crit.termination is None and crit.route_completion == pytest.approx(298 / 3)
    new = crit.update(snap(30.1, 298.6, 9.0))  # 9.1 m
    assert crit.termination == "completed" and crit.route_completion == 100.0
    assert [e.kind for e in new] == ["outside_route_lanes"]  # 1 m passed off-lane at y = 10.5


def test_route_deviation_at_30m() -> None:
    crit = run([snap(0.0, 0.0, -29.9)])
    assert crit.termination is None
    new = crit.update(snap(0.1, 0.0, -30.0))
    assert crit.termination == "route_deviation"
    assert [(e.kind, e.x, e.y) for e in new] == [("route_dev", 0.0, -30.0)]


def test_route_deviation_after_30_percent_driven_15m_off() -> None:
    # 30 % of 300 m = 90 m; metres advanced while >= 15 m off must exceed it
    ticks = _drive([float(k) for k in range(92)], -15.0)
    crit = Criteria(toy_route(), MAP)
    for s in ticks[:91]:
        crit.update(s)
    assert crit.termination is None  # 90 m = 30.0 %
    crit.update(ticks[91])
    assert crit.termination == "route_deviation"


def test_driving_14m_off_is_not_a_deviation() -> None:
    crit = run(_drive([float(k) for k in range(150)], -14.9))
    assert crit.termination is None


def test_blocked_after_180s_terminates() -> None:
    ticks = [snap(0.0, 5.0)] + [snap(float(t), 5.0, speed=0.0) for t in range(1, 181)]
    crit = run(ticks)
    assert crit.termination is None  # 180 s since the last moving tick: not more
    new = crit.update(snap(180.05, 5.0, speed=-0.05))
    assert crit.termination == "vehicle_blocked" and kinds(crit) == ["vehicle_blocked"]
    assert [e.kind for e in new] == ["vehicle_blocked"]


def test_moving_again_resets_the_blocked_clock() -> None:
    ticks = [snap(float(t), 5.0, speed=0.0) for t in range(0, 170)]
    ticks += [snap(170.0, 5.0, speed=0.1)] + [snap(float(t), 5.0, speed=0.0) for t in range(171, 240)]
    assert run(ticks).termination is None


def test_timeout_limit_is_int_of_0p8_per_m_plus_5() -> None:
    assert route_time_limit(300.0) == 245.0
    assert route_time_limit(301.3) == 246.0  # int(246.04)
    assert toy_route().time_limit_s == 245.0
    crit = run([snap(245.0, 5.0)])
    assert crit.termination is None  # t > limit, as the LB's Timeout (SR 0.9.10 timer.py: greaterThan)
    crit.update(snap(245.05, 5.0))
    assert crit.termination == "route_timeout" and kinds(crit) == ["route_timeout"]


def test_endings_on_one_tick_all_recorded_first_termination_wins() -> None:
    route = toy_route(219.0)  # limit int(0.8 * 219 + 5) = 180 s
    crit = run([snap(0.0, 5.0)] + [snap(180.5, 5.0, speed=0.0)], route)
    assert kinds(crit) == ["vehicle_blocked", "route_timeout"]
    assert crit.termination == "vehicle_blocked"


def test_termination_finishes_and_later_snapshots_are_ignored() -> None:
    ticks = _drive([0.5 + k for k in range(6)], -4.6) + [snap(1.0, 6.5, -30.0)]
    crit = run(ticks)
    assert crit.termination == "route_deviation"
    assert kinds(crit) == ["route_dev", "outside_route_lanes"]
    assert crit.update(snap(1.1, 6.5, 0.0, vehicles=car_ahead(6.5))) == []
    assert kinds(crit) == ["route_dev", "outside_route_lanes"]


def test_evaluate_folds_and_finishes() -> None:
    ticks = _drive([0.5 + k for k in range(20)], [-4.6] * 5 + [0.0] * 15)
    crit = evaluate(toy_route(), MAP, ticks)
    assert kinds(crit) == ["outside_route_lanes"]
    assert crit.events[0].value == pytest.approx(4.0)


def test_infraction_kinds_are_the_leaderboard_nine() -> None:
    assert C.INFRACTION_KINDS == (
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


def test_leaderboard_constants() -> None:
    assert (CO.COLLISION_MIN_AREA_M, CO.COLLISION_MAX_AREA_M, CO.COLLISION_MAX_ID_TIME_S) == (3, 5, 5)
    assert (SG.RED_LIGHT_DISTANCE_M, SG.STOP_PROXIMITY_M, SG.STOP_SPEED_MPS) == (15, 4, 0.1)
    # SR 0.9.10 atomic_criteria.py RunningRedLightTest.update: tail from -0.8 * extent.x to -(extent.x + 1),
    # stop line 0.4 * lane_width either side (SR leaderboard-2.0: 0.6)
    assert (SG.TAIL_CLOSE_HALF_LENGTHS, SG.TAIL_FAR_BEYOND_M) == (0.8, 1.0)
    assert (SG.STOP_LINE_HALF_WIDTH_LB10, SG.STOP_LINE_HALF_WIDTH_LB20) == (0.4, 0.6)
    assert (RP.OUTSIDE_ALLOWED_M, RP.WRONG_WAY_MIN_DEG, RP.OUTSIDE_WINDOW) == (1.3, 120, 3)
    assert (RP.COMPLETION_WINDOW, RP.COMPLETION_DISTANCE_M, RP.COMPLETION_PERCENT) == (2, 10, 99)
    assert (RP.IN_ROUTE_WINDOW, RP.ROUTE_DEVIATION_M, RP.ROUTE_UNSAFE_M) == (5, 30, 15)
    assert (RP.ROUTE_MAX_OUT_PERCENT, RP.BLOCKED_SPEED_MPS, RP.BLOCKED_TIME_S) == (30, 0.1, 180)
