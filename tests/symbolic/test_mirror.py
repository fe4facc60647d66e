"""The CasADi mirror against Pinocchio: poses, Jacobians (three references, and as derivatives
along the tangent), configuration-space operations, rotation errors, the IK step, compiled
evaluation and its fallbacks, fast numeric calls, errors."""

from __future__ import annotations

import subprocess

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest

import manip.kinematics.batch as bf
import manip.symbolic as sym
from manip.codegen import toolchain
from manip.description.catalog import ARMS
from manip.errors import FrameNotFound, InvalidInput, ManipError
from manip.model.robot import Robot, load

TOL = 1e-12
N = 50
ROBOTS = [*ARMS, "erd:panda", "erd:ur5"]
PIN_REFERENCES = {
    "aligned": pin.LOCAL_WORLD_ALIGNED,
    "world": pin.WORLD,
    "local": pin.LOCAL,
}
HAS_CC = bf.find_compiler() is not None
needs_cc = pytest.mark.skipif(not HAS_CC, reason="no C compiler")


# ---------------------------------------------------------------------- helpers
def random_q(model: pin.Model, n: int, seed: int, unit: bool = True) -> np.ndarray:
    """Seeded configurations: in the limits (±π where unbounded or huge), (cos, sin) pairs of
    unit length (or, with ``unit=False``, of random length 0.5–1.5: used as given)."""
    rng = np.random.default_rng(seed)
    Q = np.empty((n, model.nq))
    lower, upper = model.lowerPositionLimit, model.upperPositionLimit
    for joint in list(model.joints)[1:]:
        i, kind = joint.idx_q, joint.shortname()
        angle = rng.uniform(-np.pi, np.pi, n)
        scale = np.ones(n) if unit else rng.uniform(0.5, 1.5, n)
        if kind.startswith("JointModelRUB") or kind == "JointModelRevoluteUnboundedUnaligned":
            Q[:, i], Q[:, i + 1] = scale * np.cos(angle), scale * np.sin(angle)
        elif kind == "JointModelPlanar":
            Q[:, i : i + 2] = rng.uniform(-2.0, 2.0, (n, 2))
            Q[:, i + 2], Q[:, i + 3] = scale * np.cos(angle), scale * np.sin(angle)
        else:
            for k in range(i, i + joint.nq):
                lo = lower[k] if abs(lower[k]) < 100 else -np.pi
                hi = upper[k] if abs(upper[k]) < 100 else np.pi
                Q[:, k] = rng.uniform(lo, hi, n)
    return Q


def pin_pose_and_jacobians(model: pin.Model, fid: int, q: np.ndarray) -> tuple[np.ndarray, dict]:
    data = model.createData()
    pin.forwardKinematics(model, data, q)
    T = pin.updateFramePlacement(model, data, fid).homogeneous
    J = {
        ref: pin.computeFrameJacobian(model, data, q, fid, frame)
        for ref, frame in PIN_REFERENCES.items()
    }
    return T, J


def check_against_pinocchio(
    sm: sym.SymbolicModel, fid: int, Q: np.ndarray, references=sym.REFERENCES
) -> float:
    """Largest deviation of pose and Jacobians (all references) from Pinocchio over ``Q``."""
    functions = {ref: sym.numeric(sm.jacobian_function(fid, ref)) for ref in references}
    fk = sym.numeric(sm.fk_function(fid))
    worst = 0.0
    for q in Q:
        T_ref, J_ref = pin_pose_and_jacobians(sm.model, fid, q)
        worst = max(worst, np.abs(fk(q) - T_ref).max())
        for ref, f in functions.items():
            T, J = f(q)
            assert T.shape == (4, 4) and J.shape == (6, sm.nv)
            worst = max(worst, np.abs(T - T_ref).max(), np.abs(J - J_ref[ref]).max())
    return worst


@pytest.fixture(scope="module")
def robots() -> dict[str, Robot]:
    return {}


def get(robots: dict[str, Robot], name: str) -> Robot:
    if name not in robots:
        robots[name] = load(name)
    return robots[name]


def unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def placement(rng: np.random.Generator) -> pin.SE3:
    return pin.SE3(pin.exp3(rng.normal(size=3)), rng.uniform(-0.5, 0.5, 3))


@pytest.fixture(scope="module")
def mobile() -> Robot:
    """A planar base carrying RUBZ, revolute-unaligned, prismatic-unaligned and every other
    supported joint type, with body frames, a tool frame, a world-fixed frame
    and a branch behind a spherical joint (unsupported)."""
    rng = np.random.default_rng(7)
    model = pin.Model()
    base = model.addJoint(0, pin.JointModelPlanar(), placement(rng), "base")
    model.addBodyFrame("base_link", base, pin.SE3.Identity(), 0)
    kinds = [
        pin.JointModelRUBZ(),
        pin.JointModelRevoluteUnaligned(unit([0.3, -0.4, 0.5])),
        pin.JointModelPrismaticUnaligned(unit([1.0, 2.0, -2.0])),
        pin.JointModelRX(),
        pin.JointModelRY(),
        pin.JointModelPX(),
        pin.JointModelPY(),
        pin.JointModelPZ(),
        pin.JointModelRUBX(),
        pin.JointModelRUBY(),
        pin.JointModelTranslation(),
        pin.JointModelRevoluteUnaligned(np.array([0.0, 0.0, -1.0])),  # an aligned axis really
        pin.JointModelRZ(),
    ]
    joint = base
    for k, kind in enumerate(kinds):
        joint = model.addJoint(joint, kind, placement(rng), f"joint{k}")
        model.appendBodyToJoint(joint, pin.Inertia.Random(), pin.SE3.Identity())
        model.addBodyFrame(f"link{k}", joint, placement(rng), 0)
    model.addFrame(pin.Frame("tool", joint, placement(rng), pin.FrameType.OP_FRAME))
    model.addFrame(pin.Frame("world_mark", 0, placement(rng), pin.FrameType.OP_FRAME))
    ball = model.addJoint(base, pin.JointModelSpherical(), placement(rng), "ball")
    model.addFrame(pin.Frame("behind_ball", ball, placement(rng), pin.FrameType.OP_FRAME))
    return Robot(
        "mobile",
        model,
        collision_model=pin.GeometryModel(),
        visual_model=pin.GeometryModel(),
        tool_frame="tool",
    )


def _inertial_link(name: str) -> str:
    return (
        f'<link name="{name}"><inertial><mass value="1"/>'
        '<inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>'
    )


#: (URDF joint type, axis) of the URDF arm: Pinocchio parses these into
#: RevoluteUnboundedUnaligned, RevoluteUnaligned, PrismaticUnaligned, RUBZ, RevoluteUnaligned
#: (about −y), RevoluteUnboundedUnaligned.
URDF_JOINTS = [
    ("continuous", "0 0.6 0.8"),
    ("revolute", "0.3 -0.4 0.5"),
    ("prismatic", "1 2 -2"),
    ("continuous", "0 0 1"),
    ("revolute", "0 -1 0"),
    ("continuous", "-0.2 0.9 0.1"),
]


@pytest.fixture(scope="module")
def arm_with_base() -> Robot:
    """A URDF arm with unaligned and continuous joints on a planar base (``pin.appendModel``),
    every joint supported (integrate/difference need them all)."""
    xml = '<robot name="u">' + _inertial_link("l0")
    for k, (kind, axis) in enumerate(URDF_JOINTS):
        limit = (
            ""
            if kind == "continuous"
            else ('<limit lower="-2" upper="2" effort="1" velocity="1"/>')
        )
        xml += _inertial_link(f"l{k + 1}") + (
            f'<joint name="j{k}" type="{kind}"><parent link="l{k}"/><child link="l{k + 1}"/>'
            f'<origin xyz="0.1 {0.05 * k} 0.2" rpy="0.3 {0.1 * k} -0.5"/><axis xyz="{axis}"/>'
            f"{limit}</joint>"
        )
    xml += "</robot>"
    arm = pin.buildModelFromXML(xml)
    arm.addFrame(
        pin.Frame(
            "tool", arm.njoints - 1, placement(np.random.default_rng(3)), pin.FrameType.OP_FRAME
        )
    )
    base = pin.Model()
    joint = base.addJoint(0, pin.JointModelPlanar(), placement(np.random.default_rng(4)), "base")
    base.addBodyFrame("base_link", joint, pin.SE3.Identity(), 0)
    model = pin.appendModel(
        base, arm, base.getFrameId("base_link"), placement(np.random.default_rng(5))
    )
    kinds = [j.shortname().removeprefix("JointModel") for j in list(model.joints)[1:]]
    assert kinds == [
        "Planar",
        "RevoluteUnboundedUnaligned",
        "RevoluteUnaligned",
        "PrismaticUnaligned",
        "RUBZ",
        "RevoluteUnaligned",
        "RevoluteUnboundedUnaligned",
    ]
    return Robot("arm_with_base", model, pin.GeometryModel(), pin.GeometryModel(), "tool")


def mid_frame(robot: Robot) -> str:
    """A body frame half-way along the chain to the tool."""
    model = robot.model
    parent = model.frames[robot.frame_id()].parentJoint
    chain = list(model.supports[parent])
    joint = chain[max(1, len(chain) // 2)]
    bodies = [f.name for f in model.frames if f.parentJoint == joint and f.type == pin.BODY]
    return bodies[0] if bodies else model.names[joint]


# ---------------------------------------------------------------------- against Pinocchio
@pytest.mark.parametrize("name", ROBOTS)
def test_pose_and_jacobians_match_pinocchio(robots, name):
    robot = get(robots, name)
    sm = sym.mirror(robot)
    Q = random_q(robot.model, N, seed=1)
    for frame in (robot.tool_frame, mid_frame(robot)):
        err = check_against_pinocchio(sm, robot.frame_id(frame), Q)
        assert err <= TOL, f"{name} {frame}: max error {err:.3g}"


@pytest.mark.parametrize("name", ["puma560", "stanford", "erd:panda", "erd:ur5"])
def test_every_frame_matches_pinocchio(robots, name):
    robot = get(robots, name)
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
def test_hand_built_model_with_continuous_unaligned_and_planar_joints(mobile, frame):
    sm = sym.mirror(mobile)
    fid = mobile.frame_id(frame)
    Q = random_q(mobile.model, N, seed=3)
    ball = mobile.model.joints[mobile.model.getJointId("ball")]
    Q[:, ball.idx_q : ball.idx_q + 4] = [0.0, 0.0, 0.0, 1.0]  # not used by these frames
    assert check_against_pinocchio(sm, fid, Q) <= TOL
    # (cos, sin) pairs are used as given, as Pinocchio does (off the unit circle Pinocchio's
    # LOCAL Jacobian, built from relative transforms, disagrees with its own WORLD one).
    Q = random_q(mobile.model, 10, seed=4, unit=False)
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
    robot = get(robots, "puma560")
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


def test_geometric_jacobian_is_the_derivative_along_the_tangent(mobile, arm_with_base, robots):
    """J = d pose(q ⊕ v)/dv at v = 0 (linear: dp/dv, angular: vee(dR/dv_k Rᵀ)), not d/dq."""
    for robot, frames in ((arm_with_base, ["tool"]), (get(robots, "erd:panda"), [None])):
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
    robot = get(robots, "puma560")
    sm = sym.mirror(robot)
    fk = sm.fk_function()
    jac = sm.jacobian_function()
    assert fk.n_instructions() < 200 and jac.n_instructions() < 300
    assert "2.22045e-16" not in str(sm.frame_transform())  # URDF round-off snapped to 0
    # One sine and one cosine per joint in the whole pose + Jacobian.
    ops = [jac.instruction_id(k) for k in range(jac.n_instructions())]
    assert ops.count(ca.OP_SIN) == ops.count(ca.OP_COS) == 6


# ---------------------------------------------------------------------- configuration space
def planar_exp_reference(q_base: np.ndarray, v: np.ndarray) -> np.ndarray:
    """q ⊕ v of a planar joint without cancellation: (1 − cos ω)/ω = 2 sin²(ω/2)/ω."""
    x, y, c, s = q_base
    vx, vy, w = v
    a = np.sin(w) / w if w else 1.0
    b = 2.0 * np.sin(w / 2) ** 2 / w if w else 0.0
    tx, ty = a * vx - b * vy, b * vx + a * vy
    return np.array(
        [
            x + c * tx - s * ty,
            y + s * tx + c * ty,
            c * np.cos(w) - s * np.sin(w),
            s * np.cos(w) + c * np.sin(w),
        ]
    )


def test_integrate_and_difference_match_pinocchio(arm_with_base):
    robot = arm_with_base
    sm = sym.mirror(robot)
    rng = np.random.default_rng(8)
    for q in random_q(robot.model, 20, seed=9):
        v = rng.normal(size=sm.nv)
        q1 = sm.integrate(q, v)
        assert isinstance(q1, np.ndarray) and q1.shape == (sm.nq,)
        np.testing.assert_allclose(q1, pin.integrate(robot.model, q, v), rtol=0, atol=1e-13)
        dv = sm.difference(q, q1)
        np.testing.assert_allclose(dv, pin.difference(robot.model, q, q1), rtol=0, atol=1e-12)
    # Tiny base rotations: the series branches. Pinocchio's exact formula loses ≈ 1e-16/ω there.
    base = robot.model.joints[1]
    q = random_q(robot.model, 1, seed=10)[0]
    for w in (1e-3, 1e-5, 1e-7, 1e-9, 0.0):
        v = np.zeros(sm.nv)
        v[base.idx_v : base.idx_v + 3] = [0.3, -0.2, w]
        q1 = sm.integrate(q, v)
        np.testing.assert_allclose(q1[:4], planar_exp_reference(q[:4], v[:3]), rtol=0, atol=1e-14)
        if w == 0.0 or w >= 1e-5:
            np.testing.assert_allclose(q1, pin.integrate(robot.model, q, v), rtol=0, atol=1e-10)
        np.testing.assert_allclose(sm.difference(q, q1), v, rtol=0, atol=1e-14)
    # Non-unit pairs: Pinocchio's first-order renormalisation.
    q = random_q(robot.model, 1, seed=11, unit=False)[0]
    v = rng.normal(size=sm.nv)
    np.testing.assert_allclose(sm.integrate(q, v), pin.integrate(robot.model, q, v), atol=1e-13)
    # Symbolic inputs give expressions of the same kind; neutral is Pinocchio's.
    assert isinstance(sm.integrate(ca.MX.sym("q", sm.nq), ca.MX.sym("v", sm.nv)), ca.MX)
    assert isinstance(sm.difference(sm.q, ca.SX.sym("q1", sm.nq)), ca.SX)
    np.testing.assert_array_equal(sm.neutral(), pin.neutral(robot.model))
    with pytest.raises(InvalidInput, match="integrate"):
        sm.integrate(np.zeros(sm.nq), np.zeros(sm.nq))


def test_integrate_needs_every_joint_supported(mobile):
    sm = sym.mirror(mobile)
    with pytest.raises(InvalidInput, match="'ball'.*Spherical"):
        sm.integrate(sm.neutral(), np.zeros(sm.nv))


# ---------------------------------------------------------------------- rotations
def random_rotations(rng: np.random.Generator) -> list[tuple[np.ndarray, float]]:
    """Rotations with their angles: generic ones and ones near 0 and π."""
    out = []
    for angle in [
        *rng.uniform(0, np.pi, 30),
        0.0,
        1e-12,
        1e-8,
        1e-4,
        9e-4,
        1.1e-3,
        0.5,
        2.6,
        np.arccos(-0.9) - 1e-9,
        np.arccos(-0.9) + 1e-9,
        np.pi - 1e-3,
        np.pi - 1e-6,
        np.pi - 1e-9,
        np.pi,
    ]:
        axis = unit(rng.normal(size=3))
        out.append((pin.exp3(angle * axis), angle))
    for k in range(3):  # π about each axis: every branch of the axis choice
        axis = np.zeros(3)
        axis[k] = 1.0
        out.append((pin.exp3(np.pi * axis), np.pi))
    return out


def test_log3_is_exact_and_robust_near_zero_and_pi():
    rng = np.random.default_rng(12)
    R_sym = ca.SX.sym("R", 3, 3)
    w_sym = sym.log3(R_sym)
    f = ca.Function("log3", [R_sym], [w_sym, ca.jacobian(w_sym, ca.vec(R_sym))])
    for R, angle in random_rotations(rng):
        w = sym.log3(R)
        assert w.shape == (3,)
        assert abs(np.linalg.norm(w) - angle) <= 1e-12
        np.testing.assert_allclose(pin.exp3(w), R, rtol=0, atol=1e-13)
        if angle < np.pi - 1e-6:
            np.testing.assert_allclose(w, pin.log3(R), rtol=0, atol=1e-12)
        w_f, dw = (x.full() for x in f(R))
        np.testing.assert_allclose(w_f[:, 0], w, rtol=0, atol=0)
        if angle < np.pi - 1e-9:  # the derivative of the branch taken is finite
            assert np.all(np.isfinite(dw))


def test_rotation_and_pose_errors():
    rng = np.random.default_rng(13)
    R_t = pin.exp3(rng.normal(size=3))
    w = 0.3 * unit(rng.normal(size=3))
    R = pin.exp3(w) @ R_t  # R_t rotated by w in world axes
    np.testing.assert_allclose(sym.rotation_error(R, R_t), w, atol=1e-15)
    np.testing.assert_allclose(sym.rotation_error(R, R_t, method="vee"), np.sin(0.3) * unit(w))
    np.testing.assert_allclose(sym.rotation_error(R_t, R_t), 0.0, atol=0)
    T, T_t = np.eye(4), np.eye(4)
    T[:3, :3], T[:3, 3] = R, [0.1, 0.2, 0.3]
    T_t[:3, :3], T_t[:3, 3] = R_t, [0.0, 0.2, 0.5]
    np.testing.assert_allclose(sym.pose_error(T, T_t), [0.1, 0.0, -0.2, *w], atol=1e-15)
    e = sym.rotation_error(ca.SX.sym("R", 3, 3), R_t)
    assert isinstance(e, ca.SX) and e.shape == (3, 1)
    assert isinstance(sym.rotation_error(ca.MX.sym("R", 3, 3), ca.MX.sym("Rt", 3, 3)), ca.MX)
    with pytest.raises(InvalidInput, match="method"):
        sym.rotation_error(R, R_t, method="quat")
    with pytest.raises(InvalidInput, match="3×3"):
        sym.rotation_error(np.eye(4), R_t)
    S = sym.skew(ca.DM([1.0, 2.0, 3.0]))
    np.testing.assert_array_equal(sym.vee(S).full()[:, 0], [1.0, 2.0, 3.0])


@pytest.mark.parametrize("method", ["log", "vee"])
def test_pose_error_jacobian_is_the_derivative_along_the_tangent(arm_with_base, robots, method):
    for robot in (arm_with_base, get(robots, "panda")):
        sm = sym.mirror(robot)
        T_target = ca.SX.sym("T", 4, 4)
        e, E = sm.frame_error(None, T_target, method=method)
        v = ca.SX.sym("v", sm.nv)
        e_plus = ca.substitute(e, sm.q, sm.integrate(sm.q, v))
        dE = ca.substitute(ca.jacobian(e_plus, v), v, ca.DM.zeros(sm.nv))
        f = ca.Function("f", [sm.q, T_target], [e, E, dE])
        Q = random_q(robot.model, 12, seed=14)
        fk = sym.numeric(sm.fk_function())
        for q, q_t in zip(Q[:6], Q[6:]):
            for scale in (1.0, 1e-5):  # far from the target, and within the series branches
                q_goal = pin.interpolate(robot.model, q, q_t, scale)
                e_n, E_n, dE_n = (x.full() for x in f(q, fk(q_goal)))
                np.testing.assert_allclose(E_n, dE_n, rtol=0, atol=1e-10)


def test_ik_step_converges_and_unrolls(robots):
    robot = get(robots, "panda")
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
    robot = get(robots, "panda")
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


# ---------------------------------------------------------------------- compiled evaluation
@needs_cc
def test_compiled_function_matches_and_is_cached_on_disk(robots, monkeypatch, tmp_path):
    robot = get(robots, "panda")
    monkeypatch.setenv("MANIP_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(toolchain, "LIBRARIES", toolchain.LibraryRegistry())
    sm = sym.mirror(robot)
    f = sm.jacobian_function(None, "world")
    fc = sym.compiled(f, required=True)
    assert fc is not f and isinstance(fc, ca.Function)
    libs = list((tmp_path / "symbolic").glob("*.so"))
    assert len(libs) == 1 and not list((tmp_path / "symbolic").glob("build_*"))
    Q = random_q(robot.model, N, seed=17)
    f_n, fc_n = sym.numeric(f), sym.numeric(fc)
    for q in Q:
        for a, b in zip(f_n(q), fc_n(q)):
            np.testing.assert_allclose(b, a, rtol=0, atol=1e-14)
    assert check_against_pinocchio_with(fc_n, robot, "world", Q) <= TOL
    assert sym.compiled(f) is fc  # loaded once per process
    # A new process (simulated) loads the library without running the compiler.
    monkeypatch.setattr(toolchain, "LIBRARIES", toolchain.LibraryRegistry())

    def no_compiler(*args, **kwargs):
        raise AssertionError("the compiler ran although the library was cached")

    monkeypatch.setattr(subprocess, "run", no_compiler)
    again = sym.compiled(f, required=True)
    assert again is not f
    np.testing.assert_array_equal(sym.numeric(again)(Q[0])[1], fc_n(Q[0])[1])
    # The builders' backends: "compiled" and "auto" give the compiled function, cached.
    assert sm.jacobian_function(None, "world", backend="compiled") is again
    assert sm.jacobian_function(None, "world", backend="auto") is again


def check_against_pinocchio_with(f, robot, reference, Q) -> float:
    worst = 0.0
    for q in Q:
        T_ref, J_ref = pin_pose_and_jacobians(robot.model, robot.frame_id(), q)
        T, J = f(q)
        worst = max(worst, np.abs(T - T_ref).max(), np.abs(J - J_ref[reference]).max())
    return worst


def test_no_compiler_falls_back_silently_or_raises_when_asked(robots, monkeypatch, tmp_path):
    robot = get(robots, "rpr")
    monkeypatch.setenv("MANIP_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(toolchain, "LIBRARIES", toolchain.LibraryRegistry())
    monkeypatch.setattr(toolchain, "find_compiler", lambda: None)
    sm = sym.SymbolicModel(robot.model, tool_frame="tool")
    f = sm.fk_function()
    assert not sym.compiler_available()
    assert sym.compiled(f) is f
    assert sm.fk_function(backend="auto") is f
    with pytest.raises(bf.CompilerNotFound, match="no C compiler") as info:
        sym.compiled(f, required=True)
    assert isinstance(info.value, ManipError)
    with pytest.raises(bf.CompilerNotFound):
        sm.jacobian_function(backend="compiled")
    assert not (tmp_path / "symbolic").exists()


def test_missing_cc_program_is_no_compiler(robots, monkeypatch, tmp_path):
    monkeypatch.setenv("MANIP_CACHE_DIR", str(tmp_path))
    monkeypatch.setenv("CC", str(tmp_path / "no-such-cc"))
    f = sym.SymbolicModel(get(robots, "planar2r").model).fk_function("tool")
    assert sym.compiled(f) is f
    with pytest.raises(bf.CompilerNotFound):
        sym.compiled(f, required=True)


def test_failing_compiler_falls_back_or_raises(robots, monkeypatch, tmp_path):
    false = subprocess.run(["sh", "-c", "command -v false"], capture_output=True, text=True)
    if not false.stdout.strip():
        pytest.skip("no `false` program")
    monkeypatch.setenv("MANIP_CACHE_DIR", str(tmp_path))
    monkeypatch.setenv("CC", false.stdout.strip())
    monkeypatch.setattr(toolchain, "LIBRARIES", toolchain.LibraryRegistry())
    f = sym.SymbolicModel(get(robots, "planar3r").model).fk_function("tool")
    assert sym.compiled(f) is f
    with pytest.raises(bf.CompilationFailed, match="exit status"):
        sym.compiled(f, required=True)
    assert not list((tmp_path / "symbolic").glob("*.so"))
    assert not list((tmp_path / "symbolic").glob("build_*"))


# ---------------------------------------------------------------------- numeric calls
def test_numeric_wrapper_matches_casadi_calls(robots):
    robot = get(robots, "ur5")
    sm = sym.mirror(robot)
    q = random_q(robot.model, 1, seed=18)[0]
    f = sm.jacobian_function()
    T, J = sym.numeric(f)(q)
    np.testing.assert_array_equal(T, f(q)[0].full())
    np.testing.assert_array_equal(J, f(q)[1].full())
    fast = sym.numeric(f, copy=False)
    T1, _ = fast(q)
    T2, _ = fast(q + 0.1)
    assert T1 is T2  # views of the buffers
    # Sparse inputs and outputs, matrix and list arguments.
    x = ca.SX.sym("x", 3, 3)
    lower = ca.tril(x)
    g = ca.Function("g", [x, ca.SX.sym("s")], [2.0 * lower, ca.SX(2, 1)])
    g_fast = sym.numeric(g)
    M = np.arange(9.0).reshape(3, 3)
    a, b = g_fast(M, [1.0])
    np.testing.assert_array_equal(a, 2.0 * np.tril(M))
    np.testing.assert_array_equal(b, [0.0, 0.0])
    with pytest.raises(InvalidInput, match="takes 2 arguments"):
        g_fast(M)
    with pytest.raises(InvalidInput, match="shape"):
        g_fast(np.zeros(4), 1.0)
    with pytest.raises(InvalidInput, match="numbers"):
        g_fast(M, "one")


# ---------------------------------------------------------------------- errors and caching
def test_unknown_frames_and_bad_arguments(robots, mobile):
    robot = get(robots, "puma560")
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
    msm = sym.mirror(mobile)
    with pytest.raises(InvalidInput, match="joint 'ball' has type Spherical"):
        msm.frame_transform("behind_ball")
    with pytest.raises(InvalidInput, match="Spherical"):
        msm.joint_poses()
    assert msm.position("tool").shape == (3, 1)  # other branches are fine


def test_mirror_is_cached_per_robot_and_accepts_models(robots):
    robot = get(robots, "scara")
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


@needs_cc
def test_a_flag_set_that_fails_is_skipped_not_retried(robots, monkeypatch, tmp_path):
    monkeypatch.setenv("MANIP_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(toolchain, "LIBRARIES", toolchain.LibraryRegistry())
    monkeypatch.setattr(sym, "C_FLAGS", (("--no-such-flag-for-manip",), ("-O1",)))
    f = sym.SymbolicModel(get(robots, "planar2r").model).fk_function("tool")
    fc = sym.compiled(f, required=True)
    assert fc is not f
    np.testing.assert_allclose(
        sym.numeric(fc)([0.3, -0.2]), sym.numeric(f)([0.3, -0.2]), rtol=0, atol=1e-15
    )
    runs = []
    real_run = subprocess.run
    monkeypatch.setattr(subprocess, "run", lambda *a, **k: runs.append(a) or real_run(*a, **k))
    assert sym.compiled(f, required=True) is fc
    assert runs == []


# ---------------------------------------------------------------------- inverse dynamics (RNEA)
RNEA_TOL = 1e-10


def random_motion(model: pin.Model, n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Seeded velocities and accelerations (nv each), of order 1 rad/s and 5 rad/s²."""
    rng = np.random.default_rng(seed)
    return rng.normal(0.0, 1.0, (n, model.nv)), rng.normal(0.0, 5.0, (n, model.nv))


def without_joint(model: pin.Model, name: str) -> pin.Model:
    """A copy of ``model`` without the joint ``name`` (a leaf) and its frames."""
    drop = model.getJointId(name)
    out = pin.Model()
    out.gravity = model.gravity
    ids = {0: 0}
    for j in range(1, model.njoints):
        if j == drop:
            continue
        ids[j] = out.addJoint(
            ids[model.parents[j]], model.joints[j], model.jointPlacements[j], model.names[j]
        )
        out.appendBodyToJoint(ids[j], model.inertias[j], pin.SE3.Identity())
    for frame in model.frames:
        if frame.parentJoint != drop and frame.name != "universe":
            out.addFrame(pin.Frame(frame.name, ids[frame.parentJoint], frame.placement, frame.type))
    return out


def rnea_error(model: pin.Model, Q: np.ndarray, seed: int) -> float:
    """Largest |mirror − Pinocchio| of rnea (three ways), gravity and f_ext over ``Q``."""
    sm = sym.SymbolicModel(model)
    data = model.createData()
    f = sym.numeric(sm.rnea_function())
    g = sym.numeric(sm.gravity_function())
    V, A = random_motion(model, len(Q), seed)
    rng = np.random.default_rng(seed)
    worst = 0.0
    for q, v, a in zip(Q, V, A):
        ref = pin.rnea(model, data, q, v, a)
        fext = [pin.Force(rng.normal(0.0, 10.0, 6)) for _ in range(model.njoints)]
        worst = max(
            worst,
            np.abs(f(q, v, a) - ref).max(),
            np.abs(sm.rnea(q, v, a) - ref).max(),
            np.abs(g(q) - pin.computeGeneralizedGravity(model, data, q)).max(),
            np.abs(sm.rnea(q, v, a, f_ext=fext) - pin.rnea(model, data, q, v, a, fext)).max(),
        )
    return worst


@pytest.mark.parametrize("name", ROBOTS)
def test_rnea_matches_pinocchio(robots, name):
    robot = get(robots, name)
    worst = rnea_error(robot.model, random_q(robot.model, 20, seed=11), seed=12)
    assert worst < RNEA_TOL


def test_rnea_with_every_supported_joint_family(mobile, arm_with_base):
    # The planar base carrying continuous and unaligned joints (URDF through appendModel), and
    # the hand-built model with every supported type (its spherical branch removed), on unit and
    # non-unit (cos, sin) pairs (used as given, as Pinocchio does).
    full = without_joint(mobile.model, "ball")
    for model in (arm_with_base.model, full):
        for seed, unit_pairs in ((21, True), (22, False)):
            Q = random_q(model, 15, seed=seed, unit=unit_pairs)
            assert rnea_error(model, Q, seed=seed + 100) < RNEA_TOL
    with pytest.raises(InvalidInput, match="'ball'.*Spherical"):
        sym.mirror(mobile).rnea(np.zeros(mobile.nq), np.zeros(mobile.nv), np.zeros(mobile.nv))


def test_mass_matrix_forward_dynamics_and_gravity_option(robots, arm_with_base):
    for model in (
        get(robots, "erd:panda").model,
        get(robots, "stanford").model,
        arm_with_base.model,
    ):
        sm = sym.SymbolicModel(model)
        data = model.createData()
        V, A = random_motion(model, 10, 31)
        rng = np.random.default_rng(32)
        for q, v, a in zip(random_q(model, 10, 33), V, A):
            M = pin.crba(model, data, q)
            M = np.triu(M) + np.triu(M, 1).T
            np.testing.assert_allclose(sm.mass_matrix(q), M, rtol=0, atol=1e-10)
            tau = rng.normal(0.0, 20.0, model.nv)
            np.testing.assert_allclose(
                sm.forward_dynamics(q, v, tau), pin.aba(model, data, q, v, tau), rtol=0, atol=1e-9
            )
            g = rng.normal(0.0, 9.81, 3)
            moon = pin.Model(model)
            moon.gravity = pin.Motion(g, np.zeros(3))
            ref = pin.rnea(moon, moon.createData(), q, v, a)
            np.testing.assert_allclose(sm.rnea(q, v, a, gravity=g), ref, rtol=0, atol=RNEA_TOL)
            f = sym.numeric(sm.rnea_function(gravity=g))
            np.testing.assert_allclose(f(q, v, a), ref, rtol=0, atol=RNEA_TOL)
            np.testing.assert_allclose(
                sm.rnea(q, v, a, gravity=[0, 0, 0]),
                ref - pin.computeGeneralizedGravity(moon, moon.createData(), q),
                rtol=0,
                atol=1e-9,
            )


def test_rnea_takes_symbols_and_goes_into_an_nlp(robots):
    robot = get(robots, "puma560")
    sm = sym.mirror(robot)
    model, data = robot.model, robot.model.createData()
    q, v, a = (ca.SX.sym(k, robot.nv) for k in "qva")
    tau = sm.rnea(q, v, a)
    assert isinstance(tau, ca.SX) and tau.shape == (robot.nv, 1)
    # τ is linear in a with slope M(q); SX gravity is symbolic too.
    np.testing.assert_allclose(
        ca.Function("M", [q], [ca.jacobian(tau, a)])(robot.configuration("qn")).full(),
        sm.mass_matrix(robot.configuration("qn")),
        atol=1e-12,
    )
    g = ca.SX.sym("g", 3)
    assert ca.depends_on(sm.rnea(q, v, a, gravity=g), g)
    assert ca.depends_on(sm.gravity_torque(gravity=g), g)
    assert isinstance(sm.gravity_torque(), ca.SX) and ca.depends_on(sm.gravity_torque(), sm.q)
    qm = ca.MX.sym("q", robot.nv)
    assert isinstance(sm.rnea(qm, np.zeros(6), np.zeros(6)), ca.MX)
    assert isinstance(sm.mass_matrix(), ca.SX)
    # The least-torque static pose with the tool at a height: an NLP on the RNEA expression.
    tau_g = sm.gravity_torque()
    nlp = {"x": sm.q, "f": ca.sumsqr(tau_g), "g": sm.position()[2]}
    opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes"}
    solver = ca.nlpsol("static", "ipopt", nlp, opts)
    res = solver(x0=robot.configuration("qn"), lbx=sm.lower, ubx=sm.upper, lbg=0.3, ubg=0.3)
    assert solver.stats()["success"]
    q_opt = res["x"].full()[:, 0]
    g_opt = pin.computeGeneralizedGravity(model, data, q_opt)
    g_qn = pin.computeGeneralizedGravity(model, data, robot.configuration("qn"))
    assert np.linalg.norm(g_opt) < np.linalg.norm(g_qn)
    np.testing.assert_allclose(float(res["f"]), g_opt @ g_opt, rtol=1e-9)


@needs_cc
def test_compiled_rnea_matches(robots, monkeypatch, tmp_path):
    monkeypatch.setenv("MANIP_CACHE_DIR", str(tmp_path))
    robot = get(robots, "erd:ur5")
    sm = sym.mirror(robot)
    f = sm.rnea_function(backend="compiled")
    assert f is not sm.rnea_function() and f is sm.rnea_function(backend="auto")
    fn, g = sym.numeric(f), sym.numeric(sm.gravity_function(backend="compiled"))
    data = robot.model.createData()
    V, A = random_motion(robot.model, 10, 41)
    for q, v, a in zip(random_q(robot.model, 10, 42), V, A):
        np.testing.assert_allclose(fn(q, v, a), pin.rnea(robot.model, data, q, v, a), atol=1e-10)
        np.testing.assert_allclose(
            g(q), pin.computeGeneralizedGravity(robot.model, data, q), atol=1e-10
        )


def test_rnea_argument_errors(robots):
    sm = sym.mirror(get(robots, "planar2r"))
    z = np.zeros(2)
    with pytest.raises(InvalidInput, match="rnea: q must have 2 values"):
        sm.rnea(np.zeros(3), z, z)
    with pytest.raises(InvalidInput, match="rnea: a must have 2 values"):
        sm.rnea(z, z, np.zeros((2, 2)))
    with pytest.raises(InvalidInput, match="gravity must be 3 values"):
        sm.rnea(z, z, z, gravity=[0, 9.81])
    with pytest.raises(InvalidInput, match=r"f_ext must hold one 6-vector per joint \(3"):
        sm.rnea(z, z, z, f_ext=np.zeros((2, 6)))
    with pytest.raises(InvalidInput, match="cannot mix SX and MX"):
        sm.rnea(ca.SX.sym("q", 2), ca.MX.sym("v", 2), z)
    with pytest.raises(InvalidInput, match="gravity must be numbers"):
        sm.rnea_function(gravity=ca.SX.sym("g", 3))
    with pytest.raises(InvalidInput, match="unknown backend"):
        sm.rnea_function(backend="fast")
    with pytest.raises(InvalidInput, match="tau must have 2 values"):
        sm.forward_dynamics(z, z, np.zeros(3))


def test_rnea_includes_rotor_inertias(robots):
    model = pin.Model(get(robots, "puma560").model)
    model.armature = np.array([0.784, 2.325, 0.577, 0.191, 0.171, 0.194])  # PUMA Jm·G² [kg·m²]
    assert rnea_error(model, random_q(model, 10, seed=51), seed=52) < RNEA_TOL
    sm, data = sym.SymbolicModel(model), model.createData()
    q = random_q(model, 1, seed=53)[0]
    np.testing.assert_allclose(sm.mass_matrix(q), pin.crba(model, data, q), atol=1e-12)
