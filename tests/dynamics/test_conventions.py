"""manip.dynamics.conventions: joint values or configurations (continuous joints, a planar base),
and every function's bad arguments refused as InvalidInput."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import manip.dynamics as dyn
import manip.symbolic as sym
from manip.errors import InvalidInput, ResourceLimitExceeded
from manip.model.robot import Robot

from .helpers import puma_sine, random_values


def test_continuous_joints_take_joint_values_or_configurations(continuous_arm):
    robot = continuous_arm
    assert (robot.nq, robot.nv) == (5, 3)
    values = random_values(robot, 20, seed=3)
    Q = dyn.configurations(robot, values)
    assert Q.shape == (20, 5)
    np.testing.assert_allclose(Q[4], robot.q_from_joint_values(values[4]), atol=1e-15)
    rng = np.random.default_rng(4)
    V, A = rng.normal(size=values.shape), rng.normal(size=values.shape)
    tau = dyn.inverse_dynamics(robot, values, V, A)
    np.testing.assert_allclose(dyn.inverse_dynamics(robot, Q, V, A), tau, atol=1e-13)
    np.testing.assert_allclose(dyn.forward_dynamics(robot, values, V, tau), A, atol=1e-9)
    sm = sym.mirror(robot)
    np.testing.assert_allclose(sm.rnea(Q[0], V[0], A[0]), tau[0], atol=1e-10)
    np.testing.assert_allclose(dyn.effort_limits(robot), [30, 40, 30])


def test_planar_base_needs_configurations(robots):
    base = pin.Model()
    joint = base.addJoint(0, pin.JointModelPlanar(), pin.SE3.Identity(), "base")
    base.appendBodyToJoint(joint, pin.Inertia.Random(), pin.SE3.Identity())
    base.addBodyFrame("mobile_base", joint, pin.SE3.Identity(), 0)
    arm = robots["planar2r"].model
    model = pin.appendModel(base, arm, base.getFrameId("mobile_base"), pin.SE3.Identity())
    robot = Robot("mobile2r", model, pin.GeometryModel(), pin.GeometryModel(), "tool")
    q = pin.randomConfiguration(model, -np.ones(model.nq), np.ones(model.nq))
    v, a = np.ones(model.nv), np.ones(model.nv)
    np.testing.assert_allclose(
        dyn.inverse_dynamics(robot, q, v, a), pin.rnea(model, model.createData(), q, v, a)
    )
    with pytest.raises(InvalidInput, match="joint base \\(Planar\\) has no one-value-per-DOF"):
        dyn.inverse_dynamics(robot, np.zeros(model.nv), v, a)
    with pytest.raises(InvalidInput, match="simulate integrates joint values"):
        dyn.simulate(robot, np.zeros(5), np.zeros(5), np.zeros(5), [0.0, 1.0])


def test_input_errors(robots):
    robot = robots["puma560"]
    q = robot.configuration("qn")
    with pytest.raises(InvalidInput, match="q: expected 6 values per sample"):
        dyn.inverse_dynamics(robot, np.zeros(5), q, q)
    with pytest.raises(InvalidInput, match=r"qd: expected shape \(6,\) or \(3, 6\)"):
        dyn.inverse_dynamics(robot, np.zeros((3, 6)), np.zeros((2, 6)), q)
    with pytest.raises(InvalidInput, match="qdd: must be finite"):
        dyn.inverse_dynamics(robot, q, q, np.full(6, np.nan))
    with pytest.raises(InvalidInput, match="gravity"):
        dyn.gravity_torques(robot, q, gravity=[0, 9.81])
    with pytest.raises(InvalidInput, match="payload must be a Payload"):
        dyn.payload_torques(robot, q, 2.0)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda r: dyn.gravity_map(r, 1, 2, resolution=2.5), "resolution must be at least 2"),
        (lambda r: dyn.gravity_map(r, 1, 2, resolution=(5,)), "one integer or two"),
        (lambda r: dyn.gravity_map(r, 1.5, 2), "joints must be DOF indices"),
        (lambda r: dyn.gravity_map(r, 1, 2, ranges=((0.0, 1.0), 3)), "range of joint 3"),
        (lambda r: dyn.gravity_map(r, 1, 2, ranges=5), "ranges .* must be a pair"),
        (lambda r: dyn.gravity_distribution(r, 2.5), "samples must be an integer"),
        (lambda r: dyn.gravity_distribution(r, 10, seed=-2), "seed must be at least 0"),
        (lambda r: dyn.inverse_dynamics(r, np.zeros(6) + 1j, np.zeros(6), np.zeros(6)), "real"),
        (lambda r: dyn.gravity_torques(r, [["a"] * 6]), "q: expected real numbers"),
        (lambda r: dyn.torque_profile(r, puma_sine(r), dt="fast"), "dt must be a positive"),
        (lambda r: dyn.simulate(r, np.zeros(6), np.zeros(6), np.zeros(6), [0, 1], method=["rk4"]),
         "unknown integration method"),
        (lambda r: dyn.simulate(r, np.zeros(6), np.zeros(6), np.zeros(6), [0, 1], rtol=0.0),
         "rtol must be > 0"),
        (lambda r: dyn.Payload(mass=1j), "payload mass must be finite"),
    ],
)
def test_bad_arguments_are_invalid_input(robots, call, message):
    with pytest.raises(InvalidInput, match=message) as info:
        call(robots["puma560"])
    assert not isinstance(info.value, ResourceLimitExceeded)
