"""The check of a solution between grid points against the path itself.

:mod:`.peaks` finds every limit's peak in every interval on the polynomials of
:class:`~.dense.DenseRows`, which are the path's own rows for the acceleration and velocity
limits of a cubic path on its grid (:attr:`~.dense.DenseRows.exact`) and within ``O(h⁵)`` of
them otherwise (torques). :func:`verify` takes the exact columns' peaks as they are and looks
for the others' with the path's rows (:func:`~.dense.point_rows`), and returns the largest
need (:class:`Check`): what a uniform slow-down has to close, and where the path's own peaks
still break a limit (:func:`~.tighten.refine` cuts there).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from manip.spatial import FloatArray
from manip.trajectory.timing.dense import FINE, DenseRows, magnitude, need, point_rows, rows_at
from manip.trajectory.timing.peaks import CANDIDATE, Peaks

__all__ = ["Check", "verify"]


@dataclass(frozen=True)
class Check:
    """A solution checked between the grid points with the path itself.

    Attributes:
        worst: The largest need (≤ 1: every limit met at the points checked; ``inf`` where a
            torque limit below gravity's is broken).
        where: Path parameter of the worst peak.
        label: Its limit.
        evaluated: Number of points where the path was evaluated.
        stage: Per peak found above ``1 + tol`` of its limit: its grid interval, shape (m,).
        column: Its limit.
        theta: Where in the interval.
        rows: The path's rows ``(α, β, γ)`` there.
        usage: Its usage ``|v| / λ``.
    """

    worst: float
    where: float
    label: str
    evaluated: int
    stage: np.ndarray = field(default_factory=lambda: np.empty(0, dtype=int))
    column: np.ndarray = field(default_factory=lambda: np.empty(0, dtype=int))
    theta: FloatArray = field(default_factory=lambda: np.empty(0))
    rows: tuple[FloatArray, FloatArray, FloatArray] = field(
        default_factory=lambda: (np.empty(0), np.empty(0), np.empty(0))
    )
    usage: FloatArray = field(default_factory=lambda: np.empty(0))


def verify(dense: DenseRows, xs: FloatArray, found: Peaks, tol: float) -> Check:
    """The largest need of a solution between the grid points, from the path itself.

    In the columns whose polynomials are not the path's rows themselves
    (:attr:`DenseRows.exact`: the torques, and any column of a path that is not a cubic spline
    on its grid) the path's rows are known at ``θ = j / FINE`` (:attr:`DenseRows.fine`).
    Around every peak within :data:`CANDIDATE` of its limit, by the polynomials or by those
    rows, the path's rows are evaluated at three points a sixteenth of the interval apart,
    centred on the polynomials' peak, at the vertex of the parabola through their values, and
    at the vertex of the parabola through the best of the rows at ``j / FINE`` and its
    neighbours: the largest of all is the peak of the path's own rows (to second order in the
    vertex's error). The exact columns are checked on their polynomials. Elsewhere the usage
    is below ``1 − CANDIDATE`` and so the need below 1.

    Args:
        dense: The rows.
        xs: ``x = ṡ²`` at the grid points, shape (N + 1,).
        found: The solution's peaks (from the polynomials).
        tol: Peaks above ``1 + tol`` of their limit are returned (for exact cuts).

    Returns:
        The :class:`Check`.
    """
    s, lam = dense.s, dense.lam
    n, k = found.usage.shape
    if n * k == 0:
        return Check(0.0, 0.0, "none", 0)
    near = found.usage > 1.0 - CANDIDATE
    modelled = dense.exact if dense.exact.size == k else np.zeros(k, dtype=bool)
    model = _model_check(dense, xs, found, tol, near & modelled[None, :])
    fine = dense.fine
    tf = np.arange(FINE + 1) / FINE
    if fine is not None:
        # the path's own rows at θ = j / FINE, for the columns that are not exact
        u_all = np.diff(xs) / (2.0 * np.diff(s))
        x_all = xs[:-1, None] + np.diff(xs)[:, None] * tf
        v_all = fine[0] * u_all[:, None, None] + fine[1] * x_all[:, :, None] + fine[2]
        sized = magnitude(v_all, dense.upper[None, None, :]).max(axis=1) / lam
        near = near | (sized > 1.0 - CANDIDATE)
    ci, ck = np.nonzero(near & ~modelled[None, :])
    if not ci.size:
        if model is not None:
            return model
        wi, wk = divmod(int(np.argmax(found.usage)), k)
        return Check(float(found.usage[wi, wk]), float(s[wi]), dense.labels[wk], 0)
    delta = np.diff(s)[ci]
    x0, dx = xs[ci], xs[ci + 1] - xs[ci]
    u = dx / (2.0 * delta)
    upper = dense.upper[ck]
    take = np.arange(ci.size)

    def evaluate(th: FloatArray) -> tuple[FloatArray, tuple[FloatArray, ...]]:
        rows = point_rows(dense, (s[ci][:, None] + delta[:, None] * th).ravel())
        al, be, ga = (v.reshape(ci.size, -1, k)[take, :, ck] for v in rows)
        return al * u[:, None] + be * (x0[:, None] + dx[:, None] * th) + ga, (al, be, ga)

    def vertex(values: FloatArray, centre: FloatArray, h: float) -> FloatArray:
        """Where the parabola through values at centre − h, centre, centre + h peaks."""
        f0, f1, f2 = (np.where(upper | (values[:, 1] >= 0), 1.0, -1.0)[:, None] * values).T
        curve = f0 - 2.0 * f1 + f2
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(curve < 0, np.clip(0.5 * (f0 - f2) / curve, -1.0, 1.0), 0.0)
        return centre + h * np.nan_to_num(step)

    # around the polynomials' peak, and around the best of the path's rows at j / FINE
    h = 1.0 / 16.0
    centre = np.clip(found.theta[ci, ck], h, 1.0 - h)
    known: list[FloatArray] = []
    if fine is not None:
        rows_f = tuple(v[ci, :, ck] for v in fine)  # (m, FINE + 1)
        v_f = rows_f[0] * u[:, None] + rows_f[1] * (x0[:, None] + dx[:, None] * tf) + rows_f[2]
        mid = np.clip(np.argmax(magnitude(v_f, upper[:, None]), axis=1), 1, FINE - 1)
        around = np.stack([v_f[take, mid - 1], v_f[take, mid], v_f[take, mid + 1]], axis=1)
        second = vertex(around, tf[mid], 1.0 / FINE)
        known = [v_f, np.broadcast_to(tf, v_f.shape), *rows_f]
    else:
        second = centre
    points = np.stack([centre - h, centre, centre + h, second], axis=1)  # (m, 4)
    v4, r4 = evaluate(points)
    top = vertex(v4[:, :3], centre, h)[:, None]
    v1, r1 = evaluate(top)
    values = np.concatenate([v4, v1, *known[:1]], axis=1)
    thetas = np.concatenate([points, top, *known[1:2]], axis=1)
    rows = tuple(
        np.concatenate([a, b, *known[2 + j : 3 + j]], axis=1)
        for j, (a, b) in enumerate(zip(r4, r1))
    )
    best = np.argmax(magnitude(values, upper[:, None]), axis=1)
    th = thetas[take, best]
    al, be, ga = (r[take, best] for r in rows)
    usage = magnitude(values[take, best], upper) / lam[ck]
    up, down = need(values[take, best] - ga, ga, lam[ck])
    value = np.maximum(up, down)
    w = int(np.argmax(value))
    over = usage > 1.0 + tol
    probed = Check(
        worst=float(value[w]),
        where=float(s[ci[w]] + delta[w] * th[w]),
        label=dense.labels[int(ck[w])],
        evaluated=5 * int(ci.size),
        stage=ci[over],
        column=ck[over],
        theta=th[over],
        rows=(al[over], be[over], ga[over]),
        usage=usage[over],
    )
    return probed if model is None else _merge(model, probed)


def _model_check(
    dense: DenseRows, xs: FloatArray, found: Peaks, tol: float, where: np.ndarray
) -> Check | None:
    """The check of the peaks marked in ``where`` from the polynomials (exact there)."""
    ci, ck = np.nonzero(where)
    if not ci.size:
        return None
    s, lam = dense.s, dense.lam
    delta = np.diff(s)[ci]
    x0, dx = xs[ci], xs[ci + 1] - xs[ci]
    th = found.theta[ci, ck]
    al, be, ga = rows_at(dense, ci, ck, th)
    v = al * (dx / (2.0 * delta)) + be * (x0 + dx * th) + ga
    up, down = need(v - ga, ga, lam[ck])
    value = np.maximum(up, down)
    usage = magnitude(v, dense.upper[ck]) / lam[ck]
    w = int(np.argmax(value))
    over = usage > 1.0 + tol
    return Check(
        worst=float(value[w]),
        where=float(s[ci[w]] + delta[w] * th[w]),
        label=dense.labels[int(ck[w])],
        evaluated=0,
        stage=ci[over],
        column=ck[over],
        theta=th[over],
        rows=(al[over], be[over], ga[over]),
        usage=usage[over],
    )


def _merge(a: Check, b: Check) -> Check:
    """Both checks' peaks, the worst of the two."""
    worst = a if a.worst >= b.worst else b
    return Check(
        worst=worst.worst,
        where=worst.where,
        label=worst.label,
        evaluated=a.evaluated + b.evaluated,
        stage=np.concatenate([a.stage, b.stage]),
        column=np.concatenate([a.column, b.column]),
        theta=np.concatenate([a.theta, b.theta]),
        rows=(
            np.concatenate([a.rows[0], b.rows[0]]),
            np.concatenate([a.rows[1], b.rows[1]]),
            np.concatenate([a.rows[2], b.rows[2]]),
        ),
        usage=np.concatenate([a.usage, b.usage]),
    )
