"""World matrices against hand-computed ones: spins, Catmull-Rom paths, order, align."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from meshgen.scenes import CatmullRomPath, FrameState, Spin, read_scene

from tests.scenes.helpers import COURSE


def hand_rotation_y(degrees):
    """Counter-clockwise about +Y (right-hand rule): +X turns towards -Z."""
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]])


@pytest.mark.parametrize(
    "fraction, expected",
    [
        (0.0, np.eye(4)),
        (0.25, [[0, 0, 1, 0], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]]),
        (1.0, np.eye(4)),
        (1.25, [[0, 0, 1, 0], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]]),
        (0.5, [[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 0], [0, 0, 0, 1]]),
    ],
)
def test_spin_about_y_at_quarter_turns(write_xml, fraction, expected):
    period = 8.0
    path = write_xml(f"<scene><group><rotate time='{period}' axisY='3'/></group></scene>")
    scene = read_scene(path)
    world = scene.world_matrices(fraction * period)[1]
    np.testing.assert_allclose(world, expected, atol=1e-12)


def test_spin_about_a_tilted_axis_turns_points_around_it():
    spin = Spin(4.0, (1.0, 1.0, 0.0))
    m = spin.matrix_at(1.0)  # a quarter turn
    axis = np.array([1, 1, 0]) / math.sqrt(2)
    # the axis stays put; a perpendicular vector goes to axis x vector (counter-clockwise)
    np.testing.assert_allclose(m[:3, :3] @ axis, axis, atol=1e-12)
    v = np.array([0.0, 0.0, 1.0])
    np.testing.assert_allclose(m[:3, :3] @ v, np.cross(axis, v), atol=1e-12)


def test_spin_inside_a_moved_group_world_matrix(write_xml):
    path = write_xml("<scene><group><translate X='5'/><group><rotate time='4' axisY='1'/>"
                     "<translate X='2'/></group></group></scene>")
    scene = read_scene(path)
    moon = scene.world_matrices(1.0)[2]  # quarter turn: the offset (2, 0, 0) goes to (0, 0, -2)
    np.testing.assert_allclose(moon[:3, 3], [5.0, 0.0, -2.0], atol=1e-12)


POINTS = np.array([[0, 0, 4], [4, 0, 0], [0, 0, -4], [-4, 10, 0], [1, 2, 3]], dtype=float)


def test_path_passes_through_its_points_with_the_catmull_rom_tangent():
    period, n = 10.0, len(POINTS)
    path = CatmullRomPath(POINTS, period)
    for i in range(n):
        t = i * period / n
        np.testing.assert_allclose(path.position(t), POINTS[i], atol=1e-12)
        expected = (POINTS[(i + 1) % n] - POINTS[(i - 1) % n]) / 2
        np.testing.assert_allclose(path.tangent(t), expected, atol=1e-12)
        np.testing.assert_allclose(path.velocity(t), expected * n / period, atol=1e-12)
        # also from the end of the previous segment (u -> 1): the curve is C1
        np.testing.assert_allclose(path.position(t - 1e-9), POINTS[i], atol=1e-6)
        np.testing.assert_allclose(path.tangent(t - 1e-9), expected, atol=1e-6)


def test_path_midpoint_matches_the_catmull_rom_formula_by_hand():
    path = CatmullRomPath(POINTS, 5.0)
    p0, p1, p2, p3 = POINTS[4], POINTS[0], POINTS[1], POINTS[2]  # segment 0 at u = 0.5
    by_hand = (-p0 + 9 * p1 + 9 * p2 - p3) / 16  # [1/8 1/4 1/2 1] . M . P
    np.testing.assert_allclose(path.position(0.5), by_hand, atol=1e-12)


@settings(max_examples=30, deadline=None)
@given(
    st.lists(
        st.tuples(*[st.floats(-100, 100, allow_nan=False)] * 3), min_size=4, max_size=12
    ),
    st.floats(0.1, 1000),
)
def test_path_through_random_points(points, period):
    pts = np.array(points)
    path = CatmullRomPath(pts, period)
    n = len(pts)
    i = np.arange(n)
    got = path.position(i * period / n)
    np.testing.assert_allclose(got, pts, atol=1e-9 * (1 + np.abs(pts).max()))
    np.testing.assert_allclose(
        path.tangent(i * period / n), (np.roll(pts, -1, 0) - np.roll(pts, 1, 0)) / 2,
        atol=1e-9 * (1 + np.abs(pts).max()),
    )


def test_a_path_node_world_matrix_is_at_the_points(write_xml):
    points = "".join(f"<point X='{x}' Y='{y}' Z='{z}'/>" for x, y, z in POINTS)
    path = write_xml(f"<scene><group><translate X='1'/><group><translate time='5'>{points}"
                     "</translate></group></group></scene>")
    scene = read_scene(path)
    for i, p in enumerate(POINTS):
        world = scene.world_matrices(i * 1.0)[2]
        np.testing.assert_allclose(world[:3, 3], p + [1, 0, 0], atol=1e-12)
        np.testing.assert_allclose(world[:3, :3], np.eye(3))


def test_transform_order_scale_then_translate(write_xml):
    path = write_xml("<scene><group><scale X='2' Y='3' Z='4'/><translate X='1' Y='1' Z='1'/>"
                     "</group><group><translate X='1' Y='1' Z='1'/><scale X='2' Y='3' Z='4'/>"
                     "</group></scene>")
    scene = read_scene(path)
    scale_first, translate_first = scene.world_matrices()[1:]
    # glScale then glTranslate: M = S T, so the translation itself is scaled
    expected_st = [[2, 0, 0, 2], [0, 3, 0, 3], [0, 0, 4, 4], [0, 0, 0, 1]]
    expected_ts = [[2, 0, 0, 1], [0, 3, 0, 1], [0, 0, 4, 1], [0, 0, 0, 1]]
    np.testing.assert_allclose(scale_first, expected_st)
    np.testing.assert_allclose(translate_first, expected_ts)


def test_transform_order_rotate_and_translate(write_xml):
    path = write_xml("<scene><group><rotate angle='90' axisZ='1'/><translate X='1'/>"
                     "</group><group><translate X='1'/><rotate angle='90' axisZ='1'/>"
                     "</group></scene>")
    rt, tr = read_scene(path).world_matrices()[1:]
    # Rz(90) takes +X to +Y
    np.testing.assert_allclose(rt, [[0, -1, 0, 0], [1, 0, 0, 1], [0, 0, 1, 0], [0, 0, 0, 1]],
                               atol=1e-12)
    np.testing.assert_allclose(tr, [[0, -1, 0, 1], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
                               atol=1e-12)


def test_children_inherit_the_parent_transform(write_xml):
    path = write_xml("<scene><group><scale X='2' Y='2' Z='2'/><group><translate X='1'/>"
                     "</group></group></scene>")
    child = read_scene(path).world_matrices()[2]
    np.testing.assert_allclose(child[:3, 3], [2, 0, 0])
    np.testing.assert_allclose(np.diag(child)[:3], [2, 2, 2])


def test_align_frame_stays_orthonormal_along_whole_loops():
    scene = read_scene(COURSE / "test_3_1.xml")
    path = scene.root.children[0].children[0].transforms[0]
    assert isinstance(path, CatmullRomPath) and path.align
    state = FrameState()
    for t in np.linspace(0.0, 2 * path.time, 801):  # in time order, carrying Y
        frame = path.frame(t, state)
        np.testing.assert_allclose(frame.T @ frame, np.eye(3), atol=1e-9)
        assert np.linalg.det(frame) == pytest.approx(1.0, abs=1e-9)
        tangent = path.tangent(t)
        np.testing.assert_allclose(frame[:, 0], tangent / np.linalg.norm(tangent), atol=1e-9)


def test_align_rule_by_hand_and_the_carried_up_vector():
    path = CatmullRomPath(POINTS, 10.0, align=True)
    state = FrameState()
    previous_y = np.array([0.0, 1.0, 0.0])
    for t in (0.0, 0.7, 1.9, 3.3, 6.0, 9.9):
        x = path.tangent(t) / np.linalg.norm(path.tangent(t))
        z = np.cross(x, previous_y)
        z /= np.linalg.norm(z)
        y = np.cross(z, x)
        m = path.matrix_at(t, state)
        np.testing.assert_allclose(m[:3, :3], np.stack([x, y, z], axis=1), atol=1e-12)
        np.testing.assert_allclose(m[:3, 3], path.position(t), atol=1e-12)
        previous_y = y


def test_align_in_the_world_matrix_is_applied_after_the_translation(write_xml):
    scene = read_scene(COURSE / "test_3_1.xml")
    t = 2.5  # one quarter of the 10 s loop: at the second point, the outer spin at 300 deg
    world = scene.world_matrices(t)[2]
    inner = scene.root.children[0].children[0]
    path = inner.transforms[0]
    frame = path.frame(t, FrameState())
    spin = hand_rotation_y(360 * t / 3)
    rot_x = np.array([[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]])  # -90 about X
    local = np.eye(4)
    local[:3, :3], local[:3, 3] = frame, [4, 0, 0]
    expected = spin @ local @ rot_x @ np.diag([0.5, 0.5, 0.5, 1])
    np.testing.assert_allclose(world, expected, atol=1e-12)
