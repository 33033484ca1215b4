"""`meshgen generate PRIMITIVE ARGS... OUT`, and the course form `meshgen sphere 1 10 10 out.3d`."""

from __future__ import annotations

import argparse
from collections.abc import Callable
from pathlib import Path

from meshgen import shapes
from meshgen.errors import ParameterError
from meshgen.mesh import Mesh

#: primitive -> (usage of its course arguments, one-line description)
PRIMITIVES: dict[str, tuple[str, str]] = {
    "plane": ("size [divisions]", "square on XZ centred at the origin, facing +Y"),
    "box": ("x y z [divisions] | size divisions", "box centred at the origin, 3x2 atlas"),
    "sphere": ("radius slices stacks", "UV sphere centred at the origin"),
    "cone": ("radius height slices stacks", "base on y = 0, apex at y = height"),
    "cylinder": ("radius height slices [stacks]", "about Y, centred, with caps"),
    "torus": ("major_radius minor_radius slices stacks", "ring about Y, lying on XZ"),
    "patch": ("[file.patch] level", "Bezier patches (the course teapot without a file)"),
    "bezier": ("[file.patch] level", "same as patch (the course tests' name)"),
    "teapot": ("[level]", "the course's Utah teapot, Z-up (default level 10)"),
}


def _number(name: str, text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise ParameterError(f"{name} must be a number, got {text!r}") from None


def _whole(name: str, text: str) -> int:
    try:
        return int(text)
    except ValueError:
        value = _number(name, text)
        if not value.is_integer():
            raise ParameterError(f"{name} must be a whole number, got {text!r}") from None
        return int(value)


def _arity(primitive: str, args: list[str], allowed: tuple[int, ...]) -> None:
    if len(args) not in allowed:
        usage = PRIMITIVES[primitive][0]
        raise ParameterError(
            f"{primitive} takes {usage}, got {len(args)} argument(s): {' '.join(args) or '(none)'}"
        )


def mesh_from_course_args(
    primitive: str,
    args: list[str],
    *,
    two_sided: bool = False,
    open_ended: bool = False,
    max_vertices: int | None = None,
) -> Mesh:
    """Build a mesh from the course's generator arguments (without the output file)."""
    cap = {"max_vertices": max_vertices}
    if primitive == "plane":
        _arity(primitive, args, (1, 2))
        divisions = _whole("divisions", args[1]) if len(args) > 1 else 1
        return shapes.plane(_number("size", args[0]), divisions, two_sided=two_sided, **cap)
    if primitive == "box":
        _arity(primitive, args, (1, 2, 3, 4))
        if len(args) <= 2:  # 2021/22: size [divisions]
            divisions = _whole("divisions", args[1]) if len(args) > 1 else 1
            return shapes.cube(_number("size", args[0]), divisions, **cap)
        x, y, z = (_number(n, v) for n, v in zip("xyz", args[:3]))
        divisions = _whole("divisions", args[3]) if len(args) > 3 else 1
        return shapes.box(x, y, z, divisions, **cap)
    if primitive == "sphere":
        _arity(primitive, args, (3,))
        return shapes.sphere(
            _number("radius", args[0]), _whole("slices", args[1]), _whole("stacks", args[2]),
            **cap,
        )
    if primitive == "cone":
        _arity(primitive, args, (4,))
        return shapes.cone(
            _number("radius", args[0]), _number("height", args[1]),
            _whole("slices", args[2]), _whole("stacks", args[3]), **cap,
        )
    if primitive == "cylinder":
        _arity(primitive, args, (3, 4))
        stacks = _whole("stacks", args[3]) if len(args) > 3 else 1
        return shapes.cylinder(
            _number("radius", args[0]), _number("height", args[1]),
            _whole("slices", args[2]), stacks, open_ended=open_ended, **cap,
        )
    if primitive == "torus":
        _arity(primitive, args, (4,))
        return shapes.torus(
            _number("major_radius", args[0]), _number("minor_radius", args[1]),
            _whole("slices", args[2]), _whole("stacks", args[3]), **cap,
        )
    if primitive in ("patch", "bezier", "teapot"):
        from meshgen import bezier

        if primitive == "teapot":
            _arity(primitive, args, (0, 1))
            return bezier.teapot(_whole("level", args[0]) if args else 10)
        return bezier.patch_mesh_from_args(args)
    known = ", ".join(PRIMITIVES)
    raise ParameterError(f"unknown primitive {primitive!r}; known: {known}")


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
            description=f"{text}. Course form of `meshgen generate {name}`.",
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


def run(args: argparse.Namespace, write: Callable[..., None] | None = None) -> int:
    """Generate the mesh and write it to the last argument."""
    import exporters

    *values, out = args.values
    if not values and args.primitive not in ("teapot",):
        usage = PRIMITIVES[args.primitive][0]
        raise ParameterError(f"usage: meshgen {args.primitive} {usage} OUT")
    path = Path(out)
    exporters.format_for(path, args.format)  # fail on an unknown extension before the work
    mesh = mesh_from_course_args(
        args.primitive, values, two_sided=args.two_sided, open_ended=args.open_ended,
        max_vertices=args.max_vertices,
    )
    exporters.write_mesh(mesh, path, format=args.format)
    print(f"wrote {path}: {mesh.vertex_count} vertices, {mesh.triangle_count} triangles")
    return 0
