"""meshgen: the indexed `Mesh` type and the generators that make one."""

from meshgen.bezier import bezier_patch_mesh, read_patch, teapot, tessellate
from meshgen.errors import MeshgenError, ParameterError
from meshgen.mesh import Mesh, WeldedTopology, concatenate, vertex_normals
from meshgen.shapes import box, cone, cube, cylinder, plane, sphere, torus

__version__ = "0.1.0"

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
