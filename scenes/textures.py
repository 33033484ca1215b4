"""Whether a scene's texture can be used: the file is there and Pillow can decode it."""

from __future__ import annotations

from pathlib import Path

from meshgen.errors import MeshgenError

#: what a reader may do about a missing texture: refuse the scene, or warn and draw without
MISSING_TEXTURES = ("error", "warn")


class MissingTextureError(MeshgenError):
    """The texture file does not exist (a reader may only warn about this one)."""


def check_texture(path: Path, name: str) -> None:
    """Raise MissingTextureError when `path` is not a file, MeshgenError when it is not an image.

    `name` is the texture as the scene wrote it; the caller adds file and element.
    """
    if not path.is_file():
        raise MissingTextureError(f"texture {name!r} not found (looked for {path})")
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(path) as image:
            image.verify()
    except (UnidentifiedImageError, OSError, SyntaxError, ValueError) as exc:
        reason = "it is empty" if path.stat().st_size == 0 else type(exc).__name__
        raise MeshgenError(f"texture {name!r} is not a readable image ({reason})") from None
