"""manip.dynamics.parameters: payloads (against their Newton–Euler wrench, on copies of the model
and in the mirror, validated), and the plausibility of the generated arms' inertias."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

import manip.dynamics as dyn
import manip.symbolic as sym
from manip.errors import FrameNotFound, InvalidInput

from .helpers import random_values


def test_payload_equals_its_newton_euler_wrench_at_the_tool(robots):
    # Independent of with_payload's bookkeeping: the payload body's Newton–Euler wrench,
    # f = I a + v ×* I v with a including −g (tool frame), mapped by the tool Jacobianᵀ.
    robot = robots["erd:ur5"]
    payload = dyn.Payload(
        3.0, [0.02, -0.01, 0.08], [[0.01, 1e-3, 0], [1e-3, 0.02, 0], [0, 0, 0.015]]
    )
    model, data = robot.model, robot.model.createData()
    fid = robot.frame_id()
    rng = np.random.default_rng(7)
    for q in random_values(robot, 10, seed=8):
        v, a = rng.normal(size=robot.nv), rng.normal(size=robot.nv)
        extra = dyn.inverse_dynamics(robot, q, v, a, payload=payload) - pin.rnea(
            model, data, q, v, a
        )
        pin.forwardKinematics(model, data, q, v, a)
        pin.updateFramePlacements(model, data)
        vf = pin.getFrameVelocity(model, data, fid, pin.LOCAL)
        af = pin.getFrameAcceleration(model, data, fid, pin.LOCAL)
        R = data.oMf[fid].rotation
        af = pin.Motion(af.linear - R.T @ model.gravity.linear, af.angular)
        Y = payload.spatial_inertia()
        f = Y * af + vf.cross(Y * vf)
        J = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL)
        np.testing.assert_allclose(extra, J.T @ f.vector, rtol=0, atol=1e-10)


def test_with_payload_copies_the_model_and_the_mirror_carries_it(robots):
    robot = robots["panda"]
    before = [robot.model.inertias[j].mass for j in range(robot.model.njoints)]
    payload = dyn.Payload(2.0, [0, 0, 0.05])
    loaded = dyn.with_payload(robot, payload)
    assert loaded is not robot and loaded.model is not robot.model
    assert [robot.model.inertias[j].mass for j in range(robot.model.njoints)] == before
    assert loaded.model.inertias[7].mass == pytest.approx(before[7] + 2.0)
    assert "2 kg payload at 'tool'" in loaded.description
    assert dyn.with_payload(robot, None) is robot
    sm = sym.mirror(loaded)
    q, v, a = robot.configuration("ready"), np.full(7, 0.4), np.full(7, -0.8)
    np.testing.assert_allclose(
        sm.rnea(q, v, a), dyn.inverse_dynamics(robot, q, v, a, payload=payload), atol=1e-10
    )
    # On another frame: a mass on link 4's body frame loads joints 1–4 only (gravity).
    elbow = dyn.Payload(5.0, frame="link4")
    extra = dyn.payload_torques(robot, robot.configuration("ready"), elbow)
    assert np.abs(extra[4:]).max() < 1e-12 and np.abs(extra[:4]).max() > 1.0
    with pytest.raises(FrameNotFound):
        dyn.with_payload(robot, dyn.Payload(1.0, frame="no_such_frame"))
    # The model-level helper.
    model = dyn.add_payload(robot.model, "tool", payload)
    assert model.inertias[7].mass == pytest.approx(loaded.model.inertias[7].mass)


def test_payload_validation():
    assert dyn.Payload(1.0).to_dict() == {
        "mass": 1.0,
        "com": [0.0, 0.0, 0.0],
        "inertia": [[0.0] * 3] * 3,
        "frame": None,
    }
    with pytest.raises(InvalidInput, match="payload mass must be finite and ≥ 0"):
        dyn.Payload(-1.0)
    with pytest.raises(InvalidInput, match="payload com: expected shape"):
        dyn.Payload(1.0, [0, 0])
    with pytest.raises(InvalidInput, match="must be symmetric"):
        dyn.Payload(1.0, inertia=[[1, 0.5, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(InvalidInput, match="triangle inequality"):
        dyn.Payload(1.0, inertia=np.diag([0.1, 0.1, 1.0]))


#: Corke's Robotics Toolbox gravity loads (``p560.gravload``) of the PUMA 560 with Armstrong,
#: Khatib & Burdick's (1986) parameters [N·m]: joints 2 and 3 at ``qn`` and ``qs``.
PUMA_AKB_GRAVITY = {"qn": (31.6399, 6.0351), "qs": (46.0069, 8.7722)}


def test_generated_puma_gravity_torques_are_near_the_published_ones(robots):
    robot = robots["puma560"]
    for pose, (tau2, tau3) in PUMA_AKB_GRAVITY.items():
        g = np.abs(dyn.gravity_torques(robot, robot.configuration(pose)))
        assert 0.5 < g[1] / tau2 < 2.0 and 0.5 < g[2] / tau3 < 2.0, (pose, g)
    # The forearm (link 3) is its elbow housing plus one rod along d4 (a3 = 20 mm lies inside
    # the housing), from the housing to the wrist's roll collar: its mass is theirs, nothing more.
    from manip.description.catalog import PUMA560_D4
    from manip.description.urdf import URDFOptions

    parts = [g.geometry for g in robot.collision_model.geometryObjects if g.parentJoint == 3]
    assert len(parts) == 2 and 0.7 * PUMA560_D4 < 2 * parts[1].halfLength < PUMA560_D4
    volume = sum(math.pi * c.radius**2 * 2 * c.halfLength for c in parts)
    assert robot.model.inertias[3].mass == pytest.approx(URDFOptions().density * volume, rel=1e-9)


@pytest.mark.parametrize(("name", "pose"), [("ur5", "zero"), ("panda", "ready")])
def test_generated_arms_hold_themselves_within_their_rated_torques(robots, name, pose):
    robot = robots[name]
    q = np.clip(robot.configuration(pose), robot.lower, robot.upper)
    ratio = np.abs(dyn.gravity_torques(robot, q)) / dyn.effort_limits(robot)
    assert ratio.max() < 1.0
    # … and within a factor 2 of the real arm's (example-robot-data's identified inertias).
    real = robots[f"erd:{name}"]
    g, g_real = dyn.gravity_torques(robot, q), dyn.gravity_torques(real, q)
    big = np.abs(g_real) > 5.0
    assert np.all(
        (np.abs(g[big]) / np.abs(g_real[big]) > 0.5) & (np.abs(g[big]) / np.abs(g_real[big]) < 2.0)
    )
