"""Welding: which points are one point, within a tolerance. Used by `Mesh.welded` (positions)
and by `meshgen.ops.weld` (positions, normals and uvs together).

Points are rows of values already divided by their tolerance, so "close" means every
coordinate differs by at most 1 (float64 arithmetic). A class is a connected group of close
points (close to close to ... ); a row holding NaN or an infinity is a class of its own.

How it stays fast without missing a pair at a cell border: rows are snapped to cells one
unit wide (floor), and rows in one cell are close, so a cell is one class at once. Two
close rows in different cells sit in cells that differ by at most 1 in every coordinate.
Neighbouring occupied cells are found by merging the sorted cell keys with themselves
shifted by each neighbour's key offset (the first three coordinates, the positions), and
only the rows of such cells are paired exactly, by a k-d tree: typically none at all.
"""

from __future__ import annotations

import numpy as np

from meshgen import topology

#: the cells' key packs at most this many bits (one more marks a key's side in a merge)
KEY_BITS = 61


def close_classes(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Classes of the (N, D) rows: (first (K,) int64, inverse (N,) int64).

    inverse[i] is the class of row i; first[c] a row of class c, the first row of its
    first cell. Classes come in cell order, the non-finite rows (each alone, in row order)
    first; deterministic, but not the rows' order.
    """
    values = np.asarray(values, dtype=np.float64)
    n, width = values.shape
    if n == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    columns = [values[:, k] for k in range(width)]  # per column: reductions along axis 0 are slow
    low = np.array([c.min() for c in columns])
    high = np.array([c.max() for c in columns])
    finite = None  # all rows finite: NaN and inf carry through min and max
    if not (np.isfinite(low).all() and np.isfinite(high).all()):
        finite = np.isfinite(values).all(axis=1)
        kept = values[finite]
        low = kept.min(axis=0) if len(kept) else np.zeros(width)
        high = kept.max(axis=0) if len(kept) else np.zeros(width)
        values = np.where(finite[:, None], values, low)
    scaled = values - low
    cells = np.floor(scaled).astype(np.int64)  # one cell: every coordinate differs by < 1
    lead = min(width, 3)
    # padded by one cell on each side, so that a neighbour's key offset never wraps (the
    # largest cell is floor(high - low), the same subtraction as the highest row's)
    span = np.floor(high - low).astype(np.int64) + 3
    position_key = None
    if np.prod(span[:lead].astype(np.float64)) < 2.0**KEY_BITS:
        position_key = _pack(cells[:, :lead], span[:lead], 1)
    if width == lead and position_key is not None:
        keys = position_key
    elif np.prod(span.astype(np.float64)) < 2.0**KEY_BITS:
        keys = _pack(cells, span, 1)
    else:  # ranks in row order: leading columns first, as the packed keys
        keys = topology.row_keys(cells)
    if finite is not None:  # a non-finite row never merges: a key of its own, first
        keys = np.where(finite, keys, -1 - np.arange(n))
    first, group, order, starts = _group(keys)
    # the cells of finite rows, last in key order
    usable = np.arange(len(first)) if finite is None else np.flatnonzero(keys[first] >= 0)
    if position_key is None:
        candidate = usable
    elif width == lead:  # the cells are the position cells
        cell_key = keys[first[usable]] if finite is not None else keys[first]
        candidate = usable[_neighbours(cell_key, span)]
    else:
        # cells that share their position cell with another, or whose position cell has an
        # occupied neighbour (the keys sort by the position columns first)
        cell_key = position_key[first[usable]]
        repeated = np.zeros(len(usable), dtype=bool)
        same = cell_key[1:] == cell_key[:-1]
        repeated[1:] |= same
        repeated[:-1] |= same
        new = np.ones(len(usable), dtype=bool)
        new[1:] = ~same
        distinct = cell_key[new]
        near = _neighbours(distinct, span[:lead])[np.cumsum(new) - 1]
        candidate = usable[repeated | near]
    if len(candidate) == 0:
        return first, group
    chosen = np.zeros(len(first), dtype=bool)
    chosen[candidate] = True
    rows = order[np.repeat(chosen, np.diff(np.append(starts, n)))]
    # pair the rows of those cells exactly; equal rows share a cell, so one of each will do
    points, representative = np.unique(scaled[rows], axis=0, return_index=True)
    from scipy.spatial import cKDTree  # a second of start-up: only when cells border

    close = cKDTree(points).query_pairs(1.0, p=np.inf, output_type="ndarray")
    pairs = group[rows[representative][close]].reshape(-1, 2)
    pairs = pairs[pairs[:, 0] != pairs[:, 1]]
    if len(pairs) == 0:
        return first, group
    # each paired cell joins the smallest cell of its component
    involved, local = np.unique(pairs, return_inverse=True)
    count, label = topology.components(len(involved), local.reshape(-1, 2))
    smallest = np.full(count, len(first))
    np.minimum.at(smallest, label, involved)
    root = np.arange(len(first))
    root[involved] = smallest[label]
    kept = root == np.arange(len(first))
    number = np.cumsum(kept) - 1
    return first[kept], number[root][group]


def _pack(cells: np.ndarray, span: np.ndarray, pad: int = 0) -> np.ndarray:
    """One int64 per row of cells (each column plus `pad` below its span), in row order."""
    keys = cells[:, 0].copy()
    shift = pad
    for k in range(1, cells.shape[1]):
        keys *= int(span[k])
        keys += cells[:, k]
        shift = shift * int(span[k]) + pad
    keys += shift
    return keys


def _neighbours(keys: np.ndarray, span: np.ndarray) -> np.ndarray:
    """(K,) bool: which of the sorted, distinct packed cell keys have an occupied neighbour.

    Neighbours differ by -1, 0 or 1 in each coordinate. The last coordinate's three are one
    window of keys, so one merge per offset of the others, taken forwards (each pair is
    found from its lower key), finds them: the keys shifted by the offset, merged with the
    keys, put a key and a neighbour within three places of each other.
    """
    found = np.zeros(len(keys), dtype=bool)
    if len(keys) < 2:
        return found
    beside = keys[1:] - keys[:-1] == 1  # the same cell but one in the last coordinate
    found[1:] |= beside
    found[:-1] |= beside
    lead = len(span)
    strides = [int(np.prod(span[k + 1:])) for k in range(lead)]
    offsets = []
    for steps in np.ndindex(*([3] * (lead - 1))):
        step = [s - 1 for s in steps]
        if any(step) and step[next(i for i, s in enumerate(step) if s)] > 0:
            offsets.append(sum(s * strides[k] for k, s in enumerate(step)))
    doubled = keys << 1
    marked = doubled | 1
    for offset in offsets:
        merged = np.concatenate([doubled + (offset << 1), marked])
        merged.sort(kind="stable")
        # keys within 1 of each other are at most 3 apart doubled: a cheap first sieve
        sieve = np.flatnonzero(merged[1:] - merged[:-1] <= 3)
        for gap in (1, 2, 3):
            at = sieve[sieve + gap < len(merged)]
            a, b = merged[at], merged[at + gap]
            hit = ((b >> 1) - (a >> 1) <= 1) & (((a ^ b) & 1) == 1)
            for item in (a[hit], b[hit]):  # back to the key: unshift the shifted side
                value = (item >> 1) - np.where(item & 1, 0, offset)
                found[np.searchsorted(keys, value)] = True
    return found


def _group(keys: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(first index of each distinct key in key order, group of every element, the sorting
    order, where each group starts in it).

    What np.unique(keys, return_index=True, return_inverse=True) gives, without its extra
    passes; a stable sort keeps each group's first occurrence first (and is the fastest
    here: generated meshes' keys come nearly sorted).
    """
    order = np.argsort(keys, kind="stable")
    ordered = keys[order]
    new = np.empty(len(keys), dtype=bool)
    new[0] = True
    np.not_equal(ordered[1:], ordered[:-1], out=new[1:])
    group_of_sorted = np.cumsum(new, dtype=np.int64) - 1
    inverse = np.empty(len(keys), dtype=np.int64)
    inverse[order] = group_of_sorted
    starts = np.flatnonzero(new)
    return order[starts], inverse, order, starts
