"""Durable CSV appends and atomic whole-file writes, shared by every result file (SPEC §8). Pure I/O; no SUMO.

``append_csv`` opens the file with ``O_APPEND``, takes an exclusive ``flock`` (so concurrent workers never
interleave and exactly one writes the header), issues one ``write()`` of the whole encoded line(s), then
``fsync``. A SIGKILL therefore loses nothing already appended, and a crash mid-write can leave at most one
unterminated last line, which ``read_csv_records`` skips (and which the next append isolates by starting
with a newline). Whole-file outputs (summary, JSON, XML) go through ``write_atomic``: a temporary file in
the same folder, ``os.replace``-d.

- String fields are written on one line: CR/LF inside a string become spaces.
- Floats are written with ``repr`` (exact round trip); NaN is ``nan``.
"""

from __future__ import annotations

import csv
import io
import os
import tempfile
import warnings
from collections.abc import Iterable, Sequence
from pathlib import Path

try:  # POSIX advisory locks; without them appends are still atomic, headers may repeat
    import fcntl
except ImportError:  # pragma: no cover - non-POSIX
    fcntl = None  # type: ignore[assignment]

PathLike = str | os.PathLike[str]

REPORT_FILE_MODE = 0o644


# ---------------------------------------------------------------- encoding


def _format(value: object) -> str:
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, str):
        return value.replace("\r\n", " ").replace("\r", " ").replace("\n", " ")
    return str(value)


def encode_csv_line(values: Iterable[object]) -> bytes:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow([_format(v) for v in values])
    return buf.getvalue().encode("utf-8")


def append_csv(path: PathLike, header: Sequence[str], body: bytes) -> None:
    """Append ``body`` (complete lines) with one write(); header first if the file is empty."""
    head = encode_csv_line(header)
    fd = os.open(path, os.O_RDWR | os.O_APPEND | os.O_CREAT, 0o644)
    try:
        if fcntl is not None:
            fcntl.flock(fd, fcntl.LOCK_EX)
        size = os.fstat(fd).st_size
        if size == 0:
            data = head + body
        else:
            first = os.pread(fd, len(head), 0)
            if first != head:
                raise ValueError(
                    f"{os.fspath(path)}: existing header {first[:200]!r} differs from {head!r}; write to a new file"
                )
            # a crash may have left an unterminated line: start ours on a fresh line
            data = body if os.pread(fd, 1, size - 1) == b"\n" else b"\n" + body
        view = memoryview(data)
        while view:  # one write() for a regular file; the loop only guards short writes
            view = view[os.write(fd, view) :]
        os.fsync(fd)
    finally:
        if fcntl is not None:
            fcntl.flock(fd, fcntl.LOCK_UN)
        os.close(fd)
    if size == 0:
        _fsync_dir(Path(path).parent)


def _fsync_dir(folder: Path) -> None:
    try:
        dfd = os.open(folder, os.O_RDONLY)
    except OSError:  # pragma: no cover - platforms without directory fds
        return
    try:
        os.fsync(dfd)
    except OSError:  # pragma: no cover
        pass
    finally:
        os.close(dfd)


def read_csv_records(path: PathLike, required: Sequence[str]) -> list[dict[str, str]]:
    """Complete lines of a CSV as dicts; unterminated / malformed lines are skipped."""
    p = Path(path)
    if not p.exists():
        return []
    data = p.read_bytes()
    lines = data.split(b"\n")[:-1]  # the last piece is b"" or an unterminated partial line
    out: list[dict[str, str]] = []
    header: list[str] | None = None
    for number, raw in enumerate(lines, start=1):
        if not raw.strip():
            continue
        try:
            values = next(csv.reader([raw.decode("utf-8")]))
        except (UnicodeDecodeError, csv.Error, StopIteration):
            warnings.warn(f"{p}:{number}: unreadable line skipped", stacklevel=3)
            continue
        if header is None:
            missing = [c for c in required if c not in values]
            if missing:
                raise ValueError(f"{p}: header lacks columns {missing}")
            header = values
            continue
        if values == header:
            continue
        if len(values) != len(header):
            warnings.warn(f"{p}:{number}: {len(values)} fields instead of {len(header)}, skipped", stacklevel=3)
            continue
        out.append(dict(zip(header, values, strict=True)))
    return out


# ---------------------------------------------------------------- atomic whole files


def write_atomic(path: PathLike, data: bytes) -> None:
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, REPORT_FILE_MODE)  # mkstemp creates 0600; reports are for everyone to read
        os.replace(tmp, p)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    _fsync_dir(p.parent)
