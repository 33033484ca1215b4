"""Rendered frames and their compositing: a Frame, a render put over a background, flattened,
marks drawn over it where a camera sees points (`project`, `draw_marks`) and a legend."""

from __future__ import annotations

import io
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from meshgen.exporters._preview_options import RGBA
from meshgen.scenes.model import Camera

from meshgen import geometry


@dataclass(frozen=True)
class Frame:
    """One rendered picture: colour (H, W, 3|4) uint8, depth (H, W) float32 (0 = empty)."""

    color: np.ndarray
    depth: np.ndarray
    time: float = 0.0

    @property
    def foreground(self) -> np.ndarray:
        """(H, W) bool: pixels where a model, wire or axis was drawn."""
        return self.depth > 0

    def png_bytes(self) -> bytes:
        """The picture as PNG file contents."""
        return png_bytes(self.color)


def png_bytes(pixels: np.ndarray) -> bytes:
    """PNG file contents of (H, W, 3|4) uint8 pixels."""
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(pixels).save(buffer, format="PNG", optimize=True)
    return buffer.getvalue()


def over_background(color: np.ndarray, depth: np.ndarray, background: RGBA) -> np.ndarray:
    """RGBA uint8 of a render on (0,0,0,0) put over a translucent background colour.

    `color` is premultiplied by coverage (its alpha), or RGB with coverage taken from
    the depth buffer where the platform has no multisampled alpha (OSMesa).
    """
    rgb = color[..., :3].astype(np.float64) / 255.0
    if color.shape[2] == 4:
        cover = color[..., 3].astype(np.float64) / 255.0
    else:
        cover = (depth > 0).astype(np.float64)
        rgb = rgb * cover[..., None]
    back = np.asarray(background, dtype=np.float64)
    alpha = cover + (1.0 - cover) * back[3]
    premultiplied = rgb + ((1.0 - cover) * back[3])[..., None] * back[:3]
    straight = np.divide(
        premultiplied,
        alpha[..., None],
        out=np.zeros_like(premultiplied),
        where=alpha[..., None] > 0,
    )
    out = np.concatenate([straight, alpha[..., None]], axis=2)
    return np.round(np.clip(out, 0.0, 1.0) * 255.0).astype(np.uint8)


def sky_pixels(sky: object, size: tuple[int, int]) -> np.ndarray:
    """(H, W, 3) uint8: a sky image (a file, or pixels) scaled to cover `size` = (W, H),
    keeping its aspect ratio (the middle is kept, the overhanging edges cut)."""
    from PIL import Image, ImageOps, UnidentifiedImageError

    from meshgen.errors import MeshgenError

    if isinstance(sky, np.ndarray):
        image = Image.fromarray(np.ascontiguousarray(sky[..., :3], dtype=np.uint8), "RGB")
    else:
        try:
            with Image.open(sky) as opened:  # type: ignore[arg-type]
                image = opened.convert("RGB")
        except (OSError, UnidentifiedImageError) as exc:
            raise MeshgenError(f"cannot read the sky image: {exc}", file=str(sky)) from None
    if image.size != tuple(size):
        image = ImageOps.fit(image, tuple(size), method=Image.Resampling.LANCZOS)
    return np.asarray(image)


def over_sky(rgba: np.ndarray, sky: np.ndarray) -> np.ndarray:
    """RGB uint8 of a straight-alpha RGBA render put over opaque sky pixels of its size."""
    alpha = rgba[..., 3:].astype(np.float64) / 255.0
    rgb = rgba[..., :3].astype(np.float64) * alpha + sky.astype(np.float64) * (1.0 - alpha)
    return np.round(rgb).astype(np.uint8)


def opaque(frame: Frame, background: RGBA) -> np.ndarray:
    """A frame's RGB pixels, a transparent frame flattened onto its background colour."""
    if frame.color.shape[2] == 3:
        return frame.color
    rgb = frame.color[..., :3].astype(np.float64)
    alpha = frame.color[..., 3:].astype(np.float64) / 255.0
    bg = np.asarray(background[:3]) * 255.0
    return np.round(rgb * alpha + bg * (1 - alpha)).astype(np.uint8)


# -- marks over a render ---------------------------------------------------------------------
#: opacity of a mark hidden behind the surface (seen through it), and of a triangle's tint
HIDDEN_OPACITY = 0.35
TINT_OPACITY = 0.55
#: a mark is in sight when the surface drawn near it is not nearer than this fraction
DEPTH_SLACK = 0.02
#: radius in pixels of a drawn point, and of the window searched for the surface's depth
POINT_RADIUS = 3.5
DEPTH_WINDOW = 2
#: segments longer than this many pixels are split so each piece is hidden or seen alone
PIECE = 6.0
#: at most this many segments are split (beyond, each is judged by its middle)
SPLIT_LIMIT = 4000


class Marks(Protocol):
    """What draw_marks reads of one set of marks (validation.highlights.Highlight has it).

    color "#rrggbb"; width of lines in pixels; loops: closed polylines (k, 3); segments
    (S, 2, 3); points (P, 3); triangles (T, 3, 3) tinted; normals (N, 2, 3) drawn as lines.
    """

    color: str
    width: float
    loops: list[np.ndarray]
    segments: np.ndarray
    points: np.ndarray
    triangles: np.ndarray
    normals: np.ndarray


def project(camera: Camera, size: tuple[int, int], points: np.ndarray) -> tuple[
    np.ndarray, np.ndarray
]:
    """Pixel positions (K, 2) (x right, y down, pixel centres at .5) and depths (K,) of
    points seen by a perspective camera filling `size` (its fov vertical, as pyrender's)."""
    width, height = size
    world_to_camera = np.linalg.inv(camera.matrix())
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    local = p @ world_to_camera[:3, :3].T + world_to_camera[:3, 3]
    depth = -local[:, 2]
    focal = (height / 2.0) / math.tan(math.radians(camera.fov) / 2.0)
    safe = np.where(depth > 0, depth, np.nan)
    x = width / 2.0 + focal * local[:, 0] / safe
    y = height / 2.0 - focal * local[:, 1] / safe
    return np.stack([x, y], axis=1), depth


def _rgb(color: str) -> tuple[int, int, int]:
    from PIL import ImageColor

    return ImageColor.getrgb(color)[:3]


class _Sight:
    """Whether projected points are in front of the rendered surface (from its depths)."""

    def __init__(self, depth: np.ndarray, camera: Camera) -> None:
        from scipy.ndimage import maximum_filter

        # the farthest surface near each pixel; empty pixels (0) count as infinitely far
        far = np.where(depth > 0, depth, np.inf).astype(np.float64)
        self.far = maximum_filter(far, size=2 * DEPTH_WINDOW + 1, mode="nearest")
        self.near = camera.near
        self.height, self.width = depth.shape

    def seen(self, xy: np.ndarray, depth: np.ndarray) -> np.ndarray:
        """(K,) True where the point is on or in front of the surface drawn at its pixel."""
        col = np.clip(np.floor(np.nan_to_num(xy[:, 0], nan=-1)), 0, self.width - 1).astype(int)
        row = np.clip(np.floor(np.nan_to_num(xy[:, 1], nan=-1)), 0, self.height - 1).astype(int)
        return depth * (1 - DEPTH_SLACK) <= self.far[row, col]

    def usable(self, depth: np.ndarray) -> np.ndarray:
        """(K,) in front of the camera's near plane."""
        return np.isfinite(depth) & (depth > self.near)


def _split(segments: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """Segments (S, 2, 3) cut into pieces about PIECE pixels long on screen (xy (S, 2, 2))."""
    if len(segments) == 0 or len(segments) > SPLIT_LIMIT:
        return segments
    pixels = np.linalg.norm(np.nan_to_num(xy[:, 1] - xy[:, 0]), axis=1)
    counts = np.clip(np.ceil(pixels / PIECE), 1, 64).astype(int)
    owner = np.repeat(np.arange(len(segments)), counts)
    step = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    t0 = (step / counts[owner])[:, None]
    t1 = ((step + 1) / counts[owner])[:, None]
    a, b = segments[owner, 0], segments[owner, 1]
    return np.stack([a + (b - a) * t0, a + (b - a) * t1], axis=1)


def draw_marks(
    color: np.ndarray, depth: np.ndarray, camera: Camera, marks: Sequence[Marks]
) -> np.ndarray:
    """RGB uint8: `marks` drawn over a render (its colour and depth, seen by `camera`).

    What the surface hides is drawn faintly (HIDDEN_OPACITY), what is in sight in the full
    colour; triangles are tinted (TINT_OPACITY) with full-colour outlines. Lines are not
    smoothed, so a mark in sight has exactly its colour. Earlier marks are drawn on top.
    """
    from PIL import Image, ImageDraw

    height, width = depth.shape
    base = Image.fromarray(np.ascontiguousarray(color[..., :3])).convert("RGBA")
    sight = _Sight(depth, camera)
    size = (width, height)
    layers = {False: Image.new("RGBA", size), True: Image.new("RGBA", size)}
    pens = {key: ImageDraw.Draw(layer) for key, layer in layers.items()}

    def pen_color(mark: Marks, seen: bool, alpha: float = 1.0) -> tuple[int, int, int, int]:
        opacity = alpha if seen else alpha * HIDDEN_OPACITY
        return (*_rgb(mark.color), round(255 * opacity))

    # the first marks (the worst findings) are drawn last, on top
    marks = list(marks)[::-1]
    for mark in marks:
        # tinted triangles, farthest first
        tri = np.asarray(mark.triangles, dtype=np.float64).reshape(-1, 3, 3)
        if len(tri):
            xy, d = project(camera, size, tri.reshape(-1, 3))
            xy, d = xy.reshape(-1, 3, 2), d.reshape(-1, 3)
            centre_xy, centre_d = project(camera, size, tri.mean(axis=1))
            ok = sight.usable(d).all(axis=1)
            seen = sight.seen(centre_xy, centre_d)
            for i in np.argsort(-centre_d):
                if ok[i]:
                    corners = [tuple(p) for p in xy[i]]
                    pen = pens[bool(seen[i])]
                    pen.polygon(corners, fill=pen_color(mark, seen[i], TINT_OPACITY),
                                outline=pen_color(mark, seen[i]))
    for mark in marks:
        lines = [geometry.loop_segments(mark.loops), np.asarray(mark.segments).reshape(-1, 2, 3),
                 np.asarray(mark.normals).reshape(-1, 2, 3)]
        segments = np.concatenate([np.asarray(x, dtype=np.float64) for x in lines])
        if len(segments):
            xy, _ = project(camera, size, segments.reshape(-1, 3))
            segments = _split(segments, xy.reshape(-1, 2, 2))
            xy, d = project(camera, size, segments.reshape(-1, 3))
            xy, d = xy.reshape(-1, 2, 2), d.reshape(-1, 2)
            mid_xy, mid_d = project(camera, size, segments.mean(axis=1))
            ok = sight.usable(d).all(axis=1)
            seen = sight.seen(mid_xy, mid_d)
            line_width = max(1, round(mark.width))
            for i in np.flatnonzero(ok):
                pens[bool(seen[i])].line([tuple(p) for p in xy[i]],
                                         fill=pen_color(mark, seen[i]), width=line_width)
                if line_width > 2:  # round the joints of thick lines
                    for p in xy[i]:
                        r = line_width / 2 - 0.5
                        pens[bool(seen[i])].ellipse(
                            [p[0] - r, p[1] - r, p[0] + r, p[1] + r], fill=pen_color(mark, seen[i])
                        )
        bases = np.asarray(mark.normals, dtype=np.float64).reshape(-1, 2, 3)[:, 0]
        points = np.concatenate([np.asarray(mark.points, dtype=np.float64).reshape(-1, 3), bases])
        if len(points):
            xy, d = project(camera, size, points)
            seen = sight.seen(xy, d)
            r = POINT_RADIUS
            for i in np.flatnonzero(sight.usable(d)):
                x, y = xy[i]
                pens[bool(seen[i])].ellipse([x - r, y - r, x + r, y + r],
                                            fill=pen_color(mark, seen[i]))
    out = Image.alpha_composite(base, layers[False])
    out = Image.alpha_composite(out, layers[True])
    return np.asarray(out.convert("RGB"))


#: legend strip: text colour, background, row height and swatch size in pixels
LEGEND_INK = (220, 225, 232)
LEGEND_BACK = (29, 35, 43)
LEGEND_ROW = 16
LEGEND_SWATCH = 10
LEGEND_FONT = 11


def with_legend(pixels: np.ndarray, entries: Sequence[tuple[str, str]]) -> np.ndarray:
    """RGB uint8: the picture with a strip below it saying what each colour marks.

    entries: (colour "#rrggbb", text) each; they flow left to right and wrap. The picture
    itself is left as it was (rows 0..H-1), so no mark is hidden by the legend.
    """
    from PIL import Image, ImageDraw, ImageFont

    height, width = pixels.shape[:2]
    if not entries:
        return pixels
    font = ImageFont.load_default(size=LEGEND_FONT)
    pad = 6
    places, x, row = [], pad, 0
    for color, text in entries:
        w = LEGEND_SWATCH + 4 + int(font.getlength(text)) + 12
        if x + w > width - pad and x > pad:
            x, row = pad, row + 1
        places.append((x, row, color, text))
        x += w
    strip = (row + 1) * LEGEND_ROW + 4
    image = Image.new("RGB", (width, height + strip), LEGEND_BACK)
    image.paste(Image.fromarray(np.ascontiguousarray(pixels[..., :3])), (0, 0))
    pen = ImageDraw.Draw(image)
    for x, row, color, text in places:
        top = height + 3 + row * LEGEND_ROW
        swatch_top = top + (LEGEND_ROW - LEGEND_SWATCH) // 2
        pen.rectangle([x, swatch_top, x + LEGEND_SWATCH - 1, swatch_top + LEGEND_SWATCH - 1],
                      fill=_rgb(color))
        pen.text((x + LEGEND_SWATCH + 4, top + 1), text, fill=LEGEND_INK, font=font)
    return np.asarray(image)
