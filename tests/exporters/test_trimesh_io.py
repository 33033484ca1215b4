"""OBJ, STL, PLY and OFF through trimesh: what each keeps, and no degraded or dangling output."""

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
