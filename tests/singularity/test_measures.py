"""Task spaces, singular-value measures (one Jacobian and batches) and ellipsoids."""

from __future__ import annotations

import math

import numpy as np
import pytest

import manip
from manip.description import catalog
from manip.kinematics.jacobians import jacobian
from manip.singularity import analyse, batch_measures, default_task, ellipsoids, measures_of

L1, L2 = catalog.PLANAR2R_L1, catalog.PLANAR2R_L2


def test_default_task_spaces():
    expected = {
        "planar2r": "planar-position",
        "planar3r": "planar",
        "puma560": "full",
        "panda": "full",
        "rpr": "position",
        "scara": "position",
    }
    for name, task in expected.items():
        assert default_task(manip.load(name)) == task, name


def test_measures_of_a_known_matrix():
    J = np.diag([3.0, 2.0, 0.5])
    m = measures_of(J)
    assert m.singular_values == [3.0, 2.0, 0.5]
    assert m.rank == 3 and m.sigma_min == 0.5 and m.sigma_max == 3.0
    assert m.manipulability == pytest.approx(3.0) and m.det == pytest.approx(3.0)
    assert m.inverse_condition == pytest.approx(0.5 / 3.0)
    tall = measures_of(np.ones((3, 2)))  # more task rows than joints: always singular
    assert tall.sigma_min == 0.0 and tall.manipulability == 0.0 and tall.det is None


def test_two_link_measures_follow_det_l1_l2_s2(planar2r):
    for t1, t2 in [(0.2, 0.4), (1.0, -2.0), (-2.5, 1.4)]:
        s = analyse(planar2r, [t1, t2])
        assert s.task == "planar-position" and not s.singular
        assert s.measures.det == pytest.approx(L1 * L2 * math.sin(t2), abs=1e-15)
        assert s.measures.manipulability == pytest.approx(L1 * L2 * abs(math.sin(t2)), abs=1e-15)
        J = jacobian(planar2r, [t1, t2])[:2]
        np.testing.assert_allclose(s.measures.singular_values, np.linalg.svd(J, compute_uv=False))


def test_ellipsoids(planar2r):
    q = [0.3, 1.2]
    vel, force = ellipsoids(planar2r, q)
    J = jacobian(planar2r, q)[:2]
    np.testing.assert_allclose(vel.radii, np.linalg.svd(J, compute_uv=False))
    np.testing.assert_allclose(force.radii, 1 / vel.radii)
    # the velocity ellipsoid's axes are J's left singular vectors: J Jᵀ = U Σ² Uᵀ
    np.testing.assert_allclose(vel.axes @ np.diag(vel.radii**2) @ vel.axes.T, J @ J.T, atol=1e-14)
    vel, force = ellipsoids(planar2r, [0.3, 0.0])
    assert force.radii[-1] == math.inf


def test_batch_measures_equal_single_ones(puma):
    Q = np.random.default_rng(1).uniform(puma.lower, puma.upper, size=(50, 6))
    batch = batch_measures(puma, Q)
    for k in range(0, 50, 7):
        single = analyse(puma, Q[k]).measures
        assert batch["sigma_min"][k] == pytest.approx(single.sigma_min, abs=1e-12)
        assert batch["manipulability"][k] == pytest.approx(single.manipulability, abs=1e-12)
        assert batch["det"][k] == pytest.approx(single.det, abs=1e-12)
