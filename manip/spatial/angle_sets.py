"""Angle sets, all 24 conventions (REFERENCE ch. 2, Craig 2.63–2.76).

Matrices of fixed-axis and Euler sets (2.63–2.64, 2.69–2.72, with 2.71: a fixed set is the Euler
set reversed), their inverses (2.66, 2.74) and the degenerate, gimbal-lock cases (2.67, 2.68,
2.75, 2.76); roll–pitch–yaw is ``"X-Y-Z fixed"`` (2.64, 2.66–2.68).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.spatial.checks import (
    DEGENERACY_TOL,
    check_rotation,
    check_tol,
    finite_array,
    finite_scalar,
)
from manip.spatial.transforms import axis_rotation, rot_x, rot_y, rot_z
from manip.spatial.types import FloatArray

__all__ = [
    "ANGLE_SET_CONVENTIONS",
    "AngleSetConvention",
    "euler_to_matrix",
    "matrix_to_euler",
    "matrix_to_rpy",
    "parse_angle_set",
    "rpy_to_matrix",
]

_AXIS_NAMES = "XYZ"


@dataclass(frozen=True)
class AngleSetConvention:
    """One of the 24 angle-set conventions (12 fixed-axis, 12 Euler).

    Attributes:
        axes: The three axis letters in the order of the name, e.g. ``"XYZ"``.
        kind: ``"fixed"`` (each rotation about an axis of the fixed frame, applied in the order
            of the name) or ``"euler"`` (each about an axis of the moving frame).
    """

    axes: str
    kind: Literal["fixed", "euler"]

    @property
    def name(self) -> str:
        """Canonical name, e.g. ``"X-Y-Z fixed"`` or ``"Z-Y-Z Euler"``."""
        return "-".join(self.axes) + (" fixed" if self.kind == "fixed" else " Euler")

    @property
    def is_proper_euler(self) -> bool:
        """True when first and last axes agree (middle angle in [0, π]), False for Tait–Bryan."""
        return self.axes[0] == self.axes[2]

    @property
    def euler_axes(self) -> tuple[int, int, int]:
        """Axis indices (0 = X) of the equivalent Euler product ``R_a(θa) R_b(θb) R_c(θc)``.

        A fixed set is the Euler set with reversed axes (2.71).
        """
        i, j, k = (_AXIS_NAMES.index(a) for a in self.axes)
        return (k, j, i) if self.kind == "fixed" else (i, j, k)


ANGLE_SET_CONVENTIONS: list[str] = [
    "-".join(axes) + suffix
    for suffix in (" fixed", " Euler")
    for axes in (
        "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",  # Tait–Bryan: three different axes
        "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",  # proper Euler: first axis = last axis
    )
]  # fmt: skip
"""The 24 canonical convention names: 12 ``"A-B-C fixed"`` then 12 ``"A-B-C Euler"``."""

_CONVENTION_RE = re.compile(r"^([xyz])-?([xyz])-?([xyz])-*(fixed|euler)$")


def parse_angle_set(convention: str | AngleSetConvention) -> AngleSetConvention:
    """Parse an angle-set convention name.

    Accepted (case-insensitive): Craig's names ``"X-Y-Z fixed"``, ``"Z-Y-Z Euler"``, compact forms
    ``"xyz-fixed"``, ``"zyz_euler"``, ``"ZYX Euler"``, and primes as in ``"Z-Y'-X'' Euler"``.

    Args:
        convention: A name, or an already parsed :class:`AngleSetConvention`.

    Returns:
        The parsed convention.

    Raises:
        InvalidInput: Not a name of one of the 24 conventions (the message lists them).
    """
    if isinstance(convention, AngleSetConvention):
        return convention
    if not isinstance(convention, str):
        raise InvalidInput(
            f"convention must be a string, got {type(convention).__name__}; "
            f"valid conventions: {', '.join(ANGLE_SET_CONVENTIONS)}"
        )
    return _parse_angle_set_name(convention)


@lru_cache(maxsize=256)
def _parse_angle_set_name(convention: str) -> AngleSetConvention:
    valid = f"valid conventions: {', '.join(ANGLE_SET_CONVENTIONS)}"
    text = re.sub(r"['’′\"]", "", convention.strip().lower())
    text = re.sub(r"[\s_]+", "-", text)
    match = _CONVENTION_RE.match(text)
    if match is None:
        raise InvalidInput(f"unknown angle-set convention {convention!r}; {valid}")
    axes = "".join(match.group(1, 2, 3)).upper()
    if axes[0] == axes[1] or axes[1] == axes[2]:
        raise InvalidInput(
            f"angle-set convention {convention!r} repeats an axis in consecutive rotations; {valid}"
        )
    kind: Literal["fixed", "euler"] = "fixed" if match.group(4) == "fixed" else "euler"
    return AngleSetConvention(axes, kind)


def euler_to_matrix(angles: ArrayLike, convention: str | AngleSetConvention) -> FloatArray:
    """Rotation matrix of an angle set, any of the 24 conventions (2.63–2.64, 2.69–2.72).

    Angles are listed in the order of the axes in the convention's name:

    * fixed ``"A-B-C fixed"`` with ``(θ1, θ2, θ3)``: rotate about the fixed A by θ1, then the fixed
      B by θ2, then the fixed C by θ3: ``R = R_C(θ3) R_B(θ2) R_A(θ1)``. So ``"X-Y-Z fixed"`` takes
      Craig's ``(γ, β, α)`` = (roll, pitch, yaw) and gives 2.64.
    * Euler ``"A-B-C Euler"`` with ``(θ1, θ2, θ3)``: rotate about A by θ1, then the new B by θ2,
      then the new C by θ3: ``R = R_A(θ1) R_B(θ2) R_C(θ3)``. So ``"Z-Y-X Euler"`` takes
      ``(α, β, γ)`` and equals ``"X-Y-Z fixed"`` with ``(γ, β, α)`` (2.71); ``"Z-Y-Z Euler"`` with
      ``(α, β, γ)`` gives 2.72.

    Args:
        angles: ``(θ1, θ2, θ3)`` [rad] in the order of the axes in the name.
        convention: Convention name (see :func:`parse_angle_set`) or parsed convention.

    Returns:
        The 3×3 rotation matrix.
    """
    conv = parse_angle_set(convention)
    th = finite_array(angles, "angles", (3,))
    if conv.kind == "fixed":
        th = th[::-1]
    a, b, c = conv.euler_axes
    return axis_rotation(a, th[0]) @ axis_rotation(b, th[1]) @ axis_rotation(c, th[2])


def _euler_angles(R: FloatArray, axes: tuple[int, int, int], tol: float) -> FloatArray:
    """Angles ``(a, b, c)`` with ``R = R_i(a) R_j(b) R_k(c)`` (Euler order).

    Two stages keep it accurate near gimbal lock: ``b`` and ``a`` come from entries that do not
    involve ``c`` (Craig's 2.66 / 2.74 formulas, generalised by the parity ``eps`` of the axes);
    then ``a`` is removed, ``M = R_i(a)ᵀ R = R_j(b) R_k(c)``, and ``c`` is read from row ``j`` of
    ``M``, whose entries are ``±sin c, cos c`` whatever ``b`` is. Degenerate: ``a = 0``, ``M = R``.
    """
    i, j, k = axes
    eps = 1.0 if (j - i) % 3 == 1 else -1.0  # +1 when (i, j, ·) is a cyclic order of X, Y, Z
    if i != k:  # Tait–Bryan; for Z-Y-X Euler this is Craig's 2.66
        cos_b = float(np.hypot(R[j, k], R[k, k]))
        b = float(np.arctan2(eps * R[i, k], cos_b))
        a = 0.0 if cos_b < tol else float(np.arctan2(-eps * R[j, k], R[k, k]))
        M = axis_rotation(i, a).T @ R
        c = float(np.arctan2(eps * M[j, i], M[j, j]))
    else:  # proper Euler; for Z-Y-Z Euler this is Craig's 2.74
        m = 3 - i - j
        sin_b = float(np.hypot(R[i, j], R[i, m]))
        b = float(np.arctan2(sin_b, R[i, i]))
        a = 0.0 if sin_b < tol else float(np.arctan2(R[j, i], -eps * R[m, i]))
        M = axis_rotation(i, a).T @ R
        c = float(np.arctan2(-eps * M[j, m], M[j, j]))
    return np.array([a, b, c])


def matrix_to_euler(
    R: ArrayLike, convention: str | AngleSetConvention, *, tol: float = DEGENERACY_TOL
) -> FloatArray:
    """Angle set of a rotation matrix, any of the 24 conventions (2.66–2.68, 2.74–2.76).

    Inverse of :func:`euler_to_matrix`; angles are returned in the order of the axes in the name.
    Ranges: the middle angle β in [−π/2, π/2] for three different axes (Tait–Bryan), in [0, π]
    when the first and last axes agree (proper Euler); the outer angles in [−π, π].

    Degenerate cases (gimbal lock): when ``|cos β| < tol`` (Tait–Bryan) or ``|sin β| < tol``
    (proper Euler) only the sum or difference of the outer angles is defined. Following Craig,
    the angle he calls α, the *first* angle of an Euler set and the *last* angle of a fixed set,
    is set to 0 and the other outer angle solved for. For ``"X-Y-Z fixed"`` at β = ±90° this gives
    ``α = 0, γ = ±Atan2(r12, r22)`` (2.67, 2.68); for ``"Z-Y-Z Euler"`` at β = 0
    ``α = 0, γ = Atan2(−r12, r11)`` (2.75) and at β = 180° ``α = 0, γ = Atan2(r12, −r11)`` (2.76).
    The rebuilt matrix then differs from ``R`` by at most ``2 tol``; elsewhere the result
    rebuilds ``R`` to rounding error, also just outside the degenerate band.

    Args:
        R: Rotation matrix (validated with :func:`check_rotation`).
        convention: Convention name (see :func:`parse_angle_set`) or parsed convention.
        tol: Degeneracy threshold on ``|cos β|`` or ``|sin β|`` (default :data:`DEGENERACY_TOL`).

    Returns:
        ``(θ1, θ2, θ3)`` [rad] in the order of the axes in the name.
    """
    conv = parse_angle_set(convention)
    R = check_rotation(R)
    tol = check_tol(tol)
    angles = _euler_angles(R, conv.euler_axes, tol)
    return angles[::-1].copy() if conv.kind == "fixed" else angles


def rpy_to_matrix(roll: float, pitch: float, yaw: float) -> FloatArray:
    """X-Y-Z fixed angles: roll about X, then pitch about Y, then yaw about Z, all fixed (2.64).

    ``R = R_Z(yaw) R_Y(pitch) R_X(roll)``, i.e. Craig's ``R_XYZ(γ, β, α)`` with γ = roll,
    β = pitch, α = yaw; the same as ``euler_to_matrix([roll, pitch, yaw], "X-Y-Z fixed")``.

    Args:
        roll: γ, about the fixed X axis [rad].
        pitch: β, about the fixed Y axis [rad].
        yaw: α, about the fixed Z axis [rad].

    Returns:
        The 3×3 rotation matrix.
    """
    roll = finite_scalar(roll, "roll")
    pitch = finite_scalar(pitch, "pitch")
    yaw = finite_scalar(yaw, "yaw")
    return rot_z(yaw) @ rot_y(pitch) @ rot_x(roll)


def matrix_to_rpy(R: ArrayLike) -> FloatArray:
    """Inverse of :func:`rpy_to_matrix`: ``[roll, pitch, yaw]`` = ``[γ, β, α]`` [rad] (2.66–2.68).

    Pitch in [−π/2, π/2]; at pitch = ±90° (within :data:`DEGENERACY_TOL` on ``|cos β|``) yaw is
    0 and roll = ±Atan2(r12, r22) (2.67, 2.68). See :func:`matrix_to_euler`.

    Args:
        R: Rotation matrix.

    Returns:
        ``[roll, pitch, yaw]`` [rad].
    """
    return matrix_to_euler(R, "X-Y-Z fixed")
