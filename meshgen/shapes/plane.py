"""`plane` and the flat rectangular sheet that the plane and the box faces are made of."""

from __future__ import annotations

import numpy as np

from meshgen.mesh import Mesh
from meshgen.shapes import _grid


def sheet(
    center: np.ndarray,
    right: np.ndarray,
    up: np.ndarray,
    divisions: int,
    uv_origin: tuple[float, float] = (0.0, 0.0),
    uv_size: tuple[float, float] = (1.0, 1.0),
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A flat rectangle of divisions x divisions quads.

    `right` and `up` are the full edge vectors as seen from the front; the front normal
    is right x up. The image is upright seen from the front: u grows along `right`,
    v along `up`, mapped into the rectangle `uv_origin` + [0, uv_size].
    Returns positions, normals, uvs (float64) and triangles (int64, offset 0).
    """
    s = np.linspace(0.0, 1.0, divisions + 1)
    t_grid, s_grid = np.meshgrid(s, s, indexing="ij")  # rows follow `up`, columns `right`
    positions = (
        center
        + (s_grid[..., None] - 0.5) * right
        + (t_grid[..., None] - 0.5) * up
    ).reshape(-1, 3)
    normal = np.cross(right, up)
    normal = normal / np.linalg.norm(normal)
    normals = np.broadcast_to(normal, positions.shape)
    uvs = np.stack(
        [uv_origin[0] + s_grid * uv_size[0], uv_origin[1] + t_grid * uv_size[1]], axis=-1
    ).reshape(-1, 2)
    return positions, normals, uvs, _grid.grid_triangles(divisions, divisions)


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
    size = _grid.positive("size", size)
    divisions = _grid.count("divisions", divisions, 1)
    per_side = (divisions + 1) ** 2
    _grid.budget(per_side * (2 if two_sided else 1), max_vertices)
    origin = np.zeros(3)
    parts = [sheet(origin, np.array([size, 0, 0.0]), np.array([0, 0, -size]), divisions)]
    if two_sided:
        parts.append(sheet(origin, np.array([-size, 0, 0.0]), np.array([0, 0, -size]), divisions))
    return _join(parts, name="plane")


def _join(
    parts: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]], name: str
) -> Mesh:
    """One mesh from several (positions, normals, uvs, triangles) pieces."""
    offsets = np.cumsum([0] + [len(p[0]) for p in parts[:-1]])
    f32 = np.float32
    return Mesh(
        np.concatenate([p[0] for p in parts], dtype=f32),
        np.concatenate([p[3] + off for p, off in zip(parts, offsets)], dtype=np.uint32,
                       casting="unsafe"),
        np.concatenate([p[1] for p in parts], dtype=f32),
        np.concatenate([p[2] for p in parts], dtype=f32),
        name=name,
        _owned=True,
    )
