"""`MeshAnalysis`: what every check shares (face normals, areas, welded topology), built once."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from functools import cached_property

import numpy as np

from meshgen import geometry, threads
from meshgen.mesh import Mesh
from meshgen.topology import Topology, rotate_corners

#: meshes of this many triangles or more are analysed in two threads where two are allowed
PARALLEL_FROM = 1 << 16


class MeshAnalysis:
    """Lazily computed, cached facts about one mesh that several checks read.

    Geometry is computed in float32 around the bounding-box centre (precise enough for
    angles and zero-area tests at the weld tolerance, half the memory traffic of float64);
    sums are accumulated in float64.
    """

    def __init__(self, mesh: Mesh, tolerance: float | None = None) -> None:
        self.mesh = mesh
        self.tolerance = mesh.default_weld_tolerance() if tolerance is None else float(tolerance)
        #: whether the checks may run in two threads (`shared_facts` first)
        self.parallel = mesh.triangle_count >= PARALLEL_FROM and threads.available() >= 2
        if not self.parallel:
            self.welded = mesh.welded(tolerance)
            return
        # a big mesh's per-triangle geometry and per-vertex facts (none of them welded)
        # are computed in a second thread while this one welds: both are NumPy steps that
        # let the other run
        def unwelded() -> None:
            self.__dict__["_geometry"] = self._compute_geometry()
            self.render_use  # noqa: B018
            self.finite_triangles  # noqa: B018

        with ThreadPoolExecutor(max_workers=1) as pool:
            job = pool.submit(unwelded)
            self.welded = mesh.welded(tolerance)
            job.result()

    def shared_facts(self) -> None:
        """Compute the per-vertex and per-triangle facts that checks of both kinds read, so
        that two threads running checks do not compute them twice."""
        for name in ("corner_columns", "render_use", "finite_positions", "all_finite",
                     "finite_triangles", "collapsed", "degenerate"):
            getattr(self, name)

    # -- geometry ------------------------------------------------------------------------
    # Per-triangle geometry is kept as structure-of-arrays, (3, M) with one row per axis:
    # gathers and arithmetic on contiguous 1-D rows are several times faster than on
    # (M, 3) rows of three.
    @cached_property
    def corner_columns(self) -> np.ndarray:
        """(3, M) int64: the render vertex of corner 0, 1, 2 of every triangle."""
        return self.mesh.triangles.T.astype(np.int64)

    @cached_property
    def render_use(self) -> np.ndarray:
        """(N,) how many triangle corners use each render vertex."""
        return np.bincount(self.corner_columns.reshape(-1), minlength=self.mesh.vertex_count)

    @cached_property
    def finite_positions(self) -> np.ndarray:
        """(N,) whether each position is finite."""
        return finite_rows(self.mesh.positions)

    @cached_property
    def all_finite(self) -> bool:
        """Whether every position is finite."""
        return bool(self.finite_positions.all())

    @cached_property
    def finite_triangles(self) -> np.ndarray:
        """(M,) whether all three corners of each triangle have finite positions."""
        if self.all_finite:
            return np.ones(self.mesh.triangle_count, dtype=bool)
        cols = self.corner_columns
        ok = self.finite_positions
        return np.take(ok, cols[0]) & np.take(ok, cols[1]) & np.take(ok, cols[2])

    @cached_property
    def bounds(self) -> np.ndarray | None:
        """(2, 3) float64 lowest and highest finite position, or None when there is none."""
        return geometry.bounds(self.mesh.positions)

    @cached_property
    def diagonal(self) -> float:
        """Length of the bounding-box diagonal of the finite positions."""
        return geometry.diagonal(self.bounds)

    @cached_property
    def _geometry(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        return self._compute_geometry()

    def _compute_geometry(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Face normals, double areas, volume terms and zero-area flags in one pass.

        The corners (float32, around the centre; gathered once) are big and needed by
        nothing else, so they live only here.
        """
        centre = 0 if self.bounds is None else self.bounds.mean(axis=0)
        a, b, c = geometry.corners(self.mesh.positions, self.corner_columns, centre,
                                   np.float32, None if self.all_finite else self.finite_positions)
        normals = geometry.face_normals(a, b, c)
        areas = geometry.double_areas(normals)
        volume = (a * normals).sum(axis=0)
        flat = geometry.flat_triangles(a, b, c, areas, self.tolerance, self.diagonal)
        return normals, areas, volume, flat

    @property
    def face_normals(self) -> np.ndarray:
        """(3, M) float32 unnormalised face normals (length twice the area; 0 if not finite)."""
        return self._geometry[0]

    @property
    def double_areas(self) -> np.ndarray:
        """(M,) float32 twice each triangle's area."""
        return self._geometry[1]

    @property
    def volume_terms(self) -> np.ndarray:
        """(M,) float32 six times the signed volume of each triangle's tetrahedron with the centre.

        Divided by 6 only after summing, so that exact terms stay exact.
        """
        return self._geometry[2]

    @cached_property
    def collapsed(self) -> np.ndarray:
        """(M,) triangles with two corners on one welded vertex."""
        t = self.welded.triangles.T
        return (t[0] == t[1]) | (t[1] == t[2]) | (t[2] == t[0])

    @cached_property
    def degenerate(self) -> np.ndarray:
        """(M,) zero-area triangles (`geometry.flat_triangles` at the weld tolerance) and
        collapsed ones."""
        flat = self._geometry[3]
        if not self.all_finite:
            flat = flat & self.finite_triangles
        return flat | self.collapsed

    # -- welded topology -----------------------------------------------------------------
    @cached_property
    def _topology_build(self) -> tuple[Topology, np.ndarray, np.ndarray, np.ndarray]:
        """The topology of the distinct, non-collapsed triangles, and the repeats left out."""
        vertex_count = len(self.welded.positions)
        wtri = self.welded.triangles
        kept = np.flatnonzero(~self.collapsed)
        if len(kept) == len(wtri):
            # every render vertex used means every welded vertex is used
            everything = vertex_count if self.render_use.all() else None
            topo = Topology(wtri, vertex_count, referenced=everything)
        else:
            topo = Topology(np.take(wtri, kept, axis=0), vertex_count)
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
    def _render_triangles(self) -> np.ndarray:
        """(F, 3) uint32 render triangles of the topology (the mesh's own array if all)."""
        kept = self.topology_triangles
        tri = self.mesh.triangles
        if len(kept) != len(tri):
            tri = np.take(tri, kept, axis=0)
        return tri

    @cached_property
    def render_src(self) -> np.ndarray:
        """(H,) render vertex at the start of each topology half-edge."""
        return self._render_triangles.reshape(-1)

    @cached_property
    def render_dst(self) -> np.ndarray:
        """(H,) render vertex at the end of each topology half-edge."""
        return rotate_corners(self._render_triangles).reshape(-1)

    def render_edges(self, halves: np.ndarray) -> np.ndarray:
        """(k, 2) render vertex pairs of topology half-edges (for reports)."""
        halves = np.asarray(halves, dtype=np.int64)
        return np.stack([np.take(self.render_src, halves), np.take(self.render_dst, halves)],
                        axis=1)

    def render_corner(self, halves: np.ndarray) -> np.ndarray:
        """Render vertex at the start of each topology half-edge."""
        return np.take(self.render_src, np.asarray(halves, dtype=np.int64))

    def render_triangle(self, halves: np.ndarray) -> np.ndarray:
        """Mesh triangle number of each topology half-edge."""
        return self.topology_triangles[np.asarray(halves, dtype=np.int64) // 3]

    @cached_property
    def components(self) -> dict[str, np.ndarray]:
        """Per component: triangles, closed, manifold, consistent, signed volume, Euler, genus.

        "oriented" marks the components whose signed volume means something: closed, every
        edge on two triangles, wound consistently (a vertex where fans touch does not
        matter for the volume), and not flat: volume over area, the shell's mean
        thickness, above the weld tolerance.
        """
        topo = self.topology
        count = topo.component_count
        single = count == 1

        def tally(triangles: np.ndarray) -> np.ndarray:
            if single:
                return np.array([len(triangles)])
            return topo.per_component(triangles)

        faces = tally(np.arange(topo.face_count))
        open_ = tally(topo.boundary_halves // 3) > 0
        nm_edges = tally(topo.non_manifold_halves // 3) > 0
        nm_vertices = np.zeros(count, dtype=bool)
        if len(topo.non_manifold_vertices):
            on_vertex = np.zeros(topo.vertex_count, dtype=bool)
            on_vertex[topo.non_manifold_vertices] = True
            corners = np.flatnonzero(on_vertex[topo.src])
            nm_vertices[topo.component_of_triangle[corners // 3]] = True
        inconsistent = tally(topo.inconsistent_halves // 3) > 0
        terms = self.volume_terms
        if not self.all_finite:
            terms = np.where(self.finite_triangles, terms, 0)
        kept = self.topology_triangles
        if len(kept) != self.mesh.triangle_count:
            terms = np.take(terms, kept)
        areas = self.double_areas
        if not self.all_finite:
            areas = np.where(self.finite_triangles, areas, 0)
        if len(kept) != self.mesh.triangle_count:
            areas = np.take(areas, kept)
        if single:
            volume = np.array([terms.sum(dtype=np.float64) / 6])
            area = np.array([areas.sum(dtype=np.float64) / 2])
        else:
            labels = topo.component_of_triangle
            volume = np.bincount(labels, weights=terms, minlength=count) / 6
            area = np.bincount(labels, weights=areas, minlength=count) / 2
        edges = np.array([topo.edge_total]) if single else topo.per_component(topo.edge_half // 3)
        if topo.one_fan_each_by_euler:
            euler = np.full(count, 2)  # proved so: see Topology.one_fan_each_by_euler
        else:
            euler = topo.fans_per_component() - edges + faces
        loops = topo.loops_per_component()
        # genus of the surface with each vertex split into its fans: defined when every
        # edge has at most two triangles and they agree on the winding (chi = 2 - 2g - b)
        genus_defined = ~nm_edges & ~inconsistent
        genus = np.where(genus_defined, (2 - euler - loops) // 2, -1)
        return {
            "triangles": faces, "closed": ~open_, "manifold": ~nm_edges & ~nm_vertices,
            "manifold_edges": ~nm_edges,
            "consistent": ~inconsistent, "volume": volume, "area": area, "euler": euler,
            "holes": loops, "genus": genus,
            "oriented": ~open_ & ~nm_edges & ~inconsistent
            & (np.abs(volume) > self.tolerance * area),
        }


def finite_rows(array: np.ndarray) -> np.ndarray:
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
