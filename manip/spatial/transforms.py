"""Basic rotations, transforms and points (REFERENCE ch. 2, Craig ch. 2).

Rotations about X, Y, Z (2.77–2.79); the cross-product matrix ``[v]×`` and its inverse;
homogeneous transforms ``[[R, p], [0 0 0 1]]`` (2.19), compound transforms (2.40–2.41) and the
closed-form inverse (2.45); mapping and rotating points (2.13, 2.17, 2.19; Examples 2.1–2.4).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.spatial.checks import (
    as_float_array,
    check_rotation,
    check_tol,
    check_transform,
    finite_array,
    finite_scalar,
    vector3,
)
from manip.spatial.types import FloatArray

__all__ = [
    "pose_distance",
    "apply_transform",
    "axis_rotation",
    "compose",
    "invert_transform",
    "rot_x",
    "rot_y",
    "rot_z",
    "rotate_points",
    "skew",
    "split_transform",
    "transform",
    "translation",
    "unskew",
]


def rot_x(theta: float) -> FloatArray:
    """Rotation by ``theta`` [rad] about X (2.77).

    ``R_X(θ) = [[1, 0, 0], [0, cθ, −sθ], [0, sθ, cθ]]``; the seed prints a stray 1 at row 1,
    column 2, which is 0.

    Args:
        theta: Rotation angle [rad].

    Returns:
        The 3×3 rotation matrix.
    """
    theta = finite_scalar(theta, "theta")
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(theta: float) -> FloatArray:
    """Rotation by ``theta`` [rad] about Y (2.78): ``[[cθ, 0, sθ], [0, 1, 0], [−sθ, 0, cθ]]``.

    Args:
        theta: Rotation angle [rad].

    Returns:
        The 3×3 rotation matrix.
    """
    theta = finite_scalar(theta, "theta")
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(theta: float) -> FloatArray:
    """Rotation by ``theta`` [rad] about Z (2.79): ``[[cθ, −sθ, 0], [sθ, cθ, 0], [0, 0, 1]]``.

    Args:
        theta: Rotation angle [rad].

    Returns:
        The 3×3 rotation matrix.
    """
    theta = finite_scalar(theta, "theta")
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def axis_rotation(axis: int, theta: float) -> FloatArray:
    """Rotation about coordinate axis ``axis`` (0 = X, 1 = Y, 2 = Z); no input checks."""
    c, s = np.cos(theta), np.sin(theta)
    j, k = (axis + 1) % 3, (axis + 2) % 3
    R = np.eye(3)
    R[j, j], R[j, k], R[k, j], R[k, k] = c, -s, s, c
    return R


def skew(v: ArrayLike) -> FloatArray:
    """Skew-symmetric cross-product matrix ``[v]×``: ``[v]× p = v × p`` (ch. 5, ``S P = Ω × P``).

    Args:
        v: 3-vector ``[vx, vy, vz]``.

    Returns:
        ``[[0, −vz, vy], [vz, 0, −vx], [−vy, vx, 0]]``.
    """
    x, y, z = vector3(v, "v")
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def unskew(S: ArrayLike, tol: float = 1e-9) -> FloatArray:
    """The vector ``v`` of a skew-symmetric matrix ``S = [v]×`` (inverse of :func:`skew`).

    Args:
        S: 3×3 skew-symmetric matrix.
        tol: Largest accepted ``max |S + Sᵀ|`` relative to ``max(1, max |S|)``.

    Returns:
        ``[S[2, 1], S[0, 2], S[1, 0]]`` taken from the skew-symmetric part of ``S``.

    Raises:
        InvalidInput: ``S`` is not a finite 3×3 array or is not skew-symmetric within ``tol``.
    """
    tol = check_tol(tol)
    S = finite_array(S, "S", (3, 3))
    asym = float(np.max(np.abs(S + S.T)))
    if asym > tol * max(1.0, float(np.max(np.abs(S)))):
        raise InvalidInput(f"S is not skew-symmetric: max |S + Sᵀ| = {asym:.3g}")
    A = 0.5 * (S - S.T)
    return np.array([A[2, 1], A[0, 2], A[1, 0]])


def translation(p: ArrayLike) -> FloatArray:
    """Pure translation as a homogeneous transform, ``D(p) = [[I, p], [0, 1]]``.

    Args:
        p: Translation [m], a 3-vector.

    Returns:
        The 4×4 transform.
    """
    T = np.eye(4)
    T[:3, 3] = vector3(p, "p")
    return T


def transform(R: ArrayLike | None = None, p: ArrayLike | None = None) -> FloatArray:
    """Homogeneous 4×4 transform ``[[R, p], [0 0 0 1]]`` (2.19).

    Args:
        R: Rotation ``^A_B R`` (identity when omitted); validated with :func:`check_rotation`.
        p: Translation ``^A P_BORG`` [m] (zero when omitted); a 3-vector (3×1 accepted).

    Returns:
        ``^A_B T``.

    Raises:
        NotARotation: ``R`` is not a rotation.
        InvalidInput: ``p`` is not a finite 3-vector.
    """
    T = np.eye(4)
    if R is not None:
        T[:3, :3] = check_rotation(R, name="R")
    if p is not None:
        T[:3, 3] = vector3(p, "p")
    return T


def split_transform(T: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Rotation and translation of a homogeneous transform (inverse of :func:`transform`).

    Args:
        T: Homogeneous transform ``^A_B T``.

    Returns:
        ``(R, p)``: the 3×3 rotation ``^A_B R`` and the translation ``^A P_BORG`` [m].
    """
    T = check_transform(T)
    return T[:3, :3].copy(), T[:3, 3].copy()


def invert_transform(T: ArrayLike) -> FloatArray:
    """Inverse of a homogeneous transform in closed form (2.45), not by a general matrix inverse.

    ``^B_A T = [[Rᵀ, −Rᵀ ^A P_BORG], [0 0 0 1]]`` for ``^A_B T = [[R, ^A P_BORG], [0 0 0 1]]``.

    Args:
        T: Homogeneous transform ``^A_B T``; translation in [m].

    Returns:
        ``^B_A T``.
    """
    T = check_transform(T)
    R = T[:3, :3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ T[:3, 3]
    return out


def compose(*Ts: ArrayLike) -> FloatArray:
    """Compound transform ``T1 T2 … Tn`` (2.40–2.41), e.g. ``compose(T_A_B, T_B_C) = T_A_C``.

    Args:
        *Ts: Homogeneous transforms, applied left to right as written in the product.

    Returns:
        The product (the 4×4 identity when no transform is given).
    """
    out = np.eye(4)
    for i, T in enumerate(Ts):
        out = out @ check_transform(T, name=f"Ts[{i}]")
    return out


def _points(points: ArrayLike) -> FloatArray:
    arr = as_float_array(points, "points")
    if not (arr.shape == (3,) or (arr.ndim == 2 and arr.shape[1] == 3)):
        raise InvalidInput(
            f"points must be a 3-vector or an N×3 array (one point per row), got shape {arr.shape}"
        )
    if not np.all(np.isfinite(arr)):
        raise InvalidInput("points must be finite")
    return arr


def apply_transform(T: ArrayLike, points: ArrayLike) -> FloatArray:
    """Map points from frame {B} to frame {A}: ``^A P = ^A_B R ^B P + ^A P_BORG`` (2.17, 2.19).

    Also the transform used as an operator (Example 2.4).

    Args:
        T: Homogeneous transform ``^A_B T``; translation in [m].
        points: ``^B P`` [m], one 3-vector or an N×3 array with one point per row.

    Returns:
        ``^A P`` with the shape of ``points``.
    """
    T = check_transform(T)
    P = _points(points)
    return P @ T[:3, :3].T + T[:3, 3]


def rotate_points(R: ArrayLike, points: ArrayLike) -> FloatArray:
    """Rotate points: ``^A P = ^A_B R ^B P`` (2.13), or ``R`` used as an operator (Example 2.3).

    Args:
        R: Rotation ``^A_B R``.
        points: ``^B P``, one 3-vector or an N×3 array with one point per row.

    Returns:
        ``^A P`` with the shape of ``points``.
    """
    R = check_rotation(R)
    return _points(points) @ R.T


def pose_distance(T: FloatArray, T_target: FloatArray) -> tuple[float, float]:
    """Position [m] and orientation [rad] distance between two poses (4×4 transforms).

    The angle is that of ``R_targetᵀ R``, as ``atan2(‖vee(E − Eᵀ)‖ / 2, (tr E − 1) / 2)``: exact
    to rounding at every angle (``acos`` of the trace loses half the digits near 0, ``asin`` of
    the chord near π). The one pose error of manip: IK success, Cartesian paths and the closed
    forms all measure with it. Inputs are not validated (a hot path; validate targets with
    :func:`~manip.spatial.check_transform`).
    """
    dp = T[:3, 3] - T_target[:3, 3]
    E = T_target[:3, :3].T @ T[:3, :3]
    s = 0.5 * float(np.sqrt(
        (E[2, 1] - E[1, 2]) ** 2 + (E[0, 2] - E[2, 0]) ** 2 + (E[1, 0] - E[0, 1]) ** 2
    ))
    c = 0.5 * (float(E[0, 0] + E[1, 1] + E[2, 2]) - 1.0)
    return float(np.sqrt(dp @ dp)), float(np.arctan2(s, c))

