"""meshgen: the indexed `Mesh` type and the generators that make one."""

from meshgen.errors import MeshgenError, ParameterError
from meshgen.mesh import Mesh, WeldedTopology, vertex_normals
from meshgen.shapes import box, cone, cube, cylinder, plane, sphere, torus

__version__ = "0.1.0"

__all__ = [
    "Mesh",
    "MeshgenError",
    "ParameterError",
    "WeldedTopology",
    "box",
    "cone",
    "cube",
    "cylinder",
    "plane",
    "sphere",
    "torus",
    "vertex_normals",
]
