"""The suite keys the leaderboard formats need: ``carla_town`` and ``route_length`` (harness.suite)."""

from __future__ import annotations

from pathlib import Path

import pytest

from harness.suite import BUNDLED_SUITES_DIR, SuiteError, load_suite, per_km_length_m, waypoint_length_m

NET = BUNDLED_SUITES_DIR / "ci_town.net.xml"


def _suite(tmp_path: Path, extra: str, route: str = "edges: [e_c]") -> Path:
    path = tmp_path / "s.yaml"
    path.write_text(f"name: s\nnetwork: {NET}\n{extra}routes:\n  - id: r\n    {route}\n")
    return path


def test_defaults_no_town_and_the_dense_length(tmp_path: Path) -> None:
    suite = load_suite(_suite(tmp_path, ""))
    assert suite.carla_town == "" and suite.route_length == "dense"
    assert per_km_length_m(suite, suite.routes[0], 123.4) == 123.4


def test_waypoints_length_is_the_straight_lines_between_them(tmp_path: Path) -> None:
    assert waypoint_length_m(((0.0, 0.0), (3.0, 4.0), (3.0, 10.0))) == pytest.approx(11.0)
    suite = load_suite(_suite(tmp_path, "route_length: waypoints\n", "waypoints: [[0, 0], [3, 4], [3, 10]]"))
    assert per_km_length_m(suite, suite.routes[0], 12.7) == pytest.approx(11.0)


def test_edge_routes_keep_the_dense_length_under_route_length_waypoints(tmp_path: Path) -> None:
    suite = load_suite(_suite(tmp_path, "route_length: waypoints\n"))
    assert per_km_length_m(suite, suite.routes[0], 438.3) == 438.3  # no sparse waypoints to measure


@pytest.mark.parametrize("extra, field", [("route_length: chords\n", "route_length"),
                                           ("route_length: 3\n", "route_length"),
                                           ("carla_town: Town9\n", "carla_town"),
                                           ("carla_town: [Town01]\n", "carla_town")])
def test_bad_values_name_the_field(tmp_path: Path, extra: str, field: str) -> None:
    with pytest.raises(SuiteError, match=field):
        load_suite(_suite(tmp_path, extra))
