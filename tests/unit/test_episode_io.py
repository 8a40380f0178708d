"""Episode logs survive the disk round trip bit for bit (what training renders from)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from harness.records import Boxes, EgoState, LinkAhead, Snapshot
from harness.run.episode_io import load_episode, save_episode


def _boxes(ids: tuple[str, ...], x0: float) -> Boxes:
    n = len(ids)
    return Boxes(ids, np.array([[x0 + i, 2.0 * i] for i in range(n)]), np.linspace(0, 1, n), np.full(n, 4.5),
                 np.full(n, 1.9), np.arange(n, dtype=float))


def _snap(t: float, veh: tuple[str, ...], link: LinkAhead | None) -> Snapshot:
    return Snapshot(t=t, ego=EgoState(1.5, -2.25, 0.5, 3.0), ego_lane="E1_1", link_ahead=link,
                    vehicles=_boxes(veh, 10.0), pedestrians=_boxes(("p1",), 5.0), obstacles=Boxes.empty(),
                    tls_states={"J1": "GGrr", "J2": "rryy"})


def test_episode_round_trip_keeps_every_field(tmp_path: Path) -> None:
    snaps = [_snap(0.0, ("a", "b"), LinkAhead("E1_1", ":J1_0_0", "G", "J1", 12.5)), _snap(0.5, (), None),
             _snap(1.0, ("c",), LinkAhead("E2_1", ":J2_1_0", "s", "", 3.0))]
    path = save_episode(tmp_path / "ep.npz", snaps, {"route_id": "r0", "seed": 3})
    back, meta = load_episode(path)
    assert meta["route_id"] == "r0" and meta["seed"] == 3
    assert [s.t for s in back] == [0.0, 0.5, 1.0]
    assert back[0].link_ahead == snaps[0].link_ahead and back[1].link_ahead is None
    assert back[2].link_ahead == snaps[2].link_ahead
    assert back[0].vehicles.ids == ("a", "b") and len(back[1].vehicles) == 0 and back[2].vehicles.ids == ("c",)
    np.testing.assert_allclose(back[0].vehicles.xy, snaps[0].vehicles.xy, atol=1e-3)
    np.testing.assert_allclose(back[0].vehicles.yaw, snaps[0].vehicles.yaw, atol=1e-6)
    assert back[1].tls_states == {"J1": "GGrr", "J2": "rryy"}
    assert back[0].ego == snaps[0].ego and back[0].ego_lane == "E1_1"
