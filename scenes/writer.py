"""A Scene written as 2020/21 `<scene>` XML, so that reading it back gives an equal scene.

Numbers are written as the shortest text that reads back to the same float. Every group
gets its `name`, every model its generator comment (when it has one); a camera is written
as a `<camera>` element of the 2021/22 form (a meshgen extension the reader accepts in
`<scene>` files). Model and texture paths stay as the scene wrote them when the file is
written to the scene's own folder. Written to another folder, a file inside that folder is
named relative to it; any other file is copied into it (to its place relative to the
scene's folder, so `textures/` stays `textures/`, or by its bare name when it was outside
that folder: scenes.paths.place, as `meshgen scene build` places them), since the reader
refuses names that leave the scene's folder.
"""

from __future__ import annotations

import filecmp
import os
import xml.etree.ElementTree as ET
from pathlib import Path

from meshgen.scenes.model import Camera, Light, Material, Model, Node, Scene
from meshgen.scenes.paths import place
from meshgen.scenes.transforms import CatmullRomPath, Rotate, Scale, Spin, Transform, Translate

from meshgen.errors import MeshgenError
from meshgen.fileio import write_together

_DEFAULT_LIGHT = Light(kind="point")
_DEFAULT_MATERIAL = Material()


def _num(value: float) -> str:
    """The shortest decimal text that reads back to exactly `value`."""
    value = float(value)
    if value == 0.0:
        return "0"
    if value.is_integer() and abs(value) < 1e15:
        return str(int(value))
    return repr(value)


def _xyz(element: ET.Element, prefix: str, letters: str, values: tuple[float, ...]) -> None:
    for letter, value in zip(letters, values):
        element.set(f"{prefix}{letter}", _num(value))


def _colour(element: ET.Element, prefix: str, values: tuple[float, float, float]) -> None:
    for channel, value in zip("RGB", values):
        element.set(f"{prefix}{channel}", _num(value))


class _Writer:
    def __init__(self, scene: Scene, target: Path) -> None:
        self.scene = scene
        self.folder = target.parent.resolve()
        self.source_folder = scene.path.parent.resolve() if scene.path is not None else None
        self.same_folder = self.source_folder is None or self.source_folder == self.folder
        #: files to copy into the new folder: {source: target}
        self.placed: dict[Path, Path] = {}

    def name(self, resolved: Path) -> str:
        """The name the new file gives `resolved`: relative to the new folder when inside
        it, else the name of its copy in the new folder (placed, see the module doc)."""
        if resolved.is_relative_to(self.folder):
            return Path(os.path.relpath(resolved, self.folder)).as_posix()
        target = place(resolved, self.source_folder, self.folder, self.placed)
        return target.relative_to(self.folder).as_posix()

    def relative(self, written: str, resolved: Path | None) -> str:
        if self.same_folder or resolved is None:
            return written
        return self.name(resolved)

    def copies(self) -> list[tuple[Path, Path]]:
        """(source, target) of every file to copy into the new folder (a model file that
        does not exist, made by its generator comment, has nothing to copy)."""
        return [(s, t) for s, t in self.placed.items() if s.is_file()]

    def document(self) -> ET.Element:
        root = ET.Element("scene")
        if self.scene.camera is not None:
            root.append(self.camera(self.scene.camera))
        node = self.scene.root
        if node.transforms:
            raise MeshgenError(
                "the scene's root node has transforms, which <scene> XML cannot hold"
            )
        if node.lights:
            root.append(self.lights(node.lights))
        for model in node.models:
            root.append(self.model(model))
        for child in node.children:
            root.append(self.group(child))
        return root

    def camera(self, camera: Camera) -> ET.Element:
        el = ET.Element("camera")
        for tag, values in (
            ("position", camera.position),
            ("lookAt", camera.look_at),
            ("up", camera.up),
        ):
            _xyz(ET.SubElement(el, tag), "", "xyz", values)
        projection = ET.SubElement(el, "projection")
        for key in ("fov", "near", "far"):
            projection.set(key, _num(getattr(camera, key)))
        return el

    def lights(self, lights: list[Light]) -> ET.Element:
        el = ET.Element("lights")
        for light in lights:
            item = ET.SubElement(el, "light", type=light.kind.upper())
            if light.kind != "directional" or light.position != _DEFAULT_LIGHT.position:
                _xyz(item, "pos", "XYZ", light.position)
            if light.kind != "point" or light.direction != _DEFAULT_LIGHT.direction:
                _xyz(item, "dir", "XYZ", light.direction)
            if light.kind == "spot" or light.cutoff != _DEFAULT_LIGHT.cutoff:
                item.set("cutoff", _num(light.cutoff))
            for meaning, prefix in (("diffuse", "diff"), ("ambient", "amb"), ("specular", "spec")):
                value = getattr(light, meaning)
                if value != getattr(_DEFAULT_LIGHT, meaning):
                    _colour(item, prefix, value)
        return el

    def group(self, node: Node) -> ET.Element:
        el = ET.Element("group", name=node.name)
        if node.lights:
            el.append(self.lights(node.lights))
        for transform in node.transforms:
            el.append(self.transform(transform))
        if node.models:
            models = ET.SubElement(el, "models")
            for model in node.models:
                models.append(self.model(model))
        for child in node.children:
            el.append(self.group(child))
        return el

    def transform(self, transform: Transform) -> ET.Element:
        if isinstance(transform, Translate):
            el = ET.Element("translate")
            _xyz(el, "", "XYZ", transform.offset)
        elif isinstance(transform, Rotate):
            el = ET.Element("rotate", angle=_num(transform.angle))
            _xyz(el, "axis", "XYZ", transform.axis)
        elif isinstance(transform, Scale):
            el = ET.Element("scale")
            _xyz(el, "", "XYZ", transform.factors)
        elif isinstance(transform, Spin):
            el = ET.Element("rotate", time=_num(transform.time))
            _xyz(el, "axis", "XYZ", transform.axis)
        elif isinstance(transform, CatmullRomPath):
            el = ET.Element("translate", time=_num(transform.time))
            if transform.align:
                el.set("align", "true")
            for point in transform.points:
                _xyz(ET.SubElement(el, "point"), "", "XYZ", tuple(point))
        else:
            raise MeshgenError(f"cannot write a {type(transform).__name__} as scene XML")
        return el

    def model(self, model: Model) -> ET.Element:
        el = ET.Element("model")
        if model.name is not None:
            el.set("name", model.name)
        el.set("file", self.relative(model.file, model.path))
        if model.texture is not None:
            texture = Path(model.texture)
            el.set("texture", Path(os.path.relpath(texture, self.folder)).as_posix()
                   if self.same_folder else self.name(texture))
        self.material(el, model.material)
        if model.expect is not None:
            el.set("expect", model.expect)
        if model.known:
            el.set("known", " ".join(model.known))
        if model.generator:
            output = Path(el.get("file", "")).name
            el.append(ET.Comment(f" generator {' '.join(model.generator)} {output} "))
        return el

    def material(self, el: ET.Element, material: Material) -> None:
        for meaning, prefix in (
            ("diffuse", "diff"),
            ("ambient", "amb"),
            ("specular", "spec"),
            ("emissive", "emis"),
        ):
            value = getattr(material, meaning)
            if value != getattr(_DEFAULT_MATERIAL, meaning):
                _colour(el, prefix, value)
        # the reader gives 128 to a model with specular and no shininess: always say it then
        if material.shininess != 0.0 or any(material.specular):
            el.set("shininess", _num(material.shininess))


def _text(writer: _Writer, comment: str | None) -> str:
    root = writer.document()
    ET.indent(root, space="  ")
    head = '<?xml version="1.0" encoding="UTF-8"?>\n'
    if comment:
        if "--" in comment:
            raise MeshgenError("an XML comment cannot contain '--'")
        head += f"<!-- {comment} -->\n"
    return head + ET.tostring(root, encoding="unicode") + "\n"


def scene_xml(scene: Scene, target: str | Path, comment: str | None = None) -> str:
    """The 2020/21 XML text of `scene`, with paths as they should be written at `target`
    (files it would copy there are named by their copies; nothing is copied).

    `comment`, if given, is written as an XML comment before the root element.
    """
    return _text(_Writer(scene, Path(target)), comment)


def write_scene_xml(scene: Scene, path: str | Path, *, comment: str | None = None) -> (
    list[Path]
):
    """Write `scene` as 2020/21 `<scene>` XML at `path`; returns the files it copied.

    Model and texture files the new file cannot name inside its folder are copied there
    (see the module doc). The copies and the XML are put in place together or not at all;
    an existing file where a copy goes is kept when it has the same bytes, and refused
    (nothing is written) when it differs.
    """
    path = Path(path)
    writer = _Writer(scene, path)
    text = _text(writer, comment)
    copies = []
    for source, target in writer.copies():
        if os.path.lexists(target):
            if target.is_file() and filecmp.cmp(source, target, shallow=False):
                continue
            raise MeshgenError(
                f"cannot copy {source} to {target}: a different file is already there "
                "(remove it, or write the scene to another folder)", file=path)
        copies.append((source, target))
    for _, target in copies:
        target.parent.mkdir(parents=True, exist_ok=True)
    write_together([(target, [source.read_bytes()]) for source, target in copies]
                   + [(path, [text.encode("utf-8")])])
    return [target for _, target in copies]
