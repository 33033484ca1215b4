"""The scene graph (nodes, transforms, animations, lights, materials, camera) and its XML."""

from scenes.model import Camera, Light, Material, Model, Node, Scene
from scenes.transforms import (
    CatmullRomPath,
    FrameState,
    Rotate,
    Scale,
    Source,
    Spin,
    Translate,
)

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
]
