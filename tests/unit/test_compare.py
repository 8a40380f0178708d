"""The CI regression gate: tolerances from the reference's seed spread, red-light runners caught."""

from __future__ import annotations

from harness.report.compare import COUNT_FLOOR, ROUTE_DS_FLOOR, compare_rows
from tests.unit.test_report import make_row


def _ref() -> list:
    # two routes x three seeds; route a wobbles 90/100/80 (mean 90, std 10), route b always 100
    return [make_row(route_id="a", seed=s, DS=ds) for s, ds in ((0, 90.0), (1, 100.0), (2, 80.0))] + [
        make_row(route_id="b", seed=s, DS=100.0) for s in (0, 1, 2)
    ]


def test_identical_candidate_passes() -> None:
    assert all(c.ok for c in compare_rows(_ref(), _ref()))


def test_route_ds_tolerance_is_three_sigma_or_the_floor() -> None:
    # route a: limit = 90 - max(3 * 10, 20) = 60; a mean of 61 passes, 59 fails
    ok = compare_rows(_ref(), [make_row(route_id="a", seed=0, DS=61.0)] + _ref()[3:])
    assert next(c for c in ok if c.what == "a: mean DS").ok
    bad = compare_rows(_ref(), [make_row(route_id="a", seed=0, DS=59.0)] + _ref()[3:])
    check = next(c for c in bad if c.what == "a: mean DS")
    assert not check.ok and check.limit == 60.0
    # route b never wobbles: the floor applies, limit = 100 - 20
    assert next(c for c in bad if c.what == "b: mean DS").limit == 100.0 - ROUTE_DS_FLOOR


def test_red_light_runner_fails_the_gate_even_with_a_good_ds() -> None:
    cand = [make_row(route_id=r.route_id, seed=r.seed, DS=r.DS, red_light=1) for r in _ref()]
    checks = compare_rows(_ref(), cand)
    red = [c for c in checks if c.what.endswith("mean red_light")]
    assert red and not any(c.ok for c in red) and red[0].limit == COUNT_FLOOR


def test_one_red_light_in_three_seeds_is_within_the_floor() -> None:
    cand = _ref()
    cand[0] = make_row(route_id="a", seed=0, DS=90.0, red_light=1)  # mean 1/3 <= 0.5
    assert all(c.ok for c in compare_rows(_ref(), cand))


def test_planner_failure_rows_fail_the_gate() -> None:
    cand = _ref()
    cand[-1] = make_row(route_id="b", seed=2, DS=100.0, status="Failed - planner timed out after 1.0 s")
    assert not compare_rows(_ref(), cand)[-1].ok


def test_missing_route_fails_the_gate() -> None:
    checks = compare_rows(_ref(), _ref()[:3])
    assert not next(c for c in checks if c.what == "b: route run present").ok
