"""Timing through joint-space waypoints: a chord-length spline path, then :func:`time_optimal`."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicSpline

from manip.errors import InvalidInput
from manip.safety import first_line, quote
from manip.spatial import FloatArray
from manip.trajectory.base import Limits, PiecewisePolynomial
from manip.trajectory.timing.result import TimeOptimalResult
from manip.trajectory.timing.solve import time_optimal
from manip.validate import real_array

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = ["chord_length_path", "time_optimal_through"]


def chord_length_path(
    waypoints: ArrayLike, *, bc_type: str | tuple = "not-a-knot"
) -> PiecewisePolynomial:
    """A cubic spline through joint-space waypoints, parameterised by cumulative chord length.

    ``s_k = Σ_{m<k} ‖w_{m+1} − w_m‖`` (Euclidean, in joint units), so ``s`` runs from 0 to the
    polygon's length and ``‖q'‖ ≈ 1``. Consecutive equal waypoints are dropped.

    Args:
        waypoints: Shape (M, dof), M ≥ 2 [rad] / [m].
        bc_type: End conditions of :class:`scipy.interpolate.CubicSpline` (TOPP-RA's
            ``SplineInterpolator`` uses the same default, ``"not-a-knot"``; two waypoints make
            a straight line).

    Returns:
        The path as a :class:`PiecewisePolynomial` in ``s`` (its ``duration`` is ``s_end``).
    """
    W = _waypoints(waypoints)
    step = np.linalg.norm(np.diff(W, axis=0), axis=1)
    keep = np.concatenate([[True], step > 1e-12 * max(1.0, float(step.max(initial=0.0)))])
    W = W[keep]
    if W.shape[0] < 2:
        raise InvalidInput("the waypoints do not move: at least two distinct waypoints needed")
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(W, axis=0), axis=1))])
    if W.shape[0] == 2:
        c = np.stack([(W[1] - W[0]) / s[1], W[0]])[:, None, :]
        return PiecewisePolynomial(s, c, method="chord-length line")
    try:
        spline = CubicSpline(s, W, bc_type=bc_type)
    except (TypeError, ValueError) as exc:
        raise InvalidInput(
            f"bc_type {quote(bc_type)} is not an end condition of scipy's CubicSpline "
            f"({first_line(str(exc))})"
        ) from None
    return PiecewisePolynomial.from_ppoly(spline, method="chord-length spline")


def _waypoints(waypoints: ArrayLike) -> FloatArray:
    try:
        W = real_array(waypoints, "waypoints", finite=False)
    except InvalidInput:
        raise InvalidInput("waypoints must be an (M, dof) array of real numbers") from None
    if W.ndim != 2 or W.shape[0] < 2 or W.shape[1] < 1:
        raise InvalidInput(f"waypoints must have shape (M ≥ 2, dof), got {W.shape}")
    if not np.all(np.isfinite(W)):
        raise InvalidInput("waypoints contain NaN or inf")
    return W


def time_optimal_through(
    waypoints: ArrayLike,
    limits: Limits,
    *,
    robot: Robot | None = None,
    grid: int | ArrayLike | None = None,
    payload: Any = None,
    scheme: str = "interpolation",
    bc_type: str | tuple = "not-a-knot",
    strict: bool = False,
) -> TimeOptimalResult:
    """Fit :func:`chord_length_path` through the waypoints, then :func:`time_optimal` it.

    Args:
        waypoints: Joint values to pass through, shape (M, dof).
        limits, robot, grid, payload, scheme, strict: As for :func:`time_optimal`.
        bc_type: End conditions of the path spline.

    Returns:
        The :class:`TimeOptimalResult` (its ``trajectory.path`` is the spline).

    Raises:
        InvalidInput: fewer than two distinct waypoints, or bad arguments.
        TimingInfeasible: ``strict=True`` and no timing meets the limits.
    """
    path = chord_length_path(waypoints, bc_type=bc_type)
    return time_optimal(
        path,
        limits,
        robot=robot,
        grid=grid,
        payload=payload,
        scheme=scheme,
        strict=strict,
    )
