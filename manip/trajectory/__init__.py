"""Trajectories: joint-space generators, Cartesian paths, optimisation, timing and output.

Every generator returns a :class:`Trajectory` (mostly a :class:`PiecewisePolynomial`): joint
values ``q(t)`` for ``t ∈ [0, duration]`` [s] with velocity, acceleration and jerk, sampled at any
times, time-scaled, concatenated and checked against :class:`Limits`.

* Polynomials (:mod:`.polynomial`): :func:`cubic`, :func:`quintic`, :func:`min_jerk`, and
  :func:`cubic_via` / :func:`quintic_via` through via points (Craig's heuristic velocities or
  continuous acceleration).
* Blends (:mod:`.blends`): :func:`lspb` (trapezoidal velocity, synchronised) and
  :func:`lspb_via` (Craig's via-point blends).
* Splines (:mod:`.splines`): :func:`cubic_spline`, :func:`bspline`, :func:`min_jerk_via`.
* :func:`joint_trajectory` dispatches by method name (the CLI's ``--method``).
* Cartesian paths (:mod:`.paths`, :mod:`.cartesian`): :class:`LinePath`, :class:`ArcPath`,
  :class:`ViaPosePath` turned into joint motion by :func:`cartesian_trajectory` /
  :func:`line_trajectory`, with Craig's geometric problems reported.
* Optimisation (:mod:`.optimize`, :mod:`.timing`): :func:`optimize_spline` (CasADi B-spline:
  time, jerk or effort under position/velocity/acceleration/jerk/torque limits) and
  :func:`time_optimal` (time-optimal timing of a geometric path).
* Output (:mod:`.output`): :func:`trajectory_record` with inverse-dynamics torques, JSON, CSV,
  PNG.
"""

from manip.trajectory.base import (
    DERIVATIVES,
    PiecewisePolynomial,
    TimeParameterized,
    Trajectory,
    TrajectorySample,
)
from manip.trajectory.blends import lspb_via
from manip.trajectory.cartesian import (
    PROBLEM_KINDS,
    CartesianPathError,
    CartesianProblem,
    CartesianTrajectory,
    PathDeviation,
    cartesian_trajectory,
    line_trajectory,
    path_timing,
)
from manip.trajectory.generators import GENERATOR_METHODS, joint_trajectory
from manip.trajectory.limits import LimitCheck, Limits
from manip.trajectory.optimize import OBJECTIVES, SplineOptimization, optimize_spline
from manip.trajectory.paths import ArcPath, CartesianPath, LinePath, ViaPosePath
from manip.trajectory.polynomial import cubic, cubic_via, min_jerk, quintic, quintic_via
from manip.trajectory.record import (
    OUTPUT_FORMATS,
    TrajectoryRecord,
    record_from_dict,
    trajectory_record,
)
from manip.trajectory.splines import bspline, cubic_spline, min_jerk_via
from manip.trajectory.timing import (
    TimeOptimalResult,
    TimingInfeasible,
    time_optimal,
    time_optimal_through,
)
from manip.trajectory.trapezoidal import lspb

__all__ = [
    "DERIVATIVES",
    "GENERATOR_METHODS",
    "OBJECTIVES",
    "OUTPUT_FORMATS",
    "PROBLEM_KINDS",
    "ArcPath",
    "CartesianPath",
    "CartesianPathError",
    "CartesianProblem",
    "CartesianTrajectory",
    "LimitCheck",
    "Limits",
    "LinePath",
    "PathDeviation",
    "PiecewisePolynomial",
    "SplineOptimization",
    "TimeOptimalResult",
    "TimeParameterized",
    "TimingInfeasible",
    "Trajectory",
    "TrajectoryRecord",
    "TrajectorySample",
    "ViaPosePath",
    "bspline",
    "cartesian_trajectory",
    "cubic",
    "cubic_spline",
    "cubic_via",
    "joint_trajectory",
    "line_trajectory",
    "lspb",
    "lspb_via",
    "min_jerk",
    "min_jerk_via",
    "optimize_spline",
    "path_timing",
    "quintic",
    "quintic_via",
    "record_from_dict",
    "time_optimal",
    "time_optimal_through",
    "trajectory_record",
]
