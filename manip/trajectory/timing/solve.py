""":func:`time_optimal`: the fastest timing ``s(t)`` of a geometric path under joint limits.

The steps: the grid and the path's derivatives on it (:mod:`.grid`), the limits as rows
linear in ``x = ṡ²`` and ``u = s̈`` (:mod:`.constraints`, torques by :mod:`.torque`), the two
reachability passes (:mod:`.compiled` when a C compiler builds them, else :mod:`.passes`),
with ``dense`` the limits between grid points (:mod:`.dense`, :mod:`.peaks`, :mod:`.check`)
enforced by cuts where they break (:mod:`.tighten`), and the timing law (``s(t)`` quadratic
on each interval). Bad input raises; a problem no timing can meet is a status on the result
(:attr:`TimeOptimalResult.feasible`), or :class:`~manip.errors.TimingInfeasible` with
``strict=True``.

Jerk. A TOPP timing has constant ``s̈`` on each interval, so ``s⃛`` is zero inside the intervals
and undefined (impulsive) at the grid points: the jerk that :class:`TimeParameterized` reports
there is ``q''' ṡ³ + 3 q'' ṡ s̈`` inside an interval and meaningless across the joints. Jerk
limits are not part of the problem; use :mod:`manip.trajectory.optimize` for jerk-limited
motion.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import replace
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput, TimingInfeasible
from manip.spatial import FloatArray
from manip.trajectory.base import Limits, PiecewisePolynomial, TimeParameterized, Trajectory
from manip.trajectory.timing.check import Check, verify
from manip.trajectory.timing.compiled import call_dense, call_passes, compiled_passes
from manip.trajectory.timing.constraints import (
    SCHEMES,
    active_limits,
    limit_rows,
    limit_usage,
    velocity_bounds,
)
from manip.trajectory.timing.dense import DenseRows, interval_rows
from manip.trajectory.timing.grid import check_grid, sample_path
from manip.trajectory.timing.passes import Infeasibility, Passes, numpy_passes, stage_slabs
from manip.trajectory.timing.peaks import Peaks, numpy_peaks
from manip.trajectory.timing.result import TimeOptimalResult
from manip.trajectory.timing.tighten import MAX_CUTS, TOL, Tightened, refine, tighten
from manip.validate import choice, flag, number

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = ["BACKENDS", "time_optimal", "stalls", "with_interior", "pass_solver"]

#: Valid ``backend`` values: ``"auto"``, ``"compiled"`` (C passes), ``"numpy"``.
BACKENDS = ("auto", "compiled", "numpy")


def time_optimal(
    path: Trajectory,
    limits: Limits,
    *,
    robot: Robot | None = None,
    grid: int | ArrayLike | None = None,
    payload: Any = None,
    scheme: str = "interpolation",
    start_speed: float = 0.0,
    end_speed: float = 0.0,
    backend: str = "auto",
    dense: bool = True,
    strict: bool = False,
) -> TimeOptimalResult:
    """The fastest timing ``s(t)`` of a path under velocity, acceleration and torque limits.

    Args:
        path: The geometric path ``q(s)`` as a trajectory in its parameter ``s`` (for
            instance :func:`~manip.trajectory.timing.chord_length_path` of waypoints, or any
            generator's output read as a function of ``s``); ``s`` runs over
            ``[0, path.duration]``.
        limits: Joint limits; velocity and acceleration limits are used, and torque limits
            (``limits.effort``) when ``robot`` is given. Position and jerk limits are not part
            of a timing problem (the path is fixed; jerk is impulsive, see the module notes).
        robot: The robot, for torque limits (inverse dynamics by Pinocchio).
        grid: Number of grid intervals (default :data:`~manip.trajectory.timing.DEFAULT_GRID`),
            or the grid's ``s`` values (from 0 to ``path.duration``; the path's corners are
            added, and with ``dense`` all breakpoints of a piecewise polynomial path).
        payload: Payload for the torques (:class:`manip.dynamics.Payload`, or a
            :class:`pinocchio.Inertia` in the tool frame).
        scheme: ``"interpolation"`` (limits at both ends of each interval) or
            ``"collocation"`` (at the start of each interval only).
        start_speed: Path speed ``ṡ`` at the start (0: at rest).
        end_speed: Path speed ``ṡ`` at the end (0: at rest).
        backend: ``"auto"`` (the compiled passes when a C compiler builds them, else numpy),
            ``"compiled"`` (raise without them) or ``"numpy"``.
        dense: Make the velocity, acceleration and torque limits hold between the grid
            points too. The grid solution meets them at the grid points only; between them
            ``q̈ = q' s̈ + q'' ṡ²`` bulges by ``O(Δ²)``. With ``dense`` every limit is followed
            inside every interval; where one breaks, the limit at that point goes into that
            interval's stage as a cut and the passes run again (:mod:`.tighten`), so the
            timing slows down only where a limit was crossed. A uniform factor closes what
            the cuts leave (:attr:`TimeOptimalResult.slowdown`, typically ≤ 1 + 1e-5; it
            scales a start or end speed too). The result is the optimum of the problem with
            the limits everywhere and ``s̈`` constant on each grid interval, to about that
            factor; what it costs against the grid optimum, and how long it takes, is in
            ``benchmarks/README.md``. Where the cuts would bring the timing to rest inside the
            path (which a coarse grid can), the grid solution is slowed down uniformly
            instead. ``False`` keeps the grid solution (what TOPP-RA returns for the same
            grid).
        strict: Raise :class:`~manip.errors.TimingInfeasible` when no timing meets the limits
            instead of returning an infeasible result.

    Returns:
        The :class:`TimeOptimalResult`; when no timing meets the limits its ``feasible`` is
        False, ``status`` and ``reason`` say why and ``s_infeasible`` where.

    Raises:
        InvalidInput: bad arguments, or no finite limit on a moving joint.
        TimingInfeasible: ``strict=True`` and no timing meets the limits (the message says
            where).
        ResourceLimitExceeded: more grid points than the sample limit, or their arrays
            (:func:`~manip.trajectory.timing.grid_bytes`) over the memory limit; checked before
            the grid is made.
        CompilerNotFound, CompilationFailed: ``backend="compiled"`` without the compiled
            passes.
    """
    started = time.perf_counter()
    if not isinstance(path, Trajectory):
        raise InvalidInput(
            f"path must be a Trajectory (q as a function of s), got {type(path).__name__}"
        )
    if not isinstance(limits, Limits):
        raise InvalidInput(f"limits must be a Limits, got {type(limits).__name__}")
    if limits.dof != path.dof:
        raise InvalidInput(f"limits are for {limits.dof} joints, the path has {path.dof}")
    choice(scheme, "scheme", SCHEMES)
    choice(backend, "backend", BACKENDS)
    dense = flag(dense, "dense")
    strict = flag(strict, "strict")
    start_speed = number(start_speed, "start_speed", minimum=0.0)
    end_speed = number(end_speed, "end_speed", minimum=0.0)
    if robot is not None and robot.nv != path.dof:
        raise InvalidInput(f"{robot.name} has {robot.nv} joints, the path has {path.dof}")
    check_grid(path, grid, limits, robot, scheme, MAX_CUTS if dense else None)
    samples = sample_path(path, grid, breakpoints=dense)
    s = samples.s
    velocity = velocity_bounds(samples, limits)
    xv = velocity.xv
    rows, use_torque = limit_rows(
        path,
        samples,
        limits,
        robot=robot,
        payload=payload,
        has_velocity=bool(velocity.joints.size),
    )
    # a limit row that does not involve u or x (a joint at rest, no torque term) is either
    # always met or never
    slabs = stage_slabs(rows, np.diff(s), scheme)
    run, dense_solve, used = pass_solver(s, xv, start_speed**2, end_speed**2, backend)
    tightened, found = None, None
    if dense:
        between = interval_rows(
            path, samples, rows, velocity, limits, robot=robot, payload=payload, torque=use_torque
        )
        tightened, found = dense_solve(slabs, between)
        passes = tightened.passes
        if passes.failure is None and stalls(passes.x):
            # the cuts brought the greedy forward pass to rest inside the path (a coarse
            # grid can): the grid solution, slowed down uniformly, instead
            grid_passes = run(slabs)
            if grid_passes.failure is None and not stalls(grid_passes.x):
                peaks = numpy_peaks(between, grid_passes.x)
                found = verify(between, grid_passes.x, peaks, TOL)
                tightened = replace(tightened, passes=grid_passes, peaks=peaks, cuts=0)
                passes = grid_passes
    else:
        passes = run(slabs)
    with np.errstate(invalid="ignore"):
        max_sd = np.sqrt(np.concatenate([passes.static_hi, [xv[-1]]]))

    def infeasible(failure: Infeasibility) -> TimeOptimalResult:
        if strict:
            raise TimingInfeasible(failure.reason, failure.s)
        none = np.empty(0)
        return TimeOptimalResult(
            trajectory=None,
            duration=float("nan"),
            s=s,
            sd=none,
            sdd=none,
            t=none,
            controllable=passes.controllable,
            max_sd=max_sd,
            active=(),
            usage=none,
            compute_time=time.perf_counter() - started,
            scheme=scheme,
            torque=use_torque,
            backend=used,
            feasible=False,
            status=failure.kind,
            reason=failure.reason,
            s_infeasible=failure.s,
        )

    if passes.failure is not None:
        return infeasible(passes.failure)
    xs, K = passes.x, passes.controllable
    sd = np.sqrt(xs)
    delta = np.diff(s)
    speed_sum = sd[:-1] + sd[1:]
    if np.any(speed_sum <= 0):
        i = int(np.flatnonzero(speed_sum <= 0)[0])
        return infeasible(
            Infeasibility(
                "stalled",
                i,
                float(s[i]),
                f"the path cannot move on [{s[i]:.6g}, {s[i + 1]:.6g}] (zero speed at both "
                "ends of a grid interval: refine the grid)",
            )
        )
    dt = 2.0 * delta / speed_sum
    u = (xs[1:] - xs[:-1]) / (2.0 * delta)
    t = np.concatenate([[0.0], np.cumsum(dt)])
    coefficients = np.stack([u / 2.0, sd[:-1], s[:-1]])[:, :, None]
    timing = PiecewisePolynomial(t, coefficients, method="topp")
    trajectory = TimeParameterized(path, timing, method="time-optimal")

    usage_all, usage_labels = limit_usage(rows, xs, u, velocity, limits, scheme)
    if tightened is not None and tightened.peaks is not None:
        usage_all = with_interior(usage_all, usage_labels, between, tightened.peaks)
    usage, active = active_limits(usage_all, usage_labels)
    slowdown = 1.0
    if found is not None and found.worst > 1.0 - 1e-12:
        # what the cuts left (≈ TOL in need): a uniform factor, with 1e-12 for rounding
        slowdown = math.sqrt(found.worst) * (1.0 + 1e-12)
        if not math.isfinite(slowdown):
            return infeasible(
                Infeasibility(
                    "between-grid",
                    int(np.searchsorted(s, found.where, side="right") - 1),
                    found.where,
                    f"{found.label} cannot be met at s = {found.where:.6g}, between grid "
                    "points (refine the grid)",
                )
            )
        timing = timing.time_scaled(slowdown)
        trajectory = TimeParameterized(path, timing, method="time-optimal")
        t = t * slowdown
        sd = sd / slowdown
        u = u / slowdown**2
    return TimeOptimalResult(
        trajectory=trajectory,
        duration=float(t[-1]),
        s=s,
        sd=sd,
        sdd=u,
        t=t,
        controllable=K,
        max_sd=max_sd,
        active=active,
        usage=usage,
        compute_time=time.perf_counter() - started,
        scheme=scheme,
        torque=use_torque,
        backend=used,
        slowdown=slowdown,
        rounds=tightened.rounds if tightened is not None else 1,
        cuts=tightened.cuts if tightened is not None else 0,
    )


def stalls(x: FloatArray) -> bool:
    """Whether the speed is zero at both ends of some grid interval (``x = ṡ²``)."""
    return bool(np.any(np.sqrt(x[:-1]) + np.sqrt(x[1:]) <= 0))


def with_interior(
    usage: FloatArray, labels: list[str], rows: DenseRows, peaks: Peaks
) -> FloatArray:
    """Per interval and limit, the larger of the usage at the grid points and inside (the
    peaks of ``dense``; a velocity's ``|q'² x − v²/2| / (v²/2)`` read back as ``|q̇| / v``).

    Args:
        usage: :func:`~.constraints.limit_usage`'s columns, shape (N, n_limits).
        labels: Their labels.
        rows: The limits between grid points.
        peaks: The solution's peaks, shape (N, K).

    Returns:
        The combined usage, shape (N, n_limits).
    """
    out = usage.copy()
    where = {label: j for j, label in enumerate(labels)}
    inside = np.where(
        rows.upper, np.sqrt(np.clip(0.5 * (peaks.usage + 1.0), 0.0, None)), peaks.usage
    )
    for k, label in enumerate(rows.labels):
        j = where.get(label)
        if j is not None:
            out[:, j] = np.maximum(out[:, j], inside[:, k])
    return out


def pass_solver(
    s: FloatArray, xv: FloatArray, x_start: float, x_end: float, backend: str
) -> tuple[
    Callable[[tuple[FloatArray, ...]], Passes],
    Callable[[tuple[FloatArray, ...], DenseRows], tuple[Tightened, Check | None]],
    str,
]:
    """The passes on the chosen backend, as functions of the stage slabs: the backward
    (controllable sets) and forward (greedy) passes, and the dense loop around them
    (:mod:`.tighten`).

    Args:
        s: The grid, shape (N + 1,).
        xv: Velocity bounds on ``x = ṡ²``, shape (N + 1,).
        x_start: ``ṡ²`` at the start.
        x_end: ``ṡ²`` at the end.
        backend: ``"auto"``, ``"compiled"`` or ``"numpy"``.

    Returns:
        ``(solve, dense, backend used)``: ``solve(slabs)`` gives the
        :class:`~.passes.Passes`, ``dense(slabs, rows)`` the
        :class:`~.tighten.Tightened` passes and their :class:`~.dense.Check`
        (:func:`~.tighten.refine`); both raise InvalidInput when the limits leave the path
        speed unbounded.
    """
    fn = None if backend == "numpy" else compiled_passes(required=backend == "compiled")

    def bounded(passes: Passes) -> Passes:
        if passes.failure is None and not np.all(np.isfinite(passes.x)):
            raise InvalidInput(
                "the limits do not bound the path speed (give a finite velocity, acceleration "
                "or torque limit for a joint that moves)"
            )
        return passes

    def solve(slabs: tuple[FloatArray, ...]) -> Passes:
        if fn is None:
            return bounded(numpy_passes(slabs, s, xv, x_start, x_end))
        return bounded(call_passes(fn, slabs, s, xv, x_start, x_end))

    def loop(
        slabs: tuple[FloatArray, ...],
        rows: DenseRows,
        start: tuple[np.ndarray, tuple[FloatArray, ...]] | None,
    ) -> Tightened:
        if fn is None:
            out = tighten(solve, numpy_peaks, slabs, rows, start=start)
        else:
            out = call_dense(fn, slabs, s, xv, x_start, x_end, rows, start)
        bounded(out.passes)
        return out

    def dense(slabs: tuple[FloatArray, ...], rows: DenseRows) -> tuple[Tightened, Check | None]:
        return refine(loop, slabs, rows)

    return solve, dense, "numpy" if fn is None else "compiled"
