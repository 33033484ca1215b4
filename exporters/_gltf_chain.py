"""The glTF node chain: a node's ordered transforms packed into as few T.R.S nodes as hold them."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from meshgen.scenes.transforms import CatmullRomPath, Rotate, Scale, Spin, Translate

from meshgen.errors import MeshgenError

if TYPE_CHECKING:  # SciPy is imported by the first static rotation, not with this module
    from scipy.spatial.transform import Rotation


@dataclass
class NodeSlots:
    """One glTF node of a chain: static T, R, S and at most one animated transform."""

    translation: np.ndarray | None = None
    rotation: Rotation | None = None
    scale: np.ndarray | None = None
    animated: Spin | CatmullRomPath | None = None

    @property
    def empty(self) -> bool:
        """True when the node holds nothing yet."""
        return (
            self.translation is None
            and self.rotation is None
            and self.scale is None
            and self.animated is None
        )

    def _moves_r(self) -> bool:
        return isinstance(self.animated, Spin) or (
            isinstance(self.animated, CatmullRomPath) and self.animated.align
        )

    def take(self, transform: Any) -> bool:
        """Append `transform` on the right if T.R.S of this node can still express it."""
        if isinstance(transform, Translate):
            if self.animated is not None:
                return False
            # T R S T(o) = T(t + R S o) R S
            offset = np.asarray(transform.offset, dtype=np.float64)
            if self.scale is not None:
                offset = offset * self.scale
            if self.rotation is not None:
                offset = self.rotation.apply(offset)
            base = self.translation if self.translation is not None else np.zeros(3)
            self.translation = base + offset
            return True
        if isinstance(transform, Rotate):
            if self._moves_r():
                return False
            if self.scale is not None and not np.all(self.scale == self.scale[0]):
                return False  # S R is a shear unless S is uniform (then S R = R S)
            axis = np.asarray(transform.axis, dtype=np.float64)
            # a turn is periodic in 360 degrees and fmod is exact, so a huge angle (1e308)
            # gives its true rotation instead of a rotation vector scipy makes NaN of
            angle = math.radians(math.fmod(transform.angle, 360.0))
            from scipy.spatial.transform import Rotation

            turn = Rotation.from_rotvec(axis / np.linalg.norm(axis) * angle)
            self.rotation = turn if self.rotation is None else self.rotation * turn
            return True
        if isinstance(transform, Scale):
            factors = np.asarray(transform.factors, dtype=np.float64)
            self.scale = factors if self.scale is None else self.scale * factors
            return True
        if isinstance(transform, Spin):
            # its own node: rotation channel, after at most a static translation
            if self.animated is not None or self.rotation is not None or self.scale is not None:
                return False
            self.animated = transform
            return True
        if isinstance(transform, CatmullRomPath):
            if not self.empty:
                return False
            self.animated = transform
            return True
        raise MeshgenError(f"cannot export a transform of type {type(transform).__name__}")

    def label(self) -> str:
        """What this node does, for the name of a node in the middle of a chain."""
        if isinstance(self.animated, Spin):
            return "spin"
        if isinstance(self.animated, CatmullRomPath):
            return "path"
        return "transform"


def transform_chain(transforms: list[Any]) -> list[NodeSlots]:
    """Ordered transforms packed left to right into as few T.R.S nodes as express them exactly.

    Static runs share a node while one T.R.S can hold them; every animated transform gets a
    node of its own, which may also hold the static parts its channel leaves free (a
    translation before a spin; rotations after a path that is not aligned; scales after).
    """
    chain = [NodeSlots()]
    for transform in transforms:
        if not chain[-1].take(transform):
            chain.append(NodeSlots())
            if not chain[-1].take(transform):  # pragma: no cover - an empty node takes anything
                raise AssertionError(transform)
    return chain
