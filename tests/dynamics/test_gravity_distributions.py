"""manip.dynamics.gravity_distributions: seeded distributions of gravity torques against the
effort limits, and distributions too large to compute."""

from __future__ import annotations

import json

import numpy as np
import pytest
from refusals import refused

import manip.dynamics as dyn
from manip.errors import InvalidInput


def test_gravity_distribution_is_seeded_and_compares_with_limits(robots):
    robot = robots["ur5"]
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


def test_huge_gravity_distributions_are_refused_at_once(robots):
    robot = robots["puma560"]
    refused(lambda: dyn.gravity_distribution(robot, 10**12), "gravity distribution")
