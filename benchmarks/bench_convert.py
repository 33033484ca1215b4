"""Batch conversion of 200 generated meshes (.3d to .glb): `meshgen convert -o` on 2 workers
against 1 worker, and against a shell loop of single `meshgen convert` calls, in one run.

Every number is the wall time per file of the whole command, start-up included (the
project's .venv `meshgen`). A single call pays the interpreter and library start-up for
each file, so the shell loop runs over the first LOOP_FILES meshes only (its cost per file
does not depend on how many follow); set MESHGEN_BENCH_LOOP_FILES=200 for the full loop.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

from benchmarks.bench_startup import meshgen_command
from benchmarks.harness import SMOKE, Result, scaled

FILES = scaled(200, 4)
LOOP_FILES = scaled(int(os.environ.get("MESHGEN_BENCH_LOOP_FILES", "30")), 2)


def _generate(folder: Path, count: int = FILES) -> None:
    from meshgen import box, cylinder, exporters, sphere, torus

    makers = [
        # 10 to 15 thousand vertices each: enough work per file for workers to pay off
        lambda i: sphere(1.0, 150 + i % 17, 75 + i % 9),
        lambda i: torus(2.0, 0.5, 150 + i % 13, 75 + i % 7),
        lambda i: cylinder(1.0, 2.0, 150 + i % 11, 60 + i % 5),
        lambda i: box(1.0, 2.0, 3.0, 40 + i % 6),
    ]
    folder.mkdir(parents=True)
    for i in range(count):
        exporters.write_mesh(makers[i % len(makers)](i), folder / f"mesh{i:03d}.3d")


def _timed(command: list[str], env: dict[str, str] | None = None) -> float:
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, env=env)
    elapsed = time.perf_counter() - start
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed: {done.stderr.strip()}")
    return elapsed


def _batch(meshgen: str, src: Path, out: Path, jobs: int) -> float:
    if out.exists():
        shutil.rmtree(out)
    return _timed([meshgen, "convert", str(src), "-o", str(out), "--to", "glb", "-j", str(jobs)])


def _loop(meshgen: str, src: Path, out: Path, count: int) -> float:
    out.mkdir(exist_ok=True)
    files = sorted(src.iterdir())[:count]
    script = "\n".join(
        f'"{meshgen}" convert "{f}" "{out / (f.stem + ".glb")}" > /dev/null || exit 1'
        for f in files
    )
    start = time.perf_counter()
    done = subprocess.run(["sh", "-c", script], capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    if done.returncode != 0:
        raise RuntimeError(f"the shell loop failed: {done.stderr.strip()}")
    return elapsed


def run() -> list[Result]:
    meshgen = meshgen_command()
    count = max(1, min(LOOP_FILES, FILES))
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        src = root / "in"
        _generate(src)
        if not SMOKE:  # page cache and bytecode warm for everyone
            _batch(meshgen, src, root / "warm", 2)
        # interleaved, best of two each: the machine's other load shifts between runs
        times: dict[int, list[float]] = {1: [], 2: []}
        for jobs in (2, 1) if SMOKE else (2, 1, 2, 1):
            times[jobs].append(_batch(meshgen, src, root / f"j{jobs}", jobs))
        two, one = min(times[2]) / FILES, min(times[1]) / FILES
        loop = _loop(meshgen, src, root / "loop", count) / count
        converted = len(list((root / "j2").glob("*.glb")))
        if converted != FILES:
            raise AssertionError(f"the batch wrote {converted} of {FILES} files")
    loop_name = f"shell loop of single calls ({count} of the {FILES} files), per file"
    return [
        Result("convert", f"batch -j 2, {FILES} .3d -> .glb, per file", two,
               "batch -j 1, per file", one, target=1.3),
        Result("convert", "batch -j 2, per file", two, loop_name, loop, target=10.0),
        Result("convert", "batch -j 1, per file", one, loop_name, loop, target=5.0),
    ]
