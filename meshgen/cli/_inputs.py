"""What every command that reads a scene shares: its two options and how it loads one."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterable
from pathlib import Path
from typing import Any


def add_scene_options(parser: argparse.ArgumentParser, generate_help: str | None = None) -> None:
    """Add --allow-outside and --generate-missing, with the same meaning everywhere."""
    parser.add_argument("--allow-outside", action="store_true",
                        help="let a scene reference model and texture files outside its folder")
    parser.add_argument("--generate-missing", action="store_true",
                        help=generate_help or "make a scene's missing model files in memory "
                        "from their <!-- generator ... --> comments (the demo scenes ship none)")


def print_warnings(warnings: Iterable[str]) -> None:
    """Show warnings on stderr, one line each, a warning repeated on many lines of one file
    once with its count and lines (every command prints its warnings through here)."""
    from meshgen.errors import group_warnings
    from meshgen.words import printable

    for warning in group_warnings(warnings):  # (a path quoted from a file: escaped)
        print(f"meshgen: warning: {printable(str(warning))}", file=sys.stderr)


def load_scene(path: Path, args: argparse.Namespace, load: bool = True) -> Any:
    """The Scene in `path`, its models loaded unless `load` is False; warnings go to stderr."""
    from meshgen.pipeline.inputs import read_scene_file

    scene = read_scene_file(path, allow_outside=args.allow_outside,
                            generate_missing=args.generate_missing, load=load)
    print_warnings(scene.warnings)
    return scene


def load_subject(path: Path, args: argparse.Namespace) -> Any:
    """The Mesh in a mesh file or the Scene in a scene .xml."""
    from meshgen.pipeline.inputs import is_scene_file, read_mesh_file

    if is_scene_file(path):
        return load_scene(path, args)
    return read_mesh_file(path, allow_outside=getattr(args, "allow_outside", False))
