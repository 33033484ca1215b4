"""Picture options as the CLI and Python callers give them: pixel sizes, colours, frame times."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from meshgen.errors import ParameterError

RGBA = tuple[float, float, float, float]

DEFAULT_SIZE = (512, 512)
MAX_SIZE = 8192


def parse_size(text: str) -> tuple[int, int]:
    """'WxH' (or a single N for a square) as (width, height) in pixels."""
    parts = text.lower().replace("*", "x").split("x")
    try:
        values = [int(p) for p in parts]
    except ValueError:
        raise ParameterError(f"size must be WxH in pixels, like 512x384, got {text!r}") from None
    if len(values) == 1:
        values = values * 2
    if len(values) != 2 or not all(1 <= v <= MAX_SIZE for v in values):
        raise ParameterError(f"size must be WxH with 1..{MAX_SIZE} pixels each, got {text!r}")
    return values[0], values[1]


def parse_color(text: str | Sequence[float]) -> RGBA:
    """A colour as RGBA 0..1: a name or #hex (Pillow's names), 'r,g,b[,a]' or 'transparent'.

    Comma-separated values are 0..1 unless one of them is above 1 (then 0..255).
    """
    if not isinstance(text, str):
        values = [float(v) for v in text]
    elif text.strip().lower() in ("transparent", "none"):
        return (0.0, 0.0, 0.0, 0.0)
    elif "," in text:
        try:
            values = [float(v) for v in text.split(",")]
        except ValueError:
            raise ParameterError(f"colour must be numbers r,g,b[,a], got {text!r}") from None
        if any(v > 1.0 for v in values):
            values = [v / 255.0 for v in values]
    else:
        from PIL import ImageColor

        try:
            rgb = ImageColor.getrgb(text.strip())
        except ValueError:
            raise ParameterError(
                f"unknown colour {text!r} (a name like 'white', #rrggbb, r,g,b or 'transparent')"
            ) from None
        values = [c / 255.0 for c in rgb]
    if len(values) == 3:
        values.append(1.0)
    if len(values) != 4 or not all(0.0 <= v <= 1.0 for v in values):
        raise ParameterError(f"colour needs 3 or 4 components in 0..1 (or 0..255), got {text!r}")
    return (values[0], values[1], values[2], values[3])


def frame_times(frames: int, duration: float, start: float = 0.0) -> np.ndarray:
    """`frames` times from `start` spaced duration/frames apart (the end is not repeated)."""
    if int(frames) != frames or frames < 1:
        raise ParameterError(f"frames must be a whole number >= 1, got {frames}")
    if not (math.isfinite(duration) and duration >= 0):
        raise ParameterError(f"duration must be >= 0 seconds, got {duration}")
    return start + np.arange(int(frames)) * (duration / int(frames))


def parse_camera(text: str, default_fov: float = 45.0) -> Any:
    """A camera from 'X,Y,Z[:LX,LY,LZ[:FOV]]': where it is, the point it looks at (default
    the origin) and its vertical field of view in degrees (default `default_fov`); +Y is up,
    and the near and far planes leave room for a scene 100 times its distance."""
    from meshgen.scenes.model import Camera

    parts = text.split(":")
    if not 1 <= len(parts) <= 3:
        raise ParameterError(f"camera must be X,Y,Z[:LX,LY,LZ[:FOV]], got {text!r}")

    def point(part: str) -> tuple[float, float, float]:
        try:
            values = [float(v) for v in part.split(",")]
        except ValueError:
            values = []
        if len(values) != 3 or not all(math.isfinite(v) for v in values):
            raise ParameterError(f"camera must be X,Y,Z[:LX,LY,LZ[:FOV]], got {text!r}")
        return values[0], values[1], values[2]

    position = point(parts[0])
    look_at = point(parts[1]) if len(parts) > 1 else (0.0, 0.0, 0.0)
    try:
        fov = float(parts[2]) if len(parts) > 2 else default_fov
    except ValueError:
        fov = math.nan
    if not 0.0 < fov < 180.0:
        raise ParameterError(f"camera field of view must be 0..180 degrees, got {text!r}")
    distance = math.dist(position, look_at)
    if distance == 0.0:
        raise ParameterError(f"the camera looks at its own position: {text!r}")
    return Camera(position=position, look_at=look_at, up=(0.0, 1.0, 0.0), fov=fov,
                  near=distance * 1e-2, far=distance * 100.0)
