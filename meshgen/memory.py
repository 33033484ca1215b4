"""Keep freed memory for reuse while validating or converting (glibc only; elsewhere a no-op).

Validation makes many short-lived arrays of tens of megabytes, and a batch job many of a
few megabytes. glibc serves each from a
fresh mmap and unmaps it on free, so every one is paid again in page faults: on the
2-million-triangle benchmark sphere that is as much system time as the computing itself.
Raising M_MMAP_THRESHOLD (to its 32 MiB ceiling) and M_TRIM_THRESHOLD (mallopt(3)) for
the duration lets freed blocks be reused; afterwards the process's own values are set
back (those of MALLOC_TRIM_THRESHOLD_ and MALLOC_MMAP_THRESHOLD_ when the environment
sets them, as Dask's nanny does, else glibc's defaults; glibc's sliding mmap threshold
stays off once set by hand, as with any mallopt call) and glibc returns the memory to
the system at later frees as usual.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import threading
from collections.abc import Iterator

# mallopt parameter numbers and glibc defaults, from glibc's malloc.h and mallopt(3); the
# mmap threshold cannot be set above 32 MiB on 64-bit systems (HEAP_MAX_SIZE / 2)
_M_TRIM_THRESHOLD = -1
_M_MMAP_THRESHOLD = -3
_DEFAULT_TRIM_THRESHOLD = 128 * 1024
_DEFAULT_MMAP_THRESHOLD = 128 * 1024
_LARGE_TRIM = 1 << 30
_LARGE_MMAP = 32 << 20

#: set to False to leave the allocator alone
ENABLED = True

_lock = threading.Lock()
_depth = 0
_raised = False  # the thresholds are (or may still be) raised


def _libc() -> ctypes.CDLL | None:
    """The C library this interpreter runs on, if it has mallopt (glibc does, musl and
    macOS do not). dlopen(NULL) finds it among the process's own libraries: asking
    ctypes.util.find_library("c") instead runs `ldconfig -p` in a subprocess."""
    if os.name == "nt":  # (no C library of that kind; and CDLL(None) raises TypeError there)
        return None
    try:
        libc = ctypes.CDLL(None)
    except OSError:
        return None
    if not hasattr(libc, "mallopt"):
        return None
    return libc


_LIBC = _libc()


def _setting(variable: str, default: int) -> int:
    """What the environment set a threshold to (as Dask's nanny does), else glibc's default."""
    try:
        return int(os.environ.get(variable, default))
    except ValueError:
        return default


#: the values set back after the outermost block: the process's own
_TRIM_BEFORE = _setting("MALLOC_TRIM_THRESHOLD_", _DEFAULT_TRIM_THRESHOLD)
_MMAP_BEFORE = _setting("MALLOC_MMAP_THRESHOLD_", _DEFAULT_MMAP_THRESHOLD)


@contextlib.contextmanager
def reuse_freed_memory() -> Iterator[None]:
    """Within the block, freed big blocks stay in the process for the next arrays.

    Thread-safe and nesting: the thresholds are raised when the first block in the
    process starts and set back when the last one still running ends.
    """
    global _depth, _raised
    libc = _LIBC if ENABLED else None
    with _lock:
        _depth += 1
        if _depth == 1 and libc is not None:
            _raised = True
            libc.mallopt(_M_MMAP_THRESHOLD, _LARGE_MMAP)
            libc.mallopt(_M_TRIM_THRESHOLD, _LARGE_TRIM)
    try:
        yield
    finally:
        with _lock:
            # (never below 0: a forked child that leaves a block its parent was in)
            _depth = max(0, _depth - 1)
            if _depth == 0 and libc is not None:
                libc.mallopt(_M_TRIM_THRESHOLD, _TRIM_BEFORE)
                libc.mallopt(_M_MMAP_THRESHOLD, _MMAP_BEFORE)
                _raised = False


def _after_fork_in_child() -> None:
    """A forked child runs none of the blocks its parent's other threads were in: it
    starts with a lock of its own (the parent's may have been held at the fork) and its
    own thresholds."""
    global _lock, _depth, _raised
    _lock = threading.Lock()
    if _raised and _LIBC is not None:  # (raised, or not yet all set back, at the fork)
        _LIBC.mallopt(_M_TRIM_THRESHOLD, _TRIM_BEFORE)
        _LIBC.mallopt(_M_MMAP_THRESHOLD, _MMAP_BEFORE)
    _depth, _raised = 0, False


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_after_fork_in_child)
