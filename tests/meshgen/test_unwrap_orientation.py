"""xatlas charts come out with the mesh's winding: no chart is mirrored in uv space."""

from __future__ import annotations

import numpy as np
import pytest
from meshgen.validation import validate

from meshgen.bezier import teapot
from meshgen.mesh import Mesh
from meshgen.ops.unwrap import unwrap
from meshgen.shapes import box, sphere, torus


def uv_signed_areas(mesh: Mesh) -> np.ndarray:
    corners = mesh.uvs.astype(np.float64)[mesh.triangles]
    first, second = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    return first[:, 0] * second[:, 1] - first[:, 1] * second[:, 0]


def without_uvs(mesh: Mesh) -> Mesh:
    # as an STL would bring it: one vertex per corner, no normals, no uvs
    corners = mesh.positions[mesh.triangles.reshape(-1)]
    return Mesh(corners, np.arange(len(corners), dtype=np.uint32).reshape(-1, 3))


@pytest.mark.parametrize("make", [lambda: box(1, 2, 3, 2), lambda: sphere(1, 12, 6),
                                  lambda: torus(1, 0.3, 16, 8), lambda: teapot(6)],
                         ids=["box", "sphere", "torus", "teapot"])
def test_every_unwrapped_triangle_winds_counter_clockwise_in_uv_space(make):
    result = unwrap(without_uvs(make()))
    assert result.unwrapped
    areas = uv_signed_areas(result.mesh)
    scale = np.abs(areas).max()
    assert (areas > -1e-9 * scale).all(), f"{(areas < 0).sum()} triangles mirrored"
    assert (result.mesh.uvs >= 0).all() and (result.mesh.uvs <= 1).all()
    codes = {f.code for f in validate(result.mesh, expect="open").meshes[0].findings}
    assert "UV_WINDING_FLIPPED" not in codes and "UV_MIRRORED" not in codes
