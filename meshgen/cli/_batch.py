"""What convert, validate and render share in batch mode (-o OUTDIR): the options, the
progress bar (on a terminal only), the manifest, the engine, and an interrupt's message.

The batches themselves are meshgen.pipeline.batch's; this module only parses and prints.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import signal
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

from meshgen.errors import MeshgenError, ParameterError

if TYPE_CHECKING:
    from meshgen.pipeline.batch import Job, JobResult
    from meshgen.pipeline.tasks import Task


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised as an interrupt so cleanup runs; exits 143 (128 + SIGTERM), not 130."""

    exit_code = 128 + signal.SIGTERM


@contextlib.contextmanager
def sigterm_as_interrupt() -> Iterator[None]:
    """Turn SIGTERM into KeyboardInterrupt (Terminated) for the block, so that cleanup runs
    (every batch, and a single conversion)."""

    def handler(signum: int, frame: object) -> None:
        raise Terminated

    try:
        previous = signal.signal(signal.SIGTERM, handler)
    except ValueError:  # not the main thread: leave signals alone
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def add_batch_options(parser: argparse.ArgumentParser, noun: str) -> None:
    """-r, -j, --force, --manifest and --scheduler, with the same meaning for every command."""
    group = parser.add_argument_group("batches (-o OUTDIR)")
    group.add_argument("-r", "--recursive", action="store_true",
                       help="descend into sub-folders of folder inputs (and ** in globs)")
    group.add_argument("-j", "--jobs", type=int, default=None, metavar="N",
                       help="local worker processes (default: min(CPUs, 4); not with "
                       "--scheduler, whose workers are the cluster's)")
    group.add_argument("--force", action="store_true",
                       help=f"{noun} again what is up to date (or done, by the manifest)")
    group.add_argument("--manifest", metavar="FILE",
                       help="record each input in FILE (JSON Lines) as it finishes; a re-run "
                       "skips what it records as done with the same contents and outputs")
    group.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                       help="run on this Dask scheduler's workers (default: $MESHGEN_SCHEDULER, "
                       "else local worker processes)")


def plan_jobs(args: argparse.Namespace, task: Task, reserved: tuple[str, ...] = ()) -> list[Job]:
    """The jobs of a batch into args.output_dir, with the options checked first (the
    folder is made by run_jobs, once the manifest is found good)."""
    from meshgen.pipeline import batch
    from meshgen.pipeline.cluster import ENV_VAR, scheduler_address

    if args.jobs is not None and args.jobs < 1:
        raise ParameterError(f"--jobs must be at least 1, got {args.jobs}")
    address = scheduler_address(getattr(args, "scheduler", None))
    if args.jobs is not None and address:
        # (taken and ignored before: the cluster's workers are what it has)
        raise ParameterError(f"-j sets local worker processes, but this batch runs on the "
                             f"Dask scheduler at {address} (--scheduler or ${ENV_VAR}); leave "
                             f"-j out, or run without a scheduler")
    task.check()
    outdir = Path(args.output_dir)
    if outdir.exists() and not outdir.is_dir():
        raise ParameterError(f"{outdir} is not a folder")
    # (with --from, the user says what a pattern's files are, whatever their suffix)
    jobs = batch.plan(args.paths, outdir, task.extension, recursive=args.recursive,
                      any_suffix=bool(getattr(args, "from_format", None)))
    manifest = Path(args.manifest).resolve() if getattr(args, "manifest", None) else None
    if manifest is not None and manifest in {(outdir / name).resolve() for name in reserved}:
        raise ParameterError(f"--manifest {args.manifest} is a file this batch writes "
                             f"({manifest.name}); keep it elsewhere")
    for job in jobs:
        if job.target.parent == outdir and job.target.name in reserved:
            raise ParameterError(f"{job.source} would be written to {job.target}, which the "
                                 "batch keeps for itself")
        # (appended to as each job ends, the manifest would be overwritten by an output,
        # or would write its lines into an input)
        if manifest is not None and manifest in (job.target.resolve(), job.source.resolve()):
            role = "an output" if manifest == job.target.resolve() else "an input"
            raise ParameterError(f"--manifest {args.manifest} is {role} of this batch "
                                 f"({job.source} -> {job.target}); keep it elsewhere")
    return jobs


def run_jobs(args: argparse.Namespace, task: Task, jobs: list[Job], verb: str) -> (
    list[JobResult] | int
):
    """Run the batch with a progress bar on a terminal; the results, or the exit code of an
    interrupted run (its message printed)."""
    from meshgen.pipeline import batch
    from meshgen.pipeline.cluster import DaskEngine, scheduler_address
    from meshgen.pipeline.manifest import Manifest

    address = scheduler_address(args.scheduler)
    engine = DaskEngine(address) if address else None
    manifest = Manifest(args.manifest) if args.manifest else None
    done: list[JobResult] = []
    progress: Any = None
    task_id: Any = None
    if sys.stdout.isatty():
        from rich.markup import escape
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeElapsedColumn

        from meshgen.words import printable

        progress = Progress("[progress.description]{task.description}", BarColumn(),
                            MofNCompleteColumn(), TimeElapsedColumn(), console=console(),
                            transient=True)

    def step(result: JobResult) -> None:
        nonlocal task_id
        done.append(result)
        if progress is None:
            return
        if task_id is None:
            # started on the first result, after the worker processes were forked: the
            # display's refresh thread must not exist when they are
            progress.start()
            task_id = progress.add_task(verb, total=len(jobs))
        # (the description column reads markup: a name's brackets are escaped)
        progress.update(task_id, completed=len(done),
                        description=escape(printable(result.job.source.name)))

    try:
        if manifest is not None:
            manifest.__enter__()
        try:
            Path(args.output_dir).mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise MeshgenError(f"cannot make the output folder ({exc.strerror})",
                               file=args.output_dir) from None
        with sigterm_as_interrupt():  # (SIGTERM stops a batch as Ctrl-C does, 143)
            workers = args.jobs if args.jobs is not None else min(os.cpu_count() or 1, 4)
            return batch.run_batch(jobs, task, workers=workers, force=args.force,
                                   progress=step, manifest=manifest, engine=engine)
    except KeyboardInterrupt as exc:
        if progress is not None:
            progress.stop()
        # (every input that ended counts, failed ones too: each has its manifest line)
        failed = sum(1 for r in done if r.status == "failed")
        failures = f" ({failed} failed)" if failed else ""
        leftovers = exc.leftovers if isinstance(exc, batch.Interrupted) else None
        if leftovers == []:
            state = "no partial outputs were left"
        elif leftovers:
            shown = ", ".join(str(p) for p in leftovers[:5])
            more = f" and {len(leftovers) - 5} more" if len(leftovers) > 5 else ""
            state = f"partial outputs were left ({shown}{more}); remove them"
        else:
            state = "check the output folder for partial outputs"
        print(f"meshgen: interrupted after {len(done)} of {len(jobs)} files{failures}; "
              f"{state}, run the same command again to finish", file=sys.stderr)
        return getattr(exc, "exit_code", 130)
    finally:
        if progress is not None:
            progress.stop()
        if manifest is not None:
            manifest.close()


def console() -> Any:
    """stdout's rich Console, for tables: a terminal's own width; a pipe or a log gets
    unwrapped lines. (Lines of text are printed as they are, without it: importing rich
    and drawing the first line takes a tenth of a second, a batch's whole summary when
    there is no table.)"""
    from rich.console import Console

    return Console() if sys.stdout.isatty() else Console(width=250)


def plain_text(text: str) -> Any:
    """`text` for a rich table cell or description, shown as it is: rich would read file
    names and error messages ("in[/x].3d", a token quoted from a hostile file) as markup,
    drop what looks like a style, and refuse a closing tag that opens nothing; and its
    control characters escaped (meshgen.words.printable)."""
    from rich.text import Text

    from meshgen.words import printable

    return Text(printable(text))


def failures_table(results: list[JobResult], title: str) -> Any:
    """A rich Table of the failed inputs and why (None when nothing failed)."""
    failed = [r for r in results if r.status == "failed"]
    if not failed:
        return None
    from rich.table import Table

    table = Table(title=title, title_justify="left")
    table.add_column("file", overflow="fold")
    table.add_column("error", overflow="fold")
    for r in failed:
        table.add_row(plain_text(str(r.job.source)), plain_text(r.error or ""))
    return table


def counts_line(results: list[JobResult], done: str) -> str:
    """'N <done>, N up to date, N failed'."""
    made = sum(1 for r in results if r.status not in ("skipped", "failed"))
    skipped = sum(1 for r in results if r.status == "skipped")
    failed = sum(1 for r in results if r.status == "failed")
    return f"{made} {done}, {skipped} up to date, {failed} failed"
