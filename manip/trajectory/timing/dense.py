"""The limits between grid points, as polynomial rows the passes can take as cuts.

A grid solution meets its limits at the grid points only; between them ``q̈ = q' s̈ + q'' ṡ²``
bulges (by ``O(Δ²)``: up to a few % at 100 intervals). Inside interval ``i`` the path
acceleration ``u_i`` is constant and ``x = ṡ²`` is linear in ``s``: at ``s = s_i + θ Δ_i``,
``x(θ) = (1 − θ) x_i + θ x_{i+1}``. So a limit at a point inside the interval,
``|α u + β x + γ| ≤ λ`` with the path's coefficients there, is a slab in the stage's
``(x_i, x_{i+1})`` plane, like the grid rows of :func:`~.passes.stage_slabs`: a *cut* the
passes can take (:mod:`.tighten`). Velocity limits are such rows too (``α = 0``,
``β = q'²``, ``γ = −v²/2``, ``λ = v²/2``: ``0 ≤ q'² x ≤ v²``, whose lower side always
holds); torque rows come from :func:`~.torque.path_dynamics`.

:func:`interval_rows` evaluates every row at ``SUBDIVISIONS + 1`` evenly spaced points of
every interval (the ends are the grid rows) and keeps, per interval and limit, the
polynomial in ``θ`` through them: exact for the acceleration and velocity rows of a cubic
path (``q'`` quadratic, ``q''`` linear, ``q'²`` quartic), within ``O(h⁵)`` for torques. A
limit's value ``v(θ) = α u + β x(θ) + γ`` is then a polynomial of degree 5 in ``θ`` for any
solution: :mod:`.peaks` finds its largest ``|v| / λ`` (the *usage*) in every interval, and
:mod:`.check` checks the peaks against the path itself. The measure of a broken limit is its
*need* (:func:`need`) ``k²``: the smallest squared uniform slow-down that meets it at that
point (``|q̈|/ā`` for an acceleration, ``(|q̇|/v̄)²`` for a velocity; for a torque
``τ = d + γ``, with ``d`` scaling as ``1/k²``, ``d / (λ − γ)`` or ``−d / (λ + γ)``).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

import numpy as np

from manip.spatial import FloatArray
from manip.trajectory.base import Limits, PiecewisePolynomial, Trajectory
from manip.trajectory.timing.constraints import LimitRows, VelocityBounds
from manip.trajectory.timing.grid import PathSamples
from manip.trajectory.timing.torque import path_dynamics

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = [
    "SUBDIVISIONS",
    "FINE",
    "DenseRows",
    "interval_rows",
    "point_rows",
    "need",
    "magnitude",
    "horner",
    "rows_at",
]

#: Sub-intervals of every grid interval through whose ends the polynomials go (θ = k / 4).
SUBDIVISIONS = 4

#: Sub-intervals where the path's rows are evaluated too when some column is not exact.
FINE = 8


@dataclass(frozen=True)
class DenseRows:
    """Every limit inside every grid interval, as polynomials in ``θ``.

    Rows ``|α u + β x + γ| ≤ λ`` in ``u = s̈`` and ``x = ṡ²`` (:class:`LimitRows`' columns,
    acceleration then torque, then one per velocity-limited joint).

    Attributes:
        path: The path ``q(s)``.
        s: The grid, shape (N + 1,).
        alpha: Coefficients of ``α(θ)``, lowest power first, shape (N, K, SUBDIVISIONS + 1).
        beta: The same for ``β``.
        gamma: The same for ``γ``.
        lam: The limits, shape (K,).
        labels: One per column.
        acceleration: Joints of the acceleration columns.
        torque: Joints of the torque columns (empty without torque limits).
        velocity: Joints of the velocity columns.
        v_limit: Their velocity limits.
        robot: The robot (for the torques), or ``None``.
        payload: Payload for the torques.
        exact: Per column, whether its polynomials are the path's rows themselves (the
            acceleration and velocity columns of a piecewise polynomial path of degree ≤ 3
            with no breakpoint inside a grid interval); :func:`verify` evaluates the path only
            for the others.
        fine: When some column is not exact, the path's rows ``(α, β, γ)`` at
            ``θ = j / FINE``, ``j = 0 … FINE``, shape (N, FINE + 1, K) each (the samples of the
            polynomials among them): :mod:`.check` looks for those columns' peaks there.
        upper: Per column, whether only its upper side can be broken (the velocity rows:
            ``q'² x ≥ 0`` always holds); their usage is ``v / λ``, not ``|v| / λ``, and their
            ``β`` is clipped at 0 (its polynomial can dip below where ``q' = 0``).
    """

    path: Trajectory
    s: FloatArray
    alpha: FloatArray
    beta: FloatArray
    gamma: FloatArray
    lam: FloatArray
    labels: list[str]
    acceleration: np.ndarray
    torque: np.ndarray
    velocity: np.ndarray
    v_limit: FloatArray
    robot: Any = None
    payload: Any = None
    exact: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    upper: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    fine: tuple[FloatArray, FloatArray, FloatArray] | None = None


def interval_rows(
    path: Trajectory,
    samples: PathSamples,
    rows: LimitRows,
    velocity: VelocityBounds,
    limits: Limits,
    *,
    robot: Robot | None,
    payload: Any,
    torque: bool,
) -> DenseRows:
    """The limits inside every interval: rows at ``SUBDIVISIONS + 1`` points (the ends are
    the grid rows) and the polynomials in ``θ`` through them.

    Args:
        path: The path.
        samples: The path on the grid.
        rows: The grid rows (acceleration, then torque columns).
        velocity: The velocity bounds (which joints have a velocity limit).
        limits: The joint limits.
        robot: The robot (torques), or ``None``.
        payload: Payload for the torques.
        torque: Whether ``rows`` has torque columns.

    Returns:
        The :class:`DenseRows`.
    """
    s = samples.s
    n = s.size - 1
    delta = np.diff(s)
    theta = np.arange(SUBDIVISIONS + 1) / SUBDIVISIONS
    ajoints = np.flatnonzero(np.isfinite(limits.acceleration))
    tjoints = np.flatnonzero(np.isfinite(limits.effort)) if torque else np.empty(0, dtype=int)
    vjoints = velocity.joints
    v_limit = limits.velocity[vjoints]
    none = np.empty(0)
    dense = DenseRows(
        path=path,
        s=s,
        alpha=none,
        beta=none,
        gamma=none,
        lam=np.concatenate([rows.lam, 0.5 * v_limit**2]),
        labels=list(rows.labels) + [f"velocity joint {j + 1}" for j in vjoints],
        acceleration=ajoints,
        torque=tjoints,
        velocity=vjoints,
        v_limit=v_limit,
        robot=robot,
        payload=payload,
    )
    k = dense.lam.size
    m = rows.lam.size
    exact = np.zeros(k, dtype=bool)
    if _polynomial_within(path, s):
        exact[: ajoints.size] = True
        exact[m:] = True
    # the rows at θ = j / FINE (every other one a sample of the polynomials) when some column
    # is not exact, else at the samples only
    per = FINE if not exact.all() else SUBDIVISIONS
    where = np.arange(per + 1) / per
    values = [np.empty((n, per + 1, k)) for _ in range(3)]
    inner = (s[:-1, None] + delta[:, None] * where[None, 1:-1]).ravel()
    for target, got in zip(values, point_rows(dense, inner)):
        target[:, 1:-1] = got.reshape(n, per - 1, k)
    qs_end = samples.end_values(samples.qs, samples.qs_left)
    for at, grid_rows, qs in (
        (0, (rows.alpha[:-1], rows.beta[:-1], rows.gamma[:-1]), samples.qs[:-1]),
        (-1, (rows.alpha_end, rows.beta_end, rows.gamma_end), qs_end),
    ):
        for target, got in zip(values, grid_rows):
            target[:, at, :m] = got
        values[0][:, at, m:] = 0.0
        values[1][:, at, m:] = qs[:, vjoints] ** 2
        values[2][:, at, m:] = -0.5 * v_limit**2
    step = per // SUBDIVISIONS
    at_samples = [v[:, ::step] for v in values]
    # the polynomial through the samples, lowest power first: (N, K, P)
    inverse_t = np.linalg.inv(np.vander(theta, increasing=True)).T
    alpha, beta, gamma = (np.swapaxes(v, 1, 2) @ inverse_t for v in at_samples)
    # θ = 0 is a sample: keep its value exact; the velocity rows' α = 0 and γ = −v²/2 too
    for poly, v in zip((alpha, beta, gamma), at_samples):
        poly[:, :, 0] = v[:, 0]
    alpha[:, m:] = 0.0
    gamma[:, m:, 1:] = 0.0
    samples_fine = (values[0], values[1], values[2]) if per == FINE else None
    upper = np.zeros(k, dtype=bool)
    upper[m:] = True
    return replace(
        dense, alpha=alpha, beta=beta, gamma=gamma, exact=exact, upper=upper, fine=samples_fine
    )


def _polynomial_within(path: Trajectory, s: FloatArray) -> bool:
    """Whether the path is a :class:`PiecewisePolynomial` of degree ≤ 3 with every grid
    interval inside one piece (its ``q'``, ``q''`` and ``q'²`` then have degree ≤ 4 in θ)."""
    if not isinstance(path, PiecewisePolynomial) or path.degree > 3:
        return False
    knots = path.breakpoints()[1:-1]
    pos = np.clip(np.searchsorted(s, knots), 0, s.size - 1)
    scale = max(1.0, float(s[-1]))
    return bool(np.all(np.abs(s[pos] - knots) <= 1e-12 * scale))


def point_rows(dense: DenseRows, s: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The rows ``(α, β, γ)`` of every limit at path parameters ``s``, shape (n, K) each."""
    path = dense.path
    qs = path.evaluate(s, 1)
    qss = path.evaluate(s, 2)
    alpha, beta, gamma = [], [], []
    aj, tj, vj = dense.acceleration, dense.torque, dense.velocity
    if aj.size:
        alpha.append(qs[:, aj])
        beta.append(qss[:, aj])
        gamma.append(np.zeros((s.size, aj.size)))
    if tj.size and dense.robot is not None:
        A, B, C = path_dynamics(dense.robot, path.evaluate(s, 0), qs, qss, payload=dense.payload)
        alpha.append(A[:, tj])
        beta.append(B[:, tj])
        gamma.append(C[:, tj])
    if vj.size:
        alpha.append(np.zeros((s.size, vj.size)))
        beta.append(qs[:, vj] ** 2)
        gamma.append(np.broadcast_to(-0.5 * dense.v_limit**2, (s.size, vj.size)))
    if not alpha:
        empty = np.zeros((s.size, 0))
        return empty, empty, empty
    return (
        np.concatenate(alpha, axis=1),
        np.concatenate(beta, axis=1),
        np.concatenate(gamma, axis=1),
    )


def need(d: FloatArray, gamma: FloatArray, lam: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The need of rows with value ``d + γ`` (``d = α u + β x``), by sign of ``d``.

    Returns:
        ``(up, down)``: ``d / (λ − γ)`` and ``−d / (λ + γ)`` (the need is the larger). Where
        ``|γ| > λ`` (a torque limit below gravity's) slowing down cannot meet the limit: the
        need is then ``|d + γ| / λ`` when the limit holds and ``inf`` when it does not.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        up = np.where(d > 0, d / (lam - gamma), -np.inf)
        # a velocity row (γ = −λ) cannot break its lower side: d < 0 there is rounding
        down = np.where((d < 0) & (lam + gamma > 0), -d / (lam + gamma), -np.inf)
        over = np.abs(gamma) > lam
        if np.any(over):
            usage = np.abs(d + gamma) / lam
            up = np.where(over, np.where(usage > 1.0, np.inf, usage), up)
            down = np.where(over, -np.inf, down)
    return up, down


def magnitude(v: FloatArray, upper: np.ndarray) -> FloatArray:
    """``v`` where only the upper side of the limit counts, else ``|v|``."""
    return np.where(upper, v, np.abs(v))


def horner(c: FloatArray, x: FloatArray) -> FloatArray:
    """Polynomials ``c[..., j] x^j`` at ``x`` (broadcast against ``c[..., 0]``)."""
    out = np.zeros(np.broadcast_shapes(c.shape[:-1], np.shape(x)))
    for j in range(c.shape[-1] - 1, -1, -1):
        out = out * x + c[..., j]
    return out


def rows_at(
    dense: DenseRows, stage: np.ndarray, column: np.ndarray, theta: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Rows ``(α, β, γ)`` of the polynomials at ``θ`` in the given stages and columns (``β``
    clipped at 0 in the :attr:`~DenseRows.upper` columns)."""
    beta = horner(dense.beta[stage, column], theta)
    return (
        horner(dense.alpha[stage, column], theta),
        np.where(dense.upper[column], np.maximum(beta, 0.0), beta),
        horner(dense.gamma[stage, column], theta),
    )
