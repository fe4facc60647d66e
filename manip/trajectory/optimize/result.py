"""The result of :func:`optimize_spline`: the spline, whether it succeeded, and how the run went.

Success is reported only when IPOPT converged *and* the trajectory passes
:meth:`Trajectory.check_limits` at dense samples (2001 plus the breakpoints, relative slack
1e-9); the waypoints are passed to 1e-9.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from manip.spatial import FloatArray
from manip.trajectory.base import PiecewisePolynomial
from manip.trajectory.limits import LimitCheck

__all__ = ["SplineOptimization"]


@dataclass(frozen=True)
class SplineOptimization:
    """The result of :func:`optimize_spline`.

    Attributes:
        trajectory: The spline as a :class:`PiecewisePolynomial` in time (one polynomial per
            breakpoint interval, degree ``degree``).
        success: IPOPT converged and every limit holds at dense samples.
        reason: Why not, in one sentence (``""`` on success).
        duration: Duration [s].
        waypoint_times: When the waypoints are passed [s].
        objective: ``"time"``, ``"jerk"`` or ``"effort"``.
        objective_value: The objective at the solution (``T`` [s], ``∫‖q⃛‖² dt``
            [rad²/s⁵] or ``∫‖τ‖² dt`` [N²·m²·s], plus ``time_weight · T`` if used).
        status: IPOPT's return status.
        iterations: IPOPT iterations (all solves of this call).
        compute_time: Wall-clock time of the whole call [s].
        build_time: Of which building the NLP [s] (0 when it came from the cache).
        solve_time: Of which IPOPT [s].
        cold: Whether the NLP was built by this call (not from the cache). These four
            describe the run, not the result: :meth:`timings`, in :meth:`to_dict` only when
            asked for.
        initial_duration: Duration of the feasible initial guess [s].
        limit_check: The dense-sample check of the result.
        waypoint_error: Largest distance between the trajectory and a waypoint [rad] / [m].
        degree: Spline degree.
        control_points: Control points, shape (n, dof).
        knots: Knot vector in time [s], shape (n + degree + 1,).
        details: Settings and sizes (degree, segments, waypoint-time mode, collocation, the
            torque bounds of the last solve, NLP variables and constraints, notes).
    """

    trajectory: PiecewisePolynomial
    success: bool
    reason: str
    duration: float
    waypoint_times: FloatArray
    objective: str
    objective_value: float
    status: str
    iterations: int
    compute_time: float
    build_time: float
    solve_time: float
    cold: bool
    initial_duration: float
    limit_check: LimitCheck
    waypoint_error: float
    degree: int
    control_points: FloatArray
    knots: FloatArray
    details: dict[str, Any] = field(default_factory=dict)

    def timings(self) -> dict[str, Any]:
        """How the run went, which differs between identical calls: wall-clock seconds
        (``compute_time``, ``build_time``, ``solve_time``) and ``cold`` (the NLP was built,
        not taken from the cache)."""
        return {
            "compute_time": float(self.compute_time),
            "build_time": float(self.build_time),
            "solve_time": float(self.solve_time),
            "cold": bool(self.cold),
        }

    def to_dict(self, timings: bool = False) -> dict[str, Any]:
        """Plain values, ready for JSON (the trajectory as its knots and control points).

        Args:
            timings: Add ``"timings"`` (:meth:`timings`). Off, the same inputs give the same
                dict.
        """
        out = {
            "success": self.success,
            "reason": self.reason,
            "duration": self.duration,
            "waypoint_times": self.waypoint_times.tolist(),
            "objective": self.objective,
            "objective_value": self.objective_value,
            "status": self.status,
            "iterations": self.iterations,
            "initial_duration": self.initial_duration,
            "limit_check": self.limit_check.to_dict(),
            "waypoint_error": self.waypoint_error,
            "degree": self.degree,
            "control_points": self.control_points.tolist(),
            "knots": self.knots.tolist(),
        }
        if timings:
            out["timings"] = self.timings()
        return out
