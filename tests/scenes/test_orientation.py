"""The shared orientation helpers against scipy's rotations and the invariants they promise."""

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from meshgen.scenes.orientation import (
    axis_angle_quaternions,
    continuous,
    frame_quaternions,
    quaternion_matrix,
    turn_minus_z_toward,
)
from scipy.spatial.transform import Rotation

from meshgen.errors import MeshgenError

coordinate = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False)
vector = st.tuples(coordinate, coordinate, coordinate).filter(
    lambda v: np.linalg.norm(v) > 1e-3
)


@settings(max_examples=200, deadline=None)
@given(direction=vector)
@example(direction=(0.0, 5.315853191329308e-159, 7.0))  # squares below the normal range
@example(direction=(0.0, 5.315853191329308e-159, 1.0))
def test_turn_minus_z_toward_takes_minus_z_onto_the_direction_the_shortest_way(direction):
    q = turn_minus_z_toward(direction)
    d = np.asarray(direction) / np.linalg.norm(direction)
    assert np.linalg.norm(q) == pytest.approx(1.0)
    # scipy applies the quaternion independently of quaternion_matrix
    np.testing.assert_allclose(Rotation.from_quat(q).apply([0.0, 0.0, -1.0]), d, atol=1e-9)
    np.testing.assert_allclose(quaternion_matrix(q) @ [0.0, 0.0, -1.0], d, atol=1e-9)
    # the shortest turn: its angle is the angle between -Z and the direction
    angle = Rotation.from_quat(q).magnitude()
    assert angle == pytest.approx(math.acos(np.clip(-d[2], -1.0, 1.0)), abs=1e-6)


def test_turning_minus_z_onto_plus_z_is_half_a_turn():
    q = turn_minus_z_toward((0.0, 0.0, 2.0))
    np.testing.assert_allclose(quaternion_matrix(q) @ [0, 0, -1], [0, 0, 1], atol=1e-12)
    assert Rotation.from_quat(q).magnitude() == pytest.approx(math.pi)


@pytest.mark.parametrize("direction", [(0.0, 0.0, 0.0), (math.inf, 0.0, 0.0), (math.nan, 1, 0)])
def test_turn_toward_refuses_a_direction_that_is_not_one(direction):
    with pytest.raises(MeshgenError, match="cannot normalise"):
        turn_minus_z_toward(direction)


@settings(max_examples=100, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), count=st.integers(1, 40))
def test_quaternion_matrix_is_scipys_matrix(seed, count):
    quats = Rotation.random(count, random_state=seed).as_quat()
    for q in quats:
        np.testing.assert_allclose(quaternion_matrix(q), Rotation.from_quat(q).as_matrix(),
                                   atol=1e-12)


@settings(max_examples=100, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), count=st.integers(0, 40))
def test_continuous_keeps_each_rotation_and_never_jumps_hemisphere(seed, count):
    rng = np.random.default_rng(seed)
    quats = Rotation.random(max(count, 1), random_state=seed).as_quat()[:count]
    flipped = quats * rng.choice([-1.0, 1.0], size=(count, 1))
    out = continuous(flipped)
    assert out.shape == flipped.shape
    if count == 0:
        return
    np.testing.assert_array_equal(out[0], flipped[0])  # the first key is kept as it is
    # each key is the same rotation (q or -q) ...
    assert np.allclose(np.abs(np.einsum("ij,ij->i", out, flipped)), 1.0)
    # ... and neighbours lie in one hemisphere
    assert np.all(np.einsum("ij,ij->i", out[1:], out[:-1]) >= 0)


@settings(max_examples=100, deadline=None)
@given(axis=vector, angles=st.lists(st.floats(-20.0, 20.0), min_size=1, max_size=30))
def test_axis_angle_quaternions_are_scipys_rotations(axis, angles):
    angles = np.sort(np.asarray(angles))
    quats = axis_angle_quaternions(axis, angles)
    a = np.asarray(axis) / np.linalg.norm(axis)
    expected = Rotation.from_rotvec(a[None, :] * angles[:, None]).as_matrix()
    np.testing.assert_allclose(Rotation.from_quat(quats).as_matrix(), expected, atol=1e-9)
    # a steadily turning angle under a full turn per step never flips sign
    steps = np.diff(angles)
    smooth = np.einsum("ij,ij->i", quats[1:], quats[:-1])
    assert np.all(smooth[steps < math.pi] > 0)


@settings(max_examples=50, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), count=st.integers(1, 30))
def test_frame_quaternions_give_the_frames_back_continuously(seed, count):
    frames = Rotation.random(count, random_state=seed).as_matrix()
    quats = frame_quaternions(frames)
    np.testing.assert_allclose(Rotation.from_quat(quats).as_matrix(), frames, atol=1e-9)
    assert np.all(np.einsum("ij,ij->i", quats[1:], quats[:-1]) >= 0)
