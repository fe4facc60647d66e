"""The peaks of the limits between grid points: each limit's largest usage per interval.

For a solution ``x`` every limit's value in interval ``i`` is the polynomial
``v(θ) = α(θ) u_i + β(θ) x(θ) + γ(θ)`` of degree ``SUBDIVISIONS + 1``
(:func:`value_polynomials`, from :class:`~.dense.DenseRows`). :func:`numpy_peaks` finds its
largest ``|v| / λ`` from ``SEARCH + 1`` samples and Newton steps in every sample spacing that
holds a peak; the compiled twin in :mod:`.c_source` does the same in the same order of
operations.

Limitation: a peak narrower than an eighth of an interval (a path breakpoint inside a grid
interval given as ``s`` values) is found only where a sample sees it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from manip.spatial import FloatArray
from manip.trajectory.timing.dense import DenseRows, horner

__all__ = ["SEARCH", "NEWTON", "CANDIDATE", "Peaks", "value_polynomials", "numpy_peaks"]

#: Samples of each limit's polynomial per interval in the peak search (θ = j / 8).
SEARCH = 8

#: Newton steps in a sample spacing that holds a peak.
NEWTON = 4

#: Peaks within this of their limit (usage > 1 − CANDIDATE) are checked (:mod:`.check`);
#: the search reports a bound below it for the others.
CANDIDATE = 1e-3


@dataclass(frozen=True)
class Peaks:
    """Per grid interval and limit, the largest usage ``|v| / λ`` and where.

    Attributes:
        usage: Shape (N, K).
        theta: Where in the interval, shape (N, K).
    """

    usage: FloatArray
    theta: FloatArray


def value_polynomials(dense: DenseRows, xs: FloatArray) -> FloatArray:
    """Each limit's value ``v(θ) = α u + β x(θ) + γ`` in every interval for a solution, as
    coefficients (lowest power first), shape (N, K, SUBDIVISIONS + 2)."""
    delta = np.diff(dense.s)
    x0 = xs[:-1, None, None]
    dx = (xs[1:] - xs[:-1])[:, None, None]
    u = dx / (2.0 * delta[:, None, None])
    n, k, p = dense.alpha.shape
    out = np.zeros((n, k, p + 1))
    out[:, :, :p] = u * dense.alpha + x0 * dense.beta + dense.gamma
    out[:, :, 1:] += dx * dense.beta
    return out


def numpy_peaks(dense: DenseRows, xs: FloatArray) -> Peaks:
    """Each interval's peak usage per limit.

    ``g(θ) = |v(θ)|`` (``v(θ)`` in the :attr:`~.dense.DenseRows.upper` columns) is sampled at
    ``θ = j / SEARCH``. Every sample spacing where ``g`` rises at its start and falls at its
    end (same sign of ``v`` at both) holds a peak: from where the two tangents meet, up to
    ``NEWTON`` Newton steps on ``±v`` inside the spacing (while ``±v`` is concave). The largest
    value seen, sample or step, is the peak. Where the sum of the coefficients' magnitudes (a
    bound on ``|v|`` over ``[0, 1]``) is below ``1 − CANDIDATE`` of the limit, that bound is
    the usage (at ``θ = 0``).

    Args:
        dense: The rows.
        xs: ``x = ṡ²`` at the grid points, shape (N + 1,).

    Returns:
        The :class:`Peaks`.
    """
    c = value_polynomials(dense, xs)
    n, k, m = c.shape
    lam = dense.lam
    bound = np.zeros((n, k))
    for j in range(m):
        bound = bound + np.abs(c[..., j])
    usage = bound / lam
    theta = np.zeros((n, k))
    ci, ck = np.nonzero(bound >= (1.0 - CANDIDATE) * lam)
    if not ci.size:
        return Peaks(usage, theta)
    cc = c[ci, ck]  # (M, m)
    upper = dense.upper[ck][:, None]
    d1 = cc[:, 1:] * np.arange(1, m)
    d2 = d1[:, 1:] * np.arange(1, m - 1)
    grid = np.arange(SEARCH + 1) / SEARCH
    h = 1.0 / SEARCH
    f = horner(cc[:, None, :], grid)  # (M, S + 1)
    sign = np.where(upper | (f >= 0), 1.0, -1.0)
    g = sign * f
    slope = sign * horner(d1[:, None, :], grid)
    top = np.argmax(g, axis=1)
    take = np.arange(ci.size)
    best, best_theta = g[take, top], grid[top]
    # the spacings that hold a peak, and Newton steps from where their end tangents meet
    rise, fall = slope[:, :-1], slope[:, 1:]
    bump = (rise > 0) & (fall < 0) & (sign[:, :-1] == sign[:, 1:])
    with np.errstate(divide="ignore", invalid="ignore"):
        tau = np.clip((g[:, 1:] - g[:, :-1] - fall * h) / (rise - fall), 0.0, h)
    lo, hi = grid[:-1], grid[1:]
    t = np.where(bump, lo + tau, lo)
    s = sign[:, :-1, None]
    sc, s1, s2 = cc[:, None, :] * s, d1[:, None, :] * s, d2[:, None, :] * s
    sub = np.where(bump, horner(sc, t), -np.inf)
    sub_theta = t.copy()
    going = bump.copy()
    with np.errstate(divide="ignore", invalid="ignore"):
        for _ in range(NEWTON):
            g1, g2 = horner(s1, t), horner(s2, t)
            going &= g2 < 0
            t = np.where(going, np.clip(t - g1 / g2, lo, hi), t)
            value = horner(sc, t)
            better = going & (value > sub)
            sub = np.where(better, value, sub)
            sub_theta = np.where(better, t, sub_theta)
    # the largest, the best sample first and then the spacings in order (first of equals)
    every = np.concatenate([best[:, None], sub], axis=1)
    where = np.concatenate([best_theta[:, None], sub_theta], axis=1)
    pick = np.argmax(every, axis=1)
    usage[ci, ck] = every[take, pick] / lam[ck]
    theta[ci, ck] = where[take, pick]
    return Peaks(usage, theta)
