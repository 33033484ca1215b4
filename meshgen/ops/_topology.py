"""Edge and component bookkeeping shared by the mesh operations (vectorized NumPy, SciPy graphs)."""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components


def half_edges(triangles: np.ndarray) -> np.ndarray:
    """(3M, 2) int64 directed edges a->b, face f's edges at rows f, M+f, 2M+f."""
    tri = np.asarray(triangles, dtype=np.int64)
    return np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])


def row_keys(rows: np.ndarray) -> np.ndarray:
    """One int64 per row of non-negative integers, equal exactly when the rows are equal.

    Rows of k columns below n pack into one number when n**k fits in 63 bits; otherwise
    the rows are ranked with a (slower) row-wise unique.
    """
    rows = np.asarray(rows, dtype=np.int64)
    if rows.size == 0:
        return np.zeros(len(rows), dtype=np.int64)
    n = int(rows.max()) + 1
    k = rows.shape[1]
    if n ** k < 2**63:
        keys = rows[:, 0].copy()
        for j in range(1, k):
            keys = keys * n + rows[:, j]
        return keys
    _, inverse = np.unique(rows, axis=0, return_inverse=True)
    return inverse.reshape(-1).astype(np.int64)


def edge_groups(triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Undirected edge id of each half-edge (3M,) and how many half-edges share each id."""
    edges = np.sort(half_edges(triangles), axis=1)
    if len(edges) == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    _, inverse, counts = np.unique(row_keys(edges), return_inverse=True, return_counts=True)
    return inverse.reshape(-1), counts


def unique_edge_count(triangles: np.ndarray) -> int:
    """Number of distinct undirected edges."""
    if len(triangles) == 0:
        return 0
    return int(len(np.unique(row_keys(np.sort(half_edges(triangles), axis=1)))))


def seam_mask(triangles: np.ndarray, welded_triangles: np.ndarray) -> np.ndarray:
    """Per distinct welded edge (sorted order): True where the render topology splits it.

    `triangles` and `welded_triangles` are the same faces, in render and welded indices.
    """
    if len(triangles) == 0:
        return np.zeros(0, dtype=bool)
    welded_edges = np.sort(half_edges(welded_triangles), axis=1)
    render_edges = np.sort(half_edges(triangles), axis=1)
    _, welded_id = np.unique(row_keys(welded_edges), return_inverse=True)
    welded_id = welded_id.reshape(-1)
    _, render_id = np.unique(row_keys(render_edges), return_inverse=True)
    n_render = int(render_id.max()) + 1
    # (welded edge, render edge) pairs: at most 3M each, so the product fits in int64
    pairs = np.unique(welded_id * n_render + render_id.reshape(-1))
    copies = np.bincount(pairs // n_render, minlength=int(welded_id.max()) + 1)
    return copies > 1


def components(count: int, pairs: np.ndarray) -> tuple[int, np.ndarray]:
    """Connected components of `count` nodes joined by (K, 2) index pairs: (n, label per node)."""
    pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
    graph = coo_matrix(
        (np.ones(len(pairs), dtype=np.int8), (pairs[:, 0], pairs[:, 1])), shape=(count, count)
    )
    n, labels = connected_components(graph, directed=False)
    return int(n), labels


def face_components(triangles: np.ndarray) -> tuple[int, np.ndarray]:
    """Shells: faces joined when they share an edge that exactly two faces use."""
    m = len(triangles)
    if m == 0:
        return 0, np.zeros(0, dtype=np.int64)
    edge_id, counts = edge_groups(triangles)
    faces = np.tile(np.arange(m), 3)
    manifold = counts[edge_id] == 2
    order = np.argsort(edge_id[manifold], kind="stable")
    paired = faces[manifold][order].reshape(-1, 2)
    return components(m, paired)
