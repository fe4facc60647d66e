"""Rotations and pose errors in CasADi: ``log3`` near 0 and π, rotation and pose errors,
and the pose error's Jacobian as the derivative along the tangent."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest
from models import random_q, unit

import manip.symbolic as sym
from manip.errors import InvalidInput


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
    for robot in (arm_with_base, robots["panda"]):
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
