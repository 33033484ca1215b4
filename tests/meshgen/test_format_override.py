"""An explicit format (--format, --to, --from) wins over the file's extension, for every
registered mesh format; pictures are `render`'s; the unwrap and repair notes read as words."""

from __future__ import annotations

import numpy as np
import pytest

from meshgen import exporters
from meshgen.cli import main
from meshgen.errors import ParameterError
from meshgen.pipeline.convert import Options, convert_file, describe_unwrap, plural
from meshgen.shapes import sphere


def _kind(data: bytes) -> str:
    """Which format the bytes are, by their own headers (whatever the file is called)."""
    if data.startswith(b"ply\n"):
        return "ply"
    if data.startswith(b"OFF"):
        return "off"
    if data.startswith(b"v ") or b"\nv " in data[:200]:
        return "obj"
    if len(data) == 84 + 50 * int.from_bytes(data[80:84], "little"):
        return "stl"
    return "other"


@pytest.mark.parametrize("name", ["obj", "ply", "off", "stl"])
def test_generate_format_beats_an_unknown_extension(tmp_path, name):
    out = tmp_path / "out.dat"
    assert main(["generate", "sphere", "1", "10", "10", str(out), "--format", name]) == 0
    assert _kind(out.read_bytes()) == name
    back = exporters.read_mesh(out, format=name)
    assert back.triangle_count == 180


def test_generate_format_beats_a_known_extension(tmp_path):
    out = tmp_path / "o3.ply"
    assert main(["sphere", "1", "10", "10", str(out), "--format", "obj"]) == 0
    assert _kind(out.read_bytes()) == "obj"


def test_convert_to_and_from_beat_the_extensions(tmp_path):
    src = tmp_path / "s.3d"
    exporters.write_mesh(sphere(1.0, 10, 10), src)
    text = tmp_path / "y.txt"
    assert main(["convert", str(src), str(text), "--to", "obj"]) == 0
    assert _kind(text.read_bytes()) == "obj"
    back = tmp_path / "x.3d"
    assert main(["convert", str(text), str(back), "--from", "obj"]) == 0
    mesh = exporters.read_mesh(back)
    assert mesh.uvs is not None and mesh.normals is not None  # OBJ kept them: read as OBJ
    ply = tmp_path / "s.ply"
    exporters.write_mesh(sphere(1.0, 10, 10), ply)
    # a PLY read as OBJ is not an OBJ: a clear error, not a quiet PLY read
    assert main(["convert", str(ply), str(tmp_path / "z.3d"), "--from", "obj"]) == 1


#: the first bytes of each kind of glTF and USD file (glTF 2.0 spec, GLB header; the USD
#: crate file's "PXR-USDC" magic; a .usdz is a zip archive; a .usda starts "#usda 1.0")
_MAGIC = {"glb": b"glTF", "gltf": b"{", "usda": b"#usda 1.0", "usdc": b"PXR-USDC",
          "usdz": b"PK\x03\x04"}


@pytest.mark.parametrize("kind", sorted(_MAGIC))
def test_convert_to_a_glTF_or_USD_kind_writes_that_kind_whatever_the_name(tmp_path, kind):
    import json

    src = tmp_path / "s.3d"
    exporters.write_mesh(sphere(1, 10, 10), src)
    out = tmp_path / "x.txt"
    out.write_text("old")
    assert main(["convert", str(src), str(out), "--to", kind]) == 0
    assert out.read_bytes().startswith(_MAGIC[kind])
    files = sorted(p.name for p in tmp_path.iterdir())
    assert files == sorted(["s.3d", "x.txt"] + (["x.bin"] if kind == "gltf" else []))
    if kind == "gltf":  # the JSON names its buffer beside it
        assert [b["uri"] for b in json.loads(out.read_text())["buffers"]] == ["x.bin"]
    # named as its kind, the file reads back as the sphere
    if kind != "gltf":
        renamed = out.rename(tmp_path / f"x.{kind}")
        assert exporters.read_mesh(renamed).triangle_count == 180


def test_an_explicit_kind_beats_another_kind_of_the_same_format(tmp_path):
    src = tmp_path / "s.3d"
    exporters.write_mesh(sphere(1, 10, 10), src)
    assert main(["convert", str(src), str(tmp_path / "a.usdc"), "--to", "usda"]) == 0
    assert (tmp_path / "a.usdc").read_bytes().startswith(b"#usda 1.0")
    # the format's own name leaves the kind to the extension
    assert main(["convert", str(src), str(tmp_path / "b.glb"), "--to", "gltf"]) == 0
    assert (tmp_path / "b.glb").read_bytes().startswith(b"glTF")


def test_an_unknown_extension_without_a_format_is_a_usage_error(tmp_path, capsys):
    assert main(["sphere", "1", "10", "10", str(tmp_path / "z.dat")]) == 2
    src = tmp_path / "s.3d"
    exporters.write_mesh(sphere(1.0, 10, 10), src)
    assert main(["convert", str(src), str(tmp_path / "z.dat")]) == 2
    assert "no format for extension '.dat'" in capsys.readouterr().err
    assert not (tmp_path / "z.dat").exists()


def test_pictures_are_refused_by_convert_and_point_at_render(tmp_path, capsys):
    src = tmp_path / "s.3d"
    exporters.write_mesh(sphere(1.0, 10, 10), src)
    assert main(["convert", str(src), str(tmp_path / "x.png")]) == 2
    assert "meshgen render" in capsys.readouterr().err
    assert not (tmp_path / "x.png").exists()
    with pytest.raises(ParameterError, match="picture"):
        convert_file(src, tmp_path / "y.dat", Options(to_format="gif"))


def test_unwrap_note_says_what_happened():
    from meshgen.ops import UnwrapResult

    result = UnwrapResult(sphere(1.0, 8, 4), True, charts=3, seam_edges=0, seam_vertices=1,
                          border_edges=12, vertices_before=40, vertices_after=30)
    text = describe_unwrap(result)
    assert "3 uv charts" in text and "0 seam edges cut" in text
    assert "12 edges in all" in text and "1 point " in text and "gets one vertex" in text
    assert "40 -> 30 vertices" in text


def test_plural():
    assert plural(1, "note") == "1 note"
    assert plural(2, "note") == "2 notes"
    assert plural(0, "hole") == "0 holes"
    assert plural(3, "vertex", "vertices") == "3 vertices"


def test_unwrap_result_counts_the_chart_borders():
    from meshgen import ops

    mesh = sphere(1.0, 12, 6)
    bare = type(mesh)(mesh.positions, mesh.triangles, mesh.normals, None)
    result = ops.unwrap(bare)
    assert result.unwrapped
    assert result.border_edges >= result.seam_edges > 0
    assert np.isfinite(result.mesh.uvs).all()
