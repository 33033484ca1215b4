"""Batches on a Dask cluster: the same jobs, submitted to a running `distributed` scheduler.

The workers must have meshgen installed and see the same file system as this process:
a job is two absolute paths and the task's settings, so this process (the client) never
reads a mesh; each worker reads its input, writes its outputs (atomically) and sends back
a JobResult. The client writes the manifest and reports progress as results arrive.

A worker that dies mid-task does not lose it: the scheduler runs it again on another
worker, up to its `distributed.scheduler.allowed-failures` limit (3 by default), after
which the job is recorded failed (KilledWorker). `distributed` is imported here only,
when a scheduler address is given.
"""

from __future__ import annotations

import os
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Any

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


def _remote(job: Job, task: Task, previous: dict | None, digest: bool) -> JobResult:
    """What a worker runs for one job (a module-level function: workers import it)."""
    return run_job(job, task, previous, digest)


@dataclass(frozen=True)
class DaskEngine:
    """Run a batch's jobs on the Dask scheduler at `address` (tcp://HOST:PORT).

    At most `window` jobs are submitted at a time (more as results come back), so the
    client's and the scheduler's memory do not grow with the library. `retries` is
    dask's: how often a job whose function raised is run again (run_job turns every
    error into a failed result, so this covers failures around it, such as a result
    that did not arrive); a dead worker is the scheduler's allowed-failures.
    """

    address: str
    window: int = 1000
    retries: int = 1
    timeout: float = 30.0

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
        """Submit every job, collect each result as it ends and pass it to `finish`."""
        if not todo:
            return
        from distributed import as_completed
        from distributed.scheduler import KilledWorker

        client = self.connect()
        token = uuid.uuid4().hex[:12]
        owners: dict[str, Job] = {}
        live: dict[str, Any] = {}  # submitted, not yet back
        queue = iter(enumerate(todo))
        running = as_completed(loop=client.loop)

        def submit_next() -> None:
            index, job = next(queue, (None, None))
            if job is None:
                return
            future = client.submit(_remote, _absolute(job), task, previous.get(job), digest,
                                   key=f"meshgen-{task.kind}-{token}-{index}", pure=False,
                                   retries=self.retries)
            owners[future.key] = job
            live[future.key] = future
            running.add(future)

        try:
            for _ in range(self.window):
                submit_next()
            for future in running:
                job = owners.pop(future.key)
                live.pop(future.key, None)
                try:
                    result = future.result()
                    result.job = job
                except KilledWorker as exc:
                    result = JobResult(job, "failed", error="the Dask workers running it "
                                       f"died, too often to try again ({type(exc).__name__})")
                except Exception as exc:  # raised on the worker: meshgen missing there, ...
                    result = JobResult(job, "failed", error=" ".join(
                        f"on the cluster: {type(exc).__name__}: {exc}".split()))
                future.release()
                finish(result)
                submit_next()
        finally:
            try:
                if live:  # interrupted: what has not started does not start
                    client.cancel(list(live.values()))
            finally:
                client.close()
