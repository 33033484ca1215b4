"""Which files a reader may open because another file named them, and how it opens them.

One rule for every reader (glTF buffers and images, USD layers and assets, OBJ material
libraries, scene models and textures, generator comments, `.patch` files): a reference
resolves inside the folder of the file that named it, symlinks included (the resolved
path counts), unless the user allowed files outside (`--allow-outside`). Only regular
files are opened: a FIFO, a device or a folder is refused by name before anything waits
on it, and a file over the reader's byte limit is refused before it is read. A refusal
names the referring file and the reference, never the content of the file it refused.
"""

from __future__ import annotations

import os
import stat
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import unquote, urlsplit

from meshgen.errors import MeshgenError

#: the most bytes one referenced or input file may have unless a reader says otherwise
DEFAULT_MAX_BYTES = 4 << 30


def shorten(value: object, limit: int = 80) -> str:
    """`repr(value)`, cut to about `limit` characters for a message (long inputs are echoed cut)."""
    text = repr(value)
    if len(text) <= limit:
        return text
    keep = max(limit - 20, 10)
    return f"{text[:keep]}...({len(text) - keep} more characters)"


class OutsideError(MeshgenError):
    """A reference resolves outside the referring file's folder and the rule was not lifted."""


@dataclass(frozen=True)
class Confinement:
    """The folder a file's references must stay inside, and whether the user lifted that rule.

    `referrer` is the file whose references are resolved (a scene, a `.gltf`, a `.usda`);
    references are relative to its folder.
    """

    referrer: Path
    allow_outside: bool = False

    @property
    def folder(self) -> Path:
        """The referring file's folder, symlinks resolved."""
        return Path(self.referrer).resolve().parent

    def resolve(self, reference: str, what: str = "file") -> Path:
        """The path `reference` names, if the rule lets the referrer open it; else an error.

        `reference` is a relative path or a `file:` URI (percent-escapes decoded as glTF and
        USD asset paths use them); `what` names it in messages ("buffer", "texture", ...).
        """
        if not isinstance(reference, str) or not reference.strip():
            raise MeshgenError(f"{what} reference {shorten(reference)} is empty or not a path",
                               file=self.referrer)
        name = reference
        scheme = urlsplit(reference).scheme.lower()
        if scheme == "file":
            name = unquote(urlsplit(reference).path)
        elif len(scheme) > 1:  # (a one-letter scheme is a Windows drive)
            raise MeshgenError(f"{what} {shorten(reference)} is a {scheme}: URI; only files "
                               "beside it (and data: URIs where the format has them) are read",
                               file=self.referrer)
        else:
            name = unquote(reference)
        if "\0" in name:
            raise MeshgenError(f"{what} {shorten(reference)} holds a NUL character",
                               file=self.referrer)
        target = (self.folder / name).resolve()
        if not self.allow_outside and not target.is_relative_to(self.folder):
            raise OutsideError(
                f"{what} {shorten(reference)} is outside the folder of the file that names it "
                f"({self.folder}); allow it with --allow-outside (allow_outside=True) if you "
                "trust this file",
                file=self.referrer,
            )
        return target

    def read_bytes(self, reference: str, what: str = "file",
                   max_bytes: int = DEFAULT_MAX_BYTES) -> bytes:
        """The bytes of the regular file `reference` names (confined, size-checked)."""
        path = self.resolve(reference, what)
        return read_regular(path, what=f"{what} {shorten(reference)}", max_bytes=max_bytes,
                            referrer=self.referrer)


def check_regular(path: str | Path, what: str = "", referrer: str | Path | None = None,
                  max_bytes: int | None = None) -> int:
    """The size of `path` if it is a regular file within `max_bytes`; else one clear error.

    FIFOs, devices, sockets and folders are refused without opening them (opening a FIFO
    would wait for a writer). The error names `referrer` (the file that named `path`)
    when given, else `path` itself; `what` says what `path` is to it ("buffer 'a.bin'").
    """
    owner = referrer if referrer is not None else path
    subject = f"{what} " if what else ""
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise MeshgenError(f"{subject}names no existing file" if what else "no such file",
                           file=owner) from None
    except OSError as exc:
        raise MeshgenError(f"{subject}cannot be read ({exc.strerror})", file=owner) from None
    kind = _kind(info.st_mode)
    if kind != "regular file":
        raise MeshgenError(f"{subject}is a {kind}, not a regular file", file=owner)
    if max_bytes is not None and info.st_size > max_bytes:
        raise MeshgenError(
            f"{subject}has {info.st_size:,} bytes, over the limit of {max_bytes:,}", file=owner
        )
    return info.st_size


def read_regular(path: str | Path, what: str = "", max_bytes: int = DEFAULT_MAX_BYTES,
                 referrer: str | Path | None = None) -> bytes:
    """Read a whole regular file of at most `max_bytes` (see check_regular), without hanging."""
    check_regular(path, what, referrer, max_bytes)
    owner = referrer if referrer is not None else path
    subject = f"{what} " if what else ""
    # O_NONBLOCK: should the path have become a FIFO since the check, open() does not wait
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except OSError as exc:
        raise MeshgenError(f"{subject}cannot be opened ({exc.strerror})", file=owner) from None
    with os.fdopen(fd, "rb") as handle:
        info = os.fstat(handle.fileno())
        if not stat.S_ISREG(info.st_mode):
            raise MeshgenError(f"{subject}is a {_kind(info.st_mode)}, not a regular file",
                               file=owner)
        data = handle.read(max_bytes + 1)
    if len(data) > max_bytes:
        raise MeshgenError(f"{subject}has more than {max_bytes:,} bytes, the limit", file=owner)
    return data


def _kind(mode: int) -> str:
    if stat.S_ISREG(mode):
        return "regular file"
    if stat.S_ISDIR(mode):
        return "folder"
    if stat.S_ISFIFO(mode):
        return "FIFO (named pipe)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "device"
    if stat.S_ISSOCK(mode):
        return "socket"
    return "special file"
