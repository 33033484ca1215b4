"""meshgen: the indexed `Mesh` type and the generators that make one.

The names below are imported on first use (PEP 562), so that `import meshgen` (and
`meshgen --version`) does not load NumPy; `from meshgen import sphere` works as ever.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

#: public name -> the module that defines it
_HOMES = {
    "Mesh": "meshgen.mesh",
    "MeshgenError": "meshgen.errors",
    "ParameterError": "meshgen.errors",
    "WeldedTopology": "meshgen.mesh",
    "bezier_patch_mesh": "meshgen.bezier",
    "box": "meshgen.shapes",
    "concatenate": "meshgen.mesh",
    "cone": "meshgen.shapes",
    "cube": "meshgen.shapes",
    "cylinder": "meshgen.shapes",
    "plane": "meshgen.shapes",
    "read_patch": "meshgen.bezier",
    "sphere": "meshgen.shapes",
    "teapot": "meshgen.bezier",
    "tessellate": "meshgen.bezier",
    "torus": "meshgen.shapes",
    "vertex_normals": "meshgen.mesh",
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


def __getattr__(name: str) -> Any:
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module 'meshgen' has no attribute {name!r}")
    value = getattr(importlib.import_module(home), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_HOMES})


if TYPE_CHECKING:
    from meshgen.bezier import bezier_patch_mesh, read_patch, teapot, tessellate
    from meshgen.errors import MeshgenError, ParameterError
    from meshgen.mesh import Mesh, WeldedTopology, concatenate, vertex_normals
    from meshgen.shapes import box, cone, cube, cylinder, plane, sphere, torus
