"""manip.dynamics.inverse: inverse dynamics against Pinocchio, ABA round trips, broadcasting and
gravity options."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from models import ROBOTS

import manip.dynamics as dyn

from .helpers import G, random_values


@pytest.mark.parametrize("name", ROBOTS)
def test_aba_inverts_rnea(robots, name):
    robot = robots[name]
    rng = np.random.default_rng(1)
    Q = random_values(robot, 200, seed=2)
    V, A = rng.normal(0.0, 1.0, Q.shape), rng.normal(0.0, 5.0, Q.shape)
    tau = dyn.inverse_dynamics(robot, Q, V, A)
    assert tau.shape == Q.shape
    data = robot.model.createData()
    np.testing.assert_allclose(tau[7], pin.rnea(robot.model, data, Q[7], V[7], A[7]), atol=1e-12)
    np.testing.assert_allclose(dyn.forward_dynamics(robot, Q, V, tau), A, rtol=0, atol=1e-9)
    # With a payload and without gravity, too.
    payload = dyn.Payload(1.5, [0.01, -0.02, 0.05], np.diag([2e-3, 3e-3, 1e-3]))
    tau_p = dyn.inverse_dynamics(robot, Q, V, A, payload=payload, gravity=False)
    np.testing.assert_allclose(
        dyn.forward_dynamics(robot, Q, V, tau_p, payload=payload, gravity=False), A, atol=1e-9
    )


def test_single_samples_broadcast_rows_and_gravity_options(robots):
    robot = robots["puma560"]
    q, qd, qdd = robot.configuration("qn"), np.full(6, 0.3), np.full(6, -1.0)
    tau = dyn.inverse_dynamics(robot, q, qd, qdd)
    assert tau.shape == (6,)
    Q = np.stack([q, q + 0.1])
    np.testing.assert_allclose(dyn.inverse_dynamics(robot, Q, qd, qdd)[0], tau, atol=1e-13)
    g = dyn.gravity_torques(robot, q)
    np.testing.assert_allclose(dyn.inverse_dynamics(robot, q, 0 * qd, 0 * qdd), g, atol=1e-12)
    np.testing.assert_allclose(
        dyn.inverse_dynamics(robot, q, qd, qdd, gravity=False), tau - g, atol=1e-12
    )
    # Gravity given as a vector: twice as strong, and along another axis.
    np.testing.assert_allclose(
        dyn.gravity_torques(robot, q, gravity=[0, 0, -2 * G]), 2 * g, atol=1e-12
    )
    assert np.abs(dyn.gravity_torques(robot, q, gravity=[0, 0, 0])).max() == 0.0
    assert robot.model.gravity.linear[2] == pytest.approx(-G)  # never changed
