"""The coarse teapot's NORMALS_DISAGREE vertices carry the surface's own normals: each equals
the normal of its patch at that (u, v) by finite differences of p(u, v), and the patches
meeting there agree. The finding comes from triangles too coarse for the bend, so it
stops at level 6 (docs/formats.md, section 2)."""

from __future__ import annotations

import numpy as np
import pytest
from meshgen.validation import validate

from meshgen import bezier
from meshgen.bezier import BEZIER_MATRIX

STEP = 1e-6


def _point(control: np.ndarray, u: float, v: float) -> np.ndarray:
    weights_u = np.array([u**3, u**2, u, 1.0]) @ BEZIER_MATRIX
    weights_v = np.array([v**3, v**2, v, 1.0]) @ BEZIER_MATRIX
    return np.einsum("i,ijd,j->d", weights_u, control, weights_v)


def _fd_normal(control: np.ndarray, u: float, v: float) -> np.ndarray:
    """P_v x P_u (the outside, docs/formats.md) by central differences, inside [0, 1]."""
    u = min(max(u, STEP), 1 - STEP)
    v = min(max(v, STEP), 1 - STEP)
    pu = (_point(control, u + STEP, v) - _point(control, u - STEP, v)) / (2 * STEP)
    pv = (_point(control, u, v + STEP) - _point(control, u, v - STEP)) / (2 * STEP)
    n = np.cross(pv, pu)
    return n / np.linalg.norm(n)


@pytest.mark.parametrize("level", [2, 3, 4])
def test_flagged_normals_are_the_patch_normals(level):
    mesh = bezier.teapot(level)
    finding = validate(mesh, expect="open").meshes[0].finding("NORMALS_DISAGREE")
    assert finding is not None and finding.count > 0
    patches = bezier.teapot_patches()
    control = patches.points[patches.patches].reshape(-1, 4, 4, 3)
    t = np.arange(level + 1) / level
    samples = np.stack([np.stack([[_point(c, u, v) for v in t] for u in t]) for c in control])
    for vertex in finding.sample:
        position = mesh.positions[vertex].astype(np.float64)
        normal = mesh.normals[vertex].astype(np.float64)
        near = np.abs(samples - position).max(axis=-1) < 1e-5  # (patch, i, j)
        hits = np.argwhere(near)
        assert len(hits) >= 1
        exact = [_fd_normal(control[p], t[i], t[j]) for p, i, j in hits]
        for n in exact:
            assert np.degrees(np.arccos(np.clip(n @ normal, -1, 1))) < 0.05
        for a in exact:  # no seam where patches meet: they agree on the normal
            assert np.degrees(np.arccos(np.clip(a @ exact[0], -1, 1))) < 0.05


@pytest.mark.parametrize("level", [6, 8, 10])
def test_no_disagreeing_normals_from_level_6(level):
    assert validate(bezier.teapot(level), expect="open").meshes[0].finding(
        "NORMALS_DISAGREE") is None
