"""Cartesian motion: the entry points :func:`cartesian_trajectory` and :func:`line_trajectory`.

:func:`cartesian_trajectory` times the path
(:func:`~manip.trajectory.cartesian.timing_law.path_timing`), places the knots, solves the start
pose and the path IK, refines segments whose midpoint misses the commanded pose by more than
``tolerance`` (IK at the midpoint, warm-started from the interpolant, up to ``max_refine``
times), reports the problems and builds the
:class:`~manip.trajectory.cartesian.result.CartesianTrajectory`. :func:`line_trajectory` is the
straight line from a pose or a configuration to a goal pose.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import CartesianPathError, InvalidInput
from manip.model.robot import Robot
from manip.safety import quote
from manip.spatial import FloatArray
from manip.trajectory.arguments import positive
from manip.trajectory.base import PiecewisePolynomial, TimeParameterized, Trajectory
from manip.trajectory.cartesian.knots import check_knots, knot_parameters
from manip.trajectory.cartesian.path_ik import Knot, PathContext, first_failure, solve_knots
from manip.trajectory.cartesian.problems import (
    classify,
    deviation,
    failure_problems,
    rate_problems,
    singularity_problems,
)
from manip.trajectory.cartesian.result import PROBLEM_KINDS, CartesianProblem, CartesianTrajectory
from manip.trajectory.cartesian.timing_law import path_timing, times_of, truncated
from manip.trajectory.limits import Limits
from manip.trajectory.paths import CartesianPath, LinePath
from manip.validate import integer, real_array

__all__ = [
    "IK_TOLERANCE",
    "PATH_TOLERANCE",
    "START_TOLERANCE",
    "cartesian_trajectory",
    "line_trajectory",
]

#: IK tolerances of the knots [m], [rad] (the fast solver converges to these from warm starts).
IK_TOLERANCE = 1e-12
#: A knot or interpolated point within this of its commanded pose is on the path [m], [rad].
PATH_TOLERANCE = 1e-9
#: A given start configuration must place the frame this close to the path's start [m], [rad].
START_TOLERANCE = 1e-6


def cartesian_trajectory(
    robot: Robot,
    path: CartesianPath,
    *,
    duration: float | None = None,
    speed: float | None = None,
    acceleration: float | None = None,
    angular_speed: float | None = None,
    angular_acceleration: float | None = None,
    profile: str = "trapezoidal",
    q0: ArrayLike | None = None,
    q_near: ArrayLike | None = None,
    frame: str | None = None,
    knots: int | None = None,
    step: float | None = None,
    limits: Limits | None = None,
    position_only: bool | None = None,
    tolerance: float = PATH_TOLERANCE,
    ik_tolerance: float = IK_TOLERANCE,
    singular_tol: float = 1e-3,
    max_step: float = 0.1,
    max_refine: int = 8,
    strict: bool = False,
    seed: int = 0,
) -> CartesianTrajectory:
    """Joint motion that moves a frame along a Cartesian path, or the reasons it cannot.

    Args:
        robot: The robot (one coordinate per joint: no continuous joints).
        path: The path (:class:`~manip.trajectory.paths.LinePath`, ``ArcPath``, ``ViaPosePath``)
            in the base frame.
        duration: Duration [s] (instead of speed and acceleration caps).
        speed: Largest speed of the frame origin [m/s] (default 0.25).
        acceleration: Largest acceleration along the path [m/s²] (default 1).
        angular_speed: Largest angular speed [rad/s] (default 1).
        angular_acceleration: Largest angular acceleration along the path [rad/s²] (default 4).
        profile: Timing law of s, ``"trapezoidal"`` or ``"quintic"`` (:func:`path_timing`).
        q0: Configuration at the path's start (its FK must be within 1e-6 m / rad of the start
            pose); default: IK of the start pose from ``q_near``.
        q_near: Without ``q0``: the configuration the start pose's IK begins from, which picks
            its branch; default the ``ready`` configuration (or the middle of the limits).
        frame: Frame that follows the path; the tool frame by default.
        knots: Number of knots along s (at least; every path breakpoint is a knot) …
        step: … or their largest spacing [m] (rotation in place: [rad]); default 5 mm / 0.01 rad.
        limits: Joint limits for the rate checks; default :meth:`Limits.from_robot`.
        position_only: Place only the frame origin. Default: when the arm cannot orient the
            frame (its default singularity task is ``position`` or ``planar-position``, e.g. a
            planar 2R arm or a 5-joint arm).
        tolerance: Distance [m] and angle [rad] within which a knot and the interpolated motion
            between knots count as on the path.
        ik_tolerance: IK tolerances of the knots [m], [rad].
        singular_tol: A knot whose task Jacobian's smallest singular value is below this is
            reported as a ``"singularity"`` problem.
        max_step: A segment that stays off the path after refinement and whose joints jump by
            more than this [rad] / [m] is a branch change.
        max_refine: Times a segment off the path is split at most.
        strict: Raise :class:`CartesianPathError` with the first problem instead of returning.
        seed: Seed of the IK restarts.

    Returns:
        A :class:`CartesianTrajectory`; ``success`` when there is no problem.

    Raises:
        InvalidInput: bad arguments, continuous joints, or ``q0`` off the path's start.
        CartesianPathError: ``strict=True`` and a problem was found.
    """
    from manip.singularity import default_task

    begin = time.perf_counter()
    if not isinstance(robot, Robot):
        raise InvalidInput(f"robot must be a Robot, got {type(robot).__name__}")
    if not isinstance(path, CartesianPath):
        raise InvalidInput(f"path must be a CartesianPath, got {type(path).__name__}")
    if robot.nq != robot.nv:
        raise InvalidInput(
            f"{robot.name} has joints with more than one coordinate (continuous or planar): "
            "Cartesian trajectories need one coordinate per joint"
        )
    frame = robot.model.frames[robot.frame_id(frame)].name
    if position_only is None:
        position_only = default_task(robot, frame) in ("position", "planar-position")
    tolerance = positive(tolerance, "tolerance")
    ik_tolerance = positive(ik_tolerance, "ik_tolerance")
    singular_tol = positive(singular_tol, "singular_tol")
    max_step = positive(max_step, "max_step")
    max_refine = integer(max_refine, "max_refine", minimum=0)
    seed = integer(seed, "seed", minimum=0)
    limits = Limits.from_robot(robot) if limits is None else limits
    if not isinstance(limits, Limits) or limits.dof != robot.nv:
        raise InvalidInput(f"limits must be a Limits for {robot.nv} joints")
    timing = path_timing(
        path,
        duration=duration,
        speed=speed,
        acceleration=acceleration,
        angular_speed=angular_speed,
        angular_acceleration=angular_acceleration,
        profile=profile,
    )
    s = knot_parameters(path, knots, step, robot)
    poses = path.pose(s)
    ctx = PathContext(robot, path, frame, bool(position_only), tolerance, ik_tolerance, seed)

    # ---- start configuration
    T_start = poses[0]
    if q0 is not None and q_near is not None:
        raise InvalidInput("give q0 (the start configuration) or q_near (a guess), not both")
    if q0 is not None:
        q_start = robot.check_q(q0, limits="raise")
        dp, dr = _pose_error(ctx, q_start, T_start)
        if dp > START_TOLERANCE or (not ctx.position_only and dr > START_TOLERANCE):
            raise InvalidInput(
                f"q0 places {quote(frame)} {dp:.3g} m"
                + ("" if ctx.position_only else f" and {dr:.3g} rad")
                + " from the path's start pose (tolerance 1e-6)"
            )
    else:
        guess = None if q_near is None else robot.check_q(q_near, limits="ignore")
        first = ctx.solve(T_start, guess, max_restarts=255)
        if not ctx.accepted(first):
            knot = Knot(0.0, T_start, first, False)
            info = {0: classify(ctx, 0, knot, first.q)}
            result = _result(ctx, timing, [knot], [], None, None, None)
            result.problems = failure_problems(ctx, [knot], info, timing, start_only=True)
            result.elapsed = time.perf_counter() - begin
            return _finish(result, strict)
        q_start = first.q

    # ---- path IK at the knots
    knots_ = solve_knots(ctx, s, poses, q_start)

    # ---- refinement of the usable prefix
    ff = first_failure(knots_)
    ctx.derivatives(knots_[:ff])
    bad_segments: list[int] = []
    for _ in range(max_refine + 1):
        prefix = knots_[:ff]
        if len(prefix) < 2:
            bad_segments = []
            break
        jp = ctx.joint_path(prefix)
        s_pre = np.array([kn.s for kn in prefix])
        mid = 0.5 * (s_pre[:-1] + s_pre[1:])
        _, pos, ori = ctx.errors(mid, jp.position(mid))
        off = (pos > tolerance) | (np.nan_to_num(ori) > tolerance)
        bad_segments = [int(i) for i in np.flatnonzero(off)]
        splittable = [i for i in bad_segments if prefix[i].level < max_refine]
        if not splittable:
            break
        check_knots(robot, len(knots_) + len(splittable), f"after refining {max_refine} times")
        inserted: list[tuple[int, Knot]] = []
        for i in splittable:
            sm = float(mid[i])
            Tm = path.pose(sm)
            # from the interpolant, else from either neighbour (a poor interpolant near a
            # singularity is not a failure of the pose)
            for start in (jp.position(sm)[0], prefix[i].result.q, prefix[i + 1].result.q):
                res = ctx.solve(Tm, start, max_restarts=0, max_iter=100)
                if ctx.accepted(res):
                    break
            prefix[i].level += 1
            kn = Knot(sm, Tm, res, ctx.accepted(res), level=prefix[i].level)
            inserted.append((i, kn))
        ctx.derivatives([kn for _, kn in inserted if kn.ok])
        for i, kn in sorted(inserted, key=lambda x: -x[0]):
            knots_.insert(i + 1, kn)
        ff = first_failure(knots_)
    prefix = knots_[:ff]

    # ---- problems: failed knots
    info = {}
    for k in range(ff, len(knots_)):
        if not knots_[k].ok:
            ref = knots_[k - 1].result.q if k else q_start
            info[k] = classify(ctx, k, knots_[k], ref)
    problems = failure_problems(ctx, knots_, info, timing)

    # ---- jumps and stubborn segments in the prefix
    usable = ff
    if len(prefix) >= 2 and bad_segments:
        jp = ctx.joint_path(prefix)
        for i in bad_segments:
            a, b = prefix[i], prefix[i + 1]
            jump = float(np.linalg.norm(b.result.q - a.result.q))
            t0 = float(times_of(timing, np.array([a.s]))[0])
            sm = 0.5 * (a.s + b.s)
            _, pos, _ = ctx.errors(np.array([sm]), jp.position(sm))
            where = f"s = {a.s:.6g} and {b.s:.6g} {path.unit} (knots {i}–{i + 1}, t = {t0:.4g} s)"
            if jump > max_step:
                problems.append(
                    CartesianProblem(
                        "branch-change",
                        f"branch-change: the joints jump by {jump:.3g} rad between {where}: the "
                        "IK solution switches branch (or crosses a singularity), the path cannot "
                        "be followed continuously",
                        a.s,
                        b.s,
                        t0,
                        i,
                        i + 1,
                        value=jump,
                    )
                )
                usable = min(usable, i + 1)
            else:
                problems.append(
                    CartesianProblem(
                        "singularity",
                        f"singularity: the joint path bends too sharply to follow the path within "
                        f"{tolerance:g} between {where}, off by {float(pos[0]):.3g} m at the "
                        f"middle after {max_refine} splits: it passes (near) a singular "
                        "configuration (or use a smaller step)",
                        a.s,
                        b.s,
                        t0,
                        i,
                        i + 1,
                        value=float(pos[0]),
                    )
                )
    good = knots_[:usable]
    good_path = ctx.joint_path(good) if len(good) >= 2 else None
    trajectory = partial = None
    if good_path is not None:
        kind = f"cartesian-{path.kind}"
        if usable == len(knots_):
            trajectory = TimeParameterized(good_path, timing, kind)
        else:
            t_end = float(times_of(timing, np.array([good[-1].s]))[0])
            if t_end > 0:
                partial = TimeParameterized(good_path, truncated(timing, t_end), kind)
    result = _result(ctx, timing, knots_, good, trajectory, partial, good_path)
    problems += singularity_problems(ctx, good, timing, singular_tol)
    motion = trajectory if trajectory is not None else partial
    if motion is not None:
        result.limit_check = motion.check_limits(limits)
        problems += rate_problems(ctx, motion, result, limits, timing)
    if jp is not None:
        result.deviation = deviation(ctx, good, jp)
    result.problems = sorted(problems, key=lambda p: (p.s, PROBLEM_KINDS.index(p.kind)))
    result.elapsed = time.perf_counter() - begin
    return _finish(result, strict)


def _finish(result: CartesianTrajectory, strict: bool) -> CartesianTrajectory:
    if strict and result.problems:
        raise CartesianPathError(result.problems[0], result)
    return result


def _pose_error(ctx: PathContext, q: FloatArray, T: FloatArray) -> tuple[float, float]:
    from manip.ik.result import pose_errors

    return pose_errors(ctx.robot, q, T, ctx.fid)


def _result(
    ctx: PathContext,
    timing: PiecewisePolynomial,
    knots: list[Knot],
    good: list[Knot],
    trajectory: Trajectory | None,
    partial: Trajectory | None,
    joint_path: PiecewisePolynomial | None,
) -> CartesianTrajectory:
    s = np.array([k.s for k in knots])
    usable = len(good)
    manip = np.full(s.size, math.nan)
    sigma = np.full(s.size, math.nan)
    for i, kn in enumerate(knots[:usable]):
        manip[i], sigma[i] = kn.manipulability, kn.sigma_min
    return CartesianTrajectory(
        robot=ctx.robot.name,
        frame=ctx.frame,
        path=ctx.path,
        position_only=ctx.position_only,
        trajectory=trajectory,
        partial=partial,
        joint_path=joint_path,
        timing=timing,
        s=s,
        times=times_of(timing, s),
        poses=np.array([k.T for k in knots]),
        q=np.array([k.result.q for k in knots]),
        ok=np.array([k.ok for k in knots], dtype=bool),
        ik=[k.result for k in knots],
        manipulability=manip,
        sigma_min=sigma,
        ik_time=ctx.ik_time,
    )


def line_trajectory(
    robot: Robot,
    start: ArrayLike,
    T_goal: ArrayLike,
    *,
    q0: ArrayLike | None = None,
    frame: str | None = None,
    **options: Any,
) -> CartesianTrajectory:
    """Straight-line motion of a frame from a start (pose or configuration) to a goal pose.

    Args:
        robot: The robot.
        start: The start pose (4×4, base frame) or the start configuration (length ``nq``),
            whose FK gives the start pose.
        T_goal: The goal pose (4×4, base frame).
        q0: Start configuration when ``start`` is a pose (default: IK of the start pose from
            ``q_near`` or ``ready``, see :func:`cartesian_trajectory`); not allowed when
            ``start`` is a configuration.
        frame: Frame to move; the tool frame by default.
        **options: As for :func:`cartesian_trajectory` (``speed``, ``duration``, ``step``, …).

    Returns:
        The :class:`CartesianTrajectory` of a :class:`~manip.trajectory.paths.LinePath`.
    """
    from manip.kinematics import fk

    try:
        start_array = real_array(start, "start", finite=False)
    except InvalidInput:
        raise InvalidInput("start must be a 4×4 pose or a configuration of numbers") from None
    if start_array.shape == (4, 4):
        T_start = start_array
    elif start_array.ndim == 1:
        if q0 is not None:
            raise InvalidInput("start is a configuration already: do not give q0 as well")
        q0 = robot.check_q(start_array, limits="raise")
        T_start = fk(robot, q0, frame, limits="ignore")
    else:
        raise InvalidInput(
            f"start must be a 4×4 pose or a configuration of {robot.nq} values, got shape "
            f"{start_array.shape}"
        )
    return cartesian_trajectory(robot, LinePath(T_start, T_goal), q0=q0, frame=frame, **options)
