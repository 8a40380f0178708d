"""Training data for FutureX / LTF from collected expert episodes (SPEC §10, issue 4).

Each episode (``futurex-sumo collect``) holds object-level snapshots every 0.5 s. A frame f
gives one sample when frames f−2 … f+T exist:
- input: the BEV rendered by the harness's own renderer (history f−1, f−2 = −0.5 s, −1.0 s),
  speed, target point and command exactly as the harness computes them at evaluation;
- label: the expert's next T poses at 0.5 s (x, y, heading) in the ego frame of f;
- latent targets: the inputs at f + k·N (k = 1..K, N = T/K), encoded by the model itself.
Augmentation against covariate shift: a second copy of each frame's input rendered from a
laterally shifted / rotated ego pose, with its labels and target point re-expressed in that
shifted frame (the expert's future stays where it was, so the label steers back to it).

The rendered frames of one root are cached beside its episodes (``root_cache``) in a file named by
``cache_key``: a digest of everything the rendering and the labels depend on (the episodes' bytes, the
networks they render on, BEV_VERSION and the BEV spec, the horizon, the augmentation and its seed, and
CACHE_FORMAT), which the cache also stores and which is checked before a cache is reused.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from harness.geometry import world_to_ego, wrap_angle
from harness.records import EgoState, Snapshot
from harness.route import Route
from harness.run.episode_io import load_episode, load_extra, load_meta
from harness.sense.bev import BEV_VERSION, CHANNELS, BevRenderer, BevSpec
from harness.sense.observation import RouteTracker
from harness.suite import SuiteError, load_suite, resolve_suite_path
from harness.sumo.netmap import load_static_map

HISTORY_FRAMES = 2  # frames before f rendered into the −0.5 s / −1.0 s channels
STANDING_SPEED_MPS = 0.1  # [m/s] "standing" for thin_standing
STANDING_PROGRESS_M = 0.5  # [m] ... and moving less than this over the label horizon
AUG_LATERAL_M = 1.0  # [m] max lateral shift of the augmented copy
AUG_YAW_RAD = math.radians(10.0)  # [rad] max rotation of the augmented copy
CACHE_FORMAT = 2  # the dataset cache's arrays and label conventions; bump and every cache is rebuilt


@dataclass(frozen=True)
class DataConfig:
    root: Path  # collected episodes: root/<suite>/<route>_seed<s>.npz
    horizon: int = 8  # T labels at 0.5 s
    augment: bool = True  # add the shifted/rotated copy of every frame
    val_fraction: float = 0.15  # routes held out for validation (split by route, not by frame)
    only_completed: bool = True  # skip expert episodes that did not complete
    seed: int = 0


@dataclass
class FrameInputs:
    """Everything the model sees at one frame (one copy: clean or augmented)."""

    bev: np.ndarray  # uint8 [N, C/8·, H, W] bit-packed along channels
    speed: np.ndarray  # float32 [N] [m/s]
    target_point: np.ndarray  # float32 [N, 2] ego frame [m]
    command: np.ndarray  # int64 [N]


@dataclass
class DatasetArrays:
    clean: FrameInputs  # per frame of every episode
    aug: FrameInputs | None  # per frame, augmented copy (None without augmentation)
    labels_clean: np.ndarray  # float32 [N, T, 3] expert future in the clean ego frame
    labels_aug: np.ndarray | None  # float32 [N, T, 3] in the augmented frame
    valid: np.ndarray  # bool [N]: frame f has history and T future frames, and label_ok
    episode: np.ndarray  # int32 [N] episode index of each frame
    route_key: list[str]  # per episode "suite/route_id"
    channels: int
    label_ok: np.ndarray | None = None  # bool [N]: the expert drove the T steps after f (None: all did)
    episode_root: np.ndarray | None = None  # int [E]: which root each episode came from (0 = data_root)


def usable_episode(meta: dict[str, Any]) -> bool:
    """Train on this episode? Autopilot episodes only when completed (a deviated or blocked expert
    run may hold a SUMO teleport of the background); DAgger episodes (meta "handover") always, as
    their labels come only from the autopilot's stretches, whatever the learner did in between."""
    return "handover" in meta or str(meta.get("status", "")).startswith("Completed")


def label_ok_frames(expert_step: np.ndarray | None, n: int, horizon: int) -> np.ndarray:
    """bool [n]: the motion over steps f … f+T−1 (saved frame f to f+T) was all the expert's.

    expert_step: bool [n] (DAgger episodes, harness.run.dagger.expert_steps) or None (autopilot
    episodes: every step is the expert's). Frames without T later frames are False.
    """
    ok = np.ones(n, dtype=bool) if expert_step is None else np.asarray(expert_step, dtype=bool)[:n]
    if len(ok) < n:
        ok = np.concatenate([ok, np.zeros(n - len(ok), dtype=bool)])
    c = np.concatenate([[0], np.cumsum(~ok)])  # [n+1] non-expert steps before each index
    f = np.arange(n)
    has_future = f + horizon < n
    end = np.minimum(f + horizon, n)
    return has_future & (c[end] - c[f] == 0)


def _route_from(points: np.ndarray, commands: np.ndarray, route_id: str) -> Route:
    n = len(points)
    return Route(route_id, 0, (), (), points.astype(np.float64), commands.astype(np.int8), np.zeros(n, np.int32))


def _future_labels(egos: Sequence[EgoState], f: int, frame: EgoState, horizon: int) -> np.ndarray:
    """float32 [T, 3] poses f+1..f+T in ``frame`` (x forward, y left [m], heading [rad])."""
    fut = egos[f + 1:f + 1 + horizon]
    xy = world_to_ego(np.array([[e.x, e.y] for e in fut]), frame.x, frame.y, frame.yaw)  # [T, 2]
    hd = np.array([wrap_angle(e.yaw - frame.yaw) for e in fut])  # [T]
    return np.concatenate([xy, hd[:, None]], axis=1).astype(np.float32)


def _shifted(ego: EgoState, rng: np.random.Generator) -> EgoState:
    dy = float(rng.uniform(-AUG_LATERAL_M, AUG_LATERAL_M))
    dyaw = float(rng.uniform(-AUG_YAW_RAD, AUG_YAW_RAD))
    return replace(ego, x=ego.x - dy * math.sin(ego.yaw), y=ego.y + dy * math.cos(ego.yaw),
                   yaw=wrap_angle(ego.yaw + dyaw))


def _episode_arrays(path: Path, renderer_for: dict[str, BevRenderer], cfg: DataConfig,
                    rng: np.random.Generator) -> tuple[dict[str, np.ndarray], str]:
    snaps, meta = load_episode(path)
    extra = load_extra(path)
    suite_path = str(episode_suite_path(meta["suite_path"]))
    if suite_path not in renderer_for:
        suite = load_suite(suite_path)
        renderer_for[suite_path] = BevRenderer(load_static_map(suite.network, suite.poly), BevSpec())
    renderer = renderer_for[suite_path]
    route = _route_from(extra["route_points"], extra["route_commands"], meta["route_id"])
    tracker = RouteTracker(route)
    egos = [s.ego for s in snaps]
    n, T = len(snaps), cfg.horizon
    out: dict[str, list[Any]] = {k: [] for k in ("bev", "speed", "tp", "cmd", "lab", "bev_a", "tp_a", "lab_a")}
    valid = np.zeros(n, dtype=bool)
    for f, snap in enumerate(snaps):
        tracker.update(snap.ego)
        history = snaps[max(0, f - HISTORY_FRAMES):f]
        ahead = tracker.route_ahead_world()
        copies: list[tuple[str, Snapshot]] = [("", snap)]
        if cfg.augment:
            copies.append(("_a", replace(snap, ego=_shifted(snap.ego, rng))))
        for suffix, s in copies:
            bev = renderer.render(s, ahead, history)  # uint8 [C, H, W]
            out["bev" + suffix].append(np.packbits(bev > 0, axis=0))
            out["tp" + suffix].append(tracker.target_point(s.ego))
            lab = _future_labels(egos, f, s.ego, T) if f + T < n else np.zeros((T, 3), np.float32)
            out["lab" + suffix].append(lab)
        out["speed"].append(np.float32(snap.ego.speed))
        out["cmd"].append(np.int64(tracker.command()))
        valid[f] = f + T < n  # the first frames have no history, as the first observation of an episode
    arrays = {k: np.stack(v) for k, v in out.items() if v}
    arrays["label_ok"] = label_ok_frames(extra.get("expert_step"), n, T)
    arrays["valid"] = valid & arrays["label_ok"]
    return arrays, f"{meta['suite']}/{meta['route_id']}"


def build_arrays(cfg: DataConfig, episodes: Sequence[Path] | None = None, progress: bool = True) -> DatasetArrays:
    """Render every collected frame once (plus its augmented copy)."""
    paths = list(episodes) if episodes is not None else sorted(cfg.root.glob("*/*.npz"))
    if cfg.only_completed:
        paths = [p for p in paths if usable_episode(load_meta(p))]
    if not paths:
        raise FileNotFoundError(f"no collected episodes under {cfg.root} (run `futurex-sumo collect` first)")
    rng = np.random.default_rng(cfg.seed)
    renderers: dict[str, BevRenderer] = {}
    parts, keys, ep_idx = [], [], []
    it: Iterable[Path] = paths
    if progress:
        from tqdm import tqdm

        it = tqdm(paths, desc="render dataset", unit="episode")
    for i, p in enumerate(it):
        arrays, key = _episode_arrays(p, renderers, cfg, rng)
        parts.append(arrays)
        keys.append(key)
        ep_idx.append(np.full(len(arrays["valid"]), i, dtype=np.int32))

    def cat(k: str) -> np.ndarray:
        return np.concatenate([a[k] for a in parts])

    clean = FrameInputs(cat("bev"), cat("speed"), cat("tp"), cat("cmd"))
    aug = FrameInputs(cat("bev_a"), cat("speed"), cat("tp_a"), cat("cmd")) if cfg.augment else None
    return DatasetArrays(clean, aug, cat("lab"), cat("lab_a") if cfg.augment else None, cat("valid"),
                         np.concatenate(ep_idx), keys, channels=len(CHANNELS), label_ok=cat("label_ok"))


def split_by_route(data: DatasetArrays, val_fraction: float, seed: int,
                   routes: Sequence[str] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Frame indices (valid only) of train / validation, split by route (all seeds of a route together).

    ``routes``: the route keys the held-out ones are drawn from (default every route of ``data``); pass the
    expert root's own routes so that later roots (DAgger rounds) never change which routes are held out."""
    routes = sorted(set(data.route_key) if routes is None else set(routes))
    rng = np.random.default_rng(seed)
    n_val = max(1, int(round(val_fraction * len(routes)))) if len(routes) > 1 else 0
    val_routes = set(rng.permutation(routes)[:n_val].tolist())
    ep_is_val = np.array([k in val_routes for k in data.route_key])
    frame_val = ep_is_val[data.episode]
    idx = np.arange(len(data.valid))
    return idx[data.valid & ~frame_val], idx[data.valid & frame_val]


def valid_frames(episode: np.ndarray, horizon: int) -> np.ndarray:
    """bool [N]: frame i has ``horizon`` later frames in its own episode (episode int [N], contiguous)."""
    starts = np.r_[0, np.flatnonzero(np.diff(episode)) + 1]  # [E] first frame of each episode
    lengths = np.diff(np.r_[starts, len(episode)])  # [E]
    pos = np.arange(len(episode)) - np.repeat(starts, lengths)  # [N] index within the episode
    return pos + horizon < np.repeat(lengths, lengths)


def thin_standing(data: DatasetArrays, idx: np.ndarray, keep: float, seed: int) -> np.ndarray:
    """Drop most samples where the expert stands still for the whole horizon.

    The expert stands ~40 % of the time (queues, red lights); trained on that as is, a cloned
    policy learns "standing -> keep standing" and never starts (the inertia problem of
    behaviour cloning, Codevilla et al. 2019). Keeps each such sample with probability ``keep``.
    """
    speed = data.clean.speed[idx]  # [N] [m/s]
    last_x = data.labels_clean[idx, -1, 0]  # [N] [m] expert's forward progress after T·0.5 s
    stays = (speed < STANDING_SPEED_MPS) & (last_x < STANDING_PROGRESS_M)
    rng = np.random.default_rng(seed)
    return idx[~stays | (rng.random(len(idx)) < keep)]


def unpack_bev(packed: np.ndarray, channels: int) -> np.ndarray:
    """uint8 [..., ceil(C/8), H, W] bit-packed -> uint8 [..., C, H, W] in {0, 255}."""
    axis = packed.ndim - 3
    return (np.unpackbits(packed, axis=axis, count=channels) * 255).astype(np.uint8)


# ---------------------------------------------------------------- the rendered dataset cache


class CacheKeyError(ValueError):
    """A dataset cache file that was written under another key than the one asked for."""


def _file_digest(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def episode_suite_path(recorded: str) -> Path:
    """The suite an episode was collected on: the path it recorded, else the bundled suite of that file name.

    Episodes record the absolute path of their suite, which names the clone that collected them
    (committed episodes travel to clones elsewhere); a bundled suite is found again by its name.
    """
    p = Path(recorded)
    if p.is_file():
        return p
    try:
        return resolve_suite_path(p.name)
    except SuiteError:
        raise SuiteError(p, "the suite this episode was collected on is neither at its recorded path nor a bundled "
                            "suite of that name in networks/") from None


def _network_digests(suite_path: str) -> list[str]:
    """Digests of the network and polygon files a suite renders from ("missing: ..." where one is absent)."""
    try:
        suite = load_suite(episode_suite_path(suite_path))
    except (OSError, ValueError) as exc:  # neither recorded nor bundled: the suite's file name alone keys it
        return [f"unloadable: {type(exc).__name__}"]
    files = [Path(suite.network)] + ([Path(suite.poly)] if suite.poly else [])
    return [_file_digest(f) if f.is_file() else f"missing: {f}" for f in files]


def cache_key(episodes: Sequence[Path], horizon: int, seed: int, augment: bool = True) -> str:
    """12 hex digits naming everything the rendered cache of ``episodes`` (in this order) depends on.

    The episodes' bytes (a re-collected episode changes it, also at the same size), the networks their
    suites render on, BEV_VERSION and BevSpec's manifest, the label horizon T, the augmentation (on,
    its bounds, its seed), the history frames and CACHE_FORMAT.
    """
    recipe = {"format": CACHE_FORMAT, "bev_version": BEV_VERSION, "bev": BevSpec().manifest(),
              "horizon": int(horizon), "seed": int(seed), "augment": bool(augment), "history_frames": HISTORY_FRAMES,
              "aug_lateral_m": AUG_LATERAL_M, "aug_yaw_rad": AUG_YAW_RAD}
    networks: dict[str, list[str]] = {}  # per recorded suite path, each computed once
    items = []
    for p in map(Path, episodes):
        recorded = str(load_meta(p).get("suite_path", ""))
        if recorded not in networks:
            networks[recorded] = _network_digests(recorded)
        # the suite's file name, not its path (which names the clone that collected the episode), beside the
        # digests of the networks it renders on (two suites of one name in different folders stay apart)
        items.append((f"{p.parent.name}/{p.name}", _file_digest(p), Path(recorded).name, networks[recorded]))
    text = json.dumps({"recipe": recipe, "episodes": items}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def cache_file(root: Path, key: str) -> Path:
    """Where the cache of ``root``'s episodes under ``key`` lives (beside them)."""
    return Path(root) / f"dataset_{key}.npz"


def save_cache(path: Path, data: DatasetArrays, key: str) -> None:
    """Write ``data`` (with its augmented copy) and its key to ``path`` atomically (.npz, no pickle).

    The temporary file is this process's own: the training chain runs FutureX and ltf side by side on one data
    root, and both render and save the same cache (with one shared temporary name, one rename pulled the file
    from under the other's writes)."""
    assert data.aug is not None and data.labels_aug is not None and data.label_ok is not None
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp.npz")
    np.savez(tmp, bev=data.clean.bev, speed=data.clean.speed, tp=data.clean.target_point, cmd=data.clean.command,
             bev_a=data.aug.bev, tp_a=data.aug.target_point, lab=data.labels_clean, lab_a=data.labels_aug,
             valid=data.valid, episode=data.episode, route_key=np.array(data.route_key), channels=data.channels,
             label_ok=data.label_ok, cache_key=np.array(key))
    tmp.replace(path)


def check_cache(path: Path, key: str) -> None:
    """Raise CacheKeyError unless the cache at ``path`` was written under ``key``."""
    with np.load(path, allow_pickle=False) as f:
        stored = str(f["cache_key"]) if "cache_key" in f.files else None
    if stored != key:
        raise CacheKeyError(f"{path}: dataset cache written under key {stored!r}, this data and configuration "
                            f"need {key!r}; delete the file to re-render it")


def root_cache(root: Path, horizon: int, seed: int, progress: bool = True) -> tuple[Path, DatasetArrays | None]:
    """One root's cache file (rendered once per key, beside its episodes), and the freshly rendered
    dataset when it had to be built (else None: read it with ``policies.futurex.dataset.load_caches``)."""
    paths = [p for p in sorted(Path(root).glob("*/*.npz")) if usable_episode(load_meta(p))]
    if not paths:
        raise FileNotFoundError(f"no collected episodes under {root}: run `futurex-sumo collect` first")
    key = cache_key(paths, horizon, seed)
    cache = cache_file(root, key)
    if cache.is_file():
        check_cache(cache, key)
        return cache, None
    data = build_arrays(DataConfig(Path(root), horizon=horizon, augment=True, seed=seed), paths, progress)
    save_cache(cache, data, key)
    return cache, data
