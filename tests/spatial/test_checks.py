"""Tests of manip.spatial.checks: rotation and transform validation, the error hierarchy."""

from __future__ import annotations

import numpy as np
import pytest

from manip import spatial as sp
from manip.errors import (
    FrameGraphError,
    InvalidInput,
    ManipError,
    NotARotation,
    TransformEquationError,
)

# ---------------------------------------------------------------------------------------------
# Validation
# ---------------------------------------------------------------------------------------------


def test_check_rotation_accepts_and_copies() -> None:
    R = sp.rot_z(0.2)
    out = sp.check_rotation(R.tolist())
    assert out.dtype == np.float64
    np.testing.assert_array_equal(out, R)
    out[0, 0] = 5.0
    assert R[0, 0] != 5.0
    assert sp.is_rotation(R + 1e-8)  # within the default tolerance 1e-6
    assert not sp.is_rotation(R + 1e-8, tol=1e-10)


@pytest.mark.parametrize(
    ("matrix", "message"),
    [
        (np.eye(4), "3×3"),
        ([[1, 0], [0, 1]], "3×3"),
        (np.diag([1.0, 1.0, 1.1]), r"not orthonormal: max \|RᵀR − I\| = 0\.21"),
        (np.diag([1.0, 1.0, -1.0]), "reflection"),
        (np.diag([1.0, np.nan, 1.0]), "non-finite"),
        ([["a", "b", "c"]] * 3, "numeric"),
        ([[1, 0, 0], [0, 1], [0, 0, 1]], "numeric"),
    ],
)
def test_check_rotation_rejects(matrix, message: str) -> None:
    with pytest.raises(NotARotation, match=message):
        sp.check_rotation(matrix)
    assert not sp.is_rotation(matrix)


def test_error_hierarchy_and_argument_names() -> None:
    assert issubclass(NotARotation, InvalidInput)
    assert issubclass(sp.TransformEquationError, FrameGraphError)
    assert issubclass(sp.TransformEquationError, InvalidInput)
    assert sp.TransformEquationError is TransformEquationError  # re-exported from manip.errors
    with pytest.raises(InvalidInput, match="theta"):
        sp.rot_x(float("nan"))
    with pytest.raises(InvalidInput, match="theta"):
        sp.rot_z([0.1, 0.2])
    with pytest.raises(InvalidInput, match="pitch"):
        sp.rpy_to_matrix(0.0, float("inf"), 0.0)
    with pytest.raises(InvalidInput, match="p must"):
        sp.transform(np.eye(3), [1.0, 2.0])
    with pytest.raises(NotARotation, match="R is not orthonormal"):
        sp.transform(np.ones((3, 3)))
    with pytest.raises(NotARotation, match="rotation block of T"):
        sp.invert_transform(sp.translation([1, 2, 3]) + np.diag([0.0, 0.5, 0.0, 0.0]))
    with pytest.raises(InvalidInput, match="last row"):
        sp.invert_transform(np.diag([1.0, 1.0, 1.0, 2.0]))
    with pytest.raises(InvalidInput, match="Ts\\[1\\]"):
        sp.compose(np.eye(4), np.eye(3))
    with pytest.raises(InvalidInput, match="angles"):
        sp.euler_to_matrix([0.1, 0.2], "Z-Y-Z Euler")
    with pytest.raises(NotARotation):
        sp.matrix_to_euler(np.diag([1.0, 1.0, -1.0]), "Z-Y-Z Euler")
    with pytest.raises(InvalidInput, match="tol"):
        sp.check_rotation(np.eye(3), tol=-1.0)
    assert sp.is_transform(sp.translation([1, 2, 3]))
    assert not sp.is_transform(np.zeros((4, 4)))
    assert issubclass(InvalidInput, ManipError)
