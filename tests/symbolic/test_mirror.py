"""The CasADi mirror against Pinocchio: poses and Jacobians (three references, and as
derivatives along the tangent), constant folding, the IK step and an IPOPT NLP on the
expressions, errors, and the mirror cached per robot."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest
from models import ROBOTS, random_q

import manip.symbolic as sym
from manip.errors import FrameNotFound, InvalidInput

from .helpers import TOL, N, check_against_pinocchio, mid_frame


@pytest.mark.parametrize("name", ROBOTS)
def test_pose_and_jacobians_match_pinocchio(robots, name):
    robot = robots[name]
    sm = sym.mirror(robot)
    Q = random_q(robot.model, N, seed=1)
    for frame in (robot.tool_frame, mid_frame(robot)):
        err = check_against_pinocchio(sm, robot.frame_id(frame), Q)
        assert err <= TOL, f"{name} {frame}: max error {err:.3g}"


@pytest.mark.parametrize("name", ["puma560", "stanford", "erd:panda", "erd:ur5"])
def test_every_frame_matches_pinocchio(robots, name):
    robot = robots[name]
    sm = sym.mirror(robot)
    Q = random_q(robot.model, 4, seed=2)
    for fid in range(len(robot.model.frames)):
        assert check_against_pinocchio(sm, fid, Q) <= TOL, robot.model.frames[fid].name


@pytest.mark.parametrize(
    "frame",
    [
        "tool",
        "link0",
        "link1",
        "link2",
        "link8",
        "link11",
        "link12",
        "base_link",
        "world_mark",
        "universe",
    ],
)
def test_hand_built_model_with_continuous_unaligned_and_planar_joints(
    every_joint_unaligned_z, frame
):
    robot = every_joint_unaligned_z
    sm = sym.mirror(robot)
    fid = robot.frame_id(frame)
    Q = random_q(robot.model, N, seed=3)
    ball = robot.model.joints[robot.model.getJointId("ball")]
    Q[:, ball.idx_q : ball.idx_q + 4] = [0.0, 0.0, 0.0, 1.0]  # not used by these frames
    assert check_against_pinocchio(sm, fid, Q) <= TOL
    # (cos, sin) pairs are used as given, as Pinocchio does (off the unit circle Pinocchio's
    # LOCAL Jacobian, built from relative transforms, disagrees with its own WORLD one).
    Q = random_q(robot.model, 10, seed=4, unit=False)
    Q[:, ball.idx_q : ball.idx_q + 4] = [0.0, 0.0, 0.0, 1.0]
    assert check_against_pinocchio(sm, fid, Q, references=("aligned", "world")) <= TOL


def test_urdf_arm_with_unaligned_continuous_joints_on_a_planar_base(arm_with_base):
    sm = sym.mirror(arm_with_base)
    for unit_pairs, references in ((True, sym.REFERENCES), (False, ("aligned", "world"))):
        Q = random_q(arm_with_base.model, N, seed=12, unit=unit_pairs)
        for fid in range(len(arm_with_base.model.frames)):
            err = check_against_pinocchio(sm, fid, Q, references)
            assert err <= TOL, arm_with_base.model.frames[fid].name


def test_pose_helpers_agree_with_the_transform(robots):
    robot = robots["puma560"]
    sm = sym.mirror(robot)
    R, p = sm.frame_pose()
    T = sm.frame_transform()
    assert R.shape == (3, 3) and p.shape == (3, 1) and T.shape == (4, 4)
    assert ca.is_equal(sm.position(), p) and ca.is_equal(sm.rotation(), R)
    q = random_q(robot.model, 1, seed=5)[0]
    f = ca.Function("f", [sm.q], [T, R, p])
    T_n, R_n, p_n = (x.full() for x in f(q))
    np.testing.assert_array_equal(T_n[:3, :3], R_n)
    np.testing.assert_array_equal(T_n[:3, 3], p_n[:, 0])
    np.testing.assert_array_equal(T_n[3], [0, 0, 0, 1])
    poses = sm.joint_poses()
    assert len(poses) == robot.model.njoints
    data = robot.model.createData()
    pin.forwardKinematics(robot.model, data, q)
    joint_fn = ca.Function("joints", [sm.q], poses)
    for j, M in enumerate(joint_fn(q)):
        np.testing.assert_allclose(M.full(), data.oMi[j].homogeneous, rtol=0, atol=TOL)
    name = robot.model.names[3]
    np.testing.assert_allclose(
        ca.Function("j", [sm.q], [sm.joint_pose(name)])(q).full(),
        data.oMi[3].homogeneous,
        rtol=0,
        atol=TOL,
    )


def test_geometric_jacobian_is_the_derivative_along_the_tangent(arm_with_base, robots):
    """J = d pose(q ⊕ v)/dv at v = 0 (linear: dp/dv, angular: vee(dR/dv_k Rᵀ)), not d/dq."""
    for robot, frames in ((arm_with_base, ["tool"]), (robots["erd:panda"], [None])):
        sm = sym.mirror(robot)
        v = ca.SX.sym("v", sm.nv)
        q_plus = sm.integrate(sm.q, v)
        assert isinstance(q_plus, ca.SX) and q_plus.shape == (sm.nq, 1)
        for frame in frames:
            T = ca.substitute(sm.frame_transform(frame), sm.q, q_plus)
            dp = ca.jacobian(T[:3, 3], v)
            R = T[:3, :3]
            cols = []
            for k in range(sm.nv):
                dR = ca.reshape(ca.jacobian(ca.vec(R), v)[:, k], 3, 3)
                cols.append(sym.vee(ca.mtimes(dR, R.T)))
            J_tangent = ca.vertcat(dp, ca.horzcat(*cols))
            J_tangent = ca.substitute(J_tangent, v, ca.DM.zeros(sm.nv))
            f = ca.Function("f", [sm.q], [J_tangent, sm.frame_jacobian(frame, "aligned")])
            for q in random_q(robot.model, 10, seed=6):
                a, b = (x.full() for x in f(q))
                np.testing.assert_allclose(a, b, rtol=0, atol=1e-12)
        if robot is arm_with_base:  # d/dq has nq ≠ nv columns here
            assert ca.jacobian(sm.position(), sm.q).shape == (3, sm.nq) != (3, sm.nv)


def test_expressions_are_constant_folded(robots):
    robot = robots["puma560"]
    sm = sym.mirror(robot)
    fk = sm.fk_function()
    jac = sm.jacobian_function()
    assert fk.n_instructions() < 200 and jac.n_instructions() < 300
    assert "2.22045e-16" not in str(sm.frame_transform())  # URDF round-off snapped to 0
    # One sine and one cosine per joint in the whole pose + Jacobian.
    ops = [jac.instruction_id(k) for k in range(jac.n_instructions())]
    assert ops.count(ca.OP_SIN) == ops.count(ca.OP_COS) == 6


def test_ik_step_converges_and_unrolls(robots):
    robot = robots["panda"]
    sm = sym.mirror(robot)
    step = sm.ik_step_function()
    assert step.name_in() == ["q", "T_target", "damping"]
    assert step.name_out() == ["q_next", "error"]
    fk = sym.numeric(sm.fk_function())
    run = sym.numeric(step)
    Q = random_q(robot.model, 6, seed=15)
    for q_goal in Q:
        T_goal = fk(q_goal)
        q = q_goal + np.random.default_rng(16).normal(scale=0.2, size=sm.nq)
        for _ in range(30):
            q, err = run(q, T_goal, 1e-8)
        _, err = run(q, T_goal, 1e-8)
        assert np.abs(err).max() < 1e-12
        np.testing.assert_allclose(fk(q), T_goal, rtol=0, atol=1e-12)
    unrolled = sym.numeric(step.mapaccum(20))
    T_goal = fk(Q[0])
    q_hist, errs = unrolled(Q[0] + 0.1, np.tile(T_goal, 20), np.full(20, 1e-8))
    assert q_hist.shape == (sm.nq, 20) and errs.shape == (6, 20)
    assert np.abs(errs[:, -1]).max() < 1e-12 < np.abs(errs[:, 0]).max()


def test_symbolic_expressions_work_in_an_ipopt_nlp(robots):
    """Position IK on the Panda with a user constraint written as an expression of q."""
    robot = robots["panda"]
    sm = sym.mirror(robot)
    target = np.array([0.4, 0.2, 0.5])
    p = sm.position()
    elbow_z = sm.position(mid_frame(robot))[2]
    nlp = {"x": sm.q, "f": ca.sumsqr(p - target) + 1e-6 * ca.sumsqr(sm.q), "g": elbow_z}
    opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.tol": 1e-12}
    solver = ca.nlpsol("ik", "ipopt", nlp, opts)
    res = solver(
        x0=robot.configuration("ready"),
        lbx=sm.lower,
        ubx=sm.upper,
        lbg=0.3,
        ubg=np.inf,
    )
    q = res["x"].full()[:, 0]
    assert solver.stats()["success"]
    data = robot.model.createData()
    pin.forwardKinematics(robot.model, data, q)
    pin.updateFramePlacements(robot.model, data)
    assert np.linalg.norm(data.oMf[robot.frame_id()].translation - target) < 1e-5
    assert data.oMf[robot.frame_id(mid_frame(robot))].translation[2] >= 0.3 - 1e-8


def test_unknown_frames_and_bad_arguments(robots, every_joint_unaligned_z):
    robot = robots["puma560"]
    sm = sym.mirror(robot)
    with pytest.raises(FrameNotFound, match="tol") as info:
        sm.frame_jacobian("tol")
    assert "tool" in info.value.valid
    with pytest.raises(FrameNotFound):
        sm.fk_function("nope")
    with pytest.raises(InvalidInput, match="out of range"):
        sm.position(len(robot.model.frames))
    with pytest.raises(InvalidInput, match="reference"):
        sm.frame_jacobian(None, "body")
    with pytest.raises(InvalidInput, match="backend"):
        sm.fk_function(backend="jit")
    with pytest.raises(InvalidInput, match="unknown joint"):
        sm.joint_pose("elbow")
    with pytest.raises(InvalidInput, match="Robot or a pinocchio.Model"):
        sym.mirror("puma560")
    with pytest.raises(FrameNotFound):
        sym.SymbolicModel(robot.model).position()  # no tool frame for a bare model
    # An unsupported joint is reported when an expression needs it, naming joint and type.
    msm = sym.mirror(every_joint_unaligned_z)
    with pytest.raises(InvalidInput, match="joint 'ball' has type Spherical"):
        msm.frame_transform("behind_ball")
    with pytest.raises(InvalidInput, match="Spherical"):
        msm.joint_poses()
    assert msm.position("tool").shape == (3, 1)  # other branches are fine


def test_mirror_is_cached_per_robot_and_accepts_models(robots):
    robot = robots["scara"]
    sm = sym.mirror(robot)
    assert sym.mirror(robot) is sm
    assert sm.tool_frame == "tool" and sm.nq == robot.nq and sm.nv == robot.nv
    assert sm.q.shape == (robot.nq, 1) and isinstance(sm.q, ca.SX)
    assert sm.fk_function() is sm.fk_function("tool") is sm.fk_function(robot.frame_id())
    bare = sym.mirror(robot.model)
    assert bare is not sm and bare.model is robot.model
    np.testing.assert_array_equal(sm.lower, robot.lower)
    np.testing.assert_array_equal(sm.upper, robot.upper)
    assert sm.frame_jacobian(None, pin.LOCAL) is sm.frame_jacobian(None, "local")
    assert "scara" in repr(sm)
