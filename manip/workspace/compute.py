"""``compute_workspace``: stream configurations through batch kinematics into dense grids.

The run: draw configurations chunk by chunk (:mod:`~manip.workspace.sampling`), drop those in
self-collision (the robot's :class:`~manip.model.collision.CollisionWorld`) or below a
manipulability, push the rest through the batch kinematics, bin them
(:mod:`~manip.workspace.accumulate`) and turn the grids into a
:class:`~manip.workspace.result.WorkspaceResult`.
"""

from __future__ import annotations

import dataclasses
import math
import sys
import time
from typing import Any

import numpy as np

from manip.errors import InvalidInput
from manip.kinematics.jacobians import TASK_ROWS
from manip.model.collision import CollisionWorld, robot_world
from manip.model.robot import Robot
from manip.safety import current_limits, require_count, require_memory
from manip.safety.budget import format_count
from manip.spatial import FloatArray
from manip.workspace.accumulate import (
    Accumulator,
    Histogram,
    chain_changes,
    convergence_row,
    counts_row,
    hull_measure,
)
from manip.workspace.estimate import VolumeEstimate, pool_blocks
from manip.workspace.grid import (
    Grid,
    face_boundary,
    grid_cells,
    make_grid,
    manipulability,
    memory_estimate,
    reach_bound,
)
from manip.workspace.options import WorkspaceOptions
from manip.workspace.orientation import OrientationBins, orientation_bins
from manip.workspace.result import Convergence, ConvergenceRow, WorkspaceResult
from manip.workspace.sampling import chunk_sizes, joint_limit_margin, joint_space, unit_stream

#: Largest r/2 occupancy grid (cells, one byte each) kept for the convergence table.
FINE_CELLS_LIMIT = 96 * 2**20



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


def _versions() -> dict[str, str]:
    import pinocchio
    import scipy

    from manip.version import __version__

    return {
        "manip": __version__,
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "pinocchio": pinocchio.__version__,
    }


def _self_collision_world(robot: Robot) -> CollisionWorld | None:
    """The robot's collision world without obstacles, or ``None`` when it checks no pair."""
    world = robot_world(robot)
    return world if world.pairs > 0 else None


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
    cap = options.sample_cap
    require_count(cap, "workspace samples")
    nbins = bins.n if bins is not None else 0
    cells = grid_cells(radius, options.resolution, dim)
    rows = min(cap, options.chunk)
    kept = min(cap, options.keep_points)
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
    robot: Robot, options: WorkspaceOptions | None = None, **overrides: Any
) -> WorkspaceResult:
    """Sample the workspace of a frame: volume, extents, dexterity and per-voxel maps.

    Configurations are drawn in chunks (:mod:`manip.workspace.sampling`), optionally filtered
    (self-collision in the robot's :class:`~manip.model.collision.CollisionWorld`, then minimum
    manipulability), and pushed through the batch kinematics
    (:func:`manip.kinematics.jacobians.poses_and_jacobians`, or
    :func:`manip.kinematics.fk_batch` without manipulability). Each chunk is binned into dense
    grids sized beforehand from a reach bound (:mod:`manip.workspace.grid`,
    :mod:`manip.workspace.accumulate`) and then dropped, so memory does not grow with ``samples``:
    the grids (≈ 110 MB for the Panda at 2 cm) plus one chunk's arrays (measured: 10 M Panda
    samples at 2 cm peak at ≈ 130 MiB traced, the result's per-voxel maps included).

    Before anything is allocated the request is checked against the limits in force
    (:mod:`manip.safety.budget`): ``samples`` against the sample limit (they cost time), and
    against the memory limit the grids (:func:`~manip.workspace.grid.memory_estimate` of the
    cells :func:`~manip.workspace.grid.grid_cells` gives for the reach bound and the
    resolution, with the orientation bins), one chunk (:func:`chunk_bytes`) and the kept
    points (16 × (4 + nq) bytes each).

    Definitions:

    * **volume** (area for planar arms): the per-cell sample counts' estimate of
      :func:`~manip.workspace.estimate.estimate_volume`, corrected for under-sampling. A cell
      is occupied when a kept sample's frame origin falls in it; a boundary cell is an
      occupied cell with an empty face neighbour. The plain estimate,
      ``occupancy_estimate = (occupied − ½ boundary) × cell``, counts surface cells half
      (they are on average half inside), but every empty cell inside as outside, so it falls
      far below the truth where the arm samples its workspace sparsely; the corrected one
      counts the interior of the workspace whole and measures its sparse surface layer by
      the ratio of the samples to the local density. With enough samples the two agree.
    * **volume_error**: its error bar, ``discretisation_error + sampling_error``: the
      discretisation error of the cells measured by occupancy (0.25 × their boundary cells ×
      cell), the density ratio's 2σ and model error, and the change from N/2 to N samples
      (:attr:`~manip.workspace.result.WorkspaceResult.last_change`). The analytic tests
      (annulus, limited planar arm, spherical shell, cylinder) hold the truth inside it.
    * **tolerance** (optional, with ``max_samples`` and ``max_time``): draw ``samples``, then
      keep doubling the count (one stream: the configurations are those of a run with the
      final count) until the estimate moved by at most ``tolerance`` (relative) since the
      previous count and its own sampling error is within it too (``converged=True``,
      ``stopped_by="tolerance"``), or a cap stops it (``converged=False``, ``stopped_by``
      the cap, ``last_change`` the last change).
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
    * **convergence**: the estimate after N/16, N/8, N/4, N/2 and N draws at r (with a
      tolerance: at every doubling too), and with all draws at 2r (counts pooled), r and r/2
      (a one-byte occupancy grid kept alongside, when it fits in :data:`FINE_CELLS_LIMIT`
      cells and the memory limit: its plain estimate), with the relative changes.

    Args:
        robot: The robot (:func:`manip.load` makes one from a name or a file).
        options: The settings (default :class:`WorkspaceOptions()`).
        **overrides: Fields of :class:`WorkspaceOptions` to change.

    Returns:
        The :class:`~manip.workspace.result.WorkspaceResult`; the same options give the same
        numbers.

    Raises:
        InvalidInput: ``robot`` is not a Robot (a name is refused: load it first), a bad
            option (named), or a joint that cannot be sampled.
        ResourceLimitExceeded: more samples (``max_samples`` with a tolerance) or memory
            than the limits in force allow (the message gives the estimate and the limit).
        FrameNotFound: unknown frame.
    """
    from manip.kinematics import fk_batch
    from manip.kinematics.jacobians import poses_and_jacobians
    from manip.singularity import default_task, is_planar

    start = time.perf_counter()
    timing = {"sampling": 0.0, "collision": 0.0, "kinematics": 0.0, "accumulate": 0.0}
    if not isinstance(robot, Robot):
        raise InvalidInput(
            f"compute_workspace takes a Robot (manip.load(...) makes one), "
            f"got {type(robot).__name__}"
        )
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
    acc = Accumulator(grid, fine, bins, options.manipulability, margin_on)
    hist = Histogram() if options.manipulability else None
    world = _self_collision_world(robot) if options.self_collision else None

    n = options.samples
    cap = options.sample_cap
    tol = options.tolerance
    marks = [max(1, n >> k) for k in ((4, 3, 2, 1) if options.convergence else (1,))]
    checkpoints = sorted({m for m in marks if m < n} | set(_doublings(n, cap)))
    stops = set(checkpoints)
    rejected = {"self_collision": 0, "min_manipulability": 0}
    kept_total = 0
    keep_p: list[FloatArray] = []
    keep_q: list[FloatArray] = []
    keep_w: list[FloatArray] = []
    kept_points = 0
    rows_n: list[ConvergenceRow] = []
    estimates: list[VolumeEstimate] = []
    stopped_by: str | None = None
    drawn = 0
    bar = _progress(options.progress, cap, f"workspace {robot.name}")
    sizes = chunk_sizes(cap, options.chunk, checkpoints)
    draws = chunk_sizes(cap, options.chunk, checkpoints)  # the same sizes, for the stream
    stream = unit_stream(space.dim, draws, seed=options.seed, sampler=options.sampler, total=cap)
    t_loop = time.perf_counter()
    try:
        for m in sizes:
            t0 = time.perf_counter()
            Q = space.configurations(next(stream))
            t1 = time.perf_counter()
            timing["sampling"] += t1 - t0
            if world is not None:
                Q, hits = world.collision_free(Q)
                rejected["self_collision"] += hits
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
            t3 = time.perf_counter()
            timing["accumulate"] += t3 - t2
            if bar is not None:
                bar.update(m)
            if drawn in stops:
                row, est = acc.estimate_row(drawn)
                rows_n.append(row)
                estimates.append(est)
                timing["estimate"] = timing.get("estimate", 0.0) + time.perf_counter() - t3
                if tol is not None and drawn >= n and _stable(estimates, tol):
                    stopped_by = "tolerance"
                    break
            if tol is not None and options.max_time is not None and drawn < cap:
                if _out_of_time(options.max_time, start, t_loop, drawn, drawn in stops,
                                _next(checkpoints, drawn)):
                    stopped_by = "max_time"
                    break
    finally:
        if bar is not None:
            bar.close()
    if tol is not None and stopped_by is None:
        stopped_by = "max_samples"
    if not rows_n or rows_n[-1].samples != drawn:  # a time cap cut a round
        row, est = acc.estimate_row(drawn)
        rows_n.append(row)
        estimates.append(est)
    by_samples = chain_changes(rows_n)
    final = estimates[-1]
    last_change = by_samples[-1].change
    step = abs(final.volume - estimates[-2].volume) if len(estimates) > 1 else 0.0
    sampling_error = final.sampling_error + step
    n = drawn

    t_finish = time.perf_counter()
    occ = (acc.counts > 0).reshape(grid.shape)
    boundary = face_boundary(occ)
    n_occ = final.occupied
    n_bnd = final.boundary
    measure = final.volume
    hull = hull_measure(acc.rep[boundary.reshape(-1)].astype(float))

    convergence = None
    if options.convergence:
        coarse = Grid(grid.origin, 2 * grid.resolution, tuple(s // 2 for s in grid.shape))
        pooled = pool_blocks(acc.counts.reshape(grid.shape), 2)
        by_res = [counts_row(pooled, coarse, n), by_samples[-1]]
        del pooled
        if fine is not None and acc.fine_occ is not None:
            by_res.append(convergence_row(acc.fine_occ.reshape(fine.shape), fine, n, None))
        by_res = chain_changes(by_res)
        if len(by_res) == 3:  # r/2 has occupancy only (no counts): compare like with like
            fine_row, at_r = by_res[2], by_res[1]
            change = None
            if fine_row.volume > 0 and at_r.occupancy is not None:
                change = (fine_row.volume - at_r.occupancy) / fine_row.volume
            by_res[2] = dataclasses.replace(fine_row, change=change)
        convergence = Convergence(
            by_samples=by_samples,
            by_resolution=by_res,
            samples_change=by_samples[-1].change if len(by_samples) > 1 else None,
            # the corrected estimates at 2r and r (r/2 is plain occupancy, see above)
            resolution_change=by_res[1].change,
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
        volume_error=final.discretisation_error + sampling_error,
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
        occupancy_estimate=final.occupancy,
        discretisation_error=final.discretisation_error,
        sampling_error=sampling_error,
        last_change=last_change,
        estimate_parts={
            "block": float(final.block),
            "interior": final.interior,
            "ratio": final.ratio,
            "measured": final.measured,
        },
        tolerance=tol,
        converged=None if tol is None else stopped_by == "tolerance",
        stopped_by=stopped_by,
    )


def _doublings(n: int, cap: int) -> list[int]:
    """``n, 2n, 4n, …`` below ``cap``, and ``cap``: the counts a run with a tolerance checks
    (``[n]`` without one, when ``cap == n``)."""
    out = [n]
    while 2 * out[-1] < cap:
        out.append(2 * out[-1])
    if out[-1] < cap:
        out.append(cap)
    return out


def _next(checkpoints: list[int], drawn: int) -> int:
    """The first checkpoint after ``drawn``."""
    return next(c for c in checkpoints if c > drawn)


def _stable(estimates: list[VolumeEstimate], tol: float) -> bool:
    """Whether the last estimate moved by at most ``tol`` (relative) from the one before
    and its own sampling error is within ``tol`` × it too."""
    if len(estimates) < 2:
        return False
    last, before = estimates[-1], estimates[-2]
    if last.volume <= 0:
        return before.volume <= 0
    return (
        abs(last.volume - before.volume) <= tol * last.volume
        and last.sampling_error <= tol * last.volume
    )


def _out_of_time(
    budget: float, start: float, t_loop: float, drawn: int, at_checkpoint: bool, upcoming: int
) -> bool:
    """Whether a run with a time cap of ``budget`` [s] should stop after ``drawn`` draws:
    it is past the cap, or at a checkpoint the next round (to ``upcoming`` draws, at the
    rate so far) would take it past."""
    now = time.perf_counter()
    if now - start >= budget:
        return True
    if not at_checkpoint:
        return False
    rate = (now - t_loop) / drawn
    return now - start + rate * (upcoming - drawn) > budget
