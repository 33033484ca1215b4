"""Uniform scaling and Y-up <-> Z-up conversion, both through Mesh.transformed."""

from __future__ import annotations

import math

import numpy as np

from meshgen.errors import ParameterError
from meshgen.mesh import Mesh

UP_AXES = ("y", "z")


def scaled(mesh: Mesh, factor: float) -> Mesh:
    """The mesh scaled uniformly about the origin by `factor` (a finite number > 0)."""
    try:
        value = float(factor)
    except (TypeError, ValueError):
        raise ParameterError(f"scale must be a number, got {factor!r}") from None
    if not (math.isfinite(value) and value > 0):
        raise ParameterError(f"scale must be a finite number > 0, got {factor!r}")
    return mesh.transformed(np.diag([value, value, value, 1.0]))


def up_axis_matrix(source: str, target: str) -> np.ndarray:
    """4x4 rotation taking a `source`-up frame to a `target`-up one (about X, right-handed).

    Z-up to Y-up is -90 degrees about X: (x, y, z) -> (x, z, -y); Y-up to Z-up is +90:
    (x, y, z) -> (x, -z, y). The identity when both agree.
    """
    for name, axis in (("source", source), ("target", target)):
        if axis not in UP_AXES:
            raise ParameterError(f"{name} up axis must be y or z, got {axis!r}")
    if source == target:
        return np.eye(4)
    angle = -math.pi / 2 if (source, target) == ("z", "y") else math.pi / 2
    c, s = round(math.cos(angle)), round(math.sin(angle))
    return np.array(
        [[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]], dtype=np.float64
    )


def change_up_axis(mesh: Mesh, target: str, source: str | None = None) -> Mesh:
    """The mesh turned so that `target` is up; the source is the other axis unless given."""
    if source is None:
        source = "z" if target == "y" else "y"
    return mesh.transformed(up_axis_matrix(source, target))
