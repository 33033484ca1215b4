"""The Mesh type: checked construction, immutability, welding, transforms and measures."""

from __future__ import annotations

import math

import numpy as np
import pytest

from meshgen import Mesh, MeshgenError, sphere

# a unit cube [0,1]^3 from 8 corners and 12 outward counter-clockwise triangles (by hand)
CUBE_POSITIONS = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                  [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]
CUBE_TRIANGLES = [
    [0, 2, 1], [0, 3, 2],  # z = 0, facing -z
    [4, 5, 6], [4, 6, 7],  # z = 1, facing +z
    [0, 1, 5], [0, 5, 4],  # y = 0, facing -y
    [3, 7, 6], [3, 6, 2],  # y = 1, facing +y
    [0, 4, 7], [0, 7, 3],  # x = 0, facing -x
    [1, 2, 6], [1, 6, 5],  # x = 1, facing +x
]
TETRA = Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
             [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


def cube() -> Mesh:
    return Mesh(CUBE_POSITIONS, CUBE_TRIANGLES)


# -- construction ---------------------------------------------------------------------------


def test_arrays_get_the_documented_dtypes():
    mesh = Mesh(np.array(CUBE_POSITIONS, np.float64), np.array(CUBE_TRIANGLES, np.int64),
                normals=np.ones((8, 3)), uvs=np.zeros((8, 2), np.float16))
    assert mesh.positions.dtype == mesh.normals.dtype == mesh.uvs.dtype == np.float32
    assert mesh.triangles.dtype == np.uint32
    assert mesh.positions.shape == (8, 3) and mesh.triangles.shape == (12, 3)
    assert (mesh.vertex_count, mesh.triangle_count) == (8, 12)


@pytest.mark.parametrize(
    "kwargs, words",
    [
        (dict(positions=[[0, 0], [1, 0], [0, 1]], triangles=[[0, 1, 2]]), "positions"),
        (dict(positions=[[0, 0, 0]] * 3, triangles=[[0, 1, 2, 0]]), "triangles"),
        (dict(positions=[[0, 0, 0]] * 3, triangles=[[0, 1, 3]]), "index 3"),
        (dict(positions=[[0, 0, 0]] * 3, triangles=[[0, -1, 2]]), "index -1"),
        (dict(positions=[[0, 0, 0]] * 3, triangles=[[0, 1.5, 2]]), "integers"),
        (dict(positions=[["a", 0, 0]] * 3, triangles=[[0, 1, 2]]), "numbers"),
        (dict(positions=[[0, 0, 0]] * 3, triangles=[[0, 1, 2]], normals=[[0, 1, 0]] * 2),
         "normals"),
        (dict(positions=[[0, 0, 0]] * 3, triangles=[[0, 1, 2]], uvs=[[0, 0, 0]] * 3), "uvs"),
        (dict(positions=[[0, 0, 0], [1, 0, math.nan], [0, 1, 0]], triangles=[[0, 1, 2]]),
         "positions[1]"),
        (dict(positions=[[0, 0, 0]] * 3, triangles=[[0, 1, 2]], normals=[[0, math.inf, 0]] * 3),
         "normals[0]"),
    ],
)
def test_bad_input_is_refused_with_what_is_wrong(kwargs, words):
    with pytest.raises(MeshgenError) as info:
        Mesh(**kwargs)
    assert words in str(info.value)


def test_non_finite_values_are_allowed_when_asked():
    mesh = Mesh([[0, 0, 0], [1, 0, math.nan], [0, 1, 0]], [[0, 1, 2]], finite=False)
    assert math.isnan(mesh.positions[1, 2])


def test_whole_float_indices_are_accepted():
    mesh = Mesh([[0, 0, 0]] * 3, np.array([[0.0, 1.0, 2.0]]))
    assert mesh.triangles.tolist() == [[0, 1, 2]]


# -- immutability -----------------------------------------------------------------------------


def test_arrays_are_read_only_and_copied():
    source = np.array(CUBE_POSITIONS, np.float32)
    mesh = Mesh(source, CUBE_TRIANGLES, normals=np.ones((8, 3)), uvs=np.zeros((8, 2)))
    source[0, 0] = 42
    assert mesh.positions[0, 0] == 0
    for array in (mesh.positions, mesh.normals, mesh.uvs, mesh.triangles):
        with pytest.raises(ValueError):
            array[0, 0] = 1
        with pytest.raises(ValueError):
            array.flags.writeable = True


@pytest.mark.parametrize("name", ["positions", "normals", "uvs", "triangles", "vertex_count"])
def test_data_attributes_cannot_be_replaced(name):
    mesh = cube()
    with pytest.raises(AttributeError):
        setattr(mesh, name, np.zeros((8, 3)))


def test_no_new_attributes():
    with pytest.raises(AttributeError):
        cube().colour = "red"


def test_replace_gives_a_new_checked_mesh():
    mesh = cube()
    moved = mesh.replace(positions=np.array(CUBE_POSITIONS) + 1)
    assert moved is not mesh and moved.positions.min() == 1 and mesh.positions.min() == 0
    with pytest.raises(MeshgenError):
        mesh.replace(triangles=[[0, 1, 8]])


# -- measures ----------------------------------------------------------------------------------


def test_cube_measures():
    mesh = cube()
    assert mesh.bounds().tolist() == [[0, 0, 0], [1, 1, 1]]
    assert mesh.area() == pytest.approx(6.0)
    assert mesh.signed_volume() == pytest.approx(1.0)


def test_tetrahedron_measures():
    # volume 1/6; area 3 * 1/2 + the slanted face sqrt(3)/2
    assert TETRA.signed_volume() == pytest.approx(1 / 6)
    assert TETRA.area() == pytest.approx(1.5 + math.sqrt(3) / 2)


def test_inside_out_has_negative_volume():
    flipped = Mesh(CUBE_POSITIONS, np.array(CUBE_TRIANGLES)[:, ::-1])
    assert flipped.signed_volume() == pytest.approx(-1.0)


# -- welding ----------------------------------------------------------------------------------


def test_welded_merges_duplicated_positions():
    # two triangles of a square, each with its own copy of the shared edge
    mesh = Mesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 0], [1, 1, 0], [0, 1, 0]],
                [[0, 1, 2], [3, 4, 5]])
    welded = mesh.welded()
    assert len(welded.positions) == 4
    assert welded.vertex_map[0] == welded.vertex_map[3]
    assert welded.vertex_map[2] == welded.vertex_map[4]
    assert len(set(welded.vertex_map.tolist())) == 4
    # the shared edge is now one edge used by both triangles
    tri = welded.triangles
    assert {tri[0, 0], tri[0, 2]} == {tri[1, 0], tri[1, 1]}


def test_weld_tolerance_decides():
    mesh = Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1e-3, 0, 0]], [[0, 1, 2]])
    assert len(mesh.welded(1e-2).positions) == 3
    assert len(mesh.welded(1e-5).positions) == 4
    with pytest.raises(MeshgenError):
        mesh.welded(0)


# -- transforms -------------------------------------------------------------------------------


def translation(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scaling(x, y, z):
    return np.diag([x, y, z, 1.0])


def test_translation_moves_positions_not_normals():
    mesh = Mesh(CUBE_POSITIONS, CUBE_TRIANGLES, normals=np.tile([0, 0, 1.0], (8, 1)))
    moved = mesh.transformed(translation(1, -2, 3))
    assert np.allclose(moved.positions, np.array(CUBE_POSITIONS) + [1, -2, 3])
    assert np.allclose(moved.normals, mesh.normals)
    assert moved.signed_volume() == pytest.approx(1.0)


def test_rotation_turns_positions_and_normals():
    # 90 degrees about +Z (right-handed): x -> y, y -> -x
    rot = np.array([[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    mesh = Mesh([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 1, 2]], normals=[[1, 0, 0]] * 3)
    turned = mesh.transformed(rot)
    assert np.allclose(turned.positions, [[0, 1, 0], [-1, 0, 0], [0, 0, 1]])
    assert np.allclose(turned.normals, [[0, 1, 0]] * 3)


def test_non_uniform_scale_normals_match_the_ellipsoid():
    a, b, c = 3.0, 1.0, 0.5
    ellipsoid = sphere(1.0, 48, 24).transformed(scaling(a, b, c))
    p = ellipsoid.positions.astype(np.float64)
    # the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 has gradient (x/a^2, y/b^2, z/c^2)
    expected = p / np.array([a * a, b * b, c * c])
    expected /= np.linalg.norm(expected, axis=1, keepdims=True)
    assert np.allclose(ellipsoid.normals, expected, atol=1e-5)
    assert np.allclose(np.linalg.norm(ellipsoid.normals, axis=1), 1.0, atol=1e-6)
    # and the volume scales by a*b*c (4/3 pi of the unit sphere, within tessellation error)
    assert ellipsoid.signed_volume() == pytest.approx(4 / 3 * math.pi * a * b * c, rel=0.01)


def face_normals(mesh: Mesh) -> np.ndarray:
    p = mesh.positions.astype(np.float64)
    t = mesh.triangles
    return np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])


@pytest.mark.parametrize("mirror", [scaling(-1, 1, 1), scaling(1, -2, 1), scaling(-1, -1, -1)])
def test_mirroring_flips_the_winding(mirror):
    mesh = sphere(1.0, 24, 12)
    mirrored = mesh.transformed(mirror)
    assert mirrored.signed_volume() > 0
    assert mirrored.signed_volume() == pytest.approx(
        mesh.signed_volume() * abs(np.linalg.det(mirror[:3, :3])), rel=1e-5
    )
    # every vertex normal still agrees with the faces around it
    faces = face_normals(mirrored)
    for corner in range(3):
        dots = np.einsum("ij,ij->i", faces, mirrored.normals[mirrored.triangles[:, corner]])
        assert (dots > 0).all()


@pytest.mark.parametrize(
    "matrix",
    [np.eye(3), np.zeros((4, 4)), np.full((4, 4), np.nan),
     np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1.0]])],
)
def test_bad_matrices_are_refused(matrix):
    with pytest.raises(MeshgenError):
        cube().transformed(matrix)


def test_replace_keeps_unchanged_arrays_and_allows_renaming_a_mesh_with_nan():
    positions = np.array(CUBE_POSITIONS, dtype=np.float32)
    positions[2, 1] = np.nan
    mesh = Mesh(positions, cube().triangles, finite=False)
    renamed = mesh.replace(name="holed")
    assert renamed.name == "holed" and mesh.name is None
    assert renamed.positions is not None and np.isnan(renamed.positions[2, 1])
    assert np.shares_memory(renamed.positions, mesh.positions)
    moved = mesh.replace(uvs=np.zeros((8, 2)))  # NaN positions kept as they were
    assert np.shares_memory(moved.triangles, mesh.triangles)
    with pytest.raises(MeshgenError, match=r"uvs\[1\] is not finite"):
        mesh.replace(uvs=[[0, 0], [np.nan, 0]] + [[0, 0]] * 6)
    assert mesh.replace(uvs=[[0, 0], [np.nan, 0]] + [[0, 0]] * 6, finite=False).uvs is not None


def test_normal_matrix_is_the_inverse_transpose_up_to_a_positive_factor():
    from meshgen.geometry import normal_matrix

    rng = np.random.default_rng(7)
    for _ in range(20):
        linear = rng.normal(size=(3, 3))
        expected = np.linalg.inv(linear).T * abs(np.linalg.det(linear))
        assert np.allclose(normal_matrix(linear), expected)


def test_a_flattening_transform_turns_normals_to_the_flat_side():
    flat = cube().with_vertex_normals().transformed(scaling(1, 0, 1))
    assert np.ptp(flat.positions[:, 1]) == 0
    # every normal with any y part becomes +-Y; the side normals (no y part) become zero
    lengths = np.linalg.norm(flat.normals, axis=1)
    assert np.allclose(flat.normals[:, [0, 2]], 0) and np.allclose(lengths, 1)


def test_a_zero_scale_collapses_the_mesh_and_zeroes_its_normals():
    gone = sphere(1.0, 8, 4).transformed(scaling(0, 0, 0))
    assert np.array_equal(gone.positions, np.zeros_like(gone.positions))
    assert np.array_equal(gone.normals, np.zeros_like(gone.normals))
    assert gone.triangle_count == sphere(1.0, 8, 4).triangle_count


# -- concatenation -----------------------------------------------------------------------------


def test_concatenate_offsets_the_indices_and_keeps_every_attribute_all_parts_have():
    from meshgen import concatenate

    a, b = sphere(1.0, 6, 4), sphere(2.0, 5, 3)
    merged = concatenate([a, b], name="two")
    assert merged.name == "two" and merged.vertex_count == a.vertex_count + b.vertex_count
    np.testing.assert_array_equal(merged.triangles[a.triangle_count:],
                                  b.triangles.astype(np.int64) + a.vertex_count)
    np.testing.assert_array_equal(merged.positions[a.vertex_count:], b.positions)
    np.testing.assert_array_equal(merged.normals, np.concatenate([a.normals, b.normals]))
    np.testing.assert_array_equal(merged.uvs, np.concatenate([a.uvs, b.uvs]))
    assert merged.area() == pytest.approx(a.area() + b.area())


def test_concatenate_keeps_authored_normals_smooths_the_rest_and_drops_partial_uvs():
    from meshgen import concatenate, vertex_normals

    faceted = cube()  # no normals, no uvs
    with_normals = sphere(1.0, 6, 4)
    merged = concatenate([with_normals, faceted])
    assert merged.name == with_normals.name
    np.testing.assert_array_equal(merged.normals[: with_normals.vertex_count],
                                  with_normals.normals)
    np.testing.assert_array_equal(merged.normals[with_normals.vertex_count:],
                                  vertex_normals(faceted.positions, faceted.triangles))
    assert merged.uvs is None
    assert concatenate([cube(), cube()]).normals is None


def test_concatenate_takes_parts_holding_nan_and_refuses_nothing_at_all():
    from meshgen import concatenate

    positions = np.array(CUBE_POSITIONS, dtype=np.float32)
    positions[0, 0] = np.nan
    holed = Mesh(positions, CUBE_TRIANGLES, finite=False)
    merged = concatenate([holed, cube()])
    assert np.isnan(merged.positions[0, 0]) and merged.triangle_count == 24
    with pytest.raises(MeshgenError, match="no meshes"):
        concatenate([])
