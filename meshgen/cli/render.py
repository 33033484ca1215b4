"""`meshgen render IN OUT`: a lit preview picture (PNG) or animation (GIF, MP4) of a mesh/scene;
`meshgen render IN... -o OUTDIR`: a PNG thumbnail of each input (a batch)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from meshgen.cli._batch import add_batch_options
from meshgen.cli._inputs import add_scene_options, load_subject
from meshgen.errors import ParameterError
from meshgen.fileio import require_file, signals_held
from meshgen.words import printable

PICTURE_SUFFIXES = (".png",)
MOVIE_SUFFIXES = (".gif", ".mp4")


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `render` command."""
    p = sub.add_parser(
        "render",
        help="draw a lit preview picture or animation of a mesh or a scene",
        description="Render IN (a mesh file, or a scene .xml) off-screen with pyrender. "
        "OUT.png is one picture at --time; OUT.gif / OUT.mp4 an animation of --frames "
        "pictures over --duration seconds (default: one loop of the scene). Uses the "
        "scene's camera and lights, or a framing camera and a default light rig. With -o "
        "OUTDIR every IN (files, quoted glob patterns, folders) gets a PNG thumbnail "
        "OUTDIR/<name>.png (default --size 256x256), in parallel.",
    )
    p.add_argument("paths", nargs="+", metavar="IN",
                   help="mesh file (any readable format) or scene .xml, then OUT (a .png, "
                   ".gif or .mp4); with -o OUTDIR, every one is an input")
    p.add_argument("-o", "--output-dir", metavar="OUTDIR",
                   help="batch mode: a PNG thumbnail of every IN into this folder")
    p.add_argument("--time", type=float, default=0.0, metavar="T",
                   help="scene time in seconds of the picture (of the first frame) (default 0)")
    p.add_argument("--size", default=None, metavar="WxH",
                   help="image size in pixels (default 512x512; 256x256 for a batch)")
    p.add_argument("--background", default="black", metavar="COLOR",
                   help="background: a name, #rrggbb[aa], r,g,b[,a] or 'transparent' "
                   "(default black)")
    p.add_argument("--wireframe", action="store_true", help="draw the triangle edges over it")
    p.add_argument("--axes", action="store_true", help="draw the X (red), Y (green), Z (blue) axes")
    p.add_argument("--camera", metavar="X,Y,Z[:LX,LY,LZ[:FOV]]",
                   help="look from X,Y,Z at LX,LY,LZ (default the origin) with a vertical "
                   "field of view of FOV degrees (default 45), +Y up, instead of the "
                   "scene's camera")
    p.add_argument("--orbits", action="store_true",
                   help="draw the Catmull-Rom paths (a scene's orbits) as thin lines")
    p.add_argument("--sky", metavar="IMAGE",
                   help="an image drawn behind the scene instead of --background, scaled to "
                   "cover the picture (the demos ship a starfield: textures/starfield.png "
                   "beside `meshgen scene demos --path solar_system`)")
    p.add_argument("--frames", type=int, metavar="N",
                   help="number of frames of an animation (default 48)")
    p.add_argument("--duration", type=float, metavar="S",
                   help="seconds of scene time the animation covers (default: one loop)")
    p.add_argument("--speed", type=float, metavar="X",
                   help="scene seconds the animation plays per second (default 1, real "
                   "time): --duration 48 --speed 6 plays 48 s of the scene in 8 s")
    p.add_argument("--gl", choices=("egl", "osmesa"),
                   help="OpenGL platform (default: EGL if it works, else OSMesa; "
                   "or set MESHGEN_GL)")
    add_scene_options(p)
    add_batch_options(p, "render")
    p.set_defaults(func=run)


def _progress_bar() -> Any:
    """A rich progress bar on stderr when it is a terminal, else None (quiet in logs/CI)."""
    if not sys.stderr.isatty():
        return None
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeRemainingColumn

    return Progress(
        "rendering", BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(),
        console=Console(stderr=True), transient=True,
    )


def run(args: argparse.Namespace) -> int:
    """Read IN, render it, write OUT; or a thumbnail of each IN with -o OUTDIR."""
    from meshgen.exporters import preview

    if args.output_dir is not None:
        return run_batch(args)
    if len(args.paths) != 2:
        raise ParameterError("render needs IN and OUT (or -o OUTDIR for thumbnails of "
                             "several inputs)")
    src, dst = Path(args.paths[0]), Path(args.paths[1])
    suffix = dst.suffix.lower()
    if suffix not in PICTURE_SUFFIXES + MOVIE_SUFFIXES:
        raise ParameterError(f"OUT must end in .png, .gif or .mp4, got {dst.name!r}")
    if suffix in PICTURE_SUFFIXES and (args.frames is not None or args.duration is not None
                                       or args.speed is not None):
        raise ParameterError(
            "--frames, --duration and --speed make an animation: write a .gif or .mp4")
    require_file(src)
    if args.sky is not None:
        require_file(args.sky)
    options = {
        "size": preview.parse_size(args.size or "512x512"),
        "background": preview.parse_color(args.background),
        "wireframe": args.wireframe,
        "axes": args.axes,
        "camera": None if args.camera is None else preview.parse_camera(args.camera),
        "orbits": args.orbits,
        "sky": args.sky,
        "platform": args.gl,
    }
    subject = load_subject(src, args)
    if suffix in PICTURE_SUFFIXES:
        preview.write_png(subject, dst, t=args.time, **options)
    else:
        frames = 48 if args.frames is None else args.frames
        speed = 1.0 if args.speed is None else args.speed
        bar = _progress_bar()
        if bar is None:
            preview.write_animation(subject, dst, frames=frames, duration=args.duration,
                                    start=args.time, speed=speed, **options)
        else:
            with bar:
                task = bar.add_task("frames", total=frames)
                preview.write_animation(
                    subject, dst, frames=frames, duration=args.duration, start=args.time,
                    speed=speed, progress=lambda done, total: bar.update(task, completed=done),
                    **options,
                )
    print(f"wrote {printable(str(dst))}")
    return 0


def run_batch(args: argparse.Namespace) -> int:
    """A PNG thumbnail of every input into OUTDIR, in parallel."""
    from meshgen.cli import _batch
    from meshgen.exporters import preview
    from meshgen.pipeline.tasks import RenderTask

    if args.frames is not None or args.duration is not None or args.time:
        raise ParameterError("a batch (-o OUTDIR) makes one PNG per input at t = 0; "
                             "--time, --frames and --duration are for one IN OUT")
    # (taken and then ignored, they gave thumbnails of the framing camera without a word)
    ignored = [name for name, given in (("--camera", args.camera), ("--orbits", args.orbits),
                                        ("--sky", args.sky), ("--speed", args.speed))
               if given is not None and given is not False]
    if ignored:
        raise ParameterError(f"a batch (-o OUTDIR) draws each input still, from its framing "
                             f"camera or its own; {', '.join(ignored)} "
                             f"{'is' if len(ignored) == 1 else 'are'} for one IN OUT")
    task = RenderTask(size=preview.parse_size(args.size or "256x256"),
                      background=args.background, wireframe=args.wireframe,
                      axes=args.axes, platform=args.gl, allow_outside=args.allow_outside,
                      generate_missing=args.generate_missing)
    jobs = _batch.plan_jobs(args, task)
    results = _batch.run_jobs(args, task, jobs, "rendering")
    if isinstance(results, int):
        return results
    with signals_held(os_level=False):  # (every thumbnail is in place: as in convert)
        failures = _batch.failures_table(results, "meshgen render: failed")
        if failures is not None:
            _batch.console().print(failures)
        print(_batch.counts_line(results, "rendered"))
    return 1 if any(r.status == "failed" for r in results) else 0
