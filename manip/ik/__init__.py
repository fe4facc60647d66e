"""Inverse kinematics (REFERENCE chapter 4) on the Robot model.

Every solver answers with one :class:`IKResult`, and ``success`` means that the FK of the
returned configuration meets both tolerances (position [m], orientation [rad]): Pinocchio's,
or on the compiled fast path the kernel's own FK, verified against Pinocchio when the kernel is
loaded; an unreachable target is a failure that carries the closest configuration found and
its residual.

* :func:`solve` with ``solver="fast"`` (default): damped least squares / Levenberg–Marquardt with
  adaptive damping on the compiled batch kernel (:mod:`manip.ik.fast`), joint limits
  respected, random restarts within a restart count and a time budget.
* ``solver="analytic"``: the closed forms of :mod:`manip.ik.analytic` (Pieper's method for
  spherical wrists, planar 2R/3R), the solution nearest the start configuration.
* ``solver="casadi"``: a constrained NLP on the CasADi mirror (:mod:`manip.ik.constrained`).
* :func:`solve_all`: every distinct solution (angles compared modulo 2π), nearest first.
* :func:`solve_batch`: many targets at once; :func:`solve_path`: a warm-started sequence.

``T`` is always the 4×4 pose of the frame (the tool frame by default) in the base frame.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.ik.numeric import (
    FastOptions,
    default_start,
    lean_solve,
    lean_solver,
    quick_key,
    quick_solve,
    random_starts,
    remember_quick,
    solve_fast,
    solve_targets,
)
from manip.ik.result import (
    TOL_ORIENTATION,
    TOL_POSITION,
    IKResult,
    angular_distance,
    check_target,
    pose_errors,
)
from manip.model.robot import Robot
from manip.safety import quote, require_count, require_memory
from manip.spatial import ROTATION_TOL, FloatArray
from manip.validate import choice, integer, number, positive, real_array

SOLVERS = ("fast", "casadi", "analytic")
#: Methods of :func:`solve_all`.
ALL_METHODS = ("multistart", "analytic")
#: Bytes of one :class:`IKResult` with its configuration (≈ 400 measured) besides 8 per value.
RESULT_BYTES = 512

__all__ = [
    "IKResult",
    "SOLVERS",
    "solve",
    "solve_all",
    "solve_batch",
    "solve_path",
]


def _prepare(robot: Robot, frame: str | None, q0: ArrayLike | None) -> tuple[int, str, FloatArray]:
    fid = robot.frame_id(frame)
    name = robot.model.frames[fid].name
    if q0 is None:
        q0 = default_start(robot)
    else:
        q0 = robot.check_q(q0, limits="ignore")
    return fid, name, q0


def _fast_options(options: dict[str, Any]) -> FastOptions:
    known = set(FastOptions.__dataclass_fields__)
    unknown = set(options) - known
    if unknown:
        raise InvalidInput(
            f"unknown IK option {quote(sorted(unknown)[0])} (valid: {', '.join(sorted(known))})"
        )
    return FastOptions(**options)


def solve(
    robot: Robot,
    T: ArrayLike,
    *,
    frame: str | None = None,
    q0: ArrayLike | None = None,
    solver: str = "fast",
    **options: Any,
) -> IKResult:
    """Solve one IK target.

    Args:
        robot: The robot.
        T: Target pose (4×4) of ``frame`` in the base frame.
        frame: Frame to place; the tool frame by default.
        q0: Start configuration (and, for the analytic solver, the reference for choosing
            among the solutions); default ``ready`` or the middle of the limits.
        solver: ``"fast"``, ``"casadi"`` or ``"analytic"``.
        **options: Solver settings: ``tol_position`` [m], ``tol_orientation`` [rad],
            ``position_only``, ``max_iter``, ``max_restarts``, ``time_budget`` [s], ``seed``,
            ``backend`` for the fast solver; the constrained solver's options are listed in
            :func:`manip.ik.constrained.solve_constrained`.

    Returns:
        The :class:`IKResult`. With the fast solver on the compiled kernel, ``success`` is the
        kernel's own check of the returned configuration (its FK is verified against
        Pinocchio when the kernel is loaded); a call repeating the frame and options of an
        earlier one (and a float64 target) skips the Python checks: the target is checked in C
        with the same rules and the same message.

    Raises:
        InvalidInput: malformed target, start or option; unknown solver.
        ResourceLimitExceeded: ``max_restarts``/``max_iter`` over the limits in force
            (:meth:`~manip.ik.numeric.FastOptions.check_budget`).
        FrameNotFound: unknown frame.
    """
    if solver == "fast":  # a repeated call: one lookup, the target checked in C
        quick = quick_solve(robot, T, frame, q0, options)
        if quick is not None:
            return quick
    T = check_target(T)
    choice(solver, "solver", SOLVERS)
    fid, name, q0 = _prepare(robot, frame, q0)
    if solver == "casadi":
        from manip.ik.constrained import solve_constrained

        return solve_constrained(robot, T, frame=name, q0=q0, **options)
    fast = _fast_options(options)
    fast.check_budget(robot)
    if solver == "analytic":
        return _solve_analytic(robot, T, fid, name, q0, fast)
    start = time.perf_counter()
    lean = lean_solver(robot, fid, fast)
    if lean is None:
        return solve_fast(robot, T, fid, q0, fast)
    remember_quick(robot, quick_key(frame, options), lean)  # every argument passed its check
    return lean_solve(robot, lean, T, q0, start)


def _solve_analytic(
    robot: Robot, T: FloatArray, fid: int, frame: str, q0: FloatArray, options: FastOptions
) -> IKResult:
    from manip.ik.analytic import analytic_kind, analytic_reason, analytic_solutions

    kind = analytic_kind(robot, frame)
    if kind is None:
        raise InvalidInput(
            f"{robot.name} has no closed-form IK for frame {quote(frame)} "
            f"({analytic_reason(robot, frame)}): use solver='fast'"
        )
    position_only = options.position_only or kind == "planar2r"
    if options.position_only and kind != "planar2r":
        raise InvalidInput(f"the {kind} closed form places the whole pose; drop position_only")
    start = time.perf_counter()
    candidates = analytic_solutions(robot, T, frame=frame, within_limits=True)
    solutions = []
    for q in candidates:
        dp, dr = pose_errors(robot, q, T, fid)
        if dp <= options.tol_position and (options.position_only or dr <= options.tol_orientation):
            solutions.append(q)
    if solutions:
        q = min(solutions, key=lambda s: angular_distance(robot, s, q0))
        dp, dr = pose_errors(robot, q, T, fid)
        return IKResult(
            q=q,
            success=True,
            position_error=dp,
            orientation_error=0.0 if options.position_only else dr,
            iterations=0,
            restarts=0,
            time=time.perf_counter() - start,
            solver="analytic",
            reason="converged",
            frame=frame,
        )
    # Unreachable, only outside the limits, or (planar 2R) the orientation is not the arm's:
    # the closest configuration, numerically.
    closest = solve_fast(robot, T, fid, q0, replace(options, max_restarts=16))
    if candidates and position_only and not options.position_only:
        why = "the planar 2R reaches the position but not this orientation (use position_only)"
    elif analytic_solutions(robot, T, frame=frame, within_limits=False):
        why = "every closed-form solution lies outside the joint limits"
    else:
        why = "unreachable: no closed-form solution"
    return replace(
        closest,
        success=False,
        solver="analytic",
        time=time.perf_counter() - start,
        reason=f"{why}; closest: position error {closest.position_error:.3g} m, "
        f"orientation error {closest.orientation_error:.3g} rad",
    )


def starts_bytes(robot: Robot, frame_id: int, rows: float, fast: FastOptions) -> float:
    """Bytes of ``rows`` IK starts solved in one kernel call: the starts, their targets and
    the converged candidates (8 (16 + 2 nq) + 112 per row) plus the kernel's rows
    (:func:`manip.ik.fast.batch_bytes` on the backend that will run)."""
    from manip.ik.fast import batch_bytes

    kernel = batch_bytes(robot.model, frame_id, rows, cache=robot.cache, backend=fast.backend)
    return float(rows) * (8 * (16 + 2 * robot.nq) + 112) + kernel


def check_starts(robot: Robot, frame_id: int, rows: float, fast: FastOptions, what: str) -> None:
    """Refuse ``rows`` IK starts whose iterations (``max_iter + 1`` each) exceed the sample
    limit or whose arrays (:func:`starts_bytes`) exceed the memory limit."""
    require_count(float(rows) * (fast.max_iter + 1), f"IK iterations ({what})")
    require_memory(starts_bytes(robot, frame_id, rows, fast), what)


def solve_all(
    robot: Robot,
    T: ArrayLike,
    *,
    frame: str | None = None,
    q0: ArrayLike | None = None,
    starts: int = 256,
    cluster_tol: float = 1e-4,
    max_solutions: int = 64,
    method: str = "multistart",
    **options: Any,
) -> IKResult:
    """Every distinct IK solution of a target, nearest to ``q0`` first.

    With ``method="multistart"`` (any arm), the fast solver runs from ``starts`` random
    configurations inside the limits in one kernel call; the converged configurations, checked
    by FK and wrapped into the limits, are clustered (revolute angles compared modulo 2π, two
    solutions are the same when closer than ``cluster_tol`` [rad]/[m]). ``method="analytic"``
    returns the closed-form set. A redundant arm has infinitely many solutions: what is returned
    are samples of its self-motion, at most ``max_solutions``.

    Returns:
        An :class:`IKResult` whose ``q`` is the nearest solution and ``solutions`` all of them;
        a failure (closest configuration) when none converged.

    Raises:
        InvalidInput: a bad target, start, option or method (the valid ones listed).
        ResourceLimitExceeded: ``starts × (max_iter + 1)`` iterations over the sample limit,
            or the starts' arrays (:func:`starts_bytes`) over the memory limit; checked before
            any start is drawn.
    """
    T = check_target(T)
    fid, name, q0 = _prepare(robot, frame, q0)
    starts = integer(starts, "starts")
    cluster_tol = positive(cluster_tol, "cluster_tol")
    max_solutions = integer(max_solutions, "max_solutions")
    choice(method, "method", ALL_METHODS)
    begin = time.perf_counter()
    fast = _fast_options(options)
    if method == "multistart":
        check_starts(robot, fid, starts, fast, f"{starts:,} IK starts")
    if method == "analytic":
        from manip.ik.analytic import analytic_solutions

        candidates = analytic_solutions(robot, T, frame=name, within_limits=True)
        iterations = 0
    else:
        from manip.ik.numeric import kernel_solve

        rng = np.random.default_rng(fast.seed)
        seeds = np.vstack([q0[None, :], random_starts(robot, rng, starts - 1)])
        targets = np.repeat(T[None, :, :], seeds.shape[0], axis=0)
        out = kernel_solve(robot, fid, targets, seeds, fast)
        iterations = int(np.sum(out.iterations))
        converged = np.flatnonzero(out.converged)
        candidates = list(robot.space.wrap(out.q[converged], toward="middle", outside="nearest"))
    found = []
    for q in candidates:
        dp, dr = pose_errors(robot, q, T, fid)
        if dp <= fast.tol_position and (fast.position_only or dr <= fast.tol_orientation):
            if robot.limit_violation(q) == "":
                found.append(q)
    distinct: list[FloatArray] = []
    for q in sorted(found, key=lambda s: angular_distance(robot, s, q0)):
        if all(angular_distance(robot, q, other) > cluster_tol for other in distinct):
            distinct.append(q)
        if len(distinct) >= max_solutions:
            break
    elapsed = time.perf_counter() - begin
    solver = "analytic" if method == "analytic" else "fast"
    if not distinct:
        closest = solve(robot, T, frame=name, q0=q0, **({} if method == "analytic" else options))
        return replace(
            closest,
            solver=solver,
            time=elapsed + closest.time,
            solutions=[],
            reason=f"no solution found from {starts} starts; {closest.reason}",
        )
    dp, dr = pose_errors(robot, distinct[0], T, fid)
    return IKResult(
        q=distinct[0],
        success=True,
        position_error=dp,
        orientation_error=dr,
        iterations=iterations,
        restarts=max(0, starts - 1),
        time=elapsed,
        solver=solver,
        reason=f"{len(distinct)} distinct solution(s)",
        frame=name,
        solutions=distinct,
    )


def solve_batch(
    robot: Robot,
    Ts: ArrayLike,
    *,
    frame: str | None = None,
    q0: ArrayLike | None = None,
    retries: int = 8,
    **options: Any,
) -> list[IKResult]:
    """Solve many targets at once (no Python loop per target or iteration).

    Every target starts from ``q0`` (one configuration, or one per target); one that does not
    converge is restarted from random starts, as many as ``retries`` rounds of doubling
    restarts would give (``2^(retries+1) − 2``). On the compiled kernel all of it is one call
    in which each target tries the starts of one seed table in order until one converges, and
    the kernel's check of the returned configuration (its FK verified against Pinocchio when
    loaded) is the success flag; on the numpy backend the restarts run in rounds of ``2^r``
    fresh starts per unsolved target and the results are checked with Pinocchio.

    Args:
        robot: The robot.
        Ts: Targets ``(N, 4, 4)``.
        frame: Frame to place.
        q0: ``(nq,)`` or ``(N, nq)`` start configurations.
        retries: Rounds of random restarts for the failed targets.
        **options: As for the fast solver (``max_restarts`` and ``time_budget`` are not used).

    Returns:
        One :class:`IKResult` per target (``time`` is the batch's time divided by N).

    Raises:
        InvalidInput: bad targets (the first one named), starts, ``retries`` or options.
        ResourceLimitExceeded: one target's worst case (``2^(retries+1) − 1`` starts of
            ``max_iter + 1`` iterations) over the sample limit, the results
            (:data:`RESULT_BYTES` + 8 (3 nq + 8) each) or the seed table (8 nq per seed)
            over the memory limit, or the starts (:func:`check_starts`: all N first; on the
            numpy backend ``2^r`` per unsolved target in retry round r, each round checked
            before it is drawn) over either limit.
    """
    Ts = _targets(Ts)
    fid, name, _ = _prepare(robot, frame, None)
    fast = _fast_options(options)
    retries = integer(retries, "retries", minimum=0)
    worst = 2.0 ** min(retries + 1, 1000) - 1.0  # one target's worst case: 1 + 2 + … + 2^retries
    require_count(
        worst * (fast.max_iter + 1), f"IK iterations of one target after {retries} retry rounds"
    )
    n = Ts.shape[0]
    require_memory(n * (RESULT_BYTES + 8.0 * (3 * robot.nq + 8)), f"{n:,} IK results")
    require_memory(8.0 * robot.nq * (worst - 1.0), f"the restart table of {retries} retry rounds")
    check_starts(robot, fid, n, fast, f"a batch of {n:,} IK targets")
    _check_each(Ts)
    if q0 is None:
        starts = default_start(robot)
    else:
        starts = np.asarray(q0, dtype=float)
        if starts.ndim == 1:
            starts = robot.check_q(starts, limits="ignore")
        elif starts.shape != (n, robot.nq) or not np.all(np.isfinite(starts)):
            raise InvalidInput(f"q0 must be ({robot.nq},) or ({n}, {robot.nq}) finite values")
    results = solve_targets(robot, fid, Ts, starts, fast, int(worst) - 1)
    if results is not None:
        return results
    if starts.ndim == 1:
        starts = np.repeat(starts[None, :], n, axis=0)
    return _solve_batch_rounds(robot, fid, name, Ts, starts, fast, retries)


def _solve_batch_rounds(
    robot: Robot,
    fid: int,
    name: str,
    Ts: FloatArray,
    starts: FloatArray,
    fast: FastOptions,
    retries: int,
) -> list[IKResult]:
    """:func:`solve_batch` on the numpy backend: rounds of grouped kernel calls, the best row
    of each target kept, then each result checked with Pinocchio's FK."""
    from manip.ik.numeric import kernel_solve

    n = Ts.shape[0]
    begin = time.perf_counter()
    rng = np.random.default_rng(fast.seed)
    q = starts.copy()
    dp = np.full(n, math.inf)
    dr = np.full(n, math.inf)
    iterations = np.zeros(n, dtype=int)
    restarts = np.zeros(n, dtype=int)
    pending = np.arange(n)
    for round_ in range(retries + 1):
        if pending.size == 0:
            break
        # Round 0: every target from its start; round r: 2^r fresh seeds per unsolved target,
        # one group per target (the first seed that converges stops the others).
        per = 1 if round_ == 0 else 2**round_
        if round_:
            what = f"retry round {round_} of a batch IK: {pending.size:,} × {per:,} starts"
            check_starts(robot, fid, float(pending.size) * per, fast, what)
        rows = np.repeat(pending, per)
        seeds = starts[pending] if round_ == 0 else random_starts(robot, rng, rows.size)
        out = kernel_solve(robot, fid, Ts[rows], seeds, fast, groups=rows)
        ran = np.isfinite(out.position_error)
        np.add.at(iterations, rows, out.iterations)
        if round_:
            np.add.at(restarts, rows[ran], 1)
        cost = np.where(
            ran, out.position_error + (0 if fast.position_only else out.orientation_error), np.inf
        )
        order = np.lexsort((cost, rows))  # by target, then by cost: the best row first
        first = order[np.r_[True, rows[order][1:] != rows[order][:-1]]]
        at = rows[first]
        better = ran[first] & (cost[first] < dp[at] + (0 if fast.position_only else dr[at]))
        first, at = first[better], at[better]
        q[at], dp[at] = out.q[first], out.position_error[first]
        dr[at] = out.orientation_error[first]
        solved = np.zeros(n, dtype=bool)
        np.logical_or.at(solved, rows, out.converged)
        pending = pending[~solved[pending]]
    elapsed = (time.perf_counter() - begin) / max(n, 1)
    results = []
    for k in range(n):
        p, r = pose_errors(robot, q[k], Ts[k], fid)
        ok = p <= fast.tol_position and (fast.position_only or r <= fast.tol_orientation)
        ok = ok and robot.limit_violation(q[k]) == ""
        results.append(
            IKResult(
                q=q[k].copy(),
                success=ok,
                position_error=p,
                orientation_error=0.0 if fast.position_only else r,
                iterations=int(iterations[k]),
                restarts=int(restarts[k]),
                time=elapsed,
                solver="fast",
                reason="converged" if ok else f"not reached after {restarts[k]} restarts",
                frame=name,
            )
        )
    return results


def solve_path(
    robot: Robot,
    Ts: ArrayLike,
    *,
    frame: str | None = None,
    q0: ArrayLike | None = None,
    max_step: float = 0.5,
    **options: Any,
) -> list[IKResult]:
    """A warm-started sequence: target k starts from the solution of target k − 1.

    Starting each target from its neighbour's solution keeps the sequence on one IK branch. A
    result whose configuration jumps by more than ``max_step`` [rad]/[m] from its predecessor
    (a branch change) is marked failed with that reason, and the sequence goes on from it.

    Args:
        robot: The robot.
        Ts: Targets ``(N, 4, 4)``, in path order.
        frame: Frame to place.
        q0: Configuration at the start of the path (default ``ready`` / mid-limits).
        max_step: Largest joint-space jump between consecutive solutions.
        **options: As for the fast solver (restarts are off unless ``max_restarts`` is given).

    Returns:
        One :class:`IKResult` per target.

    Raises:
        InvalidInput: bad targets, start, ``max_step`` or options.
        ResourceLimitExceeded: the targets' iterations (``N × (1 + 2 max_restarts) ×
            max_iter``) over the sample limit, or their results (:data:`RESULT_BYTES` + 8 nq
            each) over the memory limit.
    """
    Ts = _targets(Ts)
    fid, name, q = _prepare(robot, frame, q0)
    max_step = number(max_step, "max_step", minimum=0.0, strict=True, finite=False)
    options.setdefault("max_restarts", 0)
    fast = _fast_options(options)
    n = Ts.shape[0]
    fast.check_budget(robot, f"the IK of each of {n:,} path targets")
    starts = n * (1.0 + 2.0 * fast.max_restarts)
    require_count(starts * max(fast.max_iter, 1), f"IK iterations ({n:,} path targets)")
    require_memory(n * (RESULT_BYTES + 8.0 * robot.nq), f"{n:,} IK results")
    _check_each(Ts)
    results = []
    for k in range(n):
        res = solve_fast(robot, Ts[k], fid, q, fast)
        jump = angular_distance(robot, res.q, q) if k else 0.0
        if res.success and jump > max_step:
            res = replace(
                res,
                success=False,
                reason=f"branch change: joints jump {jump:.3g} > max_step {max_step:g}",
            )
        results.append(res)
        q = res.q
    return results


def _targets(Ts: ArrayLike) -> FloatArray:
    """Targets as a real ``(N, 4, 4)`` array (each is checked by :func:`_check_each` once the
    request has passed the limits)."""
    Ts = real_array(Ts, "Ts", finite=False)
    if Ts.ndim != 3 or Ts.shape[1:] != (4, 4):
        raise InvalidInput(f"Ts must have shape (N, 4, 4), got {Ts.shape}")
    return Ts


def _check_each(Ts: FloatArray) -> None:
    """Each target a rigid transform (:func:`check_target`, naming ``Ts[k]``): the rules
    vectorised, and the targets they flag checked one by one for the message."""
    tol = ROTATION_TOL
    with np.errstate(invalid="ignore", over="ignore"):
        finite = np.isfinite(Ts).all(axis=(1, 2))
        R = Ts[:, :3, :3]
        off = np.abs(np.einsum("nki,nkj->nij", R, R) - np.eye(3)).max(axis=(1, 2), initial=0.0)
        bottom = np.abs(Ts[:, 3] - (0.0, 0.0, 0.0, 1.0)).max(axis=1, initial=0.0)
        det = (
            R[:, 0, 0] * (R[:, 1, 1] * R[:, 2, 2] - R[:, 1, 2] * R[:, 2, 1])
            - R[:, 0, 1] * (R[:, 1, 0] * R[:, 2, 2] - R[:, 1, 2] * R[:, 2, 0])
            + R[:, 0, 2] * (R[:, 1, 0] * R[:, 2, 1] - R[:, 1, 1] * R[:, 2, 0])
        )
        good = finite & (off <= tol) & (bottom <= tol) & (det >= 0.0) & (np.abs(det - 1.0) <= tol)
    for k in np.flatnonzero(~good):
        check_target(Ts[k], f"Ts[{k}]")


# Re-exported tolerances for callers.
DEFAULT_TOLERANCES = {"position": TOL_POSITION, "orientation": TOL_ORIENTATION}
