"""Local tightening: where a limit breaks between grid points, cut there and solve again.

The grid solution meets its limits at the grid points; :mod:`.peaks` finds the peaks between
them that break a limit, each a slab in its stage's ``(x_i, x_{i+1})`` plane (:mod:`.dense`).
:func:`tighten` adds those slabs to their stages (a stage without a broken peak gets none)
and runs both passes again, until no peak breaks a limit by more than ``tol`` (or
``max_rounds``). Each cut is a limit at a real point of the path, so every timing that meets
the limits everywhere meets the cuts: the result is the optimum of the grid problem with the
limits also at the peaks, slower than the grid optimum only in the intervals that needed it,
where a uniform slow-down pays everywhere for the worst interval. :func:`refine` then checks
the peaks against the path itself (:mod:`.check`) and, where a torque's polynomials were not
exact enough, cuts with the path's own rows and runs the loop again.
:func:`~manip.trajectory.timing.solve.time_optimal` closes what is left (≈ ``tol``) with a
uniform factor.

:mod:`.c_source` holds the same loop in C (``manip_topp_dense``), with the same order of
operations: the compiled backend runs that, the numpy backend :func:`tighten`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np

from manip.spatial import FloatArray
from manip.trajectory.timing.check import Check, verify
from manip.trajectory.timing.dense import DenseRows, magnitude, rows_at
from manip.trajectory.timing.passes import Passes, normalised
from manip.trajectory.timing.peaks import Peaks

__all__ = [
    "TOL",
    "MAX_ROUNDS",
    "MAX_CUTS",
    "ACTIVE_END",
    "OVERSHOOT",
    "EDGE",
    "Tightened",
    "cut_slabs",
    "row_slabs",
    "pack",
    "with_cuts",
    "tighten",
    "EXACT_ROUNDS",
    "EXACT_TOL",
    "Loop",
    "refine",
]

#: Peaks more than this above their limit (in usage ``|v| / λ``) are cut and the passes
#: run again.
TOL = 1e-5

#: Most solves of the passes (the first one included).
MAX_ROUNDS = 8

#: Most cuts in one stage.
MAX_CUTS = 16

#: Usage at a grid point from which it counts as at its limit (for the cut at ``EDGE``, see
#: :func:`cut_slabs`).
ACTIVE_END = 0.99

#: A cut asks for ``1 − min(excess, OVERSHOOT)`` of the limit on the side the peak broke,
#: where it exceeded it by ``excess``: the next peak, a little off the cut, then stays
#: within the limit (without it a curved limit is approached by about a factor 4 per round).
OVERSHOOT = 1e-5

#: Where the second cut goes, from a grid point at its limit (fraction of the interval).
EDGE = 1e-3


@dataclass(frozen=True)
class Tightened:
    """The passes after local tightening.

    Attributes:
        passes: The last passes solved.
        peaks: Their solution's peaks between the grid points (``None`` when they failed).
        rounds: How many times the passes ran.
        cuts: Limits added between grid points.
        cut_set: Every cut in force, ``(stage, (a, b, c, l))`` normalised.
    """

    passes: Passes
    peaks: Peaks | None
    rounds: int
    cuts: int
    cut_set: tuple[np.ndarray, tuple[FloatArray, ...]] = field(
        default_factory=lambda: (np.empty(0, dtype=int), tuple(np.empty(0) for _ in range(4)))
    )


def cut_slabs(
    dense: DenseRows, found: Peaks, xs: FloatArray, tol: float, counts: np.ndarray
) -> tuple[np.ndarray, tuple[FloatArray, ...]]:
    """The peaks above ``1 + tol`` as normalised slabs in their stages.

    Where the grid point on the peak's side is at its limit (usage ≥ :data:`ACTIVE_END`), the
    chord of ``x`` must leave it along the limit's tangent; a cut at the peak alone would
    only move the peak toward the grid point, round after round (the gap halves each time).
    So a second cut goes at ``θ = EDGE`` from that grid point, at the limit itself (no
    :data:`OVERSHOOT`: next to an active grid point that would push the grid point back,
    round after round): with the end at its limit it keeps the chord under a convex limit
    curve everywhere beyond ``EDGE``.

    Args:
        dense: The rows.
        found: The peaks of the current solution.
        xs: The solution, ``x = ṡ²`` at the grid points.
        tol: Usage above ``1 + tol`` is cut.
        counts: Cuts each stage has, shape (N,).

    Returns:
        ``(stage, (a, b, c, l))``.
    """
    ci, ck = np.nonzero(found.usage > 1.0 + tol)
    th = found.theta[ci, ck]
    excess = np.minimum(found.usage[ci, ck] - 1.0, OVERSHOOT)
    end = np.where(th < 0.5, 0.0, 1.0)
    # the value at the nearer end of the interval
    al, be, ga = rows_at(dense, ci, ck, end)
    x0, dx = xs[ci], xs[ci + 1] - xs[ci]
    u = dx / (2.0 * np.diff(dense.s)[ci])
    end_value = magnitude(al * u + be * (x0 + dx * end) + ga, dense.upper[ck])
    at_end = end_value >= ACTIVE_END * dense.lam[ck]
    near = np.flatnonzero(at_end & (np.abs(th - end) > 2.0 * EDGE))
    if near.size:
        ci = np.concatenate([ci, ci[near]])
        ck = np.concatenate([ck, ck[near]])
        th = np.concatenate([th, np.abs(end[near] - EDGE)])
        excess = np.concatenate([excess, np.zeros(near.size)])
        order = np.argsort(ci, kind="stable")
        ci, ck, th, excess = ci[order], ck[order], th[order], excess[order]
    # at most MAX_CUTS per stage, in the order found
    first = np.searchsorted(ci, ci, side="left")
    room = counts[ci] + np.arange(ci.size) - first < MAX_CUTS
    ci, ck, th, excess = ci[room], ck[room], th[room], excess[room]
    al, be, ga = rows_at(dense, ci, ck, th)
    return ci, row_slabs(dense, xs, ci, ck, th, (al, be, ga), excess)


def row_slabs(
    dense: DenseRows,
    xs: FloatArray,
    stage: np.ndarray,
    column: np.ndarray,
    theta: FloatArray,
    rows: tuple[FloatArray, FloatArray, FloatArray],
    excess: FloatArray,
) -> tuple[FloatArray, ...]:
    """Normalised slabs of limit rows ``(α, β, γ)`` at ``θ`` in their stages, the side the
    solution ``xs`` is on moved in by ``excess`` (of the limit): ``|v + σ e λ / 2| ≤
    λ (1 − e / 2)``."""
    al, be, ga = rows
    delta = np.diff(dense.s)[stage]
    two_d = 2.0 * delta
    x0, dx = xs[stage], xs[stage + 1] - xs[stage]
    sign = np.where(al * (dx / (2.0 * delta)) + be * (x0 + dx * theta) + ga >= 0.0, 1.0, -1.0)
    half = 0.5 * excess * dense.lam[column]
    return normalised(
        two_d * be * (1.0 - theta) - al,
        al + two_d * be * theta,
        two_d * (ga + sign * half),
        two_d * (dense.lam[column] - half),
    )


def pack(
    stage: np.ndarray, slabs: tuple[FloatArray, ...], n: int
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Cuts ``(stage, (a, b, c, l))`` as columns of ``n`` stages, padded with slabs that
    always hold (``a = b = c = 0``, ``l = 1``); shape (n, most cuts in a stage) each."""
    order = np.argsort(stage, kind="stable")
    stage = stage[order]
    counts = np.bincount(stage, minlength=n)
    width = int(counts.max()) if counts.size else 0
    slot = np.arange(stage.size) - (np.cumsum(counts) - counts)[stage]
    out = [np.zeros((n, width)), np.zeros((n, width)), np.zeros((n, width)), np.ones((n, width))]
    for target, values in zip(out, slabs):
        target[stage, slot] = values[order]
    return out[0], out[1], out[2], out[3]


def with_cuts(
    slabs: tuple[FloatArray, ...],
    stages: list[np.ndarray],
    parts: list[tuple[FloatArray, ...]],
    n: int,
) -> tuple[FloatArray, ...]:
    """The grid slabs with the cuts appended as columns (:func:`pack`)."""
    extra = pack(
        np.concatenate(stages), tuple(np.concatenate([p[j] for p in parts]) for j in range(4)), n
    )
    return tuple(np.concatenate([base, more], axis=1) for base, more in zip(slabs, extra))


def tighten(
    solve: Callable[[tuple[FloatArray, ...]], Passes],
    peaks: Callable[[DenseRows, FloatArray], Peaks],
    slabs: tuple[FloatArray, ...],
    dense: DenseRows,
    *,
    start: tuple[np.ndarray, tuple[FloatArray, ...]] | None = None,
    tol: float = TOL,
    max_rounds: int = MAX_ROUNDS,
) -> Tightened:
    """Solve, find the peaks between the grid points, cut where a limit breaks, solve again.

    Args:
        solve: The passes on given stage slabs (the compiled or the numpy passes).
        peaks: The peak search (:func:`~.peaks.numpy_peaks`).
        slabs: The grid problem's slabs (:func:`~.passes.stage_slabs`).
        dense: The limits between the grid points (:func:`~.dense.interval_rows`).
        start: Cuts to begin with, ``(stage, (a, b, c, l))`` normalised (at most
            :data:`MAX_CUTS` in a stage).
        tol: Stop when no peak's usage exceeds ``1 + tol``.
        max_rounds: Most solves.

    Returns:
        The :class:`Tightened` passes (``cuts``: those added here, ``start`` not counted).
    """
    n = slabs[0].shape[0]
    stages: list[np.ndarray] = []
    parts: list[tuple[FloatArray, ...]] = []
    counts = np.zeros(n, dtype=int)
    current = slabs
    if start is not None and start[0].size:
        stages.append(start[0])
        parts.append(start[1])
        counts += np.bincount(start[0], minlength=n)
        current = with_cuts(slabs, stages, parts, n)
    given = int(counts.sum())

    def done(passes: Passes, found: Peaks | None, rounds: int) -> Tightened:
        if stages:
            cut_set = (
                np.concatenate(stages),
                tuple(np.concatenate([p[j] for p in parts]) for j in range(4)),
            )
            return Tightened(passes, found, rounds, int(counts.sum()) - given, cut_set)
        return Tightened(passes, found, rounds, 0)

    for rounds in range(1, max_rounds + 1):
        passes = solve(current)
        if passes.failure is not None:
            return done(passes, None, rounds)
        found = peaks(dense, passes.x)
        if rounds == max_rounds or not np.any(found.usage > 1.0 + tol):
            return done(passes, found, rounds)
        stage, cut = cut_slabs(dense, found, passes.x, tol, counts)
        if not stage.size:  # every stage that needs one is full
            return done(passes, found, rounds)
        counts += np.bincount(stage, minlength=n)
        stages.append(stage)
        parts.append(cut)
        current = with_cuts(slabs, stages, parts, n)
    raise AssertionError("unreachable")  # pragma: no cover


#: Most times the loop runs with cuts at the path's own peaks added (:func:`refine`).
EXACT_ROUNDS = 3

#: Peaks of the path's own rows more than this over their limit (in usage) get such cuts;
#: the uniform factor closes smaller ones (≤ 5e-5 of the duration).
EXACT_TOL = 1e-4

#: A loop over the stage slabs: ``(slabs, rows, start cuts) -> Tightened``.
Loop = Callable[
    [tuple[FloatArray, ...], DenseRows, tuple[np.ndarray, tuple[FloatArray, ...]] | None],
    Tightened,
]


def refine(
    loop: Loop,
    slabs: tuple[FloatArray, ...],
    dense: DenseRows,
    *,
    tol: float = TOL,
    exact_rounds: int = EXACT_ROUNDS,
) -> tuple[Tightened, Check | None]:
    """:func:`tighten` (or its compiled twin), then :func:`~.check.verify` with the path
    itself; where the path's own peaks still break a limit by more than :data:`EXACT_TOL`
    (the polynomials of a torque are within ``O(h⁵)``, not exact), cuts with the path's rows
    go there and the loop runs again.

    Args:
        loop: The loop on the chosen backend.
        slabs: The grid problem's slabs.
        dense: The limits between the grid points.
        tol: As for :func:`tighten`.
        exact_rounds: Most runs of the loop.

    Returns:
        ``(the last loop's outcome with rounds and cuts summed, its check)``; the check is
        ``None`` when the passes failed.
    """
    n = slabs[0].shape[0]
    start = None
    rounds = cuts = 0
    for outer in range(1, exact_rounds + 1):
        out = loop(slabs, dense, start)
        rounds += out.rounds
        cuts += out.cuts
        if out.peaks is None:
            return replace(out, rounds=rounds, cuts=cuts), None
        x = out.passes.x
        check = verify(dense, x, out.peaks, tol)
        # the loop already cut what its polynomials see; new cuts only where they are not exact
        exact = (
            dense.exact if dense.exact.size == dense.lam.size else np.zeros(dense.lam.size, bool)
        )
        redo = np.flatnonzero(~exact[check.column] & (check.usage > 1.0 + EXACT_TOL))
        if not redo.size or outer == exact_rounds:
            return replace(out, rounds=rounds, cuts=cuts), check
        have = np.bincount(out.cut_set[0], minlength=n)
        order = redo[np.argsort(check.stage[redo], kind="stable")]
        stage, column = check.stage[order], check.column[order]
        first = np.searchsorted(stage, stage, side="left")
        room = have[stage] + np.arange(stage.size) - first < MAX_CUTS
        if not np.any(room):
            return replace(out, rounds=rounds, cuts=cuts), check
        pick = order[room]
        rows = (check.rows[0][pick], check.rows[1][pick], check.rows[2][pick])
        excess = np.minimum(check.usage[pick] - 1.0, OVERSHOOT)
        new = row_slabs(dense, x, stage[room], column[room], check.theta[pick], rows, excess)
        cuts += int(pick.size)
        start = (
            np.concatenate([out.cut_set[0], stage[room]]),
            tuple(np.concatenate([a, b]) for a, b in zip(out.cut_set[1], new)),
        )
    raise AssertionError("unreachable")  # pragma: no cover
