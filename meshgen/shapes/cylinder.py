"""`cylinder`: a side of `stacks` bands and, unless open-ended, two capping discs."""

from __future__ import annotations

import numpy as np

from meshgen.mesh import Mesh
from meshgen.shapes import _grid
from meshgen.shapes.cone import disc


def cylinder(
    radius: float,
    height: float,
    slices: int,
    stacks: int = 1,
    *,
    open_ended: bool = False,
    max_vertices: int | None = None,
) -> Mesh:
    """A cylinder about the Y axis, centred at the origin (y from -height/2 to height/2).

    Side normals (sin a, 0, cos a), u = a / 2pi, v = (y + height/2) / height; the caps
    are flat discs facing +Y and -Y, mapped into [0, 1]^2. `open_ended=True` leaves
    the caps off (an open mesh: validate it with the `open` expectation).
    Vertices: (stacks+1)*(slices+1) + 2*(slices+1) with caps; triangles: 2*slices*stacks
    + 2*slices with caps.
    """
    radius = _grid.positive("radius", radius)
    height = _grid.positive("height", height)
    slices = _grid.count("slices", slices, 3)
    stacks = _grid.count("stacks", stacks, 1)
    caps = 0 if open_ended else 2 * (slices + 1)
    _grid.budget((stacks + 1) * (slices + 1) + caps, max_vertices)

    angle = _grid.slice_angles(slices)
    level = np.arange(stacks + 1) / stacks
    unit = np.stack([np.sin(angle), np.zeros_like(angle), np.cos(angle)], axis=-1)
    unit[slices] = unit[0]
    normals = np.broadcast_to(unit, (stacks + 1, slices + 1, 3)).copy()
    positions = radius * normals
    positions[..., 1] = (height * (level - 0.5))[:, None]
    uvs = np.empty((stacks + 1, slices + 1, 2))
    uvs[..., 0] = angle / (2 * np.pi)
    uvs[..., 1] = level[:, None]

    parts = [
        (
            positions.reshape(-1, 3),
            normals.reshape(-1, 3),
            uvs.reshape(-1, 2),
            _grid.grid_triangles(stacks, slices),
        )
    ]
    if not open_ended:
        parts.append(disc(height / 2, radius, slices, facing_up=True))
        parts.append(disc(-height / 2, radius, slices, facing_up=False))
    offsets = np.cumsum([0] + [len(p[0]) for p in parts[:-1]])
    f32 = np.float32
    return Mesh(
        np.concatenate([p[0] for p in parts], dtype=f32),
        np.concatenate([p[3] + off for p, off in zip(parts, offsets)], dtype=np.uint32,
                       casting="unsafe"),
        np.concatenate([p[1] for p in parts], dtype=f32),
        np.concatenate([p[2] for p in parts], dtype=f32),
        name="cylinder",
        _owned=True,
    )
