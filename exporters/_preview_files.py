"""One-call preview renders and the picture files they make: PNG, GIF and MP4."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from meshgen.exporters._compositing import Frame, opaque
from meshgen.exporters._framing import Subject
from meshgen.exporters._preview_options import frame_times
from meshgen.exporters._preview_scene import Previewer, Progress

from meshgen.errors import MeshgenError, ParameterError
from meshgen.fileio import atomic_output, atomic_path

#: a GIF's one palette is made from about this many of its frames
GIF_PALETTE_FRAMES = 6


def render(subject: Subject, t: float = 0.0, **options: Any) -> Frame:
    """Render a Mesh or a Scene at time t; options as for Previewer."""
    return Previewer(subject, **options).render(t)


def render_frames(
    scene: Subject, times: Sequence[float], progress: Progress | None = None, **options: Any
) -> list[Frame]:
    """Render a Mesh or a Scene at each of `times` (the scene is translated once)."""
    return list(Previewer(scene, **options).frames(times, progress))


def render_png_bytes(subject: Subject, t: float = 0.0, **options: Any) -> bytes:
    """PNG file contents of a Mesh or a Scene at time t (for reports that embed pictures)."""
    return render(subject, t, **options).png_bytes()


def write_png(subject: Subject, path: str | Path, t: float = 0.0, **options: Any) -> None:
    """Render and write a PNG atomically."""
    data = render_png_bytes(subject, t, **options)
    with atomic_output(path, "wb") as handle:
        handle.write(data)



def write_animation(
    scene: Subject,
    path: str | Path,
    *,
    frames: int = 48,
    duration: float | None = None,
    start: float = 0.0,
    speed: float = 1.0,
    progress: Progress | None = None,
    **options: Any,
) -> None:
    """Render `frames` pictures over `duration` seconds (default: one loop) to a GIF or MP4.

    The file plays `speed` scene seconds per second (1: real time, each frame shown for
    duration / frames seconds; 4: a 32 s loop plays in 8 s) and loops; frames are opaque
    (a transparent background is flattened onto its colour). MP4 needs the optional
    package imageio-ffmpeg.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in (".gif", ".mp4"):
        raise MeshgenError("an animation is written as .gif or .mp4", file=path)
    if suffix == ".mp4":
        import importlib.util

        if importlib.util.find_spec("imageio_ffmpeg") is None:
            raise MeshgenError(
                "writing MP4 needs the optional package imageio-ffmpeg "
                "(pip install imageio-ffmpeg); write a .gif instead",
                file=path,
            )
    if not (math.isfinite(speed) and speed > 0):
        raise ParameterError(f"speed must be > 0 scene seconds per second, got {speed}")
    previewer = Previewer(scene, **options)
    if duration is None:
        duration = previewer.scene.loop_duration()
        if duration <= 0:
            raise ParameterError("the scene does not move; give a duration to animate it anyway")
    times = frame_times(frames, duration, start)
    pictures = [opaque(f, previewer.background) for f in previewer.frames(times, progress)]
    seconds_per_frame = duration / len(times) / speed if duration > 0 else 0.1
    if suffix == ".gif":
        from PIL import Image

        # one palette for every frame: what stands still (a sky) keeps its pixels from
        # frame to frame, so the file stays small and is written quickly
        sample = np.concatenate(pictures[:: max(1, len(pictures) // GIF_PALETTE_FRAMES)])
        palette = Image.fromarray(sample).quantize(
            255, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
        images = [Image.fromarray(p).quantize(palette=palette, dither=Image.Dither.NONE)
                  for p in pictures]
        # GIF delays are in hundredths of a second; viewers treat < 2 as 10
        delay = max(20, round(seconds_per_frame * 1000 / 10) * 10)
        with atomic_path(path) as tmp:
            images[0].save(
                tmp, format="GIF", save_all=True, append_images=images[1:], duration=delay, loop=0
            )
    else:
        import imageio.v2 as imageio

        with atomic_path(path) as tmp:
            writer = imageio.get_writer(
                tmp, format="FFMPEG", fps=1.0 / max(seconds_per_frame, 1e-3), macro_block_size=2
            )
            try:
                for picture in pictures:
                    writer.append_data(picture)
            finally:
                writer.close()
