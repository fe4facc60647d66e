"""Tests of manip.spatial.angle_axis: angle–axis (2.80–2.82), Example 2.8, rotation about an
axis through a point (Example 2.9), the exponential and logarithm maps."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from manip import spatial as sp
from manip.errors import InvalidInput

from .helpers import DEG, FAST, assert_printed, axes, rotations

# ---------------------------------------------------------------------------------------------
# Equivalent angle–axis (2.80–2.82), rotation about an axis through a point (Example 2.9)
# ---------------------------------------------------------------------------------------------


def craig_2_80(k: np.ndarray, theta: float) -> np.ndarray:
    kx, ky, kz = k / np.linalg.norm(k)
    c, s = np.cos(theta), np.sin(theta)
    v = 1.0 - c
    return np.array(
        [
            [kx * kx * v + c, kx * ky * v - kz * s, kx * kz * v + ky * s],
            [kx * ky * v + kz * s, ky * ky * v + c, ky * kz * v - kx * s],
            [kx * kz * v - ky * s, ky * kz * v + kx * s, kz * kz * v + c],
        ]
    )


@FAST
@given(k=axes, theta=st.floats(-2 * np.pi, 2 * np.pi))
def test_angle_axis_matrix_2_80(k: np.ndarray, theta: float) -> None:
    R = sp.angle_axis_to_matrix(k, theta)
    np.testing.assert_allclose(R, craig_2_80(k, theta), atol=1e-14)
    unit = k / np.linalg.norm(k)
    np.testing.assert_allclose(sp.rotation_exp(theta * unit), R, atol=1e-14)
    np.testing.assert_allclose(Rotation.from_rotvec(theta * unit).as_matrix(), R, atol=1e-14)


def test_example_2_8_angle_axis() -> None:
    R = sp.angle_axis_to_matrix([0.707, 0.707, 0.0], 30 * DEG)
    assert_printed(R, [[0.933, 0.067, 0.354], [0.067, 0.933, -0.354], [-0.354, 0.354, 0.866]], 3)


def test_example_2_9_rotation_about_axis_through_point() -> None:
    P = np.array([1.0, 2.0, 3.0])
    T = sp.rotation_about_axis_through_point([0.707, 0.707, 0.0], 30 * DEG, P)
    assert_printed(
        T[:3, :3], [[0.933, 0.067, 0.354], [0.067, 0.933, -0.354], [-0.354, 0.354, 0.866]], 3
    )
    assert_printed(T[:3, 3], [-1.13, 1.13, 0.05], 2)
    np.testing.assert_array_equal(T[3], [0, 0, 0, 1])
    # as the notes compute it: ^A_A' T ^A'_B' T ^B'_B T (translate, rotate, translate back)
    R = sp.angle_axis_to_matrix([1.0, 1.0, 0.0], 30 * DEG)
    np.testing.assert_allclose(
        T, sp.compose(sp.translation(P), sp.transform(R), sp.translation(-P)), atol=1e-14
    )
    np.testing.assert_allclose(
        sp.apply_transform(T, P + 0.5 * np.array([1, 1, 0])),
        P + 0.5 * np.array([1, 1, 0]),
        atol=1e-14,
    )


@FAST
@given(k=axes, theta=st.floats(0.1 * DEG, 179.9 * DEG))
def test_angle_axis_inverse_2_82(k: np.ndarray, theta: float) -> None:
    r = craig_2_80(k, theta)
    th = np.arccos((r[0, 0] + r[1, 1] + r[2, 2] - 1.0) / 2.0)
    K = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]]) / (2.0 * np.sin(th))
    got_k, got_theta = sp.matrix_to_angle_axis(r)
    assert got_theta == pytest.approx(th, abs=1e-7)  # Acos is the less accurate of the two
    assert got_theta == pytest.approx(theta, abs=1e-12)
    np.testing.assert_allclose(got_k, K, atol=1e-7)
    np.testing.assert_allclose(got_k, k / np.linalg.norm(k), atol=1e-10)


@FAST
@given(R=rotations)
def test_angle_axis_round_trip_matrix(R: np.ndarray) -> None:
    k, theta = sp.matrix_to_angle_axis(R)
    assert 0.0 <= theta <= np.pi
    assert np.linalg.norm(k) == pytest.approx(1.0, abs=1e-14)
    np.testing.assert_allclose(sp.angle_axis_to_matrix(k, theta), R, atol=1e-11)


def test_angle_axis_at_zero_angle() -> None:
    for R in (np.eye(3), sp.angle_axis_to_matrix([1.0, 2.0, 3.0], 1e-14)):
        k, theta = sp.matrix_to_angle_axis(R)
        np.testing.assert_array_equal(k, [0.0, 0.0, 1.0])
        assert theta == 0.0
    k, theta = sp.matrix_to_angle_axis(sp.angle_axis_to_matrix([1.0, 2.0, 2.0], 1e-6))
    assert theta == pytest.approx(1e-6, rel=1e-9)
    np.testing.assert_allclose(k, np.array([1.0, 2.0, 2.0]) / 3.0, atol=1e-9)


@pytest.mark.parametrize(
    ("axis", "expected"),
    [
        ([1.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
        ([0.0, -1.0, 0.0], [0.0, 1.0, 0.0]),
        ([1.0, -2.0, 0.5], [-1.0, 2.0, -0.5]),
        ([-1.0, 2.0, -0.5], [-1.0, 2.0, -0.5]),
        ([0.6, 0.0, -0.8], [-0.6, 0.0, 0.8]),
    ],
)
def test_angle_axis_half_turn_sign_rule(axis, expected) -> None:
    R = sp.angle_axis_to_matrix(axis, np.pi)
    k, theta = sp.matrix_to_angle_axis(R)
    assert theta == pytest.approx(np.pi, abs=1e-15)
    np.testing.assert_allclose(k, np.array(expected) / np.linalg.norm(expected), atol=1e-15)
    np.testing.assert_allclose(R, 2.0 * np.outer(k, k) - np.eye(3), atol=1e-15)  # R + I = 2 K Kᵀ
    eps = sp.matrix_to_euler_parameters(R)
    np.testing.assert_allclose(eps, np.append(k, 0.0), atol=1e-15)  # same sign rule


@pytest.mark.parametrize("delta", [1e-3, 1e-6, 1e-9, 1e-11])
def test_angle_axis_near_half_turn_keeps_sign(delta: float) -> None:
    axis = np.array([0.3, -0.9, 0.2]) / np.linalg.norm([0.3, -0.9, 0.2])
    for k_true in (axis, -axis):
        R = sp.angle_axis_to_matrix(k_true, np.pi - delta)
        k, theta = sp.matrix_to_angle_axis(R)
        assert theta == pytest.approx(np.pi - delta, abs=1e-13)
        np.testing.assert_allclose(k, k_true, atol=1e-10)


def test_angle_axis_rejects_zero_axis_and_normalises() -> None:
    with pytest.raises(InvalidInput, match="axis must be a non-zero"):
        sp.angle_axis_to_matrix([0.0, 0.0, 0.0], 0.3)
    with pytest.raises(InvalidInput, match="theta"):
        sp.angle_axis_to_matrix([0.0, 0.0, 1.0], float("nan"))
    np.testing.assert_allclose(sp.angle_axis_to_matrix([0, 0, 5.0], 0.3), sp.rot_z(0.3), atol=1e-15)


@pytest.mark.parametrize("delta", [0.0, 1e-15, 1e-12, 1e-9, 1e-6, 1e-3])
def test_pinocchio_log3_near_pi(delta: float) -> None:
    """Pinocchio's log3 stays accurate near 180°; its axis sign at exactly π is its own."""
    k = np.array([1.0, 2.0, -2.0]) / 3.0
    theta = np.pi - delta
    R = sp.angle_axis_to_matrix(k, theta)
    w = sp.rotation_log(R)
    np.testing.assert_allclose(w, pin.log3(R), atol=0.0)
    assert np.linalg.norm(w) == pytest.approx(theta, abs=1e-9)
    assert np.linalg.norm(w) <= np.pi + 1e-15
    np.testing.assert_allclose(sp.rotation_exp(w), R, atol=1e-9)
    ka, ta = sp.matrix_to_angle_axis(R)
    assert min(np.linalg.norm(w - ta * ka), np.linalg.norm(w + ta * ka)) < 1e-8
    if delta >= 1e-9:  # away from the exact half turn the sign is determined and both agree
        np.testing.assert_allclose(w, theta * k, atol=1e-8)


@FAST
@given(R=rotations)
def test_rotation_log_exp_round_trip(R: np.ndarray) -> None:
    w = sp.rotation_log(R)
    np.testing.assert_allclose(sp.rotation_exp(w), R, atol=1e-9)
    k, theta = sp.matrix_to_angle_axis(R)
    if theta < np.pi - 1e-6:
        np.testing.assert_allclose(w, theta * k, atol=1e-9)
