"""Volumes that converge: the corrected estimate and its error bar against closed forms, and the
sampling that keeps going until the estimate is stable (or says it is not).

The analytic cases (``workspace.arms``): the planar 2R annulus, the planar arm with θ1 limited to
a quarter turn, the spherical RRP shell and the cylindrical RPP shell. Each is run at sample
counts where the plain occupancy estimate is far off (empty cells inside) and where it is not;
the stated error bar (``volume_error``) must contain the truth at each, and be tight enough to
mean something.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from manip.errors import InvalidInput, ResourceLimitExceeded
from manip.safety import resource_limits
from manip.workspace import WorkspaceOptions, compute_workspace
from manip.workspace.estimate import estimate_volume, occupancy_estimate
from workspace.arms import (
    annulus_area,
    cylinder_volume,
    cylindrical_rpp,
    quarter_area,
    quarter_arm,
    shell_volume,
    spherical_rrp,
)

QUIET = {"progress": False, "manipulability": False}
SHELL = (0.2, 0.5)
CYLINDER = ((0.0, 0.4), (0.2, 0.5))


@pytest.fixture(scope="module")
def shell():
    return spherical_rrp(*SHELL)


@pytest.fixture(scope="module")
def cylinder():
    return cylindrical_rpp(*CYLINDER)


def check_contains(w, exact: float, *, bar: float) -> float:
    """The estimate's error bar holds ``exact`` and is at most ``bar`` (relative); returns the
    relative error."""
    error = w.measure - exact
    assert abs(error) <= w.volume_error, (w.samples, w.measure, exact, w.volume_error)
    assert w.volume_error <= bar * exact, (w.volume_error / exact, bar)
    assert w.volume_error == pytest.approx(w.discretisation_error + w.sampling_error)
    return error / exact


# ---------------------------------------------------------------------- the estimator itself
def test_estimator_on_points_drawn_in_a_ball():
    """Points uniform in a ball of radius 0.3 m at ≈ 1.2 per 1 cm cell: the plain estimate
    misses 30 % of the cells; the corrected one holds the volume within its bar."""
    rng = np.random.default_rng(5)
    radius, r, n = 0.3, 0.01, 140_000
    exact = 4 / 3 * math.pi * radius**3
    p = rng.normal(size=(n, 3))
    p *= (radius * rng.random(n) ** (1 / 3) / np.linalg.norm(p, axis=1))[:, None]
    edges = np.arange(-0.34, 0.3401, r)
    counts, _ = np.histogramdd(p, bins=[edges] * 3)
    counts = counts.astype(np.int64)
    est = estimate_volume(counts, r**3)
    plain, occupied, boundary = occupancy_estimate(counts > 0, r**3)
    assert (est.occupancy, est.occupied, est.boundary) == (plain, occupied, boundary)
    assert plain < 0.75 * exact
    assert abs(est.volume - exact) <= est.error <= 0.03 * exact
    assert est.volume == pytest.approx(est.interior + est.ratio + est.measured)
    # Ten times the points: every cell is hit and measured by its occupancy, whose bar (the
    # discretisation) still holds the truth.
    q = rng.normal(size=(10 * n, 3))
    q *= (radius * rng.random(10 * n) ** (1 / 3) / np.linalg.norm(q, axis=1))[:, None]
    dense = estimate_volume(np.histogramdd(q, bins=[edges] * 3)[0].astype(np.int64), r**3)
    assert dense.ratio == 0.0 and dense.volume == pytest.approx(dense.occupancy, rel=1e-3)
    assert abs(dense.volume - exact) <= dense.error <= 0.03 * exact


def test_estimator_edge_cases():
    empty = estimate_volume(np.zeros((8, 8, 8), dtype=np.int64), 1e-6)
    assert empty.volume == empty.error == empty.occupancy == 0.0
    one = np.zeros((8, 8), dtype=np.int64)
    one[3, 4] = 5
    est = estimate_volume(one, 1e-4)  # a single pixel: no interior to fit to, occupancy
    assert est.volume == pytest.approx(0.5e-4) and est.ratio == 0.0
    full = np.full((16, 16, 16), 50, dtype=np.int64)  # a grid full of samples, edges included
    est = estimate_volume(full, 1.0)
    assert est.interior > 0 and est.volume == pytest.approx(est.occupancy, rel=0.05)


# ---------------------------------------------------------------------- analytic answers
def test_annulus(planar2r):
    exact = annulus_area()
    sparse = compute_workspace(planar2r, samples=30_000, resolution=0.01, **QUIET)
    plain = sparse.occupancy_estimate
    assert plain < 0.8 * exact  # 20 % of the pixels inside stay empty
    check_contains(sparse, exact, bar=0.06)
    dense = compute_workspace(planar2r, samples=400_000, resolution=0.005, **QUIET)
    assert abs(check_contains(dense, exact, bar=0.015)) < 0.01


def test_planar_arm_with_a_quarter_turn():
    robot = quarter_arm()
    exact = quarter_area()
    sparse = compute_workspace(robot, samples=30_000, resolution=0.01, **QUIET)
    assert sparse.occupancy_estimate < 0.9 * exact
    check_contains(sparse, exact, bar=0.04)
    dense = compute_workspace(robot, samples=400_000, resolution=0.005, **QUIET)
    assert abs(check_contains(dense, exact, bar=0.015)) < 0.01


def test_spherical_shell(shell):
    exact = shell_volume(*SHELL)
    w = compute_workspace(shell, samples=300_000, resolution=0.02, **QUIET)
    assert w.occupancy_estimate < 0.85 * exact  # the outer equator is sampled sparsely
    assert abs(check_contains(w, exact, bar=0.12)) < 0.03
    assert w.estimate_parts["ratio"] > 0  # the sparse surface was measured by the ratio
    w = compute_workspace(shell, samples=1_000_000, resolution=0.02, **QUIET)
    assert abs(check_contains(w, exact, bar=0.05)) < 0.02


@pytest.mark.slow
def test_spherical_shell_of_the_issue(shell):
    """3 M samples at 1 cm: the plain estimate is 11 % low and outside its own bar (issue 12);
    the corrected one is within 1 %, and the truth within its bar."""
    exact = shell_volume(*SHELL)
    w = compute_workspace(shell, samples=3_000_000, resolution=0.01, **QUIET)
    assert w.occupancy_estimate == pytest.approx(0.4365, abs=5e-4)
    assert abs(check_contains(w, exact, bar=0.02)) < 0.01


def test_cylindrical_shell(cylinder):
    exact = cylinder_volume(*CYLINDER)
    w = compute_workspace(cylinder, samples=100_000, resolution=0.02, **QUIET)
    assert w.occupancy_estimate < 0.9 * exact
    assert abs(check_contains(w, exact, bar=0.06)) < 0.03
    w = compute_workspace(cylinder, samples=1_000_000, resolution=0.02, **QUIET)
    assert abs(check_contains(w, exact, bar=0.07)) < 0.015


# ---------------------------------------------------------------------- tolerance
def test_tolerance_converges_and_repeats(shell):
    exact = shell_volume(*SHELL)
    opts = WorkspaceOptions(samples=100_000, resolution=0.02, tolerance=0.02, seed=3, **QUIET)
    w = compute_workspace(shell, opts)
    assert w.converged is True and w.stopped_by == "tolerance" and w.tolerance == 0.02
    assert abs(w.last_change) <= 0.02
    assert w.samples in (200_000, 400_000, 800_000, 1_600_000, 3_200_000)
    assert abs(w.measure - exact) <= w.volume_error
    rows = w.convergence.by_samples
    assert rows[-1].samples == w.samples and rows[-1].volume == w.volume
    assert [r.samples for r in rows[:5]] == [6_250, 12_500, 25_000, 50_000, 100_000]
    assert w.convergence.samples_change == w.last_change
    d = w.to_dict()
    assert d["converged"] is True and d["stopped_by"] == "tolerance"
    assert d["settings"]["tolerance"] == 0.02 and d["samples"] == w.samples
    assert compute_workspace(shell, opts).to_dict() == d  # the same seed, the same result
    # The configurations are those of a plain run with the final count.
    fixed = compute_workspace(shell, opts, tolerance=None, samples=w.samples)
    assert np.array_equal(fixed.counts, w.counts) and fixed.volume == w.volume
    assert fixed.converged is None and fixed.stopped_by is None


def test_a_tight_tolerance_with_a_small_cap_is_not_converged(planar2r):
    w = compute_workspace(
        planar2r, samples=2_000, resolution=0.005, tolerance=1e-4, max_samples=9_000, **QUIET
    )
    assert w.converged is False and w.stopped_by == "max_samples"
    assert w.samples == 9_000  # 2 000, 4 000, 8 000, then the cap
    assert [r.samples for r in w.convergence.by_samples][-3:] == [4_000, 8_000, 9_000]
    assert w.last_change is not None and abs(w.last_change) > 1e-4
    assert w.last_change == pytest.approx((w.area - w.convergence.by_samples[-2].volume) / w.area)
    d = w.to_dict()
    assert d["converged"] is False and d["last_change"] == w.last_change


def test_a_time_cap_stops_the_run(planar2r):
    w = compute_workspace(
        planar2r,
        samples=20_000,
        resolution=0.002,
        tolerance=1e-6,
        max_samples=10**8,
        max_time=0.5,
        chunk=4096,
        **QUIET,
    )
    assert w.converged is False and w.stopped_by == "max_time"
    assert 20_000 <= w.samples < 10**8 and w.timing["total"] < 5.0
    assert w.last_change is not None and w.convergence.by_samples[-1].samples == w.samples


def test_a_fixed_run_reports_its_last_change(planar2r):
    w = compute_workspace(planar2r, samples=50_000, resolution=0.02, convergence=False, **QUIET)
    assert w.convergence is None and w.tolerance is None and w.converged is None
    assert w.last_change is not None  # from N/2 to N, always measured
    assert w.sampling_error >= abs(w.last_change) * w.area


# ---------------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    "overrides, message",
    [
        ({"tolerance": 0.0}, "tolerance .* must be > 0"),
        ({"tolerance": -0.01}, "tolerance .* must be > 0"),
        ({"tolerance": 2.0}, "tolerance is a relative change, at most 1"),
        ({"tolerance": float("nan")}, "tolerance .* must be finite"),
        ({"tolerance": "1%"}, "tolerance .* must be a number"),
        ({"tolerance": True}, "tolerance .* must be a number"),
        ({"max_samples": 1000}, "max_samples caps a run with a tolerance"),
        ({"max_time": 10.0}, "max_time caps a run with a tolerance"),
        ({"tolerance": 0.01, "samples": 5000, "max_samples": 100}, "must be at least samples"),
        ({"tolerance": 0.01, "max_samples": 2.5}, "max_samples must be an integer"),
        ({"tolerance": 0.01, "max_time": 0.0}, "max_time \\[s\\] must be > 0"),
        ({"tolerance": 0.01, "max_time": float("inf")}, "max_time \\[s\\] must be finite"),
        ({"tolerance": 0.01, "max_time": "1h"}, "max_time \\[s\\] must be a number"),
    ],
)
def test_bad_caps(planar2r, overrides, message):
    with pytest.raises(InvalidInput, match=message):
        compute_workspace(planar2r, **overrides)


def test_the_sample_cap_meets_the_limits_in_force(planar2r):
    with pytest.raises(ResourceLimitExceeded, match="workspace samples"):
        compute_workspace(planar2r, samples=1000, tolerance=0.01, max_samples=10**12, **QUIET)
    with resource_limits(samples=10_000), pytest.raises(ResourceLimitExceeded):
        compute_workspace(planar2r, samples=1000, tolerance=0.01, **QUIET)  # 32 × 1000


# ---------------------------------------------------------------------- command line
def test_command_line_says_not_converged(capsys):
    """``manip workspace --tolerance``: converged, exit 0; a cap first, the output and one
    warning line say "not converged" with the last change, exit 1; bad caps, exit 2."""
    from command_line import assert_one_line_error, run

    base = ["workspace", "planar2r", "--resolution", "0.005", "--quiet"]
    code, out, err = run(capsys, *base, "--samples", "20000", "--tolerance", "0.05")
    assert code == 0 and "converged at" in out and "NOT CONVERGED" not in out and not err
    code, out, err = run(
        capsys, *base, "--samples", "2000", "--tolerance", "1e-9", "--sample-cap", "9000"
    )
    assert code == 1 and "NOT CONVERGED" in out and "9,000 samples" in out
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "not converged" in lines[0] and "last change" in lines[0]
    code, out, err = run(
        capsys, *base, "--samples", "2000", "--tolerance", "1e-9", "--sample-cap", "9000",
        "--json",
    )
    data = json.loads(out)
    assert code == 1 and data["converged"] is False and data["stopped_by"] == "max_samples"
    assert data["last_change"] is not None and data["samples"] == 9000
    code, out, err = run(capsys, *base, "--samples", "5000", "--sample-cap", "100")
    assert_one_line_error(code, out, err, "--sample-cap", "--tolerance")
    code, out, err = run(capsys, *base, "--tolerance", "0")
    assert_one_line_error(code, out, err, "--tolerance")
