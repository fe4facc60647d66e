"""The elementary equations of the closed forms, vectorised: ``a cos θ + b sin θ = c`` on arrays,
Newton polishing of many roots at once, polynomial roots of many polynomials at once (companion
eigenvalues, as :func:`numpy.roots`) and the merging of roots that coincide.

Missing roots are NaN: a branch slot that does not exist stays NaN through every later step."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from manip.ik.analytic.elementary import TANGENT_TOL
from manip.spatial import FloatArray

__all__ = [
    "ACCEPT_RESIDUAL",
    "REAL_ROOT_TOL",
    "MERGE_TOL",
    "POLISH_STEPS",
    "SAMPLE_ANGLES",
    "solve_trig_batch",
    "polish_batch",
    "polynomial_roots_batch",
    "real_parts",
    "merge_sorted",
]

#: A polished root is kept when ``|F| ≤ ACCEPT_RESIDUAL · scale`` (scale: the largest
#: coefficient of the equation).
ACCEPT_RESIDUAL = 1e-8
#: A polynomial root counts as real when ``|Im u| ≤ REAL_ROOT_TOL (1 + |u|)``.
REAL_ROOT_TOL = 1e-6
#: Roots closer than this [rad] / [m] are one root.
MERGE_TOL = 1e-12
#: Newton steps of :func:`polish_batch` at most.
POLISH_STEPS = 30
#: The angles [rad] where a trigonometric residual of degree 2 is sampled (its coefficients by
#: an exact eight-point discrete Fourier transform).
SAMPLE_ANGLES = 2.0 * math.pi * np.arange(8) / 8.0


def solve_trig_batch(a: FloatArray, b: FloatArray, c: FloatArray) -> FloatArray:
    """:func:`~manip.ik.analytic.elementary.solve_trig` elementwise: shape ``a.shape + (2,)``.

    Slot 0 holds ``Atan2(b, a) + Atan2(√(a² + b² − c²), c)`` (or the double root), slot 1
    ``Atan2(b, a) − Atan2(…)``; NaN where there is no such root (and where an input is NaN).
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        rho = np.hypot(a, b)
        ratio = c / rho
        none = ~(rho > 0.0) | ~(np.abs(ratio) <= 1.0 + TANGENT_TOL)
        base = np.arctan2(b, a)
        half = np.arctan2(np.sqrt(np.maximum(0.0, rho * rho - c * c)), c)
        single = (np.abs(ratio) >= 1.0) | (half <= 1e-15) | (math.pi - half <= 1e-15)
        first = np.where(single, base + np.where(c > 0, 0.0, math.pi), base + half)
        second = np.where(single, np.nan, base - half)
    out = np.stack([first, second], axis=-1)
    out[none] = np.nan
    return out


def polish_batch(
    x: FloatArray,
    F: Callable[[FloatArray], FloatArray],
    dF: Callable[[FloatArray], FloatArray],
    accept: FloatArray,
) -> FloatArray:
    """Newton's method on the exact equation from every root at once (NaN: no root).

    A step is taken only where it lowers ``|F|``; a root stops when its step is below
    ``1e-16 (1 + |x|)`` or after :data:`POLISH_STEPS` steps. Roots left with ``|F| > accept``
    (broadcast against ``x``) become NaN.
    """
    x = np.array(x, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        fx = F(x)
        active = np.isfinite(x)
        for _ in range(POLISH_STEPS):
            if not active.any():
                break
            d = dF(x)
            step = fx / d
            x_new = x - step
            f_new = F(x_new)
            better = active & (d != 0.0) & np.isfinite(d) & (np.abs(f_new) < np.abs(fx))
            x = np.where(better, x_new, x)
            fx = np.where(better, f_new, fx)
            active = better & ~(np.abs(step) <= 1e-16 * (1.0 + np.abs(x)))
        return np.where(np.abs(fx) <= accept, x, np.nan)


def polynomial_roots_batch(coeffs: FloatArray) -> np.ndarray:
    """The complex roots of each row of ``coeffs`` (highest power first, leading coefficient
    ≠ 0): eigenvalues of the companion matrices, as :func:`numpy.roots` computes them.

    Args:
        coeffs: Shape ``(M, d + 1)``, ``d ≥ 1``.

    Returns:
        Shape ``(M, d)``, complex; NaN for a row whose coefficients overflowed.
    """
    M, d = coeffs.shape[0], coeffs.shape[1] - 1
    with np.errstate(all="ignore"):
        if d == 1:
            return (-coeffs[:, 1] / coeffs[:, 0])[:, None].astype(complex)
        companion = np.zeros((M, d, d))
        companion[:, 0, :] = -coeffs[:, 1:] / coeffs[:, :1]
    companion[:, np.arange(1, d), np.arange(d - 1)] = 1.0
    roots = np.full((M, d), np.nan, dtype=complex)
    finite = np.all(np.isfinite(companion[:, 0, :]), axis=1)  # overflowed: no roots
    if finite.any():
        roots[finite] = np.linalg.eigvals(companion[finite])
    return roots


def real_parts(u: np.ndarray) -> FloatArray:
    """The real parts of the roots that count as real (:data:`REAL_ROOT_TOL`), NaN elsewhere."""
    real = np.abs(u.imag) <= REAL_ROOT_TOL * (1.0 + np.abs(u))
    return np.where(real, u.real, np.nan)


def merge_sorted(x: FloatArray) -> FloatArray:
    """Roots of each row sorted ascending, one of each group closer than :data:`MERGE_TOL` kept
    (the first), NaN at the end."""
    x = np.sort(x, axis=-1)
    last = x[..., 0].copy()
    for j in range(1, x.shape[-1]):
        dup = np.abs(x[..., j] - last) <= MERGE_TOL
        x[..., j] = np.where(dup, np.nan, x[..., j])
        last = np.where(np.isnan(x[..., j]), last, x[..., j])
    return np.sort(x, axis=-1)
