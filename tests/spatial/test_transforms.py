"""Tests of manip.spatial.transforms: basic rotations (2.77–2.79), Examples 2.1–2.7, compound
and inverse transforms (2.40–2.45), points, skew."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from manip import spatial as sp
from manip.errors import InvalidInput
from manip.spatial import angle_axis_to_matrix, pose_distance, transform

from .helpers import DEG, assert_printed, random_transform

# ---------------------------------------------------------------------------------------------
# Basic rotations (2.77–2.79), mapping points (Examples 2.1–2.4), transforms (2.41, 2.45)
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("theta", [0.0, 30 * DEG, -2.0, np.pi])
def test_basic_rotations_2_77_to_2_79(theta: float) -> None:
    c, s = np.cos(theta), np.sin(theta)
    np.testing.assert_array_equal(sp.rot_x(theta), [[1, 0, 0], [0, c, -s], [0, s, c]])
    np.testing.assert_array_equal(sp.rot_y(theta), [[c, 0, s], [0, 1, 0], [-s, 0, c]])
    np.testing.assert_array_equal(sp.rot_z(theta), [[c, -s, 0], [s, c, 0], [0, 0, 1]])
    for name, R in (("X", sp.rot_x(theta)), ("Y", sp.rot_y(theta)), ("Z", sp.rot_z(theta))):
        np.testing.assert_allclose(
            R, Rotation.from_euler(name.lower(), theta).as_matrix(), atol=1e-15
        )


def test_seed_typo_rot_x_row1_col2_is_zero() -> None:
    # the seed prints R_X(θ) with a stray 1 at row 1, column 2; it is 0 (and R_X is a rotation)
    for theta in (0.3, 30 * DEG, -1.2):
        R = sp.rot_x(theta)
        assert R[0, 1] == 0.0
        assert sp.is_rotation(R)


def test_example_2_1_change_of_frame() -> None:
    R_A_B = sp.rot_z(30 * DEG)
    assert_printed(sp.rotate_points(R_A_B, [0, 2, 0]), [-1.000, 1.732, 0.000], 3)
    assert_printed(sp.apply_transform(sp.transform(R_A_B), [0, 2, 0]), [-1.000, 1.732, 0.000], 3)


def test_example_2_2_rotation_and_translation() -> None:
    T_A_B = sp.transform(sp.rot_z(30 * DEG), [10.0, 5.0, 0.0])
    assert_printed(sp.apply_transform(T_A_B, [3, 7, 0]), [9.098, 12.562, 0.000], 3)


def test_example_2_3_rotation_operator() -> None:
    # the same R_Z(30°) used as an operator moves the vector within one frame
    assert_printed(sp.rot_z(30 * DEG) @ np.array([0, 2, 0]), [-1.000, 1.732, 0.000], 3)
    assert_printed(sp.rotate_points(sp.rot_z(30 * DEG), [0, 2, 0]), [-1.000, 1.732, 0.000], 3)


def test_example_2_4_transform_operator() -> None:
    T = sp.compose(sp.translation([10.0, 5.0, 0.0]), sp.transform(sp.rot_z(30 * DEG)))
    np.testing.assert_allclose(T, sp.transform(sp.rot_z(30 * DEG), [10, 5, 0]), atol=1e-15)
    P2 = T @ np.array([3.0, 7.0, 0.0, 1.0])
    assert_printed(P2[:3], [9.098, 12.562, 0.000], 3)
    assert P2[3] == 1.0


def test_example_2_5_inverse_transform_2_45() -> None:
    T_A_B = sp.transform(sp.rot_z(30 * DEG), [4.0, 3.0, 0.0])
    T_B_A = sp.invert_transform(T_A_B)
    printed = [[0.866, 0.500, 0, -4.964], [-0.500, 0.866, 0, -0.598], [0, 0, 1, 0], [0, 0, 0, 1]]
    assert_printed(T_B_A, printed, 3)
    np.testing.assert_allclose(T_B_A, np.linalg.inv(T_A_B), atol=1e-14)
    np.testing.assert_allclose(T_B_A @ T_A_B, np.eye(4), atol=1e-14)


def test_compound_transforms_2_40_2_41() -> None:
    rng = np.random.default_rng(3)
    T_A_B, T_B_C, T_C_D = (random_transform(rng) for _ in range(3))
    P_D = rng.normal(size=(5, 3))
    T_A_D = sp.compose(T_A_B, T_B_C, T_C_D)
    stepwise = sp.apply_transform(T_A_B, sp.apply_transform(T_B_C, sp.apply_transform(T_C_D, P_D)))
    np.testing.assert_allclose(sp.apply_transform(T_A_D, P_D), stepwise, atol=1e-13)
    np.testing.assert_array_equal(sp.compose(), np.eye(4))
    np.testing.assert_array_equal(sp.compose(T_A_B), T_A_B)


def test_example_2_7_rotations_do_not_commute() -> None:
    ZX = sp.rot_z(30 * DEG) @ sp.rot_x(30 * DEG)
    XZ = sp.rot_x(30 * DEG) @ sp.rot_z(30 * DEG)
    assert_printed(ZX, [[0.87, -0.43, 0.25], [0.50, 0.75, -0.43], [0.00, 0.50, 0.87]], 2)
    assert_printed(XZ, [[0.87, -0.50, 0.00], [0.43, 0.75, -0.50], [0.25, 0.43, 0.87]], 2)


def test_apply_transform_and_rotate_points_shapes() -> None:
    rng = np.random.default_rng(4)
    T = random_transform(rng)
    P = rng.normal(size=(7, 3))
    out = sp.apply_transform(T, P)
    assert out.shape == (7, 3)
    for p, q in zip(P, out, strict=True):
        np.testing.assert_allclose(sp.apply_transform(T, p), q, atol=1e-14)
        np.testing.assert_allclose((T @ np.append(p, 1.0))[:3], q, atol=1e-14)
    assert sp.apply_transform(T, np.zeros((0, 3))).shape == (0, 3)
    np.testing.assert_allclose(sp.rotate_points(T[:3, :3], P), P @ T[:3, :3].T, atol=1e-15)
    for bad in ([1.0, 2.0], np.zeros((3, 4)), np.zeros((2, 3, 3)), [1.0, np.nan, 0.0]):
        with pytest.raises(InvalidInput, match="points"):
            sp.apply_transform(T, bad)


def test_translation_split_and_skew() -> None:
    T = sp.translation([1.0, -2.0, 0.5])
    np.testing.assert_array_equal(sp.apply_transform(T, [0, 0, 0]), [1.0, -2.0, 0.5])
    R = sp.rot_y(0.4)
    R2, p2 = sp.split_transform(sp.transform(R, [[1.0], [2.0], [3.0]]))  # a column is accepted
    np.testing.assert_array_equal(R2, R)
    np.testing.assert_array_equal(p2, [1.0, 2.0, 3.0])
    v, p = np.array([0.3, -1.0, 2.0]), np.array([1.0, 0.5, -0.7])
    np.testing.assert_allclose(sp.skew(v) @ p, np.cross(v, p), atol=1e-15)
    np.testing.assert_array_equal(sp.skew(v).T, -sp.skew(v))
    np.testing.assert_array_equal(sp.unskew(sp.skew(v)), v)
    with pytest.raises(InvalidInput, match="skew-symmetric"):
        sp.unskew(np.eye(3))


@pytest.mark.parametrize("theta", [0.0, 1e-12, 3e-9, 1e-4, 0.7, 2.0, np.pi - 1e-7, np.pi])
def test_pose_distance_is_exact_at_every_angle(theta):
    rng = np.random.default_rng(int(theta * 1e6) % 2**32)
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    R0 = angle_axis_to_matrix(rng.normal(size=3), 0.9)
    T_target = transform(R0, [0.1, -0.2, 0.3])
    T = transform(R0 @ angle_axis_to_matrix(axis, theta), [0.1 + 3e-4, -0.2, 0.3 - 4e-4])
    dp, angle = pose_distance(T, T_target)
    assert dp == pytest.approx(5e-4, rel=1e-12)
    assert abs(angle - theta) <= 4e-16 + 4e-16 * theta
    assert pose_distance(T_target, T_target) == (0.0, 0.0)
