"""USD scene export: validators, hierarchy, animation accuracy, instancing, materials, lights."""

from __future__ import annotations

import io
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from meshgen.exporters import usd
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
from meshgen.scenes.keys import scene_tolerance, world_matrices
from PIL import Image
from pxr import Ar, Gf, Sdf, Usd, UsdGeom, UsdLux, UsdShade, UsdValidation

import meshgen
from meshgen import MeshgenError

SUFFIXES = (".usda", ".usdc", ".usdz")


def validation_issues(path: Path) -> list[str]:
    """Every error and warning of every validator usd-core registers, as text."""
    validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
    stage = Usd.Stage.Open(str(path))
    errors = UsdValidation.ValidationContext(validators).Validate(stage)
    return [
        e.GetErrorAsString()
        for e in errors
        if e.GetType() != UsdValidation.ValidationErrorType.Info
    ]


def solar_system(folder: Path) -> Scene:
    """A small dynamic solar system built from the model: spins, a moon, an aligned comet."""
    Image.new("RGB", (8, 4), (200, 100, 50)).save(folder / "earth.jpg")
    Image.new("RGB", (4, 4), (250, 250, 0)).save(folder / "sun.bmp")
    ball = meshgen.sphere(1.0, 16, 8)
    sun = Node(
        "sun", [Scale((3, 3, 3)), Spin(10, (0, 1, 0))],
        models=[Model("sphere.3d", ball, material=Material(emissive=(1, 1, 1)),
                      texture=folder / "sun.bmp")],
        lights=[Light("point", (0, 0, 0), diffuse=(1, 0.9, 0.8))],
    )
    moon = Node(
        "moon", [Spin(2.5, (0, -2, 0)), Translate((2, 0, 0)), Scale((0.3, 0.3, 0.3))],
        models=[Model("sphere.3d", ball)],
    )
    earth = Node(
        "earth", [Spin(20, (0, 1, 0)), Translate((10, 0, 0)), Rotate(23, (0, 0, 1)),
                  Spin(1, (0.2, 1, 0))],
        models=[Model("sphere.3d", ball, texture=folder / "earth.jpg",
                      material=Material(shininess=64, specular=(1, 1, 1)))],
        children=[moon],
    )
    comet_path = CatmullRomPath(
        np.array([[0, 0, 20], [20, 2, 0], [0, 0, -20], [-20, -3, 0], [-5, 1, 10]]), 8,
        align=True,
    )
    comet = Node(
        "comet", [Translate((1, 2, 3)), comet_path, Scale((0.3, 0.3, 0.3))],
        models=[Model("cone.3d", meshgen.cone(1.0, 2.0, 8, 2))],
    )
    lamps = Node(
        "lamps", [Translate((0, 5, 0)), Rotate(90, (1, 0, 0))],
        lights=[
            Light("directional", direction=(1, 1, 0), diffuse=(0.5, 0.5, 0.5)),
            Light("spot", (0, 0, 4), (0, -1, -1), cutoff=25),
        ],
    )
    system = Node("system", [Rotate(10, (-1, 0, 0)), Scale((2, 2, 2))],
                  children=[sun, earth, comet, lamps])
    root = Node("scene", children=[system])
    return Scene(root, camera=Camera((0, 30, 50), (0, 0, 0), (0, 1, 0), 60, 1, 1000))


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """The solar system and its three USD files (written once for the module)."""
    folder = tmp_path_factory.mktemp("solar")
    scene = solar_system(folder)
    files = {}
    for suffix in SUFFIXES:
        files[suffix] = folder / f"solar{suffix}"
        usd.write_scene(scene, files[suffix])
    return scene, files


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    """The demo dynamic solar system and its three USD files."""
    from meshgen.scenes import demos

    folder = tmp_path_factory.mktemp("demo")
    scene = demos.load("solar_system")
    files = {}
    for suffix in SUFFIXES:
        files[suffix] = folder / f"solar_system{suffix}"
        usd.write_scene(scene, files[suffix])
    return scene, files


def prim_of(stage: Usd.Stage, name: str) -> Usd.Prim:
    found = [p for p in stage.Traverse() if p.GetDisplayName() == name and p.IsA(UsdGeom.Xform)]
    assert len(found) == 1, name
    return found[0]


def world(prim: Usd.Prim, t: float) -> np.ndarray:
    """Column-vector world matrix of a prim at t seconds (the stage's time codes)."""
    tcps = prim.GetStage().GetTimeCodesPerSecond()
    m = UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(Usd.TimeCode(t * tcps))
    return np.array(m).T




def engine_world(scene: Scene, node: Node, t: float) -> np.ndarray:
    """meshgen's own world matrix at t, aligned paths by the exporters' fixed frame steps."""
    return world_matrices(scene, t)[scene.nodes().index(node)]


def corners(mesh: meshgen.Mesh) -> np.ndarray:
    low, high = mesh.bounds()
    return np.array([[x, y, z, 1.0] for x in (low[0], high[0]) for y in (low[1], high[1])
                     for z in (low[2], high[2])])


# -- usd-core's own checks ---------------------------------------------------------------
@pytest.mark.parametrize("suffix", SUFFIXES)
def test_scene_passes_every_usd_validator(written, suffix):
    _, files = written
    assert validation_issues(files[suffix]) == []


@pytest.mark.parametrize("suffix", SUFFIXES)
@pytest.mark.parametrize("name", ["plane", "sphere", "torus", "cone", "box", "teapot",
                                  "solar_system"])
def test_every_demo_scene_passes_every_usd_validator(tmp_path, name, suffix):
    from meshgen.scenes import demos

    assert name in demos.names()
    out = tmp_path / f"{name}{suffix}"
    usd.write_scene(demos.load(name), out)
    assert validation_issues(out) == []


@pytest.mark.parametrize("suffix", SUFFIXES)
def test_stage_metadata(written, suffix):
    scene, files = written
    stage = Usd.Stage.Open(str(files[suffix]))
    assert UsdGeom.GetStageUpAxis(stage) == "Y"
    assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    assert stage.GetDefaultPrim().GetPath() == Sdf.Path("/scene")
    layer = stage.GetRootLayer()
    assert layer.HasTimeCodesPerSecond() and layer.HasStartTimeCode() and layer.HasEndTimeCode()
    tcps = stage.GetTimeCodesPerSecond()
    assert stage.GetStartTimeCode() == 0
    assert stage.GetEndTimeCode() == pytest.approx(20 * tcps)  # the longest period: 20 s


# -- hierarchy ---------------------------------------------------------------------------
@pytest.mark.parametrize("which", ["written", "demo"])
def test_prim_hierarchy_matches_the_scene(request, which):
    scene, files = request.getfixturevalue(which)
    stage = Usd.Stage.Open(str(files[".usdc"]))

    def check(node: Node, prim: Usd.Prim) -> None:
        assert prim.IsA(UsdGeom.Xform) and prim.GetDisplayName() == node.name
        kids = [c for c in prim.GetChildren() if c.IsA(UsdGeom.Xform) and not c.IsInstance()]
        assert [c.GetDisplayName() for c in kids] == [c.name for c in node.children]
        instances = [c for c in prim.GetChildren() if c.IsInstance()]
        assert len(instances) == len(node.models)
        lights = [c for c in prim.GetChildren() if c.HasAPI(UsdLux.LightAPI)]
        assert len(lights) == len(node.lights)
        for child, kid in zip(node.children, kids):
            check(child, kid)

    check(scene.root, stage.GetDefaultPrim())
    for prim in stage.Traverse(Usd.TraverseInstanceProxies(Usd.PrimAllPrimsPredicate)):
        if prim.IsA(UsdGeom.Mesh):
            parent = prim.GetParent()
            while parent and not parent.IsPseudoRoot():
                assert not parent.IsA(UsdGeom.Gprim), prim.GetPath()
                parent = parent.GetParent()


def test_node_transforms_become_xform_ops_in_scene_order(written):
    scene, files = written
    stage = Usd.Stage.Open(str(files[".usda"]))
    expected_kinds = {
        Translate: {"translate"}, Scale: {"scale"},
        Rotate: {"rotateX", "rotateY", "rotateZ", "orient"},
        Spin: {"rotateX", "rotateY", "rotateZ", "orient"},
    }
    for name in ("earth", "moon", "comet", "sun", "system"):
        node = scene.find(name)
        ops = UsdGeom.Xformable(prim_of(stage, name)).GetOrderedXformOps()
        kinds = [op.GetOpName().split(":")[1] for op in ops]
        expected = []
        for tr in node.transforms:
            if isinstance(tr, CatmullRomPath):
                expected.append({"translate"})
                if tr.align:
                    expected.append({"orient"})
            else:
                expected.append(expected_kinds[type(tr)])
        assert len(kinds) == len(expected) and all(k in e for k, e in zip(kinds, expected))
        animated = [op.GetNumTimeSamples() > 0 for op in ops]
        assert any(animated) == node.animated


# -- animation accuracy ------------------------------------------------------------------
def has_path_above(scene: Scene, node: Node) -> bool:
    """True when a path moves the node or one of its ancestors (only paths are sampled)."""
    parents = scene.parents()
    while node is not None:
        if any(isinstance(tr, CatmullRomPath) for tr in node.transforms):
            return True
        node = parents[id(node)]
    return False


PLACED = [("written", "earth"), ("written", "moon"), ("written", "comet"), ("written", "sun"),
          ("demo", "Earth_body"), ("demo", "Moon"), ("demo", "Comet_teapot"),
          ("demo", "Saturn_ring")]


@pytest.mark.parametrize("suffix", SUFFIXES)
@pytest.mark.parametrize("t", [1.234, 7.5])
@pytest.mark.parametrize("which, name", PLACED)
def test_world_transforms_match_meshgen_within_the_tolerance(request, which, name, t, suffix):
    scene, files = request.getfixturevalue(which)
    stage = Usd.Stage.Open(str(files[suffix]))
    node = scene.find(name)
    got = world(prim_of(stage, name), t)
    want = engine_world(scene, node, t)
    tol = scene_tolerance(scene)
    if not has_path_above(scene, node):  # spins and static transforms are exact
        assert np.allclose(got, want, rtol=0, atol=1e-9)
        return
    # where the model's box corners land, meshgen's engine against usd-core's reading
    mesh = node.models[0].mesh
    placed_got = corners(mesh) @ got.T
    placed_want = corners(mesh) @ want.T
    assert np.linalg.norm(placed_got - placed_want, axis=1).max() < tol


def _measured_path_error(stage: Usd.Stage, prim: Usd.Prim, op_name: str,
                         path: CatmullRomPath, per_interval: int = 16) -> float:
    op = next(o for o in UsdGeom.Xformable(prim).GetOrderedXformOps() if o.GetName() == op_name)
    tcps = stage.GetTimeCodesPerSecond()
    codes = np.array(op.GetTimeSamples())
    fractions = np.arange(per_interval) / per_interval
    dense = (codes[:-1, None] + np.diff(codes)[:, None] * fractions).reshape(-1)
    dense = np.append(dense, codes[-1])
    sampled = np.array([op.Get(Usd.TimeCode(float(c))) for c in dense])
    true = path.position(dense / tcps)
    return float(np.linalg.norm(sampled - true, axis=1).max())


@pytest.mark.parametrize("which, name", [("written", "comet"), ("demo", "Comet"),
                                         ("demo", "Earth"), ("demo", "Neptune")])
def test_paths_stay_within_the_tolerance_of_the_scene(request, which, name):
    scene, files = request.getfixturevalue(which)
    stage = Usd.Stage.Open(str(files[".usdc"]))
    node = scene.find(name)
    path = next(tr for tr in node.transforms if isinstance(tr, CatmullRomPath))
    prim = prim_of(stage, name)
    err = _measured_path_error(stage, prim, "xformOp:translate:path", path)
    assert err < scene_tolerance(scene)  # none of these paths is under a scale
    op = UsdGeom.Xformable(prim).GetTranslateOp("path")
    repeats = math.ceil(scene.loop_duration() / path.time - 1e-9)
    # more samples than the points themselves (the polyline through them errs by more)
    assert op.GetNumTimeSamples() > repeats * len(path.points) + 1


@settings(max_examples=12, deadline=None)
@given(
    points=hnp.arrays(np.float64, st.tuples(st.integers(4, 9), st.just(3)),
                      elements=st.floats(-100, 100, allow_nan=False)),
    period=st.floats(0.5, 30),
    tolerance=st.sampled_from([1e-3, 1e-2, 1e-4]),
)
def test_any_path_is_sampled_within_the_requested_tolerance(tmp_path_factory, points, period,
                                                            tolerance):
    path = CatmullRomPath(points, period)
    body = meshgen.shapes.box(1.0)
    scene = Scene(Node("scene", children=[Node("mover", [path], models=[Model("b.3d", body)])]))
    out = tmp_path_factory.mktemp("path") / "p.usdc"
    usd.write_scene(scene, out, tolerance=tolerance)
    stage = Usd.Stage.Open(str(out))
    err = _measured_path_error(stage, prim_of(stage, "mover"), "xformOp:translate:path", path, 8)
    assert err <= scene_tolerance(scene, tolerance) + 1e-9


def test_spins_are_exact_at_their_keys(written):
    scene, files = written
    stage = Usd.Stage.Open(str(files[".usda"]))
    tcps = stage.GetTimeCodesPerSecond()
    earth = scene.find("earth")
    ops = UsdGeom.Xformable(prim_of(stage, "earth")).GetOrderedXformOps()
    for op, tr in zip(ops, earth.transforms):
        if not isinstance(tr, Spin):
            continue
        codes = op.GetTimeSamples()
        assert codes[0] == 0 and codes[-1] >= scene.loop_duration() * tcps
        for code in codes:
            t = code / tcps
            matrix = np.array(op.GetOpTransform(Usd.TimeCode(code))).T
            # the spin's rotation by hand: angle 360 t / T about its axis (Rodrigues)
            axis = np.asarray(tr.axis) / np.linalg.norm(tr.axis)
            theta = 2 * math.pi * t / tr.time
            k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]],
                          [-axis[1], axis[0], 0]])
            rot = np.eye(3) + math.sin(theta) * k + (1 - math.cos(theta)) * k @ k
            assert np.allclose(matrix[:3, :3], rot, atol=1e-12)
        # consecutive keys well under 180 degrees apart, so slerp takes the short way
        assert np.diff(codes).max() / tcps <= tr.time / 4 + 1e-12


# -- meshes, instancing ------------------------------------------------------------------
def test_each_mesh_is_authored_once_and_instanced_from_every_use(written, demo):
    demo_scene, demo_files = demo
    demo_stage = Usd.Stage.Open(str(demo_files[".usdc"]))
    count = sum(1 for prim in demo_stage.TraverseAll() if prim.IsA(UsdGeom.Mesh))
    assert count == len(demo_scene.meshes()) < len(demo_scene.models())
    assert len([p for p in demo_stage.Traverse() if p.IsInstance()]) == len(demo_scene.models())
    scene, files = written
    layer = Sdf.Layer.FindOrOpen(str(files[".usda"]))
    mesh_specs = []

    def visit(spec: Sdf.PrimSpec) -> None:
        if spec.typeName == "Mesh":
            mesh_specs.append(spec)
        for child in spec.nameChildren:
            visit(child)

    for root in layer.rootPrims:
        visit(root)
    assert len(mesh_specs) == len(scene.meshes()) == 2
    stage = Usd.Stage.Open(layer)
    instances = [p for p in stage.Traverse() if p.IsInstance()]
    assert len(instances) == len(scene.models()) == 4
    sphere_refs = {
        tuple(str(r.primPath) for r in p.GetMetadata("references").GetAddedOrExplicitItems())
        for p in instances if p.GetDisplayName() == "sphere.3d"
    }
    assert len(sphere_refs) == 1  # the sun, the earth and the moon share one prototype
    ball = scene.find("earth").models[0].mesh
    proxy = [c for c in Usd.PrimRange(instances[0], Usd.TraverseInstanceProxies())
             if c.IsA(UsdGeom.Mesh)][0]
    assert np.array_equal(np.asarray(UsdGeom.Mesh(proxy).GetPointsAttr().Get()), ball.positions)


# -- materials ---------------------------------------------------------------------------
def _surface(prim: Usd.Prim) -> UsdShade.Shader:
    material, _ = UsdShade.MaterialBindingAPI(prim).ComputeBoundMaterial()
    assert material
    source = material.GetSurfaceOutput().GetConnectedSources()[0][0]
    shader = UsdShade.Shader(source.source.GetPrim())
    assert shader.GetIdAttr().Get() == "UsdPreviewSurface"
    return shader


def _upstream(shader: UsdShade.Shader, name: str) -> UsdShade.Shader | None:
    sources = shader.GetInput(name).GetConnectedSources()[0]
    return UsdShade.Shader(sources[0].source.GetPrim()) if sources else None


def test_materials_are_preview_surfaces_with_textures_read_through_st(written):
    scene, files = written
    stage = Usd.Stage.Open(str(files[".usda"]))
    earth_model = scene.find("earth").models[0]
    instance = [c for c in prim_of(stage, "earth").GetChildren() if c.IsInstance()][0]
    assert instance.HasAPI(UsdShade.MaterialBindingAPI)
    surface = _surface(instance)
    assert surface.GetInput("useSpecularWorkflow").Get() == 1
    assert surface.GetInput("specularColor").Get() == Gf.Vec3f(1, 1, 1)
    assert surface.GetInput("roughness").Get() == pytest.approx(math.sqrt(2 / 66), rel=1e-6)
    assert surface.GetInput("emissiveColor").Get() == Gf.Vec3f(0, 0, 0)
    texture = _upstream(surface, "diffuseColor")
    assert texture.GetIdAttr().Get() == "UsdUVTexture"
    asset = texture.GetInput("file").Get()
    assert Path(asset.resolvedPath).resolve() == earth_model.texture.resolve()
    assert texture.GetInput("wrapS").Get() == "repeat" == texture.GetInput("wrapT").Get()
    assert texture.GetInput("scale").Get() == Gf.Vec4f(0.8, 0.8, 0.8, 1)  # diffuse x texture
    reader = _upstream(texture, "st")
    assert reader.GetIdAttr().Get() == "UsdPrimvarReader_float2"
    assert reader.GetInput("varname").Get() == "st"
    # the sun glows with its texture; the untextured moon has plain colours
    sun = [c for c in prim_of(stage, "sun").GetChildren() if c.IsInstance()][0]
    glow = _upstream(_surface(sun), "emissiveColor")
    assert glow.GetInput("scale").Get() == Gf.Vec4f(1, 1, 1, 1)
    moon = [c for c in prim_of(stage, "moon").GetChildren() if c.IsInstance()][0]
    moon_surface = _surface(moon)
    assert moon_surface.GetInput("diffuseColor").Get() == Gf.Vec3f(0.8, 0.8, 0.8)
    assert moon_surface.GetInput("roughness").Get() == 1.0  # shininess 0


# -- lights and camera -------------------------------------------------------------------
def _light(stage: Usd.Stage, node: str, kind: type) -> Usd.Prim:
    found = [c for c in prim_of(stage, node).GetChildren() if c.IsA(kind)]
    assert len(found) == 1
    return found[0]


def test_lights_follow_the_course_conventions(written):
    scene, files = written
    stage = Usd.Stage.Open(str(files[".usdc"]))
    lamps = scene.find("lamps")
    node_world = scene.world_matrix_of(lamps, 0.0)
    directional, spot = lamps.lights

    sun_light = _light(stage, "sun", UsdLux.SphereLight)
    assert UsdLux.SphereLight(sun_light).GetTreatAsPointAttr().Get() is True
    assert UsdLux.SphereLight(sun_light).GetIntensityAttr().Get() == 1.0
    assert UsdLux.SphereLight(sun_light).GetColorAttr().Get() == Gf.Vec3f(1, 0.9, 0.8)
    expected_at = scene.world_matrix_of(scene.find("sun"), 0.0)[:3, 3]
    assert np.allclose(world(sun_light, 0.0)[:3, 3], expected_at)

    def shines(prim: Usd.Prim) -> np.ndarray:
        m = world(prim, 0.0)
        d = m[:3, :3] @ np.array([0.0, 0.0, -1.0])
        return d / np.linalg.norm(d)

    def unit(v: np.ndarray) -> np.ndarray:
        return v / np.linalg.norm(v)

    distant = _light(stage, "lamps", UsdLux.DistantLight)
    travel = unit(node_world[:3, :3] @ -np.asarray(directional.direction))
    assert np.allclose(shines(distant), travel)
    assert UsdLux.DistantLight(distant).GetColorAttr().Get() == Gf.Vec3f(0.5, 0.5, 0.5)

    cone = _light(stage, "lamps", UsdLux.SphereLight)
    assert np.allclose(shines(cone), unit(node_world[:3, :3] @ np.asarray(spot.direction)))
    assert np.allclose(world(cone, 0.0)[:3, 3], (node_world @ [*spot.position, 1.0])[:3])
    assert cone.HasAPI(UsdLux.ShapingAPI)
    assert UsdLux.ShapingAPI(cone).GetShapingConeAngleAttr().Get() == 25.0


def test_camera_has_the_vertical_fov_and_look_at_placement(written):
    scene, files = written
    stage = Usd.Stage.Open(str(files[".usda"]))
    cameras = [p for p in stage.Traverse() if p.IsA(UsdGeom.Camera)]
    assert len(cameras) == 1
    cam = UsdGeom.Camera(cameras[0])
    gf = cam.GetCamera(Usd.TimeCode.Default())
    assert gf.GetFieldOfView(Gf.Camera.FOVVertical) == pytest.approx(60.0, rel=1e-6)
    assert (gf.clippingRange.min, gf.clippingRange.max) == (1.0, 1000.0)
    m = world(cameras[0], 0.0)
    eye, target = np.array([0, 30, 50.0]), np.zeros(3)
    assert np.allclose(m[:3, 3], eye)
    forward = m[:3, :3] @ [0, 0, -1.0]
    assert np.allclose(forward, (target - eye) / np.linalg.norm(target - eye))
    assert (m[:3, :3] @ [0, 1.0, 0])[1] > 0  # up stays up


# -- packaging ---------------------------------------------------------------------------
def test_usdz_opens_alone_from_another_folder_with_its_textures(written, tmp_path):
    scene, files = written
    elsewhere = tmp_path / "somewhere" / "else"
    elsewhere.mkdir(parents=True)
    moved = elsewhere / "solar.usdz"
    shutil.copyfile(files[".usdz"], moved)
    stage = Usd.Stage.Open(str(moved))
    assert validation_issues(moved) == []
    textures = [
        UsdShade.Shader(p) for p in stage.Traverse()
        if p.GetTypeName() == "Shader"
        and UsdShade.Shader(p).GetIdAttr().Get() == "UsdUVTexture"
    ]
    assert len(textures) == 3  # earth diffuse, sun diffuse, sun emissive
    originals = {
        Path(m.texture).stem: Image.open(m.texture).convert("RGB")
        for _, m in scene.models() if m.texture is not None
    }
    for tex in textures:
        resolved = tex.GetInput("file").Get().resolvedPath
        assert resolved.startswith(str(moved)) and "[" in resolved  # inside the package
        data = Ar.GetResolver().OpenAsset(Ar.ResolvedPath(resolved)).GetBuffer()
        image = Image.open(io.BytesIO(bytes(data))).convert("RGB")
        original = originals[Path(resolved.rstrip("]")).stem]
        assert np.array_equal(np.asarray(image), np.asarray(original))


# -- names and failures ------------------------------------------------------------------
def test_names_become_unique_valid_identifiers_keeping_the_original(tmp_path):
    ball = meshgen.sphere(1.0, 6, 4)
    children = [Node(n, models=[Model("my ball.3d", ball)])
                for n in ("3 rings", "moon", "moon", "Materials", "")]
    scene = Scene(Node("solar system!", children=children))
    out = tmp_path / "names.usda"
    usd.write_scene(scene, out)
    assert validation_issues(out) == []
    stage = Usd.Stage.Open(str(out))
    root = stage.GetDefaultPrim()
    assert Sdf.Path.IsValidIdentifier(root.GetName())
    kids = [c for c in root.GetChildren() if c.IsA(UsdGeom.Xform)]
    names = [c.GetName() for c in kids]
    assert all(Sdf.Path.IsValidIdentifier(n) for n in names)
    assert len(set(names)) == len(names) == 5
    assert [c.GetDisplayName() for c in kids] == ["3 rings", "moon", "moon", "Materials", ""]
    assert "Materials" not in names  # the materials scope kept its own name


def test_a_failed_scene_write_leaves_nothing_behind(tmp_path):
    scene = Scene(Node("scene", children=[Node("a", models=[Model("missing.3d")])]))
    for suffix in SUFFIXES:
        with pytest.raises(MeshgenError, match="no mesh loaded"):
            usd.write_scene(scene, tmp_path / f"s{suffix}")
    too_long = Scene(Node("scene", children=[
        Node("slow", [Spin(3.6e6, (0, 1, 0))]), Node("fast", [Spin(1.0, (0, 0, 1))])]))
    with pytest.raises(MeshgenError, match="1 s spin would need 14,400,001 keys.*--duration"):
        usd.write_scene(too_long, tmp_path / "long.usdc")
    usd.write_scene(too_long, tmp_path / "long.usdc", duration=60.0)
    stage = Usd.Stage.Open(str(tmp_path / "long.usdc"))
    assert stage.GetEndTimeCode() == 60.0 * stage.GetTimeCodesPerSecond()
    del stage
    (tmp_path / "long.usdc").unlink()
    # by hand: 4 keys per turn plus the last; 100 s slow spin 4+1, 1 s spin 400+1 keys
    fits = Scene(Node("scene", children=[
        Node("slow", [Spin(100.0, (0, 1, 0))]), Node("fast", [Spin(1.0, (0, 0, 1))])]))
    with pytest.raises(MeshgenError, match="over 405 keys"):
        usd.write_scene(fits, tmp_path / "fits.usdc", max_samples=405)
    usd.write_scene(fits, tmp_path / "fits.usdc", max_samples=406)
    (tmp_path / "fits.usdc").unlink()
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("suffix", SUFFIXES)
def test_a_missing_texture_gives_a_plain_material(tmp_path, suffix):
    # the scene reader has already warned about it; the model keeps its colours
    scene = Scene(Node("scene", models=[
        Model("b.3d", meshgen.box(1, 1, 1, 1), texture=tmp_path / "gone.png",
              material=Material(diffuse=(0.1, 0.2, 0.3)))]))
    out = tmp_path / f"t{suffix}"
    usd.write_scene(scene, out)
    assert validation_issues(out) == []
    stage = Usd.Stage.Open(str(out))
    instance = next(p for p in stage.Traverse() if p.IsInstance())
    surface = _surface(instance)
    assert _upstream(surface, "diffuseColor") is None
    assert surface.GetInput("diffuseColor").Get() == Gf.Vec3f(0.1, 0.2, 0.3)


def test_static_scene_has_no_time_range(tmp_path):
    scene = Scene(Node("scene", models=[Model("b.3d", meshgen.box(1, 1, 1, 1))]))
    out = tmp_path / "static.usda"
    usd.write_scene(scene, out)
    stage = Usd.Stage.Open(str(out))
    layer = stage.GetRootLayer()
    assert not layer.HasTimeCodesPerSecond() and not layer.HasEndTimeCode()
    assert validation_issues(out) == []


COURSE = Path(__file__).resolve().parents[1] / "data" / "course-scenes"


@pytest.mark.parametrize("xml", sorted(COURSE.glob("*.xml")), ids=lambda p: p.stem)
def test_every_course_scene_exports_cleanly(xml, tmp_path):
    import re

    from meshgen.scenes import read_scene

    # the course's model files are not shipped: stand them in (any mesh will do here)
    copy = tmp_path / "course" / xml.name
    copy.parent.mkdir()
    shutil.copyfile(xml, copy)
    text = xml.read_text(errors="replace")
    for name in set(re.findall(r"file=[\"']([^\"']*\.3d)[\"']", text)):
        stand_in = copy.parent / name
        stand_in.parent.mkdir(parents=True, exist_ok=True)
        stand_in.touch()
    ball = meshgen.sphere(1.0, 8, 6)
    # nor their textures: the reader warns and the materials are written without them
    scene = read_scene(copy, mesh_loader=lambda path: ball, allow_outside=True,
                       missing_textures="warn")
    out = tmp_path / f"{xml.stem}.usdc"
    if xml.stem == "phase4_pereiramarco_solar_system":
        # periods from 0.07 s to 9900 s: 7.5 million samples; refused, naming the worst
        with pytest.raises(MeshgenError, match=r"phase4_pereiramarco_solar_system.xml:148"):
            usd.write_scene(scene, out)
        assert not out.exists()
        return
    usd.write_scene(scene, out)
    assert validation_issues(out) == []
    stage = Usd.Stage.Open(str(out))
    instances = [p for p in stage.Traverse() if p.IsInstance()]
    assert len(instances) == len(scene.models())


def test_reading_a_scene_stage_gives_every_model_in_world_space_at_time_zero(written):
    scene, files = written
    got = usd.read_mesh(files[".usdc"])
    parts, normals = [], []
    for node, matrix in zip(scene.nodes(), scene.world_matrices(0.0)):
        for model in node.models:
            mesh = model.mesh
            parts.append(mesh.positions.astype(np.float64) @ matrix[:3, :3].T + matrix[:3, 3])
            n = mesh.normals.astype(np.float64) @ np.linalg.inv(matrix[:3, :3])
            normals.append(n / np.linalg.norm(n, axis=1, keepdims=True))
    assert got.vertex_count == sum(len(p) for p in parts)
    assert np.allclose(got.positions, np.concatenate(parts), atol=1e-4)
    assert np.allclose(got.normals, np.concatenate(normals), atol=1e-5)


@pytest.mark.parametrize("suffix", SUFFIXES)
def test_every_model_shows_its_source_arrays_exactly(written, suffix):
    scene, files = written
    stage = Usd.Stage.Open(str(files[suffix]))
    for node, model in scene.models():
        instance = next(c for c in prim_of(stage, node.name).GetChildren() if c.IsInstance())
        proxy = next(p for p in Usd.PrimRange(instance, Usd.TraverseInstanceProxies())
                     if p.IsA(UsdGeom.Mesh))
        geom = UsdGeom.Mesh(proxy)
        primvars = UsdGeom.PrimvarsAPI(geom)
        mesh = model.mesh
        assert np.array_equal(np.asarray(geom.GetPointsAttr().Get()), mesh.positions)
        assert np.array_equal(np.asarray(geom.GetFaceVertexIndicesAttr().Get()),
                              mesh.triangles.reshape(-1))
        assert np.array_equal(np.asarray(primvars.GetPrimvar("normals").Get()), mesh.normals)
        assert np.array_equal(np.asarray(primvars.GetPrimvar("st").Get()), mesh.uvs)
