"""glTF output checked by tools outside the project: the Khronos glTF-Validator and three.js.

Both run under node from tools/node_modules (make node_tools); a missing tool fails here.
"""

from __future__ import annotations

import meshgen.scenes.demos
import numpy as np
import pytest
from meshgen.exporters import gltf
from meshgen.scenes.keys import scene_tolerance

from tests.exporters._gltf_support import (
    node_tool,
    primitives,
    problems,
    solar_system,
    validate,
    write_textures,
)

TIMES = (1.234, 7.5)


@pytest.fixture(scope="module")
def solar(tmp_path_factory):
    folder = tmp_path_factory.mktemp("solar")
    scene = solar_system(write_textures(folder / "textures"))
    glb, text = folder / "solar.glb", folder / "out" / "solar system.gltf"
    text.parent.mkdir()
    gltf.write_scene(scene, glb)
    gltf.write_scene(scene, text)
    return scene, glb, text


def test_validator_passes_every_primitive_as_glb_and_gltf(tmp_path):
    files = []
    for name, mesh in primitives().items():
        for suffix in (".glb", ".gltf"):
            path = tmp_path / f"{name}{suffix}"
            gltf.write_mesh(mesh, path)
            files.append(path)
    reports = validate(*files)
    assert set(reports) == {p.name for p in files}
    for name, report in reports.items():
        assert problems(report) == [], name
        assert report["errors"] == 0 and report["warnings"] == 0, name
        # the validator read the whole mesh (a .gltf's .bin included)
        stem = name.rsplit(".", 1)[0]
        assert report["info"]["totalTriangleCount"] == primitives()[stem].triangle_count


def test_validator_passes_a_mesh_with_uint32_indices(tmp_path):
    from meshgen.shapes import sphere

    mesh = sphere(1.0, 300, 250)
    assert mesh.vertex_count > 65535
    path = tmp_path / "big.glb"
    gltf.write_mesh(mesh, path)
    report = validate(path)["big.glb"]
    assert problems(report) == []
    assert report["info"]["totalVertexCount"] == mesh.vertex_count


def test_validator_passes_the_solar_system(solar):
    _, glb, text = solar
    reports = validate(glb, text)
    for name, report in reports.items():
        assert problems(report) == [], name
        assert report["errors"] == 0 and report["warnings"] == 0, name
        info = report["info"]
        assert info["animationCount"] == 1
        assert info["hasTextures"] is True
        # the textures of the .gltf were found beside it and checked too
        uris = {r.get("uri") for r in info["resources"] if r.get("uri")}
        if name.endswith(".gltf"):
            assert uris == {"solar%20system.bin", "earth.png", "mars.jpg", "sun.png"}


def test_validator_reports_a_broken_file(tmp_path):
    """The validator is really looking: a wrong accessor bound is an error."""
    from meshgen.shapes import box

    path = tmp_path / "box.gltf"
    gltf.write_mesh(box(1.0), path)
    text = path.read_text().replace('"max": [\n    0.5,', '"max": [\n    0.25,', 1)
    assert text != path.read_text()
    path.write_text(text)
    report = validate(path)["box.gltf"]
    assert report["errors"] >= 1
    assert "ACCESSOR_MAX_MISMATCH" in {m["code"] for m in report["messages"]}


def _probe(glb, names):
    return node_tool(
        "three_probe.mjs", str(glb), "--at", ",".join(map(str, TIMES)), "--nodes", ",".join(names)
    )


def test_three_loads_the_solar_system_as_meshgen_evaluates_it(solar):
    scene, glb, _ = solar
    watched = ["earth", "moon", "mars", "comet", "probe"]
    report = _probe(glb, watched)
    names = {node.name for node in scene.nodes()}
    assert names <= set(report["names"])
    assert sorted(report["meshes"]) == sorted(n.name for n in scene.nodes() if n.models)
    assert [c["duration"] for c in report["clips"]] == [pytest.approx(scene.loop_duration())]
    assert scene.loop_duration() == 10.0
    # lights: kinds as three.js built them; the camera's vertical fov in degrees
    assert sorted(light["type"] for light in report["lights"]) == [
        "DirectionalLight", "PointLight", "SpotLight"
    ]
    assert report["cameras"][0]["fov"] == pytest.approx(scene.camera.fov)
    assert {t[0] for t in report["textures"]} == {"earth", "mars", "sun"}
    for t in TIMES:
        for name in watched:
            expected = scene.world_matrix_of(scene.find(name), t)[:3, 3]
            got = np.array(report["positions"][str(t)][name])
            # 1e-4 relative to the distance from the origin
            assert np.linalg.norm(got - expected) <= 1e-4 * np.linalg.norm(expected), (name, t)


@pytest.fixture(scope="module")
def demos(tmp_path_factory):
    folder = tmp_path_factory.mktemp("demos")
    loaded, files = {}, []
    for name in meshgen.scenes.demos.names():
        loaded[name] = meshgen.scenes.demos.load(name)
        for suffix in (".glb", ".gltf"):
            files.append(folder / f"{name}{suffix}")
            gltf.write_scene(loaded[name], files[-1])
    return loaded, files


def test_validator_passes_every_demo_scene(demos):
    loaded, files = demos
    assert "solar_system" in loaded and len(files) == 2 * len(loaded)
    reports = validate(*files)
    for name, report in reports.items():
        assert problems(report) == [], name
        assert report["errors"] == 0 and report["warnings"] == 0, name
        # the validator counts each glTF mesh once: between every distinct Mesh once and
        # every model's triangles (shared meshes with different materials are two meshes)
        demo = loaded[name.rsplit(".", 1)[0]]
        drawn = sum(model.mesh.triangle_count for _, model in demo.models())
        distinct = sum(mesh.triangle_count for mesh in demo.meshes())
        assert distinct <= report["info"]["totalTriangleCount"] <= drawn, name
        if len(demo.models()) == 1:
            assert report["info"]["totalTriangleCount"] == drawn, name
    assert reports["solar_system.glb"]["info"]["animationCount"] == 1


def test_three_loads_the_demo_solar_system_as_meshgen_evaluates_it(demos):
    loaded, files = demos
    scene = loaded["solar_system"]
    glb = next(f for f in files if f.name == "solar_system.glb")
    watched = ["Earth", "Moon", "Jupiter", "Comet"]  # planets, a moon, the aligned comet
    report = _probe(glb, watched)
    assert {node.name for node in scene.nodes()} <= set(report["names"])
    assert [c["duration"] for c in report["clips"]] == [pytest.approx(scene.loop_duration())]
    assert scene.loop_duration() == 240.0
    # sampled keys (the default): within the tolerance, 1e-4 of the scene's diagonal
    tolerance = scene_tolerance(scene)
    for t in TIMES:
        for name in watched:
            expected = scene.world_matrix_of(scene.find(name), t)[:3, 3]
            got = np.array(report["positions"][str(t)][name])
            assert np.linalg.norm(got - expected) <= tolerance, (name, t)
