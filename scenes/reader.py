"""The course's scene XML, both dialects (docs/formats.md section 3), read into a Scene.

`<scene>` is the 2020/21 dialect (the seed's, phase 1 files with bare models included),
`<world>` the 2021/22 one; the root element decides. Extensions real course files carry
are accepted with a warning in `Scene.warnings` (each naming file, line and element);
anything that would lose or invent data is a MeshgenError naming file and line.

Node names are given by scenes.names; the dialects' attribute spellings are in
scenes.dialects.

Model files: resolved relative to the scene file's folder; a model or texture path that
leaves that folder is refused unless `allow_outside`. Without a `mesh_loader` (and without
`generate_missing`) no file besides the XML is opened: models keep `mesh=None`. With a
loader every model file is loaded once (models naming the same file share one Mesh), a
missing model file is an error, and so is a texture that is missing or not a readable
image (with `missing_textures="warn"` a missing one is a warning and the model is drawn
without it; an unreadable one is always an error). With `generate_missing`
a missing model file whose element carries a generator comment is made in memory by
`generator` (default: scenes.generators.course_mesh); scenes.paths confines the paths,
scenes.textures checks the images, scenes.meshes loads and makes the meshes.

Material defaults are OpenGL's (diffuse 0.8, ambient 0.2, specular 0, emissive 0,
shininess 0), except that a model with a specular colour and no shininess gets 128 (the
seed's rule). A colour given in part takes 0 for its missing components.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from meshgen.scenes import generators
from meshgen.scenes._xml import Comment, Element, parse_xml
from meshgen.scenes.dialects import TABLES, model_table
from meshgen.scenes.meshes import Generator, MeshLoader, ModelMeshes
from meshgen.scenes.model import Camera, Color, Light, Material, Model, Node, Scene
from meshgen.scenes.names import name_groups
from meshgen.scenes.paths import Confinement, Resolved
from meshgen.scenes.textures import MISSING_TEXTURES, MissingTextureError, check_texture
from meshgen.scenes.transform_xml import TransformReader
from meshgen.scenes.values import Attributes

from meshgen.errors import MeshgenError

__all__ = ["Generator", "MeshLoader", "read_scene"]


class _Reader(TransformReader):
    """One scene file's elements read into a Scene."""

    def __init__(
        self,
        path: Path,
        mesh_loader: MeshLoader | None,
        allow_outside: bool,
        generate_missing: bool,
        generator: Generator | None,
        missing_textures: str = "error",
    ) -> None:
        if missing_textures not in MISSING_TEXTURES:
            raise ValueError(
                f"missing_textures must be 'error' or 'warn', not {missing_textures!r}"
            )
        super().__init__(str(path))
        self.missing_textures = missing_textures
        self.path = path
        self.confinement = Confinement.beside(path, allow_outside)
        self.loader = mesh_loader
        self.meshes = ModelMeshes(self, mesh_loader, generate_missing, generator, self.resolve)
        self.dialect = "scene"
        self.siblings: dict[int, generators.Siblings] = {}
        self.resolved: dict[tuple[str, str, Path | None], Resolved] = {}

    # -- files ------------------------------------------------------------------------
    def check_texture(self, el: Element, texture: str, path: Path) -> None:
        """Refuse a texture that is missing (or warn) or is not an image Pillow can decode."""
        try:
            check_texture(path, texture)
        except MissingTextureError as exc:
            if self.missing_textures == "warn":
                self.warn(el, exc.message)
                return
            raise self.error(el, exc.message) from None
        except MeshgenError as exc:
            raise self.error(el, exc.message) from None

    def resolve(self, el: Element, file: str, what: str, base: Path | None = None) -> Path:
        """The path of a model file, texture or `.patch` file, confined to the scene's folder
        (`base`: the folder a relative name starts in, if not the scene's)."""
        key = (file, what, base)
        resolved = self.resolved.get(key)
        if resolved is None:  # (resolving walks the file system: once per distinct name)
            try:
                resolved = self.confinement.resolve(file, what, base)
            except MeshgenError as exc:
                raise self.error(el, exc.message) from None
            self.resolved[key] = resolved
        if resolved.warning:
            self.warn(el, resolved.warning)
        return resolved.path

    # -- document ----------------------------------------------------------------------
    def read(self, root: Element) -> Scene:
        if root.tag not in ("scene", "world"):
            raise self.error(
                root,
                f"unknown scene root <{root.tag}>: expected <scene> (2020/21) or <world> (2021/22)",
            )
        self.dialect = root.tag
        for name, value in root.attrib.items():
            self.warn(root, f"unknown attribute {name}={value!r} ignored")
        scene = Scene(root=Node(name="scene", source=self.source(root)), path=self.path,
                      dialect=self.dialect, warnings=self.warnings)
        node = scene.root
        groups: list[Element] = []
        for child in root.elements():
            tag = child.tag
            if tag == "group":
                groups.append(child)
            elif tag == "lights":
                node.lights.extend(self.lights(child))
            elif tag == "camera":
                if scene.camera is not None:
                    raise self.error(child, "a scene has one <camera>")
                scene.camera = self.camera(child)
            elif tag == "model":
                if self.dialect == "world":
                    self.warn(child, "a bare <model> under <world> is the 2020/21 phase 1 form")
                node.models.append(self.model(child, root.children))
            elif tag == "models":
                node.models.extend(self.models(child))
            else:
                self.warn(child, f"unknown element <{tag}> ignored")
        node.children.extend(self.groups(root, groups))
        self.check_periods()
        return scene

    def groups(self, parent: Element, groups: list[Element]) -> list[Node]:
        """The child groups of `parent`, named (scenes.names)."""
        nodes = [self.group(g) for g in groups]
        name_groups(parent, groups, nodes)
        return nodes

    def group(self, el: Element) -> Node:
        node = Node(source=self.source(el))
        for name, value in el.attrib.items():
            if name != "name":
                self.warn(el, f"unknown attribute {name}={value!r} ignored")
        groups: list[Element] = []
        colour: tuple[Element, Color] | None = None
        transforms_seen = False
        for child in el.elements():
            tag = child.tag
            if tag in ("translate", "rotate", "scale"):
                if self.dialect == "world":
                    self.warn(child, f"<{tag}> outside <transform> is the 2020/21 form")
                node.transforms.append(self.transform(child))
            elif tag == "transform":
                if self.dialect == "scene":
                    self.warn(child, "<transform> is the 2021/22 form; read as in 2021/22")
                if transforms_seen:
                    self.warn(child, "a second <transform> in one group; its transforms follow")
                transforms_seen = True
                for name, value in child.attrib.items():
                    self.warn(child, f"unknown attribute {name}={value!r} ignored")
                for item in child.elements():
                    if item.tag in ("translate", "rotate", "scale"):
                        node.transforms.append(self.transform(item))
                    else:
                        self.warn(item, f"unknown element <{item.tag}> in <transform> ignored")
            elif tag == "models":
                node.models.extend(self.models(child))
            elif tag == "model":
                self.warn(child, "a <model> directly in a <group> belongs inside <models>")
                node.models.append(self.model(child, el.children))
            elif tag == "lights":
                node.lights.extend(self.lights(child))
            elif tag == "group":
                groups.append(child)
            elif tag in ("colour", "color"):
                colour = (child, self.group_colour(child))
            else:
                self.warn(child, f"unknown element <{tag}> ignored")
        if colour is not None:
            for model in node.models:
                if model.material.diffuse == Material().diffuse:
                    model.material = _replace_material(model.material, diffuse=colour[1])
        node.children.extend(self.groups(el, groups))
        return node

    def group_colour(self, el: Element) -> Color:
        table = {"R": ("r", None), "G": ("g", None), "B": ("b", None)}
        attrs = self.attributes(el, table)
        values = [self.get(el, attrs, key, 0.0) for key in "rgb"]
        scaled = any(v > 1.0 for v in values)
        if scaled:
            values = [v / 255.0 for v in values]
        self.warn(
            el,
            f"<{el.tag}> in a group is an extension; used as the diffuse colour of the "
            "group's models" + (" (0..255 values scaled to 0..1)" if scaled else ""),
        )
        return self.clamped(el, el.tag, values)

    # -- lights and camera -------------------------------------------------------------
    def lights(self, el: Element) -> list[Light]:
        out = []
        for name, value in el.attrib.items():
            self.warn(el, f"unknown attribute {name}={value!r} ignored")
        for child in el.elements():
            if child.tag != "light":
                self.warn(child, f"unknown element <{child.tag}> in <lights> ignored")
                continue
            out.append(self.light(child))
        return out

    def light(self, el: Element) -> Light:
        attrs = self.attributes(el, TABLES[self.dialect, "light"])
        if "type" not in attrs:
            raise self.error(el, "a <light> needs type= (point, directional or spot)")
        kind = attrs["type"][1].strip().lower()
        if kind not in ("point", "directional", "spot"):
            raise self.error(
                el, f"unknown light type {attrs['type'][1]!r} (point, directional, spot)"
            )
        options: dict = {}
        if any(k in attrs for k in ("posx", "posy", "posz")):
            options["position"] = self.vector(el, attrs, "pos", 0.0)
        if any(k in attrs for k in ("dirx", "diry", "dirz")) or kind != "point":
            options["direction"] = self.vector(el, attrs, "dir", 0.0)
        if kind == "spot" and "cutoff" not in attrs:
            self.warn(el, "a spot light without cutoff= lights every direction (OpenGL's 180)")
        if "cutoff" in attrs:
            cutoff = self.number(el, *attrs["cutoff"])
            if not (0.0 <= cutoff <= 90.0 or cutoff == 180.0):
                raise self.error(el, f"cutoff={cutoff:g}: a spot cutoff is 0..90 degrees or 180")
            options["cutoff"] = cutoff
        defaults = Light(kind="point")
        for meaning in ("diffuse", "ambient", "specular"):
            value, given = self.colour(el, attrs, meaning, getattr(defaults, meaning))
            if given:
                options[meaning] = value
        if "emissive0" in attrs or "emissive1" in attrs or "emissive2" in attrs:
            self.warn(el, "an emissive colour on a light is ignored")
        try:
            return Light(kind=kind, source=self.source(el), **options)
        except MeshgenError as exc:
            raise self.error(el, exc.message) from None

    def camera(self, el: Element) -> Camera:
        options: dict = {}
        for name, value in el.attrib.items():
            self.warn(el, f"unknown attribute {name}={value!r} ignored")
        for child in el.elements():
            if child.tag in ("position", "lookAt", "up"):
                attrs = self.attributes(child, TABLES[self.dialect, "camera-vector"])
                key = {"position": "position", "lookAt": "look_at", "up": "up"}[child.tag]
                options[key] = self.vector(child, attrs, "", 0.0)
            elif child.tag == "projection":
                table = {"fov": ("fov", None), "near": ("near", None), "far": ("far", None)}
                attrs = self.attributes(child, table)
                for key in ("fov", "near", "far"):
                    if key in attrs:
                        options[key] = self.number(child, *attrs[key])
                fov = options.get("fov", Camera.fov)
                near, far = options.get("near", Camera.near), options.get("far", Camera.far)
                if not 0 < fov < 180:
                    raise self.error(child, f"fov={fov:g}: the field of view is 0..180 degrees")
                if not 0 < near < far:
                    raise self.error(child, f"near={near:g} far={far:g}: need 0 < near < far")
            else:
                self.warn(child, f"unknown element <{child.tag}> in <camera> ignored")
        camera = Camera(source=self.source(el), **options)
        try:
            camera.matrix()
        except MeshgenError as exc:
            raise self.error(el, exc.message) from None
        return camera

    # -- models ------------------------------------------------------------------------
    def models(self, el: Element) -> list[Model]:
        for name, value in el.attrib.items():
            self.warn(el, f"unknown attribute {name}={value!r} ignored")
        out = []
        for child in el.elements():
            if child.tag != "model":
                self.warn(child, f"unknown element <{child.tag}> in <models> ignored")
                continue
            out.append(self.model(child, el.children))
        return out

    def model(self, el: Element, siblings: list[Element | Comment]) -> Model:
        attrs = self.attributes(el, model_table(self.dialect))
        if "file" not in attrs or not attrs["file"][1].strip():
            raise self.error(el, "a <model> needs file= naming its mesh file")
        file = attrs["file"][1].strip()
        texture_el: Element = el
        texture = attrs["texture"][1].strip() if "texture" in attrs else None
        colour_el: Element | None = None
        for child in el.elements():
            if child.tag == "texture":
                if self.dialect == "scene":
                    self.warn(child, "<texture> in <model> is the 2021/22 form")
                tattrs = self.attributes(child, {"file": ("file", None)})
                if "file" not in tattrs or not tattrs["file"][1].strip():
                    raise self.error(child, "a <texture> needs file= naming its image")
                if texture is not None:
                    raise self.error(child, "the model has two textures")
                texture, texture_el = tattrs["file"][1].strip(), child
            elif child.tag in ("color", "colour"):
                if self.dialect == "scene":
                    self.warn(child, f"<{child.tag}> in <model> is the 2021/22 form")
                colour_el = child
            else:
                self.warn(child, f"unknown element <{child.tag}> in <model> ignored")
        material = self.material(el, attrs, colour_el)
        path = self.resolve(el, file, "model file")
        texture_path = None
        if texture:
            texture_path = self.resolve(texture_el, texture, "texture")
            if self.loader is not None:
                self.check_texture(texture_el, texture, texture_path)
        key = id(siblings)
        if key not in self.siblings:  # (the tree, and so each list, lives as long as self)
            self.siblings[key] = generators.Siblings(siblings)
        generator = generators.generator_comment(el, file, self.siblings[key])
        expect, known = self.expectations(el, attrs)
        model = Model(
            file=file,
            path=path,
            material=material,
            texture=texture_path,
            name=el.attrib.get("name"),
            source=self.source(el),
            generator=generator,
            expect=expect,
            known=known,
        )
        model.mesh = self.meshes.mesh(el, model)
        return model

    def expectations(self, el: Element, attrs: Attributes) -> tuple[str | None, tuple[str, ...]]:
        """expect="open|closed" and known="CODE CODE": how the model's mesh is validated."""
        expect = attrs["expect"][1].strip().lower() if "expect" in attrs else None
        if expect is not None and expect not in ("open", "closed"):
            raise self.error(el, f"expect= must be open or closed, got {attrs['expect'][1]!r}")
        known = tuple(attrs["known"][1].replace(",", " ").split()) if "known" in attrs else ()
        for code in known:
            if not re.fullmatch(r"[A-Z][A-Z_]*", code):
                raise self.error(el, f"known= lists validation codes such as "
                                     f"NON_MANIFOLD_VERTICES, got {code!r}")
        return expect, known

    def material(self, el: Element, attrs: Attributes, colour_el: Element | None) -> Material:
        defaults = Material()
        values: dict[str, object] = {}
        specular_given = False
        for meaning in ("diffuse", "ambient", "specular", "emissive"):
            value, given = self.colour(el, attrs, meaning, getattr(defaults, meaning))
            values[meaning] = value
            if meaning == "specular" and given:
                specular_given = any(value)
        shininess: float | None = None
        if "shininess" in attrs:
            shininess = self.number(el, *attrs["shininess"])
        if colour_el is not None:
            for part in colour_el.elements():
                if part.tag in ("diffuse", "ambient", "specular", "emissive"):
                    table = {"R": ("r", None), "G": ("g", None), "B": ("b", None)}
                    pattrs = self.attributes(part, table)
                    raw = [self.get(part, pattrs, key, 0.0) / 255.0 for key in "rgb"]
                    values[part.tag] = self.clamped(part, part.tag, raw)
                    if part.tag == "specular":
                        specular_given = any(values["specular"])  # type: ignore[arg-type]
                elif part.tag == "shininess":
                    pattrs = self.attributes(part, {"value": ("value", None)})
                    if "value" in pattrs:
                        shininess = self.number(part, *pattrs["value"])
                else:
                    self.warn(part, f"unknown element <{part.tag}> in <{colour_el.tag}> ignored")
        if shininess is None:
            shininess = 128.0 if specular_given else 0.0
        elif not 0.0 <= shininess <= 128.0:
            self.warn(el, f"shininess {shininess:g} is outside OpenGL's 0..128; clamped")
            shininess = min(max(shininess, 0.0), 128.0)
        return Material(shininess=shininess, **values)  # type: ignore[arg-type]


def _replace_material(material: Material, **changes: object) -> Material:
    from dataclasses import replace

    return replace(material, **changes)  # type: ignore[arg-type]


def read_scene(
    path: str | os.PathLike[str],
    mesh_loader: MeshLoader | None = None,
    *,
    allow_outside: bool = False,
    generate_missing: bool = False,
    generator: Generator | None = None,
    missing_textures: str = "error",
) -> Scene:
    """Read a course scene XML (either dialect) into a Scene; see the module docstring.

    `generator(args, path)` gets the generator call (primitive first, output file left
    out) and the model file it stands for, and returns the Mesh.
    """
    path = Path(path)
    root = parse_xml(path)
    reader = _Reader(path, mesh_loader, allow_outside, generate_missing, generator,
                     missing_textures)
    return reader.read(root)
