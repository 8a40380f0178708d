"""The collected roots' dataset caches read as one training dataset: every root's cache (rendered first where it
is missing, ``policies.futurex.data.root_cache``), its frames concatenated without holding any array twice, and
the shifted/rotated copy of chosen frames read apart (the world stage's augmented rows)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from policies.futurex.data import DatasetArrays, FrameInputs, root_cache, valid_frames
from policies.futurex.train_config import TrainConfig

_CACHE_FRAME_KEYS = ("bev", "speed", "tp", "cmd", "bev_a", "tp_a", "lab", "lab_a")  # per-frame arrays of a cache
_AUG_KEYS = ("bev_a", "tp_a", "lab_a")  # the shifted/rotated copy's arrays among them


def _root_cache(root: Path, cfg: TrainConfig) -> tuple[Path, DatasetArrays | None]:
    """One root's cache file (policies.futurex.data.root_cache: keyed on the episodes, the BEV version and
    spec, the horizon and the augmentation), and the freshly rendered dataset when it had to be built."""
    return root_cache(root, int(cfg.model.get("horizon", 8)), cfg.seed)


def load_caches(caches: list[Path], horizon: int, augmented: bool = True) -> DatasetArrays:
    """Dataset caches (one per root) as one dataset, in order; episode indices are offset and
    ``episode_root`` says which cache each episode came from. Reads one array of one file at a
    time into preallocated outputs, so memory peaks at the result plus one root's largest array
    (the 5.8 GB autopilot cache is never held twice). ``augmented=False`` never reads the shifted/rotated
    copy (``aug`` and ``labels_aug`` are None): half the BEV bytes, for the world stage's clean encoding."""
    files = [np.load(c, allow_pickle=False) for c in caches]
    try:
        channels = {int(f["channels"]) for f in files}
        if len(channels) != 1:
            raise ValueError(f"dataset caches {[str(c) for c in caches]} have different BEV channel counts {channels}")
        episodes = [f["episode"] for f in files]
        n = [len(e) for e in episodes]

        def cat(key: str) -> np.ndarray:
            if len(files) == 1:
                return np.asarray(files[0][key])  # one root: its array as read, no copy
            first = files[0][key]
            out = np.empty((sum(n), *first.shape[1:]), dtype=first.dtype)
            out[: n[0]] = first
            del first
            o = n[0]
            for f, k in zip(files[1:], n[1:]):
                out[o:o + k] = f[key]
                o += k
            return out

        frame = {k: cat(k) for k in _CACHE_FRAME_KEYS if augmented or k not in _AUG_KEYS}
        keys = [[str(k) for k in f["route_key"]] for f in files]
        offsets = np.cumsum([0] + [len(k) for k in keys[:-1]])
        episode = np.concatenate([e + o for e, o in zip(episodes, offsets)]).astype(np.int32)
        label_ok = np.concatenate([f["label_ok"] if "label_ok" in f.files else np.ones(k, bool)  # autopilot-only
                                   for f, k in zip(files, n)])
    finally:
        for f in files:
            f.close()
    return DatasetArrays(
        FrameInputs(frame["bev"], frame["speed"], frame["tp"], frame["cmd"]),
        FrameInputs(frame["bev_a"], frame["speed"], frame["tp_a"], frame["cmd"]) if augmented else None,
        frame["lab"], frame["lab_a"] if augmented else None, valid_frames(episode, horizon) & label_ok, episode,
        [k for ks in keys for k in ks], channels.pop(), label_ok,
        np.concatenate([np.full(len(k), i, np.int32) for i, k in enumerate(keys)]))


def cache_files(cfg: TrainConfig) -> list[Path]:
    """The cache file of ``data_root`` and of every ``extra_data_roots`` entry, in order, each rendered first if
    missing (and dropped once written)."""
    return [_root_cache(Path(r), cfg)[0] for r in (cfg.data_root, *cfg.extra_data_roots)]


def load_augmented_rows(caches: list[Path], rows: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The shifted/rotated copy of frames ``rows`` (int [A] ascending, indices into ``load_caches(caches)``'s
    frames): packed BEVs uint8 [A, C/8, H, W], target points float32 [A, 2] and labels float32 [A, T, 3] in the
    augmented frame. One root at a time, so memory peaks at the result plus one root's copy."""
    parts: dict[str, list[np.ndarray]] = {k: [] for k in _AUG_KEYS}
    offset = 0
    for c in caches:
        with np.load(c, allow_pickle=False) as f:
            n = len(f["episode"])
            local = rows[(rows >= offset) & (rows < offset + n)] - offset
            for k in _AUG_KEYS:
                parts[k].append(np.asarray(f[k][local]))
        offset += n
    bev, tp, lab = (np.concatenate(parts[k]) for k in _AUG_KEYS)
    if len(bev) != len(rows):
        raise ValueError(f"augmented rows reach frame {int(rows.max())}, but the caches hold {offset} frames")
    return bev, tp, lab


def cached_arrays(cfg: TrainConfig) -> DatasetArrays:
    """``data_root``'s episodes, then those of every ``extra_data_roots`` entry, as one dataset."""
    roots = (cfg.data_root, *cfg.extra_data_roots)
    if len(roots) == 1:
        cache, data = _root_cache(Path(roots[0]), cfg)
        if data is not None:
            return data  # just rendered: no need to read it back
        caches = [cache]
    else:  # each freshly rendered root is dropped once its cache is written (holding them all beside
        # load_caches' output doubled the peak: expert + two DAgger roots, 10.3 GB of caches, ran out of 24 GiB)
        caches = cache_files(cfg)
    return load_caches(caches, int(cfg.model.get("horizon", 8)))
