"""Hostile and malformed glTF files: each gives one MeshgenError naming the file and the place.

Each case is one small edit to a valid .gltf that meshgen wrote; before these checks they
ended in an internal error, read outside the file's folder, hung or exhausted memory.
"""

from __future__ import annotations

import base64
import json
import os
from pathlib import Path

import numpy as np
import pytest
from meshgen.exporters import gltf
from meshgen.exporters._gltf_read import MAX_ZERO_ELEMENTS

from meshgen import exporters
from meshgen.errors import MeshgenError
from meshgen.shapes import box
from tests.exporters._hostile_support import refused


@pytest.fixture
def valid(tmp_path: Path) -> tuple[Path, dict]:
    """A meshgen-written box as b.gltf + b.bin in its own folder, and its JSON."""
    folder = tmp_path / "asset"
    folder.mkdir()
    path = folder / "b.gltf"
    gltf.write_mesh(box(1.0, 1.0, 1.0), path)
    return path, json.loads(path.read_text())


def _refused(path: Path, doc: dict | None, *expected: str) -> MeshgenError:
    if doc is not None:
        path.write_text(json.dumps(doc))
    return refused(gltf.read_mesh, path, *expected)


def test_the_valid_file_reads(valid):
    path, _ = valid
    assert gltf.read_mesh(path).triangle_count == 12


@pytest.mark.parametrize(
    ("edit", "where"),
    [
        (lambda d: d.update(asset=[]), "</asset>"),
        (lambda d: d["accessors"][0].update(count="abc"), "</accessors/0/count>"),
        (lambda d: d["accessors"][0].update(count=-5), "</accessors/0/count>"),
        (lambda d: d["accessors"][0].update(componentType=[5126]),
         "</accessors/0/componentType>"),
        (lambda d: d.setdefault("nodes", [{}])[0].update(matrix=[1, 2, 3]), "</nodes/0/matrix>"),
        (lambda d: d.setdefault("nodes", [{}])[0].update(rotation=[0, 0, 0, 0]),
         "</nodes/0/rotation>"),
        (lambda d: d["accessors"][0].update(sparse={"count": 1}), "</accessors/0/sparse>"),
        (lambda d: d["accessors"][0].update(type="VEC7"), "</accessors/0/type>"),
        (lambda d: d["bufferViews"][0].update(byteLength=10**6), "</bufferViews/0/byteLength>"),
        (lambda d: d["buffers"][0].update(byteLength=10**6), "</buffers/0/uri>"),
        (lambda d: d["meshes"][0].update(primitives={"a": 1}), "</meshes/0/primitives>"),
        (lambda d: d["meshes"][0]["primitives"][0].update(mode="x"),
         "</meshes/0/primitives/0/mode>"),
    ],
)
def test_a_malformed_value_is_named_by_its_json_pointer(valid, edit, where):
    path, doc = valid
    edit(doc)
    _refused(path, doc, where)


def test_count_1e400_is_not_an_integer(valid):
    path, doc = valid
    text = json.dumps(doc).replace('"count": 24', '"count": 1e400', 1)
    path.write_text(text)
    _refused(path, None, "</accessors/0/count>", "integer")


def test_a_scene_whose_nodes_are_null_draws_nothing(valid):
    path, doc = valid
    doc["scenes"][0]["nodes"] = None
    _refused(path, doc, "no triangles")


def test_json_nested_200000_deep_is_a_clean_error(valid):
    path, _ = valid
    path.write_text("[" * 200_000 + "]" * 200_000)
    _refused(path, None, "nested too deeply")


def test_a_huge_accessor_without_a_buffer_view_is_refused_before_allocation(valid):
    path, doc = valid
    del doc["accessors"][0]["bufferView"]
    doc["accessors"][0]["count"] = 200_000_000
    assert 200_000_000 > MAX_ZERO_ELEMENTS
    _refused(path, doc, "</accessors/0/count>", "no bufferView", "limit")


def test_a_chain_of_100001_nodes_reads_in_linear_time(valid):
    path, doc = valid
    n = 100_001
    doc["nodes"] = [{"children": [i + 1]} for i in range(n - 1)] + [{"mesh": 0}]
    doc["scenes"] = [{"nodes": [0]}]
    path.write_text(json.dumps(doc))
    assert gltf.read_mesh(path).triangle_count == 12


def test_a_node_cycle_is_refused(valid):
    path, doc = valid
    doc["nodes"] = [{"children": [1]}, {"children": [0], "mesh": 0}]
    doc["scenes"] = [{"nodes": [0]}]
    _refused(path, doc, "reached twice")


def test_a_buffer_outside_the_folder_is_refused_without_its_content(valid, tmp_path):
    path, doc = valid
    secret = tmp_path / "secret.bin"
    secret.write_bytes(b"root:x:0:0" * 100)
    doc["buffers"][0]["uri"] = "../secret.bin"
    doc["buffers"][0]["byteLength"] = 840
    error = _refused(path, doc, "outside the folder", "'../secret.bin'", "--allow-outside")
    assert "root:x" not in str(error)


def test_allow_outside_lifts_the_folder_rule_through_the_registry(valid, tmp_path):
    path, doc = valid
    (path.parent / "b.bin").rename(tmp_path / "b.bin")
    doc["buffers"][0]["uri"] = "../b.bin"
    path.write_text(json.dumps(doc))
    with pytest.raises(MeshgenError, match="outside the folder"):
        exporters.read_mesh(path)
    assert exporters.read_mesh(path, allow_outside=True).triangle_count == 12


def test_an_absolute_buffer_path_is_refused(valid):
    path, doc = valid
    doc["buffers"][0]["uri"] = "/etc/passwd"
    _refused(path, doc, "outside the folder")


def test_a_symlink_out_of_the_folder_is_refused(valid, tmp_path):
    path, doc = valid
    (path.parent / "b.bin").rename(tmp_path / "real.bin")
    (path.parent / "b.bin").symlink_to(tmp_path / "real.bin")
    _refused(path, doc, "outside the folder")


def test_a_fifo_buffer_is_refused_without_waiting(valid):
    path, doc = valid
    os.mkfifo(path.parent / "pipe.bin")
    doc["buffers"][0]["uri"] = "pipe.bin"
    _refused(path, doc, "FIFO")


def test_dev_zero_as_a_buffer_is_refused(valid):
    path, doc = valid
    doc["buffers"][0]["uri"] = "/dev/zero"
    with pytest.raises(MeshgenError, match="device"):
        path.write_text(json.dumps(doc))
        gltf.read_mesh(path, allow_outside=True)


def test_a_data_uri_buffer_is_still_read(valid):
    path, doc = valid
    data = (path.parent / "b.bin").read_bytes()
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(
        data).decode()
    (path.parent / "b.bin").unlink()
    path.write_text(json.dumps(doc))
    assert gltf.read_mesh(path).triangle_count == 12


def _png(width: int = 4, height: int = 4) -> bytes:
    import io

    from PIL import Image

    out = io.BytesIO()
    Image.fromarray(np.full((height, width, 3), 200, np.uint8)).save(out, format="PNG")
    return out.getvalue()


def test_a_truncated_png_texture_is_an_error(valid):
    path, doc = valid
    (path.parent / "t.png").write_bytes(_png(64, 64)[:-40])
    doc["images"] = [{"uri": "t.png"}]
    _refused(path, doc, "</images/0>", "cannot be decoded")


def test_a_whole_png_texture_passes(valid):
    path, doc = valid
    (path.parent / "t.png").write_bytes(_png())
    doc["images"] = [{"uri": "t.png"}]
    path.write_text(json.dumps(doc))
    assert gltf.read_mesh(path).triangle_count == 12


def test_an_image_outside_the_folder_is_refused(valid, tmp_path):
    path, doc = valid
    (tmp_path / "t.png").write_bytes(_png())
    doc["images"] = [{"uri": "../t.png"}]
    _refused(path, doc, "image '../t.png' is outside the folder")


def test_convert_refuses_an_outside_buffer_unless_allowed(valid, tmp_path, capsys):
    from meshgen.cli import main

    path, doc = valid
    (path.parent / "b.bin").rename(tmp_path / "b.bin")
    doc["buffers"][0]["uri"] = "../b.bin"
    path.write_text(json.dumps(doc))
    out = tmp_path / "o.glb"
    assert main(["convert", str(path), str(out)]) == 1
    assert "outside the folder" in capsys.readouterr().err
    assert not out.exists()
    assert main(["convert", "--allow-outside", str(path), str(out)]) == 0
    assert gltf.read_mesh(out).triangle_count == 12


def test_every_reader_takes_allow_outside(valid):
    readers = {fmt.name: fmt.read_mesh for fmt in exporters.formats() if fmt.read_mesh}
    assert {"gltf", "3d", "obj", "stl", "ply", "off", "usd"} <= set(readers)
    path, _ = valid
    off = path.parent / "t.off"
    off.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    for name in readers:
        target = path if name == "gltf" else path.with_suffix(
            ".usda" if name == "usd" else f".{name}")
        if name not in ("gltf", "off"):
            exporters.write_mesh(box(1.0, 1.0, 1.0), target)
        if name == "off":
            target = off
        mesh = exporters.read_mesh(target, allow_outside=True)
        assert mesh.triangle_count >= 1, name
