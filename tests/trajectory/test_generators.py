"""Joint-space trajectory generators: Craig's numbers (Introduction to Robotics, ch. 7), boundary
conditions to 1e-12, continuity at the via points, limits at dense samples, splines through the
waypoints, the dispatcher and its errors."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import CubicSpline

from manip.errors import InvalidInput, ResourceLimitExceeded
from manip.trajectory.base import PiecewisePolynomial
from manip.trajectory.blends import lspb_via
from manip.trajectory.generators import GENERATOR_METHODS, joint_trajectory
from manip.trajectory.limits import Limits
from manip.trajectory.polynomial import (
    continuous_velocities,
    cubic,
    cubic_via,
    fit_to_limits,
    heuristic_velocities,
    min_jerk,
    peak_values,
    quintic,
    quintic_via,
)
from manip.trajectory.splines import allocate_times, bspline, cubic_spline, min_jerk_via
from manip.trajectory.trapezoidal import blend_time, lspb, lspb_min_time

TOL = 1e-12
WAYPOINTS = np.array(
    [[0.0, 0.5, -1.0], [1.0, 2.0, -0.5], [2.5, 1.0, 0.0], [2.0, -1.0, 1.0], [0.5, 0.0, 1.5]]
)
TIMES = np.array([0.0, 1.0, 2.5, 3.0, 4.5])

finite = st.integers(-3000, 3000).map(lambda i: i / 1000)  # no 1e-300 moves


def joint_vectors(dof: int) -> st.SearchStrategy:
    return st.lists(finite, min_size=dof, max_size=dof).map(np.array)


def left_right(traj: PiecewisePolynomial, order: int) -> float:
    """Largest jump of derivative ``order`` at the interior breakpoints."""
    pp = traj.ppoly if order == 0 else traj.ppoly.derivative(order)
    h = np.diff(pp.x)
    k = pp.c.shape[0]
    powers = h[None, :] ** np.arange(k - 1, -1, -1)[:, None]
    left = np.einsum("kij,ki->ij", pp.c, powers)[:-1]
    return float(np.max(np.abs(left - pp.c[-1, 1:]), initial=0.0))


def dense(traj, n: int = 4001):
    return traj.sample(np.union1d(traj.times(n=n), traj.breakpoints()))


def assert_one_line(excinfo) -> None:
    message = str(excinfo.value)
    assert message and "\n" not in message


# ---------------------------------------------------------------------- cubics (Craig 7.3)
def test_craig_example_7_1_cubic():
    """15° → 75° in 3 s from rest to rest: a0 = 15, a1 = 0, a2 = 20, a3 = −4.44."""
    traj = cubic(15.0, 75.0, 3.0)
    a3, a2, a1, a0 = traj.coefficients[:, 0, 0]
    assert (a0, a1, a2) == pytest.approx((15.0, 0.0, 20.0), abs=TOL)
    assert a3 == pytest.approx(-40.0 / 9.0, abs=TOL)
    assert round(a3, 2) == -4.44
    s = traj.sample([0.0, 1.5, 3.0])
    np.testing.assert_allclose(s.q[:, 0], [15.0, 45.0, 75.0], atol=TOL)
    np.testing.assert_allclose(s.qd[:, 0], [0.0, 30.0, 0.0], atol=TOL)  # peak 1.5 Δθ/T
    np.testing.assert_allclose(s.qdd[:, 0], [40.0, 0.0, -40.0], atol=TOL)  # 6 Δθ/T²
    np.testing.assert_allclose(s.jerk[:, 0], -80.0 / 3.0, atol=TOL)
    assert traj.method == "cubic" and traj.dof == 1 and traj.duration == 3.0


def test_craig_example_7_1_in_radians_on_many_joints():
    q0 = np.radians([15.0, -30.0, 0.0])
    q1 = np.radians([75.0, 10.0, 0.0])
    traj = cubic(q0, q1, 3.0)
    a2 = 3 * (q1 - q0) / 9.0
    np.testing.assert_allclose(traj.coefficients[1, 0], a2, atol=TOL)
    np.testing.assert_allclose(traj.coefficients[0, 0], -2 * (q1 - q0) / 27.0, atol=TOL)


def test_cubic_with_boundary_velocities_craig_7_11():
    q0, q1, v0, v1, T = 1.0, -2.0, 0.5, -1.5, 2.0
    traj = cubic(q0, q1, T, v0=v0, v1=v1)
    a3, a2, a1, a0 = traj.coefficients[:, 0, 0]
    assert a0 == q0 and a1 == v0
    assert a2 == pytest.approx(3 / T**2 * (q1 - q0) - 2 / T * v0 - v1 / T, abs=TOL)
    assert a3 == pytest.approx(-2 / T**3 * (q1 - q0) + (v1 + v0) / T**2, abs=TOL)


@settings(max_examples=40, deadline=None)
@given(
    q0=joint_vectors(3),
    q1=joint_vectors(3),
    v0=joint_vectors(3),
    v1=joint_vectors(3),
    T=st.floats(0.1, 10.0),
)
def test_cubic_boundary_conditions(q0, q1, v0, v1, T):
    traj = cubic(q0, q1, T, v0=v0, v1=v1)
    s = traj.sample([0.0, T])
    np.testing.assert_allclose(s.q, [q0, q1], atol=TOL * 10)
    np.testing.assert_allclose(s.qd, [v0, v1], atol=TOL * 10)


@settings(max_examples=40, deadline=None)
@given(
    q0=joint_vectors(2),
    q1=joint_vectors(2),
    v0=joint_vectors(2),
    v1=joint_vectors(2),
    a0=joint_vectors(2),
    a1=joint_vectors(2),
    T=st.floats(0.2, 5.0),
)
def test_quintic_boundary_conditions(q0, q1, v0, v1, a0, a1, T):
    traj = quintic(q0, q1, T, v0=v0, v1=v1, a0=a0, a1=a1)
    s = traj.sample([0.0, T])
    np.testing.assert_allclose(s.q, [q0, q1], atol=1e-11)
    np.testing.assert_allclose(s.qd, [v0, v1], atol=1e-11)
    np.testing.assert_allclose(s.qdd, [a0, a1], atol=1e-11)
    assert traj.degree == 5 and traj.method == "quintic"


def test_quintic_coefficients_craig_7_20():
    th0, thf, v0, vf, a0, af, tf = 0.3, 1.7, -0.2, 0.4, 1.0, -0.5, 1.5
    c = quintic(th0, thf, tf, v0=v0, v1=vf, a0=a0, a1=af).coefficients[:, 0, 0][::-1]
    expected = [
        th0,
        v0,
        a0 / 2,
        (20 * thf - 20 * th0 - (8 * vf + 12 * v0) * tf - (3 * a0 - af) * tf**2) / (2 * tf**3),
        (30 * th0 - 30 * thf + (14 * vf + 16 * v0) * tf + (3 * a0 - 2 * af) * tf**2) / (2 * tf**4),
        (12 * thf - 12 * th0 - (6 * vf + 6 * v0) * tf - (a0 - af) * tf**2) / (2 * tf**5),
    ]
    np.testing.assert_allclose(c, expected, atol=TOL)


def test_min_jerk_is_the_closed_form():
    q0, q1, T = np.array([0.2, -1.0]), np.array([1.2, 0.5]), 2.5
    traj = min_jerk(q0, q1, T)
    t = np.linspace(0, T, 501)
    tau = (t / T)[:, None]
    np.testing.assert_allclose(
        traj.position(t), q0 + (q1 - q0) * (10 * tau**3 - 15 * tau**4 + 6 * tau**5), atol=TOL
    )
    np.testing.assert_allclose(
        traj.velocity(t), (q1 - q0) * (30 * tau**2 - 60 * tau**3 + 30 * tau**4) / T, atol=TOL
    )
    assert traj.method == "min-jerk"
    np.testing.assert_allclose(peak_values(traj, 1), 1.875 * np.abs(q1 - q0) / T, rtol=TOL)
    np.testing.assert_allclose(
        peak_values(traj, 2), 10 / math.sqrt(3) * np.abs(q1 - q0) / T**2, rtol=1e-10
    )


def test_cubic_peaks():
    traj = cubic([0.0, 1.0], [2.0, -2.0], 4.0)
    np.testing.assert_allclose(peak_values(traj, 1), 1.5 * np.array([2.0, 3.0]) / 4, rtol=TOL)
    np.testing.assert_allclose(peak_values(traj, 2), 6 * np.array([2.0, 3.0]) / 16, rtol=TOL)


# ---------------------------------------------------------------------- via points
def test_heuristic_velocities_craig_rule():
    """Average of the adjacent slopes if they have the same sign, else zero."""
    w = np.array([0.0, 10.0, 30.0, 20.0, 20.0, 25.0])
    t = np.array([0.0, 1.0, 2.0, 3.0, 4.0, 5.0])
    v = heuristic_velocities(w, t, v1=2.0)[:, 0]
    # slopes: 10, 20, −10, 0, 5
    np.testing.assert_allclose(v, [0.0, 15.0, 0.0, 0.0, 0.0, 2.0])


def test_cubic_via_heuristic_passes_through_with_continuous_velocity():
    traj = cubic_via(WAYPOINTS, TIMES)
    np.testing.assert_allclose(traj.position(TIMES), WAYPOINTS, atol=TOL)
    v = heuristic_velocities(WAYPOINTS, TIMES)
    np.testing.assert_allclose(traj.velocity(TIMES), v, atol=TOL)
    assert left_right(traj, 0) < TOL and left_right(traj, 1) < TOL
    assert left_right(traj, 2) > 1e-3  # the heuristic does not make q̈ continuous
    assert traj.method == "cubic" and traj.ppoly.x.tolist() == TIMES.tolist()


def test_craig_example_7_2_continuous_acceleration():
    """Two cubics with continuous acceleration at the via point, equal durations tf."""
    th0, thv, thg, tf = 5.0, 15.0, 40.0, 2.0
    traj = cubic_via([th0, thv, thg], [0.0, tf, 2 * tf], velocities="continuous")
    c = traj.coefficients[::-1, :, 0].T  # rows: segment, columns a0..a3
    expected = [
        [
            th0,
            0.0,
            (12 * thv - 3 * thg - 9 * th0) / (4 * tf**2),
            (-8 * thv + 3 * thg + 5 * th0) / (4 * tf**3),
        ],
        [
            thv,
            (3 * thg - 3 * th0) / (4 * tf),
            (-12 * thv + 6 * thg + 6 * th0) / (4 * tf**2),
            (8 * thv - 5 * thg - 3 * th0) / (4 * tf**3),
        ],
    ]
    np.testing.assert_allclose(c, expected, atol=TOL)


def test_continuous_via_cubics_solve_the_tridiagonal_system():
    traj = cubic_via(WAYPOINTS, TIMES, velocities="continuous", v0=[0.1, 0.0, -0.2])
    np.testing.assert_allclose(traj.position(TIMES), WAYPOINTS, atol=TOL)
    for order in (0, 1, 2):
        assert left_right(traj, order) < 1e-11
    np.testing.assert_allclose(traj.velocity(0.0)[0], [0.1, 0.0, -0.2], atol=TOL)
    np.testing.assert_allclose(traj.velocity(TIMES[-1])[0], 0.0, atol=TOL)
    reference = CubicSpline(TIMES, WAYPOINTS, bc_type=((1, [0.1, 0.0, -0.2]), (1, np.zeros(3))))
    np.testing.assert_allclose(traj.coefficients, reference.c, atol=1e-11)
    v = continuous_velocities(WAYPOINTS, TIMES, v0=[0.1, 0.0, -0.2])
    np.testing.assert_allclose(v, reference(TIMES, 1), atol=1e-11)


def test_cubic_via_given_velocities_and_errors():
    v = np.arange(15.0).reshape(5, 3) / 10
    traj = cubic_via(WAYPOINTS, TIMES, velocities=v)
    np.testing.assert_allclose(traj.velocity(TIMES), v, atol=TOL)
    with pytest.raises(InvalidInput, match="not both"):
        cubic_via(WAYPOINTS, TIMES, velocities=v, v0=0.0)
    with pytest.raises(InvalidInput, match="shape"):
        cubic_via(WAYPOINTS, TIMES, velocities=v[:4])
    with pytest.raises(InvalidInput, match="velocities must be"):
        cubic_via(WAYPOINTS, TIMES, velocities="smooth")


@settings(max_examples=30, deadline=None)
@given(
    w=st.lists(joint_vectors(2), min_size=2, max_size=7).map(np.array),
    h=st.lists(st.floats(0.1, 3.0), min_size=6, max_size=6),
    v0=joint_vectors(2),
    v1=joint_vectors(2),
)
def test_via_cubics_property(w, h, v0, v1):
    t = np.concatenate([[0.0], np.cumsum(h[: len(w) - 1])])
    for velocities in ("heuristic", "continuous"):
        traj = cubic_via(w, t, velocities=velocities, v0=v0, v1=v1)
        scale = 1 + np.abs(w).max() + np.abs([v0, v1]).max()
        np.testing.assert_allclose(traj.position(t), w, atol=TOL * 10 * scale)
        np.testing.assert_allclose(traj.velocity([0.0, t[-1]]), [v0, v1], atol=1e-11 * scale)
        assert left_right(traj, 1) < 1e-10 * scale
    assert left_right(traj, 2) < 1e-9 * scale


def test_quintic_via_is_c2_through_the_waypoints():
    a = np.linspace(-1, 1, 15).reshape(5, 3)
    for accelerations in (None, a):
        traj = quintic_via(WAYPOINTS, TIMES, accelerations=accelerations)
        np.testing.assert_allclose(traj.position(TIMES), WAYPOINTS, atol=TOL)
        expected = np.zeros_like(a) if accelerations is None else a
        np.testing.assert_allclose(traj.acceleration(TIMES), expected, atol=1e-11)
        for order in (0, 1, 2):
            assert left_right(traj, order) < 1e-11
    assert traj.method == "quintic"


def jerk_cost(traj: PiecewisePolynomial) -> float:
    """∫ q⃛² dt summed over joints (Gauss–Legendre, exact for the degrees here)."""
    x, wts = np.polynomial.legendre.leggauss(6)
    bp = traj.breakpoints()
    total = 0.0
    for a, b in zip(bp[:-1], bp[1:]):
        t = 0.5 * (b - a) * x + 0.5 * (a + b)
        total += 0.5 * (b - a) * float(np.sum(wts[:, None] * traj.jerk(t) ** 2))
    return total


def test_min_jerk_via_is_c4_and_minimises_jerk():
    traj = min_jerk_via(WAYPOINTS, TIMES)
    np.testing.assert_allclose(traj.position(TIMES), WAYPOINTS, atol=TOL)
    np.testing.assert_allclose(traj.velocity([0, TIMES[-1]]), 0.0, atol=TOL)
    np.testing.assert_allclose(traj.acceleration([0, TIMES[-1]]), 0.0, atol=1e-11)
    for order in range(5):
        assert left_right(traj, order) < 1e-9
    best = jerk_cost(traj)
    assert best < jerk_cost(quintic_via(WAYPOINTS, TIMES))
    rng = np.random.default_rng(3)
    for _ in range(5):  # admissible perturbations: zero at the knots, zero end v and a
        v = rng.normal(size=WAYPOINTS.shape)
        a = rng.normal(size=WAYPOINTS.shape)
        v[[0, -1]] = a[[0, -1]] = 0
        bump = quintic_via(np.zeros_like(WAYPOINTS), TIMES, velocities=v, accelerations=a)
        other = PiecewisePolynomial(TIMES, traj.coefficients + 0.1 * bump.coefficients)
        assert jerk_cost(other) > best
    assert traj.method == "min-jerk"


def test_min_jerk_via_two_waypoints_is_min_jerk():
    traj = min_jerk_via([[0.0, 1.0], [1.0, -1.0]], [0.0, 2.0])
    np.testing.assert_allclose(
        traj.coefficients, min_jerk([0.0, 1.0], [1.0, -1.0], 2.0).coefficients, atol=TOL
    )
    ends = min_jerk_via([0.0, 1.0, 3.0], [0.0, 1.0, 2.0], v0=0.5, v1=-1.0, a0=2.0, a1=1.0)
    s = ends.sample([0.0, 2.0])
    np.testing.assert_allclose(s.qd[:, 0], [0.5, -1.0], atol=1e-11)
    np.testing.assert_allclose(s.qdd[:, 0], [2.0, 1.0], atol=1e-10)


# ---------------------------------------------------------------------- LSPB (Craig 7.3)
def test_craig_lspb_blend_formula():
    """t_b = t/2 − √(θ̈² t² − 4 θ̈ (θf − θ0)) / (2 θ̈), θ̈ ≥ 4 (θf − θ0) / t² (Example 7.1's move)."""
    th0, thf, t = 15.0, 75.0, 3.0
    for acc in (26.7, 30.0, 80.0, 200.0):
        tb = float(blend_time(th0, thf, t, acc))
        assert tb == pytest.approx(
            t / 2 - math.sqrt(acc**2 * t**2 - 4 * acc * (thf - th0)) / (2 * acc), abs=TOL
        )
        # Craig 7.17: θ̈ t_b = (θ_h − θ_b) / (t_h − t_b): the blend meets the line to the midpoint
        theta_b = th0 + 0.5 * acc * tb**2
        assert acc * tb == pytest.approx((0.5 * (th0 + thf) - theta_b) / (t / 2 - tb), abs=1e-10)
        traj = lspb(th0, thf, amax=acc, duration=t)
        assert traj.breakpoints()[1] == pytest.approx(tb, abs=TOL)
        np.testing.assert_allclose(traj.acceleration(tb / 2), acc, atol=TOL)
        np.testing.assert_allclose(traj.position([0, t / 2, t])[:, 0], [15, 45, 75], atol=TOL)
    assert float(blend_time(80.0, 20.0, 3.0, 80.0)) == pytest.approx(0.2752551286084, abs=1e-12)
    assert float(blend_time(th0, thf, t, 4 * 60 / 9)) == pytest.approx(1.5, abs=1e-7)  # triangle
    with pytest.raises(InvalidInput, match="at least 26.6667") as e:
        blend_time(th0, thf, t, 26.0)
    assert_one_line(e)
    with pytest.raises(InvalidInput, match="too short"):
        lspb(th0, thf, amax=26.0, duration=t)


def test_lspb_min_time_formula():
    np.testing.assert_allclose(lspb_min_time([2.0, 0.5, 0.0], 1.0, 2.0), [2.5, 1.0, 0.0])
    np.testing.assert_allclose(lspb_min_time(1.0, np.inf, 4.0), 1.0)


@pytest.mark.parametrize("blends", ["common", "per-joint"])
def test_lspb_minimum_time_touches_the_limits(blends):
    q0, q1 = np.array([0.0, 0.0, 1.0]), np.array([1.0, -2.0, 0.5])
    vmax, amax = np.array([1.0, 1.5, 2.0]), np.array([2.0, 2.0, 0.5])
    traj = lspb(q0, q1, vmax=vmax, amax=amax, blends=blends)
    s = dense(traj)
    assert np.all(np.abs(s.qd) <= vmax * (1 + 1e-9))
    assert np.all(np.abs(s.qdd) <= amax * (1 + 1e-9))
    # joint 2 is the slowest (2/1.5 + 1.5/2 s) and reaches its speed and acceleration limits
    assert traj.duration == pytest.approx(2 / 1.5 + 1.5 / 2, abs=TOL)
    assert np.max(np.abs(s.qd[:, 1])) == pytest.approx(1.5, abs=TOL)
    assert np.max(np.abs(s.qdd[:, 1])) == pytest.approx(2.0, abs=TOL)
    np.testing.assert_allclose(traj.position([0, traj.duration]), [q0, q1], atol=TOL)
    np.testing.assert_allclose(traj.velocity([0, traj.duration]), 0.0, atol=TOL)
    assert left_right(traj, 0) < TOL and left_right(traj, 1) < TOL
    assert traj.check_limits(
        Limits(
            -np.full(3, np.inf),
            np.full(3, np.inf),
            vmax,
            amax,
            np.full(3, np.inf),
            np.full(3, np.inf),
        )
    ).ok
    if blends == "common":  # one blend time: a straight line in joint space
        direction = (q1 - q0) / np.linalg.norm(q1 - q0)
        d = s.q - q0
        np.testing.assert_allclose(d - np.outer(d @ direction, direction), 0.0, atol=TOL)
        assert traj.breakpoints().size == 4
    else:  # every moving joint blends at its own amax
        for j in range(3):
            assert np.max(np.abs(s.qdd[:, j])) == pytest.approx(amax[j], abs=TOL)


def test_lspb_common_limits_combine_over_joints():
    """Speed limit set by one joint, acceleration by another: both touched."""
    traj = lspb([0.0, 0.0], [1.0, 1.0], vmax=[0.5, 10.0], amax=[10.0, 1.0])
    s = dense(traj)
    assert np.max(np.abs(s.qd[:, 0])) == pytest.approx(0.5, abs=TOL)
    assert np.max(np.abs(s.qdd[:, 1])) == pytest.approx(1.0, abs=TOL)
    assert traj.duration == pytest.approx(1 / 0.5 + 0.5 / 1.0, abs=TOL)


def test_lspb_triangular_profile():
    traj = lspb([0.0, 0.0], [1.0, 0.25], vmax=10.0, amax=[1.0, 4.0])
    assert traj.duration == pytest.approx(2.0, abs=TOL)
    assert traj.breakpoints().tolist() == pytest.approx([0.0, 1.0, 2.0])
    assert np.max(np.abs(traj.velocity(traj.times(n=2001)))) == pytest.approx(1.0, abs=TOL)
    no_vmax = lspb(0.0, 1.0, amax=1.0)
    assert no_vmax.duration == pytest.approx(2.0, abs=TOL)


def test_lspb_given_duration_and_errors():
    traj = lspb([0.0, 1.0], [2.0, 1.0], vmax=2.0, amax=2.0, duration=5.0)
    assert traj.duration == 5.0
    np.testing.assert_allclose(traj.position(5.0)[0], [2.0, 1.0], atol=TOL)
    np.testing.assert_allclose(traj.velocity(np.linspace(0, 5, 101))[:, 1], 0.0, atol=TOL)
    with pytest.raises(InvalidInput, match=r"too short .* minimum is 2 s") as e:
        lspb(0.0, 2.0, vmax=2.0, amax=2.0, duration=1.9)
    assert_one_line(e)
    with pytest.raises(InvalidInput, match="give a duration"):
        lspb([1.0, 2.0], [1.0, 2.0], amax=1.0)
    still = lspb([1.0, 2.0], [1.0, 2.0], amax=1.0, duration=2.0)
    np.testing.assert_allclose(still.position([0.0, 1.0, 2.0]), [[1.0, 2.0]] * 3)
    with pytest.raises(InvalidInput, match="amax must be positive"):
        lspb(0.0, 1.0, amax=-1.0)
    with pytest.raises(InvalidInput, match="amax must be finite"):
        lspb(0.0, 1.0, amax=np.inf, vmax=1.0)
    with pytest.raises(InvalidInput, match="blends must be"):
        lspb(0.0, 1.0, amax=1.0, blends="shared")
    with pytest.raises(InvalidInput, match="2 values"):
        lspb([0.0, 0.0], [1.0, 1.0], amax=[1.0, 2.0, 3.0])


@settings(max_examples=40, deadline=None)
@given(
    q0=joint_vectors(3),
    q1=joint_vectors(3),
    vmax=st.lists(st.floats(0.1, 5.0), min_size=3, max_size=3),
    amax=st.lists(st.floats(0.1, 5.0), min_size=3, max_size=3),
    slower=st.floats(1.0, 3.0),
    blends=st.sampled_from(["common", "per-joint"]),
)
def test_lspb_property(q0, q1, vmax, amax, slower, blends):
    if np.all(q0 == q1):
        return
    fastest = lspb(q0, q1, vmax=vmax, amax=amax, blends=blends)
    traj = lspb(q0, q1, vmax=vmax, amax=amax, duration=fastest.duration * slower, blends=blends)
    for t in (fastest, traj):
        s = dense(t, 2001)
        assert np.all(np.abs(s.qd) <= np.array(vmax) * (1 + 1e-9))
        assert np.all(np.abs(s.qdd) <= np.array(amax) * (1 + 1e-9))
        np.testing.assert_allclose(t.position([0, t.duration]), [q0, q1], atol=1e-11)
        np.testing.assert_allclose(t.velocity([0, t.duration]), 0.0, atol=1e-11)
        assert left_right(t, 1) < 1e-10
    s = dense(fastest, 2001)
    touched = np.isclose(np.abs(s.qd).max(0), vmax, rtol=1e-9) | np.isclose(
        np.abs(s.qdd).max(0), amax, rtol=1e-9
    )
    assert np.any(touched)


def craig_via_reference(theta, td, acc):
    """Craig's via-point LSPB formulas for one joint, written out (eqs. 7.24–7.31)."""
    n = len(theta)
    blends, vel = [0.0] * n, [0.0] * (n - 1)
    sgn = np.sign
    a1 = sgn(theta[1] - theta[0]) * acc
    blends[0] = td[0] - math.sqrt(td[0] ** 2 - 2 * (theta[1] - theta[0]) / a1)
    vel[0] = (theta[1] - theta[0]) / (td[0] - blends[0] / 2)
    an = sgn(theta[-2] - theta[-1]) * acc
    blends[-1] = td[-1] - math.sqrt(td[-1] ** 2 + 2 * (theta[-1] - theta[-2]) / an)
    vel[-1] = (theta[-1] - theta[-2]) / (td[-1] - blends[-1] / 2)
    for k in range(1, n - 2):
        vel[k] = (theta[k + 1] - theta[k]) / td[k]
    accs = [a1] + [0.0] * (n - 2) + [an]
    for k in range(1, n - 1):
        accs[k] = sgn(vel[k] - vel[k - 1]) * acc
        blends[k] = (vel[k] - vel[k - 1]) / accs[k]
    linear = [td[k] - blends[k] / 2 - blends[k + 1] / 2 for k in range(n - 1)]
    linear[0] = td[0] - blends[0] - blends[1] / 2
    linear[-1] = td[-1] - blends[-1] - blends[-2] / 2
    return blends, vel, linear, accs


def test_craig_via_point_lspb_formulas():
    theta = np.array([10.0, 35.0, 25.0, 10.0])
    td = np.array([2.0, 1.0, 3.0])
    acc = 50.0
    traj = lspb_via(theta, amax=acc, durations=td)
    blends, vel, linear, accs = craig_via_reference(theta, td, acc)
    assert min(linear) > 0
    tau = np.concatenate([[0.0], np.cumsum(td)])
    # the first blend starts at rest at θ1 and lasts t1
    assert traj.breakpoints()[1] == pytest.approx(blends[0], abs=TOL)
    np.testing.assert_allclose(traj.acceleration(blends[0] / 2)[0], accs[0], atol=TOL)
    # linear segments: θ̇_jk, on the straight lines through the via points at the via times
    for k in range(3):
        start = blends[0] if k == 0 else tau[k] + blends[k] / 2
        mid = start + linear[k] / 2
        np.testing.assert_allclose(traj.velocity(mid)[0], vel[k], atol=TOL)
        through = tau[k + 1] if k < 2 else tau[k]
        line = theta[k + 1] if k < 2 else theta[k]
        assert traj.position(mid)[0, 0] == pytest.approx(line + vel[k] * (mid - through), abs=1e-11)
    # interior blends centred on the via times, t_k = (θ̇_kl − θ̇_jk)/θ̈_k long; near, not through
    for k in (1, 2):
        inside = tau[k] + np.array([-0.49, 0.0, 0.49]) * blends[k]
        np.testing.assert_allclose(traj.acceleration(inside)[:, 0], accs[k], atol=TOL)
        miss = traj.position(tau[k])[0, 0] - theta[k]
        assert miss == pytest.approx(accs[k] * blends[k] ** 2 / 8, abs=1e-11)
        assert abs(miss) > 1e-2
    assert traj.duration == pytest.approx(6.0, abs=TOL)
    np.testing.assert_allclose(traj.position([0.0, 6.0])[:, 0], [10.0, 10.0], atol=TOL)
    np.testing.assert_allclose(traj.velocity([0.0, 6.0])[:, 0], 0.0, atol=TOL)
    assert left_right(traj, 0) < TOL and left_right(traj, 1) < TOL
    assert np.max(np.abs(dense(traj).qdd)) == pytest.approx(acc, abs=TOL)


def test_lspb_via_multi_joint_limits_and_synchronised_ends():
    vmax, amax = np.array([1.0, 2.0, 1.5]), np.array([3.0, 4.0, 2.0])
    for exact in (False, "stop", "pseudo"):
        traj = lspb_via(WAYPOINTS, vmax=vmax, amax=amax, exact=exact)
        s = dense(traj, 8001)
        assert np.all(np.abs(s.qd) <= vmax * (1 + 1e-9)), exact
        assert np.all(np.abs(s.qdd) <= amax * (1 + 1e-9)), exact
        np.testing.assert_allclose(s.q[[0, -1]], WAYPOINTS[[0, -1]], atol=TOL)
        np.testing.assert_allclose(s.qd[[0, -1]], 0.0, atol=TOL)
        assert left_right(traj, 0) < TOL and left_right(traj, 1) < 1e-11
        assert traj.method == "lspb"
        # the allocation is near the minimum: some joint reaches a speed or acceleration limit
        assert np.any(np.isclose(np.abs(s.qd).max(0), vmax, rtol=1e-3))


def test_lspb_via_exact_variants_pass_through_the_vias():
    td = np.array([2.0, 2.5, 1.5, 2.0])
    tau = np.concatenate([[0.0], np.cumsum(td)])
    stop = lspb_via(WAYPOINTS, vmax=2.0, amax=4.0, durations=td, exact="stop")
    np.testing.assert_allclose(stop.position(tau), WAYPOINTS, atol=TOL)
    np.testing.assert_allclose(stop.velocity(tau), 0.0, atol=TOL)
    pseudo = lspb_via(WAYPOINTS, vmax=3.0, amax=4.0, durations=td, exact=True)
    np.testing.assert_allclose(pseudo.position(tau), WAYPOINTS, atol=TOL)
    assert np.max(np.abs(pseudo.velocity(tau[1:-1]))) > 0.1  # it does not stop
    with pytest.raises(InvalidInput, match="between the pseudo via points joint 2 moves at"):
        lspb_via(WAYPOINTS, vmax=2.0, amax=4.0, durations=td, exact="pseudo")
    near = lspb_via(WAYPOINTS, vmax=2.0, amax=4.0, durations=td)
    assert np.max(np.abs(near.position(tau[1:-1]) - WAYPOINTS[1:-1])) > 1e-2
    # automatic timing: the path still meets every via point
    auto = lspb_via(WAYPOINTS, vmax=2.0, amax=4.0, exact="pseudo")
    q = auto.position(np.linspace(0, auto.duration, 200001))
    for via in WAYPOINTS[1:-1]:
        assert np.min(np.linalg.norm(q - via, axis=1)) < 1e-4


def test_lspb_via_durations_and_errors():
    traj = lspb_via(WAYPOINTS, vmax=2.0, amax=4.0, duration=20.0)
    assert traj.duration == pytest.approx(20.0)
    with pytest.raises(InvalidInput, match="segment 1 .* too short") as e:
        lspb_via(WAYPOINTS, amax=1.0, durations=[0.5, 2.0, 2.0, 2.0])
    assert_one_line(e)
    with pytest.raises(InvalidInput, match="above its vmax"):
        lspb_via(WAYPOINTS, vmax=0.1, amax=10.0, durations=[2.0, 2.0, 2.0, 2.0])
    with pytest.raises(InvalidInput, match="too short for the blends"):
        lspb_via([0.0, 1.0, -1.0, 0.0], amax=1.0, durations=[3.0, 0.5, 3.0])
    with pytest.raises(InvalidInput, match="too short for vmax/amax"):
        lspb_via(WAYPOINTS, vmax=2.0, amax=4.0, duration=1.0)
    with pytest.raises(InvalidInput, match="2 values, expected 4"):
        lspb_via(WAYPOINTS, amax=1.0, durations=[1.0, 2.0])
    with pytest.raises(InvalidInput, match="positive"):
        lspb_via(WAYPOINTS, amax=1.0, durations=[1.0, 2.0, -1.0, 1.0])
    with pytest.raises(InvalidInput, match="not both"):
        lspb_via(WAYPOINTS, amax=1.0, durations=[1.0] * 4, duration=4.0)
    with pytest.raises(InvalidInput, match="segment 2 .* lasts 0.1 s, too short for vmax/amax"):
        lspb_via(WAYPOINTS, amax=1.0, durations=[3.0, 0.1, 3.0, 3.0], exact="stop")
    with pytest.raises(InvalidInput, match="exact must be"):
        lspb_via(WAYPOINTS, amax=1.0, exact="yes")
    with pytest.raises(InvalidInput, match="waypoints 2 and 3 are equal"):
        lspb_via([0.0, 1.0, 1.0, 2.0], amax=1.0)
    still = lspb_via([0.0, 1.0, 1.0, 2.0], amax=1.0, durations=[3.0, 1.0, 3.0])
    np.testing.assert_allclose(still.end, [2.0], atol=TOL)
    two = lspb_via([[0.0, 0.0], [1.0, 2.0]], vmax=1.0, amax=1.0)
    assert two.duration == pytest.approx(3.0)  # the slower joint: 2/1 + 1/1


# ---------------------------------------------------------------------- splines
@pytest.mark.parametrize("boundary", ["clamped", "natural", "not-a-knot"])
def test_cubic_spline_through_waypoints(boundary):
    traj = cubic_spline(WAYPOINTS, TIMES, boundary=boundary)
    np.testing.assert_allclose(traj.position(TIMES), WAYPOINTS, atol=TOL)
    for order in (0, 1, 2):
        assert left_right(traj, order) < 1e-11
    ends = traj.sample([0.0, TIMES[-1]])
    if boundary == "clamped":
        np.testing.assert_allclose(ends.qd, 0.0, atol=TOL)
    if boundary == "natural":
        np.testing.assert_allclose(ends.qdd, 0.0, atol=TOL)
    assert traj.method == "spline"


@pytest.mark.parametrize("degree", [3, 5])
def test_bspline_through_waypoints(degree):
    traj = bspline(WAYPOINTS, TIMES, degree=degree)
    assert traj.degree == degree and traj.method == "bspline"
    np.testing.assert_allclose(traj.position(TIMES), WAYPOINTS, atol=TOL)
    ends = traj.sample([0.0, TIMES[-1]])
    np.testing.assert_allclose(ends.qd, 0.0, atol=TOL)
    for order in range(degree):
        assert left_right(traj, order) < 1e-9
    if degree == 5:
        np.testing.assert_allclose(ends.qdd, 0.0, atol=1e-11)
        np.testing.assert_allclose(
            traj.coefficients, min_jerk_via(WAYPOINTS, TIMES).coefficients, atol=1e-10
        )
    else:
        np.testing.assert_allclose(
            traj.coefficients, cubic_spline(WAYPOINTS, TIMES).coefficients, atol=1e-10
        )


def test_spline_time_allocation():
    times = allocate_times(WAYPOINTS, duration=10.0)
    chords = np.linalg.norm(np.diff(WAYPOINTS, axis=0), axis=1)
    np.testing.assert_allclose(np.diff(times), 10 * chords / chords.sum(), atol=TOL)
    times = allocate_times(WAYPOINTS, vmax=1.0, amax=2.0)
    expected = np.max(lspb_min_time(np.abs(np.diff(WAYPOINTS, axis=0)), 1.0, 2.0), axis=1)
    np.testing.assert_allclose(np.diff(times), expected, atol=TOL)
    traj = cubic_spline(WAYPOINTS, vmax=[1.0, 2.0, 1.0], amax=[2.0, 2.0, 1.0])
    s = dense(traj)
    ratio = max(np.max(np.abs(s.qd) / [1.0, 2.0, 1.0]), np.max(np.abs(s.qdd) / [2.0, 2.0, 1.0]))
    assert ratio == pytest.approx(1.0, abs=1e-6)  # the shortest spline of that shape
    np.testing.assert_allclose(traj.position(traj.breakpoints()), WAYPOINTS, atol=TOL)
    with pytest.raises(InvalidInput, match="too short for vmax/amax: the minimum is"):
        cubic_spline(
            WAYPOINTS, duration=0.5 * traj.duration, vmax=[1.0, 2.0, 1.0], amax=[2.0, 2.0, 1.0]
        )
    with pytest.raises(InvalidInput, match="give times, a duration or vmax/amax"):
        cubic_spline(WAYPOINTS)
    with pytest.raises(InvalidInput, match="waypoints 2 and 3 are equal"):
        bspline([0.0, 1.0, 1.0], duration=2.0)
    with pytest.raises(InvalidInput, match="not both"):
        bspline(WAYPOINTS, TIMES, duration=3.0)
    with pytest.raises(InvalidInput, match="too short"):
        bspline(WAYPOINTS, TIMES, vmax=0.1)


def test_spline_errors():
    with pytest.raises(InvalidInput, match="boundary must be"):
        cubic_spline(WAYPOINTS, TIMES, boundary="periodic")
    with pytest.raises(InvalidInput, match="degree must be 3 or 5"):
        bspline(WAYPOINTS, TIMES, degree=4)
    with pytest.raises(InvalidInput, match="increase strictly") as e:
        cubic_spline(WAYPOINTS, [0.0, 1.0, 1.0, 2.0, 3.0])
    assert_one_line(e)
    with pytest.raises(InvalidInput, match="start at 0"):
        cubic_spline(WAYPOINTS, TIMES + 1)
    with pytest.raises(InvalidInput, match="4 values, expected 5"):
        cubic_spline(WAYPOINTS, TIMES[:4])
    with pytest.raises(InvalidInput, match="K ≥ 2"):
        cubic_spline([[1.0, 2.0]], [0.0])
    with pytest.raises(InvalidInput, match="NaN"):
        cubic_spline([[0.0, np.nan], [1.0, 1.0]], [0.0, 1.0])
    with pytest.raises(InvalidInput, match="end velocities or accelerations"):
        min_jerk_via(WAYPOINTS, vmax=1.0, v0=np.ones(3))


# ---------------------------------------------------------------------- dispatcher
def test_dispatcher_minimum_durations_are_exact():
    q0, q1 = np.array([0.0, 1.0]), np.array([2.0, -2.0])
    w = np.array([q0, q1])
    dq = np.abs(q1 - q0)
    vmax, amax = np.array([1.0, 2.0]), np.array([4.0, 1.0])
    cases = {
        "cubic": (1.5, 6.0),
        "quintic": (1.875, 10 / math.sqrt(3)),
        "min-jerk": (1.875, 10 / math.sqrt(3)),
    }
    for method, (cv, ca) in cases.items():
        T_v = joint_trajectory(method, w, vmax=vmax).duration
        T_a = joint_trajectory(method, w, amax=amax).duration
        assert T_v == pytest.approx(np.max(cv * dq / vmax), rel=1e-12)
        assert T_a == pytest.approx(np.max(np.sqrt(ca * dq / amax)), rel=1e-12)
        both = joint_trajectory(method, w, vmax=vmax, amax=amax)
        assert both.duration == pytest.approx(max(T_v, T_a), rel=1e-12)
        assert both.method == method
    lspb_traj = joint_trajectory("lspb", w, vmax=vmax, amax=amax)
    assert lspb_traj.duration == pytest.approx(
        lspb(q0, q1, vmax=vmax, amax=amax).duration, rel=1e-12
    )


@pytest.mark.parametrize("method", GENERATOR_METHODS)
def test_dispatcher_every_method(method):
    vmax, amax = np.array([1.0, 2.0, 1.5]), np.array([3.0, 4.0, 2.0])
    limits = Limits(
        -np.full(3, np.inf), np.full(3, np.inf), vmax, amax, np.full(3, np.inf), np.full(3, np.inf)
    )
    fastest = joint_trajectory(method, WAYPOINTS, vmax=vmax, amax=amax)
    check = fastest.check_limits(limits, samples=4001)
    assert check.ok, check.violations()
    assert max(check.ratios["velocity"].max(), check.ratios["acceleration"].max()) > 0.999
    slow = joint_trajectory(method, WAYPOINTS, duration=2 * fastest.duration, vmax=vmax, amax=amax)
    assert slow.duration == pytest.approx(2 * fastest.duration)
    for traj in (fastest, slow):
        assert traj.method == method
        np.testing.assert_allclose(traj.position([0, traj.duration]), WAYPOINTS[[0, -1]], atol=TOL)
        np.testing.assert_allclose(traj.velocity([0, traj.duration]), 0.0, atol=TOL)
        assert left_right(traj, 1) < 1e-11
    if method != "lspb":
        timed = joint_trajectory(method, WAYPOINTS, duration=6.0)
        assert timed.duration == pytest.approx(6.0)
        np.testing.assert_allclose(timed.position(timed.breakpoints()), WAYPOINTS, atol=TOL)
        given_times = joint_trajectory(method, WAYPOINTS, times=TIMES)
        np.testing.assert_allclose(given_times.position(TIMES), WAYPOINTS, atol=TOL)
    with pytest.raises(InvalidInput, match="too short"):
        joint_trajectory(method, WAYPOINTS, duration=0.5 * fastest.duration, vmax=vmax, amax=amax)


def test_dispatcher_options_and_errors():
    continuous = joint_trajectory("cubic", WAYPOINTS, times=TIMES, velocities="continuous")
    assert left_right(continuous, 2) < 1e-11
    natural = joint_trajectory("spline", WAYPOINTS, times=TIMES, boundary="natural")
    np.testing.assert_allclose(natural.acceleration([0, TIMES[-1]]), 0.0, atol=TOL)
    quintic_b = joint_trajectory("bspline", WAYPOINTS, duration=5.0, degree=5)
    assert quintic_b.degree == 5
    exact = joint_trajectory(
        "lspb", WAYPOINTS, amax=4.0, durations=np.diff(TIMES) * 3, exact="stop"
    )
    np.testing.assert_allclose(exact.position(3 * TIMES), WAYPOINTS, atol=TOL)
    per_joint = joint_trajectory("lspb", WAYPOINTS[:2], amax=4.0, vmax=1.0, blends="per-joint")
    assert per_joint.method == "lspb"
    two = joint_trajectory("lspb", WAYPOINTS[:2], amax=4.0, durations=[3.0], exact=True)
    assert two.duration == 3.0 and two.breakpoints().size == 4  # common blends
    one_joint = joint_trajectory("cubic", [0.0, 1.0], duration=2.0)
    assert one_joint.dof == 1
    errors = [
        (dict(method="septic"), "unknown trajectory method 'septic'; choose one of cubic"),
        (dict(method="cubic"), "give a duration, vmax/amax or times"),
        (dict(method="lspb", duration=3.0), "lspb needs an acceleration limit"),
        (dict(method="cubic", duration=3.0, boundary="natural"), "unknown option 'boundary'"),
        (dict(method="spline", duration=-1.0), "duration must be positive"),
        (dict(method="cubic", duration=3.0, times=TIMES), "not both"),
        (dict(method="quintic", vmax=0.0), "vmax must be positive"),
        (dict(method="min-jerk", amax=[1.0, 2.0]), "3 values"),
    ]
    for kwargs, message in errors:
        method = kwargs.pop("method")
        with pytest.raises(InvalidInput, match=message) as e:
            joint_trajectory(method, WAYPOINTS, **kwargs)
        assert_one_line(e)
    with pytest.raises(InvalidInput, match="K ≥ 2"):
        joint_trajectory("cubic", [[0.0, 1.0]], duration=1.0)
    with pytest.raises(InvalidInput, match="waypoints 1 and 2 are equal"):
        joint_trajectory("cubic", [[1.0], [1.0]], vmax=1.0)
    with pytest.raises(InvalidInput, match="does not move"):
        fit_to_limits(cubic(1.0, 1.0, 1.0), vmax=1.0)


# ---------------------------------------------------------------------- base operations on outputs
def test_time_scaled_and_then_on_generator_outputs():
    a = cubic([0.0, 1.0], [1.0, 0.0], 2.0)
    b = lspb([1.0, 0.0], [0.0, 2.0], vmax=1.0, amax=2.0)
    joined = a.then(b)
    assert isinstance(joined, PiecewisePolynomial)
    assert joined.duration == pytest.approx(a.duration + b.duration)
    assert joined.method == "cubic+lspb"
    assert left_right(joined, 0) < TOL and left_right(joined, 1) < TOL
    np.testing.assert_allclose(joined.position(a.duration + 0.3), b.position(0.3), atol=TOL)
    slow = joined.time_scaled(2.0)
    t = np.linspace(0, joined.duration, 101)
    np.testing.assert_allclose(slow.position(2 * t), joined.position(t), atol=TOL)
    np.testing.assert_allclose(slow.velocity(2 * t), joined.velocity(t) / 2, atol=TOL)
    np.testing.assert_allclose(slow.acceleration(2 * t), joined.acceleration(t) / 4, atol=TOL)
    assert slow.method == joined.method
    fitted = fit_to_limits(min_jerk(0.0, 1.0, 1.0), vmax=0.5)
    assert fitted.duration == pytest.approx(1.875 / 0.5)
    with pytest.raises(InvalidInput, match="do not meet"):
        a.then(cubic([0.0, 0.0], [1.0, 1.0], 1.0))


def test_input_validation():
    with pytest.raises(InvalidInput, match="duration must be positive"):
        cubic(0.0, 1.0, 0.0)
    with pytest.raises(InvalidInput, match="q0 has 2 joints and q1 has 3"):
        quintic([0.0, 0.0], [1.0, 1.0, 1.0], 1.0)
    with pytest.raises(InvalidInput, match="v0 has 3 values, expected 2"):
        cubic([0.0, 0.0], [1.0, 1.0], 1.0, v0=[1.0, 2.0, 3.0])
    with pytest.raises(InvalidInput, match="q1 contains NaN"):
        min_jerk(0.0, np.nan, 1.0)
    with pytest.raises(InvalidInput, match="1-D"):
        cubic(np.zeros((2, 2)), np.zeros((2, 2)), 1.0)
    with pytest.raises(InvalidInput, match="must be numbers"):
        cubic("a", 1.0, 1.0)
    with pytest.raises(InvalidInput, match="duration must be a number"):
        cubic(0.0, 1.0, "long")
    with pytest.raises(InvalidInput, match="accelerations must have shape"):
        quintic_via(WAYPOINTS, TIMES, accelerations=np.zeros((2, 3)))
    with pytest.raises(InvalidInput, match="velocities must be 'heuristic'"):
        quintic_via(WAYPOINTS, TIMES, velocities="continuous")


# ---------------------------------------------------------------------- resource limits


@pytest.mark.parametrize("method", GENERATOR_METHODS)
def test_absurdly_slow_limits_are_refused_in_one_line(method):
    w = np.array([[0.0, 0.0], [1.0, -0.5]])
    with pytest.raises(InvalidInput, match="make the motion last .* more than 1e\\+15 s"):
        joint_trajectory(method, w, vmax=1e-300, amax=1.0)
    slow = joint_trajectory(method, w, vmax=1e-9, amax=1.0)  # long, but still a trajectory
    with pytest.raises(ResourceLimitExceeded, match="trajectory samples"):
        slow.sample(dt=0.01)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"method": ["cubic"]}, "unknown trajectory method"),
        ({"method": "bspline", "degree": 3.0}, "degree must be 3 or 5"),
        ({"method": "spline", "boundary": ["clamped"]}, "boundary must be one of"),
        ({"method": "lspb", "amax": 1.0, "blends": None}, "blends must be one of"),
        ({"method": "cubic", "velocities": "bogus"}, "velocities must be"),
        ({"method": "quintic", "accelerations": np.zeros((2, 2)) + 1j}, "real"),
        ({"method": "cubic", "times": [0.0, 1j]}, "times must be numbers"),
        ({"method": "cubic", "vmax": [1.0, 1j]}, "vmax must be positive numbers"),
    ],
)
def test_bad_generator_options_are_invalid_input(kwargs, message):
    kwargs = {"duration": 2.0, **kwargs}
    if "times" in kwargs or "vmax" in kwargs:
        kwargs.pop("duration")
    method = kwargs.pop("method")
    with pytest.raises(InvalidInput, match=message):
        joint_trajectory(method, np.array([[0.0, 0.0], [1.0, -0.5]]), **kwargs)
    with pytest.raises(InvalidInput, match="waypoints must be numbers"):
        joint_trajectory("cubic", np.array([[0.0, 0.0], [1.0, -0.5]]) + 1j, duration=1.0)
