"""OBJ, STL, PLY and OFF through trimesh: what each keeps, and no degraded or dangling output."""

import json

import numpy as np
import pytest

from meshgen import MeshgenError, exporters, sphere


@pytest.mark.parametrize("ext, normals, uvs", [
    ("obj", True, True), ("ply", True, True), ("off", False, False),
])
def test_round_trip_keeps_what_the_format_holds(ext, normals, uvs, tmp_path):
    mesh = sphere(1.0, 12, 6)
    path = tmp_path / f"s.{ext}"
    exporters.write_mesh(mesh, path)
    back = exporters.read_mesh(path)
    assert back.triangle_count == mesh.triangle_count
    assert np.allclose(back.positions, mesh.positions, atol=1e-8)
    assert (back.normals is not None) is normals
    assert (back.uvs is not None) is uvs
    if normals:
        assert np.allclose(back.normals, mesh.normals, atol=1e-8)


def test_binary_ply_is_float32_exact(tmp_path):
    mesh = sphere(1.0, 12, 6)
    exporters.write_mesh(mesh, tmp_path / "s.ply")
    back = exporters.read_mesh(tmp_path / "s.ply")
    assert np.array_equal(back.positions, mesh.positions)
    assert np.array_equal(back.uvs, mesh.uvs)


def test_stl_keeps_positions_only(tmp_path):
    mesh = sphere(1.0, 12, 6)
    exporters.write_mesh(mesh, tmp_path / "s.stl")
    back = exporters.read_mesh(tmp_path / "s.stl")
    assert back.triangle_count == mesh.triangle_count
    corners = mesh.positions[mesh.triangles.reshape(-1)]
    assert np.allclose(back.positions[back.triangles.reshape(-1)], corners, atol=1e-6)


def test_obj_names_no_material_file_it_does_not_write(tmp_path):
    exporters.write_mesh(sphere(1.0, 8, 4), tmp_path / "s.obj")
    text = (tmp_path / "s.obj").read_text()
    assert "mtllib" not in text and "usemtl" not in text
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.obj"]


def test_an_obj_that_lost_its_normals_is_never_written(tmp_path, monkeypatch):
    import trimesh.exchange.obj

    real = trimesh.exchange.obj.export_obj

    def drops_normals(*args, **kwargs):  # what trimesh does when its normals step fails
        kwargs["include_normals"] = False
        return real(*args, **kwargs)

    monkeypatch.setattr(trimesh.exchange.obj, "export_obj", drops_normals)
    target = tmp_path / "s.obj"
    target.write_text("old")
    with pytest.raises(MeshgenError, match="'vn' lines"):
        exporters.write_mesh(sphere(1.0, 8, 4), target)
    assert target.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.obj"]


def test_text_formats_with_latin1_bytes_still_read(tmp_path):
    exporters.write_mesh(sphere(1.0, 8, 4), tmp_path / "s.obj")
    data = (tmp_path / "s.obj").read_bytes()
    (tmp_path / "l.obj").write_bytes(b"# caf\xe9 model\n" + data)
    expected = sphere(1.0, 8, 4).triangle_count
    assert exporters.read_mesh(tmp_path / "l.obj").triangle_count == expected


#: a square of two triangles, a stray vertex between its corners, and uvs that give the
#: shared corner 2 two different texture coordinates (a seam)
SEAM_OBJ = """v 0 0 0
v 1 0 0
v 7 8 9
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vt 0.5 0.5
vn 0 0 1
f 1/1/1 2/2/1 4/3/1
f 1/5/1 4/3/1 5/4/1
"""


def test_an_obj_keeps_its_unused_vertex_and_splits_a_corner_with_two_uvs(tmp_path):
    path = tmp_path / "seam.obj"
    path.write_text(SEAM_OBJ)
    mesh = exporters.read_mesh(path)
    # 4 used positions, corner 1 twice (two uvs), then the unused one (no normal, no uv)
    assert mesh.vertex_count == 6 and mesh.triangle_count == 2
    assert sorted(map(tuple, mesh.positions[:5].tolist())) == [
        (0, 0, 0), (0, 0, 0), (0, 1, 0), (1, 0, 0), (1, 1, 0)]
    assert mesh.positions[5].tolist() == [7, 8, 9]
    assert mesh.normals[5].tolist() == [0, 0, 0] and mesh.uvs[5].tolist() == [0, 0]
    corner_uvs = {tuple(mesh.uvs[i]) for i in range(5) if not mesh.positions[i].any()}
    assert corner_uvs == {(0.0, 0.0), (0.5, 0.5)}
    used = np.unique(mesh.triangles)
    assert 5 not in used and len(used) == 5


def test_validate_finds_the_unused_vertex_of_an_obj(tmp_path, capsys):
    from meshgen.cli import main

    path = tmp_path / "seam.obj"
    path.write_text(SEAM_OBJ)
    # only a warning: the stray vertex has no normal, and that is no error of its own
    assert main(["validate", str(path), "--expect", "open", "--format", "json"]) == 0
    report = json.loads(capsys.readouterr().out)
    codes = {m["code"]: m for m in report["issues"]["messages"]}
    assert codes["UNREFERENCED_VERTICES"]["sample"] == [5]
    assert codes["UNREFERENCED_VERTICES"]["pointer"] == "/meshes/0/vertices/5"
    assert report["issues"]["numErrors"] == 0
