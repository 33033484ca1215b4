"""`cone`: a base disc on y = 0 and a side up to the apex, with the true side normals."""

from __future__ import annotations

import numpy as np

from meshgen import parameters
from meshgen.mesh import Mesh
from meshgen.shapes import _grid


def disc(
    y: float, radius: float, slices: int, facing_up: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A flat fan: a centre vertex and `slices` rim vertices at height y, facing +Y or -Y.

    Texture coordinates map the disc into [0, 1]^2, upright seen from the side it faces
    (u along +X; v along -Z from above, along +Z from below).
    Returns positions, normals, uvs (float64) and triangles (int64, offset 0).
    """
    angle = 2 * np.pi * np.arange(slices) / slices
    sin_a, cos_a = np.sin(angle), np.cos(angle)
    rim = np.stack([radius * sin_a, np.full(slices, y), radius * cos_a], axis=1)
    positions = np.concatenate([[[0.0, y, 0.0]], rim])
    normal = [0.0, 1.0 if facing_up else -1.0, 0.0]
    normals = np.tile(normal, (slices + 1, 1))
    v_sign = -1.0 if facing_up else 1.0
    uvs = np.concatenate([[[0.5, 0.5]], np.stack([0.5 + sin_a / 2, 0.5 + v_sign * cos_a / 2], 1)])
    j = np.arange(slices)
    nxt = (j + 1) % slices
    if facing_up:
        tris = np.stack([np.zeros(slices, np.int64), j + 1, nxt + 1], axis=1)
    else:
        tris = np.stack([np.zeros(slices, np.int64), nxt + 1, j + 1], axis=1)
    return positions, normals, uvs, tris


def cone(
    radius: float,
    height: float,
    slices: int,
    stacks: int,
    *,
    max_vertices: int | None = None,
) -> Mesh:
    """A cone with its base disc on y = 0 (facing -Y) and its apex at y = height.

    Side normal at angle a: normalize(h sin a, R, h cos a). The apex has one vertex per
    slice, with the normal and u of the slice centre, so the tip is not one averaged spike
    and no triangle is degenerate. Side u = a / 2pi, v = y / height; the base disc is
    mapped flat into [0, 1]^2.
    Vertices: (slices+1) + stacks*(slices+1) + slices; triangles: 2*slices*stacks.
    """
    radius = parameters.positive("radius", radius)
    height = parameters.positive("height", height)
    slices = parameters.count("slices", slices, 3)
    stacks = parameters.count("stacks", stacks, 1)
    parameters.budget((slices + 1) * (stacks + 1) + slices, max_vertices)

    base = disc(0.0, radius, slices, facing_up=False)
    cols = slices + 1
    side_start = len(base[0])
    apex_start = side_start + stacks * cols
    last_ring = apex_start - cols
    count = apex_start + slices
    positions, normals, uvs, triangles = _grid.mesh_arrays(count, 2 * slices * stacks)
    for out, part in zip((positions, normals, uvs, triangles), base):
        out[: len(part)] = part

    # one row pattern per grid (trigonometry once per column), scaled or copied per ring
    angle = _grid.slice_angles(slices)
    level = np.arange(stacks) / stacks  # rows 0 .. stacks-1; the apex row is separate
    column = np.zeros((cols, 3))
    column[:, 0], column[:, 2] = np.sin(angle), np.cos(angle)
    _grid.close_seam(column[None], slices)
    side = slice(side_start, apex_start)
    grid = positions[side].reshape(stacks, cols, 3)
    _grid.scale_rows(grid, radius * (1.0 - level), column)
    grid[..., 1] = (height * level).astype(np.float32)[:, None]
    # the base rim is the side's first ring, bit for bit, so welding joins them exactly
    positions[1 : slices + 1] = grid[0, :slices]

    def side_normal(a: np.ndarray) -> np.ndarray:
        n = np.stack([height * np.sin(a), np.full_like(a, radius), height * np.cos(a)], axis=-1)
        return n / np.hypot(height, radius)

    ring_normal = side_normal(angle)
    _grid.close_seam(ring_normal[None], slices)
    _grid.fill_rows(normals[side].reshape(stacks, cols, 3), ring_normal)
    _grid.uv_grid(uvs[side].reshape(stacks, cols, 2), angle / (2 * np.pi), level)

    centres = (np.arange(slices) + 0.5) / slices
    positions[apex_start:] = (0.0, height, 0.0)
    normals[apex_start:] = side_normal(2 * np.pi * centres)
    uvs[apex_start:, 0], uvs[apex_start:, 1] = centres, 1.0

    j = np.arange(slices, dtype=np.uint32)
    band = triangles[slices : slices + 2 * slices * (stacks - 1)]
    _grid.grid_triangles(stacks - 1, slices, offset=side_start, out=band)
    triangles[slices + len(band) :] = np.stack(
        [last_ring + j, last_ring + j + 1, apex_start + j], axis=1
    )
    return Mesh(positions, triangles, normals, uvs, name="cone", _owned=True)
