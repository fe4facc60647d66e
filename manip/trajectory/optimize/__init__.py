"""Optimal joint-space B-splines through waypoints (CasADi + IPOPT).

:func:`optimize_spline` finds a clamped B-spline ``q(t)`` that starts and ends at rest, passes
through given waypoints exactly and minimises its duration (``"time"``), its squared jerk
(``"jerk"``) or its squared joint torques (``"effort"``), subject to joint position, velocity,
acceleration and jerk limits and, with a robot, torque limits.

Formulation. Time is scaled, ``t = T u`` with ``u ∈ [0, 1]``; the spline ``C(u)`` of degree
``p`` (3–5) has breakpoints ``β_0 = 0 < … < β_S = 1``: every waypoint sits on a breakpoint and
each waypoint interval is cut into ``segments`` equal pieces (``S = segments · (M − 1)`` for M
waypoints, ``n = S + p`` control points per joint). The decision variables are the control
points (those not fixed by the end conditions) and the duration ``T``. The modules, in the
order a call uses them:

* :mod:`.problem`: objectives, waypoint times (chord length, uniform, given or free), IPOPT
  options and the argument checks (:class:`~.problem.SplineProblem`);
* :mod:`.bspline`: the B-spline algebra (basis, derivatives, breakpoints, knots), numeric and
  symbolic;
* :mod:`.constraints`: waypoints, hull bounds of the kinematic limits (sufficient: the limits
  hold everywhere), torques through the symbolic mirror's RNEA at Gauss points;
* :mod:`.objectives`: ``T``, ``∫ ‖q⃛‖² dt`` or ``∫ ‖τ‖² dt``;
* :mod:`.nlp`: the CasADi NLP of one structure and its size;
* :mod:`.cache`: built NLPs by structure (a repeated call only solves; timings in
  ``benchmarks/README.md``);
* :mod:`.start`: the feasible start and warm starts;
* :mod:`.solve`: the IPOPT solve, torque retries and the :class:`SplineOptimization`
  (:mod:`.result`);
* :mod:`.spline`: :func:`optimize_spline` itself.

Success is reported only when IPOPT converged *and* the trajectory passes
:meth:`Trajectory.check_limits` at dense samples (2001 plus the breakpoints, relative slack
1e-9); the waypoints are passed to 1e-9.
"""

from manip.trajectory.optimize.cache import CACHE_BYTES, clear_cache
from manip.trajectory.optimize.nlp import DENSE_BYTES, NLP_BYTES, TORQUE_POINT_BYTES, nlp_bytes
from manip.trajectory.optimize.problem import (
    IPOPT_DYNAMICS_OPTIONS,
    IPOPT_OPTIONS,
    OBJECTIVES,
    WAYPOINT_TIMES,
)
from manip.trajectory.optimize.result import SplineOptimization
from manip.trajectory.optimize.solve import TORQUE_RETRIES
from manip.trajectory.optimize.spline import optimize_spline

__all__ = [
    "CACHE_BYTES",
    "DENSE_BYTES",
    "IPOPT_DYNAMICS_OPTIONS",
    "IPOPT_OPTIONS",
    "NLP_BYTES",
    "OBJECTIVES",
    "TORQUE_POINT_BYTES",
    "TORQUE_RETRIES",
    "WAYPOINT_TIMES",
    "SplineOptimization",
    "clear_cache",
    "nlp_bytes",
    "optimize_spline",
]
