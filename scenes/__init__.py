"""The scene graph (nodes, transforms, animations, lights, materials, camera) and its XML."""

from __future__ import annotations

from typing import TYPE_CHECKING

from meshgen import lazy

#: the module of each public name, imported on first use: a glTF or USD writer that
#: imports meshgen.scenes.model does not load the XML reader with it
_HOMES = {
    "meshgen.scenes.model": ("Camera", "Light", "Material", "Model", "Node", "Scene"),
    "meshgen.scenes.reader": ("read_scene",),
    "meshgen.scenes.transforms": ("CatmullRomPath", "FrameState", "Rotate", "Scale", "Source",
                                  "Spin", "Translate"),
    "meshgen.scenes.writer": ("write_scene_xml",),
}

__all__ = [
    "Camera",
    "CatmullRomPath",
    "FrameState",
    "Light",
    "Material",
    "Model",
    "Node",
    "Rotate",
    "Scale",
    "Scene",
    "Source",
    "Spin",
    "Translate",
    "read_scene",
    "write_scene_xml",
]

__getattr__, __dir__ = lazy.exports(__name__, _HOMES)

if TYPE_CHECKING:
    from meshgen.scenes.model import Camera, Light, Material, Model, Node, Scene
    from meshgen.scenes.reader import read_scene
    from meshgen.scenes.transforms import (
        CatmullRomPath,
        FrameState,
        Rotate,
        Scale,
        Source,
        Spin,
        Translate,
    )
    from meshgen.scenes.writer import write_scene_xml
