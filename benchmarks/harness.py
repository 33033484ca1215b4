"""A tiny benchmark harness: best-of-N timing and ratios against baselines timed in the same run.

A benchmark module `benchmarks/bench_<topic>.py` defines `run() -> list[Result]`; each
Result names the subject, the baseline, both timings and the target ratio, so that every
number printed is relative to something measured minutes earlier on the same machine.
"""

from __future__ import annotations

import gc
import time
import tracemalloc
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any


def best_time(fn: Callable[[], Any], repeat: int = 3, warmup: int = 1) -> float:
    """Best wall time in seconds of `repeat` calls of fn after `warmup` untimed calls."""
    for _ in range(warmup):
        fn()
    best = float("inf")
    for _ in range(repeat):
        gc.collect()
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def peak_memory(fn: Callable[[], Any]) -> int:
    """Peak bytes allocated through Python/NumPy while fn runs (tracemalloc)."""
    gc.collect()
    tracemalloc.start()
    try:
        fn()
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    return peak


@dataclass
class Result:
    """One comparison: subject against baseline, `ratio` = baseline / subject (bigger is better).

    `target` is the ratio the subject must reach (for example 100.0 for "100x faster",
    0.5 for "within 2x of the baseline"); `unit` is "s" for times or "B" for bytes.
    """

    topic: str
    subject: str
    subject_value: float
    baseline: str
    baseline_value: float
    target: float | None = None
    unit: str = "s"

    @property
    def ratio(self) -> float:
        """baseline / subject: how many times better the subject is."""
        return self.baseline_value / self.subject_value if self.subject_value else float("inf")

    @property
    def met(self) -> bool | None:
        """Whether the target ratio is reached (None when there is no target)."""
        return None if self.target is None else self.ratio >= self.target
