"""Cubic and quintic polynomial trajectories (Craig, *Introduction to Robotics*, ch. 7).

Every generator here is multi-joint and synchronised: all joints start at ``t = 0`` and end at
the same time, and the result is a :class:`~manip.trajectory.base.PiecewisePolynomial`.

* :func:`cubic`: one cubic per joint with given boundary positions and velocities (Craig 7.3;
  rest to rest by default, Example 7.1).
* :func:`cubic_via`: cubics through via points, with Craig's heuristic via velocities, with the
  velocities that make the acceleration continuous (a tridiagonal system: the clamped cubic
  spline), or with velocities given.
* :func:`quintic`: one quintic per joint with boundary positions, velocities and accelerations
  (Craig eq. 7.20); :func:`min_jerk` is the rest-to-rest quintic
  ``q0 + (q1 − q0)(10τ³ − 15τ⁴ + 6τ⁵)``, ``τ = t / T``, the minimum-jerk motion.
* :func:`quintic_via`: quintics through via points (heuristic or given via velocities, zero or
  given via accelerations).

Helpers shared by the other generator modules: :func:`peak_values` (the exact largest
``|q̇|``, ``|q̈|``, … of a piecewise polynomial) and :func:`fit_to_limits` (time-scale a
trajectory so that it just meets speed and acceleration limits).

Arguments named ``q0``/``q1`` are joint vectors (a scalar for one joint); ``waypoints`` are
shape (K, dof) (a 1-D array is K waypoints of one joint); ``times`` are the K knot times,
starting at 0 and increasing.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import PPoly
from scipy.linalg import solve_banded

from manip.errors import InvalidInput
from manip.safety import quote
from manip.safety.budget import require_count
from manip.spatial import FloatArray
from manip.trajectory.arguments import MAX_DURATION, positive_duration
from manip.trajectory.base import PiecewisePolynomial
from manip.validate import real_array

__all__ = [
    "cubic",
    "cubic_via",
    "quintic",
    "quintic_via",
    "min_jerk",
    "heuristic_velocities",
    "continuous_velocities",
    "peak_values",
    "fit_to_limits",
    "check_duration",
    "limit_factor",
]

#: Relative tolerance on "duration too short for the limits" (a duration met to rounding is met).
DURATION_SLACK = 1e-9

def check_long(duration: float, why: str) -> float:
    """``duration`` [s] when at most :data:`MAX_DURATION`, else :class:`InvalidInput` naming
    ``why`` (the limits that made it)."""
    if not duration <= MAX_DURATION:
        raise InvalidInput(
            f"{why} make the motion last {duration:.3g} s, more than {MAX_DURATION:g} s: give "
            "larger limits or a duration"
        )
    return duration

#: Peak speed and acceleration of the rest-to-rest cubic over ``Δq / T`` and ``Δq / T²``.
CUBIC_PEAKS = (1.5, 6.0)
#: Peak speed and acceleration of the rest-to-rest quintic (min-jerk): 15/8 and 10/√3.
QUINTIC_PEAKS = (1.875, 10.0 / math.sqrt(3.0))


# ---------------------------------------------------------------------- input checks
def joint_vector(value: ArrayLike, what: str, dof: int | None = None) -> FloatArray:
    """A joint vector as a 1-D float array, checked finite (a scalar broadcasts to ``dof``)."""
    try:
        x = real_array(value, what, finite=False)
    except (TypeError, ValueError):
        raise InvalidInput(f"{what} must be numbers (real), got {quote(value)}") from None
    if x.ndim == 0:
        x = x.reshape(1) if dof is None else np.full(dof, float(x))
    if x.ndim != 1:
        raise InvalidInput(f"{what} must be a scalar or a 1-D joint vector, got shape {x.shape}")
    if dof is not None and x.size != dof:
        raise InvalidInput(f"{what} has {x.size} values, expected {dof} (one per joint)")
    if x.size == 0:
        raise InvalidInput(f"{what} is empty")
    if not np.all(np.isfinite(x)):
        raise InvalidInput(f"{what} contains NaN or inf")
    return x


def waypoint_array(waypoints: ArrayLike, what: str = "waypoints") -> FloatArray:
    """Waypoints as a (K, dof) float array with K ≥ 2, checked finite."""
    try:
        w = real_array(waypoints, what, finite=False)
    except (TypeError, ValueError):
        raise InvalidInput(f"{what} must be numbers of shape (K, dof)") from None
    if w.ndim == 1:
        w = w[:, None]
    if w.ndim != 2 or w.shape[0] < 2 or w.shape[1] < 1:
        raise InvalidInput(
            f"{what} must have shape (K, dof) with K ≥ 2 waypoints, got shape {w.shape}"
        )
    require_count(w.shape[0], what, "waypoints")
    if not np.all(np.isfinite(w)):
        raise InvalidInput(f"{what} contain NaN or inf")
    return w


def knot_times(times: ArrayLike, count: int, what: str = "times") -> FloatArray:
    """Knot times as a (count,) float array starting at 0 and strictly increasing [s]."""
    try:
        t = real_array(times, what, finite=False).reshape(-1)
    except (TypeError, ValueError):
        raise InvalidInput(f"{what} must be numbers [s], got {quote(times)}") from None
    if t.size != count:
        raise InvalidInput(f"{what} has {t.size} values, expected {count} (one per waypoint)")
    if not np.all(np.isfinite(t)):
        raise InvalidInput(f"{what} contains NaN or inf")
    if t[0] != 0.0:
        raise InvalidInput(f"{what} must start at 0, got {t[0]:g}")
    if np.any(np.diff(t) <= 0):
        k = int(np.flatnonzero(np.diff(t) <= 0)[0])
        raise InvalidInput(
            f"{what} must increase strictly: {what}[{k + 1}] = {t[k + 1]:g} follows {t[k]:g}"
        )
    return t


def limit_vector(
    value: ArrayLike | float | None, what: str, dof: int, *, finite: bool = False
) -> FloatArray:
    """A limit per joint (a scalar applies to every joint), positive; None means ``inf``.

    Args:
        value: The limit(s), or None for none.
        what: Its name in error messages (``"vmax"``).
        dof: Number of joints.
        finite: Reject ``inf`` (and None).
    """
    if value is None:
        if finite:
            raise InvalidInput(f"{what} is required")
        return np.full(dof, np.inf)
    try:
        x = real_array(value, what, finite=False)
    except (TypeError, ValueError):
        raise InvalidInput(f"{what} must be positive numbers, got {quote(value)}") from None
    if x.ndim == 0:
        x = np.full(dof, float(x))
    if x.shape != (dof,):
        raise InvalidInput(
            f"{what} must be a scalar or {dof} values (one per joint), got {x.shape}"
        )
    if np.any(np.isnan(x)) or np.any(x <= 0):
        raise InvalidInput(f"{what} must be positive, got {quote(value)}")
    if finite and not np.all(np.isfinite(x)):
        raise InvalidInput(f"{what} must be finite, got {quote(value)}")
    return x


def _end_vector(value: ArrayLike | float | None, what: str, dof: int) -> FloatArray:
    return np.zeros(dof) if value is None else joint_vector(value, what, dof)


def _pair(q0: ArrayLike, q1: ArrayLike) -> tuple[FloatArray, FloatArray]:
    a = joint_vector(q0, "q0")
    b = joint_vector(q1, "q1")
    if a.size != b.size:
        raise InvalidInput(f"q0 has {a.size} joints and q1 has {b.size}")
    return a, b


# ---------------------------------------------------------------------- single segments
def cubic(
    q0: ArrayLike,
    q1: ArrayLike,
    duration: float,
    *,
    v0: ArrayLike | float = 0.0,
    v1: ArrayLike | float = 0.0,
) -> PiecewisePolynomial:
    """A cubic per joint from ``q0`` (velocity ``v0``) to ``q1`` (velocity ``v1``).

    Craig eq. 7.11: ``a0 = q0``, ``a1 = v0``, ``a2 = 3Δq/T² − (2 v0 + v1)/T``,
    ``a3 = −2Δq/T³ + (v0 + v1)/T²``; rest to rest (the default) peaks at ``1.5 Δq/T`` in speed
    and ``6 Δq/T²`` in acceleration.

    Args:
        q0: Start joint values (dof,) [rad] / [m].
        q1: End joint values (dof,).
        duration: Duration ``T`` [s].
        v0: Start velocities (dof,) or a scalar [rad/s] / [m/s].
        v1: End velocities.

    Returns:
        One cubic segment, ``method="cubic"``.
    """
    a, b = _pair(q0, q1)
    T = positive_duration(duration)
    va, vb = joint_vector(v0, "v0", a.size), joint_vector(v1, "v1", a.size)
    return PiecewisePolynomial.from_hermite([0.0, T], [a, b], [va, vb], method="cubic")


def quintic(
    q0: ArrayLike,
    q1: ArrayLike,
    duration: float,
    *,
    v0: ArrayLike | float = 0.0,
    v1: ArrayLike | float = 0.0,
    a0: ArrayLike | float = 0.0,
    a1: ArrayLike | float = 0.0,
) -> PiecewisePolynomial:
    """A quintic per joint with positions, velocities and accelerations at both ends.

    Craig eq. 7.20. Rest to rest (the default) it is :func:`min_jerk`.

    Args:
        q0: Start joint values (dof,) [rad] / [m].
        q1: End joint values (dof,).
        duration: Duration ``T`` [s].
        v0: Start velocities [rad/s] / [m/s].
        v1: End velocities.
        a0: Start accelerations [rad/s²] / [m/s²].
        a1: End accelerations.

    Returns:
        One quintic segment, ``method="quintic"``.
    """
    a, b = _pair(q0, q1)
    T = positive_duration(duration)
    n = a.size
    v = [joint_vector(v0, "v0", n), joint_vector(v1, "v1", n)]
    acc = [joint_vector(a0, "a0", n), joint_vector(a1, "a1", n)]
    return PiecewisePolynomial.from_hermite([0.0, T], [a, b], v, acc, method="quintic")


def min_jerk(q0: ArrayLike, q1: ArrayLike, duration: float) -> PiecewisePolynomial:
    """The minimum-jerk motion from rest to rest: ``q0 + (q1 − q0)(10τ³ − 15τ⁴ + 6τ⁵)``.

    ``τ = t / T``; it minimises ``∫ q⃛² dt`` among motions with zero boundary velocities and
    accelerations (Flash & Hogan). Peak speed ``1.875 Δq/T``, peak acceleration
    ``(10/√3) Δq/T² ≈ 5.7735 Δq/T²``.

    Args:
        q0: Start joint values (dof,) [rad] / [m].
        q1: End joint values (dof,).
        duration: Duration ``T`` [s].

    Returns:
        One quintic segment, ``method="min-jerk"``.
    """
    traj = quintic(q0, q1, duration)
    traj.method = "min-jerk"
    return traj


# ---------------------------------------------------------------------- via points
def heuristic_velocities(
    waypoints: ArrayLike,
    times: ArrayLike,
    *,
    v0: ArrayLike | float | None = None,
    v1: ArrayLike | float | None = None,
) -> FloatArray:
    """Craig's heuristic velocities at the knots (ch. 7.3).

    At an interior via point the velocity is the average of the slopes of the straight lines
    into and out of it when both have the same (strict) sign, and zero when the slope changes
    sign (or either is zero); ``v0``/``v1`` at the ends (default zero).

    Args:
        waypoints: Shape (K, dof) [rad] / [m].
        times: Knot times (K,) [s].
        v0: Start velocities (dof,) [rad/s] / [m/s].
        v1: End velocities.

    Returns:
        Velocities, shape (K, dof).
    """
    w = waypoint_array(waypoints)
    t = knot_times(times, w.shape[0])
    slopes = np.diff(w, axis=0) / np.diff(t)[:, None]
    v = np.zeros_like(w)
    before, after = slopes[:-1], slopes[1:]
    same = np.sign(before) * np.sign(after) > 0
    v[1:-1] = np.where(same, 0.5 * (before + after), 0.0)
    v[0] = _end_vector(v0, "v0", w.shape[1])
    v[-1] = _end_vector(v1, "v1", w.shape[1])
    return v


def continuous_velocities(
    waypoints: ArrayLike,
    times: ArrayLike,
    *,
    v0: ArrayLike | float | None = None,
    v1: ArrayLike | float | None = None,
) -> FloatArray:
    """Via velocities that make the acceleration of cubic segments continuous (Craig ch. 7.3).

    With segment durations ``h`` and displacements ``Δ``, continuity of ``q̈`` at via ``k``
    reads ``v_{k−1}/h_{k−1} + 2 v_k (1/h_{k−1} + 1/h_k) + v_{k+1}/h_k
    = 3 (Δ_{k−1}/h_{k−1}² + Δ_k/h_k²)``: a tridiagonal system in the interior velocities,
    with ``v0`` and ``v1`` given (the clamped cubic spline).

    Args:
        waypoints: Shape (K, dof) [rad] / [m].
        times: Knot times (K,) [s].
        v0: Start velocities (dof,) [rad/s] / [m/s]; default zero.
        v1: End velocities; default zero.

    Returns:
        Velocities, shape (K, dof).
    """
    w = waypoint_array(waypoints)
    t = knot_times(times, w.shape[0])
    v = np.zeros_like(w)
    v[0] = _end_vector(v0, "v0", w.shape[1])
    v[-1] = _end_vector(v1, "v1", w.shape[1])
    n = w.shape[0] - 2  # unknowns
    if n == 0:
        return v
    h = np.diff(t)
    d = np.diff(w, axis=0)
    rhs = 3.0 * (d[:-1] / h[:-1, None] ** 2 + d[1:] / h[1:, None] ** 2)
    rhs[0] -= v[0] / h[0]
    rhs[-1] -= v[-1] / h[-1]
    bands = np.zeros((3, n))
    bands[0, 1:] = 1.0 / h[1:-1]  # super-diagonal: coefficient of v_{k+1} in row k
    bands[1] = 2.0 * (1.0 / h[:-1] + 1.0 / h[1:])
    bands[2, :-1] = 1.0 / h[1:-1]  # sub-diagonal: coefficient of v_{k-1}
    v[1:-1] = solve_banded((1, 1), bands, rhs)
    return v


def _via_velocities(
    w: FloatArray,
    t: FloatArray,
    velocities: str | ArrayLike,
    v0: ArrayLike | float | None,
    v1: ArrayLike | float | None,
    allowed: tuple[str, ...],
) -> FloatArray:
    if isinstance(velocities, str):
        if velocities == "heuristic":
            return heuristic_velocities(w, t, v0=v0, v1=v1)
        if velocities == "continuous" and "continuous" in allowed:
            return continuous_velocities(w, t, v0=v0, v1=v1)
        raise InvalidInput(
            f"velocities must be {', '.join(repr(a) for a in allowed)} or a (K, dof) array, "
            f"got {quote(velocities)}"
        )
    if v0 is not None or v1 is not None:
        raise InvalidInput("give v0/v1 or a full velocities array, not both")
    v = real_array(velocities, "velocities", finite=False)
    if v.ndim == 1 and w.shape[1] == 1:
        v = v[:, None]
    if v.shape != w.shape:
        raise InvalidInput(
            f"velocities must have shape {w.shape} (one row per waypoint), got {v.shape}"
        )
    if not np.all(np.isfinite(v)):
        raise InvalidInput("velocities contain NaN or inf")
    return v


def cubic_via(
    waypoints: ArrayLike,
    times: ArrayLike,
    *,
    velocities: str | ArrayLike = "heuristic",
    v0: ArrayLike | float | None = None,
    v1: ArrayLike | float | None = None,
) -> PiecewisePolynomial:
    """Cubic segments through via points (Craig ch. 7.3), passing through every waypoint.

    Positions and velocities are continuous at the via points; accelerations are continuous
    too with ``velocities="continuous"``.

    Args:
        waypoints: Start, vias, goal: shape (K, dof) [rad] / [m].
        times: Knot times (K,), starting at 0, increasing [s].
        velocities: ``"heuristic"`` (Craig's rule, :func:`heuristic_velocities`),
            ``"continuous"`` (continuous acceleration, :func:`continuous_velocities`), or the
            velocities at every knot, shape (K, dof) [rad/s] / [m/s].
        v0: Start velocities (dof,); default zero (not with a velocities array).
        v1: End velocities; default zero.

    Returns:
        K − 1 cubic segments, ``method="cubic"``.
    """
    w = waypoint_array(waypoints)
    t = knot_times(times, w.shape[0])
    v = _via_velocities(w, t, velocities, v0, v1, ("heuristic", "continuous"))
    return PiecewisePolynomial.from_hermite(t, w, v, method="cubic")


def quintic_via(
    waypoints: ArrayLike,
    times: ArrayLike,
    *,
    velocities: str | ArrayLike = "heuristic",
    accelerations: ArrayLike | None = None,
    v0: ArrayLike | float | None = None,
    v1: ArrayLike | float | None = None,
) -> PiecewisePolynomial:
    """Quintic segments through via points with given or heuristic via velocities.

    Positions, velocities and accelerations are continuous at every via point: the
    accelerations there are zero unless given (so the motion is C² either way). For the
    quintic spline that minimises jerk through via points see
    :func:`manip.trajectory.splines.min_jerk_via`.

    Args:
        waypoints: Start, vias, goal: shape (K, dof) [rad] / [m].
        times: Knot times (K,), starting at 0, increasing [s].
        velocities: ``"heuristic"`` (Craig's rule) or velocities at every knot (K, dof)
            [rad/s] / [m/s].
        accelerations: Accelerations at every knot (K, dof) [rad/s²] / [m/s²]; default zero.
        v0: Start velocities (dof,); default zero (not with a velocities array).
        v1: End velocities; default zero.

    Returns:
        K − 1 quintic segments, ``method="quintic"``.
    """
    w = waypoint_array(waypoints)
    t = knot_times(times, w.shape[0])
    v = _via_velocities(w, t, velocities, v0, v1, ("heuristic",))
    if accelerations is None:
        a = np.zeros_like(w)
    else:
        a = real_array(accelerations, "accelerations", finite=False)
        if a.ndim == 1 and w.shape[1] == 1:
            a = a[:, None]
        if a.shape != w.shape:
            raise InvalidInput(
                f"accelerations must have shape {w.shape} (one row per waypoint), got {a.shape}"
            )
        if not np.all(np.isfinite(a)):
            raise InvalidInput("accelerations contain NaN or inf")
    return PiecewisePolynomial.from_hermite(t, w, v, a, method="quintic")


# ---------------------------------------------------------------------- peaks and fitting
def peak_values(traj: PiecewisePolynomial, order: int) -> FloatArray:
    """The exact largest ``|d^order q / dt^order|`` per joint over ``[0, duration]``.

    The maximum of a polynomial's absolute value on a segment is at a segment end or at a root
    of the next derivative; those roots come from scipy's ``PPoly.roots``.

    Args:
        traj: A piecewise polynomial.
        order: 1 velocity, 2 acceleration, 3 jerk (0: position magnitude).

    Returns:
        Shape (dof,) [rad/s^order] / [m/s^order].
    """
    if isinstance(order, bool) or order not in (0, 1, 2, 3):
        raise InvalidInput(f"derivative order must be 0, 1, 2 or 3, got {quote(order)}")
    x = traj.ppoly.x
    c = traj.coefficients
    out = np.zeros(traj.dof)
    for j in range(traj.dof):
        p = PPoly(c[:, :, j], x, extrapolate=False)
        if order > 0:
            p = p.derivative(order) if p.c.shape[0] > order else PPoly(np.zeros((1, x.size - 1)), x)
        candidates = [x]
        if p.c.shape[0] > 1:
            roots = p.derivative().roots(extrapolate=False)
            candidates.append(roots[np.isfinite(roots)])
        tt = np.clip(np.concatenate(candidates), x[0], x[-1])
        values = np.abs(np.concatenate([p(tt), p(x[:-1]), _left_values(p, x)]))
        out[j] = float(np.nanmax(values, initial=0.0))
    return out


def _left_values(p: PPoly, x: FloatArray) -> FloatArray:
    """Values at the right ends of the segments from the left (a jump at a breakpoint)."""
    h = np.diff(x)
    k = p.c.shape[0]
    powers = h[None, :] ** np.arange(k - 1, -1, -1)[:, None]
    return np.sum(p.c * powers, axis=0)


def fit_to_limits(
    traj: PiecewisePolynomial,
    *,
    vmax: ArrayLike | float | None = None,
    amax: ArrayLike | float | None = None,
) -> PiecewisePolynomial:
    """Time-scale a trajectory so that its peak speed or acceleration just meets the limits.

    Slowing down by ``k`` divides speeds by ``k`` and accelerations by ``k²``, so the factor
    is ``max(max |q̇|/vmax, √(max |q̈|/amax))`` over the joints (peaks exact,
    :func:`peak_values`); the result is the shortest trajectory of that shape within the
    limits (faster or slower than the input).

    Args:
        traj: The trajectory.
        vmax: Speed limits (dof,) or a scalar [rad/s] / [m/s]; None for none.
        amax: Acceleration limits [rad/s²] / [m/s²]; None for none.

    Returns:
        The time-scaled trajectory.

    Raises:
        InvalidInput: no limit given, or the trajectory does not move.
    """
    if vmax is None and amax is None:
        raise InvalidInput("give vmax or amax to fit a trajectory to")
    k = limit_factor(traj, vmax=vmax, amax=amax)
    if k == 0.0:
        raise InvalidInput("the trajectory does not move: give a duration instead of limits")
    check_long(traj.duration * k, "vmax/amax")
    return traj.time_scaled(k)


def check_duration(
    traj: PiecewisePolynomial,
    *,
    vmax: ArrayLike | float | None = None,
    amax: ArrayLike | float | None = None,
) -> PiecewisePolynomial:
    """The trajectory itself if it stays within the limits (to rounding), else an error.

    Raises:
        InvalidInput: a limit is exceeded; the message gives the minimum duration.
    """
    k = limit_factor(traj, vmax=vmax, amax=amax)
    if k > 1.0 + DURATION_SLACK:
        raise InvalidInput(
            f"duration {traj.duration:.6g} s is too short for vmax/amax: "
            f"the minimum is {traj.duration * k:.6g} s"
        )
    return traj


def limit_factor(
    traj: PiecewisePolynomial,
    *,
    vmax: ArrayLike | float | None = None,
    amax: ArrayLike | float | None = None,
) -> float:
    """The time-scale factor that makes the tightest speed/acceleration limit exactly met.

    Below 1 the trajectory could run faster; above 1 it exceeds a limit.
    """
    dof = traj.dof
    v = limit_vector(vmax, "vmax", dof)
    a = limit_vector(amax, "amax", dof)
    k = 0.0
    if np.any(np.isfinite(v)):
        k = max(k, float(np.max(peak_values(traj, 1) / v)))
    if np.any(np.isfinite(a)):
        k = max(k, math.sqrt(float(np.max(peak_values(traj, 2) / a))))
    return k
