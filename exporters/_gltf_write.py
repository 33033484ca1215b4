"""Builds a glTF 2.0 document from a Mesh or a Scene: the hierarchy, lights, camera and animation.

The parts live beside it: the document and its buffer (_gltf_document), materials and
images (_gltf_material), the node chain (_gltf_chain); the animation keys are
meshgen.scenes.keys'. `exporters.gltf` writes the result as .glb or .gltf.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pygltflib as g
from meshgen.exporters._gltf_chain import NodeSlots, transform_chain
from meshgen.exporters._gltf_document import (
    EXACT_V_ATTRIBUTE,
    GLB_BIN,
    GLB_JSON,
    GLB_MAGIC,
    Document,
    floats,
    gltf_quaternion,
    unit01,
)
from meshgen.exporters._gltf_material import material
from meshgen.scenes.keys import ANIMATION_TOLERANCE, Sampler
from meshgen.scenes.model import Camera, Light, Model, Node, Scene, light_intensity
from meshgen.scenes.orientation import turn_minus_z_toward
from meshgen.scenes.transforms import Spin

from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh

__all__ = [
    "ANIMATIONS",
    "DEFAULT_ASPECT_RATIO",
    "EXACT_V_ATTRIBUTE",
    "GLB_BIN",
    "GLB_JSON",
    "GLB_MAGIC",
    "Document",
    "NodeSlots",
    "mesh_document",
    "scene_document",
    "transform_chain",
]

#: How a scene's animation is keyed (docs/export.md, "Animation"): `sampled`, LINEAR keys
#: that every importer plays within the tolerance, also one interpolating quaternions
#: component-wise (Blender); `cubic`, paths as exact CUBICSPLINE keys (the spec's spline).
ANIMATIONS = ("sampled", "cubic")

#: The course XML gives no aspect ratio (the window decides); a square viewport is written.
DEFAULT_ASPECT_RATIO = 1.0


def add_light(doc: Document, light: Light, name: str) -> int:
    """A KHR_lights_punctual light on a new node, turned so that its -Z is the way light goes.

    The kind and the cone are Light.drawn()'s (a spot with cutoff 180 is a point light),
    the intensity light_intensity's; the ambient and specular colours go in the extras.
    """
    kind, cone = light.drawn()
    doc.use_extension("KHR_lights_punctual")
    definition: dict[str, Any] = {
        "name": name,
        "type": kind,
        "color": unit01(light.diffuse),
        "intensity": light_intensity(picture=False),
        "extras": {"ambient": floats(light.ambient), "specular": floats(light.specular)},
    }
    node = g.Node(name=name)
    if kind in ("point", "spot"):
        node.translation = floats(light.position)
    if kind == "directional":
        # the course's dir points at the light; glTF's light travels along local -Z
        node.rotation = gltf_quaternion(turn_minus_z_toward(-np.asarray(light.direction, float)))
    elif kind == "spot":
        node.rotation = gltf_quaternion(turn_minus_z_toward(light.direction))
        definition["spot"] = {"innerConeAngle": 0.0, "outerConeAngle": math.radians(cone)}
    lights = doc.gltf.extensions.setdefault("KHR_lights_punctual", {"lights": []})["lights"]
    lights.append(definition)
    node.extensions = {"KHR_lights_punctual": {"light": len(lights) - 1}}
    return doc.add_node(node)


def add_camera(doc: Document, camera: Camera, aspect_ratio: float) -> int:
    """A perspective camera on a node placed by the camera's look-at matrix."""
    if not 0 < camera.near < camera.far:
        raise MeshgenError(
            f"camera needs 0 < near < far, got near={camera.near} far={camera.far}"
        )
    if not 0 < camera.fov < 180:
        raise MeshgenError(f"camera fov must be in (0, 180) degrees, got {camera.fov}")
    doc.gltf.cameras.append(
        g.Camera(
            name="camera",
            type="perspective",
            perspective=g.Perspective(
                yfov=math.radians(camera.fov),
                znear=float(camera.near),
                zfar=float(camera.far),
                aspectRatio=float(aspect_ratio),
            ),
        )
    )
    from scipy.spatial.transform import Rotation  # only scenes with a camera need it

    matrix = camera.matrix()
    return doc.add_node(
        g.Node(
            name="camera",
            camera=len(doc.gltf.cameras) - 1,
            translation=floats(matrix[:3, 3]),
            rotation=gltf_quaternion(Rotation.from_matrix(matrix[:3, :3]).as_quat()),
        )
    )


# -- whole documents --------------------------------------------------------------------


def mesh_document(mesh: Mesh, name: str, doc: Document) -> Document:
    """One node holding one mesh with OpenGL's default material (what the course draws)."""
    default = material(doc, Model(file=name, mesh=mesh))
    index = doc.gltf_mesh([(mesh, default)], mesh.name or name)
    doc.gltf.nodes.append(g.Node(name=mesh.name or name, mesh=index))
    doc.gltf.scenes = [g.Scene(name=mesh.name or name, nodes=[0])]
    doc.gltf.scene = 0
    return doc


def scene_document(
    scene: Scene, doc: Document, aspect_ratio: float = DEFAULT_ASPECT_RATIO, *,
    animation: str = "sampled", tolerance: float = ANIMATION_TOLERANCE,
    duration: float | None = None,
) -> Document:
    """The scene's hierarchy, meshes, materials, lights, camera and one looping animation.

    `animation` is one of ANIMATIONS; `tolerance` (relative to the scene's size) and
    `duration` (seconds; default one loop) are meshgen.scenes.keys.Sampler's.
    """
    if animation not in ANIMATIONS:
        raise MeshgenError(f"the animation is keyed sampled or cubic, not {animation!r}")
    keys = Sampler(scene, tolerance, duration, exact_spins=animation == "cubic")
    clip = _Clip(g.Animation(name="loop"), keys, animation == "cubic")
    top = scene.root
    if top.transforms or top.models or top.lights:
        roots = [_scene_node(top, doc, clip)]
    else:  # an empty root is only a grouping: the glTF scene is that already
        roots = [_scene_node(child, doc, clip) for child in top.children]
    if scene.camera is not None:
        roots.append(add_camera(doc, scene.camera, aspect_ratio))
    if clip.animation.channels:
        doc.gltf.animations.append(clip.animation)
    name = scene.path.stem if scene.path is not None else None
    doc.gltf.scenes = [g.Scene(name=name, nodes=roots)]
    doc.gltf.scene = 0
    return doc


class _Clip:
    """The animation being written, the sampler its keys come from, and how paths are keyed."""

    def __init__(self, animation: g.Animation, keys: Sampler, cubic: bool) -> None:
        self.animation, self.keys, self.cubic = animation, keys, cubic


def _scene_node(node: Node, doc: Document, clip: _Clip) -> int:
    """Write a scene node as its chain of glTF nodes; returns the outermost one's index."""
    chain = transform_chain(node.transforms)
    indices = []
    for position, slots in enumerate(chain):
        last = position == len(chain) - 1
        gnode = g.Node(name=node.name if last else f"{node.name}_{slots.label()}{position}")
        if slots.translation is not None:
            gnode.translation = floats(slots.translation)
        if slots.rotation is not None:
            gnode.rotation = gltf_quaternion(slots.rotation.as_quat())
        if slots.scale is not None:
            gnode.scale = floats(slots.scale)
        index = doc.add_node(gnode)
        if slots.animated is not None:
            _animate(doc, clip, index, node, slots.animated)
        if indices:
            doc.gltf.nodes[indices[-1]].children = [index]
        indices.append(index)
    inner = doc.gltf.nodes[indices[-1]]
    models = [model for model in node.models]
    if models:
        parts = []
        for model in models:
            if model.mesh is None:
                raise MeshgenError(f"model {model.file!r} has no mesh loaded", file=model.file)
            parts.append((model.mesh, material(doc, model)))
        first = models[0]
        inner.mesh = doc.gltf_mesh(parts, first.name or Path(first.file).stem)
    children = [
        add_light(doc, light, f"{node.name}_light{k}") for k, light in enumerate(node.lights)
    ]
    children += [_scene_node(child, doc, clip) for child in node.children]
    if children:
        inner.children = children
    return indices[0]


def _animate(doc: Document, clip: _Clip, index: int, node: Node, transform: Any) -> None:
    """Add the transform's channels, and give the node the animation's value at t = 0 as its
    rest pose, so a reader that does not play the clip still sees the scene at t = 0."""
    gnode = doc.gltf.nodes[index]
    keys, animation = clip.keys, clip.animation
    if isinstance(transform, Spin):
        times, quats = keys.spin_quaternions(node, transform)
        doc.channel(animation, index, "rotation", times, quats, "LINEAR")
        gnode.rotation = _rest(times, quats, gltf_quaternion)
        return
    if clip.cubic:
        times, hermite = keys.path_hermite(transform)
        doc.channel(animation, index, "translation", times, hermite.reshape(-1, 3),
                    "CUBICSPLINE")
        positions = hermite[:, 1]  # [in-tangent, value, out-tangent]
    else:
        times = keys.path_times(node, transform)
        positions = transform.position(times)
        doc.channel(animation, index, "translation", times, positions, "LINEAR")
    gnode.translation = _rest(times, positions, floats)
    if transform.align:
        times, quats = keys.aligned(node, transform)
        doc.channel(animation, index, "rotation", times, quats, "LINEAR")
        gnode.rotation = _rest(times, quats, gltf_quaternion)


def _rest(times: Any, values: Any, write: Any) -> list[float]:
    """The key value at t = 0 (every clip starts there), written as the node's property."""
    if float(times[0]) != 0.0:
        raise MeshgenError(f"an animation's keys start at t = {float(times[0]):g}, not 0")
    return write(values[0])
