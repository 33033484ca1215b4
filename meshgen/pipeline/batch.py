"""Batches: many inputs into an output folder, one task per input (convert, render, validate),
in local worker processes or on a Dask cluster, resumable.

Returns values and reports progress through a callback; prints nothing. Outputs are
written atomically by the tasks; an interrupted run (Ctrl-C, SIGTERM) stops the
workers, removes the temporary files of this naming, and a re-run skips what is done:
without a manifest, outputs newer than their inputs; with one (meshgen.pipeline.manifest),
inputs whose last line is ok with the same contents, settings and outputs.

The engine that runs the jobs is a parameter: `LocalEngine` (worker processes, the
default) or meshgen.pipeline.cluster's `DaskEngine`; both call `run_job` on each job.
"""

from __future__ import annotations

import contextlib
import glob
import multiprocessing
import os
import re
import selectors
import signal
import socket
import stat
import sys
import time
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from multiprocessing.connection import Connection
from multiprocessing.reduction import ForkingPickler
from pathlib import Path
from typing import Protocol

from meshgen import threads
from meshgen.confine import check_regular
from meshgen.errors import MeshgenError, ParameterError
from meshgen.fileio import atomic_path_base, interrupts_noted, signals_held, temporary_base
from meshgen.memory import reuse_freed_memory
from meshgen.pipeline import manifest as _manifest
from meshgen.pipeline.convert import Options, Outcome
from meshgen.pipeline.tasks import ConvertTask, Task, UnreadableInputError
from meshgen.words import plural

GLOB_CHARS = re.compile(r"[*?\[]")
#: how often a running pool looks for a held Ctrl-C or SIGTERM
_POLL_SECONDS = 0.05
#: jobs handed to a pool at a time, for each of its workers (one running, one queued)
_IN_FLIGHT_PER_WORKER = 2


@dataclass(frozen=True)
class Job:
    """One input of a batch: where it comes from and where its output goes."""

    source: Path
    target: Path


@dataclass
class JobResult:
    """How one job ended: the task's word for done ("converted", "rendered", "validated"),
    "skipped" (up to date) or "failed" (with the error), and what the manifest records."""

    job: Job
    status: str
    outcome: Outcome | None = None
    error: str | None = None
    seconds: float = 0.0
    #: the files written (or, when skipped, the ones already there)
    outputs: list[Path] = field(default_factory=list)
    #: [size, mtime_ns, inode] of each output as the job left it (manifest.stamp)
    stamps: list[list[int]] | None = None
    #: the input's size and SHA-256 (hashed only when a manifest is kept)
    size: int | None = None
    sha256: str | None = None
    #: peak resident memory in bytes of the process that ran the job, up to its end (the
    #: worker's high-water mark: it bounds this job's use, and includes earlier jobs')
    peak_memory: int | None = None
    #: {"errors", "warnings", "codes": {code: count}} when the input was validated
    validation: dict | None = None
    #: where it ran: host:pid
    worker: str | None = None

    @property
    def ok(self) -> bool:
        """Done now or before (not failed)."""
        return self.status != "failed"


Progress = Callable[[JobResult], None]


# -- planning -----------------------------------------------------------------------------------


def expand_inputs(inputs: Iterable[str], recursive: bool = False,
                  any_suffix: bool = False) -> list[tuple[Path, Path, bool]]:
    """Each input file with the folder its output path is relative to, and whether it was
    found in a folder or by a pattern (True) rather than named.

    An input is a file, a folder (its readable files; with `recursive` also those of its
    sub-folders, keeping the sub-folder layout) or a glob pattern (its readable files, or
    with `any_suffix` every file it matches, as for a --from format; `**` needs
    `recursive`).
    A name that matches nothing is kept, so that it is reported as a failure.
    """
    from meshgen.exporters import registry

    out: list[tuple[Path, Path, bool]] = []
    extensions = registry.readable_extensions()  # (every format that reads meshes)
    for item in inputs:
        path = Path(item)
        if path.is_dir():
            found = path.rglob("*") if recursive else path.glob("*")
            files = sorted(p for p in found if p.is_file() and p.suffix.lower() in extensions)
            out.extend((p, path, True) for p in files)
        elif not path.exists() and GLOB_CHARS.search(item):
            matches = sorted(glob.glob(item, recursive=recursive))
            if not matches:
                raise ParameterError(f"no files match {item!r}")
            # (as in a folder: the files of the formats meshgen reads, so that 'in/*' over
            # a .gltf and its .bin takes the .gltf alone)
            files = [Path(m) for m in matches if Path(m).is_file()]
            readable = [p for p in files if any_suffix or p.suffix.lower() in extensions]
            if files and not readable:
                raise ParameterError(f"{item!r} matches no file of a format meshgen reads "
                                     f"({plural(len(files), 'other file')})")
            out.extend((p, p.parent, True) for p in readable)
        else:
            out.append((path, path.parent, False))
    return out


def _within(path: Path, folder: Path) -> bool:
    try:
        path.resolve().relative_to(folder)
        return True
    except ValueError:
        return False


def plan(inputs: Iterable[str], output_dir: str | Path, extension: str,
         recursive: bool = False, any_suffix: bool = False) -> list[Job]:
    """The jobs of a batch: each input to OUTPUT_DIR/<relative path>.<extension>.

    Files of that extension inside OUTPUT_DIR that a folder or a pattern finds are this
    batch's outputs, not its inputs (an OUTPUT_DIR inside the input folder, or the input
    folder itself, would otherwise have each run convert the last one's outputs again).
    """
    ext = "." + extension.lower().lstrip(".")
    outdir = Path(output_dir)
    resolved_outdir = outdir.resolve()
    jobs: list[Job] = []
    claimed: dict[Path, Path] = {}
    seen: set[Path] = set()
    outputs_found = 0
    for source, base, found in expand_inputs(inputs, recursive, any_suffix):
        if found and source.suffix.lower() == ext and _within(source, resolved_outdir):
            outputs_found += 1
            continue
        # (one job for a file named twice; a symlink beside its target is a name of its
        # own, with an output of its own, not a duplicate to drop without a word)
        key = Path(os.path.abspath(source))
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
        if outputs_found:
            raise ParameterError(
                f"no input files: the {outputs_found} {ext} file(s) found in {outdir} are "
                "taken for this batch's own outputs (name a file to convert it anyway)")
        raise ParameterError("no input files")
    return jobs


def up_to_date(job: Job) -> bool:
    """True when the output is a file newer than the input (a folder in its place is not
    an output: the job runs, and says why it cannot write there)."""
    try:
        target = job.target.stat()
        return stat.S_ISREG(target.st_mode) and target.st_mtime_ns > job.source.stat().st_mtime_ns
    except OSError:
        return False


#: the random part of tempfile.mkstemp's names (8 of [a-z0-9_]), which meshgen.fileio
#: uses for every temporary: a name like ".s.v2.tmp.obj" is somebody's file
_RANDOM = re.compile(r"[a-z0-9_]{8}")


class Temporaries:
    """Which names in one folder are the temporary files meshgen.fileio makes for these
    targets (.NAME.XXXX.tmp from atomic_output and write_together, .STEM.XXXX.tmpSUFFIX
    from atomic_path), all targets at once: a batch has thousands."""

    def __init__(self, targets: Iterable[Path]) -> None:
        targets = list(targets)
        # (as fileio names them: a long name's temporary has a cut name and a hash)
        self._names = {temporary_base(t.name, 4) for t in targets}
        self._stems = {(atomic_path_base(t), t.suffix) for t in targets}

    def match(self, name: str) -> bool:
        """True for .NAME.XXXX.tmp and .STEM.XXXX.tmpSUFFIX of one of the targets."""
        if not name.startswith("."):
            return False
        at = name.rfind(".tmp")
        while at > 0:
            base, dot, random = name[1:at].rpartition(".")
            if dot and _RANDOM.fullmatch(random):
                suffix = name[at + 4:]
                if (base in self._names) if not suffix else ((base, suffix) in self._stems):
                    return True
            at = name.rfind(".tmp", 0, at)
        return False


def temporary_names(target: Path) -> Temporaries:
    """The names meshgen.fileio gives the temporary files of `target` (`.match(name)`)."""
    return Temporaries([target])


def _resolved(path: Path) -> Path:
    try:
        return path.resolve()
    except OSError:  # (a symlink loop, say)
        return path.absolute()


def _by_folder(jobs: Iterable[Job]) -> dict[Path, list[Job]]:
    folders: dict[Path, list[Job]] = {}
    for job in jobs:
        folders.setdefault(job.target.parent, []).append(job)
    return folders


def sweep_temporaries(jobs: Iterable[Job]) -> list[Path]:
    """Remove leftover temporary files of these jobs' outputs (a killed worker's); list them."""
    removed: list[Path] = []
    jobs = list(jobs)
    inputs: set[Path] | None = None  # (resolved, when a name first matches)
    for folder, folder_jobs in _by_folder(jobs).items():
        if not folder.is_dir():
            continue
        temporaries = Temporaries(job.target for job in folder_jobs)
        for entry in os.scandir(folder):
            if temporaries.match(entry.name):
                # an input named like a temporary (".s.v2.tmp.obj" in a folder that is
                # its own OUTDIR) is the user's file: never removed
                if inputs is None:
                    inputs = {_resolved(job.source) for job in jobs}
                if _resolved(Path(entry.path)) in inputs:
                    continue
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
    jobs = list(jobs)
    inputs = {_resolved(job.source) for job in jobs}
    for folder, folder_jobs in _by_folder(jobs).items():
        if not folder.is_dir():
            continue
        entries = list(os.scandir(folder))
        temporaries = Temporaries(job.target for job in folder_jobs)
        leftovers += [Path(e.path) for e in entries if temporaries.match(e.name)
                      and _resolved(Path(e.path)) not in inputs]
        for job in folder_jobs:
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


def as_task(task: Task | Options) -> Task:
    """A task; plain convert Options (the batch runner's first interface) mean ConvertTask."""
    return ConvertTask(task) if isinstance(task, Options) else task


def peak_memory() -> int | None:
    """This process's peak resident memory in bytes so far (None where it is not known)."""
    try:
        import resource
    except ImportError:  # (not on Windows)
        return None
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return int(peak) if sys.platform == "darwin" else int(peak) * 1024  # Linux counts KiB


def worker_name() -> str:
    """host:pid of this process, as the manifest records where a job ran."""
    return f"{socket.gethostname()}:{os.getpid()}"


def run_job(job: Job, task: Task | Options, previous: dict | None = None,
            digest: bool = False) -> JobResult:
    """Run one job; every error becomes a failed result with a one-line message.

    With `digest` the input is hashed first (for the manifest), and when `previous` (its
    last manifest line) says it was done with the same contents, settings and outputs
    that are still there, the job is "skipped" without being run again.
    """
    task = as_task(task)
    start = time.perf_counter()
    result = JobResult(job, "failed", worker=worker_name())
    hashing = digest  # (an error now is the input's: for validate, an unreadable input)
    try:
        if digest:
            # (hashing a FIFO would wait for a writer for ever; and an input over what its
            # reader takes, a sparse file of a terabyte say, is refused before it is hashed)
            from meshgen.exporters import registry

            check_regular(job.source, max_bytes=registry.input_limit(job.source))
            result.size, result.sha256 = _manifest.file_digest(job.source)
            if _manifest.reusable(previous, result.size, result.sha256, task.kind,
                                  task.settings(), job.target):
                result.status = "skipped"
                result.outputs = [Path(p) for p in previous["outputs"]]
                result.stamps = previous["stamps"]
                result.validation = previous.get("validation")
                return result
        hashing = False
        job.target.parent.mkdir(parents=True, exist_ok=True)
        with reuse_freed_memory():  # (a Dask worker's allocator returns memory at once)
            performed = task.perform(job.source, job.target)
        # (taken before anything is set: an output gone already fails the job)
        stamps = [_manifest.stamp(p) for p in performed.outputs] if digest else None
        result.status = task.done
        result.outcome, result.outputs = performed.outcome, performed.outputs
        result.validation, result.stamps = performed.validation, stamps
    except (MeshgenError, OSError) as exc:
        unreadable = isinstance(exc, UnreadableInputError) or (
            hashing and task.kind == "validate")
        if unreadable:  # (counted as `meshgen validate FILE` counts it, manifest or none)
            result.validation = UnreadableInputError.counts()
        message = str(exc)
        if isinstance(exc, MeshgenError) and exc.file == str(job.source) and exc.line is None \
                and not unreadable:
            message = exc.message if exc.element is None else f"<{exc.element}>: {exc.message}"
        if isinstance(exc, OSError) and not isinstance(exc, MeshgenError):
            # (a rename's error names the output it was to replace, not the temporary)
            name = exc.filename2 or exc.filename
            message = f"{exc.strerror or exc}" + (f": {name}" if name else "")
        result.error = _one_line(message)
    except MemoryError:  # (this input is too big for the worker's memory: not a bug)
        result.error = "out of memory: the input is too big for the memory a worker may use"
    except Exception as exc:  # a bug or a library's surprise: still one line, still skipped
        result.error = _internal_error(exc)
    finally:
        result.seconds = time.perf_counter() - start
        result.peak_memory = peak_memory()
    return result


def _one_line(text: str) -> str:
    return " ".join(text.split())


def _internal_error(exc: BaseException) -> str:
    """The one-line error of a job that met a bug or a library's surprise."""
    return _one_line(f"internal error: {type(exc).__name__}: {exc}")


def manifest_entry(result: JobResult, task: Task) -> dict:
    """The manifest line of one result (docs/batch.md lists the fields)."""
    status = result.status if result.status in ("failed", "skipped") else "ok"
    return {
        "input": os.path.abspath(result.job.source),
        "size": result.size,
        "sha256": result.sha256,
        "task": task.kind,
        "settings": task.settings(),
        "outputs": [os.path.abspath(p) for p in result.outputs],
        "stamps": result.stamps,
        "status": status,
        "error": result.error,
        "seconds": round(result.seconds, 4),
        "peak_memory": result.peak_memory,
        "validation": result.validation,
        "worker": result.worker,
        "finished": _manifest.now(),
    }


class Engine(Protocol):
    """What runs the jobs of a batch: calls `finish` with each job's result as it ends."""

    def run(self, todo: list[Job], task: Task, previous: dict[Job, dict], digest: bool,
            finish: Progress) -> None: ...


@dataclass(frozen=True)
class LocalEngine:
    """Worker processes on this machine (one: in this process)."""

    workers: int = 1

    def run(self, todo: list[Job], task: Task, previous: dict[Job, dict], digest: bool,
            finish: Progress) -> None:
        """Run every job, in `workers` processes when there is more than one."""
        if self.workers <= 1 or len(todo) <= 1:
            # (for the whole batch, as a worker process does; not for a batch with nothing
            # to do, which then leaves the caller's allocator as it was)
            # A signal interrupts the job at once, but a library may catch the
            # KeyboardInterrupt in a broad `except` and go on (trimesh's OBJ export does):
            # that job then failed for it, and the batch ran on to its end. A signal noted
            # during a job that still returned stops the batch there; the job's result,
            # whatever the interrupt did to it, is not reported (its input is not done).
            with reuse_freed_memory() if todo else contextlib.nullcontext():
                for job in todo:
                    with interrupts_noted():
                        result = run_job(job, task, previous.get(job), digest)
                    finish(result)
        else:
            _run_parallel(todo, task, previous, digest, self.workers, finish)


def run_batch(
    jobs: list[Job],
    task: Task | Options,
    workers: int = 1,
    force: bool = False,
    progress: Progress | None = None,
    manifest: _manifest.Manifest | None = None,
    engine: Engine | None = None,
) -> list[JobResult]:
    """Run the task on every job; results come back in the order of `jobs`.

    `progress` is called as each job ends. Without a manifest, outputs newer than their
    inputs are skipped; with one, inputs whose last manifest line is ok with the same
    contents (SHA-256), settings and existing outputs, and a line is appended for every
    job as it ends. `force` redoes everything. The engine defaults to
    LocalEngine(workers): there a job that crashes its worker process is retried alone,
    then reported failed. KeyboardInterrupt (Ctrl-C, or SIGTERM turned into it by the
    caller) stops the workers, removes their temporary files and raises Interrupted,
    which lists any partial file still left.
    """
    task = as_task(task).check()
    engine = engine or LocalEngine(workers)
    started = time.time() - 1.0  # (a margin for file systems with coarse times)
    report = progress or (lambda result: None)
    results: dict[Job, JobResult] = {}
    previous: dict[Job, dict] = {}
    todo: list[Job] = []

    def finish(result: JobResult) -> None:
        # (a signal waits until the line is written and the caller told: the two agree)
        with signals_held(os_level=False):
            results[result.job] = result
            if manifest is not None:
                manifest.append(manifest_entry(result, task))
            report(result)

    for job in jobs:
        if manifest is not None:
            if not force:
                entry = manifest.previous.get(os.path.abspath(job.source))
                if entry is not None:
                    previous[job] = entry
            todo.append(job)
        elif not force and up_to_date(job):
            finish(JobResult(job, "skipped", outputs=[job.target]))
        else:
            todo.append(job)
    # (the sweeps inside: a signal in the middle of one is an interrupt of the batch too)
    try:
        sweep_temporaries(jobs)
        engine.run(todo, task, previous, manifest is not None, finish)
        sweep_temporaries(jobs)  # (a worker killed on a cluster leaves its temporary behind)
    except KeyboardInterrupt as exc:
        sweep_temporaries(jobs)
        raise Interrupted(partial_outputs(jobs, started),
                          getattr(exc, "exit_code", 130)) from None
    except BaseException:
        sweep_temporaries(jobs)
        raise
    return [results[job] for job in jobs]


def _worker_start(workers: int = 1, index: int = 0) -> None:
    """Worker set-up: the parent handles Ctrl-C; SIGTERM ends a worker at once; bulk steps
    use this worker's share of the CPUs (meshgen.threads), the other workers the rest, and
    worker `index` stays on a CPU of its own where each worker has one.

    Raising KeyboardInterrupt inside a running job is not safe: a library may catch it in
    a broad `except` and carry on with less (trimesh's OBJ export then leaves out the
    normals), writing a complete-looking but degraded file. Killed outright, a worker
    leaves at most a temporary file, which the parent sweeps away.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    threads.pin(index, workers)  # (first: before anything of this worker starts a thread)
    threads.limit(threads.share(workers))


def _context(task: Task) -> multiprocessing.context.BaseContext:
    """How worker processes start: fork starts them in milliseconds and shares what the
    parent imported, but a task that draws with OpenGL gets fresh interpreters (spawn):
    a GPU driver's state does not survive a fork, and a forked worker of a process that
    has rendered before hangs in its first read of the picture."""
    methods = multiprocessing.get_all_start_methods()
    fork = "fork" in methods and not getattr(task, "uses_gl", False)
    return multiprocessing.get_context("fork" if fork else "spawn")


def _stop(processes: list[multiprocessing.process.BaseProcess], grace: float = 5.0) -> None:
    """Terminate the workers (SIGTERM, then SIGKILL after `grace` seconds) and wait for them.

    SIGTERM is sent again every few milliseconds of the grace: a worker forked a moment
    before still has the parent's handler until its set-up runs, and that handler only
    notes the signal (the parent holds signals while the pool runs)."""
    deadline = time.monotonic() + grace
    while time.monotonic() < deadline:
        alive = [process for process in processes if process.is_alive()]
        if not alive:
            break
        for process in alive:
            process.terminate()
        alive[0].join(0.02)
    for process in processes:
        if process.is_alive():
            process.kill()
        process.join()


def preload(task: Task | Options, jobs: Iterable[Job] = ()) -> list[str]:
    """Import, once in the parent, what every worker needs (forked workers then share it):
    the task's modules and those of the formats the jobs read and write, no more (trimesh
    alone takes longer to import than a hundred small conversions). The names imported."""
    import importlib

    from meshgen.exporters import registry

    names = dict.fromkeys(as_task(task).preload())
    by_format = {p.suffix.lower(): p for job in jobs for p in (job.source, job.target)}
    for path in by_format.values():
        try:
            names.update(dict.fromkeys(registry.modules_for(path)))
        except ImportError:
            pass
    imported = []
    for name in names:
        try:
            importlib.import_module(name)
            imported.append(name)
        except ImportError:  # the job itself will report it
            pass
    return imported


def _run_parallel(todo: list[Job], task: Task, previous: dict[Job, dict], digest: bool,
                  workers: int, finish: Progress) -> None:
    if _context(task).get_start_method() == "fork":
        preload(task, todo)
    attempts: dict[Job, int] = {}
    pending = list(todo)
    finished: list[Job] = []

    def counted(result: JobResult) -> None:
        finished.append(result.job)
        finish(result)

    while pending:
        alone = [job for job in pending if attempts.get(job, 0) >= 2]
        together = [job for job in pending if attempts.get(job, 0) < 2]
        broken: list[Job] = []
        unstarted: list[Job] = []
        ended = len(finished)
        for batch, size in ([(together, workers)] if together else []) + [
            ([job], 1) for job in alone
        ]:
            crashed, cut, left = _run_pool(batch, task, previous, digest, size, counted)
            broken.extend(crashed)
            unstarted.extend(left)
            # cut short by a signal: not a try, unless no job ended or broke this round
            # (signals faster than jobs would otherwise restart the same jobs for ever)
            if len(finished) == ended and not broken:
                broken.extend(cut)
            else:
                unstarted.extend(cut)
        if len(finished) == ended and not broken and unstarted:
            # (workers that died before they could be handed a job: a try for the first,
            # so that the rounds end)
            broken.append(unstarted.pop(0))
        pending = unstarted  # (never sent to a worker, or cut short: not a try)
        for job in broken:
            attempts[job] = attempts.get(job, 0) + 1
            if attempts[job] > 2:
                finish(JobResult(job, "failed", error="the worker process crashed "
                                 f"on this file ({attempts[job]} tries)"))
            else:
                pending.append(job)


def _worker_loop(conn: Connection, task: Task, workers: int, index: int,
                 parents: list[Connection]) -> None:
    """A worker process (`index` of `workers`): run each job the parent sends, in order,
    and send back its result, until the parent says stop (None) or is gone.

    `parents` are the parent's ends of this worker's pipe and of the workers started
    before it, which a forked worker holds too: closed at once, so that the parent's
    death is an end of file for every worker, not only for the last one started."""
    for end in parents:
        end.close()
    _worker_start(workers, index)
    # What a job frees is kept for the next ones for the worker's whole life, not only
    # while each job runs: between jobs glibc would hand the freed top of the heap back,
    # and a forked worker faulted about 230 pages a job in again (400 small .3d -> .glb,
    # -j 2: 2.90 / 2.69 s -> 2.77 / 2.50 s; after its first jobs, 1 to 3 faults a job).
    # It holds what its biggest job needed (in blocks under 32 MiB: bigger ones go back
    # at once) until it ends, with the batch.
    with reuse_freed_memory():
        _worker_jobs(conn, task)


def _worker_jobs(conn: Connection, task: Task) -> None:
    """`_worker_loop`'s jobs, until the parent says stop (None) or is gone."""
    while True:
        try:
            message = conn.recv()
        except (EOFError, OSError):
            return  # the parent has gone
        if message is None:
            return
        job, previous, digest = message
        result = run_job(job, task, previous, digest)
        try:
            answer = ForkingPickler.dumps(result)
        except Exception as exc:  # e.g. a result that cannot be pickled
            answer = ForkingPickler.dumps(JobResult(job, "failed", error=_internal_error(exc)))
        try:
            conn.send_bytes(answer)
        except OSError:
            return  # the parent has gone


class _Worker:
    """One worker process of a local pool, its end of their pipe, and the jobs sent to it
    that it has not answered yet, oldest (the one it is running) first."""

    def __init__(self, context: multiprocessing.context.BaseContext, task: Task,
                 workers: int, others: list[_Worker]) -> None:
        self.conn, child = context.Pipe()
        # (a spawned worker is given only what is passed to it; a forked one has them all)
        forked = context.get_start_method() == "fork"
        parents = [worker.conn for worker in others] + [self.conn] if forked else []
        self.process = context.Process(target=_worker_loop,
                                       args=(child, task, workers, len(others), parents))
        try:
            self.process.start()
        except BaseException:
            self.conn.close()
            raise
        finally:
            child.close()
        self.jobs: deque[Job] = deque()
        #: still waited on (not yet seen to end)
        self.open = True

    def send(self, job: Job, message: bytes) -> bool:
        """Hand `job` over (`message`, pickled); False if the worker is gone (its end and
        its process will say so)."""
        try:
            self.conn.send_bytes(message)
        except OSError:  # (a broken pipe: the worker has died)
            return False
        self.jobs.append(job)
        return True

    def answers(self, block: bool) -> tuple[list[JobResult], bool]:
        """The results the worker has sent (waiting for one if `block`), and whether its
        end of the pipe is closed: it has ended, or died."""
        results = []
        while block or self.conn.poll():
            block = False
            try:
                data = self.conn.recv_bytes()
            except (EOFError, OSError):  # (ended, or died, perhaps in the middle of a send)
                return results, True
            job = self.jobs.popleft()
            try:
                results.append(ForkingPickler.loads(data))
            except Exception as exc:  # a result that cannot be unpickled here
                results.append(JobResult(job, "failed", error=_internal_error(exc)))
        return results, False


def _run_pool(batch: list[Job], task: Task, previous: dict[Job, dict], digest: bool,
              workers: int, finish: Progress) -> tuple[list[Job], list[Job], list[Job]]:
    """Run `batch` in one pool of worker processes: (the jobs that were running in a
    worker that died, those cut short by a signal whose handler let the batch go on,
    those not yet handed to it).

    The parent sends each worker its jobs down a pipe of its own, a few at a time and the
    next one as each ends, and waits on every worker's pipe and process at once: one
    thread, one message each way a job, so that the parent takes little of the CPUs
    from the workers, and its work and memory per job stay the same however many inputs
    a batch has. A worker that dies costs a try only to the job it was running: the
    others it had been sent go back to the queue untried, the other workers finish
    theirs, and the pool ends so that the next one (and the tries of the job that died)
    can begin.
    """
    size = min(workers, len(batch))
    context = _context(task)
    waiting = deque(batch)
    broken: list[Job] = []
    pool: list[_Worker] = []
    selector = selectors.DefaultSelector()

    def fill(worker: _Worker, first: bool = False) -> None:
        # (the first jobs are handed over whatever signal came: cut short, they count a
        # try when nothing else happened, so that signals faster than pools still end)
        while (waiting and not broken and (first or not caught)
               and len(worker.jobs) < _IN_FLIGHT_PER_WORKER):
            job = waiting.popleft()
            try:
                message = ForkingPickler.dumps((job, previous.get(job), digest))
            except Exception as exc:
                finish(JobResult(job, "failed", error=_internal_error(exc)))
                continue
            if not worker.send(job, message):
                waiting.appendleft(job)  # (the worker has died: on an earlier job)
                return

    def ended(worker: _Worker, block: bool, dead: bool = False) -> None:
        results, closed = worker.answers(block)
        if closed or dead:
            worker.open = False
            selector.unregister(worker.conn)
            selector.unregister(worker.process.sentinel)
            if worker.jobs:  # (the one it was running; those behind it never began)
                broken.append(worker.jobs.popleft())
                waiting.extendleft(reversed(worker.jobs))
                worker.jobs.clear()
        else:
            fill(worker)
        for result in results:
            finish(result)

    # While the pool runs, SIGINT and SIGTERM are only recorded, and acted on between
    # waits, so that a signal never breaks into the pool's own bookkeeping.
    with signals_held(os_level=False) as caught, selector:
        try:
            for _ in range(size):
                worker = _Worker(context, task, size, pool)
                pool.append(worker)
                selector.register(worker.conn, selectors.EVENT_READ, worker)
                selector.register(worker.process.sentinel, selectors.EVENT_READ, worker)
                fill(worker, first=True)
            checked = time.monotonic()
            while any(worker.jobs for worker in pool) and not caught:
                for key, _ in selector.select(timeout=_POLL_SECONDS):
                    worker = key.data
                    if worker.open:  # (not seen to end this round already)
                        # (its process ended: dead, even if a fork of it holds the pipe)
                        ended(worker, block=key.fileobj is worker.conn,
                              dead=key.fileobj is not worker.conn)
                if time.monotonic() - checked >= _POLL_SECONDS:
                    # a worker gone while a fork of it holds its pipe and its sentinel
                    # open: neither says so, so each is asked now and then
                    checked = time.monotonic()
                    for worker in pool:
                        if worker.open and worker.jobs and not worker.process.is_alive():
                            ended(worker, block=False, dead=True)
            if caught:  # what ended before the signal is reported, not lost
                for worker in pool:
                    if worker.open:
                        for result in worker.answers(block=False)[0]:
                            finish(result)
                _stop([worker.process for worker in pool])
            else:
                for worker in pool:
                    with contextlib.suppress(OSError):
                        worker.conn.send(None)
                deadline = time.monotonic() + 5.0
                for worker in pool:  # (each ends as soon as it reads the None)
                    worker.process.join(max(0.0, deadline - time.monotonic()))
                _stop([worker.process for worker in pool])
        except BaseException:
            _stop([worker.process for worker in pool])
            raise
        finally:
            for worker in pool:
                worker.conn.close()
    # (stopped by a signal whose handler let the batch go on: the jobs cut short are
    # handed to the next pool)
    return broken, [job for worker in pool for job in worker.jobs], list(waiting)
