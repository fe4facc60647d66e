"""manip.dynamics.profiles: torque profiles along trajectories, their limits and bad input."""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pinocchio as pin
import pytest
from refusals import refused

import manip.dynamics as dyn
from manip.errors import InvalidInput
from manip.safety import resource_limits

from .helpers import Sine, puma_sine


def test_torque_profile_on_a_simple_trajectory(robots):
    robot = robots["ur5"]  # limits 150 N·m (joints 1–3) and 28 N·m (4–6)
    traj = Sine(
        robot.configuration("ready"), [0.4, 0.3, 0.5, 0.6, 0.6, 0.6], [2, 2, 3, 3, 4, 4], 1.5
    )
    profile = dyn.torque_profile(robot, traj, dt=0.01)
    assert profile.t[0] == 0.0 and profile.t[-1] == pytest.approx(1.5) and profile.t.size == 151
    s = traj.sample(profile.t)
    np.testing.assert_allclose(profile.tau, dyn.inverse_dynamics(robot, s.q, s.qd, s.qdd))
    data = robot.model.createData()
    k = 37
    np.testing.assert_allclose(
        profile.tau[k], pin.rnea(robot.model, data, s.q[k], s.qd[k], s.qdd[k])
    )
    np.testing.assert_allclose(profile.peak, np.abs(profile.tau).max(axis=0))
    np.testing.assert_allclose(profile.rms, np.sqrt((profile.tau**2).mean(axis=0)))
    np.testing.assert_allclose(profile.effort_limit, [150, 150, 150, 28, 28, 28])
    np.testing.assert_allclose(profile.ratio, profile.peak / profile.effort_limit)
    assert profile.within_limits == bool(np.all(profile.ratio <= 1.0))
    assert profile.joint_names == tuple(robot.joint_names)
    d = json.loads(json.dumps(profile.to_dict(), allow_nan=False))
    assert d["samples"] == 151 and len(d["tau"]) == 151 and d["worst_joint"] == profile.worst_joint
    # Six times faster: 36 times the inertial torques, joint 2 over its 150 N·m.
    fast = dyn.torque_profile(robot, Sine(traj.q0, traj.amplitude, 6 * traj.omega, 0.3))
    assert not fast.within_limits and fast.worst_joint == 1 and fast.ratio[1] > 1.0
    # Default sampling, explicit times, a payload.
    assert dyn.torque_profile(robot, traj).t.size == dyn.DEFAULT_SAMPLES
    loaded = dyn.torque_profile(robot, traj, times=[0.0, 0.5], payload=dyn.Payload(3.0))
    assert loaded.t.tolist() == [0.0, 0.5] and loaded.payload.mass == 3.0
    assert np.all(np.abs(loaded.tau[:, 1]) > np.abs(profile.tau[[0, 50], 1]))


def test_torque_profile_without_limits_and_bad_trajectories(robots):
    robot = robots["puma560"]  # no effort limits in its table
    profile = dyn.torque_profile(robot, puma_sine(robot), dt=0.05)
    assert np.all(np.isinf(profile.effort_limit)) and profile.within_limits
    assert np.all(profile.ratio == 0.0) and profile.worst_joint == int(np.argmax(profile.peak))
    assert profile.to_dict(include_samples=False)["effort_limit"] == [None] * 6
    with pytest.raises(InvalidInput, match="has no .sample"):
        dyn.torque_profile(robot, SimpleNamespace(duration=1.0, dof=6))
    with pytest.raises(InvalidInput, match="the trajectory has 2 joints, puma560 has 6"):
        dyn.torque_profile(robot, Sine([0, 0], [1, 1], [1, 1], 1.0))
    with pytest.raises(InvalidInput, match="give times or dt, not both"):
        dyn.torque_profile(robot, puma_sine(robot), times=[0.0], dt=0.1)
    with pytest.raises(InvalidInput, match="dt must be a positive time step"):
        dyn.torque_profile(robot, puma_sine(robot), dt=0.0)


def test_dense_torque_profiles_are_refused(robots):
    robot = robots["puma560"]
    refused(lambda: dyn.torque_profile(robot, puma_sine(robot), dt=1e-12), "torque profile")
    refused(lambda: dyn.torque_profile(robot, puma_sine(robot), dt=5e-324), "torque profile")
    with resource_limits(memory="1M"):
        refused(lambda: dyn.torque_profile(robot, puma_sine(robot), times=np.linspace(0, 1, 10**5)),
                "torque profile of 100,000 samples would need")
