"""Bad arguments are InvalidInput; huge requests are refused before any work."""

from __future__ import annotations

import numpy as np
import pytest
from refusals import refused

import manip
from manip.errors import InvalidInput
from manip.safety import resource_limits
from manip.singularity import (
    analyse,
    batch_measures,
    distribution,
    ellipsoids,
    measures_of,
    nearest_singularity,
    singularity_map,
    wrist_centre,
)


def test_bad_input(puma):
    with pytest.raises(InvalidInput, match="unknown task space 'planr'"):
        analyse(puma, np.zeros(6), task="planr")
    with pytest.raises(InvalidInput, match="6 joint values"):
        analyse(puma, np.zeros(4))
    with pytest.raises(InvalidInput, match="finite"):
        analyse(puma, [0, 0, np.nan, 0, 0, 0])
    with pytest.raises(InvalidInput, match="two different indices"):
        singularity_map(puma, (1, 1))
    with pytest.raises(InvalidInput, match="two different indices"):
        singularity_map(puma, (0, 6))
    with pytest.raises(InvalidInput, match="at least 3"):
        singularity_map(puma, (0, 1), resolution=2)
    with pytest.raises(InvalidInput, match="no spherical wrist"):
        wrist_centre(manip.load("panda"), np.zeros(7))


def test_huge_maps_and_distributions_are_refused_at_once(puma):
    refused(
        lambda: singularity_map(puma, (1, 2), resolution=100_000),
        "10,000,000,000 grid points \\(a 100,000×100,000 singularity map\\)",
    )
    refused(lambda: singularity_map(puma, (1, 2), resolution=(3, 10**12)), "grid points")
    with resource_limits(samples=1e11):
        exc = refused(
            lambda: singularity_map(puma, (1, 2), resolution=100_000),
            "100,000×100,000 singularity map would need ≈ .* TiB of memory",
        )
        assert exc.option == "memory"
    refused(lambda: distribution(puma, samples=10**12), "configurations of the singularity")
    refused(lambda: nearest_singularity(puma, np.zeros(6), restarts=10**9), "Jacobian evaluations")
    with resource_limits(memory="1M"):
        refused(lambda: singularity_map(puma, (1, 2), resolution=200), "of memory")
        refused(lambda: batch_measures(puma, np.zeros((20_000, 6))), "measures at 20,000")


def test_bad_arguments_elsewhere_are_invalid_input(puma):
    with pytest.raises(InvalidInput, match="joints must be two joint indices"):
        singularity_map(puma, (1.5, 2))
    with pytest.raises(InvalidInput, match="samples must be an integer"):
        distribution(puma, samples=2.5)
    with pytest.raises(InvalidInput, match="seed must be at least 0"):
        distribution(puma, samples=10, seed=-1)
    with pytest.raises(InvalidInput, match="restarts must be an integer"):
        nearest_singularity(puma, np.zeros(6), restarts="many")
    with pytest.raises(InvalidInput, match="Q \\(configurations\\) must be real"):
        batch_measures(puma, np.zeros((3, 6)) + 1j)
    with pytest.raises(InvalidInput, match="Q must have shape"):
        batch_measures(puma, np.zeros((3, 4)))
    with pytest.raises(InvalidInput, match="J must have shape"):
        measures_of(np.zeros(3))
    with pytest.raises(InvalidInput, match="tol must be > 0"):
        ellipsoids(puma, np.zeros(6), tol=-1.0)
