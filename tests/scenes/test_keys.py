"""The shared animation keys against the scene's own evaluation of its transforms."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from meshgen.scenes import (
    CatmullRomPath,
    FrameState,
    Model,
    Node,
    Scale,
    Scene,
    Spin,
    Translate,
)
from meshgen.scenes.keys import (
    ALIGN_SAMPLES_PER_SEGMENT,
    MAX_KEYS,
    AlignedFrames,
    Sampler,
    key_times,
    path_keys,
    path_sample_times,
    repeated,
    scene_tolerance,
    spin_angles,
)
from scipy.spatial.transform import Rotation

from meshgen.errors import MeshgenError
from meshgen.shapes import box

period = st.floats(0.1, 20.0)
coordinate = st.floats(-5.0, 5.0)
points = st.lists(st.tuples(coordinate, coordinate, coordinate), min_size=4, max_size=8).map(
    np.array
)


@settings(max_examples=100, deadline=None)
@given(step=st.floats(0.01, 5.0), duration=st.floats(0.05, 50.0))
def test_clip_keys_end_at_the_duration_and_covering_keys_go_past_it(step, duration):
    clip = key_times(step, duration, "x")
    assert clip[0] == 0.0 and clip[-1] == duration and len(clip) >= 2
    assert np.all(np.diff(clip) > 0) or len(clip) == 1
    assert np.all(np.diff(clip) <= step * (1 + 1e-9))
    cover = key_times(step, duration, "x", cover=True)
    np.testing.assert_allclose(np.diff(cover), step)
    assert cover[-1] >= duration - 1e-9 * max(1.0, duration)
    assert cover[-2] < duration or len(cover) == 2


def test_more_keys_than_the_cap_are_refused_naming_what_needs_them():
    key_times(1.0, MAX_KEYS - 1, "fits")
    with pytest.raises(MeshgenError, match=f"a spin would need {MAX_KEYS + 1:,} keys"):
        key_times(1.0, MAX_KEYS, "a spin")


@settings(max_examples=50, deadline=None)
@given(time=period, duration=st.floats(0.1, 40.0),
       axis=st.tuples(coordinate, coordinate, coordinate).filter(lambda a: np.linalg.norm(a) > .1))
def test_spin_keys_are_the_spin_at_their_times(time, duration, axis):
    spin = Spin(time, axis)
    node = Node("n", [spin], models=[Model("b.3d", mesh=box(1.0))])
    times, quats = Sampler(Scene(Node("s", children=[node])), duration=duration,
                           exact_spins=True).spin_quaternions(node, spin)
    assert times[-1] == duration
    matrices = Rotation.from_quat(quats).as_matrix()
    for t, m in zip(times, matrices):
        np.testing.assert_allclose(m, spin.matrix_at(float(t))[:3, :3], atol=1e-9)
    # a quarter turn apart at most: slerp between keys takes the spin's way round
    assert np.all(np.einsum("ij,ij->i", quats[1:], quats[:-1]) >= math.cos(math.pi / 4) - 1e-9)
    cover_times, angles = spin_angles(spin, duration, cover=True)
    np.testing.assert_allclose(angles, 360.0 * cover_times / time, atol=1e-9)


@settings(max_examples=30, deadline=None)
@given(pts=points, time=period, duration=st.floats(0.1, 30.0), u=st.floats(0.0, 1.0))
def test_hermite_path_keys_are_the_catmull_rom_curve(pts, time, duration, u):
    path = CatmullRomPath(pts, time)
    times, keys = path_keys(path, duration)
    assert times[-1] == duration
    for k in range(len(times) - 1):
        t0, t1 = times[k], times[k + 1]
        h = t1 - t0
        p0, m0, p1, m1 = keys[k, 1], keys[k, 2] * h, keys[k + 1, 1], keys[k + 1, 0] * h
        # the cubic Hermite basis (glTF 2.0, Appendix C)
        hermite = ((2 * u**3 - 3 * u**2 + 1) * p0 + (u**3 - 2 * u**2 + u) * m0
                   + (-2 * u**3 + 3 * u**2) * p1 + (u**3 - u**2) * m1)
        scale = max(1.0, float(np.abs(pts).max()))
        np.testing.assert_allclose(hermite, path.position(t0 + u * h), atol=1e-7 * scale)


@settings(max_examples=30, deadline=None)
@given(pts=points, time=period, duration=st.floats(0.1, 30.0), cover=st.booleans())
def test_repeated_loops_end_at_the_clip_or_cover_it(pts, time, duration, cover):
    path = CatmullRomPath(pts, time)
    one = path_sample_times(path, 1e-3)
    times = repeated(one, time, duration, cover=cover)
    assert times[0] == 0.0 and np.all(np.diff(times) > 0)
    if cover:
        assert times[-1] >= duration - 1e-9 * duration
        np.testing.assert_allclose(times[: len(one)], one)
    else:
        assert times[-1] == duration


@settings(max_examples=20, deadline=None)
@given(pts=points, time=period, tolerance=st.sampled_from([1e-2, 1e-3, 1e-4]))
def test_path_samples_stay_within_the_tolerance(pts, time, tolerance):
    path = CatmullRomPath(pts, time)
    times = path_sample_times(path, tolerance)
    positions = path.position(times)
    fine = np.linspace(0.0, 1.0, 9)[1:-1]
    between = times[:-1, None] + np.diff(times)[:, None] * fine
    polyline = positions[:-1, None] + (positions[1:] - positions[:-1])[:, None] * fine[:, None]
    err = np.linalg.norm(path.position(between.reshape(-1)).reshape(polyline.shape) - polyline,
                         axis=-1)
    assert err.max() <= tolerance + 1e-9


PTS = np.array([[0, 0, 0], [4, 1, 0], [5, 0, 3], [1, -1, 4], [-2, 0, 1.0]])


def test_aligned_frames_are_the_course_rule_at_its_steps_and_continuous_between():
    path = CatmullRomPath(PTS, 5.0, align=True)
    frames = AlignedFrames()
    h = path.time / len(PTS) / ALIGN_SAMPLES_PER_SEGMENT
    steps = np.arange(200) * h
    np.testing.assert_allclose(frames.frames(path, steps), path.frames(steps, FrameState()),
                               atol=1e-12)
    # just before and after a step: the same frame, within the curve's turn over 1e-9 s
    k = 37 * h
    before, after = frames.frames(path, np.array([k - 1e-9, k + 1e-9]))
    np.testing.assert_allclose(before, after, atol=1e-6)
    # in any order, and the scene evaluation agrees
    np.testing.assert_allclose(frames.frames(path, np.array([3.3, 0.4]))[1],
                               frames.frames(path, np.array([0.4]))[0])


def _rotation_angle(a, b):
    return (Rotation.from_quat(a).inv() * Rotation.from_quat(b)).magnitude()


def loop_points(seed: int) -> np.ndarray:
    """4 to 8 points round a tilted, jittered ellipse: a loop whose tangent never vanishes
    (where it does, the course's frame jumps, and no keys can follow a jump)."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(4, 9))
    angle = np.arange(n) * 2 * np.pi / n + rng.uniform(-0.2, 0.2, n)
    radius = rng.uniform(2.0, 5.0) * (1 + rng.uniform(-0.15, 0.15, n))
    return np.stack([radius * np.cos(angle), rng.uniform(-1, 1, n), 0.6 * radius * np.sin(angle)],
                    axis=1)


@settings(max_examples=10, deadline=None)
@given(seed=st.integers(0, 10_000), time=st.floats(1.0, 10.0), loops=st.floats(0.3, 2.5))
def test_aligned_keys_interpolated_either_way_stay_within_their_share(seed, time, loops):
    path = CatmullRomPath(loop_points(seed), time, align=True)
    duration = loops * time
    node = Node("n", [path], models=[Model("b.3d", mesh=box(1.0))])
    scene = Scene(Node("s", children=[node]))
    keys = Sampler(scene, 1e-3, duration=duration)
    times, quats = keys.aligned(node, path)
    assert times[0] == 0.0 and times[-1] == duration
    radius = keys.reaches[(id(node), id(path))].radius
    t = np.sort(np.random.default_rng(1).uniform(0, duration, 400))
    k = np.clip(np.searchsorted(times, t) - 1, 0, len(times) - 2)
    u = (t - times[k]) / (times[k + 1] - times[k])
    q0, q1 = quats[k], quats[k + 1]
    lerp = q0 * (1 - u)[:, None] + q1 * u[:, None]  # component-wise, as Blender
    true = keys.frames.quaternions(path, t)
    moved = 2 * radius * np.sin(_rotation_angle(lerp / np.linalg.norm(lerp, axis=1)[:, None],
                                                true) / 2)
    assert moved.max() <= keys.share


def test_a_spin_far_from_its_axis_or_under_a_scale_gets_more_keys():
    def keys_of(radius, factor):
        spin = Spin(2.0, (0, 1, 0))
        node = Node("n", [Scale((factor,) * 3), spin], models=[Model("b.3d", mesh=box(radius))])
        far = Node("far", [Translate((50.0, 0.0, 0.0))], models=[Model("b.3d", mesh=box(1.0))])
        scene = Scene(Node("s", children=[node, far]))
        return len(Sampler(scene).spin(node, spin)[0])

    assert keys_of(1.0, 1.0) < keys_of(8.0, 1.0)
    assert keys_of(1.0, 1.0) < keys_of(1.0, 8.0)
    assert keys_of(8.0, 1.0) == keys_of(1.0, 8.0)


def test_the_tolerance_is_relative_to_the_scene_diagonal_at_t0():
    scene = Scene(Node("s", models=[Model("b.3d", mesh=box(2.0))]))
    assert scene_tolerance(scene) == pytest.approx(1e-4 * 2.0 * math.sqrt(3))
    assert scene_tolerance(scene, 1e-2) == pytest.approx(1e-2 * 2.0 * math.sqrt(3))
    assert scene_tolerance(Scene()) == 1e-4  # nothing drawn: one scene unit
    with pytest.raises(MeshgenError, match="tolerance must be a number > 0"):
        scene_tolerance(scene, 0.0)


def test_periods_far_apart_are_refused_naming_duration_and_fit_a_shorter_clip():
    fast = Spin(0.07, (0, 1, 0))
    node = Node("fast", [fast], models=[Model("b.3d", mesh=box(1.0))])
    scene = Scene(Node("s", children=[node, Node("slow", [Spin(9900.0, (0, 0, 1))])]))
    with pytest.raises(MeshgenError, match="--duration SECONDS"):
        Sampler(scene).spin(node, fast)
    times, _ = Sampler(scene, duration=60.0).spin(node, fast)
    assert times[-1] == 60.0 and len(times) < MAX_KEYS
