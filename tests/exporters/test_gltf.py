"""glTF export: the document's structure and semantics, read back with pygltflib and trimesh.

Expected values come from the scene model's own evaluation (scenes/), from formulas in
docs/export.md worked out here, and from an evaluator of glTF's interpolation written below
from the glTF 2.0 specification (appendix C, interpolation) — not from the exporter.
"""

from __future__ import annotations

import io
import json
import math
import re
from pathlib import Path

import numpy as np
import pygltflib
import pytest
import trimesh
from hypothesis import given, reject, settings
from hypothesis import strategies as st
from meshgen.exporters import gltf
from meshgen.scenes import (
    Camera,
    CatmullRomPath,
    Light,
    Material,
    Model,
    Node,
    Rotate,
    Scale,
    Scene,
    Spin,
    Translate,
)
from meshgen.scenes.keys import AlignedFrames, scene_tolerance, world_matrices
from scipy.spatial.transform import Rotation

from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh
from meshgen.shapes import box, sphere
from tests.exporters._gltf_support import COMET_PATH, primitives, solar_system, write_textures

COMPONENT = {5126: np.float32, 5123: np.uint16, 5125: np.uint32}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


class Loaded:
    """A written glTF read with pygltflib; accessors decoded from the plain layout we expect."""

    def __init__(self, path: Path) -> None:
        self.doc = pygltflib.GLTF2().load(str(path))
        if path.suffix == ".glb":
            self.blob = self.doc.binary_blob()
        else:
            self.blob = (path.parent / self.doc.buffers[0].uri).read_bytes()
        self.json = json.loads(self.doc.to_json())

    def accessor(self, index: int) -> np.ndarray:
        acc = self.doc.accessors[index]
        view = self.doc.bufferViews[acc.bufferView]
        assert view.byteStride in (None, 0)
        dtype = COMPONENT[acc.componentType]
        width = WIDTH[acc.type]
        data = np.frombuffer(
            self.blob, dtype=dtype, count=acc.count * width,
            offset=view.byteOffset + (acc.byteOffset or 0),
        )
        assert data.nbytes <= view.byteLength
        return data.reshape(acc.count, width)

    def node(self, name: str) -> int:
        matches = [i for i, n in enumerate(self.doc.nodes) if n.name == name]
        assert len(matches) == 1, name
        return matches[0]

    def parents(self) -> dict[int, int]:
        return {c: i for i, n in enumerate(self.doc.nodes) for c in (n.children or [])}

    # -- glTF 2.0 interpolation, appendix C --------------------------------------------
    def sampled(self, node: int, path: str, t: float) -> np.ndarray | None:
        for anim in self.doc.animations:
            for channel in anim.channels:
                if channel.target.node == node and channel.target.path == path:
                    sampler = anim.samplers[channel.sampler]
                    times = self.accessor(sampler.input)[:, 0].astype(np.float64)
                    values = self.accessor(sampler.output).astype(np.float64)
                    return interpolate(times, values, sampler.interpolation, path, t)
        return None

    def local(self, index: int, t: float) -> np.ndarray:
        n = self.doc.nodes[index]
        assert n.matrix is None
        translation = self.sampled(index, "translation", t)
        rotation = self.sampled(index, "rotation", t)
        if translation is None:
            translation = n.translation or [0, 0, 0]
        if rotation is None:
            rotation = n.rotation or [0, 0, 0, 1]
        m = np.eye(4)
        m[:3, :3] = Rotation.from_quat(rotation).as_matrix() @ np.diag(n.scale or [1, 1, 1])
        m[:3, 3] = translation
        return m

    def world(self, index: int, t: float) -> np.ndarray:
        parents = self.parents()
        m = self.local(index, t)
        while index in parents:
            index = parents[index]
            m = self.local(index, t) @ m
        return m


def interpolate(times, values, interpolation, path, t):
    t = min(max(t, times[0]), times[-1])
    k = min(int(np.searchsorted(times, t, side="right")) - 1, len(times) - 2)
    td = times[k + 1] - times[k]
    u = (t - times[k]) / td
    if interpolation == "CUBICSPLINE":
        a, v, b = values[0::3], values[1::3], values[2::3]  # in-tangent, value, out-tangent
        return (
            (2 * u**3 - 3 * u**2 + 1) * v[k]
            + td * (u**3 - 2 * u**2 + u) * b[k]
            + (-2 * u**3 + 3 * u**2) * v[k + 1]
            + td * (u**3 - u**2) * a[k + 1]
        )
    assert interpolation == "LINEAR"
    if path != "rotation":
        return (1 - u) * values[k] + u * values[k + 1]
    q0, q1 = values[k], values[k + 1]
    dot = float(q0 @ q1)
    s = 1.0 if dot >= 0 else -1.0
    angle = math.acos(min(abs(dot), 1.0))
    if angle < 1e-12:
        return q0
    return (math.sin(angle * (1 - u)) * q0 + s * math.sin(angle * u) * q1) / math.sin(angle)


def quarter_angle(q0, q1) -> float:
    """Degrees turned between two unit quaternions the short way (what slerp does)."""
    return math.degrees(2 * math.acos(min(abs(float(np.dot(q0, q1))), 1.0)))


@pytest.fixture(scope="module")
def textures(tmp_path_factory):
    return write_textures(tmp_path_factory.mktemp("textures"))


@pytest.fixture(scope="module")
def solar(textures, tmp_path_factory):
    """The solar system keyed as cubic splines: these tests check the exact mapping (the
    sampled keys are checked by the importers, tests/exporters/test_importers.py)."""
    scene = solar_system(textures)
    path = tmp_path_factory.mktemp("solar") / "solar.glb"
    gltf.write_scene(scene, path, animation="cubic")
    return scene, Loaded(path), path


# -- meshes -------------------------------------------------------------------------------


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
@pytest.mark.parametrize("name", sorted(primitives()))
def test_mesh_attributes_are_the_mesh_with_v_flipped(tmp_path, name, suffix):
    mesh = primitives()[name]
    path = tmp_path / f"{name}{suffix}"
    gltf.write_mesh(mesh, path)
    out = Loaded(path)
    (prim,) = out.doc.meshes[0].primitives
    assert prim.mode == 4
    assert np.array_equal(out.accessor(prim.attributes.POSITION), mesh.positions)
    assert np.array_equal(out.accessor(prim.attributes.NORMAL), mesh.normals)
    uv = out.accessor(prim.attributes.TEXCOORD_0)
    assert np.array_equal(uv[:, 0], mesh.uvs[:, 0])
    assert np.array_equal(uv[:, 1], np.float32(1) - mesh.uvs[:, 1])  # upper-left origin
    assert np.array_equal(out.accessor(prim.indices).reshape(-1, 3), mesh.triangles)
    position = out.doc.accessors[prim.attributes.POSITION]
    assert position.min == mesh.positions.min(axis=0).tolist()
    assert position.max == mesh.positions.max(axis=0).tolist()
    for view in out.doc.bufferViews:
        assert view.byteOffset % 4 == 0
    targets = {out.doc.bufferViews[out.doc.accessors[i].bufferView].target
               for i in (prim.attributes.POSITION, prim.attributes.NORMAL, prim.indices)}
    assert targets == {34962, 34963}
    assert out.doc.bufferViews[out.doc.accessors[prim.indices].bufferView].target == 34963


def _mesh_with(count: int) -> Mesh:
    rng = np.random.default_rng(count)
    triangles = np.arange(count - count % 3).reshape(-1, 3)
    triangles[-1, -1] = count - 1
    return Mesh(rng.normal(size=(count, 3)), triangles)


@pytest.mark.parametrize(("count", "component"), [(65535, 5123), (65536, 5125)])
def test_index_type_is_the_smallest_that_fits(tmp_path, count, component):
    """uint16 while the largest index is below 65535 (the primitive-restart value)."""
    path = tmp_path / "m.glb"
    gltf.write_mesh(_mesh_with(count), path)
    out = Loaded(path)
    index = out.doc.meshes[0].primitives[0].indices
    assert out.doc.accessors[index].componentType == component
    assert int(out.accessor(index).max()) == count - 1


def test_uvs_that_do_not_flip_exactly_are_kept_for_meshgen(tmp_path):
    mesh = sphere(1.0, 10, 10)  # v = k / 10: 1 - (1 - v) is not always v in float32
    v = mesh.uvs[:, 1]
    assert not np.array_equal(np.float32(1) - (np.float32(1) - v), v)
    path = tmp_path / "s.glb"
    gltf.write_mesh(mesh, path)
    assert gltf.read_mesh(path) == mesh
    prim = Loaded(path).doc.meshes[0].primitives[0]
    assert np.array_equal(Loaded(path).accessor(prim.attributes._MESHGEN_V)[:, 0], v)


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_trimesh_reads_every_exported_mesh_as_it_was(tmp_path, suffix):
    from trimesh.exchange.gltf import load_glb, load_gltf

    for name, mesh in primitives().items():
        path = tmp_path / f"{name}{suffix}"
        gltf.write_mesh(mesh, path)
        with open(path, "rb") as handle:
            if suffix == ".glb":
                loaded = load_glb(handle)
            else:
                loaded = load_gltf(handle, resolver=trimesh.resolvers.FilePathResolver(path))
        (geometry,) = loaded["geometry"].values()
        # float32 exact: trimesh widens to float64, narrowing back must give the same bits
        assert np.array_equal(np.asarray(geometry["vertices"], np.float32), mesh.positions)
        assert np.array_equal(np.asarray(geometry["vertex_normals"], np.float32), mesh.normals)
        assert np.array_equal(np.asarray(geometry["faces"]), mesh.triangles)
        # trimesh flips v back itself
        uv = np.asarray(geometry["visual"].uv)
        np.testing.assert_allclose(uv, mesh.uvs, rtol=0, atol=1e-7)


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_round_trip_gives_the_identical_mesh(tmp_path, suffix):
    for name, mesh in {**primitives(), "odd_uvs": sphere(1.0, 10, 7)}.items():
        path = tmp_path / f"{name}{suffix}"
        gltf.write_mesh(mesh, path)
        back = gltf.read_mesh(path)
        assert back == mesh, name
        assert back.positions.dtype == np.float32 and back.triangles.dtype == np.uint32


# -- transforms ---------------------------------------------------------------------------

axes = st.sampled_from([(0, 1, 0), (1, 0, 0), (0, 0, 1), (1, 1, 0), (0.3, -1, 2)])
statics = st.one_of(
    st.builds(lambda v: Translate(tuple(v)), st.lists(st.floats(-5, 5), min_size=3, max_size=3)),
    st.builds(Rotate, st.floats(-180, 180), axes),
    st.builds(lambda v: Scale(tuple(v)), st.lists(
        st.sampled_from([0.5, 1.0, 2.0, -1.0, 3.0]), min_size=3, max_size=3)),
    st.builds(lambda s: Scale((s, s, s)), st.sampled_from([0.25, 2.0])),
)
animated = st.one_of(
    st.builds(Spin, st.sampled_from([1.0, 2.5, 4.0]), axes),
    st.builds(lambda T: CatmullRomPath(COMET_PATH / 10, T), st.sampled_from([2.0, 4.0])),
    # aligned paths share one period, so one sequence of evaluation times fits all of them
    # (the frame rule depends on the times it was evaluated at)
    st.builds(lambda: CatmullRomPath(COMET_PATH / 10, 4.0, align=True)),
)


@settings(max_examples=25, deadline=None)
@given(st.lists(st.one_of(statics, statics, animated), min_size=0, max_size=6),
       st.floats(0.0, 3.9), st.sampled_from(["sampled", "cubic"]))
def test_ordered_transforms_become_nodes_with_the_same_matrix(tmp_path_factory, transforms, t,
                                                              animation):
    node = Node("thing", transforms=transforms, models=[Model("box.3d", box(1.0))])
    top = Node("top", transforms=[Spin(4.0, (0, 1, 0))], children=[node])
    scene = Scene(root=Node("scene", children=[top]))
    path = tmp_path_factory.mktemp("chain") / "chain.glb"
    try:
        gltf.write_scene(scene, path, animation=animation)
    except MeshgenError as exc:
        # a chain of several aligned paths may need more keys than the cap (docs/export.md):
        # refused by design, and only that refusal is an example to set aside
        assert "the animation needs over" in exc.message, exc.message
        reject()
    out = Loaded(path)
    index = out.node("thing")
    expected = world_matrices(scene, t)[scene.nodes().index(node)]
    got = out.world(index, t)
    # every vertex within the tolerance, with glTF's interpolation (slerp, Hermite, linear)
    corners = np.array([[x, y, z, 1.0] for x in (-.5, .5) for y in (-.5, .5) for z in (-.5, .5)])
    moved = np.linalg.norm((corners @ (got - expected).T)[:, :3], axis=1).max()
    assert moved <= scene_tolerance(scene) + 2e-5
    aligned = any(isinstance(tr, CatmullRomPath) and tr.align for tr in transforms)
    if animation == "cubic" and not aligned:  # exact: spins slerped, paths as splines
        np.testing.assert_allclose(got, expected, rtol=0, atol=2e-5)
    # every glTF node of the chain has one T.R.S and at most one animated transform
    chain = [n for n in out.doc.nodes if n.name == "thing" or n.name.startswith("thing_")]
    assert len(chain) <= max(1, len(transforms))
    channels = [c for a in out.doc.animations for c in a.channels]
    per_node = {}
    for c in channels:
        per_node.setdefault(c.target.node, set()).add(c.target.path)
    for paths in per_node.values():
        assert paths in ({"rotation"}, {"translation"}, {"translation", "rotation"})
    moving = sum(isinstance(tr, (Spin, CatmullRomPath)) for tr in transforms) + 1  # + top
    assert len(per_node) == moving


def test_static_transforms_collapse_into_one_node_when_one_trs_holds_them(tmp_path):
    transforms = [Translate((1, 2, 3)), Rotate(30, (0, 1, 0)), Translate((0, 0, 4)),
                  Scale((2, 2, 2)), Rotate(45, (1, 0, 0)), Scale((1, 2, 3))]
    scene = Scene(root=Node("scene", children=[
        Node("a", transforms=transforms, models=[Model("box.3d", box(1.0))])
    ]))
    gltf.write_scene(scene, tmp_path / "a.glb")
    out = Loaded(tmp_path / "a.glb")
    assert [n.name for n in out.doc.nodes] == ["a"]
    np.testing.assert_allclose(out.world(0, 0.0), scene.root.children[0].local_matrix(),
                               atol=1e-12)


def test_a_rotation_after_a_non_uniform_scale_needs_a_second_node(tmp_path):
    """S R is a shear, which one T.R.S cannot hold (a matrix there fails the validator)."""
    a = Node("a", transforms=[Scale((1, 2, 1)), Rotate(45, (0, 0, 1))],
             models=[Model("box.3d", box(1.0))])
    gltf.write_scene(Scene(root=Node("scene", children=[a])), tmp_path / "a.glb")
    out = Loaded(tmp_path / "a.glb")
    assert len(out.doc.nodes) == 2
    assert all(n.matrix is None for n in out.doc.nodes)
    np.testing.assert_allclose(out.world(out.node("a"), 0.0), a.local_matrix(), atol=1e-12)


# -- the solar system ---------------------------------------------------------------------


def test_hierarchy_keeps_the_scene_names_and_nesting(solar):
    scene, out, _ = solar
    parents = out.parents()
    for node in scene.nodes()[1:]:
        index = out.node(node.name)
        for child in node.children:
            up = out.node(child.name)
            chain = re.compile(re.escape(child.name) + r"_(spin|path|transform)\d+")
            while chain.fullmatch(out.doc.nodes[parents[up]].name):
                up = parents[up]  # the child's own chain of transform nodes
            assert parents[up] == index
    assert out.doc.scenes[out.doc.scene].nodes[-1] == out.node("camera")


def test_shared_meshes_are_written_once(solar):
    scene, out, _ = solar
    positions = {p.attributes.POSITION for m in out.doc.meshes for p in m.primitives}
    assert len(positions) == len(scene.meshes()) == 4  # sphere, ring, box, cone
    ball = scene.find("earth").models[0].mesh
    users = [n for n, m in scene.models() if m.mesh is ball]
    assert len(users) == 4
    accessors = {out.doc.meshes[out.doc.nodes[out.node(n.name)].mesh].primitives[0]
                 .attributes.POSITION for n in users}
    assert len(accessors) == 1


def test_world_matrices_follow_the_scene_at_any_time(solar):
    scene, out, _ = solar
    for t in np.linspace(0.0, 10.0, 23):
        for node in scene.nodes()[1:]:
            if node.name == "comet":
                continue  # aligned: sampled, checked below
            expected = scene.world_matrix_of(node, float(t))
            got = out.world(out.node(node.name), float(t))
            np.testing.assert_allclose(got, expected, rtol=0, atol=1e-4, err_msg=node.name)


def test_one_animation_as_long_as_the_longest_period(solar):
    scene, out, _ = solar
    assert len(out.doc.animations) == 1
    ends = {float(out.accessor(s.input)[-1, 0]) for s in out.doc.animations[0].samplers}
    assert ends == {scene.loop_duration()} == {10.0}
    starts = {float(out.accessor(s.input)[0, 0]) for s in out.doc.animations[0].samplers}
    assert starts == {0.0}


def test_spins_are_linear_rotation_keys_a_quarter_turn_apart(solar):
    scene, out, _ = solar
    index = out.node("earth_orbit_spin0")
    (channel,) = [c for c in out.doc.animations[0].channels if c.target.node == index]
    sampler = out.doc.animations[0].samplers[channel.sampler]
    assert channel.target.path == "rotation" and sampler.interpolation == "LINEAR"
    times = out.accessor(sampler.input)[:, 0]
    quats = out.accessor(sampler.output).astype(np.float64)
    # period 6 s in a 10 s clip: a key every 1.5 s and one at the end, 10/6 turns in all
    np.testing.assert_allclose(times, [0, 1.5, 3, 4.5, 6, 7.5, 9, 10], rtol=1e-7)
    steps = [quarter_angle(a, b) for a, b in zip(quats[:-1], quats[1:])]
    np.testing.assert_allclose(steps, [90] * 6 + [60], atol=1e-4)
    np.testing.assert_allclose(np.linalg.norm(quats, axis=1), 1.0, atol=1e-6)
    # each key is the turn about +Y by 360 t / 6 degrees
    for t, q in zip(times, quats):
        expected = Rotation.from_rotvec([0, 2 * math.pi * t / 6.0, 0]).as_matrix()
        np.testing.assert_allclose(Rotation.from_quat(q).as_matrix(), expected, atol=1e-6)


def test_paths_are_exact_cubic_spline_keys(tmp_path):
    points = COMET_PATH
    n, period = len(points), 10.0
    path = CatmullRomPath(points, period)
    scene = Scene(root=Node("scene", children=[
        Node("comet", transforms=[path], models=[Model("box.3d", box(1.0))])
    ]))
    gltf.write_scene(scene, tmp_path / "c.glb", animation="cubic")
    out = Loaded(tmp_path / "c.glb")
    (sampler,) = out.doc.animations[0].samplers
    assert sampler.interpolation == "CUBICSPLINE"
    times = out.accessor(sampler.input)[:, 0]
    np.testing.assert_allclose(times, np.arange(n + 1) * period / n, rtol=1e-7)
    keys = out.accessor(sampler.output).reshape(n + 1, 3, 3)
    for i in range(n + 1):
        m = (points[(i + 1) % n] - points[(i - 1) % n]) / 2
        np.testing.assert_allclose(keys[i, 1], points[i % n], rtol=1e-7)
        np.testing.assert_allclose(keys[i, 0], m / (period / n), rtol=1e-6)
        np.testing.assert_allclose(keys[i, 2], m / (period / n), rtol=1e-6)
    # and glTF's Hermite through those keys is the course's Catmull-Rom curve everywhere
    for t in np.linspace(0, period, 101):
        got = out.world(0, float(t))[:3, 3]
        np.testing.assert_allclose(got, path.position(float(t)), rtol=0, atol=2e-5)


def test_shorter_periods_repeat_inside_the_clip(solar):
    scene, out, _ = solar
    index = out.node("probe_path2")  # a 3 s path in the 10 s clip
    (channel,) = [c for c in out.doc.animations[0].channels if c.target.node == index]
    times = out.accessor(out.doc.animations[0].samplers[channel.sampler].input)[:, 0]
    assert len(times) == 8 * 10 // 3 + 2  # 3 loops of 8 keys, key 0, and the clip's end
    path = next(tr for tr in scene.find("probe").transforms if isinstance(tr, CatmullRomPath))
    for t in (0.5, 3.5, 6.5, 9.2, 9.99):
        got = out.sampled(index, "translation", t)
        np.testing.assert_allclose(got, path.position(t), rtol=0, atol=2e-5)


def test_aligned_paths_rotate_by_the_course_frame_rule(solar):
    scene, out, _ = solar
    index = out.node("comet")
    path = next(tr for tr in scene.find("comet").transforms if isinstance(tr, CatmullRomPath))
    rotation = [c for c in out.doc.animations[0].channels
                if c.target.node == index and c.target.path == "rotation"]
    sampler = out.doc.animations[0].samplers[rotation[0].sampler]
    times = out.accessor(sampler.input)[:, 0].astype(np.float64)
    quats = out.accessor(sampler.output).astype(np.float64)
    frames = AlignedFrames()  # the course's rule at its fixed steps (meshgen.scenes.keys)
    for t, q in zip(times, quats):
        frame = frames.frames(path, np.array([t]))[0]
        np.testing.assert_allclose(Rotation.from_quat(q).as_matrix(), frame, atol=1e-5)
    assert max(quarter_angle(a, b) for a, b in zip(quats[:-1], quats[1:])) < 30
    # keys are placed where the frame turns: closer where it turns fast, not on a grid
    gaps = np.diff(times)
    assert gaps.max() > 2 * gaps.min()
    # between keys slerp stays close to the frame the engine would draw
    worst = 0.0
    for t in np.linspace(0, 10, 1001):
        frame = frames.frames(path, np.array([t]))[0]
        got = Rotation.from_quat(out.sampled(index, "rotation", float(t))).as_matrix()
        worst = max(worst, math.degrees(Rotation.from_matrix(got @ frame.T).magnitude()))
    assert worst < 1.0


# -- materials, lights, camera ------------------------------------------------------------


def test_materials_map_phong_onto_pbr(solar):
    _, out, _ = solar
    earth = out.doc.nodes[out.node("earth")]
    material = out.json["materials"][out.doc.meshes[earth.mesh].primitives[0].material]
    pbr = material["pbrMetallicRoughness"]
    assert pbr["baseColorFactor"] == pytest.approx([0.8, 0.8, 0.8, 1.0])  # OpenGL default
    assert pbr["metallicFactor"] == 0
    assert pbr["roughnessFactor"] == pytest.approx(math.sqrt(2 / 66))  # shininess 64
    assert material["extensions"]["KHR_materials_specular"]["specularColorFactor"] == [0.5] * 3
    assert material["extras"]["phong"]["ambient"] == pytest.approx([0.2] * 3)
    texture = out.json["textures"][pbr["baseColorTexture"]["index"]]
    sampler = out.json["samplers"][texture["sampler"]]
    assert sampler == {"magFilter": 9729, "minFilter": 9729, "wrapS": 10497, "wrapT": 10497}
    assert "KHR_materials_specular" in out.json["extensionsUsed"]
    sun = out.doc.nodes[out.node("sun")]
    sun_material = out.json["materials"][out.doc.meshes[sun.mesh].primitives[0].material]
    assert sun_material["emissiveFactor"] == pytest.approx([1.0, 0.9, 0.2])
    assert sun_material["pbrMetallicRoughness"]["roughnessFactor"] == 1.0  # shininess 0


def test_textures_are_embedded_in_the_glb_as_png_or_jpeg(solar, textures):
    _, out, _ = solar
    images = {image.name: image for image in out.doc.images}
    assert set(images) == {"earth", "mars", "sun"}
    assert images["mars"].mimeType == "image/jpeg"
    assert images["earth"].mimeType == images["sun"].mimeType == "image/png"  # BMP converted
    view = out.doc.bufferViews[images["earth"].bufferView]
    data = out.blob[view.byteOffset:view.byteOffset + view.byteLength]
    assert data == textures["earth"].read_bytes()
    from PIL import Image

    view = out.doc.bufferViews[images["sun"].bufferView]
    sun = Image.open(io.BytesIO(out.blob[view.byteOffset:view.byteOffset + view.byteLength]))
    assert np.array_equal(np.asarray(sun), np.asarray(Image.open(textures["sun"])))


def _light(out, name):
    node = out.doc.nodes[out.node(name)]
    return out.json["extensions"]["KHR_lights_punctual"]["lights"][
        node.extensions["KHR_lights_punctual"]["light"]
    ], out.world(out.node(name), 0.0)


def test_lights_shine_along_local_minus_z_as_the_course_meant(solar):
    scene, out, _ = solar
    sun, world = _light(out, "sun_light0")
    assert sun["type"] == "point" and sun["color"] == pytest.approx([1.0, 0.95, 0.8])
    np.testing.assert_allclose(world[:3, 3], [0, 0, 0], atol=1e-12)
    directional, world = _light(out, "scene_light0")
    assert directional["type"] == "directional"
    course_dir = np.array([1.0, 0.7, 0.5]) / np.linalg.norm([1.0, 0.7, 0.5])
    # the course's dir points at the light: the light travels along -dir
    np.testing.assert_allclose(world[:3, :3] @ [0, 0, -1], -course_dir, atol=1e-9)
    spot, _ = _light(out, "comet_light0")
    assert spot["type"] == "spot"
    assert spot["spot"]["outerConeAngle"] == pytest.approx(math.radians(25))
    assert spot["spot"]["outerConeAngle"] > spot["spot"].get("innerConeAngle", 0)
    local = out.local(out.node("comet_light0"), 0.0)
    np.testing.assert_allclose(local[:3, :3] @ [0, 0, -1], [1, 0, 0], atol=1e-9)
    np.testing.assert_allclose(local[:3, 3], [0, 0, 1], atol=1e-12)


def test_spot_cutoffs_beyond_a_quarter_turn_are_clamped(tmp_path):
    lights = [Light("spot", direction=(0, 0, 1), cutoff=120.0),
              Light("spot", direction=(0, -1, 0), cutoff=90.0)]
    scene = Scene(root=Node("scene", children=[Node("lamp", lights=lights)]))
    gltf.write_scene(scene, tmp_path / "l.glb")
    out = Loaded(tmp_path / "l.glb")
    for k in (0, 1):
        light, _ = _light(out, f"lamp_light{k}")
        assert light["spot"]["outerConeAngle"] == math.pi / 2
    local = out.local(out.node("lamp_light0"), 0.0)  # dir = +Z: half a turn
    np.testing.assert_allclose(local[:3, :3] @ [0, 0, -1], [0, 0, 1], atol=1e-12)


def test_the_camera_looks_where_the_scene_says(solar):
    scene, out, _ = solar
    camera = out.json["cameras"][0]
    assert camera["type"] == "perspective"
    assert camera["perspective"] == {
        "yfov": pytest.approx(math.radians(60)), "znear": 1.0, "zfar": 500.0, "aspectRatio": 1.0
    }
    world = out.world(out.node("camera"), 0.0)
    eye = np.array(scene.camera.position, float)
    np.testing.assert_allclose(world[:3, 3], eye, atol=1e-12)
    view = (np.array(scene.camera.look_at) - eye) / np.linalg.norm(eye)
    np.testing.assert_allclose(world[:3, :3] @ [0, 0, -1], view, atol=1e-9)
    assert world[:3, :3] @ [0, 1, 0] @ np.array(scene.camera.up) > 0


# -- .gltf beside its files ---------------------------------------------------------------


def test_gltf_writes_bin_and_textures_beside_it_and_never_clobbers(tmp_path, textures):
    scene = solar_system(textures)
    folder = tmp_path / "out"
    folder.mkdir()
    (folder / "earth.png").write_bytes(b"someone else's picture")
    gltf.write_scene(scene, folder / "solar.gltf")
    files = sorted(p.name for p in folder.iterdir())
    assert files == ["earth.png", "earth_1.png", "mars.jpg", "solar.bin", "solar.gltf", "sun.png"]
    assert (folder / "earth.png").read_bytes() == b"someone else's picture"
    assert (folder / "earth_1.png").read_bytes() == textures["earth"].read_bytes()
    doc = json.loads((folder / "solar.gltf").read_text())
    assert {i["uri"] for i in doc["images"]} == {"earth_1.png", "mars.jpg", "sun.png"}
    assert doc["buffers"] == [{"uri": "solar.bin", "byteLength": (folder / "solar.bin").stat()
                                                                    .st_size}]
    # a second export reuses the copies it made
    gltf.write_scene(scene, folder / "solar.gltf")
    assert sorted(p.name for p in folder.iterdir()) == files


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_a_failed_export_leaves_nothing_behind(tmp_path, suffix):
    broken = tmp_path / "in" / "broken.png"
    broken.parent.mkdir()
    broken.write_bytes(b"not a picture at all")
    scene = Scene(root=Node("scene", children=[
        Node("a", models=[Model("box.3d", box(1.0), texture=broken)])
    ]))
    out = tmp_path / "out"
    out.mkdir()
    with pytest.raises(MeshgenError, match="broken.png"):
        gltf.write_scene(scene, out / f"a{suffix}")
    assert list(out.iterdir()) == []


def test_a_missing_texture_is_left_out_and_named(tmp_path):
    """The scene reader warns about a missing texture; the export still goes through."""
    scene = Scene(root=Node("scene", children=[
        Node("a", models=[Model("box.3d", box(1.0), texture=tmp_path / "gone.png")])
    ]))
    gltf.write_scene(scene, tmp_path / "a.glb")
    out = Loaded(tmp_path / "a.glb")
    (material,) = out.json["materials"]
    assert "baseColorTexture" not in material["pbrMetallicRoughness"]
    assert material["extras"]["missing_texture"] == str(tmp_path / "gone.png")
    assert out.doc.images == []


def test_a_clip_that_would_need_too_many_keys_is_refused(tmp_path):
    """Course files sometimes give times in milliseconds: 1 s against 10^7 s is refused."""
    scene = Scene(root=Node("scene", children=[
        Node("slow", transforms=[Spin(1e7, (0, 1, 0))]),
        Node("fast", transforms=[Spin(1.0, (0, 1, 0))], models=[Model("box.3d", box(1.0))]),
    ]))
    with pytest.raises(MeshgenError, match=r"a 1 s spin would need 40,000,001 keys.*--duration"):
        gltf.write_scene(scene, tmp_path / "a.glb", animation="cubic")
    with pytest.raises(MeshgenError, match=r"a 1 s spin would need [\d,]+ keys.*--duration") as e:
        gltf.write_scene(scene, tmp_path / "a.glb")
    assert e.value.file == str(tmp_path / "a.glb")
    assert not (tmp_path / "a.glb").exists()
    gltf.write_scene(scene, tmp_path / "a.glb", duration=60.0)
    out = Loaded(tmp_path / "a.glb")
    ends = {float(out.accessor(s.input)[-1, 0]) for s in out.doc.animations[0].samplers}
    assert ends == {60.0}


def test_sampled_keys_are_linear_and_placed_where_the_motion_needs_them(textures, tmp_path):
    scene = solar_system(textures)
    gltf.write_scene(scene, tmp_path / "s.glb")
    out = Loaded(tmp_path / "s.glb")
    samplers = out.doc.animations[0].samplers
    assert {s.interpolation for s in samplers} == {"LINEAR"}
    # a path gets keys by its bend, segment by segment: not a fixed grid
    index = out.node("comet")
    (channel,) = [c for c in out.doc.animations[0].channels
                  if c.target.node == index and c.target.path == "translation"]
    gaps = np.diff(out.accessor(samplers[channel.sampler].input)[:, 0].astype(np.float64))
    assert gaps.max() > 1.3 * gaps.min()
    # the same scene at a tolerance ten times looser needs fewer keys
    gltf.write_scene(scene, tmp_path / "loose.glb", tolerance=1e-3)
    loose = Loaded(tmp_path / "loose.glb")
    count = sum(len(out.accessor(s.input)) for s in samplers)
    assert sum(len(loose.accessor(s.input)) for s in loose.doc.animations[0].samplers) < count


def test_an_unknown_animation_is_refused(tmp_path):
    scene = Scene(root=Node("scene", children=[
        Node("spin", transforms=[Spin(1.0, (0, 1, 0))], models=[Model("box.3d", box(1.0))])]))
    with pytest.raises(MeshgenError, match="sampled or cubic, not 'bezier'"):
        gltf.write_scene(scene, tmp_path / "a.glb", animation="bezier")
    assert not (tmp_path / "a.glb").exists()


@pytest.mark.parametrize(
    ("mesh", "message"),
    [
        (Mesh(np.zeros((0, 3)), np.zeros((0, 3))), "empty"),
        (Mesh([[0, 0, 0], [1, 0, 0], [np.nan, 1, 0]], [[0, 1, 2]], finite=False), "not finite"),
    ],
)
def test_meshes_glTF_cannot_hold_are_refused(tmp_path, mesh, message):
    with pytest.raises(MeshgenError, match=message):
        gltf.write_mesh(mesh, tmp_path / "m.glb")
    assert not (tmp_path / "m.glb").exists()


def test_a_static_scene_has_no_animation(tmp_path):
    scene = Scene(root=Node("scene", children=[
        Node("a", transforms=[Translate((1, 0, 0))], models=[Model("box.3d", box(1.0))])
    ]), camera=Camera())
    gltf.write_scene(scene, tmp_path / "s.glb")
    out = Loaded(tmp_path / "s.glb")
    assert out.doc.animations == []
    assert out.doc.nodes[out.node("a")].translation == [1, 0, 0]


def test_several_models_in_a_group_become_one_mesh_with_several_primitives(tmp_path):
    ball, cube = sphere(1.0, 8, 6), box(1.0)
    group = Node("pair", models=[Model("sphere.3d", ball, material=Material(diffuse=(1, 0, 0))),
                                 Model("box.3d", cube)])
    gltf.write_scene(Scene(root=Node("scene", children=[group])), tmp_path / "p.glb")
    out = Loaded(tmp_path / "p.glb")
    (mesh,) = out.doc.meshes
    assert len(mesh.primitives) == 2
    colours = [out.json["materials"][p.material]["pbrMetallicRoughness"]["baseColorFactor"]
               for p in mesh.primitives]
    assert colours == [[1, 0, 0, 1], pytest.approx([0.8, 0.8, 0.8, 1])]
    assert gltf.read_mesh(tmp_path / "p.glb").vertex_count == ball.vertex_count + cube.vertex_count


def test_file_names_with_spaces_are_percent_encoded_uris(tmp_path, textures):
    picture = tmp_path / "in" / "blue marble.png"
    picture.parent.mkdir()
    picture.write_bytes(textures["earth"].read_bytes())
    scene = Scene(root=Node("scene", children=[
        Node("a", models=[Model("box.3d", box(1.0), texture=picture)])
    ]))
    out = tmp_path / "my scene.gltf"
    gltf.write_scene(scene, out)
    doc = json.loads(out.read_text())
    assert doc["buffers"][0]["uri"] == "my%20scene.bin"
    assert doc["images"][0]["uri"] == "blue%20marble.png"
    assert (tmp_path / "my scene.bin").is_file() and (tmp_path / "blue marble.png").is_file()
    assert gltf.read_mesh(out) == box(1.0)


def test_a_gltf_into_a_missing_folder_names_the_gltf(tmp_path, textures):
    scene = solar_system(textures)
    with pytest.raises(MeshgenError, match=r"solar\.gltf: folder .* does not exist"):
        gltf.write_scene(scene, tmp_path / "nowhere" / "solar.gltf")
