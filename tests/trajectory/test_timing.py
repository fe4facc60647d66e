"""Time-optimal path timing (manip.trajectory.timing)."""

from __future__ import annotations

import ctypes
import json
import math
import re

import numpy as np
import pinocchio as pin
import pytest
from refusals import refused

from manip.dynamics import Payload
from manip.errors import InvalidInput, ResourceLimitExceeded
from manip.safety import resource_limits
from manip.trajectory import timing as timing_module
from manip.trajectory.base import Limits, PiecewisePolynomial, TimeParameterized
from manip.trajectory.timing import (
    TimingInfeasible,
    chord_length_path,
    compiled,
    path_dynamics,
    time_optimal,
    time_optimal_through,
)

#: Grid-dependent tolerance of the limits between grid points with ``dense=False``, at 500
#: intervals (the error shrinks as O(Δ²); measured ≤ 3e-4 on these paths).
BETWEEN_GRID_POINTS = 1e-3


def _compiled_available() -> bool:
    return timing_module.compiled_available()


BACKENDS = [
    "numpy",
    pytest.param(
        "compiled",
        marks=pytest.mark.skipif(
            not _compiled_available(), reason="no C compiler for the compiled TOPP passes"
        ),
    ),
]


def limits(dof: int, v: float | np.ndarray, a: float | np.ndarray, effort=np.inf) -> Limits:
    inf = np.full(dof, np.inf)
    return Limits(
        -inf,
        inf,
        np.broadcast_to(v, (dof,)),
        np.broadcast_to(a, (dof,)),
        inf,
        np.broadcast_to(effort, (dof,)),
    )


def line(q0: np.ndarray, q1: np.ndarray) -> PiecewisePolynomial:
    """q(s) = q0 + s (q1 − q0), s ∈ [0, 1]."""
    return PiecewisePolynomial([0.0, 1.0], np.stack([q1 - q0, q0])[:, None, :])


def lspb_duration(d: np.ndarray, v: np.ndarray, a: np.ndarray) -> float:
    """Fastest rest-to-rest motion along s ∈ [0, 1] of q0 + s d (closed form)."""
    moving = np.abs(d) > 0
    sv = np.min(v[moving] / np.abs(d[moving]))
    sa = np.min(a[moving] / np.abs(d[moving]))
    if sv**2 >= sa:  # triangle: accelerate to the middle, brake
        return 2.0 / math.sqrt(sa)
    return 1.0 / sv + sv / sa


@pytest.fixture(scope="module")
def spline_path() -> PiecewisePolynomial:
    rng = np.random.default_rng(3)
    return chord_length_path(rng.uniform(-2.0, 2.0, size=(8, 7)))


# ---------------------------------------------------------------------- known answers
@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize(
    "v, a",
    [
        (np.array([1.0, 2.0, 0.5]), np.array([2.0, 3.0, 4.0])),  # trapezoid (cruise phase)
        (np.array([10.0, 20.0, 5.0]), np.array([0.5, 1.0, 0.3])),  # triangle
    ],
)
def test_straight_line_is_lspb(backend: str, v: np.ndarray, a: np.ndarray) -> None:
    q0, q1 = np.array([0.1, -0.4, 1.0]), np.array([1.3, 0.8, 0.2])
    inf = np.full(3, np.inf)
    lim = Limits(-inf, inf, v, a, inf, inf)
    result = time_optimal(line(q0, q1), lim, grid=1000, backend=backend)
    expected = lspb_duration(q1 - q0, v, a)
    assert result.duration == pytest.approx(expected, rel=1e-3)
    assert result.backend == backend
    traj = result.trajectory
    np.testing.assert_allclose(traj.start, q0, atol=1e-12)
    np.testing.assert_allclose(traj.end, q1, atol=1e-9)
    check = traj.check_limits(lim, samples=4001)
    # a straight line: limits hold exactly between grid points (x linear in s, q'' = 0)
    assert check.ratios["velocity"].max() <= 1 + 1e-9
    assert check.ratios["acceleration"].max() <= 1 + 1e-9


def test_corners_stop_and_each_piece_is_lspb() -> None:
    """A polyline path: the arm must stop at every corner, so the time is the sum of the
    rest-to-rest times of the straight pieces."""
    W = np.array([[0.0, 0.0], [1.0, 0.5], [0.2, 1.5], [1.0, 1.0]])
    s = np.arange(W.shape[0], dtype=float)
    c = np.stack([np.diff(W, axis=0), W[:-1]])  # unit parameter per piece
    path = PiecewisePolynomial(s, c)
    v, a = np.array([1.0, 0.8]), np.array([2.0, 1.0])
    result = time_optimal(path, limits(2, v, a), grid=900)
    expected = sum(lspb_duration(d, v, a) for d in np.diff(W, axis=0))
    assert result.duration == pytest.approx(expected, rel=2e-3)
    at_corners = np.searchsorted(result.s, [1.0, 2.0])
    np.testing.assert_allclose(result.s[at_corners], [1.0, 2.0])
    assert np.all(result.sd[at_corners] == 0.0)
    check = result.trajectory.check_limits(limits(2, v, a), samples=6001)
    assert check.ok, check.violations()


# ---------------------------------------------------------------------- general paths
@pytest.mark.parametrize("backend", BACKENDS)
def test_limits_respected_between_grid_points(spline_path, backend: str) -> None:
    v = np.array([2.0, 2.0, 2.0, 2.0, 2.5, 2.5, 2.5])
    a = np.array([5.0, 4.0, 6.0, 5.0, 8.0, 8.0, 8.0])
    lim = limits(7, v, a)
    result = time_optimal(spline_path, lim, grid=500, backend=backend)
    check = result.trajectory.check_limits(lim, samples=20001)
    assert check.ratios["velocity"].max() <= 1 + 1e-12  # dense=True: between them too
    assert check.ratios["acceleration"].max() <= 1 + 1e-12
    grid_only = time_optimal(spline_path, lim, grid=500, backend=backend, dense=False)
    loose = grid_only.trajectory.check_limits(lim, samples=20001)
    assert loose.ratios["acceleration"].max() <= 1 + BETWEEN_GRID_POINTS
    # at the grid points themselves (constant s̈ per interval) the limits hold to rounding
    traj = result.trajectory
    grid_t = result.t
    qd = traj.velocity(grid_t)
    assert np.max(np.abs(qd) / v) <= 1 + 1e-9
    # time optimal: some limit is active almost all the time
    assert result.active_fractions().get("none", 0.0) < 0.02
    # refining the grid changes the duration by O(Δ)
    fine = time_optimal(spline_path, lim, grid=2000, backend=backend)
    assert fine.duration == pytest.approx(result.duration, rel=2e-3)


def test_backends_agree(spline_path) -> None:
    if not _compiled_available():
        pytest.skip("no C compiler for the compiled TOPP passes")
    lim = limits(7, 2.0, 5.0)
    a = time_optimal(spline_path, lim, grid=300, backend="numpy")
    b = time_optimal(spline_path, lim, grid=300, backend="compiled")
    np.testing.assert_allclose(a.sd, b.sd, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(a.controllable, b.controllable, rtol=1e-9, atol=1e-12)
    assert a.active == b.active


def test_result_layout(spline_path) -> None:
    lim = limits(7, 2.0, 5.0)
    result = time_optimal(spline_path, lim, grid=200)
    traj = result.trajectory
    assert isinstance(traj, TimeParameterized)
    assert isinstance(traj.timing, PiecewisePolynomial)
    assert traj.timing.degree == 2
    assert traj.duration == result.duration
    assert result.grid_size == result.s.size - 1 >= 200
    np.testing.assert_allclose(traj.timing.position(result.t)[:, 0], result.s, atol=1e-9)
    np.testing.assert_allclose(
        traj.timing.velocity(result.t[1:-1])[:, 0], result.sd[1:-1], rtol=1e-9
    )
    np.testing.assert_allclose(traj.velocity([0.0, result.duration]), 0.0, atol=1e-12)
    assert result.controllable.shape == (result.s.size, 2)
    assert np.all(result.sd**2 <= result.controllable[:, 1] * (1 + 1e-9) + 1e-12)
    assert result.compute_time > 0
    json.dumps(result.to_dict())
    assert abs(sum(result.active_fractions().values()) - 1.0) < 1e-9


def test_matches_toppra_on_the_same_path(spline_path) -> None:
    ta = pytest.importorskip("toppra")
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    class Wrapped(ta.interpolator.AbstractGeometricPath):
        def __call__(self, ss, order=0):
            out = spline_path.evaluate(ss, order)
            return out[0] if np.isscalar(ss) else out

        @property
        def dof(self):
            return 7

        @property
        def path_interval(self):
            return np.array([0.0, spline_path.duration])

    v, a = np.full(7, 2.0), np.full(7, 5.0)
    ours = time_optimal(spline_path, limits(7, v, a), grid=300, dense=False)  # same problem
    instance = algo.TOPPRA(
        [
            constraint.JointVelocityConstraint(np.stack([-v, v], axis=1)),
            constraint.JointAccelerationConstraint(np.stack([-a, a], axis=1)),
        ],
        Wrapped(),
        gridpoints=ours.s,
        parametrizer="ParametrizeConstAccel",
    )
    theirs = instance.compute_trajectory()
    assert ours.duration == pytest.approx(theirs.duration, rel=1e-6)


# ---------------------------------------------------------------------- torque
def test_path_dynamics_is_rnea(puma) -> None:
    rng = np.random.default_rng(5)
    q = rng.uniform(-1, 1, size=(4, 6))
    qs, qss = rng.normal(size=(2, 4, 6))
    A, B, C = path_dynamics(puma, q, qs, qss)
    sd, sdd = 0.7, -1.3
    for k in range(4):
        tau = pin.rnea(puma.model, puma.data, q[k], qs[k] * sd, qss[k] * sd**2 + qs[k] * sdd)
        np.testing.assert_allclose(A[k] * sdd + B[k] * sd**2 + C[k], tau, atol=1e-10)


def torque_along(robot, traj, t) -> np.ndarray:
    s = traj.sample(t)
    return np.array(
        [pin.rnea(robot.model, robot.data, q, qd, qdd) for q, qd, qdd in zip(s.q, s.qd, s.qdd)]
    )


def test_torque_limit_is_active_and_respected(puma) -> None:
    q0 = np.array([0.0, -0.3, 0.2, 0.0, 0.4, 0.0])
    q1 = np.array([1.2, 0.9, -0.8, 1.0, -0.5, 0.8])
    path = chord_length_path(np.stack([q0, (q0 + q1) / 2 + 0.2, q1]))
    loose = limits(6, 3.0, 20.0)
    free = time_optimal(path, loose, robot=puma, grid=400)
    assert not free.torque  # no finite effort limit: torques play no part
    gravity = np.abs(
        path_dynamics(
            puma, path.position(free.s), path.velocity(free.s), path.acceleration(free.s)
        )[2]
    ).max(axis=0)
    effort = np.maximum(1.5 * gravity, 5.0)
    tight = limits(6, 3.0, 20.0, effort=effort)
    result = time_optimal(path, tight, robot=puma, grid=400)
    assert result.torque
    assert any(name.startswith("torque") for name in result.active)
    assert result.duration > free.duration * 1.05
    t = np.linspace(0.0, result.duration, 4001)
    tau = torque_along(puma, result.trajectory, t)
    assert np.max(np.abs(tau) / effort) <= 1 + 5e-3
    tau_grid = torque_along(puma, result.trajectory, result.t[1:-1])
    assert np.max(np.abs(tau_grid) / effort) <= 1 + 1e-3  # grid points: one-sided s̈


def test_payload_slows_a_torque_limited_motion(puma) -> None:
    path = line(np.zeros(6), np.array([0.5, 0.8, -0.6, 0.0, 0.3, 0.0]))
    base = time_optimal(path, limits(6, 3.0, 20.0, effort=60.0), robot=puma, grid=200)
    heavy = Payload(mass=4.0, com=[0.0, 0.0, 0.05])
    loaded = time_optimal(
        path, limits(6, 3.0, 20.0, effort=60.0), robot=puma, grid=200, payload=heavy
    )
    assert loaded.duration > base.duration
    as_inertia = time_optimal(
        path,
        limits(6, 3.0, 20.0, effort=60.0),
        robot=puma,
        grid=200,
        payload=heavy.spatial_inertia(),
    )
    assert as_inertia.duration == pytest.approx(loaded.duration, rel=1e-12)
    with pytest.raises(InvalidInput, match="payload"):
        time_optimal(path, limits(6, 3.0, 20.0, effort=60.0), robot=puma, payload="heavy")


def test_torque_below_gravity_is_infeasible(puma) -> None:
    path = line(np.zeros(6), np.array([0.3, 0.2, 0.1, 0.0, 0.0, 0.0]))
    result = time_optimal(path, limits(6, 3.0, 20.0, effort=1.0), robot=puma, grid=100)
    assert not result.feasible
    assert result.status == "no-speed"
    assert re.search("no path speed meets the limits at s =", result.reason)
    assert result.s_infeasible == result.s[0]  # gravity needs more than 1 N·m from the start
    assert result.trajectory is None and math.isnan(result.duration)
    assert result.sd.size == result.sdd.size == result.t.size == result.usage.size == 0
    assert result.active == () and result.active_fractions() == {}
    assert result.torque and result.grid_size == 100
    assert np.all(np.isnan(result.controllable))  # the backward pass never started
    out = result.to_dict()
    assert out["feasible"] is False and out["status"] == "no-speed"
    assert out["reason"] == result.reason and out["s_infeasible"] == result.s_infeasible
    assert out["duration"] is None
    json.dumps(out, allow_nan=False)


def test_strict_raises_when_infeasible(puma) -> None:
    path = line(np.zeros(6), np.array([0.3, 0.2, 0.1, 0.0, 0.0, 0.0]))
    tight = limits(6, 3.0, 20.0, effort=1.0)
    with pytest.raises(TimingInfeasible, match="s =") as info:
        time_optimal(path, tight, robot=puma, grid=100, strict=True)
    assert info.value.s == 0.0
    assert info.value.reason == time_optimal(path, tight, robot=puma, grid=100).reason
    waypoints = np.array([np.zeros(6), [0.3, 0.2, 0.1, 0.0, 0.0, 0.0]])
    assert not time_optimal_through(waypoints, tight, robot=puma, grid=100).feasible
    with pytest.raises(TimingInfeasible, match="s ="):
        time_optimal_through(waypoints, tight, robot=puma, grid=100, strict=True)
    with pytest.raises(InvalidInput, match="strict must be True or False"):
        time_optimal(path, tight, robot=puma, strict="yes")


def test_feasible_result_status(spline_path) -> None:
    result = time_optimal(spline_path, limits(7, 2.0, 5.0), grid=200)
    assert result.feasible and result.status == "optimal" and result.reason == ""
    assert math.isnan(result.s_infeasible)
    out = result.to_dict()
    assert out["feasible"] is True and out["status"] == "optimal"
    assert out["s_infeasible"] is None and out["duration"] == result.duration
    json.dumps(out, allow_nan=False)


@pytest.mark.parametrize("backend", BACKENDS)
def test_speeds_the_limits_cannot_meet_are_a_status(backend: str) -> None:
    """End speed 20 over a velocity limit of ṡ ≤ 10: no stage before the end reaches it; the
    same start speed: it is outside the start's controllable set."""
    path = line(np.zeros(2), np.array([0.1, 0.05]))
    lim = limits(2, 1.0, 1.0)
    fast_end = time_optimal(path, lim, grid=100, end_speed=20.0, backend=backend)
    assert not fast_end.feasible and fast_end.status == "cannot-stop"
    assert "cannot be reached at rest from s = 0.99" in fast_end.reason
    assert fast_end.s_infeasible == pytest.approx(0.99)
    # the backward pass filled the controllable sets from the end down to the failure
    assert np.all(np.isnan(fast_end.controllable[:-1]))
    np.testing.assert_allclose(fast_end.controllable[-1], [400.0, 400.0])
    fast_start = time_optimal(path, lim, grid=100, start_speed=20.0, backend=backend)
    assert not fast_start.feasible and fast_start.status == "start-speed"
    assert "controllable range" in fast_start.reason and fast_start.s_infeasible == 0.0
    assert np.all(np.isfinite(fast_start.controllable))
    assert fast_start.backend == fast_end.backend == backend


def test_backends_agree_on_infeasibility(puma) -> None:
    if not _compiled_available():
        pytest.skip("no C compiler for the compiled TOPP passes")
    path = line(np.zeros(6), np.array([0.3, 0.2, 0.1, 0.0, 0.0, 0.0]))
    lim = limits(6, 3.0, 20.0, effort=1.0)
    a = time_optimal(path, lim, robot=puma, grid=100, backend="numpy")
    b = time_optimal(path, lim, robot=puma, grid=100, backend="compiled")
    assert (a.status, a.reason, a.s_infeasible) == (b.status, b.reason, b.s_infeasible)
    np.testing.assert_allclose(a.max_sd, b.max_sd, rtol=1e-9, equal_nan=True)
    short = line(np.zeros(2), np.array([0.1, 0.05]))
    a = time_optimal(short, limits(2, 1.0, 1.0), grid=50, end_speed=20.0, backend="numpy")
    b = time_optimal(short, limits(2, 1.0, 1.0), grid=50, end_speed=20.0, backend="compiled")
    assert a.status == "cannot-stop"
    assert (a.status, a.reason, a.s_infeasible) == (b.status, b.reason, b.s_infeasible)
    np.testing.assert_allclose(a.controllable, b.controllable, rtol=1e-9, equal_nan=True)


# ---------------------------------------------------------------------- compiled passes
def test_compiled_passes_come_from_the_toolchain(fresh_cache, monkeypatch) -> None:
    """Built by toolchain.compile_cached into $MANIP_CACHE_DIR/timing, verified, then found in
    the process and on disk."""
    if not _compiled_available():
        pytest.skip("no C compiler for the compiled TOPP passes")
    from manip.codegen import toolchain

    assert timing_module.kernel_cache_dir() == fresh_cache / "timing"
    built = compiled.build_passes()
    assert built.origin == "built"
    assert built.path.parent == fresh_cache / "timing" and built.path.name.startswith("topp_")
    assert built.flags == toolchain.PORTABLE_FLAGS[0]
    assert compiled.verify_passes(built.value) == ""
    assert compiled.build_passes().origin == "memory"
    monkeypatch.setattr(toolchain, "LIBRARIES", toolchain.LibraryRegistry())
    again = compiled.build_passes()
    assert again.origin == "disk" and again.path == built.path


def test_the_check_rejects_passes_that_disagree_with_numpy() -> None:
    calls = []

    def wrong(N, K, a, b, c, l_, xv, x_start, x_end, lo, hi, xs, Xlo, Xhi):
        calls.append(N)
        for pointer, size in ((lo, N + 1), (hi, N + 1), (xs, N + 1), (Xlo, N), (Xhi, N)):
            np.ctypeslib.as_array((ctypes.c_double * size).from_address(pointer))[:] = 1.0
        return -1

    assert "disagree with numpy" in compiled.verify_passes(wrong)

    def failing(*args):
        return 0

    assert "failed (no-speed) where numpy succeeds" in compiled.verify_passes(failing)
    assert calls


def test_derivative_coefficients_are_the_paths_derivatives(spline_path) -> None:
    from manip.trajectory.timing.grid import derivative_coefficients, piece_values

    s = np.linspace(0.0, spline_path.duration, 97)
    piece = np.clip(np.searchsorted(spline_path.ppoly.x, s, side="right") - 1, 0, 6)
    for order in range(4):
        got = piece_values(spline_path, s, piece, order)
        np.testing.assert_allclose(got, spline_path.evaluate(s, order), rtol=1e-12, atol=1e-12)
    assert derivative_coefficients(spline_path, 4).shape == (1, 7, 7)
    assert not np.any(derivative_coefficients(spline_path, 4))


# ---------------------------------------------------------------------- through waypoints, input
def test_through_waypoints() -> None:
    W = np.array([[0.0, 0.0, 0.0], [0.5, -0.3, 0.8], [1.0, 0.2, 0.4], [1.4, 0.6, -0.2]])
    lim = limits(3, 1.5, 3.0)
    result = time_optimal_through(W, lim, grid=400)
    path = result.trajectory.path
    s_w = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(W, axis=0), axis=1))])
    np.testing.assert_allclose(path.position(s_w), W, atol=1e-12)
    np.testing.assert_allclose(result.trajectory.end, W[-1], atol=1e-9)
    assert result.sd[0] == 0.0 and result.sd[-1] == 0.0
    # two waypoints: a straight line (parameterised by its length; the timing is geometric)
    two = time_optimal_through(W[[0, -1]], lim, grid=1000)
    expected = lspb_duration(W[-1] - W[0], np.full(3, 1.5), np.full(3, 3.0))
    assert two.duration == pytest.approx(expected, rel=1e-3)


def test_bad_input(spline_path) -> None:
    lim = limits(7, 2.0, 5.0)
    with pytest.raises(InvalidInput, match="joints"):
        time_optimal(spline_path, limits(3, 1.0, 1.0))
    with pytest.raises(InvalidInput, match="grid"):
        time_optimal(spline_path, lim, grid=[0.0, 0.5])
    with pytest.raises(InvalidInput, match="grid"):
        time_optimal(spline_path, lim, grid=np.linspace(0.0, 1.0, 10))
    with pytest.raises(InvalidInput, match="scheme"):
        time_optimal(spline_path, lim, scheme="midpoint")
    with pytest.raises(InvalidInput, match="backend"):
        time_optimal(spline_path, lim, backend="gpu")
    with pytest.raises(InvalidInput, match="nothing to time"):
        time_optimal(spline_path, Limits.unlimited(7))
    with pytest.raises(InvalidInput, match="waypoints"):
        time_optimal_through(np.zeros((1, 7)), lim)
    with pytest.raises(InvalidInput, match="do not move"):
        time_optimal_through(np.zeros((3, 7)), lim)


def test_collocation_scheme_is_faster_but_looser(spline_path) -> None:
    lim = limits(7, 2.0, 5.0)
    interp = time_optimal(spline_path, lim, grid=300, dense=False)
    colloc = time_optimal(spline_path, lim, grid=300, scheme="collocation", dense=False)
    assert colloc.duration <= interp.duration * (1 + 1e-9)
    assert colloc.duration == pytest.approx(interp.duration, rel=5e-3)


def test_dense_default_meets_the_limits_between_grid_points() -> None:
    # A quintic-shaped path (q' = 0 at both ends) on a coarse grid: the grid solution exceeds
    # the acceleration limit between grid points; the default slows it down where it must
    # (cuts in the intervals that break a limit), and a uniform factor only for what is left.
    from manip.trajectory import quintic

    q0, q1 = np.zeros(3), np.array([1.0, -0.5, 2.0])
    path = quintic(q0, q1, 1.0)
    v, a = np.array([1.0, 1.0, 1.5]), np.array([2.0, 2.0, 3.0])
    lim = limits(3, v, a)
    grid_only = time_optimal(path, lim, grid=100, dense=False)
    safe = time_optimal(path, lim, grid=100)
    loose = grid_only.trajectory.check_limits(lim, samples=20001)
    assert max(loose.ratios["acceleration"].max(), loose.ratios["velocity"].max()) > 1 + 1e-6
    check = safe.trajectory.check_limits(lim, samples=20001)
    assert check.ratios["velocity"].max() <= 1 + 1e-9
    assert check.ratios["acceleration"].max() <= 1 + 1e-9
    assert safe.cuts > 0 and safe.rounds > 1
    assert 1.0 < safe.slowdown < 1.0 + 1e-4
    assert grid_only.duration < safe.duration < 1.01 * grid_only.duration
    # and it is still near the optimum: the straight line's synchronised LSPB
    from manip.trajectory.blends import lspb

    best = lspb(q0, q1, vmax=v, amax=a).duration
    assert best <= safe.duration <= 1.06 * best


# ---------------------------------------------------------------------- resource limits


def _path_and_limits():
    path = chord_length_path(np.array([[0.0, 0.0, 0.0], [0.5, -0.3, 0.2], [1.0, 0.2, -0.4]]))
    return path, Limits.unlimited(3).__class__(
        *[
            np.full(3, -np.inf),
            np.full(3, np.inf),
            np.ones(3),
            2 * np.ones(3),
            np.full(3, np.inf),
            np.full(3, np.inf),
        ]
    )


def test_huge_grids_are_refused_before_they_are_made():
    path, limits = _path_and_limits()
    refused(lambda: time_optimal(path, limits, grid=10**9), "grid intervals")
    refused(
        lambda: time_optimal(path, limits, grid=10**14),
        "100,000,000,000,00. grid intervals of a time-optimal",
    )
    with resource_limits(memory="1M"):
        exc = refused(lambda: time_optimal(path, limits, grid=10_000), "would need .* of memory")
        assert exc.option == "memory"
    assert timing_module.grid_bytes(1, 6, 12) < 16 * 1024  # ≈ 10 KB measured per interval
    result = time_optimal(path, limits)  # the default grid still works
    assert "compute_time" not in result.to_dict()
    assert result.to_dict(timings=True)["timings"] == result.timings()


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"scheme": "bogus"}, "unknown scheme 'bogus' \\(valid: interpolation, collocation\\)"),
        ({"backend": ["numpy"]}, "unknown backend"),
        ({"start_speed": "fast"}, "start_speed must be a number"),
        ({"end_speed": -1.0}, "end_speed must be ≥ 0"),
        ({"dense": "yes"}, "dense must be True or False"),
        ({"grid": np.linspace(0, 1, 5) + 1j}, "grid \\(s values\\) must be real"),
    ],
)
def test_bad_timing_arguments_are_invalid_input(kwargs, message):
    path, limits = _path_and_limits()
    with pytest.raises(InvalidInput, match=message) as info:
        time_optimal(path, limits, **kwargs)
    assert not isinstance(info.value, ResourceLimitExceeded)


def test_bad_path_arguments_are_invalid_input():
    with pytest.raises(InvalidInput, match="bc_type 'bogus' is not an end condition"):
        chord_length_path(np.array([[0.0], [1.0], [3.0]]), bc_type="bogus")
    with pytest.raises(InvalidInput, match="waypoints must be an \\(M, dof\\) array of real"):
        chord_length_path(np.array([[0.0], [1.0]]) + 1j)
