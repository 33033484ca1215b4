"""The shared measures: bounds of finite rows, the zero-area test validation and repair share."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from meshgen import Mesh, geometry
from meshgen.ops import repair


def test_bounds_leave_out_non_finite_rows_and_are_none_without_any():
    pos = np.array([[0, 0, 0], [np.nan, 5, 5], [1, 2, 3], [-np.inf, 0, 0]], np.float32)
    np.testing.assert_array_equal(geometry.bounds(pos), [[0, 0, 0], [1, 2, 3]])
    assert geometry.bounds(np.full((2, 3), np.nan)) is None
    assert geometry.bounds(np.zeros((0, 3))) is None
    assert geometry.diagonal(None) == 0.0


@settings(max_examples=60, deadline=None)
@given(st.floats(1e-3, 1e3), st.floats(0.01, 100.0))
def test_flat_means_height_over_the_longest_edge_at_most_the_tolerance(length, ratio):
    # a triangle of base `length` and apex height ratio * tolerance above the middle
    tol = 1e-3
    height = ratio * tol
    a, b, c = (np.array([[x], [y], [0.0]]) for x, y in
               ((0.0, 0.0), (length, 0.0), (length / 2, height)))
    twice = geometry.double_areas(geometry.face_normals(a, b, c))
    flat = geometry.flat_triangles(a, b, c, twice, tol)
    # by hand: twice the area over the longest edge (the base or a slanted side)
    over_longest = length * height / max(length, float(np.hypot(length / 2, height)))
    assume(abs(over_longest - tol) > 1e-9 * tol)
    assert bool(flat[0]) == (over_longest <= tol)
    # the bound on the edges only prunes work, never changes the answer
    assert np.array_equal(geometry.flat_triangles(a, b, c, twice, tol, 2 * (length + height)), flat)


def test_repair_removes_the_triangles_validation_calls_degenerate():
    """Repair used 1e-6 of the longest edge, validation the weld tolerance: a small sliver
    that validation reported was kept by repair. Both use the weld tolerance now."""
    from meshgen.validation import validate

    # a big triangle sets the size (diagonal ~ 1.4, tolerance ~ 1.4e-6); beside it a
    # sliver 1e-3 long and 1e-7 high: under the tolerance, over 1e-6 of its own edge
    positions = [[0, 0, 0], [1, 0, 0], [0, 1, 0],
                 [0.5, 0.5, 1], [0.501, 0.5, 1], [0.5005, 0.5000001, 1]]
    mesh = Mesh(positions, [[0, 1, 2], [3, 4, 5]])
    section = validate(mesh, expect="open").meshes[0]
    flagged = [f for f in section.findings if f.code == "DEGENERATE_TRIANGLES"]
    assert flagged and flagged[0].count == 1
    assert repair(mesh).degenerate_removed == 1


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_corners_read_unusable_positions_as_the_centre(dtype):
    pos = np.array([[1, 1, 1], [np.nan, 0, 0], [3, 3, 3]])
    a, b, c = geometry.corners(pos, np.array([[0], [1], [2]]), centre=[1, 1, 1], dtype=dtype,
                               finite=np.array([True, False, True]))
    assert a.dtype == dtype
    np.testing.assert_array_equal(np.hstack([a, b, c]), [[0, 0, 2], [0, 0, 2], [0, 0, 2]])
