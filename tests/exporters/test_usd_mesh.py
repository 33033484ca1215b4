"""USD single-mesh export and import: usd-core validation, exact arrays, reading foreign stages."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from meshgen.exporters import usd
from pxr import Gf, Sdf, Usd, UsdGeom, UsdValidation, Vt

from meshgen import Mesh, MeshgenError, box, cone, cylinder, exporters, plane, sphere, teapot, torus

SUFFIXES = (".usda", ".usdc", ".usdz")


def validation_issues(path: Path) -> list[str]:
    """Every error and warning of every validator usd-core registers, as text."""
    validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
    assert len(validators) >= 20  # the registry did load usd-core's plugins
    stage = Usd.Stage.Open(str(path))
    errors = UsdValidation.ValidationContext(validators).Validate(stage)
    return [
        e.GetErrorAsString()
        for e in errors
        if e.GetType() != UsdValidation.ValidationErrorType.Info
    ]


PRIMITIVES = {
    "plane": lambda: plane(2.0, 3),
    "box": lambda: box(1.0, 2.0, 3.0, 2),
    "sphere": lambda: sphere(1.0, 12, 8),
    "cone": lambda: cone(1.0, 2.0, 10, 3),
    "cylinder": lambda: cylinder(1.0, 2.0, 10, 2),
    "torus": lambda: torus(2.0, 0.5, 12, 8),
    "teapot": lambda: teapot(10),
}


@pytest.mark.parametrize("suffix", SUFFIXES)
@pytest.mark.parametrize("name", sorted(PRIMITIVES))
def test_every_primitive_passes_every_usd_validator(tmp_path, name, suffix):
    mesh = PRIMITIVES[name]()
    out = tmp_path / f"{name}{suffix}"
    usd.write_mesh(mesh, out)
    assert validation_issues(out) == []
    assert usd.read_mesh(out) == mesh


def test_validation_does_catch_a_broken_stage(tmp_path):
    # the check above could be vacuous: a stage missing metadata and nesting gprims fails it
    out = tmp_path / "broken.usda"
    stage = Usd.Stage.CreateNew(str(out))
    UsdGeom.Mesh.Define(stage, "/a")
    UsdGeom.Mesh.Define(stage, "/a/b")
    stage.Save()
    issues = " ".join(validation_issues(out))
    assert "upAxis" in issues and "InvalidNestedGprims" in issues


@pytest.mark.parametrize("suffix", SUFFIXES)
def test_mesh_arrays_and_metadata_read_back_exactly_with_usd_core(tmp_path, suffix):
    mesh = torus(1.0, 0.25, 9, 7)
    out = tmp_path / f"t{suffix}"
    usd.write_mesh(mesh, out)
    stage = Usd.Stage.Open(str(out))
    assert UsdGeom.GetStageUpAxis(stage) == "Y"
    assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    root = stage.GetDefaultPrim()
    assert root and root.IsA(UsdGeom.Xform)
    layer = stage.GetRootLayer()
    assert not layer.HasTimeCodesPerSecond() and not layer.HasEndTimeCode()  # nothing moves
    meshes = [p for p in stage.Traverse() if p.IsA(UsdGeom.Mesh)]
    assert len(meshes) == 1 and meshes[0].GetParent() == root
    geom = UsdGeom.Mesh(meshes[0])
    assert np.array_equal(np.asarray(geom.GetPointsAttr().Get()), mesh.positions)
    assert np.array_equal(
        np.asarray(geom.GetFaceVertexIndicesAttr().Get()), mesh.triangles.reshape(-1)
    )
    assert np.array_equal(
        np.asarray(geom.GetFaceVertexCountsAttr().Get()), np.full(mesh.triangle_count, 3)
    )
    primvars = UsdGeom.PrimvarsAPI(geom)
    normals = primvars.GetPrimvar("normals")
    assert normals.GetTypeName() == Sdf.ValueTypeNames.Normal3fArray
    assert normals.GetInterpolation() == UsdGeom.Tokens.vertex
    assert np.array_equal(np.asarray(normals.Get()), mesh.normals)
    st_ = primvars.GetPrimvar("st")
    assert st_.GetTypeName() == Sdf.ValueTypeNames.TexCoord2fArray
    assert np.array_equal(np.asarray(st_.Get()), mesh.uvs)
    extent = np.asarray(geom.GetExtentAttr().Get())
    assert np.array_equal(extent, np.stack([mesh.positions.min(0), mesh.positions.max(0)]))
    assert geom.GetSubdivisionSchemeAttr().Get() == "none"
    assert geom.GetOrientationAttr().Get() == "rightHanded"


def test_registry_dispatches_usd_extensions(tmp_path):
    mesh = box(1.0, 1.0, 1.0, 1)
    for suffix in (*SUFFIXES, ".usd"):
        out = tmp_path / f"b{suffix}"
        exporters.write_mesh(mesh, out)
        assert exporters.read_mesh(out) == mesh
    assert exporters.format_for("x.usdz").name == "usd"


finite32 = st.floats(-1e6, 1e6, allow_nan=False, width=32)


@st.composite
def meshes(draw):
    n = draw(st.integers(3, 40))
    m = draw(st.integers(0, 40))
    positions = draw(hnp.arrays(np.float32, (n, 3), elements=finite32))
    triangles = draw(hnp.arrays(np.uint32, (m, 3), elements=st.integers(0, n - 1)))
    normals = draw(st.none() | hnp.arrays(np.float32, (n, 3), elements=finite32))
    uvs = draw(st.none() | hnp.arrays(np.float32, (n, 2), elements=finite32))
    return Mesh(positions, triangles, normals, uvs)


@settings(max_examples=25, deadline=None)
@given(mesh=meshes(), suffix=st.sampled_from((".usda", ".usdc")))
def test_any_mesh_survives_a_round_trip_bit_for_bit(tmp_path_factory, mesh, suffix):
    out = tmp_path_factory.mktemp("rt") / f"m{suffix}"
    usd.write_mesh(mesh, out)
    back = usd.read_mesh(out)
    assert back == mesh


def test_rewriting_a_file_is_read_afresh(tmp_path):
    out = tmp_path / "again.usdc"
    usd.write_mesh(sphere(1.0, 4, 3), out)
    first = usd.read_mesh(out)
    keep = Usd.Stage.Open(str(out))  # a layer still held open by someone
    usd.write_mesh(box(1.0, 1.0, 1.0, 1), out)
    second = usd.read_mesh(out)
    assert second == box(1.0, 1.0, 1.0, 1) and second != first
    del keep


def test_failed_write_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    out = tmp_path / "keep.usdc"
    usd.write_mesh(sphere(1.0, 4, 3), out)
    before = out.read_bytes()

    def boom(*args, **kwargs):
        raise MeshgenError("simulated failure")

    monkeypatch.setattr("meshgen.exporters._usd_write.author_mesh", boom)
    for target in (out, tmp_path / "new.usda", tmp_path / "new.usdz"):
        with pytest.raises(MeshgenError, match="simulated"):
            usd.write_mesh(sphere(1.0, 4, 3), target)
    assert out.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["keep.usdc"]


def test_write_into_a_missing_folder_is_a_clear_error(tmp_path):
    with pytest.raises(MeshgenError, match="does not exist"):
        usd.write_mesh(sphere(1.0, 4, 3), tmp_path / "nope" / "m.usdc")


# -- reading stages meshgen did not write ------------------------------------------------
def _stage(tmp_path: Path, name: str = "foreign.usda") -> tuple[Usd.Stage, Path]:
    path = tmp_path / name
    stage = Usd.Stage.CreateNew(str(path))
    return stage, path


def test_polygons_are_fan_triangulated_and_face_varying_st_splits_vertices(tmp_path):
    stage, path = _stage(tmp_path)
    mesh = UsdGeom.Mesh.Define(stage, "/m")
    points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0]], np.float32)
    counts = [4, 3]
    indices = [0, 1, 2, 3, 1, 4, 2]
    mesh.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(points))
    mesh.CreateFaceVertexCountsAttr(counts)
    mesh.CreateFaceVertexIndicesAttr(indices)
    # indexed faceVarying st: shared point 1 gets a different st in each face, point 2 not
    st_values = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5]], np.float32)
    st_index = [0, 1, 2, 3, 4, 1, 2]
    pv = UsdGeom.PrimvarsAPI(mesh).CreatePrimvar(
        "st", Sdf.ValueTypeNames.TexCoord2fArray, UsdGeom.Tokens.faceVarying
    )
    pv.Set(Vt.Vec2fArray.FromNumpy(st_values))
    pv.SetIndices(Vt.IntArray(st_index))
    stage.Save()
    got = usd.read_mesh(path)
    # fan of the quad (0,1,2),(0,2,3) then the triangle, as face corners
    corners = [0, 1, 2, 0, 2, 3, 4, 5, 6]
    expected_pos = points[np.array(indices)[corners]]
    expected_st = st_values[np.array(st_index)[corners]]
    assert got.triangle_count == 3
    assert np.array_equal(got.positions[got.triangles.reshape(-1)], expected_pos)
    assert np.array_equal(got.uvs[got.triangles.reshape(-1)], expected_st)
    assert got.vertex_count == 6  # 7 corners, two of which agree on point and st (point 2)


def test_world_transforms_mirroring_and_left_handed_meshes_keep_faces_outward(tmp_path):
    stage, path = _stage(tmp_path)
    xf = UsdGeom.Xform.Define(stage, "/x")
    xf.AddTranslateOp().Set(Gf.Vec3d(10, 0, 0))
    xf.AddScaleOp().Set(Gf.Vec3f(-2, 1, 1))  # a mirror
    tri = UsdGeom.Mesh.Define(stage, "/x/m")
    tri.CreatePointsAttr([(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    tri.CreateFaceVertexCountsAttr([3])
    tri.CreateFaceVertexIndicesAttr([0, 1, 2])
    tri.CreateNormalsAttr([(0, 0, 1)])
    tri.SetNormalsInterpolation(UsdGeom.Tokens.constant)
    left = UsdGeom.Mesh.Define(stage, "/left")
    left.CreatePointsAttr([(0, 0, 5), (0, 1, 5), (1, 0, 5)])  # clockwise seen from +Z
    left.CreateFaceVertexCountsAttr([3])
    left.CreateFaceVertexIndicesAttr([0, 1, 2])
    left.CreateOrientationAttr(UsdGeom.Tokens.leftHanded)
    stage.Save()
    got = usd.read_mesh(path)
    # hand-transformed: x' = 10 - 2x
    first = got.positions[got.triangles[0]]
    assert {tuple(p) for p in first} == {(10, 0, 0), (8, 0, 0), (10, 1, 0)}
    face = got.face_normals()
    # the mirrored triangle's normal stays consistent with its winding; the left-handed
    # one, seen from +Z clockwise, faces +Z once read as counter-clockwise
    assert face[0][2] * got.normals[got.triangles[0][0]][2] > 0
    assert face[1][2] > 0
    assert np.allclose(np.linalg.norm(got.normals, axis=1), 1.0)


def test_invisible_and_guide_meshes_are_not_read(tmp_path):
    stage, path = _stage(tmp_path)
    for name in ("shown", "hidden", "guide"):
        m = UsdGeom.Mesh.Define(stage, f"/{name}")
        m.CreatePointsAttr([(0, 0, 0), (1, 0, 0), (0, 1, 0)])
        m.CreateFaceVertexCountsAttr([3])
        m.CreateFaceVertexIndicesAttr([0, 1, 2])
    UsdGeom.Imageable(stage.GetPrimAtPath("/hidden")).MakeInvisible()
    UsdGeom.Imageable(stage.GetPrimAtPath("/guide")).CreatePurposeAttr(UsdGeom.Tokens.guide)
    stage.Save()
    got = usd.read_mesh(path)
    assert got.vertex_count == 3 and got.normals is None and got.uvs is None


def test_bad_usd_inputs_raise_one_clear_error(tmp_path):
    garbage = tmp_path / "garbage.usda"
    garbage.write_text("this is not usd {")
    with pytest.raises(MeshgenError, match="garbage.usda"):
        usd.read_mesh(garbage)
    empty, path = _stage(tmp_path, "empty.usda")
    UsdGeom.Xform.Define(empty, "/nothing")
    empty.Save()
    with pytest.raises(MeshgenError, match="no Mesh"):
        usd.read_mesh(path)
    bad, bad_path = _stage(tmp_path, "bad.usda")
    m = UsdGeom.Mesh.Define(bad, "/m")
    m.CreatePointsAttr([(0, 0, 0)])
    m.CreateFaceVertexCountsAttr([3])
    m.CreateFaceVertexIndicesAttr([0, 0, 7])
    bad.Save()
    with pytest.raises(MeshgenError, match="index 7 out of range"):
        usd.read_mesh(bad_path)
    with pytest.raises(MeshgenError, match="no such file"):
        usd.read_mesh(tmp_path / "missing.usdc")


def test_usdz_mesh_opens_from_another_folder(tmp_path):
    mesh = cone(1.0, 2.0, 8, 2)
    usd.write_mesh(mesh, tmp_path / "c.usdz")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    shutil.move(tmp_path / "c.usdz", elsewhere / "c.usdz")
    assert validation_issues(elsewhere / "c.usdz") == []
    assert usd.read_mesh(elsewhere / "c.usdz") == mesh
    assert math.isfinite(mesh.area())


def test_normals_follow_the_inverse_transpose_even_under_a_flattening_scale(tmp_path):
    stage, path = _stage(tmp_path)
    skew = UsdGeom.Xform.Define(stage, "/skew")
    skew.AddRotateZOp().Set(30.0)
    skew.AddScaleOp().Set(Gf.Vec3f(2, 1, 3))
    flat = UsdGeom.Xform.Define(stage, "/flat")
    flat.AddScaleOp().Set(Gf.Vec3f(1, 0, 1))  # an orbit squashed into its plane
    for parent in ("/skew", "/flat"):
        m = UsdGeom.Mesh.Define(stage, f"{parent}/m")
        m.CreatePointsAttr([(0, 0, 0), (1, 0, 1), (1, 0, 0)])
        m.CreateFaceVertexCountsAttr([3])
        m.CreateFaceVertexIndicesAttr([0, 1, 2])
        n = UsdGeom.PrimvarsAPI(m).CreatePrimvar(
            "normals", Sdf.ValueTypeNames.Normal3fArray, UsdGeom.Tokens.vertex)
        n.Set([(0.6, 0.8, 0), (0.6, 0.8, 0), (0.6, 0.8, 0)])
    stage.Save()
    got = usd.read_mesh(path)
    # by hand: column-vector A = Rz(30) S(2,1,3); normals map by inv(A).T
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    a = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ np.diag([2, 1, 3])
    want = np.linalg.inv(a).T @ [0.6, 0.8, 0]
    assert np.allclose(got.normals[:3], want / np.linalg.norm(want), atol=1e-6)
    # flattened: the normal of a surface squashed onto y = 0 is +-Y, and finite
    assert np.allclose(np.abs(got.normals[3:]), [0, 1, 0], atol=1e-6)
