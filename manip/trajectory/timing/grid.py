"""The grid of the path parameter and the path's derivatives on it (one-sided at breakpoints).

The parameter is cut into a grid ``s_0 = 0 < … < s_N = s_end``; on interval ``i`` the path
acceleration ``u_i = s̈`` is constant, so ``x_{i+1} = x_i + 2 Δ_i u_i`` exactly (``x = ṡ²``) and
``s(t)`` is a quadratic in ``t`` on each interval. Between grid points the limits hold only up
to the discretisation error, which shrinks as ``O(Δ²)`` for a smooth path (a few 1e-4 relative
on the test paths at 500 intervals) as long as no path breakpoint falls inside an interval:
an integer grid therefore puts the breakpoints on grid points.

Paths with corners. When the path is a :class:`~manip.trajectory.base.PiecewisePolynomial`
whose tangent ``q'`` jumps at a breakpoint, the arm must stop there (the acceleration would be
infinite otherwise): such breakpoints are added to the grid (``ṡ = 0`` is forced there by
:mod:`.constraints`), with at least two intervals in every piece, and the limits at the end of
each interval use the derivatives of the piece the interval lies in (one-sided limits,
:func:`left_limits`). Where only ``q''`` jumps (a blend) the same one-sided evaluation keeps the
acceleration limits exact at the joint.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.safety import quote, require_count, require_memory
from manip.safety.budget import format_count
from manip.spatial import FloatArray
from manip.trajectory.base import Limits, PiecewisePolynomial, Trajectory
from manip.validate import integer, real_array

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = [
    "DEFAULT_GRID",
    "PathSamples",
    "path_grid",
    "sample_path",
    "derivative_coefficients",
    "piece_values",
    "corners",
    "left_limits",
    "grid_bytes",
    "check_grid",
]

#: Number of grid intervals when ``grid`` is not given.
DEFAULT_GRID = 500


@dataclass(frozen=True)
class PathSamples:
    """The path's derivatives on the grid.

    Attributes:
        s: Grid of the path parameter, shape (N + 1,).
        corners: Breakpoints where ``q'`` jumps (on the grid; the arm stops there).
        qs: ``q' = dq/ds`` at the grid points, shape (N + 1, dof).
        qss: ``q'' = d²q/ds²`` at the grid points, shape (N + 1, dof).
        left_idx: Grid points 1..N that sit on a path breakpoint, shape (m,).
        qs_left: ``q'`` there from the piece on the left, shape (m, dof).
        qss_left: ``q''`` there from the piece on the left, shape (m, dof).
    """

    s: FloatArray
    corners: FloatArray
    qs: FloatArray
    qss: FloatArray
    left_idx: np.ndarray
    qs_left: FloatArray
    qss_left: FloatArray

    def end_values(self, full: FloatArray, left: FloatArray) -> FloatArray:
        """Values at the end of each interval (rows 1..N of ``full``), with the left piece's
        ``left`` at the breakpoints (:attr:`left_idx`)."""
        out = full[1:].copy()
        if self.left_idx.size:
            out[self.left_idx - 1] = left
        return out


def sample_path(
    path: Trajectory, grid: int | ArrayLike | None, *, breakpoints: bool = False
) -> PathSamples:
    """The grid (:func:`path_grid`, ``breakpoints`` as there) and ``q'``, ``q''`` on it,
    one-sided at breakpoints."""
    s, found = path_grid(path, grid, breakpoints=breakpoints)
    left_idx, qs_left, qss_left = left_limits(path, s)
    return PathSamples(
        s=s,
        corners=found,
        qs=path.evaluate(s, 1),
        qss=path.evaluate(s, 2),
        left_idx=left_idx,
        qs_left=qs_left,
        qss_left=qss_left,
    )


def path_grid(
    path: Trajectory, grid: int | ArrayLike | None, *, breakpoints: bool = False
) -> tuple[FloatArray, FloatArray]:
    """The grid and the path's corners (breakpoints where q' jumps) on it.

    An integer grid puts the path's breakpoints on grid points and spreads the intervals over
    the pieces in proportion to their length (at least one per piece, two next to a corner):
    inside a piece the limits are smooth functions of ``s``, which keeps the error between
    grid points at ``O(Δ²)``; a piece boundary inside an interval would make it ``O(Δ)``.

    Args:
        path: The path ``q(s)``.
        grid: Number of intervals (default :data:`DEFAULT_GRID`) or the ``s`` values (from 0
            to ``path.duration``; the corners are added).
        breakpoints: Add all the inner breakpoints of a :class:`PiecewisePolynomial` path to
            ``s`` values, not only its corners (for ``dense``: a breakpoint inside an interval
            puts a kink in the limits there, which the dense check's polynomials cannot
            follow). An integer grid has them already.

    Returns:
        ``(s, corners)``.

    Raises:
        InvalidInput: a grid that is not an integer ≥ 2 or increasing ``s`` values from 0 to
            the path's end.
    """
    s_end = float(path.duration)
    found = corners(path)
    if grid is None or isinstance(grid, (int, np.integer)):
        n = DEFAULT_GRID if grid is None else int(grid)
        if isinstance(grid, bool) or n < 2:
            raise InvalidInput(
                f"grid must be an integer ≥ 2 or an array of s values, got {quote(grid)}"
            )
        knots = np.unique(np.clip(np.asarray(path.breakpoints(), dtype=float), 0.0, s_end))
        knots = np.union1d(knots, [0.0, s_end])
        lengths = np.diff(knots)
        minimum = 2 if found.size else 1
        counts = np.maximum(minimum, np.round(n * lengths / s_end)).astype(int)
        parts = [np.linspace(lo, hi, k + 1)[:-1] for lo, hi, k in zip(knots, knots[1:], counts)]
        s = np.concatenate([*parts, [s_end]])
    else:
        s = real_array(grid, "grid (s values)", finite=False).reshape(-1)
        if s.size < 3 or not np.all(np.isfinite(s)):
            raise InvalidInput("grid must have at least 3 finite s values")
        if np.any(np.diff(s) <= 0):
            raise InvalidInput("grid s values must increase strictly")
        scale = max(1.0, s_end)
        if abs(s[0]) > 1e-12 * scale or abs(s[-1] - s_end) > 1e-9 * scale:
            raise InvalidInput(
                f"grid must run from 0 to the path's end s = {s_end:g}, got {s[0]:g} … {s[-1]:g}"
            )
        s = s.copy()
        s[0], s[-1] = 0.0, s_end
        if found.size:
            s = np.union1d(s, found)
        if breakpoints and isinstance(path, PiecewisePolynomial):
            knots = np.asarray(path.breakpoints(), dtype=float)[1:-1]
            pos = np.clip(np.searchsorted(s, knots), 1, s.size - 1)
            gap = np.minimum(np.abs(knots - s[pos - 1]), np.abs(s[pos] - knots))
            s = np.union1d(s, knots[gap > 1e-9 * scale])  # not next to a grid point
    return s, found


def derivative_coefficients(pp: PiecewisePolynomial, order: int) -> FloatArray:
    """Coefficients (k, m, dof) of derivative ``order`` of the pieces, highest power first.

    Equal bit for bit to those of ``scipy``'s ``PPoly.derivative`` applied ``order`` times
    (the derivatives :class:`PiecewisePolynomial` evaluates): each step multiplies by exact
    integer powers; the derivative of a constant is a zero constant.
    """
    c = pp.ppoly.c
    for _ in range(order):
        k = c.shape[0]
        if k > 1:
            c = c[:-1] * np.arange(k - 1, 0, -1, dtype=float)[:, None, None]
        else:
            c = np.zeros_like(c)
    return c


def piece_values(pp: PiecewisePolynomial, s: FloatArray, piece: np.ndarray, order: int) -> Any:
    """Derivative ``order`` of the polynomial pieces ``piece`` evaluated at ``s`` (one-sided).

    Args:
        pp: The path.
        s: Parameter values, shape (n,).
        piece: Index of the piece to evaluate at each value, shape (n,).
        order: Derivative order.

    Returns:
        Shape (n, dof).
    """
    c = derivative_coefficients(pp, order)  # (k, m, dof)
    x = pp.ppoly.x
    tau = (s - x[piece])[:, None]
    out = np.zeros((s.size, c.shape[2]))
    for row in c:
        out = out * tau + row[piece]
    return out


def corners(path: Trajectory) -> FloatArray:
    """Inner breakpoints of a :class:`PiecewisePolynomial` path where ``q'`` jumps (relative
    1e-9 of the larger one-sided tangent); empty for other paths."""
    if not isinstance(path, PiecewisePolynomial) or path.ppoly.x.size <= 2:
        return np.empty(0)
    x = path.ppoly.x
    inner = x[1:-1]
    left = piece_values(path, inner, np.arange(inner.size), 1)
    right = piece_values(path, inner, np.arange(1, inner.size + 1), 1)
    scale = np.maximum(np.abs(left).max(axis=1), np.abs(right).max(axis=1))
    jump = np.abs(left - right).max(axis=1)
    return inner[jump > 1e-9 * np.maximum(scale, 1e-300)]


def left_limits(path: Trajectory, s: FloatArray) -> tuple[np.ndarray, FloatArray, FloatArray]:
    """Grid points 1..N that sit on a path breakpoint, with q', q'' from the piece on the left.

    Returns:
        ``(indices into s, q' (m, dof), q'' (m, dof))``; empty for paths other than a
        :class:`PiecewisePolynomial` of several pieces.
    """
    if not isinstance(path, PiecewisePolynomial) or path.ppoly.x.size <= 2:
        return np.empty(0, dtype=int), np.empty((0, path.dof)), np.empty((0, path.dof))
    x = path.ppoly.x
    inner = x[1:-1]
    pos = np.searchsorted(s, inner)
    pos = np.clip(pos, 0, s.size - 1)
    hit = np.abs(s[pos] - inner) <= 1e-12 * max(1.0, float(x[-1]))
    idx = pos[hit]
    pieces = np.flatnonzero(hit)  # breakpoint k+1 is the end of piece k
    return idx, piece_values(path, s[idx], pieces, 1), piece_values(path, s[idx], pieces, 2)


# ---------------------------------------------------------------------- resource limits
def grid_bytes(intervals: float, dof: int, columns: int, *, cuts: int | None = None) -> float:
    """Bytes of :func:`~manip.trajectory.timing.time_optimal` on ``intervals`` grid intervals
    with ``columns`` limit columns per stage (acceleration and torque limits, twice for the
    interpolation scheme): the passes (slab pairs, 8 (6 K² + 12 K)) plus the path data
    (8 × 30 dof), measured ≈ 10 KB per interval for 6 joints; with ``cuts`` (the most cuts
    in a stage, for ``dense=True``) the limits between grid points too: their polynomials and
    samples (6 × 5 per limit column), the peak search's samples (12 × 9 per column), up to
    three columns per joint, and the stages' slabs with room for the cuts (4 per column)."""
    passes = 6 * columns**2 + 12 * columns
    extra = 0 if cuts is None else (6 * 5 + 12 * 9) * 3 * dof + 4 * (columns + cuts)
    return 8.0 * float(intervals) * (passes + extra + 30 * dof)


def check_grid(
    path: Trajectory,
    grid: Any,
    limits: Limits,
    robot: Robot | None,
    scheme: str,
    cuts: int | None = None,
) -> None:
    """Refuse a grid over the limits in force before it is made (``cuts``: as for
    :func:`grid_bytes`).

    Raises:
        ResourceLimitExceeded: more grid intervals than the sample limit, or their arrays
            (:func:`grid_bytes`) over the memory limit.
    """
    if grid is None or (isinstance(grid, (int, np.integer)) and not isinstance(grid, bool)):
        count = DEFAULT_GRID if grid is None else integer(grid, "grid (intervals)", minimum=2)
        intervals = float(count) + path.breakpoints().size
    else:
        intervals = float(np.size(grid)) + (path.breakpoints().size if cuts is not None else 0)
    columns = int(np.sum(np.isfinite(limits.acceleration)))
    if robot is not None:
        columns += int(np.sum(np.isfinite(limits.effort)))
    columns *= 2 if scheme == "interpolation" else 1
    require_count(intervals, "grid intervals of a time-optimal timing")
    require_memory(
        grid_bytes(intervals, path.dof, columns, cuts=cuts),
        f"a time-optimal timing on {format_count(intervals)} grid intervals",
    )
