"""A tiny benchmark harness: fair timings and ratios against baselines timed in the same run.

A benchmark module `benchmarks/bench_<topic>.py` defines `run() -> list[Result]`; each
Result names the subject, the baseline, both timings and the target ratio, so that every
number printed is relative to something measured minutes earlier on the same machine.

Fairness rules, kept here so that no benchmark has to remember them:
- `compare` gives both sides the same warm-up and the same repeats, and times the
  baseline first, before meshgen's side has run in the process (a baseline that must not
  share the process at all runs in an `InChild`, which takes turns with meshgen's side
  round by round in `interleaved`);
- every timing keeps all its runs, and rows report the minimum and the median;
- a fixed budget is a `Result.budget` row: a target, not a comparison.
`SMOKE` (set by `python -m benchmarks --smoke`) makes every benchmark run at tiny sizes
with one run and no warm-up, to check that the benchmark code works, not to measure.
"""

from __future__ import annotations

import contextlib
import gc
import os
import statistics
import subprocess
import sys
import time
import tracemalloc
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

#: tiny sizes, one run, no warm-up (python -m benchmarks --smoke)
SMOKE = os.environ.get("MESHGEN_BENCH_SMOKE", "") not in ("", "0")


def scaled(full: Any, smoke: Any) -> Any:
    """`full` in a real run, `smoke` in a smoke run."""
    return smoke if SMOKE else full


@dataclass(frozen=True)
class Timing:
    """Every timed run of one function, in seconds (or bytes for memory)."""

    runs: tuple[float, ...]

    @property
    def best(self) -> float:
        return min(self.runs)

    @property
    def median(self) -> float:
        return statistics.median(self.runs)


@contextlib.contextmanager
def kept_environment() -> Iterator[dict[str, str]]:
    """os.environ as it was before the block, after it (the block is given a copy of it,
    for the processes it starts): what a benchmark's libraries set there must not reach
    the processes that later benchmarks start (distributed's LocalCluster sets
    MALLOC_TRIM_THRESHOLD_=65536 and OMP_, MKL_ and OPENBLAS_NUM_THREADS=1 in its own
    process for its workers, and every child started after it would inherit them: a
    pandas baseline in its own interpreter then took 300-318 ms a read instead of about
    240). Only what changed is put back, one variable at a time."""
    saved = dict(os.environ)
    try:
        yield dict(saved)
    finally:
        for key in [key for key in os.environ if key not in saved]:
            del os.environ[key]
        for key, value in saved.items():
            if os.environ.get(key) != value:
                os.environ[key] = value


def _runs(repeat: int, warmup: int) -> tuple[int, int]:
    return (1, 0) if SMOKE else (repeat, warmup)


def measure(fn: Callable[[], Any], repeat: int = 3, warmup: int = 1) -> Timing:
    """Wall times of `repeat` calls of fn after `warmup` untimed calls."""
    repeat, warmup = _runs(repeat, warmup)
    for _ in range(warmup):
        fn()
    runs = []
    for _ in range(repeat):
        gc.collect()
        start = time.perf_counter()
        fn()
        runs.append(time.perf_counter() - start)
    return Timing(tuple(runs))


def compare(
    ours: Callable[[], Any], baseline: Callable[[], Any], repeat: int = 3, warmup: int = 1
) -> tuple[Timing, Timing]:
    """(ours, baseline) timed alike: the same warm-up and repeats, the baseline first."""
    theirs = measure(baseline, repeat, warmup)
    return measure(ours, repeat, warmup), theirs


def interleaved(fns: Sequence[Callable[[], Any]], repeat: int = 5,
                warmup: int = 1) -> list[Timing]:
    """Timings of several functions run round by round (each round in the given order, so
    put baselines first), the same warm-up and repeats for each: a slow spell of the disk
    or of the machine hits them all alike."""
    repeat, warmup = _runs(repeat, warmup)
    runs: list[list[float]] = [[] for _ in fns]
    for round_ in range(warmup + repeat):
        for k, fn in enumerate(fns):
            gc.collect()
            start = time.perf_counter()
            fn()
            if round_ >= warmup:
                runs[k].append(time.perf_counter() - start)
    return [Timing(tuple(r)) for r in runs]


def best_time(fn: Callable[[], Any], repeat: int = 3, warmup: int = 1) -> float:
    """The best of `measure` (for rows that compare against something that is not timed)."""
    return measure(fn, repeat, warmup).best


_SERVING_CHILD = """
import gc, sys, time
answers, sys.stdout = sys.stdout, sys.stderr  # (what the code prints cannot fill the pipe)
namespace = {}
exec(compile(sys.argv[1], "<setup>", "exec"), namespace)
statement = compile(sys.argv[2], "<timed>", "exec")
print("ready", file=answers, flush=True)
for line in sys.stdin:
    gc.collect()
    start = time.perf_counter()
    exec(statement, namespace)
    print(f"done {time.perf_counter() - start!r}", file=answers, flush=True)
"""


class InChild:
    """`statement` run in a fresh interpreter of its own (that has run `setup`, untimed)
    once per call: a baseline that must not share meshgen's process, yet takes its turn
    in `interleaved` round by round. The child times each run itself, after a gc.collect
    as `interleaved` does for the parent's sides, so that the pipe between them is not
    counted; `timing(n)` gives its last n runs (the timed ones, after the warm-up). Use
    it as a context manager: the interpreter ends with the block."""

    def __init__(self, setup: str, statement: str) -> None:
        self._process = subprocess.Popen(
            [sys.executable, "-c", _SERVING_CHILD, setup, statement],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
        )
        self.runs: list[float] = []
        self._answer()

    def _answer(self) -> str:
        assert self._process.stdout is not None
        line = self._process.stdout.readline().strip()
        if line != "ready" and not line.startswith("done "):
            self.close()
            raise RuntimeError(f"baseline subprocess failed (exit {self._process.returncode}"
                               f", said {line[:200]!r})")
        return line

    def __call__(self) -> None:
        assert self._process.stdin is not None
        self._process.stdin.write("run\n")
        self._process.stdin.flush()
        self.runs.append(float(self._answer().split()[1]))

    def timing(self, count: int) -> Timing:
        return Timing(tuple(self.runs[len(self.runs) - count:]))

    def close(self) -> None:
        if self._process.stdin is not None and not self._process.stdin.closed:
            with contextlib.suppress(BrokenPipeError):  # (the child has died)
                self._process.stdin.close()
        self._process.wait()

    def __enter__(self) -> InChild:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def time_commands(commands: Sequence[Sequence[str]], repeat: int = 5,
                  warmup: int = 1) -> list[Timing]:
    """Wall times of whole commands (start-up included), interleaved round by round so
    that a busy spell of the machine hits every command alike."""

    def runner(command: Sequence[str]) -> Callable[[], None]:
        def call() -> None:
            done = subprocess.run(list(command), capture_output=True, text=True)
            if done.returncode != 0:
                raise RuntimeError(f"{' '.join(command)} failed: {done.stderr.strip()}")
        return call

    return interleaved([runner(c) for c in commands], repeat, warmup)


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


_RSS_CHILD = """
import resource, subprocess, sys
subprocess.run(sys.argv[1:], capture_output=True, check=True)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024)
"""


def peak_rss(command: Sequence[str]) -> int:
    """Peak resident bytes of a command (the only child of a fresh watcher process)."""
    done = subprocess.run([sys.executable, "-c", _RSS_CHILD, *command], capture_output=True,
                          text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed: {done.stderr.strip()[-2000:]}")
    return int(done.stdout.strip())


def _value(x: Timing | float) -> tuple[float, float | None]:
    return (x.best, x.median) if isinstance(x, Timing) else (float(x), None)


@dataclass
class Result:
    """One comparison: subject against baseline, `ratio` = baseline / subject (bigger is better).

    Values are Timings (or plain numbers); `subject_value` and `baseline_value` are the
    minimums, the medians are kept beside them. `target` is the ratio the subject must
    reach (for example 100.0 for "100x faster", 0.5 for "within 2x of the baseline");
    `unit` is "s" for times or "B" for bytes. `measured` is False for a fixed budget: the
    baseline value is then a limit, not a measurement.
    """

    topic: str
    subject: str
    subject_value: Any
    baseline: str
    baseline_value: Any
    target: float | None = None
    unit: str = "s"
    measured: bool = True

    def __post_init__(self) -> None:
        self.subject_value, self.subject_median = _value(self.subject_value)
        self.baseline_value, self.baseline_median = _value(self.baseline_value)

    @classmethod
    def budget(cls, topic: str, subject: str, value: Timing | float, limit: float,
               unit: str = "s") -> Result:
        """A target with no baseline: the subject must stay at or below `limit`."""
        return cls(topic, subject, value, "budget", limit, target=1.0, unit=unit,
                   measured=False)

    @property
    def ratio(self) -> float:
        """baseline / subject: how many times better the subject is."""
        return self.baseline_value / self.subject_value if self.subject_value else float("inf")

    @property
    def met(self) -> bool | None:
        """Whether the target ratio is reached (None when there is no target)."""
        return None if self.target is None else self.ratio >= self.target

    def row(self) -> dict[str, Any]:
        """The row as JSON-ready data (python -m benchmarks --json)."""
        return {
            "topic": self.topic,
            "name": self.subject if not self.measured else f"{self.subject} vs {self.baseline}",
            "subject": self.subject,
            "ours": self.subject_value,
            "ours_median": self.subject_median,
            "baseline": self.baseline if self.measured else None,
            "baseline_value": self.baseline_value if self.measured else None,
            "baseline_median": self.baseline_median,
            "limit": None if self.measured else self.baseline_value,
            "ratio": self.ratio,
            "target": self.target,
            "met": self.met,
            "unit": self.unit,
        }
