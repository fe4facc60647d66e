"""Splines through many waypoints (scipy), with segment times allocated when not given.

* :func:`cubic_spline`: ``scipy.interpolate.CubicSpline`` (C², through every waypoint) with
  clamped (zero end velocities), natural or not-a-knot ends.
* :func:`bspline`: ``scipy.interpolate.make_interp_spline`` of degree 3 or 5 with zero end
  velocities (and accelerations for degree 5); knots at the waypoint times, so degree 5 is
  C⁴.
* :func:`min_jerk_via`: the quintic spline through the waypoints with given end velocities and
  accelerations: among all motions through the waypoints at the knot times with those end
  conditions it minimises ``∫ q⃛² dt`` (the C⁴ quintic spline is the minimiser, de Boor);
  with two waypoints it is :func:`~manip.trajectory.polynomial.min_jerk` / ``quintic``.

Segment times when ``times`` is not given (:func:`allocate_times`):

* with ``vmax``/``amax``: each segment's time is the slowest joint's rest-to-rest LSPB minimum
  time for it (:func:`~manip.trajectory.blends.lspb_min_time`); then the whole spline is
  time-scaled so that its peak speed or acceleration just meets the limits
  (:func:`~manip.trajectory.polynomial.fit_to_limits`: the shortest spline of that shape);
* with a ``duration`` only: times proportional to the chord lengths (Euclidean joint-space
  distance between consecutive waypoints), summing to the duration;
* with both: the limit-based proportions scaled to the duration, which must be at least the
  minimum (else an error gives it).

Every result is a :class:`~manip.trajectory.base.PiecewisePolynomial`.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicSpline, make_interp_spline

from manip.errors import InvalidInput
from manip.safety import quote
from manip.spatial import FloatArray
from manip.trajectory.arguments import positive_duration
from manip.trajectory.base import PiecewisePolynomial
from manip.trajectory.polynomial import (
    check_duration,
    check_long,
    fit_to_limits,
    joint_vector,
    knot_times,
    limit_vector,
    quintic,
    waypoint_array,
)
from manip.trajectory.trapezoidal import lspb_min_time

__all__ = [
    "cubic_spline",
    "bspline",
    "min_jerk_via",
    "allocate_times",
    "timed",
    "SPLINE_BOUNDARIES",
    "BSPLINE_DEGREES",
]

#: Boundary conditions of :func:`cubic_spline`.
SPLINE_BOUNDARIES = ("clamped", "natural", "not-a-knot")
#: Degrees of :func:`bspline`.
BSPLINE_DEGREES = (3, 5)


def allocate_times(
    waypoints: ArrayLike,
    *,
    duration: float | None = None,
    vmax: ArrayLike | float | None = None,
    amax: ArrayLike | float | None = None,
) -> FloatArray:
    """Knot times for waypoints: from the limits, or from the chord lengths.

    With ``vmax`` and/or ``amax`` each segment gets the slowest joint's rest-to-rest LSPB
    minimum time (only ``vmax``: ``|Δq|/vmax``; only ``amax``: ``2 √(|Δq|/amax)``); with a
    ``duration`` these (or, without limits, the chord lengths ``‖Δq‖``) are scaled to sum to it.

    Args:
        waypoints: Shape (K, dof) [rad] / [m].
        duration: Total duration [s].
        vmax: Speed limits (dof,) or a scalar [rad/s] / [m/s].
        amax: Acceleration limits [rad/s²] / [m/s²].

    Returns:
        Knot times (K,), from 0 [s].

    Raises:
        InvalidInput: neither a duration nor a limit, or two consecutive waypoints are equal.
    """
    w = waypoint_array(waypoints)
    dof = w.shape[1]
    delta = np.abs(np.diff(w, axis=0))
    if vmax is None and amax is None:
        if duration is None:
            raise InvalidInput("give times, a duration or vmax/amax to time the waypoints")
        h = np.linalg.norm(delta, axis=1)
    else:
        v = limit_vector(vmax, "vmax", dof)
        a = limit_vector(amax, "amax", dof)
        if np.all(np.isinf(a)):
            h = np.max(np.where(delta > 0, delta / v, 0.0), axis=1)
        else:
            h = np.max(lspb_min_time(delta, v, a), axis=1)
    still = np.flatnonzero(~(h > 0))
    if still.size:
        k = int(still[0])
        raise InvalidInput(
            f"waypoints {k + 1} and {k + 2} are equal: give times for a segment that stays"
        )
    if duration is not None:
        h = h * (positive_duration(duration) / float(np.sum(h)))
    else:
        check_long(float(np.sum(h)), "vmax/amax")
    return np.concatenate([[0.0], np.cumsum(h)])


def timed(
    build: Callable[[FloatArray], PiecewisePolynomial],
    waypoints: ArrayLike,
    *,
    times: ArrayLike | None = None,
    duration: float | None = None,
    vmax: ArrayLike | float | None = None,
    amax: ArrayLike | float | None = None,
) -> PiecewisePolynomial:
    """Build a trajectory through waypoints from knot times given, allocated or fitted.

    Args:
        build: Makes the trajectory from knot times (K,).
        waypoints: Shape (K, dof).
        times: Knot times (then ``duration`` must be None; limits are only checked).
        duration: Total duration [s] (segment times allocated, :func:`allocate_times`).
        vmax: Speed limits: with neither times nor duration, the trajectory is time-scaled
            to just meet them; otherwise checked.
        amax: Acceleration limits, likewise.

    Raises:
        InvalidInput: times and duration both given, nothing to time by, or the times or
            duration too short for the limits (the message gives the minimum duration).
    """
    w = waypoint_array(waypoints)
    limited = vmax is not None or amax is not None
    if times is not None:
        if duration is not None:
            raise InvalidInput("give times or duration, not both")
        traj = build(knot_times(times, w.shape[0]))
        return check_duration(traj, vmax=vmax, amax=amax) if limited else traj
    traj = build(allocate_times(w, duration=duration, vmax=vmax, amax=amax))
    if not limited:
        return traj
    if duration is None:
        return fit_to_limits(traj, vmax=vmax, amax=amax)
    return check_duration(traj, vmax=vmax, amax=amax)


def cubic_spline(
    waypoints: ArrayLike,
    times: ArrayLike | None = None,
    *,
    duration: float | None = None,
    boundary: str = "clamped",
    vmax: ArrayLike | float | None = None,
    amax: ArrayLike | float | None = None,
) -> PiecewisePolynomial:
    """The cubic spline through the waypoints (``scipy.interpolate.CubicSpline``).

    Positions, velocities and accelerations are continuous at every knot.

    Args:
        waypoints: Shape (K, dof), K ≥ 2 [rad] / [m].
        times: Knot times (K,) from 0 [s]; None to allocate (module docstring).
        duration: Total duration when ``times`` is None [s].
        boundary: ``"clamped"`` (zero end velocities: rest to rest), ``"natural"`` (zero end
            accelerations) or ``"not-a-knot"``.
        vmax: Speed limits (dof,) or a scalar [rad/s] / [m/s].
        amax: Acceleration limits [rad/s²] / [m/s²].

    Returns:
        K − 1 cubic segments, ``method="spline"``.
    """
    if not isinstance(boundary, str) or boundary not in SPLINE_BOUNDARIES:
        raise InvalidInput(
            f"boundary must be one of {', '.join(SPLINE_BOUNDARIES)}, got {quote(boundary)}"
        )
    w = waypoint_array(waypoints)

    def build(t: FloatArray) -> PiecewisePolynomial:
        spline = CubicSpline(t, w, axis=0, bc_type=boundary)
        return PiecewisePolynomial.from_ppoly(spline, method="spline")

    return timed(build, w, times=times, duration=duration, vmax=vmax, amax=amax)


def _interpolating(
    t: FloatArray,
    w: FloatArray,
    degree: int,
    start: list[FloatArray],
    end: list[FloatArray],
    method: str,
) -> PiecewisePolynomial:
    """make_interp_spline with end derivatives 1.. given, as a PiecewisePolynomial."""
    bc = ([(k + 1, d) for k, d in enumerate(start)], [(k + 1, d) for k, d in enumerate(end)])
    spline = make_interp_spline(t, w, k=degree, bc_type=bc, axis=0)
    # PPoly.from_spline takes scalar splines only: build the Taylor coefficients per segment
    # from the vector spline's derivatives at the segment starts (its right-hand values)
    c = np.empty((degree + 1, t.size - 1, w.shape[1]))
    for order in range(degree + 1):
        c[degree - order] = spline(t[:-1], nu=order) / math.factorial(order)
    return PiecewisePolynomial(t, c, method=method)


def bspline(
    waypoints: ArrayLike,
    times: ArrayLike | None = None,
    *,
    degree: int = 3,
    duration: float | None = None,
    vmax: ArrayLike | float | None = None,
    amax: ArrayLike | float | None = None,
) -> PiecewisePolynomial:
    """The interpolating B-spline through the waypoints (``scipy.interpolate.make_interp_spline``).

    Boundary conditions: zero end velocities (degree 3: the clamped cubic spline) and zero end
    accelerations too (degree 5: C⁴, the minimum-jerk spline, :func:`min_jerk_via`).

    Args:
        waypoints: Shape (K, dof), K ≥ 2 [rad] / [m].
        times: Knot times (K,) from 0 [s]; None to allocate (module docstring).
        degree: 3 or 5.
        duration: Total duration when ``times`` is None [s].
        vmax: Speed limits (dof,) or a scalar [rad/s] / [m/s].
        amax: Acceleration limits [rad/s²] / [m/s²].

    Returns:
        K − 1 polynomial segments of the degree, ``method="bspline"``.
    """
    if not isinstance(degree, (int, np.integer)) or isinstance(degree, bool):
        raise InvalidInput(f"degree must be 3 or 5, got {quote(degree)}")
    if degree not in BSPLINE_DEGREES:
        raise InvalidInput(f"degree must be 3 or 5, got {quote(degree)}")
    degree = int(degree)
    w = waypoint_array(waypoints)
    zero = np.zeros(w.shape[1])
    ends = [zero] * ((degree - 1) // 2)

    def build(t: FloatArray) -> PiecewisePolynomial:
        return _interpolating(t, w, degree, ends, ends, "bspline")

    return timed(build, w, times=times, duration=duration, vmax=vmax, amax=amax)


def min_jerk_via(
    waypoints: ArrayLike,
    times: ArrayLike | None = None,
    *,
    duration: float | None = None,
    vmax: ArrayLike | float | None = None,
    amax: ArrayLike | float | None = None,
    v0: ArrayLike | float = 0.0,
    v1: ArrayLike | float = 0.0,
    a0: ArrayLike | float = 0.0,
    a1: ArrayLike | float = 0.0,
) -> PiecewisePolynomial:
    """The minimum-jerk motion through via points: the C⁴ quintic spline.

    Among all motions through the waypoints at the knot times with the given end velocities
    and accelerations, this one minimises ``∫ q⃛² dt``; it is a quintic per segment with
    continuous velocity, acceleration, jerk and snap at the via points. With two waypoints it
    is the single quintic (rest to rest: :func:`~manip.trajectory.polynomial.min_jerk`).

    Args:
        waypoints: Start, vias, goal: shape (K, dof), K ≥ 2 [rad] / [m].
        times: Knot times (K,) from 0 [s]; None to allocate (module docstring).
        duration: Total duration when ``times`` is None [s].
        vmax: Speed limits (dof,) or a scalar [rad/s] / [m/s].
        amax: Acceleration limits [rad/s²] / [m/s²].
        v0: Start velocities [rad/s] / [m/s].
        v1: End velocities.
        a0: Start accelerations [rad/s²] / [m/s²].
        a1: End accelerations.

    Returns:
        K − 1 quintic segments, ``method="min-jerk"``.
    """
    w = waypoint_array(waypoints)
    dof = w.shape[1]
    start = [joint_vector(v0, "v0", dof), joint_vector(a0, "a0", dof)]
    end = [joint_vector(v1, "v1", dof), joint_vector(a1, "a1", dof)]
    moving_ends = any(np.any(x != 0) for x in (*start, *end))
    if moving_ends and times is None and duration is None:
        raise InvalidInput("with end velocities or accelerations give times or a duration")

    def build(t: FloatArray) -> PiecewisePolynomial:
        if w.shape[0] == 2:
            traj = quintic(w[0], w[1], float(t[1]), v0=start[0], v1=end[0], a0=start[1], a1=end[1])
            traj.method = "min-jerk"
            return traj
        return _interpolating(t, w, 5, start, end, "min-jerk")

    return timed(build, w, times=times, duration=duration, vmax=vmax, amax=amax)
