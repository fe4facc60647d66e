"""Kinds of singularity: boundary or interior, spherical wrists, wrist, elbow, shoulder."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

import manip
from manip.description import catalog
from manip.kinematics.jacobians import jacobian
from manip.singularity import analyse, has_spherical_wrist, wrist_centre, wrist_factors


def test_two_link_stretched_and_folded_are_boundary_singularities(planar2r):
    for t2 in (0.0, math.pi):
        s = analyse(planar2r, [0.3, t2])
        assert s.singular and s.kinds == ["boundary"]
        # the lost direction is radial: along the arm
        u = np.array(s.lost_directions[0])
        assert abs(u @ [math.cos(0.3), math.sin(0.3)]) == pytest.approx(1.0, abs=1e-9)
        # the null motion moves the joints without moving the tip
        v = np.array(s.null_motions[0])
        assert np.abs(jacobian(planar2r, [0.3, t2])[:2] @ v).max() < 1e-12


def test_puma_has_a_spherical_wrist_and_its_centre(puma):
    assert has_spherical_wrist(puma)
    assert not has_spherical_wrist(manip.load("panda"))
    assert not has_spherical_wrist(manip.load("ur5"))
    assert has_spherical_wrist(manip.load("stanford"))
    q = np.random.default_rng(0).uniform(puma.lower, puma.upper)
    # frame {6} sits at the wrist centre for this table
    np.testing.assert_allclose(wrist_centre(puma, q), manip.fk(puma, q)[:3, 3], atol=1e-12)


def test_puma_wrist_singularity_at_theta5_zero(puma):
    q = np.array([0.3, -0.6, 0.2, 0.7, 0.0, -0.4])
    s = analyse(puma, q)
    assert s.singular and "wrist" in s.kinds and "interior" in s.kinds
    assert s.factors["wrist"] == pytest.approx(0.0, abs=1e-15)
    # the null motion turns joints 4 and 6 against each other
    v = np.array(s.null_motions[0])
    np.testing.assert_allclose(np.abs(v), [0, 0, 0, math.sqrt(0.5), 0, math.sqrt(0.5)], atol=1e-9)
    for t5 in (0.1, -0.2, 1.0):
        q[4] = t5
        assert wrist_factors(puma, q)["wrist"] == pytest.approx(-math.sin(t5), abs=1e-12) or (
            wrist_factors(puma, q)["wrist"] == pytest.approx(math.sin(t5), abs=1e-12)
        )
        assert not analyse(puma, q).singular or abs(t5) < 1e-9


def test_puma_elbow_singularity_is_a_boundary(puma):
    q = np.array([0.1, 0.2, 0.0, 0.3, 0.5, 0.0])

    def elbow(t3):
        q[2] = t3
        return wrist_factors(puma, q)["elbow"]

    # stretched: θ3 = −90° + atan(a3/d4); folded: θ3 = 90° + atan(a3/d4)
    offset = math.atan2(catalog.PUMA560_A3, catalog.PUMA560_D4)
    for guess in (-math.pi / 2, math.pi / 2):
        t3 = brentq(elbow, guess - 0.2, guess + 0.2, xtol=1e-15)
        assert t3 == pytest.approx(guess + offset, abs=1e-12)
        q[2] = t3
        s = analyse(puma, q)
        assert s.singular and s.kinds[0] == "boundary" and "elbow" in s.kinds


def test_puma_shoulder_singularity(puma):
    q = np.array([0.0, -2.0, -0.5, 0.3, 0.5, 0.0])

    def shoulder(t2):
        q[1] = t2
        return wrist_factors(puma, q)["shoulder"]

    q[1] = brentq(shoulder, -2.5, -1.5, xtol=1e-15)
    # the wrist centre is as close to axis 1 as the offset d3 allows
    w = wrist_centre(puma, q)
    assert math.hypot(w[0], w[1]) == pytest.approx(catalog.PUMA560_D3, abs=1e-9)
    s = analyse(puma, q)
    assert s.singular and "shoulder" in s.kinds and s.kinds[0] == "boundary"
