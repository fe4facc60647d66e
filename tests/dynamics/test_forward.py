"""manip.dynamics.forward: simulation reproducing a trajectory from its torques, continuous joints,
constant torques, bad input and simulations too long to run."""

from __future__ import annotations

import json

import numpy as np
import pytest
from refusals import refused

import manip.dynamics as dyn
from manip.errors import InvalidInput
from manip.safety import resource_limits

from .helpers import puma_sine


def test_simulate_reproduces_a_trajectory_from_its_torques(robots):
    robot = robots["puma560"]
    traj = puma_sine(robot)
    profile = dyn.torque_profile(robot, traj, dt=0.001)  # 2 s at 1 ms
    ref = traj.sample(profile.t)
    sim = dyn.simulate(robot, ref.q[0], ref.qd[0], profile, profile.t)
    assert sim.method == "rk4" and sim.evaluations == 4 * (profile.t.size - 1)
    assert np.abs(sim.q - ref.q).max() < 1e-8  # measured 2.1e-10 rad
    assert np.abs(sim.qd - ref.qd).max() < 1e-7  # measured 1.1e-9 rad/s
    np.testing.assert_allclose(sim.tau, profile.tau, atol=1e-9)
    adaptive = dyn.simulate(
        robot, ref.q[0], ref.qd[0], (profile.t, profile.tau), profile.t, method="DOP853"
    )
    assert np.abs(adaptive.q - ref.q).max() < 1e-8  # measured 3.5e-10 rad
    # Feedback form: τ(t, q, q̇) = the exact inverse dynamics of the trajectory at t.
    coarse = profile.t[::20]

    def exact(t, q, qd):
        s = traj.sample(t)
        return dyn.inverse_dynamics(robot, s.q[0], s.qd[0], s.qdd[0])

    sim = dyn.simulate(robot, ref.q[0], ref.qd[0], exact, coarse, substeps=20)
    assert np.abs(sim.q - ref.q[::20]).max() < 1e-8
    json.dumps(sim.to_dict(), allow_nan=False)


def test_simulate_with_continuous_joints_and_constant_torque(continuous_arm):
    robot = continuous_arm
    t = np.linspace(0.0, 0.5, 51)
    q0, qd0 = np.array([3.0, 0.2, -3.1]), np.zeros(3)  # near ±π: angles, not pairs
    hold = dyn.gravity_torques(robot, q0)
    sim = dyn.simulate(robot, q0, qd0, hold, t)
    assert np.abs(sim.q - q0).max() < 1e-12 and np.abs(sim.qd).max() < 1e-12
    fall = dyn.simulate(robot, q0, qd0, np.zeros(3), t, method="RK45")
    assert np.abs(fall.q[-1] - q0).max() > 1e-3


def test_simulate_input_errors(robots):
    robot = robots["planar2r"]
    z = np.zeros(2)
    with pytest.raises(InvalidInput, match="unknown integration method 'euler'"):
        dyn.simulate(robot, z, z, z, [0, 1], method="euler")
    with pytest.raises(InvalidInput, match="strictly increasing"):
        dyn.simulate(robot, z, z, z, [0, 0])
    with pytest.raises(InvalidInput, match="must return 2 finite values"):
        dyn.simulate(robot, z, z, lambda t, q, qd: [1.0], [0, 1])
    with pytest.raises(InvalidInput, match="outside the sampled torques"):
        dyn.simulate(robot, z, z, ([0.0, 0.5], np.zeros((2, 2))), [0.0, 1.0])
    with pytest.raises(InvalidInput, match="substeps must be a positive integer"):
        dyn.simulate(robot, z, z, z, [0, 1], substeps=0)


def test_long_simulations_are_refused(robots):
    robot = robots["puma560"]
    z = np.zeros(6)
    refused(lambda: dyn.simulate(robot, z, z, z, [0.0, 1.0], substeps=10**9), "ABA evaluations")
    with resource_limits(memory="64K"):
        refused(lambda: dyn.simulate(robot, z, z, z, np.linspace(0, 1, 10**4)), "simulation")
