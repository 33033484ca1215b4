"""The course's scene XML, both dialects (docs/formats.md section 3), read into a Scene.

`<scene>` is the 2020/21 dialect (the seed's, phase 1 files with bare models included),
`<world>` the 2021/22 one; the root element decides. Extensions real course files carry
are accepted with a warning in `Scene.warnings` (each naming file, line and element);
anything that would lose or invent data is a MeshgenError naming file and line.

Node names: a group's `name` attribute (a meshgen extension, accepted silently) is kept
as written. Otherwise the name comes from the group's first child comment (before any
element: `<group> <!-- Sun -->`), else the comment right before the group (`<!-- SUN -->
<group>`), else the file stem of the group's first model, else "group"; derived names are
reduced to ASCII letters, digits, `_` and `-`, and made unique among siblings by
appending `_2`, `_3`, ... The root node is named "scene".

Model files: resolved relative to the scene file's folder; a model or texture path that
leaves that folder is refused unless `allow_outside`. Without a `mesh_loader` (and without
`generate_missing`) no file besides the XML is opened: models keep `mesh=None`. With a
loader every model file is loaded once (models naming the same file share one Mesh), a
missing model file is an error, and so is a texture that is missing or not a readable
image (with `missing_textures="warn"` a missing one is a warning and the model is drawn
without it; an unreadable one is always an error). With `generate_missing`
a missing model file whose element carries a generator comment is made in memory by
`generator` (default: scenes.generators.course_mesh).

Material defaults are OpenGL's (diffuse 0.8, ambient 0.2, specular 0, emissive 0,
shininess 0), except that a model with a specular colour and no shininess gets 128 (the
seed's rule). A colour given in part takes 0 for its missing components.
"""

from __future__ import annotations

import math
import os
import re
import unicodedata
from collections.abc import Callable, Sequence
from pathlib import Path

from meshgen.scenes import generators
from meshgen.scenes._xml import Comment, Element, parse_xml
from meshgen.scenes.model import Camera, Color, Light, Material, Model, Node, Scene
from meshgen.scenes.transforms import (
    CatmullRomPath,
    Rotate,
    Scale,
    Source,
    Spin,
    Transform,
    Translate,
)

from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh

MeshLoader = Callable[[Path], Mesh]
Generator = Callable[[list[str], Path], Mesh]

_NUMBER = re.compile(r"\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*")
_TRUE = ("true", "1", "yes")
_FALSE = ("false", "0", "no")

#: A time above this many seconds is probably milliseconds (the course states seconds).
LONG_TIME = 86400.0

_LOWER = "lowercase x/y/z is the 2021/22 spelling; 2020/21 files write X/Y/Z"
_UPPER = "uppercase X/Y/Z is the 2020/21 spelling; 2021/22 files write x/y/z"


def _vector(prefix: str, meaning: str, letters: str, note: str | None) -> dict[
    str, tuple[str, str | None]
]:
    """{prefix+X: (meaning+"x", note), ...} for the three letters given."""
    return {f"{prefix}{c}": (f"{meaning}{'xyz'[i]}", note) for i, c in enumerate(letters)}


def _attribute_tables() -> dict[tuple[str, str], dict[str, tuple[str, str | None]]]:
    """(dialect, element) -> {attribute: (meaning, warning note or None)}."""
    axis_scene = "X/Y/Z on <rotate> is an extension; the course writes axisX/axisY/axisZ"
    axis_world = "axisX/axisY/axisZ is the 2020/21 spelling; 2021/22 files write x/y/z"
    scale_alias = "scaleX/scaleY/scaleZ is an extension; the course writes X/Y/Z"
    clockwise = (
        "clockwise= is an extension (the course's rotations are counter-clockwise); "
        "CW is honoured by reversing the axis"
    )
    closed = "closed= is an extension; Catmull-Rom paths in the course are always closed loops"
    tables: dict[tuple[str, str], dict[str, tuple[str, str | None]]] = {}
    for dialect in ("scene", "world"):
        own, other = ("XYZ", "xyz") if dialect == "scene" else ("xyz", "XYZ")
        other_note = _LOWER if dialect == "scene" else _UPPER
        vec = {**_vector("", "", own, None), **_vector("", "", other, other_note)}
        tables[dialect, "translate"] = {
            **vec,
            "time": ("time", None),
            "align": ("align", None),
            "closed": ("closed", closed),
        }
        tables[dialect, "point"] = dict(vec)
        # the camera is 2021/22's; in a <scene> file it is meshgen's extension, same form
        tables[dialect, "camera-vector"] = {
            **_vector("", "", "xyz", None),
            **_vector("", "", "XYZ", _UPPER if dialect == "world" else None),
        }
        tables[dialect, "scale"] = {**vec, **_vector("scale", "", "XYZ", scale_alias)}
        if dialect == "scene":
            rotate = {
                **_vector("axis", "axis", "XYZ", None),
                **_vector("", "axis", "XYZ", axis_scene),
                **_vector("", "axis", "xyz", axis_scene),
            }
        else:
            rotate = {
                **_vector("", "axis", "xyz", None),
                **_vector("", "axis", "XYZ", _UPPER),
                **_vector("axis", "axis", "XYZ", axis_world),
            }
        rotate["angle"] = ("angle", None)
        rotate["time"] = ("time", None)
        rotate["clockwise"] = ("clockwise", clockwise)
        tables[dialect, "rotate"] = rotate
        light = {"type": ("type", None), "cutoff": ("cutoff", None), "angle": ("cutoff", None)}
        for prefix in ("pos", "dir"):
            light.update(_vector(prefix, prefix, own, None))
            light.update(_vector(prefix, prefix, other, other_note))
        light.update(_colour_attributes(None))
        tables[dialect, "light"] = light
    return tables


def _colour_attributes(note: str | None) -> dict[str, tuple[str, str | None]]:
    """Material / light colour attributes with every spelling real course files use."""
    out: dict[str, tuple[str, str | None]] = {}
    spellings = {
        "diffuse": ("diff",),
        "ambient": ("amb", "ambi"),
        "specular": ("spec",),
        "emissive": ("emis", "emi", "emiss", "em"),
    }
    for meaning, prefixes in spellings.items():
        for prefix in prefixes:
            for i, channel in enumerate("RGB"):
                out[f"{prefix}{channel}"] = (f"{meaning}{i}", note)
    return out


_TABLES = _attribute_tables()
_MATERIAL_NOTE_WORLD = (
    "material attributes on <model> are the 2020/21 spelling; 2021/22 files use <color>"
)


def _model_table(dialect: str) -> dict[str, tuple[str, str | None]]:
    note = None if dialect == "scene" else _MATERIAL_NOTE_WORLD
    table = {"file": ("file", None)}
    table["texture"] = (
        "texture",
        None if dialect == "scene" else "texture= is the 2020/21 spelling; 2021/22 files use "
        "<texture file=...>",
    )
    table.update(_colour_attributes(note))
    for spelling in ("shininess", "shine", "shin"):
        table[spelling] = ("shininess", note)
    return table


def _label(text: str) -> str | None:
    """A node name made from a comment or a file stem, or None if it does not make one."""
    text = text.strip()
    if not text or "\n" in text or len(text) > 40 or "<" in text:
        return None
    if text.lower().startswith("generator"):
        return None
    ascii_text = unicodedata.normalize("NFKD", text).encode("ascii", "ignore").decode()
    name = re.sub(r"[^A-Za-z0-9_-]+", "_", ascii_text).strip("_")
    return name or None


class _Reader:
    def __init__(
        self,
        path: Path,
        mesh_loader: MeshLoader | None,
        allow_outside: bool,
        generate_missing: bool,
        generator: Generator | None,
        missing_textures: str = "error",
    ) -> None:
        if missing_textures not in ("error", "warn"):
            raise ValueError(
                f"missing_textures must be 'error' or 'warn', not {missing_textures!r}"
            )
        self.missing_textures = missing_textures
        self.path = path
        self.file = str(path)
        self.folder = path.parent.resolve()
        self.loader = mesh_loader
        self.allow_outside = allow_outside
        self.generate_missing = generate_missing
        self.generator = generator or generators.course_mesh
        self.dialect = "scene"
        self.warnings: list[str] = []
        self.meshes: dict[Path, Mesh | None] = {}
        self.generated: dict[Path, tuple[str, ...]] = {}

    # -- messages ----------------------------------------------------------------------
    def source(self, el: Element) -> Source:
        return Source(self.file, el.line, el.tag)

    def check_texture(self, el: Element, texture: str, path: Path) -> None:
        """Refuse a texture that is missing or is not an image Pillow can decode."""
        if not path.is_file():
            message = f"texture {texture!r} not found (looked for {path})"
            if self.missing_textures == "warn":
                self.warn(el, message)
                return
            raise self.error(el, message)
        from PIL import Image, UnidentifiedImageError

        try:
            with Image.open(path) as image:
                image.verify()
        except (UnidentifiedImageError, OSError, SyntaxError, ValueError) as exc:
            reason = "it is empty" if path.stat().st_size == 0 else type(exc).__name__
            message = f"texture {texture!r} is not a readable image ({reason})"
            raise self.error(el, message) from None

    def error(self, el: Element | Comment | None, message: str, tag: str | None = None) -> (
        MeshgenError
    ):
        line = el.line if el is not None else None
        element = tag or (el.tag if isinstance(el, Element) else None)
        return MeshgenError(message, file=self.file, line=line, element=element)

    def warn(self, el: Element | Comment | None, message: str, tag: str | None = None) -> None:
        text = str(self.error(el, message, tag))
        if text not in self.warnings:
            self.warnings.append(text)

    # -- attributes --------------------------------------------------------------------
    def attributes(
        self, el: Element, table: dict[str, tuple[str, str | None]]
    ) -> dict[str, tuple[str, str]]:
        """{meaning: (attribute name, value)}; unknown attributes warned about and ignored."""
        out: dict[str, tuple[str, str]] = {}
        notes: list[str] = []
        for name, value in el.attrib.items():
            if name == "name":
                continue
            if name not in table:
                self.warn(el, f"unknown attribute {name}={value!r} ignored")
                continue
            meaning, note = table[name]
            if meaning in out:
                raise self.error(
                    el, f"{out[meaning][0]}= and {name}= both give the same value; keep one"
                )
            out[meaning] = (name, value)
            if note and note not in notes:
                notes.append(note)
        for note in notes:
            self.warn(el, note)
        return out

    def number(self, el: Element, name: str, value: str) -> float:
        """The number in an attribute; a number followed by junk ('2..275', a typo in a
        real course file) is read as its leading number, as C's atof in the course's
        engines reads it, with a warning; no number at all is an error."""
        if _NUMBER.fullmatch(value):
            result = float(value)
        else:
            prefix = _NUMBER.match(value)
            if prefix is None:
                raise self.error(el, f"{name}={value!r} is not a number")
            result = float(prefix.group())
            self.warn(
                el,
                f"{name}={value!r} is not a number; read as {result:g}, its leading number "
                "(as C's atof in the course's engines reads it)",
            )
        if not math.isfinite(result):
            raise self.error(el, f"{name}={value!r} is not a finite number")
        return result

    def get(self, el: Element, attrs: dict[str, tuple[str, str]], key: str, default: float) -> (
        float
    ):
        if key not in attrs:
            return default
        name, value = attrs[key]
        return self.number(el, name, value)

    def boolean(self, el: Element, name: str, value: str) -> bool:
        text = value.strip().lower()
        if text in _TRUE:
            return True
        if text in _FALSE:
            return False
        raise self.error(el, f"{name}={value!r} is not true or false")

    def vector(
        self, el: Element, attrs: dict[str, tuple[str, str]], prefix: str, default: float
    ) -> tuple[float, float, float]:
        return (
            self.get(el, attrs, f"{prefix}x", default),
            self.get(el, attrs, f"{prefix}y", default),
            self.get(el, attrs, f"{prefix}z", default),
        )

    def colour(
        self, el: Element, attrs: dict[str, tuple[str, str]], meaning: str, default: Color,
        scale: float = 1.0,
    ) -> tuple[Color, bool]:
        """(colour, given): a colour from `meaning0..2` attributes, clamped to [0, 1]."""
        keys = [f"{meaning}{i}" for i in range(3)]
        if not any(key in attrs for key in keys):
            return default, False
        values = [self.get(el, attrs, key, 0.0) / scale for key in keys]
        return self.clamped(el, meaning, values), True

    def clamped(self, el: Element, what: str, values: Sequence[float]) -> Color:
        if any(v < 0.0 or v > 1.0 for v in values):
            shown = ", ".join(f"{v:g}" for v in values)
            self.warn(el, f"{what} colour ({shown}) is outside 0..1; clamped (OpenGL clamps too)")
        r, g, b = (min(max(v, 0.0), 1.0) for v in values)
        return (r, g, b)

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
        return scene

    def groups(self, parent: Element, groups: list[Element]) -> list[Node]:
        """The child groups of `parent`, named (see the module docstring)."""
        taken = {g.attrib["name"] for g in groups if "name" in g.attrib}
        nodes = [self.group(g) for g in groups]
        previous: dict[int, Comment | None] = {}
        last: Element | Comment | None = None
        for child in parent.children:
            if isinstance(child, Element) and child.tag == "group":
                previous[id(child)] = last if isinstance(last, Comment) else None
            last = child
        for g, node in zip(groups, nodes):
            if "name" in g.attrib:
                node.name = g.attrib["name"]
                continue
            base = self.derived_name(g, previous.get(id(g)), node) or "group"
            name, k = base, 1
            while name in taken:
                k += 1
                name = f"{base}_{k}"
            taken.add(name)
            node.name = name
        return nodes

    def derived_name(self, el: Element, before: Comment | None, node: Node) -> str | None:
        for child in el.children:
            if isinstance(child, Element):
                break
            label = _label(child.text)
            if label:
                return label
        if before is not None:
            label = _label(before.text)
            if label:
                return label
        for model in node.models:
            label = _label(Path(model.file).stem)
            if label:
                return label
        return None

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

    # -- transforms --------------------------------------------------------------------
    def transform(self, el: Element) -> Transform:
        attrs = self.attributes(el, _TABLES[self.dialect, el.tag])
        try:
            if el.tag == "translate":
                return self.translate(el, attrs)
            if el.tag == "rotate":
                return self.rotate(el, attrs)
            return Scale(self.vector(el, attrs, "", 1.0), source=self.source(el))
        except MeshgenError as exc:
            if exc.file is not None:
                raise
            raise self.error(el, exc.message) from None

    def time(self, el: Element, attrs: dict[str, tuple[str, str]]) -> float:
        name, value = attrs["time"]
        seconds = self.number(el, name, value)
        if seconds <= 0:
            raise self.error(el, f"time={value!r}: an animation needs a time > 0 seconds")
        if seconds > LONG_TIME:
            self.warn(
                el,
                f"time={value} seconds is over a day; the course states seconds (if this "
                "file meant milliseconds, divide its times by 1000)",
            )
        return seconds

    def translate(self, el: Element, attrs: dict[str, tuple[str, str]]) -> Transform:
        points = [p for p in el.elements() if p.tag == "point"]
        for other in el.elements():
            if other.tag != "point":
                self.warn(other, f"unknown element <{other.tag}> in <translate> ignored")
        if "closed" in attrs and not self.boolean(el, *attrs["closed"]):
            self.warn(el, "closed=false is not supported: the path is read as a closed loop")
        if "time" not in attrs:
            if points:
                self.warn(el, "<point> children without time= are ignored")
            if "align" in attrs:
                self.warn(el, "align= without time= is ignored")
            return Translate(self.vector(el, attrs, "", 0.0), source=self.source(el))
        seconds = self.time(el, attrs)
        if any(k in attrs for k in ("x", "y", "z")):
            self.warn(el, "x/y/z on an animated translate are ignored (the path gives the place)")
        align = self.boolean(el, *attrs["align"]) if "align" in attrs else False
        if len(points) < 4:
            raise self.error(
                el, f"a Catmull-Rom path needs at least 4 <point>s, got {len(points)}"
            )
        coords = []
        for p in points:
            pattrs = self.attributes(p, _TABLES[self.dialect, "point"])
            coords.append(self.vector(p, pattrs, "", 0.0))
        return CatmullRomPath(coords, seconds, align, source=self.source(el))

    def rotate(self, el: Element, attrs: dict[str, tuple[str, str]]) -> Transform:
        axis = self.vector(el, attrs, "axis", 0.0)
        if not any(axis):
            raise self.error(el, "the rotation axis is zero; give axisX/axisY/axisZ (x/y/z)")
        if "clockwise" in attrs:
            name, value = attrs["clockwise"]
            text = value.strip().lower()
            if text in ("cw", "clockwise", *_TRUE):
                axis = (-axis[0], -axis[1], -axis[2])
            elif text not in ("ccw", "counterclockwise", "counter-clockwise", *_FALSE):
                raise self.error(el, f"{name}={value!r} is not CW or CCW")
        if "time" in attrs:
            if "angle" in attrs:
                self.warn(el, "angle= is ignored when time= is present")
            return Spin(self.time(el, attrs), axis, source=self.source(el))
        return Rotate(self.get(el, attrs, "angle", 0.0), axis, source=self.source(el))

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
        attrs = self.attributes(el, _TABLES[self.dialect, "light"])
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
                attrs = self.attributes(child, _TABLES[self.dialect, "camera-vector"])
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

    def generator_comment(
        self, el: Element, file: str, siblings: list[Element | Comment]
    ) -> tuple[str, ...] | None:
        """The generator call of a model: from a comment inside it, a comment on its line
        after it, or a comment among its siblings naming its file."""
        def parse(comment: Comment) -> list[str] | None:
            tokens = comment.text.split()
            if len(tokens) >= 2 and tokens[0].lower() == "generator":
                return tokens[1:]
            return None

        for child in el.children:
            if isinstance(child, Comment) and (tokens := parse(child)):
                return tuple(tokens[:-1])
        index = next(i for i, s in enumerate(siblings) if s is el)
        for item in siblings[index + 1:]:
            if isinstance(item, Element):
                break
            tokens = parse(item)
            if tokens and (item.line == el.line or Path(tokens[-1]).name == Path(file).name):
                return tuple(tokens[:-1])
        for item in siblings:
            if isinstance(item, Comment):
                tokens = parse(item)
                if tokens and Path(tokens[-1]).name == Path(file).name:
                    return tuple(tokens[:-1])
        return None

    def model(self, el: Element, siblings: list[Element | Comment]) -> Model:
        attrs = self.attributes(el, _model_table(self.dialect))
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
        generator = self.generator_comment(el, file, siblings)
        model = Model(
            file=file,
            path=path,
            material=material,
            texture=texture_path,
            name=el.attrib.get("name"),
            source=self.source(el),
            generator=generator,
        )
        model.mesh = self.mesh(el, model)
        return model

    def material(
        self, el: Element, attrs: dict[str, tuple[str, str]], colour_el: Element | None
    ) -> Material:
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

    def resolve(self, el: Element, file: str, what: str) -> Path:
        if "\\" in file:
            self.warn(el, f"{what} {file!r} uses backslashes; read as forward slashes")
            file = file.replace("\\", "/")
        target = Path(file)
        if not target.is_absolute():
            target = self.folder / target
        target = target.resolve()
        if not self.allow_outside and not target.is_relative_to(self.folder):
            raise self.error(
                el,
                f"{what} {file!r} is outside the scene's folder {self.folder}; allow it "
                "with --allow-outside (allow_outside=True) if you trust this scene",
            )
        return target

    def mesh(self, el: Element, model: Model) -> Mesh | None:
        path = model.path
        assert path is not None
        if path in self.meshes:
            if model.generator and path in self.generated and self.generated[path] != (
                model.generator
            ):
                self.warn(el, f"{model.file!r} was already made by another generator call")
            return self.meshes[path]
        if self.loader is None and not self.generate_missing:
            return None
        exists = path.is_file()
        mesh: Mesh | None
        if exists:
            mesh = self.loader(path) if self.loader is not None else None
        elif self.generate_missing and model.generator:
            mesh = self.generate(el, model)
        elif model.generator:
            raise self.error(
                el,
                f"no such model file {model.file!r} (looked for {path}); the scene says how "
                f"to make it ('generator {' '.join(model.generator)}'): run meshgen build "
                "with --generate-missing (generate_missing=True)",
            )
        elif self.loader is None:
            mesh = None
        else:
            hint = (
                "; it has no generator comment to make it from" if self.generate_missing else ""
            )
            raise self.error(el, f"no such model file {model.file!r} (looked for {path}){hint}")
        self.meshes[path] = mesh
        return mesh

    def generate(self, el: Element, model: Model) -> Mesh:
        assert model.generator is not None and model.path is not None
        args = list(model.generator)
        guess = generators.guess_primitive(args, model.file)
        if guess is not None:
            self.warn(
                el,
                f"generator comment 'generator {' '.join(args)}' names no primitive; "
                f"using {guess!r} from the file name {model.file!r}",
            )
            args = [guess, *args]
        try:
            mesh = self.generator(args, model.path)
        except MeshgenError as exc:
            raise self.error(
                el, f"cannot make {model.file!r} from 'generator {' '.join(args)}': {exc}"
            ) from None
        self.generated[model.path] = model.generator
        return mesh.replace(name=model.path.stem)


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
