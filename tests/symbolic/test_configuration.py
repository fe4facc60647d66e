"""Configuration-space operations of the mirror against Pinocchio: ``integrate`` and
``difference`` (series branches, non-unit pairs, symbolic inputs, unsupported joints)."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest
from models import random_q

import manip.symbolic as sym
from manip.errors import InvalidInput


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


def test_integrate_needs_every_joint_supported(every_joint_unaligned_z):
    sm = sym.mirror(every_joint_unaligned_z)
    with pytest.raises(InvalidInput, match="'ball'.*Spherical"):
        sm.integrate(sm.neutral(), np.zeros(sm.nv))
