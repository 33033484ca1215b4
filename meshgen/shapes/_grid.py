"""Grid and fan indexing shared by the shape generators (their parameters: meshgen.parameters)."""

from __future__ import annotations

import numpy as np


def grid_triangles(
    rows: int, cols: int, offset: int = 0, out: np.ndarray | None = None
) -> np.ndarray:
    """Triangles of a (rows+1) x (cols+1) vertex grid stored row by row.

    Column index grows to the surface's right, row index grows up (both seen from
    the front), so each quad (r, c) .. (r+1, c+1) gives two counter-clockwise triangles.
    Returns (2*rows*cols, 3) uint32 (int64 if the indices would not fit), written into
    `out` (C-contiguous) when given.
    """
    stride = cols + 1
    if out is None:
        dtype = np.uint32 if offset + (rows + 1) * stride <= 2**32 else np.int64
        tri = np.empty((2 * rows * cols, 3), dtype=dtype)
    else:
        tri = out
    if rows == 0 or cols == 0:
        return tri
    dtype = tri.dtype.type
    # one row of quads, (a, a+1, a+stride+1, a+stride) -> triangles (a, a+1, e) and
    # (a, e, a+stride); every other row is the same plus a multiple of the stride. Rows
    # are taken `group` at a time so that each broadcast add runs over a few thousand
    # indices (NumPy's broadcast loops are several times slower on short rows)
    group = min(rows, -(-4096 // (6 * cols)))
    corner = np.arange(offset, offset + cols, dtype=dtype)
    first = np.empty((group, cols, 6), dtype=dtype)
    for k, step in enumerate((0, 1, stride + 1, 0, stride + 1, stride)):
        np.add(corner, dtype(step), out=first[0, :, k])
    np.add(first[:1], (np.arange(group, dtype=dtype) * dtype(stride))[:, None, None],
           out=first)
    blocks, tail = divmod(rows, group)
    per_block = group * cols * 6
    flat = tri.reshape(-1)
    block_start = (np.arange(blocks, dtype=dtype) * dtype(group * stride))[:, None]
    np.add(first.reshape(1, -1), block_start, out=flat[: blocks * per_block].reshape(blocks, -1))
    if tail:
        np.add(first.reshape(-1)[: tail * cols * 6], dtype(blocks * group * stride),
               out=flat[blocks * per_block :])
    return tri


def mesh_arrays(
    vertices: int, triangles: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Uninitialised positions, normals (N, 3) and uvs (N, 2) float32, triangles (M, 3) uint32.

    The four are views of one allocation (each 64-byte aligned): one request to the
    allocator instead of four, so a big mesh pays for fresh pages once.
    """
    sizes = [vertices * 12, vertices * 12, vertices * 8, triangles * 12]
    starts = [0]
    for size in sizes[:-1]:
        starts.append(starts[-1] + -(-size // 64) * 64)
    buffer = np.empty(starts[-1] + sizes[-1] + 64, dtype=np.uint8)
    skip = -buffer.ctypes.data % 64
    views = [
        buffer[skip + start : skip + start + size]
        for start, size in zip(starts, sizes)
    ]
    return (
        views[0].view(np.float32).reshape(vertices, 3),
        views[1].view(np.float32).reshape(vertices, 3),
        views[2].view(np.float32).reshape(vertices, 2),
        views[3].view(np.uint32).reshape(triangles, 3),
    )


def fill_rows(out: np.ndarray, row: np.ndarray) -> None:
    """Copy one row pattern into every row of `out` (rows, cols, k), C-contiguous."""
    out.reshape(out.shape[0], -1)[:] = np.asarray(row, dtype=out.dtype).reshape(1, -1)


def scale_rows(out: np.ndarray, scale: np.ndarray, row: np.ndarray) -> None:
    """out[r] = scale[r] * row for a C-contiguous (rows, cols, k) float32 grid.

    The product is taken in float32 so that NumPy writes the grid in one contiguous
    pass (a float64 product cast to float32 goes through a buffer and is several times
    slower); the result differs from the float64 product by float32 rounding only.
    """
    flat = out.reshape(out.shape[0], -1)
    factor = np.asarray(scale, dtype=out.dtype).reshape(-1, 1)
    np.multiply(factor, np.asarray(row, dtype=out.dtype).reshape(1, -1), out=flat)


def uv_grid(out: np.ndarray, u: np.ndarray, v: np.ndarray) -> None:
    """out[r, c] = (u[c], v[r]) for a C-contiguous (rows, cols, 2) float32 grid."""
    pattern = np.zeros((len(u), 2))
    pattern[:, 0] = u
    fill_rows(out, pattern)
    out[..., 1] = np.asarray(v, dtype=out.dtype).reshape(-1, 1)


def slice_angles(slices: int) -> np.ndarray:
    """slices+1 angles from 0 to 2*pi; the last equals the first after wrapping."""
    return np.linspace(0.0, 2.0 * np.pi, slices + 1)


def close_seam(values: np.ndarray, cols: int) -> None:
    """Copy column 0 onto column `cols` of a (rows, cols+1, k) grid so seam points are identical."""
    values[:, cols] = values[:, 0]
