"""`meshgen patch` (alias `bezier`): a `.patch` file, or the shipped teapot, to a mesh file."""

from __future__ import annotations

import argparse
from typing import Any

import exporters
from meshgen.bezier import patch_mesh_from_args
from meshgen.errors import ParameterError


def register(subparsers: Any) -> None:
    """Add the `patch` command (also spelled `bezier`, as in the course's tests)."""
    parser = subparsers.add_parser(
        "patch",
        aliases=["bezier"],
        help="tessellate Bezier patches (a .patch file or the Utah teapot) to a mesh file",
        description=(
            "Tessellate every bicubic patch of FILE.patch on a (LEVEL+1) x (LEVEL+1) grid and "
            "write the mesh to OUT (format by extension). Without FILE.patch the Utah teapot "
            "that ships with meshgen is used: `meshgen patch teapot.patch 10 teapot.3d`, "
            "`meshgen patch 10 teapot.3d`."
        ),
    )
    parser.add_argument(
        "arguments", nargs="+", metavar="ARG", help="[FILE.patch] LEVEL OUT, as in the course"
    )
    parser.add_argument(
        "--flip",
        action="store_true",
        help="take the other side as the outside (normal P_u x P_v, the seed's formula)",
    )
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Make the mesh and write it; returns the exit code."""
    if len(args.arguments) < 2:
        raise ParameterError("patch takes [FILE.patch] LEVEL OUT: the output file is missing")
    *inputs, out = args.arguments
    exporters.format_for(out)  # refuse an unknown output extension before the work
    mesh = patch_mesh_from_args(inputs, flip=args.flip)
    exporters.write_mesh(mesh, out)
    print(f"wrote {out}: {mesh.vertex_count} vertices, {mesh.triangle_count} triangles")
    return 0
