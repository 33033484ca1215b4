"""What every command that reads a scene shares: its two options and how it loads one."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

SCENE_SUFFIXES = (".xml",)


def add_scene_options(parser: argparse.ArgumentParser, generate_help: str | None = None) -> None:
    """Add --allow-outside and --generate-missing, with the same meaning everywhere."""
    parser.add_argument("--allow-outside", action="store_true",
                        help="let a scene reference model and texture files outside its folder")
    parser.add_argument("--generate-missing", action="store_true",
                        help=generate_help or "make a scene's missing model files in memory "
                        "from their <!-- generator ... --> comments (the demo scenes ship none)")


def load_scene(path: Path, args: argparse.Namespace, load: bool = True) -> Any:
    """The Scene in `path`, its models loaded unless `load` is False; warnings go to stderr."""
    from meshgen import exporters
    from meshgen.course import course_mesh
    from meshgen.scenes import read_scene

    def read_model(model: Path) -> Any:
        # a model's own references (a .gltf's buffers) follow the same --allow-outside
        if args.allow_outside:
            return exporters.read_mesh(model, allow_outside=True)
        return exporters.read_mesh(model)

    scene = read_scene(
        Path(path),
        mesh_loader=read_model if load else None,
        allow_outside=args.allow_outside,
        generate_missing=load and args.generate_missing,
        generator=course_mesh,
    )
    for warning in scene.warnings:
        print(f"meshgen: warning: {warning}", file=sys.stderr)
    return scene


def load_subject(path: Path, args: argparse.Namespace) -> Any:
    """The Mesh in a mesh file or the Scene in a scene .xml."""
    if Path(path).suffix.lower() in SCENE_SUFFIXES:
        return load_scene(path, args)
    from meshgen import exporters
    if getattr(args, "allow_outside", False):
        return exporters.read_mesh(path, allow_outside=True)
    return exporters.read_mesh(path)
