"""`meshgen validate FILE...`: check meshes and write one report (JSON, Markdown or HTML), or
with -o OUTDIR one JSON report per input plus a summary over all of them (a batch).

-o names a folder (a batch) when it is an existing folder or ends in a path separator
(`-o reports/`); otherwise it is the one report file, as before.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from meshgen.cli._batch import add_batch_options
from meshgen.cli._inputs import add_scene_options, print_warnings
from meshgen.errors import ParameterError
from meshgen.fileio import atomic_output, signals_held
from meshgen.words import printable

if TYPE_CHECKING:
    from meshgen.pipeline.validate import ValidateOptions

#: report format -> the output suffixes it is chosen by (the first is its own)
REPORT_FORMATS: dict[str, tuple[str, ...]] = {
    "json": (".json",),
    "md": (".md", ".markdown"),
    "html": (".html", ".htm"),
}


def report_format(output: str | None, name: str | None = None) -> str:
    """The format a report is written in: `name` when given (it wins over the suffix, as
    `convert --to` does), else the one `output`'s suffix names, else Markdown (stdout).

    An output whose suffix names no report format (`report.pdf`) is a usage error listing
    the formats, rather than Markdown written under a misleading name.
    """
    if name is not None:
        return name
    if output is None:
        return "md"
    suffix = Path(output).suffix.lower()
    for fmt, suffixes in REPORT_FORMATS.items():
        if suffix in suffixes:
            return fmt
    known = ", ".join(f"{fmt} ({' '.join(suffixes)})" for fmt, suffixes in REPORT_FORMATS.items())
    raise ParameterError(
        f"{suffix or 'a name without a suffix'} is not a report format; the formats are "
        f"{known}, and --format chooses one whatever the suffix (a folder, a name ending "
        "in /, gets a report per file)", file=output)


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `validate` command."""
    p = sub.add_parser(
        "validate",
        help="check meshes: watertight, manifold, oriented, normals, texture coordinates",
        description="Check each mesh FILE (on its welded and its render topology) and write "
        "one report with a section per file. With -o OUTDIR (an existing folder, or a "
        "name ending in /) every FILE (files, quoted globs, folders) "
        "gets its own JSON report in OUTDIR, plus summary.json and summary.html over all "
        "of them, worst files first. Exit status: 0 clean, 1 errors (or warnings with "
        "--strict, or unreadable files), 2 usage errors.",
    )
    p.add_argument("files", nargs="+", metavar="FILE",
                   help="mesh files (any readable format), or scene .xml files: each of a "
                   "scene's distinct meshes gets a section")
    p.add_argument("--format", choices=list(REPORT_FORMATS), default=None,
                   help="report format; given, it wins over the -o suffix (default: from "
                   "the -o suffix, else md)")
    p.add_argument("-o", "--output", metavar="REPORT|OUTDIR/",
                   help="write the report here instead of to standard output; its suffix "
                   "(.json, .md, .html) chooses the format unless --format is given. A "
                   "folder (see above): one report per file and a summary")
    p.add_argument("--strict", action="store_true", help="fail on warnings too")
    p.add_argument("--expect", choices=["closed", "open"], default=None,
                   help="closed: boundary edges are errors (the default for mesh files); "
                   "open: they are notes. A scene's planes and Bezier patches are "
                   "expected open unless this is given")
    add_scene_options(p)
    add_batch_options(p, "validate")
    p.add_argument("--no-pictures", dest="pictures", action="store_false",
                   help="html: leave out the pictures of each mesh (rendered headless, with the "
                   "findings drawn where they are)")
    p.add_argument("--interactive", action="store_true",
                   help="html: add a 3D view of each mesh with its findings highlighted "
                   "(orbit, a toggle per finding code, click a finding to frame it); the "
                   "page grows by about 2.2 MB of three.js")
    p.add_argument("--tolerance", type=float, default=None, metavar="DISTANCE",
                   help="weld distance (default: 1e-6 of each mesh's bounding-box diagonal)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Validate every file into one report and write it; exit 0, 1 (errors) or 2."""
    from meshgen.pipeline.convert import plural
    from meshgen.pipeline.validate import ValidateOptions, validate_files

    options = ValidateOptions(
        expect=args.expect, tolerance=args.tolerance, allow_outside=args.allow_outside,
        generate_missing=args.generate_missing,
    ).check()
    if args.output is not None and is_folder(args.output):
        if args.interactive:
            raise ParameterError("--interactive adds a 3D view to one HTML report, not to a "
                                 "folder of JSON reports")
        return run_batch(args, options)
    fmt = report_format(args.output, args.format)
    if args.interactive and fmt != "html":
        raise ParameterError(f"--interactive needs an HTML report, not {fmt} "
                             "(use -o REPORT.html or --format html)")
    options = dataclasses.replace(options, pictures=fmt == "html" and args.pictures,
                                  interactive=args.interactive)
    report = validate_files(args.files, options)
    print_warnings(report.reader_warnings)
    text = report.to_text(fmt)
    if args.output:
        with atomic_output(args.output, "w", encoding="utf-8") as handle:
            handle.write(text)
    else:
        sys.stdout.write(text)
    unread = [m for m in report.meshes if not m.readable]
    for section in unread:
        print(f"meshgen: error: {printable(section.findings[0].message)}", file=sys.stderr)
    meshes = len(report.meshes) - len(unread)
    verdict = "passed" if report.passed(args.strict) else "FAILED"
    where = f" -> {args.output}" if args.output else ""
    unread_note = f" ({plural(len(unread), 'file')} not read)" if unread else ""
    print(
        f"meshgen validate: {meshes} mesh{'es' if meshes != 1 else ''}{unread_note} {verdict}: "
        f"{plural(report.errors, 'error')}, {plural(report.warnings, 'warning')}{where}",
        file=sys.stderr,
    )
    return report.exit_code(args.strict)


def is_folder(output: str) -> bool:
    """-o names a folder: an existing one, or a name ending in a path separator."""
    return output.endswith(("/", os.sep)) or Path(output).is_dir()


def run_batch(args: argparse.Namespace, options: ValidateOptions) -> int:
    """One JSON report per input into OUTDIR, then the summary (JSON and HTML) over all."""
    from meshgen.cli import _batch
    from meshgen.pipeline.summary import NAMES
    from meshgen.pipeline.tasks import ValidateTask

    if args.format not in (None, "json"):
        raise ParameterError("a batch (-o OUTDIR) writes a JSON report per file and the "
                             "summary as JSON and HTML; leave out --format")
    args.paths, args.output_dir = args.files, args.output
    task = ValidateTask(options)
    jobs = _batch.plan_jobs(args, task, reserved=NAMES)
    results = _batch.run_jobs(args, task, jobs, "validating")
    if isinstance(results, int):
        return results
    # every report is in place: a signal now waits for the summary, as in convert
    with signals_held(os_level=False):
        return _write_batch_summary(args, results)


def _write_batch_summary(args: argparse.Namespace, results: list) -> int:
    from meshgen.cli import _batch
    from meshgen.pipeline.summary import write_summary
    from meshgen.words import plural

    summary, written = write_summary(results, args.output_dir)
    failures = _batch.failures_table(results, "meshgen validate: not validated")
    if failures is not None:
        _batch.console().print(failures)
    for row in summary.codes():
        if row["severity"] in ("error", "warning"):
            print(f"{row['code']} ({row['severity']}): {plural(row['files'], 'file')}")
    print(f"{_batch.counts_line(results, 'validated')}; {summary.with_errors} with errors "
          f"-> {written[1]}")
    return 0 if summary.passed(args.strict) else 1
