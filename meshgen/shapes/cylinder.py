"""`cylinder`: a side of `stacks` bands and, unless open-ended, two capping discs."""

from __future__ import annotations

import numpy as np

from meshgen import parameters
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
    radius = parameters.positive("radius", radius)
    height = parameters.positive("height", height)
    slices = parameters.count("slices", slices, 3)
    stacks = parameters.count("stacks", stacks, 1)
    caps = 0 if open_ended else 2 * (slices + 1)
    parameters.budget((stacks + 1) * (slices + 1) + caps, max_vertices)

    cols = slices + 1
    side_count = (stacks + 1) * cols
    side_triangles = 2 * slices * stacks
    positions, normals, uvs, triangles = _grid.mesh_arrays(
        side_count + caps, side_triangles + (0 if open_ended else 2 * slices)
    )

    # the side: one row pattern per grid (trigonometry once per column) copied per ring
    angle = _grid.slice_angles(slices)
    level = np.arange(stacks + 1) / stacks
    unit = np.stack([np.sin(angle), np.zeros_like(angle), np.cos(angle)], axis=-1)
    unit[slices] = unit[0]
    _grid.fill_rows(normals[:side_count].reshape(stacks + 1, cols, 3), unit)
    grid = positions[:side_count].reshape(stacks + 1, cols, 3)
    _grid.fill_rows(grid, radius * unit)
    grid[..., 1] = (height * (level - 0.5)).astype(np.float32)[:, None]
    _grid.uv_grid(uvs[:side_count].reshape(stacks + 1, cols, 2), angle / (2 * np.pi), level)
    _grid.grid_triangles(stacks, slices, out=triangles[:side_triangles])

    if not open_ended:
        start, first = side_count, side_triangles
        for y, facing_up in ((height / 2, True), (-height / 2, False)):
            cap = disc(y, radius, slices, facing_up=facing_up)
            end = start + len(cap[0])
            positions[start:end], normals[start:end], uvs[start:end] = cap[:3]
            # the rim is the side's own edge row, bit for bit, so welding joins them exactly
            rim_row = stacks if facing_up else 0
            positions[start + 1 : end] = grid[rim_row, :slices]
            positions[start, 1] = grid[rim_row, 0, 1]
            triangles[first : first + slices] = cap[3] + start
            start, first = end, first + slices
    return Mesh(positions, triangles, normals, uvs, name="cylinder", _owned=True)
