"""`meshgen generate PRIMITIVE ARGS... OUT`, and the course form `meshgen sphere 1 10 10 out.3d`."""

from __future__ import annotations

import argparse
from pathlib import Path

from meshgen import shapes
from meshgen.course import PRIMITIVES, mesh_from_course_args
from meshgen.errors import ParameterError


def register(sub: argparse._SubParsersAction) -> None:
    """Add `generate` and one course-form command per primitive."""
    lines = "\n".join(f"  {name:<9} {usage:<42} {text}" for name, (usage, text) in
                      PRIMITIVES.items())
    p = sub.add_parser(
        "generate",
        help="generate a primitive mesh into a file",
        description="Generate a primitive; the output format follows OUT's extension.\n\n"
        f"primitives and their arguments:\n{lines}",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("primitive", choices=list(PRIMITIVES), metavar="PRIMITIVE")
    _add_common(p)
    for name, (usage, text) in PRIMITIVES.items():
        q = sub.add_parser(
            name,
            help=f"course form: meshgen {name} {usage} OUT",
            description=f"meshgen {name} {usage} OUT: {text}. The course's form of "
            f"`meshgen generate {name}`; OUT's extension picks the format.",
        )
        q.set_defaults(primitive=name)
        _add_common(q)


def _add_common(p: argparse.ArgumentParser) -> None:
    p.add_argument("values", nargs="+", metavar="ARG", help="the primitive's arguments, then OUT")
    p.add_argument("--two-sided", action="store_true", help="plane: add the -Y back face")
    p.add_argument("--open-ended", action="store_true", help="cylinder: leave the caps off")
    p.add_argument(
        "--max-vertices", type=int, default=None, metavar="N",
        help=f"refuse meshes over N vertices (default {shapes.MAX_VERTICES:,})",
    )
    p.add_argument("--format", default=None, help="output format (default: from OUT's extension)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Generate the mesh and write it to the last argument."""
    from meshgen import exporters
    *values, out = args.values
    if not values and args.primitive not in ("teapot",):
        usage = PRIMITIVES[args.primitive][0]
        raise ParameterError(f"usage: meshgen {args.primitive} {usage} OUT")
    path = Path(out)
    if not path.suffix and args.format is None:
        usage = PRIMITIVES[args.primitive][0]
        raise ParameterError(
            f"the last argument is the output file, with an extension such as .3d, got "
            f"{out!r} (usage: meshgen {args.primitive} {usage} OUT)"
        )
    for option, applies in (("--two-sided", "plane"), ("--open-ended", "cylinder")):
        if getattr(args, option[2:].replace("-", "_")) and args.primitive != applies:
            raise ParameterError(f"{option} applies to {applies} only, not to "
                                 f"{args.primitive}")
    exporters.format_for(path, args.format)  # fail on an unknown extension before the work
    mesh = mesh_from_course_args(
        args.primitive, values, two_sided=args.two_sided, open_ended=args.open_ended,
        max_vertices=args.max_vertices,
    )
    exporters.write_mesh(mesh, path, format=args.format)
    print(f"wrote {path}: {mesh.vertex_count} vertices, {mesh.triangle_count} triangles")
    return 0
