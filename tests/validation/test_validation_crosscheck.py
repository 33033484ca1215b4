"""The same meshes through trimesh and pymeshlab: the numbers agree, or the test says why not.

trimesh welds with its own merge_vertices (exact positions), pymeshlab gets the positions
and triangles of our welded topology. Where the tools differ by design:

- duplicate and back-to-back triangles are left out of our topology checks and volume
  (they are reported as such), while both tools count their edges as used by 3 or 4
  triangles, and trimesh's volume counts a duplicate twice;
- collapsed triangles (two corners on one point) are left out likewise; pymeshlab counts
  their edges (one boundary edge, non-manifold edges around it), trimesh calls the mesh
  not watertight;
- pymeshlab's non_two_manifold_edges counts face-edge incidences of the non-manifold
  edges as its face-face traversal meets them (3 for one edge of three triangles), so
  only zero against non-zero is compared; its holes and genus are -1 (undefined) on a
  non-manifold mesh, and our genus is per component on the surface with touching fans
  split apart, so two cones touching at the apex are two genus-0 shells for us;
- trimesh's body_count joins pieces that share only a vertex; ours are edge-connected,
  as pymeshlab's connected_components_number is.
"""

import numpy as np
import pymeshlab
import pytest
import trimesh
import validation_corpus as corpus
from meshgen.validation import validate

from meshgen.shapes import box, cone, cylinder, plane, sphere, torus

LEFT_OUT = {"duplicated triangle", "back-to-back sheet", "two-sided plane", "collapsed triangle"}

MESHES = [(c.name, c.mesh, c.expect) for c in corpus.all_cases()] + [
    ("plane", plane(2.0, 4), "open"),
    ("box", box(1.0, 2.0, 3.0, 2), "closed"),
    ("sphere", sphere(1.0, 24, 12), "closed"),
    ("cone", cone(1.0, 2.0, 4, 3), "closed"),
    ("cylinder", cylinder(1.0, 2.0, 12, 2), "closed"),
    ("open cylinder", cylinder(1.0, 2.0, 12, 2, open_ended=True), "open"),
    ("torus", torus(1.0, 0.3, 16, 8), "closed"),
]
IDS = [m[0] for m in MESHES]


def stats_of(mesh, expect):
    return validate(mesh, expect).meshes[0].statistics


def trimesh_welded(mesh):
    tm = trimesh.Trimesh(mesh.positions, mesh.triangles, process=False)
    tm.merge_vertices(merge_tex=True, merge_norm=True)
    return tm


def meshlab_measures(mesh):
    welded = mesh.welded()
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(welded.positions.astype(np.float64),
                               welded.triangles.astype(np.int32)))
    return ms.get_topological_measures()


@pytest.mark.parametrize(("name", "mesh", "expect"), MESHES, ids=IDS)
def test_against_trimesh(name, mesh, expect):
    ours = stats_of(mesh, expect)
    section = validate(mesh, expect).meshes[0]
    tm = trimesh_welded(mesh)
    if name == "unreferenced vertex":
        # trimesh drops the unused vertex while merging; we count every position
        assert ours["welded_vertices"] == len(tm.vertices) + 1
    else:
        assert ours["welded_vertices"] == len(tm.vertices)
    watertight = ours["closed"] and ours["non_manifold_edges"] == 0
    consistent = section.finding("INCONSISTENT_WINDING") is None
    assert tm.is_winding_consistent == consistent
    if name in LEFT_OUT:
        # the repeats make trimesh see edges of 3 or 4 triangles (see the module docstring)
        assert not tm.is_watertight
        return
    assert tm.is_watertight == watertight
    if ours["volume"] is not None:
        assert ours["volume"] == pytest.approx(tm.volume, rel=1e-5, abs=1e-9)


@pytest.mark.parametrize(("name", "mesh", "expect"), MESHES, ids=IDS)
def test_against_pymeshlab(name, mesh, expect):
    ours = stats_of(mesh, expect)
    section = validate(mesh, expect).meshes[0]
    ml = meshlab_measures(mesh)
    nm_vertices = section.finding("NON_MANIFOLD_VERTICES")
    assert (nm_vertices.count if nm_vertices else 0) == ml["non_two_manifold_vertices"]
    assert ml["connected_components_number"] == ours["components"]
    if name in LEFT_OUT:
        # their edges count for pymeshlab (3 or 4 triangles on an edge)
        assert ml["non_two_manifold_edges"] > 0 and ours["non_manifold_edges"] == 0
        return
    assert ml["boundary_edges"] == ours["boundary_edges"]
    assert ml["edges_number"] == ours["edges"]
    assert (ml["non_two_manifold_edges"] > 0) == (ours["non_manifold_edges"] > 0)
    manifold = ml["non_two_manifold_edges"] == 0 and ml["non_two_manifold_vertices"] == 0
    if manifold:
        assert ml["number_holes"] == ours["holes"]
        if section.finding("INCONSISTENT_WINDING") is None:
            assert ml["genus"] == ours["genus"]
    else:
        assert ml["number_holes"] == -1 and ml["genus"] == -1


def test_edge_counts_agree_on_a_bigger_sphere():
    mesh = sphere(1.0, 200, 100)
    ours = stats_of(mesh, "closed")
    ml = meshlab_measures(mesh)
    assert (ours["edges"], ours["welded_vertices"]) == (ml["edges_number"], ml["vertices_number"])
    assert ml["genus"] == ours["genus"] == 0
