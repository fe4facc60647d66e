"""Tests of manip.spatial.quaternions: Euler parameters (2.89–2.90), Pinocchio quaternions,
Cayley's formula (2.56)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from manip import spatial as sp
from manip.errors import InvalidInput

from .helpers import FAST, axes, unit_quaternions

# ---------------------------------------------------------------------------------------------
# Euler parameters (2.89–2.90) and Pinocchio quaternions
# ---------------------------------------------------------------------------------------------


@FAST
@given(k=axes, theta=st.floats(0.0, np.pi))
def test_euler_parameters_2_89_2_90(k: np.ndarray, theta: float) -> None:
    unit = k / np.linalg.norm(k)
    R = sp.angle_axis_to_matrix(unit, theta)
    eps = sp.matrix_to_euler_parameters(R)
    assert np.sum(eps**2) == pytest.approx(1.0, abs=1e-14)  # 2.90
    assert eps[3] >= 0.0
    expected = np.append(unit * np.sin(theta / 2), np.cos(theta / 2))  # 2.89
    if theta < np.pi - 1e-9:
        np.testing.assert_allclose(eps, expected, atol=1e-12)
    else:  # at the half turn ε and −ε both mean R and the sign rule decides
        assert min(np.abs(eps - expected).max(), np.abs(eps + expected).max()) < 1e-9
    np.testing.assert_allclose(sp.euler_parameters_to_matrix(expected), R, atol=1e-14)


@FAST
@given(q=unit_quaternions)
def test_euler_parameters_round_trip(q: np.ndarray) -> None:
    R = sp.euler_parameters_to_matrix(q)
    np.testing.assert_allclose(R, Rotation.from_quat(q).as_matrix(), atol=1e-14)  # scalar last
    np.testing.assert_allclose(sp.euler_parameters_to_matrix(-q), R, atol=1e-14)
    eps = sp.matrix_to_euler_parameters(R)
    sign = 1.0 if q[3] > 0 else -1.0
    if abs(q[3]) > 1e-9:
        np.testing.assert_allclose(eps, sign * q, atol=1e-12)
    np.testing.assert_allclose(sp.euler_parameters_to_matrix(eps), R, atol=1e-11)
    k, theta = sp.matrix_to_angle_axis(R)
    np.testing.assert_allclose(eps, np.append(k * np.sin(theta / 2), np.cos(theta / 2)), atol=1e-9)


def test_euler_parameters_reject_non_unit() -> None:
    with pytest.raises(InvalidInput, match="norm 1.01"):
        sp.euler_parameters_to_matrix([0.0, 0.0, 0.0, 1.01])
    with pytest.raises(InvalidInput, match="eps"):
        sp.euler_parameters_to_matrix([0.0, 0.0, 1.0])
    with pytest.raises(InvalidInput, match="eps"):
        sp.to_pin_quaternion([0.0, 0.0, 0.0, 2.0])
    R = sp.euler_parameters_to_matrix([0.0, 0.0, 0.0, 1.0 + 1e-9])  # within 1e-6: normalised
    np.testing.assert_allclose(R, np.eye(3), atol=1e-15)


def test_pinocchio_quaternion_interop() -> None:
    eps = sp.matrix_to_euler_parameters(sp.angle_axis_to_matrix([1.0, 2.0, 3.0], 0.8))
    q = sp.to_pin_quaternion(eps)
    assert isinstance(q, pin.Quaternion)
    np.testing.assert_allclose([q.x, q.y, q.z, q.w], eps, atol=1e-15)
    np.testing.assert_allclose(q.toRotationMatrix(), sp.euler_parameters_to_matrix(eps), atol=1e-15)
    np.testing.assert_array_equal(sp.from_pin_quaternion(q), q.coeffs())
    # pin.Quaternion(w, x, y, z) with four scalars is scalar-first: 90° about Z
    s = np.sqrt(0.5)
    np.testing.assert_allclose(sp.from_pin_quaternion(pin.Quaternion(s, 0.0, 0.0, s)), [0, 0, s, s])
    with pytest.raises(InvalidInput, match="pinocchio.Quaternion"):
        sp.from_pin_quaternion([0.0, 0.0, 0.0, 1.0])


# ---------------------------------------------------------------------------------------------
# Cayley's formula (2.56)
# ---------------------------------------------------------------------------------------------


@FAST
@given(s=st.lists(st.floats(-50.0, 50.0), min_size=3, max_size=3).map(np.array))
def test_cayley_2_56(s: np.ndarray) -> None:
    S = sp.skew(s)
    R = sp.cayley_to_matrix(s)
    np.testing.assert_allclose(R, np.linalg.inv(np.eye(3) - S) @ (np.eye(3) + S), atol=1e-12)
    assert sp.is_rotation(R, tol=1e-12)
    norm = np.linalg.norm(s)
    if norm > 1e-12:  # rotation by 2 atan‖s‖ about s/‖s‖, i.e. s = K tan(θ/2)
        np.testing.assert_allclose(R, sp.angle_axis_to_matrix(s, 2 * np.arctan(norm)), atol=1e-12)
    if 1.0 + np.trace(R) > 1e-6:
        np.testing.assert_allclose(sp.matrix_to_cayley(R), s, rtol=1e-8, atol=1e-10)


@FAST
@given(k=axes, theta=st.floats(0.0, np.pi - 1e-3))
def test_cayley_round_trip(k: np.ndarray, theta: float) -> None:
    R = sp.angle_axis_to_matrix(k, theta)
    s = sp.matrix_to_cayley(R)
    np.testing.assert_allclose(s, k / np.linalg.norm(k) * np.tan(theta / 2), rtol=1e-9, atol=1e-12)
    S = (R - np.eye(3)) @ np.linalg.inv(R + np.eye(3))  # the inverse formula, literally
    np.testing.assert_allclose(S, -S.T, atol=1e-9)
    np.testing.assert_allclose(sp.skew(s), S, atol=1e-9)
    np.testing.assert_allclose(sp.cayley_to_matrix(s), R, atol=1e-12)


def test_cayley_undefined_at_half_turn() -> None:
    np.testing.assert_array_equal(sp.cayley_to_matrix([0.0, 0.0, 0.0]), np.eye(3))
    for R in (sp.rot_x(np.pi), sp.angle_axis_to_matrix([1, 2, 3], np.pi - 1e-7)):
        with pytest.raises(InvalidInput, match="180°"):
            sp.matrix_to_cayley(R)
