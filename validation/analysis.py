"""`MeshAnalysis`: what every check shares (face normals, areas, welded topology), built once."""

from __future__ import annotations

from functools import cached_property

import numpy as np

from meshgen.mesh import Mesh
from validation.topology import Topology, next_half


class MeshAnalysis:
    """Lazily computed, cached facts about one mesh that several checks read.

    Geometry is computed in float32 around the bounding-box centre (precise enough for
    angles and zero-area tests at the weld tolerance, half the memory traffic of float64);
    sums are accumulated in float64.
    """

    def __init__(self, mesh: Mesh, tolerance: float | None = None) -> None:
        self.mesh = mesh
        self.welded = mesh.welded(tolerance)
        self.tolerance = float(self.welded.tolerance)

    # -- geometry ------------------------------------------------------------------------
    @cached_property
    def corner_columns(self) -> np.ndarray:
        """(3, M) int64: the render vertex of corner 0, 1, 2 of every triangle."""
        return self.mesh.triangles.T.astype(np.int64)

    @cached_property
    def finite_positions(self) -> np.ndarray:
        """(N,) whether each position is finite."""
        return _finite_rows(self.mesh.positions)

    @cached_property
    def finite_triangles(self) -> np.ndarray:
        """(M,) whether all three corners of each triangle have finite positions."""
        if self.finite_positions.all():
            return np.ones(self.mesh.triangle_count, dtype=bool)
        cols = self.corner_columns
        ok = self.finite_positions
        return np.take(ok, cols[0]) & np.take(ok, cols[1]) & np.take(ok, cols[2])

    @cached_property
    def centre(self) -> np.ndarray:
        """The bounding-box centre of the finite positions (float64)."""
        pos = self.mesh.positions
        if not self.finite_positions.all():
            pos = pos[self.finite_positions]
        if len(pos) == 0:
            return np.zeros(3)
        return (pos.min(axis=0).astype(np.float64) + pos.max(axis=0)) / 2

    @cached_property
    def _corners(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        pos = self.mesh.positions - self.centre.astype(np.float32)
        if not self.finite_positions.all():
            pos[~self.finite_positions] = 0
        cols = self.corner_columns
        return tuple(np.take(pos, cols[k], axis=0) for k in range(3))

    @cached_property
    def face_normals(self) -> np.ndarray:
        """(M, 3) float32 unnormalised face normals (length twice the area; 0 if not finite)."""
        a, b, c = self._corners
        return np.cross(b - a, c - a)

    @cached_property
    def double_areas(self) -> np.ndarray:
        """(M,) float32 twice each triangle's area."""
        f = self.face_normals
        return np.sqrt(np.einsum("ij,ij->i", f, f))

    @cached_property
    def collapsed(self) -> np.ndarray:
        """(M,) triangles with two corners on one welded vertex."""
        t = self.welded.triangles
        return (t[:, 0] == t[:, 1]) | (t[:, 1] == t[:, 2]) | (t[:, 2] == t[:, 0])

    @cached_property
    def degenerate(self) -> np.ndarray:
        """(M,) zero-area triangles: height over the longest edge at most the weld tolerance.

        No edge is longer than the bounding-box diagonal, so only triangles with twice the
        area under tolerance * diagonal need their longest edge measured.
        """
        tol = np.float32(self.tolerance)
        diagonal = np.float32(self.mesh.diagonal()) if self.finite_positions.all() else None
        areas = self.double_areas
        if diagonal is not None and np.isfinite(diagonal):
            candidates = np.flatnonzero(areas <= tol * diagonal)
        else:
            candidates = np.arange(len(areas))
        flat = np.zeros(len(areas), dtype=bool)
        if len(candidates):
            a, b, c = (np.take(p, candidates, axis=0) for p in self._corners)
            longest = np.sqrt(np.maximum.reduce(
                [np.einsum("ij,ij->i", d, d) for d in (b - a, c - b, a - c)]
            ))
            flat[candidates] = np.take(areas, candidates) <= tol * longest
        return (flat & self.finite_triangles) | self.collapsed

    @cached_property
    def volume_terms(self) -> np.ndarray:
        """(M,) float32 six times the signed volume of each triangle's tetrahedron with the centre.

        Divided by 6 only after summing, so that exact terms stay exact.
        """
        a = self._corners[0]
        return np.einsum("ij,ij->i", a, self.face_normals)

    # -- welded topology -----------------------------------------------------------------
    @cached_property
    def _topology_build(self) -> tuple[Topology, np.ndarray, np.ndarray, np.ndarray]:
        """The topology of the distinct, non-collapsed triangles, and the repeats left out."""
        vertex_count = len(self.welded.positions)
        wtri = self.welded.triangles
        kept = np.flatnonzero(~self.collapsed)
        topo = Topology(wtri if len(kept) == len(wtri) else np.take(wtri, kept, axis=0),
                        vertex_count)
        candidates = topo.duplicate_candidates()
        none = np.zeros(0, dtype=np.int64)
        if len(candidates) == 0:
            return topo, kept, none, none
        original = kept[candidates]
        repeats, twins = _repeated_triangles(wtri[original].astype(np.int64), original)
        if len(repeats) == 0 and len(twins) == 0:
            return topo, kept, none, none
        drop = np.zeros(self.mesh.triangle_count, dtype=bool)
        drop[repeats] = True
        drop[twins] = True
        drop[self.collapsed] = True
        kept = np.flatnonzero(~drop)
        return Topology(np.take(wtri, kept, axis=0), vertex_count), kept, repeats, twins

    @property
    def topology(self) -> Topology:
        """The welded topology of the triangles that are neither collapsed nor repeats."""
        return self._topology_build[0]

    @property
    def topology_triangles(self) -> np.ndarray:
        """Mesh triangle number of each triangle in `topology`."""
        return self._topology_build[1]

    @property
    def duplicate_triangles(self) -> np.ndarray:
        """Triangles repeating an earlier one's corners with the same winding."""
        return self._topology_build[2]

    @property
    def double_sided_triangles(self) -> np.ndarray:
        """Triangles repeating an earlier one's corners with the opposite winding."""
        return self._topology_build[3]

    @cached_property
    def _render_corners(self) -> np.ndarray:
        """(H,) render vertex of each topology corner."""
        kept = self.topology_triangles
        tri = self.mesh.triangles
        if len(kept) != len(tri):
            tri = np.take(tri, kept, axis=0)
        return tri.reshape(-1).astype(np.int64)

    def render_edges(self, halves: np.ndarray) -> np.ndarray:
        """(k, 2) render vertex pairs of topology half-edges (for reports)."""
        corners = self._render_corners
        halves = np.asarray(halves, dtype=np.int64)
        return np.stack([np.take(corners, halves), np.take(corners, next_half(halves))], axis=1)

    def render_corner(self, halves: np.ndarray) -> np.ndarray:
        """Render vertex at the start of each topology half-edge."""
        return self._render_corners[np.asarray(halves, dtype=np.int64)]

    def render_triangle(self, halves: np.ndarray) -> np.ndarray:
        """Mesh triangle number of each topology half-edge."""
        return self.topology_triangles[np.asarray(halves, dtype=np.int64) // 3]

    @cached_property
    def components(self) -> dict[str, np.ndarray]:
        """Per component: triangles, closed, manifold, consistent, signed volume, Euler, genus.

        "oriented" marks the components whose signed volume means something: closed, every
        edge on two triangles, wound consistently (a vertex where fans touch does not
        matter for the volume).
        """
        topo = self.topology
        count = topo.component_count
        faces = np.bincount(topo.component_of_triangle, minlength=count)
        open_ = topo.per_component(topo.boundary_halves // 3) > 0
        nm_edges = topo.per_component(topo.non_manifold_halves // 3) > 0
        nm_vertices = np.zeros(count, dtype=bool)
        if len(topo.non_manifold_vertices):
            on_vertex = np.zeros(topo.vertex_count, dtype=bool)
            on_vertex[topo.non_manifold_vertices] = True
            corners = np.flatnonzero(on_vertex[topo.src])
            nm_vertices[topo.component_of_triangle[corners // 3]] = True
        inconsistent = topo.per_component(topo.inconsistent_halves // 3) > 0
        kept = self.topology_triangles
        weights = np.where(self.finite_triangles, self.volume_terms, 0)
        if len(kept) != self.mesh.triangle_count:
            weights = np.take(weights, kept)
        volume = np.bincount(topo.component_of_triangle, weights=weights, minlength=count) / 6
        edges = topo.per_component(topo.edge_half // 3)
        vertices = topo.fans_per_component()
        euler = vertices - edges + faces
        loops = topo.loops_per_component()
        # genus of the surface with each vertex split into its fans: defined when every
        # edge has at most two triangles and they agree on the winding (chi = 2 - 2g - b)
        genus_defined = ~nm_edges & ~inconsistent
        genus = np.where(genus_defined, (2 - euler - loops) // 2, -1)
        return {
            "triangles": faces, "closed": ~open_, "manifold": ~nm_edges & ~nm_vertices,
            "manifold_edges": ~nm_edges,
            "consistent": ~inconsistent, "volume": volume, "euler": euler,
            "holes": loops, "genus": genus,
            "oriented": ~open_ & ~nm_edges & ~inconsistent,
        }


def _finite_rows(array: np.ndarray) -> np.ndarray:
    """(N,) whether every value of each row is finite (fast when all are)."""
    if np.isfinite(array).all():
        return np.ones(len(array), dtype=bool)
    return np.isfinite(array).all(axis=1)


def _repeated_triangles(tri: np.ndarray, index: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Among candidate triangles (welded corners `tri`, mesh numbers `index`), the repeats.

    Returns (same-winding repeats, opposite-winding twins) of the first triangle with the
    same three corners. A triangle's winding class is the parity of its corner order:
    (x, y, z) is a rotation of the ascending order exactly when two of x<y, y<z, z<x hold.
    """
    rises = (tri[:, 0] < tri[:, 1]).astype(int) + (tri[:, 1] < tri[:, 2]) + (tri[:, 2] < tri[:, 0])
    even = rises == 2
    corners = np.sort(tri, axis=1)
    _, group = np.unique(corners, axis=0, return_inverse=True)
    group = group.reshape(-1)
    order = np.lexsort((index, group))
    group, index, even = group[order], index[order], even[order]
    first = np.ones(len(group), dtype=bool)
    first[1:] = group[1:] != group[:-1]
    head = np.flatnonzero(first)[np.cumsum(first) - 1]
    later = ~first
    same = even == even[head]
    return np.sort(index[later & same]), np.sort(index[later & ~same])
