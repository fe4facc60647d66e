"""The one trajectory type (manip.trajectory.base): sampling and holding outside [0, T], the
time-scaling law, concatenation, Hermite boundary values, the chain rule of a time-parameterised
path against finite differences, limits from a robot and scaling to fit them."""

from __future__ import annotations

import json
import tracemalloc

import numpy as np
import pytest
from refusals import refused
from scipy.interpolate import PPoly

import manip
from manip.errors import InvalidInput, ResourceLimitExceeded
from manip.safety import resource_limits
from manip.trajectory.base import (
    DERIVATIVES,
    PiecewisePolynomial,
    TimeParameterized,
    Trajectory,
    as_times,
)
from manip.trajectory.limits import Limits

TOL = 1e-12


def hermite_case(quintic: bool, seed: int = 0):
    rng = np.random.default_rng(seed)
    t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.3, 2.0, 4))])
    q, qd, qdd = (rng.normal(size=(5, 3)) for _ in range(3))
    traj = PiecewisePolynomial.from_hermite(t, q, qd, qdd if quintic else None)
    return traj, t, q, qd, qdd


def path_and_timing() -> TimeParameterized:
    """A quintic path q(s), s ∈ [0, 2], followed with a min-jerk-like timing law over 3 s."""
    path = PiecewisePolynomial.from_hermite(
        [0.0, 0.8, 2.0],
        [[0.0, 1.0], [0.5, -0.2], [1.5, 0.3]],
        [[1.0, 0.0], [0.4, -1.0], [0.0, 0.5]],
        [[0.0, 0.0], [0.3, 0.2], [-1.0, 0.0]],
    )
    timing = PiecewisePolynomial.from_hermite(
        [0.0, 3.0], [[0.0], [2.0]], [[0.0], [0.0]], [[0.0], [0.0]]
    )
    return TimeParameterized(path, timing, method="toppra-like")


# ---------------------------------------------------------------------- sampling
def test_sampling_holds_outside_the_interval():
    traj = PiecewisePolynomial.from_hermite(
        [0.0, 2.0], [[0.0, 1.0], [1.0, 3.0]], [[0.5, 0.0], [1.0, -2.0]]
    )
    T = traj.duration
    s = traj.sample([-1.0, 0.0, T, T + 1e-9, T + 5.0])
    np.testing.assert_allclose(s.q[0], s.q[1], atol=TOL)
    np.testing.assert_allclose(s.q[[3, 4]], [s.q[2], s.q[2]], atol=TOL)
    np.testing.assert_allclose(s.q[2], [1.0, 3.0], atol=TOL)
    # the derivatives are the real ones at 0 and T and zero outside
    np.testing.assert_allclose(s.qd[[1, 2]], [[0.5, 0.0], [1.0, -2.0]], atol=TOL)
    for name in ("qd", "qdd", "jerk"):
        np.testing.assert_array_equal(getattr(s, name)[[0, 3, 4]], 0.0)
    np.testing.assert_allclose(traj.start, [0.0, 1.0])
    np.testing.assert_allclose(traj.end, [1.0, 3.0])
    assert traj(0.5).shape == (1, 2) and traj.position([0.1, 0.2, 0.3]).shape == (3, 2)


def test_times_sample_and_errors():
    traj = PiecewisePolynomial([0.0, 1.0, 2.5], np.ones((2, 2, 1)))
    assert traj.dof == 1 and traj.degree == 1
    np.testing.assert_allclose(traj.times(n=6), np.linspace(0, 2.5, 6))
    t = traj.times(dt=0.3)
    assert t[-1] == 2.5 and np.max(np.diff(t)) <= 0.3 + 1e-12
    assert traj.times().size == 201
    s = traj.sample(dt=0.5)
    assert len(s) == 6
    assert set(s.to_dict()) == {"t", *DERIVATIVES}
    json.dumps(s.to_dict())
    for kwargs, message in [
        (dict(dt=0.1, n=3), "not both"),
        (dict(dt=-1.0), "dt must be a positive"),
        (dict(n=1), "n must be an integer ≥ 2"),
    ]:
        with pytest.raises(InvalidInput, match=message):
            traj.times(**kwargs)
    with pytest.raises(InvalidInput, match="order must be 0, 1, 2 or 3"):
        traj.evaluate(0.0, 4)
    with pytest.raises(InvalidInput, match="NaN or inf"):
        traj.position([0.0, np.nan])
    with pytest.raises(InvalidInput, match="1-D array"):
        as_times(np.zeros((2, 2)))


def test_piecewise_polynomial_construction():
    c = np.random.default_rng(1).normal(size=(4, 3, 2))
    pp = PPoly(c, [1.0, 2.0, 3.5, 4.0])
    traj = PiecewisePolynomial.from_ppoly(pp, method="x")
    np.testing.assert_allclose(traj.breakpoints(), [0.0, 1.0, 2.5, 3.0])
    np.testing.assert_allclose(traj.position([0.0, 1.7, 3.0]), pp([1.0, 2.7, 4.0]), atol=TOL)
    np.testing.assert_allclose(traj.jerk(1.7), pp.derivative(3)([2.7]), atol=TOL)
    assert traj.method == "x" and isinstance(traj, Trajectory)
    constant = PiecewisePolynomial([0.0, 1.0], np.ones((1, 1, 2)))
    np.testing.assert_array_equal(constant.sample([0.5]).jerk, 0.0)
    for x, coeffs, message in [
        ([0.0, 1.0], np.ones((2, 2, 1)), "need m \\+ 1 breakpoints"),
        ([0.5, 1.0], np.ones((2, 1, 1)), "start at 0"),
        ([0.0, 0.0], np.ones((2, 1, 1)), "increase strictly"),
        ([0.0, 1.0], np.full((2, 1, 1), np.inf), "finite"),
    ]:
        with pytest.raises(InvalidInput, match=message):
            PiecewisePolynomial(x, coeffs)


# ---------------------------------------------------------------------- Hermite
@pytest.mark.parametrize("quintic", [False, True])
def test_hermite_boundary_values(quintic):
    traj, t, q, qd, qdd = hermite_case(quintic)
    assert traj.degree == (5 if quintic else 3)
    s = traj.sample(t)
    np.testing.assert_allclose(s.q, q, atol=1e-11)
    np.testing.assert_allclose(s.qd, qd, atol=1e-11)
    if quintic:
        np.testing.assert_allclose(s.qdd, qdd, atol=1e-10)
    # from the left at the interior knots too
    left = traj.sample(t[1:-1] - 1e-12)
    np.testing.assert_allclose(left.q, q[1:-1], atol=1e-10)
    np.testing.assert_allclose(left.qd, qd[1:-1], atol=1e-9)


def test_hermite_errors():
    with pytest.raises(InvalidInput, match="one row of q and qd per knot"):
        PiecewisePolynomial.from_hermite([0.0, 1.0], np.zeros((3, 2)), np.zeros((3, 2)))
    with pytest.raises(InvalidInput, match="at least two knots"):
        PiecewisePolynomial.from_hermite([0.0], [[0.0]], [[0.0]])
    with pytest.raises(InvalidInput, match="qdd has shape"):
        PiecewisePolynomial.from_hermite(
            [0.0, 1.0], np.zeros((2, 2)), np.zeros((2, 2)), np.zeros((2, 3))
        )


# ---------------------------------------------------------------------- time scaling, concatenation
@pytest.mark.parametrize("kind", ["polynomial", "parameterized"])
def test_time_scaling_law(kind):
    traj = hermite_case(True)[0] if kind == "polynomial" else path_and_timing()
    k = 1.7
    slow = traj.time_scaled(k)
    assert slow.duration == pytest.approx(k * traj.duration, abs=TOL)
    assert slow.method == traj.method
    np.testing.assert_allclose(slow.breakpoints(), k * traj.breakpoints(), atol=TOL)
    t = np.linspace(0, traj.duration, 57)
    for order in range(4):
        np.testing.assert_allclose(
            slow.evaluate(k * t, order), traj.evaluate(t, order) / k**order, atol=1e-10
        )
    assert isinstance(slow, PiecewisePolynomial) == (kind == "polynomial")
    fixed = traj.with_duration(5.0)
    assert fixed.duration == pytest.approx(5.0, abs=TOL)
    with pytest.raises(InvalidInput, match="time-scale factor must be positive"):
        traj.time_scaled(0.0)
    with pytest.raises(InvalidInput, match="duration must be positive"):
        traj.with_duration(-1.0)


def test_concatenation_of_piecewise_polynomials():
    a = PiecewisePolynomial.from_hermite([0.0, 1.0], [[0.0], [1.0]], [[0.0], [0.5]], method="cubic")
    b = PiecewisePolynomial.from_hermite(
        [0.0, 0.5, 2.0],
        [[1.0], [1.2], [0.0]],
        [[0.5], [0.0], [0.0]],
        [[0.0], [0.0], [0.0]],
        method="quintic",
    )
    ab = a.then(b)
    assert isinstance(ab, PiecewisePolynomial)
    assert ab.method == "cubic+quintic" and ab.degree == 5
    np.testing.assert_allclose(ab.breakpoints(), [0.0, 1.0, 1.5, 3.0])
    t = np.linspace(0, 1, 11)
    for order in range(4):
        # at the join t = 1 the second part's values hold (right-continuous)
        np.testing.assert_allclose(ab.evaluate(t[:-1], order), a.evaluate(t[:-1], order), atol=TOL)
        np.testing.assert_allclose(
            ab.evaluate(1.0 + 2 * t, order), b.evaluate(2 * t, order), atol=1e-11
        )
    # position and velocity continuous at the join (these parts match velocities there)
    np.testing.assert_allclose(ab.position(1.0 - 1e-13), ab.position(1.0), atol=1e-11)
    np.testing.assert_allclose(ab.velocity(1.0 - 1e-13), ab.velocity(1.0), atol=1e-11)
    with pytest.raises(InvalidInput, match="do not meet: the next one starts 1 from"):
        a.then(a)
    with pytest.raises(InvalidInput, match="cannot join a 1-joint trajectory to a 2-joint one"):
        a.then(PiecewisePolynomial([0.0, 1.0], np.ones((1, 1, 2))))
    assert a.then(a, tol=2.0).duration == 2.0


def test_concatenation_of_other_trajectories():
    p = path_and_timing()
    q_end = p.end
    tail = PiecewisePolynomial.from_hermite(
        [0.0, 1.0], [q_end, q_end + 1.0], [np.zeros(2), np.zeros(2)]
    )
    joined = p.then(tail)
    again = joined.then(path_and_timing().then(tail), tol=10.0)
    assert joined.duration == pytest.approx(p.duration + 1.0)
    assert joined.method == "toppra-like+hermite"
    np.testing.assert_allclose(
        joined.breakpoints(), np.union1d(p.breakpoints(), p.duration + tail.breakpoints())
    )
    t = np.linspace(0, p.duration, 31)
    for order in range(4):
        np.testing.assert_allclose(
            joined.evaluate(t[:-1], order), p.evaluate(t[:-1], order), atol=TOL
        )
        np.testing.assert_allclose(
            joined.evaluate(p.duration + t / p.duration, order),
            tail.evaluate(t / p.duration, order),
            atol=TOL,
        )
    np.testing.assert_allclose(joined.position(p.duration)[0], q_end, atol=TOL)
    assert len(again.parts) == 4  # nested concatenations flatten
    with pytest.raises(InvalidInput, match="do not meet"):
        p.then(p)


def test_time_parameterized_chain_rule_against_finite_differences():
    traj = path_and_timing()
    assert traj.duration == 3.0 and traj.dof == 2 and traj.method == "toppra-like"
    np.testing.assert_allclose(traj.start, traj.path.start, atol=TOL)
    np.testing.assert_allclose(traj.end, traj.path.end, atol=TOL)
    h = 1e-5
    t = np.linspace(0.1, 2.9, 23)
    for order in range(3):
        fd = (traj.evaluate(t + h, order) - traj.evaluate(t - h, order)) / (2 * h)
        np.testing.assert_allclose(traj.evaluate(t, order + 1), fd, atol=1e-7)
    with pytest.raises(InvalidInput, match="must be scalar"):
        TimeParameterized(traj.path, traj.path)
    bad = PiecewisePolynomial.from_hermite([0.0, 1.0], [[0.0], [1.0]], [[0.0], [0.0]])
    with pytest.raises(InvalidInput, match="run s from 0 to 2"):
        TimeParameterized(traj.path, bad)


# ---------------------------------------------------------------------- resource limits


def _quintic(duration: float) -> PiecewisePolynomial:
    from manip.trajectory import quintic

    return quintic(np.zeros(3), np.ones(3), duration)


def test_dense_or_long_sampling_is_refused_before_allocating():
    traj = _quintic(2.0)
    refused(lambda: traj.sample(dt=1e-12), "2,000,000,000,001 trajectory samples for a 2 s")
    refused(lambda: traj.sample(dt=5e-324), "trajectory samples")  # 2 / 5e-324 overflows
    refused(lambda: traj.times(n=10**12), "trajectory samples")
    refused(lambda: traj.check_limits(Limits.unlimited(3), samples=10**12), "trajectory samples")
    refused(lambda: _quintic(1e12).sample(dt=0.01), "for a 1e\\+12 s trajectory")
    with resource_limits(memory="1M"):
        exc = refused(lambda: traj.sample(n=100_000), "sampled at 100,000 times would need")
        assert exc.option == "memory"
        refused(lambda: traj.evaluate(np.zeros(100_000)), "evaluated at 100,000 times")
    assert len(traj.sample(dt=0.01)) == 201  # a normal request still works


@pytest.mark.parametrize("kind", ["polynomial", "time-parameterised"])
def test_sample_bytes_bounds_the_traced_peak(kind):
    traj = _quintic(2.0)
    if kind != "polynomial":
        traj = TimeParameterized(traj, _timing(2.0))
    n = 100_000
    tracemalloc.start()
    try:
        traj.sample(n=n)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak <= traj.sample_bytes(n) <= 4 * peak, (peak, traj.sample_bytes(n))


def _timing(s_end: float) -> PiecewisePolynomial:
    """A rest-to-rest quintic s(t) from 0 to ``s_end`` over 3 s."""
    from manip.trajectory import quintic

    return quintic([0.0], [s_end], 3.0)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda t: t.sample(np.zeros(3) + 1j), "t must be real"),
        (lambda t: t.sample(dt="fast"), "dt must be a positive number"),
        (lambda t: t.sample(n=2.5), "n must be an integer ≥ 2"),
        (lambda t: t.sample(n=float("nan")), "n must be an integer ≥ 2"),
        (lambda t: t.evaluate([0.0], order=True), "derivative order"),
        (lambda t: t.check_limits(Limits.unlimited(3), samples="many"), "samples must be"),
        (lambda t: t.check_limits("limits"), "limits must be a Limits"),
        (lambda t: t.time_scaled(1j), "time-scale factor must be a number"),
        (lambda t: Limits.unlimited(3).from_robot(manip.load("puma560"), velocity=[1.0, 2.0]),
         "velocity limits must be one value or 6"),
        (lambda t: Limits(*([np.zeros(3) + 1j] * 6)), "lower limits must be real"),
        (lambda t: PiecewisePolynomial([0.0, 1.0], np.ones((2, 1, 1)) + 1j), "coefficients"),
    ],
)
def test_bad_arguments_are_invalid_input(call, message):
    with pytest.raises(InvalidInput, match=message) as info:
        call(_quintic(2.0))
    assert not isinstance(info.value, ResourceLimitExceeded)
