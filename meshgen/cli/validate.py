"""`meshgen validate FILE...`: check meshes and write one report (JSON, Markdown or HTML)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from meshgen.cli._inputs import SCENE_SUFFIXES, add_scene_options, load_scene
from meshgen.errors import ParameterError
from meshgen.fileio import atomic_output, require_file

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
                   help="html: leave out the pictures of each mesh (rendered headless, with the "
                   "findings drawn where they are)")
    p.add_argument("--interactive", action="store_true",
                   help="html: add a 3D view of each mesh with its findings highlighted "
                   "(orbit, a toggle per finding code, click a finding to frame it); the "
                   "page grows by about 2.2 MB of three.js")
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
    """Read every file, validate them together, write the report; exit 0, 1 (errors) or 2."""
    from meshgen import exporters
    from meshgen.pipeline.convert import plural
    from meshgen.validation import validate_meshes

    if args.tolerance is not None and not args.tolerance > 0:
        raise ParameterError(f"--tolerance must be > 0, got {args.tolerance}")
    paths = [Path(name) for name in args.files]
    for path in paths:
        require_file(path)
    short = len({p.name for p in paths}) == len(paths)
    names, meshes, expects, sources, known, subjects = [], [], [], [], [], []
    for path in paths:
        label = path.name if short else str(path)
        if path.suffix.lower() in SCENE_SUFFIXES:
            from meshgen.validation.scene import checked_known, recorded_expectation, scene_models

            scene = load_scene(path, args)
            for model in scene_models(scene):
                names.append(f"{label}: {model.file}")
                meshes.append(model.mesh)
                expects.append(args.expect or recorded_expectation(model))
                sources.append(str(model.path) if model.path else model.file)
                known.append(checked_known(scene, model))
                subjects.append((scene, model.mesh))
        else:
            names.append(label)
            meshes.append(exporters.read_mesh(path))
            expects.append(args.expect or "closed")
            sources.append(str(path))
            known.append(())
            subjects.append(meshes[-1])
    fmt = _format(args)
    if args.interactive and fmt != "html":
        raise ParameterError(f"--interactive needs an HTML report, not {fmt} "
                             "(use -o REPORT.html or --format html)")
    drawing = fmt == "html" and args.pictures
    report = validate_meshes(
        list(zip(names, meshes)), expects, sources=sources, tolerance=args.tolerance,
        known=known, highlight=drawing or args.interactive,
    )
    if drawing:
        from meshgen.pipeline.report_pictures import add_pictures

        add_pictures(report, subjects)
    if args.interactive:
        from meshgen.pipeline.report_view import add_views

        add_views(report, subjects)
    text = {"json": report.to_json, "md": report.to_markdown, "html": report.to_html}[fmt]()
    if args.output:
        with atomic_output(args.output, "w", encoding="utf-8") as handle:
            handle.write(text)
    else:
        sys.stdout.write(text)
    verdict = "passed" if report.passed(args.strict) else "FAILED"
    where = f" -> {args.output}" if args.output else ""
    print(
        f"meshgen validate: {len(meshes)} mesh{'es' if len(meshes) != 1 else ''} {verdict}: "
        f"{plural(report.errors, 'error')}, {plural(report.warnings, 'warning')}{where}",
        file=sys.stderr,
    )
    return report.exit_code(args.strict)
