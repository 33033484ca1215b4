"""Run benchmark modules and print one table of ratios against same-run baselines."""

from __future__ import annotations

import importlib
import pkgutil
import sys
from pathlib import Path

import benchmarks
from benchmarks.harness import Result


def _fmt(value: float, unit: str) -> str:
    if unit == "B":
        return f"{value / 2**20:.1f} MiB"
    return f"{value * 1000:.1f} ms" if value < 10 else f"{value:.2f} s"


def main(argv: list[str]) -> int:
    """Run the named benchmark modules (all when none are named); exit 1 if a target is missed."""
    names = sorted(
        m.name for m in pkgutil.iter_modules([str(Path(benchmarks.__file__).parent)])
        if m.name.startswith("bench_")
    )
    wanted = [a if a.startswith("bench_") else f"bench_{a}" for a in argv]
    if wanted:
        unknown = set(wanted) - set(names)
        if unknown:
            print(f"unknown benchmarks: {', '.join(sorted(unknown))}; known: {', '.join(names)}")
            return 2
        names = wanted
    results: list[Result] = []
    for name in names:
        print(f"running {name} ...", flush=True)
        module = importlib.import_module(f"benchmarks.{name}")
        for result in module.run():
            results.append(result)
            print(_row(result), flush=True)
    missed = [r for r in results if r.met is False]
    print(f"\n{len(results)} comparisons, {len(missed)} targets missed")
    return 1 if missed else 0


def _row(r: Result) -> str:
    target = "" if r.target is None else f"  target >= {r.target:g}x: {'ok' if r.met else 'MISSED'}"
    return (
        f"  [{r.topic}] {r.subject}: {_fmt(r.subject_value, r.unit)}  vs  {r.baseline}: "
        f"{_fmt(r.baseline_value, r.unit)}  ratio {r.ratio:.2f}x{target}"
    )


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
