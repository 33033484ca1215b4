"""The scene graph (nodes, transforms, animations, lights, materials, camera) and its XML."""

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
