"""The entry point :func:`optimize_spline`: check the problem, take its NLP from the cache (or
build it), solve it, and with ``times="free"`` start from the chord-length solution.

A failed fixed-duration problem says how long the motion must be (the minimum-time spline
under the same limits).
"""

from __future__ import annotations

import dataclasses
import time
from typing import TYPE_CHECKING, Any

from numpy.typing import ArrayLike

from manip.trajectory.limits import Limits
from manip.trajectory.optimize.cache import cached_nlp, nlp_key
from manip.trajectory.optimize.nlp import SplineNLP, build_nlp, check_nlp
from manip.trajectory.optimize.problem import (
    CONVERGED,
    SplineProblem,
    ipopt_options,
    spline_problem,
)
from manip.trajectory.optimize.result import SplineOptimization
from manip.trajectory.optimize.solve import solve_nlp

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = ["optimize_spline"]


def optimize_spline(
    robot_or_dof: Robot | int,
    waypoints: ArrayLike,
    limits: Limits,
    *,
    objective: str = "time",
    degree: int = 5,
    segments: int = 4,
    duration: float | None = None,
    times: str | ArrayLike = "chord",
    time_weight: float | None = None,
    robot: Robot | None = None,
    payload: Any = None,
    collocation: int = 3,
    solver_options: dict[str, Any] | None = None,
    check_samples: int = 2001,
) -> SplineOptimization:
    """An optimal B-spline through waypoints, at rest at both ends.

    Args:
        robot_or_dof: The robot (its joints; also used for torques) or the number of joints.
        waypoints: Joint values to pass through, shape (M ≥ 2, dof) [rad] / [m].
        limits: Joint limits (:meth:`Limits.from_robot`); position, velocity, acceleration and
            jerk limits always apply, torque limits when a robot is given.
        objective: ``"time"`` (shortest duration), ``"jerk"`` (least ``∫‖q⃛‖² dt``) or
            ``"effort"`` (least ``∫‖τ‖² dt``; needs a robot).
        degree: Spline degree, 3 (jerk piecewise constant) to 5 (jerk continuous).
        segments: Spline pieces per waypoint interval (≥ 1; more pieces, more freedom).
        duration: Fixed duration [s] (``"jerk"`` and ``"effort"``); ``None`` optimises it.
        times: When the waypoints are passed: ``"chord"`` (in proportion to the cumulative
            joint-space distance), ``"uniform"``, ``"free"`` (optimised too; nonconvex), or
            M increasing times [s] (only their proportions matter when the duration is free).
        time_weight: With a free duration, ``"jerk"`` and ``"effort"`` minimise
            ``objective + time_weight · T`` (units of the objective per second); required
            then.
        robot: The robot for torques, when ``robot_or_dof`` is a number.
        payload: A :class:`manip.dynamics.Payload` for the torques.
        collocation: Gauss points per spline piece where torques are constrained and the
            effort integral is evaluated.
        solver_options: IPOPT options added to or overriding :data:`IPOPT_OPTIONS`.
        check_samples: Dense samples of the final limit check.

    Returns:
        The :class:`SplineOptimization`; ``success`` only if IPOPT converged and every limit
        holds at the dense samples.

    Raises:
        InvalidInput: malformed arguments (shapes, an unknown objective, a waypoint outside the
            position limits, too few spline pieces for the waypoints, no limit that bounds a
            duration).
    """
    started = time.perf_counter()
    problem = spline_problem(
        robot_or_dof,
        waypoints,
        limits,
        objective=objective,
        degree=degree,
        segments=segments,
        duration=duration,
        times=times,
        time_weight=time_weight,
        robot=robot,
        payload=payload,
        collocation=collocation,
        solver_options=solver_options,
        check_samples=check_samples,
    )
    robot, W = problem.robot, problem.waypoints
    dynamics_model = None
    if problem.dynamics:
        from manip import dynamics

        assert robot is not None
        loaded = dynamics.with_payload(robot, payload) if payload is not None else robot
        dynamics_model = (robot, loaded.model)
    ipopt = ipopt_options(problem.solver_options, dynamics_model is not None)
    key = nlp_key(problem, ipopt)

    def build() -> SplineNLP:
        return build_nlp(
            problem.dof,
            W.shape[0],
            problem.degree,
            problem.segments,
            problem.objective,
            problem.kinds,
            problem.free_times,
            dynamics_model,
            problem.collocation,
            problem.torque,
            ipopt,
        )

    start = None
    if problem.free_times:
        # start from the chord-length solution (feasible and near-optimal for the free problem)
        start = optimize_spline(
            problem.dof,
            W,
            problem.limits,
            objective=problem.objective,
            degree=problem.degree,
            segments=problem.segments,
            duration=problem.duration,
            times="chord",
            time_weight=time_weight,
            robot=robot,
            payload=payload,
            collocation=problem.collocation,
            solver_options=problem.solver_options,
            check_samples=problem.check_samples,
        )
    n = problem.control_points
    torque_points = problem.segments * (W.shape[0] - 1) * problem.collocation
    need = check_nlp(
        n, problem.dof, W.shape[0], torque_points if dynamics_model is not None else 0, ipopt
    )
    nlp, cold = cached_nlp(key, robot if key.dynamics else None, build, need)
    result = solve_nlp(nlp, cold, problem, started, start)
    if start is not None:
        result = _after_chord_start(result, start, started)
    if (
        problem.duration is not None
        and result.status not in CONVERGED
        and (any(problem.kinds) or problem.torque)
    ):
        result = _with_fastest(result, problem, times, started)
    return result


def _after_chord_start(
    result: SplineOptimization, start: SplineOptimization, started: float
) -> SplineOptimization:
    """The free-time ``result`` (or the chord-length ``start`` when only it succeeded) with
    the iterations and times of both solves."""
    if not result.success and start.success:
        note = f"the free-time solve failed ({result.reason}); waypoint times by chord length"
        details = dict(start.details)
        details.update({"times": "chord", "note": note})
        base = dataclasses.replace(start, details=details)
    else:
        base = result
    return dataclasses.replace(
        base,
        iterations=start.iterations + result.iterations,
        compute_time=time.perf_counter() - started,
        solve_time=start.solve_time + result.solve_time,
        build_time=start.build_time + result.build_time,
        cold=start.cold or result.cold,
    )


def _with_fastest(
    result: SplineOptimization, problem: SplineProblem, times: Any, started: float
) -> SplineOptimization:
    """A failed fixed-duration ``result`` that says how long the motion must be: the
    minimum-time spline under the same limits (when it is longer than the duration)."""
    duration = problem.duration
    assert duration is not None
    fastest = optimize_spline(
        problem.dof,
        problem.waypoints,
        problem.limits,
        degree=problem.degree,
        segments=problem.segments,
        times=times,
        robot=problem.robot,
        payload=problem.payload,
        collocation=problem.collocation,
        solver_options=problem.solver_options,
        check_samples=problem.check_samples,
    )
    if fastest.success and fastest.duration > duration:
        reason = (
            f"the limits cannot be met in {duration:g} s: the fastest spline through these "
            f"waypoints takes {fastest.duration:.4g} s (IPOPT: {result.status})"
        )
        result = dataclasses.replace(
            result, reason=reason, compute_time=time.perf_counter() - started
        )
    return result
