"""Hostile and malformed USD stages: one MeshgenError naming the file and the prim or place."""

from __future__ import annotations

import os
import zipfile
from pathlib import Path

import pytest
from meshgen.exporters import usd
from meshgen.exporters._usd_read import usd_message

from meshgen.errors import MeshgenError
from meshgen.shapes import box
from tests.exporters._hostile_support import refused

TRIANGLE = """#usda 1.0
(
    defaultPrim = "T"
)

def Mesh "T"
{
    int[] faceVertexCounts = [3]
    int[] faceVertexIndices = [0, 1, 2]
    point3f[] points = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
    %s
}
"""


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    inner = tmp_path / "asset"
    inner.mkdir()
    return inner


def _refused(path: Path, *expected: str) -> str:
    return str(refused(usd.read_mesh, path, *expected))


def _layer_with(folder: Path, metadata: str, body: str = "") -> Path:
    path = folder / "top.usda"
    path.write_text(f"#usda 1.0\n(\n    {metadata}\n)\n{body}\n")
    return path


def test_the_plain_triangle_reads(folder):
    path = folder / "t.usda"
    path.write_text(TRIANGLE % "")
    assert usd.read_mesh(path).triangle_count == 1


def test_a_sublayer_outside_the_folder_is_refused(folder, tmp_path):
    (tmp_path / "other.usda").write_text(TRIANGLE % "")
    path = _layer_with(folder, "subLayers = [@../other.usda@]")
    _refused(path, "layer '../other.usda' is outside the folder", "--allow-outside")


def test_an_absolute_reference_is_refused(folder, tmp_path):
    (tmp_path / "other.usda").write_text(TRIANGLE % "")
    path = _layer_with(folder, 'defaultPrim = "A"',
                       f'def "A" (references = @{tmp_path / "other.usda"}@</T>) {{}}')
    _refused(path, "outside the folder")


def test_allow_outside_follows_the_sublayer(folder, tmp_path):
    (tmp_path / "other.usda").write_text(TRIANGLE % "")
    path = _layer_with(folder, "subLayers = [@../other.usda@]")
    assert usd.read_mesh(path, allow_outside=True).triangle_count == 1


def test_a_payload_inside_the_folder_is_followed(folder):
    (folder / "inner.usda").write_text(TRIANGLE % "")
    path = _layer_with(folder, 'defaultPrim = "A"', 'def "A" (payload = @./inner.usda@</T>) {}')
    assert usd.read_mesh(path).triangle_count == 1


def test_a_reference_two_layers_down_is_checked(folder, tmp_path):
    (tmp_path / "far.usda").write_text(TRIANGLE % "")
    (folder / "mid.usda").write_text("#usda 1.0\n(\n    subLayers = [@../far.usda@]\n)\n")
    path = _layer_with(folder, "subLayers = [@./mid.usda@]")
    with pytest.raises(MeshgenError) as caught:  # the refusal names the layer that refers
        usd.read_mesh(path)
    assert str(caught.value).startswith(f"{folder / 'mid.usda'}: layer '../far.usda' is "
                                        "outside the folder")


def test_a_fifo_sublayer_is_refused_without_waiting(folder):
    os.mkfifo(folder / "pipe.usda")
    path = _layer_with(folder, "subLayers = [@./pipe.usda@]")
    _refused(path, "FIFO")


def test_non_utf8_usda_names_the_line(folder):
    path = folder / "t.usda"
    path.write_bytes((TRIANGLE % "").encode().replace(b'"T"\n{', b'"T\xa0"\n{'))
    _refused(path, f"{path}:6", "not UTF-8")


def test_st_of_strings_is_named_by_prim(folder):
    path = folder / "t.usda"
    path.write_text(TRIANGLE % 'string[] primvars:st = ["a", "b", "c"] (interpolation = "vertex")')
    _refused(path, "</T>", "primvars:st")


def test_out_of_range_st_indices_are_an_error(folder):
    path = folder / "t.usda"
    path.write_text(TRIANGLE % (
        'texCoord2f[] primvars:st = [(0, 0), (1, 0)] (interpolation = "vertex")\n'
        "    int[] primvars:st:indices = [0, 1, 7]"))
    _refused(path, "</T>", "primvars:st:indices holds 7", "2 values")


def test_in_range_st_indices_are_expanded(folder):
    path = folder / "t.usda"
    path.write_text(TRIANGLE % (
        'texCoord2f[] primvars:st = [(0, 0), (1, 0)] (interpolation = "vertex")\n'
        "    int[] primvars:st:indices = [0, 1, 1]"))
    mesh = usd.read_mesh(path)
    assert mesh.uvs is not None and mesh.uvs[:, 0].tolist() == [0.0, 1.0, 1.0]


def test_points_of_the_wrong_type_are_named_by_prim(folder):
    path = folder / "t.usda"
    path.write_text((TRIANGLE % "").replace(
        "point3f[] points = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]", 'string[] points = ["a"]'))
    _refused(path, "</T>")


def test_bit_flips_in_usdc_read_or_give_a_clean_error(folder):
    path = folder / "m.usdc"
    usd.write_mesh(box(1.0, 1.0, 1.0), path)
    data = bytearray(path.read_bytes())
    refused = 0
    for at in range(0, len(data), max(len(data) // 97, 1)):
        flipped = bytearray(data)
        flipped[at] ^= 0xFF
        path.write_bytes(bytes(flipped))
        try:
            usd.read_mesh(path)
        except MeshgenError as exc:
            assert str(path) in str(exc) and "pxrInternal" not in str(exc)
            refused += 1
    assert refused > 0
    path.write_bytes(bytes(data[:16]) + bytes(data[17:]))
    _refused(path, "not a readable USD file")


def test_zeroed_bytes_in_usdz_are_a_clean_error(folder):
    path = folder / "m.usdz"
    usd.write_mesh(box(1.0, 1.0, 1.0), path)
    data = bytearray(path.read_bytes())
    with zipfile.ZipFile(path) as package:
        inner = package.infolist()[0]
    start = inner.header_offset + 30 + len(inner.filename) + len(inner.extra)
    data[start:start + 64] = bytes(64)
    path.write_bytes(bytes(data))
    _refused(path)


def test_the_cpp_context_is_cut_from_messages():
    raw = ("\n\tError in 'pxrInternal_v0_26_11__pxrReserved__::UsdStage::Open' at line 1287 "
           "in file /opt/USD/pxr/usd/usd/stage.cpp : 'Failed to open layer @x.usda@'")
    assert usd_message(raw) == "Failed to open layer @x.usda@"


def test_cpp_diagnostics_do_not_reach_stderr(folder, capfd):
    path = folder / "t.usda"
    path.write_text(TRIANGLE % (
        'texCoord2f[] primvars:st = [(0, 0), (1, 0)] (interpolation = "vertex")\n'
        "    int[] primvars:st:indices = [0, 1, 7]"))
    with pytest.raises(MeshgenError):
        usd.read_mesh(path)
    assert capfd.readouterr().err == ""


def _crate_with_huge_section_count(folder: Path) -> bytes:
    path = folder / "seed.usdc"
    usd.write_mesh(box(1.0, 1.0, 1.0), path)
    data = bytearray(path.read_bytes())
    toc = int.from_bytes(data[16:24], "little")
    data[toc:toc + 8] = (117_178_119).to_bytes(8, "little")  # usd-core would take 3.7 GB
    path.unlink()
    return bytes(data)


def test_a_crate_declaring_more_sections_than_its_bytes_is_refused_first(folder):
    path = folder / "m.usdc"
    path.write_bytes(_crate_with_huge_section_count(folder))
    _refused(path, "declares 117,178,119 sections")


def test_the_crate_inside_a_usdz_is_checked_too(folder):
    path = folder / "m.usdz"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_STORED) as package:
        package.writestr("box.usdc", _crate_with_huge_section_count(folder))
    _refused(path, "crate 'box.usdc' declares 117,178,119 sections")
