"""The half-edge convention h = 3 t + k and the helpers the mesh operations use."""

from __future__ import annotations

from collections import defaultdict

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from meshgen import sphere, topology

corner = st.integers(min_value=0, max_value=6)
triangle = st.tuples(corner, corner, corner).filter(lambda t: len(set(t)) == 3)


def test_half_edge_h_runs_from_corner_k_to_the_next_corner_of_triangle_h_div_3():
    tri = np.array([[0, 1, 2], [5, 4, 3]])
    np.testing.assert_array_equal(
        topology.half_edges(tri), [[0, 1], [1, 2], [2, 0], [5, 4], [4, 3], [3, 5]]
    )
    h = np.arange(6)
    np.testing.assert_array_equal(topology.next_half(h), [1, 2, 0, 4, 5, 3])
    np.testing.assert_array_equal(topology.prev_half(h), [2, 0, 1, 5, 3, 4])
    np.testing.assert_array_equal(topology.Topology(tri, 6).src, tri.reshape(-1))


@settings(max_examples=200, deadline=None)
@given(st.lists(triangle, min_size=1, max_size=12))
def test_edge_groups_and_shells_match_dictionaries_and_networkx(triangles):
    tri = np.array(triangles)
    uses = defaultdict(list)
    for t, face in enumerate(triangles):
        for k in range(3):
            uses[frozenset((face[k], face[(k + 1) % 3]))].append(3 * t + k)
    edge_id, counts = topology.edge_groups(tri)
    assert sorted(counts.tolist()) == sorted(len(u) for u in uses.values())
    for halves in uses.values():  # the half-edges of one edge share one id, and only they
        assert len({int(edge_id[h]) for h in halves}) == 1
        assert counts[edge_id[halves[0]]] == len(halves)
    assert len(set(edge_id.tolist())) == len(uses)
    shells = nx.Graph()
    shells.add_nodes_from(range(len(triangles)))
    for halves in uses.values():
        if len(halves) == 2:
            shells.add_edge(halves[0] // 3, halves[1] // 3)
    count, labels = topology.topology_of(tri).shells
    assert count == nx.number_connected_components(shells)
    for piece in nx.connected_components(shells):
        assert len({int(labels[t]) for t in piece}) == 1
    assert topology.closed(tri) == all(len(u) == 2 for u in uses.values())


def test_a_sphere_is_closed_once_welded_and_its_seams_are_found():
    s = sphere(1.0, 8, 4)
    welded = s.welded().triangles
    assert topology.closed(welded) and not topology.closed(s.triangles)
    seams = topology.seam_mask(s.triangles, welded)
    # each pole triangle has a pole vertex of its own: 8 split edges at each pole, and
    # the u = 0 / u = 1 meridian adds its 2 edges that do not touch a pole
    assert seams.sum() == 2 * 8 + 2


@settings(max_examples=200, deadline=None)
@given(st.integers(min_value=1, max_value=40).flatmap(lambda n: st.tuples(
    st.just(n), st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), max_size=60))))
def test_numpy_components_label_as_scipy_does(graph):
    # the NumPy labelling spares small meshes SciPy's import; it must number components
    # exactly as scipy.sparse.csgraph does (by their lowest node), which large graphs use
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    count, links = graph
    pairs = np.array(links, dtype=np.int64).reshape(-1, 2)
    n, labels = topology.connected_small(count, pairs[:, 0], pairs[:, 1])
    expected_n, expected = connected_components(
        coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(count, count)),
        directed=False)
    assert n == expected_n
    assert labels.dtype == expected.dtype
    np.testing.assert_array_equal(labels, expected)


def test_numpy_components_of_a_long_shuffled_chain():
    # a path visiting the nodes in random order: the case that takes the most rounds
    order = np.random.default_rng(5).permutation(5000)
    n, labels = topology.connected_small(5001, order[:-1], order[1:])
    assert n == 2  # the chain, and node 5000 alone
    assert set(labels[order].tolist()) == {0} and labels[5000] == 1



@settings(max_examples=200, deadline=None)
@given(st.lists(triangle, min_size=1, max_size=16))
def test_components_of_a_triangle_soup_number_as_the_numpy_search_does(triangles):
    # SciPy labels a graph handed to it as CSR rows (repeated links and self links
    # included) as the NumPy search does: by each component's lowest node
    topo = topology.topology_of(np.array(triangles))
    neighbour = topo.partner // 3
    rows = np.repeat(np.arange(topo.face_count), 3)
    expected_n, expected = topology.connected_small(topo.face_count, rows, neighbour)
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(topology, "SCIPY_FROM", 0)  # however small, the graph goes to SciPy
        assert topo.component_count == expected_n
        np.testing.assert_array_equal(topo.component_of_triangle, expected)
