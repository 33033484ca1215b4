"""`recompute_normals`: flat per-face normals, or smooth ones split at edges above an angle."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from meshgen import topology
from meshgen.errors import ParameterError
from meshgen.mesh import Mesh

MODES = ("smooth", "flat")


@dataclass(frozen=True)
class NormalsResult:
    """The mesh with new normals; vertex counts before and after, and the sharp edges found."""

    mesh: Mesh
    mode: str
    angle: float | None
    vertices_before: int
    vertices_after: int
    sharp_edges: int


def _unit(vectors: np.ndarray) -> np.ndarray:
    """Rows scaled to length 1; zero rows become +Y (the convention of meshgen.vertex_normals)."""
    length = np.linalg.norm(vectors, axis=1, keepdims=True)
    out = np.tile([0.0, 1.0, 0.0], (len(vectors), 1))
    np.divide(vectors, length, out=out, where=length > 0)
    return out


def flat_normals(mesh: Mesh) -> Mesh:
    """Every triangle gets three vertices of its own carrying its face normal."""
    corners = mesh.triangles.reshape(-1).astype(np.int64)
    face = _unit(mesh.face_normals())
    return Mesh(
        mesh.positions[corners],
        np.arange(len(corners)).reshape(-1, 3),
        np.repeat(face, 3, axis=0),
        None if mesh.uvs is None else mesh.uvs[corners],
        name=mesh.name,
        finite=False,
    )


def _corner_links(welded: np.ndarray, face_unit: np.ndarray, cos_limit: float) -> tuple[
    np.ndarray, int
]:
    """Pairs of corners (face*3 + k) to smooth together, and the number of sharp edges.

    Two faces are smoothed across an edge that exactly they two share when their unit
    normals are within the angle; the corners of both faces at each end of that edge join.
    """
    m = len(welded)
    edge_id, counts = topology.edge_groups(welded)
    # half-edge h = 3 f + k runs from corner h (of face f) to the next corner of f
    h = np.arange(3 * m)
    face = h // 3
    start = h
    end = topology.next_half(h)
    manifold = counts[edge_id] == 2
    order = np.argsort(edge_id[manifold], kind="stable")
    pairs = h[manifold][order].reshape(-1, 2)
    one, two = pairs[:, 0], pairs[:, 1]
    dots = np.einsum("ij,ij->i", face_unit[face[one]], face_unit[face[two]])
    smooth = dots >= cos_limit
    sharp = int((~smooth).sum()) + int((counts > 2).sum())
    one, two = one[smooth], two[smooth]
    flat_corners = welded.reshape(-1)
    # match the ends by welded vertex: two's start is one's start or one's end
    same = flat_corners[start[one]] == flat_corners[start[two]]
    a = np.concatenate([start[one], end[one]])
    b = np.concatenate([np.where(same, start[two], end[two]), np.where(same, end[two], start[two])])
    return np.stack([a, b], axis=1), sharp


def corner_angles(mesh: Mesh) -> np.ndarray:
    """(3M,) float64 interior angle of each triangle corner, in radians (0 when degenerate)."""
    pos = mesh.positions.astype(np.float64)
    tri = mesh.triangles.astype(np.int64)
    out = np.zeros((len(tri), 3))
    for k in range(3):
        here = pos[tri[:, k]]
        u = pos[tri[:, (k + 1) % 3]] - here
        v = pos[tri[:, (k + 2) % 3]] - here
        out[:, k] = np.arctan2(np.linalg.norm(np.cross(u, v), axis=1), np.einsum("ij,ij->i", u, v))
    return out.reshape(-1)


def smooth_normals(mesh: Mesh, angle: float | None = None) -> tuple[Mesh, int]:
    """Angle-weighted smooth normals, split where adjacent faces differ by more than `angle`.

    Each corner adds its face's unit normal times its angle (Thuermer and Wuethrich 1998,
    "Computing vertex normals from polygonal facets"), so the result does not depend on
    how a surface was cut into triangles.

    Faces meet across edges of the welded (by position) topology, so uv seams stay smooth;
    a vertex is split only where its corners end up in different smoothing groups.
    Returns the mesh and the number of sharp (split) edges. Unreferenced vertices are dropped.
    """
    cos_limit = -1.0 if angle is None else math.cos(math.radians(angle))
    welded = mesh.welded().triangles.astype(np.int64)
    face_unit = _unit(mesh.face_normals())
    links, sharp = _corner_links(welded, face_unit, cos_limit - 1e-12)
    corners = 3 * mesh.triangle_count
    n_groups, group = topology.components(corners, links)
    weights = np.repeat(face_unit, 3, axis=0) * corner_angles(mesh)[:, None]
    sums = np.stack(
        [np.bincount(group, weights=weights[:, k], minlength=n_groups) for k in range(3)], axis=1
    )
    # a group of degenerate faces only: fall back to +Y via _unit
    group_normal = _unit(sums)
    render = mesh.triangles.reshape(-1).astype(np.int64)
    key = render * max(n_groups, 1) + group
    unique_keys, inverse = np.unique(key, return_inverse=True)
    vertex = unique_keys // max(n_groups, 1)
    vertex_group = unique_keys % max(n_groups, 1)
    out = Mesh(
        mesh.positions[vertex],
        inverse.reshape(-1, 3),
        group_normal[vertex_group],
        None if mesh.uvs is None else mesh.uvs[vertex],
        name=mesh.name,
        finite=False,
    )
    return out, sharp


def recompute_normals(mesh: Mesh, mode: str = "smooth", angle: float | None = None) -> (
    NormalsResult
):
    """New normals: "flat" (per-face vertices) or "smooth" (optionally split above `angle`°)."""
    if mode not in MODES:
        raise ParameterError(f"normals mode must be one of {', '.join(MODES)}, got {mode!r}")
    if angle is not None:
        if mode == "flat":
            raise ParameterError("an angle threshold applies to smooth normals only")
        if not (math.isfinite(angle) and 0 < angle <= 180):
            raise ParameterError(f"angle must be in (0, 180] degrees, got {angle}")
    if mode == "flat":
        out, sharp = flat_normals(mesh), topology.topology_of(
            mesh.welded().triangles
        ).edge_total
    else:
        out, sharp = smooth_normals(mesh, angle)
    return NormalsResult(out, mode, angle, mesh.vertex_count, out.vertex_count, sharp)
