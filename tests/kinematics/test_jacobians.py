"""Jacobians against finite differences, Craig's propagation and REFERENCE's two-link example."""

from __future__ import annotations

import math

import numpy as np
import pytest

import manip
from manip.description import catalog
from manip.errors import FrameNotFound, InvalidInput
from manip.kinematics import fk
from manip.kinematics.jacobians import (
    RepresentationSingular,
    analytic_jacobian,
    change_frame,
    jacobian,
    joint_torques,
    max_tip_force,
    wrench_from_torques,
)
from manip.kinematics.propagation import jacobian_by_propagation, propagate_forces
from manip.spatial import matrix_to_euler_parameters, matrix_to_rpy, rot_z

ARMS = [*catalog.ARMS, "erd:panda", "erd:ur5"]
H = 1e-6  # central-difference step [rad] / [m]: truncation ~h², rounding ~1e-16/h


@pytest.fixture(scope="module", params=ARMS)
def robot(request):
    return manip.load(request.param)


def _configs(robot, n, seed=0):
    rng = np.random.default_rng(seed)
    return rng.uniform(robot.lower, robot.upper, size=(n, robot.nq))


def fd_jacobian(robot, q, frame=None):
    """Central differences of FK: linear part of p, angular part from Ṙ Rᵀ (base axes)."""
    J = np.zeros((6, robot.nv))
    for k in range(robot.nv):
        e = np.zeros(robot.nq)
        e[k] = H
        Tp, Tm = fk(robot, q + e, frame, limits="ignore"), fk(robot, q - e, frame, limits="ignore")
        J[:3, k] = (Tp[:3, 3] - Tm[:3, 3]) / (2 * H)
        W = (Tp[:3, :3] - Tm[:3, :3]) / (2 * H) @ fk(robot, q, frame, limits="ignore")[:3, :3].T
        J[3:, k] = [W[2, 1], W[0, 2], W[1, 0]]
    return J


def test_aligned_jacobian_equals_finite_differences(robot):
    for q in _configs(robot, 5):
        np.testing.assert_allclose(jacobian(robot, q), fd_jacobian(robot, q), atol=1e-8)


def test_local_and_base_are_the_aligned_jacobian_re_expressed(robot):
    for q in _configs(robot, 5, seed=1):
        T = fk(robot, q, limits="ignore")
        R, p = T[:3, :3], T[:3, 3]
        aligned = jacobian(robot, q)
        np.testing.assert_allclose(
            change_frame(jacobian(robot, q, expressed_in="local"), R), aligned, atol=1e-12
        )
        base = jacobian(robot, q, expressed_in="base")
        np.testing.assert_allclose(base[3:], aligned[3:], atol=1e-12)
        np.testing.assert_allclose(base[:3], aligned[:3] + np.cross(p, aligned[3:].T).T, atol=1e-12)


def test_mid_chain_frame_has_zero_columns_beyond_it():
    robot = manip.load("puma560")
    q = _configs(robot, 1)[0]
    J = jacobian(robot, q, "link3")
    np.testing.assert_allclose(J[:, 3:], 0.0, atol=0)
    np.testing.assert_allclose(J, fd_jacobian(robot, q, "link3"), atol=1e-8)


@pytest.mark.parametrize("name", list(catalog.ARMS))
def test_jacobian_equals_craig_velocity_propagation(name):
    robot = manip.load(name)
    for q in _configs(robot, 5, seed=2):
        np.testing.assert_allclose(
            jacobian(robot, q), jacobian_by_propagation(robot.dh, q, "base"), atol=1e-12
        )
        np.testing.assert_allclose(
            jacobian(robot, q, expressed_in="local"),
            jacobian_by_propagation(robot.dh, q, "tool"),
            atol=1e-12,
        )


def test_two_link_example_jacobians_exactly():
    robot = manip.load("planar2r")
    l1, l2 = catalog.PLANAR2R_L1, catalog.PLANAR2R_L2
    for t1, t2 in [(0.3, 0.7), (-1.2, 2.5), (0.0, 0.0), (2.0, -math.pi)]:
        s1, c1, s2, c2 = math.sin(t1), math.cos(t1), math.sin(t2), math.cos(t2)
        s12, c12 = math.sin(t1 + t2), math.cos(t1 + t2)
        J3 = jacobian(robot, [t1, t2], expressed_in="local")
        np.testing.assert_allclose(J3[:2], [[l1 * s2, 0], [l1 * c2 + l2, l2]], atol=1e-14)
        J0 = jacobian(robot, [t1, t2])
        np.testing.assert_allclose(
            J0[:2], [[-l1 * s1 - l2 * s12, -l2 * s12], [l1 * c1 + l2 * c12, l2 * c12]], atol=1e-14
        )
        np.testing.assert_allclose(J0[[2, 3, 4]], 0.0, atol=1e-15)
        np.testing.assert_allclose(J0[5], [1, 1], atol=1e-15)
        assert np.linalg.det(J0[:2]) == pytest.approx(l1 * l2 * s2, abs=1e-15)
        # ^0J = diag(R, R) ^3J with R = ^0_3 R
        np.testing.assert_allclose(change_frame(J3, rot_z(t1 + t2)), J0, atol=1e-14)


def test_rpy_analytic_jacobian_equals_finite_differences():
    for name in ("puma560", "erd:panda"):
        robot = manip.load(name)
        for q in _configs(robot, 5, seed=3):
            A = analytic_jacobian(robot, q)
            fd = np.zeros((6, robot.nv))
            for k in range(robot.nv):
                e = np.zeros(robot.nq)
                e[k] = H
                Tp, Tm = fk(robot, q + e, limits="ignore"), fk(robot, q - e, limits="ignore")
                fd[:3, k] = (Tp[:3, 3] - Tm[:3, 3]) / (2 * H)
                d = matrix_to_rpy(Tp[:3, :3]) - matrix_to_rpy(Tm[:3, :3])
                fd[3:, k] = (d + np.pi) % (2 * np.pi) - np.pi
                fd[3:, k] /= 2 * H
            np.testing.assert_allclose(A.J, fd, atol=1e-6)
            assert A.distance_to_singularity == pytest.approx(abs(math.cos(A.coordinates[1])))


def test_quaternion_analytic_jacobian_equals_finite_differences():
    robot = manip.load("ur5")
    for q in _configs(robot, 5, seed=4):
        A = analytic_jacobian(robot, q, representation="quaternion")
        assert A.J.shape == (7, 6) and A.distance_to_singularity == math.inf
        eps0 = matrix_to_euler_parameters(fk(robot, q)[:3, :3])
        np.testing.assert_allclose(A.coordinates, eps0)
        for k in range(robot.nv):
            e = np.zeros(robot.nq)
            e[k] = H
            ep = matrix_to_euler_parameters(fk(robot, q + e, limits="ignore")[:3, :3])
            em = matrix_to_euler_parameters(fk(robot, q - e, limits="ignore")[:3, :3])
            ep, em = ep * np.sign(ep @ eps0), em * np.sign(em @ eps0)  # same hemisphere
            np.testing.assert_allclose(A.J[3:, k], (ep - em) / (2 * H), atol=1e-7)


def test_rpy_singularity_is_reported():
    # A one-joint arm whose tool is pitched by 90°: X-Y-Z fixed angles are degenerate there.
    table = manip.DHTable(
        links=(manip.DHLink("revolute"),),
        name="pitched",
        tool=manip.description.dh.tool_from_xyz_rpy([0.1, 0, 0], [0, math.pi / 2, 0]),
    )
    pitched = manip.load(table)
    with pytest.raises(RepresentationSingular, match="pitch = 90"):
        analytic_jacobian(pitched, [0.3])
    A = analytic_jacobian(pitched, [0.3], representation="quaternion")
    assert A.J.shape == (7, 1) and np.all(np.isfinite(A.J))


def test_joint_torques_equal_inward_force_propagation():
    rng = np.random.default_rng(5)
    for name in catalog.ARMS:
        robot = manip.load(name)
        q = _configs(robot, 1, seed=6)[0]
        F = rng.normal(size=6)
        tau = joint_torques(robot, q, F)
        ref = propagate_forces(robot.dh, q, F[:3], F[3:], frame="base").tau
        np.testing.assert_allclose(tau, ref, atol=1e-12)
        tau_local = joint_torques(robot, q, F, expressed_in="local")
        ref_local = propagate_forces(robot.dh, q, F[:3], F[3:], frame="tool").tau
        np.testing.assert_allclose(tau_local, ref_local, atol=1e-12)


def test_statics_of_the_stretched_two_link_arm():
    robot = manip.load("planar2r")
    l1, l2 = catalog.PLANAR2R_L1, catalog.PLANAR2R_L2
    tau = joint_torques(robot, [0, 0], [0, 10.0, 0, 0, 0, 0])
    np.testing.assert_allclose(tau, [10 * (l1 + l2), 10 * l2], atol=1e-12)
    # a radial force costs no torque there: unbounded along X0, bounded along Y0
    assert max_tip_force(robot, [0, 0], [1, 0, 0], [5.0, 2.0]) == math.inf
    assert max_tip_force(robot, [0, 0], [0, 1, 0], [5.0, 2.0]) == pytest.approx(
        min(5 / 0.7, 2 / 0.3)
    )


def test_wrench_from_torques_inverts_joint_torques_where_defined():
    robot = manip.load("planar2r")
    q = [0.4, 1.1]
    F = wrench_from_torques(robot, q, [1.0, -0.5], task="planar-position")
    tau = joint_torques(robot, q, [F[0], F[1], 0, 0, 0, 0])
    np.testing.assert_allclose(tau, [1.0, -0.5], atol=1e-12)
    puma = manip.load("puma560")
    q = puma.configuration("qn")
    q[4] = 0.7
    wrench = np.array([5.0, -3.0, 2.0, 0.4, 0.1, -0.2])
    tau = joint_torques(puma, q, wrench)
    np.testing.assert_allclose(wrench_from_torques(puma, q, tau), wrench, atol=1e-9)
    with pytest.raises(InvalidInput, match="singular here"):
        wrench_from_torques(robot, [0.0, 0.0], [1.0, 1.0], task="planar-position")
    with pytest.raises(InvalidInput, match="needs to be square"):
        wrench_from_torques(manip.load("erd:panda"), np.zeros(7), np.zeros(7))


def test_bad_input():
    robot = manip.load("puma560")
    with pytest.raises(InvalidInput, match="unknown Jacobian frame 'world'"):
        jacobian(robot, np.zeros(6), expressed_in="world")
    with pytest.raises(InvalidInput, match="6 joint values"):
        jacobian(robot, np.zeros(3))
    with pytest.raises(InvalidInput, match="finite"):
        jacobian(robot, [np.nan] * 6)
    with pytest.raises(FrameNotFound):
        jacobian(robot, np.zeros(6), "wrist")
    with pytest.raises(InvalidInput, match="6 values"):
        joint_torques(robot, np.zeros(6), [1, 2, 3])
    with pytest.raises(InvalidInput, match="J must be 6"):
        change_frame(np.zeros((3, 2)), np.eye(3))
    with pytest.raises(InvalidInput, match="unknown representation"):
        analytic_jacobian(robot, np.zeros(6), representation="euler")
