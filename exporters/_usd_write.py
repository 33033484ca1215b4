"""Authoring meshgen meshes and scenes onto a pxr.Usd stage: prims, transforms, animation samples.

Materials, lights and the camera are exporters._usd_shading's; no file handling here.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
from meshgen.exporters._usd_shading import author_camera, author_light, author_material
from meshgen.scenes.keys import ANIMATION_TOLERANCE, MAX_KEYS, Sampler
from meshgen.scenes.model import Model, Node, Scene
from meshgen.scenes.orientation import axis_angle_quaternions
from meshgen.scenes.transforms import CatmullRomPath, Rotate, Scale, Spin, Translate
from pxr import Gf, Sdf, Tf, Usd, UsdGeom, UsdShade, Vt

from meshgen import geometry
from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh

#: Stage time codes per second (and frames per second) when a scene moves.
TIME_CODES_PER_SECOND = 24.0
#: Most time samples a scene may need in all: USD samples do not loop, so each short
#: period is repeated through the longest (the one cap of meshgen.scenes.keys).
MAX_TIME_SAMPLES = MAX_KEYS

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
    box = geometry.bounds(positions)
    extent = np.zeros((2, 3)) if box is None else box
    prim.CreateExtentAttr(Vt.Vec3fArray.FromNumpy(extent.astype(np.float32)))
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


def _quats(axis: tuple[float, float, float], degrees: object) -> list[Gf.Quatd]:
    """Gf quaternions of turns by each of `degrees` counter-clockwise about `axis`."""
    xyzw = axis_angle_quaternions(axis, np.radians(np.atleast_1d(degrees)))
    return [Gf.Quatd(w, Gf.Vec3d(x, y, z)) for x, y, z, w in xyzw.tolist()]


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


def _set_samples(attr: Usd.Attribute, codes: np.ndarray, values: object) -> None:
    """Author many time samples on the stage's root layer at once, and the sample at t = 0 as
    the attribute's default: the rest pose a reader that ignores time samples shows."""
    layer = attr.GetStage().GetRootLayer()
    path = attr.GetPath()
    first = None
    with Sdf.ChangeBlock():
        for code, value in zip(codes.tolist(), values):
            layer.SetTimeSample(path, code, value)
            if first is None:
                if code != 0:
                    raise MeshgenError(f"an animation's samples start at {code:g}, not 0")
                first = value
    if first is not None:
        attr.Set(first)


def author_transforms(
    xformable: UsdGeom.Xformable, node: Node, keys: Sampler, tcps: float
) -> None:
    """One xformOp per transform of `node`, in the scene's order; animations as time samples
    (from `keys`, whose runs cover the clip by whole steps: USD holds the last sample)."""
    ops = _Ops(xformable)
    for tr in node.transforms:
        if isinstance(tr, Translate):
            ops.add(UsdGeom.XformOp.TypeTranslate, None).Set(Gf.Vec3d(*tr.offset))
        elif isinstance(tr, Scale):
            ops.add(UsdGeom.XformOp.TypeScale, None).Set(Gf.Vec3d(*tr.factors))
        elif isinstance(tr, Rotate):
            principal = _principal_axis(tr.axis)
            if principal is None:
                ops.add(UsdGeom.XformOp.TypeOrient, None).Set(_quats(tr.axis, tr.angle)[0])
            else:
                k, sign = principal
                ops.add(_ROTATE_OPS[k], None).Set(sign * tr.angle)
        elif isinstance(tr, Spin):
            times, angles = keys.spin(node, tr)
            principal = _principal_axis(tr.axis)
            if principal is None:
                op = ops.add(UsdGeom.XformOp.TypeOrient, "spin")
                values = _quats(tr.axis, angles)
            else:
                k, sign = principal
                op = ops.add(_ROTATE_OPS[k], "spin")
                values = (sign * angles).tolist()
            _set_samples(op.GetAttr(), times * tcps, values)
        elif isinstance(tr, CatmullRomPath):
            times = keys.path_times(node, tr)
            op = ops.add(UsdGeom.XformOp.TypeTranslate, "path")
            _set_samples(op.GetAttr(), times * tcps, Vt.Vec3dArray.FromNumpy(tr.position(times)))
            if tr.align:
                # (x, y, z, w), as QuatdArray.FromNumpy takes
                times, quats = keys.aligned(node, tr)
                rot = ops.add(UsdGeom.XformOp.TypeOrient, "align")
                _set_samples(rot.GetAttr(), times * tcps, Vt.QuatdArray.FromNumpy(quats))
        else:
            raise MeshgenError(f"cannot export transform {type(tr).__name__} to USD")



# -- scenes ------------------------------------------------------------------------------
class SceneWriter:
    """Authors a whole Scene: root Xform (defaultPrim) with Prototypes, Materials, nodes."""

    def __init__(
        self,
        stage: Usd.Stage,
        scene: Scene,
        texture_asset: TextureResolver,
        relative_tolerance: float = ANIMATION_TOLERANCE,
        tcps: float = TIME_CODES_PER_SECOND,
        max_samples: int = MAX_TIME_SAMPLES,
        duration: float | None = None,
    ) -> None:
        # USD slerps orient samples and interpolates angles linearly: quarter turns are exact
        self.keys = Sampler(scene, relative_tolerance, duration, exact_spins=True, cover=True,
                            budget=max_samples)
        self.stage = stage
        self.scene = scene
        self.texture_asset = texture_asset
        self.tcps = tcps
        self.loop = self.keys.duration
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
        author_transforms(xform, node, self.keys, self.tcps)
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
