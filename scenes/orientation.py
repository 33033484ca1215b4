"""Orientation maths all backends share: quaternions (x, y, z, w), continuity, "turn -Z toward"."""

from __future__ import annotations

import math

import numpy as np

from meshgen.errors import MeshgenError

#: The axis a light (OpenGL's spot, glTF's and USD's lights, pyrender's) shines along.
MINUS_Z = np.array([0.0, 0.0, -1.0])


def unit(vector: object) -> np.ndarray:
    """`vector` scaled to length 1; a zero or non-finite vector is refused."""
    v = np.asarray(vector, dtype=np.float64)
    length = float(np.linalg.norm(v))
    if length < 1e-12 or not math.isfinite(length):
        raise MeshgenError(f"cannot normalise the direction {v.tolist()}")
    return v / length


def turn_minus_z_toward(direction: object) -> np.ndarray:
    """The unit quaternion (x, y, z, w) of the shortest rotation taking -Z onto `direction`.

    The half-way construction q = (a x d, 1 + a . d), normalised, for unit a and d; when d
    is +Z (no shortest turn) it is half a turn about +Y.
    """
    d = unit(direction)
    c = float(MINUS_Z @ d)
    axis = np.cross(MINUS_Z, d)
    if c >= 0:
        q = np.array([*axis, 1.0 + c])
    else:
        # near +Z, 1 + c cancels; (1 + c)(1 - c) = |a x d|^2 for unit vectors gives it
        # exactly. Every part is then tiny: the axis is scaled to 1 first, so that no
        # square underflows to a subnormal (d = (0, 5e-159, 1) lost 1.5e-6 of the norm)
        scale = float(np.abs(axis).max())
        if scale == 0.0:
            return np.array([0.0, 1.0, 0.0, 0.0])
        a = axis / scale
        q = np.array([*a, scale * float(a @ a) / (1.0 - c)])
    return q / np.linalg.norm(q)


def quaternion_matrix(q: np.ndarray) -> np.ndarray:
    """The 3x3 rotation matrix of a unit quaternion (x, y, z, w) (column vectors)."""
    x, y, z, w = (float(c) for c in q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def continuous(quats: np.ndarray) -> np.ndarray:
    """Signs flipped so each quaternion lies in the same hemisphere as the one before it.

    q and -q are the same rotation; interpolating between keys takes the short way only
    when neighbouring keys have a non-negative dot product. The first key is kept as it is.
    """
    quats = np.asarray(quats, dtype=np.float64)
    if len(quats) < 2:
        return quats
    dots = np.einsum("ij,ij->i", quats[1:], quats[:-1])
    signs = np.concatenate([[1.0], np.cumprod(np.where(dots < 0, -1.0, 1.0))])
    return quats * signs[:, None]


def axis_angle_quaternions(axis: object, radians: np.ndarray) -> np.ndarray:
    """(K, 4) quaternions (x, y, z, w) of turns by `radians` about `axis`, continuous in sign.

    (sin(a/2) axis, cos(a/2)) for the unit axis: increasing angles never jump hemispheres.
    """
    a = unit(axis)
    half = np.asarray(radians, dtype=np.float64) / 2.0
    return np.concatenate([np.sin(half)[:, None] * a, np.cos(half)[:, None]], axis=1)


def frame_quaternions(frames: np.ndarray) -> np.ndarray:
    """(K, 4) sign-continuous quaternions (x, y, z, w) of (K, 3, 3) rotation matrices."""
    from scipy.spatial.transform import Rotation  # a second of start-up: only when animated

    return continuous(Rotation.from_matrix(frames).as_quat())
