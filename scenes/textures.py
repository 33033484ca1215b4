"""Whether a scene's texture can be used: a regular file that Pillow decodes completely."""

from __future__ import annotations

from pathlib import Path

from meshgen.confine import check_regular, shorten
from meshgen.errors import MeshgenError

#: what a reader may do about a missing texture: refuse the scene, or warn and draw without
MISSING_TEXTURES = ("error", "warn")


class MissingTextureError(MeshgenError):
    """The texture file does not exist (a reader may only warn about this one)."""


def check_texture(path: Path, name: str) -> None:
    """Raise MissingTextureError when `path` does not exist, MeshgenError when it is not a
    regular file or not an image that decodes completely (a truncated or corrupt image
    fails here, when the scene is read, not later in a writer).

    `name` is the texture as the scene wrote it; the caller adds file and element.
    """
    if not path.exists():
        raise MissingTextureError(f"texture {shorten(name)} not found (looked for {path})")
    check_regular(path, f"texture {shorten(name)}")
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(path) as image:
            image.verify()
        with Image.open(path) as image:  # verify() leaves the pixels undecoded: decode them
            image.load()
    except (UnidentifiedImageError, OSError, SyntaxError, ValueError,
            Image.DecompressionBombError) as exc:
        reason = "it is empty" if path.stat().st_size == 0 else type(exc).__name__
        raise MeshgenError(f"texture {shorten(name)} is not a readable image ({reason})") from None
