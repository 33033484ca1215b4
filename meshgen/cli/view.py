"""`meshgen view IN`: the interactive viewer window, with the course engine's cameras and keys."""

from __future__ import annotations

import argparse
import textwrap
from pathlib import Path

from meshgen.cli._inputs import add_scene_options, load_subject
from meshgen.fileio import require_file


def _controls() -> str:
    from meshgen.exporters.viewer import controls_text

    return controls_text()


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `view` command."""
    p = sub.add_parser(
        "view",
        help="open a window on a mesh or a scene, animations playing (keys: meshgen view --help)",
        description=textwrap.fill(
            "Open IN (a mesh file, or a scene .xml) in an interactive pyrender window, lit "
            "and textured as `meshgen render` draws it, with the scene's animations playing "
            "in real time, seen from the scene's camera (or a framing one). Needs an X "
            "display with OpenGL; without one, use `meshgen render`.", 79),
        epilog=lambda: "controls:\n" + _controls(),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("input", metavar="IN", help="mesh file (any readable format) or scene .xml")
    p.add_argument("--size", default="800x600", metavar="WxH",
                   help="window size in pixels (default 800x600)")
    p.add_argument("--speed", type=float, default=1.0, metavar="X",
                   help="time runs X times as fast as the clock (default 1)")
    p.add_argument("--paused", action="store_true", help="start with time paused (space plays)")
    p.add_argument("--axes", action="store_true", help="start with the axes shown (x toggles)")
    p.add_argument("--orbits", action="store_true",
                   help="start with the Catmull-Rom orbits shown (o toggles)")
    add_scene_options(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Check the display, read IN, show it until the window is closed."""
    from meshgen.exporters import preview, viewer

    src = Path(args.input)
    size = preview.parse_size(args.size)
    viewer.Clock(speed=args.speed)  # refuses an impossible speed before anything opens
    viewer.check_display()  # fail at once, before a long scene load
    require_file(src)
    subject = load_subject(src, args)
    viewer.view(
        subject, size=size, title=f"meshgen view {src.name}", speed=args.speed,
        paused=args.paused, axes=args.axes, show_orbits=args.orbits,
    )
    return 0
