"""What a preview shows when the scene does not say: a mesh as a scene, and the framing camera."""

from __future__ import annotations

import math

import numpy as np
from meshgen.scenes.model import Camera, Model, Node, Scene
from meshgen.scenes.orientation import unit
from meshgen.scenes.transforms import FrameState

from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh

Subject = Mesh | Scene

FRAMING_FOV = 45.0  # vertical field of view of the framing camera, degrees
FRAMING_DIRECTION = (0.45, 0.42, 0.79)  # from the target towards the framing camera
FRAMING_SAMPLES = 24  # times sampled over one loop to bound an animated scene


def bounding_sphere(scene: Scene) -> tuple[np.ndarray, float]:
    """Centre and radius of the scene's bounds over one loop (sampled when animated)."""
    loop = scene.loop_duration()
    times = [0.0] if loop <= 0 else np.linspace(0.0, loop, FRAMING_SAMPLES, endpoint=False)
    low, high = np.full(3, np.inf), np.full(3, -np.inf)
    for t in times:
        box = scene.bounds(float(t), FrameState())
        if not np.any(box):  # no drawable model at all
            continue
        low, high = np.minimum(low, box[0]), np.maximum(high, box[1])
    if not np.isfinite(low).all():
        return np.zeros(3), 1.0
    centre = (low + high) / 2.0
    radius = float(np.linalg.norm(high - low)) / 2.0
    return centre, radius if radius > 0 else 1.0


def framing_camera(scene: Scene, aspect: float = 1.0) -> Camera:
    """A camera that sees the whole scene (over its loop) from the front right, above."""
    centre, radius = bounding_sphere(scene)
    half_v = math.radians(FRAMING_FOV) / 2.0
    half = min(half_v, math.atan(math.tan(half_v) * aspect))
    distance = radius / math.sin(half) * 1.05
    eye = centre + distance * unit(FRAMING_DIRECTION)
    return Camera(
        position=tuple(eye.tolist()),
        look_at=tuple(centre.tolist()),
        up=(0.0, 1.0, 0.0),
        fov=FRAMING_FOV,
        near=max(distance - 1.5 * radius, distance * 1e-3),
        far=distance + 2.0 * radius,
    )


def as_scene(subject: Subject) -> Scene:
    """A Scene as it is, or a Mesh wrapped as the one model of a scene (default material)."""
    if isinstance(subject, Scene):
        return subject
    if isinstance(subject, Mesh):
        root = Node(name="scene", models=[Model(file=subject.name or "mesh", mesh=subject)])
        return Scene(root=root)
    raise MeshgenError(f"can only preview a Mesh or a Scene, not {type(subject).__name__}")
