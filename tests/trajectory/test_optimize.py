"""Optimal B-splines through waypoints (manip.trajectory.optimize)."""

from __future__ import annotations

import json

import numpy as np
import pinocchio as pin
import pytest
from refusals import refused

from manip.errors import InvalidInput, JointLimitError, ResourceLimitExceeded
from manip.safety import resource_limits
from manip.trajectory import optimize
from manip.trajectory.base import PiecewisePolynomial
from manip.trajectory.limits import Limits
from manip.trajectory.optimize import SplineOptimization, clear_cache, optimize_spline
from manip.trajectory.optimize import solve as optimize_solve
from manip.trajectory.optimize.cache import KINEMATIC_NLPS, ROBOT_CACHE_KEY, NLPCache

#: Waypoints are passed to this distance [rad].
WAYPOINT_TOL = 1e-9
#: Kinematic limits hold at dense samples to this relative slack (hull bounds are sufficient
#: conditions: they hold everywhere, so only rounding is allowed).
LIMIT_TOL = 1e-9


@pytest.fixture(scope="module")
def panda_limits(panda) -> Limits:
    lim = Limits.from_robot(panda, acceleration=10.0, jerk=1000.0)
    # kinematic only: no torque limits
    return Limits(
        lim.lower, lim.upper, lim.velocity, lim.acceleration, lim.jerk, np.full(7, np.inf)
    )


@pytest.fixture(scope="module")
def waypoints(panda) -> np.ndarray:
    rng = np.random.default_rng(0)
    lo, hi = panda.lower, panda.upper
    return rng.uniform(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo), size=(10, 7))


@pytest.fixture(scope="module")
def fastest(waypoints, panda_limits) -> SplineOptimization:
    return optimize_spline(7, waypoints, panda_limits)


def dense_ratios(traj, limits: Limits, n: int = 20001) -> dict[str, float]:
    t = np.linspace(0.0, traj.duration, n)
    s = traj.sample(t)
    out = {}
    for name, values, lim in (
        ("velocity", s.qd, limits.velocity),
        ("acceleration", s.qdd, limits.acceleration),
        ("jerk", s.jerk, limits.jerk),
    ):
        out[name] = float(np.max(np.abs(values) / lim))
    out["position"] = float(
        max(np.max(s.q - limits.upper), np.max(limits.lower - s.q))
    )  # ≤ 0 inside
    return out


def jerk_integral(traj, n: int = 20001) -> float:
    t = np.linspace(0.0, traj.duration, n)
    return float(np.trapezoid(np.sum(traj.jerk(t) ** 2, axis=1), t))


# ---------------------------------------------------------------------- minimum time
def test_time_optimal_spline(fastest, waypoints, panda_limits) -> None:
    r = fastest
    assert r.success, r.reason
    assert r.status == "Solve_Succeeded"
    assert isinstance(r.trajectory, PiecewisePolynomial)
    assert r.trajectory.degree == 5
    np.testing.assert_allclose(
        r.trajectory.position(r.waypoint_times), waypoints, atol=WAYPOINT_TOL
    )
    assert r.waypoint_error <= WAYPOINT_TOL
    # at rest at both ends
    ends = [0.0, r.duration]
    np.testing.assert_allclose(r.trajectory.velocity(ends), 0.0, atol=1e-9)
    np.testing.assert_allclose(r.trajectory.acceleration(ends), 0.0, atol=1e-7)
    ratios = dense_ratios(r.trajectory, panda_limits)
    for name in ("velocity", "acceleration", "jerk"):
        assert ratios[name] <= 1 + LIMIT_TOL, (name, ratios[name])
    assert ratios["position"] <= 1e-12
    assert r.limit_check.ok
    # some limit is active (minimum time), and the optimum beats the feasible start
    assert max(ratios["velocity"], ratios["acceleration"], ratios["jerk"]) > 0.99
    assert r.duration < 0.9 * r.initial_duration
    assert r.waypoint_times[0] == 0.0 and r.waypoint_times[-1] == pytest.approx(r.duration)
    json.dumps(r.to_dict())


def test_cached_structure_is_reused(fastest, waypoints, panda_limits) -> None:
    again = optimize_spline(7, waypoints, panda_limits)
    assert not again.cold and again.build_time == 0.0
    assert again.duration == pytest.approx(fastest.duration, rel=1e-9)
    # new waypoints, same structure: still warm
    other = optimize_spline(7, waypoints[::-1].copy(), panda_limits)
    assert not other.cold and other.success


def test_clear_cache_forgets_kinematic_nlps(waypoints, panda_limits) -> None:
    optimize_spline(7, waypoints[:3], panda_limits, segments=2)
    assert len(KINEMATIC_NLPS) >= 1
    clear_cache()
    assert len(KINEMATIC_NLPS) == 0
    again = optimize_spline(7, waypoints[:3], panda_limits, segments=2)
    assert again.cold and again.build_time > 0.0


@pytest.mark.parametrize("degree", [3, 4])
def test_lower_degrees(degree, waypoints, panda_limits) -> None:
    r = optimize_spline(7, waypoints[:5], panda_limits, degree=degree, segments=3)
    assert r.success, r.reason
    assert r.trajectory.degree == degree
    ratios = dense_ratios(r.trajectory, panda_limits)
    assert max(ratios[k] for k in ("velocity", "acceleration", "jerk")) <= 1 + LIMIT_TOL
    assert r.waypoint_error <= WAYPOINT_TOL


def test_free_waypoint_times_are_faster(waypoints, panda_limits) -> None:
    W = waypoints[:6]
    chord = optimize_spline(7, W, panda_limits, segments=3)
    free = optimize_spline(7, W, panda_limits, segments=3, times="free")
    assert chord.success and free.success, (chord.reason, free.reason)
    assert free.duration <= chord.duration * (1 + 1e-6)
    assert free.waypoint_error <= WAYPOINT_TOL
    assert np.all(np.diff(free.waypoint_times) > 0)


# ---------------------------------------------------------------------- jerk
def test_jerk_objective_is_smoother(fastest, waypoints, panda_limits) -> None:
    D = 1.2 * fastest.duration
    smooth = optimize_spline(7, waypoints, panda_limits, objective="jerk", duration=D)
    assert smooth.success, smooth.reason
    assert smooth.duration == pytest.approx(D, rel=1e-12)
    ours = jerk_integral(smooth.trajectory)
    assert smooth.objective_value == pytest.approx(ours, rel=1e-3)
    assert ours < 0.8 * jerk_integral(fastest.trajectory.with_duration(D))
    assert smooth.waypoint_error <= WAYPOINT_TOL
    ratios = dense_ratios(smooth.trajectory, panda_limits)
    assert max(ratios[k] for k in ("velocity", "acceleration", "jerk")) <= 1 + LIMIT_TOL


def test_jerk_with_a_time_weight(fastest, waypoints, panda_limits) -> None:
    r = optimize_spline(7, waypoints, panda_limits, objective="jerk", time_weight=1.0)
    assert r.success, r.reason
    assert r.duration > fastest.duration


def test_given_times_with_a_fixed_duration(waypoints, panda_limits) -> None:
    W = waypoints[:4]
    times = np.array([0.0, 3.0, 4.0, 9.0])
    r = optimize_spline(7, W, panda_limits, objective="jerk", duration=9.0, times=times)
    assert r.success, r.reason
    np.testing.assert_allclose(r.waypoint_times, times, atol=1e-12)
    np.testing.assert_allclose(r.trajectory.position(times), W, atol=WAYPOINT_TOL)


def test_too_short_a_duration_fails_with_a_reason(fastest, waypoints, panda_limits) -> None:
    r = optimize_spline(
        7, waypoints, panda_limits, objective="jerk", duration=0.5 * fastest.duration
    )
    assert not r.success
    assert "cannot be met" in r.reason
    assert f"{fastest.duration:.4g} s" in r.reason


# ---------------------------------------------------------------------- torques
PUMA_W = np.array(
    [
        [0.0, -0.5, 0.3, 0.0, 0.5, 0.0],
        [0.8, -1.0, 0.0, 0.6, 0.2, 0.5],
        [1.5, -0.6, -0.5, 1.0, -0.3, 1.0],
    ]
)


def torques(robot, traj, n: int = 2001) -> np.ndarray:
    t = np.linspace(0.0, traj.duration, n)
    s = traj.sample(t)
    return np.array(
        [pin.rnea(robot.model, robot.data, q, v, a) for q, v, a in zip(s.q, s.qd, s.qdd)]
    )


@pytest.fixture(scope="module")
def puma_torque_case(puma):
    kinematic = Limits.from_robot(puma, velocity=3.0, acceleration=15.0, jerk=300.0)
    free = optimize_spline(6, PUMA_W, kinematic, segments=2)
    assert free.success, free.reason
    peak = np.abs(torques(puma, free.trajectory)).max(axis=0)
    gravity = np.abs([pin.computeGeneralizedGravity(puma.model, puma.data, w) for w in PUMA_W])
    effort = np.maximum(0.6 * peak, 1.2 * gravity.max(axis=0) + 0.5)
    limits = Limits.from_robot(puma, velocity=3.0, acceleration=15.0, jerk=300.0, effort=effort)
    return free, limits, effort


def test_torque_limits(puma, puma_torque_case) -> None:
    free, limits, effort = puma_torque_case
    r = optimize_spline(puma, PUMA_W, limits, segments=2, collocation=3)
    assert r.success, r.reason
    assert r.duration > 1.05 * free.duration  # the torque limits bind
    nlps = puma.cache.get(ROBOT_CACHE_KEY)  # torque problems are kept with the robot
    assert isinstance(nlps, NLPCache) and len(nlps) >= 1
    ratio = np.abs(torques(puma, r.trajectory, 4001)).max(axis=0) / effort
    assert ratio.max() <= 1 + 1e-9
    assert ratio.max() > 0.95
    assert r.waypoint_error <= WAYPOINT_TOL


def test_a_violated_limit_is_never_a_success(puma, puma_torque_case, monkeypatch) -> None:
    """One collocation point per piece and no retry: IPOPT converges, the torques between the
    collocation points exceed the limit, and the result says so."""
    _, limits, _ = puma_torque_case
    monkeypatch.setattr(optimize_solve, "TORQUE_RETRIES", 0)
    r = optimize_spline(puma, PUMA_W, limits, segments=2, collocation=1)
    assert r.status == "Solve_Succeeded"
    assert not r.success
    assert "effort limit exceeded" in r.reason


def test_effort_objective(puma, puma_torque_case) -> None:
    _, limits, effort = puma_torque_case
    fast = optimize_spline(puma, PUMA_W, limits, segments=2)
    D = 1.5 * fast.duration
    r = optimize_spline(puma, PUMA_W, limits, segments=2, objective="effort", duration=D)
    assert r.success, r.reason
    t = np.linspace(0.0, D, 2001)
    ours = np.trapezoid(np.sum(torques(puma, r.trajectory) ** 2, axis=1), t)
    slowed = np.trapezoid(np.sum(torques(puma, fast.trajectory.with_duration(D)) ** 2, axis=1), t)
    assert ours < slowed
    assert r.objective_value == pytest.approx(ours, rel=1e-2)
    assert np.abs(torques(puma, r.trajectory)).max(axis=0).max() <= effort.max()


# ---------------------------------------------------------------------- input
def test_bad_input(waypoints, panda_limits, panda) -> None:
    W = waypoints[:4]
    with pytest.raises(InvalidInput, match="objective"):
        optimize_spline(7, W, panda_limits, objective="speed")
    with pytest.raises(InvalidInput, match="do not give one"):
        optimize_spline(7, W, panda_limits, duration=3.0)
    with pytest.raises(InvalidInput, match="time_weight"):
        optimize_spline(7, W, panda_limits, objective="jerk")
    with pytest.raises(InvalidInput, match="robot"):
        optimize_spline(7, W, panda_limits, objective="effort", duration=3.0)
    with pytest.raises(InvalidInput, match="shape"):
        optimize_spline(7, W[:, :3], panda_limits)
    with pytest.raises(InvalidInput, match="degree"):
        optimize_spline(7, W, panda_limits, degree=7)
    with pytest.raises(InvalidInput, match="segments ≥"):
        optimize_spline(7, waypoints, panda_limits, degree=3, segments=1)
    with pytest.raises(InvalidInput, match="limits are for"):
        optimize_spline(6, W[:, :6], panda_limits)
    with pytest.raises(InvalidInput, match="times"):
        optimize_spline(7, W, panda_limits, times=[0.0, 1.0])
    bad = W.copy()
    bad[2, 3] = 1.0  # the Panda's joint 4 is below −0.07 rad
    with pytest.raises(JointLimitError, match="waypoint 3"):
        optimize_spline(7, bad, panda_limits)
    with pytest.raises(InvalidInput, match="needs a finite"):
        optimize_spline(7, W, Limits.unlimited(7))


# ---------------------------------------------------------------------- resource limits


def test_huge_nlps_are_refused_before_they_are_built(waypoints, panda_limits, panda):
    refused(lambda: optimize_spline(7, waypoints, panda_limits, segments=10**6),
            "constraint evaluations")
    with resource_limits(samples=1e15):
        exc = refused(lambda: optimize_spline(7, waypoints, panda_limits, segments=10**6),
                      "spline NLP of 9,000,005 control points × 7 joints would need")
        assert exc.option == "memory"
    torque = Limits.from_robot(panda, acceleration=10.0)
    refused(lambda: optimize_spline(panda, waypoints[:3], torque, collocation=10**7),
            "torque points")
    assert optimize.nlp_bytes(41, 7, 0) < optimize.CACHE_BYTES  # the defaults are cached


def test_timings_are_left_out_unless_asked(fastest):
    data = fastest.to_dict()
    assert not {"compute_time", "build_time", "solve_time", "cold"} & set(data)
    assert fastest.to_dict(timings=True)["timings"] == fastest.timings()


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"objective": "bogus"}, "unknown objective 'bogus' \\(valid: time, jerk, effort\\)"),
        ({"objective": ["time"]}, "unknown objective"),
        ({"degree": 3.5}, "degree must be 3, 4 or 5"),
        ({"degree": "5"}, "degree must be 3, 4 or 5"),
        ({"segments": 2.5}, "segments must be an integer ≥ 1"),
        ({"check_samples": 1}, "check_samples must be an integer ≥ 2"),
        ({"solver_options": "fast"}, "solver_options must be a dict"),
        ({"times": np.linspace(0, 1, 10) + 1j}, "times must be a mode name or 10 numbers"),
        ({"objective": "jerk", "time_weight": "a"}, "needs time_weight > 0"),
        ({"objective": "jerk", "duration": 1j}, "duration must be a number"),
        ({"objective": "jerk", "duration": 1e-300}, "duration must lie in \\[1e-09, 1e\\+15\\] s"),
    ],
)
def test_bad_arguments_are_invalid_input(waypoints, panda_limits, kwargs, message):
    with pytest.raises(InvalidInput, match=message) as info:
        optimize_spline(7, waypoints, panda_limits, **kwargs)
    assert not isinstance(info.value, ResourceLimitExceeded)


def test_complex_waypoints_are_invalid_input(waypoints, panda_limits):
    with pytest.raises(InvalidInput, match="waypoints must be an \\(M, dof\\) array of real"):
        optimize_spline(7, waypoints + 1j, panda_limits)
