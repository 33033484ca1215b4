"""Every generated primitive validates clean: nothing above information, right topology numbers."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from meshgen.validation import Severity, validate

from meshgen.shapes import box, cone, cylinder, plane, sphere, torus

# (mesh, expectation, Euler characteristic, genus, holes) — Euler and genus by hand:
# a closed genus-g surface has V - E + F = 2 - 2g; a disc 1, an open tube 0.
PRIMITIVES = [
    ("plane 1", lambda: plane(1.0), "open", 1, 0, 1),
    ("plane 5", lambda: plane(3.0, 5), "open", 1, 0, 1),
    ("cube", lambda: box(1.0), "closed", 2, 0, 0),
    ("box 1x2x3 / 4", lambda: box(1.0, 2.0, 3.0, 4), "closed", 2, 0, 0),
    ("sphere 3x2", lambda: sphere(1.0, 3, 2), "closed", 2, 0, 0),
    ("sphere 32x16", lambda: sphere(2.0, 32, 16), "closed", 2, 0, 0),
    ("cone 4x3 (course)", lambda: cone(1.0, 2.0, 4, 3), "closed", 2, 0, 0),
    ("cone 3x1", lambda: cone(1.0, 0.5, 3, 1), "closed", 2, 0, 0),
    ("cylinder 3x1", lambda: cylinder(1.0, 2.0, 3), "closed", 2, 0, 0),
    ("cylinder 16x4", lambda: cylinder(0.5, 3.0, 16, 4), "closed", 2, 0, 0),
    ("open cylinder", lambda: cylinder(1.0, 2.0, 12, 3, open_ended=True), "open", 0, 0, 2),
    ("torus 3x3", lambda: torus(1.0, 0.25, 3, 3), "closed", 0, 1, 0),
    ("torus 24x12", lambda: torus(2.0, 0.5, 24, 12), "closed", 0, 1, 0),
]


def above_info(report):
    return {f.code: f.count for f in report.meshes[0].findings if f.severity < Severity.INFO}


@pytest.mark.parametrize(("label", "make", "expect", "euler", "genus", "holes"), PRIMITIVES,
                         ids=[p[0] for p in PRIMITIVES])
def test_primitive_is_clean(label, make, expect, euler, genus, holes):
    mesh = make()
    report = validate(mesh, expect)
    assert above_info(report) == {}
    assert report.passed(strict=True)
    stats = report.meshes[0].statistics
    assert stats["components"] == 1
    assert stats["euler_characteristic"] == euler
    assert stats["genus"] == genus
    assert stats["holes"] == holes
    assert stats["closed"] == (expect == "closed")
    if expect == "closed":
        # the mesh's own float64 signed volume, computed without the validator
        assert stats["volume"] == pytest.approx(mesh.signed_volume(), rel=1e-5)
        assert stats["volume"] > 0
    assert stats["area"] == pytest.approx(mesh.area(), rel=1e-5)


def test_closed_primitives_fail_when_expected_open_only_for_the_open_ones():
    # a closed cylinder expected open is still clean; an open one expected closed is not
    assert validate(cylinder(1.0, 2.0, 8), "open").passed(strict=True)
    report = validate(cylinder(1.0, 2.0, 8, open_ended=True), "closed")
    finding = report.meshes[0].finding("BOUNDARY_EDGES")
    assert finding.severity == Severity.ERROR
    assert finding.count == 2 * 8  # two rims of 8 edges
    assert finding.details["holes"] == 2


def test_plane_expected_closed_reports_its_rim():
    report = validate(plane(1.0, 4), "closed")
    assert above_info(report) == {"BOUNDARY_EDGES": 4 * 4}


def test_sphere_volume_approaches_the_ball():
    stats = validate(sphere(1.0, 128, 64)).meshes[0].statistics
    assert stats["volume"] == pytest.approx(4 / 3 * math.pi, rel=2e-3)
    assert stats["area"] == pytest.approx(4 * math.pi, rel=2e-3)


# -- property tests over the generators' parameter ranges ---------------------------------
# Sizes stay within a factor 100 of each other, so every feature is far above the weld
# tolerance (1e-6 of the bounding-box diagonal).
size = st.floats(min_value=0.1, max_value=10.0, allow_nan=False)
slices = st.integers(min_value=3, max_value=48)


def check_clean(mesh, expect, euler, genus):
    report = validate(mesh, expect)
    assert above_info(report) == {}, mesh
    stats = report.meshes[0].statistics
    assert stats["components"] == 1
    assert stats["euler_characteristic"] == euler
    assert stats["genus"] == genus
    if expect == "closed":
        assert stats["volume"] > 0


@settings(max_examples=15, deadline=None)
@given(size, st.integers(min_value=1, max_value=16))
def test_property_plane(s, divisions):
    check_clean(plane(s, divisions), "open", 1, 0)


@settings(max_examples=15, deadline=None)
@given(size, size, size, st.integers(min_value=1, max_value=8))
def test_property_box(x, y, z, divisions):
    check_clean(box(x, y, z, divisions), "closed", 2, 0)


@settings(max_examples=20, deadline=None)
@given(size, slices, st.integers(min_value=2, max_value=32))
def test_property_sphere(radius, n, stacks):
    check_clean(sphere(radius, n, stacks), "closed", 2, 0)


@settings(max_examples=20, deadline=None)
@given(size, size, slices, st.integers(min_value=1, max_value=16))
def test_property_cone(radius, height, n, stacks):
    check_clean(cone(radius, height, n, stacks), "closed", 2, 0)


@settings(max_examples=20, deadline=None)
@given(size, size, slices, st.integers(min_value=1, max_value=16), st.booleans())
def test_property_cylinder(radius, height, n, stacks, open_ended):
    mesh = cylinder(radius, height, n, stacks, open_ended=open_ended)
    if open_ended:
        check_clean(mesh, "open", 0, 0)
    else:
        check_clean(mesh, "closed", 2, 0)


@settings(max_examples=20, deadline=None)
@given(size, st.floats(min_value=0.05, max_value=0.95), slices,
       st.integers(min_value=3, max_value=48))
def test_property_torus(major, ratio, n, stacks):
    check_clean(torus(major, major * ratio, n, stacks), "closed", 0, 1)
