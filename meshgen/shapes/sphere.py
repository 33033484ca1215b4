"""`sphere`: a UV sphere with equirectangular texture coordinates and per-slice pole vertices."""

from __future__ import annotations

import numpy as np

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
    radius = _grid.positive("radius", radius)
    slices = _grid.count("slices", slices, 3)
    stacks = _grid.count("stacks", stacks, 2)
    rings = stacks - 1
    _grid.budget(2 * slices + rings * (slices + 1), max_vertices)

    theta = _grid.slice_angles(slices)
    phi = -np.pi / 2 + np.pi * np.arange(1, stacks) / stacks  # latitudes of inner rings
    cos_phi, sin_phi = np.cos(phi)[:, None], np.sin(phi)[:, None]
    unit = np.empty((rings, slices + 1, 3))
    unit[..., 0] = cos_phi * np.sin(theta)
    unit[..., 1] = sin_phi
    unit[..., 2] = cos_phi * np.cos(theta)
    _grid.close_seam(unit, slices)
    ring_uv = np.empty((rings, slices + 1, 2))
    ring_uv[..., 0] = theta / (2 * np.pi)
    ring_uv[..., 1] = (np.arange(1, stacks) / stacks)[:, None]

    centres = (np.arange(slices) + 0.5) / slices
    bottom_uv = np.stack([centres, np.zeros(slices)], axis=1)
    top_uv = np.stack([centres, np.ones(slices)], axis=1)
    bottom = np.tile([0.0, -1.0, 0.0], (slices, 1))
    top = np.tile([0.0, 1.0, 0.0], (slices, 1))

    normals = np.concatenate([bottom, unit.reshape(-1, 3), top])
    uvs = np.concatenate([bottom_uv, ring_uv.reshape(-1, 2), top_uv])

    first_ring = slices
    last_ring = slices + (rings - 1) * (slices + 1)
    top_start = slices + rings * (slices + 1)
    j = np.arange(slices)
    bottom_tris = np.stack([j, first_ring + j + 1, first_ring + j], axis=1)
    top_tris = np.stack([last_ring + j, last_ring + j + 1, top_start + j], axis=1)
    band_tris = _grid.grid_triangles(rings - 1, slices, offset=first_ring)
    triangles = np.concatenate([bottom_tris, band_tris, top_tris])
    return Mesh(radius * normals, triangles, normals, uvs, name="sphere")
