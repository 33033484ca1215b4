"""`repair`: drop degenerate and duplicate triangles, fix winding and inside-out shells, close
small holes; judged on the welded topology, applied to the render mesh so seams survive.

Winding and holes go through pymeshlab (coherent re-orientation and MeshLab's ear-cutting
hole filler, which can be limited to chosen holes), inside-out shells through trimesh's
per-body volume test; the bookkeeping (what was removed, flipped, added) is NumPy.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from meshgen import geometry, topology
from meshgen.errors import ParameterError
from meshgen.mesh import Mesh, vertex_normals

#: holes with at most this many edges are candidates for closing
MAX_HOLE_EDGES = 30
#: ... and only if their area is at most this fraction of their shell's area
MAX_HOLE_FRACTION = 0.05


@dataclass(frozen=True)
class RepairResult:
    """The repaired mesh and a count of every change; `notes` say what could not be done."""

    mesh: Mesh
    degenerate_removed: int = 0
    duplicates_removed: int = 0
    flipped: int = 0
    shells_inverted: int = 0
    holes_filled: int = 0
    triangles_added: int = 0
    vertices_removed: int = 0
    notes: tuple[str, ...] = field(default_factory=tuple)

    @property
    def changed(self) -> bool:
        """True when anything was changed."""
        return any(
            (self.degenerate_removed, self.duplicates_removed, self.flipped,
             self.shells_inverted, self.triangles_added, self.vertices_removed)
        )


def degenerate_faces(positions: np.ndarray, triangles: np.ndarray, tolerance: float) -> (
    np.ndarray
):
    """(M,) bool: a repeated vertex, a non-finite corner, or zero area at `tolerance`
    (`geometry.flat_triangles`, the test validation reports DEGENERATE_TRIANGLES by)."""
    tri = np.asarray(triangles, dtype=np.int64)
    repeated = (tri[:, 0] == tri[:, 1]) | (tri[:, 1] == tri[:, 2]) | (tri[:, 2] == tri[:, 0])
    a, b, c = geometry.corners(positions, tri.T)
    twice_area = geometry.double_areas(geometry.face_normals(a, b, c))
    flat = geometry.flat_triangles(a, b, c, twice_area, tolerance)
    return repeated | flat | ~np.isfinite(twice_area)


def duplicate_faces(triangles: np.ndarray) -> np.ndarray:
    """(M,) bool: faces using the same three vertices as an earlier face (either winding)."""
    if len(triangles) == 0:
        return np.zeros(0, dtype=bool)
    _, first = np.unique(topology.row_keys(np.sort(triangles, axis=1)), return_index=True)
    duplicate = np.ones(len(triangles), dtype=bool)
    duplicate[first] = False
    return duplicate


def _reorient(positions: np.ndarray, tri: np.ndarray) -> np.ndarray:
    """(M,) bool faces to flip for a coherent winding, keeping each shell's majority winding."""
    import pymeshlab

    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(positions, tri.astype(np.int32)))
    ms.meshing_re_orient_faces_coherently()
    result = ms.current_mesh().face_matrix().astype(np.int64)
    flipped = ~_same_winding(result, tri)
    # MeshLab keeps the winding of the face it starts from; keep the majority's instead
    n, label = topology.topology_of(tri).shells
    votes = np.bincount(label, weights=np.where(flipped, 1.0, -1.0), minlength=n)
    return flipped ^ (votes[label] > 0)


def _same_winding(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(M,) bool: face a[i] is face b[i] with the same cyclic order."""
    return np.any(
        [np.all(np.roll(a, shift, axis=1) == b, axis=1) for shift in range(3)], axis=0
    )


def _holes(positions: np.ndarray, tri: np.ndarray, max_edges: int, max_fraction: float) -> (
    tuple[np.ndarray, np.ndarray, int]
):
    """Faces bordering the holes worth closing, the vertices of those holes, and their count."""
    edge_id, counts = topology.edge_groups(tri)
    boundary = counts[edge_id] == 1
    if not boundary.any():
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64), 0
    edges = topology.half_edges(tri)[boundary]
    faces = np.flatnonzero(boundary) // 3  # half-edge 3 t + k belongs to triangle t
    vertices, local = np.unique(edges, return_inverse=True)
    local = local.reshape(-1, 2)
    n_loops, loop_of_vertex = topology.components(len(vertices), local)
    loop = loop_of_vertex[local[:, 0]]
    edge_count = np.bincount(loop, minlength=n_loops)
    pos = np.asarray(positions, dtype=np.float64)
    # area of the fan from the loop's centroid: what closing the hole would add, roughly
    centre = np.stack(
        [np.bincount(loop_of_vertex, weights=pos[vertices][:, k], minlength=n_loops)
         for k in range(3)], axis=1
    ) / np.bincount(loop_of_vertex, minlength=n_loops)[:, None]
    c = centre[loop]
    fan = 0.5 * np.linalg.norm(np.cross(pos[edges[:, 0]] - c, pos[edges[:, 1]] - c), axis=1)
    hole_area = np.bincount(loop, weights=fan, minlength=n_loops)
    n_shells, shell = topology.topology_of(tri).shells
    a, b, cc = (pos[tri[:, k]] for k in range(3))
    shell_area = np.bincount(
        shell, weights=0.5 * np.linalg.norm(np.cross(b - a, cc - a), axis=1), minlength=n_shells
    )
    loop_shell = np.zeros(n_loops, dtype=np.int64)
    loop_shell[loop] = shell[faces]
    # a hole is simple when each of its vertices has exactly two boundary edges
    degree = np.bincount(local.reshape(-1), minlength=len(vertices))
    simple = np.ones(n_loops, dtype=bool)
    simple[loop_of_vertex[degree != 2]] = False
    wanted = (
        simple
        & (edge_count >= 3)
        & (edge_count <= max_edges)
        & (hole_area > 0)
        & (hole_area <= max_fraction * shell_area[loop_shell])
    )
    chosen = wanted[loop]
    return np.unique(faces[chosen]), vertices[wanted[loop_of_vertex]], int(wanted.sum())


def _close_holes(positions: np.ndarray, tri: np.ndarray, border_faces: np.ndarray,
                 hole_vertices: np.ndarray, max_edges: int) -> np.ndarray:
    """New triangles closing the holes that `border_faces` border (MeshLab's hole filler)."""
    import pymeshlab

    selected = np.zeros(len(tri))
    selected[border_faces] = 1.0
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(positions, tri.astype(np.int32), f_scalar_array=selected))
    ms.compute_selection_by_condition_per_face(condselect="fq > 0.5")
    ms.meshing_close_holes(maxholesize=max_edges, selected=True, newfaceselected=False)
    result = ms.current_mesh()
    faces = result.face_matrix().astype(np.int64)
    if result.vertex_number() != len(positions) or not np.array_equal(faces[: len(tri)], tri):
        raise RuntimeError("pymeshlab reordered the mesh while closing holes")
    new = faces[len(tri):]
    # keep only fills of the chosen holes (another hole can share a bordering face)
    return new[np.isin(new, hole_vertices).all(axis=1)]


def _inverted_shells(positions: np.ndarray, tri: np.ndarray) -> np.ndarray:
    """(M,) bool faces of closed, coherently wound shells whose volume is negative (trimesh)."""
    import trimesh

    tm = trimesh.Trimesh(vertices=positions.copy(), faces=tri.copy(), process=False, validate=False)
    trimesh.repair.fix_inversion(tm, multibody=True)
    return ~_same_winding(np.asarray(tm.faces, dtype=np.int64), tri)


def repair(
    mesh: Mesh,
    *,
    max_hole_edges: int = MAX_HOLE_EDGES,
    max_hole_fraction: float = MAX_HOLE_FRACTION,
    tolerance: float | None = None,
) -> RepairResult:
    """Repair the welded topology of `mesh`, keep its render attributes, report each change.

    Steps: drop degenerate then duplicate triangles; make the winding coherent per shell
    (the majority wins); close simple holes of at most `max_hole_edges` edges whose area is
    at most `max_hole_fraction` of their shell's (so open surfaces such as a plane stay
    open); turn inside-out closed shells. Normals of vertices on changed triangles are
    recomputed; vertices no triangle uses any more are dropped.
    """
    if max_hole_edges < 0:
        raise ParameterError(f"max hole edges must be >= 0, got {max_hole_edges}")
    if not 0 <= max_hole_fraction <= 1:
        raise ParameterError(f"max hole fraction must be in [0, 1], got {max_hole_fraction}")
    notes: list[str] = []
    topo = mesh.welded(tolerance)
    wpos = topo.positions.astype(np.float64)
    wtri = topo.triangles.astype(np.int64)
    render = mesh.triangles.astype(np.int64)

    degenerate = degenerate_faces(wpos, wtri, topo.tolerance)
    keep = ~degenerate
    duplicate = np.zeros(len(wtri), dtype=bool)
    duplicate[keep] = duplicate_faces(wtri[keep])
    keep &= ~duplicate
    wtri, render = wtri[keep], render[keep]

    flipped = np.zeros(len(wtri), dtype=bool)
    added = np.zeros((0, 3), dtype=np.int64)
    holes = winding_flips = shells_inverted = 0
    _, counts = topology.edge_groups(wtri)
    nonmanifold = int((counts > 2).sum())
    if not np.isfinite(wpos).all():
        notes.append("winding, holes and inside-out shells left alone: non-finite positions")
    elif nonmanifold:
        notes.append(
            f"winding, holes and inside-out shells left alone: {nonmanifold} edges are shared "
            "by more than two triangles"
        )
    elif len(wtri):
        flipped = _reorient(wpos, wtri)
        winding_flips = int(flipped.sum())
        wtri = np.where(flipped[:, None], wtri[:, ::-1], wtri)
        if max_hole_edges >= 3 and max_hole_fraction > 0:
            border, hole_vertices, holes = _holes(wpos, wtri, max_hole_edges, max_hole_fraction)
            if holes:
                added = _close_holes(wpos, wtri, border, hole_vertices, max_hole_edges)
        everything = np.concatenate([wtri, added])
        inverted = _inverted_shells(wpos, everything)
        if inverted.any():
            _, shell = topology.topology_of(everything).shells
            shells_inverted = int(len(np.unique(shell[inverted])))
            flipped ^= inverted[: len(wtri)]
            added = np.where(inverted[len(wtri):, None], added[:, ::-1], added)

    # back to the render topology: flips reverse render triangles. A closed hole is a new
    # surface patch: it gets vertices of its own (copies of the rim's first render vertex)
    # with normals of the patch alone, so the rim is a hard edge, as a cone's base rim is,
    # and the surface around keeps its normals.
    render = np.where(flipped[:, None], render[:, ::-1], render)
    _, first_render = np.unique(topo.vertex_map, return_index=True)
    patch_ids, patch_local = np.unique(added.reshape(-1), return_inverse=True)
    source = first_render[patch_ids] if len(added) else np.zeros(0, dtype=np.int64)
    count = mesh.vertex_count
    patch = (count + patch_local).reshape(-1, 3)
    triangles = np.concatenate([render, patch]).astype(np.int64)
    all_positions = np.concatenate([mesh.positions, mesh.positions[source]])

    used = np.zeros(count + len(source), dtype=bool)
    used[triangles.reshape(-1)] = True
    new_index = np.cumsum(used) - 1
    positions = all_positions[used]
    triangles = new_index[triangles]
    normals = None
    if mesh.normals is not None:
        patch_normals = (vertex_normals(mesh.positions[source], patch_local.reshape(-1, 3))
                         if len(added) else np.zeros((0, 3), dtype=np.float32))
        normals = np.concatenate([mesh.normals, patch_normals])[used]
        if flipped.any():  # faces turned the other way: their corners' normals follow
            touched = np.unique(triangles[: len(render)][flipped])
            fresh = vertex_normals(positions, triangles)
            normals[touched] = fresh[touched]
    uvs = None if mesh.uvs is None else np.concatenate([mesh.uvs, mesh.uvs[source]])[used]
    out = Mesh(
        positions,
        triangles.reshape(-1, 3),
        normals,
        uvs,
        name=mesh.name,
        finite=False,
    )
    return RepairResult(
        out,
        degenerate_removed=int(degenerate.sum()),
        duplicates_removed=int(duplicate.sum()),
        flipped=winding_flips,
        shells_inverted=shells_inverted,
        holes_filled=holes,
        triangles_added=int(len(added)),
        vertices_removed=int((~used[:count]).sum()),
        notes=tuple(notes),
    )
