"""Measures of positions and triangles (bounds, face normals, areas, the zero-area test) and
how a linear map moves normals: one implementation for the mesh, the operations, validation
and the readers.

Per-triangle helpers that validation runs on big meshes take structure-of-arrays corners:
(3, M) arrays with one row per axis, which NumPy gathers and multiplies several times faster
than (M, 3) rows of three.
"""

from __future__ import annotations

from typing import Any

import numpy as np

#: A triangle is degenerate (of zero area) when its height over its longest edge is at most
#: this many weld tolerances: at the weld's resolution its apex lies on that edge.
DEGENERATE_HEIGHT = 1.0


def bounds(positions: Any) -> np.ndarray | None:
    """(2, 3) float64: the lowest and highest corner of the finite rows, or None if none is.

    A row with a NaN or an infinity is left out, so that one bad vertex does not turn the
    box (and the weld tolerance made from it) into NaN.
    """
    pos = np.asarray(positions)
    if len(pos) == 0:
        return None
    # per column: a reduction along axis 0 of an (N, 3) array is many times slower
    columns = [pos[:, k] for k in range(pos.shape[1])]
    low = np.array([c.min() for c in columns], dtype=np.float64)
    high = np.array([c.max() for c in columns], dtype=np.float64)
    if np.isfinite(low).all() and np.isfinite(high).all():  # NaN and inf carry through
        return np.array([low, high])
    finite = np.isfinite(pos).all(axis=1)
    if not finite.any():
        return None
    kept = pos[finite]
    return np.array([kept.min(axis=0), kept.max(axis=0)], dtype=np.float64)


def diagonal(box: np.ndarray | None) -> float:
    """Length of the diagonal of a (2, 3) box from `bounds`; 0 for None."""
    if box is None:
        return 0.0
    return float(np.linalg.norm(box[1] - box[0]))


def corners(positions: Any, columns: Any, centre: Any = 0.0, dtype: Any = np.float64,
            finite: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Three (3, M) arrays: corner 0, 1, 2 of each triangle, relative to `centre`.

    columns: (3, M) vertex indices (the triangles transposed). finite: (N,) mask of the
    usable positions, when some are not; the others are read as the centre.
    """
    axes = np.asarray(positions, dtype=dtype).T - np.asarray(centre, dtype=dtype).reshape(-1, 1)
    if finite is not None:
        axes[:, ~finite] = 0
    cols = np.asarray(columns)
    return tuple(  # type: ignore[return-value]
        np.stack([np.take(axes[i], cols[k]) for i in range(3)]) for k in range(3)
    )


def face_normals(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """(3, M) unnormalised normals (b - a) x (c - a) of corners from `corners`: length twice
    the area, counter-clockwise corners seen from where it points."""
    u, v = b - a, c - a
    return np.stack([u[1] * v[2] - u[2] * v[1],
                     u[2] * v[0] - u[0] * v[2],
                     u[0] * v[1] - u[1] * v[0]])


def double_areas(normals: np.ndarray) -> np.ndarray:
    """(M,) twice each triangle's area: the lengths of (3, M) face normals."""
    return np.sqrt((normals * normals).sum(axis=0))


def flat_triangles(a: np.ndarray, b: np.ndarray, c: np.ndarray, twice_area: np.ndarray,
                   tolerance: float, longest_bound: float | None = None) -> np.ndarray:
    """(M,) bool: zero area at `tolerance`, a height over the longest edge at most
    DEGENERATE_HEIGHT * tolerance (height = twice the area / the longest edge).

    a, b, c: (3, M) corners; twice_area: their `double_areas`. `longest_bound`, an upper
    bound on every edge (the bounding box diagonal), lets only the triangles that could be
    flat have their edges measured. NaN corners compare false: never flat.
    """
    limit = DEGENERATE_HEIGHT * tolerance
    dtype = twice_area.dtype.type
    flat = np.zeros(len(twice_area), dtype=bool)
    if longest_bound is None:
        candidates = np.arange(len(twice_area))
    else:
        candidates = np.flatnonzero(twice_area <= dtype(limit) * dtype(longest_bound))
    if len(candidates) == 0:
        return flat
    a, b, c = (np.take(p, candidates, axis=1) for p in (a, b, c))
    longest = np.sqrt(np.maximum.reduce([(d * d).sum(axis=0) for d in (b - a, c - b, a - c)]))
    flat[candidates] = np.take(twice_area, candidates) <= dtype(limit) * longest
    return flat


def normal_matrix(linear: Any) -> np.ndarray:
    """(3, 3) float64 matrix that carries normals through the linear map `linear` (n' = N n).

    The cofactor matrix: the inverse transpose times the determinant, turned by the sign of
    the determinant so that normals keep facing out under a mirror. Unlike the inverse it
    exists for a singular map: flattening one axis sends every normal to the flat plane's
    normal, and a zero scale sends every normal to zero.
    """
    m = np.asarray(linear, dtype=np.float64)
    cofactor = np.stack(
        [np.cross(m[:, 1], m[:, 2]), np.cross(m[:, 2], m[:, 0]), np.cross(m[:, 0], m[:, 1])],
        axis=1,
    )
    return -cofactor if np.linalg.det(m) < 0 else cofactor


def transform_normals(normals: Any, linear: Any) -> np.ndarray:
    """(N, 3) float64 unit normals moved by the 3x3 `linear` (column vectors); a normal the
    map sends to zero stays zero."""
    n = np.asarray(normals, dtype=np.float64) @ normal_matrix(linear).T
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return np.divide(n, length, out=np.zeros_like(n), where=length > 0)



#: ray-triangle pairs tested at once in `ray_hits` (bounds its temporary arrays)
RAY_CHUNK = 1 << 20


def ray_hits(origins: Any, directions: Any, a: np.ndarray, b: np.ndarray, c: np.ndarray,
             t_min: Any = 0.0, t_max: Any = np.inf) -> np.ndarray:
    """(R,) how many of the triangles (a, b, c), (M, 3) rows each, each ray
    origins[r] + t directions[r] crosses for t_min < t < t_max (per ray or one for all),
    from either side.

    The Moller-Trumbore test (T. Moller and B. Trumbore, "Fast, minimum storage
    ray-triangle intersection", Journal of Graphics Tools 2(1), 1997): barycentric u, v
    and the distance t from three triple products, no plane equation.
    """
    o = np.asarray(origins, dtype=np.float64).reshape(-1, 3)
    d = np.asarray(directions, dtype=np.float64).reshape(-1, 3)
    low = np.broadcast_to(np.asarray(t_min, dtype=np.float64), (len(o),))[:, None]
    high = np.broadcast_to(np.asarray(t_max, dtype=np.float64), (len(o),))[:, None]
    counts = np.zeros(len(o), dtype=np.int64)
    step = max(256, RAY_CHUNK // max(len(o), 1))
    for start in range(0, len(a), step):
        a0 = np.asarray(a[start:start + step], dtype=np.float64)
        e1 = np.asarray(b[start:start + step], dtype=np.float64) - a0
        e2 = np.asarray(c[start:start + step], dtype=np.float64) - a0

        def cross(x: np.ndarray, y: np.ndarray) -> list[np.ndarray]:
            # (R, k) or (k,) rows: x cross y, component by component
            return [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2],
                    x[0] * y[1] - x[1] * y[0]]

        dd = [d[:, k:k + 1] for k in range(3)]              # (R, 1)
        e1c, e2c = [e1[:, k] for k in range(3)], [e2[:, k] for k in range(3)]  # (k,)
        p = cross(dd, e2c)                                     # (R, k)
        det = p[0] * e1c[0] + p[1] * e1c[1] + p[2] * e1c[2]
        usable = np.abs(det) > 1e-30
        inv = np.divide(1.0, det, out=np.zeros_like(det), where=usable)
        s = [o[:, k:k + 1] - a0[:, k] for k in range(3)]       # (R, k)
        u = (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]) * inv
        q = cross(s, e1c)
        v = (q[0] * dd[0] + q[1] * dd[1] + q[2] * dd[2]) * inv
        t = (q[0] * e2c[0] + q[1] * e2c[1] + q[2] * e2c[2]) * inv
        hit = usable & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > low) & (t < high)
        counts += np.count_nonzero(hit, axis=1)
    return counts


def loop_segments(loops: Any) -> np.ndarray:
    """(K, 2, 3) segments of closed polylines: each (k, 3) loop's points in turn, the last
    joined to the first (loops of fewer than two points are left out)."""
    parts = [np.stack([loop, np.roll(loop, -1, axis=0)], axis=1) for loop in loops
             if len(loop) >= 2]
    return np.concatenate(parts) if parts else np.zeros((0, 2, 3))
