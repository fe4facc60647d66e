"""Hermite segments: polynomial coefficients from values and derivatives at both ends.

A segment of length ``h`` (a time [s] or a path parameter) with values ``q0``, ``q1`` and first
derivatives ``v0``, ``v1`` at its ends is a cubic; with second derivatives ``a0``, ``a1`` as
well, a quintic. The coefficients are per segment and joint, highest power first, in the local
parameter ``τ ∈ [0, h]`` (``scipy.interpolate.PPoly``'s layout, as
:class:`~manip.trajectory.base.PiecewisePolynomial` takes them).
"""

from __future__ import annotations

import numpy as np

from manip.spatial import FloatArray

__all__ = ["cubic_hermite", "quintic_hermite"]


def cubic_hermite(
    h: FloatArray, q0: FloatArray, q1: FloatArray, v0: FloatArray, v1: FloatArray
) -> FloatArray:
    """Coefficients ``(4, m, dof)`` of cubic segments ``q0 + v0 τ + c2 τ² + c3 τ³``.

    Args:
        h: Segment lengths, shape (m, 1).
        q0: Values at the segment starts (m, dof) [rad] / [m].
        q1: Values at the segment ends (m, dof).
        v0: First derivatives at the starts (m, dof).
        v1: First derivatives at the ends (m, dof).
    """
    dq = q1 - q0
    c2 = (3 * dq - (2 * v0 + v1) * h) / h**2
    c3 = (-2 * dq + (v0 + v1) * h) / h**3
    return np.stack([c3, c2, v0, q0])


def quintic_hermite(
    h: FloatArray,
    q0: FloatArray,
    q1: FloatArray,
    v0: FloatArray,
    v1: FloatArray,
    a0: FloatArray,
    a1: FloatArray,
) -> FloatArray:
    """Coefficients ``(6, m, dof)`` of quintic segments.

    A path with one-sided second derivatives at a knot passes different ``a1[k]`` (the end of
    segment ``k``) and ``a0[k + 1]`` (the start of the next).

    Args:
        h: Segment lengths, shape (m, 1).
        q0: Values at the segment starts (m, dof) [rad] / [m].
        q1: Values at the segment ends (m, dof).
        v0: First derivatives at the starts (m, dof).
        v1: First derivatives at the ends (m, dof).
        a0: Second derivatives at the starts (m, dof).
        a1: Second derivatives at the ends (m, dof).
    """
    dq = q1 - q0
    c3 = (20 * dq - (8 * v1 + 12 * v0) * h - (3 * a0 - a1) * h**2) / (2 * h**3)
    c4 = (-30 * dq + (14 * v1 + 16 * v0) * h + (3 * a0 - 2 * a1) * h**2) / (2 * h**4)
    c5 = (12 * dq - 6 * (v1 + v0) * h - (a0 - a1) * h**2) / (2 * h**5)
    return np.stack([c5, c4, c3, a0 / 2, v0, q0])
