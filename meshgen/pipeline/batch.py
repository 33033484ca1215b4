"""Batch conversion: many inputs into an output folder, in worker processes, resumable.

Returns values and reports progress through a callback; prints nothing. Outputs are
written atomically by the exporters; an interrupted run (Ctrl-C, SIGTERM) stops the
workers, removes the temporary files of this naming, and a re-run skips what is done.
"""

from __future__ import annotations

import glob
import multiprocessing
import os
import re
import signal
import time
from collections.abc import Callable, Iterable
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from pathlib import Path

from meshgen.errors import MeshgenError, ParameterError
from meshgen.pipeline.convert import Options, Outcome, convert_file

GLOB_CHARS = re.compile(r"[*?\[]")


@dataclass(frozen=True)
class Job:
    """One file to convert: where it comes from and where it goes."""

    source: Path
    target: Path


@dataclass
class JobResult:
    """How one job ended: "converted", "skipped" (up to date) or "failed" (with the error)."""

    job: Job
    status: str
    outcome: Outcome | None = None
    error: str | None = None
    seconds: float = 0.0


Progress = Callable[[JobResult], None]


# -- planning -----------------------------------------------------------------------------------


def readable_extensions() -> set[str]:
    """Extensions a folder scan picks up: every format meshgen can read a mesh from."""
    from meshgen import exporters
    return {ext for fmt in exporters.formats() if fmt.read_mesh for ext in fmt.extensions}


def expand_inputs(inputs: Iterable[str], recursive: bool = False) -> list[tuple[Path, Path]]:
    """Each input file with the folder its output path is relative to.

    An input is a file, a folder (its readable files; with `recursive` also those of its
    sub-folders, keeping the sub-folder layout) or a glob pattern (`**` needs `recursive`).
    A name that matches nothing is kept, so that it is reported as a failure.
    """
    out: list[tuple[Path, Path]] = []
    extensions = readable_extensions()
    for item in inputs:
        path = Path(item)
        if path.is_dir():
            found = path.rglob("*") if recursive else path.glob("*")
            files = sorted(p for p in found if p.is_file() and p.suffix.lower() in extensions)
            out.extend((p, path) for p in files)
        elif not path.exists() and GLOB_CHARS.search(item):
            matches = sorted(glob.glob(item, recursive=recursive))
            if not matches:
                raise ParameterError(f"no files match {item!r}")
            out.extend((Path(m), Path(m).parent) for m in matches if Path(m).is_file())
        else:
            out.append((path, path.parent))
    return out


def plan(inputs: Iterable[str], output_dir: str | Path, extension: str,
         recursive: bool = False) -> list[Job]:
    """The jobs of a batch: each input to OUTPUT_DIR/<relative path>.<extension>."""
    ext = "." + extension.lower().lstrip(".")
    outdir = Path(output_dir)
    jobs: list[Job] = []
    claimed: dict[Path, Path] = {}
    seen: set[Path] = set()
    for source, base in expand_inputs(inputs, recursive):
        key = source.resolve() if source.exists() else source
        if key in seen:
            continue
        seen.add(key)
        try:
            relative = source.relative_to(base)
        except ValueError:
            relative = Path(source.name)
        target = outdir / relative.with_suffix(ext)
        other = claimed.get(target)
        if other is not None:
            raise ParameterError(f"{other} and {source} would both be written to {target}")
        claimed[target] = source
        jobs.append(Job(source, target))
    if not jobs:
        raise ParameterError("no input files to convert")
    return jobs


def up_to_date(job: Job) -> bool:
    """True when the output exists and is newer than the input."""
    try:
        return job.target.stat().st_mtime_ns > job.source.stat().st_mtime_ns
    except OSError:
        return False


def temporary_names(target: Path) -> re.Pattern[str]:
    """The names meshgen.fileio gives the temporary files of `target` (both of its forms)."""
    name, stem, suffix = (re.escape(x) for x in (target.name, target.stem, target.suffix))
    return re.compile(rf"^(\.{name}\.[A-Za-z0-9_]+\.tmp|\.{stem}\.[A-Za-z0-9_]+\.tmp{suffix})$")


def sweep_temporaries(jobs: Iterable[Job]) -> list[Path]:
    """Remove leftover temporary files of these jobs' outputs (a killed worker's); list them."""
    by_folder: dict[Path, list[re.Pattern[str]]] = {}
    for job in jobs:
        by_folder.setdefault(job.target.parent, []).append(temporary_names(job.target))
    removed: list[Path] = []
    for folder, patterns in by_folder.items():
        if not folder.is_dir():
            continue
        for entry in os.scandir(folder):
            if entry.name.startswith(".") and any(p.match(entry.name) for p in patterns):
                try:
                    os.unlink(entry.path)
                    removed.append(Path(entry.path))
                except FileNotFoundError:
                    pass
    return removed


class Interrupted(KeyboardInterrupt):
    """A batch stopped by Ctrl-C or SIGTERM; `leftovers` are the partial files still there
    after the sweep (none when every output is either complete or absent)."""

    def __init__(self, leftovers: list[Path], exit_code: int = 130) -> None:
        super().__init__()
        self.leftovers = leftovers
        #: what the command exits with: 128 + the signal (130 for Ctrl-C, 143 for SIGTERM)
        self.exit_code = exit_code


def partial_outputs(jobs: Iterable[Job], since: float) -> list[Path]:
    """Files of these jobs' outputs that are not whole: temporaries of meshgen's naming, and
    buffer files (NAME.bin, NAME_k.bin) written since `since` (a time.time()) beside a
    .gltf that was not (an orphan: its .gltf never appeared)."""
    leftovers: list[Path] = []
    by_folder: dict[Path, list[Job]] = {}
    for job in jobs:
        by_folder.setdefault(job.target.parent, []).append(job)
    for folder, folder_jobs in by_folder.items():
        if not folder.is_dir():
            continue
        entries = list(os.scandir(folder))
        for job in folder_jobs:
            pattern = temporary_names(job.target)
            leftovers += [Path(e.path) for e in entries if pattern.match(e.name)]
            if job.target.suffix.lower() != ".gltf":
                continue
            buffers = re.compile(rf"^{re.escape(job.target.stem)}(_\d+)?\.bin$")
            try:
                whole = job.target.stat().st_mtime >= since
            except OSError:
                whole = False
            if not whole:
                leftovers += [Path(e.path) for e in entries if buffers.match(e.name)
                              and e.stat().st_mtime >= since]
    return sorted(set(leftovers))


# -- running ------------------------------------------------------------------------------------


def run_job(job: Job, options: Options) -> JobResult:
    """Convert one job; every error becomes a failed result with a one-line message."""
    start = time.perf_counter()
    try:
        job.target.parent.mkdir(parents=True, exist_ok=True)
        outcome = convert_file(job.source, job.target, options)
        return JobResult(job, "converted", outcome, seconds=time.perf_counter() - start)
    except (MeshgenError, OSError) as exc:
        message = str(exc)
        if isinstance(exc, MeshgenError) and exc.file == str(job.source) and exc.line is None:
            message = exc.message if exc.element is None else f"<{exc.element}>: {exc.message}"
        if isinstance(exc, OSError) and not isinstance(exc, MeshgenError):
            message = f"{exc.strerror or exc}" + (f": {exc.filename}" if exc.filename else "")
        return JobResult(job, "failed", error=_one_line(message),
                         seconds=time.perf_counter() - start)
    except Exception as exc:  # a bug or a library's surprise: still one line, still skipped
        return JobResult(job, "failed", error=_one_line(f"internal error: {type(exc).__name__}: "
                                                        f"{exc}"),
                         seconds=time.perf_counter() - start)


def _one_line(text: str) -> str:
    return " ".join(text.split())


def _worker_start() -> None:
    """Worker set-up: the parent handles Ctrl-C; SIGTERM ends a worker at once.

    Raising KeyboardInterrupt inside a running job is not safe: a library may catch it in
    a broad `except` and carry on with less (trimesh's OBJ export then leaves out the
    normals), writing a complete-looking but degraded file. Killed outright, a worker
    leaves at most a temporary file, which the parent sweeps away.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def _worker_job(job: Job, options: Options) -> JobResult:
    return run_job(job, options)


def _context() -> multiprocessing.context.BaseContext:
    # fork starts workers in milliseconds and shares what the parent imported
    methods = multiprocessing.get_all_start_methods()
    return multiprocessing.get_context("fork" if "fork" in methods else None)


def _stop(executor: ProcessPoolExecutor, grace: float = 5.0) -> None:
    """Terminate the workers (SIGTERM, then SIGKILL after `grace` seconds) and wait for them."""
    processes = list(getattr(executor, "_processes", {}).values())
    for process in processes:
        if process.is_alive():
            process.terminate()
    deadline = time.monotonic() + grace
    for process in processes:
        process.join(max(0.0, deadline - time.monotonic()))
        if process.is_alive():
            process.kill()
            process.join()
    executor.shutdown(wait=True, cancel_futures=True)


def run_batch(
    jobs: list[Job],
    options: Options,
    workers: int = 1,
    force: bool = False,
    progress: Progress | None = None,
) -> list[JobResult]:
    """Convert every job (skipping outputs newer than their inputs unless `force`).

    Results come back in the order of `jobs`; `progress` is called as each one ends.
    `workers` > 1 runs jobs in that many processes. A job that crashes its worker process
    is retried alone, then reported failed. KeyboardInterrupt (Ctrl-C, or SIGTERM turned
    into it by the caller) stops the workers, removes their temporary files and raises
    Interrupted, which lists any partial file still left.
    """
    options.check()
    started = time.time() - 1.0  # (a margin for file systems with coarse times)
    report = progress or (lambda result: None)
    results: dict[Job, JobResult] = {}
    todo: list[Job] = []
    for job in jobs:
        if not force and up_to_date(job):
            results[job] = JobResult(job, "skipped")
            report(results[job])
        else:
            todo.append(job)
    sweep_temporaries(jobs)
    try:
        if workers <= 1 or len(todo) <= 1:
            for job in todo:
                results[job] = run_job(job, options)
                report(results[job])
        else:
            _run_parallel(todo, options, workers, results, report)
    except KeyboardInterrupt as exc:
        sweep_temporaries(jobs)
        raise Interrupted(partial_outputs(jobs, started),
                          getattr(exc, "exit_code", 130)) from None
    except BaseException:
        sweep_temporaries(jobs)
        raise
    return [results[job] for job in jobs]


def preload(options: Options) -> None:
    """Import, once in the parent, what every worker needs (forked workers then share it)."""
    import importlib

    names = ["meshgen.exporters", "meshgen.ops", "trimesh", "trimesh.exchange.load"]
    if options.repair:
        names += ["pymeshlab", "meshgen.validation"]
    if options.unwrap:
        names.append("xatlas")
    for name in names:
        try:
            importlib.import_module(name)
        except ImportError:  # the job itself will report it
            pass


def _run_parallel(todo: list[Job], options: Options, workers: int,
                  results: dict[Job, JobResult], report: Progress) -> None:
    if _context().get_start_method() == "fork":
        preload(options)
    attempts: dict[Job, int] = {}
    pending = list(todo)
    while pending:
        alone = [job for job in pending if attempts.get(job, 0) >= 2]
        together = [job for job in pending if attempts.get(job, 0) < 2]
        broken: list[Job] = []
        for batch, size in ([(together, workers)] if together else []) + [
            ([job], 1) for job in alone
        ]:
            broken.extend(_run_pool(batch, options, size, results, report))
        pending = []
        for job in broken:
            attempts[job] = attempts.get(job, 0) + 1
            if attempts[job] > 2:
                results[job] = JobResult(job, "failed", error="the worker process crashed "
                                         "converting this file")
                report(results[job])
            else:
                pending.append(job)


def _run_pool(batch: list[Job], options: Options, workers: int,
              results: dict[Job, JobResult], report: Progress) -> list[Job]:
    """Run `batch` in one pool; return the jobs left unfinished because the pool broke."""
    executor = ProcessPoolExecutor(max_workers=min(workers, len(batch)), mp_context=_context(),
                                   initializer=_worker_start)
    futures = {}
    broken: list[Job] = []
    try:
        futures = {executor.submit(_worker_job, job, options): job for job in batch}
        waiting = set(futures)
        while waiting:
            done, waiting = wait(waiting, return_when=FIRST_COMPLETED)
            for future in done:
                job = futures[future]
                try:
                    results[job] = future.result()
                except BrokenProcessPool:
                    broken.append(job)
                    continue
                except Exception as exc:  # e.g. a result that cannot be pickled back
                    results[job] = JobResult(job, "failed", error=_one_line(
                        f"internal error: {type(exc).__name__}: {exc}"))
                report(results[job])
    except BaseException:
        _stop(executor)
        raise
    executor.shutdown(wait=True)
    return broken
