"""OFF, PLY, OBJ and STL that lie about their contents, and writers given NaN or infinity:
each refused with one MeshgenError naming the file (and the line where there is one)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from meshgen import exporters
from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh
from meshgen.shapes import box
from tests.exporters._hostile_support import PLY_BODY, PLY_HEADER, refused

OFF = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"


OBJ = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n{faces}\n"


def _write(tmp_path: Path, name: str, text: str | bytes) -> Path:
    path = tmp_path / name
    path.write_bytes(text.encode() if isinstance(text, str) else text)
    return path


def _refused(path: Path, *expected: str, line: int | None = None) -> MeshgenError:
    return refused(exporters.read_mesh, path, *expected, line=line)


def test_a_valid_off_triangle_reads(tmp_path):
    mesh = exporters.read_mesh(_write(tmp_path, "t.off", OFF))
    assert mesh.triangle_count == 1 and mesh.vertex_count == 3


def test_an_off_quad_is_fan_triangulated(tmp_path):
    text = "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"
    mesh = exporters.read_mesh(_write(tmp_path, "q.off", text))
    assert mesh.triangles.tolist() == [[0, 1, 2], [0, 2, 3]]


@pytest.mark.parametrize(
    ("text", "line", "words"),
    [
        ("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", 2, "only 4 lines follow"),
        ("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", 2, "2 faces"),
        ("OFF\n2 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", 6, "more lines than"),
        ("OFF\n-3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", 2, "at least 0"),
        ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", 6, "vertex index 7 out of range"),
        ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n", 6, "at least 0"),
        ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n5 0 1 2\n", 6, "declares 5 corners"),
        ("OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", 4, "not a number"),
        ("NOPE\n", 1, "starts with OFF"),
    ],
)
def test_off_counts_and_indices_are_checked_against_the_body(tmp_path, text, line, words):
    _refused(_write(tmp_path, "bad.off", text), words, line=line)


def test_ascii_ply_that_declares_more_vertices_than_present_is_refused(tmp_path):
    path = _write(tmp_path, "bad.ply", PLY_HEADER.format(n=99999999999) + PLY_BODY)
    _refused(path, "99,999,999,999 vertex", "4 lines", line=3)


def test_ascii_ply_with_matching_counts_reads(tmp_path):
    path = _write(tmp_path, "ok.ply", PLY_HEADER.format(n=3) + PLY_BODY)
    assert exporters.read_mesh(path).triangle_count == 1


def test_binary_ply_declaring_more_than_its_bytes_is_refused(tmp_path):
    good = tmp_path / "b.ply"
    exporters.write_mesh(box(1.0, 1.0, 1.0), good)
    data = good.read_bytes().replace(b"element vertex 24", b"element vertex 2400000000")
    _refused(_write(tmp_path, "bad.ply", data), "element vertex declares 2,400,000,000")


def test_obj_texture_indices_past_the_vt_lines_are_refused(tmp_path):
    path = _write(tmp_path, "uv.obj", OBJ.format(faces="f 1/5 2/6 3/7"))
    _refused(path, "texture index 5 out of range", "1 'vt' lines", line=5)


def test_obj_uvs_on_only_some_corners_are_refused_not_dropped(tmp_path):
    text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 2 4 3\n"
    _refused(_write(tmp_path, "some.obj", text), "texture coordinates on 3", "dropped")


def test_obj_vertex_index_out_of_range_is_refused(tmp_path):
    _refused(_write(tmp_path, "v.obj", OBJ.format(faces="f 1 2 9")), "vertex index 9",
             line=5)


def test_obj_relative_indices_read(tmp_path):
    mesh = exporters.read_mesh(_write(tmp_path, "rel.obj", OBJ.format(faces="f -3 -2 -1")))
    assert mesh.triangle_count == 1


def test_obj_mtllib_is_never_opened(tmp_path):
    os.mkfifo(tmp_path / "m.mtl")  # opening it would wait for a writer
    text = "mtllib m.mtl\nmtllib ../../../../etc/passwd\n" + OBJ.format(faces="f 1 2 3")
    assert exporters.read_mesh(_write(tmp_path, "mat.obj", text)).triangle_count == 1


def test_a_fifo_mesh_file_is_refused_without_waiting(tmp_path):
    os.mkfifo(tmp_path / "pipe.stl")
    with pytest.raises(MeshgenError, match="FIFO"):
        exporters.read_mesh(tmp_path / "pipe.stl")


def _broken(value: float) -> Mesh:
    mesh = box(1.0, 1.0, 1.0)
    positions = mesh.positions.copy()
    positions[5, 1] = value
    return Mesh(positions, mesh.triangles, mesh.normals, mesh.uvs, finite=False)


@pytest.mark.parametrize("ext", [".obj", ".stl", ".ply", ".off", ".usda", ".usdc", ".usdz",
                                 ".glb", ".3d"])
@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_every_writer_refuses_nan_and_infinity(tmp_path, ext, value):
    path = tmp_path / f"out{ext}"
    with pytest.raises(MeshgenError, match=r"positions\[5\]|not finite"):
        exporters.write_mesh(_broken(value), path)
    assert not path.exists()
    assert list(tmp_path.iterdir()) == []


def test_a_scene_with_a_non_finite_mesh_is_refused_by_the_usd_writer(tmp_path):
    from meshgen.scenes import Model, Scene

    scene = Scene()
    scene.root.models.append(Model(file="b.3d", mesh=_broken(np.inf)))
    with pytest.raises(MeshgenError, match=r"positions\[5\]"):
        exporters.write_scene(scene, tmp_path / "s.usda")
    assert not (tmp_path / "s.usda").exists()
