"""The voxel (pixel) grid a workspace is accumulated in, its reach bound, and batch measures.

The grid is dense and sized before sampling from a **reach bound**: a ball, centred on the first
joint's origin, that holds the frame origin at every configuration. Its radius is the sum of the
lengths of the constant translations down the chain (joint placements after the first joint,
the frame's placement) plus the largest stroke ``max(|lower|, |upper|)`` of each prismatic
joint: revolute joints only turn these translations, so the triangle inequality bounds the
distance. The grid is the ball's bounding box (a square for planar arms) plus one cell on each
side, with voxel centres on integer multiples of the resolution and an even number of cells per
axis, so that cells of twice the size nest exactly (the ``2r`` column of the convergence table).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.safety import quote
from manip.spatial import FloatArray


def reach_bound(robot: Robot, frame_id: int) -> tuple[FloatArray, float]:
    """A ball ``(centre, radius)`` [m] that holds the frame's origin at every configuration
    inside the limits (see the module docstring)."""
    model = robot.model
    frame = model.frames[frame_id]
    chain = [j for j in list(model.supports[frame.parentJoint]) if j != 0]
    if not chain:
        return np.array(frame.placement.translation, dtype=float), 0.0
    first = chain[0]  # its parent is the universe: supports runs from the root
    centre = np.array(model.jointPlacements[first].translation, dtype=float)
    radius = float(np.linalg.norm(frame.placement.translation))
    for j in chain:
        if j != first:
            radius += float(np.linalg.norm(model.jointPlacements[j].translation))
        joint = model.joints[j]
        short = joint.shortname()
        if short.startswith(("JointModelP", "JointModelPrismaticUnaligned")):
            i = joint.idx_q
            lo, hi = float(model.lowerPositionLimit[i]), float(model.upperPositionLimit[i])
            radius += max(abs(lo), abs(hi))
    return centre, radius


@dataclass(frozen=True)
class Grid:
    """A dense grid of cubic voxels (square pixels for planar arms).

    Attributes:
        origin: Corner of cell ``(0, 0, …)`` [m] (length 2 or 3).
        resolution: Cell edge [m].
        shape: Cells per axis (even).
        plane_z: Height of the plane [m] (planar arms), else ``None``.
    """

    origin: FloatArray
    resolution: float
    shape: tuple[int, ...]
    plane_z: float | None = None

    @property
    def dim(self) -> int:
        """2 (pixels) or 3 (voxels)."""
        return len(self.shape)

    @property
    def size(self) -> int:
        """Number of cells."""
        return int(np.prod(self.shape))

    @property
    def cell(self) -> float:
        """Area [m²] or volume [m³] of one cell."""
        return self.resolution**self.dim

    def centres(self, axis: int) -> FloatArray:
        """Cell centres along one axis [m]."""
        return self.origin[axis] + (np.arange(self.shape[axis]) + 0.5) * self.resolution

    def refined(self, factor: int) -> Grid:
        """The nested grid with cells ``factor`` times smaller."""
        return Grid(
            self.origin.copy(),
            self.resolution / factor,
            tuple(n * factor for n in self.shape),
            self.plane_z,
        )


def make_grid(centre: FloatArray, radius: float, resolution: float, dim: int) -> Grid:
    """The grid around a reach ball (see the module docstring).

    Raises:
        InvalidInput: a bad resolution, or one so fine that the cells cannot be indexed
            (compute_workspace refuses such grids by their memory first).
    """
    r = check_resolution(resolution)
    cells = grid_cells(radius, r, dim)
    if not cells <= MAX_CELLS:
        raise InvalidInput(
            f"resolution {r:g} m makes a grid of ≈ {cells:.3g} cells around a reach of "
            f"{float(radius):.3g} m: too many to index (at most {MAX_CELLS:.3g})"
        )
    c = np.asarray(centre, dtype=float)[:dim]
    lo = np.floor((c - radius) / r - 0.5).astype(np.int64) - 1
    hi = np.ceil((c + radius) / r + 0.5).astype(np.int64) + 1
    n = hi - lo + 1
    n += n % 2
    origin = (lo - 0.5) * r
    return Grid(origin, r, tuple(int(v) for v in n))


#: Cells a grid may have at most (its flat indices and sizes stay exact in int64).
MAX_CELLS = 2.0**60


def grid_cells(radius: float, resolution: float, dim: int) -> float:
    """Cells of :func:`make_grid`'s grid around a ball of ``radius`` [m], an upper bound
    computed in floating point (``inf`` for a non-finite radius), so that a request can be
    sized before anything is allocated."""
    per_axis = 2.0 * float(radius) / float(resolution) + 6.0
    if not per_axis < 1e100:  # (a float power would overflow; NaN and inf land here too)
        return math.inf
    return per_axis**dim


def face_boundary(occupied: np.ndarray) -> np.ndarray:
    """Occupied cells with at least one empty face neighbour (outside the grid counts empty)."""
    padded = np.pad(occupied, 1)
    inner = tuple(slice(1, -1) for _ in range(occupied.ndim))
    interior = occupied.copy()
    for axis in range(occupied.ndim):
        for shift in (0, 2):
            sl = list(inner)
            sl[axis] = slice(shift, shift + occupied.shape[axis])
            interior &= padded[tuple(sl)]
    return occupied & ~interior


def pool(occupied: np.ndarray, factor: int = 2) -> np.ndarray:
    """Occupancy on the grid with cells ``factor`` times larger (any of the cells inside)."""
    shape = []
    for n in occupied.shape:
        shape += [n // factor, factor]
    return np.asarray(occupied.reshape(shape).any(axis=tuple(range(1, 2 * occupied.ndim, 2))))


#: Configurations per block of :func:`manipulability` (arrays of 64 KiB stay in cache).
MEASURE_BLOCK = 8192


def manipulability(J: FloatArray) -> FloatArray:
    """Yoshikawa's manipulability ``√det(J Jᵀ)`` of N task Jacobians ``(N, m, n)``.

    Vectorised numpy, structure of arrays: the Gram matrix ``G = J Jᵀ`` is formed entry by entry
    and reduced by Gaussian elimination without pivoting (G is symmetric positive
    semi-definite, so this is Cholesky's recursion and needs no pivoting); ``det G`` is the
    product of the pivots, clamped at 0. ≈ 2× faster than ``numpy.linalg.det`` on 6 × 6 batches.
    Equal to the product of the singular values to ≈ 1e-12 relative away from singularities.
    ``m > n`` (a task with more rows than joints) gives 0.

    Returns:
        Manipulability per Jacobian (length N), in the task's units (e.g. [m²/rad²] for
        ``planar-position``).
    """
    N, m, n = J.shape
    out = np.empty(N)
    if m > n:
        out[:] = 0.0
        return out
    for start in range(0, N, MEASURE_BLOCK):
        stop = min(start + MEASURE_BLOCK, N)
        Jt = np.ascontiguousarray(J[start:stop].transpose(1, 2, 0))  # (m, n, c)
        G: list[list[np.ndarray]] = [[np.empty(0)] * m for _ in range(m)]
        tmp = np.empty((n, stop - start))
        for a in range(m):
            for b in range(a, m):
                np.multiply(Jt[a], Jt[b], out=tmp)
                G[a][b] = tmp.sum(axis=0)
        det = G[0][0].copy()
        with np.errstate(divide="ignore", invalid="ignore"):
            for k in range(m - 1):
                inv = 1.0 / G[k][k]
                for i in range(k + 1, m):
                    f = G[k][i] * inv
                    for j in range(i, m):
                        G[i][j] -= f * G[k][j]
                det *= G[k + 1][k + 1]
        det = np.where(np.isfinite(det), det, 0.0)
        np.sqrt(np.maximum(det, 0.0), out=out[start:stop])
    return out


def cell_index(points: FloatArray, grid: Grid) -> np.ndarray:
    """Per-axis cell indices ``(m, dim)`` of points (clipped into the grid)."""
    idx = np.floor((points[:, : grid.dim] - grid.origin) * (1.0 / grid.resolution)).astype(np.intp)
    np.clip(idx, 0, np.array(grid.shape) - 1, out=idx)
    return idx


def linear_index(idx: np.ndarray, shape: tuple[int, ...], shift: int = 0) -> np.ndarray:
    """Flat (C-order) index of per-axis indices, each divided by ``2**shift`` first."""
    if shift:
        idx = idx >> shift
    lin = idx[:, 0].astype(np.int64)
    for axis in range(1, len(shape)):
        lin *= shape[axis]
        lin += idx[:, axis]
    return lin


#: Bytes per cell at the peak of :func:`~manip.workspace.compute_workspace`: count, Σw, max w,
#: joint-limit margin and the farthest distance (8 each), 4 per coordinate of the point kept per
#: cell (float32), and ≈ 40 more while the result's maps are formed (measured: ≈ 74 on the
#: PUMA 560 and the Panda at 2 cm).
BYTES_PER_CELL = 5 * 8 + 40
#: Bytes per cell and orientation bin (one flag each), and per cell with bins on (the bins
#: reached and the index; measured: bins + 20).
BYTES_PER_BIN = 1
BYTES_WITH_BINS = 24


def memory_estimate(cells: float, fine_cells: float, bins: int, dim: int = 3) -> float:
    """Bytes held by the grids of one run (see :func:`manip.workspace.compute_workspace`): per
    cell :data:`BYTES_PER_CELL` plus 4 per coordinate, one byte per cell of the r/2 occupancy
    grid (``fine_cells``), and with ``bins`` orientation bins ``bins + 24`` per cell."""
    per_cell = BYTES_PER_CELL + 4 * dim
    if bins:
        per_cell += BYTES_PER_BIN * bins + BYTES_WITH_BINS
    return float(cells) * per_cell + float(fine_cells)


#: Coarsest resolution accepted [m] (a grid always has at least six cells per axis: coarser
#: cells than this measure nothing, and their volumes would overflow).
MAX_RESOLUTION = 1e6


def check_resolution(resolution: object) -> float:
    """A finite positive resolution [m] up to :data:`MAX_RESOLUTION`, or :class:`InvalidInput`."""
    if isinstance(resolution, (bool, np.bool_, str, bytes, complex)):
        raise InvalidInput(f"resolution must be a number [m], got {quote(resolution)}")
    try:
        r = float(resolution)  # type: ignore[arg-type]
    except (TypeError, ValueError, OverflowError):
        raise InvalidInput(f"resolution must be a number [m], got {quote(resolution)}") from None
    if not (math.isfinite(r) and 0 < r <= MAX_RESOLUTION):
        raise InvalidInput(
            f"resolution must be a positive length [m] up to {MAX_RESOLUTION:g}, "
            f"got {quote(resolution)}"
        )
    return r
