"""`meshgen convert`: one file IN to OUT, or many inputs into a folder (-o), with mesh operations
(--weld, --recompute-normals, --unwrap, --repair, --scale, --up-axis); formats by extension.

The arguments and what is printed (progress bar, tables, warnings); the conversions and
batches themselves are meshgen.pipeline's.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from meshgen.cli._batch import add_batch_options, sigterm_as_interrupt
from meshgen.cli._inputs import add_scene_options, print_warnings
from meshgen.errors import ParameterError, group_warnings
from meshgen.words import plural, printable

if TYPE_CHECKING:  # imported lazily at run time: keeps `meshgen --help` quick
    from rich.table import Table

    from meshgen.pipeline.batch import JobResult
    from meshgen.pipeline.convert import Options, Outcome


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `convert` command."""
    p = sub.add_parser(
        "convert",
        help="convert meshes and scenes between formats, one file or a batch",
        description="Convert IN to OUT, formats chosen by extension (--from/--to override). "
        "A scene .xml converts to a scene format (glTF, USD), to a folder of .3d files plus "
        "the scene XML (OUT a folder, --to 3d), or flattened into one mesh. With -o OUTDIR "
        "every IN (files, quoted glob patterns, folders) is converted into OUTDIR with the "
        "extension --to, in parallel; outputs newer than their inputs are skipped.",
    )
    p.add_argument("paths", nargs="+", metavar="IN",
                   help="input file(s); without -o the last one is the output OUT")
    p.add_argument("-o", "--output-dir", metavar="OUTDIR",
                   help="batch mode: convert every IN into this folder")
    p.add_argument("--from", dest="from_format", metavar="FORMAT", help="input format")
    p.add_argument("--to", dest="to_format", metavar="FORMAT",
                   help="output format (the extension of batch outputs)")
    ops = p.add_argument_group("mesh operations (applied in this order)")
    ops.add_argument("--repair", action="store_true",
                     help="remove degenerate and duplicate triangles, fix winding and "
                     "inside-out shells, close small holes; prints validation before/after")
    ops.add_argument("--max-hole-edges", type=int, default=30, metavar="N",
                     help="--repair closes holes of at most N edges (default 30)")
    ops.add_argument("--scale", type=float, metavar="S", help="scale uniformly by S")
    ops.add_argument("--up-axis", choices=("y", "z"),
                     help="make this axis up: y turns a Z-up input Y-up (-90 degrees about X), "
                     "z turns a Y-up input Z-up")
    ops.add_argument("--recompute-normals", dest="normals", nargs="?", const="smooth",
                     choices=("smooth", "flat"),
                     help="new normals: smooth (default; see --angle) or flat")
    ops.add_argument("--angle", type=float, metavar="DEG",
                     help="smooth normals: split vertices at edges whose faces differ by more "
                     "than DEG degrees")
    ops.add_argument("--unwrap", nargs="?", const="auto", choices=("auto", "force"),
                     help="xatlas texture coordinates for meshes without uvs (force: for all)")
    ops.add_argument("--weld", action="store_true",
                     help="merge vertices whose position, normal and uv agree")
    ops.add_argument("--weld-tolerance", type=float, metavar="D",
                     help="--weld position tolerance (default 1e-6 of the bounding box diagonal)")
    out = p.add_argument_group("glTF output")
    out.add_argument("--draco", action="store_true",
                     help="compress the geometry with Draco (KHR_draco_mesh_compression); "
                     "positions, normals and uvs are quantized")
    for name, what, default in (("position", "position coordinate", 14),
                                ("normal", "normal (octahedral)", 10),
                                ("uv", "texture coordinate", 12)):
        out.add_argument(f"--draco-{name}-bits", type=int, metavar="BITS",
                         help=f"--draco: bits per {what} (1 to 30, default {default})")
    anim = p.add_argument_group("scene animation (glTF and USD outputs)")
    anim.add_argument("--animation", choices=("sampled", "cubic"),
                      help="glTF keys: sampled (default) LINEAR keys every importer plays "
                      "within --tolerance, Blender too; cubic: exact CUBICSPLINE paths, for "
                      "engines that follow the glTF spline")
    anim.add_argument("--tolerance", type=float, metavar="F",
                      help="how far any vertex may stray from meshgen's animation, as a "
                      "fraction of the scene's bounding-box diagonal at t = 0 (default 1e-4)")
    anim.add_argument("--duration", type=float, metavar="SECONDS",
                      help="length of the exported clip (default: one loop, the longest period)")
    add_scene_options(p)
    add_batch_options(p, "convert")
    p.set_defaults(func=run)


def options_from(args: argparse.Namespace) -> Options:
    """The conversion Options the arguments ask for (checked)."""
    from meshgen.pipeline.convert import Options

    return Options(
        from_format=args.from_format,
        to_format=args.to_format,
        repair=args.repair,
        max_hole_edges=args.max_hole_edges,
        scale=args.scale,
        up_axis=args.up_axis,
        normals=args.normals,
        angle=args.angle,
        unwrap=args.unwrap,
        weld=args.weld,
        weld_tolerance=args.weld_tolerance,
        allow_outside=args.allow_outside,
        generate_missing=args.generate_missing,
        draco=args.draco,
        draco_position_bits=args.draco_position_bits,
        draco_normal_bits=args.draco_normal_bits,
        draco_uv_bits=args.draco_uv_bits,
        animation=args.animation,
        tolerance=args.tolerance,
        duration=args.duration,
    ).check()


def run(args: argparse.Namespace) -> int:
    """Convert one file, or a batch with -o."""
    options = options_from(args)
    with sigterm_as_interrupt():
        if args.output_dir is not None:
            return run_batch(args, options)
        if len(args.paths) == 1:
            raise ParameterError("convert needs IN and OUT (or -o OUTDIR for a batch)")
        if len(args.paths) > 2:
            raise ParameterError("several inputs need -o OUTDIR (and --to EXT)")
        return run_single(Path(args.paths[0]), args.paths[1], options)


def _is_folder(name: str) -> bool:
    return name.endswith(("/", os.sep)) or Path(name).is_dir()


def run_single(source: Path, output: str, options: Options) -> int:
    """IN to OUT; OUT may be a folder (the file keeps its name, with --to's extension)."""
    from meshgen.pipeline.convert import convert_file, is_scene_input

    target = Path(output)
    to_3d = (options.to_format or "").lower().lstrip(".") == "3d"
    scene_folder = is_scene_input(source, options) and to_3d and not target.suffix
    if _is_folder(output) or scene_folder:
        if options.to_format is None:
            raise ParameterError("an output folder needs --to FORMAT")
        if is_scene_input(source, options) and options.to_format.lower().lstrip(".") == "3d":
            from meshgen.pipeline.convert import convert_scene_to_folder

            outcome = convert_scene_to_folder(source, target, options)
            _print_outcome(outcome)
            return 0
        target.mkdir(parents=True, exist_ok=True)
        target = target / (source.stem + "." + options.to_format.lower().lstrip("."))
    outcome = convert_file(source, target, options)
    _print_outcome(outcome)
    return 0


def _print_outcome(outcome: Outcome) -> None:
    print_warnings(outcome.warnings)
    if outcome.reports:
        from rich.console import Console

        Console().print(validation_table(outcome.reports))
    for note in outcome.notes:
        print(printable(note))
    written = printable(", ".join(str(p) for p in outcome.written))
    print(f"wrote {written} ({outcome.vertices:,} vertices, {outcome.triangles:,} triangles)")


def run_batch(args: argparse.Namespace, options: Options) -> int:
    """Every input into OUTDIR, in parallel, with a progress bar and a summary table."""
    from meshgen.cli import _batch
    from meshgen.fileio import signals_held
    from meshgen.pipeline.tasks import ConvertTask

    if not args.to_format:
        raise ParameterError("a batch (-o OUTDIR) needs --to EXT for its outputs")
    from meshgen.exporters import registry
    registry.check_format(args.to_format)  # an unknown --to is a usage error
    task = ConvertTask(options)
    jobs = _batch.plan_jobs(args, task)
    results = _batch.run_jobs(args, task, jobs, "converting")
    if isinstance(results, int):
        return results
    # every output is in place: a SIGTERM now waits for the summary (raised in the middle
    # of it, inside an import's callback say, Python would print it as ignored and go on)
    with signals_held(os_level=False):
        return _print_batch_summary(args, results)


def _print_batch_summary(args: argparse.Namespace, results: list[JobResult]) -> int:
    from meshgen.cli import _batch

    shown = listed(results)
    if shown:
        _batch.console().print(summary_table(shown))
    if len(shown) < len(results):
        more = len(results) - len(shown)
        noun = "other file" if shown else "file"
        where = (f"{args.manifest} records each one" if args.manifest
                 else "--manifest FILE would record each one")
        print(f"{plural(more, noun)} converted or up to date without notes, not listed "
              f"(over {TABLE_FILES} files; {where})")
    _print_batch_warnings(results)
    print(_batch.counts_line(results, "converted"))
    return 1 if any(r.status == "failed" for r in results) else 0


def validation_table(reports: list) -> Table:
    """Findings before and after --repair side by side: one row per code, one column per report."""
    from rich.table import Table

    table = Table(title="validation", title_justify="left")
    table.add_column("finding")
    table.add_column("severity")
    codes: dict[str, str] = {}
    for report in reports:
        table.add_column(f"{report.label} ({report.expect})", justify="right")
        for code, severity, _ in report.findings:
            codes.setdefault(code, severity)
    for code, severity in codes.items():
        table.add_row(code, severity, *[str(r.count(code)) for r in reports])
    table.add_row("[bold]errors[/bold]", "", *[str(r.errors) for r in reports])
    table.add_row("[bold]warnings[/bold]", "", *[str(r.warnings) for r in reports])
    return table


#: a batch of more files than this lists only the ones that failed or carry notes
TABLE_FILES = 50


def listed(results: list[JobResult], limit: int = TABLE_FILES) -> list[JobResult]:
    """The results the summary table shows: all of them when there are at most `limit`;
    beyond, those that failed or carry notes (a table of a whole library would take longer
    to print than the conversions, and the manifest records every file)."""
    if len(results) <= limit:
        return results
    return [r for r in results
            if r.status == "failed" or (r.outcome is not None and _notes(r.outcome))]


def summary_table(results: list[JobResult]) -> Table:
    """The rich Table printed after a batch: file, result, vertices, triangles, time."""
    from rich.table import Table
    from rich.text import Text

    from meshgen.cli._batch import plain_text
    from meshgen.words import printable

    table = Table(title="meshgen convert", title_justify="left")
    table.add_column("file", overflow="fold")
    table.add_column("result", overflow="fold")
    table.add_column("vertices", justify="right")
    table.add_column("triangles", justify="right")
    table.add_column("time", justify="right")
    with_notes = any(r.outcome is not None and _notes(r.outcome) for r in results)
    if with_notes:
        table.add_column("notes", overflow="fold")
    for r in results:
        if r.status == "failed":
            result = Text.assemble(("failed", "red"), f": {printable(r.error or '')}")
        elif r.status == "skipped":
            result = Text("up to date")
        else:
            result = Text("converted", "green")
        vertices = f"{r.outcome.vertices:,}" if r.outcome else ""
        triangles = f"{r.outcome.triangles:,}" if r.outcome else ""
        seconds = f"{r.seconds:.2f} s" if r.status != "skipped" else ""
        # (names, errors and notes as they are, not read as markup: _batch.plain_text)
        row = [plain_text(str(r.job.source)), result, vertices, triangles, seconds]
        if with_notes:
            row.append(plain_text("; ".join(_notes(r.outcome)) if r.outcome else ""))
        table.add_row(*row)
    return table


def _notes(outcome: Outcome) -> list[str]:
    """The op notes of one file, with the validation errors before -> after a repair."""
    notes = list(outcome.notes)
    reports = outcome.reports
    for before, after in zip(reports[::2], reports[1::2]):
        notes.append(f"validation errors {before.errors} -> {after.errors}, "
                     f"warnings {before.warnings} -> {after.warnings}")
    return notes


def _print_batch_warnings(results: list[JobResult]) -> None:
    counts: dict[str, int] = {}
    for r in results:
        if r.outcome is not None:
            for warning in dict.fromkeys(group_warnings(r.outcome.warnings)):
                counts[warning] = counts.get(warning, 0) + 1
    for warning, count in counts.items():
        files = "1 file" if count == 1 else f"{count} files"
        print(f"meshgen: warning: {warning} ({files})", file=sys.stderr)
