"""Time-optimal timing with the limits held between grid points (``dense=True``, the default).

The check here is independent of the code under test: the timed trajectory is sampled at 64
evenly spaced times in every grid interval (and at the grid points), velocities and
accelerations come from the trajectory object, torques from ``pinocchio.rnea``.
"""

from __future__ import annotations

import inspect

import numpy as np
import pinocchio as pin
import pytest

from manip.trajectory import timing as timing_module
from manip.trajectory.base import Limits, PiecewisePolynomial, Trajectory
from manip.trajectory.timing import chord_length_path, compiled, path_dynamics, time_optimal
from manip.trajectory.timing.constraints import limit_rows, velocity_bounds
from manip.trajectory.timing.dense import interval_rows, need, point_rows, rows_at
from manip.trajectory.timing.grid import sample_path
from manip.trajectory.timing.peaks import CANDIDATE, numpy_peaks, value_polynomials
from manip.trajectory.timing.tighten import pack, row_slabs

#: Franka Emika's published joint accelerations [rad/s²] (the generated Panda has 7 joints).
PANDA_ACCELERATION = np.array([15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0])
#: Limits chosen for the PUMA 560 (its table has none) [rad/s], [rad/s²].
PUMA_VELOCITY = np.array([2.0, 2.0, 2.5, 4.0, 4.0, 4.0])
PUMA_ACCELERATION = np.array([6.0, 6.0, 8.0, 12.0, 12.0, 12.0])

#: Rounding allowed on a limit at the grid points (the timing polynomials are evaluated there).
ROUNDING = 1e-12


def _compiled_available() -> bool:
    return timing_module.compiled_available()


needs_compiler = pytest.mark.skipif(
    not _compiled_available(), reason="no C compiler for the compiled TOPP passes"
)


def arm_limits(robot, path=None) -> Limits:
    """Velocity and acceleration limits, and with ``path`` torque limits 1.5 × the path's peak
    gravity torque (at least 2 N·m), so that they bind."""
    if robot.nv == 7:
        lim = Limits.from_robot(robot, acceleration=PANDA_ACCELERATION, effort=np.inf)
    else:
        lim = Limits.from_robot(
            robot, velocity=PUMA_VELOCITY, acceleration=PUMA_ACCELERATION, effort=np.inf
        )
    if path is None:
        return lim
    s = np.linspace(0.0, path.duration, 400)
    gravity = path_dynamics(robot, path.position(s), path.velocity(s), path.acceleration(s))[2]
    effort = np.maximum(1.5 * np.abs(gravity).max(axis=0), 2.0)
    return Limits(lim.lower, lim.upper, lim.velocity, lim.acceleration, lim.jerk, effort)


def random_path(robot, seed: int) -> PiecewisePolynomial:
    rng = np.random.default_rng(seed)
    lo = np.maximum(robot.lower, -np.pi)
    hi = np.minimum(robot.upper, np.pi)
    waypoints = rng.uniform(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo), size=(8, robot.nv))
    return chord_length_path(waypoints)


def worst_between(result, lim: Limits, robot=None, per: int = 64) -> float:
    """Largest |value| / limit − 1 of velocity, acceleration and (with a robot) torque at
    ``per`` evenly spaced times in every grid interval and at the last grid point."""
    t = result.t
    f = np.arange(per) / per
    times = np.concatenate([(t[:-1, None] + np.diff(t)[:, None] * f).ravel(), t[-1:]])
    sample = result.trajectory.sample(times)
    ratios = [
        np.max(np.abs(sample.qd) / lim.velocity),
        np.max(np.abs(sample.qdd) / lim.acceleration),
    ]
    if robot is not None:
        model, data = robot.model, robot.model.createData()
        tau = np.array(
            [
                pin.rnea(model, data, q, qd, qdd)
                for q, qd, qdd in zip(sample.q, sample.qd, sample.qdd)
            ]
        )
        ratios.append(np.max(np.abs(tau) / lim.effort))
    return float(max(ratios)) - 1.0


# ---------------------------------------------------------------------- the guarantee
@pytest.mark.parametrize("arm", ["panda", "puma"])
@pytest.mark.parametrize("torque", [False, True], ids=["vel+acc", "torque"])
@pytest.mark.parametrize("N", [100, 500])
def test_dense_meets_every_limit_between_grid_points(arm, torque, N, request) -> None:
    robot = request.getfixturevalue(arm)
    broken = []
    for seed in range(3):
        path = random_path(robot, seed)
        lim = arm_limits(robot, path if torque else None)
        rob = robot if torque else None
        grid_only = time_optimal(path, lim, robot=rob, grid=N, dense=False)
        safe = time_optimal(path, lim, robot=rob, grid=N)
        assert safe.feasible and safe.torque == torque
        assert worst_between(safe, lim, rob) <= ROUNDING, (arm, torque, N, seed)
        broken.append(worst_between(grid_only, lim, rob))
        assert safe.rounds >= 1 and safe.cuts >= 0
    assert max(broken) > 1e-5  # the grid solutions do break a limit between grid points


@pytest.mark.parametrize("arm", ["panda", "puma"])
def test_local_cuts_cost_little_and_less_than_a_uniform_slowdown(arm, request) -> None:
    robot = request.getfixturevalue(arm)
    lim = arm_limits(robot)
    for seed in range(3):
        path = random_path(robot, seed)
        for N, within in ((500, 1e-3), (100, 3e-2)):
            grid_only = time_optimal(path, lim, grid=N, dense=False)
            safe = time_optimal(path, lim, grid=N)
            ratio = safe.duration / grid_only.duration
            assert 1.0 - 1e-9 <= ratio <= 1.0 + within, (arm, seed, N, ratio)
            # the least uniform slow-down of the grid solution that meets the limits
            t = np.linspace(0.0, grid_only.duration, 64 * N + 1)
            sample = grid_only.trajectory.sample(np.union1d(t, grid_only.t))
            uniform = max(
                1.0,
                np.max(np.abs(sample.qd) / lim.velocity),
                np.sqrt(np.max(np.abs(sample.qdd) / lim.acceleration)),
            )
            assert safe.duration < grid_only.duration * uniform


def test_a_path_that_is_not_polynomial(planar2r) -> None:
    class Wavy(Trajectory):
        """q(s) = a sin(w s) + 0.3 s: its rows are no polynomial in s."""

        a = np.array([0.8, -0.5])
        w = np.array([1.3, 2.1])

        @property
        def duration(self) -> float:
            return 4.0

        @property
        def dof(self) -> int:
            return 2

        def _evaluate(self, s, order):
            s = s[:, None]
            a, w = self.a, self.w
            if order == 0:
                return a * np.sin(w * s) + 0.3 * s
            if order == 1:
                return a * w * np.cos(w * s) + 0.3
            return -a * w**order * (np.sin(w * s) if order == 2 else np.cos(w * s))

    path = Wavy()
    s = np.linspace(0.0, path.duration, 400)
    gravity = path_dynamics(planar2r, path.position(s), path.velocity(s), path.acceleration(s))[2]
    inf = np.full(2, np.inf)
    effort = np.maximum(1.5 * np.abs(gravity).max(axis=0), 0.5)
    lim = Limits(-inf, inf, np.array([1.0, 1.2]), np.array([2.0, 2.5]), inf, effort)
    for robot in (None, planar2r):
        for N in (50, 200):
            safe = time_optimal(path, lim, robot=robot, grid=N)
            assert safe.feasible and safe.torque == (robot is not None)
            assert worst_between(safe, lim, robot) <= ROUNDING


def test_grid_values_get_the_paths_breakpoints() -> None:
    rng = np.random.default_rng(3)
    path = chord_length_path(rng.uniform(-2.0, 2.0, size=(8, 7)))
    inf = np.full(7, np.inf)
    lim = Limits(-inf, inf, np.full(7, 2.0), np.full(7, 5.0), inf, inf)
    s = np.linspace(0.0, path.duration, 61)  # the spline's breakpoints fall inside intervals
    grid_only = time_optimal(path, lim, grid=s, dense=False)
    safe = time_optimal(path, lim, grid=s)
    np.testing.assert_array_equal(grid_only.s, s)
    assert np.all(np.isin(path.breakpoints(), safe.s))
    assert safe.s.size == s.size + path.breakpoints().size - 2
    assert worst_between(safe, lim) <= ROUNDING


@pytest.mark.parametrize(
    "kwargs", [{"scheme": "collocation"}, {"start_speed": 0.5, "end_speed": 0.3}]
)
def test_dense_with_other_schemes_and_end_speeds(kwargs) -> None:
    rng = np.random.default_rng(3)
    path = chord_length_path(rng.uniform(-2.0, 2.0, size=(8, 7)))
    inf = np.full(7, np.inf)
    lim = Limits(-inf, inf, np.full(7, 2.0), np.full(7, 5.0), inf, inf)
    for N in (60, 300):
        safe = time_optimal(path, lim, grid=N, **kwargs)
        assert worst_between(safe, lim) <= ROUNDING
        # the uniform factor that closes the last ≈ 1e-5 scales the end speeds too
        assert safe.sd[0] == pytest.approx(kwargs.get("start_speed", 0.0), rel=1e-4)
        assert safe.sd[-1] == pytest.approx(kwargs.get("end_speed", 0.0), rel=1e-4)


@needs_compiler
def test_backends_agree(puma) -> None:
    path = random_path(puma, 4)
    for torque in (False, True):
        lim = arm_limits(puma, path if torque else None)
        robot = puma if torque else None
        a = time_optimal(path, lim, robot=robot, grid=150, backend="numpy")
        b = time_optimal(path, lim, robot=robot, grid=150, backend="compiled")
        assert b.backend == "compiled" and a.backend == "numpy"
        assert (a.rounds, a.cuts) == (b.rounds, b.cuts) and a.cuts > 0
        assert a.duration == pytest.approx(b.duration, rel=1e-9)
        np.testing.assert_allclose(a.sd, b.sd, rtol=1e-8, atol=1e-10)


@needs_compiler
def test_the_check_rejects_a_dense_loop_that_disagrees_with_numpy() -> None:
    real = compiled.compiled_passes()

    class Broken:
        """The real passes, and a dense loop that does nothing."""

        def __call__(self, *args):
            return real(*args)

        @staticmethod
        def dense(*args):
            return -1

    assert compiled.verify_passes(real) == ""
    assert "dense loop" in compiled.verify_passes(Broken())


# ---------------------------------------------------------------------- the pieces
@pytest.fixture(scope="module")
def problem(puma):
    """A PUMA path on 40 intervals with velocity, acceleration and torque limits, its dense
    rows, and the grid solution's x."""
    path = random_path(puma, 2)
    lim = arm_limits(puma, path)
    samples = sample_path(path, 40)
    velocity = velocity_bounds(samples, lim)
    rows, torque = limit_rows(path, samples, lim, robot=puma, payload=None, has_velocity=True)
    dense = interval_rows(
        path, samples, rows, velocity, lim, robot=puma, payload=None, torque=torque
    )
    x = time_optimal(path, lim, robot=puma, grid=40, dense=False).sd ** 2
    return dense, x


def test_polynomials_are_the_paths_rows(problem) -> None:
    dense, _ = problem
    rng = np.random.default_rng(0)
    n, k = dense.alpha.shape[:2]
    stage = rng.integers(0, n, 200)
    theta = rng.uniform(0.0, 1.0, 200)
    delta = np.diff(dense.s)
    exact = point_rows(dense, dense.s[stage] + delta[stage] * theta)
    for column in range(k):
        model = rows_at(dense, stage, np.full(200, column), theta)
        for got, want in zip(model, exact):
            scale = np.abs(want[:, column]).max() + 1e-12
            err = np.abs(got - want[:, column]).max() / scale
            assert err < (1e-10 if dense.exact[column] else 1e-2), dense.labels[column]
    assert dense.exact.sum() == 12 and not dense.exact[6:12].any()  # torques are not exact
    assert dense.upper[12:].all() and not dense.upper[:12].any()  # velocities


def test_the_peak_search_finds_each_intervals_largest_value(problem) -> None:
    dense, x = problem
    found = numpy_peaks(dense, x)
    c = value_polynomials(dense, x)
    theta = np.linspace(0.0, 1.0, 4001)
    values = sum(c[..., j, None] * theta**j for j in range(c.shape[-1]))
    brute = np.where(dense.upper[None, :, None], values, np.abs(values)).max(axis=2) / dense.lam
    searched = found.usage >= 1.0 - CANDIDATE
    assert np.all(found.usage[searched] >= brute[searched] - 1e-12)
    assert np.all(found.usage[searched] <= brute[searched] + 1e-7)
    assert np.all(found.usage >= brute - 1e-12)  # elsewhere a bound
    assert searched.sum() >= 40  # at least one limit near active in every interval


def test_a_cut_is_the_limit_at_its_point(problem) -> None:
    dense, x = problem
    rng = np.random.default_rng(1)
    n, k = dense.alpha.shape[:2]
    stage = rng.integers(0, n, 500)
    column = rng.integers(0, k, 500)
    theta = rng.uniform(0.0, 1.0, 500)
    rows = rows_at(dense, stage, column, theta)
    a, b, c, l_ = row_slabs(dense, x, stage, column, theta, rows, np.zeros(500))
    # random (x_i, x_i+1): the slab holds exactly where the limit does at θ
    xi, yi = rng.uniform(0.0, 2.0, (2, 500)) * x.max()
    delta = np.diff(dense.s)[stage]
    al, be, ga = rows
    value = al * (yi - xi) / (2.0 * delta) + be * ((1.0 - theta) * xi + theta * yi) + ga
    holds = np.abs(a * xi + b * yi + c) <= l_
    clear = np.abs(np.abs(value) - dense.lam[column]) > 1e-9 * dense.lam[column]
    assert np.array_equal(holds[clear], (np.abs(value) <= dense.lam[column])[clear])
    assert np.all(b >= 0) and np.allclose(np.hypot(a, b)[np.hypot(a, b) > 0], 1.0)


def test_pack_pads_with_slabs_that_always_hold() -> None:
    stage = np.array([3, 0, 3, 3])
    slabs = tuple(np.arange(4.0) + k for k in range(4))
    a, b, c, l_ = pack(stage, slabs, 5)
    assert a.shape == (5, 3)
    np.testing.assert_array_equal(a[3], [0.0, 2.0, 3.0])
    np.testing.assert_array_equal(a[0], [1.0, 0.0, 0.0])
    assert np.all(l_[[1, 2, 4]] == 1.0) and np.all(c[[1, 2, 4]] == 0.0)


def test_need_is_the_squared_uniform_slowdown() -> None:
    lam = np.array([2.0, 2.0, 2.0, 2.0, 1.0])
    gamma = np.array([0.0, 0.0, 1.0, -2.0, 1.5])  # last: gravity over the limit
    d = np.array([4.0, -1.0, 3.0, 1.0, -1.0])
    up, down = need(d, gamma, lam)
    value = np.maximum(up, down)
    # slowing down by k scales d by 1/k²: |d/k² + γ| ≤ λ needs k² ≥ the need
    np.testing.assert_allclose(value[:4], [2.0, 0.5, 3.0, 0.25])  # [3]: a velocity row
    assert value[4] == pytest.approx(0.5)  # |−1 + 1.5| / 1: met, but slowing cannot meet it
    assert np.maximum(*need(np.array([-3.0]), gamma[4:], lam[4:]))[0] == np.inf  # broken
    for k2, dk, gk, lk in zip(value[:4], d, gamma, lam):
        assert abs(dk / k2 + gk) == pytest.approx(lk)


def test_grid_bytes_counts_the_dense_check() -> None:
    assert timing_module.grid_bytes(1, 6, 24, cuts=16) > timing_module.grid_bytes(1, 6, 24)


def test_toppras_shrink_is_quoted_right() -> None:
    """The docstring of passes.py quotes TOPP-RA's forward-step shrink."""
    pytest.importorskip("toppra")
    from toppra import constants
    from toppra.algorithm.reachabilitybased import reachability_algorithm

    source = inspect.getsource(reachability_algorithm)
    assert "x_next = max(x_next - TINY, 0.9999 * x_next)" in source
    assert constants.TINY == 1e-8
    from manip.trajectory.timing import passes

    assert "max(x_next − TINY, 0.9999 x_next)" in passes.__doc__
