"""Lit preview pictures and animations of a Mesh or a Scene (pyrender, off-screen): the public face.

Registers the picture formats (png, gif, mp4) for `convert` and gathers the preview's
public names. The parts live beside it: the scene translation shared with the viewer
(_preview_scene), framing (_framing), compositing (_compositing), the shared renderer
(_renderer), picture options (_preview_options) and the files (_preview_files).
"""

from __future__ import annotations

from pathlib import Path

from meshgen.exporters._compositing import Frame
from meshgen.exporters._framing import FRAMING_FOV, Subject, as_scene, framing_camera
from meshgen.exporters._preview_files import (
    render,
    render_frames,
    render_png_bytes,
    write_animation,
    write_png,
)
from meshgen.exporters._preview_options import (
    DEFAULT_SIZE,
    MAX_SIZE,
    RGBA,
    frame_times,
    parse_camera,
    parse_color,
    parse_size,
)
from meshgen.exporters._preview_scene import DEFAULT_BACKGROUND, Previewer, Progress
from meshgen.exporters._renderer import close
from meshgen.exporters.format import Format
from meshgen.scenes.model import Scene

__all__ = [
    "DEFAULT_BACKGROUND",
    "DEFAULT_SIZE",
    "FRAMING_FOV",
    "MAX_SIZE",
    "RGBA",
    "Frame",
    "Previewer",
    "Progress",
    "Subject",
    "as_scene",
    "close",
    "frame_times",
    "framing_camera",
    "parse_camera",
    "parse_color",
    "parse_size",
    "render",
    "render_frames",
    "render_png_bytes",
    "write_animation",
    "write_png",
]


# --------------------------------------------------------------------------------------
# registration: `convert` can write pictures too
# --------------------------------------------------------------------------------------
def _write_picture(subject: Subject, path: Path) -> None:
    write_png(subject, path)


def _write_movie(scene: Scene, path: Path) -> None:
    write_animation(scene, path)


FORMATS = (
    Format(
        name="png",
        extensions=(".png",),
        write_mesh=_write_picture,
        write_scene=_write_picture,
        description="PNG preview picture (pyrender, off-screen), the scene at t = 0",
    ),
    Format(
        name="gif",
        extensions=(".gif",),
        write_scene=_write_movie,
        description="GIF preview animation of one loop of the scene (48 frames)",
    ),
    Format(
        name="mp4",
        extensions=(".mp4",),
        write_scene=_write_movie,
        description="MP4 preview animation of one loop (needs imageio-ffmpeg)",
    ),
)
