"""Authoring of meshgen meshes and scenes onto a pxr.Usd stage (no file handling here)."""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import numpy as np
from meshgen.scenes.model import Camera, Light, Material, Model, Node, Scene
from meshgen.scenes.transforms import (
    CATMULL_ROM,
    CatmullRomPath,
    FrameState,
    Rotate,
    Scale,
    Spin,
    Translate,
)
from pxr import Gf, Sdf, Tf, Usd, UsdGeom, UsdLux, UsdShade, Vt

from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh

#: Stage time codes per second (and frames per second) when a scene moves.
TIME_CODES_PER_SECOND = 24.0
#: Default largest distance between the sampled and the true Catmull-Rom curve, as a
#: fraction of the diagonal of the bounding box of the path's control points.
PATH_TOLERANCE = 1e-3
#: Aperture (both ways, aspect 1) of the exported camera, in USD's tenths of a scene unit.
CAMERA_APERTURE = 20.955
#: Spins are keyed every quarter turn: slerp between keys 90 degrees apart about one axis
#: is exactly the uniform rotation, and rotateX/Y/Z interpolate the angle linearly.
SPIN_KEYS_PER_TURN = 4
#: Most time samples a scene may need in all (short periods repeated over the longest):
#: beyond this the file would run to many tens of megabytes.
MAX_TIME_SAMPLES = 2_000_000

TextureResolver = Callable[[Path], str]


class Namer:
    """Valid USD identifiers, unique among the children of each parent path."""

    def __init__(self) -> None:
        self._used: dict[Sdf.Path, set[str]] = {}

    def name(self, parent: Sdf.Path, wanted: str | None, fallback: str) -> str:
        """A child name for `parent` made from `wanted` (or `fallback`), not used there yet."""
        base = Tf.MakeValidIdentifier(wanted) if wanted else fallback
        base = base or fallback
        used = self._used.setdefault(parent, set())
        candidate, k = base, 1
        while candidate in used:
            candidate = f"{base}_{k}"
            k += 1
        used.add(candidate)
        return candidate

    def child(self, parent: Sdf.Path, wanted: str | None, fallback: str) -> Sdf.Path:
        """The full path of a new uniquely named child of `parent`."""
        return parent.AppendChild(self.name(parent, wanted, fallback))


# -- stage metadata ----------------------------------------------------------------------
def set_stage_metadata(stage: Usd.Stage, root: Usd.Prim, loop: float, tcps: float) -> None:
    """upAxis Y, metersPerUnit 1, defaultPrim, and the time range when something moves."""
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    stage.SetDefaultPrim(root)
    layer = stage.GetRootLayer()
    layer.customLayerData = {"creator": "meshgen"}
    if loop > 0:
        stage.SetTimeCodesPerSecond(tcps)
        stage.SetFramesPerSecond(tcps)
        stage.SetStartTimeCode(0.0)
        stage.SetEndTimeCode(loop * tcps)


# -- meshes ------------------------------------------------------------------------------
def author_mesh(stage: Usd.Stage, path: Sdf.Path | str, mesh: Mesh) -> UsdGeom.Mesh:
    """Define a Mesh prim carrying `mesh`'s arrays exactly (vertex-interpolated primvars)."""
    prim = UsdGeom.Mesh.Define(stage, path)
    positions = mesh.positions
    triangles = mesh.triangles
    prim.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(positions))
    prim.CreateFaceVertexCountsAttr(
        Vt.IntArray.FromNumpy(np.full(len(triangles), 3, dtype=np.int32))
    )
    prim.CreateFaceVertexIndicesAttr(Vt.IntArray.FromNumpy(triangles.reshape(-1).view(np.int32)))
    if len(positions):
        low, high = positions.min(axis=0), positions.max(axis=0)
    else:
        low = high = np.zeros(3, dtype=np.float32)
    prim.CreateExtentAttr(Vt.Vec3fArray.FromNumpy(np.stack([low, high]).astype(np.float32)))
    prim.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
    prim.CreateOrientationAttr(UsdGeom.Tokens.rightHanded)
    primvars = UsdGeom.PrimvarsAPI(prim)
    if mesh.normals is not None:
        primvars.CreatePrimvar(
            "normals", Sdf.ValueTypeNames.Normal3fArray, UsdGeom.Tokens.vertex
        ).Set(Vt.Vec3fArray.FromNumpy(mesh.normals))
    if mesh.uvs is not None:
        primvars.CreatePrimvar(
            "st", Sdf.ValueTypeNames.TexCoord2fArray, UsdGeom.Tokens.vertex
        ).Set(Vt.Vec2fArray.FromNumpy(mesh.uvs))
    return prim


def author_single_mesh(stage: Usd.Stage, mesh: Mesh, name: str) -> Usd.Prim:
    """A stage holding one mesh: an Xform root (the defaultPrim) with one Mesh child."""
    root_name = Tf.MakeValidIdentifier(name) if name else "mesh"
    root = UsdGeom.Xform.Define(stage, Sdf.Path.absoluteRootPath.AppendChild(root_name))
    author_mesh(stage, root.GetPath().AppendChild("mesh"), mesh)
    set_stage_metadata(stage, root.GetPrim(), 0.0, TIME_CODES_PER_SECOND)
    return root.GetPrim()


# -- transforms --------------------------------------------------------------------------
def _principal_axis(axis: tuple[float, float, float]) -> tuple[int, float] | None:
    """(index, sign) when the axis lies along +-X, +-Y or +-Z, else None."""
    a = np.asarray(axis, dtype=np.float64)
    nonzero = np.flatnonzero(a)
    if len(nonzero) != 1:
        return None
    k = int(nonzero[0])
    return k, float(np.sign(a[k]))


def _quat(axis: tuple[float, float, float], degrees: float) -> Gf.Quatd:
    """The unit quaternion of a rotation by `degrees` counter-clockwise about `axis`."""
    a = np.asarray(axis, dtype=np.float64)
    a = a / np.linalg.norm(a)
    half = math.radians(degrees) / 2.0
    s = math.sin(half)
    return Gf.Quatd(math.cos(half), Gf.Vec3d(*(a * s)))


_ROTATE_OPS = (
    UsdGeom.XformOp.TypeRotateX,
    UsdGeom.XformOp.TypeRotateY,
    UsdGeom.XformOp.TypeRotateZ,
)


class _Ops:
    """Adds xformOps to one prim, giving repeated op types distinct suffixes."""

    def __init__(self, xformable: UsdGeom.Xformable) -> None:
        self.xformable = xformable
        self.used: set[str] = set()

    def add(self, op_type: UsdGeom.XformOp.Type, base: str | None) -> UsdGeom.XformOp:
        suffix, k = base, 2
        while f"{op_type}:{suffix}" in self.used:
            suffix = f"{base or 'op'}{k}"
            k += 1
        self.used.add(f"{op_type}:{suffix}")
        return self.xformable.AddXformOp(
            op_type, UsdGeom.XformOp.PrecisionDouble, suffix or ""
        )


def path_tolerance(path: CatmullRomPath, relative: float) -> float:
    """The absolute sampling tolerance of a path: `relative` x its control points' bbox diagonal."""
    pts = path.points
    return float(relative * np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))


def path_sample_times(path: CatmullRomPath, relative: float = PATH_TOLERANCE) -> np.ndarray:
    """Sample times in [0, T] so that the polyline through them stays within the tolerance.

    Linear interpolation of a C2 curve over a parameter step h errs by at most
    h^2/8 * max|p''| (the interpolation error bound, from the integral form of the
    remainder, holds for vector-valued curves too). On a Catmull-Rom segment p'' is
    affine in u, so its norm is largest at u = 0 or 1; each segment i gets
    n_i = ceil(sqrt(max|p''| / (8 tol))) equal steps. Segment ends are always samples.
    """
    n_points = len(path.points)
    tol = path_tolerance(path, relative)
    idx = (np.arange(n_points)[:, None] + np.arange(-1, 3)) % n_points
    ctrl = path.points[idx]  # (N, 4, 3)
    d2_start = np.einsum("k,kl,nlj->nj", [0.0, 2.0, 0.0, 0.0], CATMULL_ROM, ctrl)
    d2_end = np.einsum("k,kl,nlj->nj", [6.0, 2.0, 0.0, 0.0], CATMULL_ROM, ctrl)
    bend = np.maximum(np.linalg.norm(d2_start, axis=1), np.linalg.norm(d2_end, axis=1))
    if tol > 0:
        steps = np.maximum(1, np.ceil(np.sqrt(bend / (8.0 * tol)))).astype(np.int64)
    else:
        steps = np.ones(n_points, dtype=np.int64)
    segment = np.repeat(np.arange(n_points), steps)
    starts = np.cumsum(steps) - steps
    local = (np.arange(int(steps.sum())) - np.repeat(starts, steps)) / np.repeat(steps, steps)
    times = (segment + local) * (path.time / n_points)
    return np.append(times, path.time)


def _repeat_loop(tr: CatmullRomPath, times: np.ndarray, loop: float) -> np.ndarray:
    """One period's sample times [0, T] repeated to cover [0, loop] (at least once)."""
    period = tr.time
    repeats = max(1, math.ceil(loop / period - 1e-9))
    inner = times[:-1]
    full = (inner[None, :] + period * np.arange(repeats)[:, None]).reshape(-1)
    return np.append(full, repeats * period)


def _quaternions(frames: np.ndarray) -> np.ndarray:
    """(K, 4) sign-continuous quaternions (w, x, y, z) of (K, 3, 3) rotation matrices."""
    from scipy.spatial.transform import Rotation

    quats = Rotation.from_matrix(frames).as_quat()[:, [3, 0, 1, 2]]
    dots = np.einsum("ij,ij->i", quats[1:], quats[:-1])
    quats[1:] *= np.cumprod(np.where(dots < 0, -1.0, 1.0))[:, None]
    return quats


def _set_samples(attr: Usd.Attribute, codes: np.ndarray, values: object) -> None:
    """Author many time samples on the stage's root layer at once."""
    layer = attr.GetStage().GetRootLayer()
    path = attr.GetPath()
    with Sdf.ChangeBlock():
        for code, value in zip(codes.tolist(), values):
            layer.SetTimeSample(path, code, value)


def sample_count(tr: Spin | CatmullRomPath, loop: float, relative_tolerance: float) -> int:
    """How many time samples an animated transform gets over a loop of `loop` seconds."""
    if isinstance(tr, Spin):
        return max(1, math.ceil(SPIN_KEYS_PER_TURN * loop / tr.time - 1e-9)) + 1
    repeats = max(1, math.ceil(loop / tr.time - 1e-9))
    per_loop = len(path_sample_times(tr, relative_tolerance)) - 1
    return (repeats * per_loop + 1) * (2 if tr.align else 1)


def check_sample_budget(
    scene: Scene, relative_tolerance: float, budget: int = MAX_TIME_SAMPLES
) -> None:
    """Refuse a scene whose animations would need more than `budget` time samples in all."""
    loop = scene.loop_duration()
    counts = [(sample_count(tr, loop, relative_tolerance), tr) for _, tr in scene.animations()]
    total = sum(c for c, _ in counts)
    if total <= budget:
        return
    count, worst = max(counts, key=lambda item: item[0])
    raise MeshgenError(
        f"the animation needs {total} time samples, over the limit of {budget}: USD time "
        f"samples do not loop, so this {worst.time:g} s period is repeated over the whole "
        f"{loop:g} s loop (the longest period) with {count} samples; are some times in "
        "milliseconds, or can the longest period be shorter?",
        file=worst.source.file, line=worst.source.line, element=worst.source.element,
    )


def author_transforms(
    xformable: UsdGeom.Xformable,
    transforms: list,
    loop: float,
    tcps: float,
    relative_tolerance: float,
) -> None:
    """One xformOp per scene transform, in the scene's order; animations as time samples."""
    ops = _Ops(xformable)
    for tr in transforms:
        if isinstance(tr, Translate):
            ops.add(UsdGeom.XformOp.TypeTranslate, None).Set(Gf.Vec3d(*tr.offset))
        elif isinstance(tr, Scale):
            ops.add(UsdGeom.XformOp.TypeScale, None).Set(Gf.Vec3d(*tr.factors))
        elif isinstance(tr, Rotate):
            principal = _principal_axis(tr.axis)
            if principal is None:
                ops.add(UsdGeom.XformOp.TypeOrient, None).Set(_quat(tr.axis, tr.angle))
            else:
                k, sign = principal
                ops.add(_ROTATE_OPS[k], None).Set(sign * tr.angle)
        elif isinstance(tr, Spin):
            keys = max(1, math.ceil(SPIN_KEYS_PER_TURN * loop / tr.time - 1e-9))
            steps = np.arange(keys + 1)
            times = steps * (tr.time / SPIN_KEYS_PER_TURN)
            angles = steps * (360.0 / SPIN_KEYS_PER_TURN)
            principal = _principal_axis(tr.axis)
            if principal is None:
                op = ops.add(UsdGeom.XformOp.TypeOrient, "spin")
                values = [_quat(tr.axis, angle) for angle in angles.tolist()]
            else:
                k, sign = principal
                op = ops.add(_ROTATE_OPS[k], "spin")
                values = (sign * angles).tolist()
            _set_samples(op.GetAttr(), times * tcps, values)
        elif isinstance(tr, CatmullRomPath):
            times = _repeat_loop(tr, path_sample_times(tr, relative_tolerance), loop)
            op = ops.add(UsdGeom.XformOp.TypeTranslate, "path")
            _set_samples(op.GetAttr(), times * tcps, Vt.Vec3dArray.FromNumpy(tr.position(times)))
            if tr.align:
                quats = _quaternions(tr.frames(times, FrameState()))
                rot = ops.add(UsdGeom.XformOp.TypeOrient, "align")
                # Gf quaternions are (real, imaginary); Vt.QuatdArray.FromNumpy takes (i, j, k, w)
                _set_samples(rot.GetAttr(), times * tcps,
                             Vt.QuatdArray.FromNumpy(np.ascontiguousarray(quats[:, [1, 2, 3, 0]])))
        else:
            raise MeshgenError(f"cannot export transform {type(tr).__name__} to USD")


# -- materials, lights, camera -----------------------------------------------------------
def _texture_shader(
    stage: Usd.Stage, path: Sdf.Path, asset: str, reader: UsdShade.Shader, scale: tuple
) -> UsdShade.Shader:
    tex = UsdShade.Shader.Define(stage, path)
    tex.CreateIdAttr("UsdUVTexture")
    tex.CreateInput("file", Sdf.ValueTypeNames.Asset).Set(Sdf.AssetPath(asset))
    tex.CreateInput("st", Sdf.ValueTypeNames.Float2).ConnectToSource(
        reader.ConnectableAPI(), "result"
    )
    tex.CreateInput("wrapS", Sdf.ValueTypeNames.Token).Set("repeat")
    tex.CreateInput("wrapT", Sdf.ValueTypeNames.Token).Set("repeat")
    tex.CreateInput("scale", Sdf.ValueTypeNames.Float4).Set(Gf.Vec4f(*scale, 1.0))
    tex.CreateOutput("rgb", Sdf.ValueTypeNames.Float3)
    return tex


def author_material(
    stage: Usd.Stage, path: Sdf.Path, material: Material, texture_asset: str | None
) -> UsdShade.Material:
    """A UsdPreviewSurface material (specular workflow), textured through st when given.

    With a texture, the image is multiplied by the diffuse colour (UsdUVTexture scale),
    and, when the material glows, by the emissive colour too: OpenGL's GL_MODULATE
    multiplies the whole lit colour, emission included, by the texture.
    """
    mat = UsdShade.Material.Define(stage, path)
    mat.GetPrim().SetCustomDataByKey("meshgen:ambient", Gf.Vec3f(*material.ambient))
    mat.GetPrim().SetCustomDataByKey("meshgen:shininess", float(material.shininess))
    surface = UsdShade.Shader.Define(stage, path.AppendChild("PreviewSurface"))
    surface.CreateIdAttr("UsdPreviewSurface")
    diffuse = surface.CreateInput("diffuseColor", Sdf.ValueTypeNames.Color3f)
    emissive = surface.CreateInput("emissiveColor", Sdf.ValueTypeNames.Color3f)
    surface.CreateInput("useSpecularWorkflow", Sdf.ValueTypeNames.Int).Set(1)
    surface.CreateInput("specularColor", Sdf.ValueTypeNames.Color3f).Set(
        Gf.Vec3f(*material.specular)
    )
    surface.CreateInput("roughness", Sdf.ValueTypeNames.Float).Set(material.roughness())
    surface.CreateOutput("surface", Sdf.ValueTypeNames.Token)
    mat.CreateSurfaceOutput().ConnectToSource(surface.ConnectableAPI(), "surface")
    if texture_asset is None:
        diffuse.Set(Gf.Vec3f(*material.diffuse))
        emissive.Set(Gf.Vec3f(*material.emissive))
        return mat
    reader = UsdShade.Shader.Define(stage, path.AppendChild("TexCoordReader"))
    reader.CreateIdAttr("UsdPrimvarReader_float2")
    reader.CreateInput("varname", Sdf.ValueTypeNames.String).Set("st")
    reader.CreateOutput("result", Sdf.ValueTypeNames.Float2)
    tex = _texture_shader(
        stage, path.AppendChild("DiffuseTexture"), texture_asset, reader, material.diffuse
    )
    diffuse.ConnectToSource(tex.ConnectableAPI(), "rgb")
    if any(material.emissive):
        glow = _texture_shader(
            stage, path.AppendChild("EmissiveTexture"), texture_asset, reader, material.emissive
        )
        emissive.ConnectToSource(glow.ConnectableAPI(), "rgb")
    else:
        emissive.Set(Gf.Vec3f(*material.emissive))
    return mat


def _turn_minus_z_to(direction: tuple[float, float, float]) -> Gf.Quatd:
    """The rotation that takes the local -Z axis onto `direction`."""
    d = np.asarray(direction, dtype=np.float64)
    d = d / np.linalg.norm(d)
    return Gf.Rotation(Gf.Vec3d(0.0, 0.0, -1.0), Gf.Vec3d(*d)).GetQuat()


def author_light(stage: Usd.Stage, path: Sdf.Path, light: Light) -> Usd.Prim:
    """A UsdLux light for a course light, placed and turned in its node's frame.

    POINT: SphereLight treatAsPoint at the position. DIRECTIONAL: DistantLight turned so
    that its -Z (the way it shines) is -direction. SPOT: SphereLight treatAsPoint with
    ShapingAPI, shaping:cone:angle = cutoff degrees, turned so that -Z is the direction.
    Intensity 1, exposure 0, colour = the light's diffuse colour.
    """
    if light.kind == "directional":
        lux = UsdLux.DistantLight.Define(stage, path)
    else:
        lux = UsdLux.SphereLight.Define(stage, path)
        lux.CreateTreatAsPointAttr(True)
    lux.CreateIntensityAttr(1.0)
    lux.CreateColorAttr(Gf.Vec3f(*light.diffuse))
    prim = lux.GetPrim()
    prim.SetCustomDataByKey("meshgen:ambient", Gf.Vec3f(*light.ambient))
    prim.SetCustomDataByKey("meshgen:specular", Gf.Vec3f(*light.specular))
    xf = UsdGeom.Xformable(prim)
    if light.kind in ("point", "spot"):
        xf.AddTranslateOp(UsdGeom.XformOp.PrecisionDouble).Set(Gf.Vec3d(*light.position))
    if light.kind == "directional":
        towards = tuple(-c for c in light.direction)
        xf.AddOrientOp(UsdGeom.XformOp.PrecisionDouble).Set(_turn_minus_z_to(towards))
    elif light.kind == "spot":
        xf.AddOrientOp(UsdGeom.XformOp.PrecisionDouble).Set(_turn_minus_z_to(light.direction))
        shaping = UsdLux.ShapingAPI.Apply(prim)
        shaping.CreateShapingConeAngleAttr(float(light.cutoff))
    return prim


def focal_length(fov_degrees: float, aperture: float = CAMERA_APERTURE) -> float:
    """Focal length giving vertical field of view `fov_degrees` for a vertical `aperture`."""
    return aperture / (2.0 * math.tan(math.radians(fov_degrees) / 2.0))


def author_camera(
    stage: Usd.Stage, path: Sdf.Path, camera: Camera, parent_world: np.ndarray
) -> UsdGeom.Camera:
    """A perspective Camera placed by the look-at matrix (relative to its parent prim)."""
    if not 0.0 < camera.fov < 180.0:
        raise MeshgenError(f"camera fov must be in (0, 180) degrees, got {camera.fov}")
    if not 0.0 < camera.near < camera.far:
        raise MeshgenError(f"camera needs 0 < near < far, got near={camera.near} far={camera.far}")
    cam = UsdGeom.Camera.Define(stage, path)
    cam.CreateProjectionAttr(UsdGeom.Tokens.perspective)
    cam.CreateVerticalApertureAttr(CAMERA_APERTURE)
    cam.CreateHorizontalApertureAttr(CAMERA_APERTURE)
    cam.CreateFocalLengthAttr(focal_length(camera.fov))
    cam.CreateClippingRangeAttr(Gf.Vec2f(camera.near, camera.far))
    local = np.linalg.solve(parent_world, camera.matrix())
    cam.AddTransformOp(UsdGeom.XformOp.PrecisionDouble).Set(Gf.Matrix4d(local.T.tolist()))
    return cam


# -- scenes ------------------------------------------------------------------------------
class SceneWriter:
    """Authors a whole Scene: root Xform (defaultPrim) with Prototypes, Materials, nodes."""

    def __init__(
        self,
        stage: Usd.Stage,
        scene: Scene,
        texture_asset: TextureResolver,
        relative_tolerance: float = PATH_TOLERANCE,
        tcps: float = TIME_CODES_PER_SECOND,
        max_samples: int = MAX_TIME_SAMPLES,
    ) -> None:
        check_sample_budget(scene, relative_tolerance, max_samples)
        self.stage = stage
        self.scene = scene
        self.texture_asset = texture_asset
        self.tolerance = relative_tolerance
        self.tcps = tcps
        self.loop = scene.loop_duration()
        self.names = Namer()
        self.prototypes: dict[int, Sdf.Path] = {}
        self.materials: dict[tuple, Sdf.Path] = {}

    def write(self) -> Usd.Prim:
        """Author everything; returns the root prim."""
        root_node = self.scene.root
        root_path = self.names.child(Sdf.Path.absoluteRootPath, root_node.name, "scene")
        self.proto_scope = self.names.child(root_path, "Prototypes", "Prototypes")
        self.material_scope = self.names.child(root_path, "Materials", "Materials")
        camera_path = None
        if self.scene.camera is not None:
            camera_path = self.names.child(root_path, "Camera", "Camera")
        UsdGeom.Xform.Define(self.stage, root_path)
        self.stage.CreateClassPrim(self.proto_scope)
        UsdGeom.Scope.Define(self.stage, self.material_scope)
        root = self._node(root_node, root_path)
        if not self.prototypes:
            self.stage.RemovePrim(self.proto_scope)
        if not self.materials:
            self.stage.RemovePrim(self.material_scope)
        if camera_path is not None:
            author_camera(self.stage, camera_path, self.scene.camera, root_node.local_matrix(0.0))
        set_stage_metadata(self.stage, root, self.loop, self.tcps)
        return root

    def _node(self, node: Node, path: Sdf.Path) -> Usd.Prim:
        xform = UsdGeom.Xform.Define(self.stage, path)
        prim = xform.GetPrim()
        prim.SetDisplayName(node.name)
        author_transforms(xform, node.transforms, self.loop, self.tcps, self.tolerance)
        child_paths = [self.names.child(path, child.name, "group") for child in node.children]
        for model in node.models:
            self._model(model, path)
        for light in node.lights:
            author_light(self.stage, self.names.child(path, f"{light.kind}_light", "light"), light)
        for child, child_path in zip(node.children, child_paths):
            self._node(child, child_path)
        return prim

    def _model(self, model: Model, parent: Sdf.Path) -> None:
        if model.mesh is None:
            raise MeshgenError(
                f"model {model.file!r} has no mesh loaded", file=model.source.file,
                line=model.source.line, element=model.source.element,
            )
        wanted = model.name or Path(model.file).stem
        path = self.names.child(parent, wanted, "model")
        prim = self.stage.DefinePrim(path, "Xform")
        prim.SetDisplayName(model.name or model.file)
        prim.GetReferences().AddInternalReference(self._prototype(model))
        prim.SetInstanceable(True)
        binding = UsdShade.MaterialBindingAPI.Apply(prim)
        binding.Bind(UsdShade.Material(self.stage.GetPrimAtPath(self._material(model))))

    def _prototype(self, model: Model) -> Sdf.Path:
        key = id(model.mesh)
        if key not in self.prototypes:
            name = model.mesh.name or Path(model.file).stem
            path = self.names.child(self.proto_scope, name, "mesh")
            UsdGeom.Xform.Define(self.stage, path)
            author_mesh(self.stage, path.AppendChild("mesh"), model.mesh)
            self.prototypes[key] = path
        return self.prototypes[key]

    def _material(self, model: Model) -> Sdf.Path:
        key = (model.material, None if model.texture is None else str(model.texture))
        if key not in self.materials:
            asset = None
            wanted = "material"
            # a missing texture was already a warning of the scene reader: plain colours then
            if model.texture is not None and Path(model.texture).is_file():
                asset = self.texture_asset(Path(model.texture))
                wanted = Path(model.texture).stem
            path = self.names.child(self.material_scope, wanted, "material")
            author_material(self.stage, path, model.material, asset)
            self.materials[key] = path
        return self.materials[key]
