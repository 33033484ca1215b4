"""File formats, one module each, registered by extension for `read_mesh` and `write_mesh`."""

from exporters import threed  # noqa: F401  (registers itself)
from exporters import gltf  # noqa: F401  (registers itself)
from exporters.registry import (
    Format,
    format_for,
    formats,
    read_mesh,
    register,
    write_mesh,
    write_scene,
)

__all__ = ["Format", "format_for", "formats", "read_mesh", "register", "write_mesh", "write_scene"]
