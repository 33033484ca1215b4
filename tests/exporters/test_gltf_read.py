"""Reading glTF files made by other tools (trimesh, hand-built with pygltflib) into one Mesh."""

from __future__ import annotations

import base64
import json
import struct

import numpy as np
import pygltflib as g
import pytest
import trimesh
from meshgen.exporters import gltf

from meshgen.cli import main
from meshgen.errors import MeshgenError
from meshgen.shapes import box, sphere, torus


def _canonical(corners: np.ndarray) -> np.ndarray:
    """(M, 3, 3) triangle corners, each turned to start at its smallest corner, rows sorted.

    Turning keeps the cyclic order, so two sets compare equal only with the same winding.
    """
    corners = np.round(corners, 5)
    out = []
    for tri in corners:
        keys = [tuple(c) for c in tri]
        k = keys.index(min(keys))
        out.append(np.roll(tri, -k, axis=0).reshape(-1))
    out = np.array(out)
    return out[np.lexsort(out.T[::-1])]


def test_a_trimesh_scene_reads_as_its_instances_in_world_space(tmp_path):
    cube = trimesh.creation.box(extents=(1.0, 2.0, 3.0))
    turned = trimesh.transformations.rotation_matrix(0.7, [1, 1, 0])
    turned[:3, 3] = [4, 0, -1]
    mirrored = np.diag([-1.0, 1.0, 1.0, 1.0])
    mirrored[:3, 3] = [0, 5, 0]
    scene = trimesh.Scene()
    scene.add_geometry(cube, node_name="a", transform=turned)
    scene.add_geometry(cube, node_name="b", transform=mirrored)
    path = tmp_path / "trimesh.glb"
    path.write_bytes(trimesh.exchange.gltf.export_glb(scene, include_normals=True))

    mesh = gltf.read_mesh(path)
    expected = []
    for matrix in (turned, mirrored):
        world = cube.vertices @ matrix[:3, :3].T + matrix[:3, 3]
        faces = cube.faces if np.linalg.det(matrix[:3, :3]) > 0 else cube.faces[:, ::-1]
        expected.append(world[faces])
    got = mesh.positions.astype(np.float64)[mesh.triangles]
    np.testing.assert_array_equal(_canonical(got), _canonical(np.concatenate(expected)))
    # still facing out after the mirror: twice the box's volume, positive
    assert mesh.signed_volume() == pytest.approx(2 * 6.0, rel=1e-5)
    assert mesh.normals is not None
    faces = mesh.face_normals()
    corner_normals = mesh.normals[mesh.triangles].mean(axis=1)
    assert (np.einsum("ij,ij->i", faces, corner_normals) > 0).all()


def _glb(document: dict, blob: bytes) -> bytes:
    text = json.dumps(document).encode()
    text += b" " * (-len(text) % 4)
    blob += b"\0" * (-len(blob) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob),
                                                                          0x004E4942) + blob
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


def test_strips_fans_strides_normalized_uvs_and_data_uris(tmp_path):
    """A hand-made file using what meshgen's writer does not: the reader follows the spec."""
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], np.float32)
    uv16 = np.array([[0, 0], [65535, 0], [0, 65535], [65535, 65535]], np.uint16)
    # interleaved: 12 bytes of position + 4 of uv per vertex, stride 16
    interleaved = b"".join(p.tobytes() + u.tobytes() for p, u in zip(positions, uv16))
    fan_indices = np.array([0, 1, 3, 2], np.uint8).tobytes()
    blob = interleaved + fan_indices
    document = {
        "asset": {"version": "2.0", "generator": "hand"},
        "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64,"
                     + base64.b64encode(blob).decode()}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 64, "byteStride": 16},
            {"buffer": 0, "byteOffset": 64, "byteLength": 4},
        ],
        "accessors": [
            {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 0, "byteOffset": 12, "componentType": 5123, "normalized": True,
             "count": 4, "type": "VEC2"},
            {"bufferView": 1, "componentType": 5121, "count": 4, "type": "SCALAR"},
        ],
        "meshes": [{"primitives": [
            {"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "mode": 5},
            {"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "mode": 6},
        ]}],
        "nodes": [{"mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 0, 0, 1]}],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    }
    path = tmp_path / "hand.gltf"
    path.write_text(json.dumps(document))
    mesh = gltf.read_mesh(path)
    # glTF 2.0 3.7.2.1: strip triangle i is {v_i, v_(i+1+i%2), v_(i+2-i%2)}: (0 1 2), (1 3 2);
    # fan triangle i is {v_(i+1), v_(i+2), v_0}: (1 3 0), (3 2 0); the second part starts at 4
    np.testing.assert_array_equal(mesh.triangles, [[0, 1, 2], [1, 3, 2], [5, 7, 4], [7, 6, 4]])
    np.testing.assert_array_equal(mesh.positions, np.tile(positions + [10, 0, 0], (2, 1)))
    # upper-left origin back to lower-left: v = 1 - v'
    np.testing.assert_array_equal(mesh.uvs, np.tile([[0, 1], [1, 1], [0, 0], [1, 0]], (2, 1)))
    assert mesh.normals is None
    # every triangle faces +Z, as a strip and a fan drawn counter-clockwise should
    assert (mesh.face_normals()[:, 2] > 0).all()
    # the same file as .glb with the buffer in the binary chunk
    del document["buffers"][0]["uri"]
    (tmp_path / "hand.glb").write_bytes(_glb(document, blob))
    assert gltf.read_mesh(tmp_path / "hand.glb") == mesh


def test_sparse_accessors_and_trs_nodes(tmp_path):
    """pygltflib builds the document; a sparse accessor moves one vertex of a triangle."""
    base = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
    sparse_index = np.array([2], np.uint16).tobytes() + b"\0\0"
    sparse_value = np.array([[0, 2, 0]], np.float32).tobytes()
    blob = base.tobytes() + sparse_index + sparse_value
    doc = g.GLTF2(
        asset=g.Asset(version="2.0"),
        buffers=[g.Buffer(byteLength=len(blob))],
        bufferViews=[g.BufferView(buffer=0, byteOffset=0, byteLength=36),
                     g.BufferView(buffer=0, byteOffset=36, byteLength=2),
                     g.BufferView(buffer=0, byteOffset=40, byteLength=12)],
        accessors=[g.Accessor(bufferView=0, componentType=g.FLOAT, count=3, type=g.VEC3,
                              sparse=g.Sparse(count=1,
                                              indices=g.AccessorSparseIndices(bufferView=1,
                                                                              componentType=5123),
                                              values=g.AccessorSparseValues(bufferView=2)))],
        meshes=[g.Mesh(primitives=[g.Primitive(attributes=g.Attributes(POSITION=0))])],
        nodes=[g.Node(children=[1], translation=[0, 0, 5]),
               g.Node(mesh=0, rotation=[0, 0, 0.7071067811865476, 0.7071067811865476],
                      scale=[2, 2, 2])],
        scenes=[g.Scene(nodes=[0])],
        scene=0,
    )
    doc.set_binary_blob(blob)
    path = tmp_path / "sparse.glb"
    doc.save_binary(str(path))
    mesh = gltf.read_mesh(path)
    # scale 2, quarter turn about Z (x -> y, y -> -x), then up 5 in z
    expected = np.array([[0, 0, 5], [0, 2, 5], [-4, 0, 5]])
    np.testing.assert_allclose(mesh.positions, expected, atol=1e-6)


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"solid cube\nendsolid\n", "not a .glb and not glTF JSON"),
        (b"glTF\x02\x00\x00\x00\xff\x00\x00\x00", "truncated"),
        (json.dumps({"asset": {"version": "1.0"}}).encode(), "only glTF 2"),
        (json.dumps({"asset": {"version": "2.0"},
                     "extensionsRequired": ["EXT_mesh_gpu_instancing"]}).encode(),
         "requires the extension EXT_mesh_gpu_instancing"),
        (json.dumps({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 8,
                     "uri": "gone.bin"}], "bufferViews": [{"buffer": 0, "byteLength": 8}],
                     "accessors": [{"bufferView": 0, "componentType": 5126, "count": 1,
                                    "type": "VEC2"}],
                     "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}]}).encode(),
         "gone.bin"),
        (json.dumps({"asset": {"version": "2.0"}, "meshes": [{"primitives": [
            {"attributes": {"POSITION": 3}, "mode": 4}]}]}).encode(), r"accessors\[3\]"),
        (json.dumps({"asset": {"version": "2.0"}, "meshes": [{"primitives": [
            {"attributes": {"POSITION": 0}, "mode": 0}]}]}).encode(), "points"),
        (json.dumps({"asset": {"version": "2.0"}, "nodes": [{}]}).encode(), "no triangles"),
    ],
)
def test_broken_files_get_one_clear_error(tmp_path, content, message):
    path = tmp_path / "bad.gltf"
    path.write_bytes(content)
    with pytest.raises(MeshgenError, match=message) as caught:
        gltf.read_mesh(path)
    assert str(path) in str(caught.value)


def test_convert_between_gltf_and_other_mesh_formats(tmp_path, capsys):
    ring = torus(1.0, 0.25, 16, 8)
    gltf.write_mesh(ring, tmp_path / "ring.glb")
    assert main(["convert", str(tmp_path / "ring.glb"), str(tmp_path / "ring.ply")]) == 0
    assert main(["convert", str(tmp_path / "ring.ply"), str(tmp_path / "ring.gltf")]) == 0
    assert (tmp_path / "ring.bin").is_file()
    back = gltf.read_mesh(tmp_path / "ring.gltf")
    assert np.array_equal(back.positions, ring.positions)  # binary PLY is float32 exact
    assert np.array_equal(back.triangles, ring.triangles)
    assert np.array_equal(back.normals, ring.normals)


def test_convert_reports_a_broken_glb_in_one_line(tmp_path, capsys):
    (tmp_path / "bad.glb").write_bytes(b"glTF\x02\x00\x00\x00\x10\x00\x00\x00garbage!")
    assert main(["convert", str(tmp_path / "bad.glb"), str(tmp_path / "out.ply")]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "bad.glb" in err and "Traceback" not in err
    assert not (tmp_path / "out.ply").exists()


def test_our_own_scene_reads_back_as_the_scene_at_time_zero(tmp_path):
    from meshgen.scenes import Model, Node, Rotate, Scale, Scene, Translate

    cube = box(1.0)
    node = Node("a", transforms=[Translate((1, 2, 3)), Rotate(90, (0, 1, 0)), Scale((1, 2, 1))],
                models=[Model("box.3d", cube)])
    gltf.write_scene(Scene(root=Node("scene", children=[node])), tmp_path / "s.glb")
    mesh = gltf.read_mesh(tmp_path / "s.glb")
    expected = cube.transformed(node.local_matrix())
    np.testing.assert_allclose(mesh.positions, expected.positions, atol=1e-6)
    np.testing.assert_allclose(mesh.normals, expected.normals, atol=1e-6)
    np.testing.assert_array_equal(mesh.triangles, expected.triangles)


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_3d_to_gltf_to_3d_gives_the_identical_arrays(tmp_path, suffix):
    from meshgen import exporters
    from tests.exporters._gltf_support import primitives

    for name, mesh in {**primitives(), "odd_uvs": sphere(1.0, 10, 7)}.items():
        source = tmp_path / f"{name}.3d"
        exporters.write_mesh(mesh, source)
        first = exporters.read_mesh(source)
        middle, back = tmp_path / f"{name}{suffix}", tmp_path / f"{name}_back.3d"
        assert main(["convert", str(source), str(middle)]) == 0
        assert main(["convert", str(middle), str(back)]) == 0
        again = exporters.read_mesh(back)
        for field in ("positions", "normals", "uvs", "triangles"):
            a, b = getattr(first, field), getattr(again, field)
            assert a.dtype == b.dtype and np.array_equal(a, b), (name, field)
        assert back.read_bytes() == source.read_bytes()


def test_convert_a_scene_xml_to_glb_and_gltf(tmp_path, capsys):
    from meshgen.scenes import read_scene

    from meshgen import exporters

    ball = sphere(1.0, 12, 8)
    exporters.write_mesh(ball, tmp_path / "sphere.3d")
    from PIL import Image

    Image.new("RGB", (4, 4), (0, 0, 255)).save(tmp_path / "earth.png")
    (tmp_path / "scene.xml").write_text(
        "<scene>\n"
        "  <group> <!-- Earth -->\n"
        '    <rotate time="4" axisY="1"/>\n'
        '    <translate X="3"/>\n'
        '    <models><model file="sphere.3d" texture="earth.png"/></models>\n'
        "  </group>\n"
        "</scene>\n"
    )
    out = tmp_path / "out"
    out.mkdir()
    for name in ("solar.glb", "solar.gltf"):
        assert main(["convert", str(tmp_path / "scene.xml"), str(out / name)]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["earth.png", "solar.bin", "solar.glb",
                                                     "solar.gltf"]
    scene = read_scene(tmp_path / "scene.xml", mesh_loader=exporters.read_mesh)
    for name in ("solar.glb", "solar.gltf"):
        doc = json.loads((out / name).read_text()) if name.endswith("gltf") else None
        if doc is not None:
            assert [n["name"] for n in doc["nodes"]] == ["Earth_spin0", "Earth"]
            assert doc["animations"][0]["channels"][0]["target"]["path"] == "rotation"
        # read back as one mesh: the scene at t = 0
        mesh = gltf.read_mesh(out / name)
        expected = ball.transformed(scene.world_matrix_of(scene.find("Earth"), 0.0))
        np.testing.assert_allclose(mesh.positions, expected.positions, atol=1e-6)


def test_a_flattening_node_scale_reads_with_normals_turned_to_the_flat_side(tmp_path):
    """A singular node matrix (scale 0 in y) used to fail; it flattens, as in USD."""
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 1]], np.float32)
    normals = np.array([[0, 0.6, 0.8], [0, -0.6, 0.8], [1, 0, 0]], np.float32)
    blob = positions.tobytes() + normals.tobytes()
    doc = g.GLTF2(
        asset=g.Asset(version="2.0"),
        buffers=[g.Buffer(byteLength=len(blob))],
        bufferViews=[g.BufferView(buffer=0, byteOffset=0, byteLength=36),
                     g.BufferView(buffer=0, byteOffset=36, byteLength=36)],
        accessors=[g.Accessor(bufferView=0, componentType=g.FLOAT, count=3, type=g.VEC3),
                   g.Accessor(bufferView=1, componentType=g.FLOAT, count=3, type=g.VEC3)],
        meshes=[g.Mesh(primitives=[g.Primitive(attributes=g.Attributes(POSITION=0, NORMAL=1))])],
        nodes=[g.Node(mesh=0, scale=[1, 0, 1])],
        scenes=[g.Scene(nodes=[0])],
        scene=0,
    )
    doc.set_binary_blob(blob)
    path = tmp_path / "flat.glb"
    doc.save_binary(str(path))
    mesh = gltf.read_mesh(path)
    np.testing.assert_array_equal(mesh.positions[:, 1], [0, 0, 0])
    # the cofactor of diag(1, 0, 1) is diag(0, 1, 0): a normal with a y part goes to +-y,
    # one without goes to zero
    np.testing.assert_allclose(mesh.normals, [[0, 1, 0], [0, -1, 0], [0, 0, 0]], atol=1e-7)
