"""Safe file output: write to a temporary file beside the target, then rename it into place."""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import IO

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


@contextlib.contextmanager
def atomic_output(path: str | Path, mode: str = "w", **kwargs: object) -> Iterator[IO]:
    """Open a temporary file next to `path`; on success it replaces `path`, on error it is removed.

    A failed write (an exception inside the block) leaves any existing file untouched.
    """
    target = Path(path)
    directory = target.parent if str(target.parent) else Path(".")
    if not directory.is_dir():
        raise MeshgenError(f"cannot write {target}: folder {directory} does not exist")
    fd, tmp_name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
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
def atomic_path(path: str | Path) -> Iterator[Path]:
    """A temporary path next to `path` for libraries that write by file name.

    The block writes to the yielded path; on success it is flushed to the disk and
    replaces `path`, on error it is removed. The temporary name keeps the target's suffix
    so format detection still works.
    """
    target = Path(path)
    directory = target.parent if str(target.parent) else Path(".")
    if not directory.is_dir():
        raise MeshgenError(f"cannot write {target}: folder {directory} does not exist")
    fd, tmp_name = tempfile.mkstemp(
        prefix=f".{target.stem}.", suffix=f".tmp{target.suffix}", dir=directory
    )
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
