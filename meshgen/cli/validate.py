"""`meshgen validate FILE...`: check meshes and write one report (JSON, Markdown or HTML)."""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

from meshgen.cli._inputs import add_scene_options, print_warnings
from meshgen.fileio import atomic_output

FORMATS = {"json": ".json", "md": ".md", "html": ".html"}


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `validate` command."""
    p = sub.add_parser(
        "validate",
        help="check meshes: watertight, manifold, oriented, normals, texture coordinates",
        description="Check each mesh FILE (on its welded and its render topology) and write "
        "one report with a section per file. Exit status: 0 clean, 1 errors (or warnings "
        "with --strict), 2 usage errors.",
    )
    p.add_argument("files", nargs="+", metavar="FILE",
                   help="mesh files (any readable format), or scene .xml files: each of a "
                   "scene's distinct meshes gets a section")
    p.add_argument("--format", choices=sorted(FORMATS), default=None,
                   help="report format (default: from the -o suffix, else md)")
    p.add_argument("-o", "--output", metavar="REPORT",
                   help="write the report here instead of to standard output")
    p.add_argument("--strict", action="store_true", help="fail on warnings too")
    p.add_argument("--expect", choices=["closed", "open"], default=None,
                   help="closed: boundary edges are errors (the default for mesh files); "
                   "open: they are notes. A scene's planes and Bezier patches are "
                   "expected open unless this is given")
    add_scene_options(p)
    p.add_argument("--no-pictures", dest="pictures", action="store_false",
                   help="html: leave out the preview picture of each mesh (rendered headless)")
    p.add_argument("--tolerance", type=float, default=None, metavar="DISTANCE",
                   help="weld distance (default: 1e-6 of each mesh's bounding-box diagonal)")
    p.set_defaults(func=run)


def _format(args: argparse.Namespace) -> str:
    if args.format:
        return args.format
    if args.output:
        suffix = Path(args.output).suffix.lower()
        for name, ext in FORMATS.items():
            if suffix == ext or (name == "md" and suffix == ".markdown"):
                return name
    return "md"


def run(args: argparse.Namespace) -> int:
    """Validate every file into one report and write it; exit 0, 1 (errors) or 2."""
    from meshgen.pipeline.convert import plural
    from meshgen.pipeline.validate import ValidateOptions, validate_files

    options = ValidateOptions(
        expect=args.expect, tolerance=args.tolerance, allow_outside=args.allow_outside,
        generate_missing=args.generate_missing,
    ).check()
    fmt = _format(args)
    options = dataclasses.replace(options, pictures=fmt == "html" and args.pictures)
    report = validate_files(args.files, options)
    print_warnings(report.reader_warnings)
    text = {"json": report.to_json, "md": report.to_markdown, "html": report.to_html}[fmt]()
    if args.output:
        with atomic_output(args.output, "w", encoding="utf-8") as handle:
            handle.write(text)
    else:
        sys.stdout.write(text)
    unread = [m for m in report.meshes if not m.readable]
    for section in unread:
        print(f"meshgen: error: {section.findings[0].message}", file=sys.stderr)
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
