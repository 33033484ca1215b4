"""Highlights: every element of a finding as drawable primitives, and views aimed at them.

Expected elements come from the planted edits (validation_corpus), views are judged with
the sphere's own geometry: on a unit sphere a point p is seen from an eye e outside it
exactly when (e - p) . p > 0 (the eye is above p's tangent plane).
"""

import json

import numpy as np
import pytest
import validation_corpus as corpus
from meshgen.validation import validate_mesh
from meshgen.validation.analysis import MeshAnalysis
from meshgen.validation.highlights import COLORS, MAX_DRAWN, flipped_triangles, placed

from meshgen.mesh import Mesh
from meshgen.shapes import box, sphere


def by_code(mesh, **options):
    section = validate_mesh(mesh, highlight=True, **options)
    return {h.code: h for h in section.highlights}, section


@pytest.fixture(scope="module")
def issue():
    case = corpus.issue_sphere()
    found, section = by_code(case.mesh)
    return case, found, section


def same_rows(a, b):
    """Whether two (K, 3) point sets hold the same points (any order)."""
    key = lambda rows: sorted(map(tuple, np.round(np.asarray(rows, float), 5)))  # noqa: E731
    return key(a) == key(b)


def test_the_hole_is_one_closed_loop_through_its_six_edges(issue):
    case, found, _ = issue
    hole = found["BOUNDARY_EDGES"]
    assert len(hole.loops) == 1 and len(hole.loops[0]) == 6 and hole.width > 2
    loop = hole.loops[0]
    drawn = np.stack([loop, np.roll(loop, -1, axis=0)], axis=1)
    def edges(segments):
        return sorted(tuple(sorted(map(tuple, np.round(s, 5)))) for s in segments)
    assert edges(drawn) == edges(case.facts["hole"])
    assert np.allclose(hole.bounds, [case.facts["hole"].reshape(-1, 3).min(0),
                                     case.facts["hole"].reshape(-1, 3).max(0)])


def test_the_flipped_triangle_is_tinted_and_its_normals_are_drawn(issue):
    case, found, _ = issue
    winding = found["INCONSISTENT_WINDING"]
    assert len(winding.triangles) == 1 and same_rows(winding.triangles[0], case.facts["flipped"])
    assert len(winding.segments) == 3  # its three edges
    uv = found["UV_WINDING_FLIPPED"]
    assert same_rows(uv.triangles[0], case.facts["flipped"])
    normals = found["NORMALS_DISAGREE"].normals
    assert same_rows(normals[:, 0], case.facts["flipped"])
    # each drawn normal leaves its vertex along the sphere's outward normal, and is short
    direction = normals[:, 1] - normals[:, 0]
    assert np.allclose(np.cross(direction, normals[:, 0]), 0, atol=1e-5)
    assert (np.einsum("ij,ij->i", direction, normals[:, 0]) > 0).all()
    assert (np.linalg.norm(direction, axis=1) < 0.1 * 2 * np.sqrt(3)).all()  # a tenth of the box


def test_views_look_at_the_elements_from_outside_where_they_are_seen(issue):
    case, found, _ = issue
    for code, elements in (("BOUNDARY_EDGES", case.facts["hole"].reshape(-1, 3)),
                           ("INCONSISTENT_WINDING", case.facts["flipped"])):
        view = found[code].view
        eye, target = np.array(view.eye), np.array(view.target)
        assert np.linalg.norm(eye) > 1.0, code  # outside the unit sphere
        assert np.allclose(target, (elements.min(0) + elements.max(0)) / 2, atol=1e-6)
        for p in elements:  # every element above its tangent plane as seen from the eye
            assert np.dot(eye - p, p) > 0, code
        # and inside the field of view
        forward = (target - eye) / np.linalg.norm(target - eye)
        for p in elements:
            ray = (p - eye) / np.linalg.norm(p - eye)
            assert np.degrees(np.arccos(np.dot(ray, forward))) < view.fov / 2


def test_colours_are_distinct_and_not_grey():
    values = list(COLORS.values())
    assert len(set(values)) == len(values)
    for color in values:
        rgb = [int(color[i:i + 2], 16) for i in (1, 3, 5)]
        assert max(rgb) - min(rgb) > 150, color  # saturated, unlike a shaded surface


def test_every_element_is_drawn_not_only_the_listed_ones():
    # a plane's boundary: far more edges than a finding lists
    from meshgen.shapes import plane

    mesh = plane(2.0, 12)
    found, section = by_code(mesh, expect="open")
    finding = section.finding("BOUNDARY_EDGES")
    assert len(finding.sample) < finding.count == 48
    hole = found["BOUNDARY_EDGES"]
    assert hole.drawn == 48 and sum(len(loop) for loop in hole.loops) == 48
    assert len(hole.loops) == 1
    assert MAX_DRAWN >= 10_000


def test_the_flipped_side_is_the_smaller_one():
    mesh = sphere(1.0, 12, 8)
    tri = mesh.triangles.astype(np.int64)
    flipped = [30, 31, 50]  # two neighbours and one alone
    tri[flipped] = tri[flipped][:, ::-1]
    broken = Mesh(mesh.positions, tri)
    assert sorted(flipped_triangles(MeshAnalysis(broken)).tolist()) == flipped
    # the whole mesh but those three flipped: still those three
    everything = Mesh(mesh.positions, tri[:, ::-1].copy())
    assert sorted(flipped_triangles(MeshAnalysis(everything)).tolist()) == flipped


def test_whole_mesh_findings_have_no_highlight_and_clean_meshes_none():
    found, section = by_code(box(1.0))
    assert not any(h.severity.label in ("error", "warning") for h in found.values())
    assert section.errors == section.warnings == 0


def test_to_dict_is_json_and_carries_the_geometry(issue):
    _, found, _ = issue
    data = json.loads(json.dumps([h.to_dict() for h in found.values()]))
    hole = next(d for d in data if d["code"] == "BOUNDARY_EDGES")
    assert hole["color"] == COLORS["BOUNDARY_EDGES"] and hole["count"] == 6
    assert np.allclose(hole["loops"][0], found["BOUNDARY_EDGES"].loops[0], atol=1e-6)
    assert set(hole["view"]) >= {"eye", "target", "up", "fov"}


def test_placed_highlights_move_with_their_model_and_are_aimed_again(issue):
    case, found, _ = issue
    from meshgen.validation.highlights import Occluders

    # a quarter turn about +Y, then 5 along X, written out by hand
    matrix = np.array([[0, 0, 1, 5], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]], float)
    pos = case.mesh.positions.astype(float) @ matrix[:3, :3].T + matrix[:3, 3]
    occluders = Occluders(pos, case.mesh.triangles)
    moved = {h.code: h for h in placed([(list(found.values()), matrix)], occluders)}
    hole = case.facts["hole"].reshape(-1, 3)
    expected = np.stack([hole[:, 2] + 5, hole[:, 1], -hole[:, 0]], axis=1)
    loop = moved["BOUNDARY_EDGES"].loops[0]
    assert same_rows(np.unique(expected.round(5), axis=0), np.unique(loop.round(5), axis=0))
    view = moved["BOUNDARY_EDGES"].view
    centre = np.array([5.0, 0, 0])
    for p in expected:
        assert np.dot(np.array(view.eye) - p, p - centre) > 0


@pytest.mark.parametrize("case", corpus.all_cases(), ids=lambda c: c.name)
def test_every_planted_defect_is_drawn_with_all_its_elements(case):
    found, section = by_code(case.mesh, expect=case.expect)
    for finding in section.findings:
        if finding.code not in case.codes:
            continue
        highlight = found[finding.code]
        assert highlight.drawn == finding.count, finding.code
        assert len(highlight.positions()) > 0 and highlight.view is not None, finding.code
        low, high = highlight.bounds
        eye = np.array(highlight.view.eye)
        assert not ((low <= eye) & (eye <= high)).all(), finding.code  # not inside its box
