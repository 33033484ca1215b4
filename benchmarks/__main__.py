"""Run benchmark modules and print one table of ratios against same-run baselines.

    python -m benchmarks [NAME ...] [--smoke] [--json FILE]

--smoke runs every benchmark at tiny sizes with one run (it checks that the code works;
its numbers mean nothing and its targets are not judged); --json writes every row.
"""

from __future__ import annotations

import argparse
import importlib
import json
import pkgutil
import sys
import time
from pathlib import Path

import benchmarks
from benchmarks import harness
from benchmarks.harness import Result


def _fmt(value: float, unit: str) -> str:
    if unit == "B":
        return f"{value / 2**20:.1f} MiB"
    return f"{value * 1000:.1f} ms" if value < 10 else f"{value:.2f} s"


def main(argv: list[str]) -> int:
    """Run the named benchmark modules (all when none are named); exit 1 if a target is missed."""
    parser = argparse.ArgumentParser(prog="python -m benchmarks")
    parser.add_argument("names", nargs="*", metavar="NAME", help="benchmarks to run (all)")
    parser.add_argument("--smoke", action="store_true",
                        help="tiny sizes, one run: check that every benchmark works")
    parser.add_argument("--json", metavar="FILE", help="write every row to FILE as JSON")
    args = parser.parse_args(argv)
    if args.smoke:
        harness.SMOKE = True
    names = sorted(
        m.name for m in pkgutil.iter_modules([str(Path(benchmarks.__file__).parent)])
        if m.name.startswith("bench_")
    )
    wanted = [a if a.startswith("bench_") else f"bench_{a}" for a in args.names]
    if wanted:
        unknown = set(wanted) - set(names)
        if unknown:
            print(f"unknown benchmarks: {', '.join(sorted(unknown))}; known: {', '.join(names)}")
            return 2
        names = wanted
    results: list[Result] = []
    for name in names:
        print(f"running {name} ...", flush=True)
        start = time.perf_counter()
        with harness.kept_environment():  # (nothing one sets reaches the next)
            module = importlib.import_module(f"benchmarks.{name}")
            for result in module.run():
                results.append(result)
                print(_row(result), flush=True)
        print(f"  ({name} took {time.perf_counter() - start:.1f} s)", flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps(
            {"smoke": harness.SMOKE, "rows": [r.row() for r in results]}, indent=2) + "\n")
    missed = [r for r in results if r.met is False]
    if harness.SMOKE:
        print(f"\n{len(results)} rows (smoke run: sizes too small to judge the targets)")
        return 0
    print(f"\n{len(results)} rows, {len(missed)} targets missed")
    return 1 if missed else 0


def _median(value: float | None, unit: str) -> str:
    return "" if value is None else f" (median {_fmt(value, unit)})"


def _row(r: Result) -> str:
    ours = f"{_fmt(r.subject_value, r.unit)}{_median(r.subject_median, r.unit)}"
    verdict = "" if r.met is None else f": {'ok' if r.met else 'MISSED'}"
    if not r.measured:
        return (f"  [{r.topic}] {r.subject}: {ours}  target <= "
                f"{_fmt(r.baseline_value, r.unit)}{verdict}")
    target = "" if r.target is None else f"  target >= {r.target:g}x{verdict}"
    theirs = f"{_fmt(r.baseline_value, r.unit)}{_median(r.baseline_median, r.unit)}"
    return (f"  [{r.topic}] {r.subject}: {ours}  vs  {r.baseline}: {theirs}  "
            f"ratio {r.ratio:.2f}x{target}")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
