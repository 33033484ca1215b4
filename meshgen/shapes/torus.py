"""`torus`: a ring about the Y axis, lying on XZ, with analytic normals and a UV grid."""

from __future__ import annotations

import numpy as np

from meshgen import parameters
from meshgen.errors import ParameterError
from meshgen.mesh import Mesh
from meshgen.shapes import _grid


def torus(
    major_radius: float,
    minor_radius: float,
    slices: int,
    stacks: int,
    *,
    max_vertices: int | None = None,
) -> Mesh:
    """A torus centred at the origin around the Y axis.

    `slices` segments around Y (angle theta), `stacks` around the tube (angle phi):
    point ((R + r cos phi) sin theta, r sin phi, (R + r cos phi) cos theta), normal
    (cos phi sin theta, sin phi, cos phi cos theta); u = theta / 2pi, v = phi / 2pi,
    both seams duplicated. Vertices: (slices+1)*(stacks+1); triangles: 2*slices*stacks.
    """
    major = parameters.positive("major_radius", major_radius)
    minor = parameters.positive("minor_radius", minor_radius)
    if minor >= major:
        raise ParameterError(
            f"minor_radius must be smaller than major_radius, got {minor_radius!r} >= "
            f"{major_radius!r}"
        )
    slices = parameters.count("slices", slices, 3)
    stacks = parameters.count("stacks", stacks, 3)
    parameters.budget((slices + 1) * (stacks + 1), max_vertices)

    # trigonometry once per column and per row, seams copied so they are identical; each
    # grid is one row pattern scaled or copied per row, written straight into float32
    theta = _grid.slice_angles(slices)
    phi = _grid.slice_angles(stacks)
    column = np.zeros((slices + 1, 3))
    column[:, 0], column[:, 2] = np.sin(theta), np.cos(theta)
    column[slices] = column[0]
    sin_p, cos_p = np.sin(phi), np.cos(phi)
    sin_p[stacks], cos_p[stacks] = sin_p[0], cos_p[0]
    shape = (stacks + 1, slices + 1)
    count = shape[0] * shape[1]
    positions, normals, uvs, triangles = _grid.mesh_arrays(count, 2 * slices * stacks)
    n = normals.reshape(*shape, 3)
    _grid.scale_rows(n, cos_p, column)
    n[..., 1] = sin_p.astype(np.float32)[:, None]
    p = positions.reshape(*shape, 3)
    _grid.scale_rows(p, major + minor * cos_p, column)  # distance from the Y axis, per row
    p[..., 1] = (minor * sin_p).astype(np.float32)[:, None]
    _grid.uv_grid(uvs.reshape(*shape, 2), theta / (2 * np.pi), phi / (2 * np.pi))
    _grid.grid_triangles(stacks, slices, out=triangles)
    return Mesh(positions, triangles, normals, uvs, name="torus", _owned=True)
