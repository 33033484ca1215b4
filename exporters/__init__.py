"""File formats, one module each, looked up by extension for `read_mesh` and `write_mesh`.

Importing this package loads no format: the registry imports a format's module (and its
libraries) the first time that format is read or written (see registry.BUILT_IN).
"""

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
