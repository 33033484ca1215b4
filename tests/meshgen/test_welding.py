"""Welding never misses a pair at a cell border, and never merges a pair further apart."""

from __future__ import annotations

import networkx as nx
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from meshgen import Mesh, welding
from meshgen.ops import vertex_classes

# Cells are one tolerance wide and start at the lowest value, which every example puts at
# 0 (a point at the origin). Coordinates are whole multiples of 1/8 of a tolerance, so
# they and their differences are exact in float32 and float64: a point exactly on a border
# is exactly on it, and "within tolerance" has no rounding to hide behind.
TOL = 2.0**-6
cell = st.integers(min_value=0, max_value=6)
eighth = st.integers(min_value=0, max_value=7)  # 0: exactly on the cell's lower border
step = st.integers(min_value=-10, max_value=10)  # partner offset in eighths: within 8 is close


@st.composite
def clusters(draw):
    """Points on and near cell borders, and partners within or just beyond the tolerance."""
    points = [(0, 0, 0)]
    for _ in range(draw(st.integers(1, 8))):
        base = tuple(8 * draw(cell) + draw(eighth) for _ in range(3))
        points.append(base)
        for _ in range(draw(st.integers(0, 3))):
            partner = tuple(max(0, c + draw(step)) for c in base)
            points.append(partner)
    return np.array(points, dtype=np.int64)


def reference(eighths: np.ndarray) -> list[set[int]]:
    """Classes by hand: rows joined when every coordinate differs by at most 8 eighths."""
    graph = nx.Graph()
    graph.add_nodes_from(range(len(eighths)))
    for i in range(len(eighths)):
        for j in range(i + 1, len(eighths)):
            if np.abs(eighths[i] - eighths[j]).max() <= 8:
                graph.add_edge(i, j)
    return [set(c) for c in nx.connected_components(graph)]


def as_classes(inverse: np.ndarray) -> list[set[int]]:
    groups: dict[int, set[int]] = {}
    for row, c in enumerate(inverse.tolist()):
        groups.setdefault(c, set()).add(row)
    return list(groups.values())


def same(a: list[set[int]], b: list[set[int]]) -> bool:
    return sorted(map(sorted, a)) == sorted(map(sorted, b))


@settings(max_examples=300, deadline=None)
@given(clusters())
def test_close_classes_match_the_pairwise_reference(eighths):
    first, inverse = welding.close_classes(eighths / 8.0)
    assert same(as_classes(inverse), reference(eighths))
    assert len(first) == len(set(inverse.tolist()))
    assert (inverse[first] == np.arange(len(first))).all()  # a representative of each class


@settings(max_examples=150, deadline=None)
@given(clusters())
def test_mesh_welded_and_ops_weld_agree_with_the_reference(eighths):
    positions = (eighths * (TOL / 8)).astype(np.float32)
    count = len(positions)
    triangles = np.arange(count - count % 3).reshape(-1, 3)
    mesh = Mesh(positions, triangles)
    welded = mesh.welded(TOL)
    expected = reference(eighths)
    assert same(as_classes(welded.vertex_map), expected)
    # each welded position is the position of one of the render vertices it stands for
    for members in as_classes(welded.vertex_map):
        owner = int(welded.vertex_map[min(members)])
        assert any((positions[m] == welded.positions[owner]).all() for m in members)
    assert len(welded.positions) == len(expected)
    labels, keep = vertex_classes(mesh, TOL)
    assert same(as_classes(labels), expected)
    assert (labels[keep] == np.arange(len(keep))).all()


def test_two_points_straddling_a_cell_border_merge():
    """The old grid weld's documented miss: rounded to cells of 1e-4, 0.99994 goes to cell
    9999 and 1.00003, 9e-5 away, to cell 10000."""
    mesh = Mesh([[0, 0, 0], [0.99994, 0, 0], [1.00003, 0, 0]], [[0, 1, 2]])
    welded = mesh.welded(1e-4)
    assert welded.vertex_map[1] == welded.vertex_map[2] != welded.vertex_map[0]


def test_non_finite_rows_stay_alone_and_the_rest_still_merge():
    values = np.array([[0.0, 0, 0], [np.nan, 0, 0], [0.5, 0, 0], [np.inf, 1, 1], [np.nan, 0, 0]])
    first, inverse = welding.close_classes(values)
    assert inverse[0] == inverse[2]
    assert len({inverse[1], inverse[3], inverse[4], inverse[0]}) == 4


def test_many_columns_join_only_when_every_column_is_close():
    values = np.array([[0, 0, 0, 0, 0], [0.5, 0, 0, 0, 0.9], [0.5, 0, 0, 0, 3.0]])
    _, inverse = welding.close_classes(values)
    assert inverse[0] == inverse[1] != inverse[2]


@settings(max_examples=200, deadline=None)
@given(clusters(), st.data())
def test_extra_columns_as_for_normals_and_uvs_also_match_the_reference(eighths, data):
    """Positions share a cell or neighbour cells while the other columns may differ."""
    extra = np.array(data.draw(st.lists(
        st.tuples(st.integers(0, 20), st.integers(0, 20)),
        min_size=len(eighths), max_size=len(eighths),
    )), dtype=np.int64)
    rows = np.concatenate([eighths, extra], axis=1)
    _, inverse = welding.close_classes(rows / 8.0)
    assert same(as_classes(inverse), reference(rows))
