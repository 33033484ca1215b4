"""Compressed glTF: meshgen's Draco output (validator, three.js's Draco decoder, read back),
files made from meshgen's meshes by glTF-Transform's CLI (Draco, quantized), texture
transforms, the quantization type table, and hostile Draco data.

"Within the quantization error" is judged against the original mesh: every read-back
vertex is matched to the original vertex nearest in position, normal and uv together,
and each attribute must be within its grid step; the triangles, mapped through that
match, must be the original ones.
"""

from __future__ import annotations

import json
import math
import shutil
import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest
from meshgen.exporters import gltf
from meshgen.exporters.gltf import DracoOptions
from PIL import Image
from scipy.spatial import cKDTree

from meshgen import exporters
from meshgen.bezier import teapot
from meshgen.cli import main
from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh
from meshgen.shapes import plane, sphere
from tests.exporters._gltf_support import TOOLS, node_tool, problems, solar_system, validate
from tests.exporters._gltf_support import write_textures as make_textures
from tests.exporters._hostile_support import refused

GLTF_TRANSFORM = TOOLS / "node_modules" / ".bin" / "gltf-transform"


def steps(mesh: Mesh, position_bits: int, uv_bits: int) -> tuple[float, float]:
    """The grid steps of positions (the bounding box's longest side) and of uvs (their
    largest range) for the given bits: a quantized value is within one step."""
    side = float(np.ptp(mesh.positions, axis=0).max())
    span = float(np.ptp(mesh.uvs, axis=0).max())
    return side / ((1 << position_bits) - 1), span / ((1 << uv_bits) - 1)


def assert_within_quantization(original: Mesh, back: Mesh, position_bits: int,
                               normal_bits: int, uv_bits: int) -> None:
    """`back` is `original` quantized with these bits: same triangles, each vertex within
    a step in position and uv, and its normal within the octahedral grid's angle."""
    assert back.triangle_count == original.triangle_count
    position_step, uv_step = steps(original, position_bits, uv_bits)
    # octahedral normals on a (2^bits - 1) grid over [-1, 1]: the map stretches a grid
    # step by at most about pi/2 in angle, so 2 * pi / (2^bits - 1) bounds the error
    angle = 2 * math.pi / ((1 << normal_bits) - 1)

    def features(mesh: Mesh) -> np.ndarray:
        return np.hstack([mesh.positions / position_step, mesh.uvs / uv_step,
                          mesh.normals / angle]).astype(np.float64)

    _, match = cKDTree(features(original)).query(features(back))
    assert np.abs(back.positions - original.positions[match]).max() <= position_step
    assert np.abs(back.uvs - original.uvs[match]).max() <= uv_step
    cos = np.einsum("ij,ij->i", back.normals, original.normals[match])
    assert np.arccos(np.clip(cos, -1, 1)).max() <= angle

    def triangle_set(triangles: np.ndarray) -> set:
        rolled = [np.roll(t, -int(np.argmin(t))) for t in triangles]
        return {tuple(int(i) for i in t) for t in rolled}

    assert triangle_set(match[back.triangles]) == triangle_set(original.triangles)


def glb_json(path: Path) -> dict:
    data = path.read_bytes()
    (length,) = struct.unpack_from("<I", data, 12)
    return json.loads(data[20:20 + length])


@pytest.fixture(scope="module")
def teapot_mesh() -> Mesh:
    return teapot(6)


# -- meshgen's own Draco output -------------------------------------------------------------


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_meshgen_reads_its_draco_files_within_the_quantization(tmp_path, teapot_mesh, suffix):
    path = tmp_path / f"teapot{suffix}"
    gltf.write_mesh(teapot_mesh, path, draco=True)
    back = gltf.read_mesh(path)
    defaults = DracoOptions()
    assert_within_quantization(teapot_mesh, back, defaults.position_bits, defaults.normal_bits,
                               defaults.uv_bits)
    assert not np.array_equal(back.positions, teapot_mesh.positions[:back.vertex_count])


def test_fewer_bits_give_a_smaller_file_and_a_coarser_mesh(tmp_path, teapot_mesh):
    fine, coarse = tmp_path / "fine.glb", tmp_path / "coarse.glb"
    gltf.write_mesh(teapot_mesh, fine, draco=DracoOptions(16, 12, 14))
    gltf.write_mesh(teapot_mesh, coarse, draco=DracoOptions(8, 6, 8))
    plain = tmp_path / "plain.glb"
    gltf.write_mesh(teapot_mesh, plain)
    assert coarse.stat().st_size < fine.stat().st_size < plain.stat().st_size
    assert_within_quantization(teapot_mesh, gltf.read_mesh(coarse), 8, 6, 8)
    # 8 bits are visibly coarse: some vertex is moved by more than the 16-bit step
    fine_step, _ = steps(teapot_mesh, 16, 14)
    coarse_back = gltf.read_mesh(coarse)
    _, match = cKDTree(teapot_mesh.positions).query(coarse_back.positions)
    assert np.abs(coarse_back.positions - teapot_mesh.positions[match]).max() > 4 * fine_step


@pytest.fixture(scope="module")
def draco_scene(tmp_path_factory) -> tuple[Path, Path]:
    """The solar system (textures, shared meshes, animation) as a Draco .glb and .gltf."""
    folder = tmp_path_factory.mktemp("draco_scene")
    scene = solar_system(make_textures(folder / "textures"))
    glb, text = folder / "solar.glb", folder / "solar.gltf"
    gltf.write_scene(scene, glb, draco=True)
    gltf.write_scene(scene, text, draco=DracoOptions(position_bits=12))
    return glb, text


def test_draco_scenes_pass_the_khronos_validator(draco_scene):
    reports = validate(*draco_scene)
    for path in draco_scene:
        report = reports[path.name]
        assert report["errors"] == 0 and report["warnings"] == 0, problems(report)
        document = glb_json(path) if path.suffix == ".glb" else json.loads(path.read_text())
        assert document["extensionsRequired"] == ["KHR_draco_mesh_compression"]
        # one Draco bufferView per distinct mesh (sphere, ring, box, cone): the sphere that
        # four bodies share is compressed once
        views = {p["extensions"]["KHR_draco_mesh_compression"]["bufferView"]
                 for m in document["meshes"] for p in m["primitives"]}
        assert len(views) == 4
        assert all("bufferView" not in a for a in document["accessors"][:4])


def test_three_js_loads_meshgen_draco_with_its_draco_decoder(draco_scene):
    glb, _ = draco_scene
    report = node_tool("three_probe.mjs", str(glb), "--draco")
    document = glb_json(glb)
    earth = report["geometry"]["earth"]
    sphere_accessors = document["meshes"][document["nodes"][
        next(i for i, n in enumerate(document["nodes"]) if n.get("name") == "earth")
    ]["mesh"]]["primitives"][0]["attributes"]
    assert earth["vertices"] == document["accessors"][sphere_accessors["POSITION"]]["count"]
    assert earth["attributes"] == ["normal", "position", "uv"]
    original = sphere(1.0, 24, 12)
    assert earth["indices"] == 3 * original.triangle_count
    # the decoded first vertex is on the unit sphere, within the 14-bit step
    assert abs(np.linalg.norm(earth["first"]) - 1.0) <= 2 / ((1 << 14) - 1) * math.sqrt(3)


def test_three_js_without_a_draco_decoder_cannot_load_it(draco_scene):
    glb, _ = draco_scene
    done = subprocess.run(["node", str(TOOLS / "three_probe.mjs"), str(glb)],
                          capture_output=True, text=True, timeout=120, cwd=TOOLS)
    assert done.returncode != 0 and "DRACOLoader" in done.stderr


def test_convert_draco_on_the_command_line(tmp_path, teapot_mesh, capsys):
    source = tmp_path / "teapot.glb"
    gltf.write_mesh(teapot_mesh, source)
    out = tmp_path / "small.glb"
    assert main(["convert", str(source), str(out), "--draco", "--draco-position-bits", "11",
                 "--draco-normal-bits", "8", "--draco-uv-bits", "10"]) == 0
    assert "KHR_draco_mesh_compression" in glb_json(out)["extensionsRequired"]
    assert_within_quantization(teapot_mesh, gltf.read_mesh(out), 11, 8, 10)
    # and a Draco file converts on to another format
    obj = tmp_path / "teapot.obj"
    assert main(["convert", str(out), str(obj)]) == 0
    assert exporters.read_mesh(obj).triangle_count == teapot_mesh.triangle_count


def test_convert_a_scene_with_draco(tmp_path, capsys):
    from meshgen.scenes import demos

    plain, small = tmp_path / "plain.glb", tmp_path / "small.glb"
    source = str(demos.path("solar_system"))
    assert main(["convert", source, str(plain), "--generate-missing"]) == 0
    assert main(["convert", source, str(small), "--draco", "--generate-missing"]) == 0
    document = glb_json(small)
    assert all("KHR_draco_mesh_compression" in p["extensions"]
               for m in document["meshes"] for p in m["primitives"])
    assert len(document["animations"]) == 1  # the rest of the scene is as it was
    assert small.stat().st_size < plain.stat().st_size
    assert gltf.read_mesh(small).triangle_count == gltf.read_mesh(plain).triangle_count


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--draco"], "--draco compresses glTF (.glb, .gltf) outputs, not OBJ"),
        (["--draco-uv-bits", "9"], "--draco-uv-bits needs --draco"),
        (["--draco", "--draco-position-bits", "0"], "--draco-position-bits must be an integer"),
    ],
)
def test_draco_usage_errors(tmp_path, teapot_mesh, capsys, args, message):
    source = tmp_path / "teapot.glb"
    gltf.write_mesh(teapot_mesh, source)
    target = tmp_path / ("out.obj" if args == ["--draco"] else "out.glb")
    assert main(["convert", str(source), str(target), *args]) == 2
    assert message in capsys.readouterr().err
    assert not target.exists()


def test_the_help_gives_the_default_bits(capsys):
    with pytest.raises(SystemExit):
        main(["convert", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    defaults = DracoOptions()
    assert f"position coordinate (1 to 30, default {defaults.position_bits})" in text
    assert f"(octahedral) (1 to 30, default {defaults.normal_bits})" in text
    assert f"texture coordinate (1 to 30, default {defaults.uv_bits})" in text


# -- glTF-Transform as an independent producer ----------------------------------------------


@pytest.fixture(scope="module")
def transformed(tmp_path_factory, teapot_mesh) -> dict[str, Path]:
    """meshgen's teapot .glb, compressed by glTF-Transform's CLI with explicit bits."""
    assert GLTF_TRANSFORM.exists(), "glTF-Transform is missing: run `make node_tools`"
    folder = tmp_path_factory.mktemp("transformed")
    source = folder / "teapot.glb"
    gltf.write_mesh(teapot_mesh, source)
    out = {}
    for command, bits in (("draco", ("13", "9", "11")), ("quantize", ("14", "10", "12")),
                          ("meshopt", ("14", "10", "12"))):
        target = folder / f"{command}.glb"
        done = subprocess.run(
            [shutil.which("node") or "node", str(GLTF_TRANSFORM), command, str(source),
             str(target), "--quantize-position", bits[0], "--quantize-normal", bits[1],
             "--quantize-texcoord", bits[2]],
            capture_output=True, text=True, timeout=300, cwd=folder)
        assert done.returncode == 0, done.stderr
        out[command] = target
    return out


def test_glTF_Transform_draco_reads_back_within_its_bits(transformed, teapot_mesh):
    path = transformed["draco"]
    assert "KHR_draco_mesh_compression" in glb_json(path)["extensionsRequired"]
    assert_within_quantization(teapot_mesh, gltf.read_mesh(path), 13, 9, 11)


def test_glTF_Transform_quantize_reads_back_within_its_bits(transformed, teapot_mesh):
    path = transformed["quantize"]
    document = glb_json(path)
    assert "KHR_mesh_quantization" in document["extensionsRequired"]
    kinds = {a["componentType"] for a in document["accessors"]}
    assert 5126 not in kinds or len(kinds) > 1  # integer attributes, not floats only
    # glTF-Transform dequantizes positions with the node's scale and translation
    assert "scale" in document["nodes"][0]
    assert_within_quantization(teapot_mesh, gltf.read_mesh(path), 14, 10, 12)


def test_meshopt_is_refused_by_name_and_pointer(transformed):
    path = transformed["meshopt"]
    required = glb_json(path)["extensionsRequired"]
    k = required.index("EXT_meshopt_compression")
    refused(gltf.read_mesh, path, "EXT_meshopt_compression", f"</extensionsRequired/{k}>",
            "cannot read")


# -- KHR_texture_transform and KHR_mesh_quantization ------------------------------------------


def textured_plane(folder: Path, transform: dict) -> Path:
    """meshgen's plane as .gltf, its material given a PNG base colour texture with the
    KHR_texture_transform `transform`."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "p.gltf"
    gltf.write_mesh(plane(2.0, 2), path)
    Image.new("RGB", (4, 4), (200, 30, 30)).save(folder / "t.png")
    document = json.loads(path.read_text())
    document["images"] = [{"uri": "t.png"}]
    document["textures"] = [{"source": 0}]
    pbr = document["materials"][0].setdefault("pbrMetallicRoughness", {})
    pbr["baseColorTexture"] = {"index": 0, "extensions": {"KHR_texture_transform": transform}}
    document.setdefault("extensionsUsed", []).append("KHR_texture_transform")
    path.write_text(json.dumps(document))
    return path


def test_texture_transform_is_applied_to_the_uvs(tmp_path):
    original = plane(2.0, 2)
    path = textured_plane(tmp_path / "t", {"offset": [0.5, 0.0], "rotation": math.pi / 2,
                                           "scale": [2.0, 1.0]})
    back = gltf.read_mesh(path)
    # by hand: meshgen (a, b) is glTF (a, 1 - b); scaled (2a, 1 - b); turned by
    # [[cos, sin], [-sin, cos]] at 90 degrees: (1 - b, -2a); offset: (1.5 - b, -2a);
    # back to meshgen's lower-left v: (1.5 - b, 1 + 2a)
    a, b = original.uvs[:, 0].astype(np.float64), original.uvs[:, 1].astype(np.float64)
    expected = np.stack([1.5 - b, 1.0 + 2.0 * a], axis=1)
    np.testing.assert_allclose(back.uvs, expected, atol=1e-6)
    np.testing.assert_array_equal(back.positions, original.positions)


def test_texture_transform_on_another_uv_set_leaves_texcoord_0(tmp_path):
    path = textured_plane(tmp_path / "t", {"offset": [0.5, 0.5], "texCoord": 1})
    np.testing.assert_array_equal(gltf.read_mesh(path).uvs, plane(2.0, 2).uvs)


def test_a_bad_texture_transform_is_named(tmp_path):
    path = textured_plane(tmp_path / "t", {"scale": [1.0]})
    refused(gltf.read_mesh, path, "</materials/0/pbrMetallicRoughness/baseColorTexture/"
            "extensions/KHR_texture_transform/scale>")


def _quantized_box(folder: Path, component: int, normalized: bool, declare: bool) -> Path:
    """A one-triangle .gltf whose NORMAL is stored with `component` (and `normalized`)."""
    folder.mkdir(parents=True, exist_ok=True)
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float32)
    normals = np.array([[0, 0, 127, 0]] * 3, dtype=np.int8)  # each padded to 4 bytes
    blob = positions.tobytes() + normals.tobytes()
    document = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(blob), "uri": "q.bin"}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36,
                                                           "byteLength": 12,
                                                           "byteStride": 4}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": component, "normalized": normalized,
             "count": 3, "type": "VEC3"},
        ],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}}]}],
    }
    if declare:
        document["extensionsUsed"] = document["extensionsRequired"] = ["KHR_mesh_quantization"]
    (folder / "q.bin").write_bytes(blob)
    path = folder / "q.gltf"
    path.write_text(json.dumps(document))
    return path


def test_quantized_normals_read_as_unit_normals(tmp_path):
    mesh = gltf.read_mesh(_quantized_box(tmp_path / "q", 5120, True, declare=True))
    np.testing.assert_allclose(mesh.normals, [[0, 0, 1]] * 3, atol=1e-7)


@pytest.mark.parametrize(
    ("component", "normalized", "declare", "message"),
    [
        (5120, True, False, "NORMAL is stored as byte normalized, which needs "
                            "KHR_mesh_quantization"),
        (5120, False, True, "NORMAL cannot be stored as byte"),
        (5125, False, True, "NORMAL cannot be stored as unsigned int"),
    ],
)
def test_the_accessor_type_table_is_kept(tmp_path, component, normalized, declare, message):
    path = _quantized_box(tmp_path / "q", component, normalized, declare)
    refused(gltf.read_mesh, path, message, "</accessors/1/componentType>")


# -- hostile Draco data ------------------------------------------------------------------------


@pytest.fixture
def draco_gltf(tmp_path) -> tuple[Path, dict]:
    """A Draco-compressed sphere as d.gltf + d.bin, and its JSON."""
    path = tmp_path / "d.gltf"
    gltf.write_mesh(sphere(1.0, 8, 6), path, draco=True)
    return path, json.loads(path.read_text())


DRACO_AT = "/meshes/0/primitives/0/extensions/KHR_draco_mesh_compression"


@pytest.mark.parametrize(
    ("edit", "pieces"),
    [
        (lambda d: d["bufferViews"][0].update(byteLength=10**6),
         ("</bufferViews/0/byteLength>",)),
        (lambda d: d["bufferViews"][0].update(byteOffset=8, byteLength=40),
         (f"<{DRACO_AT}/bufferView>", "cannot be decoded")),
        (lambda d: d["accessors"][0].update(count=7),
         ("</accessors/0/count>", "decodes to")),
        (lambda d: d["accessors"][0].update(type="VEC2"), ("</accessors/0>", "accessor says")),
        (lambda d: d["accessors"][3].update(count=9), ("</accessors/3/count>", "indices")),
        (lambda d: d["meshes"][0]["primitives"][0]["extensions"][
            "KHR_draco_mesh_compression"]["attributes"].update(POSITION=77),
         (f"<{DRACO_AT}/attributes/POSITION>", "no attribute with id 77")),
        (lambda d: d["meshes"][0]["primitives"][0]["extensions"][
            "KHR_draco_mesh_compression"].update(bufferView=9),
         (f"<{DRACO_AT}/bufferView>", "bufferViews[9]")),
        (lambda d: d["meshes"][0]["primitives"][0]["extensions"].update(
            KHR_draco_mesh_compression=[1]), (f"<{DRACO_AT}>",)),
    ],
)
def test_hostile_draco_is_named_by_its_json_pointer(draco_gltf, edit, pieces):
    path, document = draco_gltf
    edit(document)
    path.write_text(json.dumps(document))
    refused(gltf.read_mesh, path, *pieces)


def test_a_draco_point_cloud_is_not_a_mesh(draco_gltf):
    import DracoPy

    path, document = draco_gltf
    cloud = DracoPy.encode(np.random.default_rng(1).random((20, 3)).astype(np.float32))
    (path.parent / "d.bin").write_bytes(cloud)
    document["buffers"][0]["byteLength"] = document["bufferViews"][0]["byteLength"] = len(cloud)
    path.write_text(json.dumps(document))
    refused(gltf.read_mesh, path, "point cloud", f"<{DRACO_AT}/bufferView>")


def test_a_failed_draco_read_leaves_the_output_alone(draco_gltf, tmp_path):
    path, document = draco_gltf
    document["accessors"][0]["count"] = 3
    path.write_text(json.dumps(document))
    target = tmp_path / "out.glb"
    target.write_bytes(b"keep")
    with pytest.raises(MeshgenError):
        exporters.read_mesh(path)
    assert main(["convert", str(path), str(target)]) == 1
    assert target.read_bytes() == b"keep"
