"""The course's generator calls (`sphere 1 10 10`, docs/formats.md section 4) made into meshes.

One parser for the command line (`meshgen sphere 1 10 10 out.3d`) and for the
`<!-- generator ... -->` comments of scene files.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from meshgen import shapes
from meshgen.errors import ParameterError
from meshgen.mesh import Mesh
from meshgen.words import plural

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
            f"{primitive} takes {usage}, got {plural(len(args), 'argument')}: "
            f"{' '.join(args) or '(none)'}"
        )


def mesh_from_course_args(
    primitive: str,
    args: list[str],
    *,
    two_sided: bool = False,
    open_ended: bool = False,
    max_vertices: int | None = None,
    base: Path | None = None,
) -> Mesh:
    """Build a mesh from the course's generator arguments (without the output file).

    A relative `.patch` file is looked up in `base` (a scene's folder) when given; a
    missing `teapot.patch` there means the course teapot that ships with meshgen.
    """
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
        if base is not None and len(args) == 2:
            patch = Path(args[0])
            if not patch.is_absolute():
                patch = base / patch
            if not patch.is_file() and patch.name == "teapot.patch":
                return bezier.teapot(_whole("level", args[1]))
            args = [str(patch), args[1]]
        return bezier.patch_mesh_from_args(args)
    known = ", ".join(PRIMITIVES)
    raise ParameterError(f"unknown primitive {primitive!r}; known: {known}")


def course_mesh(args: Sequence[str], path: Path | None = None) -> Mesh:
    """The mesh of a generator call `[primitive, *parameters]` for the model file `path`.

    The mesh is named after the model file; `.patch` files are looked up beside it.
    """
    if not args:
        raise ParameterError("an empty generator call")
    primitive = args[0].lower()
    base = None if path is None else path.parent
    mesh = mesh_from_course_args(primitive, list(args[1:]), base=base)
    return mesh.replace(name=path.stem if path is not None else primitive)
