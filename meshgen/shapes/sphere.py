"""`sphere`: a UV sphere with equirectangular texture coordinates and per-slice pole vertices."""

from __future__ import annotations

import numpy as np

from meshgen import parameters
from meshgen.mesh import Mesh
from meshgen.shapes import _grid


def sphere(
    radius: float, slices: int, stacks: int, *, max_vertices: int | None = None
) -> Mesh:
    """A sphere centred at the origin: `slices` around Y, `stacks` from pole to pole.

    Point at longitude theta and latitude phi: r * (cos phi sin theta, sin phi,
    cos phi cos theta), its normal the same unit vector; u = theta / 2pi (u = 0 and u = 1
    both exist on the seam at +Z), v = phi / pi + 1/2. Each pole has one vertex per
    slice with u at the slice centre, so no triangle is degenerate.
    Vertices: 2*slices + (stacks-1)*(slices+1); triangles: 2*slices*(stacks-1).
    """
    radius = parameters.positive("radius", radius)
    slices = parameters.count("slices", slices, 3)
    stacks = parameters.count("stacks", stacks, 2)
    rings = stacks - 1
    cols = slices + 1
    count = 2 * slices + rings * cols
    parameters.budget(count, max_vertices)

    # the trigonometry is done once per column and once per ring; each grid is one row
    # pattern scaled or copied per ring, written straight into the mesh's float32 arrays
    theta = _grid.slice_angles(slices)
    column = np.zeros((cols, 3))
    column[:, 0], column[:, 2] = np.sin(theta), np.cos(theta)
    column[slices] = column[0]  # the seam: identical points
    phi = -np.pi / 2 + np.pi * np.arange(1, stacks) / stacks  # latitudes of inner rings

    positions, normals, uvs, triangles = _grid.mesh_arrays(count, 2 * slices * rings)
    ring = slice(slices, slices + rings * cols)
    grid = normals[ring].reshape(rings, cols, 3)
    _grid.scale_rows(grid, np.cos(phi), column)
    grid[..., 1] = np.sin(phi).astype(np.float32)[:, None]
    normals[:slices] = (0.0, -1.0, 0.0)
    normals[ring.stop :] = (0.0, 1.0, 0.0)
    np.multiply(normals, np.float32(radius), out=positions)  # a unit sphere's normals

    centres = (np.arange(slices) + 0.5) / slices
    _grid.uv_grid(uvs[ring].reshape(rings, cols, 2), theta / (2 * np.pi),
                  np.arange(1, stacks) / stacks)
    uvs[:slices, 0], uvs[:slices, 1] = centres, 0.0
    uvs[ring.stop :, 0], uvs[ring.stop :, 1] = centres, 1.0

    first_ring = slices
    last_ring = slices + (rings - 1) * cols
    top_start = ring.stop
    j = np.arange(slices, dtype=np.uint32)
    triangles[:slices] = np.stack([j, first_ring + j + 1, first_ring + j], axis=1)
    _grid.grid_triangles(rings - 1, slices, offset=first_ring, out=triangles[slices:-slices])
    triangles[-slices:] = np.stack([last_ring + j, last_ring + j + 1, top_start + j], axis=1)
    return Mesh(positions, triangles, normals, uvs, name="sphere", _owned=True)
