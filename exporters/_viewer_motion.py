"""The viewer's parts that need no window: the scene clock, the free camera, the drawn orbits."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
from meshgen.exporters._framing import framing_camera
from meshgen.scenes.model import Camera, Node, Scene
from meshgen.scenes.transforms import CatmullRomPath, FrameState

from meshgen.errors import ParameterError

MIN_SPEED, MAX_SPEED = 1.0 / 64.0, 64.0
SPEED_STEP = 2.0  # `+` doubles the speed of time, `-` halves it
ORBIT_SAMPLES = 32  # points per path segment on a drawn orbit
LOOK_RATE = 0.005  # radians of turn per pixel dragged (free camera)
MAX_PITCH = math.radians(89.0)
MAX_FRAME_STEP = 0.25  # seconds: a stalled frame does not make the scene jump ahead


@dataclass
class Clock:
    """Scene time: runs at `speed` x wall-clock time unless paused."""

    speed: float = 1.0
    time: float = 0.0
    paused: bool = False

    def __post_init__(self) -> None:
        if not (math.isfinite(self.speed) and MIN_SPEED <= self.speed <= MAX_SPEED):
            raise ParameterError(
                f"time speed must be between {MIN_SPEED:g} and {MAX_SPEED:g}, got {self.speed}"
            )

    def advance(self, seconds: float) -> float:
        """Let `seconds` of wall-clock time pass; the scene time now."""
        if not self.paused:
            self.time += max(0.0, min(seconds, MAX_FRAME_STEP)) * self.speed
        return self.time

    def toggle(self) -> None:
        """Pause, or resume."""
        self.paused = not self.paused

    def faster(self) -> None:
        """Time twice as fast (up to MAX_SPEED)."""
        self.speed = min(self.speed * SPEED_STEP, MAX_SPEED)

    def slower(self) -> None:
        """Time half as fast (down to MIN_SPEED)."""
        self.speed = max(self.speed / SPEED_STEP, MIN_SPEED)

    def reset(self) -> None:
        """Back to t = 0 at speed 1, running."""
        self.time, self.speed, self.paused = 0.0, 1.0, False


def _forward(yaw: float, pitch: float) -> np.ndarray:
    """View direction for a heading (0 looks along -Z, positive turns left) and a pitch."""
    return np.array(
        [-math.cos(pitch) * math.sin(yaw), math.sin(pitch), -math.cos(pitch) * math.cos(yaw)]
    )


@dataclass
class FreeCamera:
    """A first-person camera: eye position, heading about world +Y, pitch; no roll."""

    eye: np.ndarray
    yaw: float = 0.0
    pitch: float = 0.0

    @classmethod
    def from_pose(cls, pose: np.ndarray) -> FreeCamera:
        """The free camera at a camera-to-world pose, looking the same way (roll dropped)."""
        forward = -np.asarray(pose, dtype=np.float64)[:3, 2]
        forward /= np.linalg.norm(forward)
        pitch = math.asin(max(-1.0, min(1.0, float(forward[1]))))
        pitch = max(-MAX_PITCH, min(MAX_PITCH, pitch))
        yaw = math.atan2(-float(forward[0]), -float(forward[2]))
        return cls(eye=np.array(pose[:3, 3], dtype=np.float64), yaw=yaw, pitch=pitch)

    @property
    def forward(self) -> np.ndarray:
        """Unit view direction."""
        return _forward(self.yaw, self.pitch)

    @property
    def right(self) -> np.ndarray:
        """Unit direction to the right of the view, level with the ground."""
        return np.array([math.cos(self.yaw), 0.0, -math.sin(self.yaw)])

    @property
    def pose(self) -> np.ndarray:
        """Camera-to-world 4x4 (looks along local -Z, +Y up), as the trackball's pose."""
        forward, right = self.forward, self.right
        m = np.eye(4)
        m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = (
            right, np.cross(right, forward), -forward, self.eye
        )
        return m

    def look(self, dx: float, dy: float) -> None:
        """Turn by a mouse drag of (dx, dy) pixels: right turns right, up looks up."""
        self.yaw -= dx * LOOK_RATE
        self.pitch = max(-MAX_PITCH, min(MAX_PITCH, self.pitch + dy * LOOK_RATE))

    def move(self, ahead: float, aside: float) -> None:
        """Move `ahead` along the view direction and `aside` to the right (scene units)."""
        self.eye = self.eye + ahead * self.forward + aside * self.right

    # the rest of the trackball interface pyrender's Viewer calls
    def resize(self, size: Sequence[int]) -> None:
        """Nothing to do: the free camera does not depend on the window size."""

    def rotate(self, azimuth: float, axis: np.ndarray | None = None) -> None:
        """Turn the heading by `azimuth` radians (pyrender's auto-rotation, off here)."""
        self.yaw += azimuth


@dataclass(frozen=True)
class Orbit:
    """One drawn Catmull-Rom path: its loop points and the frame they are given in."""

    path: CatmullRomPath
    node: Node
    parent_index: int | None  # index in scene.nodes() of the node's parent (None: root)
    before: int  # how many of the node's transforms come before the path

    def points(self, samples: int = ORBIT_SAMPLES) -> np.ndarray:
        """(K, 3) float32 points around the whole loop (the end is not repeated)."""
        count = samples * len(self.path.points)
        times = np.arange(count) * (self.path.time / count)
        return self.path.position(times).astype(np.float32)

    def frame(self, worlds: Sequence[np.ndarray], t: float, state: FrameState) -> np.ndarray:
        """World 4x4 of the frame the path's points are in, at time t."""
        m = np.eye(4) if self.parent_index is None else np.array(worlds[self.parent_index])
        for transform in self.node.transforms[: self.before]:
            m = m @ transform.matrix_at(t, state)
        return m


def orbits(scene: Scene) -> list[Orbit]:
    """Every Catmull-Rom path of the scene, depth-first, as an Orbit to draw."""
    nodes = scene.nodes()
    index = {id(node): i for i, node in enumerate(nodes)}
    parents = scene.parents()
    found = []
    for node in nodes:
        for k, transform in enumerate(node.transforms):
            if isinstance(transform, CatmullRomPath):
                parent = parents[id(node)]
                where = None if parent is None else index[id(parent)]
                found.append(Orbit(transform, node, where, k))
    return found


def viewing_camera(scene: Scene, aspect: float) -> Camera:
    """The scene's camera, or a framing camera whose near/far leave room to move around."""
    if scene.camera is not None:
        return scene.camera
    camera = framing_camera(scene, aspect)
    distance = float(np.linalg.norm(np.subtract(camera.position, camera.look_at)))
    return replace(camera, near=distance * 1e-3, far=distance * 20.0)
