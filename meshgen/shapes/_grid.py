"""Shared pieces of the generators: parameter checks, the vertex budget, and grid/fan indexing."""

from __future__ import annotations

import math
import numbers

import numpy as np

from meshgen.errors import ParameterError

#: Default cap on the vertices one generator call may produce (adjustable per call).
MAX_VERTICES = 50_000_000


def positive(name: str, value: float) -> float:
    """`value` as a float, refused unless it is a finite number > 0."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterError(f"{name} must be a number, got {value!r}")
    number = float(value)
    if not math.isfinite(number) or number <= 0:
        raise ParameterError(f"{name} must be a finite number > 0, got {value!r}")
    return number


def count(name: str, value: int, minimum: int) -> int:
    """`value` as an int, refused unless it is a whole number >= `minimum`."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterError(f"{name} must be a whole number, got {value!r}")
    if isinstance(value, float) and (not math.isfinite(value) or not value.is_integer()):
        raise ParameterError(f"{name} must be a whole number, got {value!r}")
    number = int(value)
    if number < minimum:
        raise ParameterError(f"{name} must be at least {minimum}, got {value!r}")
    return number


def budget(vertices: int, max_vertices: int | None) -> None:
    """Refuse a mesh whose vertex count is over the cap, before anything is allocated."""
    cap = MAX_VERTICES if max_vertices is None else int(max_vertices)
    if vertices > cap:
        raise ParameterError(
            f"the mesh would have {vertices:,} vertices, over the cap of {cap:,} "
            "(pass a larger max_vertices to allow it)"
        )


def grid_triangles(
    rows: int, cols: int, offset: int = 0, out: np.ndarray | None = None
) -> np.ndarray:
    """Triangles of a (rows+1) x (cols+1) vertex grid stored row by row.

    Column index grows to the surface's right, row index grows up (both seen from
    the front), so each quad (r, c) .. (r+1, c+1) gives two counter-clockwise triangles.
    Returns (2*rows*cols, 3) uint32 (int64 if the indices would not fit), written into
    `out` when given.
    """
    stride = cols + 1
    dtype = np.uint32 if offset + (rows + 1) * stride <= 2**32 else np.int64
    corner = np.arange(rows, dtype=dtype)[:, None] * dtype(stride) + np.arange(cols, dtype=dtype)
    corner += dtype(offset)
    tri = np.empty((2 * rows * cols, 3), dtype=dtype) if out is None else out
    quads = tri.reshape(rows, cols, 6)
    # quad (a, a+1, a+stride+1, a+stride) -> triangles (a, a+1, e) and (a, e, a+stride)
    for k, step in enumerate((0, 1, stride + 1, 0, stride + 1, stride)):
        np.add(corner, dtype(step), out=quads[:, :, k])
    return tri


def slice_angles(slices: int) -> np.ndarray:
    """slices+1 angles from 0 to 2*pi; the last equals the first after wrapping."""
    return np.linspace(0.0, 2.0 * np.pi, slices + 1)


def close_seam(values: np.ndarray, cols: int) -> None:
    """Copy column 0 onto column `cols` of a (rows, cols+1, k) grid so seam points are identical."""
    values[:, cols] = values[:, 0]
