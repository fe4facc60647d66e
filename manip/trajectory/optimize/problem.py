"""The problem :func:`optimize_spline` is given: objectives, waypoint times, solver options and
the checks of its arguments.

Waypoint times. The waypoints' parameters ``u_k ∈ [0, 1]`` are fixed (``times="chord"``:
cumulative chord length, the default; ``"uniform"``; or given times): the problem is then
linear in the control points for a given duration and the feasible set grows with it, so IPOPT
converges reliably from the feasible start. ``times="free"`` makes the interior ``u_k``
variables too, which shortens ``"time"`` solutions but makes the problem nonconvex.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.safety import quote
from manip.spatial import FloatArray
from manip.trajectory.arguments import positive_duration
from manip.trajectory.limits import Limits
from manip.validate import choice, integer, number, real_array

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = [
    "CONVERGED",
    "IPOPT_DYNAMICS_OPTIONS",
    "IPOPT_OPTIONS",
    "MARGIN",
    "OBJECTIVES",
    "WAYPOINT_TIMES",
    "SplineProblem",
    "checked_solver_options",
    "checked_waypoints",
    "ipopt_options",
    "robot_and_dof",
    "spline_problem",
    "spline_settings",
    "time_settings",
    "waypoint_fractions",
]

#: Valid ``objective`` values.
OBJECTIVES = ("time", "jerk", "effort")

#: Valid string ``times`` values (or give the waypoint times as numbers).
WAYPOINT_TIMES = ("chord", "uniform", "free")

#: Relative margin kept from each kinematic limit inside the NLP (so that IPOPT's constraint
#: tolerance cannot push a hull bound past the limit).
MARGIN = 1e-7

#: Default IPOPT options (``solver_options`` adds or overrides).
IPOPT_OPTIONS: dict[str, Any] = {
    "print_level": 0,
    "sb": "yes",
    "tol": 1e-8,
    "constr_viol_tol": 1e-9,
    "max_iter": 500,
    "mu_strategy": "adaptive",
}

#: Added for problems with torques (torque limits or the effort objective): exact second
#: derivatives of RNEA at every collocation point make the NLP slow to build (Panda, 10
#: waypoints: 14 s) and each iteration costly; IPOPT's L-BFGS approximation builds in a quarter
#: of the time and solves 2–3× faster there.
IPOPT_DYNAMICS_OPTIONS: dict[str, Any] = {"hessian_approximation": "limited-memory"}

#: IPOPT statuses that count as converged.
CONVERGED = ("Solve_Succeeded", "Solved_To_Acceptable_Level")


def ipopt_options(solver_options: dict[str, Any] | None, dynamics: bool) -> dict[str, Any]:
    """:data:`IPOPT_OPTIONS` (plus :data:`IPOPT_DYNAMICS_OPTIONS` for problems with torques)
    updated by ``solver_options`` (an ``"ipopt."`` prefix is dropped)."""
    options = dict(IPOPT_OPTIONS)
    if dynamics:
        options.update(IPOPT_DYNAMICS_OPTIONS)
    if solver_options:
        for key, value in solver_options.items():
            options[key.removeprefix("ipopt.")] = value
    return options


def robot_and_dof(robot_or_dof: Any, robot: Robot | None) -> tuple[Robot | None, int]:
    """The robot (or ``None``) and the joint count of :func:`optimize_spline`'s first
    arguments."""
    from manip.model.robot import Robot as _Robot

    if isinstance(robot_or_dof, _Robot):
        if robot is not None and robot is not robot_or_dof:
            raise InvalidInput("give the robot once (robot_or_dof or robot=)")
        return robot_or_dof, robot_or_dof.nv
    if isinstance(robot_or_dof, (int, np.integer)) and not isinstance(robot_or_dof, bool):
        dof = integer(robot_or_dof, "robot_or_dof (joint count)")
        if robot is not None and robot.nv != dof:
            raise InvalidInput(f"{robot.name} has {robot.nv} joints, not {dof}")
        return robot, dof
    raise InvalidInput(f"robot_or_dof must be a Robot or a joint count, got {quote(robot_or_dof)}")


def checked_waypoints(waypoints: ArrayLike, limits: Limits, dof: int) -> FloatArray:
    """The waypoints as ``(M ≥ 2, dof)`` inside the position limits."""
    try:
        W = real_array(waypoints, "waypoints", finite=False)
    except InvalidInput:
        raise InvalidInput("waypoints must be an (M, dof) array of real numbers") from None
    if W.ndim != 2 or W.shape[0] < 2 or W.shape[1] != dof:
        raise InvalidInput(f"waypoints must have shape (M ≥ 2, {dof}), got {W.shape}")
    if not np.all(np.isfinite(W)):
        raise InvalidInput("waypoints contain NaN or inf")
    outside = (W < limits.lower - 1e-12) | (W > limits.upper + 1e-12)
    if np.any(outside):
        k, j = (int(v[0]) for v in np.nonzero(outside))
        from manip.errors import JointLimitError

        raise JointLimitError(
            f"waypoint {k + 1} has joint {j + 1} at {W[k, j]:.6g}, outside its limits "
            f"[{limits.lower[j]:.6g}, {limits.upper[j]:.6g}]"
        )
    return W


def spline_settings(
    degree: Any, segments: Any, collocation: Any, check_samples: Any
) -> tuple[int, int, int, int]:
    """``(degree, segments, collocation, check_samples)`` as checked integers."""
    if isinstance(degree, (bool, np.bool_)) or not isinstance(degree, (int, np.integer, float)):
        raise InvalidInput(f"degree must be 3, 4 or 5, got {quote(degree)}")
    if degree not in (3, 4, 5):
        raise InvalidInput(f"degree must be 3, 4 or 5, got {quote(degree)}")
    counts = []
    for value, what, minimum in (
        (segments, "segments", 1),
        (collocation, "collocation", 1),
        (check_samples, "check_samples", 2),
    ):
        try:
            counts.append(integer(value, what, minimum=minimum))
        except InvalidInput:
            raise InvalidInput(
                f"{what} must be an integer ≥ {minimum}, got {quote(value)}"
            ) from None
    return int(degree), counts[0], counts[1], counts[2]


def time_settings(objective: str, duration: Any, time_weight: Any) -> tuple[float | None, float]:
    """``(duration or None, time weight)`` for the objective."""
    if duration is not None:
        duration = positive_duration(duration)
        if objective == "time":
            raise InvalidInput("objective 'time' optimises the duration: do not give one")
    if objective == "time" or duration is not None:
        return duration, 0.0
    try:
        return None, number(time_weight, "time_weight", minimum=0.0, strict=True)
    except InvalidInput:
        raise InvalidInput(
            f"objective {quote(objective)} with a free duration needs time_weight > 0 (else "
            "the slowest motion wins); or give the duration"
        ) from None


def checked_solver_options(solver_options: Any) -> dict[str, Any] | None:
    """``solver_options`` when it is ``None`` or a dict with string keys."""
    if solver_options is None:
        return None
    if not isinstance(solver_options, dict) or not all(isinstance(k, str) for k in solver_options):
        raise InvalidInput(
            f"solver_options must be a dict of IPOPT option names, got {quote(solver_options)}"
        )
    return solver_options


def waypoint_fractions(W: FloatArray, times: Any) -> tuple[FloatArray, str]:
    """Waypoint parameters in [0, 1] and the mode name (``"chord"``, ``"uniform"``,
    ``"free"`` or ``"given"``)."""
    M = W.shape[0]
    if isinstance(times, str):
        if times not in WAYPOINT_TIMES:
            raise InvalidInput(
                f"unknown waypoint times {quote(times)} (valid: {', '.join(WAYPOINT_TIMES)}, or "
                "the times as numbers)"
            )
        if times == "uniform":
            return np.linspace(0.0, 1.0, M), times
        chord = np.linalg.norm(np.diff(W, axis=0), axis=1)
        if not np.any(chord > 0):
            raise InvalidInput("the waypoints do not move: nothing to optimise")
        chord = np.maximum(chord, 0.05 * chord.mean())  # repeated waypoints: a short pause
        u = np.concatenate([[0.0], np.cumsum(chord)])
        return u / u[-1], times
    try:
        t = real_array(times, "times", finite=False).reshape(-1)
    except InvalidInput:
        raise InvalidInput(
            f"times must be a mode name or {M} numbers, got {quote(times)}"
        ) from None
    if t.size != M or not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise InvalidInput(f"times must be {M} increasing finite numbers [s], got {quote(times)}")
    return (t - t[0]) / (t[-1] - t[0]), "given"


@dataclass(frozen=True, eq=False)
class SplineProblem:
    """The checked arguments of :func:`optimize_spline`.

    Attributes:
        robot: The robot, for torques (``None``: kinematics only).
        dof: Joints.
        waypoints: Joint values to pass through, (M, dof) [rad] / [m].
        limits: Joint limits.
        objective: One of :data:`OBJECTIVES`.
        degree: Spline degree (3–5).
        segments: Pieces per waypoint interval.
        collocation: Gauss points per piece for torques.
        check_samples: Dense samples of the final limit check.
        duration: Fixed duration [s], or ``None`` (optimised).
        weight: The time weight (0 with a fixed duration or the ``"time"`` objective).
        fractions: Waypoint parameters in [0, 1], (M,) (the start with free times).
        times: The waypoint-time mode: ``"chord"``, ``"uniform"``, ``"free"`` or ``"given"``.
        kinds: Whether the velocity, acceleration and jerk limits are finite somewhere.
        torque: The torques are constrained (a robot and a finite effort limit).
        payload: A :class:`manip.dynamics.Payload` for the torques, or ``None``.
        solver_options: IPOPT options given by the caller, or ``None``.
    """

    robot: Robot | None
    dof: int
    waypoints: FloatArray
    limits: Limits
    objective: str
    degree: int
    segments: int
    collocation: int
    check_samples: int
    duration: float | None
    weight: float
    fractions: FloatArray
    times: str
    kinds: tuple[bool, bool, bool]
    torque: bool
    payload: Any
    solver_options: dict[str, Any] | None

    @property
    def free_times(self) -> bool:
        """The interior waypoint times are variables."""
        return self.times == "free"

    @property
    def dynamics(self) -> bool:
        """Torques enter the NLP (as constraints or as the effort objective)."""
        return self.robot is not None and (self.torque or self.objective == "effort")

    @property
    def control_points(self) -> int:
        """Control points per joint, ``segments · (M − 1) + degree``."""
        return self.segments * (self.waypoints.shape[0] - 1) + self.degree


def spline_problem(
    robot_or_dof: Any,
    waypoints: ArrayLike,
    limits: Any,
    *,
    objective: Any,
    degree: Any,
    segments: Any,
    duration: Any,
    times: Any,
    time_weight: Any,
    robot: Robot | None,
    payload: Any,
    collocation: Any,
    solver_options: Any,
    check_samples: Any,
) -> SplineProblem:
    """Check the arguments of :func:`optimize_spline` (which documents them).

    Raises:
        InvalidInput: malformed arguments (shapes, an unknown objective, a waypoint outside the
            position limits, too few spline pieces for the waypoints, no limit that bounds a
            duration).
    """
    robot, dof = robot_and_dof(robot_or_dof, robot)
    if not isinstance(limits, Limits):
        raise InvalidInput(f"limits must be a Limits, got {type(limits).__name__}")
    if limits.dof != dof:
        raise InvalidInput(f"limits are for {limits.dof} joints, expected {dof}")
    W = checked_waypoints(waypoints, limits, dof)
    choice(objective, "objective", OBJECTIVES)
    p, segments, collocation, check_samples = spline_settings(
        degree, segments, collocation, check_samples
    )
    M = W.shape[0]
    n = segments * (M - 1) + p
    if n < 6 or n - 6 < M - 2:
        need = next(s for s in range(segments, 10 * M + 10) if s * (M - 1) + p - 6 >= max(M - 2, 0))
        raise InvalidInput(
            f"{segments} spline piece(s) per waypoint interval of degree {p} leave too few control "
            f"points for {M} waypoints at rest at both ends: use segments ≥ {need}"
        )
    torque = robot is not None and bool(np.any(np.isfinite(limits.effort)))
    if objective == "effort" and robot is None:
        raise InvalidInput("objective 'effort' needs the robot (robot_or_dof or robot=)")
    duration, weight = time_settings(objective, duration, time_weight)
    solver_options = checked_solver_options(solver_options)
    kinds = tuple(
        bool(np.any(np.isfinite(lim)))
        for lim in (limits.velocity, limits.acceleration, limits.jerk)
    )
    if objective == "time" and not (any(kinds) or torque):
        raise InvalidInput(
            "objective 'time' needs a finite velocity, acceleration, jerk or torque limit"
        )
    fractions, mode = waypoint_fractions(W, times)
    if mode != "free" and np.any(np.diff(fractions) <= 0):
        raise InvalidInput("waypoint times must increase")
    return SplineProblem(
        robot=robot,
        dof=dof,
        waypoints=W,
        limits=limits,
        objective=objective,
        degree=p,
        segments=segments,
        collocation=int(collocation),
        check_samples=int(check_samples),
        duration=duration,
        weight=weight,
        fractions=fractions,
        times=mode,
        kinds=(kinds[0], kinds[1], kinds[2]),
        torque=torque,
        payload=payload,
        solver_options=solver_options,
    )
