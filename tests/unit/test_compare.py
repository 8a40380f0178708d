"""The CI regression gate: a paired test against the reference on the same (route, seed) pairs."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from harness.cli import main as cli_main
from harness.report.compare import (
    COUNT_KINDS,
    GATE_DS_ALPHA,
    GATE_INFRACTION_ALPHA,
    compare_rows,
    is_crash,
)
from harness.report.paired import PairingError
from harness.report.rows import RouteRow, append_route_row
from tests.unit.test_report import make_row


def _ref(seeds: tuple[int, ...] = (0, 1, 2, 3)) -> list[RouteRow]:
    """3 routes x 4 seeds; DS wobbles 60 ... 100 by route and seed; route c collides once per run."""
    rows = []
    for i, route in enumerate(("a", "b", "c")):
        for seed in seeds:
            ds = 100.0 - 10.0 * ((i + seed) % 5)
            rows.append(make_row(route_id=route, route_index=i, seed=seed, DS=ds, IS=ds / 100,
                                 collisions_vehicle=int(route == "c")))
    return rows


def _cand(**changes: object) -> list[RouteRow]:
    """The reference's seeds 0, 1 (6 pairs) with ``changes`` applied to every row."""
    return [replace(r, **changes) for r in _ref() if r.seed in (0, 1)]  # type: ignore[arg-type]


def _check(checks: list, prefix: str):  # type: ignore[no-untyped-def]
    return next(c for c in checks if c.what.startswith(prefix))


def test_identical_candidate_passes_every_check() -> None:
    checks = compare_rows(_ref(), _cand())
    assert all(c.ok for c in checks)
    assert _check(checks, "mean DS").value == 1.0


def test_ds_drop_on_every_pair_is_a_regression_at_the_exact_sign_flip_p() -> None:
    cand = [replace(r, DS=r.DS - 5.0) for r in _cand()]
    ds = _check(compare_rows(_ref(), cand), "mean DS")
    assert not ds.ok and ds.value == pytest.approx(1 / 64) and ds.value <= GATE_DS_ALPHA  # 1 of 2^6 patterns


def test_ds_drop_on_four_of_six_pairs_passes() -> None:
    # four pairs -5, two +5: sum -10. A sign pattern with k pairs at +5 sums to 5 (2k - 6) <= -10 for k <= 2:
    # C(6, 0) + C(6, 1) + C(6, 2) = 22 of 64 patterns, p = 22/64
    cand = [replace(r, DS=r.DS + (5.0 if k < 2 else -5.0)) for k, r in enumerate(_cand())]
    ds = _check(compare_rows(_ref(), cand), "mean DS")
    assert ds.ok and ds.value == pytest.approx(22 / 64)


def test_non_finite_candidate_ds_fails_the_gate() -> None:
    cand = _cand()
    cand[0] = replace(cand[0], DS=float("nan"))
    assert not _check(compare_rows(_ref(), cand), "mean DS").ok


def test_ds_rise_never_fails() -> None:
    cand = [replace(r, DS=r.DS + 20.0) for r in _cand()]
    ds = _check(compare_rows(_ref(), cand), "mean DS")
    assert ds.ok and ds.value == 1.0  # every sign pattern's sum is <= +120


def test_red_light_runner_fails_the_infraction_check_even_with_the_same_ds() -> None:
    cand = _cand(red_light=2)  # 12 red lights over 6 km where the reference has none
    red = _check(compare_rows(_ref(), cand), "red_light")
    assert not red.ok and red.value <= GATE_INFRACTION_ALPHA and red.candidate == pytest.approx(2.0)


def test_one_red_light_in_six_runs_passes() -> None:
    cand = _cand()
    cand[0] = replace(cand[0], red_light=1)
    assert all(c.ok for c in compare_rows(_ref(), cand))


def test_an_infraction_the_reference_also_commits_needs_more_to_bite() -> None:
    # route c collides once per run in both: the same rate (2 events on 6 km against 4 on the reference's 12)
    assert _check(compare_rows(_ref(), _cand()), "collisions_vehicle").ok
    # three per run on route c against one: 6 vs 4 events, the candidate's 6 of 18 km, P(X >= 6 | n 10, 1/3)
    # = 0.077 -> passes; nine per run: 18 vs 4, P(X >= 18 | n 22, 1/3) = 1.2e-6, x 5 (Holm) -> fails
    cand = [replace(r, collisions_vehicle=3 * r.collisions_vehicle) for r in _cand()]
    assert _check(compare_rows(_ref(), cand), "collisions_vehicle").ok
    cand = [replace(r, collisions_vehicle=9 * r.collisions_vehicle) for r in _cand()]
    assert not _check(compare_rows(_ref(), cand), "collisions_vehicle").ok


def test_infraction_p_values_are_holm_adjusted_over_the_kinds() -> None:
    checks = [c for c in compare_rows(_ref(), _cand(red_light=1)) if "/km" in c.what]
    assert [c.what.split("/")[0] for c in checks] == list(COUNT_KINDS)
    red = checks[0]
    # 6 red lights, none in the reference, on the candidate's 6 of the 18 km: P(X >= 6 | n 6, 1/3), Holm x 5
    assert red.value == pytest.approx(min(1.0, len(COUNT_KINDS) * (1 / 3) ** 6))


def test_rates_pool_every_reference_seed_not_only_the_pairs() -> None:
    ref = _ref(seeds=tuple(range(16)))  # 48 route runs, 48 km, no red light
    cand = _cand()
    for k in range(4):  # 4 red lights in the 6 paired runs
        cand[k] = replace(cand[k], red_light=1)
    red = _check(compare_rows(ref, cand), "red_light")
    # on the 6 pairs alone: P(X >= 4 | n 4, 1/2) x 5 = 0.31, a pass; on all 48 reference km: (6/54)^4 x 5 = 7.6e-4
    assert "ref. 48 runs" in red.what and red.reference == 0.0
    assert not red.ok and red.value == pytest.approx(len(COUNT_KINDS) * (6 / 54) ** 4)


@pytest.mark.parametrize("status", ["Failed - Agent crashed", "Failed - Simulation crashed",
                                    "Failed - Agent couldn't be set up", "Failed - planner timed out after 1.0 s",
                                    "Failed - simulation error: FatalTraCIError: x"])
def test_crashed_candidate_rows_fail_the_gate(status: str) -> None:
    assert is_crash(status)
    cand = _cand()
    cand[-1] = replace(cand[-1], status=status)
    assert not _check(compare_rows(_ref(), cand), "candidate route runs crashed").ok


def test_driving_failures_are_not_crashes() -> None:
    assert not is_crash("Failed - Agent got blocked") and not is_crash("Failed - Agent deviated from the route")


def test_missing_candidate_route_run_fails_the_gate() -> None:
    check = _check(compare_rows(_ref(), _cand()[1:]), "reference route runs missing")
    assert not check.ok and check.value == 1


def test_candidate_seeds_missing_from_the_reference_is_bad_input() -> None:
    with pytest.raises(PairingError, match="candidate seeds not in the reference: 7, 8"):
        compare_rows(_ref(), [replace(r, seed=r.seed + 7) for r in _cand()])
    with pytest.raises(PairingError, match="two route runs of route a seed 0"):
        compare_rows(_ref(), _cand() + _cand()[:1])
    with pytest.raises(PairingError, match="suite differs"):
        compare_rows(_ref(), _cand(suite="town01_like"))


def _write(path: Path, rows: list[RouteRow]) -> Path:
    for r in rows:
        append_route_row(path, r)
    return path


def test_gate_exit_codes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    ref = _write(tmp_path / "ref.csv", _ref())
    good = tmp_path / "good"
    good.mkdir()
    _write(good / "routes.csv", _cand())
    bad = _write(tmp_path / "bad.csv", [replace(r, DS=r.DS - 10.0) for r in _cand()])
    alien = _write(tmp_path / "alien.csv", [replace(r, seed=r.seed + 9) for r in _cand()])
    assert cli_main(["compare", "--reference", str(ref), "--candidate", str(good)]) == 0
    assert "ΔDS (candidate - reference) +0.0, 90% paired interval" in capsys.readouterr().out
    assert cli_main(["compare", "--reference", str(ref), "--candidate", str(bad)]) == 1
    assert "REGRESSION" in capsys.readouterr().out
    assert cli_main(["compare", "--reference", str(ref), "--candidate", str(alien)]) == 2
    assert "seeds not in the reference: 9, 10" in capsys.readouterr().err
    assert cli_main(["compare", "--reference", str(ref), "--candidate", str(tmp_path / "none")]) == 2
    assert cli_main(["compare", "--reference", str(ref)]) == 2
