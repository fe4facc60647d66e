"""``compute_workspace``: stream configurations through batch kinematics into dense grids."""

from __future__ import annotations

import dataclasses
import math
import sys
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from manip.errors import InvalidInput
from manip.kinematics.jacobians import TASK_ROWS
from manip.model.robot import Robot
from manip.safety import current_limits, quote, require_count, require_memory
from manip.safety.budget import format_count
from manip.spatial import FloatArray
from manip.validate import choice, flag, number
from manip.workspace.grid import (
    Grid,
    cell_index,
    check_resolution,
    face_boundary,
    grid_cells,
    linear_index,
    make_grid,
    manipulability,
    memory_estimate,
    pool,
    reach_bound,
)
from manip.workspace.orientation import ORIENTATION_MODES, OrientationBins, orientation_bins
from manip.workspace.result import Convergence, ConvergenceRow, WorkspaceResult
from manip.workspace.sampling import (
    DEFAULT_CHUNK,
    check_count,
    check_sampler,
    chunk_sizes,
    joint_limit_margin,
    joint_space,
    unit_stream,
)

#: Largest r/2 occupancy grid (cells, one byte each) kept for the convergence table.
FINE_CELLS_LIMIT = 96 * 2**20

#: Discretisation error of the volume (area) estimate, as a fraction of the boundary layer
#: (boundary cells × cell): 0.15 × surface × r in 3-D, 0.25 × perimeter × r in 2-D, the bounds
#: the analytic tests (spherical shell, annulus) hold the estimate to.
ERROR_FACTOR_3D = 0.15
ERROR_FACTOR_2D = 0.25

#: Bins of the manipulability histogram.
HISTOGRAM_BINS = 128


@dataclass(frozen=True)
class WorkspaceOptions:
    """Settings of :func:`compute_workspace`.

    Attributes:
        samples: Configurations to draw.
        resolution: Voxel edge [m] (pixel edge for planar arms).
        seed: Seed of the sampler (and so of every number in the result).
        sampler: ``"uniform"`` (numpy), ``"sobol"`` or ``"halton"`` (scipy's ``qmc``,
            scrambled and seeded).
        frame: Frame whose origin is sampled (the tool frame by default).
        chunk: Configurations per chunk (bounds the working memory: ≈ 0.6 KB per
            configuration of a 7-joint arm with manipulability, ≈ 10 MB at the default; chunks
            of 8–16 k run fastest, their arrays staying in cache).
        self_collision: Drop configurations in self-collision (the robot's collision model and
            pairs, Pinocchio's batch ``computeCollisionsInParallel`` over a ``GeometryPool``,
            one thread, stopping at a configuration's first collision). Measured: ≈ 140–200 k
            configurations/s on the D-H arms' primitive proxies, ≈ 26 k/s on the Panda's meshes
            (erd), so this filter, not the kinematics, sets the pace.
        min_manipulability: Drop configurations whose manipulability (in ``task``) is below.
        orientation_bins: Number of orientation bins; enables the reachability index.
        orientation_mode: ``"approach"`` (the frame's z-axis on the sphere) or ``"so3"`` (full
            orientation); planar arms always bin their in-plane angle. See
            :mod:`manip.workspace.orientation`.
        task: Task space of the manipulability (default
            :func:`~manip.singularity.default_task`).
        manipulability: Compute the manipulability (per-cell mean and maximum, histogram).
            Off, only poses are evaluated (≈ 4× faster); ``min_manipulability`` needs it.
        convergence: Build the convergence table.
        progress: Progress bar on stderr (``None``: when stderr is a terminal and ``tqdm`` is
            installed).
        keep_points: Kept positions (and their configurations) returned for figures and
            scenes: the first ones kept.
    """

    samples: int = 1_000_000
    resolution: float = 0.02
    seed: int = 0
    sampler: str = "uniform"
    frame: str | None = None
    chunk: int = DEFAULT_CHUNK
    self_collision: bool = False
    min_manipulability: float | None = None
    orientation_bins: int | None = None
    orientation_mode: str = "approach"
    task: str | None = None
    manipulability: bool = True
    convergence: bool = True
    progress: bool | None = None
    keep_points: int = 100_000

    def __post_init__(self) -> None:
        for name, minimum in (("samples", 1), ("seed", 0), ("chunk", 1), ("keep_points", 0)):
            self._set(name, check_count(getattr(self, name), name, minimum=minimum))
        if self.orientation_bins is not None:
            self._set("orientation_bins", check_count(self.orientation_bins, "orientation_bins"))
        self._set("resolution", check_resolution(self.resolution))
        check_sampler(self.sampler)
        if self.frame is not None and not isinstance(self.frame, str):
            raise InvalidInput(f"frame must be a frame name or None, got {quote(self.frame)}")
        for name in ("self_collision", "manipulability", "convergence"):
            self._set(name, flag(getattr(self, name), name))
        if self.progress is not None:
            self._set("progress", flag(self.progress, "progress (or None)"))
        choice(self.orientation_mode, "orientation_mode", ORIENTATION_MODES)
        if self.task is not None:
            choice(self.task, "task", tuple(TASK_ROWS))
        if self.min_manipulability is not None:
            self._set("min_manipulability", self._threshold())

    def _set(self, name: str, value: Any) -> None:
        object.__setattr__(self, name, value)

    def _threshold(self) -> float:
        """``min_manipulability`` as a float, checked."""
        try:
            value = number(self.min_manipulability, "min_manipulability", minimum=0.0)
        except InvalidInput:
            raise InvalidInput(
                f"min_manipulability must be a non-negative number, "
                f"got {quote(self.min_manipulability)}"
            ) from None
        if not self.manipulability:
            raise InvalidInput("min_manipulability needs manipulability=True")
        return value

    def replace(self, **changes: Any) -> WorkspaceOptions:
        """A copy with some fields changed.

        Raises:
            InvalidInput: an unknown field (the valid ones are listed) or a bad value.
        """
        names = [f.name for f in dataclasses.fields(self)]
        unknown = [k for k in changes if k not in names]
        if unknown:
            raise InvalidInput(
                f"unknown workspace option(s) {', '.join(unknown)} (valid: {', '.join(names)})"
            )
        return dataclasses.replace(self, **changes)


class _Histogram:
    """Streaming histogram on ``[0, hi)``, ``hi`` a power of two that doubles (bins merged in
    pairs) as larger values arrive: the bins are exact and do not depend on the chunking."""

    def __init__(self, bins: int = HISTOGRAM_BINS) -> None:
        self.bins = bins
        self.hi: float | None = None
        self.counts = np.zeros(bins, dtype=np.int64)

    def add(self, w: FloatArray) -> None:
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
        if self.hi is None:
            return None
        return self.counts.copy(), np.linspace(0.0, self.hi, self.bins + 1)


class _Accumulator:
    """The dense per-cell state of one run."""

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
        occ = (self.counts > 0).reshape(self.grid.shape)
        row = _row(occ, self.grid, samples, None)
        reached = self.reached()
        if reached is not None and self.bins is not None and row.occupied:
            mean = float(reached.sum()) / (row.occupied * self.bins.n)
            dex = int(np.count_nonzero(reached == self.bins.n))
            row = dataclasses.replace(row, mean_index=mean, dexterous=dex)
        return row


def _row(occ: np.ndarray, grid: Grid, samples: int, previous: float | None) -> ConvergenceRow:
    n = int(np.count_nonzero(occ))
    nb = int(np.count_nonzero(face_boundary(occ))) if n else 0
    volume = (n - 0.5 * nb) * grid.cell
    change = None
    if previous is not None and volume > 0:
        change = (volume - previous) / volume
    return ConvergenceRow(samples, grid.resolution, volume, n, nb, change)


def _chain(rows: list[ConvergenceRow]) -> list[ConvergenceRow]:
    """The rows with ``change`` filled in from the previous row."""
    out: list[ConvergenceRow] = []
    for r in rows:
        prev = out[-1].volume if out else None
        change = (r.volume - prev) / r.volume if prev is not None and r.volume > 0 else None
        out.append(dataclasses.replace(r, change=change))
    return out


def _progress(show: bool | None, total: int, label: str) -> Any:
    if show is None:
        show = bool(getattr(sys.stderr, "isatty", lambda: False)())
    if not show:
        return None
    try:
        from tqdm import tqdm
    except ImportError:
        return None
    return tqdm(total=total, unit="cfg", unit_scale=True, desc=label, file=sys.stderr, leave=False)


def _hull(points: FloatArray) -> float:
    """Convex-hull measure (area in 2-D, volume in 3-D); 0 for degenerate point sets."""
    from scipy.spatial import ConvexHull, QhullError

    if points.shape[0] <= points.shape[1]:
        return 0.0
    try:
        return float(ConvexHull(points).volume)
    except (QhullError, ValueError):
        return 0.0


def _versions() -> dict[str, str]:
    import pinocchio
    import scipy

    from manip import __version__

    return {
        "manip": __version__,
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "pinocchio": pinocchio.__version__,
    }


def chunk_bytes(rows: int, nv: int) -> float:
    """Bytes of one chunk's arrays: configurations, poses, Jacobians, manipulability, indices
    (measured ≈ 190 + 80 nv per configuration: 670 for the PUMA 560, 750 for the Panda;
    8 (32 + 12 nv) is counted)."""
    return 8.0 * rows * (32 + 12 * nv)


def _check_budget(
    robot: Robot, options: WorkspaceOptions, radius: float, dim: int, bins: OrientationBins | None
) -> float:
    """Refuse a run over the limits in force: its samples (time: the draws are chunked, so
    memory does not grow with them) and its memory (the dense grids of
    :func:`~manip.workspace.grid.memory_estimate`, one chunk, the kept points).

    Returns:
        The bytes needed without the optional r/2 grid.

    Raises:
        ResourceLimitExceeded: over a limit (the message gives the estimate and the limit).
    """
    require_count(options.samples, "workspace samples")
    nbins = bins.n if bins is not None else 0
    cells = grid_cells(radius, options.resolution, dim)
    rows = min(options.samples, options.chunk)
    kept = min(options.samples, options.keep_points)
    need = memory_estimate(cells, 0, nbins, dim) + chunk_bytes(rows, robot.nv)
    need += 16.0 * kept * (4 + robot.nq)  # kept points, configurations, manipulability
    with_bins = f" with {nbins:,} orientation bins" if nbins else ""
    require_memory(
        need,
        f"a workspace grid of ≈ {format_count(cells)} cells of {options.resolution:g} m over a "
        f"reach of {radius:.3g} m{with_bins}",
    )
    return need


def compute_workspace(
    robot: Robot | str, options: WorkspaceOptions | None = None, **overrides: Any
) -> WorkspaceResult:
    """Sample the workspace of a frame: volume, extents, dexterity and per-voxel maps.

    Configurations are drawn in chunks (:mod:`manip.workspace.sampling`), optionally filtered
    (self-collision, then minimum manipulability), and pushed through the batch kinematics
    (:func:`manip.kinematics.jacobians.poses_and_jacobians`, or :func:`manip.kinematics.fk_batch`
    without
    manipulability). Each chunk is binned into dense grids sized beforehand from a reach bound
    (:mod:`manip.workspace.grid`) and then dropped, so memory does not grow with ``samples``:
    the grids (≈ 110 MB for the Panda at 2 cm) plus one chunk's arrays (measured: 10 M Panda
    samples at 2 cm peak at ≈ 130 MiB traced, the result's per-voxel maps included).

    Before anything is allocated the request is checked against the limits in force
    (:mod:`manip.safety.budget`): ``samples`` against the sample limit (they cost time), and
    against the memory limit the grids (:func:`~manip.workspace.grid.memory_estimate` of the
    cells :func:`~manip.workspace.grid.grid_cells` gives for the reach bound and the
    resolution, with the orientation bins), one chunk (:func:`chunk_bytes`) and the kept
    points (16 × (4 + nq) bytes each).

    Definitions:

    * **volume** (area for planar arms): ``(occupied − ½ boundary) × cell``. A cell is
      occupied when a kept sample's frame origin falls in it; a boundary cell is an occupied
      cell with an empty face neighbour. Surface cells are on average half inside the
      workspace, so counting them half removes the first-order discretisation error of the
      plain count (``volume_occupied``, an overestimate by ≈ ¾ × surface × r). Undersampling
      (empty cells inside) biases it low; the convergence table shows both effects.
    * **volume_error**: the discretisation error to expect of ``volume``:
      :data:`ERROR_FACTOR_3D` × boundary cells × cell (≈ 0.15 × surface × r; 0.25 × perimeter
      × r in 2-D), the bound the analytic tests hold the estimate to. Undersampling comes on
      top (see the convergence table).
    * **hull_volume**: scipy's ``ConvexHull`` of one sample per boundary cell (the one farthest
      from the grid's centre): the hull of the reached positions to within one cell, and like
      any hull of samples a lower bound of the true hull; the cell estimate can exceed it by
      up to ``volume_error``.
    * **max_reach / min_reach**: extreme distances of the frame origin from the base origin
      over the kept samples (in the XY plane for planar arms).
    * **reachability index** of a cell: the fraction of the orientation bins reached by its
      samples (:mod:`manip.workspace.orientation`); **dexterous** cells reach every bin, and
      ``dexterous_volume`` counts them like ``volume`` does. Finite sampling leaves bins
      empty, so the index converges from below.
    * **manipulability**: ``√det(J Jᵀ)`` of the task Jacobian (rows of
      :data:`~manip.kinematics.jacobians.TASK_ROWS`), per cell mean and maximum and a histogram.
    * **joint-limit margin** of a cell: the largest, over its samples, of the minimum over the
      limited joints of ``min(q − lower, upper − q) / (½ range)``: 1 when some sample there
      has every joint at mid-range, 0 when every sample has a joint at a limit.
    * **convergence**: the estimate after N/16, N/8, N/4, N/2 and N draws at r, and with all
      draws at 2r (cells pooled), r and r/2 (a one-byte occupancy grid kept alongside, when
      it fits in :data:`FINE_CELLS_LIMIT` cells and the memory limit), with the relative
      changes.

    Args:
        robot: The robot (or a spec for :func:`manip.load`).
        options: The settings (default :class:`WorkspaceOptions()`).
        **overrides: Fields of :class:`WorkspaceOptions` to change.

    Returns:
        The :class:`~manip.workspace.result.WorkspaceResult`; the same options give the same
        numbers.

    Raises:
        InvalidInput: a bad option (named), or a joint that cannot be sampled.
        ResourceLimitExceeded: more samples or memory than the limits in force allow (the
            message gives the estimate and the limit).
        FrameNotFound: unknown frame.
    """
    from manip.kinematics import fk_batch
    from manip.kinematics.jacobians import poses_and_jacobians
    from manip.model.robot import load
    from manip.singularity import default_task, is_planar

    start = time.perf_counter()
    timing = {"sampling": 0.0, "collision": 0.0, "kinematics": 0.0, "accumulate": 0.0}
    robot = load(robot) if not isinstance(robot, Robot) else robot
    options = (options or WorkspaceOptions()).replace(**overrides)
    frame = options.frame or robot.tool_frame
    fid = robot.frame_id(frame)
    space = joint_space(robot)
    planar = is_planar(robot, frame)
    dim = 2 if planar else 3
    task = options.task or default_task(robot, frame)
    rows = list(TASK_ROWS[task])
    all_rows = rows == list(range(6))
    bins = (
        orientation_bins(options.orientation_bins, options.orientation_mode, planar=planar)
        if options.orientation_bins is not None
        else None
    )
    centre, radius = reach_bound(robot, fid)
    radius = max(radius, options.resolution)
    need = _check_budget(robot, options, radius, dim, bins)
    grid = make_grid(centre, radius, options.resolution, dim)
    fine = grid.refined(2) if options.convergence else None
    if fine is not None and (
        fine.size > FINE_CELLS_LIMIT or need + fine.size > current_limits().memory
    ):
        fine = None  # the r/2 column of the convergence table is optional
    margin_on = bool(space.limited.any())
    acc = _Accumulator(grid, fine, bins, options.manipulability, margin_on)
    hist = _Histogram() if options.manipulability else None

    pool_ = None
    if options.self_collision and len(robot.collision_model.collisionPairs) > 0:
        import pinocchio as pin

        pool_ = pin.GeometryPool(robot.model, robot.collision_model, 1)

    n = options.samples
    marks = [max(1, n >> k) for k in (4, 3, 2, 1)] if options.convergence else []
    marks = sorted(set(m for m in marks if m < n))
    rejected = {"self_collision": 0, "min_manipulability": 0}
    kept_total = 0
    keep_p: list[FloatArray] = []
    keep_q: list[FloatArray] = []
    keep_w: list[FloatArray] = []
    kept_points = 0
    by_samples: list[ConvergenceRow] = []
    drawn = 0
    bar = _progress(options.progress, n, f"workspace {robot.name}")
    sizes = chunk_sizes(n, options.chunk, marks)
    draws = chunk_sizes(n, options.chunk, marks)  # the same sizes again, for the stream
    stream = unit_stream(space.dim, draws, seed=options.seed, sampler=options.sampler, total=n)
    try:
        for m in sizes:
            t0 = time.perf_counter()
            Q = space.configurations(next(stream))
            t1 = time.perf_counter()
            timing["sampling"] += t1 - t0
            if pool_ is not None:
                import pinocchio as pin

                hit = np.asarray(pin.computeCollisionsInParallel(1, pool_, Q.T, True), dtype=bool)
                if hit.any():
                    rejected["self_collision"] += int(hit.sum())
                    Q = Q[~hit]
                t0 = time.perf_counter()
                timing["collision"] += t0 - t1
                t1 = t0
            w = None
            if options.manipulability:
                T, J = poses_and_jacobians(robot, Q, frame)
                w = manipulability(J if all_rows else J[:, rows])
                if options.min_manipulability is not None:
                    ok = w >= options.min_manipulability
                    if not ok.all():
                        rejected["min_manipulability"] += int((~ok).sum())
                        T, Q, w = T[ok], Q[ok], w[ok]
            else:
                T = fk_batch(robot, Q, frame)
            t2 = time.perf_counter()
            timing["kinematics"] += t2 - t1
            margin = joint_limit_margin(space, Q) if margin_on else None
            acc.add(T, w, margin)
            if hist is not None and w is not None:
                hist.add(w)
            if kept_points < options.keep_points and Q.shape[0]:
                take = min(options.keep_points - kept_points, Q.shape[0])
                keep_p.append(T[:take, :3, 3].copy())
                keep_q.append(Q[:take].copy())
                if w is not None:
                    keep_w.append(w[:take].copy())
                kept_points += take
            kept_total += Q.shape[0]
            drawn += m
            if drawn in marks or (options.convergence and drawn == n):
                by_samples.append(acc.row(drawn))
            timing["accumulate"] += time.perf_counter() - t2
            if bar is not None:
                bar.update(m)
    finally:
        if bar is not None:
            bar.close()

    t_finish = time.perf_counter()
    occ = (acc.counts > 0).reshape(grid.shape)
    boundary = face_boundary(occ)
    n_occ = int(np.count_nonzero(occ))
    n_bnd = int(np.count_nonzero(boundary))
    measure = (n_occ - 0.5 * n_bnd) * grid.cell
    hull = _hull(acc.rep[boundary.reshape(-1)].astype(float))

    convergence = None
    if options.convergence:
        by_samples = _chain(by_samples)
        coarse = Grid(grid.origin, 2 * grid.resolution, tuple(s // 2 for s in grid.shape))
        by_res = [_row(pool(occ, 2), coarse, n, None), by_samples[-1]]
        if fine is not None and acc.fine_occ is not None:
            by_res.append(_row(acc.fine_occ.reshape(fine.shape), fine, n, None))
        by_res = _chain(by_res)
        convergence = Convergence(
            by_samples=by_samples,
            by_resolution=by_res,
            samples_change=by_samples[-1].change if len(by_samples) > 1 else None,
            resolution_change=by_res[-1].change if len(by_res) == 3 else by_res[1].change,
        )

    counts = acc.counts.reshape(grid.shape)
    empty = counts == 0
    w_mean = w_max = None
    if acc.wsum is not None and acc.wmax is not None:
        with np.errstate(invalid="ignore", divide="ignore"):
            w_mean = (acc.wsum / acc.counts).reshape(grid.shape)
        w_max = acc.wmax.reshape(grid.shape).copy()
        w_mean[empty] = np.nan
        w_max[empty] = np.nan
    margin_map = None
    if acc.margin is not None:
        margin_map = acc.margin.reshape(grid.shape).copy()
        margin_map[empty] = np.nan
    reach_map = None
    dex_cells = dex_measure = None
    reached = acc.reached()
    if bins is not None and reached is not None:
        reach_map = (reached / bins.n).reshape(grid.shape)
        reach_map[empty] = np.nan
        dex = (reached == bins.n).reshape(grid.shape)
        dex_cells = int(np.count_nonzero(dex))
        dex_measure = (dex_cells - 0.5 * np.count_nonzero(face_boundary(dex))) * grid.cell
        acc.flags = None

    if planar:
        plane_z = float(acc.lo[2]) if math.isfinite(acc.lo[2]) else 0.0
        grid = dataclasses.replace(grid, plane_z=plane_z)
    any_kept = kept_total > 0
    extents: dict[str, float | None] = {}
    for i, axis in enumerate("xyz"):
        extents[f"{axis}_min"] = float(acc.lo[i]) if any_kept else None
        extents[f"{axis}_max"] = float(acc.hi[i]) if any_kept else None
    extents["height_range"] = float(acc.hi[2] - acc.lo[2]) if any_kept else None

    settings: dict[str, Any] = dataclasses.asdict(options)
    settings.update(
        {
            "frame": frame,
            "task": task,
            "planar": planar,
            "orientation": bins.describe() if bins is not None else None,
            "orientation_bins_actual": bins.n if bins is not None else None,
            "reach_bound": {"centre": [float(v) for v in centre], "radius": float(radius)},
            "fine_grid": fine is not None,
            "versions": _versions(),
        }
    )
    settings.pop("progress", None)

    nq = robot.nq
    points = np.concatenate(keep_p) if keep_p else np.zeros((0, 3))
    point_q = np.concatenate(keep_q) if keep_q else np.zeros((0, nq))
    point_w = None
    if options.manipulability:
        point_w = np.concatenate(keep_w) if keep_w else np.zeros(0)
    timing["finish"] = time.perf_counter() - t_finish
    timing["total"] = time.perf_counter() - start
    return WorkspaceResult(
        robot=robot.name,
        frame=frame,
        settings=settings,
        samples=n,
        samples_kept=kept_total,
        rejected=rejected,
        planar=planar,
        resolution=options.resolution,
        volume=None if planar else measure,
        area=measure if planar else None,
        volume_occupied=n_occ * grid.cell,
        volume_error=(ERROR_FACTOR_2D if planar else ERROR_FACTOR_3D) * n_bnd * grid.cell,
        hull_volume=None if planar else hull,
        hull_area=hull if planar else None,
        max_reach=acc.reach[1] if any_kept else None,
        min_reach=acc.reach[0] if any_kept else None,
        extents=extents,
        occupied_voxels=n_occ,
        boundary_voxels=n_bnd,
        convergence=convergence,
        grid=grid,
        counts=counts,
        manipulability_mean=w_mean,
        manipulability_max=w_max,
        margin=margin_map,
        reachability=reach_map,
        orientation_bins=bins.n if bins is not None else None,
        orientation=bins.describe() if bins is not None else None,
        dexterous_voxels=dex_cells,
        dexterous_volume=None if planar else dex_measure,
        dexterous_area=dex_measure if planar else None,
        task=task if options.manipulability else None,
        histogram=hist.result() if hist is not None else None,
        points=points,
        point_q=point_q,
        point_manipulability=point_w,
        timing=timing,
    )
