"""Animation keys: spins, paths and aligned paths turned into timed keys, within a tolerance.

Every writer that stores an animation as keys (glTF channels, USD time samples) takes
them from here, so the key times, the cap and the sampling error are the same for all.
Two ways to end a run of keys over [0, duration]:

- a clip (cover=False): the last key is exactly at `duration`, holding the value there;
- whole steps (cover=True): keys go on to the first step at or after `duration`, so that
  a format whose samples hold their last value still shows the full last step.
"""

from __future__ import annotations

import math

import numpy as np
from meshgen.scenes.model import Scene
from meshgen.scenes.orientation import axis_angle_quaternions, frame_quaternions
from meshgen.scenes.transforms import CATMULL_ROM, CatmullRomPath, FrameState, Spin

from meshgen.errors import MeshgenError

#: The most keys a scene's animation may need: no one channel gets more, and a writer
#: whose samples do not loop (each short period repeated through the longest) checks
#: the sum over all channels against it too. Beyond it files run to tens of megabytes,
#: and a scene that needs it has usually given some times in milliseconds.
MAX_KEYS = 2_000_000
#: Spins get a key every quarter turn: slerp (and a linearly interpolated angle) between
#: keys 90 degrees apart about one axis is exactly the uniform turn, and keys well under
#: 180 degrees apart keep slerp from taking the other way round.
SPIN_KEYS_PER_TURN = 4
#: Aligned paths: rotation keys per path segment when they are keyed on a fixed grid
#: (the course's frame rule, sampled in time order).
ALIGN_SAMPLES_PER_SEGMENT = 32
#: Default largest distance between a path's polyline of samples and the true curve, as a
#: fraction of the diagonal of the bounding box of the path's control points.
PATH_TOLERANCE = 1e-3


def key_times(step: float, duration: float, what: str, *, cover: bool = False) -> np.ndarray:
    """0, step, 2 step, ... over [0, duration]: ending at `duration` (a clip) or covering it.

    Refuses more than MAX_KEYS keys, naming `what` needs them.
    """
    if cover:
        count = max(1, math.ceil(duration / step - 1e-9))
    else:
        count = int(math.floor(duration / step + 1e-9))
    if count + 1 > MAX_KEYS:
        raise MeshgenError(
            f"{what} would need {count + 1:,} keys to repeat through the {duration:g} s clip "
            f"(the longest period); at most {MAX_KEYS:,} are written. Are some times in "
            "milliseconds?"
        )
    times = np.arange(count + 1) * step
    if cover:
        return times
    if duration - times[-1] > 1e-9 * max(1.0, duration):
        times = np.append(times, duration)
    else:
        times[-1] = duration
    return times


def spin_angles(
    spin: Spin, duration: float, *, cover: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    """Key times and turned angles (degrees, unwrapped) of a spin, a key per quarter turn."""
    step = spin.time / SPIN_KEYS_PER_TURN
    times = key_times(step, duration, f"a {spin.time:g} s spin", cover=cover)
    angles = np.arange(len(times)) * (360.0 / SPIN_KEYS_PER_TURN)
    if not cover:  # the clip's last key may fall between two quarter turns
        angles[-1] = 360.0 * times[-1] / spin.time
    return times, angles


def spin_keys(spin: Spin, duration: float) -> tuple[np.ndarray, np.ndarray]:
    """Key times and (K, 4) quaternions (x, y, z, w) of a spin over the clip [0, duration]."""
    times, angles = spin_angles(spin, duration)
    return times, axis_angle_quaternions(spin.axis, np.radians(angles))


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
    times = key_times(step, duration, f"a {path.time:g} s path")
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


def align_quaternions(path: CatmullRomPath, times: np.ndarray) -> np.ndarray:
    """(K, 4) sign-continuous quaternions (x, y, z, w) of an aligned path's frame at `times`.

    The course's frame rule carries its up vector from one time to the next, so `times`
    must increase; the frames start from a fresh FrameState (up = +Y) at the first.
    """
    return frame_quaternions(path.frames(times, FrameState()))


def align_keys(path: CatmullRomPath, duration: float) -> tuple[np.ndarray, np.ndarray]:
    """Key times and quaternions of an aligned path's frame, ALIGN_SAMPLES_PER_SEGMENT a segment."""
    step = path.time / len(path.points) / ALIGN_SAMPLES_PER_SEGMENT
    times = key_times(step, duration, f"a {path.time:g} s aligned path")
    return times, align_quaternions(path, times)


def path_tolerance(path: CatmullRomPath, relative: float) -> float:
    """The absolute sampling tolerance of a path: `relative` x its control points' bbox diagonal."""
    pts = path.points
    return float(relative * np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))


def path_sample_times(path: CatmullRomPath, relative: float = PATH_TOLERANCE) -> np.ndarray:
    """Sample times in [0, T] so that the polyline through them stays within the tolerance.

    Linear interpolation of a C2 curve over a parameter step h errs by at most
    h^2/8 * max|p''| (the interpolation error bound, from the integral form of the
    remainder, holds for vector-valued curves too). On a Catmull-Rom segment p'' is
    affine in u, so its norm is largest at u = 0 or 1; each segment i gets
    n_i = ceil(sqrt(max|p''| / (8 tol))) equal steps. Segment ends are always samples.
    """
    n_points = len(path.points)
    tol = path_tolerance(path, relative)
    idx = (np.arange(n_points)[:, None] + np.arange(-1, 3)) % n_points
    ctrl = path.points[idx]  # (N, 4, 3)
    d2_start = np.einsum("k,kl,nlj->nj", [0.0, 2.0, 0.0, 0.0], CATMULL_ROM, ctrl)
    d2_end = np.einsum("k,kl,nlj->nj", [6.0, 2.0, 0.0, 0.0], CATMULL_ROM, ctrl)
    bend = np.maximum(np.linalg.norm(d2_start, axis=1), np.linalg.norm(d2_end, axis=1))
    if tol > 0:
        steps = np.maximum(1, np.ceil(np.sqrt(bend / (8.0 * tol)))).astype(np.int64)
    else:
        steps = np.ones(n_points, dtype=np.int64)
    segment = np.repeat(np.arange(n_points), steps)
    starts = np.cumsum(steps) - steps
    local = (np.arange(int(steps.sum())) - np.repeat(starts, steps)) / np.repeat(steps, steps)
    times = (segment + local) * (path.time / n_points)
    return np.append(times, path.time)


def _repeats(period: float, duration: float) -> int:
    """Whole periods that cover [0, duration] (at least one)."""
    return max(1, math.ceil(duration / period - 1e-9))


def sampled_path_times(
    path: CatmullRomPath, duration: float, relative: float = PATH_TOLERANCE
) -> np.ndarray:
    """Times covering [0, duration] with whole periods, each sampled within the tolerance.

    The translation interpolated linearly between these times stays within
    path_tolerance(path, relative) of the curve; an aligned path's frame is keyed at the
    same times (align_quaternions).
    """
    one = path_sample_times(path, relative)
    inner = one[:-1]
    repeats = _repeats(path.time, duration)
    full = (inner[None, :] + path.time * np.arange(repeats)[:, None]).reshape(-1)
    return np.append(full, repeats * path.time)


def sample_count(
    transform: Spin | CatmullRomPath, duration: float, relative: float = PATH_TOLERANCE
) -> int:
    """How many keys an animated transform gets over [0, duration] by whole steps.

    A spin: spin_angles(cover=True); a path: sampled_path_times, twice when aligned (the
    translation and the frame). Counted without making them.
    """
    if isinstance(transform, Spin):
        return max(1, math.ceil(SPIN_KEYS_PER_TURN * duration / transform.time - 1e-9)) + 1
    per_loop = len(path_sample_times(transform, relative)) - 1
    count = _repeats(transform.time, duration) * per_loop + 1
    return count * (2 if transform.align else 1)


def check_key_budget(
    scene: Scene, relative: float = PATH_TOLERANCE, budget: int = MAX_KEYS
) -> None:
    """Refuse a scene whose animations, repeated through its loop, need over `budget` keys."""
    loop = scene.loop_duration()
    counts = [(sample_count(tr, loop, relative), tr) for _, tr in scene.animations()]
    total = sum(c for c, _ in counts)
    if total <= budget:
        return
    count, worst = max(counts, key=lambda item: item[0])
    raise MeshgenError(
        f"the animation needs {total} time samples, over the limit of {budget}: samples "
        f"that do not loop repeat this {worst.time:g} s period over the whole {loop:g} s "
        f"loop (the longest period) with {count} samples; are some times in milliseconds, "
        "or can the longest period be shorter?",
        file=worst.source.file, line=worst.source.line, element=worst.source.element,
    )
