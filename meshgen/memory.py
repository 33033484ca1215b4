"""Keep freed memory for reuse while validating or converting (glibc only; elsewhere a no-op).

Validation makes many short-lived arrays of tens of megabytes, and a batch job many of a
few megabytes. glibc serves each from a
fresh mmap and unmaps it on free, so every one is paid again in page faults: on the
2-million-triangle benchmark sphere that is as much system time as the computing itself.
Raising M_MMAP_THRESHOLD and M_TRIM_THRESHOLD (mallopt(3)) for the duration lets freed
blocks be reused; afterwards the default values are set back (glibc's sliding mmap
threshold stays off once set by hand, as with any mallopt call) and glibc returns the
memory to the system at later frees as usual.
"""

from __future__ import annotations

import contextlib
import ctypes
import ctypes.util
from collections.abc import Iterator

# mallopt parameter numbers and glibc defaults, from glibc's malloc.h and mallopt(3)
_M_TRIM_THRESHOLD = -1
_M_MMAP_THRESHOLD = -3
_DEFAULT_TRIM_THRESHOLD = 128 * 1024
_DEFAULT_MMAP_THRESHOLD = 128 * 1024
_LARGE = 1 << 30

#: set to False to leave the allocator alone
ENABLED = True

_depth = 0


def _libc() -> ctypes.CDLL | None:
    name = ctypes.util.find_library("c")
    if not name:
        return None
    try:
        libc = ctypes.CDLL(name)
    except OSError:
        return None
    if not hasattr(libc, "mallopt"):
        return None
    return libc


_LIBC = _libc()


@contextlib.contextmanager
def reuse_freed_memory() -> Iterator[None]:
    """Within the block, freed big blocks stay in the process for the next arrays."""
    global _depth
    libc = _LIBC if ENABLED else None
    if libc is None or _depth:
        _depth += 1
        try:
            yield
        finally:
            _depth -= 1
        return
    libc.mallopt(_M_MMAP_THRESHOLD, _LARGE)
    libc.mallopt(_M_TRIM_THRESHOLD, _LARGE)
    _depth += 1
    try:
        yield
    finally:
        _depth -= 1
        libc.mallopt(_M_TRIM_THRESHOLD, _DEFAULT_TRIM_THRESHOLD)
        libc.mallopt(_M_MMAP_THRESHOLD, _DEFAULT_MMAP_THRESHOLD)
