"""manip.dynamics.static: gravity and payload torques against the planar 2R arm's closed forms."""

from __future__ import annotations

import numpy as np
import pytest

import manip.dynamics as dyn
from manip.description.catalog import PLANAR2R_L1, PLANAR2R_L2
from manip.model.robot import Robot

from .helpers import G, random_values


def planar2r_parameters(robot: Robot):
    """Masses and centres of mass (x, y in each link frame) of the planar 2R arm's bodies."""
    model = robot.model
    return [(model.inertias[j].mass, model.inertias[j].lever[:2]) for j in (1, 2)]


def planar2r_gravity(robot: Robot, theta: np.ndarray, g: float) -> np.ndarray:
    """Closed form with gravity −g along Y0 (in the arm's plane): V = Σ m_i g y_ci."""
    (m1, (cx1, cy1)), (m2, (cx2, cy2)) = planar2r_parameters(robot)
    l1 = PLANAR2R_L1
    t1, t2 = theta[:, 0], theta[:, 1]
    c1, s1, c12, s12 = np.cos(t1), np.sin(t1), np.cos(t1 + t2), np.sin(t1 + t2)
    tau2 = m2 * g * (cx2 * c12 - cy2 * s12)
    tau1 = m1 * g * (cx1 * c1 - cy1 * s1) + m2 * g * l1 * c1 + tau2
    return np.column_stack([tau1, tau2])


def test_planar2r_gravity_torque_is_the_closed_form(robots):
    robot = robots["planar2r"]
    theta = random_values(robot, 50, seed=5)
    down_y = [0.0, -G, 0.0]
    got = dyn.gravity_torques(robot, theta, gravity=down_y)
    np.testing.assert_allclose(got, planar2r_gravity(robot, theta, G), rtol=0, atol=1e-12)
    # Joint axes vertical: the model's own gravity (−Z) loads nothing.
    assert np.abs(dyn.gravity_torques(robot, theta)).max() < 1e-12
    # Stretched horizontally (θ = 0): τ1 = (m1 lc1 + m2 l1 + m2 lc2) g for COMs on the links.
    (m1, c1), (m2, c2) = planar2r_parameters(robot)
    assert abs(c1[1]) < 1e-12 and abs(c2[1]) < 1e-12
    tau = dyn.gravity_torques(robot, [0.0, 0.0], gravity=down_y)
    assert tau[0] == pytest.approx((m1 * c1[0] + m2 * PLANAR2R_L1 + m2 * c2[0]) * G, rel=1e-12)


def test_point_payload_on_planar2r_adds_m_g_times_the_lever(robots):
    robot = robots["planar2r"]
    theta = random_values(robot, 50, seed=6)
    mass, down_y = 2.5, [0.0, -G, 0.0]
    payload = dyn.Payload(mass)
    l1, l2 = PLANAR2R_L1, PLANAR2R_L2
    c1, c12 = np.cos(theta[:, 0]), np.cos(theta.sum(axis=1))
    expected = np.column_stack([mass * G * (l1 * c1 + l2 * c12), mass * G * l2 * c12])
    got = dyn.payload_torques(robot, theta, payload, gravity=down_y)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12)
    with_load = dyn.gravity_torques(robot, theta, payload=payload, gravity=down_y)
    np.testing.assert_allclose(with_load, planar2r_gravity(robot, theta, G) + expected, atol=1e-12)
    # Dynamically: a point mass at the tip adds m (J_tipᵀ J_tip) q̈ + … ; check one term: at
    # θ2 = 0 from rest, τ1 gains m (l1 + l2)² q̈1 for q̈ = (q̈1, 0), gravity off.
    tau0 = dyn.inverse_dynamics(robot, [0.3, 0.0], [0, 0], [1.7, 0.0], gravity=False)
    tau1 = dyn.inverse_dynamics(
        robot, [0.3, 0.0], [0, 0], [1.7, 0.0], payload=payload, gravity=False
    )
    assert tau1[0] - tau0[0] == pytest.approx(mass * (l1 + l2) ** 2 * 1.7, rel=1e-12)
