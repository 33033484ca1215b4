"""Meshes with planted defects, built from the generators by hand-made edits.

Each entry says what was planted and what a validator must report: the codes above
information level with their counts (computed here from the edit, not from the validator),
and the expectation to validate with.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from meshgen.mesh import Mesh
from meshgen.shapes import cone, plane, sphere


@dataclass
class Case:
    """One planted defect: the mesh, the expectation, and the findings it must produce."""

    name: str
    mesh: Mesh
    expect: str
    codes: dict[str, int]
    # facts the cross-checks can compare against (edge counts, holes, ...)
    facts: dict = field(default_factory=dict)
    # codes at information level that must be present too
    infos: dict[str, int] = field(default_factory=dict)


def _arrays(mesh: Mesh) -> tuple[np.ndarray, np.ndarray, np.ndarray | None, np.ndarray | None]:
    n = None if mesh.normals is None else mesh.normals.copy()
    t = None if mesh.uvs is None else mesh.uvs.copy()
    return mesh.positions.copy(), mesh.triangles.astype(np.int64), n, t


def _band_triangle(slices: int, stacks: int, ring: int, column: int, which: int) -> int:
    """Index of a band triangle of `sphere(r, slices, stacks)`: bottom fan, then 2 per quad."""
    return slices + 2 * ((ring * slices) + column) + which


def hole() -> Case:
    """One band triangle removed from a closed sphere: 3 boundary edges, 1 hole."""
    mesh = sphere(1.0, 12, 8)
    pos, tri, nrm, uvs = _arrays(mesh)
    drop = _band_triangle(12, 8, 3, 5, 0)
    tri = np.delete(tri, drop, axis=0)
    return Case("hole", Mesh(pos, tri, nrm, uvs, name="hole"), "closed",
                {"BOUNDARY_EDGES": 3}, facts={"holes": 1, "boundary_edges": 3})


def two_holes() -> Case:
    """Two separate quads (two triangles each) removed: 8 boundary edges in 2 loops."""
    mesh = sphere(1.0, 12, 8)
    pos, tri, nrm, uvs = _arrays(mesh)
    drop = [_band_triangle(12, 8, 2, 1, 0), _band_triangle(12, 8, 2, 1, 1),
            _band_triangle(12, 8, 4, 7, 0), _band_triangle(12, 8, 4, 7, 1)]
    tri = np.delete(tri, drop, axis=0)
    return Case("two holes", Mesh(pos, tri, nrm, uvs, name="two-holes"), "closed",
                {"BOUNDARY_EDGES": 8}, facts={"holes": 2, "boundary_edges": 8})


def flipped_triangle() -> Case:
    """One triangle's winding reversed (no normals or UVs, so only topology can tell)."""
    mesh = sphere(1.0, 12, 8)
    pos, tri, _, _ = _arrays(mesh)
    t = _band_triangle(12, 8, 3, 4, 1)
    tri[t] = tri[t, ::-1]
    # each of its three edges is now run the same way by both of its triangles
    return Case("flipped triangle", Mesh(pos, tri, name="flipped"), "closed",
                {"INCONSISTENT_WINDING": 3}, facts={"winding_consistent": False},
                infos={"NO_NORMALS": 1, "NO_UVS": 1})


def flipped_triangle_shaded() -> Case:
    """The same flip with the sphere's normals and UVs: the shading data disagree as well.

    The flipped face points inwards while its three vertices' normals point out (three
    NORMALS_DISAGREE), and its texture-space winding is now clockwise (one triangle).
    """
    mesh = sphere(1.0, 12, 8)
    pos, tri, nrm, uvs = _arrays(mesh)
    t = _band_triangle(12, 8, 3, 4, 1)
    tri[t] = tri[t, ::-1]
    return Case("flipped triangle, shaded", Mesh(pos, tri, nrm, uvs, name="flipped-shaded"),
                "closed",
                {"INCONSISTENT_WINDING": 3, "NORMALS_DISAGREE": 3, "UV_WINDING_FLIPPED": 1},
                facts={"winding_consistent": False})


def duplicated_triangle() -> Case:
    """A band triangle appended a second time, same corners, same winding."""
    mesh = sphere(1.0, 12, 8)
    pos, tri, nrm, uvs = _arrays(mesh)
    tri = np.concatenate([tri, tri[[_band_triangle(12, 8, 2, 3, 0)]]])
    return Case("duplicated triangle", Mesh(pos, tri, nrm, uvs, name="duplicate"), "closed",
                {"DUPLICATE_TRIANGLES": 1}, facts={"duplicates": 1})


def back_to_back_sheet() -> Case:
    """A plane and its exact back side: every triangle repeated reversed on its own vertices.

    The back vertices face -Y and mirror u, so the texture reads upright from below and
    the shading data agree with the back faces: only the back-to-back twins are reported.
    """
    divisions = 3
    front = plane(2.0, divisions)
    pos, tri, nrm, uvs = _arrays(front)
    back_uvs = uvs.copy()
    back_uvs[:, 0] = 1 - back_uvs[:, 0]
    mesh = Mesh(np.concatenate([pos, pos]),
                np.concatenate([tri, tri[:, ::-1] + len(pos)]),
                np.concatenate([nrm, -nrm]),
                np.concatenate([uvs, back_uvs]), name="back-to-back")
    return Case("back-to-back sheet", mesh, "open", {},
                infos={"DOUBLE_SIDED_TRIANGLES": 2 * divisions**2,
                       "BOUNDARY_EDGES": 4 * divisions})


def two_sided_plane() -> Case:
    """The generator's two-sided plane: the back sheet is the front's exact twin.

    Every back triangle lies on a front one with the opposite winding, so welded they are
    back-to-back pairs (left out of the topology checks), and the sheet is open along its
    outer border only.
    """
    divisions = 3
    mesh = plane(2.0, divisions, two_sided=True)
    return Case("two-sided plane", mesh, "open", {},
                infos={"DOUBLE_SIDED_TRIANGLES": 2 * divisions**2,
                       "BOUNDARY_EDGES": 4 * divisions})


def fin() -> Case:
    """A triangle standing on an interior edge of a plane: that edge has three triangles."""
    mesh = plane(2.0, 2)  # 3 x 3 vertices, centre vertex 4; edge 4-5 is interior
    pos, tri, nrm, uvs = _arrays(mesh)
    a, b = pos[4], pos[5]
    apex = (a + b) / 2 + np.array([0.0, 1.0, 0.0], dtype=np.float32)
    start = len(pos)
    new_pos = np.stack([a, b, apex])
    normal = np.cross(b - a, apex - a)
    normal = normal / np.linalg.norm(normal)
    pos = np.concatenate([pos, new_pos])
    nrm = np.concatenate([nrm, np.tile(normal, (3, 1))])
    uvs = np.concatenate([uvs, [[0.0, 0.0], [1.0, 0.0], [0.5, 1.0]]])
    tri = np.concatenate([tri, [[start, start + 1, start + 2]]])
    return Case("fin", Mesh(pos, tri, nrm, uvs, name="fin"), "open",
                {"NON_MANIFOLD_EDGES": 1},
                facts={"non_manifold_edges": 1, "boundary_edges": 8 + 2})


def fin_on_sphere() -> Case:
    """A fin on a closed sphere: the non-manifold edge, and the fin's two free edges."""
    mesh = sphere(1.0, 12, 8)
    pos, tri, nrm, uvs = _arrays(mesh)
    t = tri[_band_triangle(12, 8, 3, 2, 0)]
    a, b = pos[t[0]], pos[t[1]]
    apex = (a + b) * 0.75  # inside the sphere, on the plane through the edge and the centre
    normal = np.cross(b - a, apex - a)
    normal = normal / np.linalg.norm(normal)
    start = len(pos)
    pos = np.concatenate([pos, np.stack([a, b, apex])])
    nrm = np.concatenate([nrm, np.tile(normal, (3, 1))])
    uvs = np.concatenate([uvs, [[0.0, 0.0], [1.0, 0.0], [0.5, 1.0]]])
    tri = np.concatenate([tri, [[start, start + 1, start + 2]]])
    return Case("fin on a sphere", Mesh(pos, tri, nrm, uvs, name="fin-sphere"), "closed",
                {"NON_MANIFOLD_EDGES": 1, "BOUNDARY_EDGES": 2},
                facts={"non_manifold_edges": 1, "boundary_edges": 2})


def cones_touching() -> Case:
    """Two cones apex to apex: one point where two separate fans meet.

    The second is the first turned half a turn about the X axis through the apex (a
    rotation, not a mirror, so its texture is not mirrored).
    """
    height = 1.0
    up = cone(1.0, height, 8, 2)
    turn = np.diag([1.0, -1.0, -1.0, 1.0])
    turn[1, 3] = 2 * height  # y -> 2h - y, z -> -z
    down = up.transformed(turn)
    pos = np.concatenate([up.positions, down.positions])
    tri = np.concatenate([up.triangles.astype(np.int64),
                          down.triangles.astype(np.int64) + up.vertex_count])
    nrm = np.concatenate([up.normals, down.normals])
    uvs = np.concatenate([up.uvs, down.uvs])
    return Case("two cones touching at the apex", Mesh(pos, tri, nrm, uvs, name="cones"),
                "closed", {"NON_MANIFOLD_VERTICES": 1},
                facts={"non_manifold_vertices": 1, "components": 2},
                infos={"COMPONENTS": 2})


def inside_out() -> Case:
    """A sphere turned inside out consistently: windings reversed, normals negated."""
    mesh = sphere(1.0, 12, 8)
    pos, tri, nrm, uvs = _arrays(mesh)
    return Case("inside-out sphere", Mesh(pos, tri[:, ::-1], -nrm, uvs, name="inside-out"),
                "closed", {"INWARD_FACING": 1}, facts={"volume_sign": -1},
                infos={"UV_MIRRORED": 1})


def nan_normal() -> Case:
    """One vertex normal set to NaN (a file reader passes finite=False to keep it)."""
    mesh = sphere(1.0, 12, 8)
    pos, tri, nrm, uvs = _arrays(mesh)
    nrm[40] = np.nan
    return Case("NaN normal", Mesh(pos, tri, nrm, uvs, name="nan-normal", finite=False),
                "closed", {"NON_FINITE_NORMALS": 1})


def degenerate_needle() -> Case:
    """A zero-area triangle inside a closed surface: an edge split at its midpoint.

    Edge a-b of triangle (a, b, c) gets a new vertex m in its middle; (a, b, c) becomes
    (a, m, c) and (m, b, c), and the needle (a, b, m) closes the surface again along a-b.
    The surface stays closed, manifold and consistently wound.
    """
    mesh = sphere(1.0, 12, 8)
    pos, tri, nrm, uvs = _arrays(mesh)
    t = _band_triangle(12, 8, 3, 6, 0)
    a, b, c = tri[t]
    m = len(pos)
    mid_normal = nrm[a] + nrm[b]
    pos = np.concatenate([pos, [(pos[a] + pos[b]) / 2]])
    nrm = np.concatenate([nrm, [mid_normal / np.linalg.norm(mid_normal)]])
    uvs = np.concatenate([uvs, [(uvs[a] + uvs[b]) / 2]])
    tri[t] = [a, m, c]
    tri = np.concatenate([tri, [[m, b, c], [a, b, m]]])
    return Case("degenerate triangle", Mesh(pos, tri, nrm, uvs, name="needle"), "closed",
                {"DEGENERATE_TRIANGLES": 1}, facts={"degenerate": [len(tri) - 1]})


def collapsed_triangle() -> Case:
    """A triangle on two render vertices of one point (two of the sphere's pole copies)."""
    mesh = sphere(1.0, 12, 8)
    pos, tri, nrm, uvs = _arrays(mesh)
    top = mesh.vertex_count - 12  # the first of the 12 top-pole copies
    ring = top - 13  # a vertex of the last ring
    tri = np.concatenate([tri, [[top, top + 1, ring]]])
    return Case("collapsed triangle", Mesh(pos, tri, nrm, uvs, name="collapsed"), "closed",
                {"DEGENERATE_TRIANGLES": 1}, facts={"degenerate": [len(tri) - 1]})


def seed_cone_normals() -> Case:
    """The seed report's cone side normal, (sin a, cos(atan(h / R)), cos a) (docs/formats.md 5).

    Neither unit length nor perpendicular to the side; applied to every side vertex (the
    rings and the per-slice apex copies). The course's example cone: R 1, h 2, 4 x 3.
    """
    radius, height, slices, stacks = 1.0, 2.0, 4, 3
    mesh = cone(radius, height, slices, stacks)
    pos, tri, nrm, uvs = _arrays(mesh)
    side = np.arange(slices + 1, mesh.vertex_count)  # everything after the base disc
    angle = np.arctan2(pos[side, 0], pos[side, 2])
    angle[-slices:] = 2 * np.pi * (np.arange(slices) + 0.5) / slices  # apex copies: centres
    nrm[side] = np.stack([np.sin(angle), np.full(len(side), np.cos(np.arctan(height / radius))),
                          np.cos(angle)], axis=1)
    # length is sqrt(1 + cos^2(atan(h/R))) = sqrt(1 + R^2 / (R^2 + h^2)) on every side vertex
    return Case("seed cone normals", Mesh(pos, tri, nrm, uvs, name="seed-cone"), "closed",
                {"NORMALS_NOT_UNIT": len(side)},
                facts={"normal_length": float(np.sqrt(1 + radius**2 / (radius**2 + height**2)))})


def seed_cone_base_uvs() -> Case:
    """The seed's cone base texture coordinates: u = angle * R, from 0 to 2 pi R."""
    radius = 1.0
    mesh = cone(radius, 2.0, 8, 2)
    pos, tri, nrm, uvs = _arrays(mesh)
    rim = np.arange(1, 9)
    uvs[rim, 0] = np.arctan2(pos[rim, 0], pos[rim, 2]) % (2 * np.pi) * radius
    outside = int(np.count_nonzero(uvs[rim, 0] > 1))
    # the rim's u is no longer a flat map of the disc, so some base triangles may flip
    # in texture space: those are counted by hand below from the signed UV areas
    base = tri[:8]
    d1 = uvs[base[:, 1]] - uvs[base[:, 0]]
    d2 = uvs[base[:, 2]] - uvs[base[:, 0]]
    signed = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
    codes = {}
    flipped = int(np.count_nonzero(signed < 0))
    if flipped:
        codes["UV_WINDING_FLIPPED"] = flipped
    return Case("seed cone base UVs", Mesh(pos, tri, nrm, uvs, name="seed-cone-uv"),
                "closed", codes, infos={"UVS_OUT_OF_RANGE": outside})


def unreferenced_vertex() -> Case:
    """A sphere with one extra vertex no triangle uses."""
    mesh = sphere(1.0, 12, 8)
    pos, tri, nrm, uvs = _arrays(mesh)
    pos = np.concatenate([pos, [[5.0, 5.0, 5.0]]])
    nrm = np.concatenate([nrm, [[0.0, 1.0, 0.0]]])
    uvs = np.concatenate([uvs, [[0.5, 0.5]]])
    return Case("unreferenced vertex", Mesh(pos, tri, nrm, uvs, name="stray"), "closed",
                {"UNREFERENCED_VERTICES": 1})


def mirrored_uv_face() -> Case:
    """A box with one face's texture mirrored left to right (its two triangles flip)."""
    from meshgen.shapes import box

    mesh = box(1.0)
    pos, tri, nrm, uvs = _arrays(mesh)
    face = np.arange(4)  # the first face's four vertices (+Z, atlas cell u 0..1/3)
    uvs[face, 0] = 1 / 3 - uvs[face, 0]
    return Case("mirrored UV face", Mesh(pos, tri, nrm, uvs, name="mirrored-face"), "closed",
                {"UV_WINDING_FLIPPED": 2})


def issue_sphere() -> Case:
    """Issue 16's mesh: a 24 x 12 sphere, two neighbouring quads (four triangles) deleted,
    one hole, and one triangle on the far side flipped.

    facts: "hole" the (6, 2, 3) positions of the hole's edges (the edges of the deleted
    patch that only one deleted triangle has), "flipped" the (3, 3) corners of the
    flipped triangle, "flipped_vertices" its render vertices.
    """
    mesh = sphere(1.0, 24, 12)
    pos, tri, nrm, uvs = _arrays(mesh)
    drop = [_band_triangle(24, 12, 4, c, w) for c in (3, 4) for w in (0, 1)]
    flip = _band_triangle(24, 12, 6, 15, 1)
    patch = tri[drop]
    edges = [tuple(sorted((int(t[k]), int(t[(k + 1) % 3])))) for t in patch for k in range(3)]
    # welded: the sphere's seam copies sit at +Z, far from the patch, so indices compare
    outer = [e for e in edges if edges.count(e) == 1]
    flipped = tri[flip].copy()
    tri[flip] = tri[flip, ::-1]
    tri = np.delete(tri, drop, axis=0)
    return Case("issue 16 sphere", Mesh(pos, tri, nrm, uvs, name="defects"), "closed",
                {"BOUNDARY_EDGES": 6, "INCONSISTENT_WINDING": 3, "NORMALS_DISAGREE": 3,
                 "UV_WINDING_FLIPPED": 1},
                facts={"holes": 1, "boundary_edges": 6,
                       "hole": pos[np.array(outer)].astype(np.float64),
                       "flipped": pos[flipped].astype(np.float64),
                       "flipped_vertices": sorted(int(v) for v in flipped)})


def all_cases() -> list[Case]:
    """Every planted defect."""
    return [
        hole(), two_holes(), flipped_triangle(), flipped_triangle_shaded(),
        duplicated_triangle(), back_to_back_sheet(), two_sided_plane(), fin(), fin_on_sphere(),
        cones_touching(),
        inside_out(), nan_normal(), degenerate_needle(), collapsed_triangle(),
        seed_cone_normals(), seed_cone_base_uvs(), unreferenced_vertex(), mirrored_uv_face(),
        issue_sphere(),
    ]
