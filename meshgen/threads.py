"""How many threads one process may spend on a bulk step (parsing or writing the numbers of
a big `.3d`): every CPU of the machine, unless a batch has given this process its share.

A batch runs one job per worker process, and its workers already keep the CPUs busy;
threads on top of that only contend (two 2-thread parsers on 2 CPUs run each job a third
slower than two 1-thread ones). So a batch worker is limited to CPUs // workers (at
least one) before its first job, and Apache Arrow's own thread pool with it.
"""

from __future__ import annotations

import os
import sys

_limit: int | None = None


def available() -> int:
    """The threads a bulk step of this process may use (1 or more)."""
    return _limit or os.cpu_count() or 1


def limit(threads: int | None) -> None:
    """Let bulk steps use at most `threads` threads (None: every CPU again)."""
    global _limit
    _limit = None if threads is None else max(1, int(threads))
    if "pyarrow" in sys.modules:
        arrow_threads()


def share(workers: int) -> int:
    """One worker's share of this machine's CPUs when `workers` run at once (1 or more)."""
    return max(1, (os.cpu_count() or 1) // max(1, workers))


def arrow_threads() -> None:
    """Size Arrow's CPU thread pool to the limit (called when meshgen first uses pyarrow)."""
    import pyarrow

    pyarrow.set_cpu_count(available())
