"""Object-level episode logs on disk: snapshots <-> one compressed .npz per episode (pure numpy).

Data collection stores what the BEV renderer needs (no images), so training renders its
inputs with the harness's own renderer. No pickle: strings are stored as unicode arrays.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from harness.records import Boxes, EgoState, LinkAhead, Snapshot

FORMAT_VERSION = 1
_BOX_KINDS = ("vehicles", "pedestrians", "obstacles")


def _pack_boxes(snaps: Sequence[Snapshot], kind: str) -> dict[str, np.ndarray]:
    boxes = [getattr(s, kind) for s in snaps]
    counts = np.array([len(b) for b in boxes], dtype=np.int32)  # [F]
    ids = [i for b in boxes for i in b.ids]

    def cat(attr: str, width: int = 0) -> np.ndarray:
        parts = [getattr(b, attr) for b in boxes if len(b)]
        if not parts:
            return np.zeros((0, width) if width else 0, dtype=np.float32)
        return np.concatenate(parts).astype(np.float32)

    return {
        f"{kind}_count": counts,
        f"{kind}_ids": np.array(ids, dtype=np.str_),
        f"{kind}_xy": cat("xy", 2),  # float32 [A, 2] [m]; float32 keeps mm resolution over 10 km
        f"{kind}_yaw": cat("yaw"),
        f"{kind}_length": cat("length"),
        f"{kind}_width": cat("width"),
        f"{kind}_speed": cat("speed"),
    }


def save_episode(path: Path, snaps: Sequence[Snapshot], meta: dict[str, Any],
                 extra: dict[str, np.ndarray] | None = None) -> Path:
    """Write snapshots [F], a JSON-able meta dict and extra arrays (e.g. the route) to ``path`` (.npz)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    ego = np.array([[s.ego.x, s.ego.y, s.ego.yaw, s.ego.speed] for s in snaps], dtype=np.float64)  # [F, 4]
    links = [s.link_ahead for s in snaps]
    tls_ids = sorted({k for s in snaps for k in s.tls_states})
    arrays: dict[str, Any] = {  # name -> ndarray
        "t": np.array([s.t for s in snaps], dtype=np.float64),  # [F] [s]
        "ego": ego,
        "ego_lane": np.array([s.ego_lane for s in snaps], dtype=np.str_),
        "link_valid": np.array([lk is not None for lk in links], dtype=bool),
        "link_from": np.array([lk.from_lane if lk else "" for lk in links], dtype=np.str_),
        "link_via": np.array([lk.via_lane if lk else "" for lk in links], dtype=np.str_),
        "link_state": np.array([lk.state if lk else "" for lk in links], dtype=np.str_),
        "link_tls": np.array([lk.tls_id if lk else "" for lk in links], dtype=np.str_),
        "link_dist": np.array([lk.dist if lk else np.nan for lk in links], dtype=np.float64),
        "tls_ids": np.array(tls_ids, dtype=np.str_),
        "tls_states": np.array([[s.tls_states.get(k, "") for k in tls_ids] for s in snaps], dtype=np.str_).reshape(
            len(snaps), len(tls_ids)),
        "meta": np.array(json.dumps(meta | {"format_version": FORMAT_VERSION})),
    }
    for kind in _BOX_KINDS:
        arrays |= _pack_boxes(snaps, kind)
    for key, value in (extra or {}).items():
        arrays[f"extra_{key}"] = np.asarray(value)
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez_compressed(tmp, **arrays)
    tmp.replace(path)
    return path


def _unpack_boxes(data: Any, kind: str) -> list[Boxes]:
    counts = data[f"{kind}_count"]
    offs = np.concatenate([[0], np.cumsum(counts)])
    ids = data[f"{kind}_ids"]
    cols = {a: data[f"{kind}_{a}"].astype(np.float64) for a in ("xy", "yaw", "length", "width", "speed")}
    out = []
    for f in range(len(counts)):
        a, b = int(offs[f]), int(offs[f + 1])
        if a == b:
            out.append(Boxes.empty())
            continue
        out.append(Boxes(tuple(str(i) for i in ids[a:b]), cols["xy"][a:b].reshape(-1, 2), cols["yaw"][a:b],
                         cols["length"][a:b], cols["width"][a:b], cols["speed"][a:b]))
    return out


def load_meta(path: Path) -> dict[str, Any]:
    """Only the meta dict of an episode file."""
    with np.load(path, allow_pickle=False) as data:
        return dict(json.loads(str(data["meta"])))


def load_extra(path: Path) -> dict[str, np.ndarray]:
    """The extra arrays save_episode stored (e.g. route_points, route_commands)."""
    with np.load(path, allow_pickle=False) as data:
        return {k[len("extra_"):]: data[k] for k in data.files if k.startswith("extra_")}


def load_episode(path: Path) -> tuple[list[Snapshot], dict[str, Any]]:
    """Read back what save_episode wrote."""
    with np.load(path, allow_pickle=False) as data:
        meta = json.loads(str(data["meta"]))
        if meta.get("format_version") != FORMAT_VERSION:
            raise ValueError(f"{path}: episode format {meta.get('format_version')} != {FORMAT_VERSION}")
        boxes = {k: _unpack_boxes(data, k) for k in _BOX_KINDS}
        tls_ids = [str(k) for k in data["tls_ids"]]
        snaps = []
        for f, t in enumerate(data["t"]):
            x, y, yaw, v = (float(c) for c in data["ego"][f])
            link = None
            if bool(data["link_valid"][f]):
                link = LinkAhead(str(data["link_from"][f]), str(data["link_via"][f]), str(data["link_state"][f]),
                                 str(data["link_tls"][f]), float(data["link_dist"][f]))
            snaps.append(Snapshot(
                t=float(t), ego=EgoState(x, y, yaw, v), ego_lane=str(data["ego_lane"][f]), link_ahead=link,
                vehicles=boxes["vehicles"][f], pedestrians=boxes["pedestrians"][f], obstacles=boxes["obstacles"][f],
                tls_states={k: str(data["tls_states"][f, i]) for i, k in enumerate(tls_ids)},
            ))
    return snaps, meta
