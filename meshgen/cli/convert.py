"""`meshgen convert IN OUT`: a mesh or a scene from one format to another, chosen by extension."""

from __future__ import annotations

import argparse
from pathlib import Path

from meshgen.errors import MeshgenError

SCENE_SUFFIXES = (".xml",)


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `convert` command."""
    p = sub.add_parser(
        "convert",
        help="convert a mesh or a scene between formats",
        description="Convert IN to OUT; formats are chosen by extension (--from/--to override). "
        "A scene .xml converts to a scene format (glTF, USD); a mesh file to any mesh format.",
    )
    p.add_argument("input", metavar="IN", help="input mesh file or scene .xml")
    p.add_argument("output", metavar="OUT", help="output file")
    p.add_argument("--from", dest="from_format", metavar="FORMAT", help="input format")
    p.add_argument("--to", dest="to_format", metavar="FORMAT", help="output format")
    p.add_argument(
        "--allow-outside",
        action="store_true",
        help="let a scene reference model and texture files outside its folder",
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Read IN, write OUT."""
    import exporters

    src, dst = Path(args.input), Path(args.output)
    if not src.exists():
        raise MeshgenError("no such file", file=src)
    if dst.exists() and dst.resolve() == src.resolve():
        raise MeshgenError("refusing to overwrite the input with the output", file=dst)
    is_scene = (args.from_format or src.suffix).lower().lstrip(".") in ("xml", "scene")
    if is_scene:
        from scenes import read_scene

        scene = read_scene(src, mesh_loader=exporters.read_mesh, allow_outside=args.allow_outside)
        for warning in scene.warnings:
            print(f"meshgen: warning: {warning}")
        exporters.write_scene(scene, dst, format=args.to_format)
    else:
        mesh = exporters.read_mesh(src, format=args.from_format)
        exporters.write_mesh(mesh, dst, format=args.to_format)
    print(f"wrote {dst}")
    return 0
