"""Clamped B-spline algebra for :func:`optimize_spline`, numeric and symbolic alike.

The spline ``C(u)``, ``u ∈ [0, 1]``, of degree ``p`` has breakpoints ``β_0 = 0 < … < β_S = 1``
(every waypoint on one, each waypoint interval cut into ``segments`` equal pieces) and the
clamped knot vector ``τ`` (``β_0`` and ``β_S`` repeated ``p + 1`` times). The derivative of a
B-spline is a B-spline of degree ``p − 1`` whose control points are
``p (c_{i+1} − c_i) / (τ_{i+p+1} − τ_{i+1})``.

The functions run on numpy arrays (numbers) and on CasADi ``SX`` columns (symbolic knots, for
free waypoint times) alike: vectors over evaluation points, so an expression costs a few calls
whatever its size.
"""

from __future__ import annotations

import math
from typing import Any

import casadi as ca
import numpy as np
from scipy.interpolate import BSpline

from manip.spatial import FloatArray
from manip.trajectory.base import PiecewisePolynomial

__all__ = [
    "basis",
    "breakpoints",
    "derivatives",
    "difference_matrices",
    "gauss",
    "knot_vector",
    "to_ppoly",
    "values",
    "waypoint_rows",
]


def _take(v: Any, idx: np.ndarray) -> Any:
    return v[idx.tolist()] if isinstance(v, ca.SX) else v[idx]


def _times_rows(scale: Any, M: Any) -> Any:
    """Each row of the matrix M times the matching entry of the column ``scale``."""
    if isinstance(M, ca.SX) or isinstance(scale, ca.SX):
        return ca.repmat(scale, 1, M.shape[1]) * M
    return np.asarray(scale)[:, None] * M


def basis(tk: Any, p: int, spans: np.ndarray, u: Any, at_knot: bool = False) -> list[Any]:
    """Nonzero basis functions ``N_{span−p..span, p}(u)`` at points ``u`` with
    ``tk[span] ≤ u < tk[span + 1]`` (Piegl & Tiller A2.2, vectorised over the points): a list
    of p + 1 vectors. The denominators are differences of knots around a nonempty span (never
    zero). ``at_knot``: ``u = tk[span]`` exactly (its first left difference is exactly 0)."""
    N: list[Any] = [u * 0.0 + 1.0] + [0.0] * p
    left: list[Any] = [0.0] * (p + 1)
    right: list[Any] = [0.0] * (p + 1)
    for j in range(1, p + 1):
        left[j] = 0.0 if (at_knot and j == 1) else u - _take(tk, spans + 1 - j)
        right[j] = _take(tk, spans + j) - u
        saved: Any = 0.0
        for r in range(j):
            temp = N[r] / (right[r + 1] + left[j - r])
            N[r] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        N[j] = saved
    return N


def _derivative_scales(tk: Any, p: int, n: int, level: int) -> Any:
    """Scales ``(p − d) / (τ_{i+p+1} − τ_{i+d+1})`` from the level-d control points to the
    level-(d+1) ones (``d = level``), i = 0 … n − d − 2."""
    i = np.arange(n - level - 1)
    return (p - level) / (_take(tk, i + p + 1) - _take(tk, i + level + 1))


def derivatives(tk: Any, C: Any, p: int, levels: int) -> list[Any]:
    """Control points of the spline and of its first ``levels`` derivatives (in u)."""
    out = [C]
    n = C.shape[0]
    for d in range(levels):
        P = out[-1]
        out.append(_times_rows(_derivative_scales(tk, p, n, d), P[1:, :] - P[:-1, :]))
    return out


def values(tk: Any, P: Any, p: int, level: int, beta: Any, S: int, xi: float) -> Any:
    """Level-``level`` derivative (control points ``P``) at ``β_m + ξ (β_{m+1} − β_m)`` of every
    piece m, shape (S, dof)."""
    deg = p - level
    spans = p + np.arange(S)  # in tk; the level-d knots are tk[d:-d]
    b0 = beta[0:S]
    u = b0 + (beta[1 : S + 1] - b0) * xi
    N = basis(tk, deg, spans, u) if level == 0 else _basis_shifted(tk, deg, level, spans, u)
    total: Any = 0.0
    for r in range(deg + 1):
        total = total + _times_rows(N[r], P[r : r + S, :])
    return total


def _basis_shifted(tk: Any, deg: int, level: int, spans: np.ndarray, u: Any) -> list[Any]:
    """Basis of degree ``deg`` on the knots ``tk[level:-level]`` at spans given in ``tk``."""
    return basis(_take(tk, np.arange(level, _len(tk) - level)), deg, spans - level, u)


def _len(v: Any) -> int:
    return int(v.shape[0])


def breakpoints(fractions: Any, segments: int) -> Any:
    """Breakpoints: each waypoint interval [u_k, u_{k+1}] cut into ``segments`` equal pieces."""
    a, b = fractions[:-1], fractions[1:]
    if isinstance(fractions, ca.SX):
        pieces = ca.horzcat(*[a + (b - a) * (r / segments) for r in range(segments)])
        return ca.vertcat(ca.vec(pieces.T), fractions[-1])
    pieces = np.stack([a + (b - a) * (r / segments) for r in range(segments)], axis=1)
    return np.concatenate([pieces.reshape(-1), fractions[-1:]])


def knot_vector(beta: Any, p: int) -> Any:
    """The clamped knot vector of degree ``p`` on the breakpoints ``beta``."""
    if isinstance(beta, ca.SX):
        return ca.vertcat(ca.repmat(beta[0], p, 1), beta, ca.repmat(beta[-1], p, 1))
    return np.concatenate([np.repeat(beta[:1], p), beta, np.repeat(beta[-1:], p)])


def waypoint_rows(tk: Any, p: int, M: int, segments: int, n: int) -> Any:
    """The (M − 2) × n matrix of the spline's values at the interior waypoints."""
    spans = p + segments * np.arange(1, M - 1)
    N = basis(tk, p, spans, _take(tk, spans), at_knot=True)
    symbolic = isinstance(tk, ca.SX)
    B = ca.SX(M - 2, n) if symbolic else np.zeros((M - 2, n))
    for k in range(M - 2):
        for r in range(p + 1):
            B[k, spans[k] - p + r] = N[r][k]
    return B


def difference_matrices(tk: FloatArray, p: int, n: int) -> list[FloatArray]:
    """Numeric operators from control points to those of the 1st, 2nd, 3rd derivative."""
    out = []
    D = np.eye(n)
    for d in range(3):
        m = n - d
        step = np.zeros((m - 1, m))
        idx = np.arange(m - 1)
        step[idx, idx] = -1.0
        step[idx, idx + 1] = 1.0
        D = _derivative_scales(tk, p, n, d)[:, None] * step @ D
        out.append(D)
    return out


def gauss(n: int) -> tuple[FloatArray, FloatArray]:
    """Gauss–Legendre nodes and weights on [0, 1]."""
    x, w = np.polynomial.legendre.leggauss(n)
    return (x + 1.0) / 2.0, w / 2.0


def to_ppoly(knots: FloatArray, C: FloatArray, p: int) -> PiecewisePolynomial:
    """The B-spline (time knots) as a piecewise polynomial, one piece per knot interval."""
    spline = BSpline(knots, C, p, extrapolate=False)
    x = np.unique(knots[p:-p])
    coefficients = np.empty((p + 1, x.size - 1, C.shape[1]))
    left = x[:-1]
    for m in range(p + 1):
        order = p - m
        d = spline if order == 0 else spline.derivative(order)
        coefficients[m] = d(left) / math.factorial(order)
    return PiecewisePolynomial(x - x[0], coefficients, method="optimal spline")
