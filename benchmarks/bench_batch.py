"""Whole-library batches, 400 generated meshes .3d -> .glb, the same `meshgen convert -o`
command each time: the local engine on 2 workers against 1, a 2-worker Dask cluster on
localhost (`--scheduler`) against the local engine on 2, and the cluster against a shell
loop of single `meshgen convert` calls, in one run.

Every number is the wall time per file of the whole command, start-up included (the
cluster's command pays for importing distributed and connecting). The cluster is
distributed's LocalCluster (two worker processes of one thread, as the tests' `dask
worker --nthreads 1`). It runs only while its own command is timed: even idle, a
scheduler and its workers take a share of the two cores (heartbeats, monitors), which
would slow the local engine's runs and flatter the cluster. Each time it is started it
is warmed by a small batch first (the workers' imports), as the local engine is warmed
by a first run; the command timed is the one that finds it running, as a user's does.
The shell loop runs over the first LOOP_FILES meshes only, as in bench_convert.

A last row says what the machine itself allowed during the run: a CPU-bound Python loop
in two processes, half of it each, against the whole loop in one, timed in the same
rounds. No batch of two workers can gain more than that over one; on a shared VM it
moves with the neighbours' load (from 1.9x down to 1.3x within a minute on the 2-CPU VM
where these rows were written), and the -j 2 row moves with it.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from benchmarks.bench_convert import LOOP_FILES, _generate, _loop, _timed
from benchmarks.bench_startup import meshgen_command
from benchmarks.harness import SMOKE, Result, Timing, kept_environment, scaled

FILES = scaled(400, 4)
ROUNDS = 5
#: iterations of the machine's loop: about 1.3 s in one process on the 2-CPU VM
LOOP = scaled(12_000_000, 20_000)
_SPIN = "import sys\ns = 0\nfor i in range(int(sys.argv[1])):\n    s += i * i\n"


def _spin(processes: int) -> float:
    """Wall time of LOOP iterations of _SPIN split over `processes` fresh interpreters."""
    start = time.perf_counter()
    running = [subprocess.Popen([sys.executable, "-c", _SPIN, str(LOOP // processes)])
               for _ in range(processes)]
    if any(process.wait() != 0 for process in running):
        raise RuntimeError("the machine's loop failed")
    return time.perf_counter() - start


def _command(meshgen: str, src: Path, out: Path, *engine: str) -> list[str]:
    return [meshgen, "convert", str(src), "-o", str(out), "--to", "glb", "--force", *engine]


def _cluster_run(command: list[str], root: Path, src: Path) -> float:
    """Time `command` (a --scheduler batch) against a freshly started and warmed cluster."""
    from distributed import LocalCluster

    # (kept_environment: what the cluster sets in this process for its workers reaches
    # neither the client commands, started with the environment from before it, nor the
    # local engine's commands of the next rounds)
    with kept_environment() as environment, tempfile.TemporaryDirectory(
        dir=root
    ) as scratch, LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
        local_directory=scratch,
    ) as cluster:
        address = cluster.scheduler_address
        warm = Path(scratch) / "warm"
        warm.mkdir()
        for source in sorted(src.iterdir())[:8]:
            os.link(source, warm / source.name)
        _timed(_command(command[0], warm, Path(scratch) / "warm-out", "--scheduler", address),
               env=environment)
        return _timed([*command, "--scheduler", address], env=environment)


def run() -> list[Result]:
    meshgen = meshgen_command()
    count = max(1, min(LOOP_FILES, FILES))
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        src = root / "in"
        _generate(src, FILES)
        commands = {"j1": _command(meshgen, src, root / "j1", "-j", "1"),
                    "j2": _command(meshgen, src, root / "j2", "-j", "2")}
        dask = _command(meshgen, src, root / "dask")
        if not SMOKE:  # page cache and bytecode warm for everyone
            for command in commands.values():
                _timed(command)
        # interleaved, five runs each: the machine's other load shifts between runs (on
        # the 2-CPU VM the same -j 1 batch took 5.2 to 7.8 s within 8 rounds, so three
        # runs left the best of each side to chance)
        times: dict[str, list[float]] = {k: [] for k in [*commands, "dask", "one", "two"]}
        for round_ in range(1 if SMOKE else ROUNDS):
            order = list(commands.items())  # (j1 and j2 take turns going first)
            for key, command in order[round_ % 2 :] + order[: round_ % 2]:
                times[key].append(_timed(command))
            times["dask"].append(_cluster_run(dask, root, src))
            times["one"].append(_spin(1))
            times["two"].append(_spin(2))
        per_file = {k: Timing(tuple(t / FILES for t in v)) for k, v in times.items()}
        loop = _loop(meshgen, src, root / "loop", count) / count
        for key in [*commands, "dask"]:
            written = len(list((root / key).glob("*.glb")))
            if written != FILES:
                raise AssertionError(f"the {key} batch wrote {written} of {FILES} files")
    loop_name = f"shell loop of single calls ({count} of the {FILES} files), per file"
    return [
        Result("batch", f"local engine, 2 workers, {FILES} .3d -> .glb, per file",
               per_file["j2"], "local engine, 1 worker, per file", per_file["j1"],
               target=1.6),
        Result("batch", "Dask cluster on localhost, 2 workers, per file", per_file["dask"],
               "local engine, 2 workers, per file", per_file["j2"], target=0.8),
        Result("batch", "Dask cluster, 2 workers, per file", per_file["dask"], loop_name, loop,
               target=10.0),
        Result("batch", "the machine: a CPU-bound Python loop, half in each of 2 processes",
               Timing(tuple(times["two"])), "the whole loop in 1 process",
               Timing(tuple(times["one"]))),
    ]
