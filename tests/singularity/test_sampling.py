"""Measures over the joint space (distributions) and the nearest-singularity search."""

from __future__ import annotations

import numpy as np
import pytest

from manip.description import catalog
from manip.singularity import batch_measures, distribution, nearest_singularity

L1, L2 = catalog.PLANAR2R_L1, catalog.PLANAR2R_L2


def test_distribution(planar2r):
    d = distribution(planar2r, samples=20_000, seed=3, near_tol=0.05)
    # inverse condition of the 2R depends on θ2 only; compare the fraction near singularity
    # with the same computation done directly.
    rng = np.random.default_rng(3)
    Q = rng.uniform(planar2r.lower, planar2r.upper, size=(20_000, 2))
    direct = batch_measures(planar2r, Q)["inverse_condition"]
    assert d.fraction_near == pytest.approx(float(np.mean(direct < 0.05)))
    assert 0.0 < d.fraction_near < 0.2
    assert d.percentiles["manipulability"]["100"] <= L1 * L2 + 1e-12
    assert sum(d.histograms["sigma_min"][0]) == 20_000
    again = distribution(planar2r, samples=20_000, seed=3, near_tol=0.05)
    assert again.to_dict() == d.to_dict()


def test_nearest_singularity_of_the_puma_wrist(puma):
    q = np.array([0.1, -0.4, 0.2, 0.3, 0.3, 0.2])
    found = nearest_singularity(puma, q)
    assert found.success and found.report.singular
    assert found.distance <= 0.3 + 1e-6  # θ5 → 0 is 0.3 away
    assert "wrist" in found.report.kinds
