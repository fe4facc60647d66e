"""Euler parameters (unit quaternions) and Cayley's formula (REFERENCE ch. 2, Craig ch. 2).

Euler parameters ``[ε1, ε2, ε3, ε4]``, scalar last (2.89–2.91), their conversion to and from
Pinocchio quaternions, and Cayley's formula for orthonormal matrices (2.56).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.spatial.angle_axis import canonical_sign
from manip.spatial.checks import (
    CAYLEY_TOL,
    EULER_PARAMETER_TOL,
    PI_SIGN_TOL,
    check_rotation,
    finite_array,
)
from manip.spatial.transforms import skew
from manip.spatial.types import FloatArray

__all__ = [
    "cayley_to_matrix",
    "euler_parameters_to_matrix",
    "from_pin_quaternion",
    "matrix_to_cayley",
    "matrix_to_euler_parameters",
    "to_pin_quaternion",
]


def matrix_to_euler_parameters(R: ArrayLike) -> FloatArray:
    """Euler parameters of a rotation (2.89): ``[ε1, ε2, ε3, ε4]``, scalar ``ε4`` last.

    ``ε1..3 = K sin(θ/2)``, ``ε4 = cos(θ/2)`` with ``Σ εi² = 1`` (2.90). Computed by
    ``pin.Quaternion(R)`` (Eigen's trace/largest-diagonal method, accurate at every angle), whose
    ``coeffs()`` are already in Craig's order ``[x, y, z, w]``.

    Sign: ``ε`` and ``−ε`` are the same rotation; ``ε4 ≥ 0`` is returned (θ in [0, π], as
    :func:`matrix_to_angle_axis`). When ``ε4 ≤ PI_SIGN_TOL / 2`` (θ within :data:`PI_SIGN_TOL` of
    π) the vector part is signed so its largest-magnitude component is positive, matching the axis
    rule of :func:`matrix_to_angle_axis`.

    Args:
        R: Rotation matrix (validated with :func:`check_rotation`).

    Returns:
        ``[ε1, ε2, ε3, ε4]``, a unit 4-vector.
    """
    R = check_rotation(R)
    eps = np.array(pin.Quaternion(R).coeffs(), dtype=float)
    eps /= np.linalg.norm(eps)
    if eps[3] < 0.0:
        eps = -eps
    if eps[3] <= 0.5 * PI_SIGN_TOL:
        eps[:3] = canonical_sign(eps[:3])
    return eps


def euler_parameters_to_matrix(eps: ArrayLike) -> FloatArray:
    """Rotation matrix of Euler parameters ``[ε1, ε2, ε3, ε4]`` (scalar last) (2.89–2.91).

    Computed by ``pin.Quaternion``. The parameters must be a unit 4-vector (2.90): a norm that
    differs from 1 by more than ``EULER_PARAMETER_TOL`` (1e-6) is rejected rather than silently
    normalised; smaller deviations are normalised away.

    Args:
        eps: ``[ε1, ε2, ε3, ε4]``.

    Returns:
        The 3×3 rotation matrix.

    Raises:
        InvalidInput: Not a finite 4-vector or not of unit norm within the tolerance.
    """
    e = finite_array(eps, "eps", (4,))
    norm = float(np.linalg.norm(e))
    if abs(norm - 1.0) > EULER_PARAMETER_TOL:
        raise InvalidInput(
            "eps must be unit Euler parameters (ε1² + ε2² + ε3² + ε4² = 1, 2.90), "
            f"got norm {norm:.9g}"
        )
    return np.array(pin.Quaternion(e / norm).toRotationMatrix(), dtype=float)


def to_pin_quaternion(eps: ArrayLike) -> pin.Quaternion:
    """Pinocchio quaternion of Euler parameters ``[ε1, ε2, ε3, ε4]`` (scalar last).

    Beware: ``pin.Quaternion(w, x, y, z)`` takes four scalars scalar-*first*, while
    ``pin.Quaternion(array)`` and ``.coeffs()`` are scalar-last like Craig; this uses the array
    form.

    Args:
        eps: Unit Euler parameters (checked as in :func:`euler_parameters_to_matrix`).

    Returns:
        ``pin.Quaternion`` with ``x, y, z, w = ε1, ε2, ε3, ε4``.
    """
    e = finite_array(eps, "eps", (4,))
    norm = float(np.linalg.norm(e))
    if abs(norm - 1.0) > EULER_PARAMETER_TOL:
        raise InvalidInput(f"eps must be unit Euler parameters, got norm {norm:.9g}")
    return pin.Quaternion(e / norm)


def from_pin_quaternion(q: pin.Quaternion) -> FloatArray:
    """Euler parameters ``[ε1, ε2, ε3, ε4]`` of a Pinocchio quaternion (its ``coeffs()``).

    The sign is kept as given (no ``ε4 ≥ 0`` normalisation).

    Args:
        q: A ``pin.Quaternion``.

    Returns:
        ``[x, y, z, w]`` of ``q``.
    """
    if not isinstance(q, pin.Quaternion):
        raise InvalidInput(f"q must be a pinocchio.Quaternion, got {type(q).__name__}")
    return finite_array(q.coeffs(), "q", (4,))


def cayley_to_matrix(s: ArrayLike) -> FloatArray:
    """Cayley's formula for orthonormal matrices (2.56): ``R = (I₃ − S)⁻¹ (I₃ + S)``.

    ``S = [s]×`` is the skew-symmetric matrix of the three parameters ``s`` (the seed's printed
    S has index typos). ``R`` is the rotation by ``θ = 2 atan ‖s‖`` about ``s/‖s‖``, i.e.
    ``s = K tan(θ/2)`` (the Gibbs vector); ``I − S`` is always invertible.

    Args:
        s: The three Cayley parameters (dimensionless).

    Returns:
        The 3×3 rotation matrix.
    """
    S = skew(s)
    eye = np.eye(3)
    return np.asarray(np.linalg.solve(eye - S, eye + S), dtype=np.float64)


def matrix_to_cayley(R: ArrayLike) -> FloatArray:
    """Inverse of Cayley's formula (2.56): ``S = (R − I)(R + I)⁻¹``; returns ``s``, ``S = [s]×``.

    Undefined for rotations by 180°, where ``R + I`` is singular and ``s = K tan(θ/2)`` is
    infinite.

    Args:
        R: Rotation matrix (validated with :func:`check_rotation`).

    Returns:
        The three Cayley parameters ``s = K tan(θ/2)``.

    Raises:
        InvalidInput: ``1 + trace(R) = 4 cos²(θ/2)`` is below :data:`CAYLEY_TOL` (rotation angle
            within about 3e-5 rad of 180°).
    """
    R = check_rotation(R)
    margin = 1.0 + float(np.trace(R))
    if margin < CAYLEY_TOL:
        theta = np.degrees(2.0 * np.arccos(min(1.0, np.sqrt(max(margin, 0.0)) / 2.0)))
        raise InvalidInput(
            f"R rotates by {theta:.6f}° ≈ 180°: R + I is singular and the Cayley parameters "
            f"s = K tan(θ/2) are unbounded (1 + trace R = {margin:.3g} < {CAYLEY_TOL:g})"
        )
    eye = np.eye(3)
    S = np.linalg.solve((R + eye).T, (R - eye).T).T  # S (R + I) = R − I
    A = 0.5 * (S - S.T)
    return np.array([A[2, 1], A[0, 2], A[1, 0]])
