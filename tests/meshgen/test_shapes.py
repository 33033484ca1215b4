"""The primitive generators: closed, outward, consistent, measured right, and strict about input.

Expectations are computed here with plain NumPy/SciPy (own welding, own edge counts, own
volume), not with meshgen's Mesh methods.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from meshgen import MeshgenError, ParameterError, box, cone, cylinder, plane, sphere, torus
from meshgen.shapes import ATLAS

# -- independent geometry helpers ------------------------------------------------------------


def weld(positions: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Triangles re-indexed so that points closer than 1e-6 of the size are one vertex
    (the new index of a vertex is the smallest old index of its group)."""
    p = positions.astype(np.float64)
    size = np.ptp(p, axis=0).max()
    corners = p[triangles]
    edges = np.linalg.norm(corners - np.roll(corners, 1, axis=1), axis=2)
    shortest = edges[edges > 0].min()
    pairs = cKDTree(p).query_pairs(min(1e-6 * size, 0.25 * shortest), output_type="ndarray")
    n = len(p)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    first = np.full(label.max() + 1, n)
    np.minimum.at(first, label, np.arange(n))
    return first[label][triangles]


def directed_edges(tri: np.ndarray) -> np.ndarray:
    return np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])


def boundary_edges(tri: np.ndarray) -> np.ndarray:
    """Directed edges whose reverse is not in the mesh."""
    edges = directed_edges(tri)
    forward = {tuple(e) for e in edges.tolist()}
    return np.array([e for e in edges.tolist() if (e[1], e[0]) not in forward])


def assert_watertight(tri: np.ndarray) -> None:
    edges = directed_edges(tri)
    # every directed edge exactly once (consistent winding, no edge in 3+ triangles) ...
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    assert counts.max() == 1, "a directed edge is used twice: inconsistent winding"
    # ... and its reverse exactly once: each undirected edge in two triangles, opposite ways
    reverse = {tuple(e) for e in unique[:, ::-1].tolist()}
    assert reverse == {tuple(e) for e in unique.tolist()}, "an edge with one triangle"


def components(tri: np.ndarray) -> int:
    n = int(tri.max()) + 1
    e = directed_edges(tri)
    graph = coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(n, n))
    used = np.unique(tri)
    count, label = connected_components(graph, directed=False)
    return len(np.unique(label[used]))


def cross_faces(positions: np.ndarray, tri: np.ndarray) -> np.ndarray:
    p = positions.astype(np.float64)
    return np.cross(p[tri[:, 1]] - p[tri[:, 0]], p[tri[:, 2]] - p[tri[:, 0]])


def volume(positions: np.ndarray, tri: np.ndarray) -> float:
    p = positions.astype(np.float64)
    return float(np.einsum("ij,ij->i", p[tri[:, 0]], np.cross(p[tri[:, 1]], p[tri[:, 2]])).sum()
                 / 6)


def area(positions: np.ndarray, tri: np.ndarray) -> float:
    return float(np.linalg.norm(cross_faces(positions, tri), axis=1).sum() / 2)


def assert_good_surface(mesh) -> None:
    """Normals unit and agreeing with every incident face, UVs in [0, 1], no degenerate faces."""
    faces = cross_faces(mesh.positions, mesh.triangles)
    twice_area = np.linalg.norm(faces, axis=1)
    p = mesh.positions.astype(np.float64)[mesh.triangles]
    longest = np.linalg.norm(p - np.roll(p, 1, axis=1), axis=2).max(axis=1)
    assert (twice_area > 1e-9 * longest**2).all(), "a degenerate triangle"
    lengths = np.linalg.norm(mesh.normals.astype(np.float64), axis=1)
    assert np.allclose(lengths, 1.0, atol=1e-6)
    for corner in range(3):
        dots = np.einsum("ij,ij->i", faces, mesh.normals[mesh.triangles[:, corner]])
        assert dots.min() > 0, "a vertex normal disagrees with one of its faces"
    assert mesh.uvs.min() >= 0.0 and mesh.uvs.max() <= 1.0


def assert_closed(mesh) -> None:
    tri = weld(mesh.positions, mesh.triangles)
    assert_watertight(tri)
    assert components(tri) == 1
    assert volume(mesh.positions, mesh.triangles) > 0


# -- property tests over wide ranges ---------------------------------------------------------

sizes = st.floats(1e-3, 1e3)
ratios = st.floats(1e-2, 1e2)
slices = st.integers(3, 48)
PROPERTY = settings(max_examples=30, deadline=None)


@PROPERTY
@given(radius=sizes, slices=slices, stacks=st.integers(2, 40))
def test_sphere_properties(radius, slices, stacks):
    mesh = sphere(radius, slices, stacks)
    assert mesh.vertex_count == 2 * slices + (stacks - 1) * (slices + 1)
    assert mesh.triangle_count == 2 * slices * (stacks - 1)
    assert_closed(mesh)
    assert_good_surface(mesh)
    assert np.allclose(np.linalg.norm(mesh.positions, axis=1), radius, rtol=1e-6)


@PROPERTY
@given(radius=sizes, ratio=ratios, slices=slices, stacks=st.integers(1, 30))
def test_cone_properties(radius, ratio, slices, stacks):
    height = radius * ratio
    mesh = cone(radius, height, slices, stacks)
    assert mesh.vertex_count == (slices + 1) + stacks * (slices + 1) + slices
    assert mesh.triangle_count == 2 * slices * stacks
    assert_closed(mesh)
    assert_good_surface(mesh)
    low, high = mesh.positions.min(axis=0), mesh.positions.max(axis=0)
    assert low[1] == 0 and high[1] == pytest.approx(height, rel=1e-6)


@PROPERTY
@given(radius=sizes, ratio=ratios, slices=slices, stacks=st.integers(1, 30))
def test_cylinder_properties(radius, ratio, slices, stacks):
    height = radius * ratio
    mesh = cylinder(radius, height, slices, stacks)
    assert mesh.vertex_count == (stacks + 1) * (slices + 1) + 2 * (slices + 1)
    assert mesh.triangle_count == 2 * slices * stacks + 2 * slices
    assert_closed(mesh)
    assert_good_surface(mesh)


@PROPERTY
@given(radius=sizes, ratio=ratios, slices=slices, stacks=st.integers(1, 30))
def test_open_cylinder_has_two_rims(radius, ratio, slices, stacks):
    mesh = cylinder(radius, radius * ratio, slices, stacks, open_ended=True)
    assert mesh.vertex_count == (stacks + 1) * (slices + 1)
    assert_good_surface(mesh)
    tri = weld(mesh.positions, mesh.triangles)
    rim = boundary_edges(tri)
    assert len(rim) == 2 * slices  # one loop of `slices` edges at each end
    heights = mesh.positions[np.unique(rim)][:, 1]
    assert np.allclose(np.abs(heights), radius * ratio / 2, rtol=1e-6)


@PROPERTY
@given(major=sizes, fraction=st.floats(0.01, 0.95), slices=slices, stacks=st.integers(3, 40))
def test_torus_properties(major, fraction, slices, stacks):
    mesh = torus(major, major * fraction, slices, stacks)
    assert mesh.vertex_count == (slices + 1) * (stacks + 1)
    assert mesh.triangle_count == 2 * slices * stacks
    assert_closed(mesh)
    assert_good_surface(mesh)


@PROPERTY
@given(x=sizes, ry=ratios, rz=ratios, divisions=st.integers(1, 12))
def test_box_properties(x, ry, rz, divisions):
    y, z = x * ry, x * rz
    mesh = box(x, y, z, divisions)
    assert mesh.vertex_count == 6 * (divisions + 1) ** 2
    assert mesh.triangle_count == 12 * divisions**2
    assert_closed(mesh)
    assert_good_surface(mesh)
    assert volume(mesh.positions, mesh.triangles) == pytest.approx(x * y * z, rel=1e-5)
    assert area(mesh.positions, mesh.triangles) == pytest.approx(2 * (x * y + y * z + x * z),
                                                                 rel=1e-5)


@PROPERTY
@given(size=sizes, divisions=st.integers(1, 20))
def test_plane_is_open_with_a_square_boundary(size, divisions):
    mesh = plane(size, divisions)
    assert mesh.vertex_count == (divisions + 1) ** 2
    assert_good_surface(mesh)
    assert np.all(mesh.positions[:, 1] == 0) and np.all(mesh.normals == [0, 1, 0])
    rim = boundary_edges(weld(mesh.positions, mesh.triangles))
    assert len(rim) == 4 * divisions
    corners = np.abs(mesh.positions[:, [0, 2]]).max(axis=0)
    assert np.allclose(corners, size / 2, rtol=1e-6)
    assert area(mesh.positions, mesh.triangles) == pytest.approx(size * size, rel=1e-5)


@PROPERTY
@given(size=sizes, divisions=st.integers(1, 10))
def test_two_sided_plane_is_closed_but_flat(size, divisions):
    mesh = plane(size, divisions, two_sided=True)
    assert mesh.vertex_count == 2 * (divisions + 1) ** 2
    assert_good_surface(mesh)
    # every edge is crossed as often one way as the other: the back face closes the front
    edges = directed_edges(weld(mesh.positions, mesh.triangles))
    keys, counts = np.unique(edges, axis=0, return_counts=True)
    count_of = {tuple(k): c for k, c in zip(keys.tolist(), counts.tolist())}
    assert all(count_of.get((b, a)) == c for (a, b), c in count_of.items())
    assert volume(mesh.positions, mesh.triangles) == pytest.approx(0, abs=1e-6 * size**3)


# -- analytic measures -------------------------------------------------------------------------


def test_sphere_64x32_area_and_volume_within_one_percent():
    r = 2.0
    mesh = sphere(r, 64, 32)
    assert area(mesh.positions, mesh.triangles) == pytest.approx(4 * math.pi * r * r, rel=0.01)
    assert volume(mesh.positions, mesh.triangles) == pytest.approx(4 / 3 * math.pi * r**3,
                                                                   rel=0.01)


def polygon_area(radius: float, n: int) -> float:
    return n / 2 * radius * radius * math.sin(2 * math.pi / n)


@pytest.mark.parametrize("n", [3, 7, 64])
def test_cylinder_measures_are_the_prisms(n):
    r, h = 1.5, 4.0
    mesh = cylinder(r, h, n, 3)
    side = n * 2 * r * math.sin(math.pi / n) * h  # n flat rectangles
    assert volume(mesh.positions, mesh.triangles) == pytest.approx(polygon_area(r, n) * h,
                                                                   rel=1e-6)
    assert area(mesh.positions, mesh.triangles) == pytest.approx(
        side + 2 * polygon_area(r, n), rel=1e-6)


@pytest.mark.parametrize("n", [3, 8, 64])
def test_cone_measures_are_the_pyramids(n):
    r, h = 1.0, 3.0
    mesh = cone(r, h, n, 5)
    apothem = r * math.cos(math.pi / n)
    edge = 2 * r * math.sin(math.pi / n)
    side = n * edge * math.hypot(h, apothem) / 2  # n triangles of slant height
    assert volume(mesh.positions, mesh.triangles) == pytest.approx(polygon_area(r, n) * h / 3,
                                                                   rel=1e-6)
    assert area(mesh.positions, mesh.triangles) == pytest.approx(side + polygon_area(r, n),
                                                                 rel=1e-6)


def test_torus_converges_to_pappus():
    R, r = 3.0, 1.0
    mesh = torus(R, r, 256, 128)
    assert area(mesh.positions, mesh.triangles) == pytest.approx(4 * math.pi**2 * R * r,
                                                                 rel=1e-3)
    assert volume(mesh.positions, mesh.triangles) == pytest.approx(2 * math.pi**2 * R * r * r,
                                                                   rel=1e-3)


def test_cone_side_normals_are_the_true_ones():
    r, h = 2.0, 3.0
    mesh = cone(r, h, 16, 4)
    side = mesh.normals[:, 1] > 0
    p = mesh.positions[side].astype(np.float64)
    n = mesh.normals[side].astype(np.float64)
    a = np.arctan2(p[:, 0], p[:, 2])
    expected = np.stack([h * np.sin(a), np.full_like(a, r), h * np.cos(a)], axis=1)
    expected /= np.linalg.norm(expected, axis=1, keepdims=True)
    not_apex = p[:, 1] < h - 1e-6
    assert np.allclose(n[not_apex], expected[not_apex], atol=1e-6)


def test_sphere_seam_and_poles():
    mesh = sphere(1.0, 8, 4)
    top = mesh.positions[:, 1] == 1
    assert top.sum() == 8  # one pole vertex per slice
    assert np.allclose(np.sort(mesh.uvs[top, 0]), (np.arange(8) + 0.5) / 8)
    assert np.isclose(mesh.uvs[:, 0], 0).any() and np.isclose(mesh.uvs[:, 0], 1).any()


def test_box_faces_use_their_atlas_cells():
    mesh = box(1.0, 2.0, 3.0, 3)
    axes = {"X": 0, "Y": 1, "Z": 2}
    for key, (col, row) in ATLAS.items():
        normal = np.zeros(3)
        normal[axes[key[1]]] = 1.0 if key[0] == "+" else -1.0
        mine = np.all(mesh.normals == normal, axis=1)
        assert mine.sum() == 16
        uv = mesh.uvs[mine]
        assert uv[:, 0].min() == pytest.approx(col / 3) and uv[:, 0].max() == pytest.approx(
            (col + 1) / 3)
        assert uv[:, 1].min() == pytest.approx(row / 2) and uv[:, 1].max() == pytest.approx(
            (row + 1) / 2)


# -- impossible parameters ---------------------------------------------------------------------


@pytest.mark.parametrize(
    "make, name, value",
    [
        (lambda: sphere(0, 8, 8), "radius", "0"),
        (lambda: sphere(-1, 8, 8), "radius", "-1"),
        (lambda: sphere(math.nan, 8, 8), "radius", "nan"),
        (lambda: sphere(math.inf, 8, 8), "radius", "inf"),
        (lambda: sphere(True, 8, 8), "radius", "True"),
        (lambda: sphere("1", 8, 8), "radius", "'1'"),
        (lambda: sphere(1, 2, 8), "slices", "2"),
        (lambda: sphere(1, 8, 1), "stacks", "1"),
        (lambda: sphere(1, 8.5, 8), "slices", "8.5"),
        (lambda: sphere(1, 8, False), "stacks", "False"),
        (lambda: cone(1, 0, 8, 1), "height", "0"),
        (lambda: cone(1, 1, 8, 0), "stacks", "0"),
        (lambda: cylinder(1, -2, 8), "height", "-2"),
        (lambda: cylinder(1, 1, 3, 0), "stacks", "0"),
        (lambda: torus(1, 1, 8, 8), "minor_radius", "1"),
        (lambda: torus(1, 2, 8, 8), "minor_radius", "2"),
        (lambda: torus(1, 0.5, 2, 8), "slices", "2"),
        (lambda: box(1, 1, 1, 0), "divisions", "0"),
        (lambda: box(1, 0, 1), "y", "0"),
        (lambda: plane(-3), "size", "-3"),
        (lambda: plane(1, 1.5), "divisions", "1.5"),
        (lambda: sphere(1, 10_000, 10_000), "50,000,000", "100,"),
        (lambda: sphere(1, 100, 100, max_vertices=1000), "max_vertices", "1,000"),
    ],
)
def test_impossible_parameters_are_refused_by_name(make, name, value):
    with pytest.raises(ParameterError) as info:
        make()
    message = str(info.value)
    assert name in message and value in message, message
    assert isinstance(info.value, MeshgenError)


def test_vertex_cap_is_adjustable():
    assert sphere(1, 100, 100, max_vertices=20_000).vertex_count <= 20_000


@settings(max_examples=30, deadline=None)
@given(
    radius=st.floats(0.01, 1000.0),
    ratio=st.floats(0.01, 100.0),
    slices=st.integers(3, 40),
    stacks=st.integers(1, 12),
)
def test_shared_points_are_bit_identical(radius, ratio, slices, stacks):
    """Where two surfaces of a primitive meet, the points are the same floats.

    Welding snaps positions to a grid, so points that differ by one rounding step can
    straddle a cell border; exact copies never do. Height and radius stay within 100x of
    each other, so distinct points are always far more than the weld tolerance apart
    (a 0.01-high cylinder of radius 300 in 12 stacks has rings closer than it).
    """
    height = radius * ratio
    for mesh in (
        cone(radius, height, slices, stacks),
        cylinder(radius, height, slices, stacks),
        sphere(radius, slices, stacks + 1),
        torus(2 * radius + height, radius, slices, stacks + 2),  # a real hole: R - r >= r
        box(radius, height, radius + height, stacks),
    ):
        exact = len(np.unique(mesh.positions, axis=0))
        assert len(mesh.welded().positions) == exact, mesh
