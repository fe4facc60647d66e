"""One solve of a built spline NLP: IPOPT from the feasible start, torque retries, and the
:class:`SplineOptimization` it gives.

Torques are constrained at the collocation points only, so after the solve they are checked at
dense samples and, if a limit is exceeded, the torque bounds are tightened by the excess and
the problem is solved again (warm), up to :data:`TORQUE_RETRIES` times. The control points are
projected onto the waypoint constraints after the solve (waypoints passed to 1e-9).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from manip.spatial import FloatArray
from manip.trajectory.limits import LimitCheck, Limits
from manip.trajectory.optimize.bspline import (
    breakpoints,
    difference_matrices,
    knot_vector,
    to_ppoly,
    waypoint_rows,
)
from manip.trajectory.optimize.nlp import SplineNLP
from manip.trajectory.optimize.problem import CONVERGED, SplineProblem
from manip.trajectory.optimize.result import SplineOptimization
from manip.trajectory.optimize.start import (
    feasible_duration,
    hull_duration,
    initial_points,
    warm_variables,
)

__all__ = ["TORQUE_RETRIES", "duration_hint", "project", "solve_nlp"]

#: How many times a torque-limited solve is repeated with tightened torque bounds.
TORQUE_RETRIES = 3


def solve_nlp(
    nlp: SplineNLP,
    cold: bool,
    problem: SplineProblem,
    started: float,
    start: SplineOptimization | None = None,
) -> SplineOptimization:
    """Solve ``nlp`` for ``problem``.

    Args:
        nlp: The NLP of the problem's structure.
        cold: It was built by this call (reported, and its build time counted).
        problem: The checked problem.
        started: ``time.perf_counter()`` at the start of the call.
        start: A solution of the same waypoints to start from (else the feasible start).
    """
    W, limits, objective, duration = (
        problem.waypoints,
        problem.limits,
        problem.objective,
        problem.duration,
    )
    weight, torque = problem.weight, problem.torque
    dof, n, n_free, p, M = nlp.dof, nlp.n, nlp.n_free, nlp.p, nlp.M
    sig0 = problem.fractions[1:-1]
    tk0 = knot_vector(breakpoints(problem.fractions, nlp.segments), p)
    Bw = waypoint_rows(tk0, p, M, nlp.segments, n)
    D1, D2, D3 = difference_matrices(tk0, p, n)
    C0 = initial_points(Bw, D2, W, n)
    T_hull = hull_duration(C0, (D1, D2, D3), limits)

    # the feasible start: slow enough for the hull bounds and the collocated torques
    torque_bounds = limits.effort.copy()
    T_init = feasible_duration(nlp, C0, W, sig0, weight, T_hull, torque_bounds if torque else None)
    if duration is not None:
        T0, z_lo, z_hi = duration, 1.0, 1.0
    else:
        T0, z_lo, z_hi = T_init, 1e-6, np.inf
    x0 = nlp.pack(C0, 1.0, sig0)
    if start is not None:  # warm start from a solution of the same waypoints (chord times)
        x0 = warm_variables(nlp, start.control_points, start.duration, T0, sig0)
    fscale = 1.0
    if objective != "time":
        f0 = nlp.objective(x0, nlp.params(W, T0, sig0, weight, 1.0))
        fscale = max(abs(f0), 1e-12)
    lbx, ubx = _variable_bounds(nlp, limits, z_lo, z_hi)

    iterations = 0
    solve_time = 0.0
    status = ""
    x_cur = x0
    par = nlp.params(W, T0, sig0, weight, fscale)
    attempts = TORQUE_RETRIES + 1 if torque else 1
    check = None
    traj = None
    C = C0
    T = T0
    sig = sig0
    for attempt in range(attempts):
        lbg, ubg = nlp.constraints.bounds(W, limits, torque_bounds)
        with nlp.lock:
            t0 = time.perf_counter()
            result = nlp.solver(x0=x_cur, p=par, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
            solve_time += time.perf_counter() - t0
            stats = nlp.solver.stats()
        status = str(stats.get("return_status", "unknown"))
        iterations += int(stats.get("iter_count", 0))
        x_new = np.asarray(result["x"].full()).reshape(-1)
        sig_new = x_new[n_free * dof + 1 :] if nlp.free_times else sig0
        valid = bool(
            np.all(np.isfinite(x_new))
            and x_new[n_free * dof] > 0
            and np.all(np.diff(np.concatenate([[0.0], sig_new, [1.0]])) > 0)
        )
        if not valid:  # a failed solve can end anywhere: keep the (feasible) start instead
            status = f"{status}, invalid point"
            x_new = x_cur
        x_cur = x_new
        C, T, sig, knots = _solution(nlp, x_cur, W, T0, sig0, tk0, Bw)
        traj = to_ppoly(knots, C, p)
        check = traj.check_limits(
            limits,
            robot=problem.robot if torque else None,
            payload=problem.payload,
            samples=problem.check_samples,
        )
        if status not in CONVERGED or check.ok or not torque:
            break
        kinematic = [v for v in check.violations() if not v.startswith("effort")]
        if kinematic or attempt == attempts - 1:
            break
        ratio = check.ratios["effort"]
        torque_bounds = np.where(ratio > 1.0, torque_bounds / (ratio * (1 + 1e-3)), torque_bounds)

    assert traj is not None and check is not None
    waypoint_times = np.concatenate([[0.0], sig, [1.0]]) * T
    waypoint_error = float(np.max(np.abs(traj.position(waypoint_times) - W)))
    reason = _failure(status, check, waypoint_error, problem, C0)
    converged = status in CONVERGED
    success = converged and check.ok and waypoint_error <= 1e-9
    value = T if objective == "time" else nlp.objective(x_cur, par)
    details: dict[str, Any] = {
        "degree": p,
        "segments": problem.segments,
        "times": problem.times,
        "collocation": problem.collocation,
        "torque_bounds": torque_bounds.tolist() if torque else None,
        "variables": nlp.n_x,
        "constraints": nlp.n_g,
    }
    return SplineOptimization(
        trajectory=traj,
        success=bool(success),
        reason=reason,
        duration=float(T),
        waypoint_times=waypoint_times,
        objective=objective,
        objective_value=value,
        status=status,
        iterations=iterations,
        compute_time=time.perf_counter() - started,
        build_time=nlp.build_time if cold else 0.0,
        solve_time=solve_time,
        cold=cold,
        initial_duration=float(T_init),
        limit_check=check,
        waypoint_error=waypoint_error,
        degree=p,
        control_points=C,
        knots=knots,
        details=details,
    )


def _variable_bounds(
    nlp: SplineNLP, limits: Limits, z_lo: float, z_hi: float
) -> tuple[FloatArray, FloatArray]:
    """``(lbx, ubx)``: the control points inside the position limits, the duration scale in
    ``[z_lo, z_hi]`` and free waypoint parameters in [0, 1]."""
    lbx: list[ArrayLike] = [np.repeat(np.maximum(limits.lower, -1e19), nlp.n_free), [z_lo]]
    ubx: list[ArrayLike] = [np.repeat(np.minimum(limits.upper, 1e19), nlp.n_free), [z_hi]]
    if nlp.free_times:
        lbx.append(np.zeros(nlp.M - 2))
        ubx.append(np.ones(nlp.M - 2))
    return np.concatenate(lbx), np.concatenate(ubx)


def _solution(
    nlp: SplineNLP,
    x: FloatArray,
    W: FloatArray,
    T0: float,
    sig0: FloatArray,
    tk0: FloatArray,
    Bw: FloatArray,
) -> tuple[FloatArray, float, FloatArray, FloatArray]:
    """``(control points, duration [s], interior waypoint parameters, time knots [s])`` of the
    variables ``x``, the control points projected onto the waypoints."""
    n, n_free, dof, p, M = nlp.n, nlp.n_free, nlp.dof, nlp.p, nlp.M
    X = x[: n_free * dof].reshape(n_free, dof, order="F")
    z = float(x[n_free * dof])
    sig = x[n_free * dof + 1 :] if nlp.free_times else sig0
    T = T0 * z
    if nlp.free_times:
        tk_s = knot_vector(breakpoints(np.concatenate([[0.0], sig, [1.0]]), nlp.segments), p)
        Bw_s = waypoint_rows(tk_s, p, M, nlp.segments, n)
    else:
        tk_s, Bw_s = tk0, Bw
    C = np.concatenate([np.repeat(W[:1], 3, axis=0), X, np.repeat(W[-1:], 3, axis=0)])
    C = project(C, Bw_s, W)
    return C, T, sig, tk_s * T


def _failure(
    status: str,
    check: LimitCheck,
    waypoint_error: float,
    problem: SplineProblem,
    C0: FloatArray,
) -> str:
    """Why the solve failed, in one sentence (``""`` on success); ``C0``: the start's control
    points."""
    limits, duration = problem.limits, problem.duration
    if status not in CONVERGED:
        reason = f"IPOPT did not converge ({status})"
        if duration is not None:
            reason += duration_hint(problem.waypoints, limits, duration)
        out = np.flatnonzero(np.any((C0 < limits.lower) | (C0 > limits.upper), axis=0))
        if out.size:
            reason += (
                f"; the initial control polygon leaves the position limits of joint "
                f"{', '.join(str(j + 1) for j in out)} (the control points must stay inside "
                "them): more segments give the spline room"
            )
        return reason
    if not check.ok:
        return "limits exceeded at dense samples: " + "; ".join(check.violations())
    if waypoint_error > 1e-9:
        return f"waypoints missed by {waypoint_error:.3g}"
    return ""


def project(C: FloatArray, Bw: FloatArray, W: FloatArray) -> FloatArray:
    """The control points moved (least change) so that the interior waypoints hold exactly."""
    n = C.shape[0]
    if Bw.shape[0] == 0 or n <= 6:
        return C
    A = Bw[:, 3 : n - 3]
    residual = Bw @ C - W[1:-1]
    step = np.linalg.lstsq(A, residual, rcond=None)[0]
    out = C.copy()
    out[3 : n - 3] -= step
    return out


def duration_hint(W: FloatArray, limits: Limits, duration: float) -> str:
    """Why a fixed duration may be too short: the joints' travel at their speed limits."""
    travel = np.abs(np.diff(W, axis=0)).sum(axis=0)
    with np.errstate(divide="ignore"):
        need = np.where(np.isfinite(limits.velocity), travel / limits.velocity, 0.0)
    j = int(np.argmax(need))
    if need[j] > duration:
        return (
            f": the limits cannot be met in {duration:g} s (joint {j + 1} travels "
            f"{travel[j]:.4g} at ≤ {limits.velocity[j]:.4g} per second: at least {need[j]:.4g} s)"
        )
    return f": the limits may be too tight for {duration:g} s (try a longer duration)"
