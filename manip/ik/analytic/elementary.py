"""Elementary pieces of the closed forms: D-H factors as 4×4 transforms, the rigid inverse, the
equation ``a cos θ + b sin θ = c``, and the value given to a joint a singular target leaves free."""

from __future__ import annotations

import math

import numpy as np

from manip.spatial import FloatArray, rot_x, transform

__all__ = [
    "DEGENERATE_TOL",
    "TANGENT_TOL",
    "rx_transform",
    "offset_xz",
    "inverse_transform",
    "solve_trig",
    "free_joint_value",
]

#: A solution branch is degenerate (a joint is free) when its defining magnitude [m] or [1] is
#: below this: the joint is then set by the documented choice.
DEGENERATE_TOL = 1e-10
#: Tolerance of ``a cos θ + b sin θ = c`` beyond ``|c| = √(a² + b²)`` [relative].
TANGENT_TOL = 1e-9


def rx_transform(alpha: float) -> FloatArray:
    """``R_X(α)`` as a 4×4 transform (α [rad])."""
    return transform(rot_x(alpha))


def offset_xz(x: float = 0.0, z: float = 0.0) -> FloatArray:
    """The translation by ``x`` along X and ``z`` along Z [m], as a 4×4 transform."""
    T = np.eye(4)
    T[0, 3], T[2, 3] = x, z
    return T


def inverse_transform(T: FloatArray) -> FloatArray:
    """The inverse of a rigid 4×4 transform: ``[Rᵀ, −Rᵀ p]``."""
    out = np.eye(4)
    out[:3, :3] = T[:3, :3].T
    out[:3, 3] = -T[:3, :3].T @ T[:3, 3]
    return out


def solve_trig(a: float, b: float, c: float) -> list[float]:
    """Solutions θ of ``a cos θ + b sin θ = c`` (Craig §4.4–4.5, the ``Atan2`` form).

    ``θ = Atan2(b, a) ± Atan2(√(a² + b² − c²), c)``; a double root (``|c| = √(a² + b²)``,
    within :data:`TANGENT_TOL`) is returned once.

    Args:
        a: Coefficient of ``cos θ``.
        b: Coefficient of ``sin θ``.
        c: Right-hand side (same unit as ``a`` and ``b``).

    Returns:
        Zero, one or two angles [rad]; none when ``a = b = 0``.
    """
    rho = math.hypot(a, b)
    if rho <= 0.0:
        return []
    ratio = c / rho
    if abs(ratio) > 1.0 + TANGENT_TOL:
        return []
    base = math.atan2(b, a)
    half = math.atan2(math.sqrt(max(0.0, rho * rho - c * c)), c)
    if abs(ratio) >= 1.0 or half <= 1e-15 or math.pi - half <= 1e-15:
        return [base + (0.0 if c > 0 else math.pi)]
    return [base + half, base - half]


def free_joint_value(lower: float, upper: float) -> float:
    """The value given to a joint left free by a singular target: 0 clipped into its limits."""
    return float(min(max(0.0, lower), upper))
