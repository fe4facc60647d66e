"""Tolerances and input checks of manip.spatial (REFERENCE ch. 2, Craig ch. 2).

Rotation matrices are proper orthonormal (before 2.56): :func:`check_rotation`,
:func:`is_rotation`; homogeneous transforms have a rotation block and the last row
``[0, 0, 0, 1]`` (2.19): :func:`check_transform`, :func:`is_transform`. Also every tolerance of
the package and the array validators (:func:`as_float_array`, :func:`finite_scalar`,
:func:`finite_array`, :func:`vector3`, :func:`check_tol`) the other spatial modules share.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput, NotARotation
from manip.spatial.types import FloatArray

__all__ = [
    "ANGLE_AXIS_ZERO_TOL",
    "CAYLEY_TOL",
    "DEGENERACY_TOL",
    "EULER_PARAMETER_TOL",
    "PI_SIGN_TOL",
    "ROTATION_TOL",
    "as_float_array",
    "check_rotation",
    "check_tol",
    "check_transform",
    "finite_array",
    "finite_scalar",
    "is_rotation",
    "is_transform",
    "vector3",
]

ROTATION_TOL = 1e-6
"""Default tolerance on ``max |RᵀR − I|`` for accepting a matrix as a rotation."""

DEGENERACY_TOL = 1e-10
"""An angle set is treated as degenerate when ``|cos β|`` (Tait–Bryan) or ``|sin β|`` (proper
Euler) is below this. The matrix rebuilt from degenerate angles differs from the input by at most
twice this; outside the degenerate branch the decomposition is accurate to rounding."""

PI_SIGN_TOL = 1e-12
"""Within this many radians of a 180° rotation the sign of the axis (and of the Euler parameters'
vector part) is chosen by the deterministic rule rather than from the (vanishing) skew part."""

ANGLE_AXIS_ZERO_TOL = 1e-12
"""Rotation angles [rad] below this are reported as exactly 0 about the axis ``[0, 0, 1]``."""

EULER_PARAMETER_TOL = 1e-6
"""Largest accepted deviation of ``‖ε‖`` from 1 in :func:`euler_parameters_to_matrix`."""

CAYLEY_TOL = 1e-9
""":func:`matrix_to_cayley` refuses rotations with ``1 + trace(R) = 4 cos²(θ/2)`` below this
(rotation angle within about 3e-5 rad of 180°, where ``R + I`` is singular)."""


def as_float_array(x: ArrayLike, name: str, error: type[InvalidInput] = InvalidInput) -> FloatArray:
    """``x`` as a new float array; ``error`` naming ``name`` if it is not numeric."""
    try:
        arr = np.array(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise error(f"{name} must be numeric, got {type(x).__name__} ({exc})") from None
    return arr


def finite_scalar(x: ArrayLike, name: str) -> float:
    """``x`` as a finite Python float; :class:`InvalidInput` naming ``name`` otherwise."""
    if type(x) is float or type(x) is int:  # fast path for the common case
        if not np.isfinite(x):
            raise InvalidInput(f"{name} must be finite, got {x}")
        return float(x)
    arr = as_float_array(x, name)
    if arr.shape != ():
        raise InvalidInput(f"{name} must be a scalar, got an array of shape {arr.shape}")
    value = float(arr)
    if not np.isfinite(value):
        raise InvalidInput(f"{name} must be finite, got {value}")
    return value


def finite_array(x: ArrayLike, name: str, shape: tuple[int, ...]) -> FloatArray:
    """A finite float array of exactly ``shape``; :class:`InvalidInput` naming ``name``."""
    arr = as_float_array(x, name)
    if arr.shape != shape:
        expected = "×".join(str(n) for n in shape) if len(shape) > 1 else f"length-{shape[0]}"
        raise InvalidInput(f"{name} must be a {expected} array, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InvalidInput(f"{name} must be finite, got {arr.tolist()}")
    return arr


def vector3(x: ArrayLike, name: str) -> FloatArray:
    """A finite 3-vector; a 3×1 column or 1×3 row is accepted and flattened."""
    arr = as_float_array(x, name)
    if arr.shape in ((3, 1), (1, 3)):
        arr = arr.reshape(3)
    return finite_array(arr, name, (3,))


def check_tol(tol: float, name: str = "tol") -> float:
    """A tolerance: a finite, non-negative float; :class:`InvalidInput` naming ``name``."""
    value = tol if type(tol) is float and np.isfinite(tol) else finite_scalar(tol, name)
    if value < 0.0:
        raise InvalidInput(f"{name} must be non-negative, got {value}")
    return value


def check_rotation(R: ArrayLike, tol: float = ROTATION_TOL, *, name: str = "R") -> FloatArray:
    """Validate a rotation matrix: 3×3, finite, orthonormal and with determinant +1.

    Rotation matrices are proper orthonormal (REFERENCE ch. 2, before 2.56): ``RᵀR = I`` and
    ``det R = +1``; an orthonormal matrix with ``det R = −1`` is a reflection.

    Args:
        R: Candidate rotation matrix.
        tol: Largest accepted ``max |RᵀR − I|`` (and ``|det R − 1|``).
        name: Argument name used in error messages.

    Returns:
        A float copy of ``R``.

    Raises:
        NotARotation: ``R`` is not numeric, not 3×3, not finite, not orthonormal within ``tol``
            (the message gives the error magnitude) or a reflection.
        InvalidInput: ``tol`` is negative or not finite.
    """
    tol = check_tol(tol)
    arr = as_float_array(R, name, NotARotation)
    if arr.shape != (3, 3):
        raise NotARotation(f"{name} must be a 3×3 rotation matrix, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise NotARotation(f"{name} has non-finite entries: {arr.tolist()}")
    err = float(np.max(np.abs(arr.T @ arr - np.eye(3))))
    if err > tol:
        raise NotARotation(
            f"{name} is not orthonormal: max |RᵀR − I| = {err:.3g} exceeds the tolerance {tol:.3g}"
        )
    (a, b, c), (d, e, f), (g, h, i) = arr.tolist()
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    if det < 0.0:
        raise NotARotation(
            f"{name} has determinant {det:.6g}: it is a reflection, not a rotation (det must be +1)"
        )
    if abs(det - 1.0) > tol:  # pragma: no cover - implied by orthonormality for any sane tol
        raise NotARotation(f"{name} has determinant {det:.6g}, not +1 within {tol:.3g}")
    return arr


def is_rotation(R: ArrayLike, tol: float = ROTATION_TOL) -> bool:
    """Whether ``R`` passes :func:`check_rotation` with tolerance ``tol``.

    Args:
        R: Candidate rotation matrix.
        tol: Largest accepted ``max |RᵀR − I|``.

    Returns:
        True for a proper orthonormal 3×3 matrix, False otherwise (never raises for ``R``).
    """
    tol = check_tol(tol)
    try:
        check_rotation(R, tol)
    except NotARotation:
        return False
    return True


def check_transform(T: ArrayLike, tol: float = ROTATION_TOL, *, name: str = "T") -> FloatArray:
    """Validate a homogeneous transform (2.19): 4×4, finite, rotation block, last row [0 0 0 1].

    Args:
        T: Candidate homogeneous transform; translation in [m].
        tol: Tolerance for the rotation block (see :func:`check_rotation`) and the last row.
        name: Argument name used in error messages.

    Returns:
        A float copy of ``T``.

    Raises:
        InvalidInput: ``T`` is not a finite 4×4 array or its last row is not ``[0, 0, 0, 1]``.
        NotARotation: its upper-left 3×3 block is not a rotation.
    """
    tol = check_tol(tol)
    arr = finite_array(T, name, (4, 4))
    if np.max(np.abs(arr[3] - (0.0, 0.0, 0.0, 1.0))) > tol:
        raise InvalidInput(
            f"{name} is not a homogeneous transform: its last row is {arr[3].tolist()}, "
            "not [0, 0, 0, 1]"
        )
    check_rotation(arr[:3, :3], tol, name=f"the rotation block of {name}")
    return arr


def is_transform(T: ArrayLike, tol: float = ROTATION_TOL) -> bool:
    """Whether ``T`` passes :func:`check_transform` with tolerance ``tol``.

    Args:
        T: Candidate homogeneous transform.
        tol: Tolerance for the rotation block and the last row.

    Returns:
        True for a valid 4×4 homogeneous transform, False otherwise.
    """
    tol = check_tol(tol)
    try:
        check_transform(T, tol)
    except InvalidInput:
        return False
    return True
