"""Inverse dynamics of the mirror against Pinocchio: RNEA with external forces and rotor
inertias, every supported joint family, mass matrix, forward dynamics, gravity, symbols in an
NLP, compiled evaluation and argument errors."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest
from compilers import needs_cc
from models import ROBOTS, random_q

import manip.symbolic as sym
from manip.errors import InvalidInput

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
    robot = robots[name]
    worst = rnea_error(robot.model, random_q(robot.model, 20, seed=11), seed=12)
    assert worst < RNEA_TOL


def test_rnea_with_every_supported_joint_family(every_joint_unaligned_z, arm_with_base):
    # The planar base carrying continuous and unaligned joints (URDF through appendModel), and
    # the hand-built model with every supported type (its spherical branch removed), on unit and
    # non-unit (cos, sin) pairs (used as given, as Pinocchio does).
    robot = every_joint_unaligned_z
    full = without_joint(robot.model, "ball")
    for model in (arm_with_base.model, full):
        for seed, unit_pairs in ((21, True), (22, False)):
            Q = random_q(model, 15, seed=seed, unit=unit_pairs)
            assert rnea_error(model, Q, seed=seed + 100) < RNEA_TOL
    with pytest.raises(InvalidInput, match="'ball'.*Spherical"):
        sym.mirror(robot).rnea(np.zeros(robot.nq), np.zeros(robot.nv), np.zeros(robot.nv))


def test_mass_matrix_forward_dynamics_and_gravity_option(robots, arm_with_base):
    for model in (
        robots["erd:panda"].model,
        robots["stanford"].model,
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
    robot = robots["puma560"]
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
    robot = robots["erd:ur5"]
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
    sm = sym.mirror(robots["planar2r"])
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
    model = pin.Model(robots["puma560"].model)
    model.armature = np.array([0.784, 2.325, 0.577, 0.191, 0.171, 0.194])  # PUMA Jm·G² [kg·m²]
    assert rnea_error(model, random_q(model, 10, seed=51), seed=52) < RNEA_TOL
    sm, data = sym.SymbolicModel(model), model.createData()
    q = random_q(model, 1, seed=53)[0]
    np.testing.assert_allclose(sm.mass_matrix(q), pin.crba(model, data, q), atol=1e-12)
