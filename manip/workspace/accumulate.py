"""Streaming accumulation of workspace samples into dense per-cell grids, and their measures.

:class:`Accumulator` holds one run's per-cell state (counts, manipulability sums and maxima,
joint-limit margins, a far sample per cell for the hull, orientation-bin flags, an optional
r/2 occupancy grid) and takes the poses of one chunk at a time; :class:`Histogram` bins the
manipulability exactly whatever the chunking. :func:`counts_row` is one corrected estimate of
the volume (area) from per-cell counts (:mod:`~manip.workspace.estimate`), as a convergence
row, and :func:`convergence_row` the plain one from an occupancy grid; :func:`chain_changes`
fills in the relative changes of a sweep; :func:`hull_measure` is scipy's convex hull volume
(area).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from manip.spatial import FloatArray
from manip.workspace.estimate import VolumeEstimate, estimate_volume, occupancy_estimate
from manip.workspace.grid import Grid, cell_index, linear_index
from manip.workspace.orientation import OrientationBins
from manip.workspace.result import ConvergenceRow

#: Bins of the manipulability histogram.
HISTOGRAM_BINS = 128


class Histogram:
    """Streaming histogram on ``[0, hi)``, ``hi`` a power of two that doubles (bins merged in
    pairs) as larger values arrive: the bins are exact and do not depend on the chunking."""

    def __init__(self, bins: int = HISTOGRAM_BINS) -> None:
        self.bins = bins
        self.hi: float | None = None
        self.counts = np.zeros(bins, dtype=np.int64)

    def add(self, w: FloatArray) -> None:
        """Count the values ``w`` (≥ 0)."""
        if w.size == 0:
            return
        top = float(w.max())
        if self.hi is None:  # a power of two, so the range never depends on the chunking
            self.hi = 2.0 ** math.ceil(math.log2(top)) if top > 0 else 1.0
        while top > self.hi:
            merged = self.counts.reshape(-1, 2).sum(axis=1)
            self.counts = np.concatenate([merged, np.zeros(self.bins // 2, dtype=np.int64)])
            self.hi *= 2.0
        idx = (w * (self.bins / self.hi)).astype(np.intp)
        np.minimum(idx, self.bins - 1, out=idx)
        self.counts += np.bincount(idx, minlength=self.bins)

    def result(self) -> tuple[np.ndarray, FloatArray] | None:
        """``(counts, edges)`` (``bins`` counts, ``bins + 1`` edges), or ``None`` before any
        value."""
        if self.hi is None:
            return None
        return self.counts.copy(), np.linspace(0.0, self.hi, self.bins + 1)


class Accumulator:
    """The dense per-cell state of one run.

    Args:
        grid: The grid the samples are binned into.
        fine: The r/2 grid whose occupancy is kept alongside (``None``: none).
        bins: Orientation bins (``None``: no reachability index).
        with_w: Keep the manipulability's per-cell sum and maximum.
        with_margin: Keep the per-cell largest joint-limit margin.
    """

    def __init__(
        self,
        grid: Grid,
        fine: Grid | None,
        bins: OrientationBins | None,
        with_w: bool,
        with_margin: bool,
    ) -> None:
        self.grid, self.fine, self.bins = grid, fine, bins
        size = grid.size
        self.counts = np.zeros(size, dtype=np.int64)
        self.wsum = np.zeros(size) if with_w else None
        self.wmax = np.zeros(size) if with_w else None
        self.margin = np.full(size, -1.0) if with_margin else None
        # One position per cell for the convex hull: the one farthest from the grid's centre,
        # so the hull of the boundary cells' points approaches the hull of every sample.
        self.rep = np.zeros((size, grid.dim), dtype=np.float32)
        self.rep_d = np.full(size, -1.0)
        self.centre = grid.origin + 0.5 * np.asarray(grid.shape) * grid.resolution
        self.fine_occ = np.zeros(fine.size, dtype=bool) if fine is not None else None
        self.flags = np.zeros(size * bins.n, dtype=bool) if bins is not None else None
        self.reach = [math.inf, -math.inf]
        self.lo = np.full(3, math.inf)
        self.hi = np.full(3, -math.inf)

    def add(
        self,
        T: FloatArray,
        w: FloatArray | None,
        margin: FloatArray | None,
    ) -> None:
        """Bin one chunk: poses ``T`` (m, 4, 4) [m], their manipulability ``w`` (m,) and
        joint-limit margins (m,) (``None`` when not kept)."""
        if T.shape[0] == 0:
            return
        p = T[:, :3, 3]
        dim = self.grid.dim
        for i in range(3):  # column by column: reducing the (m, 3) array is ≈ 4× slower
            x = p[:, i]
            self.lo[i] = min(self.lo[i], float(x.min()))
            self.hi[i] = max(self.hi[i], float(x.max()))
        pd = np.ascontiguousarray(p[:, :dim])
        dist = np.sqrt(np.einsum("ij,ij->i", pd, pd))
        self.reach[0] = min(self.reach[0], float(dist.min()))
        self.reach[1] = max(self.reach[1], float(dist.max()))
        if self.fine is not None:
            fidx = cell_index(pd, self.fine)
            assert self.fine_occ is not None
            self.fine_occ[linear_index(fidx, self.fine.shape)] = True
            lin = linear_index(fidx, self.grid.shape, shift=1)
        else:
            lin = linear_index(cell_index(pd, self.grid), self.grid.shape)
        np.add.at(self.counts, lin, 1)
        if w is not None and self.wsum is not None and self.wmax is not None:
            np.add.at(self.wsum, lin, w)
            np.maximum.at(self.wmax, lin, w)
        if margin is not None and self.margin is not None:
            np.maximum.at(self.margin, lin, margin)
        far = pd - self.centre
        far = np.einsum("ij,ij->i", far, far)
        np.maximum.at(self.rep_d, lin, far)
        hit = far >= self.rep_d[lin]
        self.rep[lin[hit]] = pd[hit]
        if self.bins is not None and self.flags is not None:
            b = self.bins.index(T)
            lin *= self.bins.n
            lin += b
            self.flags[lin] = True

    def reached(self) -> np.ndarray | None:
        """Orientation bins reached per cell (flat), or ``None``."""
        if self.bins is None or self.flags is None:
            return None
        return np.count_nonzero(self.flags.reshape(self.grid.size, self.bins.n), axis=1)

    def row(self, samples: int) -> ConvergenceRow:
        """The convergence row after ``samples`` draws (see :meth:`estimate_row`)."""
        return self.estimate_row(samples)[0]

    def estimate_row(self, samples: int) -> tuple[ConvergenceRow, VolumeEstimate]:
        """The volume estimate after ``samples`` draws
        (:func:`~manip.workspace.estimate.estimate_volume`) and its convergence row (with the
        mean reachability index and the dexterous cells when orientation bins are on)."""
        est = estimate_volume(self.counts.reshape(self.grid.shape), self.grid.cell)
        row = ConvergenceRow(
            samples,
            self.grid.resolution,
            est.volume,
            est.occupied,
            est.boundary,
            None,
            occupancy=est.occupancy,
            error=est.error,
        )
        reached = self.reached()
        if reached is not None and self.bins is not None and row.occupied:
            mean = float(reached.sum()) / (row.occupied * self.bins.n)
            dex = int(np.count_nonzero(reached == self.bins.n))
            row = dataclasses.replace(row, mean_index=mean, dexterous=dex)
        return row, est


def convergence_row(
    occ: np.ndarray, grid: Grid, samples: int, previous: float | None
) -> ConvergenceRow:
    """The plain volume (area) estimate of an occupancy grid after ``samples`` draws:
    occupied cells minus half the boundary cells, times the cell; ``change`` relative to
    ``previous`` [m³] (``None``: no change given)."""
    volume, n, nb = occupancy_estimate(occ, grid.cell)
    change = None
    if previous is not None and volume > 0:
        change = (volume - previous) / volume
    return ConvergenceRow(samples, grid.resolution, volume, n, nb, change, occupancy=volume)


def counts_row(counts: np.ndarray, grid: Grid, samples: int) -> ConvergenceRow:
    """The corrected estimate of a grid of per-cell counts (``grid.shape``) as a convergence
    row (no change filled in)."""
    est = estimate_volume(counts, grid.cell)
    return ConvergenceRow(
        samples,
        grid.resolution,
        est.volume,
        est.occupied,
        est.boundary,
        None,
        occupancy=est.occupancy,
        error=est.error,
    )


def chain_changes(rows: list[ConvergenceRow]) -> list[ConvergenceRow]:
    """The rows with ``change`` filled in from the previous row."""
    out: list[ConvergenceRow] = []
    for r in rows:
        prev = out[-1].volume if out else None
        change = (r.volume - prev) / r.volume if prev is not None and r.volume > 0 else None
        out.append(dataclasses.replace(r, change=change))
    return out


def hull_measure(points: FloatArray) -> float:
    """Convex-hull measure (area in 2-D, volume in 3-D); 0 for degenerate point sets."""
    from scipy.spatial import ConvexHull, QhullError

    if points.shape[0] <= points.shape[1]:
        return 0.0
    try:
        return float(ConvexHull(points).volume)
    except (QhullError, ValueError):
        return 0.0


__all__ = [
    "HISTOGRAM_BINS",
    "Accumulator",
    "Histogram",
    "chain_changes",
    "convergence_row",
    "counts_row",
    "hull_measure",
]
