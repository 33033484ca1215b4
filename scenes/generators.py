"""Course generator calls (`sphere 1 10 10`, FORMATS.md section 4) turned into meshes.

This is what a scene's `<!-- generator ... -->` comments mean; the reader uses it (or a
callable the caller passes) to make missing model files, and the demos use it to build
their meshes in memory.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

from meshgen import shapes
from meshgen.errors import ParameterError
from meshgen.mesh import Mesh

#: Primitive names a course generator comment may start with.
KNOWN_PRIMITIVES = ("plane", "box", "sphere", "cone", "cylinder", "torus", "patch", "bezier")

_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")

_USAGE = {
    "plane": "size [divisions]",
    "box": "x y z [divisions] or size divisions",
    "sphere": "radius slices stacks",
    "cone": "radius height slices stacks",
    "cylinder": "radius height slices [stacks]",
    "torus": "major_radius minor_radius slices stacks",
    "patch": "file.patch tessellation",
    "bezier": "file.patch tessellation",
}


def _real(primitive: str, text: str) -> float:
    if not _NUMBER.fullmatch(text.strip()):
        raise ParameterError(f"{primitive}: {text!r} is not a number")
    return float(text)


def _whole(primitive: str, text: str) -> int:
    value = _real(primitive, text)
    if value != int(value):
        raise ParameterError(f"{primitive}: {text!r} is not a whole number")
    return int(value)


def _arity(primitive: str, params: Sequence[str], *allowed: int) -> None:
    if len(params) not in allowed:
        raise ParameterError(
            f"{primitive} takes {_USAGE[primitive]}, got {len(params)} argument(s): "
            + " ".join(params)
        )


def course_mesh(args: Sequence[str], path: Path | None = None) -> Mesh:
    """The mesh a course generator call makes: `args` = [primitive, *parameters].

    The output file name is not part of `args`. `path` is the model file the mesh stands
    for: a `.patch` file named in the arguments is looked up beside it (and the shipped
    teapot is used when `teapot.patch` is not there). Raises ParameterError for an
    unknown primitive or impossible parameters.
    """
    if not args:
        raise ParameterError("an empty generator call")
    primitive, params = args[0].lower(), list(args[1:])
    name = path.stem if path is not None else primitive
    if primitive == "plane":
        _arity(primitive, params, 1, 2)
        size = _real(primitive, params[0])
        divisions = _whole(primitive, params[1]) if len(params) > 1 else 1
        mesh = shapes.plane(size, divisions)
    elif primitive == "box":
        _arity(primitive, params, 1, 2, 3, 4)
        if len(params) <= 2:  # size [divisions] (the 2021/22 form)
            size = _real(primitive, params[0])
            divisions = _whole(primitive, params[1]) if len(params) > 1 else 1
            mesh = shapes.box(size, size, size, divisions)
        else:
            x, y, z = (_real(primitive, p) for p in params[:3])
            divisions = _whole(primitive, params[3]) if len(params) > 3 else 1
            mesh = shapes.box(x, y, z, divisions)
    elif primitive == "sphere":
        _arity(primitive, params, 3)
        mesh = shapes.sphere(
            _real(primitive, params[0]), _whole(primitive, params[1]), _whole(primitive, params[2])
        )
    elif primitive == "cone":
        _arity(primitive, params, 4)
        mesh = shapes.cone(
            _real(primitive, params[0]),
            _real(primitive, params[1]),
            _whole(primitive, params[2]),
            _whole(primitive, params[3]),
        )
    elif primitive == "cylinder":
        _arity(primitive, params, 3, 4)
        stacks = _whole(primitive, params[3]) if len(params) > 3 else 1
        mesh = shapes.cylinder(
            _real(primitive, params[0]),
            _real(primitive, params[1]),
            _whole(primitive, params[2]),
            stacks,
        )
    elif primitive == "torus":
        _arity(primitive, params, 4)
        mesh = shapes.torus(
            _real(primitive, params[0]),
            _real(primitive, params[1]),
            _whole(primitive, params[2]),
            _whole(primitive, params[3]),
        )
    elif primitive in ("patch", "bezier"):
        _arity(primitive, params, 2)
        mesh = _patch(params[0], params[1], path)
    else:
        raise ParameterError(
            f"unknown generator primitive {args[0]!r}; known: {', '.join(KNOWN_PRIMITIVES)}"
        )
    return mesh.replace(name=name)


def _patch(file: str, level_text: str, path: Path | None) -> Mesh:
    from meshgen import bezier  # the Bezier module is only needed for patch calls

    level = _whole("patch", level_text)
    patch_file = Path(file)
    if not patch_file.is_absolute() and path is not None:
        patch_file = path.parent / patch_file
    if not patch_file.is_file() and patch_file.name == "teapot.patch":
        return bezier.teapot(level)
    return bezier.bezier_patch_mesh(patch_file, level)


def guess_primitive(args: Sequence[str], output: str) -> str | None:
    """For a call that names no primitive (`generator 2 3 box_test.3d`), the primitive the
    output file's name starts with, if any."""
    if not args or not _NUMBER.fullmatch(args[0]):
        return None
    stem = Path(output).stem.lower()
    for primitive in KNOWN_PRIMITIVES:
        if stem.startswith(primitive):
            return primitive
    return None
