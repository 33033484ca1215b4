"""Planted defects: each is found with the right code, count and elements, and nothing else."""

import numpy as np
import pytest
import validation_corpus as corpus
from meshgen.validation import Severity, validate

CASES = corpus.all_cases()


def section(case):
    return validate(case.mesh, case.expect).meshes[0]


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_planted_defect_is_found_and_nothing_else(case):
    report = section(case)
    assert report.codes(Severity.WARNING) == case.codes
    infos = report.codes(Severity.INFO)
    for code, count in case.infos.items():
        assert infos.get(code) == count, code


def test_hole_edges_are_the_removed_triangles_edges():
    case = corpus.hole()
    removed = corpus.sphere(1.0, 12, 8).triangles[corpus._band_triangle(12, 8, 3, 5, 0)]
    finding = section(case).finding("BOUNDARY_EDGES")
    assert finding.details["holes"] == 1
    pos = case.mesh.positions
    expected = {frozenset(map(tuple, pos[[removed[i], removed[(i + 1) % 3]]])) for i in range(3)}
    got = {frozenset(map(tuple, pos[list(pair)])) for pair in finding.sample}
    assert got == expected


def test_flipped_triangle_is_named():
    case = corpus.flipped_triangle()
    finding = section(case).finding("INCONSISTENT_WINDING")
    assert corpus._band_triangle(12, 8, 3, 4, 1) in finding.details["triangles"]


def test_duplicate_names_the_later_copy():
    case = corpus.duplicated_triangle()
    assert section(case).finding("DUPLICATE_TRIANGLES").sample == [case.mesh.triangle_count - 1]


def test_degenerate_names_the_needle_and_the_collapsed_one():
    for case in (corpus.degenerate_needle(), corpus.collapsed_triangle()):
        assert section(case).finding("DEGENERATE_TRIANGLES").sample == case.facts["degenerate"]


def test_nan_normal_and_stray_vertex_are_named():
    assert section(corpus.nan_normal()).finding("NON_FINITE_NORMALS").sample == [40]
    case = corpus.unreferenced_vertex()
    assert section(case).finding("UNREFERENCED_VERTICES").sample == [case.mesh.vertex_count - 1]


def test_cones_touch_at_the_apex():
    case = corpus.cones_touching()
    report = section(case)
    (vertex,) = report.finding("NON_MANIFOLD_VERTICES").sample
    assert np.allclose(case.mesh.positions[vertex], [0.0, 1.0, 0.0])
    stats = report.statistics
    assert stats["components"] == 2
    # each cone on its own is a closed, outward-facing sphere-like shell
    assert [c["genus"] for c in stats["component_list"]] == [0, 0]
    assert all(c["volume"] > 0 for c in stats["component_list"])


def test_inside_out_volume_is_negative():
    report = section(corpus.inside_out())
    assert report.statistics["volume"] < 0
    assert report.finding("INWARD_FACING").sample == [0]


def test_seed_cone_normals_are_too_long_by_the_formula():
    case = corpus.seed_cone_normals()
    finding = section(case).finding("NORMALS_NOT_UNIT")
    assert finding.details["max_length"] == pytest.approx(case.facts["normal_length"], rel=1e-5)


def test_fin_edge_is_the_planted_edge():
    case = corpus.fin()
    (pair,) = section(case).finding("NON_MANIFOLD_EDGES").sample
    pos = case.mesh.positions
    assert {tuple(pos[i]) for i in pair} == {tuple(pos[4]), tuple(pos[5])}


def test_seed_sphere_normals_are_flagged():
    """The seed's printed sphere normal, (cos t sin p, sin p, cos p cos t) (docs/formats.md 5).

    Expected counts come from the formula: the length is sqrt(cos^2 t + sin^2 p), and the
    direction is compared with the true one (the normalised position) in float64.
    """
    mesh = corpus.sphere(1.0, 16, 8)
    pos = mesh.positions.astype(np.float64)
    theta = np.arctan2(pos[:, 0], pos[:, 2])
    phi = np.arcsin(np.clip(pos[:, 1], -1, 1))
    seed = np.stack([np.cos(theta) * np.sin(phi), np.sin(phi), np.cos(phi) * np.cos(theta)], 1)
    bad = mesh.replace(normals=seed)
    report = validate(bad).meshes[0]
    length = np.linalg.norm(seed, axis=1)
    assert report.finding("NORMALS_NOT_UNIT").count == np.count_nonzero(np.abs(length - 1) > 1e-3)
    # against each incident face, in float64 with the mesh's own face normals
    faces = mesh.face_normals()
    faces /= np.linalg.norm(faces, axis=1, keepdims=True)
    unit = seed / length[:, None]
    cosine = np.einsum("mkj,mj->mk", unit[mesh.triangles], faces)
    worst = np.ones(mesh.vertex_count)
    np.minimum.at(worst, mesh.triangles.reshape(-1), cosine.reshape(-1))
    disagree = np.count_nonzero(worst < 0)
    deviate = np.count_nonzero((worst >= 0) & (worst < np.cos(np.radians(80))))
    assert disagree > 0
    found = report.codes(Severity.WARNING)
    assert found.get("NORMALS_DISAGREE", 0) == disagree
    assert found.get("NORMALS_DEVIATE", 0) == deviate
