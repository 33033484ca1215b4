"""File formats, one module each, registered by extension for `read_mesh` and `write_mesh`."""

from meshgen.exporters import gltf, preview, threed, trimesh_io, usd  # noqa: F401  (each registers itself)
from meshgen.exporters.registry import (
    Format,
    format_for,
    formats,
    read_mesh,
    register,
    write_mesh,
    write_scene,
)

__all__ = ["Format", "format_for", "formats", "read_mesh", "register", "write_mesh", "write_scene"]
