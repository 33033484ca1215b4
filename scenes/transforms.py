"""Scene transforms, static and animated, each giving its 4x4 matrix at any time t.

Matrices use column vectors (p' = M p), as OpenGL does; a node's transforms are
right-multiplied in document order, exactly like glTranslate/glRotate/glScale.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from meshgen.errors import MeshgenError

#: The uniform Catmull-Rom basis (docs/formats.md 3.1): pos = [t^3 t^2 t 1] . M . [P0 P1 P2 P3].
CATMULL_ROM = np.array(
    [[-0.5, 1.5, -1.5, 0.5], [1.0, -2.5, 2.0, -0.5], [-0.5, 0.0, 0.5, 0.0], [0.0, 1.0, 0.0, 0.0]]
)


@dataclass(frozen=True)
class Source:
    """Where an element came from: file and line (for error messages and warnings)."""

    file: str | None = None
    line: int | None = None
    element: str | None = None


def translation(offset: np.ndarray) -> np.ndarray:
    """4x4 translation matrix."""
    m = np.eye(4)
    m[:3, 3] = offset
    return m


def scaling(factors: np.ndarray) -> np.ndarray:
    """4x4 scale matrix."""
    return np.diag([*np.asarray(factors, dtype=np.float64), 1.0])


def rotation(angle_degrees: float, axis: np.ndarray) -> np.ndarray:
    """4x4 rotation by `angle_degrees` counter-clockwise about `axis` (right-hand rule).

    Same matrix as glRotatef (Rodrigues' formula on the normalised axis).
    """
    a = np.asarray(axis, dtype=np.float64)
    length = float(np.linalg.norm(a))
    if length == 0.0 or not math.isfinite(length):
        raise MeshgenError(f"rotation axis must be a non-zero finite vector, got {a.tolist()}")
    x, y, z = a / length
    theta = math.radians(angle_degrees)
    c, s = math.cos(theta), math.sin(theta)
    k = 1.0 - c
    m = np.eye(4)
    m[:3, :3] = [
        [c + x * x * k, x * y * k - z * s, x * z * k + y * s],
        [y * x * k + z * s, c + y * y * k, y * z * k - x * s],
        [z * x * k - y * s, z * y * k + x * s, c + z * z * k],
    ]
    return m


def frame_rule(tangents: np.ndarray, ups: np.ndarray) -> np.ndarray:
    """(K, 3, 3) rotations (columns X, Y, Z) of the course's align rule (docs/formats.md 3.1).

    For each tangent and previous Y (both (K, 3)): X = normalize(tangent),
    Z = normalize(X x Y_prev), Y = normalize(Z x X). Where the tangent vanishes X is +X;
    where it is parallel to Y_prev, Z is taken perpendicular to X and a fixed helper axis
    (+Z, or +X when X is near +-Z).
    """
    x = np.asarray(tangents, dtype=np.float64)
    length = np.linalg.norm(x, axis=1, keepdims=True)
    flat = length < 1e-12
    x = np.where(flat, [1.0, 0.0, 0.0], x / np.where(flat, 1.0, length))
    z = np.cross(x, ups)
    length = np.linalg.norm(z, axis=1, keepdims=True)
    helper = np.where(np.abs(x[:, 2:3]) < 0.9, [0.0, 0.0, 1.0], [1.0, 0.0, 0.0])
    z = np.where(length < 1e-12, np.cross(x, helper), z)
    z /= np.linalg.norm(z, axis=1, keepdims=True)
    y = np.cross(z, x)
    y /= np.linalg.norm(y, axis=1, keepdims=True)
    return np.stack([x, y, z], axis=-1)


class FrameState:
    """The up vector each aligned path carries from one evaluation to the next.

    The course's align rule (docs/formats.md 3.1) depends on the previous frame's Y, so an
    aligned path's orientation depends on the sequence of times it was evaluated at:
    evaluate in increasing time order with one FrameState to reproduce the engine. A
    fresh state starts every path from Y_prev = (0, 1, 0).
    """

    def __init__(self) -> None:
        self._up: dict[int, np.ndarray] = {}

    def up(self, path: CatmullRomPath) -> np.ndarray:
        """The Y carried for `path` (initially +Y)."""
        return self._up.get(id(path), np.array([0.0, 1.0, 0.0]))

    def set_up(self, path: CatmullRomPath, up: np.ndarray) -> None:
        """Remember the Y of `path`'s latest frame."""
        self._up[id(path)] = up


class Transform(Protocol):
    """Anything with a matrix at time t; `period` is None for static transforms."""

    source: Source

    @property
    def period(self) -> float | None:
        """Seconds per loop, or None when static."""
        ...

    def matrix_at(self, t: float = 0.0, state: FrameState | None = None) -> np.ndarray:
        """4x4 matrix at time t (seconds)."""
        ...


@dataclass(frozen=True)
class Translate:
    """A static translation."""

    offset: tuple[float, float, float]
    source: Source = field(default=Source(), compare=False)
    period = None

    def matrix_at(self, t: float = 0.0, state: FrameState | None = None) -> np.ndarray:
        """The translation matrix (independent of t)."""
        return translation(np.asarray(self.offset, dtype=np.float64))


@dataclass(frozen=True)
class Rotate:
    """A static rotation of `angle` degrees counter-clockwise about `axis`."""

    angle: float
    axis: tuple[float, float, float]
    source: Source = field(default=Source(), compare=False)
    period = None

    def __post_init__(self) -> None:
        rotation(0.0, np.asarray(self.axis))  # refuses a zero axis now, not at draw time

    def matrix_at(self, t: float = 0.0, state: FrameState | None = None) -> np.ndarray:
        """The rotation matrix (independent of t)."""
        return rotation(self.angle, np.asarray(self.axis))


@dataclass(frozen=True)
class Scale:
    """A static (possibly non-uniform, possibly mirroring) scale."""

    factors: tuple[float, float, float]
    source: Source = field(default=Source(), compare=False)
    period = None

    def matrix_at(self, t: float = 0.0, state: FrameState | None = None) -> np.ndarray:
        """The scale matrix (independent of t)."""
        return scaling(np.asarray(self.factors, dtype=np.float64))


@dataclass(frozen=True)
class Spin:
    """A full 360-degree turn every `time` seconds, counter-clockwise about `axis`, looping."""

    time: float
    axis: tuple[float, float, float]
    source: Source = field(default=Source(), compare=False)

    def __post_init__(self) -> None:
        if not (math.isfinite(self.time) and self.time > 0):
            raise MeshgenError(f"spin time must be > 0 seconds, got {self.time}")
        rotation(0.0, np.asarray(self.axis))

    @property
    def period(self) -> float:
        """Seconds per turn."""
        return self.time

    def angle_at(self, t: float) -> float:
        """Angle in degrees at time t, wrapped to [0, 360)."""
        return (360.0 * t / self.time) % 360.0

    def matrix_at(self, t: float = 0.0, state: FrameState | None = None) -> np.ndarray:
        """The rotation at time t."""
        return rotation(self.angle_at(t), np.asarray(self.axis))


@dataclass(frozen=True, eq=False)
class CatmullRomPath:
    """A closed uniform Catmull-Rom loop through N >= 4 points taking `time` seconds.

    Segment i (of N, each T/N seconds) runs from P[i] to P[i+1], shaped by P[i-1] and
    P[i+2] (indices modulo N). With `align`, the model is turned along the curve by the
    course's frame rule (see FrameState) after the translation.
    """

    points: np.ndarray
    time: float
    align: bool = False
    source: Source = field(default=Source(), compare=False)

    def __post_init__(self) -> None:
        pts = np.array(self.points, dtype=np.float64)
        if pts.ndim != 2 or pts.shape[1] != 3:
            raise MeshgenError(f"path points must be (N, 3), got shape {pts.shape}")
        if len(pts) < 4:
            raise MeshgenError(f"a Catmull-Rom path needs at least 4 points, got {len(pts)}")
        if not np.isfinite(pts).all():
            raise MeshgenError("path points must be finite")
        if not (math.isfinite(self.time) and self.time > 0):
            raise MeshgenError(f"path time must be > 0 seconds, got {self.time}")
        pts.flags.writeable = False
        object.__setattr__(self, "points", pts)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, CatmullRomPath):
            return NotImplemented
        return (
            np.array_equal(self.points, other.points)
            and self.time == other.time
            and self.align == other.align
        )

    __hash__ = object.__hash__

    @property
    def period(self) -> float:
        """Seconds per loop."""
        return self.time

    def segment(self, t: float | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(segment index i, local parameter in [0, 1)) at time(s) t."""
        n = len(self.points)
        g = (np.asarray(t, dtype=np.float64) / self.time) % 1.0 * n
        i = np.minimum(np.floor(g).astype(np.int64), n - 1)
        return i, g - i

    def _combine(self, i: np.ndarray, powers: np.ndarray) -> np.ndarray:
        """sum over k of (powers . M)[k] * P[i - 1 + k]: (..., 3) for (...,) segments."""
        weights = powers @ CATMULL_ROM
        n = len(self.points)
        out = np.zeros(weights.shape[:-1] + (3,))
        for k in range(4):  # the four control points, each for every sample at once
            out += weights[..., k, None] * self.points[(i + k - 1) % n]
        return out

    def position(self, t: float | np.ndarray) -> np.ndarray:
        """Point(s) on the curve at time(s) t: (3,) or (K, 3)."""
        i, u = self.segment(t)
        return self._combine(i, np.stack([u**3, u**2, u, np.ones_like(u)], axis=-1))

    def tangent(self, t: float | np.ndarray) -> np.ndarray:
        """Derivative with respect to the segment parameter, [3u^2 2u 1 0] . M . P."""
        i, u = self.segment(t)
        return self._combine(
            i, np.stack([3 * u**2, 2 * u, np.ones_like(u), np.zeros_like(u)], axis=-1)
        )

    def velocity(self, t: float | np.ndarray) -> np.ndarray:
        """Derivative with respect to time (units per second)."""
        return self.tangent(t) * (len(self.points) / self.time)

    def frames(self, times: np.ndarray, state: FrameState | None = None) -> np.ndarray:
        """(K, 3, 3) rotations (columns X, Y, Z) of the course's align rule at `times`.

        X = normalize(tangent), Z = normalize(X x Y_prev), Y = normalize(Z x X), each
        frame's Y carried to the next, starting from `state`'s (or +Y); the last Y is
        stored back in `state`. Evaluate in increasing time order to follow the engine.
        Where the tangent vanishes X is +X; where it is parallel to Y_prev, Z is taken
        perpendicular to X and a fixed helper axis. The recurrence is sequential, so it
        runs in plain floats over tangents computed all at once (numpy's per-call cost
        would make it twenty times slower); frame_rule is the same step for many frames
        whose Y_prev are known.
        """
        times = np.atleast_1d(np.asarray(times, dtype=np.float64))
        tangents = self.tangent(times).reshape(-1, 3)
        ux, uy, uz = (0.0, 1.0, 0.0) if state is None else state.up(self).tolist()
        out = np.empty((len(times), 3, 3))
        for k, (x0, x1, x2) in enumerate(tangents.tolist()):
            xl = math.sqrt(x0 * x0 + x1 * x1 + x2 * x2)
            x0, x1, x2 = (1.0, 0.0, 0.0) if xl < 1e-12 else (x0 / xl, x1 / xl, x2 / xl)
            z0, z1, z2 = x1 * uz - x2 * uy, x2 * ux - x0 * uz, x0 * uy - x1 * ux
            zl = math.sqrt(z0 * z0 + z1 * z1 + z2 * z2)
            if zl < 1e-12:
                h0, h1, h2 = (0.0, 0.0, 1.0) if abs(x2) < 0.9 else (1.0, 0.0, 0.0)
                z0, z1, z2 = x1 * h2 - x2 * h1, x2 * h0 - x0 * h2, x0 * h1 - x1 * h0
                zl = math.sqrt(z0 * z0 + z1 * z1 + z2 * z2)
            z0, z1, z2 = z0 / zl, z1 / zl, z2 / zl
            y0, y1, y2 = z1 * x2 - z2 * x1, z2 * x0 - z0 * x2, z0 * x1 - z1 * x0
            yl = math.sqrt(y0 * y0 + y1 * y1 + y2 * y2)
            ux, uy, uz = y0 / yl, y1 / yl, y2 / yl
            out[k] = ((x0, ux, z0), (x1, uy, z1), (x2, uz, z2))
        if state is not None:
            state.set_up(self, np.array([ux, uy, uz]))
        return out

    def frame(self, t: float, state: FrameState | None = None) -> np.ndarray:
        """The align-rule rotation at one time t (see frames), carrying `state` on."""
        return self.frames(np.array([t]), state)[0]

    def matrix_at(self, t: float = 0.0, state: FrameState | None = None) -> np.ndarray:
        """Translation to the curve point at t, then (with align) the curve frame."""
        m = translation(self.position(t))
        if self.align:
            m[:3, :3] = self.frame(t, state)
        return m
