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

    theta = _grid.slice_angles(slices)[None, :]  # columns: around Y
    phi = _grid.slice_angles(stacks)[:, None]  # rows: around the tube
    normals = np.empty((stacks + 1, slices + 1, 3))
    normals[..., 0] = np.cos(phi) * np.sin(theta)
    normals[..., 1] = np.sin(phi)
    normals[..., 2] = np.cos(phi) * np.cos(theta)
    normals[:, slices] = normals[:, 0]
    normals[stacks] = normals[0]
    ring = np.empty_like(normals)
    ring[..., 0] = np.sin(theta)
    ring[..., 1] = 0.0
    ring[..., 2] = np.cos(theta)
    ring[:, slices] = ring[:, 0]
    positions = major * ring + minor * normals
    uvs = np.empty((stacks + 1, slices + 1, 2))
    uvs[..., 0] = theta / (2 * np.pi)
    uvs[..., 1] = phi / (2 * np.pi)
    return Mesh(
        positions.reshape(-1, 3),
        _grid.grid_triangles(stacks, slices),
        normals.reshape(-1, 3),
        uvs.reshape(-1, 2),
        name="torus",
    )
