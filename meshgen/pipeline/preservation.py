"""What a conversion between two formats preserves, measured: a reference mesh or scene is
written in the source format, converted with `convert_file`, and the output is read back
with independent readers (pygltflib for glTF, usd-core for USD, the scene reader for XML)
and compared with the reference. Feeds the README's table; prints nothing.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from meshgen.mesh import Mesh
from meshgen.pipeline.convert import Options, convert_file, flatten_scene

SCENE_ATTRIBUTES = ("hierarchy", "animations", "materials", "textures", "lights")
MESH_ATTRIBUTES = ("positions", "normals", "uvs")
ALL_ATTRIBUTES = MESH_ATTRIBUTES + SCENE_ATTRIBUTES

#: the reference scene's red diffuse colour, looked for in the converted materials
REFERENCE_DIFFUSE = (0.9, 0.1, 0.1)

REFERENCE_XML = """<scene>
  <lights>
    <light type="POINT" posX="0" posY="10" posZ="0"/>
  </lights>
  <group>
    <translate X="1" Y="0" Z="0"/>
    <models>
      <model file="ball.{ext}" texture="checker.png" diffR="0.9" diffG="0.1" diffB="0.1"/>
    </models>
    <group>
      <rotate time="4" axisX="0" axisY="1" axisZ="0"/>
      <translate X="3" Y="0" Z="0"/>
      <models>
        <model file="ball.{ext}" texture="checker.png" diffR="0.9" diffG="0.1" diffB="0.1"/>
      </models>
    </group>
  </group>
</scene>
"""


@dataclass(frozen=True)
class Preservation:
    """One measured pair: for each attribute True (kept), False (lost) or None (the source
    format cannot hold it, so there is nothing to lose)."""

    source: str
    target: str
    kept: dict[str, bool | None]

    def lost(self) -> list[str]:
        """Attributes the source held and the target lost."""
        return [a for a, v in self.kept.items() if v is False]


def reference_mesh() -> Mesh:
    """A small sphere with normals and uvs inside (0, 1) whose values are all distinct."""
    from meshgen.shapes import sphere

    s = sphere(1.0, 12, 6)
    return s.replace(uvs=0.1 + 0.8 * s.uvs, name="ball")


def extension_for(name: str) -> str:
    """The file extension a format name or extension stands for ("glb" -> ".glb")."""
    from meshgen import exporters
    fmt = exporters.format_for(Path("x"), name)
    wanted = "." + name.lower().lstrip(".")
    return wanted if wanted in fmt.extensions else fmt.extensions[0]


def _is_scene_format(name: str) -> bool:
    return name.lower().lstrip(".") in ("xml", "scene")


def write_reference(source: str, folder: Path) -> Path:
    """Write the reference in format `source` into `folder`; return the file to convert.

    A scene source is the reference scene XML (nested groups, a spin, a red textured
    material, a point light) whose model is the reference mesh as PLY.
    """
    from meshgen import exporters
    folder.mkdir(parents=True, exist_ok=True)
    if _is_scene_format(source):
        exporters.write_mesh(reference_mesh(), folder / "ball.ply")
        from PIL import Image

        checker = (np.indices((8, 8)).sum(axis=0) % 2 * 255).astype(np.uint8)
        Image.fromarray(checker).convert("RGB").save(folder / "checker.png")
        path = folder / "reference.xml"
        path.write_text(REFERENCE_XML.format(ext="ply"))
        return path
    path = folder / f"reference{extension_for(source)}"
    exporters.write_mesh(reference_mesh(), path)
    return path


# -- comparing meshes ---------------------------------------------------------------------------


def _corner_rows(mesh: Mesh, attrs: tuple[str, ...]) -> np.ndarray:
    columns = [getattr(mesh, a).astype(np.float64)[mesh.triangles.reshape(-1)] for a in attrs]
    return np.concatenate(columns, axis=1)


def _same_corners(a: Mesh, b: Mesh, attrs: tuple[str, ...], tol: float) -> bool:
    """Corner by corner equal (in the same triangle order, or after sorting the corners)."""
    if a.triangle_count != b.triangle_count or any(
        getattr(m, x) is None for m in (a, b) for x in attrs
    ):
        return False
    ra, rb = _corner_rows(a, attrs), _corner_rows(b, attrs)
    if np.allclose(ra, rb, atol=tol, rtol=0):
        return True
    # another triangle order or rotated corners: compare the sorted corners
    sa = ra[np.lexsort(np.round(ra / (10 * tol)).T[::-1])]
    sb = rb[np.lexsort(np.round(rb / (10 * tol)).T[::-1])]
    return bool(np.allclose(sa, sb, atol=tol, rtol=0))


def mesh_kept(reference: Mesh, found: Mesh) -> set[str]:
    """The mesh attributes of `reference` that `found` carries with the same values."""
    tol = 1e-5 * max(reference.diagonal(), 1.0)
    kept: set[str] = set()
    if _same_corners(reference, found, ("positions",), tol):
        kept.add("positions")
        for attr, attr_tol in (("normals", 1e-4), ("uvs", 1e-5)):
            if _same_corners(reference, found, ("positions", attr), max(tol, attr_tol)):
                kept.add(attr)
    return kept


# -- scene probes (independent readers) ---------------------------------------------------------


def _close(a: Iterable[float], b: Iterable[float], tol: float = 1e-3) -> bool:
    return bool(np.allclose(list(a)[:3], list(b)[:3], atol=tol))


def probe_gltf(path: Path) -> set[str]:
    """Scene attributes a .gltf/.glb holds, read with pygltflib."""
    from pygltflib import GLTF2

    gltf = GLTF2().load(str(path))
    found: set[str] = set()
    if any(node.children for node in gltf.nodes or []):
        found.add("hierarchy")
    if gltf.animations:
        found.add("animations")
    for material in gltf.materials or []:
        pbr = material.pbrMetallicRoughness
        if pbr is not None and pbr.baseColorFactor and _close(pbr.baseColorFactor,
                                                               REFERENCE_DIFFUSE):
            found.add("materials")
        if pbr is not None and pbr.baseColorTexture is not None and gltf.images:
            found.add("textures")
    lights = (gltf.extensions or {}).get("KHR_lights_punctual", {}).get("lights", [])
    if lights:
        found.add("lights")
    return found


def probe_usd(path: Path) -> set[str]:
    """Scene attributes a USD stage holds, read with usd-core."""
    from pxr import Usd, UsdGeom, UsdLux, UsdShade

    stage = Usd.Stage.Open(str(path))
    found: set[str] = set()
    for prim in stage.Traverse():
        if prim.IsA(UsdGeom.Xformable) and any(
            child.IsA(UsdGeom.Xformable) for child in prim.GetChildren()
        ) and prim.GetParent() and prim.GetParent().IsA(UsdGeom.Xformable):
            found.add("hierarchy")
        if any(attr.GetNumTimeSamples() > 1 for attr in prim.GetAttributes()):
            found.add("animations")
        if prim.IsA(UsdShade.Shader):
            shader = UsdShade.Shader(prim)
            kind = shader.GetIdAttr().Get()
            if kind == "UsdPreviewSurface":
                diffuse = shader.GetInput("diffuseColor")
                value = diffuse.Get() if diffuse else None
                if value is not None and _close(value, REFERENCE_DIFFUSE):
                    found.add("materials")
            elif kind == "UsdUVTexture":
                found.add("textures")
                # a textured diffuse colour is the texture's scale (UsdUVTexture inputs:scale)
                scale = shader.GetInput("scale")
                value = scale.Get() if scale else None
                if value is not None and _close(value, REFERENCE_DIFFUSE):
                    found.add("materials")
        if prim.HasAPI(UsdLux.LightAPI):
            found.add("lights")
    return found


def probe_scene_xml(path: Path) -> set[str]:
    """Scene attributes a scene XML (and the files it names) holds, read with scenes."""
    from meshgen import exporters
    from meshgen.pipeline.convert import scene_attributes
    from meshgen.scenes import read_scene

    scene = read_scene(path, mesh_loader=exporters.read_mesh)
    return scene_attributes(scene) & set(SCENE_ATTRIBUTES)


#: format name -> reader of the scene attributes its files hold (others hold none)
SCENE_PROBES: dict[str, Callable[[Path], set[str]]] = {
    "gltf": probe_gltf,
    "glb": probe_gltf,
    "usd": probe_usd,
    "usda": probe_usd,
    "usdc": probe_usd,
    "usdz": probe_usd,
    "xml": probe_scene_xml,
}


def _probe_key(path: Path) -> str:
    return path.suffix.lower().lstrip(".")


def probe(path: Path, reference: Mesh) -> set[str]:
    """Every attribute `path` holds: mesh ones compared with `reference`, scene ones probed."""
    from meshgen import exporters
    found: set[str] = set()
    key = _probe_key(path)
    if key == "xml":
        from meshgen.scenes import read_scene

        scene = read_scene(path, mesh_loader=exporters.read_mesh)
        found |= mesh_kept(reference, flatten_scene(scene))
    else:
        try:
            found |= mesh_kept(reference, exporters.read_mesh(path))
        except Exception:  # a format meshgen writes but cannot read back: nothing measured
            pass
    scene_probe = SCENE_PROBES.get(key)
    if scene_probe is not None:
        found |= scene_probe(path)
    return found


def _reference_for(source_file: Path) -> Mesh:
    """What the mesh attributes are compared with: the reference mesh, or for a scene source
    the reference scene flattened at t = 0 (what a one-mesh output should contain)."""
    if _probe_key(source_file) == "xml":
        from meshgen import exporters
        from meshgen.scenes import read_scene

        return flatten_scene(read_scene(source_file, mesh_loader=exporters.read_mesh))
    return reference_mesh()


def measure(source: str, target: str, folder: Path) -> Preservation:
    """Convert the reference from format `source` to `target` in `folder`; what survived."""
    src_dir, dst_dir = folder / "source", folder / "target"
    source_file = write_reference(source, src_dir)
    dst_dir.mkdir(parents=True, exist_ok=True)
    if _is_scene_format(target):
        target_file = dst_dir / "reference.xml"
        convert_to_folder = True
    else:
        target_file = dst_dir / f"reference{extension_for(target)}"
        convert_to_folder = False
    reference = _reference_for(source_file)
    held = probe(source_file, reference)
    if convert_to_folder:
        from meshgen.pipeline.convert import convert_scene_to_folder

        convert_scene_to_folder(source_file, dst_dir, Options(to_format="3d"))
    else:
        convert_file(source_file, target_file, Options())
    survived = probe(target_file, reference)
    kept = {a: (a in survived) if a in held else None for a in ALL_ATTRIBUTES}
    return Preservation(source, target, kept)


def markdown_table(results: Iterable[Preservation]) -> str:
    """A Markdown table: one row per format pair, one column per attribute (yes / no / -)."""
    header = "| from | to | " + " | ".join(ALL_ATTRIBUTES) + " |"
    rule = "|" + "---|" * (len(ALL_ATTRIBUTES) + 2)
    rows = [header, rule]
    mark = {True: "yes", False: "**no**", None: "-"}
    for r in results:
        rows.append(f"| {r.source} | {r.target} | "
                    + " | ".join(mark[r.kept[a]] for a in ALL_ATTRIBUTES) + " |")
    return "\n".join(rows) + "\n"


#: The pairs the README's table shows: a mesh (.3d) and a scene (.xml) into every format
#: meshgen can read back, and the two scene formats into each other.
README_PAIRS = [
    *(("3d", t) for t in ("3d", "obj", "stl", "ply", "off", "glb", "gltf", "usda", "usdc", "usdz")),
    *(("xml", t) for t in ("xml", "3d", "obj", "ply", "stl", "glb", "gltf", "usda", "usdc",
                           "usdz")),
    ("glb", "usdc"),
    ("usdc", "glb"),
]


def readme_table(folder: Path) -> str:
    """The README's preservation table, measured now in `folder`."""
    return markdown_table(measure(s, t, folder / f"{s}-{t}") for s, t in README_PAIRS)


if __name__ == "__main__":  # `python -m meshgen.pipeline.preservation`: print the table
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        print(readme_table(Path(tmp)), end="")
