"""`box`: six subdivided faces with per-face normals and the seed's 3x2 texture atlas."""

from __future__ import annotations

import numpy as np

from meshgen import parameters
from meshgen.mesh import Mesh
from meshgen.shapes.plane import sheet, sheets

#: The 3x2 atlas, one face per cell of a texture image (u right, v up, (0, 0) lower left):
#:
#:     v 1   +------+------+------+
#:           |  +Z  |  +X  |  -Z  |      top row: front, right, back
#:     v 1/2 +------+------+------+
#:           |  -X  |  +Y  |  -Y  |      bottom row: left, top, bottom
#:     v 0   +------+------+------+
#:          u 0   u 1/3  u 2/3   u 1
#:
#: Each face's image is upright seen from outside: the four sides have +Y up, the top
#: has -Z up and the bottom +Z up.
ATLAS = {
    "+Z": (0, 1),
    "+X": (1, 1),
    "-Z": (2, 1),
    "-X": (0, 0),
    "+Y": (1, 0),
    "-Y": (2, 0),
}


def box(
    x: float,
    y: float | None = None,
    z: float | None = None,
    divisions: int = 1,
    *,
    max_vertices: int | None = None,
) -> Mesh:
    """A box of size x by y by z centred at the origin, each face divisions x divisions quads.

    `box(size)` is a cube. Vertices are not shared between faces, so each face keeps its
    own normal and atlas cell (see ATLAS).
    """
    x = parameters.positive("x", x)
    y = x if y is None else parameters.positive("y", y)
    z = x if z is None else parameters.positive("z", z)
    divisions = parameters.count("divisions", divisions, 1)
    parameters.budget(6 * (divisions + 1) ** 2, max_vertices)
    hx, hy, hz = x / 2, y / 2, z / 2
    X, Y, Z = np.eye(3)
    faces = {
        # face: (centre, right edge, up edge) seen from outside; right x up is the normal
        "+Z": (hz * Z, x * X, y * Y),
        "+X": (hx * X, -z * Z, y * Y),
        "-Z": (-hz * Z, -x * X, y * Y),
        "-X": (-hx * X, z * Z, y * Y),
        "+Y": (hy * Y, x * X, -z * Z),
        "-Y": (-hy * Y, x * X, z * Z),
    }
    parts = []
    for key, (centre, right, up) in faces.items():
        col, row = ATLAS[key]
        parts.append(sheet(centre, right, up, (col / 3, row / 2), (1 / 3, 1 / 2)))
    return sheets(parts, divisions, name="box")


def cube(size: float, divisions: int = 1, *, max_vertices: int | None = None) -> Mesh:
    """A cube of side `size` (the 2021/22 course form `box size divisions`)."""
    size = parameters.positive("size", size)
    return box(size, size, size, divisions, max_vertices=max_vertices)
