"""manip.dynamics: inverse dynamics against Pinocchio and closed forms, ABA round trips, payloads
(analytic and through external forces), torque profiles, gravity maps and distributions,
forward simulation reproducing a trajectory, plausibility of the generated arms' inertias."""

from __future__ import annotations

import json
import math
from types import SimpleNamespace

import numpy as np
import pinocchio as pin
import pytest
from refusals import refused

import manip
import manip.dynamics as dyn
import manip.symbolic as sym
from manip.description.catalog import ARMS, PLANAR2R_L1, PLANAR2R_L2
from manip.errors import FrameNotFound, InvalidInput, ResourceLimitExceeded
from manip.model.robot import Robot
from manip.safety import resource_limits

ROBOTS = [*ARMS, "erd:panda", "erd:ur5"]
G = 9.81


@pytest.fixture(scope="module")
def robots() -> dict[str, Robot]:
    return {}


def get(robots: dict[str, Robot], name: str) -> Robot:
    if name not in robots:
        robots[name] = manip.load(name)
    return robots[name]


def random_values(robot: Robot, n: int, seed: int) -> np.ndarray:
    """Seeded joint values inside the limits (±π where wider or unbounded)."""
    rng = np.random.default_rng(seed)
    lower, upper = dyn._value_limits(robot)
    return rng.uniform(np.maximum(lower, -np.pi), np.minimum(upper, np.pi), (n, robot.nv))


class Sine:
    """A tiny trajectory: ``q(t) = q0 + A sin(ω t)`` per joint (duck-typed like
    manip.trajectory's)."""

    def __init__(self, q0, amplitude, omega, duration: float) -> None:
        self.q0, self.amplitude, self.omega = (
            np.asarray(x, dtype=float) for x in (q0, amplitude, omega)
        )
        self.duration = float(duration)

    @property
    def dof(self) -> int:
        return int(self.q0.size)

    def sample(self, t):
        t = np.atleast_1d(np.asarray(t, dtype=float))[:, None]
        s, c = np.sin(self.omega * t), np.cos(self.omega * t)
        return SimpleNamespace(
            t=t[:, 0],
            q=self.q0 + self.amplitude * s,
            qd=self.amplitude * self.omega * c,
            qdd=-self.amplitude * self.omega**2 * s,
        )


def puma_sine(robot: Robot) -> Sine:
    return Sine(
        robot.configuration("qn"),
        [0.5, 0.4, 0.6, 0.8, 0.5, 0.9],
        [1.5, 2.0, 2.5, 1.0, 3.0, 2.0],
        2.0,
    )


def _link(name: str, mass: float, com: str) -> str:
    return (
        f'<link name="{name}"><inertial><origin xyz="{com}"/><mass value="{mass}"/>'
        '<inertia ixx="0.02" iyy="0.03" izz="0.01" ixy="0.001" ixz="0" iyz="0.002"/>'
        "</inertial></link>"
    )


@pytest.fixture(scope="module")
def continuous_arm() -> Robot:
    """A 3-joint URDF arm with two continuous joints (nq = 5, nv = 3) and effort limits."""
    xml = '<robot name="c3">' + _link("l0", 1.0, "0 0 0")
    joints = [("continuous", "0 0 1"), ("revolute", "0 1 0"), ("continuous", "0.6 0 0.8")]
    for k, (kind, axis) in enumerate(joints):
        limit = '<limit lower="-2" upper="2" effort="40" velocity="3"/>'
        if kind == "continuous":
            limit = '<limit effort="30" velocity="3"/>'
        xml += _link(f"l{k + 1}", 2.0 - 0.5 * k, f"0.1 0.02 {0.05 * k}") + (
            f'<joint name="j{k}" type="{kind}"><parent link="l{k}"/><child link="l{k + 1}"/>'
            f'<origin xyz="0 0.05 0.3" rpy="0.1 0 0.2"/><axis xyz="{axis}"/>{limit}</joint>'
        )
    xml += '<link name="tool"/><joint name="tool_fixed" type="fixed"><parent link="l3"/>'
    xml += '<child link="tool"/><origin xyz="0.2 0 0"/></joint></robot>'
    model = pin.buildModelFromXML(xml)
    return Robot("c3", model, pin.GeometryModel(), pin.GeometryModel(), "tool")


# ---------------------------------------------------------------------- inverse dynamics
@pytest.mark.parametrize("name", ROBOTS)
def test_aba_inverts_rnea(robots, name):
    robot = get(robots, name)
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
    robot = get(robots, "puma560")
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
    arm = get(robots, "planar2r").model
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


# ---------------------------------------------------------------------- closed forms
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
    robot = get(robots, "planar2r")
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
    robot = get(robots, "planar2r")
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


def test_payload_equals_its_newton_euler_wrench_at_the_tool(robots):
    # Independent of with_payload's bookkeeping: the payload body's Newton–Euler wrench,
    # f = I a + v ×* I v with a including −g (tool frame), mapped by the tool Jacobianᵀ.
    robot = get(robots, "erd:ur5")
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
    robot = get(robots, "panda")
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


# ---------------------------------------------------------------------- torque profiles
def test_torque_profile_on_a_simple_trajectory(robots):
    robot = get(robots, "ur5")  # limits 150 N·m (joints 1–3) and 28 N·m (4–6)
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
    robot = get(robots, "puma560")  # no effort limits in its table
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


# ---------------------------------------------------------------------- gravity maps
def test_gravity_map_layout_and_values(robots):
    robot = get(robots, "puma560")
    gmap = dyn.gravity_map(robot, 1, 2, resolution=(21, 11))
    assert gmap.torque.shape == (6, 11, 21) and gmap.x.size == 21 and gmap.y.size == 11
    assert gmap.joint_names == ("joint2", "joint3") and gmap.joints == (1, 2)
    assert gmap.x[0] == pytest.approx(-np.pi) and gmap.x[-1] == pytest.approx(45 * np.pi / 180)
    k, i = 7, 13  # row k is y[k], column i is x[i]
    q = gmap.q_fixed.copy()
    q[1], q[2] = gmap.x[i], gmap.y[k]
    np.testing.assert_allclose(gmap.torque[:, k, i], dyn.gravity_torques(robot, q), atol=1e-12)
    assert np.abs(gmap.torque[0]).max() < 1e-12  # the vertical axis carries no gravity
    np.testing.assert_allclose(gmap.peak, np.abs(gmap.torque).reshape(6, -1).max(axis=1))
    assert set(gmap.values) == set(robot.joint_names)
    np.testing.assert_array_equal(gmap.values["joint3"], np.abs(gmap.torque[2]))
    d = json.loads(json.dumps(gmap.to_dict(), allow_nan=False))
    assert np.array(d["torque"]).shape == (6, 11, 21)
    # Joints 2 and 3 are parallel: joint 3's torque depends on θ2 + θ3 only (the forearm's
    # absolute angle).
    shifted = gmap.q_fixed.copy()
    shifted[1], shifted[2] = gmap.x[i] + 0.4, gmap.y[k] - 0.4
    assert dyn.gravity_torques(robot, shifted)[2] == pytest.approx(gmap.torque[2, k, i], abs=1e-12)
    heavy = dyn.gravity_map(robot, 1, 2, resolution=5, payload=dyn.Payload(2.0))
    assert np.all(heavy.peak[1:3] > dyn.gravity_map(robot, 1, 2, resolution=5).peak[1:3])
    with pytest.raises(InvalidInput, match="two different DOF indices"):
        dyn.gravity_map(robot, 1, 1)
    with pytest.raises(InvalidInput, match="resolution must be at least 2"):
        dyn.gravity_map(robot, 1, 2, resolution=1)
    with pytest.raises(InvalidInput, match="range of joint 2 must be finite"):
        dyn.gravity_map(robot, 1, 2, ranges=((1.0, 0.0), None))


def test_gravity_distribution_is_seeded_and_compares_with_limits(robots):
    robot = get(robots, "ur5")
    dist = dyn.gravity_distribution(robot, 2000, seed=3)
    again = dyn.gravity_distribution(robot, 2000, seed=3)
    np.testing.assert_array_equal(dist.peak, again.peak)
    assert dist.peak.shape == (6,) and dist.q_peak.shape == (6, 6)
    for k in range(6):
        assert abs(dyn.gravity_torques(robot, dist.q_peak[k])[k]) == pytest.approx(dist.peak[k])
    assert np.all(dist.percentiles[50] <= dist.percentiles[95])
    np.testing.assert_allclose(dist.percentiles[100], dist.peak)
    np.testing.assert_allclose(dist.ratio, dist.peak / np.array([150, 150, 150, 28, 28, 28]))
    assert np.all((0.0 <= dist.fraction_over) & (dist.fraction_over <= 1.0))
    json.dumps(dist.to_dict(), allow_nan=False)
    with pytest.raises(InvalidInput, match="samples must be at least 1"):
        dyn.gravity_distribution(robot, 0)


# ---------------------------------------------------------------------- simulation
def test_simulate_reproduces_a_trajectory_from_its_torques(robots):
    robot = get(robots, "puma560")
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
    robot = get(robots, "planar2r")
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


def test_input_errors(robots):
    robot = get(robots, "puma560")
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


# ---------------------------------------------------------------------- plausible inertias
#: Corke's Robotics Toolbox gravity loads (``p560.gravload``) of the PUMA 560 with Armstrong,
#: Khatib & Burdick's (1986) parameters [N·m]: joints 2 and 3 at ``qn`` and ``qs``.
PUMA_AKB_GRAVITY = {"qn": (31.6399, 6.0351), "qs": (46.0069, 8.7722)}


def test_generated_puma_gravity_torques_are_near_the_published_ones(robots):
    robot = get(robots, "puma560")
    for pose, (tau2, tau3) in PUMA_AKB_GRAVITY.items():
        g = np.abs(dyn.gravity_torques(robot, robot.configuration(pose)))
        assert 0.5 < g[1] / tau2 < 2.0 and 0.5 < g[2] / tau3 < 2.0, (pose, g)
    # The forearm (link 3) is its elbow housing plus one rod along d4 (a3 = 20 mm lies inside
    # the housing), from the housing to the wrist's roll collar: its mass is theirs, nothing more.
    from manip.description.catalog import PUMA560_D4
    from manip.description.urdf_writer import URDFOptions

    parts = [g.geometry for g in robot.collision_model.geometryObjects if g.parentJoint == 3]
    assert len(parts) == 2 and 0.7 * PUMA560_D4 < 2 * parts[1].halfLength < PUMA560_D4
    volume = sum(math.pi * c.radius**2 * 2 * c.halfLength for c in parts)
    assert robot.model.inertias[3].mass == pytest.approx(URDFOptions().density * volume, rel=1e-9)


@pytest.mark.parametrize(("name", "pose"), [("ur5", "zero"), ("panda", "ready")])
def test_generated_arms_hold_themselves_within_their_rated_torques(robots, name, pose):
    robot = get(robots, name)
    q = np.clip(robot.configuration(pose), robot.lower, robot.upper)
    ratio = np.abs(dyn.gravity_torques(robot, q)) / dyn.effort_limits(robot)
    assert ratio.max() < 1.0
    # … and within a factor 2 of the real arm's (example-robot-data's identified inertias).
    real = get(robots, f"erd:{name}")
    g, g_real = dyn.gravity_torques(robot, q), dyn.gravity_torques(real, q)
    big = np.abs(g_real) > 5.0
    assert np.all(
        (np.abs(g[big]) / np.abs(g_real[big]) > 0.5) & (np.abs(g[big]) / np.abs(g_real[big]) < 2.0)
    )


def test_gravity_map_png(tmp_path):
    robot = manip.load("puma560")
    gmap = dyn.gravity_map(robot, 1, 2, resolution=40)
    path = tmp_path / "g.png"
    gmap.save_png(path)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    from manip.render.figures import gravity_map_figure

    fig = gravity_map_figure(gmap)
    titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
    assert titles and titles[0].startswith("joint2")  # joint 1 carries no gravity torque
    import matplotlib.pyplot as plt

    plt.close(fig)


# ---------------------------------------------------------------------- resource limits


def test_huge_gravity_maps_and_samples_are_refused_at_once(robots):
    robot = get(robots, "puma560")
    refused(lambda: dyn.gravity_map(robot, 1, 2, resolution=100_000),
            "10,000,000,000 configurations \\(a 100,000×100,000 gravity map\\)")
    with resource_limits(samples=1e11):
        refused(lambda: dyn.gravity_map(robot, 1, 2, resolution=100_000), "TiB of memory")
    refused(lambda: dyn.gravity_distribution(robot, 10**12), "gravity distribution")
    with resource_limits(memory="1M"):
        refused(lambda: dyn.gravity_map(robot, 1, 2, resolution=200), "200×200 gravity map")
    gmap = dyn.gravity_map(robot, 1, 2, resolution=(21, 11))  # a normal map still works
    with resource_limits(memory="8K"):
        refused(gmap.to_dict, "the JSON of a 21×11 gravity map")
        assert "torque" not in gmap.to_dict(include_values=False)


def test_dense_torque_profiles_and_long_simulations_are_refused(robots):
    robot = get(robots, "puma560")
    refused(lambda: dyn.torque_profile(robot, puma_sine(robot), dt=1e-12), "torque profile")
    refused(lambda: dyn.torque_profile(robot, puma_sine(robot), dt=5e-324), "torque profile")
    with resource_limits(memory="1M"):
        refused(lambda: dyn.torque_profile(robot, puma_sine(robot), times=np.linspace(0, 1, 10**5)),
                "torque profile of 100,000 samples would need")
    z = np.zeros(6)
    refused(lambda: dyn.simulate(robot, z, z, z, [0.0, 1.0], substeps=10**9), "ABA evaluations")
    with resource_limits(memory="64K"):
        refused(lambda: dyn.simulate(robot, z, z, z, np.linspace(0, 1, 10**4)), "simulation")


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
        call(get(robots, "puma560"))
    assert not isinstance(info.value, ResourceLimitExceeded)
