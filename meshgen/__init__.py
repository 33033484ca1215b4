"""meshgen: the indexed `Mesh` type and the generators that make one.

The names below are imported on first use (PEP 562), so that `import meshgen` (and
`meshgen --version`) does not load NumPy; `from meshgen import sphere` works as ever.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from meshgen import lazy

__version__ = "0.1.0"

#: the module that defines each public name
_HOMES = {
    "meshgen.bezier": ("bezier_patch_mesh", "read_patch", "teapot", "tessellate"),
    "meshgen.errors": ("MeshgenError", "ParameterError"),
    "meshgen.mesh": ("Mesh", "WeldedTopology", "concatenate", "vertex_normals"),
    "meshgen.shapes": ("box", "cone", "cube", "cylinder", "plane", "sphere", "torus"),
}

__all__ = [
    "Mesh",
    "MeshgenError",
    "ParameterError",
    "WeldedTopology",
    "bezier_patch_mesh",
    "box",
    "concatenate",
    "cone",
    "cube",
    "cylinder",
    "plane",
    "read_patch",
    "sphere",
    "teapot",
    "tessellate",
    "torus",
    "vertex_normals",
]


__getattr__, __dir__ = lazy.exports(__name__, _HOMES)

if TYPE_CHECKING:
    from meshgen.bezier import bezier_patch_mesh, read_patch, teapot, tessellate
    from meshgen.errors import MeshgenError, ParameterError
    from meshgen.mesh import Mesh, WeldedTopology, concatenate, vertex_normals
    from meshgen.shapes import box, cone, cube, cylinder, plane, sphere, torus
