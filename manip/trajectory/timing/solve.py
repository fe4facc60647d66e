""":func:`time_optimal`: the fastest timing ``s(t)`` of a geometric path under joint limits.

The steps: the grid and the path's derivatives on it (:mod:`.grid`), the limits as rows
linear in ``x = ṡ²`` and ``u = s̈`` (:mod:`.constraints`, torques by :mod:`.torque`), the two
reachability passes (:mod:`.compiled` when a C compiler builds them, else :mod:`.passes`),
the timing law (``s(t)`` quadratic on each interval), and the dense check (:mod:`.dense`).
Bad input raises; a problem no timing can meet is a status on the result
(:attr:`TimeOptimalResult.feasible`), or :class:`~manip.errors.TimingInfeasible` with
``strict=True``.

Jerk. A TOPP timing has constant ``s̈`` on each interval, so ``s⃛`` is zero inside the intervals
and undefined (impulsive) at the grid points: the jerk that :class:`TimeParameterized` reports
there is ``q''' ṡ³ + 3 q'' ṡ s̈`` inside an interval and meaningless across the joints. Jerk
limits are not part of the problem; use :mod:`manip.trajectory.optimize` for jerk-limited
motion.
"""

from __future__ import annotations

import time
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput, TimingInfeasible
from manip.spatial import FloatArray
from manip.trajectory.base import Limits, PiecewisePolynomial, TimeParameterized, Trajectory
from manip.trajectory.timing.compiled import call_passes, compiled_passes
from manip.trajectory.timing.constraints import (
    SCHEMES,
    LimitRows,
    active_limits,
    limit_rows,
    limit_usage,
    velocity_bounds,
)
from manip.trajectory.timing.dense import dense_factor
from manip.trajectory.timing.grid import check_grid, sample_path
from manip.trajectory.timing.passes import Infeasibility, Passes, numpy_passes, stage_slabs
from manip.trajectory.timing.result import TimeOptimalResult
from manip.validate import choice, flag, number

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = ["BACKENDS", "time_optimal", "reachability"]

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
            or the grid's ``s`` values (from 0 to ``path.duration``).
        payload: Payload for the torques (:class:`manip.dynamics.Payload`, or a
            :class:`pinocchio.Inertia` in the tool frame).
        scheme: ``"interpolation"`` (limits at both ends of each interval) or
            ``"collocation"`` (at the start of each interval only).
        start_speed: Path speed ``ṡ`` at the start (0: at rest).
        end_speed: Path speed ``ṡ`` at the end (0: at rest).
        backend: ``"auto"`` (the compiled passes when a C compiler builds them, else numpy),
            ``"compiled"`` (raise without them) or ``"numpy"``.
        dense: Make the velocity and acceleration limits hold between the grid points too.
            The grid solution meets them at the grid points only; between them ``q̈ = q'' ṡ² +
            q' s̈`` can exceed a limit by a little (up to 2 % measured on a quintic-shaped
            path at 400 intervals, ≤ 3e-4 on chord-length splines at 500). With ``dense`` the
            timing is checked at 8 points in every grid interval (the largest refined by a
            local search) and, if needed, slowed down uniformly by the smallest factor that
            brings every velocity and acceleration within its limit
            (:attr:`TimeOptimalResult.slowdown`; 1.0005–1.003 at 500 intervals, 1.04 at
            100 in ``benchmarks/bench_trajectory.py``). ``False`` keeps the grid solution
            (what TOPP-RA returns for the same grid).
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
    check_grid(path, grid, limits, robot, scheme)
    samples = sample_path(path, grid)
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
    passes, used = reachability(
        rows, s, xv, scheme, start_speed * start_speed, end_speed * end_speed, backend
    )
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
    usage, active = active_limits(usage_all, usage_labels)
    slowdown = 1.0
    if dense:
        factor = dense_factor(trajectory, limits, samples=max(2001, 16 * delta.size))
        if factor > 1.0 + 1e-12:
            slowdown = factor * (1.0 + 1e-12)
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
    )


def reachability(
    rows: LimitRows,
    s: FloatArray,
    xv: FloatArray,
    scheme: str,
    x_start: float,
    x_end: float,
    backend: str,
) -> tuple[Passes, str]:
    """Backward (controllable sets) and forward (greedy) passes on the chosen backend.

    Args:
        rows: The acceleration and torque limits.
        s: The grid, shape (N + 1,).
        xv: Velocity bounds on ``x = ṡ²``, shape (N + 1,).
        scheme: ``"interpolation"`` or ``"collocation"``.
        x_start: ``ṡ²`` at the start.
        x_end: ``ṡ²`` at the end.
        backend: ``"auto"``, ``"compiled"`` or ``"numpy"``.

    Returns:
        ``(passes, backend used)``.

    Raises:
        InvalidInput: the limits leave the path speed unbounded.
    """
    slabs = stage_slabs(rows, np.diff(s), scheme)
    fn = None if backend == "numpy" else compiled_passes(required=backend == "compiled")
    if fn is None:
        passes = numpy_passes(slabs, s, xv, x_start, x_end)
        used = "numpy"
    else:
        passes = call_passes(fn, slabs, s, xv, x_start, x_end)
        used = "compiled"
    if passes.failure is None and not np.all(np.isfinite(passes.x)):
        raise InvalidInput(
            "the limits do not bound the path speed (give a finite velocity, acceleration or "
            "torque limit for a joint that moves)"
        )
    return passes, used
