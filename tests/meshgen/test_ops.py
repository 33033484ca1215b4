"""meshgen.ops: weld, normals, unwrap, repair, scale and up axis, each checked independently."""

from collections import Counter

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from meshgen import Mesh, box, cylinder, plane, sphere, torus
from meshgen.errors import MeshgenError, ParameterError
from meshgen.ops import (
    change_up_axis,
    recompute_normals,
    repair,
    scaled,
    unwrap,
    up_axis_matrix,
    weld,
)

# -- independent helpers (plain Python over position tuples, not meshgen's topology code) ---


def corners(mesh, attr):
    values = getattr(mesh, attr)
    return None if values is None else values[mesh.triangles.reshape(-1)]


def unindexed(mesh):
    """Every triangle corner its own vertex (what an STL reader gives)."""
    n = lambda a: None if a is None else corners(mesh, a)  # noqa: E731
    return Mesh(n("positions"), np.arange(3 * mesh.triangle_count).reshape(-1, 3),
                n("normals"), n("uvs"))


def key(p):
    return tuple(np.round(np.asarray(p, dtype=np.float64), 5))


def position_edges(mesh):
    """Counter of undirected edges between rounded positions; and directed ones."""
    undirected, directed = Counter(), Counter()
    pos = mesh.positions
    for a, b, c in mesh.triangles:
        for u, v in ((a, b), (b, c), (c, a)):
            pu, pv = key(pos[u]), key(pos[v])
            undirected[frozenset((pu, pv))] += 1
            directed[(pu, pv)] += 1
    return undirected, directed


def watertight_and_coherent(mesh):
    undirected, directed = position_edges(mesh)
    two_faces = all(count == 2 for count in undirected.values())
    coherent = all(count == 1 and directed.get((v, u)) == 1 for (u, v), count in directed.items())
    return two_faces, coherent


def volume(mesh):
    p = mesh.positions.astype(np.float64)
    total = 0.0
    for a, b, c in mesh.triangles:
        total += np.dot(p[a], np.cross(p[b], p[c])) / 6.0
    return total


def welded_by_hand(mesh):
    """Positions merged by exact value, triangles reindexed (no normals, no uvs)."""
    index = {}
    remap = np.array([index.setdefault(key(p), len(index)) for p in mesh.positions])
    positions = np.array(list(index))
    return Mesh(positions, remap[mesh.triangles])


def unit_face_normals(mesh):
    p = mesh.positions.astype(np.float64)
    t = mesh.triangles
    n = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])
    return n / np.linalg.norm(n, axis=1, keepdims=True)


# -- weld ------------------------------------------------------------------------------------


def test_weld_rebuilds_the_indexed_sphere_and_keeps_uv_seams():
    s = sphere(1, 16, 8)
    loose = unindexed(s)
    result = weld(loose)
    # the generator's vertices are all distinct in (position, normal, uv): weld finds them all
    assert result.mesh.vertex_count == s.vertex_count
    assert result.merged == 3 * s.triangle_count - s.vertex_count
    # and no fewer: the seam (u = 0 and u = 1) and pole vertices share positions but not uvs
    distinct_positions = len({key(p) for p in s.positions})
    assert result.mesh.vertex_count > distinct_positions
    for attr in ("positions", "normals", "uvs"):
        np.testing.assert_array_equal(corners(result.mesh, attr), corners(loose, attr))


def test_weld_keeps_normal_seams_of_a_box():
    b = box(2)
    result = weld(unindexed(b))
    assert result.mesh.vertex_count == 24  # 4 per face: the corners differ in normal
    assert weld(unindexed(b.replace(normals=None, uvs=None))).mesh.vertex_count == 8


def test_weld_within_tolerance_and_not_beyond():
    s = sphere(1, 12, 6).replace(normals=None, uvs=None)
    loose = unindexed(s)
    rng = np.random.default_rng(1)
    jitter = loose.positions + rng.uniform(-1e-9, 1e-9, loose.positions.shape)
    close = loose.replace(positions=jitter)
    distinct_positions = len({key(p) for p in s.positions})
    assert weld(close, tolerance=1e-6).mesh.vertex_count == distinct_positions
    far = loose.replace(positions=loose.positions + rng.uniform(-1e-2, 1e-2, jitter.shape))
    assert weld(far, tolerance=1e-6).merged == 0


def test_weld_nothing_to_merge_returns_the_mesh():
    t = torus(2, 0.5, 8, 6)
    result = weld(t)
    assert result.merged == 0 and result.mesh == t


# -- normals ---------------------------------------------------------------------------------


def test_flat_normals_equal_face_normals():
    s = sphere(1, 10, 6)
    result = recompute_normals(s, "flat")
    m = result.mesh
    assert m.vertex_count == 3 * s.triangle_count
    np.testing.assert_allclose(corners(m, "positions"), corners(s, "positions"))
    np.testing.assert_allclose(corners(m, "uvs"), corners(s, "uvs"))
    expected = np.repeat(unit_face_normals(s), 3, axis=0)
    np.testing.assert_allclose(corners(m, "normals"), expected, atol=1e-6)


def test_smooth_normals_of_a_sphere_point_outwards_and_keep_its_vertices():
    s = sphere(2, 32, 16)
    result = recompute_normals(s.replace(normals=None), "smooth")
    m = result.mesh
    assert m.vertex_count == s.vertex_count  # uv seams are not normal seams: nothing split
    radial = m.positions / np.linalg.norm(m.positions, axis=1, keepdims=True)
    cosine = np.einsum("ij,ij->i", m.normals, radial)
    assert cosine.min() > np.cos(np.radians(3))


@pytest.mark.parametrize("divisions", [1, 3])
def test_smooth_with_angle_keeps_box_edges_sharp(divisions):
    b = box(1, 2, 3, divisions)
    for source in (b, welded_by_hand(b)):
        result = recompute_normals(source, "smooth", angle=30)
        m = result.mesh
        np.testing.assert_allclose(
            corners(m, "normals"), np.repeat(unit_face_normals(source), 3, axis=0), atol=1e-6
        )
        assert m.vertex_count == b.vertex_count  # 6 faces of (d+1)^2 vertices


def test_smooth_with_angle_on_a_welded_cube_counts_its_twelve_edges():
    cube = welded_by_hand(box(1))
    assert cube.vertex_count == 8
    result = recompute_normals(cube, "smooth", angle=45)
    assert result.sharp_edges == 12
    assert result.mesh.vertex_count == 24
    fully = recompute_normals(cube, "smooth")  # no threshold: one normal per corner of the cube
    assert fully.mesh.vertex_count == 8
    assert (np.einsum("ij,ij->i", fully.mesh.normals, fully.mesh.positions) > 0).all()


def test_smooth_with_angle_on_a_cylinder_smooths_the_side_and_not_the_rim():
    c = cylinder(1, 2, 16)  # 22.5 degrees between side faces, 90 at the rims
    m = recompute_normals(welded_by_hand(c), "smooth", angle=40).mesh
    radius = np.linalg.norm(m.positions[:, [0, 2]], axis=1)
    n = m.normals
    on_cap = (np.abs(n[:, 1]) > 0.5)
    # cap vertices face straight up or down; side vertices face straight out
    np.testing.assert_allclose(np.abs(n[on_cap, 1]), 1.0, atol=1e-6)
    side = ~on_cap
    assert side.sum() == 2 * 16  # the side is split from the caps at both rims
    radial = m.positions[side][:, [0, 2]] / radius[side, None]
    np.testing.assert_allclose(n[side][:, [0, 2]], radial, atol=1e-5)
    np.testing.assert_allclose(n[side, 1], 0.0, atol=1e-6)


def test_normals_parameters_are_checked():
    s = sphere(1, 8, 4)
    with pytest.raises(ParameterError):
        recompute_normals(s, "flat", angle=30)
    with pytest.raises(ParameterError):
        recompute_normals(s, "smooth", angle=0)
    with pytest.raises(ParameterError):
        recompute_normals(s, "bumpy")


# -- unwrap ----------------------------------------------------------------------------------


def uv_overlap_pixels(m, size=256):
    """Pixel centres covered by more than one uv triangle (strictly inside, with a margin)."""
    coverage = np.zeros((size, size), dtype=np.int32)
    centres = (np.arange(size) + 0.5) / size
    uv = m.uvs.astype(np.float64)
    for a, b, c in m.triangles:
        pa, pb, pc = uv[a], uv[b], uv[c]
        lo = np.floor(np.minimum(np.minimum(pa, pb), pc) * size).astype(int).clip(0, size - 1)
        hi = np.ceil(np.maximum(np.maximum(pa, pb), pc) * size).astype(int).clip(0, size)
        xs, ys = np.meshgrid(centres[lo[0]:hi[0]], centres[lo[1]:hi[1]], indexing="ij")
        det = (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0])
        if det == 0:
            continue
        l1 = ((xs - pa[0]) * (pc[1] - pa[1]) - (ys - pa[1]) * (pc[0] - pa[0])) / det
        l2 = ((pb[0] - pa[0]) * (ys - pa[1]) - (pb[1] - pa[1]) * (xs - pa[0])) / det
        inside = (l1 > 1e-3) & (l2 > 1e-3) & (1 - l1 - l2 > 1e-3)
        coverage[lo[0]:hi[0], lo[1]:hi[1]] += inside
    return int((coverage > 1).sum()), int((coverage > 0).sum())


@pytest.mark.parametrize("make", [lambda: sphere(1, 24, 12), lambda: torus(2, 0.6, 20, 10),
                                  lambda: box(1, 2, 3, 2)])
def test_unwrap_gives_uvs_in_unit_square_without_overlap(make):
    source = make().replace(uvs=None)
    result = unwrap(source)
    m = result.mesh
    assert result.unwrapped and m.uvs is not None
    assert m.uvs.min() >= 0 and m.uvs.max() <= 1
    # geometry and normals are untouched, corner by corner
    np.testing.assert_array_equal(corners(m, "positions"), corners(source, "positions"))
    np.testing.assert_array_equal(corners(m, "normals"), corners(source, "normals"))
    uv = m.uvs.astype(np.float64)
    t = m.triangles
    area = 0.5 * ((uv[t[:, 1]] - uv[t[:, 0]])[:, 0] * (uv[t[:, 2]] - uv[t[:, 0]])[:, 1]
                  - (uv[t[:, 1]] - uv[t[:, 0]])[:, 1] * (uv[t[:, 2]] - uv[t[:, 0]])[:, 0])
    assert (np.abs(area) > 1e-7).all()  # every uv triangle is non-degenerate
    overlapping, covered = uv_overlap_pixels(m)
    assert covered > 0.3 * 256 * 256  # the atlas is used
    assert overlapping == 0


def seam_edges_by_hand(m):
    """Position edges that appear as more than one render (index) edge."""
    copies = {}
    for a, b, c in m.triangles:
        for u, v in ((a, b), (b, c), (c, a)):
            copies.setdefault(frozenset((key(m.positions[u]), key(m.positions[v]))), set()).add(
                frozenset((int(u), int(v)))
            )
    return sum(1 for s in copies.values() if len(s) > 1)


def test_unwrap_reports_the_seams_it_cuts():
    s = welded_by_hand(sphere(1, 16, 8))  # no seams at all before
    assert seam_edges_by_hand(s) == 0
    result = unwrap(s)
    assert result.seam_edges == seam_edges_by_hand(result.mesh) > 0
    assert result.vertices_after - result.vertices_before > 0
    assert result.charts >= 1


def test_unwrap_of_a_triangle_soup_still_makes_charts_not_single_triangles():
    soup = unindexed(sphere(1, 16, 8).replace(uvs=None, normals=None))
    result = unwrap(soup)
    assert result.charts < soup.triangle_count / 8


def test_unwrap_leaves_existing_uvs_unless_forced():
    s = sphere(1, 8, 4)
    kept = unwrap(s)
    assert not kept.unwrapped and kept.mesh == s
    forced = unwrap(s, force=True)
    assert forced.unwrapped and not np.array_equal(corners(forced.mesh, "uvs"), corners(s, "uvs"))


def test_unwrap_refuses_a_mesh_without_triangles():
    with pytest.raises(MeshgenError):
        unwrap(Mesh(np.zeros((3, 3)), np.zeros((0, 3))))


# -- repair ----------------------------------------------------------------------------------


def closed_sphere():
    return welded_by_hand(sphere(1, 16, 8)).with_vertex_normals()


def test_repair_flips_a_flipped_triangle():
    s = closed_sphere()
    tri = s.triangles.copy()
    tri[7] = tri[7][::-1]
    broken = s.replace(triangles=tri)
    assert watertight_and_coherent(broken) == (True, False)
    result = repair(broken)
    assert result.flipped == 1
    assert watertight_and_coherent(result.mesh) == (True, True)
    assert volume(result.mesh) > 0
    np.testing.assert_array_equal(result.mesh.triangles, s.triangles)


def test_repair_turns_an_inside_out_sphere_and_its_normals():
    s = sphere(1, 16, 8)  # the generator's own, with uv seams
    inside_out = s.replace(triangles=s.triangles[:, ::-1], normals=-s.normals)
    assert volume(inside_out) < 0
    result = repair(inside_out)
    m = result.mesh
    assert result.shells_inverted == 1
    assert volume(m) > 0
    assert m.vertex_count == s.vertex_count  # seams kept
    assert (np.einsum("ij,ij->i", m.normals, m.positions) > 0).all()


def test_repair_removes_duplicates_and_degenerates():
    s = closed_sphere()
    extra_position = (s.positions[0] + s.positions[1]) / 2  # on the edge 0-1: collinear
    positions = np.concatenate([s.positions, [extra_position]])
    tri = np.concatenate([s.triangles, s.triangles[3:4], s.triangles[9:10, ::-1],
                          [[0, 0, 5]], [[0, 1, s.vertex_count]]])
    broken = Mesh(positions, tri, np.concatenate([s.normals, [[0, 1, 0]]]))
    result = repair(broken)
    assert result.duplicates_removed == 2
    assert result.degenerate_removed == 2
    assert result.vertices_removed == 1
    assert result.mesh.triangle_count == s.triangle_count
    assert watertight_and_coherent(result.mesh) == (True, True)


def test_repair_closes_small_holes():
    s = closed_sphere()
    vertex = 40  # remove the fan around one vertex: a hole of its valence edges
    fan = (s.triangles == vertex).any(axis=1)
    tri = s.triangles[~fan]
    tri = np.delete(tri, 70, axis=0)  # and one more triangle elsewhere: a 3-edge hole
    holed = s.replace(triangles=tri)
    undirected, _ = position_edges(holed)
    assert sum(1 for c in undirected.values() if c == 1) == int(fan.sum()) + 3
    result = repair(holed)
    assert result.holes_filled == 2
    two_faces, coherent = watertight_and_coherent(result.mesh)
    assert two_faces and coherent
    assert volume(result.mesh) > 0


def test_repair_of_everything_at_once_gives_a_watertight_outward_pair():
    a = closed_sphere()
    b = a.transformed(np.diag([1.0, 1.0, 1.0, 1.0]) + np.eye(4, k=3) * 0)  # a copy
    b = Mesh(b.positions + [3, 0, 0], b.triangles[:, ::-1] + 0, -b.normals)  # inside out
    positions = np.concatenate([a.positions, b.positions])
    normals = np.concatenate([a.normals, b.normals])
    tri = np.concatenate([a.triangles, b.triangles + a.vertex_count])
    tri[5] = tri[5][::-1]  # flipped
    tri = np.concatenate([tri, tri[11:12], [[2, 2, 3]]])  # duplicate, degenerate
    tri = np.delete(tri, 50, axis=0)  # hole in a
    tri = np.delete(tri, a.triangle_count + 60, axis=0)  # hole in b
    result = repair(Mesh(positions, tri, normals))
    assert watertight_and_coherent(result.mesh) == (True, True)
    assert result.mesh.triangle_count == 2 * a.triangle_count
    assert result.shells_inverted == 1 and result.holes_filled == 2
    assert volume(result.mesh) == pytest.approx(2 * volume(a), rel=1e-6)
    m = result.mesh
    centre = np.where(m.positions[:, :1] > 1.5, [3.0, 0, 0], 0.0)
    assert (np.einsum("ij,ij->i", m.normals, m.positions - centre) > 0).all()


def test_repair_leaves_an_open_plane_open_and_a_good_mesh_alone():
    p = plane(2, 4)
    result = repair(p)
    assert not result.changed and result.mesh == p
    t = torus(2, 0.5, 12, 8)
    assert repair(t).mesh == t


def test_repair_notes_what_it_cannot_do_on_non_manifold_edges():
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]], float)
    tri = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    result = repair(Mesh(positions, tri))
    assert result.notes and "more than two triangles" in result.notes[0]
    assert result.mesh.triangle_count == 3


# -- scale and up axis ------------------------------------------------------------------------


def test_scale_multiplies_positions_and_volume():
    s = sphere(1, 12, 6)
    out = scaled(s, 2.5)
    np.testing.assert_allclose(out.positions, s.positions * 2.5, rtol=1e-6)
    np.testing.assert_allclose(out.normals, s.normals, atol=1e-6)
    assert out.signed_volume() == pytest.approx(s.signed_volume() * 2.5**3, rel=1e-5)
    for bad in (0, -1, float("nan"), "x"):
        with pytest.raises(ParameterError):
            scaled(s, bad)


def test_up_axis_z_to_y_by_hand():
    # a Z-up mesh: the course's teapot stands on z; after conversion it stands on y
    m = cylinder(1, 2, 8)  # Y-up, height along y
    z_up = change_up_axis(m, "z")
    x, y, z = m.positions.T
    np.testing.assert_allclose(z_up.positions, np.stack([x, -z, y], axis=1), atol=1e-6)
    back = change_up_axis(z_up, "y")
    np.testing.assert_allclose(back.positions, m.positions, atol=1e-6)
    np.testing.assert_allclose(back.normals, m.normals, atol=1e-6)
    assert z_up.signed_volume() == pytest.approx(m.signed_volume(), rel=1e-5)
    nx, ny, nz = m.normals.T
    np.testing.assert_allclose(z_up.normals, np.stack([nx, -nz, ny], axis=1), atol=1e-6)
    np.testing.assert_array_equal(up_axis_matrix("y", "y"), np.eye(4))
    with pytest.raises(ParameterError):
        up_axis_matrix("x", "y")


@settings(max_examples=15, deadline=None)
@given(st.integers(3, 12), st.integers(2, 8), st.sampled_from(["smooth", "flat"]))
def test_normals_then_weld_keep_every_corner(slices, stacks, mode):
    s = sphere(1, slices, stacks)
    m = weld(recompute_normals(s, mode).mesh).mesh
    np.testing.assert_allclose(corners(m, "positions"), corners(s, "positions"), atol=1e-6)
    np.testing.assert_allclose(corners(m, "uvs"), corners(s, "uvs"), atol=1e-6)
    cos = np.einsum("ij,ij->i", corners(m, "normals"), np.repeat(unit_face_normals(s), 3, 0))
    assert cos.min() > 0  # a convex surface: smooth normals never face away from a face


def test_repair_never_adds_findings_around_the_holes_it_closes():
    """Closing the teapot's small holes (spout tip, lid knob, bottom) must not make its
    normals disagree with the new faces: a closed hole is a patch with its own normals."""
    from meshgen.validation import validate

    from meshgen import teapot

    mesh = teapot(6)
    result = repair(mesh)
    assert result.holes_filled > 0
    before = validate(mesh, expect="open").meshes[0].findings
    after = validate(result.mesh, expect="open").meshes[0].findings

    def serious(findings):
        return {f.code: f.count for f in findings if f.severity.value < 2}

    assert serious(after) == serious(before)  # the handle still touches the body, no more
