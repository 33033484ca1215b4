"""The batch manifest: a JSON Lines record of what a batch did, one line per input, appended as
each input finishes (the format is in docs/batch.md).

A line is written whole: one `write` of the encoded line under an exclusive lock on the
file, then flush and fsync, so an interrupted run leaves complete lines only. A process
killed in the middle of that write (or a full disk) can still leave a torn last line:
readers ignore it, and the next writer cuts it off (under the lock) before it appends.
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import fcntl
import hashlib
import json
import os
from collections.abc import Iterator
from pathlib import Path

from meshgen.errors import MeshgenError

#: the statuses of a line: done, failed (with the error), skipped (the earlier ok still holds)
STATUSES = ("ok", "failed", "skipped")
#: bytes hashed per read: a file is hashed in pieces, never held whole
CHUNK = 1 << 20


def file_digest(path: str | Path) -> tuple[int, str]:
    """(size in bytes, SHA-256 hex digest) of a file's contents, read in pieces."""
    digest = hashlib.sha256()
    size = 0
    with open(path, "rb") as handle:
        while True:
            piece = handle.read(CHUNK)
            if not piece:
                break
            size += len(piece)
            digest.update(piece)
    return size, digest.hexdigest()


def now() -> str:
    """The time of a line: UTC, ISO 8601, to the millisecond."""
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="milliseconds")


def _lines(data: bytes, path: Path) -> Iterator[tuple[int, dict]]:
    """(line number, entry) of each whole line; a torn last line (no newline) is left out."""
    pieces = data.split(b"\n")
    whole = pieces[:-1]  # the last piece is empty (data ends in a newline) or torn
    for number, raw in enumerate(whole, start=1):
        if not raw.strip():
            continue
        try:
            entry = json.loads(raw)
        except (UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise MeshgenError(f"not a manifest line: {exc}", file=path, line=number) from None
        if not isinstance(entry, dict) or not isinstance(entry.get("input"), str) \
                or entry.get("status") not in STATUSES:
            raise MeshgenError("not a manifest line: needs an \"input\" and a \"status\" of "
                               + ", ".join(STATUSES), file=path, line=number)
        yield number, entry


def read_entries(path: str | Path) -> list[dict]:
    """Every whole line of a manifest, in order (a torn last line is ignored)."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise MeshgenError("no such manifest", file=path) from None
    except IsADirectoryError:
        raise MeshgenError("is a folder, not a manifest", file=path) from None
    return [entry for _, entry in _lines(data, path)]


def latest(entries: list[dict]) -> dict[str, dict]:
    """The last line of each input (by its "input" path), in the order inputs first appear."""
    last: dict[str, dict] = {}
    for entry in entries:
        last[entry["input"]] = entry
    return last


def reusable(entry: dict | None, size: int, sha256: str, task: str, settings: str) -> bool:
    """True when `entry` says this input was done (ok, or skipped because an ok still held)
    with the same contents and the same task settings, and its outputs are all there."""
    if entry is None or entry.get("status") not in ("ok", "skipped"):
        return False
    if (entry.get("sha256"), entry.get("size")) != (sha256, size):
        return False
    if (entry.get("task"), entry.get("settings")) != (task, settings):
        return False
    outputs = entry.get("outputs") or []
    return bool(outputs) and all(Path(p).is_file() for p in outputs)


class Manifest:
    """A manifest file opened for appending; `previous` holds what it said before this run."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        if self.path.is_dir():
            raise MeshgenError("is a folder, not a manifest", file=self.path)
        parent = self.path.parent if str(self.path.parent) else Path(".")
        if not parent.is_dir():
            raise MeshgenError(f"cannot write the manifest: folder {parent} does not exist",
                               file=self.path)
        self.previous: dict[str, dict] = latest(read_entries(self.path)) \
            if self.path.exists() else {}
        self._fd: int | None = None

    def __enter__(self) -> Manifest:
        self._fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_APPEND, 0o666)
        with self._locked():
            self._cut_torn_line()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """Close the file (every line written is already on the disk)."""
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None

    @contextlib.contextmanager
    def _locked(self) -> Iterator[int]:
        assert self._fd is not None, "a Manifest is used inside `with`"
        fcntl.flock(self._fd, fcntl.LOCK_EX)
        try:
            yield self._fd
        finally:
            fcntl.flock(self._fd, fcntl.LOCK_UN)

    def _cut_torn_line(self) -> None:
        """Cut a torn last line (no newline: a writer killed mid-line) off the file."""
        assert self._fd is not None
        end = os.lseek(self._fd, 0, os.SEEK_END)
        if end == 0:
            return
        tail = 4096
        position = end
        while position > 0:
            start = max(0, position - tail)
            piece = os.pread(self._fd, position - start, start)
            if position == end and piece.endswith(b"\n"):
                return
            newline = piece.rfind(b"\n")
            if newline >= 0:
                os.ftruncate(self._fd, start + newline + 1)
                return
            position = start
        os.ftruncate(self._fd, 0)

    def append(self, entry: dict) -> None:
        """Add one line, whole: one write under the lock, then fsync."""
        line = json.dumps(entry, allow_nan=False, separators=(",", ":")) + "\n"
        data = line.encode("utf-8")
        with self._locked() as fd:
            self._cut_torn_line()
            written = os.write(fd, data)
            if written != len(data):  # (a full disk): leave no torn line behind
                end = os.lseek(fd, 0, os.SEEK_END)
                os.ftruncate(fd, end - written)
                raise MeshgenError("could not write a whole manifest line (disk full?)",
                                   file=self.path)
            os.fsync(fd)


def summary(entries: list[dict]) -> dict:
    """Totals over the last line of each input, and the failures as (input, error).

    totals["ok"] counts inputs that are done, whether their last line did it ("ok") or
    found it done before ("skipped", also counted on its own); totals["failed"] the rest.
    """
    last = latest(entries)
    totals = {"ok": 0, "skipped": 0, "failed": 0}
    for entry in last.values():
        totals["failed" if entry["status"] == "failed" else "ok"] += 1
        totals["skipped"] += entry["status"] == "skipped"
    failures = [(name, str(e.get("error") or "")) for name, e in last.items()
                if e["status"] == "failed"]
    return {"inputs": len(last), "lines": len(entries), "totals": totals, "failures": failures}
