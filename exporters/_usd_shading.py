"""How a USD scene looks: UsdPreviewSurface materials, UsdLux lights and the camera, on a stage."""

from __future__ import annotations

import math

import numpy as np
from meshgen.scenes.model import Camera, Light, Material, light_intensity
from meshgen.scenes.orientation import turn_minus_z_toward
from pxr import Gf, Sdf, Usd, UsdGeom, UsdLux, UsdShade

from meshgen.errors import MeshgenError

#: Aperture (both ways, aspect 1) of the exported camera, in USD's tenths of a scene unit.
CAMERA_APERTURE = 20.955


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


def _orient(direction: object) -> Gf.Quatd:
    """The rotation taking the local -Z axis onto `direction`, as a Gf quaternion."""
    x, y, z, w = turn_minus_z_toward(direction).tolist()
    return Gf.Quatd(w, Gf.Vec3d(x, y, z))


def author_light(stage: Usd.Stage, path: Sdf.Path, light: Light) -> Usd.Prim:
    """A UsdLux light for a course light, placed and turned in its node's frame.

    Kind and cone are Light.drawn()'s (a spot with cutoff 180 is a point light). POINT:
    SphereLight treatAsPoint at the position. DIRECTIONAL: DistantLight turned so that
    its -Z (the way it shines) is -direction. SPOT: SphereLight treatAsPoint with
    ShapingAPI, shaping:cone:angle = the cone in degrees, turned so that -Z is the
    direction. Intensity light_intensity's, exposure 0, colour = the diffuse colour.
    """
    kind, cone = light.drawn()
    if kind == "directional":
        lux = UsdLux.DistantLight.Define(stage, path)
    else:
        lux = UsdLux.SphereLight.Define(stage, path)
        lux.CreateTreatAsPointAttr(True)
    lux.CreateIntensityAttr(light_intensity(picture=False))
    lux.CreateColorAttr(Gf.Vec3f(*light.diffuse))
    prim = lux.GetPrim()
    prim.SetCustomDataByKey("meshgen:ambient", Gf.Vec3f(*light.ambient))
    prim.SetCustomDataByKey("meshgen:specular", Gf.Vec3f(*light.specular))
    xf = UsdGeom.Xformable(prim)
    if kind in ("point", "spot"):
        xf.AddTranslateOp(UsdGeom.XformOp.PrecisionDouble).Set(Gf.Vec3d(*light.position))
    if kind == "directional":
        towards = tuple(-c for c in light.direction)
        xf.AddOrientOp(UsdGeom.XformOp.PrecisionDouble).Set(_orient(towards))
    elif kind == "spot":
        xf.AddOrientOp(UsdGeom.XformOp.PrecisionDouble).Set(_orient(light.direction))
        shaping = UsdLux.ShapingAPI.Apply(prim)
        shaping.CreateShapingConeAngleAttr(float(cone))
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
