"""The shared animation keys against the scene's own evaluation of its transforms."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from meshgen.scenes import CatmullRomPath, FrameState, Node, Scene, Spin
from meshgen.scenes.keys import (
    MAX_KEYS,
    align_keys,
    align_quaternions,
    check_key_budget,
    key_times,
    path_keys,
    path_sample_times,
    path_tolerance,
    sample_count,
    sampled_path_times,
    spin_angles,
    spin_keys,
)
from scipy.spatial.transform import Rotation

from meshgen.errors import MeshgenError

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
    times, quats = spin_keys(spin, duration)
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
@given(pts=points, time=period, duration=st.floats(0.1, 30.0),
       tolerance=st.sampled_from([1e-2, 1e-3]), align=st.booleans())
def test_sample_counts_are_the_samples_made(pts, time, duration, tolerance, align):
    path = CatmullRomPath(pts, time, align=align)
    times = sampled_path_times(path, duration, tolerance)
    assert times[-1] >= duration - 1e-9 * duration and np.all(np.diff(times) > 0)
    assert sample_count(path, duration, tolerance) == len(times) * (2 if align else 1)
    spin = Spin(time, (0, 1, 0))
    spin_times, _ = spin_angles(spin, duration, cover=True)
    assert sample_count(spin, duration, tolerance) == len(spin_times)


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
    assert err.max() <= path_tolerance(path, tolerance) + 1e-9


def test_aligned_keys_are_the_course_frames_in_time_order():
    pts = np.array([[0, 0, 0], [4, 1, 0], [5, 0, 3], [1, -1, 4], [-2, 0, 1.0]])
    path = CatmullRomPath(pts, 5.0, align=True)
    times, quats = align_keys(path, 7.5)
    state = FrameState()
    for t, q in zip(times, quats):
        np.testing.assert_allclose(Rotation.from_quat(q).as_matrix(), path.frame(float(t), state),
                                   atol=1e-9)
    np.testing.assert_allclose(align_quaternions(path, times), quats)


def test_the_key_budget_names_the_transform_that_needs_most():
    scene = Scene(Node("scene", children=[
        Node("slow", [Spin(100.0, (0, 1, 0))]), Node("fast", [Spin(1.0, (0, 0, 1))])]))
    check_key_budget(scene, budget=406)  # 4 + 1 and 400 + 1 keys
    with pytest.raises(MeshgenError, match="406 time samples.*limit of 405.*this 1 s period"):
        check_key_budget(scene, budget=405)
