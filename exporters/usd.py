"""OpenUSD (.usda, .usdc, .usdz) through usd-core: write meshes and whole scenes, read meshes.

How a scene is written (docs/export.md describes it for users):

- Stage: ``upAxis = "Y"``, ``metersPerUnit = 1``, the root node's Xform is the
  ``defaultPrim``; when anything moves, ``timeCodesPerSecond = framesPerSecond = 24``,
  ``startTimeCode = 0`` and ``endTimeCode`` = 24 x the longest period. A stage time code
  is seconds x 24.
- Nodes: one ``Xform`` per node, named after the node (made a valid identifier,
  ``_1``, ``_2`` … among siblings), the original name kept as the prim's
  ``displayName``; its transforms are ``xformOp``\\ s in the scene's order: translate,
  ``rotateX/Y/Z`` for a rotation about a principal axis (else ``orient``), scale.
- Spin: ``rotateX/Y/Z`` (or ``orient``) time samples every quarter turn, each exact,
  covering the whole loop; both interpolations reproduce the uniform turn between keys.
- Catmull-Rom path: ``xformOp:translate:path`` time samples, segment by segment, dense
  enough that the linear interpolation stays within ``tolerance`` x the diagonal of the
  path's control-point bounding box (default 0.1 %, from the h^2/8 max|p''| bound; the
  tests measure it). ``align`` adds ``xformOp:orient:align`` sampled at the same times
  with the course's frame rule carried forward in time. USD time samples do not loop, so
  a short period is repeated over the whole loop; a scene needing more than
  ``max_samples`` (default 2 million) samples in all is refused, naming the
  heaviest animation's file and line, rather than written as a file of ~100 MB.
- Meshes: each distinct mesh is authored once under ``<root>/Prototypes`` (a ``class``
  prim, so not drawn itself) as ``Xform/mesh``; every model is an instanceable ``Xform``
  referencing it, with its material bound on that prim. A Mesh carries points,
  faceVertexCounts, faceVertexIndices, ``primvars:normals`` and ``primvars:st``
  (texCoord2f, vertex interpolation, lower-left origin as in .3d), extent,
  ``subdivisionScheme = "none"`` and ``orientation = "rightHanded"`` (CCW from outside).
- Materials: ``UsdPreviewSurface`` with ``useSpecularWorkflow = 1``, diffuseColor,
  specularColor, emissiveColor, ``roughness = sqrt(2 / (shininess + 2))`` (shininess
  clamped to OpenGL's 0..128, as the glTF writer does); ambient has no counterpart and
  is kept in the Material's customData. A texture is a
  ``UsdUVTexture`` (wrap repeat) reading ``st`` through ``UsdPrimvarReader_float2``,
  multiplied by the diffuse colour through its ``scale`` (GL_MODULATE); a glowing
  textured material also feeds the texture x emissive into emissiveColor. A texture file
  that does not exist (the scene reader has warned about it) leaves the material plain.
- Lights (UsdLux): POINT -> ``SphereLight`` with ``treatAsPoint``; DIRECTIONAL ->
  ``DistantLight`` turned so that its -Z (the way it shines) is minus the course's
  ``dir`` (which points towards the light); SPOT -> ``SphereLight`` with ``ShapingAPI``,
  ``shaping:cone:angle`` = cutoff in degrees, -Z turned onto ``dir``.
  Intensity mapping (the same as the glTF writer's): OpenGL's fixed-function lights have
  no physical units, so every light is written with intensity 1 (exposure 0) and colour =
  the light's diffuse colour; its ambient and specular colours go into customData.
- Camera: a perspective ``Camera`` with apertures 20.955 (aspect 1) and
  focalLength = aperture / (2 tan(fov / 2)) for the vertical fov, clippingRange
  (near, far), placed by the look-at matrix (``xformOp:transform``).
- ``.usdz``: the stage (as .usdc) and copies of its textures, zipped by
  ``UsdUtils.CreateNewUsdzPackage``; images other than PNG/JPEG are converted to PNG.
  In .usda/.usdc textures are referenced by a path relative to the written file.

Every file is written to a temporary name beside the target and renamed into place.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

from meshgen.exporters._finite import require_finite
from meshgen.exporters._usd_read import read_stage_mesh, usd_message
from meshgen.exporters._usd_write import (
    MAX_TIME_SAMPLES,
    TIME_CODES_PER_SECOND,
    SceneWriter,
    author_single_mesh,
)
from meshgen.exporters.format import ATTRIBUTES, Format
from meshgen.scenes.keys import ANIMATION_TOLERANCE
from pxr import Sdf, Usd, UsdUtils

from meshgen.errors import MeshgenError
from meshgen.fileio import atomic_path
from meshgen.mesh import Mesh

EXTENSIONS = (".usda", ".usdc", ".usdz", ".usd")
#: Image types a .usdz may hold as they are (others are converted to PNG).
USDZ_IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg")

__all__ = ["ANIMATION_TOLERANCE", "EXTENSIONS", "read_mesh", "write_mesh", "write_scene"]


def _check_suffix(path: Path, container: str | None = None) -> str:
    """The kind of USD file `path` is written as: `container` when given, else the name's
    extension."""
    suffix = (container or path.suffix).lower()
    if suffix not in EXTENSIONS:
        raise MeshgenError(f"not a USD file name (use one of {', '.join(EXTENSIONS)}, or give "
                           "the format: --to usda, usdc or usdz)", file=path)
    return suffix


def _save_new_stage(path: Path, author: object) -> None:
    """Create a stage at `path`, let `author(stage)` fill it, save it."""
    try:
        stage = Usd.Stage.CreateNew(str(path))
    except Exception as exc:  # pxr raises Tf.ErrorException, whose text spans many lines
        raise MeshgenError(f"usd-core could not create the stage ({usd_message(exc)})",
                           file=path) from None
    if stage is None:
        raise MeshgenError("usd-core could not create the stage", file=path)
    author(stage)
    try:
        stage.GetRootLayer().Save()
    except Exception as exc:  # (one that cannot make its own temporary file, say)
        raise MeshgenError(f"usd-core could not save the stage ({usd_message(exc)})",
                           file=path) from None
    del stage


def _relative_asset(texture: Path, folder: Path) -> str:
    """A texture's path relative to `folder`, as a USD file-relative asset path."""
    if not texture.is_file():
        raise MeshgenError("texture file not found", file=texture)
    try:
        rel = os.path.relpath(texture.resolve(), folder.resolve())
    except ValueError:  # another drive on Windows
        return texture.resolve().as_posix()
    rel = Path(rel).as_posix()
    return rel if rel.startswith("../") else f"./{rel}"


class _Packager:
    """Copies textures into a staging folder for a .usdz, PNG-converting exotic formats."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.names: dict[Path, str] = {}

    def asset(self, texture: Path) -> str:
        source = texture.resolve()
        if source in self.names:
            return self.names[source]
        if not source.is_file():
            raise MeshgenError("texture file not found", file=texture)
        target_dir = self.folder / "textures"
        target_dir.mkdir(exist_ok=True)
        suffix = source.suffix.lower() if source.suffix.lower() in USDZ_IMAGE_SUFFIXES else ".png"
        stem, k = source.stem, 1
        while (target_dir / f"{stem}{suffix}").exists():
            stem, k = f"{source.stem}_{k}", k + 1
        target = target_dir / f"{stem}{suffix}"
        if suffix == source.suffix.lower():
            shutil.copyfile(source, target)
        else:
            from PIL import Image

            try:
                with Image.open(source) as image:
                    image.save(target, format="PNG")
            except OSError as exc:
                raise MeshgenError(f"cannot convert texture to PNG: {exc}", file=texture) from None
        self.names[source] = f"./textures/{target.name}"
        return self.names[source]


def _package(stage_file: Path, target: Path) -> None:
    """Zip a stage and its dependencies into `target` (atomically)."""
    with atomic_path(target, ".usdz") as tmp:
        if not UsdUtils.CreateNewUsdzPackage(Sdf.AssetPath(str(stage_file)), str(tmp)):
            raise MeshgenError("usd-core could not write the .usdz package", file=target)


def _check_utf8(path: Path, verb: str = "write") -> None:
    """usd-core takes a layer's path as UTF-8 text only: a path with bytes that are not
    UTF-8 (lone surrogates, as Python decodes such a name) is refused here, by its name,
    rather than by usd-core about the temporary file."""
    from meshgen.words import is_utf8

    if not is_utf8(str(path.absolute())):
        advice = "give the output another name" if verb == "write" else "rename it"
        raise MeshgenError(f"usd-core cannot {verb} a file whose path is not UTF-8 text; "
                           f"{advice}", file=path)


def write_mesh(mesh: Mesh, path: str | Path, *, container: str | None = None) -> None:
    """Write one mesh as a stage: an Xform (the defaultPrim) holding one Mesh (as the
    `container` kind of USD file, else the one the extension names)."""
    path = Path(path)
    suffix = _check_suffix(path, container)
    _check_utf8(path)
    require_finite(mesh, path, f"a {suffix}")
    name = mesh.name or path.stem

    def author(stage: Usd.Stage) -> None:
        author_single_mesh(stage, mesh, name)

    if suffix == ".usdz":
        with tempfile.TemporaryDirectory(prefix="meshgen-usdz-") as folder:
            inner = Path(folder) / f"{Path(name).stem or 'mesh'}.usdc"
            _save_new_stage(inner, author)
            _package(inner, path)
        return
    with atomic_path(path, suffix) as tmp:
        _save_new_stage(tmp, author)


def write_scene(
    scene: object,
    path: str | Path,
    *,
    tolerance: float = ANIMATION_TOLERANCE,
    time_codes_per_second: float = TIME_CODES_PER_SECOND,
    max_samples: int = MAX_TIME_SAMPLES,
    container: str | None = None,
    duration: float | None = None,
) -> None:
    """Write a whole scene: nodes, instanced meshes, materials, lights, camera, animation.

    `tolerance` is the largest distance any vertex may stray from meshgen's evaluation of
    the animation, as a fraction of the diagonal of the scene's bounding box at t = 0;
    `duration` the clip's length in seconds (default one loop, the longest period);
    `max_samples` the most time samples the whole animation may take (docs/export.md).
    """
    path = Path(path)
    suffix = _check_suffix(path, container)
    _check_utf8(path)
    for mesh in getattr(scene, "meshes", list)():
        require_finite(mesh, path, f"a {suffix}")
    if not tolerance > 0:
        raise MeshgenError(f"the animation tolerance must be > 0, got {tolerance}")
    if suffix == ".usdz":
        with tempfile.TemporaryDirectory(prefix="meshgen-usdz-") as folder:
            packager = _Packager(Path(folder))
            inner = Path(folder) / f"{path.stem or 'scene'}.usdc"

            def author_packaged(stage: Usd.Stage) -> None:
                SceneWriter(
                    stage, scene, packager.asset, tolerance, time_codes_per_second, max_samples,
                    duration,
                ).write()

            _save_new_stage(inner, author_packaged)
            _package(inner, path)
        return
    folder = path.parent if str(path.parent) else Path(".")

    def author(stage: Usd.Stage) -> None:
        SceneWriter(
            stage, scene, lambda tex: _relative_asset(tex, folder), tolerance,
            time_codes_per_second, max_samples, duration,
        ).write()

    with atomic_path(path, suffix) as tmp:
        _save_new_stage(tmp, author)


def read_mesh(path: str | Path, *, allow_outside: bool = False) -> Mesh:
    """Read every visible Mesh of a stage as one triangulated Mesh in world space.

    Polygons are fan-triangulated; normals (primvars:normals or normals) and st are kept
    when present; faceVarying/uniform/constant primvars split vertices where they differ.
    Meshes without normals among ones with get area-weighted ones; uvs are kept only
    when every mesh has them. Layers it composes are read only from its folder unless
    `allow_outside`.
    """
    path = Path(path)
    _check_utf8(path, "read")
    if path.suffix.lower() not in EXTENSIONS:
        raise MeshgenError(
            f"usd-core opens a stage by its extension, and {path.suffix or 'no extension'!r} "
            f"is none of {', '.join(EXTENSIONS)}: rename the file to one of them", file=path)
    if not path.is_file():
        raise MeshgenError("no such file", file=path)
    return read_stage_mesh(path, allow_outside=allow_outside)


FORMATS = (
    Format(
        name="usd",
        extensions=EXTENSIONS,
        read_mesh=read_mesh,
        write_mesh=write_mesh,
        write_scene=write_scene,
        description="OpenUSD stage (.usda text, .usdc crate, .usdz package)",
        keeps=frozenset(ATTRIBUTES),  # measured by meshgen.pipeline.preservation
        containers=True,
    ),
)
