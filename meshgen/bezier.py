"""Bezier patch surfaces: the `.patch` reader and the vectorized bicubic tessellator (the teapot).

Format: docs/formats.md section 2. Conventions this module fixes (see `tessellate`):
samples, stitching, pole normals, which side is the outside, texture coordinates.
"""

from __future__ import annotations

import re
from importlib import resources
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from meshgen import parameters
from meshgen.confine import read_regular, shorten
from meshgen.errors import MeshgenError, ParameterError
from meshgen.mesh import Mesh, vertex_normals
from meshgen.words import plural

#: The cubic Bezier basis matrix M of p(u, v) = U M P M^T V^T, U = [u^3 u^2 u 1].
BEZIER_MATRIX = np.array(
    [[-1.0, 3.0, -3.0, 1.0], [3.0, -6.0, 3.0, 0.0], [-3.0, 3.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0]]
)

#: Positions of a patch's four border curves in its 16 indices: u = 0 (row 0), u = 1
#: (row 3), v = 0 (column 0), v = 1 (column 3), each in increasing parameter order.
_SIDES = np.array([[0, 1, 2, 3], [12, 13, 14, 15], [0, 4, 8, 12], [3, 7, 11, 15]])

#: |normal| below this fraction of (patch size)^2 counts as vanished (see `tessellate`).
_VANISHED = 1e-10

#: Border vertices merge when their normals differ by less than about 1.4e-5 rad.
_NORMAL_MERGE = 1e-10

#: Samples evaluated per block: bounds the float64 temporaries to a few hundred MB.
_BLOCK_SAMPLES = 1 << 20

#: The largest `.patch` file read (the teapot's is 11 kB; a million patches fit in 64 MB).
MAX_PATCH_BYTES = 64 << 20

_INT = re.compile(r"[+-]?\d+")
_FLOAT = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")
_SEPARATOR = re.compile(r"\s*,\s*|\s+")


class PatchSet(NamedTuple):
    """A set of bicubic patches: (P, 16) int64 control-point indices, (C, 3) float64 points."""

    patches: np.ndarray
    points: np.ndarray


# -- the .patch reader -----------------------------------------------------------------------


def _fields(text: str) -> list[str]:
    """The comma (or blank) separated values of one line; one trailing comma is tolerated."""
    body = text.strip()
    if body.endswith(","):
        body = body[:-1]
    return _SEPARATOR.split(body.strip())


def _count(fields: list[str], what: str, file: str | None, line: int) -> int:
    if len(fields) != 1 or not _INT.fullmatch(fields[0]):
        # the values are not quoted: a file that is no .patch at all (a password file, a
        # key) must not have its first line printed
        numeric = sum(1 for f in fields if _FLOAT.fullmatch(f))
        raise MeshgenError(
            f"expected the {what} (one whole number), found {plural(len(fields), 'value')}, "
            f"{numeric} of them numbers",
            file=file,
            line=line,
        )
    value = int(fields[0])
    if value < 1:
        raise MeshgenError(f"the {what} must be at least 1, got {value}", file=file, line=line)
    return value


def parse_patch(text: str, *, file: str | Path | None = None) -> PatchSet:
    """Parse the text of a `.patch` file; every error names the line (and `file` if given).

    Lines may end in CRLF and blank lines are skipped; anything that would lose or invent
    data is refused: a count that does not match the lines that follow, a patch line
    without 16 whole-number indices, an index out of range, a point line without exactly
    3 numbers, NaN or infinity, an empty or truncated file.
    """
    name = None if file is None else str(file)
    lines = [(n, raw) for n, raw in enumerate(text.splitlines(), start=1) if raw.strip()]
    if not lines:
        raise MeshgenError("the file is empty (expected a patch count)", file=name, line=1)
    last_line = len(text.splitlines()) or 1
    cursor = 0

    def next_line(what: str) -> tuple[int, list[str]]:
        nonlocal cursor
        if cursor >= len(lines):
            raise MeshgenError(f"the file ends early: {what} is missing", file=name, line=last_line)
        number, raw = lines[cursor]
        cursor += 1
        return number, _fields(raw)

    count_line, fields = next_line("the patch count")
    if len(fields) == 16:
        raise MeshgenError(
            "expected the patch count on the first line, found a line of 16 indices",
            file=name,
            line=count_line,
        )
    patch_count = _count(fields, "patch count", name, count_line)

    # rows are collected as lines arrive: a huge count in a short file must not allocate
    patch_rows: list[list[int]] = []
    patch_lines: list[int] = []
    for k in range(patch_count):
        number, fields = next_line(f"patch {k + 1} of {patch_count} (line {count_line} says "
                                   f"{patch_count})")
        if len(fields) != 16:
            hint = ""
            if len(fields) == 1:
                hint = (f"; the patch count {patch_count} on line {count_line} may be too large "
                        f"(only {k} patch lines come before this one)")
            raise MeshgenError(
                f"patch {k + 1}: expected 16 control-point indices, found {len(fields)}{hint}",
                file=name,
                line=number,
            )
        for field in fields:
            if not _INT.fullmatch(field):
                raise MeshgenError(
                    f"patch {k + 1}: index {shorten(field, 24)} is not a whole number",
                    file=name, line=number,
                )
        patch_rows.append([int(f) for f in fields])
        patch_lines.append(number)

    point_count_line, fields = next_line(f"the control point count after the {patch_count} patches")
    if len(fields) == 16:
        raise MeshgenError(
            f"expected the control point count, found another line of 16 indices; the patch "
            f"count {patch_count} on line {count_line} may be too small",
            file=name,
            line=point_count_line,
        )
    point_count = _count(fields, "control point count", name, point_count_line)

    point_rows: list[list[float]] = []
    for k in range(point_count):
        number, fields = next_line(
            f"control point {k + 1} of {point_count} (line {point_count_line} says {point_count})"
        )
        if len(fields) != 3:
            raise MeshgenError(
                f"control point {k + 1}: expected 3 numbers x, y, z, found {len(fields)}",
                file=name,
                line=number,
            )
        for axis, field in enumerate(fields):
            if not _FLOAT.fullmatch(field):
                try:
                    finite = np.isfinite(float(field))
                except ValueError:
                    finite = True
                problem = "is not a number" if finite else "is not finite"
                raise MeshgenError(
                    f"control point {k + 1}: {'xyz'[axis]} = {shorten(field, 24)} {problem}",
                    file=name,
                    line=number,
                )
        row = [float(f) for f in fields]
        point_rows.append(row)
        if not np.isfinite(row).all():
            raise MeshgenError(
                f"control point {k + 1}: {', '.join(fields)} is not finite (out of range)",
                file=name,
                line=number,
            )
    if cursor < len(lines):
        number, raw = lines[cursor]
        raise MeshgenError(
            f"unexpected content after the {point_count} control points: {raw.strip()[:40]!r}; "
            f"the point count on line {point_count_line} may be too small",
            file=name,
            line=number,
        )

    patches = np.array(patch_rows, dtype=np.int64).reshape(-1, 16)
    points = np.array(point_rows, dtype=np.float64).reshape(-1, 3)
    bad = (patches < 0) | (patches >= point_count)
    if bad.any():
        k, j = np.argwhere(bad)[0]
        raise MeshgenError(
            f"patch {k + 1}: index {patches[k, j]} is out of range for {point_count} control "
            f"points (0..{point_count - 1})",
            file=name,
            line=patch_lines[k],
        )
    return PatchSet(patches, points)


def read_patch(path: str | Path, *, max_bytes: int = MAX_PATCH_BYTES) -> PatchSet:
    """Read a `.patch` file (docs/formats.md section 2) into patch indices and control points.

    Only a regular file of at most `max_bytes` is read (a FIFO or a device such as
    /dev/zero is refused before it is opened); errors never quote a line that is not a
    patch file's.
    """
    path = Path(path)
    data = read_regular(path, max_bytes=max_bytes)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise MeshgenError(f"not a text file: {exc.reason} at byte {exc.start}",
                           file=path) from None
    return parse_patch(text, file=path)


# -- tessellation ----------------------------------------------------------------------------


def _checked(patches: Any, points: Any) -> tuple[np.ndarray, np.ndarray]:
    """Patches as (P, 16) int64 and points as (C, 3) float64, refused unless consistent."""
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 3 or len(pts) == 0:
        raise MeshgenError(f"control points must have shape (C, 3), C >= 1, got {pts.shape}")
    if not np.isfinite(pts).all():
        row = int(np.flatnonzero(~np.isfinite(pts).all(axis=1))[0])
        raise MeshgenError(f"control point {row} is not finite: {pts[row].tolist()}")
    too_big = np.abs(pts) > np.finfo(np.float32).max
    if too_big.any():
        row = int(np.flatnonzero(too_big.any(axis=1))[0])
        raise MeshgenError(f"control point {row} does not fit in float32: {pts[row].tolist()}")
    idx = np.asarray(patches)
    if idx.ndim == 1 and idx.size == 16:
        idx = idx.reshape(1, 16)
    if idx.ndim != 2 or idx.shape[1] != 16 or len(idx) == 0:
        raise MeshgenError(f"patches must have shape (P, 16), P >= 1, got {idx.shape}")
    if idx.dtype.kind not in "iu":
        raise MeshgenError(f"patch indices must be integers, got {idx.dtype}")
    idx = idx.astype(np.int64)
    if idx.min() < 0 or idx.max() >= len(pts):
        bad = int(idx.min()) if idx.min() < 0 else int(idx.max())
        raise MeshgenError(f"patch index {bad} out of range for {len(pts)} control points")
    return idx, pts + 0.0  # + 0.0 turns -0.0 into 0.0, so equal points compare equal bitwise


def _bases(level: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Sample parameters t (L+1,) and the rows T M, T' M, T'' M of each sample (L+1, 4).

    T = [t^3 t^2 t 1]; T M is the Bernstein weights, exactly (1,0,0,0) at t = 0 and
    (0,0,0,1) at t = 1, so patch corners are their control points bit for bit.
    """
    t = np.arange(level + 1, dtype=np.float64) / level
    one, zero = np.ones_like(t), np.zeros_like(t)
    power = np.stack([t**3, t**2, t, one], axis=1)
    first = np.stack([3 * t**2, 2 * t, one, zero], axis=1)
    second = np.stack([6 * t, 2 * one, zero, zero], axis=1)
    return t, power @ BEZIER_MATRIX, first @ BEZIER_MATRIX, second @ BEZIER_MATRIX


def _border_samples(patches: np.ndarray, points: np.ndarray, w0: np.ndarray) -> np.ndarray:
    """(P, 4, L+1, 3) samples of each patch's four border curves, shared bit for bit.

    Two patches whose borders use the same control points (in either order, after merging
    points with identical coordinates) get identical border samples, because each distinct
    curve is evaluated once; a border whose four points coincide (a pole) is that point.
    """
    unique_points, canon = np.unique(points, axis=0, return_inverse=True)
    sides = canon.reshape(-1)[patches][:, _SIDES]  # (P, 4, 4)
    first, second, third, fourth = (sides[..., k] for k in range(4))
    reverse = np.where(first != fourth, fourth < first, third < second)
    canonical = np.where(reverse[..., None], sides[..., ::-1], sides)
    curves, which = np.unique(canonical.reshape(-1, 4), axis=0, return_inverse=True)
    control = unique_points[curves]  # (K, 4, 3)
    samples = w0 @ control  # (K, L+1, 3)
    pole = (curves == curves[:, :1]).all(axis=1)
    samples[pole] = control[pole, :1]
    per_side = samples[which.reshape(-1)].reshape(*sides.shape[:2], *samples.shape[1:])
    per_side[reverse] = per_side[reverse][:, ::-1]
    return per_side


def _limit_normals(
    control: np.ndarray,
    t: np.ndarray,
    weights: tuple[np.ndarray, np.ndarray, np.ndarray],
    ia: np.ndarray,
    ic: np.ndarray,
    flip: bool,
) -> np.ndarray:
    """First-order normals at samples (ia, ic) where the cross product itself vanishes.

    With N(s) = A(s) x B(s) along the line from the sample into the patch,
    (u, v) + s (h, k) with h, k = +1 or -1 pointing inwards, N(0) = 0 and N'(0) =
    A' x B + A x B' gives the direction N(s) takes as s -> 0+: the limit normal (at the
    teapot's poles, where a row collapses, it is P_u x P_uv). control: (K, 4, 4, 3).
    """
    w0, w1, w2 = weights
    h = np.where(t[ia] < 0.5, 1.0, -1.0)[:, None]
    k = np.where(t[ic] < 0.5, 1.0, -1.0)[:, None]

    def derivative(wu: np.ndarray, wv: np.ndarray) -> np.ndarray:
        return np.einsum("ki,kijd,kj->kd", wu[ia], control, wv[ic])

    su, sv = derivative(w1, w0), derivative(w0, w1)
    suu, svv, suv = derivative(w2, w0), derivative(w0, w2), derivative(w1, w1)
    dsu, dsv = h * suu + k * suv, h * suv + k * svv
    if flip:
        return np.cross(dsu, sv) + np.cross(su, dsv)
    return np.cross(dsv, su) + np.cross(sv, dsu)


def _quad_triangles(level: int, flip: bool) -> np.ndarray:
    """(L, L, 2, 3) local triangles of one patch's grid, row i (u) by column j (v).

    Quad (i, j) is split along (i, j)-(i+1, j+1) into triangles "abc" and "acd" with
    a = (i, j), b = (i+1, j), c = (i+1, j+1), d = (i, j+1); counter-clockwise around
    P_v x P_u (reversed when `flip`).
    """
    side = level + 1
    i, j = np.meshgrid(np.arange(level), np.arange(level), indexing="ij")
    a = i * side + j
    b, c, d = a + side, a + side + 1, a + 1
    if flip:
        first, second = (a, b, c), (a, c, d)
    else:
        first, second = (a, c, b), (a, d, c)
    return np.stack([np.stack(first, axis=-1), np.stack(second, axis=-1)], axis=2)


def _stitch_map(
    ids: np.ndarray, positions: np.ndarray, normals: np.ndarray, uvs: np.ndarray | None
) -> np.ndarray:
    """The vertex each candidate merges into: the smallest id with the same position and
    texture coordinates (float32, bit for bit) and a normal within ~1.4e-5 rad."""
    keys = [np.ascontiguousarray(positions[ids] + np.float32(0)).view(np.int32)]
    if uvs is not None:
        keys.append(np.ascontiguousarray(uvs[ids] + np.float32(0)).view(np.int32))
    key = np.concatenate(keys, axis=1)
    unit = normals[ids].astype(np.float64)
    unit /= np.linalg.norm(unit, axis=1, keepdims=True)
    target = ids.copy()
    active = np.arange(len(ids))
    while active.size:
        order = np.lexsort((ids[active], *key[active].T[::-1]))
        group = active[order]
        start = np.ones(len(group), dtype=bool)
        start[1:] = (key[group[1:]] != key[group[:-1]]).any(axis=1)
        leader = group[np.maximum.accumulate(np.where(start, np.arange(len(group)), 0))]
        close = np.einsum("ij,ij->i", unit[group], unit[leader]) >= 1.0 - _NORMAL_MERGE
        close |= group == leader  # a leader always settles, so the loop ends
        target[group[close]] = ids[leader[close]]
        active = group[~close]
    return target


class _Samples(NamedTuple):
    """What the blocks of `tessellate` fill in: per sample and per quad triangle."""

    positions: np.ndarray  # (P (L+1)^2, 3) float32
    normals: np.ndarray  # (P (L+1)^2, 3) float32, unit unless need_faces
    need_faces: np.ndarray  # (P (L+1)^2,) bool: no usable normal from the surface
    quad_bad: np.ndarray  # (P, L, L, 2) bool: the triangle has two corners at one position


def _evaluate_block(
    out: _Samples,
    block: tuple[int, int, int, int],
    control: np.ndarray,
    borders: np.ndarray,
    size: np.ndarray,
    bases: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray],
    flip: bool,
) -> None:
    """Sample rows r0..r1-1 of patches p0..p1-1 into `out` (plus row r1, which quads need)."""
    p0, p1, r0, r1 = block
    t, w0, w1, w2 = bases
    level = len(t) - 1
    side = level + 1
    stop = min(r1 + 1, side)  # one row past the band: the quads of its last row need it
    rows = r1 - r0
    # coordinate-major (3, n, 4, 4): every product below is a batch of small matmuls
    grid = np.ascontiguousarray(control[p0:p1].transpose(3, 0, 1, 2))
    along_u = w0[r0:stop] @ grid, w1[r0:stop] @ grid  # (3, n, R, 4): sums over rows i
    pos = along_u[0] @ w0.T  # (3, n, R, L+1)
    su = along_u[1] @ w0.T
    sv = along_u[0] @ w1.T
    if r0 == 0:
        pos[:, :, 0, :] = borders[p0:p1, 0].transpose(2, 0, 1)
    if stop == side:
        pos[:, :, -1, :] = borders[p0:p1, 1].transpose(2, 0, 1)
    pos[:, :, :, 0] = borders[p0:p1, 2, r0:stop].transpose(2, 0, 1)
    pos[:, :, :, level] = borders[p0:p1, 3, r0:stop].transpose(2, 0, 1)

    a, b = (su[:, :, :rows], sv[:, :, :rows]) if flip else (sv[:, :, :rows], su[:, :, :rows])
    n = np.empty_like(a)
    for k, (k1, k2) in enumerate(((1, 2), (2, 0), (0, 1))):
        np.multiply(a[k1], b[k2], out=n[k])
        n[k] -= a[k2] * b[k1]
    length = np.sqrt(np.einsum("d...,d...->...", n, n))  # (n, rows, L+1)
    floor = (_VANISHED * size[p0:p1] ** 2)[:, None, None]
    vanished = length <= floor
    if vanished.any():
        pl, ia, ic = np.nonzero(vanished)
        limit = _limit_normals(control[p0 + pl], t, (w0, w1, w2), r0 + ia, ic, flip)
        limit_length = np.linalg.norm(limit, axis=1)
        usable = limit_length > floor[pl, 0, 0]
        n[:, pl, ia, ic] = limit.T
        length[pl, ia, ic] = np.where(usable, limit_length, 1.0)
        flat = (p0 + pl) * side * side + (r0 + ia) * side + ic
        out.need_faces[flat[~usable]] = True
    n /= np.maximum(length, np.finfo(np.float64).tiny)
    span = slice(p0 * side * side + r0 * side, (p1 - 1) * side * side + r1 * side)
    out.positions[span] = pos[:, :, :rows].reshape(3, -1).T
    out.normals[span] = n.reshape(3, -1).T

    # triangles that collapse: compare the stored (float32) positions exactly
    quads = min(r1, level) - r0
    if quads <= 0:
        return
    p32 = pos[:, :, : quads + 1].astype(np.float32)
    same_u = (p32[:, :, :-1, :] == p32[:, :, 1:, :]).all(axis=0)  # (i,j) = (i+1,j)
    same_v = (p32[:, :, :, :-1] == p32[:, :, :, 1:]).all(axis=0)  # (i,j) = (i,j+1)
    same_d = (p32[:, :, :-1, :-1] == p32[:, :, 1:, 1:]).all(axis=0)  # (i,j) = (i+1,j+1)
    bad = out.quad_bad[p0:p1, r0 : r0 + quads]
    bad[..., 0] = same_u[:, :, :-1] | same_v[:, 1:, :] | same_d  # a b c
    bad[..., 1] = same_u[:, :, 1:] | same_v[:, :-1, :] | same_d  # a c d


def tessellate(
    patches: Any,
    points: Any,
    level: int,
    *,
    flip: bool = False,
    texcoords: bool = True,
    name: str = "bezier",
    max_vertices: int | None = None,
) -> Mesh:
    """An indexed mesh of bicubic Bezier patches, each sampled on an (L+1) x (L+1) grid.

    p(u, v) = U M P M^T V^T at u, v = 0, 1/L, ..., 1 (row i of a patch's control grid
    goes with u), evaluated for all patches and samples together as (U M) P (V M)^T.

    - Outside: the side of P_v x P_u, the side the course's teapot faces out on (all 32
      patches) and the side from which the (1-v, 1-u) image reads upright and unmirrored;
      `flip=True` takes P_u x P_v (the seed's formula) instead. Triangles wind
      counter-clockwise seen from the normal's side.
    - Normals: normalize(cross product of the partial derivatives). Where it vanishes
      (below 1e-10 of the patch size squared: a row of control points collapsed to one
      point, as at the teapot's lid tip and bottom centre) the limit normal approached
      from inside the patch is used; where that vanishes too, the area-weighted normal of
      the vertex's faces. Never NaN, never zero length.
    - Texture coordinates: the seed's (1-v, 1-u) per patch (`texcoords=False`: none).
    - Stitching: border samples of patches that share a border curve are computed once, so
      they coincide bit for bit; border vertices then merge when position and texture
      coordinates agree exactly and normals within ~1.4e-5 rad. Triangles with two corners
      at the same position (one per quad along a collapsed row) are dropped, and vertices
      no triangle uses are removed. Vertices keep patch-major, row-major sample order.

    Counts: at most P (L+1)^2 vertices and 2 P L^2 triangles; each collapsed border costs
    L triangles and at least one vertex (see `teapot` for its exact counts).
    """
    idx, pts = _checked(patches, points)
    level = parameters.count("level", level, 1)
    side = level + 1
    per_patch = side * side
    total = len(idx) * per_patch
    parameters.budget(total, max_vertices)

    t, w0, w1, w2 = _bases(level)
    borders = _border_samples(idx, pts, w0)
    control = pts[idx].reshape(-1, 4, 4, 3)
    size = np.ptp(pts[idx], axis=1).max(axis=1)  # (P,) largest extent of each control grid

    out = _Samples(
        positions=np.empty((total, 3), dtype=np.float32),
        normals=np.empty((total, 3), dtype=np.float32),
        need_faces=np.zeros(total, dtype=bool),
        quad_bad=np.empty((len(idx), level, level, 2), dtype=bool),
    )
    rows_per_block = max(1, _BLOCK_SAMPLES // side)
    if rows_per_block >= side:  # whole patches per block
        step = max(1, _BLOCK_SAMPLES // per_patch)
        blocks = [(p, min(p + step, len(idx)), 0, side) for p in range(0, len(idx), step)]
    else:  # one patch, a band of rows at a time
        bands = [(r, min(r + rows_per_block, side)) for r in range(0, side, rows_per_block)]
        blocks = [(p, p + 1, r0, r1) for p in range(len(idx)) for r0, r1 in bands]
    for block in blocks:
        _evaluate_block(out, block, control, borders, size, (t, w0, w1, w2), flip)
    positions, normals, need_faces, quad_bad = out

    uvs = None
    if texcoords:
        patch_uv = np.empty((side, side, 2), dtype=np.float32)
        patch_uv[..., 0] = (1.0 - t)[None, :]  # 1 - v along the row
        patch_uv[..., 1] = (1.0 - t)[:, None]  # 1 - u down the columns
        uvs = np.tile(patch_uv.reshape(1, -1, 2), (len(idx), 1, 1)).reshape(-1, 2)

    kept = ~quad_bad
    offsets = np.arange(len(idx), dtype=np.uint32) * np.uint32(per_patch)
    local = _quad_triangles(level, flip).astype(np.uint32)  # (L, L, 2, 3)
    triangles = (local + offsets[:, None, None, None, None]).reshape(-1, 3)
    if not kept.all():
        triangles = np.compress(kept.reshape(-1), triangles, axis=0)
    if len(triangles) == 0:
        raise MeshgenError("every patch collapses to a point: the surface has no triangles")

    # stitch: patches meet along their borders, and inside a patch no two samples share
    # texture coordinates, so only border samples are candidates
    ring = np.zeros((side, side), dtype=bool)
    ring[[0, -1], :] = ring[:, [0, -1]] = True
    candidates = (np.arange(len(idx))[:, None] * per_patch + np.flatnonzero(ring)).reshape(-1)
    candidates = candidates[~need_faces[candidates]]
    target = _stitch_map(candidates, positions, normals, uvs)
    moved, target = candidates[target != candidates], target[target != candidates]

    # a vertex is used when one of its (up to six) grid triangles is kept, or it is the
    # target of a merged vertex that is used; quad (i, j) holds a, c in both triangles,
    # b = (i+1, j) in the first and d = (i, j+1) in the second
    used = np.zeros((len(idx), side, side), dtype=bool)
    both = kept[..., 0] | kept[..., 1]
    used[:, :-1, :-1] |= both
    used[:, 1:, 1:] |= both
    used[:, 1:, :-1] |= kept[..., 0]
    used[:, :-1, 1:] |= kept[..., 1]
    used = used.reshape(-1)
    if moved.size or not used.all():
        referenced = used[moved]
        used[moved] = False
        used[target[referenced]] = True
        final = (np.cumsum(used) - 1).astype(np.uint32)
        final[moved] = final[target]
        triangles = np.take(final, triangles)
        keep = np.flatnonzero(used)
        positions = np.take(positions, keep, axis=0)
        normals = np.take(normals, keep, axis=0)
        uvs = None if uvs is None else np.take(uvs, keep, axis=0)
        need_faces = need_faces[keep]
    if need_faces.any():
        normals[need_faces] = vertex_normals(positions, triangles)[need_faces]
    return Mesh(positions, triangles, normals, uvs, name=name)


# -- the teapot and the course's command line ------------------------------------------------


def teapot_patches() -> PatchSet:
    """The course's Utah teapot shipped with meshgen: 32 patches, 290 points, Z-up."""
    source = resources.files("meshgen").joinpath("data/teapot.patch")
    return parse_patch(source.read_text(encoding="utf-8"), file="teapot.patch")


def teapot(level: int = 10, **options: Any) -> Mesh:
    """The course's Utah teapot (Z-up, z from 0 to 3.15) tessellated at `level`.

    Counts at level L: vertices = 32 (L+1)^2 - 6 L - 16 - 4 [L even], triangles =
    64 L^2 - 8 L. Of 32 (L+1)^2 samples and 64 L^2 triangles: 8 patches have a border
    collapsed to a point (4 at the lid tip, 4 at the bottom centre); each loses the L
    triangles along it and its unused v = 1 pole sample, and the 4 patches around a pole
    share the L remaining pole vertices (same position, normal +-Z, uv (1-v, 1)): 6 L + 8.
    The 4 bottom patches meet the 4 lower body patches along reversed, tangent-continuous
    borders, where uv agree at the 4 rim corners (2 pairs each: 8) and, for even L, at the
    middle sample of each border (uv (1/2, 0): 4).
    """
    patch_set = teapot_patches()
    options.setdefault("name", "teapot")
    return tessellate(patch_set.patches, patch_set.points, level, **options)


def bezier_patch_mesh(path: str | Path, level: int, **options: Any) -> Mesh:
    """Read a `.patch` file and tessellate it at `level` (options as for `tessellate`)."""
    patch_set = read_patch(path)
    options.setdefault("name", Path(path).stem)
    return tessellate(patch_set.patches, patch_set.points, level, **options)


def patch_mesh_from_args(args: list[str], **options: Any) -> Mesh:
    """The course's `patch` arguments, `[file.patch] level`, as a mesh (shipped teapot if no file).

    `options` go to `tessellate`. Raises ParameterError for a wrong number of arguments or
    a level that is not a whole number >= 1, and MeshgenError (naming the line) for a bad
    file.
    """
    if len(args) not in (1, 2):
        raise ParameterError(
            f"patch takes [file.patch] tessellation_level, got {plural(len(args), 'argument')}"
        )
    text = args[-1].strip()
    if not _INT.fullmatch(text) or int(text) < 1:
        raise ParameterError(
            f"tessellation level must be a whole number >= 1, got {shorten(args[-1])}"
        )
    level = int(text)
    if len(args) == 1:
        return teapot(level, **options)
    return bezier_patch_mesh(args[0], level, **options)
