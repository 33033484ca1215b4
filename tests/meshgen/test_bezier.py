"""Bezier patches: the .patch reader, the tessellation of the course's teapot, stitching, CLI."""

from __future__ import annotations

from math import comb
from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.spatial import cKDTree

from meshgen import MeshgenError, ParameterError
from meshgen.bezier import (
    bezier_patch_mesh,
    parse_patch,
    patch_mesh_from_args,
    read_patch,
    teapot,
    teapot_patches,
    tessellate,
)

DATA = Path(__file__).resolve().parents[1] / "data"
TEAPOT = DATA / "teapot.patch"


# -- independent references -------------------------------------------------------------------


def de_casteljau(grid: np.ndarray, u: float, v: float) -> np.ndarray:
    """Point of the bicubic patch grid[i][j] (i with u, j with v) by repeated lerps."""
    rows = grid.astype(np.float64)
    while rows.shape[1] > 1:  # reduce each row along v
        rows = (1 - v) * rows[:, :-1] + v * rows[:, 1:]
    column = rows[:, 0]
    while len(column) > 1:  # then the column along u
        column = (1 - u) * column[:-1] + u * column[1:]
    return column[0]


def bernstein(t: np.ndarray) -> np.ndarray:
    """(len(t), 4) cubic Bernstein weights C(3,k) t^k (1-t)^(3-k), written from the definition."""
    return np.stack([comb(3, k) * t**k * (1 - t) ** (3 - k) for k in range(4)], axis=1)


def teapot_grids() -> np.ndarray:
    """(32, 4, 4, 3) control grids of the test copy of the teapot, parsed here by hand."""
    lines = TEAPOT.read_text().splitlines()
    count = int(lines[0])
    index = np.array([[int(x) for x in line.split(",")] for line in lines[1 : 1 + count]])
    points = np.array([[float(x) for x in line.split(",")] for line in lines[2 + count :]])
    return points[index].reshape(-1, 4, 4, 3)


def unit_face_normals(mesh) -> np.ndarray:
    face = mesh.face_normals()
    return face / np.linalg.norm(face, axis=1, keepdims=True)


def boundary_edges(triangles: np.ndarray) -> np.ndarray:
    """Directed edges whose reverse is not in the mesh (the border of an oriented surface)."""
    tri = triangles.astype(np.int64)
    edges = np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])
    present = {(int(a), int(b)) for a, b in edges}
    return np.array([(a, b) for a, b in present if (b, a) not in present]).reshape(-1, 2)


def loops(edges: np.ndarray) -> int:
    """Number of closed loops formed by directed boundary edges (each vertex once out, once in)."""
    nxt = dict(zip(edges[:, 0].tolist(), edges[:, 1].tolist(), strict=True))
    assert len(nxt) == len(edges), "a boundary vertex starts two boundary edges"
    seen, count = set(), 0
    for start in nxt:
        if start in seen:
            continue
        count += 1
        vertex = start
        while vertex not in seen:
            seen.add(vertex)
            vertex = nxt[vertex]
        assert vertex == start, "boundary edges do not close into a loop"
    return count


def patch_text(patches: list[list[int]], points: list[tuple[float, float, float]]) -> str:
    lines = [str(len(patches))] + [", ".join(map(str, p)) for p in patches]
    lines += [str(len(points))] + [", ".join(repr(float(c)) for c in p) for p in points]
    return "\n".join(lines) + "\n"


def flat_square_file(tmp_path: Path) -> Path:
    """A user-made file: the square [0,2] x [0,2] on z = 0 as two patches sharing x = 1.

    Control point P[i][j] of the left patch is (j/3, 2i/3, 0), of the right (1 + j/3, 2i/3, 0);
    the 4 points on x = 1 are shared (indices 3, 10, 17, 24 of the 7 x 4 point grid).
    """
    points = [(x / 3, 2 * y / 3, 0.0) for y in range(4) for x in range(7)]
    left = [7 * i + j for i in range(4) for j in range(4)]
    right = [7 * i + 3 + j for i in range(4) for j in range(4)]
    path = tmp_path / "square.patch"
    path.write_text(patch_text([left, right], points))
    return path


# -- the reader -------------------------------------------------------------------------------


def test_reads_the_course_teapot():
    patches, points = read_patch(TEAPOT)
    assert patches.shape == (32, 16) and patches.dtype == np.int64
    assert points.shape == (290, 3) and points.dtype == np.float64
    grids = teapot_grids()
    assert np.array_equal(points[patches].reshape(-1, 4, 4, 3), grids)
    shipped = teapot_patches()
    assert np.array_equal(shipped.patches, patches) and np.array_equal(shipped.points, points)


def test_reader_tolerates_crlf_blank_lines_and_a_trailing_comma(tmp_path):
    text = TEAPOT.read_text()
    lines = text.splitlines()
    lines[1] += ","
    messy = "\r\n".join(lines[:5] + ["", "   "] + lines[5:]) + "\r\n\r\n"
    path = tmp_path / "messy.patch"
    path.write_bytes(messy.encode())
    a, b = read_patch(path), read_patch(TEAPOT)
    assert np.array_equal(a.patches, b.patches) and np.array_equal(a.points, b.points)


ONE = [list(range(16))]
SIXTEEN = [(float(j), float(i), 0.0) for i in range(4) for j in range(4)]
GOOD = patch_text(ONE, SIXTEEN).splitlines()  # line 1 count, 2 patch, 3 count, 4..19 points


def edited(line: int, text: str | None) -> str:
    """GOOD with 1-based `line` replaced by `text` (removed when None)."""
    lines = list(GOOD)
    if text is None:
        del lines[line - 1]
    else:
        lines[line - 1] = text
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize(
    "text, line, words",
    [
        ("", 1, "empty"),
        ("\n  \n\n", 1, "empty"),
        (edited(1, "2"), 3, "patch count 2"),  # patch count too large: the point count is read
        (
            patch_text(ONE * 2, SIXTEEN).replace("2\n", "1\n", 1),
            3,
            "patch count 1 on line 1 may be too small",
        ),
        (edited(3, "17"), 19, "control point 17 of 17"),  # point count too large: truncated
        (edited(3, "15"), 19, "point count on line 3 may be too small"),
        (edited(2, ", ".join(map(str, range(15)))), 2, "expected 16"),
        (edited(2, ", ".join(map(str, range(17)))), 2, "expected 16"),
        (edited(2, ", ".join(map(str, [*range(15), 16]))), 2, "index 16 is out of range"),
        (edited(2, ", ".join(map(str, [-1, *range(1, 16)]))), 2, "index -1 is out of range"),
        (edited(2, ", ".join(map(str, [*range(15), "1.5"]))), 2, "'1.5' is not a whole number"),
        (edited(7, "1.0, 2.0"), 7, "expected 3 numbers"),
        (edited(7, "1.0, 2.0, 3.0, 4.0"), 7, "expected 3 numbers"),
        (edited(7, "nan, 0, 0"), 7, "'nan' is not finite"),
        (edited(8, "0, inf, 0"), 8, "'inf' is not finite"),
        (edited(9, "0, 0, 1e999"), 9, "not finite"),
        (edited(10, "0, zero, 0"), 10, "'zero' is not a number"),
        (edited(10, "0, 1_0, 0"), 10, "'1_0' is not a number"),
        (edited(10, "0, -Infinity, 0"), 10, "'-Infinity' is not finite"),
        (edited(1, "999999999999"), 3, "count 999999999999 on line 1 may be too large"),
        (edited(3, "999999999999"), 19, "control point 17 of 999999999999"),  # no allocation
        (edited(1, "0"), 1, "at least 1"),
        (edited(1, "many"), 1, "patch count"),
        (edited(3, "x"), 3, "control point count"),
        ("1\n" + ", ".join(map(str, range(16))) + "\n", 2, "control point count"),
        ("1\n", 1, "patch 1 of 1"),
    ],
)
def test_reader_errors_name_the_line(tmp_path, text, line, words):
    path = tmp_path / "bad.patch"
    path.write_text(text)
    with pytest.raises(MeshgenError) as info:
        read_patch(path)
    assert info.value.line == line
    assert info.value.file == str(path)
    assert words in info.value.message
    assert f"{path}:{line}: " in str(info.value)


def test_reader_errors_for_missing_and_binary_files(tmp_path):
    with pytest.raises(MeshgenError, match="no such file"):
        read_patch(tmp_path / "nope.patch")
    binary = tmp_path / "binary.patch"
    binary.write_bytes(b"\xff\xfe\x00\x01")
    with pytest.raises(MeshgenError, match="not a text file"):
        read_patch(binary)


def test_parse_without_a_file_names_the_line():
    with pytest.raises(MeshgenError) as info:
        parse_patch(edited(5, "a, b, c"))
    assert str(info.value).startswith("line 5: ")


# -- the teapot -------------------------------------------------------------------------------


def expected_counts(level: int) -> tuple[int, int]:
    """The formula `teapot` documents (derived there from the file's structure)."""
    vertices = 32 * (level + 1) ** 2 - 6 * level - 16 - 4 * (level % 2 == 0)
    return vertices, 64 * level**2 - 8 * level


@pytest.mark.parametrize("level", [1, 2, 3, 5, 10, 16])
def test_teapot_counts_match_the_documented_formula(level):
    mesh = bezier_patch_mesh(TEAPOT, level)
    assert (mesh.vertex_count, mesh.triangle_count) == expected_counts(level)
    assert mesh == teapot(level)


def test_the_collapsed_borders_are_the_ones_the_formula_counts():
    grids = teapot_grids()
    sides = [grids[:, 0], grids[:, 3], grids[:, :, 0], grids[:, :, 3]]
    collapsed = sum(int((np.ptp(s, axis=1).max(axis=1) == 0).sum()) for s in sides)
    assert collapsed == 8
    level = 7
    assert teapot(level).triangle_count == 2 * 32 * level**2 - collapsed * level


@pytest.mark.parametrize("level", [1, 4, 10])
def test_teapot_has_unit_finite_normals_and_uvs_in_the_unit_square(level):
    mesh = teapot(level)
    assert np.isfinite(mesh.positions).all()
    assert np.isfinite(mesh.normals).all() and np.isfinite(mesh.uvs).all()
    assert np.allclose(np.linalg.norm(mesh.normals, axis=1), 1.0, atol=1e-6)
    assert mesh.uvs.min() >= 0.0 and mesh.uvs.max() <= 1.0
    if level > 1:  # at level 1 the spout tip's two patches are their 4 collinear corners
        assert (mesh.triangle_areas() > 0).all()


def max_normal_to_face_angle(mesh) -> float:
    faces = np.repeat(unit_face_normals(mesh), 3, axis=0)
    vertex = mesh.normals[mesh.triangles.reshape(-1)].astype(np.float64)
    cos = np.einsum("ij,ij->i", vertex, faces)
    return float(np.degrees(np.arccos(np.clip(cos.min(), -1, 1))))


def test_every_vertex_normal_agrees_with_its_incident_faces():
    angles = {level: max_normal_to_face_angle(teapot(level)) for level in (10, 20, 40)}
    assert all(angle < 90 for angle in angles.values())  # same side as every incident face
    # and converges as the faces shrink (a wrong normal anywhere would not)
    assert angles[20] < 0.6 * angles[10] and angles[40] < 0.6 * angles[20]


def test_the_poles_get_the_axis_normal():
    mesh = teapot(12)
    on_axis = np.abs(mesh.positions[:, :2]).max(axis=1) == 0
    top = on_axis & (mesh.positions[:, 2] == np.float32(3.15))
    bottom = on_axis & (mesh.positions[:, 2] == 0)
    assert top.sum() == 12 and bottom.sum() == 12  # L pole vertices each, shared by 4 patches
    assert np.allclose(mesh.normals[top], [0, 0, 1], atol=1e-6)
    assert np.allclose(mesh.normals[bottom], [0, 0, -1], atol=1e-6)


def test_teapot_faces_out_and_is_consistently_wound():
    mesh = teapot(8)
    assert mesh.signed_volume() > 0
    welded = mesh.welded().triangles.astype(np.int64)
    edges = np.concatenate([welded[:, [0, 1]], welded[:, [1, 2]], welded[:, [2, 0]]])
    assert len(np.unique(edges, axis=0)) == len(edges)  # no directed edge twice
    # on the body (below the rim, whose inner wall rightly faces the axis, and away from
    # spout and handle: |y| > 1) normals point away from the axis
    z = mesh.positions[:, 2]
    body = (np.abs(mesh.positions[:, 1]) > 1) & (z > 0.2) & (z < 2.3)
    radial = mesh.positions[body, :2] / np.linalg.norm(mesh.positions[body, :2], axis=1)[:, None]
    assert body.sum() > 100
    assert (np.einsum("ij,ij->i", mesh.normals[body, :2], radial) > 0).all()


def test_flip_takes_the_other_side():
    mesh, flipped = teapot(5), teapot(5, flip=True)
    assert np.array_equal(flipped.normals, -mesh.normals)
    assert np.array_equal(flipped.positions, mesh.positions)
    assert flipped.signed_volume() == pytest.approx(-mesh.signed_volume())


def test_bounds_match_the_control_hull():
    """Within the hull (convex hull property), reaching every patch corner (interpolated),
    and equal to the surface's own extremes sampled densely by an independent evaluation."""
    grids = teapot_grids()
    hull = np.stack([grids.reshape(-1, 3).min(axis=0), grids.reshape(-1, 3).max(axis=0)])
    corners = grids[:, [0, 0, 3, 3], [0, 3, 0, 3]].reshape(-1, 3)
    corner_box = np.stack([corners.min(axis=0), corners.max(axis=0)])
    t = np.linspace(0.0, 1.0, 401)  # includes every k/10
    basis = bernstein(t)
    dense = np.einsum("ai,pijd,bj->pabd", basis, grids, basis, optimize=True).reshape(-1, 3)
    surface = np.stack([dense.min(axis=0), dense.max(axis=0)])
    eps = 1e-6
    for level in (1, 10):
        low, high = teapot(level).bounds()
        assert (hull[0] - eps <= low).all() and (high <= hull[1] + eps).all()
        assert (low <= corner_box[0] + eps).all() and (high >= corner_box[1] - eps).all()
        if level == 10:
            assert (surface[0] - eps <= low).all() and (high <= surface[1] + eps).all()
            assert np.allclose([low, high], surface, atol=1e-3)
    # five of the six hull extremes are corner points, so the mesh reaches them exactly;
    # the sixth (+x, the spout's lip) is an inner control point the surface stays inside
    low, high = teapot(3).bounds()
    reached = np.isclose(np.concatenate([low, high]), hull.reshape(-1), atol=eps)
    assert reached.tolist() == [True, True, True, False, True, True]
    assert surface[1, 0] < hull[1, 0] - 0.05


@pytest.mark.parametrize("patch", [5, 13, 20, 30])
def test_de_casteljau_agrees_with_the_tessellated_points(patch):
    level = 10
    mesh = teapot(level)
    grid = teapot_grids()[patch]
    tree = cKDTree(mesh.positions.astype(np.float64))
    t = np.arange(level + 1) / level
    h = 1e-5
    for i, u in enumerate(t):
        for j, v in enumerate(t):
            point = de_casteljau(grid, u, v)
            distance, nearest = tree.query(point)
            assert distance < 1e-6
            if 0 < i < level and 0 < j < level:  # inside the patch: one vertex is this sample
                assert np.allclose(mesh.uvs[nearest], [1 - v, 1 - u], atol=1e-7)
                du = de_casteljau(grid, u + h, v) - de_casteljau(grid, u - h, v)
                dv = de_casteljau(grid, u, v + h) - de_casteljau(grid, u, v - h)
                normal = np.cross(dv, du)
                normal /= np.linalg.norm(normal)
                assert np.allclose(mesh.normals[nearest], normal, atol=1e-4)


def test_no_duplicate_vertices_remain():
    """Stitched: no two vertices share position and uv with normals that agree."""
    mesh = teapot(6)
    keys = np.concatenate([mesh.positions, mesh.uvs], axis=1)
    _, first, inverse, counts = np.unique(
        keys, axis=0, return_index=True, return_inverse=True, return_counts=True
    )
    inverse = inverse.reshape(-1)
    for group in np.flatnonzero(counts > 1):
        members = np.flatnonzero(inverse == group)
        normals = mesh.normals[members].astype(np.float64)
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        cos = normals @ normals.T
        assert (cos[~np.eye(len(members), dtype=bool)] < 1 - 1e-10).all()


# -- a user-made file: the flat square in two patches ----------------------------------------


@pytest.mark.parametrize("level", [1, 3, 8])
def test_flat_square_in_two_patches_is_flat_and_watertight_once_welded(tmp_path, level):
    mesh = bezier_patch_mesh(flat_square_file(tmp_path), level)
    # the seed's uvs differ on the shared border ((0, .) on the left, (1, .) on the right)
    assert mesh.vertex_count == 2 * (level + 1) ** 2
    assert mesh.triangle_count == 2 * 2 * level**2
    assert (mesh.positions[:, 2] == 0).all()
    assert np.array_equal(mesh.normals, np.tile(np.float32([0, 0, 1]), (mesh.vertex_count, 1)))
    assert np.allclose(unit_face_normals(mesh), [0, 0, 1])
    assert mesh.area() == pytest.approx(4.0)
    assert np.allclose(mesh.bounds(), [[0, 0, 0], [2, 2, 0]])

    welded = mesh.welded()
    assert len(welded.positions) == (level + 1) * (2 * level + 1)
    border = boundary_edges(welded.triangles)
    assert len(border) == 6 * level and loops(border) == 1
    ends = welded.positions[border.reshape(-1)]
    on_outline = (
        np.isclose(ends[:, 0], 0) | np.isclose(ends[:, 0], 2)
        | np.isclose(ends[:, 1], 0) | np.isclose(ends[:, 1], 2)
    )
    assert on_outline.all()
    # every other edge is shared by exactly two triangles, once in each direction
    tri = welded.triangles.astype(np.int64)
    edges = np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])
    assert len(np.unique(edges, axis=0)) == len(edges)


def test_flat_square_without_uvs_is_stitched_in_the_render_mesh(tmp_path):
    level = 5
    patches, points = read_patch(flat_square_file(tmp_path))
    mesh = tessellate(patches, points, level, texcoords=False)
    assert mesh.uvs is None
    assert mesh.vertex_count == (level + 1) * (2 * level + 1)
    border = boundary_edges(mesh.triangles)
    assert len(border) == 6 * level and loops(border) == 1


def float32_midpoint(x: float) -> float:
    """The float64 number halfway between float32(x) and the next float32 up: a value whose
    float32 rounding flips with the last float64 bit of any computation that lands on it."""
    low = np.float32(x)
    return (float(low) + float(np.nextafter(low, np.float32(np.inf)))) / 2


@pytest.mark.parametrize("level", [10, 17])
def test_a_reversed_shared_border_is_stitched_bit_for_bit(level):
    """The right patch runs the shared border x = m the other way (rows and columns both
    reversed, so it still faces +z); m is a float32 midpoint, so samples evaluated
    separately from the two sides would round to different float32 values."""
    m = float32_midpoint(1.0)
    xs = [0.0, m / 3, 2 * m / 3, m, m + 1 / 3, m + 2 / 3, m + 1]
    points = np.array([(xs[x], 2 * y / 3, 0.0) for y in range(4) for x in range(7)])
    left = [7 * i + j for i in range(4) for j in range(4)]
    right = [7 * (3 - i) + 3 + (3 - j) for i in range(4) for j in range(4)]
    patches = np.array([left, right])
    mesh = tessellate(patches, points, level, texcoords=False)
    assert mesh.vertex_count == (level + 1) * (2 * level + 1)
    assert (mesh.normals == np.float32([0, 0, 1])).all()
    textured = tessellate(patches, points, level)
    assert len(textured.welded(1e-12).positions) == (level + 1) * (2 * level + 1)


@pytest.mark.parametrize("level", [5, 10, 17])
def test_a_pole_at_float32_midpoints_collapses_exactly(level):
    """Every sample of the collapsed row is the apex itself, so each of its L degenerate
    triangles is dropped even where evaluating the row would round differently."""
    apex = [float32_midpoint(0.5), float32_midpoint(1.0), float32_midpoint(3.0)]
    quarter = np.linspace(0, np.pi / 2, 4)
    ring = [
        (0.5 + r * np.cos(a), 1.0 + r * np.sin(a), 3.0 - r)
        for r in (0.4, 0.8, 1.2)
        for a in quarter
    ]
    patch = [0, 0, 0, 0, *range(1, 13)]
    mesh = tessellate(np.array([patch]), np.array([apex, *ring]), level)
    assert mesh.triangle_count == 2 * level**2 - level
    assert mesh.vertex_count == (level + 1) ** 2 - 1
    at_apex = (mesh.positions == np.float32(apex)).all(axis=1)
    assert at_apex.sum() == level
    assert (mesh.triangle_areas() > 0).all()


# -- degenerate patches and properties --------------------------------------------------------


def test_a_patch_whose_first_two_rows_collapse_still_gets_normals():
    """Row 0 and row 1 at the apex: the cross product and its first-order limit both vanish
    on the u = 0 border, so the face normals decide; never NaN, never zero."""
    quarter = np.linspace(0, np.pi / 2, 4)
    points = [(0.0, 0.0, 1.0)] + [
        (r * np.cos(a), r * np.sin(a), 1.0 - r) for r in (0.5, 1.0) for a in quarter
    ]
    patch = [0] * 8 + list(range(1, 9))
    mesh = tessellate(np.array([patch]), np.array(points), 6)
    assert np.isfinite(mesh.normals).all()
    assert np.allclose(np.linalg.norm(mesh.normals, axis=1), 1, atol=1e-6)
    faces = np.repeat(unit_face_normals(mesh), 3, axis=0)
    cos = np.einsum("ij,ij->i", mesh.normals[mesh.triangles.reshape(-1)], faces)
    assert (cos > 0).all()


@settings(max_examples=25, deadline=None)
@given(
    heights=st.lists(st.floats(-1, 1), min_size=16, max_size=16),
    level=st.integers(1, 8),
    flip=st.booleans(),
)
def test_height_field_patches_have_consistent_normals(heights, level, flip):
    """A patch over a regular x-y grid is a graph z = f(x, y): every normal and every face
    normal points to the same side (+z, or -z when flipped)."""
    points = np.array(
        [(j / 3, i / 3, heights[4 * i + j]) for i in range(4) for j in range(4)], dtype=float
    )
    mesh = tessellate(np.arange(16)[None], points, level, flip=flip)
    sign = -1 if flip else 1
    assert mesh.vertex_count == (level + 1) ** 2 and mesh.triangle_count == 2 * level**2
    assert np.allclose(np.linalg.norm(mesh.normals, axis=1), 1, atol=1e-6)
    assert (sign * mesh.normals[:, 2] > 0).all()
    assert (sign * mesh.face_normals()[:, 2] > 0).all()
    low, high = mesh.bounds()
    assert (low >= points.min(axis=0) - 1e-6).all() and (high <= points.max(axis=0) + 1e-6).all()


@settings(max_examples=25, deadline=None)
@given(
    coords=st.lists(st.floats(-10, 10), min_size=39, max_size=39),
    level=st.integers(1, 8),
)
def test_a_pole_patch_drops_its_collapsed_triangles_and_keeps_unit_normals(coords, level):
    points = np.array(coords).reshape(13, 3)
    patch = [0, 0, 0, 0, *range(1, 13)]
    assume(len(np.unique(points, axis=0)) == 13)  # no coincidence beyond the pole row
    mesh = tessellate(np.array([patch]), points, level)
    assert np.isfinite(mesh.normals).all()
    assert np.allclose(np.linalg.norm(mesh.normals, axis=1), 1, atol=1e-5)
    assert mesh.triangle_count <= 2 * level**2 - level
    assert mesh.vertex_count <= (level + 1) ** 2 - 1
    corners = mesh.positions[mesh.triangles].astype(np.float64)
    distinct = [
        (corners[:, a] != corners[:, b]).any(axis=1) for a, b in ((0, 1), (1, 2), (2, 0))
    ]
    assert np.logical_and.reduce(distinct).all()


@pytest.mark.parametrize("block", [7, 50, 200, 5000])
def test_evaluating_in_blocks_does_not_change_the_mesh(monkeypatch, block):
    """Blocks of whole patches, or bands of rows of one patch (for huge levels), give the
    same mesh as one block of everything."""
    import meshgen.bezier as bezier

    whole = teapot(10)
    monkeypatch.setattr(bezier, "_BLOCK_SAMPLES", block)
    parts = teapot(10)
    assert np.array_equal(parts.triangles, whole.triangles)
    assert np.array_equal(parts.uvs, whole.uvs)
    # the products are the same sums, but BLAS may order them differently per shape
    assert np.allclose(parts.positions, whole.positions, atol=1e-6)
    assert np.allclose(parts.normals, whole.normals, atol=1e-6)


# -- parameters and the course's argument list ------------------------------------------------


@pytest.mark.parametrize("level", [0, -1, 1.5, "3", True])
def test_impossible_levels_are_parameter_errors(level):
    with pytest.raises(ParameterError):
        teapot(level)


def test_the_vertex_budget_is_checked_before_any_work():
    with pytest.raises(ParameterError, match="over the cap"):
        teapot(100, max_vertices=1000)


def test_bad_arrays_are_refused():
    patches, points = teapot_patches()
    with pytest.raises(MeshgenError, match="out of range"):
        tessellate(patches, points[:100], 2)
    with pytest.raises(MeshgenError, match="shape"):
        tessellate(patches[:, :15], points, 2)
    bad = points.copy()
    bad[7, 1] = np.nan
    with pytest.raises(MeshgenError, match="control point 7"):
        tessellate(patches, bad, 2)
    bad[7, 1] = 1e39  # finite in float64, but not in the mesh's float32
    with pytest.raises(MeshgenError, match="control point 7 does not fit in float32"):
        tessellate(patches, bad, 2)


def test_patch_mesh_from_args_reads_the_course_argument_list(tmp_path):
    assert patch_mesh_from_args(["4"]) == teapot(4)
    assert patch_mesh_from_args([str(TEAPOT), "3"]) == teapot(3)
    for args in ([], ["a", "b", "c"], ["0"], ["x"], [str(TEAPOT), "2.5"]):
        with pytest.raises(ParameterError):
            patch_mesh_from_args(args)
    with pytest.raises(MeshgenError) as info:
        patch_mesh_from_args([str(tmp_path / "missing.patch"), "3"])
    assert not isinstance(info.value, ParameterError)


# -- the command line ---------------------------------------------------------------------------


def read_3d(path: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A hand-written reader of the .3d layout in docs/formats.md section 1 (for checking only)."""
    lines = path.read_text().splitlines()
    indices = np.array([int(x) for x in lines[0].rstrip(",").split(",")]).reshape(-1, 3)
    blocks, at = [], 1
    for width in (3, 3, 2):
        count = int(lines[at])
        rows = [[float(x) for x in line.split()] for line in lines[at + 1 : at + 1 + count]]
        blocks.append(np.array(rows).reshape(-1, width))
        at += 1 + count
    return indices, *blocks


@pytest.mark.parametrize("command", ["patch", "bezier"])
def test_cli_writes_the_course_teapot(tmp_path, capsys, command):
    from meshgen.cli import main

    out = tmp_path / "teapot.3d"
    assert main([command, str(TEAPOT), "3", str(out)]) == 0
    assert "teapot.3d" in capsys.readouterr().out
    expected = teapot(3)
    triangles, positions, normals, uvs = read_3d(out)
    assert np.array_equal(triangles, expected.triangles)
    assert np.allclose(positions, expected.positions, atol=1e-6)
    assert np.allclose(normals, expected.normals, atol=1e-6)
    assert np.allclose(uvs, expected.uvs, atol=1e-6)

    shipped = tmp_path / "shipped.3d"
    assert main([command, "3", str(shipped)]) == 0
    assert shipped.read_text() == out.read_text()


def test_cli_errors(tmp_path, capsys):
    from meshgen.cli import main

    bad = tmp_path / "bad.patch"
    bad.write_text(edited(6, "1, 2"))
    out = tmp_path / "out.3d"
    assert main(["patch", str(bad), "3", str(out)]) == 1
    assert f"{bad}:6:" in capsys.readouterr().err
    assert main(["patch", str(TEAPOT), "zero", str(out)]) == 2
    assert main(["patch", str(out)]) == 2
    assert not out.exists()
