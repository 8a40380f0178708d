"""The FutureX training-data pipeline (policies/futurex/data.py) on hand-made expert trajectories.

Episodes are written with the harness's own ``save_episode`` (ego poses every 0.5 s, no other actors)
on the bundled ``ci`` suite's network, which the real renderer draws. Each test computes its expected
numbers by hand: an expert driving north at 5 m/s is 2.5 m further ahead every label.
"""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from harness.records import Boxes, EgoState, Snapshot
from harness.run.episode_io import save_episode
from harness.sense.bev import CHANNELS, BevRenderer
from harness.sense.observation import RouteTracker
from harness.suite import SuiteError, load_suite
from harness.sumo.netmap import load_static_map
from policies.futurex import data as D
from policies.futurex.dataset import load_caches

ROOT = Path(__file__).resolve().parents[2]
CI_SUITE = ROOT / "networks" / "ci.yaml"
DT = 0.5  # [s] between saved frames
T = 8  # label horizon
X0, Y0 = 150.0, 20.0  # [m] where the expert starts, inside ci_town's bounds (0..340 x 0..260)


# ---------------------------------------------------------------- hand-made episodes


def _snap(t: float, x: float, y: float, yaw: float, speed: float) -> Snapshot:
    return Snapshot(t=t, ego=EgoState(x, y, yaw, speed), ego_lane="", link_ahead=None, vehicles=Boxes.empty(),
                    pedestrians=Boxes.empty(), obstacles=Boxes.empty())


def north(n: int = 12, speed: float = 5.0) -> list[Snapshot]:
    """Straight north (yaw = 90°) from (X0, Y0) at ``speed``, one frame per 0.5 s."""
    return [_snap(k * DT, X0, Y0 + speed * DT * k, math.pi / 2, speed) for k in range(n)]


def circle(n: int = 12, speed: float = 5.0, radius: float = 20.0, left: bool = True) -> list[Snapshot]:
    """Starting north at (X0, Y0), a turn of ``radius`` at ``speed``: left (counter-clockwise) or right."""
    side = 1.0 if left else -1.0
    cx = X0 - side * radius  # [m] the centre lies to the left (west) of a left turn
    out = []
    for k in range(n):
        phi = side * speed * DT * k / radius  # [rad] heading change so far
        x, y = cx + side * radius * math.cos(phi), Y0 + side * radius * math.sin(phi)
        out.append(_snap(k * DT, x, y, math.pi / 2 + phi, speed))
    return out


def write_episode(folder: Path, name: str, snaps: list[Snapshot], status: str = "Completed",
                  suite_path: Path = CI_SUITE) -> Path:
    """One collected episode as ``futurex-sumo collect`` writes it; its route runs north along the track."""
    ys = np.arange(Y0, Y0 + 200.0)  # [M] 1 m route points north of the start
    points = np.stack([np.full_like(ys, X0), ys], axis=1)  # [M, 2]
    meta = {"suite": "ci", "suite_path": str(suite_path), "route_id": name, "seed": 0, "policy": "autopilot",
            "status": status}
    extra = {"route_points": points, "route_commands": np.zeros(len(points), np.int8)}
    return save_episode(folder / "ci" / f"{name}_seed0.npz", snaps, meta, extra)


def build(tmp_path: Path, snaps: list[Snapshot], augment: bool = False) -> D.DatasetArrays:
    path = write_episode(tmp_path, "r0", snaps)
    return D.build_arrays(D.DataConfig(tmp_path, horizon=T, augment=augment), [path], progress=False)


def expected_north(k: np.ndarray, speed: float = 5.0) -> np.ndarray:
    """float [T, 3] labels of the northbound expert seen from its own frame: (speed·0.5 s·k, 0, 0)."""
    return np.stack([speed * DT * k, np.zeros_like(k), np.zeros_like(k)], axis=1)


K = np.arange(1, T + 1, dtype=np.float64)  # label index 1..T


# ---------------------------------------------------------------- label frame and sign


def test_expert_driving_north_at_5_mps_gives_labels_2p5_m_apart_straight_ahead(tmp_path: Path) -> None:
    data = build(tmp_path, north())
    assert data.labels_clean.shape == (12, T, 3) and data.labels_clean.dtype == np.float32
    # x forward, not east: the world's +y (north) is the ego's +x, and nothing goes sideways
    for f in (0, 3):
        np.testing.assert_allclose(data.labels_clean[f], expected_north(K), atol=1e-4)
    assert data.valid.tolist() == [True] * 4 + [False] * 8, "frame f needs f + T < 12"
    np.testing.assert_allclose(data.clean.speed, 5.0)


@pytest.mark.parametrize("left", [True, False])
def test_a_turn_gives_labels_on_its_side_with_the_heading_turning_that_way(tmp_path: Path, left: bool) -> None:
    radius, speed = 20.0, 5.0
    lab = build(tmp_path, circle(radius=radius, speed=speed, left=left)).labels_clean[0]  # [T, 3]
    side = 1.0 if left else -1.0
    phi = speed * DT * K / radius  # [T] [rad] turned after k labels
    want = np.stack([radius * np.sin(phi), side * radius * (1.0 - np.cos(phi)), side * phi], axis=1)
    np.testing.assert_allclose(lab, want, atol=1e-4)
    assert (side * lab[:, 1] > 0).all(), "a left turn is +y (left), a right turn -y"
    assert (side * np.diff(lab[:, 2]) > 0).all(), "the heading keeps turning the same way"


def test_labels_start_from_the_next_frame_not_the_current_one(tmp_path: Path) -> None:
    speeds = [0.0, 0.0, 2.0, 4.0, 6.0, 8.0, 8.0, 8.0, 8.0, 8.0]  # [m/s] accelerating from standing
    ys = np.concatenate([[0.0], np.cumsum(np.array(speeds[1:]) * DT)])  # [10] [m] travelled
    snaps = [_snap(k * DT, X0, Y0 + float(y), math.pi / 2, v) for k, (y, v) in enumerate(zip(ys, speeds))]
    data = build(tmp_path, snaps)
    np.testing.assert_allclose(data.labels_clean[1, :, 0], ys[2:2 + T] - ys[1], atol=1e-4)  # frame 1: poses 2..9
    np.testing.assert_allclose(data.labels_clean[1, :, 1:], 0.0, atol=1e-4)


# ---------------------------------------------------------------- the shift augmentation


class TopOfRange:
    """An rng whose uniform(low, high) is always ``high``; records the ranges asked for."""

    def __init__(self) -> None:
        self.ranges: list[tuple[float, float]] = []

    def uniform(self, low: float, high: float) -> float:
        self.ranges.append((low, high))
        return high


def test_augmented_copy_is_the_clean_future_seen_from_the_shifted_pose(tmp_path: Path) -> None:
    """Shifted 1 m to the left (west) and turned 10° left: the expert's straight future lies ahead-right."""
    path = write_episode(tmp_path, "r0", north())
    rng = TopOfRange()
    arrays, key = D._episode_arrays(path, {}, D.DataConfig(tmp_path, horizon=T, augment=True), rng)  # type: ignore[arg-type]
    assert key == "ci/r0"
    assert rng.ranges[:2] == [(-1.0, 1.0), (-math.radians(10.0), math.radians(10.0))], "±1 m, ±10°"
    assert len(rng.ranges) == 2 * 12, "one shift per frame"
    th = math.radians(10.0)
    # the clean label point p = (2.5 k, 0) from the origin (0, 1) of the shifted frame, turned by −10°
    want = np.stack([2.5 * K * math.cos(th) - math.sin(th), -2.5 * K * math.sin(th) - math.cos(th),
                     np.full(T, -th)], axis=1)
    np.testing.assert_allclose(arrays["lab_a"][0], want, atol=1e-4)
    np.testing.assert_allclose(arrays["lab"][0], expected_north(K), atol=1e-4)
    # the target point is the same world point, re-expressed the same way
    tx, ty = (float(v) for v in arrays["tp"][0])
    assert ty == pytest.approx(0.0, abs=1e-4) and tx > 0
    want_tp = [tx * math.cos(th) - math.sin(th), -tx * math.sin(th) - math.cos(th)]
    np.testing.assert_allclose(arrays["tp_a"][0], want_tp, atol=1e-4)
    assert not np.array_equal(arrays["bev_a"][0], arrays["bev"][0]), "the copy is rendered from the shifted pose"


def test_shift_is_sideways_only_within_1_m_and_10_degrees() -> None:
    rng = np.random.default_rng(0)
    ego = EgoState(10.0, 20.0, math.radians(30.0), 4.0)
    fwd = np.array([math.cos(ego.yaw), math.sin(ego.yaw)])  # [2]
    left = np.array([-fwd[1], fwd[0]])  # [2]
    lateral, turn = [], []
    for _ in range(200):
        s = D._shifted(ego, rng)
        d = np.array([s.x - ego.x, s.y - ego.y])  # [2] [m]
        assert abs(float(d @ fwd)) < 1e-9, "no shift along the heading"
        lateral.append(float(d @ left))
        turn.append(math.remainder(s.yaw - ego.yaw, 2 * math.pi))
        assert s.speed == ego.speed
    assert max(map(abs, lateral)) <= 1.0 and max(map(abs, turn)) <= math.radians(10.0) + 1e-12
    assert min(lateral) < -0.5 and max(lateral) > 0.5 and min(turn) < 0 < max(turn), "both sides"


# ---------------------------------------------------------------- split by route


def _dataset(route_keys: list[str], frames: int = 10) -> D.DatasetArrays:
    """A DatasetArrays of len(route_keys) episodes of ``frames`` frames (inputs irrelevant to the split)."""
    n = len(route_keys) * frames
    inputs = D.FrameInputs(np.zeros((n, 2, 1, 1), np.uint8), np.zeros(n, np.float32), np.zeros((n, 2), np.float32),
                           np.zeros(n, np.int64))
    episode = np.repeat(np.arange(len(route_keys), dtype=np.int32), frames)  # [N]
    valid = D.valid_frames(episode, 2)  # the last 2 frames of each episode have no labels
    return D.DatasetArrays(inputs, None, np.zeros((n, T, 3), np.float32), None, valid, episode, route_keys, 14)


@pytest.mark.parametrize("seed", range(5))
def test_split_puts_every_seed_of_a_route_on_one_side(seed: int) -> None:
    routes = [f"ci/r{i}" for i in range(6)]
    data = _dataset([r for r in routes for _ in range(3)])  # 3 seeds of each of 6 routes
    train, val = D.split_by_route(data, 0.34, seed)
    route_of = np.array(data.route_key)[data.episode]  # [N] route of each frame
    train_routes, val_routes = set(route_of[train]), set(route_of[val])
    assert not train_routes & val_routes, "a route in both train and val"
    assert len(val_routes) == 2 and len(train_routes) == 4, "round(0.34 * 6) = 2 routes held out"
    assert sorted(np.concatenate([train, val]).tolist()) == np.flatnonzero(data.valid).tolist()
    for r in val_routes:  # all of a held-out route's valid frames, of every seed, are in val
        assert set(np.flatnonzero((route_of == r) & data.valid)) <= set(val.tolist())


def test_held_out_routes_drawn_from_a_given_pool_ignore_routes_added_later() -> None:
    expert = [f"ci/r{i}" for i in range(6)]
    _, val_a = D.split_by_route(_dataset(expert), 0.34, 0)
    grown = _dataset(expert + ["ci/r9", "ci/r10"])  # a later root (a DAgger round) adds two routes
    _, val_b = D.split_by_route(grown, 0.34, 0, routes=expert)
    routes_a = set(np.array(_dataset(expert).route_key)[_dataset(expert).episode][val_a])
    routes_b = set(np.array(grown.route_key)[grown.episode][val_b])
    assert routes_a == routes_b


def test_split_of_one_route_keeps_it_for_training() -> None:
    train, val = D.split_by_route(_dataset(["ci/r0", "ci/r0"]), 0.15, 0)
    assert len(val) == 0 and len(train) == 16


# ---------------------------------------------------------------- the bit-pack round trip


def test_bit_packed_bev_unpacks_to_the_same_channels() -> None:
    rng = np.random.default_rng(1)
    bev = (rng.random((3, len(CHANNELS), 16, 24)) < 0.3).astype(np.uint8) * 255  # [N, 14, H, W] in {0, 255}
    packed = np.stack([np.packbits(b > 0, axis=0) for b in bev])  # [N, 2, H, W], as data._episode_arrays packs
    assert packed.shape == (3, 2, 16, 24)
    back = D.unpack_bev(packed, len(CHANNELS))
    assert back.dtype == np.uint8 and np.array_equal(back, bev)
    assert np.array_equal(D.unpack_bev(packed[0], len(CHANNELS)), bev[0]), "one frame [2, H, W] too"


def test_stored_bev_is_the_renderers_bev_of_that_frame(tmp_path: Path) -> None:
    snaps = north()
    data = build(tmp_path, snaps)
    suite = load_suite(CI_SUITE)
    renderer = BevRenderer(load_static_map(suite.network, suite.poly))
    path = sorted((tmp_path / "ci").glob("*.npz"))[0]
    tracker = RouteTracker(D._route_from(D.load_extra(path)["route_points"], np.zeros(200, np.int8), "r0"))
    for f, snap in enumerate(snaps[:3]):
        tracker.update(snap.ego)
        want = renderer.render(snap, tracker.route_ahead_world(), snaps[max(0, f - 2):f])  # [14, H, W]
        assert want.any()
        assert np.array_equal(D.unpack_bev(data.clean.bev[f], data.channels), want), f


def test_episode_collected_in_another_clone_renders_on_the_bundled_suite_of_its_name(tmp_path: Path) -> None:
    here = build(tmp_path / "here", north())
    elsewhere_path = write_episode(tmp_path / "elsewhere", "r0", north(), suite_path=Path("/gone/clone/networks/ci.yaml"))
    cfg = D.DataConfig(tmp_path / "elsewhere", horizon=T, augment=False)
    elsewhere = D.build_arrays(cfg, [elsewhere_path], progress=False)
    assert np.array_equal(here.clean.bev, elsewhere.clean.bev)
    assert D._network_digests("/gone/clone/networks/ci.yaml") == D._network_digests(str(CI_SUITE)), \
        "its key holds the bundled network's digests"


def test_episode_of_an_unknown_suite_names_its_recorded_path() -> None:
    with pytest.raises(SuiteError, match="/gone/networks/no_such_suite.yaml.*neither at its recorded path"):
        D.episode_suite_path("/gone/networks/no_such_suite.yaml")


# ---------------------------------------------------------------- the cache key


def test_cache_key_keeps_two_suites_of_one_file_name_apart(tmp_path: Path) -> None:
    episodes = []
    for k, folder in enumerate("ab"):
        nets = tmp_path / folder / "networks"
        nets.mkdir(parents=True)
        for name in ("ci.yaml", "ci_town.net.xml", "ci_town.poly.xml"):
            shutil.copy(CI_SUITE.parent / name, nets / name)
        episodes.append(write_episode(tmp_path / "data", f"r{k}", north(), suite_path=nets / "ci.yaml"))
    key = D.cache_key(episodes, 8, 0)
    with open(tmp_path / "b" / "networks" / "ci_town.net.xml", "a") as f:
        f.write("<!-- rebuilt -->\n")
    assert D.cache_key(episodes, 8, 0) != key, "the second ci.yaml's network is in the key too"


@pytest.fixture
def root(tmp_path: Path) -> Path:
    write_episode(tmp_path, "r0", north())
    write_episode(tmp_path, "r1", circle())
    write_episode(tmp_path, "r2", north(), status="Failed - Agent got blocked")  # not usable: left out
    return tmp_path


def _usable(root: Path) -> list[Path]:
    return sorted(p for p in root.glob("*/*.npz") if "r2" not in p.name)


def test_cache_key_changes_with_bev_version_horizon_seed_format_and_episode_bytes(
        root: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    paths = _usable(root)
    key = D.cache_key(paths, 8, 0)
    assert key == D.cache_key(paths, 8, 0) and len(key) == 12, "stable"
    assert D.cache_key(paths, 4, 0) != key, "horizon"
    assert D.cache_key(paths, 8, 1) != key, "augmentation seed"
    assert D.cache_key(paths, 8, 0, augment=False) != key
    assert D.cache_key(paths[:1], 8, 0) != key, "the set of episodes"
    with monkeypatch.context() as m:
        m.setattr(D, "BEV_VERSION", "bev-v2")
        assert D.cache_key(paths, 8, 0) != key, "BEV_VERSION"
    with monkeypatch.context() as m:
        m.setattr(D, "CACHE_FORMAT", D.CACHE_FORMAT + 1)
        assert D.cache_key(paths, 8, 0) != key, "CACHE_FORMAT"
    with monkeypatch.context() as m:
        m.setattr(D, "AUG_LATERAL_M", 2.0)
        assert D.cache_key(paths, 8, 0) != key, "augmentation bounds"
    size = paths[0].stat().st_size
    for dy in (0.5, 1.0, 0.25, 2.0, 0.75, 1.5, 3.0, 0.125):  # re-collected: one pose moved, the file as large
        snaps = north()
        snaps[5] = _snap(snaps[5].t, X0, snaps[5].ego.y + dy, math.pi / 2, 5.0)
        if write_episode(root, "r0", snaps).stat().st_size == size:
            break
    assert paths[0].stat().st_size == size, "no same-size variant found: try other offsets"
    assert D.cache_key(paths, 8, 0) != key, "a re-collected episode of the same size"


def test_cache_key_changes_when_the_network_it_renders_on_is_rebuilt(tmp_path: Path) -> None:
    nets = tmp_path / "networks"
    nets.mkdir()
    for name in ("ci.yaml", "ci_town.net.xml", "ci_town.poly.xml"):
        shutil.copy(CI_SUITE.parent / name, nets / name)
    paths = [write_episode(tmp_path / "data", "r0", north(), suite_path=nets / "ci.yaml")]
    key = D.cache_key(paths, 8, 0)
    with open(nets / "ci_town.net.xml", "a") as f:
        f.write("<!-- rebuilt -->\n")
    assert D.cache_key(paths, 8, 0) != key, "the road and lane channels come from the network"


def test_root_cache_is_reused_only_under_its_own_key(root: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    cache, built = D.root_cache(root, 8, 0, progress=False)
    assert built is not None and cache == D.cache_file(root, D.cache_key(_usable(root), 8, 0))
    assert built.route_key == ["ci/r0", "ci/r1"], "the blocked expert run is left out"
    again, rebuilt = D.root_cache(root, 8, 0, progress=False)
    assert (again, rebuilt) == (cache, None), "same data and configuration: the cache is read, not re-rendered"
    loaded = load_caches([cache], 8)  # what train.py reads back
    np.testing.assert_array_equal(loaded.labels_clean, built.labels_clean)
    np.testing.assert_array_equal(loaded.clean.bev, built.clean.bev)

    other, built4 = D.root_cache(root, 4, 0, progress=False)
    assert other != cache and built4 is not None and built4.labels_clean.shape[1] == 4, "another horizon: rebuilt"
    monkeypatch.setattr(D, "BEV_VERSION", "bev-v2")
    new_key = D.cache_key(_usable(root), 8, 0)
    shutil.copy(cache, D.cache_file(root, new_key))  # an old cache under the new key's name
    with pytest.raises(D.CacheKeyError, match=new_key):
        D.root_cache(root, 8, 0, progress=False)
    D.cache_file(root, new_key).unlink()
    fresh, built_v2 = D.root_cache(root, 8, 0, progress=False)
    assert fresh == D.cache_file(root, new_key) and built_v2 is not None, "another BEV version: rebuilt"


def test_cache_without_a_stored_key_is_refused(root: Path) -> None:
    key = D.cache_key(_usable(root), 8, 0)
    np.savez(D.cache_file(root, key), channels=14)  # as train.py wrote caches before they carried their key
    with pytest.raises(D.CacheKeyError, match="None"):
        D.root_cache(root, 8, 0, progress=False)
