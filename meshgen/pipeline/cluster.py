"""Batches on a Dask cluster: the same jobs, submitted to a running `distributed` scheduler.

The workers must have meshgen installed and see the same file system as this process:
a job is two absolute paths and the task's settings, so this process (the client) never
reads a mesh; each worker reads its input, writes its outputs (atomically) and sends back
a JobResult. The client writes the manifest and reports progress as results arrive.

Jobs travel in chunks, one Dask task each (DaskEngine). A worker that dies mid-task does
not lose it: the scheduler runs it again on another worker, up to its
`distributed.scheduler.allowed-failures` limit (3 by default); a chunk that fails is
split and its jobs are run one at a time, and a job alone that still kills its workers
is recorded failed (KilledWorker). `distributed` is imported here only, when a
scheduler address is given.
"""

from __future__ import annotations

import contextlib
import os
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from meshgen import threads
from meshgen.errors import MeshgenError, ParameterError
from meshgen.pipeline.batch import Job, JobResult, Progress, run_job
from meshgen.pipeline.tasks import Task

#: the environment variable that names the scheduler when --scheduler is not given
ENV_VAR = "MESHGEN_SCHEDULER"


def scheduler_address(given: str | None) -> str | None:
    """The scheduler to use: `given`, else $MESHGEN_SCHEDULER, else None (run locally)."""
    address = given if given is not None else os.environ.get(ENV_VAR) or None
    if address is not None and "://" not in address:
        raise ParameterError(f"a scheduler address looks like tcp://HOST:PORT, got {address!r}")
    return address


def _absolute(job: Job) -> Job:
    return Job(Path(os.path.abspath(job.source)), Path(os.path.abspath(job.target)))


def _cancelled() -> bool:
    """True when the client has cancelled the Dask task this thread is running (its state
    on this worker is then "cancelled"; a running task cannot be stopped from outside)."""
    try:
        from distributed import get_worker

        worker = get_worker()
        task = worker.state.tasks.get(worker.get_current_task())
    except (ImportError, ValueError, KeyError, AttributeError):
        return False
    return task is not None and task.state == "cancelled"


#: the most workers a cluster may have for cpu_places to place them: the places travel
#: with every chunk (about 45 bytes a worker)
PLACES_MAX = 64


def cpu_places(nthreads: dict[str, int]) -> dict[str, tuple[int, int]]:
    """Where each worker of a host whose workers all run one thread stands among them:
    {address: (index, how many)}, from the cluster's {address: threads}. A job run by
    such a worker keeps its thread on a CPU of its own when its host has a CPU for each
    (meshgen.threads.thread_pinned), as the local engine's workers do; the workers of
    other hosts, and of clusters of more than PLACES_MAX workers, are left to the
    system."""
    from distributed.comm import get_address_host

    if len(nthreads) > PLACES_MAX:
        return {}
    hosts: dict[str, list[str]] = {}
    for address in nthreads:
        try:
            host = get_address_host(address)
        except Exception:  # a scheme this client has no backend for (ucx, inproc...):
            return {}  # where that worker runs is unknown, so every worker is left alone
        hosts.setdefault(host, []).append(address)
    places = {}
    for addresses in hosts.values():
        if all(nthreads[address] == 1 for address in addresses):
            for index, address in enumerate(sorted(addresses)):
                places[address] = (index, len(addresses))
    return places


def _place(places: dict[str, tuple[int, int]]) -> tuple[int, int] | None:
    """This worker's entry in `places` (cpu_places), if it has one."""
    try:
        from distributed import get_worker

        return places.get(get_worker().address)
    except (ImportError, ValueError, AttributeError):
        return None


def _remote(jobs: list[Job], previous: list[dict | None], *, task: Task,
            digest: bool, places: dict[str, tuple[int, int]] | None = None) -> list[JobResult]:
    """What a worker runs for one chunk of jobs (a module-level function: workers import it).

    A Dask worker runs as many chunks at once as it has threads, and a cluster is sized by
    its workers and their threads: each job's bulk steps keep to one thread (and the
    worker's own limit is given back after the chunk). A chunk that the client cancels
    (Ctrl-C) stops before its next job.
    """
    before = threads.current_limit()
    threads.limit(1)
    place = _place(places or {})
    try:
        with threads.thread_pinned(*place) if place else contextlib.nullcontext():
            results = []
            for job, last in zip(jobs, previous):
                if _cancelled():
                    break
                results.append(run_job(job, task, last, digest))
        return results
    finally:
        threads.limit(before)


#: how often a job run alone may be found among the tasks of workers that died before it is
#: failed: the scheduler counts a death against every task the worker held (jobs run
#: alone are run one at a time, but a chunk may share the worker)
ALONE_TRIES = 2

#: a chunk is at most this many jobs; automatic chunks give each worker thread about
#: CHUNKS_PER_THREAD of them, so that the last ones finish close together
MAX_CHUNK = 32
CHUNKS_PER_THREAD = 8


def chunk_size(jobs: int, threads_on_cluster: int) -> int:
    """Jobs per Dask task for a batch of `jobs` on a cluster of that many worker threads:
    one task per job would cost the scheduler, the client and the workers several
    milliseconds each, as much as converting a small mesh."""
    share = jobs // (max(1, threads_on_cluster) * CHUNKS_PER_THREAD)
    return max(1, min(MAX_CHUNK, share))


@dataclass(frozen=True)
class DaskEngine:
    """Run a batch's jobs on the Dask scheduler at `address` (tcp://HOST:PORT).

    Jobs go out in chunks of `chunk` (None: chunk_size() for the cluster's threads), one
    Dask task each. At most `window` jobs are submitted at a time (more as results come
    back), so the client's and the scheduler's memory do not grow with the library.
    `retries` is dask's: how often a task whose function raised is run again (run_job
    turns every error into a failed result, so this covers failures around it). A dead
    worker is the scheduler's allowed-failures. A chunk of several jobs that fails
    (KilledWorker once they are used up, or any other error) is split: its jobs become
    suspects, run alone and one at a time (as the local engine runs a crashing job
    alone), and a suspect is failed after ALONE_TRIES verdicts of KilledWorker, so that
    only the job that kills its workers is failed.
    """

    address: str
    window: int = 1000
    retries: int = 1
    timeout: float = 30.0
    chunk: int | None = None

    def __post_init__(self) -> None:
        if self.chunk is not None and self.chunk < 1:
            raise ParameterError(f"a chunk is at least one job, got {self.chunk}")
        if self.window < 1:
            raise ParameterError(f"the window is at least one job, got {self.window}")

    def connect(self) -> Any:
        """A distributed.Client for the scheduler, or a MeshgenError saying why not."""
        try:
            from distributed import Client
        except ImportError:
            raise MeshgenError("--scheduler needs the package distributed "
                               "(pip install 'meshgen[cluster]')") from None
        try:
            return Client(self.address, timeout=self.timeout, set_as_default=False)
        except (OSError, TimeoutError) as exc:
            raise MeshgenError(f"cannot reach the Dask scheduler at {self.address}: "
                               f"{' '.join(str(exc).split())}") from None

    def run(self, todo: list[Job], task: Task, previous: dict[Job, dict], digest: bool,
            finish: Progress) -> None:
        """Submit every job, collect each result as it ends and pass it to `finish`.

        Chunks go to the scheduler a window at a time (one message per window, not per
        job), then another half window whenever half of it has come back. On an
        interrupt the chunks not yet back are cancelled: those not started do not start,
        and a running one stops before its next job.
        """
        if not todo:
            return
        from distributed import as_completed
        from distributed.scheduler import KilledWorker

        client = self.connect()
        token = uuid.uuid4().hex[:12]
        owners: dict[str, list[Job]] = {}
        live: dict[str, Any] = {}  # submitted, not yet back
        in_flight = 0  # jobs in the live chunks
        sent = 0  # tasks submitted (their keys count them)
        suspect: str | None = None  # the key of the suspect out, if one is
        strikes: dict[Job, int] = {}  # a suspect's verdicts of KilledWorker
        suspects: list[Job] = []  # run alone, one at a time, in this order
        window = self.window
        try:
            nthreads = client.nthreads()
            size = self.chunk or chunk_size(len(todo), sum(nthreads.values()))
            places = cpu_places(nthreads)
            waiting = [todo[i : i + size] for i in range(0, len(todo), size)]
            waiting.reverse()  # (popped from the end: in the order of todo)
            running = as_completed(loop=client.loop, with_results=True, raise_errors=False)

            def send(chunks: list[list[Job]]) -> list[str]:
                nonlocal in_flight, sent
                keys = [f"meshgen-{task.kind}-{token}-{sent + i}" for i in range(len(chunks))]
                sent += len(chunks)
                futures = client.map(
                    _remote, [[_absolute(job) for job in c] for c in chunks],
                    [[previous.get(job) for job in c] for c in chunks], key=keys,
                    pure=False, retries=self.retries, task=task, digest=digest,
                    places=places or None)
                for jobs, future in zip(chunks, futures):
                    owners[future.key] = jobs
                    live[future.key] = future
                    in_flight += len(jobs)
                running.update(futures)
                return [future.key for future in futures]

            def submit() -> None:
                nonlocal suspect
                if suspect is None and suspects:
                    suspect = send([[suspects.pop(0)]])[0]
                if in_flight > window // 2:
                    return
                chunks: list[list[Job]] = []
                room = window - in_flight
                while waiting and room > 0:
                    chunks.append(waiting.pop())
                    room -= len(chunks[-1])
                if chunks:
                    send(chunks)

            submit()
            for future, value in running:
                jobs = owners.pop(future.key)
                live.pop(future.key, None)
                in_flight -= len(jobs)
                if future.key == suspect:
                    suspect = None
                future.release()
                if isinstance(value, list):  # the results (whatever the future's state now)
                    for job, result in zip(jobs, value):
                        result.job = job
                        _as_given(result)
                        finish(result)
                    suspects.extend(jobs[len(value):])  # (a chunk stopped as if cancelled)
                else:  # (value is the exception's type, value and traceback)
                    exc = value[1] if isinstance(value, tuple) else value
                    if len(jobs) > 1:
                        suspects.extend(jobs)
                    elif isinstance(exc, KilledWorker):
                        strikes[jobs[0]] = strikes.get(jobs[0], 0) + 1
                        if strikes[jobs[0]] < ALONE_TRIES:
                            suspects.append(jobs[0])
                        else:
                            finish(JobResult(jobs[0], "failed", error=_failure(exc)))
                    else:
                        finish(JobResult(jobs[0], "failed", error=_failure(exc)))
                submit()
        finally:
            try:
                if live:  # interrupted: not started, not to start; running, to stop
                    client.cancel(list(live.values()))
            finally:
                client.close()


def _as_given(result: JobResult) -> None:
    """An error that begins with the input's absolute path (as the worker was given it)
    begins with the path as the user gave it, as the local engine's errors do."""
    given = str(result.job.source)
    absolute = os.path.abspath(given)
    if result.error and given != absolute and result.error.startswith(absolute):
        result.error = given + result.error[len(absolute):]


def _failure(exc: BaseException) -> str:
    """The manifest's error for a job whose Dask task failed."""
    from distributed.scheduler import KilledWorker

    if isinstance(exc, KilledWorker):
        return ("the Dask workers running it died, too often to try again "
                f"({type(exc).__name__})")
    return " ".join(f"on the cluster: {type(exc).__name__}: {exc}".split())
