"""Equivalent angle–axis and the exponential map (REFERENCE ch. 2, Craig 2.80, 2.82).

``R_K(θ)`` (2.80) and its inverse (2.82, robust at 0° and 180°), the exponential and logarithm
maps so(3) ↔ SO(3) by Pinocchio, and the rotation about an axis through a point (Example 2.9).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.spatial.checks import (
    ANGLE_AXIS_ZERO_TOL,
    PI_SIGN_TOL,
    check_rotation,
    finite_scalar,
    vector3,
)
from manip.spatial.transforms import skew
from manip.spatial.types import FloatArray

__all__ = [
    "angle_axis_to_matrix",
    "canonical_sign",
    "matrix_to_angle_axis",
    "rotation_about_axis_through_point",
    "rotation_exp",
    "rotation_log",
]


def _unit_axis(axis: ArrayLike, name: str = "axis") -> FloatArray:
    k = vector3(axis, name)
    norm = float(np.linalg.norm(k))
    if norm < 1e-12:
        raise InvalidInput(f"{name} must be a non-zero 3-vector, got {k.tolist()}")
    return k / norm


def canonical_sign(v: FloatArray) -> FloatArray:
    """``v`` or ``−v``, whichever has its largest-magnitude component positive."""
    return -v if v[int(np.argmax(np.abs(v)))] < 0.0 else v


def angle_axis_to_matrix(axis: ArrayLike, theta: float) -> FloatArray:
    """Rotation by ``theta`` about ``axis``: the equivalent angle–axis matrix ``R_K(θ)`` (2.80).

    ``R_K(θ) = cθ I + vθ K Kᵀ + sθ [K]×`` with ``vθ = 1 − cθ``, written out in 2.80. The same as
    ``pin.exp3(θ K)`` (see :func:`rotation_exp`).

    Args:
        axis: Rotation axis ``K``; normalised here, so ``[0.707, 0.707, 0]`` is fine.
        theta: Rotation angle [rad], right-handed about ``K``; any real value.

    Returns:
        The 3×3 rotation matrix.

    Raises:
        InvalidInput: ``axis`` is zero or not a finite 3-vector, or ``theta`` is not finite.
    """
    k = _unit_axis(axis)
    theta = finite_scalar(theta, "theta")
    c, s = np.cos(theta), np.sin(theta)
    return c * np.eye(3) + (1.0 - c) * np.outer(k, k) + s * skew(k)


def matrix_to_angle_axis(R: ArrayLike) -> tuple[FloatArray, float]:
    """Equivalent angle–axis of a rotation (2.82), robust at 0° and 180°.

    ``θ = Atan2(‖w‖/2, (r11 + r22 + r33 − 1)/2)`` with ``w = [r32 − r23, r13 − r31, r21 − r12]``
    (the same θ as 2.82's Acos, without its loss of accuracy near 0 and π), and for θ ≤ 90°
    ``K = w / (2 sθ)`` (2.82). For θ > 90°, where ``w`` vanishes towards 180°, ``K`` comes from the
    symmetric part ``(R + Rᵀ)/2 − cθ I = (1 − cθ) K Kᵀ`` (its column with the largest diagonal)
    with its sign taken from ``w``.

    Conventions: θ in [0, π]. Below ``ANGLE_AXIS_ZERO_TOL`` (1e-12 rad) the result is exactly
    ``([0, 0, 1], 0.0)``. Within :data:`PI_SIGN_TOL` of π, where ``K`` and ``−K`` describe the same
    rotation, ``K`` is signed so that its largest-magnitude component is positive.

    Args:
        R: Rotation matrix (validated with :func:`check_rotation`).

    Returns:
        ``(K, θ)``: unit axis and angle [rad].
    """
    R = check_rotation(R)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    two_sin = float(np.linalg.norm(w))
    two_cos = float(np.trace(R)) - 1.0
    theta = float(np.arctan2(two_sin, two_cos))
    if theta < ANGLE_AXIS_ZERO_TOL:
        return np.array([0.0, 0.0, 1.0]), 0.0
    if two_cos >= 0.0:
        return w / two_sin, theta
    B = 0.5 * (R + R.T) - 0.5 * two_cos * np.eye(3)
    col = B[:, int(np.argmax(np.diag(B)))]
    k = col / np.linalg.norm(col)
    if np.sin(theta) <= PI_SIGN_TOL:
        k = canonical_sign(k)
    elif k @ w < 0.0:
        k = -k
    return k, theta


def rotation_exp(omega: ArrayLike) -> FloatArray:
    """Exponential map so(3) → SO(3): the rotation by ``‖ω‖`` about ``ω/‖ω‖`` (2.80).

    Uses ``pin.exp3``. ``rotation_exp(θ K) = angle_axis_to_matrix(K, θ)``.

    Args:
        omega: Rotation vector ``θ K`` [rad].

    Returns:
        The 3×3 rotation matrix.
    """
    return np.array(pin.exp3(vector3(omega, "omega")), dtype=float)


def rotation_log(R: ArrayLike) -> FloatArray:
    """Logarithm map SO(3) → so(3): the rotation vector ``θ K`` with ``θ = ‖θ K‖ ∈ [0, π]``.

    Uses ``pin.log3``. Equals ``θ K`` of :func:`matrix_to_angle_axis` except that at θ = π the
    sign of ``K`` is Pinocchio's, not this module's rule.

    Args:
        R: Rotation matrix (validated with :func:`check_rotation`).

    Returns:
        Rotation vector [rad].
    """
    return np.array(pin.log3(check_rotation(R)), dtype=float)


def rotation_about_axis_through_point(
    axis: ArrayLike, theta: float, point: ArrayLike
) -> FloatArray:
    """Rotation by ``theta`` about an axis through ``point``, as a transform (Example 2.9).

    ``^A_B T = D(P) R_K(θ) D(−P) = [[R_K(θ), P − R_K(θ) P], [0 0 0 1]]``: translate the point to
    the origin, rotate (2.80), translate back (``^A_A' T ^A'_B' T ^B'_B T`` in the notes).

    Args:
        axis: Axis direction ``K`` (normalised here).
        theta: Rotation angle [rad].
        point: A point ``^A P`` on the axis [m].

    Returns:
        The 4×4 transform.
    """
    R = angle_axis_to_matrix(axis, theta)
    p = vector3(point, "point")
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p - R @ p
    return T
