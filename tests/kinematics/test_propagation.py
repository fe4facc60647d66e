"""Craig's outward velocity / inward force propagation (REFERENCE chapter 5) against the two-link
example, finite differences of the reference D-H product and Pinocchio's frame Jacobians."""

from __future__ import annotations

import functools
import math

import numpy as np
import pinocchio as pin
import pytest

import manip
from manip.description import catalog
from manip.description.dh import DHLink, DHTable, tool_from_xyz_rpy
from manip.errors import InvalidInput
from manip.kinematics.propagation import (
    JointLoads,
    jacobian_by_propagation,
    link_velocities,
    propagate_forces,
    tool_twist,
)
from manip.model.load import from_dh
from manip.spatial import unskew

L1, L2 = catalog.PLANAR2R_L1, catalog.PLANAR2R_L2
ARM_CASES = [(name, conv) for name in catalog.ARMS for conv in ("modified", "standard")]
SAMPLES = 5  # random configurations per arm and convention


@functools.cache
def _robot(name: str) -> manip.Robot:
    return manip.load(name)


@functools.cache
def _modified_robot(name: str, convention: str) -> manip.Robot:
    """A model of the modified table that the propagation reports link frames in."""
    table = _robot(name).dh.to_convention(convention).to_convention("modified")
    return from_dh(table)


def _samples(robot: manip.Robot, seed: int) -> list[tuple[np.ndarray, np.ndarray]]:
    rng = np.random.default_rng(seed)
    lo = np.maximum(robot.lower, -math.pi)
    hi = np.minimum(robot.upper, math.pi)
    return [(rng.uniform(lo, hi), rng.normal(size=robot.nv)) for _ in range(SAMPLES)]


def _seed(name: str, convention: str) -> int:
    return 1000 * list(catalog.ARMS).index(name) + (convention == "standard")


# ---------------------------------------------------------------------- the two-link example
TWO_LINK_CASES = [
    ((0.0, 0.0), (1.0, 0.0)),
    ((0.3, 1.1), (0.7, -1.9)),
    ((-2.4, 2.9), (-1.3, 0.4)),
    ((math.pi / 2, -math.pi / 3), (2.0, 3.0)),
    ((3.0, -0.2), (0.0, -1.0)),
]


@pytest.mark.parametrize(("q", "qd"), TWO_LINK_CASES)
def test_two_link_example_velocity_of_frame_3(q, qd):
    table = manip.load("planar2r").dh
    (_, t2), (t1d, t2d) = q, qd
    frames = link_velocities(table, q, qd)
    assert [f.frame for f in frames] == ["0", "1", "2", "T"]  # {T} is the example's frame {3}
    expected_v3 = [L1 * math.sin(t2) * t1d, L1 * math.cos(t2) * t1d + L2 * (t1d + t2d), 0.0]
    np.testing.assert_allclose(frames[3].v, expected_v3, rtol=0, atol=1e-14)
    np.testing.assert_allclose(frames[3].omega, [0.0, 0.0, t1d + t2d], rtol=0, atol=1e-14)
    # Intermediate frames: {1} turns with θ̇1 and does not translate; {2}'s origin moves l1 θ̇1.
    np.testing.assert_allclose(frames[1].omega, [0, 0, t1d], rtol=0, atol=1e-14)
    np.testing.assert_allclose(frames[1].v, [0, 0, 0], rtol=0, atol=1e-14)
    np.testing.assert_allclose(
        frames[2].v, [L1 * math.sin(t2) * t1d, L1 * math.cos(t2) * t1d, 0], rtol=0, atol=1e-14
    )
    v, omega = tool_twist(table, q, qd)
    np.testing.assert_array_equal(v, frames[3].v)
    np.testing.assert_array_equal(omega, frames[3].omega)


@pytest.mark.parametrize(("q", "qd"), TWO_LINK_CASES)
def test_two_link_example_jacobians(q, qd):
    table = manip.load("planar2r").dh
    t1, t2 = q
    s1, c1, s2, c2 = math.sin(t1), math.cos(t1), math.sin(t2), math.cos(t2)
    s12, c12 = math.sin(t1 + t2), math.cos(t1 + t2)
    J3 = jacobian_by_propagation(table, q, "tool")
    J0 = jacobian_by_propagation(table, q, expressed_in="base")
    assert J3.shape == J0.shape == (6, 2)
    np.testing.assert_allclose(J3[:2], [[L1 * s2, 0], [L1 * c2 + L2, L2]], rtol=0, atol=1e-14)
    np.testing.assert_allclose(
        J0[:2],
        [[-L1 * s1 - L2 * s12, -L2 * s12], [L1 * c1 + L2 * c12, L2 * c12]],
        rtol=0,
        atol=1e-14,
    )
    # A planar arm: no v_z, no ω_x, ω_y; ω_z = θ̇1 + θ̇2 in either frame (Z3 ∥ Z0).
    for J in (J3, J0):
        np.testing.assert_allclose(J[2:], [[0, 0], [0, 0], [0, 0], [1, 1]], rtol=0, atol=1e-14)
    # det J = l1 l2 s2 (REFERENCE: singular at θ2 = 0, 180°).
    assert np.linalg.det(J3[:2]) == pytest.approx(L1 * L2 * s2, abs=1e-14)
    v0, _ = tool_twist(table, q, qd, frame="base")
    np.testing.assert_allclose(v0, J0[:3] @ qd, rtol=0, atol=1e-14)


# ---------------------------------------------------------------------- every built-in arm
@pytest.mark.parametrize(("name", "convention"), ARM_CASES)
def test_tool_twist_and_jacobian_equal_pinocchio(name, convention):
    robot = _robot(name)
    table = robot.dh.to_convention(convention)
    model, data, fid = robot.model, robot.model.createData(), robot.frame_id()
    assert robot.nq == robot.nv == table.dof  # the model's q is the table's joint variables
    for q, qd in _samples(robot, _seed(name, convention)):
        J_local = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL)
        J_world = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
        v, omega = tool_twist(table, q, qd, frame="tool")
        np.testing.assert_allclose(np.r_[v, omega], J_local @ qd, rtol=0, atol=1e-12)
        v, omega = tool_twist(table, q, qd, frame="base")
        np.testing.assert_allclose(np.r_[v, omega], J_world @ qd, rtol=0, atol=1e-12)
        np.testing.assert_allclose(jacobian_by_propagation(table, q), J_local, rtol=0, atol=1e-12)
        np.testing.assert_allclose(
            jacobian_by_propagation(table, q, "base"), J_world, rtol=0, atol=1e-12
        )


@pytest.mark.parametrize(("name", "convention"), ARM_CASES)
def test_link_velocities_equal_pinocchio_at_every_dh_frame(name, convention):
    """Frames {0} … {N} are those of the modified table (the table itself, or its conversion)."""
    table = _robot(name).dh.to_convention(convention)
    reference = _modified_robot(name, convention)
    model, data = reference.model, reference.model.createData()
    for q, qd in _samples(_robot(name), _seed(name, convention) + 7):
        frames = link_velocities(table, q, qd)
        assert len(frames) == table.dof + 2
        for i, frame in enumerate(frames[:-1]):
            assert frame.frame == str(i)
            fid = reference.frame_id(f"dh_frame{i}")
            twist = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL) @ qd
            np.testing.assert_allclose(np.r_[frame.v, frame.omega], twist, rtol=0, atol=1e-12)
        twist = pin.computeFrameJacobian(model, data, q, reference.frame_id(), pin.LOCAL) @ qd
        np.testing.assert_allclose(np.r_[frames[-1].v, frames[-1].omega], twist, rtol=0, atol=1e-12)
        if convention == "standard":  # reported in the converted table's frames, exactly
            converted = link_velocities(table.to_convention("modified"), q, qd)
            for ours, theirs in zip(frames, converted):
                np.testing.assert_array_equal(ours.v, theirs.v)
                np.testing.assert_array_equal(ours.omega, theirs.omega)


def _skewed_table(convention: str) -> DHTable:
    """An arm with rotated base and tool transforms (the catalog's tool rotations are all
    involutions, R = R^T, which would hide a transposed rotation) and a prismatic joint."""
    rows = [
        DHLink("revolute", alpha=0.3, a=0.1, d=0.2, theta=0.4),
        DHLink("prismatic", alpha=-1.1, a=0.25, d=0.1, theta=-0.7, lower=0.0, upper=0.5),
        DHLink("revolute", alpha=0.8, a=-0.15, d=0.05, theta=1.2),
        DHLink("revolute", alpha=-0.5, a=0.2, d=-0.1, theta=0.0),
    ]
    return DHTable(
        links=tuple(rows),
        convention=convention,
        name=f"skewed_{convention}",
        base=tool_from_xyz_rpy([0.1, -0.2, 0.3], [0.2, -0.4, 0.9]),
        tool=tool_from_xyz_rpy([0.05, 0.02, 0.12], [-0.6, 0.3, 1.4]),
    )


@pytest.mark.parametrize("convention", ["modified", "standard"])
def test_rotated_base_and_tool_equal_pinocchio(convention):
    table = _skewed_table(convention)
    robot = from_dh(table)
    model, data, fid = robot.model, robot.model.createData(), robot.frame_id()
    rng = np.random.default_rng(5)
    for q, qd in _samples(robot, 3):
        J_local = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL)
        J_world = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(
            np.r_[tool_twist(table, q, qd)], J_local @ qd, rtol=0, atol=1e-12
        )
        np.testing.assert_allclose(
            np.r_[tool_twist(table, q, qd, "base")], J_world @ qd, rtol=0, atol=1e-12
        )
        F = rng.normal(size=6)
        np.testing.assert_allclose(
            propagate_forces(table, q, F[:3], F[3:]).tau, J_local.T @ F, rtol=0, atol=1e-12
        )
        np.testing.assert_allclose(
            propagate_forces(table, q, F[:3], F[3:], "base").tau, J_world.T @ F, rtol=0, atol=1e-12
        )


@pytest.mark.parametrize("name", list(catalog.ARMS))
def test_tool_twist_equals_finite_differences_of_the_dh_product(name):
    """Independent of Pinocchio: d/dt of the reference FK ``table.fk`` along q̇."""
    table = _robot(name).dh
    h = 1e-6
    for q, qd in _samples(_robot(name), 77):
        T_plus, T_minus, T = table.fk(q + h * qd), table.fk(q - h * qd), table.fk(q)
        v_fd = (T_plus[:3, 3] - T_minus[:3, 3]) / (2 * h)
        omega_fd = unskew((T_plus[:3, :3] - T_minus[:3, :3]) / (2 * h) @ T[:3, :3].T, tol=1e-6)
        v, omega = tool_twist(table, q, qd, frame="base")
        np.testing.assert_allclose(v, v_fd, rtol=0, atol=1e-8)
        np.testing.assert_allclose(omega, omega_fd, rtol=0, atol=1e-8)


@pytest.mark.parametrize(("name", "convention"), ARM_CASES)
def test_joint_torques_equal_J_transpose_F(name, convention):
    robot = _robot(name)
    table = robot.dh.to_convention(convention)
    model, data, fid = robot.model, robot.model.createData(), robot.frame_id()
    rng = np.random.default_rng(_seed(name, convention) + 13)
    for q, qd in _samples(robot, _seed(name, convention) + 11):
        F = rng.normal(scale=10.0, size=6)  # (f [N], n [N·m])
        J_local = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL)
        J_world = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
        for frame, J in (("tool", J_local), ("base", J_world)):
            loads = propagate_forces(table, q, F[:3], F[3:], frame=frame)
            np.testing.assert_allclose(loads.tau, J.T @ F, rtol=0, atol=1e-12)
            # The two recursions are dual: τ = J^T F with our own J, and power balances.
            J_ours = jacobian_by_propagation(table, q, frame)
            np.testing.assert_allclose(loads.tau, J_ours.T @ F, rtol=0, atol=1e-12)
            assert loads.tau @ qd == pytest.approx(F @ (J_ours @ qd), abs=1e-11)
        assert loads.forces.shape == loads.moments.shape == (table.dof, 3)
        assert loads.joint_types == tuple(link.joint for link in table.links)


# ---------------------------------------------------------------------- statics sanity
def test_planar2r_stretched_tip_force_along_y0():
    table = manip.load("planar2r").dh
    f = 5.0
    for frame in ("base", "tool"):  # at q = 0 the tool axes are the base axes
        loads = propagate_forces(table, [0.0, 0.0], [0.0, f, 0.0], [0.0, 0.0, 0.0], frame=frame)
        assert isinstance(loads, JointLoads)
        np.testing.assert_allclose(loads.tau, [(L1 + L2) * f, L2 * f], rtol=0, atol=1e-14)
        # Each link carries the tip force; the moment about joint i is its lever arm times f.
        np.testing.assert_allclose(loads.forces, [[0, f, 0], [0, f, 0]], rtol=0, atol=1e-14)
        np.testing.assert_allclose(
            loads.moments, [[0, 0, (L1 + L2) * f], [0, 0, L2 * f]], rtol=0, atol=1e-14
        )


def test_planar2r_force_through_joint_2_loads_only_joint_1():
    """At q = (0, 90°) the tip is at (l1, l2): a force along Y0 passes through joint 2's axis."""
    table = manip.load("planar2r").dh
    loads = propagate_forces(table, [0.0, math.pi / 2], [0.0, 2.0, 0.0], [0.0, 0.0, 0.0], "base")
    np.testing.assert_allclose(loads.tau, [L1 * 2.0, 0.0], rtol=0, atol=1e-14)


def test_scara_prismatic_and_moment_signs():
    """The SCARA's quill axis Z3 points down, its wrist axis Z4 too (α2 = 180°)."""
    table = manip.load("scara").dh
    q = [0.3, 0.5, 0.1, 0.2]
    # Pushing down with 2 N is carried by the prismatic joint alone, as +2 N along Z3.
    loads = propagate_forces(table, q, [0.0, 0.0, -2.0], [0.0, 0.0, 0.0], frame="base")
    np.testing.assert_allclose(loads.tau, [0.0, 0.0, 2.0, 0.0], rtol=0, atol=1e-14)
    # A moment about +Z0: the same torque at joints 1, 2 (axes up) and the opposite at joint 4.
    loads = propagate_forces(table, q, [0.0, 0.0, 0.0], [0.0, 0.0, 1.5], frame="base")
    np.testing.assert_allclose(loads.tau, [1.5, 1.5, 0.0, -1.5], rtol=0, atol=1e-14)


def test_rpr_prismatic_velocity_adds_along_its_axis():
    table = manip.load("rpr").dh
    frames = link_velocities(table, [0.0, 0.4, 0.0], [0.0, 0.25, 0.0])
    np.testing.assert_allclose(frames[2].v, [0, 0, 0.25], rtol=0, atol=1e-15)
    np.testing.assert_allclose(frames[2].omega, [0, 0, 0], rtol=0, atol=1e-15)
    J = jacobian_by_propagation(table, [0.1, 0.4, -0.3])
    np.testing.assert_allclose(J[3:, 1], [0, 0, 0], rtol=0, atol=1e-15)  # prismatic: no ω


# ---------------------------------------------------------------------- input errors
def test_wrong_lengths_and_non_finite_values_raise():
    table = manip.load("planar2r").dh
    with pytest.raises(InvalidInput, match=r"q: expected 2 values \(one per joint of planar2r\)"):
        link_velocities(table, [0.0, 0.0, 0.0], [0.0, 0.0])
    with pytest.raises(InvalidInput, match="qd: expected 2 values"):
        tool_twist(table, [0.0, 0.0], [1.0])
    with pytest.raises(InvalidInput, match="q: expected 2 values"):
        jacobian_by_propagation(table, [[0.0, 0.0]])
    with pytest.raises(InvalidInput, match="q: must be finite"):
        jacobian_by_propagation(table, [np.nan, 0.0])
    with pytest.raises(InvalidInput, match="qd: must be finite"):
        link_velocities(table, [0.0, 0.0], [0.0, np.inf])
    with pytest.raises(InvalidInput, match="q: expected 2 numbers"):
        link_velocities(table, ["a", "b"], [0.0, 0.0])
    with pytest.raises(InvalidInput, match="force_tip: expected 3 values"):
        propagate_forces(table, [0.0, 0.0], [1.0, 2.0], [0.0, 0.0, 0.0])
    with pytest.raises(InvalidInput, match="moment_tip: must be finite"):
        propagate_forces(table, [0.0, 0.0], [1.0, 2.0, 3.0], [0.0, np.nan, 0.0])
    with pytest.raises(InvalidInput, match="q: must be finite"):
        propagate_forces(table, [0.0, np.nan], [1.0, 2.0, 3.0], [0.0, 0.0, 0.0])


def test_unknown_frames_and_wrong_table_type_raise():
    robot = manip.load("planar2r")
    with pytest.raises(InvalidInput, match=r"frame: unknown frame 'world' \(valid: tool, base\)"):
        tool_twist(robot.dh, [0.0, 0.0], [0.0, 0.0], frame="world")
    with pytest.raises(InvalidInput, match="expressed_in: unknown frame 'local'"):
        jacobian_by_propagation(robot.dh, [0.0, 0.0], expressed_in="local")
    with pytest.raises(InvalidInput, match="frame: unknown frame"):
        propagate_forces(robot.dh, [0.0, 0.0], [0, 0, 0], [0, 0, 0], frame="B")
    with pytest.raises(InvalidInput, match=r"expected a DHTable \(for a Robot pass robot.dh\)"):
        link_velocities(robot, [0.0, 0.0], [0.0, 0.0])
