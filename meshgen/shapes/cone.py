"""`cone`: a base disc on y = 0 and a side up to the apex, with the true side normals."""

from __future__ import annotations

import numpy as np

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
    radius = _grid.positive("radius", radius)
    height = _grid.positive("height", height)
    slices = _grid.count("slices", slices, 3)
    stacks = _grid.count("stacks", stacks, 1)
    _grid.budget((slices + 1) * (stacks + 1) + slices, max_vertices)

    base = disc(0.0, radius, slices, facing_up=False)

    angle = _grid.slice_angles(slices)
    level = np.arange(stacks) / stacks  # rows 0 .. stacks-1; the apex row is separate
    ring_radius = radius * (1.0 - level)[:, None]
    side = np.empty((stacks, slices + 1, 3))
    side[..., 0] = ring_radius * np.sin(angle)
    side[..., 1] = (height * level)[:, None]
    side[..., 2] = ring_radius * np.cos(angle)
    _grid.close_seam(side, slices)

    def side_normal(a: np.ndarray) -> np.ndarray:
        n = np.stack([height * np.sin(a), np.full_like(a, radius), height * np.cos(a)], axis=-1)
        return n / np.hypot(height, radius)

    ring_normals = np.broadcast_to(side_normal(angle), side.shape).copy()
    _grid.close_seam(ring_normals, slices)
    ring_uv = np.empty((stacks, slices + 1, 2))
    ring_uv[..., 0] = angle / (2 * np.pi)
    ring_uv[..., 1] = level[:, None]

    centres = (np.arange(slices) + 0.5) / slices
    apex = np.tile([0.0, height, 0.0], (slices, 1))
    apex_normals = side_normal(2 * np.pi * centres)
    apex_uv = np.stack([centres, np.ones(slices)], axis=1)

    side_start = len(base[0])
    last_ring = side_start + (stacks - 1) * (slices + 1)
    apex_start = side_start + stacks * (slices + 1)
    j = np.arange(slices)
    band = _grid.grid_triangles(stacks - 1, slices, offset=side_start)
    tip = np.stack([last_ring + j, last_ring + j + 1, apex_start + j], axis=1)

    f32, u32 = np.float32, np.uint32
    return Mesh(
        np.concatenate([base[0], side.reshape(-1, 3), apex], dtype=f32),
        np.concatenate([base[3], band, tip], dtype=u32, casting="unsafe"),
        np.concatenate([base[1], ring_normals.reshape(-1, 3), apex_normals], dtype=f32),
        np.concatenate([base[2], ring_uv.reshape(-1, 2), apex_uv], dtype=f32),
        name="cone",
        _owned=True,
    )
