"""`plane` and the flat rectangular sheet that the plane and the box faces are made of."""

from __future__ import annotations

import numpy as np

from meshgen import parameters
from meshgen.mesh import Mesh
from meshgen.shapes import _grid

Sheet = tuple[np.ndarray, np.ndarray, np.ndarray, tuple[float, float], tuple[float, float]]


def sheet(
    center: np.ndarray,
    right: np.ndarray,
    up: np.ndarray,
    uv_origin: tuple[float, float] = (0.0, 0.0),
    uv_size: tuple[float, float] = (1.0, 1.0),
) -> Sheet:
    """A flat rectangle to be subdivided into quads by `sheets`.

    `right` and `up` are the full edge vectors as seen from the front; the front normal
    is right x up. The image is upright seen from the front: u grows along `right`,
    v along `up`, mapped into the rectangle `uv_origin` + [0, uv_size].
    """
    return (np.asarray(center, float), np.asarray(right, float), np.asarray(up, float),
            uv_origin, uv_size)


def sheets(parts: list[Sheet], divisions: int, name: str) -> Mesh:
    """One mesh of several sheets, each divisions x divisions quads with its own vertices.

    Each sheet's arrays are written straight into the mesh's float32/uint32 arrays:
    per grid one row pattern (a row of the sheet) copied or offset per row.
    """
    side = divisions + 1
    per_sheet = side * side
    count = per_sheet * len(parts)
    per_tris = 2 * divisions * divisions
    positions, normals, uvs, triangles = _grid.mesh_arrays(count, per_tris * len(parts))
    s = np.linspace(0.0, 1.0, side)  # rows follow `up`, columns `right`
    for k, (center, right, up, uv_origin, uv_size) in enumerate(parts):
        rows = slice(k * per_sheet, (k + 1) * per_sheet)
        grid = positions[rows].reshape(side, side, 3)
        # point (row t, column s) = center + (s - 1/2) right + (t - 1/2) up: the row
        # pattern, plus the up offset on the axes `up` moves along
        row = center + (s[:, None] - 0.5) * right
        _grid.fill_rows(grid, row)
        lift = (s[:, None] - 0.5) * up
        for axis in np.flatnonzero(up):
            if np.all(row[:, axis] == row[0, axis]):  # `right` does not move along it
                grid[..., axis] = (row[0, axis] + lift[:, axis]).astype(np.float32)[:, None]
            else:
                grid[..., axis] += lift[:, axis].astype(np.float32)[:, None]
        # the front normal right x up, written out: np.cross costs more than the fill
        normal = np.array([right[1] * up[2] - right[2] * up[1],
                           right[2] * up[0] - right[0] * up[2],
                           right[0] * up[1] - right[1] * up[0]])
        _grid.fill_rows(normals[rows].reshape(side, side, 3),
                        np.tile(normal / np.linalg.norm(normal), (side, 1)))
        _grid.uv_grid(uvs[rows].reshape(side, side, 2), uv_origin[0] + s * uv_size[0],
                      uv_origin[1] + s * uv_size[1])
    # every sheet's triangles are the first sheet's, shifted by the sheet's first vertex
    _grid.grid_triangles(divisions, divisions, out=triangles[:per_tris])
    if len(parts) > 1:
        shift = np.arange(1, len(parts), dtype=np.uint32) * np.uint32(per_sheet)
        np.add(triangles[:per_tris].reshape(1, -1), shift[:, None],
               out=triangles[per_tris:].reshape(len(parts) - 1, -1))
    return Mesh(positions, triangles, normals, uvs, name=name, _owned=True)


def plane(
    size: float,
    divisions: int = 1,
    *,
    two_sided: bool = False,
    max_vertices: int | None = None,
) -> Mesh:
    """A square of side `size` on XZ, centred at the origin, facing +Y.

    divisions x divisions quads; u grows along +X and v along -Z (the image is upright
    seen from above with -Z at the top). `two_sided=True` adds the seed's back face:
    the same square facing -Y with its own vertices (the image upright seen from below).
    """
    size = parameters.positive("size", size)
    divisions = parameters.count("divisions", divisions, 1)
    per_side = (divisions + 1) ** 2
    parameters.budget(per_side * (2 if two_sided else 1), max_vertices)
    front = sheets([sheet(np.zeros(3), np.array([size, 0, 0.0]), np.array([0, 0, -size]))],
                   divisions, name="plane")
    if not two_sided:
        return front
    # the back is the front's exact twin: the same points and the same diagonals, each
    # triangle reversed, the normal -Y and u mirrored so the image is upright from below
    n = front.vertex_count
    positions, normals, uvs, triangles = _grid.mesh_arrays(2 * n, 2 * front.triangle_count)
    positions[:n] = positions[n:] = front.positions
    normals[:n] = front.normals
    normals[n:] = (0.0, -1.0, 0.0)
    uvs[:n] = front.uvs
    uvs[n:, 0] = 1.0 - front.uvs[:, 0]
    uvs[n:, 1] = front.uvs[:, 1]
    m = front.triangle_count
    triangles[:m] = front.triangles
    triangles[m:] = front.triangles[:, [0, 2, 1]] + np.uint32(n)
    return Mesh(positions, triangles, normals, uvs, name="plane", _owned=True)
