"""The batch manifest: a JSON Lines record of what a batch did, one line per input, appended as
each input finishes (the format is in docs/batch.md).

A line is written whole: one `write` of the encoded line under an exclusive lock on the
file, then flush and fsync, so an interrupted run leaves complete lines only. A process
killed in the middle of that write (or a full disk) can still leave a torn last line (the
start of a line as this module writes them): readers ignore it, and the next writer cuts
it off (under the lock) before it appends. A last line without a newline that is not
such a start is read as a line, so that a file that is no manifest is refused, never cut.

Readers take a manifest line by line (never the whole file at once, and no line over
MAX_LINE bytes), from a regular file only: a FIFO or a device is refused before it is
opened. A line that is not a manifest line (not JSON, no "input" or "status", or a field
of docs/batch.md with a value of the wrong type) is an error naming the file and the line.
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import fcntl
import hashlib
import json
import math
import os
import stat
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import BinaryIO

from meshgen.confine import check_regular
from meshgen.errors import MeshgenError

#: the statuses of a line: done, failed (with the error), skipped (the earlier ok still holds)
STATUSES = ("ok", "failed", "skipped")
#: bytes hashed per read: a file is hashed in pieces, never held whole
CHUNK = 1 << 20
#: the longest line a reader takes, in bytes (a written line is a few hundred)
MAX_LINE = 16 << 20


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


def _shown(value: object, limit: int = 60) -> str:
    """A value as JSON, cut to about `limit` characters for a message."""
    text = json.dumps(value, ensure_ascii=True)
    return text if len(text) <= limit else f"{text[:limit - 10]}... ({len(text):,} characters)"


def _is_int(value: object) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _is_number(value: object) -> bool:
    """A finite number, not below 0 (JSON's reader takes NaN and Infinity; no line holds them)."""
    return (isinstance(value, (int, float)) and not isinstance(value, bool)
            and math.isfinite(value) and value >= 0)


def _is_count(value: object) -> bool:
    return _is_int(value) and value >= 0


def _is_paths(value: object) -> bool:
    return isinstance(value, list) and all(isinstance(p, str) and p for p in value)


def _is_stamps(value: object) -> bool:
    # (a modification time may be before 1970: negative)
    # (two numbers, without the inode, in lines of an earlier meshgen: read, not reused)
    return isinstance(value, list) and all(
        isinstance(s, list) and len(s) in (2, 3) and _is_count(s[0]) and _is_int(s[1])
        and all(_is_count(n) for n in s[2:]) for s in value)


def stamp(path: str | Path) -> list[int]:
    """[size in bytes, modification time in ns, inode] of an output as a job left it: an
    output replaced since (by a run whose line never came, say a cluster's chunk cut short
    by Ctrl-C, or by hand) no longer matches. Every output is put in place by a rename,
    so a replaced one is another inode even where times are coarse (FAT's 2 s)."""
    info = os.stat(path)
    return [info.st_size, info.st_mtime_ns, info.st_ino]


def validation_counts(value: object) -> bool:
    """Whether `value` is a line's "validation" when not null: {"errors": n, "warnings": n,
    "codes": {"CODE": count}} with whole numbers."""
    return (isinstance(value, dict) and _is_count(value.get("errors"))
            and _is_count(value.get("warnings")) and isinstance(value.get("codes"), dict)
            and all(isinstance(k, str) and _is_count(n) for k, n in value["codes"].items()))


#: the fields of a line besides "input" and "status" (docs/batch.md), each with what its
#: value must be when it is there and not null, as said in an error
FIELDS: dict[str, tuple[Callable[[object], bool], str]] = {
    "size": (lambda v: _is_int(v) and v >= 0, "a size in bytes"),
    "sha256": (lambda v: isinstance(v, str), "a hex digest"),
    "task": (lambda v: isinstance(v, str), "a task's name"),
    "settings": (lambda v: isinstance(v, str), "a digest of settings"),
    "outputs": (_is_paths, "a list of paths"),
    "stamps": (_is_stamps, "a list of [size, mtime_ns, inode]"),
    "error": (lambda v: isinstance(v, str), "a message"),
    "seconds": (_is_number, "a number of seconds"),
    "peak_memory": (_is_count, "a number of bytes"),
    "validation": (validation_counts,
                   '{"errors": n, "warnings": n, "codes": {"CODE": count}}'),
    "worker": (lambda v: isinstance(v, str), "host:pid"),
    "finished": (lambda v: isinstance(v, str), "a time"),
}


#: how every line this module writes begins
_START = b'{"input":'


def _torn(tail: bytes) -> bool:
    """Whether `tail`, a last line without its newline, is the start of a line as this
    module writes them, cut short (a writer killed in the middle of it)."""
    return tail[: len(_START)] == _START[: len(tail)]


def _whole(tail: bytes) -> bool:
    """Whether `tail`, a last line without its newline, is a whole JSON object with an
    "input" (a line edited by hand and saved without a newline at its end)."""
    try:
        entry = json.loads(tail)
    except (ValueError, RecursionError):
        return False
    return isinstance(entry, dict) and "input" in entry


def _lines(data: Iterable[bytes], path: Path) -> Iterator[tuple[int, dict]]:
    """(line number, entry) of each line of `data` (its lines, each with its newline but
    perhaps the last); a torn last line (the start of a line as this module writes them,
    cut short) is left out. Any other last line without a newline is read as a line:
    a file of one line of text, or a minified JSON file, is not a manifest."""
    for number, raw in enumerate(data, start=1):
        if len(raw) > MAX_LINE:
            raise MeshgenError(f"not a manifest line: longer than {MAX_LINE:,} bytes",
                               file=path, line=number)
        if not raw.endswith(b"\n") and _torn(raw) and not _whole(raw):
            break  # torn: the last line, cut short by a writer that was killed
        if not raw.strip():
            continue
        try:
            entry = json.loads(raw)
        except (ValueError, RecursionError) as exc:  # (not UTF-8, not JSON, nested too deep)
            raise MeshgenError(f"not a manifest line: {exc}", file=path, line=number) from None
        if isinstance(entry, dict) and "input" in entry and not isinstance(entry["input"], str):
            raise MeshgenError(f"not a manifest line: \"input\" is {_shown(entry['input'])}, "
                               "not a path", file=path, line=number)
        if not isinstance(entry, dict) or not isinstance(entry.get("input"), str) \
                or entry.get("status") not in STATUSES:
            raise MeshgenError("not a manifest line: needs an \"input\" and a \"status\" of "
                               + ", ".join(STATUSES), file=path, line=number)
        for name, (fits, what) in FIELDS.items():
            value = entry.get(name)
            if value is not None and not fits(value):
                raise MeshgenError(f"not a manifest line: \"{name}\" is {_shown(value)}, "
                                   f"not {what} or null", file=path, line=number)
        yield number, entry


def _pieces(handle: BinaryIO) -> Iterator[bytes]:
    """The lines of an open file, each read on its own and cut after MAX_LINE + 1 bytes."""
    while True:
        raw = handle.readline(MAX_LINE + 1)
        if not raw:
            return
        yield raw


def read_entries(path: str | Path) -> list[dict]:
    """Every whole line of a manifest, in order (a torn last line is ignored)."""
    path = Path(path)
    if not os.path.exists(path):
        raise MeshgenError("no such manifest", file=path)
    if path.is_dir():
        raise MeshgenError("is a folder, not a manifest", file=path)
    check_regular(path)  # a FIFO, a device: refused before anything waits on it
    try:  # (O_NONBLOCK: should it have become a FIFO since, open() does not wait)
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except OSError as exc:
        raise MeshgenError(f"cannot be read ({exc.strerror})", file=path) from None
    with os.fdopen(fd, "rb") as handle:
        if not stat.S_ISREG(os.fstat(handle.fileno()).st_mode):
            raise MeshgenError("is no longer a regular file", file=path)
        try:
            return [entry for _, entry in _lines(_pieces(handle), path)]
        except OSError as exc:
            raise MeshgenError(f"cannot be read ({exc.strerror})", file=path) from None


def latest(entries: list[dict]) -> dict[str, dict]:
    """The last line of each input (by its "input" path), in the order inputs first appear."""
    last: dict[str, dict] = {}
    for entry in entries:
        last[entry["input"]] = entry
    return last


def reusable(entry: dict | None, size: int, sha256: str, task: str, settings: str,
             target: str | Path | None = None) -> bool:
    """True when `entry` says this input was done (ok, or skipped because an ok still held)
    with the same contents and the same task settings, its outputs are all there as that
    job left them (the same size, modification time and inode: a line without stamps, or
    with those of an earlier meshgen, or an output written or touched since, is done
    again), and, given the job's `target`, it is among them (the same manifest used with
    another OUTDIR names other outputs)."""
    if entry is None or entry.get("status") not in ("ok", "skipped"):
        return False
    if (entry.get("sha256"), entry.get("size")) != (sha256, size):
        return False
    if (entry.get("task"), entry.get("settings")) != (task, settings):
        return False
    outputs = entry.get("outputs")  # (read_entries refuses a line whose outputs are not paths)
    stamps = entry.get("stamps")
    if not (_is_paths(outputs) and outputs and _is_stamps(stamps)
            and len(stamps) == len(outputs) and all(len(s) == 3 for s in stamps)):
        return False
    if target is not None and os.path.abspath(target) not in outputs:
        return False
    try:
        return all(Path(p).is_file() and stamp(p) == s for p, s in zip(outputs, stamps))
    except OSError:
        return False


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
        try:
            self._fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_APPEND, 0o666)
        except OSError as exc:  # (not writable; a symlink to a folder that is not there)
            raise MeshgenError(f"cannot write the manifest ({exc.strerror})",
                               file=self.path) from None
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
        """Cut a torn last line (the start of a line as append writes them, without its
        newline: a writer killed mid-line) off the file; end a whole last line without a
        newline (edited by hand) with one. Any other last line is not cut: the file is
        refused, whatever else it holds (a file named by mistake is never shortened)."""
        assert self._fd is not None
        end = os.lseek(self._fd, 0, os.SEEK_END)
        if end == 0:
            return
        tail = 4096
        position = end
        kept = 0  # where the last line begins
        while position > 0:
            start = max(0, position - tail)
            piece = os.pread(self._fd, position - start, start)
            if position == end and piece.endswith(b"\n"):
                return
            newline = piece.rfind(b"\n")
            if newline >= 0:
                kept = start + newline + 1
                break
            if end - start > MAX_LINE:  # (no line is that long)
                raise MeshgenError(f"not a manifest: its last line is longer than "
                                   f"{MAX_LINE:,} bytes", file=self.path)
            position = start
        last = os.pread(self._fd, min(end - kept, MAX_LINE + 1), kept)
        if _whole(last) or not last.strip():  # (a whole line, or blanks: readers skip them)
            os.write(self._fd, b"\n")
        elif _torn(last):
            os.ftruncate(self._fd, kept)
        else:
            raise MeshgenError("not a manifest: its last line is neither a manifest line "
                               "nor the start of one cut short", file=self.path)

    def append(self, entry: dict) -> None:
        """Add one line, whole: one write under the lock, then fsync."""
        # ("input" first, whatever the caller's order: a torn line is known by its start)
        entry = {"input": entry["input"], **entry}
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
