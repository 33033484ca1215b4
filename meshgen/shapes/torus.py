"""`torus`: a ring about the Y axis, lying on XZ, with analytic normals and a UV grid."""

from __future__ import annotations

import numpy as np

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
    major = _grid.positive("major_radius", major_radius)
    minor = _grid.positive("minor_radius", minor_radius)
    if minor >= major:
        raise ParameterError(
            f"minor_radius must be smaller than major_radius, got {minor_radius!r} >= "
            f"{major_radius!r}"
        )
    slices = _grid.count("slices", slices, 3)
    stacks = _grid.count("stacks", stacks, 3)
    _grid.budget((slices + 1) * (stacks + 1), max_vertices)

    # trigonometry once per column and per row (float64), seams copied so they are
    # identical; the grids are outer products written straight into float32
    theta = _grid.slice_angles(slices)
    phi = _grid.slice_angles(stacks)
    sin_t, cos_t = np.sin(theta), np.cos(theta)
    sin_t[slices], cos_t[slices] = sin_t[0], cos_t[0]
    sin_p, cos_p = np.sin(phi)[:, None], np.cos(phi)[:, None]
    sin_p[stacks], cos_p[stacks] = sin_p[0], cos_p[0]
    shape = (stacks + 1, slices + 1)
    count = shape[0] * shape[1]
    normals = np.empty((count, 3), dtype=np.float32)
    positions = np.empty((count, 3), dtype=np.float32)
    uvs = np.empty((count, 2), dtype=np.float32)
    n = normals.reshape(*shape, 3)
    p = positions.reshape(*shape, 3)
    np.multiply(cos_p, sin_t, out=n[..., 0], casting="same_kind")
    n[..., 1] = sin_p
    np.multiply(cos_p, cos_t, out=n[..., 2], casting="same_kind")
    tube = major + minor * cos_p  # distance from the Y axis, per row
    np.multiply(tube, sin_t, out=p[..., 0], casting="same_kind")
    p[..., 1] = minor * sin_p
    np.multiply(tube, cos_t, out=p[..., 2], casting="same_kind")
    t = uvs.reshape(*shape, 2)
    t[..., 0] = theta / (2 * np.pi)
    t[..., 1] = phi[:, None] / (2 * np.pi)
    return Mesh(
        positions, _grid.grid_triangles(stacks, slices), normals, uvs, name="torus", _owned=True
    )
