"""Animation keys: spins, paths and aligned paths turned into timed keys, within a tolerance.

The one sampler of meshgen: the glTF writer (both its `sampled` and `cubic` animations)
and the USD writer take every key from a `Sampler`, so key times, the cap, the sampling
error and the aligned frames are the same for all. docs/export.md, "Animation", says
what the keys promise.

- The tolerance is absolute, in world units: `relative` (ANIMATION_TOLERANCE) times the
  diagonal of the scene's bounding box at t = 0 (scene_tolerance). Keys are placed so that
  every vertex of every body, with every channel interpolated between keys, stays within
  it of meshgen's evaluation: linearly and component-wise (quaternions too, normalised
  afterwards, as Blender does) and by slerp (as three.js and USD do) alike.
- Aligned paths' frames follow the course's rule run at ALIGN_SAMPLES_PER_SEGMENT steps a
  path segment from t = 0 (AlignedFrames): meshgen's evaluation of them at any time.
- Two ways to end a run of keys over [0, duration]: a clip (cover=False) whose last key
  is exactly at `duration`; whole steps (cover=True), keys going on to the first step at or
  after `duration`, so a format whose samples hold their last value shows the last step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from meshgen.scenes.model import Node, Scene
from meshgen.scenes.orientation import axis_angle_quaternions, continuous, frame_quaternions
from meshgen.scenes.transforms import (
    CATMULL_ROM,
    CatmullRomPath,
    FrameState,
    Rotate,
    Scale,
    Spin,
    Translate,
    frame_rule,
)

from meshgen.errors import MeshgenError

#: The most keys a scene's animation may have, over all its channels together: beyond it
#: files run to tens of megabytes, and a scene that needs it has usually given some times
#: in milliseconds, or periods so far apart that only a shorter clip makes sense.
MAX_KEYS = 2_000_000
#: Exact spins (slerp between keys) get a key every quarter turn: slerp (and a linearly
#: interpolated angle) between keys 90 degrees apart about one axis is exactly the
#: uniform turn, and keys well under 180 degrees apart keep slerp the short way round.
SPIN_KEYS_PER_TURN = 4
#: The rate the course's frame rule runs at for aligned paths: steps per path segment.
ALIGN_SAMPLES_PER_SEGMENT = 32
#: Default animation tolerance, as a fraction of the diagonal of the scene's bounding box
#: at t = 0 (scene_tolerance).
ANIMATION_TOLERANCE = 1e-4
#: Where the error between two keys is measured when it has no closed form (a fraction of
#: the interval), and the share of the tolerance the measurements must stay under, so
#: that a peak between them stays within the whole of it.
PROBES = np.linspace(0.0, 1.0, 9)[1:-1]
PROBE_MARGIN = 0.5
#: How to get a clip that fits, named by every refusal of too many keys.
SHORTER = "export a shorter clip with --duration SECONDS (or a larger --tolerance)"


def key_times(step: float, duration: float, what: str, *, cover: bool = False,
              source: Any = None) -> np.ndarray:
    """0, step, 2 step, ... over [0, duration]: ending at `duration` (a clip) or covering it.

    Refuses more than MAX_KEYS keys, naming `what` needs them (and its `source`'s place).
    """
    if cover:
        count = max(1, math.ceil(duration / step - 1e-9))
    else:
        count = int(math.floor(duration / step + 1e-9))
    if count + 1 > MAX_KEYS:
        raise MeshgenError(
            f"{what} would need {count + 1:,} keys to repeat through the {duration:g} s clip"
            f"; at most {MAX_KEYS:,} are written. Are some times in milliseconds? Or "
            f"{SHORTER}", **_place(source)
        )
    times = np.arange(count + 1) * step
    if cover:
        return times
    if duration - times[-1] > 1e-9 * max(1.0, duration):
        times = np.append(times, duration)
    else:
        times[-1] = duration
    return times


def _place(source: Any) -> dict[str, Any]:
    """The file, line and element of a transform's Source, as MeshgenError takes them."""
    if source is None:
        return {}
    return {"file": source.file, "line": source.line, "element": source.element}


def spin_angles(
    spin: Spin, duration: float, *, cover: bool = False, per_turn: int = SPIN_KEYS_PER_TURN,
    source: Any = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Key times and turned angles (degrees, unwrapped) of a spin, `per_turn` keys a turn."""
    step = spin.time / per_turn
    times = key_times(step, duration, f"a {spin.time:g} s spin", cover=cover, source=source)
    angles = np.arange(len(times)) * (360.0 / per_turn)
    if not cover:  # the clip's last key may fall between two quarter turns
        angles[-1] = 360.0 * times[-1] / spin.time
    return times, angles


def path_keys(path: CatmullRomPath, duration: float) -> tuple[np.ndarray, np.ndarray]:
    """Key times and (K, 3, 3) [in-tangent, value, out-tangent] cubic Hermite keys of a path.

    Key i at t = i T/N holds P[i mod N] with tangent m[i] / (T/N), m[i] = (P[i+1] - P[i-1]) / 2:
    the cubic Hermite segment between two keys is then the uniform Catmull-Rom segment,
    exactly. A key at the end of the clip that falls inside a segment gets the curve's value
    and velocity there; the cubic between it and the previous key is the same cubic.
    """
    points = path.points
    n = len(points)
    step = path.time / n
    times = key_times(step, duration, f"a {path.time:g} s path", source=path.source)
    tangents = (np.roll(points, -1, axis=0) - np.roll(points, 1, axis=0)) / 2.0 / step
    ordinal = np.rint(times / step).astype(np.int64)
    on_key = np.isclose(ordinal * step, times, rtol=0, atol=1e-9 * max(1.0, duration))
    keys = np.empty((len(times), 3, 3))
    keys[:, 1] = points[ordinal % n]
    keys[:, 0] = keys[:, 2] = tangents[ordinal % n]
    off = ~on_key
    if off.any():
        keys[off, 1] = path.position(times[off])
        keys[off, 0] = keys[off, 2] = path.velocity(times[off])
    return times, keys


def path_sample_times(path: CatmullRomPath, tol: float) -> np.ndarray:
    """Sample times in [0, T] so that the polyline through them stays within `tol` of the curve.

    Linear interpolation of a C2 curve over a parameter step h errs by at most
    h^2/8 * max|p''| (the interpolation error bound, from the integral form of the
    remainder, holds for vector-valued curves too). On a Catmull-Rom segment p'' is
    affine in u, so its norm is largest at u = 0 or 1; each segment i gets
    n_i = ceil(sqrt(max|p''| / (8 tol))) equal steps. Segment ends are always samples.
    """
    n_points = len(path.points)
    idx = (np.arange(n_points)[:, None] + np.arange(-1, 3)) % n_points
    ctrl = path.points[idx]  # (N, 4, 3)
    d2_start = np.einsum("k,kl,nlj->nj", [0.0, 2.0, 0.0, 0.0], CATMULL_ROM, ctrl)
    d2_end = np.einsum("k,kl,nlj->nj", [6.0, 2.0, 0.0, 0.0], CATMULL_ROM, ctrl)
    bend = np.maximum(np.linalg.norm(d2_start, axis=1), np.linalg.norm(d2_end, axis=1))
    with np.errstate(divide="ignore", invalid="ignore"):
        wanted = np.ceil(np.sqrt(bend / (8.0 * tol)))
    wanted = np.where(np.isfinite(wanted), wanted, 1.0)
    if wanted.sum() > MAX_KEYS:
        raise MeshgenError(
            f"a {path.time:g} s path would need {wanted.sum():,.0f} keys a loop to stay within "
            f"{tol:g}; at most {MAX_KEYS:,} are written: {SHORTER}"
        )
    steps = np.maximum(1, wanted).astype(np.int64)
    segment = np.repeat(np.arange(n_points), steps)
    starts = np.cumsum(steps) - steps
    local = (np.arange(int(steps.sum())) - np.repeat(starts, steps)) / np.repeat(steps, steps)
    times = (segment + local) * (path.time / n_points)
    return np.append(times, path.time)




def repeated(one: np.ndarray, period: float, duration: float, *, cover: bool,
             source: Any = None) -> np.ndarray:
    """The times `one` of a single period [0, period] (both ends in it) repeated over
    [0, duration]: a clip ends exactly at `duration`, whole periods cover it."""
    inner = one[:-1]
    loops = max(1, math.ceil(duration / period - 1e-9))
    if loops * len(inner) + 1 > MAX_KEYS:
        raise MeshgenError(
            f"a {period:g} s period keyed {len(inner):,} times a loop would need "
            f"{loops * len(inner) + 1:,} keys over the {duration:g} s clip; at most "
            f"{MAX_KEYS:,} are written: {SHORTER}", **_place(source)
        )
    full = np.append((inner[None, :] + period * np.arange(loops)[:, None]).reshape(-1),
                     loops * period)
    if cover:
        return full
    full = full[full < duration - 1e-9 * max(1.0, duration)]
    return np.append(full, duration)


# -- meshgen's evaluation ------------------------------------------------------------------


class AlignedFrames:
    """meshgen's frame of every aligned path at any time, as every export keys it.

    The course's rule (CatmullRomPath.frames) carries each frame's up vector to the next,
    so a frame depends on the times evaluated before it. Exports fix those times: the rule
    runs from t = 0 (up = +Y) at ALIGN_SAMPLES_PER_SEGMENT steps a path segment, and at a
    time between two steps it is applied to the up of the step at or before it. Frames
    are continuous in t (at a step the rule gives that step's frame back).
    """

    def __init__(self) -> None:
        self._ups: dict[int, tuple[np.ndarray, FrameState]] = {}

    @staticmethod
    def step(path: CatmullRomPath) -> float:
        """Seconds between two steps of the rule."""
        return path.time / len(path.points) / ALIGN_SAMPLES_PER_SEGMENT

    def ups(self, path: CatmullRomPath, times: np.ndarray) -> np.ndarray:
        """(K, 3) the up vector carried to each of `times` (>= 0) from the step before."""
        h = self.step(path)
        index = np.floor(np.asarray(times, dtype=np.float64) / h + 1e-9).astype(np.int64)
        index = np.maximum(index, 0)
        need = int(index.max(initial=0)) + 1
        grid, state = self._ups.get(id(path), (np.empty((0, 3)), FrameState()))
        if len(grid) < need:
            if need > MAX_KEYS:
                raise MeshgenError(
                    f"a {path.time:g} s aligned path would need {need:,} steps of its frame "
                    f"rule; at most {MAX_KEYS:,} are taken: {SHORTER}"
                )
            more = np.arange(len(grid), max(need, 2 * len(grid))) * h
            grid = np.concatenate([grid, path.frames(more, state)[:, :, 1]])
            self._ups[id(path)] = (grid, state)
        return grid[index]

    def frames(self, path: CatmullRomPath, times: np.ndarray) -> np.ndarray:
        """(K, 3, 3) the path's frames at `times`, in any order."""
        times = np.atleast_1d(np.asarray(times, dtype=np.float64))
        return frame_rule(path.tangent(times).reshape(-1, 3), self.ups(path, times))

    def quaternions(self, path: CatmullRomPath, times: np.ndarray) -> np.ndarray:
        """(K, 4) sign-continuous quaternions (x, y, z, w) of the frames at increasing `times`."""
        return frame_quaternions(self.frames(path, times))

    def state(self, t: float) -> FrameState:
        """A FrameState giving every aligned path its frame at t (Scene.world_matrices(t, it))."""
        return _FramesAt(self, t)


class _FramesAt(FrameState):
    """The up vectors of AlignedFrames at one time; what the rule makes of them is not kept."""

    def __init__(self, frames: AlignedFrames, t: float) -> None:
        super().__init__()
        self.frames, self.t = frames, t

    def up(self, path: CatmullRomPath) -> np.ndarray:
        return self.frames.ups(path, np.array([self.t]))[0]

    def set_up(self, path: CatmullRomPath, up: np.ndarray) -> None:
        """Nothing: each time's up comes from the fixed steps."""


def world_matrices(scene: Scene, t: float, frames: AlignedFrames | None = None) -> list[np.ndarray]:
    """meshgen's world 4x4 of every node at time t (in the order of scene.nodes()), aligned
    paths by AlignedFrames: what every export of the scene is keyed to follow."""
    return scene.world_matrices(t, (frames or AlignedFrames()).state(t))


def scene_tolerance(scene: Scene, relative: float = ANIMATION_TOLERANCE) -> float:
    """The absolute animation tolerance: `relative` x the diagonal of the scene's bounding box
    at t = 0 (1 scene unit when nothing is drawn)."""
    if not (math.isfinite(relative) and relative > 0):
        raise MeshgenError(f"the animation tolerance must be a number > 0, got {relative:g}")
    box = scene.bounds(0.0)
    diagonal = float(np.linalg.norm(box[1] - box[0]))
    return relative * (diagonal if diagonal > 0 else 1.0)


def clip_duration(scene: Scene, duration: float | None = None) -> float:
    """The exported clip's length: `duration` when given, else one loop (the longest period)."""
    if duration is None:
        return scene.loop_duration()
    if not (math.isfinite(duration) and duration > 0):
        raise MeshgenError(f"the clip duration must be a number of seconds > 0, got {duration:g}")
    return float(duration) if scene.animations() else 0.0


# -- how far an error in one channel moves the bodies ----------------------------------------


@dataclass(frozen=True)
class Reach:
    """What an error in one animated transform does to the world positions of the bodies.

    `gain` bounds how much the transforms before it (its node's and its ancestors') stretch
    a distance; `radius` bounds the distance from its origin of every vertex it moves, in
    its own frame, at any time. A translation off by d moves vertices by <= gain d; a
    rotation off by an angle a by <= gain radius 2 sin(a / 2).
    """

    gain: float
    radius: float


def _path_radius(path: CatmullRomPath) -> float:
    """Farthest point of the loop from its origin (over a fine sampling, with a margin)."""
    times = np.linspace(0.0, path.time, 64 * len(path.points) + 1)
    return float(np.linalg.norm(path.position(times), axis=1).max()) * 1.001


def _through(transforms: list[Any], radius: float) -> float:
    """A bound on |M x| for |x| <= radius, M the product of `transforms` at any time."""
    for tr in reversed(transforms):
        if isinstance(tr, Translate):
            radius += float(np.linalg.norm(tr.offset))
        elif isinstance(tr, Scale):
            radius *= float(np.abs(tr.factors).max())
        elif isinstance(tr, CatmullRomPath):
            radius += _path_radius(tr)
        elif not isinstance(tr, (Rotate, Spin)):
            raise MeshgenError(f"cannot key a transform of type {type(tr).__name__}")
    return radius


def _inner_radius(node: Node) -> float:
    """A bound on the distance of every vertex below `node` from its origin (after its own
    transforms), at any time."""
    radius = 0.0
    for model in node.models:
        if model.mesh is not None and model.mesh.vertex_count:
            box = model.mesh.bounds().astype(np.float64)
            radius = max(radius, float(np.linalg.norm(np.abs(box).max(axis=0))))
    for child in node.children:
        radius = max(radius, _through(child.transforms, _inner_radius(child)))
    return radius


def _reaches(scene: Scene) -> tuple[dict[tuple[int, int], Reach], int]:
    """Reach of every animated transform, keyed (id(node), id(transform)), and the most
    animated channels on the way from the root to any body (an aligned path has two)."""
    reaches: dict[tuple[int, int], Reach] = {}
    deepest = 0

    def visit(node: Node, gain: float, depth: int) -> None:
        nonlocal deepest
        inner = _inner_radius(node)
        for k, tr in enumerate(node.transforms):
            if isinstance(tr, (Spin, CatmullRomPath)):
                reaches[(id(node), id(tr))] = Reach(gain, _through(node.transforms[k + 1:], inner))
                depth += 2 if isinstance(tr, CatmullRomPath) and tr.align else 1
            elif isinstance(tr, Scale):
                gain *= float(np.abs(tr.factors).max())
        if node.models:
            deepest = max(deepest, depth)
        for child in node.children:
            visit(child, gain, depth)

    visit(scene.root, 1.0, 0)
    return reaches, max(deepest, 1)


# -- the sampler ------------------------------------------------------------------------------


def _angle_budget(share: float, reach: Reach) -> float:
    """The largest rotation error (radians) that moves no vertex by more than `share`."""
    lever = 2.0 * reach.gain * reach.radius
    if lever <= share:
        return math.pi
    return 2.0 * math.asin(share / lever)


def _rotation_error(q0: np.ndarray, q1: np.ndarray, u: np.ndarray, true: np.ndarray) -> np.ndarray:
    """(K, P) angle (radians) between the true rotations (K, P, 4) and both interpolations of
    the keys q0, q1 (K, 4) at fractions u (P,): normalised component-wise (Blender) and slerp."""
    q1 = q1 * np.where(np.einsum("ij,ij->i", q0, q1) < 0, -1.0, 1.0)[:, None]
    lerp = q0[:, None] * (1 - u)[None, :, None] + q1[:, None] * u[None, :, None]
    lerp /= np.linalg.norm(lerp, axis=-1, keepdims=True)
    cos = np.clip(np.einsum("ij,ij->i", q0, q1), -1.0, 1.0)
    omega = np.arccos(cos)[:, None, None]
    small = omega < 1e-9
    safe = np.where(small, 1.0, np.sin(omega))
    w0 = np.where(small, (1 - u)[None, :, None], np.sin((1 - u)[None, :, None] * omega) / safe)
    w1 = np.where(small, u[None, :, None], np.sin(u[None, :, None] * omega) / safe)
    slerp = w0 * q0[:, None] + w1 * q1[:, None]

    def angle(q: np.ndarray) -> np.ndarray:
        dot = np.abs(np.einsum("kpi,kpi->kp", q, true))
        chord = np.sqrt(np.maximum(0.0, 2.0 - 2.0 * np.minimum(dot, 1.0)))
        return 4.0 * np.arcsin(np.minimum(chord / 2.0, 1.0))  # chord = 2 sin(angle / 4)

    return np.maximum(angle(lerp), angle(slerp))


def linear_spin_turn(budget: float) -> int:
    """Keys a turn (4 x a power of 2) for a uniform turn keyed by quaternions to stay within
    `budget` radians, interpolated component-wise or by slerp (exact) alike."""
    per_turn = SPIN_KEYS_PER_TURN
    u = np.linspace(0.0, 1.0, 65)[1:-1]
    while per_turn < MAX_KEYS:
        step = 2.0 * math.pi / per_turn
        q = axis_angle_quaternions((0, 0, 1), np.array([0.0, step]))
        true = axis_angle_quaternions((0, 0, 1), u * step)[None]
        if _rotation_error(q[:1], q[1:], u, true).max() <= budget:
            return per_turn
        per_turn *= 2
    return per_turn


class Sampler:
    """Every key of one scene's export: made once per animated transform, on request.

    `tolerance` is relative (scene_tolerance); `duration` the clip (clip_duration). Each
    channel gets an equal share of the tolerance: the most channels any body's world
    position depends on share it, so their errors together stay within it. `exact_spins`
    keys spins a quarter turn apart (exact for a format that slerps); otherwise spins get
    as many keys as component-wise interpolation needs. `cover` ends runs of keys by whole
    steps (see the module's docstring). Refuses more than `budget` keys in all.
    """

    def __init__(self, scene: Scene, tolerance: float = ANIMATION_TOLERANCE,
                 duration: float | None = None, *, exact_spins: bool = False,
                 cover: bool = False, budget: int = MAX_KEYS) -> None:
        self.scene = scene
        self.duration = clip_duration(scene, duration)
        self.tolerance = scene_tolerance(scene, tolerance)
        self.reaches, depth = _reaches(scene)
        self.share = self.tolerance / depth
        self.exact_spins = exact_spins
        self.cover = cover
        self.frames = AlignedFrames()
        self.count = 0
        self.budget = budget

    def _reach(self, node: Node, transform: Any) -> Reach:
        return self.reaches[(id(node), id(transform))]

    def _counted(self, times: np.ndarray, what: Any) -> np.ndarray:
        """`times`, added to the keys made so far (refused when they would be too many)."""
        self._check(len(times), what)
        self.count += len(times)
        return times

    def _check(self, more: int, what: Any) -> None:
        if self.count + more > self.budget:
            raise MeshgenError(
                f"the animation needs over {self.budget:,} keys over the {self.duration:g} s clip "
                f"(the longest period, unless a duration is given); this {what.time:g} s "
                f"period alone takes {more:,}: {SHORTER}", **_place(what.source)
            )

    def spin(self, node: Node, spin: Spin) -> tuple[np.ndarray, np.ndarray]:
        """Key times and turned angles (degrees, unwrapped) of a spin."""
        per_turn = SPIN_KEYS_PER_TURN
        if not self.exact_spins:
            # measured on a fine grid of the one interval all intervals are: a small margin
            per_turn = linear_spin_turn(0.9 * _angle_budget(self.share, self._reach(node, spin)))
        times, angles = spin_angles(spin, self.duration, cover=self.cover, per_turn=per_turn,
                                    source=spin.source)
        return self._counted(times, spin), angles

    def spin_quaternions(self, node: Node, spin: Spin) -> tuple[np.ndarray, np.ndarray]:
        """Key times and (K, 4) quaternions (x, y, z, w) of a spin."""
        times, angles = self.spin(node, spin)
        return times, axis_angle_quaternions(spin.axis, np.radians(angles))

    def path_hermite(self, path: CatmullRomPath) -> tuple[np.ndarray, np.ndarray]:
        """Key times and exact cubic Hermite keys of a path over the clip (path_keys)."""
        times, keys = path_keys(path, self.duration)
        return self._counted(times, path), keys

    def path_times(self, node: Node, path: CatmullRomPath) -> np.ndarray:
        """Key times of a path's translation, its positions interpolated linearly."""
        reach = self._reach(node, path)
        one = path_sample_times(path, self.share / max(reach.gain, 1e-300))
        return self._counted(repeated(one, path.time, self.duration, cover=self.cover,
                                           source=path.source), path)

    def aligned(self, node: Node, path: CatmullRomPath) -> tuple[np.ndarray, np.ndarray]:
        """Key times and (K, 4) continuous quaternions (x, y, z, w) of an aligned path's frame.

        Recursive bisection from the path's segment ends: an interval whose interpolated
        rotation (either way, see _rotation_error) strays at any of PROBES by more than
        PROBE_MARGIN of its share is split in two, until none does.
        """
        budget = PROBE_MARGIN * _angle_budget(self.share, self._reach(node, path))
        segment = path.time / len(path.points)
        end = self.duration
        if self.cover:
            end = max(1, math.ceil(self.duration / segment - 1e-9)) * segment
        self._check(math.ceil(end / segment), path)
        times = np.append(np.arange(0.0, end - 1e-9 * max(1.0, end), segment), end)
        quats = self.frames.quaternions(path, times)
        while True:
            a, b = times[:-1], times[1:]
            probe = a[:, None] + (b - a)[:, None] * PROBES
            true = self.frames.quaternions(path, probe.reshape(-1)).reshape(*probe.shape, 4)
            error = _rotation_error(quats[:-1], quats[1:], PROBES, true).max(axis=1)
            # an interval a millionth of a segment long is not split again: where the frame
            # jumps (the tangent passing through zero), no number of keys would do
            split = (error > budget) & (b - a > 1e-6 * segment)
            if not split.any():
                break
            self._check(len(times) + int(split.sum()), path)
            middle = (a[split] + b[split]) / 2.0
            times = np.sort(np.concatenate([times, middle]))
            quats = self.frames.quaternions(path, times)
        return self._counted(times, path), continuous(quats)
