"""Safe file output: write to a temporary file beside the target, then rename it into place;
files that belong together (a .gltf and its .bin and images) are placed all or none."""

from __future__ import annotations

import contextlib
import hashlib
import os
import random
import signal
import tempfile
import threading
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path
from typing import IO, Any

from meshgen.confine import check_regular
from meshgen.errors import MeshgenError


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _usual_mode(path: Path) -> None:
    """Give a temporary file the mode a plain open() would have (mkstemp makes it 0600)."""
    os.chmod(path, 0o666 & ~_umask())


def _sync(path: Path) -> None:
    """Flush a file that a library wrote by name to the disk, as atomic_output does its own."""
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def require_file(path: str | Path) -> Path:
    """`path` as a Path if it is an existing file; else the error a user should see."""
    path = Path(path)
    if path.is_dir():
        raise MeshgenError("is a folder, not a file", file=path)
    if not path.is_file():
        if os.path.lexists(path) and path.exists():  # a FIFO, a device, a socket
            check_regular(path)
        raise MeshgenError("no such file", file=path)
    return path


#: the longest file name most file systems take, in bytes
NAME_MAX = 255
#: bytes left free in the name of atomic_path's temporaries, for a library that writes
#: through a temporary file of its own named after ours
_LIBRARY_ROOM = 16


def temporary_base(base: str, tail: int) -> str:
    """The part of a temporary's name `.BASE.XXXXXXXX` + `tail` more bytes that names its
    target: `base` itself (the target's name or stem), or, where the temporary's name
    would pass NAME_MAX, its first bytes and "~" and 8 hex digits of a hash of all of it
    (a target of a legal but long name then still has a temporary, and the sweep of
    meshgen.pipeline.batch still knows it)."""
    encoded = os.fsencode(base)
    if 1 + len(encoded) + 1 + 8 + tail <= NAME_MAX:
        return base
    cut = encoded[: max(0, NAME_MAX - 10 - tail - 9)]
    while cut and cut[-1] & 0xC0 == 0x80:  # (not in the middle of a UTF-8 character)
        cut = cut[:-1]
    if cut and cut[-1] >= 0xC0:
        cut = cut[:-1]
    return f"{os.fsdecode(cut)}~{hashlib.sha1(encoded).hexdigest()[:8]}"


def atomic_path_base(target: Path, suffix: str | None = None) -> str:
    """The BASE of atomic_path's temporaries for `target`: `.BASE.XXXXXXXX.tmpSUFFIX`, with
    room left for the library's own temporary beside it (usd-core's adds 7 bytes)."""
    tail = len(os.fsencode(f".tmp{suffix or target.suffix}")) + _LIBRARY_ROOM
    return temporary_base(target.stem, tail)


@contextlib.contextmanager
def atomic_output(path: str | Path, mode: str = "w", **kwargs: object) -> Iterator[IO]:
    """Open a temporary file next to `path`; on success it replaces `path`, on error it is removed.

    A failed write (an exception inside the block) leaves any existing file untouched.
    """
    target = Path(path)
    directory = target.parent if str(target.parent) else Path(".")
    if not directory.is_dir():
        raise MeshgenError(f"cannot write {target}: folder {directory} does not exist")
    fd, tmp_name = tempfile.mkstemp(prefix=f".{temporary_base(target.name, 4)}.",
                                    suffix=".tmp", dir=directory)
    tmp = Path(tmp_name)
    try:
        _usual_mode(tmp)
        with os.fdopen(fd, mode, **kwargs) as handle:  # type: ignore[call-overload]
            yield handle
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
        raise


@contextlib.contextmanager
def atomic_path(path: str | Path, suffix: str | None = None) -> Iterator[Path]:
    """A temporary path next to `path` for libraries that write by file name.

    The block writes to the yielded path; on success it is flushed to the disk and
    replaces `path`, on error it is removed. The temporary name keeps the target's suffix
    (or ends in `suffix`, for a file named otherwise than its format) so that a library
    that picks its format by the extension still does.
    """
    target = Path(path)
    directory = target.parent if str(target.parent) else Path(".")
    if not directory.is_dir():
        raise MeshgenError(f"cannot write {target}: folder {directory} does not exist")
    tail = f".tmp{suffix or target.suffix}"
    fd, tmp_name = tempfile.mkstemp(prefix=f".{atomic_path_base(target, suffix)}.",
                                    suffix=tail, dir=directory)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        _usual_mode(tmp)
        yield tmp
        _sync(tmp)
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
        raise


@contextlib.contextmanager
def signals_held(os_level: bool = True) -> Iterator[list[int]]:
    """Hold off SIGINT and SIGTERM for the block, then let a held one take effect.

    Yields the list of signals caught so far, so that a long block can look at it and
    end early at a point of its own choosing. Both ways a signal can end the process are
    covered: a Python handler (the CLI's turns SIGTERM into KeyboardInterrupt) is swapped
    for one that only records the signal, and with `os_level` the signals are also blocked
    for this thread at the OS level, for a worker whose SIGTERM kills outright.
    """
    held = (signal.SIGINT, signal.SIGTERM)
    caught: list[int] = []
    previous: dict[int, object] = {}
    if threading.current_thread() is threading.main_thread():
        for number in held:
            # (an ignored signal stays ignored; one handled outside Python is left alone:
            # Python could not put that handler back)
            if signal.getsignal(number) not in (signal.SIG_IGN, None):
                previous[number] = signal.signal(number, lambda n, frame: caught.append(n))
    mask = getattr(signal, "pthread_sigmask", None) if os_level else None
    old_mask = mask(signal.SIG_BLOCK, held) if mask is not None else None
    try:
        yield caught
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)  # type: ignore[arg-type]
        if mask is not None and old_mask is not None:
            mask(signal.SIG_SETMASK, old_mask)  # a blocked signal is delivered now
        if caught:
            signal.raise_signal(caught[0])


@contextlib.contextmanager
def interrupts_noted() -> Iterator[list[int]]:
    """Let SIGINT and SIGTERM interrupt the block as they would, and note each one: if the
    block still returns (a library caught the KeyboardInterrupt in a broad `except` and
    went on), the first one noted takes effect on the way out, so that it is not lost.
    Yields the list of signals noted. Outside the main thread it does nothing."""
    noted: list[int] = []
    previous: dict[int, object] = {}
    if threading.current_thread() is threading.main_thread():
        for number in (signal.SIGINT, signal.SIGTERM):
            handler = signal.getsignal(number)
            if callable(handler):  # (a Python handler: the default one raises too)

                def noting(signum: int, frame: object, handler: Any = handler) -> None:
                    noted.append(signum)
                    handler(signum, frame)

                previous[number] = signal.signal(number, noting)
    try:
        yield noted
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)  # type: ignore[arg-type]
    if noted:
        signal.raise_signal(noted[0])


def temporary_for(main: Path, directory: Path, pieces: Iterable[bytes | memoryview]) -> Path:
    """A new temporary file in `directory` holding `pieces`, written in full and synced,
    named `.MAIN.XXXX.tmp` after `main` (the output it belongs to), which is the pattern
    meshgen.pipeline.batch sweeps. The caller renames or removes it."""
    fd, name = tempfile.mkstemp(prefix=f".{temporary_base(main.name, 4)}.", suffix=".tmp",
                                dir=directory)
    tmp = Path(name)
    try:
        _usual_mode(tmp)
        with os.fdopen(fd, "wb") as handle:
            for piece in pieces:
                handle.write(piece)
            handle.flush()
            os.fsync(handle.fileno())
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise
    return tmp


def claim(tmp: Path, target: Path) -> bool:
    """Put the file `tmp` in place as `target` only if no file has that name (True), and
    atomically: of writers claiming one name at once, one gets it and the others False,
    never a replaced file (a hard link, which fails where the name exists; on a file system
    without them, the name is created exclusively, then filled)."""
    try:
        os.link(tmp, target)
        return True
    except FileExistsError:
        return False
    except OSError:
        pass
    try:
        os.close(os.open(target, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))
    except FileExistsError:
        return False
    try:
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            target.unlink()
        raise
    return True


class Placing:
    """Files put in place one by one that are to be backed out together: one that was
    new is removed again, one that replaced a file gets that file's contents back (kept
    meanwhile as a hard link under a temporary name of `main`'s, the pattern batches
    sweep). Without hard links a replaced file cannot be given back: backing out then
    leaves the new one in its place."""

    def __init__(self, main: Path) -> None:
        self.main = main
        self._new: list[Path] = []
        self._kept: list[tuple[Path, Path]] = []  # (target, its previous contents)

    def replace(self, tmp: Path, target: Path) -> None:
        """os.replace(tmp, target), keeping what `target` held."""
        existed = os.path.lexists(target)
        previous = self._linked_aside(target) if existed else None
        try:
            os.replace(tmp, target)
        except BaseException:
            if previous is not None:
                with contextlib.suppress(OSError):
                    previous.unlink()
            raise
        if previous is not None:
            self._kept.append((target, previous))
        elif not existed:
            self._new.append(target)
        # (else a file was there that could not be kept aside, no hard links there say:
        # backing out leaves the new one, rather than no file at all)

    def added(self, target: Path) -> None:
        """`target` was put in place where there was no file (by claim, say)."""
        self._new.append(target)

    def back_out(self) -> None:
        for target in self._new:
            with contextlib.suppress(OSError):
                target.unlink()
        for target, previous in self._kept:
            with contextlib.suppress(OSError):
                os.replace(previous, target)

    def finish(self) -> None:
        """Everything is in place: what the replaced files held goes."""
        for _, previous in self._kept:
            with contextlib.suppress(OSError):
                previous.unlink()

    def _linked_aside(self, target: Path) -> Path | None:
        base = temporary_base(self.main.name, 4)
        for _ in range(100):
            token = "".join(_RANDOM.choice(_NAME_CHARS) for _ in range(8))
            aside = target.parent / f".{base}.{token}.tmp"
            try:
                os.link(target, aside, follow_symlinks=False)  # (a symlink: itself)
                return aside
            except FileExistsError:
                continue
            except OSError:  # (gone since, or no hard links on this file system)
                return None
        return None


#: the characters and length of a temporary's random part, as tempfile.mkstemp makes them
_NAME_CHARS = "abcdefghijklmnopqrstuvwxyz0123456789_"
_RANDOM = random.SystemRandom()


def write_together(files: Sequence[tuple[Path, Iterable[bytes]]]) -> None:
    """Write files that only make sense together (a `.gltf`, its `.bin`, its images): after
    this returns all of them are in place; if it raises, none of them was put in place.

    The last file is the main one (the one naming the others). Each file is written in
    full to a temporary beside it, named `.MAIN.XXXX.tmp` after the main file so that one
    naming pattern finds every leftover (meshgen.pipeline.batch sweeps it); only when all
    are written and flushed are they renamed into place, the others before the main file,
    with SIGINT and SIGTERM held off until the last rename is done. Existing files are
    replaced (the caller chooses names that belong to this output), and given their
    contents back if a later rename fails.
    """
    if not files:
        return
    main = Path(files[-1][0])
    temporaries: list[tuple[Path, Path]] = []
    try:
        for target, pieces in files:
            target = Path(target)
            directory = target.parent if str(target.parent) else Path(".")
            if not directory.is_dir():
                raise MeshgenError(f"cannot write {target}: folder {directory} does not exist")
            temporaries.append((temporary_for(main, directory, pieces), target))
        placing = Placing(main)
        with signals_held():
            try:
                for tmp, target in temporaries:
                    placing.replace(tmp, target)
            except BaseException:
                placing.back_out()  # none of the set, rather than part of it
                raise
            placing.finish()
    finally:
        for tmp, _ in temporaries:
            with contextlib.suppress(FileNotFoundError):
                tmp.unlink()
