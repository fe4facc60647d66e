"""Rotation vectors of batches of rotations, exact from 0 to π: the numpy reference of the log3
that the compiled IK kernel runs."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from manip.spatial import FloatArray

__all__ = ["LOG3_SYMMETRIC_BELOW", "log3_batch"]

#: ``cos θ`` of the residual rotation below which :func:`log3_batch` takes the axis from the
#: symmetric part of ``R`` instead of the antisymmetric one (which vanishes at θ = π).
LOG3_SYMMETRIC_BELOW = -0.5


def log3_batch(R: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Rotation vectors (matrix logarithms) of N rotations, robust at 0 and at π.

    ``θ = atan2(‖v‖/2, (tr R − 1)/2)`` with ``v = (R₂₁ − R₁₂, R₀₂ − R₂₀, R₁₀ − R₀₁)`` (the
    cosine clamped to [−1, 1]); the vector is ``θ/(2 sin θ) · v`` (``v/2`` at θ = 0) while
    ``cos θ ≥`` :data:`LOG3_SYMMETRIC_BELOW`, else ``θ a`` with the unit axis ``a`` from the
    symmetric part (``R + Rᵀ = 2 cos θ I + 2 (1 − cos θ) a aᵀ``, largest diagonal entry first),
    its sign taken from ``v``. Unlike ``acos`` of the trace, ``atan2`` keeps full relative
    precision for tiny angles. The compiled kernel runs the same formulas.

    Args:
        R: Rotation matrices, shape ``(N, 3, 3)``.

    Returns:
        ``(w, θ)``: rotation vectors ``(N, 3)`` [rad] and angles ``(N,)`` [rad] in [0, π].
    """
    R = np.asarray(R, dtype=np.float64)
    vx = R[:, 2, 1] - R[:, 1, 2]
    vy = R[:, 0, 2] - R[:, 2, 0]
    vz = R[:, 1, 0] - R[:, 0, 1]
    c = np.clip(0.5 * (R[:, 0, 0] + R[:, 1, 1] + R[:, 2, 2] - 1.0), -1.0, 1.0)
    s = 0.5 * np.sqrt(vx * vx + vy * vy + vz * vz)
    theta = np.arctan2(s, c)
    w = np.empty((R.shape[0], 3))
    with np.errstate(invalid="ignore", divide="ignore"):
        k = np.where(s > 0.0, 0.5 * theta / s, 0.5)
    w[:, 0], w[:, 1], w[:, 2] = k * vx, k * vy, k * vz
    near_pi = ~(c > LOG3_SYMMETRIC_BELOW)
    if np.any(near_pi):
        Rp, cp, tp = R[near_pi], c[near_pi], theta[near_pi]
        v = np.stack([vx[near_pi], vy[near_pi], vz[near_pi]], axis=1)
        diag = np.stack([Rp[:, 0, 0], Rp[:, 1, 1], Rp[:, 2, 2]], axis=1)
        kk = np.where(diag[:, 1] > diag[:, 0], 1, 0)  # the C code's tie rules
        kk = np.where(diag[:, 2] > diag[np.arange(kk.size), kk], 2, kk)
        rows = np.arange(kk.size)
        d = 1.0 - cp
        a = np.empty((kk.size, 3))
        ak = np.sqrt(np.maximum((diag[rows, kk] - cp) / d, 0.0))
        a[rows, kk] = ak
        for shift in (1, 2):
            i = (kk + shift) % 3
            a[rows, i] = (Rp[rows, kk, i] + Rp[rows, i, kk]) / (2.0 * d * ak)
        dot = np.sum(a * v, axis=1)
        norm = np.sqrt(np.sum(a * a, axis=1))
        w[near_pi] = (np.where(dot < 0.0, -tp, tp) / norm)[:, None] * a
    return w, theta
