"""Shared pieces of the generators: parameter checks, the vertex budget, and grid/fan indexing."""

from __future__ import annotations

import math
import numbers
import os

import numpy as np

from meshgen.errors import ParameterError

#: Largest size or radius: sums of a few of them must stay finite in float32 (max 3.4e38).
MAX_SIZE = 1e36

#: Default cap on the vertices one generator call may produce (adjustable per call).
MAX_VERTICES = 50_000_000


def positive(name: str, value: float) -> float:
    """`value` as a float, refused unless it is a finite number > 0."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterError(f"{name} must be a number, got {value!r}")
    number = float(value)
    if not math.isfinite(number) or number <= 0:
        raise ParameterError(f"{name} must be a finite number > 0, got {value!r}")
    if number > MAX_SIZE:
        raise ParameterError(
            f"{name} must be at most {MAX_SIZE:g} (positions are float32), got {value!r}"
        )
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


#: Bytes of one vertex's arrays: positions, normals (3 float32 each) and uvs (2 float32),
#: plus about two uint32 triangles per vertex on a grid (2 * 12).
BYTES_PER_VERTEX = 12 + 12 + 8 + 2 * 12

#: Peak memory of generating and writing a mesh, as a multiple of its arrays: measured
#: with `time -v` for a 1,000,000-vertex sphere written as .3d (485 MB peak for 56 MB of
#: arrays, including the interpreter); .glb needs about half of that.
WORKING_FACTOR = 8


def available_memory() -> int | None:
    """Bytes of memory available to a new allocation (Linux MemAvailable), or None if unknown."""
    try:
        with open("/proc/meminfo", encoding="ascii") as handle:
            for line in handle:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


def budget(vertices: int, max_vertices: int | None) -> None:
    """Refuse a mesh over the vertex cap, or too large for the memory, before allocating.

    Under the default cap the whole run (arrays times WORKING_FACTOR) must fit in the
    available memory; a cap given explicitly (--max-vertices) accepts that risk, and then
    only the arrays themselves must fit (docs/safety.md, Generators).
    """
    cap = MAX_VERTICES if max_vertices is None else int(max_vertices)
    if cap < 1:
        raise ParameterError(f"max_vertices must be at least 1, got {max_vertices!r}")
    if vertices > cap:
        raise ParameterError(
            f"the mesh would have {vertices:,} vertices, over the cap of {cap:,} "
            "(raise the cap with --max-vertices, or max_vertices= from Python)"
        )
    free = available_memory()
    if free is None:
        return
    arrays = vertices * BYTES_PER_VERTEX
    if max_vertices is None and arrays * WORKING_FACTOR > free:
        raise ParameterError(
            f"the mesh would have {vertices:,} vertices and need about "
            f"{arrays * WORKING_FACTOR / 1e9:.1f} GB to generate and write, more than the "
            f"{free / 1e9:.1f} GB of memory available; to try anyway, give the cap "
            f"explicitly with --max-vertices {vertices} (max_vertices= from Python)"
        )
    if arrays > free:
        raise ParameterError(
            f"the mesh's arrays alone would need {arrays / 1e9:.1f} GB ({vertices:,} vertices), "
            f"more than the {free / 1e9:.1f} GB of memory available"
        )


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
