"""Rendered frames and their compositing: a Frame, a render put over a background, flattened."""

from __future__ import annotations

import io
from dataclasses import dataclass

import numpy as np
from meshgen.exporters._preview_options import RGBA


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
        from PIL import Image

        buffer = io.BytesIO()
        Image.fromarray(self.color).save(buffer, format="PNG")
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
