"""The vectorised edge table against a plain-Python reference, and small meshes worked by hand."""

import json
import math
from collections import defaultdict

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from meshgen.validation import Severity, validate

from meshgen import topology
from meshgen.errors import ParameterError
from meshgen.mesh import Mesh
from meshgen.shapes import sphere
from meshgen.topology import Topology

VERTICES = 7


def reference(triangles):
    """Edge, component, fan and loop counts by dictionaries and networkx graphs."""
    edges = defaultdict(list)  # {a, b} -> [(triangle, runs a->b with a < b)]
    for t, tri in enumerate(triangles):
        for k in range(3):
            a, b = tri[k], tri[(k + 1) % 3]
            edges[frozenset((a, b))].append((t, a < b))
    boundary = [e for e, uses in edges.items() if len(uses) == 1]
    non_manifold = [e for e, uses in edges.items() if len(uses) >= 3]
    inconsistent = [e for e, uses in edges.items() if len(uses) == 2 and uses[0][1] == uses[1][1]]
    shared = nx.Graph()
    shared.add_nodes_from(range(len(triangles)))
    for uses in edges.values():
        for (t1, _), (t2, _) in zip(uses, uses[1:]):
            shared.add_edge(t1, t2)
    fans, nm_vertices = 0, set()
    on_nm_edge = set().union(*non_manifold) if non_manifold else set()
    for v in {v for tri in triangles for v in tri}:
        around = nx.Graph()
        around.add_nodes_from(t for t, tri in enumerate(triangles) if v in tri)
        for e, uses in edges.items():
            if v in e:
                ts = [t for t, _ in uses]
                around.add_edges_from(zip(ts, ts[1:]))
        pieces = nx.number_connected_components(around)
        fans += pieces
        if pieces > 1 and v not in on_nm_edge:
            nm_vertices.add(v)
    rim = nx.Graph()
    rim.add_edges_from(tuple(e) for e in boundary)
    return {
        "edges": len(edges), "boundary": len(boundary), "non_manifold": len(non_manifold),
        "inconsistent": len(inconsistent),
        "components": nx.number_connected_components(shared), "fans": fans,
        "non_manifold_vertices": nm_vertices,
        "loops": nx.number_connected_components(rim) if boundary else 0,
    }


corner = st.integers(min_value=0, max_value=VERTICES - 1)
triangle = st.tuples(corner, corner, corner).filter(lambda t: len(set(t)) == 3)


@settings(max_examples=300, deadline=None)
@given(st.lists(triangle, min_size=1, max_size=14))
def test_topology_matches_the_reference(triangles):
    topo = Topology(np.array(triangles), VERTICES)
    ref = reference(triangles)
    assert topo.edge_total == ref["edges"]
    assert len(topo.boundary_halves) == ref["boundary"]
    assert len(topo.non_manifold_halves) == ref["non_manifold"]
    assert len(topo.inconsistent_halves) == ref["inconsistent"]
    assert topo.component_count == ref["components"]
    assert topo.fan_count == ref["fans"]
    assert set(topo.non_manifold_vertices.tolist()) == ref["non_manifold_vertices"]
    assert topo.loop_count == ref["loops"]


def test_unpacked_sort_gives_the_same_table(monkeypatch):
    # meshes too big for the packed key take the argsort path: force it on a small one
    triangles = sphere(1.0, 9, 5).welded().triangles
    packed = Topology(triangles, 40)
    monkeypatch.setattr(topology, "PACKED_BITS", 0)
    unpacked = Topology(triangles, 40)
    assert np.array_equal(unpacked.order, packed.order)
    assert np.array_equal(unpacked.partner, packed.partner)
    assert np.array_equal(unpacked.edge_count, packed.edge_count)


def above_info(mesh, expect="closed", **kw):
    section = validate(mesh, expect, **kw).meshes[0]
    return section, section.codes(Severity.WARNING)


def test_tetrahedron_by_hand():
    pos = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
    tri = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
    section, codes = above_info(Mesh(pos, tri))
    assert codes == {}
    stats = section.statistics
    assert (stats["edges"], stats["euler_characteristic"], stats["genus"]) == (6, 2, 0)
    assert stats["volume"] == pytest.approx(1 / 6)
    assert stats["area"] == pytest.approx(1.5 + math.sqrt(3) / 2)


def moebius(n=12, width=0.3):
    """A Moebius band of n quads: its last quad joins the first upside down."""
    u = 2 * np.pi * np.arange(n) / n
    pts = []
    for s in (width, -width):  # top row 0..n-1, bottom row n..2n-1
        r = 1 + s * np.cos(u / 2)
        pts.append(np.stack([r * np.cos(u), r * np.sin(u), s * np.sin(u / 2)], axis=1))
    pos = np.concatenate(pts)
    top, bottom = np.arange(n), np.arange(n) + n
    tri = []
    for i in range(n):
        j = i + 1
        if j < n:
            tj, bj = top[j], bottom[j]
        else:  # half a twist: top meets bottom
            tj, bj = bottom[0], top[0]
        tri += [[bottom[i], bj, tj], [bottom[i], tj, top[i]]]
    return Mesh(pos, tri)


def test_moebius_band_cannot_be_wound_consistently():
    section, codes = above_info(moebius(), "open")
    assert codes == {"INCONSISTENT_WINDING": 1}
    stats = section.statistics
    assert stats["holes"] == 1  # one boundary loop, where a band of a cylinder has two
    assert stats["euler_characteristic"] == 0
    assert stats["genus"] is None
    assert stats["boundary_edges"] == 2 * 12


def test_bowtie_is_a_non_manifold_vertex():
    pos = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [-1, 0, 0], [-1, -1, 0]]
    section, codes = above_info(Mesh(pos, [[0, 1, 2], [0, 3, 4]]), "open")
    assert codes == {"NON_MANIFOLD_VERTICES": 1}
    assert section.finding("NON_MANIFOLD_VERTICES").sample == [0]
    assert section.statistics["components"] == 2


def test_weld_tolerance_joins_nearly_equal_points():
    pos = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1e-9], [1, 1, 1e-9], [0, 1, 0]]
    mesh = Mesh(pos, [[0, 1, 2], [3, 4, 5]])
    section, _ = above_info(mesh, "open")
    assert section.statistics["boundary_edges"] == 4
    assert section.statistics["welded_vertices"] == 4
    # with a tolerance below the offset the two triangles fall apart
    section, _ = above_info(mesh, "open", tolerance=1e-12)
    assert section.statistics["boundary_edges"] == 6
    assert section.statistics["components"] == 2


def test_empty_mesh():
    section, codes = above_info(Mesh(np.zeros((3, 3)), np.zeros((0, 3), int)))
    assert codes == {"EMPTY_MESH": 1}
    json.dumps(section.statistics, allow_nan=False)


def test_nan_position_is_reported_and_kept_out_of_the_numbers():
    mesh = sphere(1.0, 12, 8)
    pos = mesh.positions.copy()
    vertex = 12 + 3 * 13 + 5  # a band vertex away from the seam: no other copy of it
    pos[vertex] = np.nan
    bad = Mesh(pos, mesh.triangles, mesh.normals, mesh.uvs, finite=False)
    section, codes = above_info(bad)
    assert codes == {"NON_FINITE_POSITIONS": 1}
    assert section.finding("NON_FINITE_POSITIONS").sample == [vertex]
    stats = section.statistics
    json.dumps(stats, allow_nan=False)
    assert stats["closed"]
    # the six triangles around the vertex are left out of the area
    assert 0 < stats["area"] < mesh.area()


def test_normal_angle_thresholds_are_options():
    mesh = sphere(1.0, 3, 2)  # correct normals, up to 63.4 degrees from the coarse faces
    assert above_info(mesh)[1] == {}
    _, codes = above_info(mesh, normal_warning_angle=60.0)
    assert set(codes) == {"NORMALS_DEVIATE"}
    _, codes = above_info(mesh, normal_warning_angle=45.0, normal_error_angle=60.0)
    assert set(codes) == {"NORMALS_DISAGREE"}
    with pytest.raises(ParameterError):
        validate(mesh, normal_warning_angle=100.0)
    with pytest.raises(ParameterError):
        validate(mesh, "maybe")


def test_flattened_box_is_degenerate_but_not_inward():
    # squashed to y = 0, the side faces collapse and top and bottom close a flat pillow:
    # its signed volume is rounding noise, so orientation is not judged
    from meshgen.shapes import box

    cube = box(1.0)
    pos = cube.positions.copy()
    pos[:, 1] = 0
    section, codes = above_info(Mesh(pos, cube.triangles))
    assert codes == {"DEGENERATE_TRIANGLES": 8}  # four side faces of two triangles
    assert section.statistics["volume"] is None


def test_only_collapsed_triangles():
    section, codes = above_info(Mesh([[0, 0, 0], [0, 0, 0], [1, 0, 0]], [[0, 1, 2]]))
    assert codes == {"DEGENERATE_TRIANGLES": 1}
    stats = section.statistics
    assert (stats["closed"], stats["components"], stats["edges"]) == (False, 0, 0)
    json.dumps(stats, allow_nan=False)
